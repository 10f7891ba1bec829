// The static-walk state machine of Fig. 4 (static_walk.hpp; readings of the paper in docs/gait.md).
#include <steepwalk/gait/static_walk.hpp>

#include <steepwalk/base/contract.hpp>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace steepwalk::gait {
namespace {

using model::Leg;

Vec3 leg_vec(const model::JointVector& v, int leg) noexcept { return v.segment<3>(3 * leg); }

}  // namespace

const char* phase_name(Phase p) noexcept {
  switch (p) {
    case Phase::kStand:
      return "stand";
    case Phase::kMoveCom:
      return "move-com";
    case Phase::kUnload:
      return "unload";
    case Phase::kSwing:
      return "swing";
    case Phase::kLoad:
      return "load";
  }
  return "?";
}

const char* search_stop_name(SearchStop s) noexcept {
  switch (s) {
    case SearchStop::kNone:
      return "none";
    case SearchStop::kSearchLimit:
      return "search-limit";
    case SearchStop::kWorkspace:
      return "workspace";
    case SearchStop::kSigmaMin:
      return "sigma-min";
  }
  return "?";
}

void GaitConfig::validate() const {
  using base::Range;
  constexpr std::string_view who = "GaitConfig";
  base::require_in(who, "touchdown_force_N", touchdown_force_N, base::kPositive);
  base::require_in(who, "search_speed_m_s", search_speed_m_s, base::kPositive);
  base::require_in(who, "search_limit_m", search_limit_m, base::kPositive);
  base::require_in(who, "sigma_min_stop_m", sigma_min_stop_m, base::kNonNegative);
  base::require_in(who, "liftoff_clearance_m", liftoff_clearance_m, base::kPositive);
  base::require_in(who, "approach_height_m", approach_height_m, base::kPositive);
  base::require_in(who, "apex_fraction", apex_fraction, Range::open(0.0, 1.0));
  if (!(liftoff_fraction > 0.0 && liftoff_fraction < apex_fraction)) {
    base::fail_range(who, "liftoff_fraction", base::format_number(liftoff_fraction),
                     "(0, apex_fraction = " + base::format_number(apex_fraction) + ")");
  }
  if (!(approach_fraction > apex_fraction && approach_fraction < 1.0)) {
    base::fail_range(who, "approach_fraction", base::format_number(approach_fraction),
                     "(apex_fraction = " + base::format_number(apex_fraction) + ", 1)");
  }
  base::require_in(who, "region_area_tolerance_m2", region_area_tolerance_m2, base::kPositive);
  base::require_in(who, "region_max_vertices", region_max_vertices, 3, kMaxRegionVertices);
  base::require_in(who, "region_margin_m", region_margin_m, base::kNonNegative);
  base::require_in(who, "target_check_residual", target_check_residual, base::kPositive);
  base::require_in(who, "target_move_fraction", target_move_fraction, Range::open_closed(0.0, 1.0));
  base::require_in(who, "target_max_moves", target_max_moves, 0, 1000);
  base::require_in(who, "reach_margin_m", reach_margin_m, Range::closed(0.0, 0.2));
  for (std::size_t i = 0; i < gait_sequence.size(); ++i) {
    const std::string key = base::indexed("gait_sequence", static_cast<int>(i));
    if (!base::is_named(base::names(model::kLegNames), gait_sequence[i]))
      base::fail_range(who, key, base::format_number(static_cast<int>(gait_sequence[i])), "one of LF, RF, LH, RH");
    for (std::size_t j = 0; j < i; ++j) {
      if (gait_sequence[j] == gait_sequence[i]) {
        base::fail_range(
            who, key, model::leg_name(gait_sequence[i]),
            "a permutation of LF, RF, LH, RH (repeats " + base::indexed("gait_sequence", static_cast<int>(j)) + ")");
      }
    }
  }
  base::require_in(who, "step_length_offset_m", step_length_offset_m, Range::closed(0.0, 1.0));
  base::require_in(who, "step_height_m", step_height_m, Range::open_closed(0.0, 1.0));
  base::require_in(who, "stability_margin_m", stability_margin_m, Range::closed(0.0, 1.0));
  base::require_in(who, "t_move_com_s", t_move_com_s, base::kPositive);
  base::require_in(who, "t_load_s", t_load_s, base::kPositive);
  base::require_in(who, "t_swing_s", t_swing_s, base::kPositive);
  base::require_in(who, "height_m", height_m, Range::open_closed(0.0, 2.0));
}

