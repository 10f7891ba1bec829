// Configuration of the C ABI's controller: one YAML file with a section per module (docs/configuration.md,
// "The sw_create configuration file"). Loaded and validated once by sw_create; never touched by the tick.
#pragma once

#include <steepwalk/control/baselines.hpp>
#include <steepwalk/control/config.hpp>
#include <steepwalk/estimation/state_estimator.hpp>
#include <steepwalk/gait/static_walk.hpp>
#include <steepwalk/model/hyq_model.hpp>
#include <steepwalk/safety/safety_monitor.hpp>

#include <string>
#include <string_view>

namespace steepwalk::abi {

/// Which joint-torque limits the controller's own model assumes (`model.torque_limit_model`). A real robot's
/// controller knows its actuators, so the torque rows, the clamp, the saturation flags and the damping command all
/// bound the torques by the limits of the actuators the robot carries.
enum class TorqueLimitAssumption : int {
  kUrdf = 0,   ///< `urdf`: the URDF's constant effort (150 N m on every HyQ joint), the default
  kLever = 1,  ///< `lever`: HAA the URDF constant, HFE/KFE F_max · l(q) of the hydraulic cylinder's lever (S2 p.7)
  kNone = 2,   ///< `none`: actuators without a torque limit (the paper's 60° simulation); kUnlimitedTorqueNm
};

/// The bound `none` stands for, N m: finite, so every clamp and row stays a number, and far above anything a static
/// walk of an 85 kg robot commands (the safety monitor's measured-torque range is 300 N m by default).
inline constexpr double kUnlimitedTorqueNm = 1e4;

/// `model` section: what the controller's robot model assumes about the actuators.
struct ModelConfig {
  TorqueLimitAssumption torque_limit_model = TorqueLimitAssumption::kUrdf;  ///< `torque_limit_model`
  /// `cylinder_force_max_N`: largest HFE/KFE cylinder force of the lever model, N, (0, 1e6]; HyQ's 3333 N
  /// (= 150 N m / 0.045 m, the model's assumption) by default.
  double cylinder_force_max_N = model::ModelParameters::hyq().cylinder_force_max_N;

  /// Throws std::invalid_argument naming the key.
  void validate() const;
  /// HyQ's parameters with these torque limits.
  [[nodiscard]] model::ModelParameters parameters() const;
};

struct AbiConfig {
  control::ControllerVariant variant = control::ControllerVariant::kWbc;  ///< `variant`
  control::BaselineGains baseline_gains{};                                ///< `baseline` section
  control::ControllerConfig controller{};                                 ///< `controller` section
  estimation::EstimatorConfig estimator{};                                ///< `estimator` section
  safety::SafetyConfig safety{};                                          ///< `safety` section
  gait::GaitConfig gait{};                                                ///< `gait` section
  ModelConfig model{};                                                    ///< `model` section
  double damping_Nm_s_per_rad = 6.0;  ///< `damping`: joint damping of the damping-only command (> 0)

  /// Every section validated; throws std::invalid_argument naming the section and key.
  void validate() const;
  /// A YAML mapping with the optional keys `variant`, `damping`, and sections `controller`, `estimator`, `safety`,
  /// `gait`, `baseline`, `model`; unknown keys and sections are errors naming them.
  static AbiConfig from_yaml_string(std::string_view yaml);
  static AbiConfig from_yaml_file(const std::string& path);
};

}  // namespace steepwalk::abi
