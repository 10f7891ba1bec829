// Reset (Sec. 4.2: the robot starts on four feet), standing still with a biased IMU, IMU-only integration when
// no foot is in stance, the CoM output, and the slip-speed output for a sliding foot.
#define BOOST_TEST_MODULE estimation_standing
#define BOOST_TEST_DYN_LINK
#include <boost/test/unit_test.hpp>

#include <draw.hpp>

#include <random>

#include "estimation_test_support.hpp"
#include "property.hpp"

namespace se = steepwalk::estimation;
namespace st = steepwalk::estimation::test;
using se::Mat3;
using se::Vec3;
using steepwalk::model::HyqModel;
using steepwalk::model::JointVector;
using steepwalk::model::kAllLegs;
using steepwalk::model::Leg;

namespace {
const HyqModel& hyq() {
  static const HyqModel m;
  return m;
}
}  // namespace

// After reset: base (x, y) = 0; the mean height of the contact points (sphere centre − r·n, computed here from
// foot_position, not from the model's contact_point) is 0; all feet in contact and anchored where FK puts them;
// heading = the horizontal projection of the base x axis; distance 0; CoM = base + R com_B(q).
RC_BOOST_PROP(reset_places_the_feet_on_the_zero_height, ()) {
  steepwalk::testing::print_rapidcheck_configuration();
  const HyqModel& m = hyq();
  const se::EstimatorConfig default_cfg{};
  se::StateEstimator est(default_cfg, m);
  const Mat3 R_WB =
      steepwalk::model::rotation_about_axis(Vec3::UnitZ(), st::gen_uniform(-3.1, 3.1)) * st::gen_rotation(0.6);
  JointVector q = m.parameters().default_pose;
  for (int j = 0; j < steepwalk::model::kNumJoints; ++j) q[j] += st::gen_uniform(-0.15, 0.15);
  std::array<Vec3, 4> normals;
  for (auto& n : normals) {
    // Within 60° of vertical, the terrains of the paper (groove walls at 50°).
    n = steepwalk::model::rotation_about_axis(Vec3(st::gen_uniform(-1, 1), st::gen_uniform(-1, 1), 0.0).normalized(),
                                              st::gen_uniform(0.0, 1.05)) *
        Vec3::UnitZ();
  }
  est.reset(st::static_frame(m, 12.5, q, R_WB, st::standing_forces(m)), normals);
  const se::EstimatorState& s = est.state();
  RC_ASSERT(s.initialised);
  RC_ASSERT(std::abs(s.base_pos_W.x()) + std::abs(s.base_pos_W.y()) == 0.0);
  double mean_z = 0.0;
  for (Leg leg : kAllLegs) {
    const auto i = static_cast<std::size_t>(leg);
    const Vec3 centre_W = s.base_pos_W + R_WB * m.foot_position(leg, steepwalk::model::leg_joints(q, leg));
    mean_z += (centre_W - m.foot_radius() * normals[i]).z() / 4.0;
    RC_ASSERT((s.foot_pos_W[i] - centre_W).norm() < 1e-12);
    RC_ASSERT((est.anchors_W()[i] - centre_W).norm() < 1e-12);
    RC_ASSERT(s.contact[i]);
    RC_ASSERT(s.stance[i]);
  }
  RC_ASSERT(std::abs(mean_z) < 1e-12);
  const Vec3 x_W = R_WB.col(0);
  RC_ASSERT(std::abs(s.heading_W.z()) == 0.0);
  RC_ASSERT(std::abs(s.heading_W.norm() - 1.0) < 1e-12);
  RC_ASSERT((s.heading_W - Vec3(x_W.x(), x_W.y(), 0.0).normalized()).norm() < 1e-9);
  RC_ASSERT(s.distance_walked_m == 0.0);
  RC_ASSERT(s.base_vel_W.norm() == 0.0);
  RC_ASSERT((s.com_W - (s.base_pos_W + R_WB * m.com(q))).norm() < 1e-12);
  RC_ASSERT((s.R_WB - R_WB).norm() < 1e-9);
  RC_ASSERT(s.time_s == 12.5);
}

