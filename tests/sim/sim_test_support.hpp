// Shared helpers for the steepwalk::sim tests: random HyQ states drawn from a 64-bit seed (so a RapidCheck failure
// replays from the printed seed).
#pragma once

#include <steepwalk/model/hyq_model.hpp>
#include <steepwalk/sim/dynamics.hpp>

#include <draw.hpp>

#include <random>

namespace steepwalk::sim::testing {

struct RandomSource {
  std::mt19937_64 rng;
  explicit RandomSource(std::uint64_t seed) : rng(seed) {}
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
  Vec3 vec3(double scale) {
    std::uniform_real_distribution<double> u(-scale, scale);
    return steepwalk::test::draw_vec3(u, rng);
  }
  Eigen::Quaterniond quaternion() {
    std::normal_distribution<double> n(0.0, 1.0);
    Eigen::Quaterniond q = steepwalk::test::draw_quaternion(n, rng);
    q.normalize();
    return q;
  }
  /// Joint angles uniformly inside the model's limits (or ±range for a tree without model limits).
  // Writes in place: moving a temporary fixed-capacity vector makes g++ 12 report false -Wstringop-overflow.
  void joints(const MultibodyTree& tree, JointVec& q) {
    q.resize(tree.num_joints());
    for (int j = 0; j < tree.num_joints(); ++j) {
      const auto& jp = tree.joint(j);
      const double lo = std::max(jp.lower, -3.0);
      const double hi = std::min(jp.upper, 3.0);
      q[j] = uniform(lo, hi);
    }
  }
  /// A random state: orientation uniform on SO(3), base position within 1 m, joint angles within limits, base
  /// twist up to vel_scale (rad/s, m/s) and joint rates up to 3·vel_scale rad/s.
  State state(const MultibodyTree& tree, double vel_scale = 1.0) {
    State s = State::zero(tree);
    s.p_WB = vec3(1.0);
    s.quat_WB = quaternion();
    joints(tree, s.q);
    for (int k = 0; k < tree.num_dofs(); ++k) s.u[k] = uniform(-vel_scale, vel_scale) * (k < 6 ? 1.0 : 3.0);
    return s;
  }
};

inline DynamicsOptions pure_dynamics(bool gravity) {
  DynamicsOptions o;
  if (!gravity) o.gravity_W.setZero();
  o.joint_damping = false;
  o.joint_friction = false;
  o.joint_limits = false;
  return o;
}

}  // namespace steepwalk::sim::testing
