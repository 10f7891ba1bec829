// steepwalk::control — the swing-leg joint law (eq. 10's swing branch) and the leg's own rigid-body dynamics it
// needs. Pure functions: noexcept, allocation-free.
//
// Why not the paper's K_sw = 300 N m/rad, D_sw = 6 N m s/rad on every joint (Table 1): a joint PD is a second-order
// loop whose bandwidth is set by the gains *and* the inertia they drive. The shin alone hangs on the knee
// (≈ 0.026 kg m² about KFE), so K_sw, D_sw make a knee loop of ω_n = √(300/0.026) ≈ 107 rad/s with its damping
// term crossing over at D_sw/I ≈ 230 rad/s. A real actuator's torque does not follow its command instantly: with
// a first-order torque lag T = 10 ms and 2–3 ms of sensing/computation delay the loop loses 67° + 36° of phase
// there, and the phase margin becomes negative: the swing knee oscillates (see docs/gait.md, "Swing-leg control").
// Scaling the gains by the leg's joint-space inertia M(q) gives every joint direction the same error dynamics
// ë + 2ζω ė + ω² e = 0, so one bandwidth ω, chosen below the actuator's, is stable for all of them; the
// feed-forward M(q) q̈_ref + g(q) (inverse dynamics of the leg along its minimum-jerk path) supplies the torque
// the trajectory needs, so the low-bandwidth feedback only corrects errors.
#pragma once

#include <steepwalk/control/config.hpp>
#include <steepwalk/model/hyq_model.hpp>

namespace steepwalk::control {

/// Joint-space inertia matrix of one leg's three links (hip assembly, upper leg, lower leg) with the trunk held
/// still, at q_leg: M (3×3, kg m², symmetric positive definite), T = ½ q̇ᵀ M q̇. From the model's link inertias
/// (M = Σ_k m_k J_v,kᵀ J_v,k + J_ω,kᵀ R_k I_k R_kᵀ J_ω,k over the links k, J of each link's CoM).
[[nodiscard]] Mat3 leg_mass_matrix(const model::HyqModel& model, model::Leg leg, const Vec3& q_leg) noexcept;
/// The same from the leg's kinematics at its configuration (its link frames; no forward kinematics of its own).
[[nodiscard]] Mat3 leg_mass_matrix(const model::HyqModel& model, model::Leg leg,
                                   const model::LegKinematics& k) noexcept;

/// Swing-leg joint torques of one leg, split as the controller reports them (tau = tau_ff + tau_pd).
struct SwingTorques {
  Vec3 tau_ff = Vec3::Zero();  ///< g(q) [+ M(q) q̈_ref with swing_feedforward], N m
  Vec3 tau_pd = Vec3::Zero();  ///< feedback, N m
};

/// The swing law selected by config.swing_gains for one leg out of stance (frames: joint space; gravity_B in B):
///  - kJointPd (Table 1): tau_ff = g(q) [+ M q̈_ref], tau_pd = K_sw (q_ref − q) + D_sw (q̇_ref − q̇);
///  - kInertiaScaled (default): tau_ff = g(q) + M(q) q̈_ref, tau_pd = M(q)[ω² (q_ref − q) + 2ζω (q̇_ref − q̇)]
///    with ω = swing_bandwidth_rad_s, ζ = swing_damping_ratio (M q̈_ref only with swing_feedforward).
[[nodiscard]] SwingTorques swing_leg_torques(const ControllerConfig& config, const model::HyqModel& model,
                                             model::Leg leg, const Vec3& q, const Vec3& qd, const Vec3& q_ref,
                                             const Vec3& qd_ref, const Vec3& qdd_ref, const Vec3& gravity_B) noexcept;
/// The same from the leg's kinematics at q (k) and its gravity torques g(q) (gravity_torques), as one tick shares
/// them (SW-TICK-003).
[[nodiscard]] SwingTorques swing_leg_torques(const ControllerConfig& config, const model::HyqModel& model,
                                             model::Leg leg, const model::LegKinematics& k, const Vec3& gravity_torques,
                                             const Vec3& qd, const Vec3& q_ref, const Vec3& qd_ref,
                                             const Vec3& qdd_ref) noexcept;

}  // namespace steepwalk::control
