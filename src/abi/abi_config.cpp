// The sw_create configuration file (abi_config.hpp).
#include "abi_config.hpp"
#include <steepwalk/base/contract.hpp>
#include <steepwalk/control/config_file.hpp>

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <stdexcept>
#include <variant>
#include <vector>

namespace steepwalk::abi {
namespace {

// One scalar key of a section: a double or an int member of the section's struct.
template <class T>
struct Field {
  const char* name;
  std::variant<double T::*, int T::*> member;
};

template <class T>
std::string key_list(const std::vector<Field<T>>& fields) {
  std::string s;
  for (const auto& f : fields) s += (s.empty() ? "" : ", ") + std::string(f.name);
  return s;
}

[[noreturn]] void bad(const std::string& where, const YAML::Node& n, const char* expected) {
  std::string got = "?";
  try {
    got = YAML::Dump(n);
  } catch (...) {
  }
  throw std::invalid_argument("sw_create config: " + where + " = " + got + " is not " + expected);
}

template <class T>
void load_section(const YAML::Node& node, const std::string& section, const std::vector<Field<T>>& fields, T& out) {
  if (!node.IsMap()) bad(section, node, "a mapping of keys");
  for (auto it = node.begin(); it != node.end(); ++it) {
    const std::string key = it->first.as<std::string>();
    const std::string where = section + "." + key;
    bool known = false;
    for (const auto& f : fields) {
      if (key != f.name) continue;
      known = true;
      if (!it->second.IsScalar()) bad(where, it->second, "a number");
      if (std::holds_alternative<double T::*>(f.member)) {
        double v = 0.0;
        if (!YAML::convert<double>::decode(it->second, v)) bad(where, it->second, "a number");
        out.*std::get<double T::*>(f.member) = v;
      } else {
        int v = 0;
        if (!YAML::convert<int>::decode(it->second, v)) bad(where, it->second, "an integer");
        out.*std::get<int T::*>(f.member) = v;
      }
    }
    if (!known)
      throw std::invalid_argument("sw_create config: unknown key '" + where + "'; known keys of '" + section +
                                  "': " + key_list(fields));
  }
}

const std::vector<Field<estimation::EstimatorConfig>>& estimator_fields() {
  using C = estimation::EstimatorConfig;
  static const std::vector<Field<C>> f{
      {"contact_on_N", &C::contact_on_N},
      {"contact_off_N", &C::contact_off_N},
      {"contact_debounce_ticks", &C::contact_debounce_ticks},
      {"sigma_min_m", &C::sigma_min_m},
      {"velocity_blend", &C::velocity_blend},
      {"position_blend", &C::position_blend},
      {"slip_filter_blend", &C::slip_filter_blend},
      {"nominal_dt_s", &C::nominal_dt_s},
      {"max_dt_s", &C::max_dt_s},
      {"quat_norm_tolerance", &C::quat_norm_tolerance},
      {"max_specific_force_mps2", &C::max_specific_force_mps2},
      {"max_gyro_rad_s", &C::max_gyro_rad_s},
  };
  return f;
}

const std::vector<Field<safety::SafetyConfig>>& safety_fields() {
  using C = safety::SafetyConfig;
  static const std::vector<Field<C>> f{
      {"max_roll_pitch_rad", &C::max_roll_pitch_rad},
      {"joint_limit_margin_rad", &C::joint_limit_margin_rad},
      {"joint_sensor_slack_rad", &C::joint_sensor_slack_rad},
      {"max_joint_speed_rad_s", &C::max_joint_speed_rad_s},
      {"max_joint_torque_Nm", &C::max_joint_torque_Nm},
      {"max_gyro_rad_s", &C::max_gyro_rad_s},
      {"max_acc_m_s2", &C::max_acc_m_s2},
      {"quat_norm_tolerance", &C::quat_norm_tolerance},
      {"max_sensor_gap_s", &C::max_sensor_gap_s},
      {"saturation_time_s", &C::saturation_time_s},
      {"slip_speed_m_s", &C::slip_speed_m_s},
      {"slip_time_s", &C::slip_time_s},
      {"contact_loss_time_s", &C::contact_loss_time_s},
      {"sensor_fault_ticks_to_latch", &C::sensor_fault_ticks_to_latch},
      {"recover_ticks", &C::recover_ticks},
  };
  return f;
}

// The gait's boolean keys are read as 0/1 integers would be confusing: they are handled in load_gait below.
const std::vector<Field<gait::GaitConfig>>& gait_fields() {
  using C = gait::GaitConfig;
  static const std::vector<Field<C>> f{
      {"touchdown_force_N", &C::touchdown_force_N},
      {"search_speed_m_s", &C::search_speed_m_s},
      {"search_limit_m", &C::search_limit_m},
      {"sigma_min_stop_m", &C::sigma_min_stop_m},
      {"liftoff_clearance_m", &C::liftoff_clearance_m},
      {"liftoff_fraction", &C::liftoff_fraction},
      {"apex_fraction", &C::apex_fraction},
      {"approach_height_m", &C::approach_height_m},
      {"approach_fraction", &C::approach_fraction},
      {"region_area_tolerance_m2", &C::region_area_tolerance_m2},
      {"region_max_vertices", &C::region_max_vertices},
      {"region_margin_m", &C::region_margin_m},
      {"target_check_residual", &C::target_check_residual},
      {"target_move_fraction", &C::target_move_fraction},
      {"target_max_moves", &C::target_max_moves},
      {"reach_margin_m", &C::reach_margin_m},
  };
  return f;
}

void load_gait(const YAML::Node& node, gait::GaitConfig& out) {
  if (!node.IsMap()) bad("gait", node, "a mapping of keys");
  YAML::Node scalars(YAML::NodeType::Map);
  for (auto it = node.begin(); it != node.end(); ++it) {
    const std::string key = it->first.as<std::string>();
    bool* flag = key == "load_from_touchdown_force" ? &out.load_from_touchdown_force
                 : key == "height_correction"       ? &out.height_correction
                 : key == "stand_recenter"          ? &out.stand_recenter
                                                    : nullptr;
    if (flag == nullptr) {
      scalars[key] = it->second;
      continue;
    }
    if (!it->second.IsScalar() || !YAML::convert<bool>::decode(it->second, *flag))
      bad("gait." + key, it->second, "true or false");
  }
  load_section(scalars, "gait", gait_fields(), out);
}

const std::vector<Field<control::BaselineGains>>& baseline_fields() {
  using C = control::BaselineGains;
  static const std::vector<Field<C>> f{
      {"kp_high", &C::kp_high}, {"kd_high", &C::kd_high}, {"kp_low", &C::kp_low}, {"kd_low", &C::kd_low}};
  return f;
}

void load_model(const YAML::Node& node, ModelConfig& out) {
  if (!node.IsMap()) bad("model", node, "a mapping of keys");
  for (auto it = node.begin(); it != node.end(); ++it) {
    const std::string key = it->first.as<std::string>();
    const YAML::Node v = it->second;
    if (key == "torque_limit_model") {
      const std::string name = v.IsScalar() ? v.as<std::string>() : "";
      if (name == "urdf") {
        out.torque_limit_model = TorqueLimitAssumption::kUrdf;
      } else if (name == "lever") {
        out.torque_limit_model = TorqueLimitAssumption::kLever;
      } else if (name == "none") {
        out.torque_limit_model = TorqueLimitAssumption::kNone;
      } else {
        bad("model.torque_limit_model", v, "one of urdf, lever, none");
      }
    } else if (key == "cylinder_force_max_N") {
      if (!v.IsScalar() || !YAML::convert<double>::decode(v, out.cylinder_force_max_N))
        bad("model.cylinder_force_max_N", v, "a number");
    } else {
      throw std::invalid_argument("sw_create config: unknown key 'model." + key +
                                  "'; known keys of 'model': torque_limit_model, cylinder_force_max_N");
    }
  }
}

void positive(const std::string& key, double v) { base::require_in("sw_create config", key, v, base::kPositive); }

// Re-throw a module's validation error with the section it came from.
template <class F>
void in_section(const char* section, F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("sw_create config [") + section + "]: " + e.what());
  }
}

}  // namespace

