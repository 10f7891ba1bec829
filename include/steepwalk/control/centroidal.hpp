// steepwalk::control — the centroidal PD laws (eq. 3–4), the desired wrench b of eq. 5, and the closed-form
// stance-leg references of Sec. 3.1 (eq. 11). Pure functions: noexcept, allocation-free.
//
// Frames: every vector is in the world frame W unless its name ends in _B. Orientation errors and angular
// velocities are in W: e_R is the rotation vector of R_d R_bᵀ, a rotation of W, so its axis is a W vector.
#pragma once

#include <steepwalk/control/config.hpp>

namespace steepwalk::control {

/// Gravity of the world frame, m/s² (the paper's "+g" in eq. 1 is the upward vector −g_W).
// NOLINTNEXTLINE(cert-err58-cpp): Eigen's fixed-size constructor neither allocates nor throws
inline const Vec3 kGravityW{0.0, 0.0, -9.81};

/// Rotation vector (axis·angle, angle ∈ [0, π]) of a rotation matrix: the e(·) of eq. 4. Accurate near 0 and π.
[[nodiscard]] Vec3 rotation_vector(const Mat3& R) noexcept;

/// Measured centroidal state (W).
struct CentroidalState {
  Vec3 com_W = Vec3::Zero();      ///< x_com, m
  Vec3 com_vel_W = Vec3::Zero();  ///< ẋ_com, m/s
  Mat3 R_WB = Mat3::Identity();   ///< R_b: base → world
  Vec3 omega_W = Vec3::Zero();    ///< ω_b, rad/s, in W
};

/// Desired centroidal motion (W).
struct CentroidalReference {
  Vec3 com_W = Vec3::Zero();        ///< x^d_com, m
  Vec3 com_vel_W = Vec3::Zero();    ///< ẋ^d_com, m/s
  Vec3 com_acc_W = Vec3::Zero();    ///< ẍ^d_com, m/s² (feed-forward)
  Mat3 R_WB = Mat3::Identity();     ///< R^d_b: desired base → world
  Vec3 omega_W = Vec3::Zero();      ///< ω^d_b, rad/s, in W
  Vec3 omega_dot_W = Vec3::Zero();  ///< ω̇^d_b, rad/s², in W (feed-forward)
};

/// Desired wrench of eq. 5 with the PD laws of eq. 3–4 multiplied through by m and I_G (SW-CTRL-003):
///     b = [K_pcom e_x + K_dcom ė_x + m(ẍ^d − g_W) ;  K_pbase e_R + K_dbase e_ω + I_G ω̇^d]   (6: N; N m about the CoM)
/// with e_x = x^d − x, ė_x = ẋ^d − ẋ, e_R = rotation_vector(R_d R_bᵀ), e_ω = ω^d − ω, all in W, and gains
/// expressed in W axes (they are diagonal; the defaults are invariant under rotations about z).
/// @param inertia_W  I_G in W axes (3×3, kg m²), i.e. R_b I_B R_bᵀ.
[[nodiscard]] Vec6 desired_wrench(const ControllerConfig& gains, double mass_kg, const Mat3& inertia_W,
                                  const CentroidalState& state, const CentroidalReference& ref) noexcept;

/// Sec. 3.1 in closed form: the foot position in B that keeps a world-fixed foot foot_W where it is when the base
/// is at the desired pose, p_B = R_dᵀ(p_W − x^d_com) + Bx_com (eq. 11 integrates the same thing; as printed it
/// lacks a minus sign). com_offset_B is Bx_com.
[[nodiscard]] Vec3 stance_foot_reference_B(const Vec3& foot_W, const Vec3& com_des_W, const Mat3& R_des_WB,
                                           const Vec3& com_offset_B) noexcept;

/// Time derivative of stance_foot_reference_B for a world-fixed foot (the corrected eq. 11):
/// ṗ_B = −R_dᵀ(ẋ^d_com + ω^d × (p_W − x^d_com)).
[[nodiscard]] Vec3 stance_foot_velocity_B(const Vec3& foot_W, const Vec3& com_des_W, const Vec3& com_vel_des_W,
                                          const Mat3& R_des_WB, const Vec3& omega_des_W) noexcept;

}  // namespace steepwalk::control
