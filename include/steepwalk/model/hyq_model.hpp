// steepwalk::model — the HyQ rigid-body model: kinematic tree, kinematics, inverse kinematics, inertias, gravity
// and joint torque limits.
//
// This module owns the robot's numbers (ModelParameters::hyq(), sourced from shared/hyq/hyq_model.yaml; the source
// key of every block is named in src/model/hyq_parameters.cpp) and the functions computed from them. It depends on
// Eigen alone, reads no files and knows nothing about control, estimation or the simulator; those build on it.
// Every query function is noexcept and allocation-free (1 kHz tick). Only the constructor validates and throws.
//
// Conventions (they are those of the hyq-description URDF, S1):
//  - Legs LF, RF, LH, RH (Leg, 0..3); joints per leg HAA, HFE, KFE; a JointVector stacks the legs in that order.
//    Joint signs and zeros are the URDF's: at q = 0 every leg points straight down. HAA < 0 abducts on every leg;
//    front knees bend backward (KFE < 0), hind knees forward (KFE > 0), the "><" configuration.
//  - Base frame B ("trunk" link): x forward, y left, z up, origin on the hip line (every HAA origin has z = 0).
//  - World frame W: z up, gravity (0, 0, -9.81) m/s².
//  - Floating-base generalised velocity ν (18): [v_B; ω; q̇] with v_B the linear velocity of the base origin in W,
//    ω the base angular velocity in W, q̇ the 12 joint rates. The actuated rates are q̇ = S ν with
//    S = [0_{12×6} I_12]; the paper writes S = [I 0] because it orders the joints first.
//  - Equations of motion: M ν̇ + c + g = Sᵀ τ + J_cᵀ f, with g the gradient of the potential energy (so it is
//    what the actuators and contacts must supply to hold the robot still) and f the forces of the ground on the
//    feet, in W.
//  - Bodies 0..12: 0 = trunk, then for each leg in order its hipassembly, upperleg, lowerleg (body 1 + 3·leg + j
//    is moved by joint 3·leg + j). Each body frame is the URDF link frame.
#pragma once

#include <steepwalk/base/fields.hpp>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <numbers>
#include <span>

