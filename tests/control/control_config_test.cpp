// ControllerConfig: Table 1 defaults, the YAML loader, and validation messages that name key, value and range.
#define BOOST_TEST_MODULE control_config
#include <boost/test/unit_test.hpp>

#include <steepwalk/control/config.hpp>
#include <steepwalk/control/whole_body_controller.hpp>

#include <cstdio>
#include <fstream>
#include <string>

namespace {

using steepwalk::control::ControllerConfig;
using steepwalk::control::FrictionPyramid;
using steepwalk::control::Regularization;
using steepwalk::model::Leg;

// The message of the std::invalid_argument thrown by f, or "" if none.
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

}  // namespace

BOOST_AUTO_TEST_CASE(defaults_are_table_1) {
  const ControllerConfig c;
  BOOST_TEST(c.mu == 0.5);
  BOOST_TEST((c.kp_com == steepwalk::control::Vec3(1e3, 1e3, 500)));
  BOOST_TEST((c.kd_com == steepwalk::control::Vec3(200, 200, 0)));
  BOOST_TEST((c.kp_base == steepwalk::control::Vec3(1e3, 1e3, 1e3)));
  BOOST_TEST((c.kd_base == steepwalk::control::Vec3(200, 200, 200)));
  BOOST_TEST(c.k_swing == 300.0);
  BOOST_TEST(c.d_swing == 6.0);
  const double sw[6] = {5, 5, 10, 10, 10, 10};
  for (int i = 0; i < 6; ++i) BOOST_TEST(c.wrench_weights[i] == sw[i]);
  BOOST_TEST((c.torque_weights == steepwalk::control::Vec3(5e-3, 50e-3, 2e-3)));
  BOOST_TEST(c.alpha == 0.01);
  BOOST_TEST(c.f_min_N == 0.0);
  BOOST_TEST(c.f_max_mass_multiple == 10.0);
  BOOST_TEST(c.step_length_offset_m == 0.11);
  BOOST_TEST(c.step_height_m == 0.1);
  BOOST_TEST(c.stability_margin_m == 0.09);
  BOOST_TEST(c.t_move_com_s == 4.0);
  BOOST_TEST(c.t_load_s == 2.5);
  BOOST_TEST(c.t_swing_s == 2.0);
  BOOST_TEST(c.height_m == 0.6);
  BOOST_TEST((c.gait_sequence == std::array<Leg, 4>{Leg::kRH, Leg::kRF, Leg::kLH, Leg::kLF}));
  BOOST_TEST((c.regularization == Regularization::kTorqueMin));
  BOOST_TEST((c.friction_pyramid == FrictionPyramid::kCircumscribed));
  BOOST_TEST(c.walk_tangent_weight == 0.005);  // config.hpp: the −18° walk passes from 0.002 on
  BOOST_TEST(!c.torque_limit_constraints);
  BOOST_TEST(c.control_rate_hz == 1000.0);
  BOOST_TEST(c.wbc_rate_hz == 1000.0);
  BOOST_CHECK_NO_THROW(c.validate());
  // f_max = 10·m and the CoM/inertia defaults come from the model at the stand pose.
  const steepwalk::control::WholeBodyController wbc(c);
  BOOST_TEST(wbc.default_f_max_N() == 10.0 * wbc.model().total_mass());
  BOOST_TEST((wbc.com_offset_B() - wbc.model().com(wbc.model().parameters().default_pose)).norm() == 0.0);
  BOOST_TEST((wbc.inertia_B() - wbc.model().composite_inertia(wbc.model().parameters().default_pose)).norm() == 0.0);
}

