// steepwalk::control — the whole-body controller tick (paper Sec. 2: eq. 3–10; Sec. 3.1; Sec. 5.3).
//
// One WholeBodyController refers to a validated ControllerConfig and a HyqModel (both must outlive it; the tick's
// TickModel owns them) and owns its state and a workspace with the GRF solvers.
// compute(input, output) is the 1 kHz tick: noexcept, allocation-free, no clock reads. Per tick:
//   1. input check (finite numbers, unit normals on stance legs, μ > 0, bounds ≥ 0); on failure a damping-only
//      command with TickStatus::kInvalidInput;
//   2. at wbc_rate_hz (every tick by default): the desired wrench b (eq. 3–5), the GRF QP (eq. 6–8) on the stance
//      legs, and the fallback if the QP does not certify its answer;
//   3. τ_ff = −J_iᵀ f_i on stance legs (eq. 9), the leg's own gravity torques on swing legs;
//   4. joint PD (eq. 10): stance gains around the closed-form stance references of Sec. 3.1; swing legs by
//      config.swing_gains around the caller's swing references (swing_leg.hpp: by default the feedback scaled by
//      the leg's joint-space inertia plus the leg's inverse dynamics M q̈_ref + g as feed-forward);
//   5. output protection: slew limit against the previous command, then the clamp to τ_max(q).
//
// Fallback (SW-CTRL-016): when the QP ends in anything but qp::Status::kSolved, the tick applies the last certified
// forces of the legs still in stance, each re-projected onto its current cone and bounds
// (project_to_contact_set); a leg with no certified force yet starts from an equal share of b's force. The tick
// then reports TickStatus::kDegraded and kFaultQpFallback, counts it, and after max_fallback_ticks consecutive
// fallback ticks raises kFaultHalt (latched until clear_halt() or reset()): the gait must halt and hold stance.
// A wrench residual above wrench_residual_threshold·m·9.81 for wrench_residual_ticks consecutive QP ticks raises
// kFaultWrenchResidual (Remark 4: the QP "succeeds" but the terrain cannot hold the robot) and also degrades.
#pragma once

#include <steepwalk/faults.h>
#include <steepwalk/control/centroidal.hpp>
#include <steepwalk/control/config.hpp>
#include <steepwalk/control/grf_optimizer.hpp>
#include <steepwalk/model/hyq_model.hpp>

#include <array>
#include <cstdint>