void ModelConfig::validate() const {
  constexpr std::string_view who = "sw_create config";
  if (torque_limit_model != TorqueLimitAssumption::kUrdf && torque_limit_model != TorqueLimitAssumption::kLever &&
      torque_limit_model != TorqueLimitAssumption::kNone) {
    base::fail(who, "model.torque_limit_model", base::format_number(static_cast<int>(torque_limit_model)),
               "is not one of urdf, lever, none");
  }
  base::require_in(who, "model.cylinder_force_max_N", cylinder_force_max_N, base::Range::open_closed(0.0, 1e6));
}

model::ModelParameters ModelConfig::parameters() const {
  model::ModelParameters p = model::ModelParameters::hyq();
  p.cylinder_force_max_N = cylinder_force_max_N;
  switch (torque_limit_model) {
    case TorqueLimitAssumption::kUrdf:
      p.torque_limit_model = model::TorqueLimitModel::kUrdfConstant;
      break;
    case TorqueLimitAssumption::kLever:
      p.torque_limit_model = model::TorqueLimitModel::kLeverArm;
      break;
    case TorqueLimitAssumption::kNone:
      // The constant model with an effort no walk reaches: every user of τ_max (rows, clamp, saturation flags,
      // damping command) then sees actuators without a limit.
      p.torque_limit_model = model::TorqueLimitModel::kUrdfConstant;
      for (model::LegParameters& lp : p.legs) lp.effort_limit_Nm = model::Vec3::Constant(kUnlimitedTorqueNm);
      break;
  }
  return p;
}

