// steepwalk::safety — the per-tick safety monitor (SW-SAFE-*): checks one tick's evidence (raw sensors, the
// controller's and estimator's flags, the gait's expectations) and decides the severity level of the tick.
//
// The monitor owns the fault conditions, their timers and their ways back; it reads no clock (time is the injected
// sensor time), performs no I/O and knows nothing of the controller's internals: the C ABI composes the tick, maps
// the controller's flags into SafetyInput, and applies the decision (hold stance, damping, latched safe stop).
// It depends on model only, for the joint limits. Policy and every configuration key: docs/safety.md.
//
// Levels (severity order, the ABI's statuses in brackets):
//   kContinue (SW_OK) → kDegraded (SW_DEGRADED: hold stance, gait halted) → kDamping (SW_SAFE_STOP with
//   SW_FAULT_DAMPING, phase SW_PHASE_SAFE: joint damping only, ends by itself) → kSafeStop (SW_SAFE_STOP with
//   SW_FAULT_DAMPING | SW_FAULT_LATCHED: damping only until clear()).
//
// Policy (one row per condition; every row is tested by injection in tests/safety/):
// clang-format off
// | condition (SW_FAULT_ bit)                           | action                       | way back                       |
// |-----------------------------------------------------|------------------------------|--------------------------------|
// | sensor non-finite / out of range / time             | kDamping at once,            | recover_ticks usable frames    |
// |   (SENSOR_NONFINITE, SENSOR_RANGE, SENSOR_TIME)     |   sensors_usable = false     |   in a row                     |
// |   ... sensor_fault_ticks_to_latch bad in an episode | kSafeStop (LATCHED)          | clear(), last frame usable     |
// | roll or pitch > max_roll_pitch_rad (ATTITUDE)       | kSafeStop (robot falling)    | clear(), attitude within bound |
// | joint beyond limit + margin (JOINT_LIMIT)           | kDegraded; + 2 margins:      | within limits, recover_ticks   |
// |                                                     |   kDamping                   |                                |
// | a joint clamped for saturation_time_s               | kDegraded                    | none clamped, recover_ticks    |
// |   (TORQUE_SATURATION)                               |                              |                                |
// | controller QP, WRENCH_RESIDUAL, HALT, NO_STANCE     | kDegraded                    | none of them, recover_ticks;   |
// |                                                     |                              |   or clear()                   |
// | stance foot in contact slips > slip_speed_m_s for   | kDegraded                    | no slip, recover_ticks         |
// |   slip_time_s (FOOT_SLIP)                           |                              |                                |
// | stance foot out of contact contact_loss_time_s      | kDegraded                    | contact back, recover_ticks    |
// |   (CONTACT_LOSS)                                    |                              |                                |
// | swing search ended without ground (NO_GROUND)       | kDegraded                    | clear() (the gait holds)       |
// | estop (ESTOP)                                       | kSafeStop                    | clear()                        |
// clang-format on
//
// Rules common to the rows: the decision's level is the most severe active condition; faults holds every active
// condition's bits (a condition stays active, with its bits, until its way back completes), SW_FAULT_DAMPING when
// level ≥ kDamping and SW_FAULT_LATCHED when kSafeStop, plus this tick's informational TORQUE_CLAMPED and REFERENCE.
// Evidence raises a condition on any frame, but a way back only progresses on usable frames, and checks that need
// the sensors or dt (attitude, joint limits, saturation, slip, contact) are skipped on unusable frames: a
// condition is never cleared by evidence from a tick that could not see the robot.
#pragma once

#include <steepwalk/faults.h>
#include <steepwalk/base/fields.hpp>
#include <steepwalk/model/hyq_model.hpp>

#include <array>
#include <cstdint>
#include <numbers>