StaticWalk::StaticWalk(const control::ControllerConfig& cc, const GaitConfig& gc, const model::HyqModel& m)
    : cc_(cc), gc_(gc), model_(m), f_max_default_(cc.f_max_mass_multiple * m.total_mass()), planner_(cc, gc, m) {}

Vec3 StaticWalk::contact_point_W(const GaitInput& in, int leg) const noexcept {
  return planner_.contact_point_W(in, leg);
}

void StaticWalk::reset(const GaitInput& in) noexcept {
  if (!input_usable(in)) {
    ++counters_.invalid_inputs;  // an unusable estimate cannot say where to stand
    return;
  }
  initialized_ = true;
  phase_ = Phase::kStand;
  leg_ = -1;
  sequence_index_ = 0;
  walking_ = false;
  halt_ = false;
  no_ground_ = false;
  search_stop_ = SearchStop::kNone;
  leg_held_ = false;
  searching_ = false;
  swing_done_ = false;
  distance_target_ = 0.0;
  travelled_ = 0.0;
  walk_origin_W_ = in.com_W;
  last_com_W_ = in.com_W;
  // Base held horizontal at the current yaw (Sec. 4.2.1); the walking direction is that yaw's +x.
  const double yaw =
      (std::abs(in.R_WB(0, 0)) + std::abs(in.R_WB(1, 0)) > 1e-9) ? std::atan2(in.R_WB(1, 0), in.R_WB(0, 0)) : 0.0;
  heading_W_ = Vec3(std::cos(yaw), std::sin(yaw), 0.0);
  R_des_ = Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix();
  phase_start_s_ = in.time_s;
  last_time_s_ = in.time_s;
  com_spline_.set_constant(in.com_W);
  com_spline_start_s_ = in.time_s;
  com_target_W_ = in.com_W;
  last_plan_ = StepPlan{};
  planner_.cancel();
  height_search_.cancel();
  stance_ = {true, true, true, true};
  f_min_.fill(cc_.f_min_N);
  f_max_.fill(f_max_default_);
  q_swing_ref_ = in.q;
  qd_swing_ref_.setZero();
  qdd_swing_ref_.setZero();
  swing_ref_W_ = in.foot_pos_W[0];
  swing_start_W_ = swing_ref_W_;
  swing_target_W_ = swing_ref_W_;
  counters_ = GaitCounters{};
}

bool StaticWalk::walk(double distance_m) noexcept {
  if (!std::isfinite(distance_m) || distance_m < 0.0 || halt_ || no_ground_) return false;
  if (!walking_) {
    walking_ = true;
    distance_target_ = distance_m;
    travelled_ = 0.0;
    walk_origin_W_ = last_com_W_;
  } else {
    distance_target_ += distance_m;
  }
  return true;
}

void StaticWalk::halt() noexcept { halt_ = true; }

bool StaticWalk::resume() noexcept {
  if (!halt_ || phase_ != Phase::kStand || no_ground_) return false;
  halt_ = false;
  return true;
}

bool StaticWalk::forces_exist(const GaitInput& in, Leg swing_leg, const Vec3& com_W) noexcept {
  ++counters_.target_checks;
  return planner_.forces_exist(in, swing_leg, com_W, heading_W_);
}

void StaticWalk::use_plan(const StepPlan& plan) noexcept {
  counters_.target_checks += plan.target_checks;
  counters_.target_moves += plan.target_moves;
  if (plan.region_failed) ++counters_.region_failures;
  last_plan_ = plan;  // SW-GAIT-031: the record of the target (and its region) the step moves to
}

void StaticWalk::count_height(HeightSearch::Outcome outcome) noexcept {
  if (outcome == HeightSearch::Outcome::kLowered) ++counters_.height_limits;
  if (outcome == HeightSearch::Outcome::kFailed) ++counters_.reach_failures;
}

Vec3 StaticWalk::plan_com_target(const GaitInput& in, Leg swing_leg) noexcept {
  const double z = com_spline_.position(in.time_s - com_spline_start_s_).z();
  planner_.begin(in, swing_leg, z, heading_W_, R_des_);
  planner_.finish();
  use_plan(planner_.plan());
  Vec3 target = planner_.plan().com_target_W;
  planner_.cancel();
  return target;
}

