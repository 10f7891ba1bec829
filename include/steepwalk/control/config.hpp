// steepwalk::control — configuration of the whole-body controller (paper Sec. 2, 3, 5.3, 5.4; Table 1).
//
// ControllerConfig holds every parameter of the whole-body controller (the static walk's are gait::GaitConfig's).
// Defaults are the paper's Table 1 where the paper gives a value; the parameters the paper does not give are marked
// "not in the paper" here and in docs/configuration.md with the reason for the value. A configuration is validated
// once (validate(); tick::TickModel does it for the whole tick) and is never changed by the real-time path: the
// controller holds a reference to it. Its keys are described once, by visit_fields() (base/fields.hpp), for the
// loader and the writer of the tick's configuration.
#pragma once

#include <steepwalk/base/fields.hpp>
#include <steepwalk/model/hyq_model.hpp>

#include <Eigen/Core>

#include <array>
#include <optional>
#include <span>

namespace steepwalk::control {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;

/// The regulariser f^T W f of eq. 6.
enum class Regularization : int {
  kForceNorm = 0,        ///< W = I
  kTorqueMin = 1,        ///< W = J_c Sᵀ W_τ S J_cᵀ (Sec. 5.3): penalises the stance joints' torques (default)
  kNormalAlignment = 2,  ///< W = blkdiag(T_i W_n T_iᵀ), W_n = diag(K_t1, K_t2, 1) (eq. 16)
};

inline constexpr std::array<base::Named<Regularization>, 3> kRegularizationNames{{
    {Regularization::kForceNorm, "force_norm"},
    {Regularization::kTorqueMin, "torque_min"},
    {Regularization::kNormalAlignment, "normal_alignment"},
}};

/// Which linearisation of the friction cone |f_t| ≤ μ f_n the rows of eq. 8 use.
enum class FrictionPyramid : int {
  kCircumscribed = 0,  ///< |f·t_k| ≤ μ f_n, k = 1, 2 (eq. 8 as printed; its corners lie outside the cone)
  kInscribed = 1,      ///< |f·t_k| ≤ (μ/√2) f_n: every force of the pyramid lies inside the cone
  /// |f·t₁| + |f·t₂| ≤ μ f_n: the square pyramid turned 45° about n, its edges on the cone along ±t₁ and ±t₂. Every
  /// force lies inside the round cone (like kInscribed) but the full μ stays available along the wall's slope
  /// (t₂) and along the walk (t₁). With μ below the true friction, a force inside the round cone of μ stays inside
  /// the true cone for any normal error up to atan μ_true − atan μ (Sec. 4.2.1: μ 0.5 vs 1 → 18.4°).
  kDiamond = 2,
};

inline constexpr std::array<base::Named<FrictionPyramid>, 3> kFrictionPyramidNames{{
    {FrictionPyramid::kCircumscribed, "circumscribed"},
    {FrictionPyramid::kInscribed, "inscribed"},
    {FrictionPyramid::kDiamond, "diamond"},
}};

/// The swing-leg joint law of eq. 10 (swing_leg.hpp).
enum class SwingGains : int {
  kJointPd = 0,        ///< K_sw, D_sw on every joint (Table 1 as printed)
  kInertiaScaled = 1,  ///< M(q)[ω² e + 2ζω ė]: one error bandwidth on every joint direction (default)
};

inline constexpr std::array<base::Named<SwingGains>, 2> kSwingGainsNames{{
    {SwingGains::kJointPd, "joint_pd"},
    {SwingGains::kInertiaScaled, "inertia_scaled"},
}};

/// All parameters of the controller. Units: SI; gains per Table 1 (they carry force and moment units because the
/// PD laws of eq. 3–4 are applied multiplied through by m and I_G, SW-CTRL-003).
struct ControllerConfig {
  // ---- centroidal PD, eq. 3–4 (Table 1) ----
  Vec3 kp_com{1e3, 1e3, 500.0};       ///< K_pcom, N/m (> 0)
  Vec3 kd_com{200.0, 200.0, 0.0};     ///< K_dcom, N s/m (≥ 0)
  Vec3 kp_base{1e3, 1e3, 1e3};        ///< K_pbase, N m/rad (> 0)
  Vec3 kd_base{200.0, 200.0, 200.0};  ///< K_dbase, N m s/rad (≥ 0)

