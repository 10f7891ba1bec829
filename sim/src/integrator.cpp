#include "steepwalk/sim/integrator.hpp"

#include <cmath>

namespace steepwalk::sim {
namespace {

using Vec4 = Eigen::Vector4d;

// Quaternion coefficients in Eigen's storage order (x, y, z, w).
Vec4 coeffs(const Eigen::Quaterniond& q) noexcept { return q.coeffs(); }
Eigen::Quaterniond from_coeffs(const Vec4& c) noexcept { return Eigen::Quaterniond(c[3], c[0], c[1], c[2]); }

// d quat / dt = ½ quat ⊗ (0, ω_B) for the body-frame angular velocity.
Vec4 quat_rate(const Eigen::Quaterniond& q, const Vec3& w_B) noexcept {
  const Eigen::Quaterniond wq(0.0, w_B.x(), w_B.y(), w_B.z());
  return 0.5 * (q * wq).coeffs();
}

}  // namespace

void integrate_configuration(State& s, const GenVector& u, double h) noexcept {
  const Eigen::Quaterniond quat = s.quat_WB.normalized();
  s.p_WB += h * (quat * Vec3(u.segment<3>(3)));
  const Vec3 w_B = u.head<3>();
  const double angle = w_B.norm() * h;
  if (angle > 0.0) s.quat_WB = quat * Eigen::Quaterniond(Eigen::AngleAxisd(angle, w_B.normalized()));
  s.quat_WB.normalize();
  const int nj = static_cast<int>(s.q.size());
  s.q += h * u.tail(nj);
}

void semi_implicit_euler_step(Dynamics& dyn, State& s, const JointVec& tau, std::span<const ExternalForce> f_ext,
                              double h) noexcept {
  GenVector udot;
  dyn.accelerations(s, tau, f_ext, udot);
  s.u += h * udot;
  const GenVector u = s.u;
  integrate_configuration(s, u, h);
}

void rk4_step(Dynamics& dyn, State& s, const JointVec& tau, std::span<const ExternalForce> f_ext, double h) noexcept {
  const int nj = static_cast<int>(s.q.size());
  const State s0 = s;
  State si = s;
  Vec3 dp[4];
  Vec4 dquat[4];
  JointVec dq[4];
  GenVector du[4];
  for (int k = 0; k < 4; ++k) {
    if (k > 0) {
      const double c = k == 3 ? h : 0.5 * h;
      si.p_WB = s0.p_WB + c * dp[k - 1];
      si.quat_WB = from_coeffs(coeffs(s0.quat_WB) + c * dquat[k - 1]);
      si.q = s0.q + c * dq[k - 1];
      si.u = s0.u + c * du[k - 1];
    }
    const Eigen::Quaterniond qn = si.quat_WB.normalized();
    dp[k] = qn * Vec3(si.u.segment<3>(3));
    dquat[k] = quat_rate(si.quat_WB, si.u.head<3>());
    dq[k] = si.u.tail(nj);
    dyn.accelerations(si, tau, f_ext, du[k]);
  }
  const double w = h / 6.0;
  s.p_WB = s0.p_WB + w * (dp[0] + 2.0 * dp[1] + 2.0 * dp[2] + dp[3]);
  s.quat_WB = from_coeffs(coeffs(s0.quat_WB) + w * (dquat[0] + 2.0 * dquat[1] + 2.0 * dquat[2] + dquat[3]));
  s.quat_WB.normalize();
  s.q = s0.q + w * (dq[0] + 2.0 * dq[1] + 2.0 * dq[2] + dq[3]);
  s.u = s0.u + w * (du[0] + 2.0 * du[1] + 2.0 * du[2] + du[3]);
}

void integrate_period(Dynamics& dyn, State& s, const JointVec& tau, std::span<const ExternalForce> f_ext,
                      double period, int substeps, IntegratorKind kind) noexcept {
  const int n = substeps < 1 ? 1 : substeps;
  const double h = period / n;
  for (int k = 0; k < n; ++k) {
    if (kind == IntegratorKind::kRk4) {
      rk4_step(dyn, s, tau, f_ext, h);
    } else {
      semi_implicit_euler_step(dyn, s, tau, f_ext, h);
    }
  }
}

}  // namespace steepwalk::sim