namespace steepwalk::control {

using model::JointVector;
using model::kNumJoints;
using model::kNumLegs;

/// Result class of one tick. Only kOk means "everything certified and nominal".
enum class TickStatus : std::int8_t {
  kOk = 0,            ///< certified GRFs (or held ones at the reduced WBC rate), no degrading fault
  kDegraded = 1,      ///< fallback forces, sustained wrench residual, halt, or no stance leg: see faults
  kInvalidInput = 2,  ///< the input failed its check: damping-only torques
};
[[nodiscard]] const char* tick_status_name(TickStatus s) noexcept;  ///< "ok", "degraded", "invalid-input"

/// Fault bits of ControlOutput::faults: the SW_FAULT_* bits of <steepwalk/faults.h> that the controller raises (the
/// tick reports them unchanged).
inline constexpr std::uint32_t kFaultQpFallback = SW_FAULT_QP;                   ///< this tick's GRFs are the fallback
inline constexpr std::uint32_t kFaultWrenchResidual = SW_FAULT_WRENCH_RESIDUAL;  ///< ‖A f − b‖ stayed large (Remark 4)
inline constexpr std::uint32_t kFaultHalt = SW_FAULT_HALT;  ///< max_fallback_ticks consecutive fallbacks: halt, hold
inline constexpr std::uint32_t kFaultTorqueSaturation = SW_FAULT_TORQUE_CLAMPED;  ///< a joint clamped this tick
inline constexpr std::uint32_t kFaultInvalidInput = SW_FAULT_INVALID_INPUT;       ///< the input check failed
inline constexpr std::uint32_t kFaultReferenceIk = SW_FAULT_REFERENCE;  ///< a stance reference was unreachable
inline constexpr std::uint32_t kFaultNoStance = SW_FAULT_NO_STANCE;     ///< no leg in stance: no GRFs to distribute
/// The bits whose presence makes a tick TickStatus::kDegraded.
inline constexpr std::uint32_t kDegradingFaults = kFaultQpFallback | kFaultWrenchResidual | kFaultHalt | kFaultNoStance;

/// Everything the controller reads per tick. Frames: W world (z up), B base. Leg order LF, RF, LH, RH.
struct ControlInput {
  // ---- estimated state ----
  Vec3 base_pos_W = Vec3::Zero();        ///< base-frame origin, m
  Mat3 R_WB = Mat3::Identity();          ///< base orientation (base → world)
  Vec3 base_vel_W = Vec3::Zero();        ///< velocity of the base origin, m/s
  Vec3 omega_W = Vec3::Zero();           ///< base angular velocity, rad/s, in W
  JointVector q = JointVector::Zero();   ///< rad
  JointVector qd = JointVector::Zero();  ///< rad/s
  // ---- contacts and terrain ----
  std::array<bool, kNumLegs> stance{true, true, true, true};                                        ///< c_st of eq. 10
  std::array<Vec3, kNumLegs> normal_W{Vec3::UnitZ(), Vec3::UnitZ(), Vec3::UnitZ(), Vec3::UnitZ()};  ///< unit
  std::array<double, kNumLegs> mu{0.5, 0.5, 0.5, 0.5};       ///< friction coefficient per leg (> 0)
  std::array<double, kNumLegs> f_min_N{0.0, 0.0, 0.0, 0.0};  ///< normal-force bounds per leg (the gait ramps them)
  std::array<double, kNumLegs> f_max_N{1e3, 1e3, 1e3, 1e3};
  Vec3 walk_direction_W = Vec3::UnitX();  ///< t₁ is this projected on each contact surface
  // ---- desired motion ----
  CentroidalReference desired{};                  ///< x^d_com, ẋ^d, ẍ^d, R^d_b, ω^d, ω̇^d (W)
  JointVector q_swing_ref = JointVector::Zero();  ///< joint references for swing legs (stance entries unused)
  JointVector qd_swing_ref = JointVector::Zero();
  JointVector qdd_swing_ref = JointVector::Zero();  ///< rad/s², feed-forward of the swing law (swing_leg.hpp)
};

/// Everything the controller reports per tick. Always fully written by compute().
struct ControlOutput {
  TickStatus status = TickStatus::kInvalidInput;
  std::uint32_t faults = 0;                   ///< SW_FAULT_* bits (the kFault* constants above)
  bool slew_limited = false;                  ///< at least one joint was slew-limited this tick (informational)
  JointVector tau = JointVector::Zero();      ///< commanded torques (after slew limit and clamp), N m
  JointVector tau_ff = JointVector::Zero();   ///< eq. 9 on stance legs, gravity torques on swing legs, N m
  JointVector tau_pd = JointVector::Zero();   ///< eq. 10's PD term, N m (tau = protect(tau_ff + tau_pd))
  JointVector tau_max = JointVector::Zero();  ///< τ_max(q) used by the clamp, N m
  std::array<bool, kNumJoints> saturated{};   ///< joint clamped to τ_max this tick
  JointVector q_ref = JointVector::Zero();    ///< joint references of the PD (stance: Sec. 3.1; swing: input)
  JointVector qd_ref = JointVector::Zero();
  std::array<Vec3, kNumLegs> grf_W{};            ///< desired GRF applied per leg (zero on swing legs), N
  std::array<double, kNumLegs> cone_margin_N{};  ///< smallest row slack of each stance leg's force (0 on swing), N
  int num_stance = 0;
  bool wbc_updated = false;  ///< the QP ran this tick (false on the ticks between reduced-rate WBC updates)
  bool fallback = false;     ///< grf_W are the fallback forces
  qp::Status qp_status = qp::Status::kInvalidInput;  ///< of the latest QP solve
  int qp_iterations = 0;
  double qp_kkt_residual = 0.0;
  bool qp_torque_rows_used = false;
  Vec6 wrench_desired = Vec6::Zero();   ///< b (N; N m about the CoM), W
  Vec6 wrench_achieved = Vec6::Zero();  ///< A f with the applied f
  double wrench_residual = 0.0;         ///< ‖A f − b‖₂
  int consecutive_fallbacks = 0;
  bool halt = false;  ///< == (faults & kFaultHalt) != 0
};

/// Running totals since construction or reset().
struct ControllerCounters {
  std::uint64_t ticks = 0;
  std::uint64_t qp_solves = 0;
  std::uint64_t fallbacks = 0;        ///< ticks with fallback forces
  std::uint64_t residual_faults = 0;  ///< ticks with kFaultWrenchResidual
  std::uint64_t saturated_ticks = 0;
  std::uint64_t invalid_inputs = 0;
  std::uint64_t reference_ik_faults = 0;
  std::uint64_t halts = 0;                  ///< times the halt flag was raised
  std::uint64_t kinematics_mismatches = 0;  ///< a caller's RobotKinematics was not the input's: recomputed
};

class WholeBodyController {
 public:
  /// Sizes the workspace. config must be valid (ControllerConfig::validate()); config and model are held by
  /// reference and must outlive the controller (temporaries are refused at compile time).
  WholeBodyController(const ControllerConfig& config, const model::HyqModel& model);
  WholeBodyController(ControllerConfig&&, const model::HyqModel&) = delete;
  WholeBodyController(const ControllerConfig&, model::HyqModel&&) = delete;

