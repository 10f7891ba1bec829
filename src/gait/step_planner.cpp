// Step planning in bounded slices (step_planner.hpp; SW-GAIT-022; the algorithms are Sec. 3.1's, docs/gait.md).
#include <steepwalk/gait/step_planner.hpp>

#include <steepwalk/gait/support_geometry.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace steepwalk::gait {
namespace {

using model::Leg;

// The 3-foot check needs feasibility, not the controller's trade-off: a force-norm regulariser with a tiny weight
// makes the least-squares residual ≈ 0 whenever the wrench can be produced.
control::GrfSettings check_settings(const control::ControllerConfig& cc) noexcept {
  control::GrfSettings s = control::GrfSettings::from(cc);
  s.regularization = control::Regularization::kForceNorm;
  s.alpha = 1e-6;
  s.torque_limit_constraints = false;
  return s;
}

constexpr double kMatchFoot_m = 0.01;  // the stance feet of a plan made ahead still match within this
constexpr double kMatchNormal = 0.01;  // and their normals within this (Euclidean)
constexpr double kMatchHeight_m = 1e-9;

}  // namespace

// ---- HeightSearch ----

void HeightSearch::begin(const model::HyqModel& m, const GaitInput& in, const Mat3& R_des, const Vec2& com_xy,
                         double z_max, int skip_leg, double margin_m) noexcept {
  model_ = &m;
  R_des_ = R_des;
  // The controller's Sec. 3.1 stance reference: p_B = R_dᵀ(p_W − x_com^d) + Bx_com, Bx_com = R_WBᵀ(com − base).
  com_offset_B_ = in.R_WB.transpose() * (in.com_W - in.base_pos_W);
  foot_W_ = in.foot_pos_W;
  q_ = in.q;
  com_xy_ = com_xy;
  z_max_ = z_max;
  margin_ = margin_m;
  skip_leg_ = skip_leg;
  next_ = 0;
  height_ = z_max;
  outcome_ = margin_m > 0.0 ? Outcome::kPending : Outcome::kUnchanged;
}

bool HeightSearch::keeps_margin(double z) const noexcept {
  const Vec3 com(com_xy_.x(), com_xy_.y(), z);
  for (int leg = 0; leg < model::kNumLegs; ++leg) {
    if (leg == skip_leg_) continue;
    const Leg l = static_cast<Leg>(leg);
    const Vec3 foot_B = R_des_.transpose() * (foot_W_[static_cast<std::size_t>(leg)] - com) + com_offset_B_;
    const Vec3 d = foot_B - model_->hip_position(l);
    const double len = d.norm();
    if (!(len > 1e-6)) return false;
    const Vec3 u = d / len;
    for (const double s : {1.0, -1.0}) {
      Vec3 q = q_.segment<3>(3 * leg);
      if (model_->inverse_kinematics(l, foot_B + s * margin_ * u, q) != model::HyqModel::IkStatus::kOk) return false;
    }
  }
  return true;
}

bool HeightSearch::advance(int max_heights) noexcept {
  if (model_ == nullptr) return false;
  for (int n = 0; n < max_heights && outcome_ == Outcome::kPending; ++n) {
    const double z = z_max_ - kStep_m * next_;
    if (keeps_margin(z)) {
      height_ = z;
      outcome_ = next_ > 0 ? Outcome::kLowered : Outcome::kUnchanged;
    } else if (next_ == kSteps) {
      height_ = z_max_;  // no height keeps the margin: unchanged, counted by the walk as a reach failure
      outcome_ = Outcome::kFailed;
    }
    ++next_;
  }
  return done();
}

// ---- StepPlanner ----

StepPlanner::StepPlanner(const control::ControllerConfig& cc, const GaitConfig& gc, const model::HyqModel& m)
    : cc_(cc),
      gc_(gc),
      model_(m),
      mass_(m.total_mass()),
      f_max_(cc.f_max_mass_multiple * m.total_mass()),
      check_qp_(check_settings(cc)) {}