// The legs are part of the CoM: with the legs moved forward, com_W − base moves forward too (the model's CoM,
// not the trunk's), and com_vel_W carries the rate of that change.
BOOST_AUTO_TEST_CASE(com_includes_the_legs) {
  const HyqModel& m = hyq();
  const se::EstimatorConfig default_cfg{};
  se::StateEstimator est(default_cfg, m);
  JointVector q = m.parameters().default_pose;
  est.reset(st::static_frame(m, 0.0, q, Mat3::Identity(), st::standing_forces(m)), st::flat_normals());
  const Vec3 com0_B = est.state().com_W - est.state().base_pos_W;
  BOOST_TEST((com0_B - m.com(q)).norm() < 1e-12);
  BOOST_TEST((com0_B - m.parameters().trunk.com).norm() > 1e-3);  // the legs' mass shifts it
  // HFE rate on every leg for 10 ms; the feet are not used for odometry (no stance), the IMU says still.
  est.set_expected_stance({false, false, false, false});
  const double rate = 0.5;
  for (int k = 1; k <= 10; ++k) {
    for (Leg leg : kAllLegs) q[steepwalk::model::joint_index(leg, 1)] += rate * 1e-3;
    se::SensorFrame s = st::static_frame(m, 1e-3 * k, q, Mat3::Identity(), st::standing_forces(m));
    s.qd.setZero();
    for (Leg leg : kAllLegs) s.qd[steepwalk::model::joint_index(leg, 1)] = rate;
    est.update(s, st::flat_normals());
  }
  const Vec3 com1_B = est.state().com_W - est.state().base_pos_W;
  BOOST_TEST((com1_B - m.com(q)).norm() < 1e-12);
  const Vec3 expected_rate = (com1_B - com0_B) / 0.010;
  BOOST_TEST((est.state().com_vel_W - est.state().base_vel_W - expected_rate).norm() < 0.05 * expected_rate.norm());
}

// Standing 20 s with a biased, noisy accelerometer and gyro: the leg odometry holds the position (no drift) and
// the velocity near zero; the bias only offsets the velocity by about bias·τ_v (τ_v ≈ 50 ms).
BOOST_AUTO_TEST_CASE(standing_with_a_biased_imu_does_not_drift) {
  const HyqModel& m = hyq();
  const se::EstimatorConfig default_cfg{};
  se::StateEstimator est(default_cfg, m);
  const Mat3 R_WB = steepwalk::model::rotation_about_axis(Vec3(0.3, 1.0, 0.0).normalized(), 0.2);
  const JointVector q = m.parameters().default_pose;
  std::mt19937_64 rng(4242);
  std::normal_distribution<double> unit(0.0, 1.0);
  const Vec3 bias(0.2, -0.15, 0.1);
  est.reset(st::static_frame(m, 0.0, q, R_WB, st::standing_forces(m)), st::flat_normals());
  const Vec3 p0 = est.state().base_pos_W;
  double max_drift = 0.0;
  double max_speed = 0.0;
  for (int k = 1; k <= 20000; ++k) {
    se::SensorFrame s = st::static_frame(m, 1e-3 * k, q, R_WB, st::standing_forces(m));
    s.acc_B += bias + 0.05 * steepwalk::test::draw_vec3(unit, rng);
    s.gyro_B += 5e-3 * steepwalk::test::draw_vec3(unit, rng);
    est.update(s, st::flat_normals());
    max_drift = std::max(max_drift, (est.state().base_pos_W - p0).norm());
    max_speed = std::max(max_speed, est.state().base_vel_W.norm());
  }
  BOOST_TEST_MESSAGE("standing 20 s, acc bias " << bias.norm() << " m/s^2: max drift " << max_drift << " m, max speed "
                                                << max_speed << " m/s");
  BOOST_TEST(max_drift < 2e-3);
  BOOST_TEST(max_speed < 0.03);
  BOOST_TEST(est.counters().no_stance_ticks == 0u);
  BOOST_TEST(est.state().distance_walked_m < 2e-3);
}

