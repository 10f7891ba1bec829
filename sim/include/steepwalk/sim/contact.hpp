// steepwalk::sim contact — compliant normal contact and Coulomb friction with real stick–slip between the robot's
// collision shapes and a Terrain.
//
// Shapes: every collision shape is reduced to contact spheres on bodies (centre in the body frame, radius): a foot
// is one sphere; a capsule (thigh, shin) is the two spheres at its segment ends, exact against planar terrain since
// a capsule's distance to a plane is smallest at an end; a box (trunk) is its 8 corners (radius 0).
//
// Normal force (per sphere and terrain feature): penetration δ = r − d (d = signed distance of the centre) and its
// rate δ̇ = −v_n (v_n = normal velocity of the body's material point at the contact); a linear spring–damper
//     f_n = max(0, k_n δ + b_n δ̇)   (δ > 0),
// clamped at zero so the ground never pulls (the contact opens when the damper would pull, which lowers the
// restitution below the unclamped value e = exp(−ζπ/√(1−ζ²)), ζ = b_n / (2√(k_n m))). The force acts at the
// surface point nearest the centre, c − d n.
//
// Friction (stick–slip with a tangential spring–damper "anchor"): each (sphere, feature) pair carries a tangential
// displacement s, the integral of the material point's tangential velocity v_t while in contact (rolling does not
// stretch it). The trial force is f = −k_t s − b_t v_t. If |f| ≤ μ_s f_n the contact sticks and f is applied: the
// spring holds the point at its anchor, so a sticking contact does not creep (its position error is bounded by the
// static deflection |f|/k_t, with no drift). Otherwise it slides: f = μ_k f_n f/|f| and s is reset to −f/k_t (the
// anchor follows the point), so the sliding force is exactly kinetic Coulomb friction. The contact returns to
// sticking when the trial force falls back inside the static cone. When contact is lost, s is cleared.
//
// Parameters (ContactParameters defaults) and stability: k_n = k_t = 1e5 N/m, b_n = b_t = 300 N s/m. The lightest
// mass a contact sees is m ≈ 0.25 kg (a lower leg about its knee, I ≈ 0.03 kg m² at 0.34 m); there ω² = k/m ≈
// 4e5 1/s² and c = b/m ≈ 1200 1/s. Semi-implicit Euler on x'' = −ω² x − c x' has the step matrix
// [[1 − hc, −hω²], [h(1 − hc), 1 − h²ω²]] (trace 2 − hc − h²ω², determinant 1 − hc), so by Jury's test it is
// stable iff hc < 2 and h²ω² + 2hc < 4: h < 1.36 ms here. The simulator's default is one step per 1 ms control
// period (h = 1 ms, h²ω² + 2hc = 2.8; MuJoCo's time step in the benchmark is the same 1 ms); `substeps` = 2
// (h = 0.5 ms, 1.3) buys margin at twice the cost. The 50° groove walk gives the same result at 1 and 2 substeps
// (docs/performance.md, "Simulator"). Measured: with b = 1000 N s/m (h·c = 4 at 1 ms, 2 at 0.5 ms) the groove
// stand diverges at 1 and 2 substeps, as the bound predicts.
// HyQ's standing load (~210 N per foot) penetrates ~2 mm.
// Everything after construction is noexcept and allocation-free.
#pragma once

#include "steepwalk/sim/dynamics.hpp"
#include "steepwalk/sim/terrain.hpp"

#include <array>
#include <span>
#include <vector>