namespace steepwalk::model {

inline constexpr int kNumLegs = 4;
inline constexpr int kJointsPerLeg = 3;
inline constexpr int kNumJoints = kNumLegs * kJointsPerLeg;  // 12
inline constexpr int kNumBodies = 1 + kNumJoints;            // 13: trunk + 3 links per leg
inline constexpr int kNumDofs = 6 + kNumJoints;              // 18: floating base + joints
inline constexpr double kStandardGravity = 9.81;             // m/s², the magnitude of gravity in W

/// Leg order of every leg-indexed array and of JointVector.
enum class Leg : int { kLF = 0, kRF = 1, kLH = 2, kRH = 3 };
inline constexpr std::array<Leg, kNumLegs> kAllLegs{Leg::kLF, Leg::kRF, Leg::kLH, Leg::kRH};

/// The spelling of each leg in configurations ("LF", "RF", "LH", "RH").
inline constexpr std::array<base::Named<Leg>, kNumLegs> kLegNames{{
    {Leg::kLF, "LF"},
    {Leg::kRF, "RF"},
    {Leg::kLH, "LH"},
    {Leg::kRH, "RH"},
}};

/// "LF", "RF", "LH", "RH"; "?" for a value outside the enum.
const char* leg_name(Leg leg) noexcept;
/// True for LF and RF.
[[nodiscard]] constexpr bool is_front(Leg leg) noexcept { return leg == Leg::kLF || leg == Leg::kRF; }
/// Index of joint j (0 = HAA, 1 = HFE, 2 = KFE) of a leg in a JointVector.
[[nodiscard]] constexpr int joint_index(Leg leg, int j) noexcept { return kJointsPerLeg * static_cast<int>(leg) + j; }
/// Index of the body moved by joint j of a leg (0 = hipassembly, 1 = upperleg, 2 = lowerleg).
[[nodiscard]] constexpr int body_index(Leg leg, int j) noexcept { return 1 + joint_index(leg, j); }

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using JointVector = Eigen::Matrix<double, kNumJoints, 1>;
using GeneralizedVector = Eigen::Matrix<double, kNumDofs, 1>;
using ContactJacobian = Eigen::Matrix<double, 3, kNumDofs>;

/// [HAA, HFE, KFE] of one leg out of a JointVector.
[[nodiscard]] inline Vec3 leg_joints(const JointVector& q, Leg leg) noexcept {
  return q.segment<kJointsPerLeg>(joint_index(leg, 0));
}
/// Writes [HAA, HFE, KFE] of one leg into a JointVector.
inline void set_leg_joints(JointVector& q, Leg leg, const Vec3& q_leg) noexcept {
  q.segment<kJointsPerLeg>(joint_index(leg, 0)) = q_leg;
}

/// Mass properties of one rigid body, in that body's own frame.
struct RigidBodyInertia {
  double mass = 0.0;                ///< kg
  Vec3 com = Vec3::Zero();          ///< centre of mass in the body frame, m
  Mat3 inertia_com = Mat3::Zero();  ///< rotational inertia about the CoM, body-frame axes, kg m² (symmetric)
};

/// A URDF <origin>: the fixed transform from the parent link frame to the joint frame.
struct JointOrigin {
  Vec3 xyz = Vec3::Zero();  ///< m, in the parent frame
  Vec3 rpy = Vec3::Zero();  ///< rad, fixed-axis roll-pitch-yaw: R = Rz(yaw) Ry(pitch) Rx(roll)
};

/// Joint-angle-dependent torque limit of the hydraulic HFE/KFE joints, or the URDF constants.
enum class TorqueLimitModel : int {
  kUrdfConstant = 0,  ///< |τ| ≤ effort (URDF <limit effort>, 150 N m on every joint)
  kLeverArm = 1,      ///< HAA: effort; HFE/KFE: cylinder_force_max_N · l(θ) with the lever arm l of S2 p.7
};

/// Lever geometry of the HFE and KFE hydraulic cylinders (S2 p.7, "Geometry of Hydraulically Actuated Joints
/// (RH-Leg)"), m and rad. The defaults are HyQ's.
struct LeverGeometry {
  double d11 = 0.32;  ///< HFE: cylinder mount distances
  double d12 = 0.045;
  double d13 = 0.08;
  double b1 = 0.045;    ///< HFE: joint axis to rod mount (the largest possible lever arm)
  double d21 = 0.3186;  ///< KFE: cylinder mount distances
  double d22 = 0.045;
  double b2 = 0.045;                              ///< KFE: joint axis to rod mount
  double eps22 = 6.0 * std::numbers::pi / 180.0;  ///< KFE: mount angle offset, rad (6°)
};

/// The numbers of one leg: URDF joint frames and link inertias, joint limits and dynamics, lever-model sign.
struct LegParameters {
  /// URDF joint origins: HAA in the trunk frame, HFE in the hipassembly frame, KFE in the upperleg frame.
  std::array<JointOrigin, kJointsPerLeg> joint_origin{};
  /// Rotation axis of each joint in its joint frame (unit; (0, 0, 1) for HyQ).
  std::array<Vec3, kJointsPerLeg> joint_axis{Vec3::UnitZ(), Vec3::UnitZ(), Vec3::UnitZ()};
  /// Fixed foot joint in the lowerleg frame; its xyz is the foot sphere centre.
  JointOrigin foot_origin{};
  /// hipassembly, upperleg, lowerleg, each in its URDF link frame.
  std::array<RigidBodyInertia, kJointsPerLeg> link_inertia{};
  Vec3 position_lower = Vec3::Zero();   ///< rad, [HAA, HFE, KFE]
  Vec3 position_upper = Vec3::Zero();   ///< rad
  Vec3 effort_limit_Nm = Vec3::Zero();  ///< URDF <limit effort>, N m (> 0)
  Vec3 velocity_limit = Vec3::Zero();   ///< URDF <limit velocity>, rad/s (> 0; a simulation value)
  Vec3 damping = Vec3::Zero();          ///< URDF <dynamics damping>, N m s/rad (≥ 0)
  Vec3 friction_Nm = Vec3::Zero();      ///< URDF <dynamics friction>, N m (≥ 0)
  /// Sign s with θ_RH = s·q for the lever model: +1 hind legs, -1 front legs (S2 p.4: front angles mirror the hind).
  double lever_theta_sign = 1.0;
};

/// Everything that is robot-specific, with the sourced HyQ values as ModelParameters::hyq() (a default-constructed
/// ModelParameters is NOT a valid robot). HyqModel's constructor validates it.
struct ModelParameters {
  RigidBodyInertia trunk{};  ///< in the base frame B
  std::array<LegParameters, kNumLegs> legs{};
  double foot_radius = 0.0;  ///< m, foot collision sphere (≥ 0)
  LeverGeometry lever{};
  TorqueLimitModel torque_limit_model = TorqueLimitModel::kUrdfConstant;
  /// N, largest HFE/KFE cylinder force for kLeverArm. ASSUMPTION (not a source value): 150 N m / 0.045 m, so that
  /// the lever model peaks at the URDF effort; bore and supply pressure were not found (hyq_model.yaml).
  double cylinder_force_max_N = 3333.0;
  JointVector default_pose = JointVector::Zero();  ///< nominal standing joint angles, rad (within the limits)

