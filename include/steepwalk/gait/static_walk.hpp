// steepwalk::gait — motion generation of the static walk (paper Sec. 3, Fig. 4, eq. 12; Table 1; SW-GAIT-*).
//
// StaticWalk is the state machine of Fig. 4 — move-CoM → unload → swing → load, legs in GaitConfig's
// gait_sequence (RH, RF, LH, LF) — that fills the motion and contact fields of a control::ControlInput on every
// 1 kHz tick: the stance flags c_st, the normal-force bounds f_min/f_max (ramped during unload/load, Sec. 3.2), the
// desired centroidal motion (5th-order spline of the CoM with velocity and acceleration feed-forward; base held
// horizontal at the start yaw), the swing leg's joint references (IK of the desired foot position in B) and the
// walking direction. It reads only the estimator's view (GaitInput), never ground truth, and knows nothing about
// the simulator. The stance-leg references are the controller's (it latches the stance anchors itself).
//
// Real time: the constructor sizes everything (the StepPlanner builds a control::GrfOptimizer for the target check);
// reset(), walk(), halt(), update() and the queries are noexcept, allocate nothing and read no clock (time comes
// from GaitInput::time_s). No tick carries a whole step plan: the next step is planned ahead in slices while the
// walk stands or ends a load (plan_ahead), and the load's and stand's height searches run over ticks (SW-GAIT-022).
// Readings of the paper: docs/gait.md.
#pragma once

#include <steepwalk/control/grf_optimizer.hpp>
#include <steepwalk/control/whole_body_controller.hpp>
#include <steepwalk/gait/config.hpp>
#include <steepwalk/gait/spline.hpp>
#include <steepwalk/gait/step_planner.hpp>
#include <steepwalk/gait/support_region.hpp>
#include <steepwalk/model/hyq_model.hpp>

#include <array>
#include <cstdint>

namespace steepwalk::gait {

using Mat3 = Eigen::Matrix3d;

/// Phase of the walk; the values are those of the C ABI's sw_phase.
enum class Phase : int { kStand = 0, kMoveCom = 1, kUnload = 2, kSwing = 3, kLoad = 4 };
/// "stand", "move-com", "unload", "swing", "load"; "?" otherwise.
[[nodiscard]] const char* phase_name(Phase p) noexcept;

/// Why the last searching motion ended without ground (Sec. 3.3; SW-GAIT-010).
enum class SearchStop : int {
  kNone = 0,         ///< no search has ended without ground since reset()
  kSearchLimit = 1,  ///< the foot went search_limit_m along −n
  kWorkspace = 2,    ///< the next reference was out of the leg's reach (IK failed)
  kSigmaMin = 3,     ///< the next reference had σ_min(J_foot) < sigma_min_stop_m (near the straight knee)
};
/// "none", "search-limit", "workspace", "sigma-min"; "?" otherwise.
[[nodiscard]] const char* search_stop_name(SearchStop s) noexcept;

/// Running totals since construction or reset().
struct GaitCounters {
  std::uint64_t steps = 0;             ///< completed steps (load finished)
  std::uint64_t early_touchdowns = 0;  ///< contact before the nominal swing ended
  std::uint64_t searches = 0;          ///< swings that went on into the searching motion
  std::uint64_t no_ground_events = 0;  ///< searches that ended without ground
  std::uint64_t target_checks = 0;     ///< 3-foot GRF QP checks of a CoM target
  std::uint64_t target_moves = 0;      ///< targets moved because the check failed
  std::uint64_t region_failures = 0;   ///< support-region LPs that failed (target: the feet's centroid)
  std::uint64_t ik_failures = 0;       ///< swing references the IK could not reach (previous reference held)
  std::uint64_t invalid_inputs = 0;    ///< ticks with a non-finite estimate (or μ ≤ 0): nothing advanced
  std::uint64_t height_limits = 0;     ///< CoM heights lowered to keep every stance leg's reach margin
  std::uint64_t reach_failures = 0;    ///< no height within 0.25 m below the wanted one kept the margin (unchanged)
  // SW-GAIT-022: where the planning work went
  std::uint64_t plans_ahead = 0;        ///< steps that started with the plan made while standing or loading
  std::uint64_t synchronous_plans = 0;  ///< steps planned whole in the tick they started (no matching plan ahead)
  std::uint64_t deferred_heights = 0;   ///< load/stand height searches that needed more than their first tick
};

class StaticWalk {
 public:
  /// cc and gc must be valid (validate()); cc, gc and m are held by reference and must outlive the walk
  /// (temporaries are refused at compile time).
  StaticWalk(const control::ControllerConfig& cc, const GaitConfig& gc, const model::HyqModel& m);
  StaticWalk(control::ControllerConfig&&, const GaitConfig&, const model::HyqModel&) = delete;
  StaticWalk(const control::ControllerConfig&, GaitConfig&&, const model::HyqModel&) = delete;
  StaticWalk(const control::ControllerConfig&, const GaitConfig&, model::HyqModel&&) = delete;

