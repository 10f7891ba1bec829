// Joint torque limits: the URDF constants (default) and the lever-arm model τ_max = F_max·l(θ) of S2 p.7, against
// the reference's lever_arm_table (shared/hyq/hyq_model.yaml, read at run time).
#define BOOST_TEST_MODULE model_torque_limits
#define BOOST_TEST_DYN_LINK
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <numbers>

#include "model_test_support.hpp"

namespace sm = steepwalk::model;
using sm::HyqModel;
using sm::Leg;
using sm::Vec3;
using sm::test::reference;

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kHalfUlp5 = 0.5e-5 + 1e-12;  // reference lever arms are printed with 5 decimals

sm::ModelParameters lever_parameters() {
  sm::ModelParameters p = sm::ModelParameters::hyq();
  p.torque_limit_model = sm::TorqueLimitModel::kLeverArm;
  return p;
}
}  // namespace

BOOST_AUTO_TEST_CASE(lever_arms_match_the_reference_table) {
  const YAML::Node t = reference()["actuation"]["lever_arm_table"];
  BOOST_TEST_REQUIRE(t["hfe_theta1_deg"].size() == t["hfe_l1"].size());
  BOOST_TEST_REQUIRE(t["kfe_theta2_deg"].size() == t["kfe_l2"].size());
  for (std::size_t i = 0; i < t["hfe_l1"].size(); ++i) {
    const double theta = t["hfe_theta1_deg"][i].as<double>();
    BOOST_TEST_CONTEXT("theta1 = " << theta << " deg") {
      BOOST_TEST(std::abs(HyqModel::hfe_lever_arm(theta * kDeg) - t["hfe_l1"][i].as<double>()) <= kHalfUlp5);
    }
  }
  for (std::size_t i = 0; i < t["kfe_l2"].size(); ++i) {
    const double theta = t["kfe_theta2_deg"][i].as<double>();
    BOOST_TEST_CONTEXT("theta2 = " << theta << " deg") {
      BOOST_TEST(std::abs(HyqModel::kfe_lever_arm(theta * kDeg) - t["kfe_l2"][i].as<double>()) <= kHalfUlp5);
    }
  }
}

BOOST_AUTO_TEST_CASE(lever_arms_at_the_default_pose_match_the_reference) {
  // at_default_pose: hind leg q_hfe = −0.75, q_kfe = 1.5 (θ = q on hind legs), front legs mirrored (θ = −q).
  const YAML::Node at = reference()["actuation"]["lever_arm_table"]["at_default_pose"];
  const HyqModel model(lever_parameters());
  const sm::JointVector q = sm::test::reference_default_pose();
  const double f_max = model.parameters().cylinder_force_max_N;
  for (Leg leg : sm::kAllLegs) {
    BOOST_TEST_CONTEXT(sm::leg_name(leg)) {
      const Vec3 tau = model.torque_limits(leg, sm::leg_joints(q, leg));
      BOOST_TEST(std::abs(tau[1] / f_max - at["hfe_l1"].as<double>()) <= kHalfUlp5);
      BOOST_TEST(std::abs(tau[2] / f_max - at["kfe_l2"].as<double>()) <= kHalfUlp5);
    }
  }
}