  /// The sourced HyQ defaults (hyq_model.yaml: S1 URDF, S2 manual, S1 yarf).
  static ModelParameters hyq();
};

/// One body of the kinematic tree, as the simulator consumes it. The body frame's pose in its parent's frame is
/// R = R_parent_joint · Rot(axis_joint, q), p = p_parent_joint (rotation about the axis through the joint origin).
struct Body {
  int parent = -1;  ///< parent body index, -1 for the trunk
  int joint = -1;   ///< index of the joint in a JointVector, -1 for the trunk
  Mat3 R_parent_joint = Mat3::Identity();
  Vec3 p_parent_joint = Vec3::Zero();  ///< m, in the parent frame
  Vec3 axis_joint = Vec3::Zero();      ///< unit rotation axis in the joint (= body) frame; zero for the trunk
  RigidBodyInertia inertia{};          ///< in this body's frame
};

/// Kinematics of one leg at one configuration q_leg, all in B (SW-MODEL-020): the frames of its three links, the
/// joint axes, the foot sphere centre and its Jacobian. HyqModel::leg_kinematics() fills it once; the queries that
/// take a LegKinematics reuse its frames instead of recomputing them (a 1 kHz tick needs the same frames for the
/// contact points, the Jacobians, the gravity torques and the CoM).
struct LegKinematics {
  Vec3 q_leg = Vec3::Zero();                   ///< [HAA, HFE, KFE], rad: the configuration these belong to
  std::array<Mat3, kJointsPerLeg> R_B{};       ///< hipassembly, upperleg, lowerleg frames in B
  std::array<Vec3, kJointsPerLeg> origin_B{};  ///< joint j's origin (= link j's frame origin), m
  std::array<Vec3, kJointsPerLeg> axis_B{};    ///< joint j's unit axis
  Vec3 foot_B = Vec3::Zero();                  ///< foot sphere centre, m
  Mat3 J_B = Mat3::Zero();                     ///< ∂foot_B/∂q_leg (3×3, m/rad); column j belongs to joint j
};

/// Kinematics of the whole robot at one configuration and base orientation: what one tick computes once at its
/// start, from the measured q and the IMU's orientation, and shares with every module (SW-TICK-003).
struct RobotKinematics {
  JointVector q = JointVector::Zero();  ///< rad
  std::array<LegKinematics, kNumLegs> legs{};
  Vec3 gravity_B = Vec3::Zero();                 ///< gravity in B, m/s²
  std::array<Vec3, kNumLegs> gravity_torques{};  ///< each leg's ∂V_leg/∂q_leg for gravity_B, N m
  Vec3 com_B = Vec3::Zero();                     ///< whole-robot CoM in B, m
};

/// Immutable, validated HyQ model: every query is a const function of its arguments (no memo, no mutable state),
/// so one instance is shared by reference between modules and threads. Holds no heap memory.
class HyqModel {
 public:
  /// Outcome of inverse_kinematics().
  enum class IkStatus : int {
    kOk = 0,                  ///< solution written, within the joint limits
    kUnreachable = 1,         ///< target outside the leg's workspace; q_leg unchanged
    kOutsideJointLimits = 2,  ///< closed-form solution written, but it violates a joint limit
    kInvalidInput = 3,        ///< non-finite target; q_leg unchanged
  };