double StaticWalk::reach_limited_height(const GaitInput& in, const Vec2& com_xy, double z_max, int skip_leg) noexcept {
  HeightSearch search;
  search.begin(model_, in, R_des_, com_xy, z_max, skip_leg, gc_.reach_margin_m);
  search.advance(HeightSearch::kSteps + 1);
  count_height(search.outcome());
  return search.height();
}

// SW-GAIT-022: the step a walk would start next, and the CoM height it would start from, while the walk stands or
// ends a load (the stance feet are where they will be at the step's start); false when no step can come next.
bool StaticWalk::next_step(const GaitInput& in, Leg& leg, double& z) const noexcept {
  if (halt_ || no_ground_ || leg_held_ || height_search_.active()) return false;
  int index = sequence_index_;
  if (phase_ == Phase::kLoad) {
    if (!walking_ || in.time_s - phase_start_s_ < load_duration_s_ - kPlanLead_s) return false;
    if (swing_done_) index = (index + 1) % model::kNumLegs;
  } else if (phase_ != Phase::kStand) {
    return false;
  }
  leg = gc_.gait_sequence[static_cast<std::size_t>(index)];
  z = com_spline_.position(com_spline_.duration()).z();  // where the CoM spline comes to rest
  return true;
}

void StaticWalk::plan_ahead(const GaitInput& in) noexcept {
  // The input is update()'s of this tick: its verdict stands (no second scan of every value).
  if (!initialized_ || !last_input_usable_ || in.time_s != last_time_s_) return;
  Leg leg = Leg::kLF;
  double z = 0.0;
  if (!next_step(in, leg, z)) return;
  // A finished plan is checked against the inputs every 16th tick (a standing robot's feet do not move; the step's
  // start checks it again in any case).
  if (planner_.done() && (++plan_check_ticks_ & 15U) != 0U) return;
  if (!planner_.matches(in, leg, z, heading_W_)) planner_.begin(in, leg, z, heading_W_, R_des_);
  (void)planner_.step();  // one unit (an LP, a QP check or 4 heights) per tick
}

void StaticWalk::start_step(const GaitInput& in) noexcept {
  const Leg leg = gc_.gait_sequence[static_cast<std::size_t>(sequence_index_)];
  leg_ = static_cast<int>(leg);
  const double t = in.time_s;
  Vec3 p, v, a;
  com_spline_.evaluate(t - com_spline_start_s_, p, v, a);
  height_search_.cancel();  // a stand's recentring still searching is overtaken by the step
  if (planner_.done() && planner_.matches(in, leg, p.z(), heading_W_)) {
    ++counters_.plans_ahead;
  } else {
    // Sec. 3.1 target, then (moving the CoM over the next support triangle stretches the legs it moves away from,
    // uphill the hind ones) the height at which every stance leg keeps its margin: the same work as a plan ahead.
    planner_.begin(in, leg, p.z(), heading_W_, R_des_);
    planner_.finish();
    ++counters_.synchronous_plans;
  }
  const StepPlan& plan = planner_.plan();
  use_plan(plan);
  ++plan_sequence_;
  count_height(plan.height_outcome);
  com_target_W_ = Vec3(plan.com_target_W.x(), plan.com_target_W.y(), plan.height);
  planner_.cancel();
  // Sec. 3.1: minimum-jerk spline from the current desired CoM (continuous reference) to the target.
  com_spline_.set(p, v, a, com_target_W_, Vec3::Zero(), Vec3::Zero(), gc_.t_move_com_s);
  com_spline_start_s_ = t;
  phase_ = Phase::kMoveCom;
  phase_start_s_ = t;
}

void StaticWalk::start_unload(const GaitInput& in) noexcept {
  const std::size_t u = static_cast<std::size_t>(leg_);
  f_start_N_ = std::clamp(in.normal_force_N[u], 0.0, f_max_default_);
  if (!std::isfinite(f_start_N_)) f_start_N_ = f_max_default_;
  f_max_[u] = f_start_N_;
  phase_ = Phase::kUnload;
  phase_start_s_ = in.time_s;
}

void StaticWalk::evaluate_swing(const GaitInput& /*in*/, double t, Vec3& p_W, Vec3& v_W, Vec3& a_W) const noexcept {
  if (t >= swing_knot_s_[4]) {
    p_W = swing_target_W_;
    v_W = -gc_.search_speed_m_s * swing_normal_W_;
    a_W.setZero();
    return;
  }
  int k = 0;
  while (k < 3 && t >= swing_knot_s_[static_cast<std::size_t>(k + 1)]) ++k;
  swing_seg_[static_cast<std::size_t>(k)].evaluate(t - swing_knot_s_[static_cast<std::size_t>(k)], p_W, v_W, a_W);
}

