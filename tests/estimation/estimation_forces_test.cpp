// Foot-force estimation (Sec. 4.1 with the leg weight removed): f = −J⁻ᵀ(τ − g_leg(q)). The oracle builds the
// torques a quasi-static leg would measure for a known ground force, τ = g_leg − Jᵀ f, and checks the estimator
// inverts it; a separate case shows why g_leg must be removed, and one the singular-Jacobian guard.
#define BOOST_TEST_MODULE estimation_forces
#define BOOST_TEST_DYN_LINK
#include <boost/test/unit_test.hpp>

#include "estimation_test_support.hpp"
#include "property.hpp"

namespace se = steepwalk::estimation;
namespace st = steepwalk::estimation::test;
using se::Mat3;
using se::Vec3;
using steepwalk::model::HyqModel;
using steepwalk::model::Leg;

namespace {
const HyqModel& hyq() {
  static const HyqModel m;
  return m;
}
}  // namespace

// Tolerance: the 3×3 partial-pivot LU is backward stable, so the relative error is ≲ κ(J)·u·c with
// κ = σ_max/σ_min ≤ 0.8 / 0.03 (the generated legs) and u = 1.1e-16: about 1e-14. 1e-9·(1 + |f|) leaves
// five orders of magnitude for the gravity-torque and rotation round-off while still catching any wrong sign,
// frame or missing term (those are errors of order |f| or the leg weight, ≥ 1 N).
RC_BOOST_PROP(recovers_random_foot_forces_at_random_poses, ()) {
  steepwalk::testing::print_rapidcheck_configuration();
  const HyqModel& m = hyq();
  const se::EstimatorConfig cfg;
  se::StateEstimator est(cfg, m);
  const Mat3 R_WB = st::gen_rotation();
  const steepwalk::model::JointVector q = st::gen_joint_vector(m, 0.02);
  std::array<Vec3, 4> f_W;
  for (auto& f : f_W) f = st::gen_vec3(-800.0, 800.0);

  // Two frames: reset() and update() must both estimate (the second with different forces and orientation).
  for (int pass = 0; pass < 2; ++pass) {
    const Mat3 R = pass == 0 ? R_WB : Mat3(steepwalk::model::rotation_about_axis(Vec3::UnitY(), 0.3) * R_WB);
    std::array<Vec3, 4> f_pass = f_W;
    if (pass == 1) {
      for (auto& f : f_pass) f = -0.5 * f + Vec3(10.0, -20.0, 30.0);
    }
    const se::SensorFrame s = st::static_frame(m, 0.001 * pass, q, R, f_pass);
    if (pass == 0) {
      est.reset(s, st::flat_normals());
    } else {
      est.update(s, st::flat_normals());
    }
    RC_ASSERT(est.state().initialised);
    for (Leg leg : steepwalk::model::kAllLegs) {
      const auto i = static_cast<std::size_t>(leg);
      const bool regular = m.jacobian_sigma_min(leg, steepwalk::model::leg_joints(q, leg)) >= cfg.sigma_min_m;
      RC_ASSERT(est.state().force_valid[i] == regular);
      if (!regular) continue;
      RC_ASSERT((est.state().foot_force_W[i] - f_pass[i]).norm() <= 1e-9 * (1.0 + f_pass[i].norm()));
      RC_ASSERT(std::abs(est.state().normal_force_N[i] - f_pass[i].z()) <= 1e-9 * (1.0 + f_pass[i].norm()));
    }
  }
}

// A leg in the air carries no ground force: with τ = g_leg the estimate is zero and the foot leaves contact,
// while the paper's plain −J⁻ᵀτ would read the leg's weight (the 63 N against 300 N foot loads).
BOOST_AUTO_TEST_CASE(leg_weight_is_removed) {
  const HyqModel& m = hyq();
  const se::EstimatorConfig default_cfg{};
  se::StateEstimator est(default_cfg, m);
  const Mat3 R_WB = steepwalk::model::rotation_about_axis(Vec3(1.0, 1.0, 0.0).normalized(), 0.25);
  const steepwalk::model::JointVector q = m.parameters().default_pose;
  est.reset(st::static_frame(m, 0.0, q, R_WB, st::standing_forces(m)), st::flat_normals());
  std::array<Vec3, 4> none;
  none.fill(Vec3::Zero());
  double naive_total_N = 0.0;
  for (int k = 1; k <= 5; ++k) est.update(st::static_frame(m, 0.001 * k, q, R_WB, none), st::flat_normals());
  const se::SensorFrame s = st::static_frame(m, 0.006, q, R_WB, none);
  for (Leg leg : steepwalk::model::kAllLegs) {
    const auto i = static_cast<std::size_t>(leg);
    BOOST_TEST(est.state().force_valid[i]);
    BOOST_TEST(est.state().foot_force_W[i].norm() < 1e-9);
    BOOST_TEST(!est.state().contact[i]);
    const Vec3 q_leg = steepwalk::model::leg_joints(q, leg);
    const Vec3 naive_B =
        -m.foot_jacobian(leg, q_leg).transpose().partialPivLu().solve(Vec3(steepwalk::model::leg_joints(s.tau, leg)));
    naive_total_N += (R_WB * naive_B).z();
  }
  // Without the gravity torques the four "forces" would sum to about the legs' weight (pushing down on the
  // ground reads as negative normal force here: the legs hang from the hips). It must be far from 0 for this
  // test to mean anything.
  BOOST_TEST_MESSAGE("naive -J^-T tau total vertical force of hanging legs: " << naive_total_N << " N");
  BOOST_TEST(std::abs(naive_total_N) > 20.0);
}

// Near a stretched knee the estimate is invalid: the last valid force is kept and the tick is counted.
BOOST_AUTO_TEST_CASE(singular_jacobian_keeps_the_last_valid_force) {
  const HyqModel& m = hyq();
  const se::EstimatorConfig cfg;
  se::StateEstimator est(cfg, m);
  const Mat3 R_WB = Mat3::Identity();
  steepwalk::model::JointVector q = m.parameters().default_pose;
  const auto f0 = st::standing_forces(m);
  est.reset(st::static_frame(m, 0.0, q, R_WB, f0), st::flat_normals());
  BOOST_TEST(est.state().force_valid[0]);
  const Vec3 kept = est.state().foot_force_W[0];

  steepwalk::model::set_leg_joints(q, Leg::kLF, Vec3(0.0, 0.3, 0.0));  // LF knee straight
  BOOST_TEST_REQUIRE(m.jacobian_sigma_min(Leg::kLF, Vec3(0.0, 0.3, 0.0)) < cfg.sigma_min_m);
  std::array<Vec3, 4> f1 = f0;
  f1[0] = Vec3(50.0, 0.0, 400.0);
  f1[1] = Vec3(0.0, 30.0, 150.0);
  const auto before = est.counters().singular_jacobian;
  est.update(st::static_frame(m, 0.001, q, R_WB, f1), st::flat_normals());
  BOOST_TEST(!est.state().force_valid[0]);
  BOOST_TEST((est.state().foot_force_W[0] - kept).norm() == 0.0);
  BOOST_TEST(est.state().foot_force_W[0].allFinite());
  BOOST_TEST(est.state().force_valid[1]);
  BOOST_TEST((est.state().foot_force_W[1] - f1[1]).norm() < 1e-9 * (1.0 + f1[1].norm()));
  BOOST_TEST(est.counters().singular_jacobian == before + 1);
}