  /// Validates p (finite numbers, positive masses, positive definite inertias that satisfy the triangle
  /// inequality, unit axes, lower < upper limits, default pose within limits, positive efforts and lever
  /// geometry, and the leg structure the closed-form IK relies on).
  /// @throws std::invalid_argument whose message names the offending key and value.
  explicit HyqModel(const ModelParameters& p = ModelParameters::hyq());

  [[nodiscard]] const ModelParameters& parameters() const noexcept { return params_; }
  /// The kinematic tree: 0 = trunk, then LF hipassembly, upperleg, lowerleg, RF ..., LH ..., RH ...
  [[nodiscard]] std::span<const Body, kNumBodies> bodies() const noexcept { return bodies_; }
  /// Foot sphere centre in the lowerleg frame of a leg, m.
  [[nodiscard]] Vec3 foot_offset(Leg leg) const noexcept;
  [[nodiscard]] double foot_radius() const noexcept { return params_.foot_radius; }

  /// Pose of every body frame in B for joint angles q (12): R_B[i] (3×3), p_B[i] (3, m).
  void body_poses(const JointVector& q, std::array<Mat3, kNumBodies>& R_B,
                  std::array<Vec3, kNumBodies>& p_B) const noexcept;

  // ---- leg kinematics, all in B; q_leg = the leg's [HAA, HFE, KFE] (rad) ----

  /// Frames, foot centre and foot Jacobian of a leg at q_leg (allocation-free; every q-based query below computes
  /// the same numbers, bit for bit).
  void leg_kinematics(Leg leg, const Vec3& q_leg, LegKinematics& k) const noexcept;
  /// leg_kinematics of every leg at q, gravity_B and the leg gravity torques at it, and the whole-robot CoM.
  void kinematics(const JointVector& q, const Vec3& gravity_B, RobotKinematics& k) const noexcept;
  /// Point of the foot sphere touching a surface of unit outward normal normal_B: centre − r·n (m).
  [[nodiscard]] Vec3 contact_point(const LegKinematics& k, const Vec3& normal_B) const noexcept {
    return k.foot_B - params_.foot_radius * normal_B;
  }
  /// ∂(contact point)/∂q_leg in B (3×3, m/rad) for the contact of unit normal normal_B: column j is
  /// axis_j × (contact − origin_j), the joint columns of contact_jacobian() before the rotation to W.
  [[nodiscard]] Mat3 contact_jacobian_B(const LegKinematics& k, const Vec3& normal_B) const noexcept;
  /// leg_gravity_torques at k's configuration.
  [[nodiscard]] Vec3 leg_gravity_torques(Leg leg, const LegKinematics& k, const Vec3& gravity_B) const noexcept;
  /// Whole-robot CoM in B from the legs' kinematics (as com(q), whose configuration they are).
  [[nodiscard]] Vec3 com(const std::array<LegKinematics, kNumLegs>& legs) const noexcept;
  /// σ_min(J) ≥ s for a 3×3 J (s ≥ 0), decided without a singular value decomposition: JᵀJ − s²I is positive
  /// semidefinite, tested by its leading principal minors after a pivoted Cholesky step (exact up to rounding).
  [[nodiscard]] static bool sigma_min_at_least(const Mat3& J, double s) noexcept;

