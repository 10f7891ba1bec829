// Property: over random sequences of frames, faults, clear() and reset() calls, the monitor never crashes, and
// its level is never below what the evidence demands:
//  - an unusable frame (non-finite, out of range, time fault, judged here from the injected frame) → ≥ kDamping,
//    with sensors_usable = false exactly for those frames;
//  - estop, or a usable frame beyond the attitude bound → kSafeStop, which holds until a clear() that returns true
//    (or reset()); sensor_fault_ticks_to_latch consecutive unusable frames → kSafeStop;
//  - a joint beyond limit + 2·margin → ≥ kDamping, beyond limit + margin → ≥ kDegraded; a degrading controller bit
//    or no-ground → ≥ kDegraded;
//  - ways back take recover_ticks: below kDamping only recover_ticks frames after the last unusable frame or
//    damping joint excursion; kContinue only recover_ticks after any degrading evidence (controller evidence
//    counted since the last successful clear()), and never with no-ground since the last clear();
//  - DAMPING bit ⇔ level ≥ kDamping, LATCHED bit ⇔ kSafeStop ⇔ latched(); only defined bits;
//  - after reset() the monitor decides exactly as a newly constructed one.
#define BOOST_TEST_MODULE safety_properties
#include <boost/test/unit_test.hpp>

#include "property.hpp"
#include "safety_test_support.hpp"

#include <cmath>
#include <limits>
#include <optional>
#include <vector>

namespace {

using namespace steepwalk::safety;
using steepwalk::safety::test::Frame;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kNever = -1000000000;

// Per-case rates of each injection, per 10000 ticks: cases range from quiet (faults rare, ways back complete) to
// stormy (faults on most ticks).
struct Rates {
  int sensor, attitude, joint, controller, no_ground, estop, clear, reset;
};
rc::Gen<Rates> rates_gen() {
  return rc::gen::build<Rates>(rc::gen::set(&Rates::sensor, rc::gen::element(0, 10, 50, 300, 2500)),
                               rc::gen::set(&Rates::attitude, rc::gen::element(0, 20, 60)),
                               rc::gen::set(&Rates::joint, rc::gen::element(0, 50, 500, 2000)),
                               rc::gen::set(&Rates::controller, rc::gen::element(0, 50, 500, 2000)),
                               rc::gen::set(&Rates::no_ground, rc::gen::element(0, 10)),
                               rc::gen::set(&Rates::estop, rc::gen::element(0, 20, 50)),
                               rc::gen::set(&Rates::clear, rc::gen::element(20, 200, 800)),
                               rc::gen::set(&Rates::reset, rc::gen::element(0, 10, 50)));
}

// One tick's injections, each code in [0, 10000) compared with the case's rate; 0 everywhere is a nominal frame
// (so shrinking heads for the nominal).
struct Step {
  int sensor = 0;  // ≥ 10000 - rate.sensor: a sensor fault, its kind from sensor % 25
  int field = 0;   // which field/index to poison
  int attitude = 0;
  int joint = 0;
  std::uint32_t controller = 0;
  int controller_on = 0;
  int saturated = 0;
  int stance_off = 0;   // bit mask of legs not expected in stance
  int contact_off = 0;  // bit mask of legs not in contact
  int slip = 0;
  int flags = 0;   // no_ground, estop
  int action = 0;  // clear(), reset()
};

// Uniform in [lo, hi) at every size (rc::gen::inRange scales its range down with the size of early cases).
rc::Gen<int> inRange(int lo, int hi) { return rc::gen::resize(100, rc::gen::inRange(lo, hi)); }

rc::Gen<Step> step_gen() {
  return rc::gen::build<Step>(
      rc::gen::set(&Step::sensor, inRange(0, 10000)), rc::gen::set(&Step::field, inRange(0, 1000)),
      rc::gen::set(&Step::attitude, inRange(0, 10000)), rc::gen::set(&Step::joint, inRange(0, 10000)),
      rc::gen::set(&Step::controller, rc::gen::resize(100, rc::gen::arbitrary<std::uint32_t>())),
      rc::gen::set(&Step::controller_on, inRange(0, 10000)), rc::gen::set(&Step::saturated, inRange(0, 100)),
      rc::gen::set(&Step::stance_off, rc::gen::weightedElement<int>({{8, 0}, {1, 1}, {1, 4}, {1, 10}})),
      rc::gen::set(&Step::contact_off, rc::gen::weightedElement<int>({{8, 0}, {1, 2}, {1, 4}, {1, 15}})),
      rc::gen::set(&Step::slip, inRange(0, 100)), rc::gen::set(&Step::flags, inRange(0, 10000)),
      rc::gen::set(&Step::action, inRange(0, 10000)));
}

int level_of(Level l) { return static_cast<int>(l); }

}  // namespace