namespace steepwalk::sim {

inline constexpr int kMaxContactSpheres = 32;
inline constexpr int kMaxContactSlots = kMaxContactSpheres * kMaxTerrainFeatures;

struct ContactParameters {
  double stiffness_normal = 1.0e5;       ///< k_n, N/m
  double damping_normal = 300.0;         ///< b_n, N s/m
  double stiffness_tangential = 1.0e5;   ///< k_t, N/m
  double damping_tangential = 300.0;     ///< b_t, N s/m
  double mu_static = 1.0;                ///< μ_s: sticking while |f_t| ≤ μ_s f_n
  double mu_kinetic = 1.0;               ///< μ_k ≤ μ_s: sliding force μ_k f_n
};

/// A contact sphere on a body: centre in the body frame (m), radius (m, ≥ 0).
struct ContactSphere {
  int body = 0;
  Vec3 center_B = Vec3::Zero();
  double radius = 0.0;
};

/// Ground truth of one (sphere, feature) contact after the last compute().
struct ContactState {
  bool active = false;
  bool sliding = false;
  int sphere = -1;
  int feature = -1;
  double penetration = 0.0;     ///< δ, m
  Vec3 point_W = Vec3::Zero();  ///< where the force acts
  Vec3 normal_W = Vec3::UnitZ();
  Vec3 force_W = Vec3::Zero();  ///< force of the ground on the body, N
  Vec3 tangential_displacement_W = Vec3::Zero();  ///< s, m
};

/// HyQ's collision spheres: 4 feet (model radius, at foot_offset), thigh and shin capsules (2 spheres each) and the
/// trunk box (8 corners). Sizes that the model does not carry are ASSUMPTIONS: thigh capsule radius 0.04 m from
/// the HFE to the KFE origin; shin capsule radius 0.02 m from the KFE origin to 0.06 m short of the foot centre
/// along the shin (so the foot sphere makes the tip contact); trunk box ±(hip x + 0.10) × ±(hip y − 0.02) ×
/// [−0.10, +0.08] m in B. Foot spheres come first, in leg order (sphere k = foot of leg k).
std::vector<ContactSphere> hyq_contact_spheres(const model::HyqModel& model);

class ContactModel {
 public:
  /// @throws std::invalid_argument: more than kMaxContactSpheres spheres, a negative or non-finite radius, a body
  /// index outside [0, max_body), a non-positive stiffness, a negative damping, μ_k > μ_s or a negative μ.
  ContactModel(std::span<const ContactSphere> spheres, const Terrain& terrain, const ContactParameters& params,
               int max_body);

  [[nodiscard]] const Terrain& terrain() const noexcept { return terrain_; }
  [[nodiscard]] const ContactParameters& parameters() const noexcept { return params_; }
  [[nodiscard]] int num_spheres() const noexcept { return num_spheres_; }
  [[nodiscard]] const ContactSphere& sphere(int k) const noexcept { return spheres_[k]; }

  /// Contact forces for the body poses and velocities of dyn's last kinematic pass (call dyn.kinematics(s)
  /// first), advancing the tangential springs by h seconds. Writes the active forces to `forces` and returns a
  /// view of them (valid until the next call).
  std::span<const ExternalForce> compute(const Dynamics& dyn, double h) noexcept;

  /// Forgets every anchor (all contacts open).
  void reset() noexcept;

  /// The (sphere, feature) slots: slot = sphere·kMaxTerrainFeatures + feature.
  [[nodiscard]] const ContactState& slot(int k) const noexcept { return slots_[k]; }
  [[nodiscard]] int num_slots() const noexcept { return num_spheres_ * kMaxTerrainFeatures; }
  /// Sum of the active contact forces of sphere k (N, W).
  [[nodiscard]] Vec3 sphere_force_W(int k) const noexcept;

 private:
  Terrain terrain_;
  ContactParameters params_;
  int num_spheres_ = 0;
  std::array<ContactSphere, kMaxContactSpheres> spheres_{};
  std::array<ContactState, kMaxContactSlots> slots_{};
  std::array<ExternalForce, kMaxContactSlots> forces_{};
};

/// At most this many extra (non-contact) forces per contact_euler_step; more are ignored.
inline constexpr int kMaxExtraForces = 16;

/// One semi-implicit Euler step of h seconds with contact forces computed at the step's start (positions and
/// velocities of s) plus `extra` forces, joint torques tau (n_j) and the passive joint forces of dyn.options().
/// kinematics_current: the caller guarantees that dyn's last kinematic pass was made on exactly this s (the
/// simulator keeps that invariant between periods), so the step skips its own first pass; after the step,
/// dyn holds the kinematics of the state at the step's start, not of the new s.
void contact_euler_step(Dynamics& dyn, ContactModel& contacts, State& s, const JointVec& tau,
                        std::span<const ExternalForce> extra, double h, bool kinematics_current = false) noexcept;

}  // namespace steepwalk::sim
