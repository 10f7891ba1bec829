// SafetyMonitor: the conditions, timers and ways back of the policy table in safety_monitor.hpp / docs/safety.md.
#include <steepwalk/safety/safety_monitor.hpp>

#include <steepwalk/base/contract.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace steepwalk::safety {

// The bit values are the ABI's (the monitor's faults go into sw_command.faults unchanged).
// NOLINTNEXTLINE(misc-redundant-expression): the macros against their literal values, which the bit table relies on
static_assert(SW_FAULT_SENSOR_NONFINITE == 1u << 0 && SW_FAULT_LATCHED == 1u << 12 && SW_NUM_FAULT_BITS == 20);
static_assert(static_cast<int>(Level::kSafeStop) + 1 == kNumLevels);

namespace {

// Timers sum dt of about 1e-3 s; a tolerance far below one tick keeps 100 × 0.001 from falling short of 0.1.
constexpr double kTimeEpsilon_s = 1e-9;

// x − x is 0 for a finite x and NaN otherwise, and a NaN stays in a sum: no branch per value (the frame is checked
// on every tick).
bool all_finite(const double* p, int n) noexcept {
  if (p == nullptr) return false;
  double acc = 0.0;
  for (int i = 0; i < n; ++i) acc += p[i] - p[i];
  return acc == 0.0;
}

// Any finite |p[i]| above bound (non-finite values are the non-finite check's).
bool any_above(const double* p, int n, double bound) noexcept {
  if (p == nullptr) return false;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  bool above = false;
  for (int i = 0; i < n; ++i) {
    const double a = std::abs(p[i]);
    above = above || (a > bound && a < kInf);  // false for NaN
  }
  return above;
}

}  // namespace

const char* level_name(Level level) noexcept {
  switch (level) {
    case Level::kContinue:
      return "continue";
    case Level::kDegraded:
      return "degraded";
    case Level::kDamping:
      return "damping";
    case Level::kSafeStop:
      return "safe_stop";
  }
  return "unknown";
}

void SafetyConfig::validate() const {
  using base::Range;
  constexpr double kPi = std::numbers::pi;
  constexpr std::string_view who = "SafetyConfig";
  base::require_in(who, "max_roll_pitch_rad", max_roll_pitch_rad, Range::open(0.0, kPi / 2.0));
  base::require_in(who, "joint_limit_margin_rad", joint_limit_margin_rad, Range::closed(0.0, 0.5));
  if (!(joint_sensor_slack_rad > 2.0 * joint_limit_margin_rad && joint_sensor_slack_rad <= kPi)) {
    base::fail_range(who, "joint_sensor_slack_rad", base::format_number(joint_sensor_slack_rad),
                     "(2 * joint_limit_margin_rad = " + base::format_number(2.0 * joint_limit_margin_rad) + ", " +
                         base::format_number(kPi) + "]");
  }
  base::require_in(who, "max_joint_speed_rad_s", max_joint_speed_rad_s, Range::open_closed(0.0, 1000.0));
  base::require_in(who, "max_joint_torque_Nm", max_joint_torque_Nm, Range::open_closed(0.0, 1e4));
  base::require_in(who, "max_gyro_rad_s", max_gyro_rad_s, Range::open_closed(0.0, 1000.0));
  base::require_in(who, "max_acc_m_s2", max_acc_m_s2, Range::open_closed(0.0, 1e4));
  base::require_in(who, "quat_norm_tolerance", quat_norm_tolerance, Range::open_closed(0.0, 0.5));
  base::require_in(who, "max_sensor_gap_s", max_sensor_gap_s, Range::open_closed(0.0, 1.0));
  base::require_in(who, "saturation_time_s", saturation_time_s, Range::open_closed(0.0, 60.0));
  base::require_in(who, "slip_speed_m_s", slip_speed_m_s, Range::open_closed(0.0, 10.0));
  base::require_in(who, "slip_time_s", slip_time_s, Range::open_closed(0.0, 10.0));
  base::require_in(who, "contact_loss_time_s", contact_loss_time_s, Range::closed(0.0, 10.0));
  base::require_in(who, "sensor_fault_ticks_to_latch", sensor_fault_ticks_to_latch, 1, 1000000);
  base::require_in(who, "recover_ticks", recover_ticks, 1, 1000000);
}

SafetyMonitor::SafetyMonitor(const SafetyConfig& config, const model::HyqModel& model)
    : config_(config),
      cos_max_attitude_(std::cos(config.max_roll_pitch_rad)),
      sin_max_attitude_(std::sin(config.max_roll_pitch_rad)) {
  for (const model::Leg leg : model::kAllLegs) {
    const model::Vec3 lo = model.joint_lower(leg);
    const model::Vec3 hi = model.joint_upper(leg);
    for (int j = 0; j < model::kJointsPerLeg; ++j) {
      q_lower_[static_cast<std::size_t>(model::joint_index(leg, j))] = lo[j];
      q_upper_[static_cast<std::size_t>(model::joint_index(leg, j))] = hi[j];
    }
  }
}

