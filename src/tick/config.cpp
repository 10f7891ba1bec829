// The tick's configuration: validation, presets, and the YAML reader and writer that walk every section's
// visit_fields() (config.hpp). Configuration time only.
#include <steepwalk/tick/config.hpp>

#include <steepwalk/base/contract.hpp>

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace steepwalk::tick {
namespace {

using model::Mat3;
using model::Vec3;

constexpr std::string_view kWho = "configuration";

// ---- the sections, in document order: name, and the visitor dispatch on the section's struct ----

template <class Config, class F>
void for_each_section(Config& c, F&& f) {
  f("controller", c.controller);
  f("estimator", c.estimator);
  f("safety", c.safety);
  f("gait", c.gait);
  f("baseline", c.baseline_gains);
  f("model", c.model);
}

std::string dump(const YAML::Node& n) {
  try {
    return YAML::Dump(n);
  } catch (...) {
    return "?";
  }
}

[[noreturn]] void type_error(const std::string& key, const YAML::Node& n, const std::string& expected) {
  base::fail(kWho, key, dump(n), "is not " + expected);
}

double as_double(const std::string& key, const YAML::Node& n) {
  double v = 0.0;
  if (!n.IsScalar() || !YAML::convert<double>::decode(n, v)) type_error(key, n, "a number");
  return v;
}

// Keys of one section (to tell a key of another section from a misspelt one).
struct KeyLister {
  std::vector<std::string>* keys;
  template <class... T>
  void operator()(std::string_view key, T&&...) const {
    keys->emplace_back(key);
  }
};

template <class S>
std::vector<std::string> keys_of() {
  std::vector<std::string> keys;
  S s{};
  visit_fields(s, KeyLister{&keys});
  return keys;
}

// Reads one section's mapping into its struct through visit_fields: each key that the node holds is parsed into
// its member; keys the node does not hold keep their values.
class Reader {
 public:
  Reader(const YAML::Node& map, std::string section) : map_(map), section_(std::move(section)) {}

  void operator()(std::string_view key, double& v) const {
    if (const YAML::Node n = find(key)) v = as_double(where(key), n);
  }
  void operator()(std::string_view key, int& v) const {
    if (const YAML::Node n = find(key)) {
      if (!n.IsScalar() || !YAML::convert<int>::decode(n, v)) type_error(where(key), n, "an integer");
    }
  }
  void operator()(std::string_view key, bool& v) const {
    if (const YAML::Node n = find(key)) {
      if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v)) type_error(where(key), n, "true or false");
    }
  }
  template <int N>
  void operator()(std::string_view key, Eigen::Matrix<double, N, 1>& v) const {
    if (const YAML::Node n = find(key)) v = vector<N>(where(key), n);
  }
  void operator()(std::string_view key, std::optional<Vec3>& v) const {
    if (const YAML::Node n = find(key)) {
      if (n.IsNull()) {
        v.reset();
      } else {
        v = vector<3>(where(key), n);
      }
    }
  }
  void operator()(std::string_view key, std::optional<Mat3>& v) const {
    if (const YAML::Node n = find(key)) {
      if (n.IsNull()) {
        v.reset();
        return;
      }
      const std::string k = where(key);
      if (!n.IsSequence() || n.size() != 3) type_error(k, n, "a list of 3 rows of 3 numbers");
      Mat3 M;
      for (int r = 0; r < 3; ++r) M.row(r) = vector<3>(base::indexed(k, r), n[static_cast<std::size_t>(r)]);
      v = M;
    }
  }
  template <class E>
  void operator()(std::string_view key, E& v, std::span<const base::Named<E>> names) const {
    if (const YAML::Node n = find(key)) v = named(where(key), n, names);
  }
  template <class E, std::size_t K>
  void operator()(std::string_view key, std::array<E, K>& v, std::span<const base::Named<E>> names) const {
    if (const YAML::Node n = find(key)) {
      const std::string k = where(key);
      if (!n.IsSequence() || n.size() != K) type_error(k, n, "a list of " + base::format_number(K) + " names");
      for (std::size_t i = 0; i < K; ++i) v[i] = named(base::indexed(k, static_cast<int>(i)), n[i], names);
    }
  }

 private:
  [[nodiscard]] YAML::Node find(std::string_view key) const { return map_[std::string(key)]; }
  [[nodiscard]] std::string where(std::string_view key) const { return section_ + "." + std::string(key); }

  template <int N>
  static Eigen::Matrix<double, N, 1> vector(const std::string& key, const YAML::Node& n) {
    if (!n.IsSequence() || static_cast<int>(n.size()) != N)
      type_error(key, n, "a list of " + base::format_number(N) + " numbers");
    Eigen::Matrix<double, N, 1> v;
    for (int i = 0; i < N; ++i) v[i] = as_double(base::indexed(key, i), n[static_cast<std::size_t>(i)]);
    return v;
  }
  template <class E>
  static E named(const std::string& key, const YAML::Node& n, std::span<const base::Named<E>> names) {
    const E* e = n.IsScalar() ? base::value_of(names, n.Scalar()) : nullptr;
    if (e == nullptr) type_error(key, n, "one of " + base::names_list(names));
    return *e;
  }

  const YAML::Node& map_;
  std::string section_;
};

