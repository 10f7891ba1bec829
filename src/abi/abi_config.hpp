// Configuration of the C ABI's controller: one YAML file with a section per module (docs/configuration.md,
// "The sw_create configuration file"). Loaded and validated once by sw_create; never touched by the tick.
#pragma once

#include <steepwalk/control/baselines.hpp>
#include <steepwalk/control/config.hpp>
#include <steepwalk/estimation/state_estimator.hpp>
#include <steepwalk/gait/static_walk.hpp>
#include <steepwalk/safety/safety_monitor.hpp>

#include <string>
#include <string_view>

namespace steepwalk::abi {

struct AbiConfig {
  control::ControllerVariant variant = control::ControllerVariant::kWbc;  ///< `variant`
  control::BaselineGains baseline_gains{};                                ///< `baseline` section
  control::ControllerConfig controller{};                                 ///< `controller` section
  estimation::EstimatorConfig estimator{};                                ///< `estimator` section
  safety::SafetyConfig safety{};                                          ///< `safety` section
  gait::GaitConfig gait{};                                                ///< `gait` section
  double damping_Nm_s_per_rad = 6.0;  ///< `damping`: joint damping of the damping-only command (> 0)

  /// Every section validated; throws std::invalid_argument naming the section and key.
  void validate() const;
  /// A YAML mapping with the optional keys `variant`, `damping`, and sections `controller`, `estimator`, `safety`,
  /// `gait`, `baseline`; unknown keys and sections are errors naming them.
  static AbiConfig from_yaml_string(std::string_view yaml);
  static AbiConfig from_yaml_file(const std::string& path);
};

}  // namespace steepwalk::abi
