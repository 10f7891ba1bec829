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

Vec3 unit_or_z(const Vec3& n) noexcept {
  const double len = n.norm();
  return (len > 1e-9 && std::isfinite(len)) ? Vec3(n / len) : Vec3(Vec3::UnitZ());
}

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
    for (std::size_t j = 0; j < i; ++j)
      if (gait_sequence[j] == gait_sequence[i])
        base::fail_range(who, key, model::leg_name(gait_sequence[i]),
                         "a permutation of LF, RF, LH, RH (repeats " +
                             base::indexed("gait_sequence", static_cast<int>(j)) + ")");
  }
  base::require_in(who, "step_length_offset_m", step_length_offset_m, Range::closed(0.0, 1.0));
  base::require_in(who, "step_height_m", step_height_m, Range::open_closed(0.0, 1.0));
  base::require_in(who, "stability_margin_m", stability_margin_m, Range::closed(0.0, 1.0));
  base::require_in(who, "t_move_com_s", t_move_com_s, base::kPositive);
  base::require_in(who, "t_load_s", t_load_s, base::kPositive);
  base::require_in(who, "t_swing_s", t_swing_s, base::kPositive);
  base::require_in(who, "height_m", height_m, Range::open_closed(0.0, 2.0));
}

namespace {
// The 3-foot check needs feasibility, not the controller's trade-off: a force-norm regulariser with a tiny weight
// makes the least-squares residual ≈ 0 whenever the wrench can be produced.
control::GrfSettings check_settings(const control::ControllerConfig& cc) noexcept {
  control::GrfSettings s = control::GrfSettings::from(cc);
  s.regularization = control::Regularization::kForceNorm;
  s.alpha = 1e-6;
  s.torque_limit_constraints = false;
  return s;
}
}  // namespace

StaticWalk::StaticWalk(const control::ControllerConfig& cc, const GaitConfig& gc, const model::HyqModel& m)
    : cc_(cc),
      gc_(gc),
      model_(m),
      mass_(m.total_mass()),
      f_max_default_(cc.f_max_mass_multiple * m.total_mass()),
      check_qp_(check_settings(cc)) {}

Vec3 StaticWalk::contact_point_W(const GaitInput& in, int leg) const noexcept {
  const std::size_t u = static_cast<std::size_t>(leg);
  return in.foot_pos_W[u] - model_.foot_radius() * unit_or_z(in.normal_W[u]);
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
  region_ = SupportRegion{};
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
  int c = 0;
  for (int leg = 0; leg < model::kNumLegs; ++leg) {
    if (leg == static_cast<int>(swing_leg)) continue;
    control::GrfContact& k = check_scene_.contacts[static_cast<std::size_t>(c++)];
    k.p_com_W = contact_point_W(in, leg) - com_W;
    k.normal_W = unit_or_z(in.normal_W[static_cast<std::size_t>(leg)]);
    k.mu = in.mu;
    k.f_min_N = cc_.f_min_N;
    k.f_max_N = f_max_default_;
  }
  check_scene_.num_contacts = c;
  check_scene_.walk_direction_W = heading_W_;
  check_scene_.b.setZero();
  check_scene_.b[2] = mass_ * model::kStandardGravity;  // static: b = m(ẍ^d − g) with ẍ^d = 0, no moment
  const control::GrfResult& r = check_qp_.solve(check_scene_, false);
  ++counters_.target_checks;
  return r.certified && r.wrench_residual <= gc_.target_check_residual * mass_ * model::kStandardGravity;
}

