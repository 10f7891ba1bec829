// steepwalk::tick — the 1 kHz tick of the controller, after Pinocchio's Model/Data split (SW-TICK-001):
//
//   TickModel  everything constant: the validated configuration (config.hpp) and the one HyqModel of the robot,
//              built and validated once; every module refers to it (const&), none holds a copy.
//   TickData   everything that changes: each module's state (state estimator, safety monitor, static walk,
//              whole-body controller), the terrain the operator gave, the walk the caller asked for, telemetry and
//              counters. Built for one TickModel, which must outlive it.
//   step()     one tick: Status step(const TickModel&, const Sensors&, TickData&, Command&) noexcept — no allocation,
//              no exception, no I/O, no clock (time comes with the sensors), a defined Status for every outcome.
//
// One step runs, in this order:
//   1. no terrain yet → damping-only torques, kNotReady;
//   2. safety::SafetyMonitor::check on the raw frame (with the previous tick's controller faults): an unusable
//      frame or a level ≥ damping → damping-only torques, kSafeStop, Phase::kSafe;
//   3. estimation::StateEstimator (initialised, four feet down, on the first usable frame after the first terrain);
//   4. gait::StaticWalk (Sec. 3): degraded → the gait halts and holds stance; back to continue → the caller's walk
//      resumes (same estimated end distance, next leg of the sequence);
//   5. control::WholeBodyController::compute (eq. 3–10), then a baseline's torque law when the variant says so;
//   6. the command, telemetry and counters.
// The C ABI (steepwalk.h) is marshalling over these functions; a C++ host (the simulator harness, the HyQ adapter)
// calls them directly.
#pragma once

#include <steepwalk/faults.h>
#include <steepwalk/control/whole_body_controller.hpp>
#include <steepwalk/estimation/state_estimator.hpp>
#include <steepwalk/gait/static_walk.hpp>
#include <steepwalk/model/hyq_model.hpp>
#include <steepwalk/safety/safety_monitor.hpp>
#include <steepwalk/tick/config.hpp>

#include <array>
#include <cstdint>
#include <string_view>

namespace steepwalk::tick {

using model::kNumJoints;
using model::kNumLegs;
using model::Mat3;
using model::Vec3;

inline constexpr int kNumFaultBits = SW_NUM_FAULT_BITS;

/// Outcome of a tick call; the values are the C ABI's sw_status. Negative values are errors of the call itself.
enum class Status : std::int32_t {
  kOk = 0,                ///< nominal
  kDegraded = 1,          ///< holding stance, gait halted (e.g. QP fallback in use)
  kSafeStop = 2,          ///< damping only or latched safe stop; see Command::faults
  kInvalidArgument = -1,  ///< non-finite or out-of-range input, or a TickData of another TickModel
  kNotReady = -2,         ///< e.g. step() before set_terrain() succeeded
};
/// "ok", "degraded", "safe_stop", "invalid_argument", "not_ready"; "unknown" otherwise.
[[nodiscard]] const char* status_name(Status s) noexcept;

/// Phase of the tick; the values are the C ABI's sw_phase (gait::Phase plus kSafe).
enum class Phase : std::int32_t { kStand = 0, kMoveCom = 1, kUnload = 2, kSwing = 3, kLoad = 4, kSafe = 5 };
/// "stand", "move_com", "unload", "swing", "load", "safe"; "unknown" otherwise.
[[nodiscard]] const char* phase_name(Phase p) noexcept;

/// One frame of the robot's sensors (the fields of sw_sensors). SI units.
struct Sensors {
  double time_s = 0.0;  ///< monotonic
  std::array<double, kNumJoints> q_rad{};
  std::array<double, kNumJoints> qd_rad_s{};
  std::array<double, kNumJoints> tau_Nm{};           ///< measured joint torques
  std::array<double, 4> base_quat_wxyz{1, 0, 0, 0};  ///< IMU orientation of B in W
  std::array<double, 3> base_gyro_B{};               ///< rad/s, base frame
  std::array<double, 3> base_acc_B{};                ///< m/s² specific force, base frame
};

/// What the controller assumes about the terrain (sw_terrain).
struct Terrain {
  std::array<std::array<double, 3>, kNumLegs> normal_W{};  ///< surface normal under each foot, unit, W
  double mu = 0.5;                                         ///< friction coefficient the controller assumes
};

/// The controller's output of one tick (sw_command).
struct Command {
  std::array<double, kNumJoints> tau_Nm{};
  Status status = Status::kInvalidArgument;
  Phase phase = Phase::kStand;
  std::int32_t swing_leg = -1;  ///< 0..3 or −1
  std::uint32_t faults = 0;     ///< SW_FAULT_* bits (steepwalk/faults.h)
};

/// Estimates and internals of the last accepted tick, for logging (sw_telemetry and sw_telemetry_ext).
struct Telemetry {
  std::array<double, 3> base_pos_W{};  ///< estimated
  std::array<double, 3> base_vel_W{};
  std::array<double, 3> com_des_W{};
  std::array<std::array<double, 3>, kNumLegs> grf_des_W{};
  std::array<std::array<double, 3>, kNumLegs> grf_est_W{};
  double qp_kkt_residual = 0.0;
  std::int32_t qp_status = 0;
  std::int32_t qp_iterations = 0;
  double distance_walked_m = 0.0;                    ///< estimated forward progress
  std::array<double, kNumJoints> tau_ff_Nm{};        ///< feed-forward torques (eq. 9; gravity torques on the swing leg)
  std::array<double, kNumJoints> tau_pd_Nm{};        ///< joint PD torques (eq. 10)
  std::array<double, kNumJoints> tau_max_Nm{};       ///< torque limits used by the clamp
  std::array<double, kNumJoints> q_ref_rad{};        ///< PD references
  std::array<std::int32_t, kNumLegs> contact_est{};  ///< estimated contact state per foot (1 = contact)
  std::array<std::int32_t, kNumLegs> stance{};       ///< legs the controller treats as stance
  std::array<double, kNumLegs> cone_margin_N{};      ///< smallest row slack of each stance force
  std::array<double, kNumLegs> f_max_N{};            ///< normal-force upper bound per leg this tick
  std::array<double, 6> wrench_des{};                ///< b of eq. 6 (N; N m about the CoM), W
  double wrench_residual = 0.0;                      ///< |A f − b| of the applied forces
  std::array<double, 3> com_est_W{};                 ///< estimated CoM
  std::array<double, 9> R_WB{};                      ///< estimated base orientation, row-major
  std::array<double, 3> swing_foot_des_W{};          ///< swing-foot reference (zero when no leg swings)
  double time_s = 0.0;                               ///< sensor time of the last accepted step