// Writes one section's members as YAML through visit_fields.
class Writer {
 public:
  explicit Writer(YAML::Emitter& out) : out_(out) {}

  void operator()(std::string_view key, double v) const {
    out_ << YAML::Key << std::string(key) << YAML::Value << number(v);
  }
  void operator()(std::string_view key, int v) const { out_ << YAML::Key << std::string(key) << YAML::Value << v; }
  void operator()(std::string_view key, bool v) const {
    out_ << YAML::Key << std::string(key) << YAML::Value << (v ? "true" : "false");
  }
  template <int N>
  void operator()(std::string_view key, const Eigen::Matrix<double, N, 1>& v) const {
    out_ << YAML::Key << std::string(key) << YAML::Value;
    vector(v);
  }
  void operator()(std::string_view key, const std::optional<Vec3>& v) const {
    out_ << YAML::Key << std::string(key) << YAML::Value;
    if (v) {
      vector(*v);
    } else {
      out_ << YAML::Null;
    }
  }
  void operator()(std::string_view key, const std::optional<Mat3>& v) const {
    out_ << YAML::Key << std::string(key) << YAML::Value;
    if (!v) {
      out_ << YAML::Null;
      return;
    }
    out_ << YAML::BeginSeq;
    for (int r = 0; r < 3; ++r) vector(Vec3(v->row(r).transpose()));
    out_ << YAML::EndSeq;
  }
  template <class E>
  void operator()(std::string_view key, const E& v, std::span<const base::Named<E>> names) const {
    out_ << YAML::Key << std::string(key) << YAML::Value << base::name_of(names, v);
  }
  template <class E, std::size_t K>
  void operator()(std::string_view key, const std::array<E, K>& v, std::span<const base::Named<E>> names) const {
    out_ << YAML::Key << std::string(key) << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (const E& e : v) out_ << base::name_of(names, e);
    out_ << YAML::EndSeq;
  }

 private:
  // ".inf", ".nan" as YAML spells them; everything else the shortest round-trip decimal.
  static std::string number(double v) {
    if (std::isnan(v)) return ".nan";
    if (std::isinf(v)) return v > 0.0 ? ".inf" : "-.inf";
    return base::format_number(v);
  }
  template <int N>
  void vector(const Eigen::Matrix<double, N, 1>& v) const {
    out_ << YAML::Flow << YAML::BeginSeq;
    for (int i = 0; i < N; ++i) out_ << number(v[i]);
    out_ << YAML::EndSeq;
  }

  YAML::Emitter& out_;
};