BOOST_AUTO_TEST_CASE(yaml_sets_every_kind_of_key) {
  const ControllerConfig c = ControllerConfig::from_yaml_string(R"(
mu: 0.7
kp_com: [900, 800, 400]
kd_com: [100, 100, 0]
wrench_weights: [1, 2, 3, 4, 5, 6]
regularization: normal_alignment
normal_alignment_kt1: 3
friction_pyramid: inscribed
walk_tangent_weight: 0.25
torque_limit_constraints: true
qp_max_iterations: 77
com_offset_B: [0.01, -0.02, 0.03]
inertia_B: [[4, 0, 0.1], [0, 10, 0], [0.1, 0, 12]]
kp_stance: [100, 120, 140]
torque_slew_limit_Nm_per_s: .inf
max_fallback_ticks: 9
wbc_rate_hz: 133
gait_sequence: [LF, RH, RF, LH]
t_move_com_s: 3.5
)");
  BOOST_TEST(c.mu == 0.7);
  BOOST_TEST(c.kp_com[1] == 800.0);
  BOOST_TEST(c.wrench_weights[5] == 6.0);
  BOOST_TEST((c.regularization == Regularization::kNormalAlignment));
  BOOST_TEST(c.normal_alignment_kt1 == 3.0);
  BOOST_TEST((c.friction_pyramid == FrictionPyramid::kInscribed));
  BOOST_TEST(c.walk_tangent_weight == 0.25);
  BOOST_TEST(c.torque_limit_constraints);
  BOOST_TEST(c.qp_max_iterations == 77);
  BOOST_REQUIRE(c.com_offset_B.has_value());
  BOOST_TEST((*c.com_offset_B)[1] == -0.02);
  BOOST_REQUIRE(c.inertia_B.has_value());
  BOOST_TEST((*c.inertia_B)(2, 0) == 0.1);
  BOOST_TEST(c.kp_stance[2] == 140.0);
  BOOST_TEST(std::isinf(c.torque_slew_limit_Nm_per_s));
  BOOST_TEST(c.max_fallback_ticks == 9);
  BOOST_TEST(c.wbc_rate_hz == 133.0);
  BOOST_TEST((c.gait_sequence == std::array<Leg, 4>{Leg::kLF, Leg::kRH, Leg::kRF, Leg::kLH}));
  BOOST_TEST(c.t_move_com_s == 3.5);
  // Untouched keys keep their defaults; an empty document is the defaults.
  BOOST_TEST(c.alpha == 0.01);
  BOOST_TEST(ControllerConfig::from_yaml_string("").mu == 0.5);
}

BOOST_AUTO_TEST_CASE(yaml_file_loads_and_names_the_file) {
  const std::string path = "control_config_test.yaml";
  {
    std::ofstream f(path);
    f << "alpha: 0.02\nk_swing: 250\n";
  }
  const ControllerConfig c = ControllerConfig::from_yaml_file(path);
  BOOST_TEST(c.alpha == 0.02);
  BOOST_TEST(c.k_swing == 250.0);
  {
    std::ofstream f(path);
    f << "alpha: -1\n";
  }
  const std::string msg = message_of([&] { (void)ControllerConfig::from_yaml_file(path); });
  BOOST_TEST(contains(msg, "alpha"));
  BOOST_TEST(contains(msg, path));
  std::remove(path.c_str());
  BOOST_TEST(contains(message_of([] { (void)ControllerConfig::from_yaml_file("/nonexistent/x.yaml"); }),
                      "/nonexistent/x.yaml"));
}

BOOST_AUTO_TEST_CASE(unknown_key_is_named) {
  const std::string msg = message_of([] { (void)ControllerConfig::from_yaml_string("mu: 0.5\nkp_comm: [1, 2, 3]\n"); });
  BOOST_TEST_MESSAGE(msg);
  BOOST_TEST(contains(msg, "unknown key 'kp_comm'"));
}

