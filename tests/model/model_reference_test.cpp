// The HyQ model against the sourced reference data, shared/hyq/hyq_model.yaml (read at run time): the constants
// of src/model/hyq_parameters.cpp against the expanded URDF blocks (transcription check), and the derived blocks
// (feet, whole-body CoM and inertia, base-aligned inertias) against what the model computes from those constants.
#define BOOST_TEST_MODULE model_reference
#define BOOST_TEST_DYN_LINK
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <string>

#include "model_test_support.hpp"

namespace sm = steepwalk::model;
using sm::Leg;
using sm::Mat3;
using sm::Vec3;
using sm::test::reference;
using sm::test::urdf_prefix;
using sm::test::vec3;

namespace {

const sm::HyqModel& model() {
  static const sm::HyqModel m;
  return m;
}

// Half a unit in the last printed digit of a reference number (plus rounding slack).
constexpr double kHalfUlp5 = 0.5e-5 + 1e-12;
constexpr double kHalfUlp4 = 0.5e-4 + 1e-12;

void check_close(const Vec3& actual, const Vec3& expected, double tol, const std::string& what) {
  BOOST_TEST_CONTEXT(what << ": actual " << actual.transpose() << ", expected " << expected.transpose()) {
    BOOST_TEST((actual - expected).cwiseAbs().maxCoeff() <= tol);
  }
}

void check_close(const Mat3& actual, const Mat3& expected, double tol, const std::string& what) {
  BOOST_TEST_CONTEXT(what << ":\nactual\n" << actual << "\nexpected\n" << expected) {
    BOOST_TEST((actual - expected).cwiseAbs().maxCoeff() <= tol);
  }
}

const char* const kJointKeys[3] = {"haa", "hfe", "kfe"};
const char* const kLinkKeys[3] = {"hipassembly", "upperleg", "lowerleg"};

}  // namespace

BOOST_AUTO_TEST_CASE(joint_origins_and_axes_match_the_expanded_urdf) {
  const YAML::Node joints = reference()["kinematics"]["urdf_joints"];
  for (Leg leg : sm::kAllLegs) {
    const sm::LegParameters& lp = model().parameters().legs[static_cast<int>(leg)];
    for (int j = 0; j < 3; ++j) {
      const YAML::Node n = joints[urdf_prefix(leg) + "_" + kJointKeys[j] + "_joint"];
      const std::string what = std::string(sm::leg_name(leg)) + " " + kJointKeys[j];
      check_close(lp.joint_origin[j].xyz, vec3(n["xyz"]), 1e-15, what + " xyz");
      check_close(lp.joint_origin[j].rpy, vec3(n["rpy"]), 1e-15, what + " rpy");
      check_close(lp.joint_axis[j], vec3(n["axis"]), 0.0, what + " axis");
    }
    const YAML::Node foot = joints[urdf_prefix(leg) + "_foot_joint"];
    check_close(lp.foot_origin.xyz, vec3(foot["xyz"]), 1e-15, std::string(sm::leg_name(leg)) + " foot xyz");
    check_close(lp.foot_origin.rpy, vec3(foot["rpy"]), 1e-15, std::string(sm::leg_name(leg)) + " foot rpy");
    check_close(model().hip_position(leg), vec3(reference()["kinematics"]["hip_positions_in_base"][sm::leg_name(leg)]),
                1e-15, std::string(sm::leg_name(leg)) + " hip");
  }
}

BOOST_AUTO_TEST_CASE(link_inertias_match_the_expanded_urdf) {
  const YAML::Node links = reference()["inertia_urdf_link_frames"];
  auto check_body = [](const sm::RigidBodyInertia& b, const YAML::Node& n, const std::string& name) {
    BOOST_TEST_CONTEXT(name) {
      BOOST_TEST(b.mass == n["mass"].as<double>());
      check_close(b.com, vec3(n["com"]), 1e-15, name + " com");
      check_close(b.inertia_com, sm::test::inertia(n), 1e-15, name + " inertia");
    }
  };
  check_body(model().parameters().trunk, links["trunk"], "trunk");
  for (Leg leg : sm::kAllLegs)
    for (int j = 0; j < 3; ++j) {
      const std::string name = urdf_prefix(leg) + "_" + kLinkKeys[j];
      check_body(model().parameters().legs[static_cast<int>(leg)].link_inertia[j], links[name], name);
      // bodies() carries the same inertia for the simulator.
      check_body(model().bodies()[sm::body_index(leg, j)].inertia, links[name], name + " (bodies())");
    }
  BOOST_TEST(model().total_mass() == reference()["robot"]["mass_total_model"].as<double>(),
             boost::test_tools::tolerance(1e-12));
  BOOST_TEST(model().parameters().trunk.mass == reference()["robot"]["mass_trunk"].as<double>());
}