  /// One tick. noexcept, allocation-free. out is fully written on every call. kinematics: the robot's at in.q for
  /// the gravity direction of in.R_WB, computed once per tick by the caller and shared (SW-TICK-003); without it,
  /// or with kinematics of another input (counted as kinematics_mismatches), the controller computes its own.
  void compute(const ControlInput& in, const model::RobotKinematics& kinematics, ControlOutput& out) noexcept;
  void compute(const ControlInput& in, ControlOutput& out) noexcept;

  /// Forget warm starts, held and certified forces, stance anchors, the previous command (so the next tick is
  /// not slew-limited), counters and the halt flag.
  void reset() noexcept;
  /// Clear the latched halt flag (the consecutive-fallback count restarts at 0).
  void clear_halt() noexcept;

  /// The robot standing still: R = I, the model's default pose, all legs in stance on flat ground (normals +z),
  /// μ and bounds from the configuration, desired = current. base_pos_W is placed so the feet touch z = 0.
  [[nodiscard]] ControlInput standing_input() const noexcept;

  [[nodiscard]] const ControllerConfig& config() const noexcept { return config_; }
  [[nodiscard]] const model::HyqModel& model() const noexcept { return model_; }
  [[nodiscard]] const ControllerCounters& counters() const noexcept { return counters_; }
  [[nodiscard]] double mass_kg() const noexcept { return mass_; }
  [[nodiscard]] const Vec3& com_offset_B() const noexcept { return com_offset_B_; }
  [[nodiscard]] const Mat3& inertia_B() const noexcept { return inertia_B_; }
  /// f_max = f_max_mass_multiple · m, N.
  [[nodiscard]] double default_f_max_N() const noexcept { return config_.f_max_mass_multiple * mass_; }
  /// World position of a stance foot's sphere centre, latched when the leg entered stance (Sec. 3.1: stance feet do
  /// not move in W); meaningful while the leg is in stance.
  [[nodiscard]] const Vec3& stance_anchor_W(model::Leg leg) const noexcept {
    return anchor_W_[static_cast<std::size_t>(leg)];
  }
  [[nodiscard]] const GrfOptimizer& grf_optimizer() const noexcept { return grf_; }
  /// The scene of the latest GRF QP (its contacts' normals, μ and normal-force bounds) and the leg of each of its
  /// contacts (−1 beyond num_contacts): with grf_optimizer()'s tangents and μ', the rows the forces were certified
  /// against (SW-CTRL-040).
  [[nodiscard]] const GrfScene& grf_scene() const noexcept { return scene_; }
  [[nodiscard]] int grf_scene_leg(int contact) const noexcept {
    return contact >= 0 && contact < scene_.num_contacts ? scene_leg_[static_cast<std::size_t>(contact)] : -1;
  }