namespace steepwalk::safety {

inline constexpr int kNumJoints = model::kNumJoints;
inline constexpr int kNumLegs = model::kNumLegs;
inline constexpr int kNumFaultBits = SW_NUM_FAULT_BITS;
inline constexpr int kNumLevels = 4;

/// The sensor-frame faults: the frame must not reach the estimator or the controller.
inline constexpr std::uint32_t kSensorFaults = SW_FAULT_SENSOR_NONFINITE | SW_FAULT_SENSOR_RANGE | SW_FAULT_SENSOR_TIME;
/// Bits of SafetyInput::controller_faults that degrade the tick (hold stance, gait halted): the controller's own
/// degrading set (control::kDegradingFaults: the WholeBodyController reports TickStatus::kDegraded for exactly these).
inline constexpr std::uint32_t kDegradingControllerFaults =
    SW_FAULT_QP | SW_FAULT_WRENCH_RESIDUAL | SW_FAULT_HALT | SW_FAULT_NO_STANCE;
/// Bits of SafetyInput::controller_faults passed through to the decision, this tick only, without raising the
/// level (an unreachable reference keeps the previous one; what it leads to is caught as a joint-limit or
/// saturation fault). Every other bit is ignored: the monitor owns the sensor, attitude, latch and damping bits.
inline constexpr std::uint32_t kInformationalControllerFaults = SW_FAULT_TORQUE_CLAMPED | SW_FAULT_REFERENCE;

/// Severity of a tick, in increasing order (the integer values order them).
enum class Level : int { kContinue = 0, kDegraded = 1, kDamping = 2, kSafeStop = 3 };

/// "continue", "degraded", "damping", "safe_stop"; "unknown" for a value outside the enum.
const char* level_name(Level level) noexcept;

/// The more severe of two levels.
[[nodiscard]] constexpr Level max_level(Level a, Level b) noexcept {
  return static_cast<int>(a) >= static_cast<int>(b) ? a : b;
}

/// Thresholds and times of the monitor; every key, its range and why its default: docs/safety.md.
struct SafetyConfig {
  double max_roll_pitch_rad = 30.0 * std::numbers::pi / 180.0;  ///< attitude bound on |roll| and |pitch|, (0, π/2)
  double joint_limit_margin_rad = 0.05;   ///< tolerated excursion beyond the model's joint limits, [0, 0.5]
  double joint_sensor_slack_rad = 0.5;    ///< beyond limit + this a reading is a sensor range fault (> 2·margin)
  double max_joint_speed_rad_s = 20.0;    ///< |q̇| range, (0, 1000]
  double max_joint_torque_Nm = 300.0;     ///< |τ measured| range, (0, 1e4]
  double max_gyro_rad_s = 30.0;           ///< |ω_B| per axis, (0, 1000]
  double max_acc_m_s2 = 150.0;            ///< |a_B| per axis (specific force), (0, 1e4]
  double quat_norm_tolerance = 1e-3;      ///< | |q| − 1 | range of the IMU quaternion, (0, 0.5]
  double max_sensor_gap_s = 0.01;         ///< dt above this is a time fault (dt ≤ 0 is stale/backwards), (0, 1]
  double saturation_time_s = 0.5;         ///< a joint clamped this long → sustained saturation, (0, 60]
  double slip_speed_m_s = 0.05;           ///< stance-foot tangential speed counted as slipping, (0, 10]
  double slip_time_s = 0.1;               ///< slipping this long → foot slip, (0, 10]
  double contact_loss_time_s = 0.03;      ///< expected stance out of contact this long → contact loss, [0, 10]
  int sensor_fault_ticks_to_latch = 100;  ///< unusable frames in one sensor episode → latched stop, [1, 1e6]
  int recover_ticks = 500;                ///< usable ticks with the condition clear → it ends, [1, 1e6]

