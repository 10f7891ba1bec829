// ModelParameters validation: every bad value makes HyqModel's constructor throw std::invalid_argument whose message
// names the offending key (and value); the sourced defaults are accepted.
#define BOOST_TEST_MODULE model_parameters
#define BOOST_TEST_DYN_LINK
#include <boost/test/unit_test.hpp>

#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "steepwalk/model/hyq_model.hpp"

namespace sm = steepwalk::model;
using sm::Leg;
using sm::Mat3;
using sm::ModelParameters;
using sm::Vec3;

namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

sm::LegParameters& leg(ModelParameters& p, Leg l) { return p.legs[static_cast<int>(l)]; }

struct Case {
  std::string name;
  std::function<void(ModelParameters&)> corrupt;
  std::vector<std::string> message_parts;  // each must appear in the exception message
};

void check_rejected(const Case& c) {
  BOOST_TEST_CONTEXT(c.name) {
    ModelParameters p = ModelParameters::hyq();
    c.corrupt(p);
    try {
      const sm::HyqModel model(p);
      BOOST_ERROR("accepted invalid parameters");
    } catch (const std::invalid_argument& e) {
      const std::string what = e.what();
      for (const std::string& part : c.message_parts)
        BOOST_TEST(what.find(part) != std::string::npos, "message \"" << what << "\" lacks \"" << part << "\"");
    }
  }
}

}  // namespace

BOOST_AUTO_TEST_CASE(sourced_defaults_are_valid) {
  BOOST_CHECK_NO_THROW(sm::HyqModel{});
  ModelParameters p = ModelParameters::hyq();
  p.torque_limit_model = sm::TorqueLimitModel::kLeverArm;
  BOOST_CHECK_NO_THROW(sm::HyqModel{p});
  BOOST_TEST((sm::HyqModel{p}.parameters().torque_limit_model == sm::TorqueLimitModel::kLeverArm));
}