bool StaticWalk::swing_joint_reference(const GaitInput& in, const Vec3& p_W, const Vec3& v_W,
                                       const Vec3& a_W) noexcept {
  const Leg l = static_cast<Leg>(leg_);
  const Vec3 p_B = in.R_WB.transpose() * (p_W - in.base_pos_W);
  Vec3 q_leg = leg_vec(in.q, leg_);
  model::LegKinematics k;
  if (model_.inverse_kinematics(l, p_B, q_leg, &k) != model::HyqModel::IkStatus::kOk) {
    ++counters_.ik_failures;
    qd_swing_ref_.segment<3>(3 * leg_).setZero();
    qdd_swing_ref_.segment<3>(3 * leg_).setZero();
    return false;
  }
  // The base is held still while a leg swings, so ṗ_B = Rᵀ ṗ_W (docs/gait.md).
  const Mat3& J = k.J_B;
  Vec3 qd_leg = Vec3::Zero();
  Vec3 qdd_leg = Vec3::Zero();
  if (std::abs(J.determinant()) > 1e-6) {
    const auto lu = J.partialPivLu();
    qd_leg = lu.solve(in.R_WB.transpose() * v_W);
    // q̈ = J⁻¹(p̈_B − J̇ q̇), J̇ q̇ by a forward difference of J along q̇ (the feed-forward of the swing law,
    // control/swing_leg.hpp; it needs to be right to a few per cent, not exact).
    constexpr double kStep = 1e-4;  // s
    const Vec3 Jdot_qd = (model_.foot_jacobian(l, q_leg + kStep * qd_leg) - J) * qd_leg / kStep;
    qdd_leg = lu.solve(in.R_WB.transpose() * a_W - Jdot_qd);
  }
  q_swing_ref_.segment<3>(3 * leg_) = q_leg;
  qd_swing_ref_.segment<3>(3 * leg_) = qd_leg;
  qdd_swing_ref_.segment<3>(3 * leg_) = qdd_leg;
  return true;
}

void StaticWalk::start_swing(const GaitInput& in) noexcept {
  const std::size_t u = static_cast<std::size_t>(leg_);
  stance_[u] = false;
  f_min_[u] = 0.0;
  f_max_[u] = 0.0;
  const Vec3 n = unit_or_z(in.normal_W[u]);
  swing_normal_W_ = n;
  // Sec. 3.3: stepL = stepLoff forward of the hip, on the surface: the walking direction projected on the plane
  // of n fixes "forward"; the lateral and normal coordinates stay those of the lift-off point.
  Vec3 fwd = heading_W_ - heading_W_.dot(n) * n;
  fwd = fwd.norm() > 1e-6 ? Vec3(fwd.normalized()) : Vec3(n.unitOrthogonal());
  const Vec3 p0 = in.foot_pos_W[u];
  const Vec3 hip_W = in.base_pos_W + in.R_WB * model_.hip_position(static_cast<Leg>(leg_));
  // "w.r.t. the hip" is measured from the point of the foot's surface plane right below the hip (along gravity):
  // the base is level and the CoM moves horizontally, so the footholds keep their horizontal place under the hips.
  // Measuring the hip's own t̂-coordinate would, on a slope rising along the walk, add h·sin θ (≈ 0.16 m at 15°
  // with the hips 0.6 m up) to every step (docs/gait.md, "Height on a slope"). On the groove walls t̂ is horizontal
  // and both readings agree.
  Vec3 below_hip_W = hip_W;
  if (std::abs(n.z()) > 1e-3) below_hip_W -= ((hip_W - p0).dot(n) / n.z()) * Vec3::UnitZ();
  const Vec3 p1 = p0 + ((below_hip_W - p0).dot(fwd) + gc_.step_length_offset_m) * fwd;
  swing_start_W_ = p0;
  swing_target_W_ = p1;
  swing_ref_W_ = p0;

  // Knots: lift-off (clearance right above p0), via point (stepH, halfway), pre-touchdown (above p1), touchdown.
  const double T = gc_.t_swing_s;
  swing_knot_s_ = {0.0, gc_.liftoff_fraction * T, gc_.apex_fraction * T, gc_.approach_fraction * T, T};
  const std::array<Vec3, 5> K{p0, p0 + gc_.liftoff_clearance_m * n, 0.5 * (p0 + p1) + gc_.step_height_m * n,
                              p1 + gc_.approach_height_m * n, p1};
  std::array<Vec3, 5> V{};
  V[0].setZero();
  V[4] = -gc_.search_speed_m_s * n;  // arrive moving as the search would go on, so the search starts smoothly
  for (std::size_t k = 1; k < 4; ++k) V[k] = (K[k + 1] - K[k - 1]) / (swing_knot_s_[k + 1] - swing_knot_s_[k - 1]);
  for (std::size_t k = 0; k < 4; ++k) {
    swing_seg_[k].set(K[k], V[k], Vec3::Zero(), K[k + 1], V[k + 1], Vec3::Zero(),
                      swing_knot_s_[k + 1] - swing_knot_s_[k]);
  }
  searching_ = false;
  (void)swing_joint_reference(in, p0, Vec3::Zero(), Vec3::Zero());
  phase_ = Phase::kSwing;
  phase_start_s_ = in.time_s;
}

