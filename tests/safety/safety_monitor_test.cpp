// Safety monitor by injection: each row of the policy table (docs/safety.md) raises its bit and level, its way back
// works and the counters count; NaN in every field; severity ordering; clear() refusal; reset().
#define BOOST_TEST_MODULE safety_monitor
#include <boost/test/unit_test.hpp>

#include "safety_test_support.hpp"

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace {

using namespace steepwalk::safety;
using steepwalk::safety::test::deg;
using steepwalk::safety::test::Frame;
using steepwalk::safety::test::has;
using steepwalk::safety::test::Rig;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
const SafetyConfig kDefaults{};
const int kRecover = kDefaults.recover_ticks;

// A pointer to one double of a frame, by field name and index, so that every field can be poisoned in turn.
struct Field {
  std::string name;
  double* (*at)(Frame&, int);
  int size;
};
std::vector<Field> sensor_fields() {
  return {
      {"time_s", [](Frame& f, int) { return &f.time_s; }, 1},
      {"q", [](Frame& f, int i) { return &f.q[static_cast<std::size_t>(i)]; }, kNumJoints},
      {"qd", [](Frame& f, int i) { return &f.qd[static_cast<std::size_t>(i)]; }, kNumJoints},
      {"tau", [](Frame& f, int i) { return &f.tau[static_cast<std::size_t>(i)]; }, kNumJoints},
      {"quat", [](Frame& f, int i) { return &f.quat[static_cast<std::size_t>(i)]; }, 4},
      {"gyro", [](Frame& f, int i) { return &f.gyro[static_cast<std::size_t>(i)]; }, 3},
      {"acc", [](Frame& f, int i) { return &f.acc[static_cast<std::size_t>(i)]; }, 3},
  };
}

// One poisoned frame, then good frames: damping at once with the frame unusable, back to continue after exactly
// recover_ticks usable frames (rig.last is the poisoned frame's decision).
void check_sensor_episode(Rig& rig, std::uint32_t bit, const std::string& what) {
  BOOST_TEST_CONTEXT(what) {
    const SafetyDecision d = rig.last;
    BOOST_TEST(!d.sensors_usable);
    BOOST_TEST((d.level == Level::kDamping));
    BOOST_TEST(has(d, bit | SW_FAULT_DAMPING));
    BOOST_TEST(!has(d, SW_FAULT_LATCHED));
    const SafetyDecision almost = rig.run(kRecover - 1);
    BOOST_TEST(almost.sensors_usable);
    BOOST_TEST((almost.level == Level::kDamping));
    BOOST_TEST(has(almost, bit));
    const SafetyDecision back = rig.tick();
    BOOST_TEST((back.level == Level::kContinue));
    BOOST_TEST(back.faults == 0u);
  }
}

}  // namespace

BOOST_AUTO_TEST_CASE(bit_values_are_the_abi_header) {
  BOOST_TEST(kSensorFaults == (SW_FAULT_SENSOR_NONFINITE | SW_FAULT_SENSOR_RANGE | SW_FAULT_SENSOR_TIME));
  BOOST_TEST(kNumFaultBits == SW_NUM_FAULT_BITS);
  BOOST_TEST((kDegradingControllerFaults & kSensorFaults) == 0u);
  BOOST_TEST((kDegradingControllerFaults & (SW_FAULT_DAMPING | SW_FAULT_LATCHED | SW_FAULT_ESTOP)) == 0u);
  BOOST_TEST(std::string(level_name(Level::kContinue)) == "continue");
  BOOST_TEST(std::string(level_name(Level::kDegraded)) == "degraded");
  BOOST_TEST(std::string(level_name(Level::kDamping)) == "damping");
  BOOST_TEST(std::string(level_name(Level::kSafeStop)) == "safe_stop");
  BOOST_TEST(std::string(level_name(static_cast<Level>(7))) == "unknown");
  BOOST_TEST((max_level(Level::kDegraded, Level::kSafeStop) == Level::kSafeStop));
}

BOOST_AUTO_TEST_CASE(nominal_standing_continues) {
  Rig rig;
  BOOST_TEST((rig.monitor.level() == Level::kContinue));
  const SafetyDecision d = rig.run(2000);
  BOOST_TEST((d.level == Level::kContinue));
  BOOST_TEST(d.faults == 0u);
  BOOST_TEST(d.sensors_usable);
  BOOST_TEST(rig.monitor.counters().ticks == 2000u);
  BOOST_TEST(rig.monitor.counters().level_ticks[0] == 2000u);
  BOOST_TEST(rig.monitor.counters().unusable_frames == 0u);
}