// No foot in stance: the IMU alone (exact for a constant acceleration), and every such tick counted.
BOOST_AUTO_TEST_CASE(no_stance_integrates_the_imu_and_counts) {
  const HyqModel& m = hyq();
  const se::EstimatorConfig default_cfg{};
  se::StateEstimator est(default_cfg, m);
  const Mat3 R_WB = steepwalk::model::rotation_about_axis(Vec3::UnitZ(), 0.7);
  const JointVector q = m.parameters().default_pose;
  est.reset(st::static_frame(m, 0.0, q, R_WB, st::standing_forces(m)), st::flat_normals());
  const Vec3 p0 = est.state().base_pos_W;
  est.set_expected_stance({false, false, false, false});
  const Vec3 a_W(0.2, -0.1, 0.05);
  constexpr int kTicks = 500;
  for (int k = 1; k <= kTicks; ++k) {
    se::SensorFrame s = st::static_frame(m, 1e-3 * k, q, R_WB, st::standing_forces(m));
    s.acc_B = st::specific_force_B(R_WB, a_W);
    est.update(s, st::flat_normals());
  }
  const double t = 1e-3 * kTicks;
  BOOST_TEST((est.state().base_vel_W - a_W * t).norm() < 1e-9);
  BOOST_TEST((est.state().base_pos_W - p0 - 0.5 * a_W * t * t).norm() < 1e-9);
  BOOST_TEST(est.counters().no_stance_ticks == static_cast<std::uint64_t>(kTicks));
  // Distance along the heading at reset (yaw 0.7).
  BOOST_TEST(std::abs(est.state().distance_walked_m - 0.5 * t * t * a_W.dot(Vec3(std::cos(0.7), std::sin(0.7), 0.0))) <
             1e-9);
}

// One stance foot sliding at u = 0.1 m/s along the ground while the others hold: its slip speed reads about
// u·3/4 and the others' about u/4 (v̂ averages the four feet), so a threshold between them finds it.
BOOST_AUTO_TEST_CASE(a_sliding_foot_shows_in_its_slip_speed) {
  const HyqModel& m = hyq();
  const se::EstimatorConfig default_cfg{};
  se::StateEstimator est(default_cfg, m);
  const JointVector q0 = m.parameters().default_pose;
  est.reset(st::static_frame(m, 0.0, q0, Mat3::Identity(), st::standing_forces(m)), st::flat_normals());
  const Vec3 base0 = est.state().base_pos_W;
  const Vec3 foot0_W = est.state().foot_pos_W[0];
  const double u = 0.1;
  JointVector q = q0;
  JointVector q_prev = q0;
  for (int k = 1; k <= 300; ++k) {
    const Vec3 foot_W = foot0_W + Vec3(u * 1e-3 * k, 0.0, 0.0);  // LF slides forward, base and others still
    Vec3 q_leg;
    BOOST_TEST_REQUIRE((m.inverse_kinematics(Leg::kLF, foot_W - base0, q_leg) == HyqModel::IkStatus::kOk));
    steepwalk::model::set_leg_joints(q, Leg::kLF, q_leg);
    se::SensorFrame s = st::static_frame(m, 1e-3 * k, q, Mat3::Identity(), st::standing_forces(m));
    s.qd = (q - q_prev) / 1e-3;
    q_prev = q;
    est.update(s, st::flat_normals());
  }
  const auto& slip = est.state().foot_slip_speed;
  BOOST_TEST_MESSAGE("slip speeds " << slip[0] << " " << slip[1] << " " << slip[2] << " " << slip[3]);
  BOOST_TEST(std::abs(slip[0] - 0.75 * u) < 0.1 * u);
  for (std::size_t i = 1; i < 4; ++i) BOOST_TEST(std::abs(slip[i] - 0.25 * u) < 0.1 * u);
}