void SafetyMonitor::update(Recoverable& r, bool raise, bool clear_evidence) const noexcept {
  if (raise) {
    r.active = true;
    r.clear_run = 0;
  } else if (r.active) {
    r.clear_run = clear_evidence ? r.clear_run + 1 : 0;
    if (r.clear_run >= config_.recover_ticks) {
      r.active = false;
      r.clear_run = 0;
    }
  }
}

void SafetyMonitor::latch(std::uint32_t cause) noexcept {
  latched_ = true;
  latch_causes_ |= cause;
}

SafetyDecision SafetyMonitor::check(const SafetyInput& in) noexcept {
  ++counters_.ticks;
  double dt = 0.0;
  const std::uint32_t frame_faults = check_frame(in, dt);  // 1. the frame: non-finite, out of range, time
  const bool usable = frame_faults == 0;
  update_sensor_condition(usable, frame_faults);  // 2. damping at once, latched after too many
  check_latching(in, usable);                     // 3. estop, attitude
  if (usable) {                                   // 4. the conditions that need the sensors and dt
    check_joint_limits(in);
    check_saturation(in, dt);
    check_slip_and_contact(in, dt);
  }
  // Controller bits raise on any frame (they are the controller's own verdict); their way back needs usable ticks.
  const std::uint32_t controller_now = in.controller_faults & kDegradingControllerFaults;
  if (controller_now != 0 || usable) update(controller_, controller_now != 0, controller_now == 0);
  controller_bits_ = controller_.active ? controller_bits_ | controller_now : 0;
  if (in.no_ground) no_ground_ = true;
  return decide(in, usable);  // 5. the decision
}

std::uint32_t SafetyMonitor::check_frame(const SafetyInput& in, double& dt) noexcept {
  std::uint32_t frame_faults = 0;
  const bool time_finite = std::isfinite(in.time_s);
  if (!time_finite || !all_finite(in.q, kNumJoints) || !all_finite(in.qd, kNumJoints) ||
      !all_finite(in.tau, kNumJoints) || !all_finite(in.quat_wxyz, 4) || !all_finite(in.gyro_B, 3) ||
      !all_finite(in.acc_B, 3)) {
    frame_faults |= SW_FAULT_SENSOR_NONFINITE;
  }
  bool range = any_above(in.qd, kNumJoints, config_.max_joint_speed_rad_s) ||
               any_above(in.tau, kNumJoints, config_.max_joint_torque_Nm) ||
               any_above(in.gyro_B, 3, config_.max_gyro_rad_s) || any_above(in.acc_B, 3, config_.max_acc_m_s2);
  if (in.q != nullptr) {
    // Beyond the hard stops by this much the encoder, not the joint, is wrong.
    const double slack = config_.joint_sensor_slack_rad;
    for (std::size_t i = 0; i < static_cast<std::size_t>(kNumJoints); ++i) {
      const double q = in.q[i];  // a NaN compares false; ±inf is the non-finite check's
      range = range || (std::abs(q) < std::numeric_limits<double>::infinity() &&
                        (q < q_lower_[i] - slack || q > q_upper_[i] + slack));
    }
  }
  if (all_finite(in.quat_wxyz, 4)) {
    const double* w = in.quat_wxyz;
    const double norm = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2] + w[3] * w[3]);
    if (!(std::abs(norm - 1.0) <= config_.quat_norm_tolerance)) range = true;
  }
  if (range) frame_faults |= SW_FAULT_SENSOR_RANGE;

  dt = 0.0;
  if (time_finite) {
    if (have_time_) {
      dt = in.time_s - last_time_s_;
      // dt ≤ 0: stale (repeated) or backwards; dt > gap: frames were lost. The reference follows the sensor clock
      // either way, so one jump is one bad frame and the way back is the usual recover_ticks of good ones.
      if (!(dt > 0.0) || dt > config_.max_sensor_gap_s) frame_faults |= SW_FAULT_SENSOR_TIME;
    }
    have_time_ = true;
    last_time_s_ = in.time_s;
  }
  last_frame_usable_ = frame_faults == 0;
  if (!last_frame_usable_) {
    dt = 0.0;
    ++counters_.unusable_frames;
  }
  return frame_faults;
}