BOOST_AUTO_TEST_CASE(lever_arm_peaks_at_b_where_the_reference_says) {
  // Reference comment: max lever = b = 0.045 at θ1 = −14.3°, θ2 = 84.0°.
  double best1 = -1.0, arg1 = 0.0, best2 = -1.0, arg2 = 0.0;
  for (int i = 0; i <= 24000; ++i) {
    const double theta1 = (-70.0 + 120.0 * i / 24000.0) * kDeg;
    const double theta2 = (20.0 + 120.0 * i / 24000.0) * kDeg;
    if (HyqModel::hfe_lever_arm(theta1) > best1) best1 = HyqModel::hfe_lever_arm(theta1), arg1 = theta1;
    if (HyqModel::kfe_lever_arm(theta2) > best2) best2 = HyqModel::kfe_lever_arm(theta2), arg2 = theta2;
  }
  const sm::LeverGeometry g;
  BOOST_TEST(best1 == g.b1, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(best2 == g.b2, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(std::abs(arg1 / kDeg - (-14.3)) <= 0.05);
  BOOST_TEST(std::abs(arg2 / kDeg - 84.0) <= 0.05);
}

BOOST_AUTO_TEST_CASE(urdf_constant_model_is_the_default) {
  const HyqModel model;
  const double effort = reference()["joint_limits"]["effort"].as<double>();
  for (Leg leg : sm::kAllLegs)
    for (double s : {0.0, 0.3, 1.0}) {
      const Vec3 q = model.joint_lower(leg) + s * (model.joint_upper(leg) - model.joint_lower(leg));
      BOOST_TEST((model.torque_limits(leg, q) - Vec3::Constant(effort)).cwiseAbs().maxCoeff() == 0.0);
      BOOST_TEST((model.torque_limits(leg, q, sm::TorqueLimitModel::kUrdfConstant) - Vec3::Constant(effort))
                     .cwiseAbs()
                     .maxCoeff() == 0.0);
    }
}

BOOST_AUTO_TEST_CASE(lever_model_selection_and_form) {
  const HyqModel urdf;
  const HyqModel lever(lever_parameters());
  const double f_max = lever.parameters().cylinder_force_max_N;
  const double effort = reference()["joint_limits"]["effort"].as<double>();
  for (Leg leg : sm::kAllLegs)
    for (int i = 0; i <= 20; ++i) {
      const Vec3 q = lever.joint_lower(leg) + (i / 20.0) * (lever.joint_upper(leg) - lever.joint_lower(leg));
      const double s = sm::is_front(leg) ? -1.0 : 1.0;
      const Vec3 tau = lever.torque_limits(leg, q);
      BOOST_TEST_CONTEXT(sm::leg_name(leg) << " q = " << q.transpose()) {
        BOOST_TEST(tau[0] == effort);  // HAA keeps the URDF constant
        BOOST_TEST(tau[1] == f_max * HyqModel::hfe_lever_arm(s * q[1]), boost::test_tools::tolerance(1e-14));
        BOOST_TEST(tau[2] == f_max * HyqModel::kfe_lever_arm(s * q[2]), boost::test_tools::tolerance(1e-14));
        // the explicit overload selects the model regardless of the configured one
        BOOST_TEST((urdf.torque_limits(leg, q, sm::TorqueLimitModel::kLeverArm) - tau).cwiseAbs().maxCoeff() == 0.0);
        // reference: with F_max = 3333 N the limit spans about 75..150 N m over the joint range
        BOOST_TEST(tau.minCoeff() >= 74.0);
        BOOST_TEST(tau.maxCoeff() <= effort);
      }
    }
}

BOOST_AUTO_TEST_CASE(front_and_hind_limits_mirror) {
  const HyqModel lever(lever_parameters());
  for (int i = 0; i <= 50; ++i) {
    const Vec3 q_hind =
        lever.joint_lower(Leg::kLH) + (i / 50.0) * (lever.joint_upper(Leg::kLH) - lever.joint_lower(Leg::kLH));
    const Vec3 q_front(q_hind[0], -q_hind[1], -q_hind[2]);  // S2 p.4: front angles are the hind ones mirrored
    BOOST_TEST(lever.within_joint_limits(Leg::kLF, q_front));
    const Vec3 hind = lever.torque_limits(Leg::kLH, q_hind);
    BOOST_TEST((lever.torque_limits(Leg::kLF, q_front) - hind).cwiseAbs().maxCoeff() <= 1e-12);
    BOOST_TEST((lever.torque_limits(Leg::kRF, q_front) - hind).cwiseAbs().maxCoeff() <= 1e-12);
    BOOST_TEST((lever.torque_limits(Leg::kRH, q_hind) - hind).cwiseAbs().maxCoeff() <= 1e-12);
  }
}