BOOST_AUTO_TEST_CASE(limits_foot_radius_and_default_pose_match_the_reference) {
  const YAML::Node lim = reference()["joint_limits"];
  for (Leg leg : sm::kAllLegs) {
    const std::string end = sm::is_front(leg) ? "front" : "hind";
    const Vec3 lo(lim["position"]["HAA_all"][0].as<double>(), lim["position"]["HFE_" + end][0].as<double>(),
                  lim["position"]["KFE_" + end][0].as<double>());
    const Vec3 hi(lim["position"]["HAA_all"][1].as<double>(), lim["position"]["HFE_" + end][1].as<double>(),
                  lim["position"]["KFE_" + end][1].as<double>());
    check_close(model().joint_lower(leg), lo, 1e-15, std::string(sm::leg_name(leg)) + " lower");
    check_close(model().joint_upper(leg), hi, 1e-15, std::string(sm::leg_name(leg)) + " upper");
    const sm::LegParameters& lp = model().parameters().legs[static_cast<int>(leg)];
    check_close(lp.effort_limit_Nm, Vec3::Constant(lim["effort"].as<double>()), 0.0, "effort");
    check_close(lp.velocity_limit, Vec3::Constant(lim["velocity"].as<double>()), 0.0, "velocity");
    check_close(lp.damping, Vec3::Constant(lim["joint_damping"].as<double>()), 0.0, "damping");
    check_close(lp.friction_Nm, Vec3::Constant(lim["joint_friction"].as<double>()), 0.0, "friction");
  }
  BOOST_TEST(model().foot_radius() == reference()["foot"]["radius"].as<double>());
  BOOST_TEST((model().parameters().default_pose - sm::test::reference_default_pose()).cwiseAbs().maxCoeff() == 0.0);
  const YAML::Node tl = reference()["actuation"]["torque_limit_model"];
  BOOST_TEST(tl["cylinder_force_limit"].IsNull());  // the reference still has no sourced F_max: ours is an assumption
  BOOST_TEST((model().parameters().torque_limit_model == sm::TorqueLimitModel::kUrdfConstant));
}

BOOST_AUTO_TEST_CASE(feet_at_zero_and_at_the_default_pose_match_the_reference) {
  const YAML::Node at_zero = reference()["kinematics"]["base_aligned_at_zero"]["foot_in_base_at_q0"];
  const YAML::Node standing = reference()["standing"]["foot_centres_in_base"];
  const sm::JointVector q_default = sm::test::reference_default_pose();
  for (Leg leg : sm::kAllLegs) {
    const std::string name = sm::leg_name(leg);
    check_close(model().foot_position(leg, Vec3::Zero()), vec3(at_zero[name]), 1e-12, name + " foot at q = 0");
    check_close(model().foot_position(leg, sm::leg_joints(q_default, leg)), vec3(standing[name]), kHalfUlp5,
                name + " foot at the default pose");
    // The flat-ground base height of the reference is the foot depth plus the foot radius.
    BOOST_TEST(-model().foot_position(leg, sm::leg_joints(q_default, leg)).z() + model().foot_radius() ==
                   reference()["standing"]["base_height_flat_ground"].as<double>(),
               boost::test_tools::tolerance(2e-5));
  }
}

BOOST_AUTO_TEST_CASE(joint_axes_at_zero_match_the_base_aligned_description) {
  const YAML::Node axes = reference()["kinematics"]["base_aligned_at_zero"]["joint_axes_in_base"];
  std::array<Mat3, sm::kNumBodies> R;
  std::array<Vec3, sm::kNumBodies> p;
  model().body_poses(sm::JointVector::Zero(), R, p);
  for (Leg leg : sm::kAllLegs) {
    const bool left = leg == Leg::kLF || leg == Leg::kLH;
    const Vec3 expected[3] = {vec3(axes[left ? "haa_left_legs" : "haa_right_legs"]), vec3(axes["hfe_all_legs"]),
                              vec3(axes["kfe_all_legs"])};
    for (int j = 0; j < 3; ++j) {
      const sm::Body& b = model().bodies()[sm::body_index(leg, j)];
      check_close(R[sm::body_index(leg, j)] * b.axis_joint, expected[j], 1e-15,
                  std::string(sm::leg_name(leg)) + " axis " + kJointKeys[j]);
    }
  }
}

BOOST_AUTO_TEST_CASE(link_inertias_rotated_to_base_axes_match_the_base_aligned_block) {
  // At q = 0 every link frame rotated into B axes gives the reference's base-aligned inertias (com' = R com,
  // I' = R I Rᵀ): an independent check of the joint frames and of the URDF reflections.
  const YAML::Node aligned = reference()["inertia_base_aligned_frames"];
  std::array<Mat3, sm::kNumBodies> R;
  std::array<Vec3, sm::kNumBodies> p;
  model().body_poses(sm::JointVector::Zero(), R, p);
  for (Leg leg : sm::kAllLegs)
    for (int j = 0; j < 3; ++j) {
      const int i = sm::body_index(leg, j);
      const YAML::Node n = aligned[std::string(kLinkKeys[j]) + (sm::is_front(leg) ? "_front" : "_hind")];
      const sm::RigidBodyInertia& b = model().bodies()[i].inertia;
      const std::string name = std::string(sm::leg_name(leg)) + " " + kLinkKeys[j];
      check_close(R[i] * b.com, vec3(n["com"]), 1e-15, name + " com");
      check_close(R[i] * b.inertia_com * R[i].transpose(), sm::test::inertia(n), 1e-15, name + " inertia");
    }
}

BOOST_AUTO_TEST_CASE(whole_body_com_and_composite_inertia_match_the_reference) {
  const YAML::Node wb = reference()["whole_body_derived"];
  const std::pair<const char*, sm::JointVector> poses[2] = {{"default_pose", sm::test::reference_default_pose()},
                                                            {"zero_pose_legs_straight", sm::JointVector::Zero()}};
  for (const auto& [key, q] : poses) {
    check_close(model().com(q), vec3(wb[key]["com_in_base"]), kHalfUlp5, std::string(key) + " com");
    const Mat3 inertia = model().composite_inertia(q);
    check_close(inertia, sm::test::inertia(wb[key]["composite_inertia_about_com_base_axes"]), kHalfUlp4,
                std::string(key) + " composite inertia");
    check_close(inertia, inertia.transpose(), 1e-12, std::string(key) + " symmetry");
  }
}
