// The paper's baselines (Sec. 4.2.4, baselines.hpp): eq. 13's gravity compensation balances gravity through the
// contact null space with the minimum-norm torques; the PD baselines apply exactly their stated laws; all of it
// allocation-free inside the tick.
#define BOOST_TEST_MODULE control_baselines
#define BOOST_TEST_DYN_LINK
#include <boost/test/unit_test.hpp>

#include "control_test_support.hpp"

#include <steepwalk/control/baselines.hpp>

#include "alloc_guard.hpp"

#include <Eigen/QR>
#include <Eigen/SVD>

using namespace steepwalk;
using namespace steepwalk::control;
using control::test::groove_input;

namespace {

constexpr double kTheta = 50.0 * std::numbers::pi / 180.0;

using Mat12x18 = Eigen::Matrix<double, 12, model::kNumDofs>;

Mat12x18 stacked_jacobian(const model::HyqModel& m, const ControlInput& in) {
  Mat12x18 J = Mat12x18::Zero();
  for (int leg = 0; leg < 4; ++leg) {
    const std::size_t u = static_cast<std::size_t>(leg);
    if (in.stance[u]) J.block<3, 18>(3 * leg, 0) = m.contact_jacobian(static_cast<model::Leg>(leg), in.q, in.R_WB, in.normal_W[u]);
  }
  return J;
}

// min_f ‖Sᵀτ + J_cᵀ f − g‖: zero iff some contact forces make τ a static equilibrium (the definition of eq. 13).
double equilibrium_residual(const model::HyqModel& m, const ControlInput& in, const JointVector& tau) {
  const model::GeneralizedVector g = m.generalized_gravity(in.q, in.R_WB);
  model::GeneralizedVector St_tau = model::GeneralizedVector::Zero();
  St_tau.tail<12>() = tau;
  const Eigen::MatrixXd Jt = stacked_jacobian(m, in).transpose();
  const Eigen::VectorXd f = Jt.colPivHouseholderQr().solve(g - St_tau);
  return (St_tau + Jt * f - g).norm();
}

}  // namespace

