// Contact detection: hysteresis (contact_on_N > contact_off_N) and debounce (contact_debounce_ticks) on the normal
// force, by a scripted force sequence and by random sequences against a reference state machine; and the
// configuration checks (every key out of range is rejected with a message naming key and value).
#define BOOST_TEST_MODULE estimation_contact
#define BOOST_TEST_DYN_LINK
#include <boost/test/unit_test.hpp>

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "estimation_test_support.hpp"
#include "property.hpp"

namespace se = steepwalk::estimation;
namespace st = steepwalk::estimation::test;
using se::Mat3;
using se::Vec3;
using steepwalk::model::HyqModel;

namespace {
const HyqModel& hyq() {
  static const HyqModel m;
  return m;
}

// A frame where LF carries normal force fn_N on a slope (normal tilted 30° about x) and the others the rest.
struct Slope {
  Vec3 n = steepwalk::model::rotation_about_axis(Vec3::UnitX(), 0.5236) * Vec3::UnitZ();
  std::array<Vec3, 4> normals() const {
    std::array<Vec3, 4> a;
    a.fill(n);
    return a;
  }
  se::SensorFrame frame(double t, double fn_N) const {
    auto f = st::standing_forces(hyq());
    // A tangential part that must not count: only n·f decides.
    const Vec3 tangent = n.cross(Vec3::UnitX()).normalized();
    f[0] = fn_N * n + 0.4 * fn_N * tangent;
    return st::static_frame(hyq(), t, hyq().parameters().default_pose, Mat3::Identity(), f);
  }
};
}  // namespace

BOOST_AUTO_TEST_CASE(scripted_hysteresis_and_debounce) {
  se::EstimatorConfig cfg;  // on 60 N, off 25 N, 3 ticks
  BOOST_TEST_REQUIRE(cfg.contact_debounce_ticks == 3);
  se::StateEstimator est(cfg, hyq());
  const Slope slope;
  est.reset(slope.frame(0.0, 200.0), slope.normals());
  BOOST_TEST(est.state().contact[0]);  // the robot starts standing

  const double on = cfg.contact_on_N;
  const double off = cfg.contact_off_N;
  const double mid = 0.5 * (on + off);
  // (normal force, expected contact after that tick)
  const std::vector<std::pair<double, bool>> script = {
      {200.0, true},     {mid, true},       {mid, true},        {off + 1.0, true},  // inside the band: no change
      {off - 1.0, true}, {off - 1.0, true}, {mid, true},         // two ticks below off, then back: no flip
      {off - 1.0, true}, {off - 1.0, true}, {off - 1.0, false},  // three ticks below off: flips on the third
      {0.0, false},      {mid, false},      {on - 1.0, false},   // released: the band keeps it off
      {on + 1.0, false}, {on + 1.0, false}, {mid, false},        // two ticks above on: no flip
      {on + 1.0, false}, {on + 1.0, false}, {on + 1.0, true},    // three: touchdown on the third
      {off + 0.5, true}, {-50.0, true},     {-50.0, true},      {-50.0, false}};  // pulling (negative) counts as below
  double t = 0.0;
  int flips = 0;
  bool prev = true;
  for (const auto& [fn, expected] : script) {
    t += 0.001;
    est.update(slope.frame(t, fn), slope.normals());
    BOOST_TEST(std::abs(est.state().normal_force_N[0] - fn) < 1e-6);
    BOOST_TEST(est.state().contact[0] == expected, "t = " << t << " fn = " << fn);
    for (int leg = 1; leg < 4; ++leg) BOOST_TEST(est.state().contact[static_cast<std::size_t>(leg)]);
    flips += expected != prev ? 1 : 0;
    prev = expected;
  }
  BOOST_TEST(est.counters().contact_flips == static_cast<std::uint64_t>(flips));
  BOOST_TEST(flips == 3);
}

