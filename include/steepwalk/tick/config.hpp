// steepwalk::tick configuration — the configuration of the whole 1 kHz tick: one section per module, loaded from
// YAML in one idiom and validated once (SW-TICK-002).
//
// The document is a YAML mapping with the optional top-level keys `preset`, `variant` and `damping` and the
// sections `controller`, `estimator`, `safety`, `gait`, `baseline` and `model` (docs/configuration.md). Every
// section's keys are those its visit_fields() describes (base/fields.hpp), so the loader, the writer (to_yaml) and
// the documentation read one list. An empty document is the defaults, and the defaults are the configuration the
// acceptance walks prove (SW-TICK-010); `preset: paper` starts from the paper's choices instead (paper()).
//
// Errors throw std::invalid_argument naming the section, the key and the value, e.g.
//     configuration: controller.mu = high is not a number
//     configuration: unknown key 'controller.t_swing_s'; it is a key of the gait section (gait.t_swing_s)
//     configuration: controller.alpha = 0 is out of range; allowed: (0, inf)
#pragma once

#include <steepwalk/base/fields.hpp>
#include <steepwalk/control/baselines.hpp>
#include <steepwalk/control/config.hpp>
#include <steepwalk/estimation/state_estimator.hpp>
#include <steepwalk/gait/static_walk.hpp>
#include <steepwalk/model/hyq_model.hpp>
#include <steepwalk/safety/safety_monitor.hpp>

#include <array>
#include <span>
#include <string>
#include <string_view>

namespace steepwalk::tick {

/// Which joint-torque limits the controller's own robot model assumes (`model.torque_limit_model`). A real robot's
/// controller knows its actuators, so the torque rows, the clamp, the saturation flags and the damping command all
/// bound the torques by the limits of the actuators the robot carries.
enum class TorqueLimitAssumption : int {
  kUrdf = 0,   ///< `urdf`: the URDF's constant effort (150 N m on every HyQ joint), the default
  kLever = 1,  ///< `lever`: HAA the URDF constant, HFE/KFE F_max · l(q) of the hydraulic cylinder's lever (S2 p.7)
  kNone = 2,   ///< `none`: actuators without a torque limit (the paper's 60° simulation); kUnlimitedTorqueNm
};
inline constexpr std::array<base::Named<TorqueLimitAssumption>, 3> kTorqueLimitAssumptionNames{{
    {TorqueLimitAssumption::kUrdf, "urdf"},
    {TorqueLimitAssumption::kLever, "lever"},
    {TorqueLimitAssumption::kNone, "none"},
}};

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

template <class Self, class V>
requires base::SectionOf<Self, ModelConfig>
void visit_fields(Self& m, V&& v) {
  v("torque_limit_model", m.torque_limit_model, base::names(kTorqueLimitAssumptionNames));
  v("cylinder_force_max_N", m.cylinder_force_max_N);
}

/// Named starting points of a configuration (`preset`).
enum class Preset : int {
  kDefault = 0,  ///< `default`: the tested configuration (the acceptance walks run it)
  kPaper = 1,    ///< `paper`: the paper's choices where the defaults depart from them (TickConfig::paper())
};
inline constexpr std::array<base::Named<Preset>, 2> kPresetNames{{
    {Preset::kDefault, "default"},
    {Preset::kPaper, "paper"},
}};

/// The whole tick's configuration. A plain aggregate: fill it, then TickModel validates it once.
struct TickConfig {
  Preset preset = Preset::kDefault;                                       ///< `preset` (the starting point)
  control::ControllerVariant variant = control::ControllerVariant::kWbc;  ///< `variant`
  double damping_Nm_s_per_rad = 6.0;        ///< `damping`: joint damping of the damping-only command, (0, inf)
  control::BaselineGains baseline_gains{};  ///< `baseline` section
  control::ControllerConfig controller{};   ///< `controller` section
  estimation::EstimatorConfig estimator{};  ///< `estimator` section
  safety::SafetyConfig safety{};            ///< `safety` section
  gait::GaitConfig gait{};                  ///< `gait` section
  ModelConfig model{};                      ///< `model` section

  /// Every section validated; throws std::invalid_argument "configuration: <section>.<key> = <value> ..." (the
  /// section's own message with the key as the configuration spells it).
  void validate() const;

  /// The defaults of a preset: kDefault = TickConfig{}; kPaper = paper().
  [[nodiscard]] static TickConfig of(Preset preset);
  /// The paper's choices where the defaults depart from them: the torque limits in the cost only (Sec. 5.3:
  /// torque_limit_constraints false, so W_τ is the only torque protection), the swing leg on Table 1's joint PD
  /// K_sw 300 N m/rad, D_sw 6 N m s/rad without the inverse-dynamics feed-forward, and the paper's W (no
  /// walk_tangent_weight). Everything else is the default.
  [[nodiscard]] static TickConfig paper();

  /// Parse a YAML document (see the file comment): `preset` first, then the sections over it; validated.
  /// @throws std::invalid_argument for a syntax error, an unknown or duplicate key, a wrong type or a bad value.
  [[nodiscard]] static TickConfig from_yaml(std::string_view text);
  /// from_yaml of the file's text; messages end with " (in <path>)"; an unreadable file is an error naming it.
  [[nodiscard]] static TickConfig from_yaml_file(const std::string& path);
  /// The configuration as a YAML document that from_yaml reads back to an equal configuration: every key of every
  /// section, numbers in the shortest round-trip form.
  [[nodiscard]] std::string to_yaml() const;
};

}  // namespace steepwalk::tick