void SafetyMonitor::update_sensor_condition(bool usable, std::uint32_t frame_faults) noexcept {
  if (!usable) {
    if (!sensor_active_) {
      sensor_active_ = true;
      sensor_bits_ = 0;
      sensor_bad_ticks_ = 0;
    }
    sensor_bits_ |= frame_faults;
    sensor_good_run_ = 0;
    // Counted over the episode, not only consecutively: a sensor that drops every other frame is as broken.
    if (!sensor_latched_ && ++sensor_bad_ticks_ >= config_.sensor_fault_ticks_to_latch) {
      sensor_latched_ = true;
      latch(sensor_bits_);
    }
  } else if (sensor_active_) {
    ++sensor_good_run_;
    if (!sensor_latched_ && sensor_good_run_ >= config_.recover_ticks) {
      sensor_active_ = false;
      sensor_bits_ = 0;
      sensor_bad_ticks_ = 0;
      sensor_good_run_ = 0;
    }
  }
  if (sensor_latched_) latch_causes_ |= sensor_bits_;
}

void SafetyMonitor::check_latching(const SafetyInput& in, bool usable) noexcept {
  if (in.estop) latch(SW_FAULT_ESTOP);
  if (!usable) return;
  // ZYX roll and pitch (R = Rz(yaw) Ry(pitch) Rx(roll), as model::rotation_from_rpy); independent of yaw.
  const double* qw = in.quat_wxyz;
  const double n = std::sqrt(qw[0] * qw[0] + qw[1] * qw[1] + qw[2] * qw[2] + qw[3] * qw[3]);
  const double w = qw[0] / n, x = qw[1] / n, y = qw[2] / n, z = qw[3] / n;
  // roll = atan2(a, b), sin(pitch) = c. With the bound m in (0, π/2) (validated): |roll| > m ⇔ cos(roll) < cos m
  // ⇔ b < 0 or b² < cos²m (a² + b²); |pitch| > m ⇔ |c| > sin m. No trigonometric call in the tick.
  const double a = 2.0 * (w * x + y * z);
  const double b = 1.0 - 2.0 * (x * x + y * y);
  const double c = std::clamp(2.0 * (w * y - z * x), -1.0, 1.0);
  const bool roll_beyond = b < 0.0 || b * b < cos_max_attitude_ * cos_max_attitude_ * (a * a + b * b);
  attitude_beyond_ = roll_beyond || std::abs(c) > sin_max_attitude_;
  if (attitude_beyond_) latch(SW_FAULT_ATTITUDE);
}

void SafetyMonitor::check_joint_limits(const SafetyInput& in) noexcept {
  double excursion = 0.0;  // largest distance beyond a limit, rad
  for (std::size_t i = 0; i < static_cast<std::size_t>(kNumJoints); ++i)
    excursion = std::max({excursion, q_lower_[i] - in.q[i], in.q[i] - q_upper_[i]});
  const double m = config_.joint_limit_margin_rad;
  const Level now = excursion > 2.0 * m ? Level::kDamping : (excursion > m ? Level::kDegraded : Level::kContinue);
  if (static_cast<int>(now) > static_cast<int>(joint_level_)) {
    joint_level_ = now;
    joint_clear_run_ = 0;
  } else if (joint_level_ != Level::kContinue) {
    // Way back: within the limits themselves (not the margin), so a joint resting at limit + margin cannot toggle
    // the fault.
    joint_clear_run_ = excursion <= 0.0 ? joint_clear_run_ + 1 : 0;
    if (joint_clear_run_ >= config_.recover_ticks) {
      joint_level_ = Level::kContinue;
      joint_clear_run_ = 0;
    }
  }
}

void SafetyMonitor::check_saturation(const SafetyInput& in, double dt) noexcept {
  bool any_saturated = false, saturation_sustained = false;
  for (std::size_t i = 0; i < static_cast<std::size_t>(kNumJoints); ++i) {
    saturated_time_s_[i] = in.saturated[i] ? saturated_time_s_[i] + dt : 0.0;
    any_saturated = any_saturated || in.saturated[i];
    saturation_sustained =
        saturation_sustained || (in.saturated[i] && saturated_time_s_[i] >= config_.saturation_time_s - kTimeEpsilon_s);
  }
  update(saturation_, saturation_sustained, !any_saturated);
}

void SafetyMonitor::check_slip_and_contact(const SafetyInput& in, double dt) noexcept {
  bool any_slipping = false, slip_sustained = false, any_lost = false, loss_sustained = false;
  for (std::size_t l = 0; l < static_cast<std::size_t>(kNumLegs); ++l) {
    // NaN speed counts as slipping: an estimator that cannot say is no evidence of grip.
    const bool slipping =
        in.expected_stance[l] && in.contact_est[l] && !(in.foot_slip_speed[l] <= config_.slip_speed_m_s);
    slip_time_s_[l] = slipping ? slip_time_s_[l] + dt : 0.0;
    any_slipping = any_slipping || slipping;
    slip_sustained = slip_sustained || (slipping && slip_time_s_[l] >= config_.slip_time_s - kTimeEpsilon_s);

    const bool lost = in.expected_stance[l] && !in.contact_est[l];
    contact_lost_time_s_[l] = lost ? contact_lost_time_s_[l] + dt : 0.0;
    any_lost = any_lost || lost;
    loss_sustained =
        loss_sustained || (lost && contact_lost_time_s_[l] >= config_.contact_loss_time_s - kTimeEpsilon_s);
  }
  update(slip_, slip_sustained, !any_slipping);
  update(contact_, loss_sustained, !any_lost);
}

