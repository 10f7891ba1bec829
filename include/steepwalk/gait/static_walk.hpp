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
// Real time: the constructor sizes everything (it builds a control::GrfOptimizer for the target check); reset(), walk(), halt(), update() and the queries are noexcept, allocate
// nothing and read no clock (time comes from GaitInput::time_s). Readings of the paper: docs/gait.md.
#pragma once

#include <steepwalk/control/grf_optimizer.hpp>
#include <steepwalk/control/whole_body_controller.hpp>
#include <steepwalk/gait/spline.hpp>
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

/// Parameters of the static walk: Table 1's (gait sequence, stepLoff, stepH, d, phase durations, h_d) and those the
/// paper does not give. Every key, its unit and the reason for its default are in docs/gait.md.
struct GaitConfig {
  // ---- Table 1 (Sec. 3) ----
  std::array<model::Leg, model::kNumLegs> gait_sequence{model::Leg::kRH, model::Leg::kRF, model::Leg::kLH,
                                                        model::Leg::kLF};  ///< a permutation of the four legs
  double step_length_offset_m = 0.11;                                      ///< stepLoff, [0, 1]
  double step_height_m = 0.1;                                              ///< stepH, (0, 1]
  double stability_margin_m = 0.09;                                        ///< d, [0, 1]
  double t_move_com_s = 4.0;                                               ///< t_mcom (> 0)
  double t_load_s = 2.5;   ///< t_load, duration of unload and of load (> 0)
  double t_swing_s = 2.0;  ///< t_sw (> 0)
  double height_m = 0.6;   ///< h^d, desired robot height, (0, 2]

  // ---- swing end and search (Sec. 3.3) ----
  double touchdown_force_N = 30.0;  ///< contact when the estimated normal force exceeds this, N (> 0; docs/gait.md)
  double search_speed_m_s = 0.05;   ///< searching motion along −n after the nominal swing, m/s (> 0)
  double search_limit_m = 0.12;     ///< longest search, m (> 0); then no-ground
  double sigma_min_stop_m = 0.03;   ///< stop the search when σ_min(J_foot) of the reference falls below, m/rad (≥ 0)
  /// Load: start f_max (and f_min) at the normal force measured at touchdown instead of 0 (Sec. 3.2 "from the
  /// current value"); off by default: starting from 0 keeps the GRF QP continuous (docs/gait.md).
  bool load_from_touchdown_force = false;
  // ---- swing shape: knots of the foot path on the plane normal to the surface ----
  double liftoff_clearance_m = 0.03;  ///< height along n of the lift-off knot, right above the lift-off point (> 0)
  double liftoff_fraction = 0.2;      ///< time of the lift-off knot as a fraction of t_sw (0 < · < apex)
  double apex_fraction = 0.5;         ///< time of the via point (height stepH, halfway) as a fraction of t_sw
  double approach_height_m = 0.03;    ///< height along n of the pre-touchdown knot above the target (> 0)
  double approach_fraction = 0.8;     ///< time of the pre-touchdown knot (apex < · < 1)
  // ---- support region and CoM target (Sec. 3.1, Fig. 10) ----
  double region_area_tolerance_m2 = 1e-5;  ///< iterative projection stops at this outer − inner area gap (> 0)
  int region_max_vertices = 24;            ///< 3 … kMaxRegionVertices
  double region_margin_m = 0.02;           ///< the target must lie this far inside the region polygon (≥ 0)
  double target_check_residual = 0.01;     ///< 3-foot QP check: ‖A f − b‖ ≤ this · m g (> 0)
  double target_move_fraction = 0.25;      ///< each failed check moves the target this fraction to the centroid
  int target_max_moves = 8;                ///< ≥ 0
  // ---- height correction (Sec. 3.4, eq. 12) and stand ----
  bool height_correction = true;  ///< during load, spline the CoM height to h_d above the feet's mean centre height
  bool stand_recenter = true;     ///< entering stand after a walk or a halt: move the CoM over the 4 feet's centroid
  /// Reach margin of every stance leg, m, [0, 0.2]: the CoM height (load: h_d above the feet's mean; move-CoM and the
  /// stand's recentring: the height at the target) is lowered, in 5 mm steps, until each stance foot's Sec. 3.1
  /// reference, moved this far further from and closer to its hip, is still within the leg's workspace and joint
  /// limits. On a slope walked uphill with the base level the hind hips sit higher above their feet than the front
  /// ones, and h_d measured at the CoM would stretch the hind legs to the end of their reach (docs/gait.md, "Height on
  /// a slope"). 0 = off.
  double reach_margin_m = 0.05;