  /// Stand where the robot is: desired CoM = in.com_W, base yaw kept, roll = pitch = 0; all legs in stance; no
  /// walk, no halt, no no-ground flag, counters cleared.
  void reset(const GaitInput& in) noexcept;
  /// Start a walk of distance_m (m) along the base heading at the start (the +x axis of the yaw), or extend a
  /// running one by distance_m. False (and nothing changes) if distance_m is not finite or negative, after
  /// halt() or a no-ground event (until reset()).
  bool walk(double distance_m) noexcept;
  /// Stop safely: a move-CoM stops, an unloading leg is loaded again, a swinging leg finishes (touchdown or
  /// search) and loads; then stand. Latched until reset().
  void halt() noexcept;
  /// Leave a halt once it has come to rest: true (the halt flag cleared, nothing else changed: the gait sequence
  /// continues with the leg after the last completed step, and walk() may start a new walk) if halted, standing and
  /// without a no-ground event; false (nothing changes) otherwise.
  bool resume() noexcept;
  /// One tick: writes ctrl.stance, f_min_N, f_max_N, desired, q_swing_ref, qd_swing_ref, qdd_swing_ref and
  /// walk_direction_W; leaves every other field (the estimated state, normals, μ) to the caller. An input with a
  /// non-finite time, pose, CoM, q, foot position or normal (or μ ≤ 0) advances nothing: the last outputs are repeated
  /// and counters().invalid_inputs counted (before the first usable input ctrl is left untouched). The first usable
  /// input resets the walk if reset() was never called.
  void update(const GaitInput& in, control::ControlInput& ctrl) noexcept;

  /// Background work of the tick (SW-GAIT-022): one unit of the plan of the step the walk would start next — an LP
  /// of its support region, a 3-foot QP check or 4 heights — while the walk stands or is in the last kPlanLead_s of
  /// a walking load; nothing otherwise, and nothing unless update() accepted this input (same time) just before.
  /// Call it after update(), with the same input, in ticks that can afford it (the
  /// tick module skips it when its GRF QP needed the torque-row stage). Without it every step is planned whole in
  /// its first tick (counters().synchronous_plans), with the same result up to the inputs' noise.
  void plan_ahead(const GaitInput& in) noexcept;

  [[nodiscard]] Phase phase() const noexcept { return phase_; }
  /// Leg of the current step (unloading, swinging or loading; after no-ground the leg left in the air), −1 if none.
  [[nodiscard]] int swing_leg() const noexcept { return leg_; }
  /// Latched when a swing search ended without ground (until reset()).
  [[nodiscard]] bool no_ground() const noexcept { return no_ground_; }
  /// The plan of the latest step's move-CoM target (SW-GAIT-031): the stance contact points it was chosen from, the
  /// target, the support region it was placed in and the margins the planner claims for it (cleared by reset()).
  /// plan_sequence() counts the steps' targets since construction (0: no step yet); a host that logs the plan when
  /// the count changes logs every target.
  [[nodiscard]] const StepPlan& last_plan() const noexcept { return last_plan_; }
  [[nodiscard]] std::uint64_t plan_sequence() const noexcept { return plan_sequence_; }
  /// What ended the search of the no-ground event (kNone while no_ground() is false).
  [[nodiscard]] SearchStop search_stop() const noexcept { return search_stop_; }
  [[nodiscard]] bool walking() const noexcept { return walking_; }
  [[nodiscard]] bool halted() const noexcept { return halt_; }
  [[nodiscard]] double distance_target_m() const noexcept { return distance_target_; }
  /// Estimated forward travel of the CoM along the walking direction since the walk started, m.
  [[nodiscard]] double distance_travelled_m() const noexcept { return travelled_; }
  /// Desired swing-foot centre (W, m) of the current tick; the last one after the swing.
  [[nodiscard]] Vec3 swing_foot_reference_W() const noexcept { return swing_ref_W_; }
  /// Planned touchdown point (foot centre, W, m) of the current or last swing.
  [[nodiscard]] const Vec3& swing_target_W() const noexcept { return swing_target_W_; }
  /// Support region and CoM target (W, horizontal) of the current or last move-CoM.
  [[nodiscard]] const SupportRegion& support_region() const noexcept { return last_plan_.region; }
  [[nodiscard]] const Vec3& com_target_W() const noexcept { return com_target_W_; }
  [[nodiscard]] const Vec3& walk_direction_W() const noexcept { return heading_W_; }
  [[nodiscard]] const GaitCounters& counters() const noexcept { return counters_; }
  [[nodiscard]] const GaitConfig& gait_config() const noexcept { return gc_; }

