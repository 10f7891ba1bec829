// Real-time contract of the estimator: reset() and update() are noexcept and allocate nothing (AllocationGuard:
// operator new/delete everywhere, malloc in non-sanitizer builds, Eigen's no-malloc assertion); garbage frames
// (NaN, ±inf, huge values, non-unit quaternions, bad times, bad normals) never make the state non-finite and
// every such event is counted.
#define BOOST_TEST_MODULE estimation_robustness
#define BOOST_TEST_DYN_LINK
#include <boost/test/unit_test.hpp>

#include <limits>

#include "alloc_guard.hpp"
#include "estimation_test_support.hpp"
#include "property.hpp"

namespace se = steepwalk::estimation;
namespace st = steepwalk::estimation::test;
using se::Mat3;
using se::Vec3;
using steepwalk::model::HyqModel;
using steepwalk::model::JointVector;

namespace {
const HyqModel& hyq() {
  static const HyqModel m;
  return m;
}
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

bool state_is_finite(const se::EstimatorState& s) {
  bool ok = s.base_pos_W.allFinite() && s.base_vel_W.allFinite() && s.R_WB.allFinite() && s.omega_W.allFinite() &&
            s.com_W.allFinite() && s.com_vel_W.allFinite() && std::isfinite(s.distance_walked_m) &&
            s.heading_W.allFinite() && std::isfinite(s.time_s);
  for (std::size_t i = 0; i < 4; ++i) {
    ok = ok && s.foot_force_W[i].allFinite() && std::isfinite(s.normal_force_N[i]) && s.foot_pos_W[i].allFinite() &&
         std::isfinite(s.foot_slip_speed[i]);
  }
  return ok;
}

se::SensorFrame standing_frame(double t) {
  return st::static_frame(hyq(), t, hyq().parameters().default_pose,
                          steepwalk::model::rotation_about_axis(Vec3::UnitX(), 0.1), st::standing_forces(hyq()));
}
}  // namespace

BOOST_AUTO_TEST_CASE(tick_functions_are_noexcept) {
  const se::EstimatorConfig default_cfg{};
  se::StateEstimator est(default_cfg, hyq());
  const se::SensorFrame s;
  const std::array<Vec3, 4> n = st::flat_normals();
  static_assert(noexcept(est.reset(s, n)));
  static_assert(noexcept(est.update(s, n)));
  static_assert(noexcept(est.set_expected_stance({true, true, true, true})));
  static_assert(noexcept(est.state()));
  static_assert(noexcept(est.counters()));
  BOOST_TEST(true);
}

BOOST_AUTO_TEST_CASE(reset_and_update_do_not_allocate) {
  const se::EstimatorConfig default_cfg{};
  se::StateEstimator est(default_cfg, hyq());
  std::array<se::SensorFrame, 6> frames;
  for (std::size_t k = 0; k < frames.size(); ++k) frames[k] = standing_frame(1e-3 * static_cast<double>(k));
  frames[3].q[4] = kNaN;                            // rejected frame path
  frames[4].time_s = -1.0;                          // invalid-dt path
  frames[5].q.segment<3>(0) = Vec3(0.0, 0.3, 0.0);  // singular LF Jacobian path
  const std::array<Vec3, 4> n = st::flat_normals();
  std::array<Vec3, 4> bad_n = n;
  bad_n[2] = Vec3::Zero();
  int initialised = 0;

  steepwalk::testing::AllocationGuard guard;
  est.reset(frames[0], n);
  for (int rep = 0; rep < 200; ++rep) {
    est.set_expected_stance({rep % 4 != 0, rep % 4 != 1, rep % 4 != 2, rep % 4 != 3});
    for (std::size_t k = 1; k < frames.size(); ++k) {
      frames[k].time_s += 0.006;
      est.update(frames[k], rep % 7 == 0 ? bad_n : n);
    }
    initialised += est.state().initialised ? 1 : 0;
  }
  const steepwalk::testing::AllocationCounts c = guard.stop();
  BOOST_TEST_MESSAGE("allocation counts: new "
                     << c.news << " delete " << c.deletes << " malloc " << c.mallocs << " free " << c.frees
                     << " (malloc interposed: " << steepwalk::testing::malloc_is_interposed() << ")");
  BOOST_TEST(c.total() == 0u);
  BOOST_TEST(initialised == 200);
  BOOST_TEST(est.counters().rejected_frames > 0u);
  BOOST_TEST(est.counters().invalid_dt > 0u);
  BOOST_TEST(est.counters().singular_jacobian > 0u);
  BOOST_TEST(est.counters().invalid_normals > 0u);
}

