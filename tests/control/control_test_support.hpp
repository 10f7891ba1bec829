// Shared pieces of the steepwalk::control tests: scene builders (the 50° groove of the paper's experiment, random
// centroidal scenes) and small helpers. Expected values in the tests come from the equations, never from the code
// under test.
#pragma once

#include <steepwalk/control/grf_optimizer.hpp>
#include <steepwalk/control/whole_body_controller.hpp>
#include <steepwalk/model/hyq_model.hpp>

#include "hyq.hpp"

#include <rapidcheck.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <ostream>
#include <stdexcept>

// Printable statuses for Boost.Test.
namespace steepwalk::qp {
inline std::ostream& operator<<(std::ostream& o, Status s) { return o << status_name(s); }
}  // namespace steepwalk::qp
namespace steepwalk::control {
inline std::ostream& operator<<(std::ostream& o, TickStatus s) { return o << tick_status_name(s); }
}  // namespace steepwalk::control

namespace steepwalk::control::test {

using model::Leg;

inline bool is_left(Leg l) { return l == Leg::kLF || l == Leg::kLH; }

/// Wall normal of the V-groove z = |y| tan θ under a foot at lateral position y (left wall for y > 0).
inline Vec3 groove_normal(double theta, bool left) {
  return left ? Vec3(0.0, -std::sin(theta), std::cos(theta)) : Vec3(0.0, std::sin(theta), std::cos(theta));
}

/// HyQ standing in a V-groove of wall inclination theta (rad): R = I, the feet at the default pose's x and y, each
/// foot's contact point (sphere centre − r·n) on its wall (n·c = r for the wall through the origin), the base height
/// chosen so the default pose's mean foot height is kept, the joint angles from IK. Desired = current; μ and the
/// bounds from the controller's config. Throws if the IK fails (the scene would be meaningless).
inline ControlInput groove_input(const WholeBodyController& wbc, double theta) {
  const model::HyqModel& m = wbc.model();
  ControlInput in = wbc.standing_input();
  const JointVector q0 = m.parameters().default_pose;
  const double r = m.foot_radius();
  std::array<Vec3, 4> target{};
  double h = 0.0;
  for (Leg l : model::kAllLegs) {
    const int i = static_cast<int>(l);
    const Vec3 p = m.foot_position(l, model::leg_joints(q0, l));
    const Vec3 n = groove_normal(theta, is_left(l));
    const double cz = (r - n.y() * p.y()) / n.z();  // n·(p.x, p.y, cz) = r
    target[static_cast<std::size_t>(i)] = Vec3(p.x(), p.y(), cz);
    h += (cz - p.z()) / 4.0;
    in.normal_W[static_cast<std::size_t>(i)] = n;
  }
  in.base_pos_W = Vec3(0.0, 0.0, h);
  for (Leg l : model::kAllLegs) {
    const int i = static_cast<int>(l);
    Vec3 q_leg;
    const Vec3 foot_B = target[static_cast<std::size_t>(i)] - in.base_pos_W;
    if (m.inverse_kinematics(l, foot_B, q_leg) != model::HyqModel::IkStatus::kOk)
      throw std::runtime_error("groove_input: IK failed");
    model::set_leg_joints(in.q, l, q_leg);
  }
  in.desired.com_W = in.base_pos_W + wbc.com_offset_B();
  in.desired.R_WB = Mat3::Identity();
  in.q_swing_ref = in.q;
  return in;
}

/// Contact point of a leg in W for an input (sphere centre − r·n).
inline Vec3 contact_point_W(const WholeBodyController& wbc, const ControlInput& in, Leg l) {
  const int i = static_cast<int>(l);
  const Vec3 n = in.normal_W[static_cast<std::size_t>(i)];
  return in.base_pos_W + in.R_WB * wbc.model().contact_point(l, model::leg_joints(in.q, l), in.R_WB.transpose() * n);
}

// ---- RapidCheck generators ----

/// Uniform double in [lo, hi] on a grid of 2^24 steps.
inline double gen_uniform(double lo, double hi) {
  constexpr int kSteps = 1 << 24;
  const int k = *rc::gen::inRange(0, kSteps + 1);
  return lo + (hi - lo) * static_cast<double>(k) / kSteps;
}

/// Uniform on the unit sphere (z uniform, azimuth uniform: Archimedes), no rejection loop.
inline Vec3 gen_unit() {
  const double z = gen_uniform(-1.0, 1.0);
  const double az = gen_uniform(-std::numbers::pi, std::numbers::pi);
  const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
  return Vec3(r * std::cos(az), r * std::sin(az), z);
}

/// A unit normal within max_tilt of +z.
inline Vec3 gen_normal(double max_tilt) {
  const double tilt = gen_uniform(0.0, max_tilt);
  const double az = gen_uniform(-std::numbers::pi, std::numbers::pi);
  return Vec3(std::sin(tilt) * std::cos(az), std::sin(tilt) * std::sin(az), std::cos(tilt));
}

inline Mat3 gen_rotation(double max_angle) {
  return Eigen::AngleAxisd(gen_uniform(0.0, max_angle), gen_unit()).toRotationMatrix();
}

/// A 3×3 matrix with singular values in [lo, hi] (a leg Jacobian, m/rad).
inline Mat3 gen_jacobian(double lo, double hi) {
  const Vec3 s(gen_uniform(lo, hi), gen_uniform(lo, hi), gen_uniform(lo, hi));
  return gen_rotation(std::numbers::pi) * s.asDiagonal() * gen_rotation(std::numbers::pi);
}

/// Quadruped-like contact positions relative to the CoM for legs LF, RF, LH, RH, shifted by a CoM offset.
inline Vec3 gen_contact_position(Leg l, const Vec3& com_offset) {
  const double sx = model::is_front(l) ? 1.0 : -1.0;
  const double sy = is_left(l) ? 1.0 : -1.0;
  return Vec3(sx * gen_uniform(0.25, 0.45), sy * gen_uniform(0.15, 0.40), gen_uniform(-0.7, -0.45)) - com_offset;
}

}  // namespace steepwalk::control::test
