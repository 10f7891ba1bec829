// HyQ's numbers. Every block names its source key from shared/hyq/hyq_model.yaml / PROVENANCE.md:
//   S1  iit-DLSLab/hyq-description @ f95d651: urdfs/common.xacro (distances, masses, CoMs, inertias, limits),
//       urdfs/leg/leg.urdf.xacro (joint frames, sign reflections, foot sphere, damping), robots/hyq.urdf.xacro
//       (leg placement and reflect_* / knee_bent_backward flags), yarf/hyq.yarf (default_pose)
//   S2  C. Semini, "HyQ-Robot: Standard Definition for Joint Angles and Kinematic Parameters", V4.0, 2017
//       (lever geometry p.7, front/hind angle mirror p.4)
// The xacro expressions are evaluated here by hand (reflections applied); hyq_model.yaml lists the same expanded
// values (urdf_joints, inertia_urdf_link_frames, joint_limits), and tests/model checks this file against it.
#include <numbers>

#include "steepwalk/model/hyq_model.hpp"

namespace steepwalk::model {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

// S1 common.xacro "standard distances".
constexpr double kDLr = 0.414;
constexpr double kDFh = 0.747;
constexpr double kHipassemblyLength = 0.08;
constexpr double kUpperlegLength = 0.35;
constexpr double kLowerlegLength = 0.341;  // current value since S1h c11fe85 (2018-08-17)

Mat3 urdf_inertia(double ixx, double iyy, double izz, double ixy, double ixz, double iyz) {
  Mat3 inertia;
  inertia << ixx, ixy, ixz,  //
      ixy, iyy, iyz,         //
      ixz, iyz, izz;
  return inertia;
}

// S1 robots/hyq.urdf.xacro hyq_leg arguments.
struct LegFlags {
  double origin_x, origin_y, origin_yaw;  // HAA origin xyz = (x, y, 0), rpy = (0, π/2, yaw)
  double reflect_hip, reflect_upper, reflect_front;
  int knee_bent_backward;
};

LegParameters make_leg(const LegFlags& f) {
  LegParameters leg;
  // S1 leg.urdf.xacro joint origins (HAA origin from hyq.urdf.xacro); each joint rotates about its local z.
  leg.joint_origin[0] = {Vec3(f.origin_x, f.origin_y, 0.0), Vec3(0.0, kPi / 2.0, f.origin_yaw)};
  leg.joint_origin[1] = {Vec3(kHipassemblyLength, 0.0, 0.0), Vec3(f.reflect_upper * kPi / 2.0, 0.0, 0.0)};
  leg.joint_origin[2] = {Vec3(kUpperlegLength, 0.0, 0.0), Vec3::Zero()};
  leg.joint_axis = {Vec3::UnitZ(), Vec3::UnitZ(), Vec3::UnitZ()};
  leg.foot_origin = {Vec3(kLowerlegLength, 0.0, 0.0), Vec3(kPi / 2.0, 0.0, -kPi / 2.0)};

  // S1 common.xacro inertial values with the reflections of leg.urdf.xacro.
  const double rh = f.reflect_hip;
  const double rf = f.reflect_front;
  leg.link_inertia[0] = {2.93, Vec3(0.04263, rh * 0.0, rh * 0.16931),
                         urdf_inertia(0.05071, 0.05486, 0.00571, rh * -0.00004, rh * -0.00159, -0.00005)};
  leg.link_inertia[1] = {2.638, Vec3(0.15074, -rf * 0.02625, 0.0),
                         urdf_inertia(0.00368, 0.02719, 0.02811, rf * -0.00302, rf * 0.0001, 0.00002)};
  leg.link_inertia[2] = {0.881, Vec3(0.1254, rf * 0.00004, rf * -0.0001),
                         urdf_inertia(0.00047, 0.01256, 0.01233, rf * 0.00006, rf * -0.00001, 0.0)};

  // S1 common.xacro kin limits in deg ("sign ref is RH leg"); leg.urdf.xacro mirrors HFE/KFE when
  // knee_bent_backward = 1 (front legs). Identical to S2 p.4.
  constexpr double kHaaMin = -70.0, kHaaMax = 25.0, kHfeMin = -70.0, kHfeMax = 50.0, kKfeMin = 20.0, kKfeMax = 140.0;
  const bool backward = f.knee_bent_backward == 1;
  leg.position_lower = Vec3(kHaaMin, backward ? -kHfeMax : kHfeMin, backward ? -kKfeMax : kKfeMin) * kDeg;
  leg.position_upper = Vec3(kHaaMax, backward ? -kHfeMin : kHfeMax, backward ? -kKfeMin : kKfeMax) * kDeg;

  // S1 common.xacro haa/hfe/kfe_limit = 150; leg.urdf.xacro velocity 12, damping 0.1, friction 0.
  leg.effort_limit_Nm = Vec3::Constant(150.0);
  leg.velocity_limit = Vec3::Constant(12.0);
  leg.damping = Vec3::Constant(0.1);
  leg.friction_Nm = Vec3::Zero();

  // S2 p.4/p.7: the lever geometry is drawn for the RH leg; front-leg angles are the mirror (θ = −q).
  leg.lever_theta_sign = backward ? -1.0 : 1.0;
  return leg;
}

}  // namespace

ModelParameters ModelParameters::hyq() {
  ModelParameters p;
  // S1 trunk.urdf.xacro + common.xacro "Trunk with hydraulic system".
  p.trunk = {58.96, Vec3(0.01, 0.0, 0.00358),
             urdf_inertia(1.5725937, 8.5015928, 9.1954911, 0.028375, -0.203139, -0.004462)};

  // S1 robots/hyq.urdf.xacro: origin xyz (±d_fh/2, ±d_lr/2, 0), rpy (0, π/2, π for left legs / 0 for right legs).
  p.legs[static_cast<int>(Leg::kLF)] = make_leg({kDFh / 2.0, kDLr / 2.0, kPi, 1.0, 1.0, 1.0, 1});
  p.legs[static_cast<int>(Leg::kRF)] = make_leg({kDFh / 2.0, -kDLr / 2.0, 0.0, -1.0, -1.0, 1.0, 1});
  p.legs[static_cast<int>(Leg::kLH)] = make_leg({-kDFh / 2.0, kDLr / 2.0, kPi, -1.0, 1.0, -1.0, 0});
  p.legs[static_cast<int>(Leg::kRH)] = make_leg({-kDFh / 2.0, -kDLr / 2.0, 0.0, 1.0, -1.0, -1.0, 0});

  // S1 leg.urdf.xacro foot collision sphere (S2 p.6 rounds it to 0.02).
  p.foot_radius = 0.02175;

  // S2 p.7 lever geometry: the LeverGeometry defaults are the S2 values.
  p.lever = LeverGeometry{};
  p.torque_limit_model = TorqueLimitModel::kUrdfConstant;
  p.cylinder_force_max_N = 3333.0;  // ASSUMPTION (hyq_model.yaml torque_limit_model): 150 N m / 0.045 m

  // S1 yarf/hyq.yarf default_pose (= S3 hyq.srdf "standing").
  p.default_pose << -0.2, 0.75, -1.5,  // LF
      -0.2, 0.75, -1.5,                // RF
      -0.2, -0.75, 1.5,                // LH
      -0.2, -0.75, 1.5;                // RH
  return p;
}

}  // namespace steepwalk::model