BOOST_AUTO_TEST_CASE(non_finite_in_every_sensor_field) {
  for (const Field& field : sensor_fields()) {
    for (int i = 0; i < field.size; ++i) {
      for (const double bad : {kNaN, kInf, -kInf}) {
        Rig rig;
        rig.run(10);
        double* p = field.at(rig.frame, i);
        const double saved = *p;
        if (field.name == "time_s") {
          rig.frame.time_s += steepwalk::safety::test::kTick_s;
          *p = bad;
          rig.check_same_time();
          *p = saved + steepwalk::safety::test::kTick_s;  // the clock goes on
        } else {
          *p = bad;
          rig.tick();
          *p = saved;
        }
        check_sensor_episode(rig, SW_FAULT_SENSOR_NONFINITE,
                             field.name + "[" + std::to_string(i) + "] = " + std::to_string(bad));
        BOOST_TEST(rig.fault_ticks(SW_FAULT_SENSOR_NONFINITE) == static_cast<std::uint64_t>(kRecover));
        BOOST_TEST(rig.monitor.counters().unusable_frames == 1u);
        BOOST_TEST(rig.monitor.counters().level_entries[static_cast<std::size_t>(Level::kDamping)] == 1u);
        BOOST_TEST(rig.monitor.counters().level_entries[static_cast<std::size_t>(Level::kContinue)] == 1u);
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(missing_sensor_arrays_are_non_finite) {
  for (int which = 0; which < 6; ++which) {
    Rig rig;
    rig.run(3);
    rig.frame.time_s += steepwalk::safety::test::kTick_s;
    SafetyInput in = rig.frame.input();
    const double** ptrs[] = {&in.q, &in.qd, &in.tau, &in.quat_wxyz, &in.gyro_B, &in.acc_B};
    *ptrs[which] = nullptr;
    rig.last = rig.monitor.check(in);
    check_sensor_episode(rig, SW_FAULT_SENSOR_NONFINITE, "null pointer " + std::to_string(which));
  }
}

BOOST_AUTO_TEST_CASE(non_finite_in_estimator_and_gait_fields) {
  // Slip speed NaN on a stance foot in contact: no evidence of grip, so it counts as slipping (not a sensor fault).
  Rig rig;
  rig.frame.slip[2] = kNaN;
  SafetyDecision d = rig.tick();
  BOOST_TEST(d.sensors_usable);
  BOOST_TEST((d.level == Level::kContinue));
  d = rig.run(static_cast<int>(std::lround(kDefaults.slip_time_s / steepwalk::safety::test::kTick_s)));
  BOOST_TEST((d.level == Level::kDegraded));
  BOOST_TEST(has(d, SW_FAULT_FOOT_SLIP));
  // A NaN slip speed on a swing leg is not looked at.
  Rig swing;
  swing.frame.expected_stance[1] = false;
  swing.frame.contact_est[1] = false;
  swing.frame.slip[1] = kNaN;
  BOOST_TEST((swing.run(1000).level == Level::kContinue));
}

BOOST_AUTO_TEST_CASE(out_of_range_sensors) {
  struct Case {
    std::string what;
    void (*poison)(Frame&);
  };
  const std::vector<Case> cases = {
      {"qd", [](Frame& f) { f.qd[4] = -20.5; }},
      {"tau", [](Frame& f) { f.tau[11] = 301.0; }},
      {"gyro", [](Frame& f) { f.gyro[1] = 30.5; }},
      {"acc", [](Frame& f) { f.acc[2] = -151.0; }},
      {"quat norm high",
       [](Frame& f) {
         f.quat = {1.0011, 0.0, 0.0, 0.0};
       }},
      {"quat norm low",
       [](Frame& f) {
         f.quat = {0.0, 0.0, 0.0, 0.0};
       }},
      {"q far beyond the stops", [](Frame& f) { f.q[7] = 4.0; }},
  };
  for (const Case& c : cases) {
    Rig rig;
    rig.run(5);
    const Frame good = rig.frame;
    c.poison(rig.frame);
    rig.tick();
    const double t = rig.frame.time_s;
    rig.frame = good;
    rig.frame.time_s = t;
    check_sensor_episode(rig, SW_FAULT_SENSOR_RANGE, c.what);
    BOOST_TEST(!has(rig.last, SW_FAULT_SENSOR_NONFINITE));
  }
  // Just inside every bound: nothing.
  Rig inside;
  inside.frame.qd[4] = -19.9;
  inside.frame.tau[11] = 299.0;
  inside.frame.gyro[1] = 29.9;
  inside.frame.acc[2] = -149.0;
  inside.frame.quat = {0.9995, 0.0, 0.0, 0.0};
  const SafetyDecision d = inside.run(100);
  BOOST_TEST((d.level == Level::kContinue));
  BOOST_TEST(d.faults == 0u);
}

BOOST_AUTO_TEST_CASE(sensor_time_faults) {
  using steepwalk::safety::test::kTick_s;
  struct Case {
    std::string what;
    double dt;
  };
  for (const Case& c : {Case{"stale", 0.0}, Case{"backwards", -0.5}, Case{"gap", 0.0101}}) {
    Rig rig;
    rig.run(5);
    rig.frame.time_s += c.dt;
    rig.check_same_time();
    check_sensor_episode(rig, SW_FAULT_SENSOR_TIME, c.what);
  }
  // A gap just below max_sensor_gap_s is fine, and so is any time on the very first frame.
  Rig rig;
  rig.frame.time_s = -1234.5;
  BOOST_TEST(rig.check_same_time().sensors_usable);
  rig.frame.time_s += 0.0099;
  BOOST_TEST(rig.check_same_time().sensors_usable);
  BOOST_TEST(rig.last.faults == 0u);
}

BOOST_AUTO_TEST_CASE(first_frame_after_reset_only_sets_the_reference_time) {
  Rig rig;
  rig.run(100);
  rig.monitor.reset();
  rig.frame.time_s -= 50.0;  // the host restarted its clock
  const SafetyDecision d = rig.check_same_time();
  BOOST_TEST(d.sensors_usable);
  BOOST_TEST(d.faults == 0u);
  BOOST_TEST(rig.tick().sensors_usable);
  // Stale on the second frame is a fault again.
  BOOST_TEST(!rig.check_same_time().sensors_usable);
}

BOOST_AUTO_TEST_CASE(sensor_faults_latch) {
  const int n = kDefaults.sensor_fault_ticks_to_latch;
  Rig rig;
  rig.run(5);
  rig.frame.gyro[0] = kNaN;
  SafetyDecision d = rig.run(n - 1);
  BOOST_TEST((d.level == Level::kDamping));
  BOOST_TEST(!rig.monitor.latched());
  d = rig.tick();
  BOOST_TEST((d.level == Level::kSafeStop));
  BOOST_TEST(has(d, SW_FAULT_SENSOR_NONFINITE | SW_FAULT_DAMPING | SW_FAULT_LATCHED));
  // Refused while the sensor is still bad, and nothing changes.
  const SafetyCounters before = rig.monitor.counters();
  BOOST_TEST(!rig.monitor.clear());
  BOOST_TEST(rig.monitor.latched());
  BOOST_TEST((rig.monitor.level() == Level::kSafeStop));
  BOOST_TEST(rig.monitor.counters().clears == before.clears);
  BOOST_TEST(rig.monitor.counters().clear_refusals == before.clear_refusals + 1);
  // Good frames do not end a latch by themselves.
  rig.frame.gyro[0] = 0.0;
  d = rig.run(2 * kRecover);
  BOOST_TEST((d.level == Level::kSafeStop));
  BOOST_TEST(d.sensors_usable);
  // With the last frame usable, clear() succeeds; the episode had recover_ticks good frames, so it is over too.
  BOOST_TEST(rig.monitor.clear());
  BOOST_TEST((rig.monitor.level() == Level::kContinue));
  BOOST_TEST((rig.tick().level == Level::kContinue));
  BOOST_TEST(rig.monitor.counters().clears == 1u);
}

BOOST_AUTO_TEST_CASE(cleared_sensor_latch_returns_to_damping_until_recovered) {
  Rig rig;
  rig.frame.tau[0] = kNaN;
  rig.run(kDefaults.sensor_fault_ticks_to_latch);
  BOOST_TEST(rig.monitor.latched());
  rig.frame.tau[0] = 0.0;
  rig.run(10);
  BOOST_TEST(rig.monitor.clear());
  BOOST_TEST((rig.monitor.level() == Level::kDamping));
  BOOST_TEST((rig.run(kRecover - 11).level == Level::kDamping));
  BOOST_TEST((rig.tick().level == Level::kContinue));
}

BOOST_AUTO_TEST_CASE(intermittent_sensor_faults_latch_within_one_episode) {
  // Bad every other frame never gives recover_ticks good frames in a row: the episode's bad frames add up.
  const int n = kDefaults.sensor_fault_ticks_to_latch;
  Rig rig;
  for (int i = 0; i < n - 1; ++i) {
    rig.frame.acc[0] = kNaN;
    rig.tick();
    rig.frame.acc[0] = 0.0;
    BOOST_TEST_REQUIRE((rig.tick().level == Level::kDamping));
  }
  rig.frame.acc[0] = kNaN;
  BOOST_TEST((rig.tick().level == Level::kSafeStop));
  // But bad frames in separate episodes do not.
  Rig separate;
  for (int i = 0; i < 3 * n; ++i) {
    separate.frame.acc[0] = kNaN;
    separate.tick();
    separate.frame.acc[0] = 0.0;
    BOOST_TEST_REQUIRE((separate.run(kRecover).level == Level::kContinue));
  }
}

BOOST_AUTO_TEST_CASE(attitude_latches_until_cleared_within_bound) {
  for (const bool roll : {true, false}) {
    for (const double sign : {1.0, -1.0}) {
      BOOST_TEST_CONTEXT((roll ? "roll " : "pitch ") << sign) {
        Rig rig;
        const auto tilt = [&](double a) { rig.frame.set_rpy(roll ? a : 0.0, roll ? 0.0 : a, deg(60)); };
        tilt(sign * deg(29.5));
        BOOST_TEST((rig.run(100).level == Level::kContinue));
        tilt(sign * deg(30.5));
        SafetyDecision d = rig.tick();
        BOOST_TEST((d.level == Level::kSafeStop));
        BOOST_TEST(has(d, SW_FAULT_ATTITUDE | SW_FAULT_LATCHED | SW_FAULT_DAMPING));
        BOOST_TEST(d.sensors_usable);
        BOOST_TEST(!rig.monitor.clear());
        BOOST_TEST((rig.monitor.level() == Level::kSafeStop));
        tilt(0.0);
        d = rig.run(2 * kRecover);
        BOOST_TEST((d.level == Level::kSafeStop));  // latched: no way back by itself
        BOOST_TEST(rig.monitor.clear());
        d = rig.tick();
        BOOST_TEST((d.level == Level::kContinue));
        BOOST_TEST(d.faults == 0u);
        BOOST_TEST(rig.fault_ticks(SW_FAULT_ATTITUDE) == static_cast<std::uint64_t>(2 * kRecover + 1));
        BOOST_TEST(rig.monitor.counters().level_entries[static_cast<std::size_t>(Level::kSafeStop)] == 1u);
      }
    }
  }
  // Yaw alone is no fault, and neither is a large heading with small roll and pitch.
  Rig yaw;
  yaw.frame.set_rpy(deg(10), deg(-10), deg(170));
  BOOST_TEST((yaw.run(100).level == Level::kContinue));
}

BOOST_AUTO_TEST_CASE(attitude_clear_refused_while_the_frame_is_unusable) {
  Rig rig;
  rig.frame.set_rpy(deg(40), 0.0, 0.0);
  rig.tick();
  rig.frame.set_rpy(0.0, 0.0, 0.0);
  rig.frame.quat[0] = kNaN;  // attitude unknown
  rig.tick();
  BOOST_TEST(!rig.monitor.clear());
  rig.frame.set_rpy(0.0, 0.0, 0.0);
  rig.tick();
  BOOST_TEST(rig.monitor.clear());
  BOOST_TEST((rig.monitor.level() == Level::kDamping));  // the sensor episode still has to recover
}

BOOST_AUTO_TEST_CASE(joint_limits) {
  const double m = kDefaults.joint_limit_margin_rad;
  for (int j = 0; j < kNumJoints; ++j) {
    for (const bool upper : {true, false}) {
      BOOST_TEST_CONTEXT("joint " << j << (upper ? " upper" : " lower")) {
        Rig rig;
        const auto leg = static_cast<steepwalk::model::Leg>(j / 3);
        const double limit = upper ? rig.model.joint_upper(leg)[j % 3] : rig.model.joint_lower(leg)[j % 3];
        const double out = upper ? 1.0 : -1.0;
        double& q = rig.frame.q[static_cast<std::size_t>(j)];
        q = limit + out * 0.9 * m;
        BOOST_TEST((rig.run(100).level == Level::kContinue));
        q = limit + out * 1.1 * m;
        SafetyDecision d = rig.tick();
        BOOST_TEST((d.level == Level::kDegraded));
        BOOST_TEST(has(d, SW_FAULT_JOINT_LIMIT));
        BOOST_TEST(d.sensors_usable);
        q = limit + out * 2.1 * m;
        d = rig.tick();
        BOOST_TEST((d.level == Level::kDamping));
        BOOST_TEST(has(d, SW_FAULT_JOINT_LIMIT | SW_FAULT_DAMPING));
        // Back inside the margin but beyond the limit: no way back yet.
        q = limit + out * 0.5 * m;
        BOOST_TEST((rig.run(2 * kRecover).level == Level::kDamping));
        q = limit - out * 0.01;
        BOOST_TEST((rig.run(kRecover - 1).level == Level::kDamping));
        d = rig.tick();
        BOOST_TEST((d.level == Level::kContinue));
        BOOST_TEST(d.faults == 0u);
        BOOST_TEST(rig.fault_ticks(SW_FAULT_JOINT_LIMIT) == static_cast<std::uint64_t>(3 * kRecover + 1));
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(sustained_torque_saturation) {
  const int n = static_cast<int>(std::lround(kDefaults.saturation_time_s / steepwalk::safety::test::kTick_s));
  Rig rig;
  rig.frame.saturated[5] = true;
  rig.frame.controller_faults = SW_FAULT_TORQUE_CLAMPED;
  SafetyDecision d = rig.run(n);  // the first saturated tick starts the timer at 0
  BOOST_TEST((d.level == Level::kContinue));
  BOOST_TEST(d.faults == SW_FAULT_TORQUE_CLAMPED);  // informational, passed through
  d = rig.tick();
  BOOST_TEST((d.level == Level::kDegraded));
  BOOST_TEST(has(d, SW_FAULT_TORQUE_SATURATION));
  rig.frame.saturated[5] = false;
  rig.frame.controller_faults = 0;
  BOOST_TEST((rig.run(kRecover - 1).level == Level::kDegraded));
  BOOST_TEST((rig.tick().level == Level::kContinue));
  BOOST_TEST(rig.fault_ticks(SW_FAULT_TORQUE_SATURATION) == static_cast<std::uint64_t>(kRecover));
  // Saturation that lets go for one tick restarts the timer; different joints do not add up.
  Rig brief;
  for (int k = 0; k < 10; ++k) {
    brief.frame.saturated[static_cast<std::size_t>(k % 12)] = true;
    brief.run(n - 10);
    brief.frame.saturated[static_cast<std::size_t>(k % 12)] = false;
    BOOST_TEST_REQUIRE((brief.tick().level == Level::kContinue));
  }
}

BOOST_AUTO_TEST_CASE(controller_faults_degrade) {
  for (const std::uint32_t bit : {SW_FAULT_QP, SW_FAULT_WRENCH_RESIDUAL, SW_FAULT_HALT, SW_FAULT_NO_STANCE}) {
    BOOST_TEST_CONTEXT("bit " << bit) {
      Rig rig;
      rig.frame.controller_faults = bit;
      SafetyDecision d = rig.tick();
      BOOST_TEST((d.level == Level::kDegraded));
      BOOST_TEST(d.faults == bit);
      rig.frame.controller_faults = 0;
      d = rig.run(kRecover - 1);
      BOOST_TEST((d.level == Level::kDegraded));
      BOOST_TEST(d.faults == bit);  // the bit is held while the condition recovers
      d = rig.tick();
      BOOST_TEST((d.level == Level::kContinue));
      BOOST_TEST(d.faults == 0u);
      // A fault during recovery restarts it.
      rig.frame.controller_faults = bit;
      rig.tick();
      rig.frame.controller_faults = 0;
      rig.run(kRecover / 2);
      rig.frame.controller_faults = bit;
      rig.tick();
      rig.frame.controller_faults = 0;
      BOOST_TEST((rig.run(kRecover - 1).level == Level::kDegraded));
      BOOST_TEST((rig.tick().level == Level::kContinue));
    }
  }
  // Informational bits pass through for their tick only.
  Rig info;
  info.frame.controller_faults = SW_FAULT_REFERENCE | SW_FAULT_TORQUE_CLAMPED;
  SafetyDecision i = info.run(2000);
  BOOST_TEST((i.level == Level::kContinue));
  BOOST_TEST(i.faults == (SW_FAULT_REFERENCE | SW_FAULT_TORQUE_CLAMPED));
  info.frame.controller_faults = 0;
  BOOST_TEST(info.tick().faults == 0u);
  // Bits that are not the controller's to set are ignored.
  Rig rig;
  rig.frame.controller_faults = kSensorFaults | SW_FAULT_LATCHED | SW_FAULT_DAMPING | SW_FAULT_ATTITUDE |
                                SW_FAULT_ESTOP | SW_FAULT_NO_GROUND | (1u << 25);
  const SafetyDecision d = rig.run(10);
  BOOST_TEST((d.level == Level::kContinue));
  BOOST_TEST(d.faults == 0u);
  BOOST_TEST(d.sensors_usable);
}

BOOST_AUTO_TEST_CASE(controller_faults_raise_on_unusable_frames_but_recover_only_on_usable_ones) {
  Rig rig;
  rig.frame.controller_faults = SW_FAULT_QP;
  rig.tick();
  rig.frame.controller_faults = 0;
  rig.frame.q[0] = kNaN;
  rig.run(kDefaults.sensor_fault_ticks_to_latch / 2);  // damping, not yet latched
  rig.frame.q[0] = rig.model.parameters().default_pose[0];
  // recover_ticks - 1 usable ticks: neither the sensor episode nor the controller's way back is complete.
  rig.run(kRecover - 1);
  BOOST_TEST(has(rig.last, SW_FAULT_QP | SW_FAULT_SENSOR_NONFINITE));
  BOOST_TEST((rig.last.level == Level::kDamping));
  BOOST_TEST((rig.tick().level == Level::kContinue));
}

BOOST_AUTO_TEST_CASE(foot_slip) {
  const int n = static_cast<int>(std::lround(kDefaults.slip_time_s / steepwalk::safety::test::kTick_s));
  Rig rig;
  rig.frame.slip[3] = 0.06;
  BOOST_TEST((rig.run(n).level == Level::kContinue));
  SafetyDecision d = rig.tick();
  BOOST_TEST((d.level == Level::kDegraded));
  BOOST_TEST(d.faults == SW_FAULT_FOOT_SLIP);
  rig.frame.slip[3] = 0.04;  // below the threshold is no slip
  BOOST_TEST((rig.run(kRecover - 1).level == Level::kDegraded));
  BOOST_TEST((rig.tick().level == Level::kContinue));
  BOOST_TEST(rig.fault_ticks(SW_FAULT_FOOT_SLIP) == static_cast<std::uint64_t>(kRecover));
  // Not an expected-stance foot in contact: not slip.
  Rig swing;
  swing.frame.slip = {1.0, 1.0, 1.0, 1.0};
  swing.frame.expected_stance = {false, true, true, true};  // a swing leg
  swing.frame.contact_est = {true, false, false, false};    // the others are contact loss, not slip
  const SafetyDecision s = swing.run(2 * n);
  BOOST_TEST(!has(s, SW_FAULT_FOOT_SLIP));
  BOOST_TEST(has(s, SW_FAULT_CONTACT_LOSS));
}

BOOST_AUTO_TEST_CASE(unexpected_contact_loss) {
  const int n = static_cast<int>(std::lround(kDefaults.contact_loss_time_s / steepwalk::safety::test::kTick_s));
  Rig rig;
  rig.frame.contact_est[0] = false;
  BOOST_TEST((rig.run(n).level == Level::kContinue));  // debounced
  SafetyDecision d = rig.tick();
  BOOST_TEST((d.level == Level::kDegraded));
  BOOST_TEST(d.faults == SW_FAULT_CONTACT_LOSS);
  rig.frame.contact_est[0] = true;
  BOOST_TEST((rig.run(kRecover - 1).level == Level::kDegraded));
  BOOST_TEST((rig.tick().level == Level::kContinue));
  // A foot that bounces (out of contact shorter than the debounce time) is no fault.
  Rig bounce;
  for (int k = 0; k < 50; ++k) {
    bounce.frame.contact_est[1] = false;
    bounce.run(n - 1);
    bounce.frame.contact_est[1] = true;
    BOOST_TEST_REQUIRE((bounce.tick().level == Level::kContinue));
  }
  // A leg the gait unloads or swings may leave the ground.
  Rig swing;
  swing.frame.expected_stance[2] = false;
  swing.frame.contact_est[2] = false;
  BOOST_TEST((swing.run(1000).level == Level::kContinue));
}

BOOST_AUTO_TEST_CASE(no_ground_holds_until_cleared) {
  Rig rig;
  rig.frame.no_ground = true;
  rig.tick();
  rig.frame.no_ground = false;
  const SafetyDecision d = rig.run(5000);
  BOOST_TEST((d.level == Level::kDegraded));
  BOOST_TEST(d.faults == SW_FAULT_NO_GROUND);
  BOOST_TEST(rig.monitor.clear());
  BOOST_TEST((rig.monitor.level() == Level::kContinue));
  BOOST_TEST((rig.tick().level == Level::kContinue));
  BOOST_TEST(rig.fault_ticks(SW_FAULT_NO_GROUND) == 5001u);
}

BOOST_AUTO_TEST_CASE(estop_latches_until_cleared) {
  Rig rig;
  rig.run(10);
  rig.frame.estop = true;
  SafetyDecision d = rig.tick();
  BOOST_TEST((d.level == Level::kSafeStop));
  BOOST_TEST(d.faults == (SW_FAULT_ESTOP | SW_FAULT_LATCHED | SW_FAULT_DAMPING));
  BOOST_TEST(d.sensors_usable);
  rig.frame.estop = false;  // the ABI's latch is what sw_clear_faults clears; the monitor latches on its own
  BOOST_TEST((rig.run(3 * kRecover).level == Level::kSafeStop));
  BOOST_TEST(rig.monitor.clear());
  BOOST_TEST((rig.tick().level == Level::kContinue));
  // An estop still asserted by the caller latches again on the next tick.
  rig.frame.estop = true;
  rig.tick();
  BOOST_TEST(rig.monitor.clear());
  BOOST_TEST((rig.tick().level == Level::kSafeStop));
  BOOST_TEST(rig.monitor.counters().level_entries[static_cast<std::size_t>(Level::kSafeStop)] == 3u);
  BOOST_TEST(rig.monitor.counters().clears == 2u);
}

BOOST_AUTO_TEST_CASE(the_most_severe_condition_wins_and_none_is_masked) {
  Rig rig;
  // Degraded conditions first.
  rig.frame.controller_faults = SW_FAULT_QP;
  rig.frame.no_ground = true;
  rig.frame.slip[0] = 0.5;
  rig.run(200);
  BOOST_TEST((rig.last.level == Level::kDegraded));
  // A damping condition on top.
  rig.frame.q[2] = rig.model.joint_upper(steepwalk::model::Leg::kLF)[2] + 0.2;
  SafetyDecision d = rig.tick();
  BOOST_TEST((d.level == Level::kDamping));
  BOOST_TEST(has(d, SW_FAULT_QP | SW_FAULT_NO_GROUND | SW_FAULT_FOOT_SLIP | SW_FAULT_JOINT_LIMIT | SW_FAULT_DAMPING));
  // A latched one on top of both.
  rig.frame.set_rpy(0.0, deg(35), 0.0);
  d = rig.tick();
  BOOST_TEST((d.level == Level::kSafeStop));
  BOOST_TEST(has(d, SW_FAULT_QP | SW_FAULT_NO_GROUND | SW_FAULT_FOOT_SLIP | SW_FAULT_JOINT_LIMIT | SW_FAULT_DAMPING |
                        SW_FAULT_ATTITUDE | SW_FAULT_LATCHED));
  // The lesser conditions recover; the latch stays.
  const double t = rig.frame.time_s;
  rig.frame = Frame(rig.model);
  rig.frame.time_s = t;
  d = rig.run(2 * kRecover);
  BOOST_TEST((d.level == Level::kSafeStop));
  BOOST_TEST(!has(d, SW_FAULT_QP));
  BOOST_TEST(!has(d, SW_FAULT_JOINT_LIMIT));
  BOOST_TEST(has(d, SW_FAULT_NO_GROUND | SW_FAULT_ATTITUDE | SW_FAULT_LATCHED));
  // A fresh degraded fault while latched does not lower the level.
  rig.frame.controller_faults = SW_FAULT_HALT;
  BOOST_TEST((rig.tick().level == Level::kSafeStop));
  rig.frame.controller_faults = 0;
  // Clearing drops the latch, no-ground and the controller's verdicts.
  BOOST_TEST(rig.monitor.clear());
  d = rig.tick();
  BOOST_TEST((d.level == Level::kContinue));
  BOOST_TEST(d.faults == 0u);
}

BOOST_AUTO_TEST_CASE(clear_keeps_conditions_with_their_own_way_back) {
  Rig rig;
  rig.frame.estop = true;
  rig.tick();
  rig.frame.estop = false;
  rig.frame.contact_est[3] = false;
  rig.run(100);
  BOOST_TEST(rig.monitor.clear());
  BOOST_TEST((rig.monitor.level() == Level::kDegraded));
  BOOST_TEST(has(rig.tick(), SW_FAULT_CONTACT_LOSS));
  BOOST_TEST(!rig.monitor.latched());
  // clear() with nothing latched is harmless.
  Rig idle;
  idle.run(3);
  BOOST_TEST(idle.monitor.clear());
  BOOST_TEST((idle.tick().level == Level::kContinue));
}

BOOST_AUTO_TEST_CASE(reset_is_as_new_but_keeps_counters) {
  Rig rig;
  rig.frame.estop = true;
  rig.frame.no_ground = true;
  rig.frame.slip[1] = 1.0;
  rig.frame.saturated[0] = true;
  rig.run(1000);
  BOOST_TEST((rig.last.level == Level::kSafeStop));
  const std::uint64_t ticks = rig.monitor.counters().ticks;
  rig.monitor.reset();
  BOOST_TEST((rig.monitor.level() == Level::kContinue));
  BOOST_TEST(!rig.monitor.latched());
  BOOST_TEST(rig.monitor.counters().ticks == ticks);
  BOOST_TEST(rig.monitor.counters().resets == 1u);
  rig.frame = Frame(rig.model);
  rig.frame.time_s = 5.0;
  const SafetyDecision d = rig.run(10);
  BOOST_TEST((d.level == Level::kContinue));
  BOOST_TEST(d.faults == 0u);
}

BOOST_AUTO_TEST_CASE(counters_add_up) {
  Rig rig;
  rig.frame.controller_faults = SW_FAULT_WRENCH_RESIDUAL;
  rig.run(3);
  rig.frame.controller_faults = 0;
  rig.frame.qd[0] = kNaN;
  rig.run(7);
  rig.frame.qd[0] = 0.0;
  rig.run(kRecover + 20);
  const SafetyCounters& c = rig.monitor.counters();
  std::uint64_t sum = 0;
  for (const std::uint64_t t : c.level_ticks) sum += t;
  BOOST_TEST(sum == c.ticks);
  BOOST_TEST(c.ticks == static_cast<std::uint64_t>(10 + kRecover + 20));
  BOOST_TEST(c.unusable_frames == 7u);
  BOOST_TEST(rig.fault_ticks(SW_FAULT_SENSOR_NONFINITE) == static_cast<std::uint64_t>(7 + kRecover - 1));
  BOOST_TEST(rig.fault_ticks(SW_FAULT_DAMPING) == static_cast<std::uint64_t>(7 + kRecover - 1));
  // The wrench-residual condition's way back needs usable ticks: 3 + 7 (held) + recover_ticks - 1 (recovering).
  BOOST_TEST(rig.fault_ticks(SW_FAULT_WRENCH_RESIDUAL) == static_cast<std::uint64_t>(3 + 7 + kRecover - 1));
  BOOST_TEST(c.level_entries[static_cast<std::size_t>(Level::kDegraded)] == 1u);
  BOOST_TEST(c.level_entries[static_cast<std::size_t>(Level::kDamping)] == 1u);
  BOOST_TEST(c.level_entries[static_cast<std::size_t>(Level::kContinue)] == 1u);
  BOOST_TEST(c.level_ticks[static_cast<std::size_t>(Level::kDamping)] == static_cast<std::uint64_t>(7 + kRecover - 1));
}