  /// Foot sphere centre in B (3, m).
  [[nodiscard]] Vec3 foot_position(Leg leg, const Vec3& q_leg) const noexcept;
  /// Point of the foot sphere touching a surface of unit outward normal normal_B (3, in B): centre − r·n (m).
  [[nodiscard]] Vec3 contact_point(Leg leg, const Vec3& q_leg, const Vec3& normal_B) const noexcept;
  /// ∂foot_position/∂q_leg (3×3, m/rad); column j belongs to joint j.
  [[nodiscard]] Mat3 foot_jacobian(Leg leg, const Vec3& q_leg) const noexcept;
  /// Smallest singular value of foot_jacobian (m/rad), the singularity guard of Sec. 3.3 (stretched knee → 0).
  [[nodiscard]] double jacobian_sigma_min(Leg leg, const Vec3& q_leg) const noexcept;
  /// Closed-form inverse kinematics of the foot centre foot_B (3, m, in B) with the URDF knee configuration:
  /// of the two HAA solutions and the two knee solutions, those nearest the middle of the joint's range (front
  /// knees backward, hind knees forward). Writes q_leg (3, rad, each in [−π, π]) on kOk and kOutsideJointLimits;
  /// kUnreachable means the target is out of reach of that HAA branch (the other one lies ≥ 130° outside HyQ's
  /// HAA range).
  /// With k: on kOk and kOutsideJointLimits also the leg's kinematics at the solution (k.J_B the foot Jacobian
  /// there), from the cosines and sines the closed form already has (no further trigonometric call).
  [[nodiscard]] IkStatus inverse_kinematics(Leg leg, const Vec3& foot_B, Vec3& q_leg,
                                            LegKinematics* k = nullptr) const noexcept;
  /// lower ≤ q_leg ≤ upper for all three joints (false for NaN).
  [[nodiscard]] bool within_joint_limits(Leg leg, const Vec3& q_leg) const noexcept;
  [[nodiscard]] Vec3 joint_lower(Leg leg) const noexcept;   ///< rad, [HAA, HFE, KFE]
  [[nodiscard]] Vec3 joint_upper(Leg leg) const noexcept;   ///< rad
  [[nodiscard]] Vec3 hip_position(Leg leg) const noexcept;  ///< HAA origin in B (m)
  /// Orientation of the leg's lowerleg (the link carrying the foot sphere) in B, R_B (3×3), and the three joint
  /// axes in B as columns, axes_B (3×3): the lowerleg's angular velocity relative to the trunk is axes_B q̇_leg.
  /// A rigid foot sphere in rolling contact moves its centre by ω × (r n), which leg odometry must account for.
  void lowerleg_orientation(Leg leg, const Vec3& q_leg, Mat3& R_B, Mat3& axes_B) const noexcept;

  // ---- inertial quantities ----

  [[nodiscard]] double total_mass() const noexcept { return total_mass_; }  ///< kg (HyQ: 84.756)
  /// Whole-robot centre of mass in B (3, m).
  [[nodiscard]] Vec3 com(const JointVector& q) const noexcept;
  /// Rotational inertia of the whole robot, locked at q, about its CoM, B axes (3×3, kg m²).
  [[nodiscard]] Mat3 composite_inertia(const JointVector& q) const noexcept;
  /// ∂V_leg/∂q_leg (3, N m) for gravity gravity_B (3, m/s², in B), V_leg the potential energy of the leg's three
  /// links: the torques the joints must supply to hold the leg still. With τ_leg measured, the foot force is
  /// f ≈ −J⁻ᵀ(τ_leg − g_leg) (Sec. 4.1).
  [[nodiscard]] Vec3 leg_gravity_torques(Leg leg, const Vec3& q_leg, const Vec3& gravity_B) const noexcept;
  /// Generalised gravity vector g (18) of eq. 13: the gradient of the potential energy with respect to ν's
  /// coordinates ([force on the base origin (W); moment about it (W); joint torques]), for base orientation R_WB
  /// and gravity_W (default (0, 0, −9.81)).
  [[nodiscard]] GeneralizedVector generalized_gravity(const JointVector& q, const Mat3& R_WB,
                                                      const Vec3& gravity_W = standard_gravity_W()) const noexcept;
  /// Floating-base Jacobian (3×18) of the contact point of a leg for a ground of unit normal normal_W (in W):
  /// J ν is the world-frame velocity of the point of the lowerleg body that touches the ground, so J_cᵀ f maps a
  /// ground force f (W) at that point to generalised forces (eq. 9, 13). Columns: [I, −[r_W]×, R_WB ∂p/∂q_leg]
  /// with r_W the base origin to contact point vector; the other legs' columns are zero. normal_W (unit) only
  /// places the contact point on the foot sphere.
  [[nodiscard]] ContactJacobian contact_jacobian(Leg leg, const JointVector& q, const Mat3& R_WB,
                                                 const Vec3& normal_W) const noexcept;

  // ---- torque limits ----