SafetyDecision SafetyMonitor::decide(const SafetyInput& in, bool usable) noexcept {
  SafetyDecision d = compose();
  d.faults |= in.controller_faults & kInformationalControllerFaults;
  d.sensors_usable = usable;
  set_level(d.level);
  ++counters_.level_ticks[static_cast<std::size_t>(d.level)];
  for (int k = 0; k < kNumFaultBits; ++k) {
    if ((d.faults >> k) & 1u) ++counters_.fault_ticks[static_cast<std::size_t>(k)];
  }
  return d;
}

SafetyDecision SafetyMonitor::compose() const noexcept {
  SafetyDecision d;
  Level level = Level::kContinue;
  std::uint32_t faults = 0;
  if (sensor_active_) {
    faults |= sensor_bits_;
    level = max_level(level, Level::kDamping);
  }
  if (joint_level_ != Level::kContinue) {
    faults |= SW_FAULT_JOINT_LIMIT;
    level = max_level(level, joint_level_);
  }
  const auto degrade = [&](bool active, std::uint32_t bits) {
    if (!active) return;
    faults |= bits;
    level = max_level(level, Level::kDegraded);
  };
  degrade(saturation_.active, SW_FAULT_TORQUE_SATURATION);
  degrade(controller_.active, controller_bits_);
  degrade(slip_.active, SW_FAULT_FOOT_SLIP);
  degrade(contact_.active, SW_FAULT_CONTACT_LOSS);
  degrade(no_ground_, SW_FAULT_NO_GROUND);
  if (latched_) {
    faults |= latch_causes_ | SW_FAULT_LATCHED;
    level = Level::kSafeStop;
  }
  if (static_cast<int>(level) >= static_cast<int>(Level::kDamping)) faults |= SW_FAULT_DAMPING;
  d.level = level;
  d.faults = faults;
  d.sensors_usable = last_frame_usable_;
  return d;
}

void SafetyMonitor::set_level(Level level) noexcept {
  if (level != level_) ++counters_.level_entries[static_cast<std::size_t>(level)];
  level_ = level;
}

bool SafetyMonitor::clear() noexcept {
  const bool needs_frame = sensor_latched_ || (latch_causes_ & SW_FAULT_ATTITUDE) != 0;
  const bool holds =
      (needs_frame && !last_frame_usable_) || ((latch_causes_ & SW_FAULT_ATTITUDE) != 0 && attitude_beyond_);
  if (holds) {
    ++counters_.clear_refusals;
    return false;
  }
  latched_ = false;
  latch_causes_ = 0;
  if (sensor_latched_) {
    // Back to the damping stage of the episode: it ends after recover_ticks usable frames, as unlatched.
    sensor_latched_ = false;
    sensor_bad_ticks_ = 0;
    if (sensor_good_run_ >= config_.recover_ticks) {
      sensor_active_ = false;
      sensor_bits_ = 0;
      sensor_good_run_ = 0;
    }
  }
  no_ground_ = false;
  // The ABI restarts the controller (sw_clear_faults): its old verdicts no longer describe it.
  controller_ = Recoverable{};
  controller_bits_ = 0;
  ++counters_.clears;
  set_level(compose().level);
  return true;
}

void SafetyMonitor::reset() noexcept {
  have_time_ = false;
  last_time_s_ = 0.0;
  last_frame_usable_ = false;
  sensor_active_ = false;
  sensor_latched_ = false;
  sensor_bits_ = 0;
  sensor_bad_ticks_ = 0;
  sensor_good_run_ = 0;
  latched_ = false;
  latch_causes_ = 0;
  attitude_beyond_ = false;
  joint_level_ = Level::kContinue;
  joint_clear_run_ = 0;
  saturation_ = Recoverable{};
  saturated_time_s_.fill(0.0);
  controller_ = Recoverable{};
  controller_bits_ = 0;
  slip_ = Recoverable{};
  slip_time_s_.fill(0.0);
  contact_ = Recoverable{};
  contact_lost_time_s_.fill(0.0);
  no_ground_ = false;
  ++counters_.resets;
  set_level(Level::kContinue);
}

}  // namespace steepwalk::safety