void StaticWalk::start_load(const GaitInput& in, double f_max_start) noexcept {
  const std::size_t u = static_cast<std::size_t>(leg_);
  stance_[u] = true;
  f_start_N_ = std::clamp(f_max_start, 0.0, f_max_default_);
  f_max_[u] = f_start_N_;
  // A halted unload reloads from its current bound with f_min at 0; a touchdown pins f_min to the start value only
  // with load_from_touchdown_force (docs/gait.md).
  f_pin_N_ = swing_done_ ? f_start_N_ : 0.0;
  f_min_[u] = f_pin_N_;
  load_duration_s_ = gc_.t_load_s;
  qd_swing_ref_.segment<3>(3 * leg_).setZero();
  qdd_swing_ref_.segment<3>(3 * leg_).setZero();
  const double t = in.time_s;
  phase_ = Phase::kLoad;
  phase_start_s_ = t;
  if (gc_.height_correction) {
    // Eq. 12 (Sec. 3.4) moved to the CoM: the controller owns the stance references, so instead of lengthening
    // the loading leg we spline the desired CoM height to h_d above the mean foot-centre height (docs/gait.md).
    double z_feet = 0.0;
    for (const Vec3& p : in.foot_pos_W) z_feet += p.z() / model::kNumLegs;
    // h_d is measured at the CoM along gravity (eq. 12); on a slope under a level base it is capped so that every
    // stance leg keeps its reach margin (the hind legs uphill would otherwise end at the edge of their workspace).
    begin_height_search(in, com_spline_.position(t - com_spline_start_s_).head<2>(), z_feet + gc_.height_m);
  }
}

// SW-GAIT-022: the height search of a load or a stand starts in the phase's first tick and, when it needs more than
// StepPlanner::kUnitHeights heights, goes on over the next ticks (the reference holds its course meanwhile); the
// spline to the found height then ends when the phase's own spline would have (t_load, t_mcom after its start).
void StaticWalk::begin_height_search(const GaitInput& in, const Vec2& com_xy, double z_max) noexcept {
  height_search_.begin(model_, in, R_des_, com_xy, z_max, -1, gc_.reach_margin_m);
  advance_height_search(in.time_s);
  if (height_search_.active()) ++counters_.deferred_heights;
}

void StaticWalk::advance_height_search(double t) noexcept {
  if (!height_search_.active() || !height_search_.advance(StepPlanner::kUnitHeights)) return;
  count_height(height_search_.outcome());
  const double duration = phase_ == Phase::kLoad ? load_duration_s_ : gc_.t_move_com_s;
  Vec3 p, v, a;
  com_spline_.evaluate(t - com_spline_start_s_, p, v, a);
  Vec3 target = p;
  target.z() = height_search_.height();
  if (phase_ == Phase::kStand) {
    target.head<2>() = com_target_W_.head<2>();  // the feet's centroid (enter_stand)
    com_target_W_ = target;
  }
  com_spline_.set(p, v, a, target, Vec3::Zero(), Vec3::Zero(), duration - (t - phase_start_s_));
  com_spline_start_s_ = t;
  height_search_.cancel();
}

