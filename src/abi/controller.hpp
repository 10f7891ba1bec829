// steepwalk::abi::Controller — the 1 kHz tick behind the C ABI (steepwalk.h): it composes the safety monitor, the
// state estimator, the motion generation and the whole-body controller, in this order per sw_step:
//   1. argument checks (NULL, not ready) → damping-only torques and the documented status;
//   2. safety::SafetyMonitor::check on the raw frame (with the previous tick's controller flags): an unusable
//      frame or a level ≥ damping → damping-only torques, SW_SAFE_STOP, SW_PHASE_SAFE;
//   3. estimation::StateEstimator (initialised on the first usable frame after sw_set_terrain, four feet down);
//   4. motion generation: the desired CoM, base orientation, stance set, force bounds and swing references;
//      degraded → the gait halts and holds stance;
//   5. control::WholeBodyController::compute (and a baseline's torque law when configured);
//   6. the command, telemetry and counters.
// Everything after construction is noexcept and allocation-free; nothing blocks or reads a clock.
#pragma once

#include "abi_config.hpp"

#include <steepwalk/control/whole_body_controller.hpp>
#include <steepwalk/estimation/state_estimator.hpp>
#include <steepwalk/gait/static_walk.hpp>
#include <steepwalk/model/hyq_model.hpp>
#include <steepwalk/safety/safety_monitor.hpp>
#include <steepwalk/steepwalk.h>

#include <array>

namespace steepwalk::abi {

using model::JointVector;
using model::kNumJoints;
using model::kNumLegs;
using model::Mat3;
using model::Vec3;

class Controller {
 public:
  /// @throws std::invalid_argument from the configuration's validation or the modules' constructors.
  explicit Controller(const AbiConfig& config);

  int32_t set_terrain(const sw_terrain* t) noexcept;
  int32_t walk(double distance_m) noexcept;
  int32_t step(const sw_sensors* s, sw_command* out) noexcept;
  int32_t estop() noexcept;
  int32_t clear_faults() noexcept;
  void telemetry(sw_telemetry& out) const noexcept { out = telemetry_; }
  void telemetry_ext(sw_telemetry_ext& out) const noexcept { out = telemetry_ext_; }
  void counters(sw_counters& out) const noexcept { out = counters_; }

 private:
  int32_t finish(sw_command& out, int32_t status) noexcept;  // counts the status and the fault bits
  void damping(const sw_sensors* s, sw_command& out) noexcept;
  void initialise(const estimation::SensorFrame& frame) noexcept;
  [[nodiscard]] gait::GaitInput gait_input() const noexcept;
  void update_telemetry() noexcept;

  AbiConfig config_;
  model::HyqModel model_;
  control::WholeBodyController wbc_;
  estimation::StateEstimator estimator_;
  safety::SafetyMonitor safety_;
  gait::StaticWalk gait_;

  // terrain as given by sw_set_terrain (the controller's assumption)
  bool terrain_ok_ = false;
  std::array<Vec3, kNumLegs> normal_W_{};
  double mu_ = 0.5;

  bool need_init_ = true;  // initialise the estimator on the next usable frame
  bool stand_pending_ = false;  // restart the stand reference on the next controlled tick (after damping)
  bool estop_ = false;
  std::uint32_t prev_controller_faults_ = 0;
  std::array<bool, kNumJoints> prev_saturated_{};

  // the walk the caller asked for: its end as an estimated distance (estimator's distance_walked_m), resumed after a
  // degraded halt once the monitor is back to continue
  bool walk_active_ = false;
  double walk_end_m_ = 0.0;
  double pending_walk_m_ = -1.0;  // sw_walk before the estimator was initialised: applied at initialisation

  estimation::SensorFrame frame_{};
  control::ControlInput in_{};
  control::ControlOutput out_{};
  int32_t phase_ = SW_PHASE_STAND;
  int32_t swing_leg_ = -1;

  sw_telemetry telemetry_{};
  sw_telemetry_ext telemetry_ext_{};
  sw_counters counters_{};
};

}  // namespace steepwalk::abi