RC_BOOST_PROP(levels_never_below_the_evidence, ()) {
  steepwalk::testing::print_rapidcheck_configuration();
  static const steepwalk::model::HyqModel model;
  SafetyConfig config;
  config.recover_ticks = *inRange(1, 30);
  config.sensor_fault_ticks_to_latch = *inRange(1, 40);
  config.saturation_time_s = 0.005;
  config.slip_time_s = 0.003;
  config.contact_loss_time_s = 0.002;
  const Rates rate = *rates_gen();
  const std::vector<Step> steps = *rc::gen::container<std::vector<Step>>(*inRange(1, 1500), step_gen());

  const int R = config.recover_ticks;
  const double m = config.joint_limit_margin_rad;
  const double bound = config.max_roll_pitch_rad;
  SafetyMonitor monitor(config, model);
  std::optional<SafetyMonitor> fresh;  // constructed at a reset(): must decide as `monitor` does from then on

  // The oracle's own book-keeping (reset() restarts it).
  bool have_ref = false;
  double ref_s = 0.0;
  double clock_s = 0.0;
  int last_sensor_bad = kNever, last_joint_damp = kNever, last_joint_degr = kNever, last_ctrl = kNever;
  int bad_run = 0;
  bool no_ground_seen = false, latch_evidence = false, attitude_evidence = false;
  bool last_usable = false, last_attitude_beyond = false;
  // What the case exercised (RC_TAG: the distribution is printed, so coverage of each path is visible).
  bool saw_latch = false, saw_damping_exit = false, saw_degraded_exit = false, saw_refusal = false;
  bool saw_unlatch = false;
  Level previous = Level::kContinue;
  std::vector<int> usable_upto;  // usable frames in [0, t]
  // Last tick each fault bit was evidenced (sensor bits, degrading controller bits): the bit stays in faults until
  // its condition's way back (recover_ticks usable ticks) is complete.
  std::array<int, SW_NUM_FAULT_BITS> last_seen{};
  last_seen.fill(kNever);
  usable_upto.reserve(steps.size());

  for (int t = 0; t < static_cast<int>(steps.size()); ++t) {
    const Step& s = steps[static_cast<std::size_t>(t)];
    Frame f(model);
    clock_s += 1e-3;
    // ---- the frame ----
    // Attitude: well inside or well beyond the bound (0.05 rad away from it either way).
    bool attitude_beyond = false;
    if (s.attitude < 10000 - rate.attitude) {
      const double a = (s.attitude % 7 - 3) / 3.0 * (bound - 0.05);
      f.set_rpy(a, (s.attitude % 5 - 2) / 2.0 * (bound - 0.05), 0.1 * s.attitude);
    } else {
      attitude_beyond = true;
      const double a = (s.attitude % 2 == 0 ? 1.0 : -1.0) * (bound + 0.05);
      if (s.attitude % 4 < 2) {
        f.set_rpy(a, 0.0, 0.3);
      } else {
        f.set_rpy(0.1, a, -0.7);
      }
    }
    // Joint excursion (0.5, 1.5 or 2.5 margins, or just inside), away from the thresholds.
    double excursion = 0.0;
    if (s.joint >= 10000 - rate.joint) {
      const int j = s.joint % 12;
      const double amount =
          std::array<double, 4>{0.5 * m, 1.5 * m, 2.5 * m, -0.01}[static_cast<std::size_t>(s.joint / 12 % 4)];
      const auto leg = static_cast<steepwalk::model::Leg>(j / 3);
      const bool upper = s.joint % 2 == 0;
      const double limit = upper ? model.joint_upper(leg)[j % 3] : model.joint_lower(leg)[j % 3];
      f.q[static_cast<std::size_t>(j)] = limit + (upper ? amount : -amount);
      excursion = amount;
    }
    bool bad_value = false;
    double frame_time = clock_s;
    const int field = s.field % 7;
    const auto at = [&](int which, int i) -> double& {
      switch (which) {
        case 0:
          return f.q[static_cast<std::size_t>(i % 12)];
        case 1:
          return f.qd[static_cast<std::size_t>(i % 12)];
        case 2:
          return f.tau[static_cast<std::size_t>(i % 12)];
        case 3:
          return f.quat[static_cast<std::size_t>(i % 4)];
        case 4:
          return f.gyro[static_cast<std::size_t>(i % 3)];
        default:
          return f.acc[static_cast<std::size_t>(i % 3)];
      }
    };
    const bool sensor_fault = s.sensor >= 10000 - rate.sensor;
    const int kind = s.sensor % 25;  // 0-7 non-finite, 8-15 out of range, 16-18 stale, 19-21 backwards, else gap
    if (sensor_fault && kind < 8) {
      bad_value = true;
      const double v = s.field % 3 == 0 ? kNaN : (s.field % 3 == 1 ? kInf : -kInf);
      if (field == 6) {
        frame_time = v;
      } else {
        at(field, s.field / 7) = v;
      }
    } else if (sensor_fault && kind < 16) {
      bad_value = true;
      const double sign = s.field % 2 == 0 ? 1.0 : -1.0;
      switch (s.field % 6) {
        case 0: {
          const int j = s.field / 6 % 12;
          const auto leg = static_cast<steepwalk::model::Leg>(j / 3);
          f.q[static_cast<std::size_t>(j)] =
              sign > 0 ? model.joint_upper(leg)[j % 3] + 1.0 : model.joint_lower(leg)[j % 3] - 1.0;
          break;
        }
        case 1:
          f.qd[static_cast<std::size_t>(s.field / 6 % 12)] = sign * 25.0;
          break;
        case 2:
          f.tau[static_cast<std::size_t>(s.field / 6 % 12)] = sign * 400.0;
          break;
        case 3:
          f.quat = {1.01, 0.0, 0.0, 0.0};
          break;
        case 4:
          f.gyro[static_cast<std::size_t>(s.field / 6 % 3)] = sign * 40.0;
          break;
        default:
          f.acc[static_cast<std::size_t>(s.field / 6 % 3)] = sign * 200.0;
          break;
      }
    } else if (sensor_fault && kind < 19) {
      frame_time = have_ref ? ref_s : clock_s;
    } else if (sensor_fault && kind < 22) {
      frame_time = clock_s - 0.5;
    } else if (sensor_fault) {
      clock_s += 0.05;
      frame_time = clock_s;
    }
    f.time_s = frame_time;
    if (s.controller_on >= 10000 - rate.controller) f.controller_faults = s.controller;
    if (s.saturated >= 70) f.saturated[static_cast<std::size_t>(s.saturated % 12)] = true;
    for (int l = 0; l < 4; ++l) {
      f.expected_stance[static_cast<std::size_t>(l)] = ((s.stance_off >> l) & 1) == 0;
      f.contact_est[static_cast<std::size_t>(l)] = ((s.contact_off >> l) & 1) == 0;
    }
    f.slip[static_cast<std::size_t>(s.slip % 4)] = (s.slip % 5) * 0.03;
    f.no_ground = s.flags >= 10000 - rate.no_ground;
    f.estop = s.flags >= 10000 - rate.estop;

    // ---- the oracle's verdict on the frame ----
    bool time_fault = false;
    if (std::isfinite(frame_time)) {
      if (have_ref) {
        const double dt = frame_time - ref_s;
        time_fault = !(dt > 0.0) || dt > config.max_sensor_gap_s;
      }
      have_ref = true;
      ref_s = frame_time;
    }
    const bool usable = !bad_value && !time_fault;
    if (!usable) {
      last_sensor_bad = t;
      ++bad_run;
    } else {
      bad_run = 0;
      if (excursion > 2.0 * m) last_joint_damp = t;
      if (excursion > m) last_joint_degr = t;
      if (attitude_beyond) latch_evidence = attitude_evidence = true;
    }
    if ((f.controller_faults & kDegradingControllerFaults) != 0) last_ctrl = t;
    const std::uint32_t seen = (bad_value && kind < 8 ? SW_FAULT_SENSOR_NONFINITE : 0u) |
                               (bad_value && kind >= 8 ? SW_FAULT_SENSOR_RANGE : 0u) |
                               (time_fault ? SW_FAULT_SENSOR_TIME : 0u) |
                               (f.controller_faults & kDegradingControllerFaults);
    for (int k = 0; k < SW_NUM_FAULT_BITS; ++k) {
      if ((seen >> k) & 1u) last_seen[static_cast<std::size_t>(k)] = t;
    }
    if (f.no_ground) no_ground_seen = true;
    if (f.estop) latch_evidence = true;
    if (bad_run >= config.sensor_fault_ticks_to_latch) latch_evidence = true;

    // ---- the monitor ----
    const SafetyDecision d = monitor.check(f.input());
    RC_ASSERT(d.sensors_usable == usable);
    RC_ASSERT((d.faults >> SW_NUM_FAULT_BITS) == 0u);
    RC_ASSERT(monitor.level() == d.level);
    RC_ASSERT(((d.faults & SW_FAULT_DAMPING) != 0) == (level_of(d.level) >= level_of(Level::kDamping)));
    RC_ASSERT(((d.faults & SW_FAULT_LATCHED) != 0) == (d.level == Level::kSafeStop));
    RC_ASSERT(monitor.latched() == (d.level == Level::kSafeStop));
    if (!usable) RC_ASSERT(level_of(d.level) >= level_of(Level::kDamping));
    if (latch_evidence) RC_ASSERT(d.level == Level::kSafeStop);
    if (usable && excursion > 2.0 * m) RC_ASSERT(level_of(d.level) >= level_of(Level::kDamping));
    if (usable && excursion > m) RC_ASSERT(level_of(d.level) >= level_of(Level::kDegraded));
    if (level_of(d.level) < level_of(Level::kDamping)) {
      RC_ASSERT(t - last_sensor_bad >= R);
      RC_ASSERT(t - last_joint_damp >= R);
    }
    usable_upto.push_back((usable_upto.empty() ? 0 : usable_upto.back()) + (usable ? 1 : 0));
    // Usable frames in (since, t]: the ways back count only those (no evidence since the last reset: no bound).
    const auto usable_after = [&](int since) {
      if (since < 0) return std::numeric_limits<int>::max();
      return usable_upto.back() - usable_upto[static_cast<std::size_t>(since)];
    };
    if (level_of(d.level) < level_of(Level::kDamping)) RC_ASSERT(usable_after(last_joint_damp) >= R);
    for (int k = 0; k < SW_NUM_FAULT_BITS; ++k) {
      if (usable_after(last_seen[static_cast<std::size_t>(k)]) < R) RC_ASSERT(((d.faults >> k) & 1u) == 1u);
    }
    if (d.level == Level::kContinue) {
      RC_ASSERT(t - last_sensor_bad >= R);
      RC_ASSERT(t - last_joint_degr >= R);
      RC_ASSERT(t - last_ctrl >= R);
      RC_ASSERT(usable_after(last_joint_degr) >= R);
      RC_ASSERT(usable_after(last_ctrl) >= R);
      RC_ASSERT(!no_ground_seen);
    }
    if (d.level == Level::kSafeStop) saw_latch = true;
    if (previous == Level::kDamping && level_of(d.level) < level_of(Level::kDamping)) saw_damping_exit = true;
    if (previous == Level::kDegraded && d.level == Level::kContinue) saw_degraded_exit = true;
    previous = d.level;
    if (fresh) {
      const SafetyDecision e = fresh->check(f.input());
      RC_ASSERT(e.level == d.level);
      RC_ASSERT(e.faults == d.faults);
      RC_ASSERT(e.sensors_usable == d.sensors_usable);
    }
    last_usable = usable;
    if (usable) last_attitude_beyond = attitude_beyond;

    // ---- clear() and reset() ----
    if (s.action >= 10000 - rate.clear - rate.reset && s.action < 10000 - rate.reset) {
      const bool was_latched = monitor.latched();
      const Level before = monitor.level();
      const bool ok = monitor.clear();
      if (fresh) RC_ASSERT(fresh->clear() == ok);
      if (!was_latched) RC_ASSERT(ok);
      if (last_usable && last_attitude_beyond) RC_ASSERT(!ok);
      if (!last_usable && attitude_evidence) RC_ASSERT(!ok);
      if (!ok) {
        saw_refusal = true;
        RC_ASSERT(monitor.level() == before);
        RC_ASSERT(monitor.latched());
      } else {
        saw_unlatch = saw_unlatch || was_latched;
        RC_ASSERT(!monitor.latched());
        latch_evidence = attitude_evidence = false;
        no_ground_seen = false;
        last_ctrl = kNever;
        for (int k = 0; k < SW_NUM_FAULT_BITS; ++k) {
          if (((kDegradingControllerFaults >> k) & 1u) != 0) last_seen[static_cast<std::size_t>(k)] = kNever;
        }
      }
    } else if (s.action >= 10000 - rate.reset) {
      monitor.reset();
      fresh.emplace(config, model);
      RC_ASSERT(monitor.level() == Level::kContinue);
      have_ref = false;
      last_sensor_bad = last_joint_damp = last_joint_degr = last_ctrl = kNever;
      last_seen.fill(kNever);
      bad_run = 0;
      no_ground_seen = latch_evidence = attitude_evidence = false;
      last_usable = last_attitude_beyond = false;
    }
    previous = monitor.level();
  }
  RC_TAG(saw_latch ? "latched" : "never latched", saw_unlatch ? "unlatched" : "-", saw_refusal ? "refused" : "-",
         saw_damping_exit ? "left damping" : "-", saw_degraded_exit ? "left degraded" : "-");
  const SafetyCounters& c = monitor.counters();
  RC_ASSERT(c.ticks == steps.size());
  std::uint64_t sum = 0;
  for (const std::uint64_t n : c.level_ticks) sum += n;
  RC_ASSERT(sum == c.ticks);
}