  /// Roll, pitch, yaw (Z-Y-X) of R_WB, computed when asked (the three inverse trigonometric calls are not part of
  /// the tick).
  [[nodiscard]] std::array<double, 3> base_rpy_rad() const noexcept;
};

/// Running totals since the TickData was built (sw_counters).
struct Counters {
  std::uint64_t steps = 0;  ///< step() calls
  std::uint64_t status_ok = 0;
  std::uint64_t status_degraded = 0;
  std::uint64_t status_safe_stop = 0;
  std::uint64_t status_invalid_argument = 0;
  std::uint64_t status_not_ready = 0;
  std::uint64_t qp_solves = 0;
  std::uint64_t qp_fallbacks = 0;
  std::uint64_t terrain_rejected = 0;                      ///< set_terrain() calls that returned an error
  std::array<std::uint64_t, kNumFaultBits> fault_ticks{};  ///< step() calls with fault bit k set
};

/// The constant half of the tick: the validated configuration and the robot model. Not copyable or movable (the
/// modules of a TickData refer into it).
class TickModel {
 public:
  /// Validates config once (std::invalid_argument "configuration: <section>.<key> = ..." naming it) and builds the
  /// robot model of config.model.
  explicit TickModel(const TickConfig& config = {});
  /// TickModel(TickConfig::from_yaml(text)).
  [[nodiscard]] static TickModel from_yaml(std::string_view text) { return TickModel(TickConfig::from_yaml(text)); }
  TickModel(const TickModel&) = delete;
  TickModel& operator=(const TickModel&) = delete;

  [[nodiscard]] const TickConfig& config() const noexcept { return config_; }
  [[nodiscard]] const model::HyqModel& robot() const noexcept { return robot_; }

 private:
  TickConfig config_;
  model::HyqModel robot_;
};

/// The mutable half of the tick, for one TickModel (which must outlive it). Every buffer is sized here; nothing in
/// the tick functions allocates.
class TickData {
 public:
  explicit TickData(const TickModel& model);
  explicit TickData(TickModel&&) = delete;
  TickData(const TickData&) = delete;
  TickData& operator=(const TickData&) = delete;