Vec3 StaticWalk::plan_com_target(const GaitInput& in, Leg swing_leg) noexcept {
  std::array<RegionContact, 3> contacts{};
  Vec2 feet_mean = Vec2::Zero();
  int c = 0;
  for (int leg = 0; leg < model::kNumLegs; ++leg) {
    if (leg == static_cast<int>(swing_leg)) continue;
    RegionContact& k = contacts[static_cast<std::size_t>(c++)];
    k.p_W = contact_point_W(in, leg);
    k.normal_W = unit_or_z(in.normal_W[static_cast<std::size_t>(leg)]);
    k.mu = in.mu;
    k.f_min_N = cc_.f_min_N;
    k.f_max_N = f_max_default_;
    feet_mean += k.p_W.head<2>() / 3.0;
  }
  RegionSettings rs;
  rs.pyramid = cc_.friction_pyramid;
  rs.walk_direction_W = heading_W_;
  rs.area_tolerance_m2 = gc_.region_area_tolerance_m2;
  rs.max_vertices = gc_.region_max_vertices;
  const double z = com_spline_.position(in.time_s - com_spline_start_s_).z();

  Vec2 target = feet_mean;
  Vec2 centre = feet_mean;
  if (!compute_support_region(contacts, mass_, rs, region_) || region_.num_vertices < 3) {
    ++counters_.region_failures;
  } else {
    // Fig. 10 / Sec. 3.1: d from the midpoint of the largest edge of the support triangle P_xy T (the three
    // contact points projected on the horizontal plane), along that edge's inward normal (docs/gait.md).
    int best = 0;
    double best_len = -1.0;
    for (int i = 0; i < 3; ++i) {
      const double len =
          (contacts[static_cast<std::size_t>((i + 1) % 3)].p_W - contacts[static_cast<std::size_t>(i)].p_W)
              .head<2>()
              .norm();
      if (len > best_len) {
        best_len = len;
        best = i;
      }
    }
    const Vec2 a = contacts[static_cast<std::size_t>(best)].p_W.head<2>();
    const Vec2 b = contacts[static_cast<std::size_t>((best + 1) % 3)].p_W.head<2>();
    const Vec2 opposite = contacts[static_cast<std::size_t>((best + 2) % 3)].p_W.head<2>();
    const Vec2 e = (b - a) / std::max(best_len, 1e-12);
    Vec2 inward(-e.y(), e.x());
    if (inward.dot(opposite - a) < 0.0) inward = -inward;
    target = 0.5 * (a + b) + gc_.stability_margin_m * inward;
    centre = region_.centroid();
    // A narrow region: walk the target towards the centroid until it is region_margin_m inside (or at it).
    for (int k = 0; k < 40 && region_.inside_margin(target) < gc_.region_margin_m; ++k)
      target += 0.25 * (centre - target);
  }
  // Before unloading: the 3-foot GRF QP must hold the weight at the target; otherwise move it (and count it).
  for (int k = 0; k <= gc_.target_max_moves; ++k) {
    if (forces_exist(in, swing_leg, Vec3(target.x(), target.y(), z))) break;
    if (k == gc_.target_max_moves) break;
    ++counters_.target_moves;
    target += gc_.target_move_fraction * (centre - target);
  }
  return Vec3(target.x(), target.y(), z);
}

double StaticWalk::reach_limited_height(const GaitInput& in, const Vec2& com_xy, double z_max, int skip_leg) noexcept {
  if (!(gc_.reach_margin_m > 0.0)) return z_max;
  // The controller's Sec. 3.1 stance reference: p_B = R_dᵀ(p_W − x_com^d) + Bx_com, Bx_com = R_WBᵀ(com − base).
  const Vec3 com_offset_B = in.R_WB.transpose() * (in.com_W - in.base_pos_W);
  const auto keeps_margin = [&](double z) noexcept {
    const Vec3 com(com_xy.x(), com_xy.y(), z);
    for (int leg = 0; leg < model::kNumLegs; ++leg) {
      if (leg == skip_leg) continue;
      const Leg l = static_cast<Leg>(leg);
      const Vec3 foot_B = R_des_.transpose() * (in.foot_pos_W[static_cast<std::size_t>(leg)] - com) + com_offset_B;
      const Vec3 d = foot_B - model_.hip_position(l);
      const double len = d.norm();
      if (!(len > 1e-6)) return false;
      const Vec3 u = d / len;
      for (const double s : {1.0, -1.0}) {
        Vec3 q = leg_vec(in.q, leg);
        if (model_.inverse_kinematics(l, foot_B + s * gc_.reach_margin_m * u, q) != model::HyqModel::IkStatus::kOk)
          return false;
      }
    }
    return true;
  };
  constexpr double kStep_m = 0.005;
  constexpr int kSteps = 50;  // 0.25 m
  for (int k = 0; k <= kSteps; ++k) {
    const double z = z_max - kStep_m * k;
    if (keeps_margin(z)) {
      if (k > 0) ++counters_.height_limits;
      return z;
    }
  }
  ++counters_.reach_failures;
  return z_max;
}