  // ---- GRF QP, eq. 6–8, 16, Sec. 5.3 ----
  double mu = 0.5;  ///< μ the controller assumes when the input gives none (> 0)
  Vec6 wrench_weights = (Vec6() << 5, 5, 10, 10, 10, 10).finished();  ///< diagonal of S_w (> 0)
  double alpha = 0.01;                                                ///< α, weight of f^T W f (> 0)
  Regularization regularization = Regularization::kTorqueMin;
  Vec3 torque_weights{5e-3, 50e-3, 2e-3};  ///< diagonal of W_τ per leg [HAA, HFE, KFE] (> 0)
  double normal_alignment_kt1 = 10.0;      ///< K_t1 of eq. 16 (> 0; not in the paper)
  double normal_alignment_kt2 = 10.0;      ///< K_t2 of eq. 16 (> 0; not in the paper)
  FrictionPyramid friction_pyramid = FrictionPyramid::kCircumscribed;
  /// κ ≥ 0 (not in the paper): adds κ t₁t₁ᵀ to each contact's block of W, a soft penalty on the friction component
  /// along the walk. The groove holds the robot with the t₂ (slope) component; the t₁ component that torque
  /// minimisation adds takes the force towards the circumscribed pyramid's corners, atan(√2 μ) = 35° off the
  /// normal, outside the round cone of eq. 7, where a normal error of 18° leaves the true cone (docs/groove.md,
  /// "Slope-estimate error"). Soft, so the feasible set (and the wrench tracking) is that of the pyramid. Applied
  /// only with torque_limit_constraints: without the torque rows W_τ is the only torque protection (Sec. 5.3), and
  /// diluting it raised the saturated ticks of a cost-only groove cycle from 2781 to 10566 (a 4.3 cm slip).
  /// Default 0.005, a third of W_τ's HFE block (≈ 0.015 per N² through a 0.55 m lever): the −18° walk
  /// passes from 0.002 on (docs/groove.md). Larger κ buys friction margin with torque, the torque minimisation
  /// being diluted: on the 60° groove with unlimited actuators the largest HAA torque is 242 N m with κ = 0, 272 with
  /// 0.005, 302 with 0.01 and 471 with 0.05 (beyond 300 the safety monitor's measured-torque range,
  /// max_joint_torque_Nm, stops the robot: the 18 s "fall" of κ = 0.05 there). 0 = the paper's W.
  double walk_tangent_weight = 0.005;
  double f_min_N = 0.0;               ///< default lower bound on each normal force, N (≥ 0)
  double f_max_mass_multiple = 10.0;  ///< default upper bound f_max = this · m, N (the paper's "10m"; > 0)
  /// Add |τ_ff,i| ≤ torque_limit_row_fraction · τ_max(q) as hard QP rows. On by default: the acceptance walks run
  /// with it, and with the paper's cost-only handling (Sec. 5.3, `preset: paper`) HyQ's lone hind HAA saturates at
  /// 150 N m in the 50° groove and the walk stalls (docs/groove.md).
  bool torque_limit_constraints = true;
  /// The torque rows bound |τ_ff,i| by this fraction of τ_max(q), (0, 1] (not in the paper): the commanded τ adds
  /// the joint PD and the actuator's lag and the model's errors to τ_ff, so rows at the limit itself leave the
  /// feedback no headroom and the clamp (and the monitor's sustained-saturation rule) would cut it.
  double torque_limit_row_fraction = 0.9;
  double qp_kkt_tolerance = 1e-9;  ///< certificate tolerance of the QP (qp::Settings::kkt_tolerance)
  int qp_max_iterations = 0;       ///< active-set iteration cap per solve, 0 = the solver's automatic cap

  // ---- CoM and inertia of the centroidal model (eq. 1–2, 5; Sec. 5.2) ----
  std::optional<Vec3> com_offset_B;  ///< CoM in B, m; empty: model.com(default pose)
  std::optional<Mat3> inertia_B;     ///< I_G in B axes, kg m²; empty: model.composite_inertia(default pose)

  // ---- joint torques, eq. 9–10 ----
  /// Stance legs: τ_ff = g_leg(q) − J_iᵀ f_i, the joint rows of the floating-base static equilibrium
  /// Sᵀτ = g − J_cᵀ f, instead of eq. 9 as printed (−J_iᵀ f_i, which treats the legs as massless although f carries
  /// the whole robot's weight: HyQ's legs weigh 63 N, so the printed law misses them by ≈ 5 % of the weight and
  /// the PD must make it up). false: eq. 9 as printed (not in the paper as an option).
  bool stance_leg_gravity = true;
  Vec3 kp_stance{150.0, 150.0, 150.0};  ///< stance joint PD stiffness [HAA, HFE, KFE], N m/rad (≥ 0; not in paper)
  Vec3 kd_stance{6.0, 6.0, 6.0};        ///< stance joint PD damping, N m s/rad (≥ 0; not in the paper)
  double k_swing = 300.0;               ///< K_sw, swing joint stiffness, N m/rad (> 0, Table 1)
  double d_swing = 6.0;                 ///< D_sw, swing joint damping, N m s/rad (≥ 0, Table 1)
  /// Swing law (not in the paper as an option). The default scales the feedback by the leg's joint-space inertia
  /// because K_sw, D_sw on the light shin make a knee loop too fast for a lagging actuator (swing_leg.hpp).
  SwingGains swing_gains = SwingGains::kInertiaScaled;
  double swing_bandwidth_rad_s = 25.0;  ///< ω of kInertiaScaled, rad/s, (0, 200] (not in the paper)
  double swing_damping_ratio = 1.0;     ///< ζ of kInertiaScaled, [0.1, 5] (not in the paper)
  bool swing_feedforward = true;        ///< add M(q) q̈_ref (inverse dynamics of the swing path) to the swing τ_ff
  double torque_slew_limit_Nm_per_s = 2e4;  ///< |Δτ|/Δt bound per joint, N m/s (> 0; .inf disables)
  /// Bumpless stance entry (not in the paper): when a leg enters stance (touchdown), the offset between its foot
  /// and the Sec. 3.1 reference (which follows the *desired* CoM) is latched and faded out with a minimum-jerk
  /// blend over this time, s (≥ 0; 0 = off). Without it a CoM tracking error (e.g. a 5 % mass error against
  /// K_pcom,z) makes the just-touched, still unloaded foot's PD drag it along the surface by that error.
  double stance_entry_blend_s = 2.5;