 private:
  // The closed-form IK of a stance leg's Sec. 3.1 reference (foot target p_B in B) and the foot Jacobian there,
  // remembered per leg: while the desired pose stands still (stand, unload, swing) the target repeats bit for bit and
  // so does the answer.
  struct StanceReference {
    bool valid = false;
    Vec3 p_B = Vec3::Zero();
    model::HyqModel::IkStatus status = model::HyqModel::IkStatus::kInvalidInput;
    Vec3 q_ref = Vec3::Zero();  // written by the IK when status is kOk or kOutsideJointLimits
    Mat3 J = Mat3::Zero();      // ∂foot/∂q at q_ref
  };
  const StanceReference& stance_reference(model::Leg l, const Vec3& p_B) noexcept;
  void compute(const ControlInput& in, const model::RobotKinematics* kinematics, ControlOutput& out) noexcept;
  const model::RobotKinematics& kinematics_of(const ControlInput& in, const model::RobotKinematics* given) noexcept;
  // R_WB ∂p_contact/∂q_leg of a stance leg (eq. 9's J_i, f in W).
  [[nodiscard]] Mat3 contact_jacobian_W(const ControlInput& in, const model::RobotKinematics& kin,
                                        int leg) const noexcept;
  bool check_input(const ControlInput& in) const noexcept;
  void damping_only(const ControlInput& in, ControlOutput& out) noexcept;
  void solve_grf(const ControlInput& in, const model::RobotKinematics& kin, const CentroidalState& state,
                 ControlOutput& out) noexcept;
  void protect(const ControlInput& in, ControlOutput& out) noexcept;

  const ControllerConfig& config_;
  const model::HyqModel& model_;
  const double mass_;
  const Vec3 com_offset_B_;  // Bx_com of eq. 5 and Sec. 3.1 (config.com_offset_B or the model's at the default pose)
  const Mat3 inertia_B_;     // I_G in B axes
  GrfOptimizer grf_;
  GrfScene scene_{};
  std::array<int, kNumLegs> scene_leg_{};    // scene contact → leg
  std::array<Mat3, kNumLegs> jacobian_W_{};  // R_WB ∂p_contact/∂q_leg of the current tick, per leg

  // state carried from tick to tick
  std::array<bool, kNumLegs> prev_stance_{};
  bool have_prev_stance_ = false;
  std::array<Vec3, kNumLegs> anchor_W_{};
  std::array<Vec3, kNumLegs> entry_offset_B_{};  // foot − reference at stance entry (stance_entry_blend_s)
  std::array<double, kNumLegs> entry_age_s_{};   // time since stance entry, s
  std::array<Vec3, kNumLegs> held_f_W_{};        // forces applied at the last WBC update
  std::array<Vec3, kNumLegs> certified_f_W_{};   // last certified forces
  std::array<bool, kNumLegs> have_certified_{};
  double wbc_phase_ = 1.0;  // ≥ 1 → run the WBC this tick
  bool have_held_ = false;
  ControlOutput last_wbc_{};  // QP figures of the last WBC update, reported on held ticks
  JointVector prev_tau_ = JointVector::Zero();
  bool have_prev_tau_ = false;
  int consecutive_fallbacks_ = 0;
  int consecutive_residual_ = 0;
  bool halt_ = false;
  ControllerCounters counters_{};
  model::RobotKinematics kin_{};  // the input's kinematics when the caller gave none
  std::array<StanceReference, kNumLegs> stance_ref_{};
};

}  // namespace steepwalk::control
