// steepwalk::sim dynamics — rigid multibody dynamics of a floating-base kinematic tree (HyQ: 13 bodies, 6 + 12
// DoF; the contact tests also use a one-body tree, a free block).
//
// Algorithms (Featherstone, RBDA 2008):
//  - forward dynamics by the articulated-body algorithm (ABA, RBDA Table 7.1 with the floating base of
//    Table 9.6). ABA is O(n) and needs no matrix factorisation; for 18 DoF it costs about a third of CRBA +
//    Cholesky (which is O(n²) to build M plus O(n³)/6 to factor it), and the simulator calls forward dynamics
//    several times per 1 ms control period, so it is the one used for time stepping;
//  - inverse dynamics by the recursive Newton–Euler algorithm (RNEA, RBDA Table 5.1 / 9.3), also the bias
//    (Coriolis + centrifugal + gravity) terms at zero acceleration;
//  - the joint-space inertia M(q) by the composite-rigid-body algorithm (CRBA, RBDA Table 6.2 / 9.4), for tests,
//    the energy and the cross-check against MuJoCo.
// Each of the three is written once against the same tree and spatial algebra (spatial.hpp), so their mutual
// identities (ABA∘RNEA = id, M⁻¹ = ABA's response to unit forces) are strong tests.
//
// State and velocity representation:
//  - configuration: base position p_WB (3, m, in W), base orientation quat_WB (unit quaternion, B to W; it is
//    renormalised by the integrator after every step), joint angles q (n_j, rad);
//  - generalised velocity u (6 + n_j) = [ω_B; v_B; q̇]: the base's spatial velocity in base coordinates
//    (angular velocity ω_B, then the velocity of the base origin v_B = R_WBᵀ ṗ_WB, both in B) followed by the
//    joint rates. This is RBDA's body-fixed floating-base velocity; u̇'s base part is the base's spatial
//    acceleration in B (so the classical acceleration of the base origin is v̇_B + ω_B × v_B). Note that the
//    model module's ν = [ṗ_WB; ω_W; q̇] is a different (world-frame) convention; the MuJoCo cross-check maps both.
//  - generalised forces have the same layout: [moment about the base origin (B); force (B); joint torques].
//  - equations of motion: M(q) u̇ + h(q, u) = τ_gen + Σ J_kᵀ f_k, h = Coriolis + centrifugal + gravity.
//
// Passive joint forces (added by accelerations(), not by aba()): viscous damping −d q̇ (model: 0.1 N m s/rad),
// Coulomb friction −f_c sat(q̇/ε) (model: 0 N m), and joint position limits as one-sided spring–dampers,
// τ = max(0, k (q_lo − q) − b q̇) below the lower limit and τ = min(0, k (q_hi − q) − b q̇) above the upper
// one: they push back and never pull. Defaults k = 1e4 N m/rad and b = 20 N m s/rad (see DynamicsOptions).
#pragma once

#include "steepwalk/sim/spatial.hpp"

#include <steepwalk/model/hyq_model.hpp>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <span>

namespace steepwalk::sim {

inline constexpr int kMaxBodies = model::kNumBodies;  // 13
inline constexpr int kMaxJoints = kMaxBodies - 1;     // 12
inline constexpr int kMaxDofs = 6 + kMaxJoints;       // 18

/// Generalised vectors (6 + n_j) and matrices; dynamic size with a fixed capacity, so they never allocate.
using GenVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxDofs, 1>;
using GenMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxDofs, kMaxDofs>;
/// Joint-space vectors (n_j).
using JointVec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxJoints, 1>;

/// One body of a tree. Body 0 is the floating base; body i > 0 hangs from a revolute joint (joint i − 1) whose
/// frame, and the body frame, sit at pose (R_parent_joint · Rot(axis, q), p_parent_joint) in the parent frame.
struct TreeBody {
  int parent = -1;                       ///< < i for i > 0; −1 for the base
  Mat3 R_parent_joint = Mat3::Identity();
  Vec3 p_parent_joint = Vec3::Zero();    ///< m, parent frame
  Vec3 axis = Vec3::UnitZ();             ///< unit revolute axis in the body frame (unused for the base)
  model::RigidBodyInertia inertia{};     ///< body frame
};

/// Passive properties of one joint.
struct JointProperties {
  double damping = 0.0;       ///< N m s/rad (≥ 0)
  double friction_Nm = 0.0;   ///< Coulomb friction torque (≥ 0)
  double lower = -1e300;      ///< rad
  double upper = 1e300;       ///< rad
};

/// A validated kinematic tree with its mass properties (immutable; holds no heap memory).
class MultibodyTree {
 public:
  /// @throws std::invalid_argument naming the body and value: no bodies or more than kMaxBodies, parent not
  /// lower than the index, non-unit axis, non-finite numbers, mass ≤ 0, inertia not symmetric positive definite,
  /// negative damping/friction, lower ≥ upper. joints.size() must equal bodies.size() − 1.
  MultibodyTree(std::span<const TreeBody> bodies, std::span<const JointProperties> joints);

