// steepwalk::sim integrators — time stepping of the floating-base State (dynamics.hpp).
//
//  - Semi-implicit (symplectic) Euler, the simulator's scheme: u⁺ = u + h u̇(x), then the configuration moves
//    with the new velocity: q⁺ = q + h q̇⁺, p⁺ = p + h R v_B⁺, quat⁺ = quat ⊗ exp(h ω_B⁺ / 2) (the exact rotation
//    by the body angular velocity, so the quaternion stays on the unit sphere up to round-off; it is still
//    renormalised). First order; it keeps stiff contact springs stable at h ω < 2 and costs one ABA per step.
//  - Classical RK4 on (p, quat coefficients, q, u) with the quaternion renormalised after the step: fourth
//    order, four ABA calls per step; used where a test needs the accuracy (the 10 s energy drift and the MuJoCo
//    trajectory comparison) and available as an option for contact-free runs.
// Torques and external forces are held constant over a step. Everything is noexcept and allocation-free.
#pragma once

#include "steepwalk/sim/dynamics.hpp"

#include <span>

namespace steepwalk::sim {

enum class IntegratorKind : int { kSemiImplicitEuler = 0, kRk4 = 1 };

/// Moves the configuration of s by velocity u (6 + n_j) over h seconds (base: exact exponential of the body
/// twist's angular part, translation along R v_B; joints: q += h q̇). u is not written to s.
void integrate_configuration(State& s, const GenVector& u, double h) noexcept;

/// One semi-implicit Euler step of h seconds under joint torques tau (n_j) and f_ext; passive joint forces
/// and gravity as dyn.options() say.
void semi_implicit_euler_step(Dynamics& dyn, State& s, const JointVec& tau, std::span<const ExternalForce> f_ext,
                              double h) noexcept;

/// One classical RK4 step of h seconds (same inputs).
void rk4_step(Dynamics& dyn, State& s, const JointVec& tau, std::span<const ExternalForce> f_ext, double h) noexcept;

/// One control period of `period` seconds split into `substeps` equal steps of the chosen scheme (substeps ≥ 1;
/// a non-positive value is treated as 1).
void integrate_period(Dynamics& dyn, State& s, const JointVec& tau, std::span<const ExternalForce> f_ext,
                      double period, int substeps, IntegratorKind kind) noexcept;

}  // namespace steepwalk::sim