  /// @throws std::invalid_argument "SafetyConfig: <key> = <value> is out of range; allowed: <range>".
  void validate() const;
};

/// The keys of a SafetyConfig (base/fields.hpp), in the order of docs/safety.md.
template <class Self, class V>
requires base::SectionOf<Self, SafetyConfig>
void visit_fields(Self& c, V&& v) {
  v("max_roll_pitch_rad", c.max_roll_pitch_rad);
  v("joint_limit_margin_rad", c.joint_limit_margin_rad);
  v("joint_sensor_slack_rad", c.joint_sensor_slack_rad);
  v("max_joint_speed_rad_s", c.max_joint_speed_rad_s);
  v("max_joint_torque_Nm", c.max_joint_torque_Nm);
  v("max_gyro_rad_s", c.max_gyro_rad_s);
  v("max_acc_m_s2", c.max_acc_m_s2);
  v("quat_norm_tolerance", c.quat_norm_tolerance);
  v("max_sensor_gap_s", c.max_sensor_gap_s);
  v("saturation_time_s", c.saturation_time_s);
  v("slip_speed_m_s", c.slip_speed_m_s);
  v("slip_time_s", c.slip_time_s);
  v("contact_loss_time_s", c.contact_loss_time_s);
  v("sensor_fault_ticks_to_latch", c.sensor_fault_ticks_to_latch);
  v("recover_ticks", c.recover_ticks);
}

/// One tick's evidence. The monitor reads nothing else (no clock, no globals).
struct SafetyInput {
  double time_s = 0.0;                  ///< sensor time (injected), s
  const double* q = nullptr;            ///< 12 joint angles, rad (raw, may be NaN; nullptr = missing → non-finite)
  const double* qd = nullptr;           ///< 12 joint rates, rad/s
  const double* tau = nullptr;          ///< 12 measured joint torques, N m
  const double* quat_wxyz = nullptr;    ///< 4, IMU orientation of B in W
  const double* gyro_B = nullptr;       ///< 3, rad/s
  const double* acc_B = nullptr;        ///< 3, m/s² specific force
  std::uint32_t controller_faults = 0;  ///< SW_FAULT_* bits of the WBC, as mapped by the ABI
  std::array<bool, kNumJoints> saturated{};        ///< joints clamped to τ_max this tick
  std::array<bool, kNumLegs> expected_stance{};    ///< legs the gait treats as stance (loaded, not unloading)
  std::array<bool, kNumLegs> contact_est{};        ///< estimator's contact states
  std::array<double, kNumLegs> foot_slip_speed{};  ///< estimator's stance-foot tangential speeds, m/s (NaN = slip)
  bool no_ground = false;                          ///< the gait's swing search ended without ground
  bool estop = false;                              ///< sw_estop latched
};

/// The monitor's verdict for one tick.
struct SafetyDecision {
  Level level = Level::kContinue;  ///< the most severe active condition
  std::uint32_t faults = 0;        ///< SW_FAULT_* bits of the active conditions (+ DAMPING, LATCHED, TORQUE_CLAMPED)
  bool sensors_usable = false;     ///< false: this frame must not reach the estimator or the controller
};

/// Running totals. reset() keeps them (they count since construction, like sw_counters since sw_create).
struct SafetyCounters {
  std::uint64_t ticks = 0;                                 ///< check() calls
  std::uint64_t unusable_frames = 0;                       ///< check() calls with sensors_usable = false
  std::array<std::uint64_t, kNumFaultBits> fault_ticks{};  ///< check() calls with SW_FAULT bit k set (index k)
  std::array<std::uint64_t, kNumLevels> level_entries{};   ///< changes of level() into each level (index = level)
  std::array<std::uint64_t, kNumLevels> level_ticks{};     ///< check() calls decided at each level
  std::uint64_t clears = 0;                                ///< clear() calls that returned true
  std::uint64_t clear_refusals = 0;  ///< clear() calls refused because a latching condition still held
  std::uint64_t resets = 0;          ///< reset() calls
};

/// The monitor: joint limits read at construction; check() once per tick.
class SafetyMonitor {
 public:
  /// config must be valid (SafetyConfig::validate()) and is held by reference (it must outlive the monitor;
  /// temporaries are refused at compile time); the model's joint limits are read here.
  SafetyMonitor(const SafetyConfig& config, const model::HyqModel& model);
  SafetyMonitor(SafetyConfig&&, const model::HyqModel&) = delete;