void StaticWalk::start_step(const GaitInput& in) noexcept {
  leg_ = static_cast<int>(gc_.gait_sequence[static_cast<std::size_t>(sequence_index_)]);
  const double t = in.time_s;
  Vec3 p, v, a;
  com_spline_.evaluate(t - com_spline_start_s_, p, v, a);
  com_target_W_ = plan_com_target(in, static_cast<Leg>(leg_));
  // Moving the CoM over the next support triangle stretches the legs it moves away from (uphill: the hind ones):
  // lower it if a stance leg (all four: the swing leg still carries load until the unload) would lose its margin.
  com_target_W_.z() = reach_limited_height(in, com_target_W_.head<2>(), p.z(), -1);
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
  for (std::size_t k = 0; k < 4; ++k)
    swing_seg_[k].set(K[k], V[k], Vec3::Zero(), K[k + 1], V[k + 1], Vec3::Zero(),
                      swing_knot_s_[k + 1] - swing_knot_s_[k]);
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
  if (gc_.height_correction) {
    // Eq. 12 (Sec. 3.4) moved to the CoM: the controller owns the stance references, so instead of lengthening
    // the loading leg we spline the desired CoM height to h_d above the mean foot-centre height (docs/gait.md).
    double z_feet = 0.0;
    for (const Vec3& p : in.foot_pos_W) z_feet += p.z() / model::kNumLegs;
    Vec3 p, v, a;
    com_spline_.evaluate(t - com_spline_start_s_, p, v, a);
    // h_d is measured at the CoM along gravity (eq. 12); on a slope under a level base it is capped so that every
    // stance leg keeps its reach margin (the hind legs uphill would otherwise end at the edge of their workspace).
    const Vec3 target(p.x(), p.y(), reach_limited_height(in, p.head<2>(), z_feet + gc_.height_m, -1));
    com_spline_.set(p, v, a, target, Vec3::Zero(), Vec3::Zero(), load_duration_s_);
    com_spline_start_s_ = t;
  }
  phase_ = Phase::kLoad;
  phase_start_s_ = t;
}

void StaticWalk::enter_stand(const GaitInput& in) noexcept {
  const double t = in.time_s;
  Vec3 p, v, a;
  com_spline_.evaluate(t - com_spline_start_s_, p, v, a);
  Vec3 target = p;
  const bool all_stance = stance_[0] && stance_[1] && stance_[2] && stance_[3];
  if (gc_.stand_recenter && all_stance) {
    Vec2 mean = Vec2::Zero();
    for (int leg = 0; leg < model::kNumLegs; ++leg) mean += contact_point_W(in, leg).head<2>() / model::kNumLegs;
    target.head<2>() = mean;
    target.z() = reach_limited_height(in, target.head<2>(), p.z(), -1);  // every stance leg keeps its margin
  }
  // From the current desired state (it may be moving, e.g. a halted move-CoM) to rest at the target.
  com_spline_.set(p, v, a, target, Vec3::Zero(), Vec3::Zero(), gc_.t_move_com_s);
  com_spline_start_s_ = t;
  com_target_W_ = target;
  phase_ = Phase::kStand;
  phase_start_s_ = t;
  if (!leg_held_) leg_ = -1;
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
    if (initialized_) write_output(last_time_s_, ctrl);
    return;
  }
  if (!initialized_) reset(in);
  last_com_W_ = in.com_W;
  if (walking_) travelled_ = (in.com_W - walk_origin_W_).dot(heading_W_);
  const double t = in.time_s;
  const double tau = t - phase_start_s_;
  const std::size_t u = static_cast<std::size_t>(std::max(leg_, 0));

  switch (phase_) {
    case Phase::kStand:
      if (walking_ && (halt_ || no_ground_ || leg_held_)) walking_ = false;
      if (walking_) {
        if (travelled_ >= distance_target_)
          walking_ = false;
        else
          start_step(in);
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
      bool stop = depth > gc_.search_limit_m;
      if (!stop) {
        const model::JointVector q_prev = q_swing_ref_;
        stop = !swing_joint_reference(in, p, v, Vec3::Zero()) ||
               model_.jacobian_sigma_min(static_cast<Leg>(leg_), leg_vec(q_swing_ref_, leg_)) < gc_.sigma_min_stop_m;
        if (stop)
          q_swing_ref_ = q_prev;  // hold the last good reference
        else
          swing_ref_W_ = p;
      }
      if (stop) {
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
  for (int leg = 0; leg < model::kNumLegs; ++leg)
    if (!stance_[static_cast<std::size_t>(leg)]) {
      ctrl.qd_swing_ref.segment<3>(3 * leg) = qd_swing_ref_.segment<3>(3 * leg);
      ctrl.qdd_swing_ref.segment<3>(3 * leg) = qdd_swing_ref_.segment<3>(3 * leg);
    }
}

}  // namespace steepwalk::gait
