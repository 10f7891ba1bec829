// Shared pieces of the steepwalk::estimation tests: synthetic sensor frames built from the model alone (the
// inverse of the estimator's equations, so the truth is known exactly) and RapidCheck generators.
#pragma once

#include <rapidcheck.h>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "steepwalk/estimation/state_estimator.hpp"
#include "steepwalk/model/hyq_model.hpp"

namespace steepwalk::estimation::test {

using model::HyqModel;
using model::JointVector;
using model::Leg;

inline constexpr double kG = model::kStandardGravity;

/// Specific force in B of a base with world acceleration a_W (m/s²): R_WBᵀ (a_W − g_W).
inline Vec3 specific_force_B(const Mat3& R_WB, const Vec3& a_W) {
  return R_WB.transpose() * (a_W - HyqModel::standard_gravity_W());
}

/// Measured torques of a quasi-static leg carrying ground force f_W (W, on the foot): τ = g_leg − Jᵀ R_WBᵀ f_W.
inline Vec3 leg_torques(const HyqModel& m, Leg leg, const Vec3& q_leg, const Mat3& R_WB, const Vec3& f_W) {
  const Vec3 gravity_B = R_WB.transpose() * HyqModel::standard_gravity_W();
  return m.leg_gravity_torques(leg, q_leg, gravity_B) -
         m.foot_jacobian(leg, q_leg).transpose() * (R_WB.transpose() * f_W);
}

/// A frame with joint angles q, orientation R_WB, the given ground forces on the feet and a still base.
inline SensorFrame static_frame(const HyqModel& m, double t, const JointVector& q, const Mat3& R_WB,
                                const std::array<Vec3, kNumLegs>& f_W) {
  SensorFrame s;
  s.time_s = t;
  s.q = q;
  s.qd.setZero();
  for (Leg leg : model::kAllLegs) {
    model::set_leg_joints(s.tau, leg,
                          leg_torques(m, leg, model::leg_joints(q, leg), R_WB, f_W[static_cast<std::size_t>(leg)]));
  }
  s.quat_WB = Eigen::Quaterniond(R_WB);
  s.gyro_B.setZero();
  s.acc_B = specific_force_B(R_WB, Vec3::Zero());
  return s;
}

/// The weight m g shared equally by the four feet, vertical.
inline std::array<Vec3, kNumLegs> standing_forces(const HyqModel& m) {
  std::array<Vec3, kNumLegs> f;
  f.fill(Vec3(0.0, 0.0, m.total_mass() * kG / kNumLegs));
  return f;
}

inline std::array<Vec3, kNumLegs> flat_normals() {
  std::array<Vec3, kNumLegs> n;
  n.fill(Vec3::UnitZ());
  return n;
}

// ---- RapidCheck generators ----

/// Uniform double in [lo, hi] on a grid of 2^20 steps (RapidCheck has no ranged double generator).
inline double gen_uniform(double lo, double hi) {
  constexpr int kSteps = 1 << 20;
  const int k = *rc::gen::inRange(0, kSteps + 1);
  return lo + (hi - lo) * static_cast<double>(k) / static_cast<double>(kSteps);
}

inline Vec3 gen_vec3(double lo, double hi) {
  return Vec3(gen_uniform(lo, hi), gen_uniform(lo, hi), gen_uniform(lo, hi));
}

/// Unit vector, uniform over the sphere.
inline Vec3 gen_unit_vector() {
  const double z = gen_uniform(-1.0, 1.0);
  const double phi = gen_uniform(-std::numbers::pi, std::numbers::pi);
  const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
  return Vec3(r * std::cos(phi), r * std::sin(phi), z);
}

/// Rotation about a random axis by an angle in [−max_angle, max_angle].
inline Mat3 gen_rotation(double max_angle = std::numbers::pi) {
  return model::rotation_about_axis(gen_unit_vector(), gen_uniform(-max_angle, max_angle));
}

/// Joint angles within the limits shrunk by margin (rad).
inline JointVector gen_joint_vector(const HyqModel& m, double margin) {
  JointVector q;
  for (Leg leg : model::kAllLegs) {
    const Vec3 lo = m.joint_lower(leg);
    const Vec3 hi = m.joint_upper(leg);
    model::set_leg_joints(q, leg,
                          Vec3(gen_uniform(lo[0] + margin, hi[0] - margin), gen_uniform(lo[1] + margin, hi[1] - margin),
                               gen_uniform(lo[2] + margin, hi[2] - margin)));
  }
  return q;
}

}  // namespace steepwalk::estimation::test