  /// Checks one tick's evidence and returns the tick's level and faults. noexcept, allocation-free, bounded time.
  SafetyDecision check(const SafetyInput& in) noexcept;
  /// Leaves a latched safe stop: true (and the latch, the estop, no-ground and controller conditions are dropped;
  /// the controller restarts) if no latching condition holds now — the last frame usable when the latch came from
  /// the sensors or the attitude, and the last attitude within bound. Otherwise false and nothing changes.
  /// Conditions with their own way back (sensor recovery, joint limits, saturation, slip, contact) are kept.
  bool clear() noexcept;
  /// As new (every condition dropped, including a latch; the next frame only sets the reference time). Counters
  /// are kept. The caller decides when a re-initialisation may end a latched stop.
  void reset() noexcept;

  /// Level of the last decision (kContinue before the first check()); updated by clear() and reset().
  [[nodiscard]] Level level() const noexcept { return level_; }
  [[nodiscard]] bool latched() const noexcept { return latched_; }
  [[nodiscard]] const SafetyCounters& counters() const noexcept { return counters_; }
  [[nodiscard]] const SafetyConfig& config() const noexcept { return config_; }

 private:
  // A condition with a hysteresis way back: raised by evidence, ended after recover_ticks clear usable ticks.
  struct Recoverable {
    bool active = false;
    int clear_run = 0;
  };
  void update(Recoverable& r, bool raise, bool clear_evidence) const noexcept;
  // The steps of check(), in its order: the frame's faults (and dt, 0 on an unusable frame); the sensor condition;
  // the latching conditions; the joint limits, the sustained saturation, the slip and the contact loss (usable frames
  // only); the decision and its counters.
  std::uint32_t check_frame(const SafetyInput& in, double& dt) noexcept;
  void update_sensor_condition(bool usable, std::uint32_t frame_faults) noexcept;
  void check_latching(const SafetyInput& in, bool usable) noexcept;
  void check_joint_limits(const SafetyInput& in) noexcept;
  void check_saturation(const SafetyInput& in, double dt) noexcept;
  void check_slip_and_contact(const SafetyInput& in, double dt) noexcept;
  SafetyDecision decide(const SafetyInput& in, bool usable) noexcept;
  void latch(std::uint32_t cause) noexcept;
  [[nodiscard]] SafetyDecision compose() const noexcept;
  void set_level(Level level) noexcept;

  const SafetyConfig& config_;
  double cos_max_attitude_ = 1.0;  // cos and sin of max_roll_pitch_rad
  double sin_max_attitude_ = 0.0;
  std::array<double, kNumJoints> q_lower_{};  // model joint limits, rad
  std::array<double, kNumJoints> q_upper_{};

  // Sensor time reference (the first frame after reset() only sets it).
  bool have_time_ = false;
  double last_time_s_ = 0.0;
  bool last_frame_usable_ = false;

  // Sensor condition: active from the first unusable frame until recover_ticks usable ones.
  bool sensor_active_ = false;
  bool sensor_latched_ = false;
  std::uint32_t sensor_bits_ = 0;  // sensor bits seen in this episode
  int sensor_bad_ticks_ = 0;       // unusable frames in this episode
  int sensor_good_run_ = 0;        // consecutive usable frames

  // Latched safe stop and what caused it (ATTITUDE, ESTOP and/or sensor bits).
  bool latched_ = false;
  std::uint32_t latch_causes_ = 0;
  bool attitude_beyond_ = false;  // of the last usable frame

  Level joint_level_ = Level::kContinue;  // kContinue, kDegraded or kDamping
  int joint_clear_run_ = 0;

  Recoverable saturation_;
  std::array<double, kNumJoints> saturated_time_s_{};
  Recoverable controller_;
  std::uint32_t controller_bits_ = 0;  // degrading controller bits seen while active
  Recoverable slip_;
  std::array<double, kNumLegs> slip_time_s_{};
  Recoverable contact_;
  std::array<double, kNumLegs> contact_lost_time_s_{};
  bool no_ground_ = false;

  Level level_ = Level::kContinue;
  SafetyCounters counters_;
};

}  // namespace steepwalk::safety