Vec3 StepPlanner::contact_point_W(const GaitInput& in, int leg) const noexcept {
  const std::size_t u = static_cast<std::size_t>(leg);
  return in.foot_pos_W[u] - model_.foot_radius() * unit_or_z(in.normal_W[u]);
}

void StepPlanner::stance_contacts(const GaitInput& in, Leg swing_leg,
                                  std::array<RegionContact, 3>& contacts) const noexcept {
  int c = 0;
  for (int l = 0; l < model::kNumLegs; ++l) {
    if (l == static_cast<int>(swing_leg)) continue;
    RegionContact& k = contacts[static_cast<std::size_t>(c++)];
    k.p_W = contact_point_W(in, l);
    k.normal_W = unit_or_z(in.normal_W[static_cast<std::size_t>(l)]);
    k.mu = in.mu;
    k.f_min_N = cc_.f_min_N;
    k.f_max_N = f_max_;
  }
}

void StepPlanner::begin(const GaitInput& in, Leg leg, double z, const Vec3& heading_W, const Mat3& R_des) noexcept {
  in_ = in;
  R_des_ = R_des;
  heading_W_ = heading_W;
  z_ = z;
  plan_ = StepPlan{};
  plan_.leg = leg;
  stance_contacts(in, leg, contacts_);
  feet_mean_.setZero();
  for (const RegionContact& k : contacts_) feet_mean_ += k.p_W.head<2>() / 3.0;
  RegionSettings rs;
  rs.pyramid = cc_.friction_pyramid;
  rs.walk_direction_W = heading_W_;
  rs.area_tolerance_m2 = gc_.region_area_tolerance_m2;
  rs.max_vertices = gc_.region_max_vertices;
  projection_.begin(contacts_, mass_, rs);
  target_ = feet_mean_;
  centre_ = feet_mean_;
  check_k_ = 0;
  height_.cancel();
  stage_ = Stage::kRegion;
}

void StepPlanner::claim_margins() noexcept {
  std::array<geometry::Point2<double>, 3> tri{};
  int c = 0;
  for (int l = 0; l < model::kNumLegs; ++l) {
    if (l == static_cast<int>(plan_.leg)) continue;
    const std::size_t k = static_cast<std::size_t>(c++);
    plan_.stance_leg[k] = l;
    plan_.stance_p_W[k] = contacts_[k].p_W;
    tri[k] =
        geometry::project(geometry::Point3<double>{contacts_[k].p_W.x(), contacts_[k].p_W.y(), contacts_[k].p_W.z()});
  }
  const std::array<geometry::Point2<double>, 3> ccw = geometry::counter_clockwise(tri);
  plan_.triangle_margin_m = geometry::margin(
      ccw.data(), 3, geometry::Point2<double>{target_.x(), target_.y()}, kMinRegionEdgeLength2,
      [](double x) { return std::sqrt(x); }, -std::numeric_limits<double>::infinity());
  plan_.region_margin_m =
      plan_.region.valid ? plan_.region.inside_margin(target_) : -std::numeric_limits<double>::infinity();
}

void StepPlanner::place_target() noexcept {
  plan_.region = projection_.region();
  const SupportRegion& region = plan_.region;
  if (!region.valid || region.num_vertices < 3) {
    plan_.region_failed = true;  // target: the feet's centroid
    return;
  }
  // Fig. 10 / Sec. 3.1: d from the midpoint of the largest edge of the support triangle P_xy T (the three contact
  // points projected on the plane orthogonal to gravity), along that edge's inward normal (docs/gait.md); the
  // geometry of support_geometry.hpp (SW-GAIT-030), which verification/ rechecks exactly.
  std::array<geometry::Point2<double>, 3> tri{};
  for (std::size_t i = 0; i < 3; ++i) {
    tri[i] =
        geometry::project(geometry::Point3<double>{contacts_[i].p_W.x(), contacts_[i].p_W.y(), contacts_[i].p_W.z()});
  }
  const geometry::Point2<double> t =
      geometry::com_target(tri, gc_.stability_margin_m, [](double x) { return std::sqrt(x); });
  target_ = Vec2(t.x, t.y);
  centre_ = region.centroid();
  // A narrow region: walk the target towards the centroid until it is region_margin_m inside (or at it).
  for (int k = 0; k < 40 && region.inside_margin(target_) < gc_.region_margin_m; ++k)
    target_ += 0.25 * (centre_ - target_);
}

