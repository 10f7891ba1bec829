// ControllerConfig: defaults (Table 1), validation and the YAML loader (config.hpp, docs/configuration.md).
#include <steepwalk/control/config.hpp>

#include <steepwalk/base/contract.hpp>
#include <steepwalk/control/config_file.hpp>

#include <yaml-cpp/yaml.h>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <functional>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace steepwalk::control {
namespace {

constexpr std::string_view kWho = "ControllerConfig";
using base::Range;
constexpr Range kPositive = base::kPositive;
constexpr Range kNonNegative = base::kNonNegative;
constexpr Range kPositiveOrInf = base::kPositiveOrInf;

[[noreturn]] void fail(const std::string& key, const std::string& value, const std::string& allowed) {
  base::fail_range(kWho, key, value, allowed);
}

void check(const std::string& key, double v, const Range& r) { base::require_in(kWho, key, v, r); }

template <int N>
void check_vec(const std::string& key, const Eigen::Matrix<double, N, 1>& v, const Range& r) {
  for (int i = 0; i < N; ++i) check(base::indexed(key, i), v[i], r);
}

void check_int(const std::string& key, int v, int lo, int hi) { base::require_in(kWho, key, v, lo, hi); }

// ---- YAML helpers: every error names the key ----

[[noreturn]] void type_error(const std::string& key, const YAML::Node& n, const std::string& expected) {
  std::string got;
  try {
    got = YAML::Dump(n);
  } catch (...) {
    got = "?";
  }
  throw std::invalid_argument("ControllerConfig: " + key + " = " + got + " is not " + expected);
}

double as_double(const std::string& key, const YAML::Node& n) {
  if (!n.IsScalar()) type_error(key, n, "a number");
  try {
    return n.as<double>();
  } catch (const YAML::Exception&) {
    type_error(key, n, "a number");
  }
}

int as_int(const std::string& key, const YAML::Node& n) {
  if (!n.IsScalar()) type_error(key, n, "an integer");
  try {
    return n.as<int>();
  } catch (const YAML::Exception&) {
    type_error(key, n, "an integer");
  }
}

bool as_bool(const std::string& key, const YAML::Node& n) {
  if (!n.IsScalar()) type_error(key, n, "true or false");
  try {
    return n.as<bool>();
  } catch (const YAML::Exception&) {
    type_error(key, n, "true or false");
  }
}

std::string as_string(const std::string& key, const YAML::Node& n) {
  if (!n.IsScalar()) type_error(key, n, "a string");
  return n.as<std::string>();
}

template <int N>
Eigen::Matrix<double, N, 1> as_vec(const std::string& key, const YAML::Node& n) {
  if (!n.IsSequence() || static_cast<int>(n.size()) != N)
    type_error(key, n, "a list of " + base::format_number(N) + " numbers");
  Eigen::Matrix<double, N, 1> v;
  for (int i = 0; i < N; ++i) v[i] = as_double(base::indexed(key, i), n[static_cast<std::size_t>(i)]);
  return v;
}

Mat3 as_mat3(const std::string& key, const YAML::Node& n) {
  if (!n.IsSequence() || n.size() != 3) type_error(key, n, "a list of 3 rows of 3 numbers");
  Mat3 M;
  for (int r = 0; r < 3; ++r) M.row(r) = as_vec<3>(base::indexed(key, r), n[static_cast<std::size_t>(r)]);
  return M;
}

model::Leg as_leg(const std::string& key, const YAML::Node& n) {
  const std::string s = as_string(key, n);
  for (model::Leg l : model::kAllLegs)
    if (s == model::leg_name(l)) return l;
  fail(key, s, "one of LF, RF, LH, RH");
}

using Setter = std::function<void(ControllerConfig&, const std::string&, const YAML::Node&)>;

const std::vector<std::pair<std::string, Setter>>& setters() {
  static const std::vector<std::pair<std::string, Setter>> table = {
      {"kp_com", [](ControllerConfig& c, const std::string& k, const YAML::Node& n) { c.kp_com = as_vec<3>(k, n); }},
      {"kd_com", [](ControllerConfig& c, const std::string& k, const YAML::Node& n) { c.kd_com = as_vec<3>(k, n); }},
      {"kp_base", [](ControllerConfig& c, const std::string& k, const YAML::Node& n) { c.kp_base = as_vec<3>(k, n); }},
      {"kd_base", [](ControllerConfig& c, const std::string& k, const YAML::Node& n) { c.kd_base = as_vec<3>(k, n); }},
      {"mu", [](ControllerConfig& c, const std::string& k, const YAML::Node& n) { c.mu = as_double(k, n); }},
      {"wrench_weights",
       [](ControllerConfig& c, const std::string& k, const YAML::Node& n) { c.wrench_weights = as_vec<6>(k, n); }},
      {"alpha", [](ControllerConfig& c, const std::string& k, const YAML::Node& n) { c.alpha = as_double(k, n); }},
      {"regularization",
       [](ControllerConfig& c, const std::string& k, const YAML::Node& n) {
         const std::string s = as_string(k, n);
         if (s == "force_norm") c.regularization = Regularization::kForceNorm;
         else if (s == "torque_min") c.regularization = Regularization::kTorqueMin;
         else if (s == "normal_alignment") c.regularization = Regularization::kNormalAlignment;
         else fail(k, s, "one of force_norm, torque_min, normal_alignment");
       }},
      {"torque_weights",
       [](ControllerConfig& c, const std::string& k, const YAML::Node& n) { c.torque_weights = as_vec<3>(k, n); }},
      {"normal_alignment_kt1",
       [](ControllerConfig& c, const std::string& k, const YAML::Node& n) { c.normal_alignment_kt1 = as_double(k, n); }},
      {"normal_alignment_kt2",
       [](ControllerConfig& c, const std::string& k, const YAML::Node& n) { c.normal_alignment_kt2 = as_double(k, n); }},
      {"friction_pyramid",
       [](ControllerConfig& c, const std::string& k, const YAML::Node& n) {
         const std::string s = as_string(k, n);
         if (s == "circumscribed") c.friction_pyramid = FrictionPyramid::kCircumscribed;
         else if (s == "inscribed") c.friction_pyramid = FrictionPyramid::kInscribed;
         else if (s == "diamond") c.friction_pyramid = FrictionPyramid::kDiamond;
         else fail(k, s, "one of circumscribed, inscribed, diamond");
       }},
      {"walk_tangent_weight",
       [](ControllerConfig& c, const std::string& k, const YAML::Node& n) { c.walk_tangent_weight = as_double(k, n); }},
      {"f_min_N", [](ControllerConfig& c, const std::string& k, const YAML::Node& n) { c.f_min_N = as_double(k, n); }},
      {"f_max_mass_multiple",
       [](ControllerConfig& c, const std::string& k, const YAML::Node& n) { c.f_max_mass_multiple = as_double(k, n); }},
      {"stance_leg_gravity",
       [](ControllerConfig& c, const std::string& k, const YAML::Node& n) { c.stance_leg_gravity = as_bool(k, n); }},
      {"torque_limit_constraints",
       [](ControllerConfig& c, const std::string& k, const YAML::Node& n) { c.torque_limit_constraints = as_bool(k, n); }},
      {"qp_kkt_tolerance",
       [](ControllerConfig& c, const std::string& k, const YAML::Node& n) { c.qp_kkt_tolerance = as_double(k, n); }},
      {"qp_max_iterations",
       [](ControllerConfig& c, const std::string& k, const YAML::Node& n) { c.qp_max_iterations = as_int(k, n); }},
      {"com_offset_B",
       [](ControllerConfig& c, const std::string& k, const YAML::Node& n) {
         if (n.IsNull()) c.com_offset_B.reset();
         else c.com_offset_B = as_vec<3>(k, n);
       }},
      {"inertia_B",
       [](ControllerConfig& c, const std::string& k, const YAML::Node& n) {
         if (n.IsNull()) c.inertia_B.reset();
         else c.inertia_B = as_mat3(k, n);
       }},
      {"kp_stance", [](ControllerConfig& c, const std::string& k, const YAML::Node& n) { c.kp_stance = as_vec<3>(k, n); }},
      {"kd_stance", [](ControllerConfig& c, const std::string& k, const YAML::Node& n) { c.kd_stance = as_vec<3>(k, n); }},
      {"k_swing", [](ControllerConfig& c, const std::string& k, const YAML::Node& n) { c.k_swing = as_double(k, n); }},
      {"d_swing", [](ControllerConfig& c, const std::string& k, const YAML::Node& n) { c.d_swing = as_double(k, n); }},
      {"swing_gains",
       [](ControllerConfig& c, const std::string& k, const YAML::Node& n) {
         const std::string s = as_string(k, n);
         if (s == "joint_pd") c.swing_gains = SwingGains::kJointPd;
         else if (s == "inertia_scaled") c.swing_gains = SwingGains::kInertiaScaled;
         else fail(k, s, "one of joint_pd, inertia_scaled");
       }},
      {"swing_bandwidth_rad_s",
       [](ControllerConfig& c, const std::string& k, const YAML::Node& n) { c.swing_bandwidth_rad_s = as_double(k, n); }},
      {"swing_damping_ratio",
       [](ControllerConfig& c, const std::string& k, const YAML::Node& n) { c.swing_damping_ratio = as_double(k, n); }},
      {"swing_feedforward",
       [](ControllerConfig& c, const std::string& k, const YAML::Node& n) { c.swing_feedforward = as_bool(k, n); }},
      {"stance_entry_blend_s",
       [](ControllerConfig& c, const std::string& k, const YAML::Node& n) { c.stance_entry_blend_s = as_double(k, n); }},
      {"torque_limit_row_fraction",
       [](ControllerConfig& c, const std::string& k, const YAML::Node& n) {
         c.torque_limit_row_fraction = as_double(k, n);
       }},
      {"torque_slew_limit_Nm_per_s",
       [](ControllerConfig& c, const std::string& k, const YAML::Node& n) {
         c.torque_slew_limit_Nm_per_s = as_double(k, n);
       }},
      {"max_fallback_ticks",
       [](ControllerConfig& c, const std::string& k, const YAML::Node& n) { c.max_fallback_ticks = as_int(k, n); }},
      {"wrench_residual_threshold",
       [](ControllerConfig& c, const std::string& k, const YAML::Node& n) {
         c.wrench_residual_threshold = as_double(k, n);
       }},
      {"wrench_residual_ticks",
       [](ControllerConfig& c, const std::string& k, const YAML::Node& n) { c.wrench_residual_ticks = as_int(k, n); }},
      {"control_rate_hz",
       [](ControllerConfig& c, const std::string& k, const YAML::Node& n) { c.control_rate_hz = as_double(k, n); }},
      {"wbc_rate_hz", [](ControllerConfig& c, const std::string& k, const YAML::Node& n) { c.wbc_rate_hz = as_double(k, n); }},
      {"gait_sequence",
       [](ControllerConfig& c, const std::string& k, const YAML::Node& n) {
         if (!n.IsSequence() || n.size() != 4) type_error(k, n, "a list of the 4 legs");
         for (std::size_t i = 0; i < 4; ++i) c.gait_sequence[i] = as_leg(base::indexed(k, static_cast<int>(i)), n[i]);
       }},
      {"step_length_offset_m",
       [](ControllerConfig& c, const std::string& k, const YAML::Node& n) { c.step_length_offset_m = as_double(k, n); }},
      {"step_height_m",
       [](ControllerConfig& c, const std::string& k, const YAML::Node& n) { c.step_height_m = as_double(k, n); }},
      {"stability_margin_m",
       [](ControllerConfig& c, const std::string& k, const YAML::Node& n) { c.stability_margin_m = as_double(k, n); }},
      {"t_move_com_s", [](ControllerConfig& c, const std::string& k, const YAML::Node& n) { c.t_move_com_s = as_double(k, n); }},
      {"t_load_s", [](ControllerConfig& c, const std::string& k, const YAML::Node& n) { c.t_load_s = as_double(k, n); }},
      {"t_swing_s", [](ControllerConfig& c, const std::string& k, const YAML::Node& n) { c.t_swing_s = as_double(k, n); }},
      {"height_m", [](ControllerConfig& c, const std::string& k, const YAML::Node& n) { c.height_m = as_double(k, n); }},
  };
  return table;
}

std::string key_list() {
  std::string s;
  for (const auto& [k, fn] : setters()) s += (s.empty() ? "" : ", ") + k;
  return s;
}

}  // namespace