BOOST_AUTO_TEST_CASE(gravity_compensation_is_a_static_equilibrium_with_minimum_norm) {
  const WholeBodyController wbc{steepwalk::test::default_config<steepwalk::control::ControllerConfig>(), steepwalk::test::hyq()};
  const model::HyqModel& m = wbc.model();
  for (const bool groove : {false, true}) {
    for (int swing = -1; swing < 4; ++swing) {
      ControlInput in = groove ? groove_input(wbc, kTheta) : wbc.standing_input();
      if (swing >= 0) in.stance[static_cast<std::size_t>(swing)] = false;
      const JointVector tau = floating_base_gravity_compensation(m, in.q, in.R_WB, in.stance, in.normal_W);
      BOOST_TEST_INFO("groove " << groove << ", swing leg " << swing);
      BOOST_TEST(tau.allFinite());
      const double g_scale = m.total_mass() * 9.81;
      BOOST_TEST(equilibrium_residual(m, in, tau) <= 1e-9 * g_scale);
      // Minimum norm: τ has no component in the null space of N_c Sᵀ (adding such a component keeps the
      // equilibrium, so the pseudo-inverse's answer is orthogonal to it).
      const Mat12x18 J = stacked_jacobian(m, in);
      const Eigen::MatrixXd Nc = Eigen::MatrixXd::Identity(18, 18) - J.completeOrthogonalDecomposition().pseudoInverse() * J;
      const Eigen::MatrixXd NcSt = Nc.rightCols(12);
      const Eigen::JacobiSVD<Eigen::MatrixXd> svd(NcSt, Eigen::ComputeFullV);
      const int rank = static_cast<int>((svd.singularValues().array() > 1e-9).count());
      for (int k = rank; k < 12; ++k) BOOST_TEST(std::abs(svd.matrixV().col(k).dot(tau)) <= 1e-9 * tau.norm());
      // Swing legs carry only their own weight: their torques are the leg's gravity torques.
      if (swing >= 0) {
        const model::Leg l = static_cast<model::Leg>(swing);
        const Vec3 g_leg = m.leg_gravity_torques(l, model::leg_joints(in.q, l), in.R_WB.transpose() * kGravityW);
        BOOST_TEST((tau.segment<3>(3 * swing) - g_leg).norm() <= 1e-9 * g_scale);
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(pd_baselines_apply_their_laws) {
  WholeBodyController wbc{steepwalk::test::default_config<steepwalk::control::ControllerConfig>(), steepwalk::test::hyq()};
  ControlInput in = groove_input(wbc, kTheta);
  in.desired.com_W += Vec3(0.01, -0.02, 0.005);  // references away from q, so the PD terms are non-zero
  in.qd.setConstant(0.1);
  const BaselineGains gains;
  for (ControllerVariant v : {ControllerVariant::kHighGainPd, ControllerVariant::kGravityCompensation}) {
    wbc.reset();
    ControlOutput out;
    wbc.compute(in, out);
    BOOST_REQUIRE(out.status == TickStatus::kOk);
    apply_baseline(v, gains, wbc.model(), in, out);
    const bool high = v == ControllerVariant::kHighGainPd;
    const double kp = high ? 500.0 : 150.0;
    const double kd = high ? 6.0 : 3.0;
    BOOST_TEST_INFO(variant_name(v));
    for (int j = 0; j < 12; ++j) {
      BOOST_TEST(out.tau_pd[j] == kp * (out.q_ref[j] - in.q[j]) + kd * (out.qd_ref[j] - in.qd[j]),
                 boost::test_tools::tolerance(1e-12));
      const double want = std::clamp(out.tau_ff[j] + out.tau_pd[j], -out.tau_max[j], out.tau_max[j]);
      BOOST_TEST(out.tau[j] == want, boost::test_tools::tolerance(1e-12));
    }
    if (high) BOOST_TEST(out.tau_ff.norm() == 0.0);
  }
  // The paper's controller and baseline (2) are left untouched.
  ControlOutput out;
  wbc.reset();
  wbc.compute(in, out);
  const JointVector before = out.tau;
  apply_baseline(ControllerVariant::kWbc, gains, wbc.model(), in, out);
  apply_baseline(ControllerVariant::kFlatNormals, gains, wbc.model(), in, out);
  BOOST_TEST((out.tau - before).norm() == 0.0);
}

BOOST_AUTO_TEST_CASE(variant_names_round_trip) {
  for (ControllerVariant v : {ControllerVariant::kWbc, ControllerVariant::kHighGainPd, ControllerVariant::kFlatNormals,
                              ControllerVariant::kGravityCompensation}) {
    ControllerVariant w = ControllerVariant::kWbc;
    BOOST_TEST(parse_variant(variant_name(v), w));
    BOOST_TEST(static_cast<int>(w) == static_cast<int>(v));
  }
  ControllerVariant w = ControllerVariant::kHighGainPd;
  BOOST_TEST(!parse_variant("wbc ", w));
  BOOST_TEST(static_cast<int>(w) == static_cast<int>(ControllerVariant::kHighGainPd));
}

BOOST_AUTO_TEST_CASE(baselines_do_not_allocate) {
  WholeBodyController wbc{steepwalk::test::default_config<steepwalk::control::ControllerConfig>(), steepwalk::test::hyq()};
  const ControlInput in = groove_input(wbc, kTheta);
  ControlOutput out;
  wbc.compute(in, out);
  testing::AllocationGuard guard;
  apply_baseline(ControllerVariant::kGravityCompensation, BaselineGains{}, wbc.model(), in, out);
  apply_baseline(ControllerVariant::kHighGainPd, BaselineGains{}, wbc.model(), in, out);
  const testing::AllocationCounts n = guard.stop();
  BOOST_TEST(n.total() == 0u);
}