BOOST_AUTO_TEST_CASE(invalid_parameters_are_rejected_with_the_key_in_the_message) {
  const std::vector<Case> cases = {
      {"negative link mass",
       [](ModelParameters& p) { leg(p, Leg::kLF).link_inertia[1].mass = -1.0; },
       {"legs.LF.link_inertia.upperleg.mass", "-1", "> 0"}},
      {"zero trunk mass", [](ModelParameters& p) { p.trunk.mass = 0.0; }, {"trunk.mass", "= 0"}},
      {"NaN mass",
       [](ModelParameters& p) { leg(p, Leg::kRH).link_inertia[2].mass = kNan; },
       {"legs.RH.link_inertia.lowerleg.mass", "nan"}},
      {"non positive definite inertia",
       [](ModelParameters& p) { p.trunk.inertia_com(0, 0) = -1.5725937; },
       {"trunk.inertia_com", "positive definite"}},
      {"asymmetric inertia",
       [](ModelParameters& p) { leg(p, Leg::kRF).link_inertia[0].inertia_com(0, 1) = 0.01; },
       {"legs.RF.link_inertia.hipassembly.inertia_com", "symmetric"}},
      {"triangle inequality",
       [](ModelParameters& p) { leg(p, Leg::kLH).link_inertia[1].inertia_com = Vec3(0.001, 0.001, 0.01).asDiagonal(); },
       {"legs.LH.link_inertia.upperleg.inertia_com", "triangle"}},
      {"NaN in an inertia", [](ModelParameters& p) { p.trunk.inertia_com(2, 1) = kNan; }, {"trunk.inertia_com[2][1]"}},
      {"NaN CoM",
       [](ModelParameters& p) { leg(p, Leg::kLF).link_inertia[0].com.y() = kNan; },
       {"legs.LF.link_inertia.hipassembly.com[1]", "nan"}},
      {"lower above upper",
       [](ModelParameters& p) { leg(p, Leg::kRH).position_lower[2] = 2.5; },
       {"legs.RH.position_lower.KFE", "2.5", "position_upper.KFE"}},
      {"equal limits",
       [](ModelParameters& p) { leg(p, Leg::kLF).position_lower[0] = leg(p, Leg::kLF).position_upper[0]; },
       {"legs.LF.position_lower.HAA"}},
      {"NaN limit",
       [](ModelParameters& p) { leg(p, Leg::kRF).position_upper[1] = kNan; },
       {"legs.RF.position_upper.HFE", "nan"}},
      {"limit beyond pi",
       [](ModelParameters& p) { leg(p, Leg::kLH).position_upper[0] = 4.0; },
       {"legs.LH.position.HAA", "[-pi, pi]"}},
      {"NaN joint origin",
       [](ModelParameters& p) { leg(p, Leg::kLH).joint_origin[1].xyz.x() = kNan; },
       {"legs.LH.joint_origin.HFE.xyz[0]", "nan"}},
      {"infinite rpy",
       [](ModelParameters& p) { leg(p, Leg::kRF).joint_origin[0].rpy.z() = std::numeric_limits<double>::infinity(); },
       {"legs.RF.joint_origin.HAA.rpy[2]", "inf"}},
      {"non-unit axis",
       [](ModelParameters& p) { leg(p, Leg::kRH).joint_axis[2] = Vec3(0.0, 0.0, 2.0); },
       {"legs.RH.joint_axis.KFE", "unit"}},
      {"NaN foot origin",
       [](ModelParameters& p) { leg(p, Leg::kLF).foot_origin.xyz.z() = kNan; },
       {"legs.LF.foot_origin.xyz[2]"}},
      {"negative foot radius", [](ModelParameters& p) { p.foot_radius = -0.02; }, {"foot_radius", "-0.02"}},
      {"NaN foot radius", [](ModelParameters& p) { p.foot_radius = kNan; }, {"foot_radius", "nan"}},
      {"zero effort",
       [](ModelParameters& p) { leg(p, Leg::kLH).effort_limit_Nm[1] = 0.0; },
       {"legs.LH.effort_limit_Nm.HFE"}},
      {"negative damping",
       [](ModelParameters& p) { leg(p, Leg::kRF).damping[0] = -0.1; },
       {"legs.RF.damping.HAA", "-0.1"}},
      {"negative cylinder force",
       [](ModelParameters& p) { p.cylinder_force_max_N = -3333.0; },
       {"cylinder_force_max_N", "-3333"}},
      {"zero lever", [](ModelParameters& p) { p.lever.b1 = 0.0; }, {"lever.b1"}},
      {"NaN lever angle", [](ModelParameters& p) { p.lever.eps22 = kNan; }, {"lever.eps22"}},
      {"bad lever sign",
       [](ModelParameters& p) { leg(p, Leg::kLF).lever_theta_sign = 0.5; },
       {"legs.LF.lever_theta_sign", "0.5"}},
      {"unknown torque model",
       [](ModelParameters& p) { p.torque_limit_model = static_cast<sm::TorqueLimitModel>(7); },
       {"torque_limit_model", "7"}},
      {"default pose outside the limits",
       [](ModelParameters& p) { p.default_pose[5] = 1.5; },
       {"default_pose[5]", "1.5", "outside"}},
      {"NaN default pose", [](ModelParameters& p) { p.default_pose[0] = kNan; }, {"default_pose[0]", "nan"}},
      {"leg not planar (IK structure)",
       [](ModelParameters& p) { leg(p, Leg::kRF).joint_origin[2].xyz.z() = 0.05; },
       {"legs.RF", "HFE->KFE", "planar"}},
      {"KFE not parallel to HFE (IK structure)",
       [](ModelParameters& p) { leg(p, Leg::kLH).joint_origin[2].rpy.x() = 0.3; },
       {"legs.LH.joint_axis", "KFE must be parallel"}},
  };
  for (const Case& c : cases) check_rejected(c);
}