  // ---- faults ----
  int max_fallback_ticks = 50;              ///< consecutive fallback ticks before the halt flag (≥ 1)
  double wrench_residual_threshold = 0.05;  ///< ‖A f − b‖ fault threshold as a fraction of m·9.81 (> 0)
  int wrench_residual_ticks = 20;           ///< consecutive ticks above the threshold before the fault (≥ 1)

  // ---- rates ----
  double control_rate_hz = 1000.0;  ///< rate of compute() calls, i.e. of the joint PD (> 0)
  double wbc_rate_hz = 1000.0;      ///< rate of the GRF QP, ≤ control_rate_hz (the paper ran it at 133 Hz)

  /// Throws std::invalid_argument naming the key, the value and the allowed range of the first bad parameter.
  void validate() const;
};

/// The keys of a ControllerConfig (base/fields.hpp), in the order of docs/configuration.md.
template <class Self, class V>
requires base::SectionOf<Self, ControllerConfig>
void visit_fields(Self& c, V&& v) {
  v("kp_com", c.kp_com);
  v("kd_com", c.kd_com);
  v("kp_base", c.kp_base);
  v("kd_base", c.kd_base);
  v("mu", c.mu);
  v("wrench_weights", c.wrench_weights);
  v("alpha", c.alpha);
  v("regularization", c.regularization, base::names(kRegularizationNames));
  v("torque_weights", c.torque_weights);
  v("normal_alignment_kt1", c.normal_alignment_kt1);
  v("normal_alignment_kt2", c.normal_alignment_kt2);
  v("friction_pyramid", c.friction_pyramid, base::names(kFrictionPyramidNames));
  v("walk_tangent_weight", c.walk_tangent_weight);
  v("f_min_N", c.f_min_N);
  v("f_max_mass_multiple", c.f_max_mass_multiple);
  v("torque_limit_constraints", c.torque_limit_constraints);
  v("torque_limit_row_fraction", c.torque_limit_row_fraction);
  v("qp_kkt_tolerance", c.qp_kkt_tolerance);
  v("qp_max_iterations", c.qp_max_iterations);
  v("com_offset_B", c.com_offset_B);
  v("inertia_B", c.inertia_B);
  v("stance_leg_gravity", c.stance_leg_gravity);
  v("kp_stance", c.kp_stance);
  v("kd_stance", c.kd_stance);
  v("k_swing", c.k_swing);
  v("d_swing", c.d_swing);
  v("swing_gains", c.swing_gains, base::names(kSwingGainsNames));
  v("swing_bandwidth_rad_s", c.swing_bandwidth_rad_s);
  v("swing_damping_ratio", c.swing_damping_ratio);
  v("swing_feedforward", c.swing_feedforward);
  v("torque_slew_limit_Nm_per_s", c.torque_slew_limit_Nm_per_s);
  v("stance_entry_blend_s", c.stance_entry_blend_s);
  v("max_fallback_ticks", c.max_fallback_ticks);
  v("wrench_residual_threshold", c.wrench_residual_threshold);
  v("wrench_residual_ticks", c.wrench_residual_ticks);
  v("control_rate_hz", c.control_rate_hz);
  v("wbc_rate_hz", c.wbc_rate_hz);
}

/// "force_norm", "torque_min", "normal_alignment"
[[nodiscard]] const char* regularization_name(Regularization r) noexcept;
/// "circumscribed", "inscribed", "diamond"
[[nodiscard]] const char* friction_pyramid_name(FrictionPyramid p) noexcept;
/// "joint_pd", "inertia_scaled"
[[nodiscard]] const char* swing_gains_name(SwingGains g) noexcept;

}  // namespace steepwalk::control