// Each out-of-range value names the key, the value and the allowed range.
BOOST_AUTO_TEST_CASE(out_of_range_values_are_named) {
  struct Case {
    const char* yaml;
    const char* key;
    const char* value;
    const char* range;
  };
  const Case cases[] = {
      {"mu: 0", "mu", "= 0", "(0, inf)"},
      {"mu: -0.5", "mu", "= -0.5", "(0, inf)"},
      {"alpha: 0", "alpha", "= 0", "(0, inf)"},
      {"kp_com: [1000, 1000, 0]", "kp_com[2]", "= 0", "(0, inf)"},
      {"kd_com: [200, -1, 0]", "kd_com[1]", "= -1", "[0, inf)"},
      {"kd_base: [200, 200, .nan]", "kd_base[2]", "= nan", "[0, inf)"},
      {"wrench_weights: [5, 5, 10, 10, 10, 0]", "wrench_weights[5]", "= 0", "(0, inf)"},
      {"torque_weights: [5e-3, -1, 2e-3]", "torque_weights[1]", "= -1", "(0, inf)"},
      {"f_min_N: -3", "f_min_N", "= -3", "[0, inf)"},
      {"f_max_mass_multiple: 0", "f_max_mass_multiple", "= 0", "(0, inf)"},
      {"k_swing: 0", "k_swing", "= 0", "(0, inf)"},
      {"d_swing: -6", "d_swing", "= -6", "[0, inf)"},
      {"torque_slew_limit_Nm_per_s: 0", "torque_slew_limit_Nm_per_s", "= 0", "(0, inf]"},
      {"max_fallback_ticks: 0", "max_fallback_ticks", "= 0", "[1, 1000000]"},
      {"wrench_residual_ticks: -2", "wrench_residual_ticks", "= -2", "[1, 1000000]"},
      {"wbc_rate_hz: 2000", "wbc_rate_hz", "= 2000", "[1, 1000]"},
      {"qp_kkt_tolerance: 0.1", "qp_kkt_tolerance", "= 0.1", "(0, 0.001]"},
      {"step_height_m: 0", "step_height_m", "= 0", "(0, 1]"},
      {"t_swing_s: 0", "t_swing_s", "= 0", "(0, inf)"},
      {"height_m: 3", "height_m", "= 3", "(0, 2]"},
      {"com_offset_B: [0, 0, 5]", "com_offset_B[2]", "= 5", "[-1, 1]"},
      {"regularization: minimal", "regularization", "= minimal", "force_norm, torque_min, normal_alignment"},
      {"friction_pyramid: square", "friction_pyramid", "= square", "circumscribed, inscribed, diamond"},
      {"walk_tangent_weight: -1", "walk_tangent_weight", "= -1", "[0, inf)"},
      {"gait_sequence: [RH, RF, RH, LF]", "gait_sequence[2]", "= RH", "permutation"},
      {"gait_sequence: [RH, RF, XX, LF]", "gait_sequence[2]", "= XX", "LF, RF, LH, RH"},
      {"inertia_B: [[4, 0, 0], [0, -10, 0], [0, 0, 12]]", "inertia_B", "smallest eigenvalue", "positive definite"},
      {"inertia_B: [[4, 1, 0], [0, 10, 0], [0, 0, 12]]", "inertia_B[0][1]", "= 1", "symmetric"},
  };
  for (const Case& c : cases) {
    const std::string msg = message_of([&] { (void)ControllerConfig::from_yaml_string(c.yaml); });
    BOOST_TEST_MESSAGE(c.yaml << "  ->  " << msg);
    BOOST_TEST(contains(msg, c.key), c.yaml << ": " << msg);
    BOOST_TEST(contains(msg, c.value), c.yaml << ": " << msg);
    BOOST_TEST(contains(msg, c.range), c.yaml << ": " << msg);
  }
}

BOOST_AUTO_TEST_CASE(wrong_types_and_syntax_are_named) {
  BOOST_TEST(contains(message_of([] { (void)ControllerConfig::from_yaml_string("mu: high"); }), "mu = high is not a number"));
  BOOST_TEST(contains(message_of([] { (void)ControllerConfig::from_yaml_string("kp_com: [1, 2]"); }), "kp_com"));
  BOOST_TEST(contains(message_of([] { (void)ControllerConfig::from_yaml_string("torque_limit_constraints: maybe"); }),
                      "torque_limit_constraints"));
  BOOST_TEST(contains(message_of([] { (void)ControllerConfig::from_yaml_string("max_fallback_ticks: 2.5"); }),
                      "max_fallback_ticks"));
  BOOST_TEST(contains(message_of([] { (void)ControllerConfig::from_yaml_string("mu: [0.5"); }), "YAML syntax error"));
  BOOST_TEST(contains(message_of([] { (void)ControllerConfig::from_yaml_string("- 1\n- 2\n"); }), "mapping"));
}

BOOST_AUTO_TEST_CASE(controller_constructor_validates) {
  ControllerConfig c;
  c.kp_base[0] = -1.0;
  const std::string msg = message_of([&] { steepwalk::control::WholeBodyController w(c); });
  BOOST_TEST(contains(msg, "kp_base[0] = -1"));
}