  /// HyQ from the model module: its 13 bodies (body i is the model's body i, joint i − 1 the model's joint
  /// i − 1), damping and friction from parameters(), position limits from joint_lower/upper.
  static MultibodyTree from_hyq(const model::HyqModel& model);
  /// A single free rigid body (6 DoF, no joints), e.g. a block.
  static MultibodyTree single_body(const model::RigidBodyInertia& inertia);

  [[nodiscard]] int num_bodies() const noexcept { return num_bodies_; }
  [[nodiscard]] int num_joints() const noexcept { return num_bodies_ - 1; }
  [[nodiscard]] int num_dofs() const noexcept { return num_bodies_ + 5; }
  [[nodiscard]] const TreeBody& body(int i) const noexcept { return bodies_[i]; }
  [[nodiscard]] const JointProperties& joint(int j) const noexcept { return joints_[j]; }
  /// The body's rigid spatial inertia about its origin in its frame (6×6).
  [[nodiscard]] const Mat6& spatial_inertia(int i) const noexcept { return inertia6_[i]; }
  [[nodiscard]] double total_mass() const noexcept { return total_mass_; }

 private:
  int num_bodies_ = 0;
  std::array<TreeBody, kMaxBodies> bodies_{};
  std::array<JointProperties, kMaxJoints> joints_{};
  std::array<Mat6, kMaxBodies> inertia6_{};
  double total_mass_ = 0.0;
};

/// The simulated state (see the header comment for the velocity representation).
struct State {
  Vec3 p_WB = Vec3::Zero();                              ///< base origin in W, m
  Eigen::Quaterniond quat_WB = Eigen::Quaterniond::Identity();  ///< base orientation, B to W (unit)
  JointVec q;                                            ///< n_j joint angles, rad
  GenVector u;                                           ///< 6 + n_j: [ω_B; v_B; q̇]

  /// Zero state sized for a tree (identity orientation, origin, all zeros).
  static State zero(const MultibodyTree& tree);

  State() = default;
  // Copies go through Eigen's assignment loop instead of the storage copy constructor: g++ 12 cannot bound the
  // latter's memcpy for fixed-capacity dynamic vectors and reports false -Wstringop-overflow/-Warray-bounds/
  // -Wrestrict errors wherever a State is copied after inlining.
  State(const State& o) { *this = o; }
  State& operator=(const State& o) {
    p_WB = o.p_WB;
    quat_WB = o.quat_WB;
    q = o.q;
    u = o.u;
    return *this;
  }
  ~State() = default;
};

/// A force applied to a body: force_W (3, N, world coordinates) acting at point_W (3, m, world).
struct ExternalForce {
  int body = 0;
  Vec3 force_W = Vec3::Zero();
  Vec3 point_W = Vec3::Zero();
};

/// Physics switches and the joint-limit spring constants.
struct DynamicsOptions {
  Vec3 gravity_W{0.0, 0.0, -9.81};  ///< m/s²
  bool joint_damping = true;
  bool joint_friction = true;
  bool joint_limits = true;
  /// One-sided joint-limit spring, N m/rad. 150 N m (the URDF effort) then overshoots a limit by 15 mrad; the
  /// stiffest leg mode it makes (lower leg about the knee, ~0.06 kg m²) has ω ≈ 400 rad/s, so ω·h < 2 (the
  /// explicit stability bound) for steps h up to 5 ms; the simulator's substeps are ≤ 1 ms.
  double limit_stiffness = 1.0e4;
  /// Limit damper, N m s/rad: b·h/I < 2 for h ≤ 6 ms with I ≈ 0.06 kg m²; about 0.4 of critical damping there.
  double limit_damping = 20.0;
  /// Velocity at which the Coulomb joint friction saturates, rad/s (a regularised sign, so a joint at rest is
  /// held by a stiff viscous term rather than chattering).
  double friction_velocity = 1.0e-3;
};

/// Workspace and algorithms for one tree. Construct once; every algorithm is noexcept and allocation-free.
/// After any algorithm call the body poses of the state it was given are available (body_rotation_W etc.).
class Dynamics {
 public:
  /// @throws std::invalid_argument for non-finite options or negative limit constants.
  explicit Dynamics(const MultibodyTree& tree, const DynamicsOptions& options = DynamicsOptions{});

  [[nodiscard]] const MultibodyTree& tree() const noexcept { return tree_; }
  [[nodiscard]] const DynamicsOptions& options() const noexcept { return options_; }
  void set_options(const DynamicsOptions& options);

  /// Forward kinematics only: body poses in W and body velocities (body coordinates).
  void kinematics(const State& s) noexcept;