void StaticWalk::enter_stand(const GaitInput& in) noexcept {
  const double t = in.time_s;
  phase_ = Phase::kStand;
  phase_start_s_ = t;
  if (!leg_held_) leg_ = -1;
  Vec3 p, v, a;
  com_spline_.evaluate(t - com_spline_start_s_, p, v, a);
  const bool all_stance = stance_[0] && stance_[1] && stance_[2] && stance_[3];
  if (gc_.stand_recenter && all_stance) {
    Vec2 mean = Vec2::Zero();
    for (int leg = 0; leg < model::kNumLegs; ++leg) mean += contact_point_W(in, leg).head<2>() / model::kNumLegs;
    // Over the feet's centroid, at the height at which every stance leg keeps its margin; from the current desired
    // state (it may be moving, e.g. a halted move-CoM) to rest there (advance_height_search sets the spline).
    com_target_W_ = Vec3(mean.x(), mean.y(), p.z());
    begin_height_search(in, mean, p.z());
    return;
  }
  com_spline_.set(p, v, a, p, Vec3::Zero(), Vec3::Zero(), gc_.t_move_com_s);  // to rest where it is
  com_spline_start_s_ = t;
  com_target_W_ = p;
}

bool StaticWalk::input_usable(const GaitInput& in) noexcept {
  if (!std::isfinite(in.time_s) || !in.base_pos_W.allFinite() || !in.R_WB.allFinite() || !in.com_W.allFinite() ||
      !in.q.allFinite() || !std::isfinite(in.mu) || !(in.mu > 0.0))
    return false;
  for (const Vec3& p : in.foot_pos_W)
    if (!p.allFinite()) return false;
  for (const Vec3& n : in.normal_W)
    if (!n.allFinite()) return false;
  return true;
}