void check_keys_unique(const YAML::Node& map, const std::string& where) {
  std::vector<std::string> seen;
  for (auto it = map.begin(); it != map.end(); ++it) {
    const std::string key = it->first.as<std::string>();
    // A repeated key would silently replace the first one (e.g. a harness-written `model:` and the operator's).
    for (const std::string& k : seen) {
      // NOLINTNEXTLINE(performance-inefficient-string-concatenation): the error path of a load, once, outside the tick
      if (k == key) throw std::invalid_argument(std::string(kWho) + ": duplicate key '" + where + key + "'");
    }
    seen.push_back(key);
  }
}

std::string list(const std::vector<std::string>& keys) {
  std::string s;
  for (const std::string& k : keys) s += (s.empty() ? "" : ", ") + k;
  return s;
}

// Every key of a section's node is one of its struct's; otherwise name the section that has it, if one does.
template <class S>
void check_known_keys(const YAML::Node& map, const std::string& section) {
  const std::vector<std::string> known = keys_of<S>();
  for (auto it = map.begin(); it != map.end(); ++it) {
    const std::string key = it->first.as<std::string>();
    bool ok = false;
    for (const std::string& k : known) ok = ok || k == key;
    if (ok) continue;
    std::string home;
    TickConfig probe;
    for_each_section(probe, [&](const char* other, auto& s) {
      if (!home.empty() || other == section) return;
      for (const std::string& k : keys_of<std::remove_cvref_t<decltype(s)>>())
        if (k == key) home = other;
    });
    // NOLINTBEGIN(performance-inefficient-string-concatenation): the error path of a load, once, outside the tick
    if (!home.empty()) {
      throw std::invalid_argument(std::string(kWho) + ": unknown key '" + section + "." + key +
                                  "'; it is a key of the " + home + " section (" + home + "." + key + ")");
    }
    throw std::invalid_argument(std::string(kWho) + ": unknown key '" + section + "." + key + "'; known keys of '" +
                                section + "': " + list(known));
    // NOLINTEND(performance-inefficient-string-concatenation)
  }
}

template <class S>
void load_section(const YAML::Node& node, const std::string& section, S& out) {
  if (!node.IsMap()) {
    if (node.IsNull()) return;  // `section:` with nothing under it
    type_error(section, node, "a mapping of keys");
  }
  check_keys_unique(node, section + ".");
  check_known_keys<S>(node, section);
  visit_fields(out, Reader(node, section));
}

// Re-throw a section's validation error ("<Type>: <key> = <value> ...", base/contract.hpp) with the key as the
// configuration spells it: "configuration: <section>.<key> = <value> ...".
template <class F>
void in_section(const char* section, F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    const std::size_t colon = m.find(": ");
    if (colon != std::string::npos && colon > 0 && m.find(' ') > colon)
      throw std::invalid_argument(std::string(kWho) + ": " + section + "." + m.substr(colon + 2));
    throw std::invalid_argument(std::string(kWho) + " [" + section + "]: " + m);
  }
}

}  // namespace