// Random force sequences and random (valid) thresholds against a reference state machine written from the
// definition: flip after `debounce` consecutive ticks beyond the threshold opposite to the current state.
RC_BOOST_PROP(random_sequences_match_the_reference_machine, ()) {
  steepwalk::testing::print_rapidcheck_configuration();
  se::EstimatorConfig cfg;
  cfg.contact_off_N = st::gen_uniform(0.0, 100.0);
  cfg.contact_on_N = cfg.contact_off_N + st::gen_uniform(1.0, 100.0);
  cfg.contact_debounce_ticks = *rc::gen::inRange(1, 6);
  se::StateEstimator est(cfg, hyq());
  const Slope slope;
  est.reset(slope.frame(0.0, 300.0), slope.normals());
  const int n = *rc::gen::inRange(1, 200);
  bool ref = true;
  int run = 0;
  double t = 0.0;
  for (int k = 0; k < n; ++k) {
    // Mostly near the thresholds, where the logic matters.
    const double fn = *rc::gen::inRange(0, 2) == 0 ? st::gen_uniform(cfg.contact_off_N - 10.0, cfg.contact_on_N + 10.0)
                                                   : st::gen_uniform(-100.0, 400.0);
    const bool beyond = ref ? fn < cfg.contact_off_N : fn > cfg.contact_on_N;
    run = beyond ? run + 1 : 0;
    if (run >= cfg.contact_debounce_ticks) {
      ref = !ref;
      run = 0;
    }
    t += 0.001;
    est.update(slope.frame(t, fn), slope.normals());
    RC_ASSERT(est.state().contact[0] == ref);
  }
}

namespace {
// Expects construction with cfg to throw std::invalid_argument whose message names key and value.
void expect_rejected(const se::EstimatorConfig& cfg, const std::string& key, const std::string& value) {
  BOOST_CHECK_EXCEPTION(cfg.validate(), std::invalid_argument, [&](const std::invalid_argument& e) {
    const std::string msg = e.what();
    BOOST_TEST_MESSAGE(msg);
    return msg.find(key) != std::string::npos && msg.find(value) != std::string::npos;
  });
}
}  // namespace

BOOST_AUTO_TEST_CASE(configuration_is_validated) {
  BOOST_CHECK_NO_THROW(se::EstimatorConfig{}.validate());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<std::tuple<std::function<void(se::EstimatorConfig&)>, std::string, std::string>> cases = {
      {[](se::EstimatorConfig& c) { c.contact_on_N = 25.0; }, "contact_on_N", "25"},  // on == off
      {[](se::EstimatorConfig& c) { c.contact_on_N = 10.0; }, "contact_on_N", "10"},  // on < off
      {[&](se::EstimatorConfig& c) { c.contact_on_N = nan; }, "contact_on_N", "nan"},
      {[](se::EstimatorConfig& c) { c.contact_off_N = -1.0; }, "contact_off_N", "-1"},
      {[](se::EstimatorConfig& c) { c.contact_debounce_ticks = 0; }, "contact_debounce_ticks", "0"},
      {[](se::EstimatorConfig& c) { c.sigma_min_m = 0.0; }, "sigma_min_m", "0"},
      {[](se::EstimatorConfig& c) { c.velocity_blend = 1.5; }, "velocity_blend", "1.5"},
      {[](se::EstimatorConfig& c) { c.velocity_blend = 0.0; }, "velocity_blend", "0"},
      {[](se::EstimatorConfig& c) { c.position_blend = -0.1; }, "position_blend", "-0.1"},
      {[](se::EstimatorConfig& c) { c.slip_filter_blend = 2.0; }, "slip_filter_blend", "2"},
      {[](se::EstimatorConfig& c) { c.nominal_dt_s = 0.0; }, "nominal_dt_s", "0"},
      {[](se::EstimatorConfig& c) { c.max_dt_s = 1e-4; }, "max_dt_s", "1e-04"},
      {[](se::EstimatorConfig& c) { c.quat_norm_tolerance = 1.0; }, "quat_norm_tolerance", "1"},
      {[](se::EstimatorConfig& c) { c.max_specific_force_mps2 = -5.0; }, "max_specific_force_mps2", "-5"},
      {[](se::EstimatorConfig& c) { c.max_gyro_rad_s = 0.0; }, "max_gyro_rad_s", "0"},
  };
  for (const auto& [mutate, key, value] : cases) {
    se::EstimatorConfig cfg;
    mutate(cfg);
    expect_rejected(cfg, key, value);
  }
}