  /// The model this data was built for.
  [[nodiscard]] const TickModel& model() const noexcept { return *model_; }
  [[nodiscard]] const Telemetry& telemetry() const noexcept { return telemetry_; }
  [[nodiscard]] const Counters& counters() const noexcept { return counters_; }
  [[nodiscard]] const estimation::StateEstimator& estimator() const noexcept { return estimator_; }
  [[nodiscard]] const safety::SafetyMonitor& safety() const noexcept { return safety_; }
  [[nodiscard]] const gait::StaticWalk& gait() const noexcept { return gait_; }
  [[nodiscard]] const control::WholeBodyController& controller() const noexcept { return wbc_; }
  /// The kinematics of the last usable frame, which the estimator and the controller shared.
  [[nodiscard]] const model::RobotKinematics& kinematics() const noexcept { return kinematics_; }
  /// The whole-body controller's input and output of the last controlled tick.
  [[nodiscard]] const control::ControlInput& control_input() const noexcept { return in_; }
  [[nodiscard]] const control::ControlOutput& control_output() const noexcept { return out_; }

 private:
  friend Status step(const TickModel&, const Sensors&, TickData&, Command&) noexcept;
  friend Status reject_step(const TickModel&, TickData&, Command&) noexcept;
  friend Status set_terrain(const TickModel&, const Terrain&, TickData&) noexcept;
  friend Status walk(const TickModel&, double, TickData&) noexcept;
  friend Status estop(const TickModel&, TickData&) noexcept;
  friend Status clear_faults(const TickModel&, TickData&) noexcept;
  friend struct TickSteps;  // the named steps of step() (tick.cpp)

  const TickModel* model_;
  control::WholeBodyController wbc_;
  estimation::StateEstimator estimator_;
  safety::SafetyMonitor safety_;
  gait::StaticWalk gait_;

  // terrain as given by set_terrain (the controller's assumption)
  bool terrain_ok_ = false;
  std::array<Vec3, kNumLegs> normal_W_{};
  double mu_ = 0.5;

  bool need_init_ = true;       // initialise the estimator on the next usable frame
  bool stand_pending_ = false;  // restart the stand reference on the next controlled tick (after damping)
  bool estop_ = false;
  std::uint32_t prev_controller_faults_ = 0;
  std::array<bool, kNumJoints> prev_saturated_{};

  // the walk the caller asked for: its end as an estimated distance (the estimator's distance_walked_m), resumed
  // after a degraded halt once the monitor is back to continue
  bool walk_active_ = false;
  double walk_end_m_ = 0.0;
  double pending_walk_m_ = -1.0;  // walk() before the estimator was initialised: applied at initialisation

  estimation::SensorFrame frame_{};
  model::RobotKinematics kinematics_{};  // of frame_, computed once per tick and shared (SW-TICK-003)
  control::ControlInput in_{};
  gait::GaitInput gait_in_{};  // this tick's input to the gait (update, then plan_ahead)
  control::ControlOutput out_{};
  Phase phase_ = Phase::kStand;
  int swing_leg_ = -1;

  Telemetry telemetry_{};
  Counters counters_{};
};

/// One tick (see the file comment). command is fully written on every call. kInvalidArgument (zero torques) when
/// data was built for another model.
Status step(const TickModel& model, const Sensors& sensors, TickData& data, Command& command) noexcept;
/// A step() call whose sensor frame is missing (a host's NULL): zero torques (no rates to damp), kInvalidArgument
/// with SW_FAULT_INVALID_INPUT, counted as a step.
Status reject_step(const TickModel& model, TickData& data, Command& command) noexcept;
/// The terrain the controller assumes. kInvalidArgument (counted; the previous terrain stays) for μ not in (0, 10]
/// or not finite, or a normal that is not finite or not unit (|‖n‖ − 1| > 1e-6). The first accepted terrain arms
/// the estimator's initialisation; later ones update the normals.
Status set_terrain(const TickModel& model, const Terrain& terrain, TickData& data) noexcept;
/// Walk forward (+x of the heading at the start) distance_m, then stand; extends a running walk. kInvalidArgument
/// for a non-finite or negative distance, kNotReady before a terrain, in damping or safe stop, or while halted.
Status walk(const TickModel& model, double distance_m, TickData& data) noexcept;
/// Emergency stop: latch the safe stop (damping only) until clear_faults().
Status estop(const TickModel& model, TickData& data) noexcept;
/// Clear a latched safe stop and the gait halt: kOk, or kNotReady (nothing cleared) while the cause still holds.
/// The controller restarts standing, re-initialising its estimator on the next step as after set_terrain.
Status clear_faults(const TickModel& model, TickData& data) noexcept;

}  // namespace steepwalk::tick