  /// @throws std::invalid_argument naming the key, its value and the allowed range of the first bad parameter.
  void validate() const;
};

/// The keys of a GaitConfig (base/fields.hpp), in the order of docs/gait.md.
template <class Self, class V>
  requires base::SectionOf<Self, GaitConfig>
void visit_fields(Self& g, V&& v) {
  v("gait_sequence", g.gait_sequence, base::names(model::kLegNames));
  v("step_length_offset_m", g.step_length_offset_m);
  v("step_height_m", g.step_height_m);
  v("stability_margin_m", g.stability_margin_m);
  v("t_move_com_s", g.t_move_com_s);
  v("t_load_s", g.t_load_s);
  v("t_swing_s", g.t_swing_s);
  v("height_m", g.height_m);
  v("touchdown_force_N", g.touchdown_force_N);
  v("search_speed_m_s", g.search_speed_m_s);
  v("search_limit_m", g.search_limit_m);
  v("sigma_min_stop_m", g.sigma_min_stop_m);
  v("load_from_touchdown_force", g.load_from_touchdown_force);
  v("liftoff_clearance_m", g.liftoff_clearance_m);
  v("liftoff_fraction", g.liftoff_fraction);
  v("apex_fraction", g.apex_fraction);
  v("approach_height_m", g.approach_height_m);
  v("approach_fraction", g.approach_fraction);
  v("region_area_tolerance_m2", g.region_area_tolerance_m2);
  v("region_max_vertices", g.region_max_vertices);
  v("region_margin_m", g.region_margin_m);
  v("target_check_residual", g.target_check_residual);
  v("target_move_fraction", g.target_move_fraction);
  v("target_max_moves", g.target_max_moves);
  v("height_correction", g.height_correction);
  v("stand_recenter", g.stand_recenter);
  v("reach_margin_m", g.reach_margin_m);
}

/// The estimator's view of the robot, once per tick. Never ground truth. Frames: W world (z up), B base.
struct GaitInput {
  double time_s = 0.0;
  Vec3 base_pos_W = Vec3::Zero();
  Vec3 base_vel_W = Vec3::Zero();
  Mat3 R_WB = Mat3::Identity();
  Vec3 omega_W = Vec3::Zero();
  Vec3 com_W = Vec3::Zero();      ///< CoM as the controller uses it (base + R Bx_com), m
  Vec3 com_vel_W = Vec3::Zero();  ///< m/s
  model::JointVector q = model::JointVector::Zero();
  model::JointVector qd = model::JointVector::Zero();
  std::array<Vec3, model::kNumLegs> foot_pos_W{};        ///< foot sphere centres, m
  std::array<double, model::kNumLegs> normal_force_N{};  ///< estimated normal forces, N
  std::array<bool, model::kNumLegs> contact{};           ///< estimated contact states
  std::array<Vec3, model::kNumLegs> normal_W{Vec3::UnitZ(), Vec3::UnitZ(), Vec3::UnitZ(), Vec3::UnitZ()};  ///< unit
  double mu = 0.5;  ///< friction coefficient assumed by the controller
};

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

  [[nodiscard]] Phase phase() const noexcept { return phase_; }
  /// Leg of the current step (unloading, swinging or loading; after no-ground the leg left in the air), −1 if none.
  [[nodiscard]] int swing_leg() const noexcept { return leg_; }
  /// Latched when a swing search ended without ground (until reset()).
  [[nodiscard]] bool no_ground() const noexcept { return no_ground_; }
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
  [[nodiscard]] const SupportRegion& support_region() const noexcept { return region_; }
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
  void evaluate_swing(const GaitInput& in, double t, Vec3& p_W, Vec3& v_W, Vec3& a_W) const noexcept;
  bool swing_joint_reference(const GaitInput& in, const Vec3& p_W, const Vec3& v_W, const Vec3& a_W) noexcept;
  void write_output(double t, control::ControlInput& ctrl) noexcept;
  [[nodiscard]] static bool input_usable(const GaitInput& in) noexcept;
  [[nodiscard]] Vec3 contact_point_W(const GaitInput& in, int leg) const noexcept;

  const control::ControllerConfig& cc_;
  const GaitConfig& gc_;
  const model::HyqModel& model_;
  const double mass_;
  const double f_max_default_;  // f_max_mass_multiple · m
  control::GrfOptimizer check_qp_;
  control::GrfScene check_scene_{};

  // state
  bool initialized_ = false;
  Phase phase_ = Phase::kStand;
  int leg_ = -1;
  int sequence_index_ = 0;
  bool walking_ = false;
  bool halt_ = false;
  bool no_ground_ = false;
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
  SupportRegion region_{};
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
