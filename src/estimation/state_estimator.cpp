// State estimation (Sec. 4.1 foot forces and contact; leg odometry fused with the IMU). Method and assumptions:
// the header's file comment and docs/estimation.md.
#include "steepwalk/estimation/state_estimator.hpp"

#include <steepwalk/base/contract.hpp>
#include <steepwalk/model/rotation.hpp>

#include <Eigen/LU>

#include <cmath>

namespace steepwalk::estimation {
namespace {

using model::Leg;

// The blends are defined per this tick length, so that the filter's time constants do not depend on the rate.
constexpr double kReferenceTick_s = 1e-3;
// A normal farther than this from unit length is not a normal: the previous one is kept.
constexpr double kNormalTolerance = 0.1;

bool finite(const Vec3& v) noexcept { return v.allFinite(); }

// Filter gain for a per-reference-tick blend b over dt: 1 − (1 − b)^(dt / 1 ms).
double gain(double blend, double dt) noexcept { return 1.0 - std::pow(1.0 - blend, dt / kReferenceTick_s); }

Vec3 horizontal_heading(const Mat3& R_WB) noexcept {
  Vec3 h(R_WB(0, 0), R_WB(1, 0), 0.0);
  const double n = h.norm();
  // Base x axis vertical (never in a walk): any horizontal direction is as good as another.
  return n > 1e-6 ? Vec3(h / n) : Vec3(Vec3::UnitX());
}

}  // namespace

namespace {
// x − x is 0 for every finite x and NaN for ±∞ and NaN, and a NaN in a sum stays: one accumulated sum tells whether
// every value was finite, without a branch per value.
template <class Derived>
double poison(const Eigen::MatrixBase<Derived>& v) noexcept {
  return (v.array() - v.array()).sum();
}
double poison(double x) noexcept { return x - x; }
}  // namespace

bool StateEstimator::state_is_finite(const EstimatorState& st, const Filter& f) noexcept {
  double acc = poison(st.base_pos_W) + poison(st.base_vel_W) + poison(st.R_WB) + poison(st.omega_W) + poison(st.com_W) +
               poison(st.com_vel_W) + poison(st.heading_W) + poison(st.distance_walked_m) + poison(st.time_s) +
               poison(f.com_B) + poison(f.start_pos_W);
  for (std::size_t i = 0; i < kNumLegs; ++i) {
    acc += poison(st.foot_force_W[i]) + poison(st.normal_force_N[i]) + poison(st.foot_pos_W[i]) +
           poison(st.foot_slip_speed[i]) + poison(f.anchor_W[i]) + poison(f.normal_W[i]) + poison(f.slip_vel_W[i]);
  }
  return acc == 0.0;
}

void EstimatorConfig::validate() const {
  using base::Range;
  constexpr std::string_view who = "EstimatorConfig";
  base::require_in(who, "contact_off_N", contact_off_N, base::kNonNegative);
  if (!(std::isfinite(contact_on_N) && contact_on_N > contact_off_N)) {
    base::fail_range(who, "contact_on_N", base::format_number(contact_on_N),
                     "(contact_off_N = " + base::format_number(contact_off_N) + ", inf)");
  }
  base::require_in(who, "contact_debounce_ticks", contact_debounce_ticks, 1, 1000000);
  base::require_in(who, "sigma_min_m", sigma_min_m, base::kPositive);
  base::require_in(who, "velocity_blend", velocity_blend, Range::open_closed(0.0, 1.0));
  base::require_in(who, "position_blend", position_blend, Range::open_closed(0.0, 1.0));
  base::require_in(who, "slip_filter_blend", slip_filter_blend, Range::open_closed(0.0, 1.0));
  base::require_in(who, "nominal_dt_s", nominal_dt_s, base::kPositive);
  base::require_in(who, "max_dt_s", max_dt_s, Range::closed_open(nominal_dt_s, base::kInf));
  base::require_in(who, "quat_norm_tolerance", quat_norm_tolerance, Range::open(0.0, 1.0));
  base::require_in(who, "max_specific_force_mps2", max_specific_force_mps2, base::kPositive);
  base::require_in(who, "max_gyro_rad_s", max_gyro_rad_s, base::kPositive);
}

StateEstimator::StateEstimator(const EstimatorConfig& cfg, const model::HyqModel& model) : cfg_(cfg), model_(model) {
  filter_.normal_W.fill(Vec3::UnitZ());
}

bool StateEstimator::frame_is_usable(const SensorFrame& s, Mat3& R_WB) const noexcept {
  if (!s.q.allFinite() || !s.qd.allFinite() || !s.tau.allFinite() || !finite(s.gyro_B) || !finite(s.acc_B) ||
      !s.quat_WB.coeffs().allFinite()) {
    return false;
  }
  if (s.acc_B.norm() > cfg_.max_specific_force_mps2 || s.gyro_B.norm() > cfg_.max_gyro_rad_s) return false;
  const double n = s.quat_WB.norm();
  if (!(std::abs(n - 1.0) <= cfg_.quat_norm_tolerance)) return false;
  R_WB = orientation(s);
  return true;
}

int StateEstimator::accept_normals(const std::array<Vec3, kNumLegs>& normal_W, Filter& f) const noexcept {
  int replaced = 0;
  for (int i = 0; i < kNumLegs; ++i) {
    const Vec3& n = normal_W[static_cast<std::size_t>(i)];
    const double len = n.norm();
    if (std::isfinite(len) && std::abs(len - 1.0) < kNormalTolerance) {
      f.normal_W[static_cast<std::size_t>(i)] = n / len;
    } else {
      ++replaced;
    }
  }
  return replaced;
}

Mat3 StateEstimator::orientation(const SensorFrame& s) noexcept { return s.quat_WB.normalized().toRotationMatrix(); }

const model::RobotKinematics& StateEstimator::kinematics_of(const SensorFrame& s, const Mat3& R_WB,
                                                            const model::RobotKinematics* given) noexcept {
  const Vec3 gravity_B = R_WB.transpose() * model::HyqModel::standard_gravity_W();
  // The invariant of a shared RobotKinematics: it is this frame's (q and the IMU's gravity direction, bit for bit);
  // otherwise the estimator computes its own (counted: the caller gave the wrong tick's kinematics).
  if (given != nullptr && given->q == s.q && given->gravity_B == gravity_B) return *given;
  if (given != nullptr) ++counters_.kinematics_mismatches;
  model_.kinematics(s.q, gravity_B, kin_);
  return kin_;
}

int StateEstimator::estimate_forces(const SensorFrame& s, const model::RobotKinematics& kin, const Filter& f,
                                    EstimatorState& st) const noexcept {
  int singular = 0;
  for (Leg leg : model::kAllLegs) {
    const auto i = static_cast<std::size_t>(leg);
    const Mat3& J = kin.legs[i].J_B;
    if (!model::HyqModel::sigma_min_at_least(J, cfg_.sigma_min_m)) {
      // Near a stretched knee J⁻ᵀ amplifies torque noise without bound: keep the last valid estimate.
      st.force_valid[i] = false;
      ++singular;
    } else {
      const Vec3 rhs = model::leg_joints(s.tau, leg) - kin.gravity_torques[i];
      // τ = g_leg − Jᵀ f (the leg is quasi-static, Sec. 4.1): solve Jᵀ x = τ − g_leg, f = −x.
      const Vec3 f_B = -model::solve_3x3(J.transpose(), rhs);
      st.foot_force_W[i] = st.R_WB * f_B;
      st.force_valid[i] = true;
    }
    st.normal_force_N[i] = st.foot_force_W[i].dot(f.normal_W[i]);
  }
  return singular;
}

void StateEstimator::reset(const SensorFrame& s, const std::array<Vec3, kNumLegs>& normal_W,
                           const model::RobotKinematics* kinematics) noexcept {
  Mat3 R_WB;
  if (!std::isfinite(s.time_s) || !frame_is_usable(s, R_WB)) {
    ++counters_.rejected_frames;
    state_.initialised = false;
    return;
  }
  const model::RobotKinematics& kin = kinematics_of(s, R_WB, kinematics);
  Filter f = filter_;
  const int bad_normals = accept_normals(normal_W, f);
  EstimatorState st{};
  st.R_WB = R_WB;
  st.omega_W = R_WB * s.gyro_B;
  const int singular = estimate_forces(s, kin, f, st);

  // Base (x, y) = 0 and the mean contact-point height 0 (Sec. 4.2: four feet on the ground at the start).
  std::array<Vec3, kNumLegs> foot_rel_W{};
  double mean_contact_z = 0.0;
  for (Leg leg : model::kAllLegs) {
    const auto i = static_cast<std::size_t>(leg);
    foot_rel_W[i] = R_WB * kin.legs[i].foot_B;
    const Vec3 contact_W = R_WB * model_.contact_point(kin.legs[i], R_WB.transpose() * f.normal_W[i]);
    mean_contact_z += contact_W.z() / kNumLegs;
  }
  st.base_pos_W = Vec3(0.0, 0.0, -mean_contact_z);
  st.base_vel_W.setZero();
  for (std::size_t i = 0; i < kNumLegs; ++i) {
    f.anchor_W[i] = st.base_pos_W + foot_rel_W[i];
    f.lower_R_W[i] = R_WB * kin.legs[i].R_B[2];
    f.debounce[i] = 0;
    f.slip_vel_W[i].setZero();
    st.foot_pos_W[i] = f.anchor_W[i];
    st.contact[i] = true;
    st.stance[i] = expected_stance_[i];
    st.foot_slip_speed[i] = 0.0;
  }
  f.com_B = kin.com_B;
  f.start_pos_W = st.base_pos_W;
  st.com_W = st.base_pos_W + R_WB * f.com_B;
  st.com_vel_W = st.omega_W.cross(R_WB * f.com_B);
  st.heading_W = horizontal_heading(R_WB);
  st.distance_walked_m = 0.0;
  st.time_s = s.time_s;
  st.initialised = true;

  if (!state_is_finite(st, f)) {
    ++counters_.rejected_frames;
    state_.initialised = false;
    return;
  }
  state_ = st;
  filter_ = f;
  counters_.invalid_normals += static_cast<std::uint64_t>(bad_normals);
  counters_.singular_jacobian += static_cast<std::uint64_t>(singular);
  ++counters_.resets;
}

void StateEstimator::update(const SensorFrame& s, const std::array<Vec3, kNumLegs>& normal_W,
                            const model::RobotKinematics* kinematics) noexcept {
  ++counters_.updates;
  if (!state_.initialised) {
    reset(s, normal_W, kinematics);
    return;
  }
  Mat3 R_WB;
  if (!frame_is_usable(s, R_WB)) {
    ++counters_.rejected_frames;
    return;
  }
  const model::RobotKinematics& kin = kinematics_of(s, R_WB, kinematics);
  double dt = s.time_s - state_.time_s;
  bool dt_invalid = false;
  bool dt_clamped = false;
  if (!std::isfinite(dt) || dt <= 0.0) {
    dt = cfg_.nominal_dt_s;
    dt_invalid = true;
  } else if (dt > cfg_.max_dt_s) {
    dt = cfg_.max_dt_s;
    dt_clamped = true;
  }

  if (!(dt == gains_.dt)) {  // the filter gains of this dt (every tick's at a steady rate: computed once)
    gains_.dt = dt;
    gains_.velocity = gain(cfg_.velocity_blend, dt);
    gains_.position = gain(cfg_.position_blend, dt);
    gains_.slip = gain(cfg_.slip_filter_blend, dt);
  }
  Filter f = filter_;
  EstimatorState st = state_;
  const int bad_normals = accept_normals(normal_W, f);
  st.R_WB = R_WB;
  st.omega_W = R_WB * s.gyro_B;
  const int singular = estimate_forces(s, kin, f, st);

  // Contact: hysteresis on the normal force, flipped only after contact_debounce_ticks consecutive ticks beyond
  // the opposite threshold. An invalid force estimate neither advances nor clears the debounce.
  int flips = 0;
  for (std::size_t i = 0; i < kNumLegs; ++i) {
    if (!st.force_valid[i]) continue;
    const double fn = st.normal_force_N[i];
    const bool beyond = st.contact[i] ? fn < cfg_.contact_off_N : fn > cfg_.contact_on_N;
    f.debounce[i] = beyond ? f.debounce[i] + 1 : 0;
    if (f.debounce[i] >= cfg_.contact_debounce_ticks) {
      st.contact[i] = !st.contact[i];
      f.debounce[i] = 0;
      ++flips;
    }
  }

  // Prediction with the IMU: a_W = R acc_B + g (acc_B is the specific force).
  const Vec3 a_W = R_WB * s.acc_B + model::HyqModel::standard_gravity_W();
  const Vec3 v_pred = st.base_vel_W + a_W * dt;
  const Vec3 p_pred = st.base_pos_W + st.base_vel_W * dt + 0.5 * dt * dt * a_W;

  // Leg kinematics of every foot: position relative to the base origin and velocity relative to the base, in W.
  std::array<Vec3, kNumLegs> foot_rel_W{};
  std::array<Vec3, kNumLegs> foot_vel_rel_W{};
  std::array<Mat3, kNumLegs> lower_R_W{};
  std::array<Vec3, kNumLegs> roll_vel_W{};  // ω_l × r n: the centre velocity of a sphere rolling without slip
  std::array<bool, kNumLegs> stance{};
  std::array<Vec3, kNumLegs> centre_W{};  // of the feet that stay in stance
  Vec3 p_kept = Vec3::Zero();
  int n_kept = 0;
  const double r = model_.foot_radius();
  for (Leg leg : model::kAllLegs) {
    const auto i = static_cast<std::size_t>(leg);
    const model::LegKinematics& k = kin.legs[i];
    foot_rel_W[i] = R_WB * k.foot_B;
    foot_vel_rel_W[i] = R_WB * (k.J_B * model::leg_joints(s.qd, leg));
    Mat3 axes_B;
    for (int j = 0; j < model::kJointsPerLeg; ++j) axes_B.col(j) = k.axis_B[static_cast<std::size_t>(j)];
    lower_R_W[i] = R_WB * k.R_B[2];
    const Vec3 omega_l = st.omega_W + R_WB * (axes_B * model::leg_joints(s.qd, leg));
    roll_vel_W[i] = r * omega_l.cross(f.normal_W[i]);
    stance[i] = expected_stance_[i] && st.contact[i];
    if (stance[i] && st.stance[i]) {
      // A stance foot's centre only rolls in W: the anchor plus the rolling since the latch, r (e(R_l R_l,0ᵀ) × n);
      // p_B = centre − R p_foot.
      const Vec3 roll = model::rotation_vector(lower_R_W[i] * f.lower_R_W[i].transpose());
      centre_W[i] = f.anchor_W[i] + r * roll.cross(f.normal_W[i]);
      p_kept += centre_W[i] - foot_rel_W[i];
      ++n_kept;
    }
  }
  // Touchdown: latch the new foot where the feet already in stance put the base (pure kinematics, so the
  // anchors do not inherit the IMU-driven part of p̂, e.g. an accelerometer bias); with none, where p̂ does.
  const Vec3 p_latch = n_kept > 0 ? Vec3(p_kept / n_kept) : p_pred;
  Vec3 p_leg = Vec3::Zero();
  Vec3 v_leg = Vec3::Zero();
  int n_stance = 0;
  int touchdowns = 0;
  for (std::size_t i = 0; i < kNumLegs; ++i) {
    if (stance[i] && !st.stance[i]) {
      f.anchor_W[i] = p_latch + foot_rel_W[i];
      f.lower_R_W[i] = lower_R_W[i];
      centre_W[i] = f.anchor_W[i];  // no rolling yet
      ++touchdowns;
    }
    st.stance[i] = stance[i];
    if (stance[i]) {
      // v_B = v_centre − R J q̇ − ω × R p_foot, v_centre = ω_l × r n for a foot rolling without slip.
      p_leg += centre_W[i] - foot_rel_W[i];
      v_leg += roll_vel_W[i] - foot_vel_rel_W[i] - st.omega_W.cross(foot_rel_W[i]);
      ++n_stance;
    }
  }
  if (n_stance > 0) {
    p_leg /= n_stance;
    v_leg /= n_stance;
    st.base_vel_W = v_pred + gains_.velocity * (v_leg - v_pred);
    st.base_pos_W = p_pred + gains_.position * (p_leg - p_pred);
  } else {
    st.base_vel_W = v_pred;
    st.base_pos_W = p_pred;
  }

  const double slip_gain = gains_.slip;
  for (std::size_t i = 0; i < kNumLegs; ++i) {
    st.foot_pos_W[i] = st.base_pos_W + foot_rel_W[i];
    if (st.stance[i]) {
      // slip: the contact point's velocity, i.e. the centre's minus its rolling
      const Vec3 v_foot = st.base_vel_W + st.omega_W.cross(foot_rel_W[i]) + foot_vel_rel_W[i] - roll_vel_W[i];
      const Vec3& n = f.normal_W[i];
      f.slip_vel_W[i] += slip_gain * ((v_foot - v_foot.dot(n) * n) - f.slip_vel_W[i]);
      st.foot_slip_speed[i] = f.slip_vel_W[i].norm();
    } else {
      f.slip_vel_W[i].setZero();
      st.foot_slip_speed[i] = 0.0;
    }
  }
  const Vec3& com_B = kin.com_B;
  st.com_W = st.base_pos_W + R_WB * com_B;
  st.com_vel_W = st.base_vel_W + st.omega_W.cross(R_WB * com_B) + R_WB * ((com_B - f.com_B) / dt);
  f.com_B = com_B;
  st.distance_walked_m = (st.base_pos_W - f.start_pos_W).dot(st.heading_W);
  st.time_s = dt_invalid ? state_.time_s + dt : s.time_s;

  if (!state_is_finite(st, f)) {
    ++counters_.rejected_frames;
    return;
  }
  state_ = st;
  filter_ = f;
  counters_.invalid_dt += dt_invalid ? 1u : 0u;
  counters_.clamped_dt += dt_clamped ? 1u : 0u;
  counters_.invalid_normals += static_cast<std::uint64_t>(bad_normals);
  counters_.singular_jacobian += static_cast<std::uint64_t>(singular);
  counters_.contact_flips += static_cast<std::uint64_t>(flips);
  counters_.touchdowns += static_cast<std::uint64_t>(touchdowns);
  counters_.no_stance_ticks += n_stance == 0 ? 1u : 0u;
}

}  // namespace steepwalk::estimation