// dt ≤ 0 or non-finite → nominal_dt_s, counted; a gap above max_dt_s → clamped, counted. The integration uses
// exactly that dt (checked through the IMU-only path, which integrates a known acceleration).
BOOST_AUTO_TEST_CASE(bad_time_steps_are_replaced_and_counted) {
  const se::EstimatorConfig cfg;
  se::StateEstimator est(cfg, hyq());
  est.reset(standing_frame(1.0), st::flat_normals());
  est.set_expected_stance({false, false, false, false});
  const Vec3 a_W(1.0, 0.0, 0.0);
  const double times[] = {1.0, 0.5, kNaN, kInf, 1.01, 10.0};  // repeat, back, NaN, inf, fine, gap
  double t_int = 0.0;
  for (double t : times) {
    se::SensorFrame s = standing_frame(t);
    s.acc_B = st::specific_force_B(est.state().R_WB, a_W);
    const double prev_time = est.state().time_s;
    est.update(s, st::flat_normals());
    double dt = t - prev_time;
    if (!std::isfinite(dt) || dt <= 0.0) dt = cfg.nominal_dt_s;
    dt = std::min(dt, cfg.max_dt_s);
    t_int += dt;
    BOOST_TEST(state_is_finite(est.state()));
  }
  BOOST_TEST(est.counters().invalid_dt == 4u);
  BOOST_TEST(est.counters().clamped_dt == 1u);
  BOOST_TEST(est.counters().rejected_frames == 0u);
  BOOST_TEST(std::abs(est.state().base_vel_W.x() - a_W.x() * t_int) < 1e-9);
}

// Random sequences of frames, each either good or corrupted in one random field with NaN, ±inf or a huge value;
// quaternions of random norm; random normals. The state stays finite, a frame with a non-finite sensor value is
// always rejected (counted), and the estimator recovers: the next good frames are accepted.
RC_BOOST_PROP(garbage_frames_never_produce_a_non_finite_state, ()) {
  steepwalk::testing::print_rapidcheck_configuration();
  const se::EstimatorConfig default_cfg{};
  se::StateEstimator est(default_cfg, hyq());
  est.reset(standing_frame(0.0), st::flat_normals());
  RC_ASSERT(est.state().initialised);
  const int n = *rc::gen::inRange(1, 60);
  double t = 0.0;
  for (int k = 0; k < n; ++k) {
    t += 1e-3;
    se::SensorFrame s = standing_frame(t);
    std::array<Vec3, 4> normals = st::flat_normals();
    const int field = *rc::gen::inRange(0, 10);
    const int kind = *rc::gen::inRange(0, 5);
    const double bad = std::array<double, 5>{kNaN, kInf, -kInf, 1e300, -1e300}[static_cast<std::size_t>(kind)];
    const bool non_finite = kind < 3;
    const int j = *rc::gen::inRange(0, 12);
    const int c = *rc::gen::inRange(0, 3);
    bool must_reject = false;
    switch (field) {
      case 0:
        s.q[j] = bad;
        must_reject = non_finite;
        break;
      case 1:
        s.qd[j] = bad;
        must_reject = non_finite;
        break;
      case 2:
        s.tau[j] = bad;
        must_reject = non_finite;
        break;
      case 3:
        s.gyro_B[c] = bad;
        must_reject = true;
        break;  // non-finite, or beyond max_gyro_rad_s
      case 4:
        s.acc_B[c] = bad;
        must_reject = true;
        break;  // non-finite, or beyond max_specific_force_mps2
      case 5:
        s.quat_WB.coeffs()[c] = bad;
        must_reject = true;
        break;
      case 6:
        s.quat_WB.coeffs() *= st::gen_uniform(0.0, 3.0);
        must_reject = std::abs(s.quat_WB.norm() - 1.0) > 0.1;
        break;
      case 7:
        s.time_s = bad;
        break;  // replaced by the nominal dt
      case 8:
        normals[static_cast<std::size_t>(c)] = Vec3::Constant(bad);
        break;  // the last normal is kept
      default:
        break;  // a good frame
    }
    est.set_expected_stance({*rc::gen::arbitrary<bool>(), *rc::gen::arbitrary<bool>(), true, true});
    const auto rejected_before = est.counters().rejected_frames;
    est.update(s, normals);
    RC_ASSERT(state_is_finite(est.state()));
    RC_ASSERT(est.state().initialised);
    if (must_reject) RC_ASSERT(est.counters().rejected_frames == rejected_before + 1);
    if (field == 9) RC_ASSERT(est.counters().rejected_frames == rejected_before);
  }
  // Recovery: good frames are accepted again and the time advances.
  const auto rejected = est.counters().rejected_frames;
  est.update(standing_frame(t + 1e-3), st::flat_normals());
  RC_ASSERT(est.counters().rejected_frames == rejected);
  RC_ASSERT(state_is_finite(est.state()));
}

// update() before a successful reset() resets; a rejected reset leaves the estimator uninitialised.
BOOST_AUTO_TEST_CASE(update_before_reset_initialises) {
  const se::EstimatorConfig default_cfg{};
  se::StateEstimator est(default_cfg, hyq());
  BOOST_TEST(!est.state().initialised);
  se::SensorFrame bad = standing_frame(0.0);
  bad.tau[0] = kNaN;
  est.reset(bad, st::flat_normals());
  BOOST_TEST(!est.state().initialised);
  BOOST_TEST(est.counters().rejected_frames == 1u);
  est.update(standing_frame(0.001), st::flat_normals());
  BOOST_TEST(est.state().initialised);
  BOOST_TEST(est.counters().resets == 1u);
  BOOST_TEST(state_is_finite(est.state()));
}
