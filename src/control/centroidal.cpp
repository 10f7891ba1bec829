// Centroidal PD laws and stance references (centroidal.hpp).
#include <steepwalk/control/centroidal.hpp>

#include <steepwalk/model/rotation.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace steepwalk::control {

Vec3 rotation_vector(const Mat3& R) noexcept { return model::rotation_vector(R); }

Vec6 desired_wrench(const ControllerConfig& gains, double mass_kg, const Mat3& inertia_W, const CentroidalState& state,
                    const CentroidalReference& ref) noexcept {
  Vec6 b;
  // Eq. 3 times m, plus the gravity compensation of eq. 1/5: m(ẍ^d − g_W).
  const Vec3 e_x = ref.com_W - state.com_W;
  const Vec3 de_x = ref.com_vel_W - state.com_vel_W;
  b.head<3>() =
      gains.kp_com.cwiseProduct(e_x) + gains.kd_com.cwiseProduct(de_x) + mass_kg * (ref.com_acc_W - kGravityW);
  // Eq. 4 times I_G: the rotation-vector error e(R_d R_bᵀ) and ω error, both in W.
  const Vec3 e_R = rotation_vector(ref.R_WB * state.R_WB.transpose());
  const Vec3 e_w = ref.omega_W - state.omega_W;
  b.tail<3>() = gains.kp_base.cwiseProduct(e_R) + gains.kd_base.cwiseProduct(e_w) + inertia_W * ref.omega_dot_W;
  return b;
}

Vec3 stance_foot_reference_B(const Vec3& foot_W, const Vec3& com_des_W, const Mat3& R_des_WB,
                             const Vec3& com_offset_B) noexcept {
  return R_des_WB.transpose() * (foot_W - com_des_W) + com_offset_B;
}

Vec3 stance_foot_velocity_B(const Vec3& foot_W, const Vec3& com_des_W, const Vec3& com_vel_des_W, const Mat3& R_des_WB,
                            const Vec3& omega_des_W) noexcept {
  // d/dt [R_dᵀ(p_W − x_d)] with Ṙ_d = [ω_d×] R_d and ṗ_W = 0.
  return -R_des_WB.transpose() * (com_vel_des_W + omega_des_W.cross(foot_W - com_des_W));
}

}  // namespace steepwalk::control