  /// Symmetric torque bound (3, N m, > 0) of a leg's joints at q_leg under parameters().torque_limit_model.
  [[nodiscard]] Vec3 torque_limits(Leg leg, const Vec3& q_leg) const noexcept;
  /// Torque bound under an explicitly chosen model (same numbers otherwise).
  [[nodiscard]] Vec3 torque_limits(Leg leg, const Vec3& q_leg, TorqueLimitModel model) const noexcept;
  /// HFE lever arm l1(θ1) (m), θ1 in the RH-leg convention (S2 p.7; equals q for hind legs, −q for front legs).
  [[nodiscard]] static double hfe_lever_arm(double theta1, const LeverGeometry& g = LeverGeometry{}) noexcept;
  /// KFE lever arm l2(θ2) (m), θ2 in the RH-leg convention.
  [[nodiscard]] static double kfe_lever_arm(double theta2, const LeverGeometry& g = LeverGeometry{}) noexcept;

  /// (0, 0, −kStandardGravity) m/s², gravity in W.
  [[nodiscard]] static Vec3 standard_gravity_W() noexcept { return {0.0, 0.0, -kStandardGravity}; }

 private:
  // Frames of a leg's three links in B (R_B, origin_B, axis_B of k), without the foot and its Jacobian; the second
  // form with cos q and sin q given (the IK has them from its geometry).
  void leg_frames(Leg leg, const Vec3& q_leg, LegKinematics& k) const noexcept;
  void leg_frames(Leg leg, const Vec3& q_leg, const Vec3& cos_q, const Vec3& sin_q, LegKinematics& k) const noexcept;
  void leg_kinematics(Leg leg, const Vec3& q_leg, const Vec3& cos_q, const Vec3& sin_q,
                      LegKinematics& k) const noexcept;
  // k.foot_B and k.J_B from k's frames.
  void foot_and_jacobian(Leg leg, LegKinematics& k) const noexcept;

  // Leg geometry at q = 0 that the closed-form IK uses (derived from the tree in the constructor).
  struct IkGeometry {
    Vec3 hip_B;    // HAA origin
    Vec3 e_a;      // HAA axis (unit, B)
    Vec3 e_n;      // e_a × HFE axis at q = 0: in the leg plane, normal to the HAA axis
    double hfe_a;  // HFE origin − hip, components along e_a and e_n
    double hfe_n;
    Eigen::Vector2d upper;  // HFE→KFE and KFE→foot at q = 0 in (e_n, e_a) coordinates
    Eigen::Vector2d lower;
    double kfe_sign;  // +1 if the KFE axis equals the HFE axis, −1 if opposite
    double beta;      // angle from the upper to the lower leg at q = 0 (the knee's zero), rad
    double cos_beta;
    double sin_beta;
    double l1;  // |upper|, |lower|, m
    double l2;
  };

  ModelParameters params_;
  std::array<Body, kNumBodies> bodies_{};
  std::array<IkGeometry, kNumLegs> ik_{};
  std::array<bool, kNumBodies> z_axis_{};  // the body's joint turns about its frame's z axis (all of HyQ's)
  double total_mass_ = 0.0;
};

/// x with A x = b for a 3×3 A, by Cramer's rule: x_k = det(A with column k replaced by b) / det A, each determinant
/// a triple product. For the well-conditioned leg Jacobians of the tick (σ_min ≥ 0.02 m/rad, condition < 50) it is as
/// accurate as a pivoted LU at a fifth of the instructions. A singular A gives a non-finite x.
[[nodiscard]] inline Vec3 solve_3x3(const Mat3& A, const Vec3& b) noexcept {
  const Vec3 c12 = A.col(1).cross(A.col(2));
  const double det = A.col(0).dot(c12);
  return Vec3(b.dot(c12), A.col(0).dot(b.cross(A.col(2))), A.col(0).dot(A.col(1).cross(b))) / det;
}

/// Rotation matrix of URDF rpy angles: Rz(yaw) Ry(pitch) Rx(roll).
[[nodiscard]] Mat3 rotation_from_rpy(const Vec3& rpy) noexcept;
/// Rotation by angle (rad) about a unit axis (Rodrigues).
[[nodiscard]] Mat3 rotation_about_axis(const Vec3& axis, double angle) noexcept;

}  // namespace steepwalk::model