  /// ABA: u̇ (6 + n_j) from M u̇ + h = tau_gen + J_extᵀ f_ext, with tau_gen (6 + n_j) the generalised force
  /// (base wrench in B, then joint torques) and gravity from options(). No passive joint forces.
  void aba(const State& s, const GenVector& tau_gen, std::span<const ExternalForce> f_ext, GenVector& udot) noexcept;

  /// RNEA: the generalised force tau_gen (6 + n_j) that produces u̇ (6 + n_j) under f_ext and gravity.
  void rnea(const State& s, const GenVector& udot, std::span<const ExternalForce> f_ext, GenVector& tau_gen) noexcept;

  /// Bias h(q, u) = C(q, u) u + g(q) (6 + n_j): rnea at u̇ = 0 without external forces.
  void bias(const State& s, GenVector& h) noexcept;

  /// CRBA: the joint-space inertia M(q) ((6 + n_j)², symmetric positive definite). Depends on q only.
  void crba(const State& s, GenMatrix& M) noexcept;

  /// Passive joint torques (n_j): damping, friction and limits as switched on in options().
  void passive_torques(const State& s, JointVec& tau_passive) const noexcept;

  /// The time derivative used by the integrators: ABA with joint torques tau_joint (n_j) + passive torques,
  /// no base wrench, external forces f_ext.
  void accelerations(const State& s, const JointVec& tau_joint, std::span<const ExternalForce> f_ext,
                     GenVector& udot) noexcept;

  /// As accelerations(), but reusing the kinematic pass of the immediately preceding kinematics(s) call on the
  /// same, unchanged s (the contact step needs the poses first; this saves a second pass).
  void accelerations_after_kinematics(const State& s, const JointVec& tau_joint,
                                      std::span<const ExternalForce> f_ext, GenVector& udot) noexcept;

  /// Kinetic energy ½ uᵀ M u (J), computed from body velocities (no M needed).
  [[nodiscard]] double kinetic_energy(const State& s) noexcept;
  /// Potential energy −Σ m_i g·c_i (J) with gravity from options().
  [[nodiscard]] double potential_energy(const State& s) noexcept;
  /// Total spatial momentum in W about the world origin: [angular; linear] (6, N m s; N s).
  [[nodiscard]] Vec6 momentum_W(const State& s) noexcept;
  /// Whole-system centre of mass in W (3, m).
  [[nodiscard]] Vec3 com_W(const State& s) noexcept;
  /// Rate of the total spatial momentum in W about the world origin implied by state s and accelerations udot:
  /// Σ X_Wiᵀ (I_i a_i + v_i ×* I_i v_i). Equals the sum of external and gravity wrenches (a test oracle).
  [[nodiscard]] Vec6 momentum_rate_W(const State& s, const GenVector& udot) noexcept;

  // ---- results of the last kinematic pass ----
  [[nodiscard]] const Mat3& body_rotation_W(int i) const noexcept { return R_W_[i]; }
  [[nodiscard]] const Vec3& body_position_W(int i) const noexcept { return p_W_[i]; }
  /// Spatial velocity of body i in its own coordinates.
  [[nodiscard]] const Vec6& body_velocity(int i) const noexcept { return v_[i]; }
  /// World-frame velocity of a point of body i given in world coordinates (3, m/s).
  [[nodiscard]] Vec3 point_velocity_W(int i, const Vec3& point_W) const noexcept;

 private:
  void forward_pass(const State& s) noexcept;  // X_, poses, v_, c_
  void aba_passes(const State& s, const GenVector& tau_gen, std::span<const ExternalForce> f_ext,
                  GenVector& udot) noexcept;  // ABA after forward_pass
  void add_external_forces(std::span<const ExternalForce> f_ext, std::array<Vec6, kMaxBodies>& f) const noexcept;

  MultibodyTree tree_;
  DynamicsOptions options_;
  std::array<Transform, kMaxBodies> X_{};  // parent → body
  std::array<Mat3, kMaxBodies> R_W_{};
  std::array<Vec3, kMaxBodies> p_W_{};
  std::array<Vec6, kMaxBodies> v_{};
  std::array<Vec6, kMaxBodies> c_{};       // velocity-product acceleration v × S q̇
  std::array<Vec6, kMaxBodies> S_{};       // motion subspace of the body's joint
  std::array<int, kMaxBodies> axis_k_{};   // k when the joint axis is exactly the unit vector e_k, else −1
  std::array<Mat6, kMaxBodies> IA_{};
  std::array<Vec6, kMaxBodies> pA_{};
  std::array<Vec6, kMaxBodies> U_{};
  std::array<double, kMaxBodies> D_{};
  std::array<double, kMaxBodies> uu_{};
  std::array<Vec6, kMaxBodies> a_{};
  std::array<Vec6, kMaxBodies> f_{};
};

}  // namespace steepwalk::sim