void AbiConfig::validate() const {
  in_section("controller", [&] { controller.validate(); });
  in_section("estimator", [&] { estimator.validate(); });
  in_section("safety", [&] { safety.validate(); });
  in_section("gait", [&] { gait.validate(); });
  positive("baseline.kp_high", baseline_gains.kp_high);
  positive("baseline.kd_high", baseline_gains.kd_high);
  positive("baseline.kp_low", baseline_gains.kp_low);
  positive("baseline.kd_low", baseline_gains.kd_low);
  positive("damping", damping_Nm_s_per_rad);
  model.validate();
}

AbiConfig AbiConfig::from_yaml_string(std::string_view yaml) {
  YAML::Node root;
  try {
    root = YAML::Load(std::string(yaml));
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(std::string("sw_create config: YAML syntax error: ") + e.what());
  }
  AbiConfig c;
  if (root.IsNull()) {
    c.validate();
    return c;
  }
  if (!root.IsMap()) throw std::invalid_argument("sw_create config: the document must be a mapping of sections");
  std::vector<std::string> seen;
  for (auto it = root.begin(); it != root.end(); ++it) {
    const std::string key = it->first.as<std::string>();
    // A repeated section would silently replace the first one (e.g. a harness-written `model:` and the operator's).
    for (const std::string& k : seen)
      if (k == key) throw std::invalid_argument("sw_create config: duplicate key '" + key + "'");
    seen.push_back(key);
    const YAML::Node v = it->second;  // a copy: the iterator hands out a temporary pair
    if (key == "variant") {
      if (!v.IsScalar() || !control::parse_variant(v.as<std::string>(), c.variant))
        bad("variant", v, "one of wbc, high_gain_pd, flat_normals, gravity_compensation");
    } else if (key == "damping") {
      if (!v.IsScalar() || !YAML::convert<double>::decode(v, c.damping_Nm_s_per_rad)) bad("damping", v, "a number");
    } else if (key == "controller") {
      in_section("controller", [&] { c.controller = control::ControllerConfig::from_yaml_string(YAML::Dump(v)); });
    } else if (key == "estimator") {
      load_section(v, "estimator", estimator_fields(), c.estimator);
    } else if (key == "safety") {
      load_section(v, "safety", safety_fields(), c.safety);
    } else if (key == "gait") {
      load_gait(v, c.gait);
    } else if (key == "baseline") {
      load_section(v, "baseline", baseline_fields(), c.baseline_gains);
    } else if (key == "model") {
      load_model(v, c.model);
    } else {
      throw std::invalid_argument("sw_create config: unknown key '" + key +
                                  "'; known: variant, damping, controller, estimator, safety, gait, baseline, model");
    }
  }
  c.validate();
  return c;
}

AbiConfig AbiConfig::from_yaml_file(const std::string& path) {
  return control::parse_config_file(path, "sw_create config",
                                    [](const std::string& text) { return from_yaml_string(text); });
}

}  // namespace steepwalk::abi
