// The tick's configuration (SW-TICK-002): one YAML document, a section per module, every key of every section read
// by the one loader that walks the sections' visit_fields(); errors name the section, the key and the value; the
// writer's output reads back to the same configuration; `preset: paper` starts from the paper's choices.
#define BOOST_TEST_MODULE tick_config
#include <boost/test/unit_test.hpp>

#include <steepwalk/tick/config.hpp>
#include <steepwalk/tick/tick.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

namespace {

namespace tick = steepwalk::tick;
namespace control = steepwalk::control;
using steepwalk::model::Leg;
using tick::TickConfig;

template <class F>
std::string message_of(F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// Lists every key of a section, to check the documentation and the writer cover them all.
struct KeyCollector {
  std::vector<std::string>* keys;
  template <class... T>
  void operator()(std::string_view key, T&&...) const {
    keys->emplace_back(key);
  }
};

}  // namespace

BOOST_AUTO_TEST_CASE(empty_document_is_the_defaults) {
  const TickConfig c = TickConfig::from_yaml("");
  BOOST_TEST(c.controller.mu == 0.5);
  BOOST_TEST(c.gait.t_swing_s == 2.0);
  BOOST_TEST(c.to_yaml() == TickConfig{}.to_yaml());
  BOOST_TEST(TickConfig::from_yaml("# only a comment\n").to_yaml() == TickConfig{}.to_yaml());
}

BOOST_AUTO_TEST_CASE(yaml_sets_every_kind_of_key_in_every_section) {
  const TickConfig c = TickConfig::from_yaml(R"(
variant: high_gain_pd
damping: 4.5
controller:
  mu: 0.7
  kp_com: [900, 800, 400]
  wrench_weights: [1, 2, 3, 4, 5, 6]
  regularization: normal_alignment
  friction_pyramid: inscribed
  walk_tangent_weight: 0.25
  torque_limit_constraints: true
  qp_max_iterations: 77
  com_offset_B: [0.01, -0.02, 0.03]
  inertia_B: [[4, 0, 0.1], [0, 10, 0], [0.1, 0, 12]]
  torque_slew_limit_Nm_per_s: .inf
  swing_gains: joint_pd
  wbc_rate_hz: 133
estimator:
  contact_on_N: 70
safety:
  recover_ticks: 250
gait:
  gait_sequence: [LF, RH, RF, LH]
  t_move_com_s: 3.5
  height_correction: false
baseline:
  kp_low: 120
model:
  torque_limit_model: lever
  cylinder_force_max_N: 3000
)");
  BOOST_TEST((c.variant == control::ControllerVariant::kHighGainPd));
  BOOST_TEST(c.damping_Nm_s_per_rad == 4.5);
  BOOST_TEST(c.controller.mu == 0.7);
  BOOST_TEST(c.controller.kp_com[1] == 800.0);
  BOOST_TEST(c.controller.wrench_weights[5] == 6.0);
  BOOST_TEST((c.controller.regularization == control::Regularization::kNormalAlignment));
  BOOST_TEST((c.controller.friction_pyramid == control::FrictionPyramid::kInscribed));
  BOOST_TEST(c.controller.walk_tangent_weight == 0.25);
  BOOST_TEST(c.controller.torque_limit_constraints);
  BOOST_TEST(c.controller.qp_max_iterations == 77);
  BOOST_REQUIRE(c.controller.com_offset_B.has_value());
  BOOST_TEST((*c.controller.com_offset_B)[1] == -0.02);
  BOOST_REQUIRE(c.controller.inertia_B.has_value());
  BOOST_TEST((*c.controller.inertia_B)(2, 0) == 0.1);
  BOOST_TEST(std::isinf(c.controller.torque_slew_limit_Nm_per_s));
  BOOST_TEST((c.controller.swing_gains == control::SwingGains::kJointPd));
  BOOST_TEST(c.controller.wbc_rate_hz == 133.0);
  BOOST_TEST(c.estimator.contact_on_N == 70.0);
  BOOST_TEST(c.safety.recover_ticks == 250);
  BOOST_TEST((c.gait.gait_sequence == std::array<Leg, 4>{Leg::kLF, Leg::kRH, Leg::kRF, Leg::kLH}));
  BOOST_TEST(c.gait.t_move_com_s == 3.5);
  BOOST_TEST(!c.gait.height_correction);
  BOOST_TEST(c.baseline_gains.kp_low == 120.0);
  BOOST_TEST((c.model.torque_limit_model == tick::TorqueLimitAssumption::kLever));
  BOOST_TEST(c.model.cylinder_force_max_N == 3000.0);
  // Untouched keys keep their defaults.
  BOOST_TEST(c.controller.alpha == 0.01);
  BOOST_TEST(c.gait.t_swing_s == 2.0);
}

// The writer prints every key of every section, and its text reads back to an equal configuration.
BOOST_AUTO_TEST_CASE(to_yaml_reads_back_to_the_same_configuration) {
  TickConfig c = TickConfig::paper();
  c.controller.kp_com[0] = 1234.5678901234;
  c.controller.com_offset_B = steepwalk::model::Vec3(0.027, 0.0, -1e-9);
  c.controller.torque_slew_limit_Nm_per_s = std::numeric_limits<double>::infinity();
  c.gait.gait_sequence = {Leg::kLF, Leg::kRF, Leg::kLH, Leg::kRH};
  c.estimator.velocity_blend = 0.1 + 0.2;  // 0.30000000000000004: the shortest round trip keeps every bit
  const std::string text = c.to_yaml();
  const TickConfig back = TickConfig::from_yaml(text);
  BOOST_TEST(back.to_yaml() == text);
  BOOST_TEST(back.controller.kp_com[0] == c.controller.kp_com[0]);
  BOOST_TEST((*back.controller.com_offset_B)[2] == -1e-9);
  BOOST_TEST(back.estimator.velocity_blend == 0.1 + 0.2);
  BOOST_TEST((back.preset == tick::Preset::kPaper));
  std::vector<std::string> keys;
  visit_fields(c.controller, KeyCollector{&keys});
  visit_fields(c.gait, KeyCollector{&keys});
  visit_fields(c.estimator, KeyCollector{&keys});
  visit_fields(c.safety, KeyCollector{&keys});
  for (const std::string& k : keys) BOOST_TEST(contains(text, "  " + k + ":"), k);
  BOOST_TEST(keys.size() >= 90u);
}

// preset: paper is the paper's handling of the torque limits (the cost only) and Table 1's swing PD; the sections
// then change it, wherever the preset key stands in the document.
BOOST_AUTO_TEST_CASE(paper_preset) {
  const TickConfig p = TickConfig::from_yaml("controller:\n  k_swing: 250\npreset: paper\n");
  BOOST_TEST((p.preset == tick::Preset::kPaper));
  BOOST_TEST(!p.controller.torque_limit_constraints);
  BOOST_TEST((p.controller.swing_gains == control::SwingGains::kJointPd));
  BOOST_TEST(!p.controller.swing_feedforward);
  BOOST_TEST(p.controller.walk_tangent_weight == 0.0);
  BOOST_TEST(p.controller.k_swing == 250.0);
  BOOST_TEST(TickConfig::from_yaml("preset: default\n").to_yaml() == TickConfig{}.to_yaml());
  BOOST_TEST(contains(message_of([] { (void)TickConfig::from_yaml("preset: table1\n"); }),
                      "preset = table1 is not one of default, paper"));
}

BOOST_AUTO_TEST_CASE(file_loads_and_names_the_file) {
  const std::string path = "tick_config_test.yaml";
  {
    std::ofstream f(path);
    f << "controller:\n  alpha: 0.02\n  k_swing: 250\n";
  }
  const TickConfig c = TickConfig::from_yaml_file(path);
  BOOST_TEST(c.controller.alpha == 0.02);
  BOOST_TEST(c.controller.k_swing == 250.0);
  {
    std::ofstream f(path);
    f << "controller:\n  alpha: -1\n";
  }
  const std::string msg = message_of([&] { (void)TickConfig::from_yaml_file(path); });
  BOOST_TEST(msg == "configuration: controller.alpha = -1 is out of range; allowed: (0, inf) (in " + path + ")");
  std::remove(path.c_str());
  BOOST_TEST(contains(message_of([] { (void)TickConfig::from_yaml_file("/nonexistent/x.yaml"); }),
                      "cannot read file '/nonexistent/x.yaml'"));
}

BOOST_AUTO_TEST_CASE(unknown_duplicate_and_moved_keys_are_named) {
  BOOST_TEST(contains(message_of([] { (void)TickConfig::from_yaml("controller:\n  kp_comm: [1, 2, 3]\n"); }),
                      "unknown key 'controller.kp_comm'; known keys of 'controller': kp_com, kd_com"));
  // The static walk's Table 1 parameters are the gait section's: the message says where the key lives now.
  BOOST_TEST(message_of([] { (void)TickConfig::from_yaml("controller:\n  t_swing_s: 2\n"); }) ==
             "configuration: unknown key 'controller.t_swing_s'; it is a key of the gait section (gait.t_swing_s)");
  BOOST_TEST(contains(message_of([] { (void)TickConfig::from_yaml("estimatr:\n  contact_on_N: 10\n"); }),
                      "unknown key 'estimatr'"));
  BOOST_TEST(contains(message_of([] { (void)TickConfig::from_yaml("model:\n  a: 1\nmodel:\n  a: 2\n"); }),
                      "duplicate key 'model'"));
  BOOST_TEST(contains(message_of([] { (void)TickConfig::from_yaml("gait:\n  t_swing_s: 2\n  t_swing_s: 3\n"); }),
                      "duplicate key 'gait.t_swing_s'"));
  BOOST_TEST(contains(message_of([] { (void)TickConfig::from_yaml("controller: [1, 2]\n"); }),
                      "controller = [1, 2] is not a mapping of keys"));
}

BOOST_AUTO_TEST_CASE(wrong_types_and_syntax_are_named) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"controller:\n  mu: high\n", "configuration: controller.mu = high is not a number"},
      {"controller:\n  kp_com: [1, 2]\n", "controller.kp_com = [1, 2] is not a list of 3 numbers"},
      {"controller:\n  kp_com: [1, x, 3]\n", "controller.kp_com[1] = x is not a number"},
      {"controller:\n  torque_limit_constraints: maybe\n",
       "controller.torque_limit_constraints = maybe is not true or false"},
      {"controller:\n  max_fallback_ticks: 2.5\n", "controller.max_fallback_ticks = 2.5 is not an integer"},
      {"controller:\n  regularization: minimal\n",
       "controller.regularization = minimal is not one of force_norm, torque_min, normal_alignment"},
      {"controller:\n  inertia_B: [[1, 0], [0, 1]]\n",
       "controller.inertia_B = [[1, 0], [0, 1]] is not a list of 3 rows"},
      {"gait:\n  gait_sequence: [RH, RF, XX, LF]\n", "gait.gait_sequence[2] = XX is not one of LF, RF, LH, RH"},
      {"gait:\n  gait_sequence: [RH, RF]\n", "gait.gait_sequence = [RH, RF] is not a list of 4 names"},
      {"model:\n  torque_limit_model: hydraulic\n",
       "model.torque_limit_model = hydraulic is not one of urdf, lever, none"},
      {"variant: pid\n", "variant = pid is not one of wbc, high_gain_pd, flat_normals, gravity_compensation"},
      {"damping: soft\n", "damping = soft is not a number"},
      {"controller:\n  mu: [0.5\n", "YAML syntax error"},
      {"- 1\n- 2\n", "the document must be a mapping of sections"},
  };
  for (const auto& c : cases) {
    const std::string& yaml = c.first;  // (a lambda may not capture a structured binding in C++20)
    BOOST_TEST(contains(message_of([&] { (void)TickConfig::from_yaml(yaml); }), c.second), yaml);
  }
}