  /// The CoM target of Sec. 3.1 for a step of swing_leg from in (exposed for tests): support region of the other
  /// three feet, d from the midpoint of its largest edge towards the interior, then the 3-foot QP check (moving
  /// the target towards the region's centroid while it fails). Returns the target (W; z = the current desired).
  Vec3 plan_com_target(const GaitInput& in, model::Leg swing_leg) noexcept;
  /// The highest CoM height (W z, m) ≤ z_max, in 5 mm steps down to z_max − 0.25 m, at which every leg but skip_leg
  /// keeps reach_margin_m (GaitConfig) with the CoM at (com_xy, z) and the base level at the walk's yaw; z_max if
  /// the margin is 0, if z_max already keeps it, or if no height does (counted as reach_failures).
  double reach_limited_height(const GaitInput& in, const Vec2& com_xy, double z_max, int skip_leg) noexcept;
  /// True if the 3-foot GRF QP (stance = all legs but swing_leg, bounds f_min … 10 m) holds the weight with the
  /// CoM at com_W (W): certified and ‖A f − b‖ ≤ target_check_residual · m g.
  bool forces_exist(const GaitInput& in, model::Leg swing_leg, const Vec3& com_W) noexcept;

 private:
  void start_step(const GaitInput& in) noexcept;
  void start_unload(const GaitInput& in) noexcept;
  void start_swing(const GaitInput& in) noexcept;
  void start_load(const GaitInput& in, double f_max_start) noexcept;
  void enter_stand(const GaitInput& in) noexcept;
  // SW-GAIT-022: the next step planned ahead, and the load/stand height searches spread over ticks.
  [[nodiscard]] bool next_step(const GaitInput& in, model::Leg& leg, double& z) const noexcept;
  void use_plan(const StepPlan& plan) noexcept;
  void begin_height_search(const GaitInput& in, const Vec2& com_xy, double z_max) noexcept;
  void advance_height_search(double t) noexcept;
  void count_height(HeightSearch::Outcome outcome) noexcept;
  void evaluate_swing(const GaitInput& in, double t, Vec3& p_W, Vec3& v_W, Vec3& a_W) const noexcept;
  bool swing_joint_reference(const GaitInput& in, const Vec3& p_W, const Vec3& v_W, const Vec3& a_W) noexcept;
  void write_output(double t, control::ControlInput& ctrl) noexcept;
  [[nodiscard]] static bool input_usable(const GaitInput& in) noexcept;
  [[nodiscard]] Vec3 contact_point_W(const GaitInput& in, int leg) const noexcept;

  /// A walking load plans the next step in its last kPlanLead_s (≈ 30 ticks of work, SW-GAIT-022; the loading
  /// foot carries about 2/3 of its load by then).
  static constexpr double kPlanLead_s = 1.0;

  const control::ControllerConfig& cc_;
  const GaitConfig& gc_;
  const model::HyqModel& model_;
  const double f_max_default_;  // f_max_mass_multiple · m
  StepPlanner planner_;
  HeightSearch height_search_{};  // of the load (eq. 12) or the stand's recentring, while its phase lasts
  unsigned plan_check_ticks_ = 0;
  bool last_input_usable_ = false;  // update()'s verdict on the input plan_ahead() is given

  // state
  bool initialized_ = false;
  Phase phase_ = Phase::kStand;
  int leg_ = -1;
  int sequence_index_ = 0;
  bool walking_ = false;
  bool halt_ = false;
  bool no_ground_ = false;
  SearchStop search_stop_ = SearchStop::kNone;
  StepPlan last_plan_{};
  std::uint64_t plan_sequence_ = 0;
  double distance_target_ = 0.0;
  double travelled_ = 0.0;
  Vec3 walk_origin_W_ = Vec3::Zero();
  Vec3 last_com_W_ = Vec3::Zero();
  Vec3 heading_W_ = Vec3::UnitX();
  Mat3 R_des_ = Mat3::Identity();
  double phase_start_s_ = 0.0;
  double last_time_s_ = 0.0;  // time of the last usable input
  Quintic<3> com_spline_;
  double com_spline_start_s_ = 0.0;
  Vec3 com_target_W_ = Vec3::Zero();
  double f_start_N_ = 0.0;  // unload: f_max at the start; load: f_max at the start
  double load_duration_s_ = 0.0;
  double f_pin_N_ = 0.0;  // load: f_min at the start (the touchdown force), ramped to f_min_N
  // swing
  std::array<Quintic<3>, 4> swing_seg_{};
  std::array<double, 5> swing_knot_s_{};
  Vec3 swing_start_W_ = Vec3::Zero();
  Vec3 swing_target_W_ = Vec3::Zero();
  Vec3 swing_normal_W_ = Vec3::UnitZ();
  Vec3 swing_ref_W_ = Vec3::Zero();
  bool searching_ = false;
  bool swing_done_ = false;  // the current step's leg has swung (a halted unload reloads without a step)
  bool leg_held_ = false;    // no-ground: the leg stays in the air at held_q_
  model::JointVector q_swing_ref_ = model::JointVector::Zero();
  model::JointVector qd_swing_ref_ = model::JointVector::Zero();
  model::JointVector qdd_swing_ref_ = model::JointVector::Zero();  // feed-forward of the swing law
  std::array<bool, model::kNumLegs> stance_{true, true, true, true};
  std::array<double, model::kNumLegs> f_min_{};
  std::array<double, model::kNumLegs> f_max_{};
  GaitCounters counters_{};
};

}  // namespace steepwalk::gait