const char* regularization_name(Regularization r) noexcept {
  switch (r) {
    case Regularization::kForceNorm:
      return "force_norm";
    case Regularization::kTorqueMin:
      return "torque_min";
    case Regularization::kNormalAlignment:
      return "normal_alignment";
  }
  return "unknown";
}

const char* friction_pyramid_name(FrictionPyramid p) noexcept {
  switch (p) {
    case FrictionPyramid::kCircumscribed:
      return "circumscribed";
    case FrictionPyramid::kInscribed:
      return "inscribed";
    case FrictionPyramid::kDiamond:
      return "diamond";
  }
  return "unknown";
}

const char* swing_gains_name(SwingGains g) noexcept {
  switch (g) {
    case SwingGains::kJointPd:
      return "joint_pd";
    case SwingGains::kInertiaScaled:
      return "inertia_scaled";
  }
  return "unknown";
}

void ControllerConfig::validate() const {
  check_vec<3>("kp_com", kp_com, kPositive);
  check_vec<3>("kd_com", kd_com, kNonNegative);  // K_dcom,z = 0 in Table 1
  check_vec<3>("kp_base", kp_base, kPositive);
  check_vec<3>("kd_base", kd_base, kNonNegative);
  check("mu", mu, kPositive);
  check_vec<6>("wrench_weights", wrench_weights, kPositive);
  check("alpha", alpha, kPositive);
  if (static_cast<int>(regularization) < 0 || static_cast<int>(regularization) > 2)
    fail("regularization", base::format_number(static_cast<int>(regularization)),
         "one of force_norm, torque_min, normal_alignment");
  check_vec<3>("torque_weights", torque_weights, kPositive);
  check("normal_alignment_kt1", normal_alignment_kt1, kPositive);
  check("normal_alignment_kt2", normal_alignment_kt2, kPositive);
  if (static_cast<int>(friction_pyramid) < 0 || static_cast<int>(friction_pyramid) > 2)
    fail("friction_pyramid", base::format_number(static_cast<int>(friction_pyramid)),
         "one of circumscribed, inscribed, diamond");
  check("walk_tangent_weight", walk_tangent_weight, kNonNegative);
  check("f_min_N", f_min_N, kNonNegative);
  check("f_max_mass_multiple", f_max_mass_multiple, kPositive);
  check("qp_kkt_tolerance", qp_kkt_tolerance, Range::open_closed(0.0, 1e-3));
  check_int("qp_max_iterations", qp_max_iterations, 0, 1000000);
  if (com_offset_B) check_vec<3>("com_offset_B", *com_offset_B, Range::closed(-1.0, 1.0));
  if (inertia_B) {
    const Mat3& I = *inertia_B;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        if (!std::isfinite(I(r, c)))
          fail(base::indexed("inertia_B", r, c), base::format_number(I(r, c)), "finite numbers");
    for (int r = 0; r < 3; ++r)
      for (int c = r + 1; c < 3; ++c)
        if (std::abs(I(r, c) - I(c, r)) > 1e-9 * (1.0 + I.cwiseAbs().maxCoeff()))
          fail(base::indexed("inertia_B", r, c), base::format_number(I(r, c)),
               "a symmetric matrix (" + base::indexed("inertia_B", c, r) + " = " + base::format_number(I(c, r)) + ")");
    const Eigen::SelfAdjointEigenSolver<Mat3> eig(I, Eigen::EigenvaluesOnly);
    if (!(eig.eigenvalues()[0] > 0.0))
      fail("inertia_B", "a matrix with smallest eigenvalue " + base::format_number(eig.eigenvalues()[0]),
           "symmetric positive definite matrices");
  }
  check_vec<3>("kp_stance", kp_stance, kNonNegative);
  check_vec<3>("kd_stance", kd_stance, kNonNegative);
  check("k_swing", k_swing, kPositive);
  check("d_swing", d_swing, kNonNegative);
  if (static_cast<int>(swing_gains) < 0 || static_cast<int>(swing_gains) > 1)
    fail("swing_gains", base::format_number(static_cast<int>(swing_gains)), "one of joint_pd, inertia_scaled");
  check("swing_bandwidth_rad_s", swing_bandwidth_rad_s, Range::open_closed(0.0, 200.0));
  check("swing_damping_ratio", swing_damping_ratio, Range::closed(0.1, 5.0));
  check("torque_slew_limit_Nm_per_s", torque_slew_limit_Nm_per_s, kPositiveOrInf);
  check("stance_entry_blend_s", stance_entry_blend_s, Range::closed(0.0, 100.0));
  check("torque_limit_row_fraction", torque_limit_row_fraction, Range::open_closed(0.0, 1.0));
  check_int("max_fallback_ticks", max_fallback_ticks, 1, 1000000);
  check("wrench_residual_threshold", wrench_residual_threshold, kPositive);
  check_int("wrench_residual_ticks", wrench_residual_ticks, 1, 1000000);
  check("control_rate_hz", control_rate_hz, Range::closed(1.0, 1e5));
  check("wbc_rate_hz", wbc_rate_hz, Range::closed(1.0, control_rate_hz));
  for (std::size_t i = 0; i < gait_sequence.size(); ++i) {
    const int li = static_cast<int>(gait_sequence[i]);
    if (li < 0 || li >= model::kNumLegs)
      fail(base::indexed("gait_sequence", static_cast<int>(i)), base::format_number(li), "a leg");
    for (std::size_t j = 0; j < i; ++j)
      if (gait_sequence[j] == gait_sequence[i])
        fail(base::indexed("gait_sequence", static_cast<int>(i)), model::leg_name(gait_sequence[i]),
             "a permutation of LF, RF, LH, RH (repeats " + base::indexed("gait_sequence", static_cast<int>(j)) + ")");
  }
  check("step_length_offset_m", step_length_offset_m, Range::closed(0.0, 1.0));
  check("step_height_m", step_height_m, Range::open_closed(0.0, 1.0));
  check("stability_margin_m", stability_margin_m, Range::closed(0.0, 1.0));
  check("t_move_com_s", t_move_com_s, kPositive);
  check("t_load_s", t_load_s, kPositive);
  check("t_swing_s", t_swing_s, kPositive);
  check("height_m", height_m, Range::open_closed(0.0, 2.0));
}

ControllerConfig ControllerConfig::from_yaml_string(std::string_view yaml) {
  YAML::Node root;
  try {
    root = YAML::Load(std::string(yaml));
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(std::string("ControllerConfig: YAML syntax error: ") + e.what());
  }
  ControllerConfig c;
  if (root.IsNull()) {
    c.validate();
    return c;
  }
  if (!root.IsMap()) throw std::invalid_argument("ControllerConfig: the document must be a mapping of keys");
  for (auto it = root.begin(); it != root.end(); ++it) {
    const std::string key = it->first.as<std::string>();
    bool known = false;
    for (const auto& [name, set] : setters()) {
      if (name != key) continue;
      set(c, key, it->second);
      known = true;
      break;
    }
    if (!known) throw std::invalid_argument("ControllerConfig: unknown key '" + key + "'; known keys: " + key_list());
  }
  c.validate();
  return c;
}

ControllerConfig ControllerConfig::from_yaml_file(const std::string& path) {
  return parse_config_file(path, "ControllerConfig", [](const std::string& text) { return from_yaml_string(text); });
}

}  // namespace steepwalk::control