void ModelConfig::validate() const {
  constexpr std::string_view who = "ModelConfig";
  if (!base::is_named(base::names(kTorqueLimitAssumptionNames), torque_limit_model)) {
    base::fail(who, "torque_limit_model", base::format_number(static_cast<int>(torque_limit_model)),
               "is not one of " + base::names_list(base::names(kTorqueLimitAssumptionNames)));
  }
  base::require_in(who, "cylinder_force_max_N", cylinder_force_max_N, base::Range::open_closed(0.0, 1e6));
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

void TickConfig::validate() const {
  if (!base::is_named(base::names(kPresetNames), preset))
    base::fail(kWho, "preset", base::format_number(static_cast<int>(preset)), "is not a known preset");
  if (!base::is_named(base::names(control::kVariantNames), variant))
    base::fail(kWho, "variant", base::format_number(static_cast<int>(variant)), "is not a known variant");
  base::require_in(kWho, "damping", damping_Nm_s_per_rad, base::kPositive);
  in_section("controller", [&] { controller.validate(); });
  in_section("estimator", [&] { estimator.validate(); });
  in_section("safety", [&] { safety.validate(); });
  in_section("gait", [&] { gait.validate(); });
  in_section("baseline", [&] {
    constexpr std::string_view who = "BaselineGains";
    base::require_in(who, "kp_high", baseline_gains.kp_high, base::kPositive);
    base::require_in(who, "kd_high", baseline_gains.kd_high, base::kPositive);
    base::require_in(who, "kp_low", baseline_gains.kp_low, base::kPositive);
    base::require_in(who, "kd_low", baseline_gains.kd_low, base::kPositive);
  });
  in_section("model", [&] { model.validate(); });
}

TickConfig TickConfig::paper() {
  TickConfig c;
  c.preset = Preset::kPaper;
  c.controller.torque_limit_constraints = false;             // Sec. 5.3: "we used the first method" (the cost only)
  c.controller.swing_gains = control::SwingGains::kJointPd;  // Table 1: K_sw, D_sw
  c.controller.swing_feedforward = false;
  c.controller.walk_tangent_weight = 0.0;  // the paper's W
  return c;
}

TickConfig TickConfig::of(Preset preset) { return preset == Preset::kPaper ? paper() : TickConfig{}; }

TickConfig TickConfig::from_yaml(std::string_view text) {
  YAML::Node root;
  try {
    root = YAML::Load(std::string(text));
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(std::string(kWho) + ": YAML syntax error: " + e.what());
  }
  if (root.IsNull()) {
    TickConfig c;
    c.validate();
    return c;
  }
  if (!root.IsMap()) throw std::invalid_argument(std::string(kWho) + ": the document must be a mapping of sections");
  check_keys_unique(root, "");

  // The preset first, whatever its place in the document: the sections then change it.
  Preset preset = Preset::kDefault;
  if (const YAML::Node p = root["preset"]) {
    const Preset* found = p.IsScalar() ? base::value_of(base::names(kPresetNames), p.Scalar()) : nullptr;
    if (found == nullptr) type_error("preset", p, "one of " + base::names_list(base::names(kPresetNames)));
    preset = *found;
  }
  TickConfig c = of(preset);

  for (auto it = root.begin(); it != root.end(); ++it) {
    const std::string key = it->first.as<std::string>();
    const YAML::Node v = it->second;  // a copy: the iterator hands out a temporary pair
    if (key == "preset") continue;
    if (key == "variant") {
      const auto* found = v.IsScalar() ? base::value_of(base::names(control::kVariantNames), v.Scalar()) : nullptr;
      if (found == nullptr) type_error("variant", v, "one of " + base::names_list(base::names(control::kVariantNames)));
      c.variant = *found;
      continue;
    }
    if (key == "damping") {
      c.damping_Nm_s_per_rad = as_double("damping", v);
      continue;
    }
    bool known = false;
    for_each_section(c, [&](const char* section, auto& s) {
      if (key != section) return;
      known = true;
      load_section(v, section, s);
    });
    if (!known) {
      throw std::invalid_argument(std::string(kWho) + ": unknown key '" + key +
                                  "'; known: preset, variant, damping, controller, estimator, safety, gait, "
                                  "baseline, model");
    }
  }
  c.validate();
  return c;
}

TickConfig TickConfig::from_yaml_file(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw std::invalid_argument(std::string(kWho) + ": cannot read file '" + path + "'");
  std::stringstream ss;
  ss << f.rdbuf();
  try {
    return from_yaml(ss.str());
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string(e.what()) + " (in " + path + ")");
  }
}

std::string TickConfig::to_yaml() const {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "preset" << YAML::Value << base::name_of(base::names(kPresetNames), preset);
  out << YAML::Key << "variant" << YAML::Value << base::name_of(base::names(control::kVariantNames), variant);
  out << YAML::Key << "damping" << YAML::Value << base::format_number(damping_Nm_s_per_rad);
  for_each_section(*this, [&](const char* section, const auto& s) {
    out << YAML::Key << section << YAML::Value << YAML::BeginMap;
    visit_fields(s, Writer(out));
    out << YAML::EndMap;
  });
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace steepwalk::tick