bool StepPlanner::check(const std::array<RegionContact, 3>& contacts, const Vec3& heading_W,
                        const Vec3& com_W) noexcept {
  for (int c = 0; c < 3; ++c) {
    const RegionContact& r = contacts[static_cast<std::size_t>(c)];
    control::GrfContact& k = check_scene_.contacts[static_cast<std::size_t>(c)];
    k.p_com_W = r.p_W - com_W;
    k.normal_W = r.normal_W;
    k.mu = r.mu;
    k.f_min_N = r.f_min_N;
    k.f_max_N = r.f_max_N;
  }
  check_scene_.num_contacts = 3;
  check_scene_.walk_direction_W = heading_W;
  check_scene_.b.setZero();
  check_scene_.b[2] = mass_ * model::kStandardGravity;  // static: b = m(ẍ^d − g) with ẍ^d = 0, no moment
  const control::GrfResult& r = check_qp_.solve(check_scene_, false);
  return r.certified && r.wrench_residual <= gc_.target_check_residual * mass_ * model::kStandardGravity;
}

bool StepPlanner::forces_exist(const GaitInput& in, Leg swing_leg, const Vec3& com_W, const Vec3& heading_W) noexcept {
  std::array<RegionContact, 3> contacts{};
  stance_contacts(in, swing_leg, contacts);
  return check(contacts, heading_W, com_W);
}

bool StepPlanner::step() noexcept {
  ++plan_.units;
  switch (stage_) {
    case Stage::kIdle:
    case Stage::kDone:
      --plan_.units;
      return false;
    case Stage::kRegion:
      if (!projection_.step()) {  // the call that ends the projection solves no LP or its last: place the target
        place_target();
        stage_ = Stage::kCheck;
      }
      return true;
    case Stage::kCheck: {
      // Before unloading: the 3-foot GRF QP must hold the weight at the target; otherwise move it (and count it).
      ++plan_.target_checks;
      const bool holds = check(contacts_, heading_W_, Vec3(target_.x(), target_.y(), z_));
      if (!holds && check_k_ < gc_.target_max_moves) {
        ++plan_.target_moves;
        target_ += gc_.target_move_fraction * (centre_ - target_);
        ++check_k_;
        return true;
      }
      plan_.com_target_W = Vec3(target_.x(), target_.y(), z_);
      claim_margins();
      // Moving the CoM over the next support triangle stretches the legs it moves away from (uphill: the hind
      // ones): lower it if a stance leg (all four: the swing leg still carries load until the unload) would lose
      // its margin.
      height_.begin(model_, in_, R_des_, target_, z_, -1, gc_.reach_margin_m);
      stage_ = Stage::kHeight;
      return true;
    }
    case Stage::kHeight:
      if (height_.advance(kUnitHeights)) {
        plan_.height = height_.height();
        plan_.height_outcome = height_.outcome();
        stage_ = Stage::kDone;
        return false;
      }
      return true;
  }
  return false;
}

bool StepPlanner::matches(const GaitInput& in, Leg leg, double z, const Vec3& heading_W) const noexcept {
  if (stage_ == Stage::kIdle || leg != plan_.leg || in.mu != in_.mu || heading_W != heading_W_ ||
      !(std::abs(z - z_) <= kMatchHeight_m))
    return false;
  for (int l = 0; l < model::kNumLegs; ++l) {
    if (l == static_cast<int>(leg)) continue;
    const std::size_t u = static_cast<std::size_t>(l);
    if (!((in.foot_pos_W[u] - in_.foot_pos_W[u]).squaredNorm() <= kMatchFoot_m * kMatchFoot_m) ||
        !((in.normal_W[u] - in_.normal_W[u]).squaredNorm() <= kMatchNormal * kMatchNormal))
      return false;
  }
  return true;
}

}  // namespace steepwalk::gait