// A value out of its range is named with its section, as the file spells it, in the shortest round-trip form.
BOOST_AUTO_TEST_CASE(out_of_range_values_are_named_with_their_section) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"controller:\n  mu: 0\n", "configuration: controller.mu = 0 is out of range; allowed: (0, inf)"},
      {"controller:\n  kp_com: [1000, 1000, 0]\n",
       "configuration: controller.kp_com[2] = 0 is out of range; allowed: (0, inf)"},
      {"controller:\n  qp_kkt_tolerance: 1e-2\n",
       "configuration: controller.qp_kkt_tolerance = 0.01 is out of range; allowed: (0, 0.001]"},
      {"estimator:\n  max_dt_s: 1e-4\n",
       "configuration: estimator.max_dt_s = 1e-04 is out of range; allowed: [0.001, inf)"},
      {"safety:\n  recover_ticks: 0\n",
       "configuration: safety.recover_ticks = 0 is out of range; allowed: integers in [1, 1000000]"},
      {"gait:\n  t_swing_s: 0\n", "configuration: gait.t_swing_s = 0 is out of range; allowed: (0, inf)"},
      {"gait:\n  gait_sequence: [RH, RF, RH, LF]\n",
       "configuration: gait.gait_sequence[2] = RH is out of range; allowed: a permutation of LF, RF, LH, RH (repeats "
       "gait_sequence[0])"},
      {"baseline:\n  kp_high: -1\n", "configuration: baseline.kp_high = -1 is out of range; allowed: (0, inf)"},
      {"model:\n  cylinder_force_max_N: 0\n",
       "configuration: model.cylinder_force_max_N = 0 is out of range; allowed: (0, 1e+06]"},
      {"damping: 0\n", "configuration: damping = 0 is out of range; allowed: (0, inf)"},
  };
  for (const auto& c : cases) {
    const std::string& yaml = c.first;
    BOOST_TEST(message_of([&] { (void)TickConfig::from_yaml(yaml); }) == c.second, yaml);
  }
}

// TickModel validates once, at construction: a configuration filled in C++ gets the same messages.
BOOST_AUTO_TEST_CASE(tick_model_validates_once) {
  TickConfig c;
  c.controller.kp_base[0] = -1.0;
  BOOST_TEST(message_of([&] { tick::TickModel m(c); }) ==
             "configuration: controller.kp_base[0] = -1 is out of range; allowed: (0, inf)");
  c = TickConfig{};
  c.gait.apex_fraction = 1.5;
  BOOST_TEST(contains(message_of([&] { tick::TickModel m(c); }), "gait.apex_fraction = 1.5"));
  BOOST_TEST(message_of([] { tick::TickModel m(TickConfig{}); }).empty());
  const tick::TickModel m = tick::TickModel::from_yaml("model:\n  torque_limit_model: none\n");
  BOOST_TEST(m.robot().parameters().legs[0].effort_limit_Nm[1] == tick::kUnlimitedTorqueNm);
}