void StaticWalk::update(const GaitInput& in, control::ControlInput& ctrl) noexcept {
  if (!input_usable(in)) {
    // Nothing advances on an unusable estimate: the last outputs are repeated (at the last good time), so the
    // controller keeps its references; the safety monitor judges the estimate itself.
    ++counters_.invalid_inputs;
    last_input_usable_ = false;
    if (initialized_) write_output(last_time_s_, ctrl);
    return;
  }
  last_input_usable_ = true;
  if (!initialized_) reset(in);
  advance_height_search(in.time_s);
  last_com_W_ = in.com_W;
  if (walking_) travelled_ = (in.com_W - walk_origin_W_).dot(heading_W_);
  const double t = in.time_s;
  const double tau = t - phase_start_s_;
  const std::size_t u = static_cast<std::size_t>(std::max(leg_, 0));

  switch (phase_) {
    case Phase::kStand:
      if (walking_ && (halt_ || no_ground_ || leg_held_)) walking_ = false;
      if (walking_) {
        if (travelled_ >= distance_target_) {
          walking_ = false;
        } else {
          start_step(in);
        }
      }
      break;
    case Phase::kMoveCom:
      if (halt_) {
        enter_stand(in);
      } else if (tau >= gc_.t_move_com_s) {
        start_unload(in);
      }
      break;
    case Phase::kUnload: {
      // Sec. 3.2: f_max spline from the current normal force to 0; f_min follows to 0.
      const double s = min_jerk(tau / gc_.t_load_s);
      f_max_[u] = std::max(0.0, f_start_N_ * (1.0 - s));
      f_min_[u] = std::max(0.0, std::min(cc_.f_min_N, f_max_[u]) * (1.0 - s));
      if (halt_) {
        start_load(in, f_max_[u]);  // reload from where the bound is; the leg never lifts
        swing_done_ = false;
      } else if (tau >= gc_.t_load_s) {
        start_swing(in);
        swing_done_ = true;
      }
      break;
    }
    case Phase::kSwing: {
      if (leg_held_) break;
      const double n_force = in.normal_force_N[u];
      const bool touch = std::isfinite(n_force) && n_force > gc_.touchdown_force_N;
      const double T = gc_.t_swing_s;
      if (!searching_) {
        // Sec. 3.3: during the downward motion a contact ends the swing early.
        if (touch && tau >= gc_.apex_fraction * T) {
          if (tau < T) ++counters_.early_touchdowns;
          swing_ref_W_ = in.foot_pos_W[u];
          start_load(in, gc_.load_from_touchdown_force ? n_force : 0.0);
          break;
        }
        if (tau >= T) {
          searching_ = true;
          ++counters_.searches;
        } else {
          Vec3 p, v, a;
          evaluate_swing(in, tau, p, v, a);
          swing_ref_W_ = p;
          (void)swing_joint_reference(in, p, v, a);
          break;
        }
      }
      // Searching motion: along −n at constant speed until contact, the search limit, the workspace limit or
      // σ_min(J_foot) < sigma_min_stop_m.
      if (touch) {
        swing_ref_W_ = in.foot_pos_W[u];
        start_load(in, gc_.load_from_touchdown_force ? n_force : 0.0);
        break;
      }
      const double depth = gc_.search_speed_m_s * (tau - T);
      const Vec3 p = swing_target_W_ - depth * swing_normal_W_;
      const Vec3 v = -gc_.search_speed_m_s * swing_normal_W_;
      SearchStop stop = depth > gc_.search_limit_m ? SearchStop::kSearchLimit : SearchStop::kNone;
      if (stop == SearchStop::kNone) {
        const model::JointVector q_prev = q_swing_ref_;
        if (!swing_joint_reference(in, p, v, Vec3::Zero())) {
          stop = SearchStop::kWorkspace;
        } else if (model_.jacobian_sigma_min(static_cast<Leg>(leg_), leg_vec(q_swing_ref_, leg_)) <
                   gc_.sigma_min_stop_m) {
          stop = SearchStop::kSigmaMin;
        }
        if (stop != SearchStop::kNone) {
          q_swing_ref_ = q_prev;  // hold the last good reference
        } else {
          swing_ref_W_ = p;
        }
      }
      if (stop != SearchStop::kNone) {
        search_stop_ = stop;
        // No ground: a defined event (the safety monitor decides), not a fall. The leg stays where it is, the
        // three stance legs hold the robot (its CoM is inside their support region), the walk ends.
        no_ground_ = true;
        leg_held_ = true;
        walking_ = false;
        ++counters_.no_ground_events;
        qd_swing_ref_.segment<3>(3 * leg_).setZero();
        qdd_swing_ref_.segment<3>(3 * leg_).setZero();
        enter_stand(in);
      }
      break;
    }
    case Phase::kLoad: {
      const double s = min_jerk(tau / load_duration_s_);
      f_max_[u] = f_start_N_ + (f_max_default_ - f_start_N_) * s;
      f_min_[u] = std::max(0.0, f_pin_N_ + (cc_.f_min_N - f_pin_N_) * s);  // ≥ 0 despite rounding
      if (tau >= load_duration_s_) {
        f_max_[u] = f_max_default_;
        f_min_[u] = cc_.f_min_N;
        if (swing_done_) {
          ++counters_.steps;
          sequence_index_ = (sequence_index_ + 1) % model::kNumLegs;
        }
        swing_done_ = false;
        leg_ = -1;
        if (walking_ && !halt_ && travelled_ < distance_target_) {
          start_step(in);
        } else {
          walking_ = false;
          enter_stand(in);
        }
      }
      break;
    }
  }
  last_time_s_ = t;
  write_output(t, ctrl);
}

void StaticWalk::write_output(double t, control::ControlInput& ctrl) noexcept {
  ctrl.stance = stance_;
  ctrl.f_min_N = f_min_;
  ctrl.f_max_N = f_max_;
  ctrl.walk_direction_W = heading_W_;
  Vec3 p, v, a;
  com_spline_.evaluate(t - com_spline_start_s_, p, v, a);
  ctrl.desired.com_W = p;
  ctrl.desired.com_vel_W = v;
  ctrl.desired.com_acc_W = a;
  ctrl.desired.R_WB = R_des_;
  ctrl.desired.omega_W.setZero();
  ctrl.desired.omega_dot_W.setZero();
  // Swing references matter only for legs out of stance (the others hold the angles of the last reset or swing,
  // unused by the controller, finite for its input check).
  ctrl.q_swing_ref = q_swing_ref_;
  ctrl.qd_swing_ref.setZero();
  ctrl.qdd_swing_ref.setZero();
  for (int leg = 0; leg < model::kNumLegs; ++leg) {
    if (!stance_[static_cast<std::size_t>(leg)]) {
      ctrl.qd_swing_ref.segment<3>(3 * leg) = qd_swing_ref_.segment<3>(3 * leg);
      ctrl.qdd_swing_ref.segment<3>(3 * leg) = qdd_swing_ref_.segment<3>(3 * leg);
    }
  }
}

}  // namespace steepwalk::gait
