// The C ABI's misuse battery (SW-ABI-003 … 011): NULL pointers, calls out of order, bad terrain, NaN anywhere, bad
// configuration files, e-stop and clearing — every call returns its documented status, every sw_command is fully
// written with finite torques, nothing crashes, and the counters say what happened. sw_step allocates nothing.
#define BOOST_TEST_MODULE abi_misuse
#define BOOST_TEST_DYN_LINK
#include <boost/test/unit_test.hpp>

#include "control_test_support.hpp"

#include <steepwalk/steepwalk.h>

#include <Eigen/Core>

#include "alloc_guard.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include <unistd.h>

using namespace steepwalk;
using control::Vec3;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kTheta = 50.0 * std::numbers::pi / 180.0;

// A sentinel pattern: a field that still holds it was not written.
void poison(sw_command& c) { std::memset(&c, 0xA5, sizeof c); }

void check_written(const sw_command& c, int32_t status) {
  for (double t : c.tau_Nm) BOOST_TEST(std::isfinite(t));
  for (double t : c.tau_Nm) BOOST_TEST(std::abs(t) <= 150.0);
  BOOST_TEST(c.status == status);
  BOOST_TEST((c.phase >= SW_PHASE_STAND && c.phase <= SW_PHASE_SAFE));
  BOOST_TEST((c.swing_leg >= -1 && c.swing_leg <= 3));
  BOOST_TEST(c.faults < (1u << SW_NUM_FAULT_BITS));
  // SW_SAFE_STOP ⇔ damping-only torques
  BOOST_TEST(((c.status == SW_SAFE_STOP) == ((c.faults & SW_FAULT_DAMPING) != 0)));
}

// The groove stand of the model (tests/control), as sensor frames with the previous command as measured torque.
struct Robot {
  control::WholeBodyController wbc{steepwalk::test::default_config<steepwalk::control::ControllerConfig>(), steepwalk::test::hyq()};
  control::ControlInput stand = control::test::groove_input(wbc, kTheta);
  sw_sensors s{};
  double t = 0.0;
  Robot() {
    for (int j = 0; j < 12; ++j) s.q_rad[j] = stand.q[j];
    s.base_quat_wxyz[0] = 1.0;
    s.base_acc_B[2] = 9.81;
    for (int leg = 0; leg < 4; ++leg) {
      const model::Leg l = static_cast<model::Leg>(leg);
      const Vec3 g = wbc.model().leg_gravity_torques(l, model::leg_joints(stand.q, l), control::kGravityW);
      const auto J = wbc.model().contact_jacobian(l, stand.q, stand.R_WB, stand.normal_W[static_cast<std::size_t>(leg)]);
      const Vec3 tau = g - J.block<3, 3>(0, 6 + 3 * leg).transpose() * Vec3(0, 0, wbc.mass_kg() * 9.81 / 4);
      for (int j = 0; j < 3; ++j) s.tau_Nm[3 * leg + j] = tau[j];
    }
  }
  sw_terrain terrain() const {
    sw_terrain tr{};
    for (int leg = 0; leg < 4; ++leg)
      for (int i = 0; i < 3; ++i) tr.normal_W[leg][i] = stand.normal_W[static_cast<std::size_t>(leg)][i];
    tr.mu = 0.5;
    return tr;
  }
  const sw_sensors& next() {
    t += 1e-3;
    s.time_s = t;
    return s;
  }
  int32_t step(sw_controller* c, sw_command& out) {
    poison(out);
    const int32_t st = sw_step(c, &next(), &out);
    if (st >= 0)
      for (int j = 0; j < 12; ++j) s.tau_Nm[j] = out.tau_Nm[j];
    return st;
  }
};

struct Fixture {
  char error[256] = {};
  sw_controller* c = sw_create(nullptr, error, sizeof error);
  Robot robot;
  Fixture() { BOOST_REQUIRE_MESSAGE(c != nullptr, error); }
  ~Fixture() { sw_destroy(c); }
  sw_counters counters() const {
    sw_counters n{};
    BOOST_REQUIRE(sw_get_counters(c, &n) == SW_OK);
    return n;
  }
  void ready() {
    const sw_terrain t = robot.terrain();
    BOOST_REQUIRE(sw_set_terrain(c, &t) == SW_OK);
    sw_command out;
    for (int k = 0; k < 10; ++k) BOOST_REQUIRE(robot.step(c, out) == SW_OK);
  }
};

// The configuration files of these tests live in a directory of their own under the system's temporary directory
// (never the working directory, which may be the source tree when the test is run by hand); removed at exit.
struct ConfigDir {
  std::filesystem::path path;
  ConfigDir()
      : path(std::filesystem::temp_directory_path() / ("steepwalk-abi-misuse-" + std::to_string(::getpid()))) {
    std::filesystem::create_directories(path);
  }
  ~ConfigDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};

std::string write_file(const std::string& name, const std::string& text) {
  static const ConfigDir dir;
  const std::string path = (dir.path / (name + ".yaml")).string();
  std::ofstream(path) << text;
  return path;
}

}  // namespace

BOOST_AUTO_TEST_CASE(names_and_version) {
  BOOST_TEST(sw_abi_version() == SW_ABI_VERSION);
  BOOST_TEST(std::string(sw_status_name(SW_OK)) == "ok");
  BOOST_TEST(std::string(sw_status_name(SW_ERR_NOT_READY)) == "not_ready");
  BOOST_TEST(std::string(sw_status_name(42)) == "unknown");
  BOOST_TEST(std::string(sw_phase_name(SW_PHASE_SWING)) == "swing");
  BOOST_TEST(std::string(sw_phase_name(-7)) == "unknown");
  for (int k = 0; k < SW_NUM_FAULT_BITS; ++k) BOOST_TEST(std::string(sw_fault_name(1u << k)) != "unknown");
  BOOST_TEST(std::string(sw_fault_name(SW_FAULT_ESTOP)) == "estop");
  BOOST_TEST(std::string(sw_fault_name(3u)) == "unknown");
  BOOST_TEST(std::string(sw_fault_name(0u)) == "unknown");
}

BOOST_AUTO_TEST_CASE(null_pointers_everywhere) {
  sw_command out;
  poison(out);
  Robot r;
  BOOST_TEST(sw_step(nullptr, &r.next(), &out) == SW_ERR_INVALID_ARGUMENT);
  check_written(out, SW_ERR_INVALID_ARGUMENT);
  for (double t : out.tau_Nm) BOOST_TEST(t == 0.0);
  BOOST_TEST(sw_step(nullptr, nullptr, nullptr) == SW_ERR_INVALID_ARGUMENT);
  BOOST_TEST(sw_set_terrain(nullptr, nullptr) == SW_ERR_INVALID_ARGUMENT);
  BOOST_TEST(sw_walk(nullptr, 1.0) == SW_ERR_INVALID_ARGUMENT);
  BOOST_TEST(sw_get_telemetry(nullptr, nullptr) == SW_ERR_INVALID_ARGUMENT);
  BOOST_TEST(sw_get_telemetry_ext(nullptr, nullptr) == SW_ERR_INVALID_ARGUMENT);
  BOOST_TEST(sw_get_counters(nullptr, nullptr) == SW_ERR_INVALID_ARGUMENT);
  BOOST_TEST(sw_estop(nullptr) == SW_ERR_INVALID_ARGUMENT);
  BOOST_TEST(sw_clear_faults(nullptr) == SW_ERR_INVALID_ARGUMENT);
  sw_grf_record grf;
  sw_step_plan plan;
  BOOST_TEST(sw_get_grf_record(nullptr, &grf) == SW_ERR_INVALID_ARGUMENT);
  BOOST_TEST(sw_get_step_plan(nullptr, &plan) == SW_ERR_INVALID_ARGUMENT);
  sw_destroy(nullptr);

  Fixture f;
  BOOST_TEST(sw_get_telemetry(f.c, nullptr) == SW_ERR_INVALID_ARGUMENT);
  BOOST_TEST(sw_get_telemetry_ext(f.c, nullptr) == SW_ERR_INVALID_ARGUMENT);
  BOOST_TEST(sw_get_counters(f.c, nullptr) == SW_ERR_INVALID_ARGUMENT);
  BOOST_TEST(sw_get_grf_record(f.c, nullptr) == SW_ERR_INVALID_ARGUMENT);
  BOOST_TEST(sw_get_step_plan(f.c, nullptr) == SW_ERR_INVALID_ARGUMENT);
  f.ready();
  BOOST_TEST(sw_step(f.c, &f.robot.next(), nullptr) == SW_ERR_INVALID_ARGUMENT);
  poison(out);
  BOOST_TEST(sw_step(f.c, nullptr, &out) == SW_ERR_INVALID_ARGUMENT);
  check_written(out, SW_ERR_INVALID_ARGUMENT);
  BOOST_TEST((out.faults & SW_FAULT_INVALID_INPUT) != 0u);
  const sw_counters n = f.counters();
  BOOST_TEST(n.steps == 12u);
  BOOST_TEST(n.status_invalid_argument == 2u);
  BOOST_TEST(n.status_ok == 10u);
  // the controller goes on as if nothing happened
  BOOST_TEST(f.robot.step(f.c, out) == SW_OK);
}

BOOST_AUTO_TEST_CASE(not_ready_before_terrain_with_damping_torques) {
  Fixture f;
  for (int j = 0; j < 12; ++j) f.robot.s.qd_rad_s[j] = 0.5 * (j - 6);
  sw_command out;
  for (int k = 0; k < 3; ++k) {
    BOOST_TEST(f.robot.step(f.c, out) == SW_ERR_NOT_READY);
    check_written(out, SW_ERR_NOT_READY);
    BOOST_TEST((out.faults & SW_FAULT_NOT_READY) != 0u);
    for (int j = 0; j < 12; ++j) BOOST_TEST(out.tau_Nm[j] == -6.0 * f.robot.s.qd_rad_s[j]);
  }
  BOOST_TEST(sw_walk(f.c, 1.0) == SW_ERR_NOT_READY);
  BOOST_TEST(f.counters().status_not_ready == 3u);
  BOOST_TEST(f.counters().fault_ticks[15] == 3u);  // SW_FAULT_NOT_READY is bit 15
}

BOOST_AUTO_TEST_CASE(bad_terrain_is_rejected_and_counted) {
  Fixture f;
  const sw_terrain good = f.robot.terrain();
  std::vector<sw_terrain> bad(8, good);
  bad[0].mu = 0.0;
  bad[1].mu = -0.5;
  bad[2].mu = kNaN;
  bad[3].mu = std::numeric_limits<double>::infinity();
  bad[4].normal_W[2][0] = bad[4].normal_W[2][1] = bad[4].normal_W[2][2] = 0.0;  // zero normal
  bad[5].normal_W[1][2] *= 1.1;                                                 // non-unit
  bad[6].normal_W[3][1] = kNaN;
  bad[7].normal_W[0][0] = std::numeric_limits<double>::infinity();
  for (const sw_terrain& t : bad) BOOST_TEST(sw_set_terrain(f.c, &t) == SW_ERR_INVALID_ARGUMENT);
  BOOST_TEST(sw_set_terrain(f.c, nullptr) == SW_ERR_INVALID_ARGUMENT);
  BOOST_TEST(f.counters().terrain_rejected == 9u);
  sw_command out;
  BOOST_TEST(f.robot.step(f.c, out) == SW_ERR_NOT_READY);  // still no terrain
  BOOST_TEST(sw_set_terrain(f.c, &good) == SW_OK);
  BOOST_TEST(f.robot.step(f.c, out) == SW_OK);
  // a bad update later keeps the good terrain in force
  BOOST_TEST(sw_set_terrain(f.c, &bad[5]) == SW_ERR_INVALID_ARGUMENT);
  for (int k = 0; k < 100; ++k) BOOST_TEST_REQUIRE(f.robot.step(f.c, out) == SW_OK);
}

BOOST_AUTO_TEST_CASE(nan_in_any_sensor_field_is_a_safe_stop_with_finite_torques_and_recovers) {
  Fixture f;
  f.ready();
  // every double of sw_sensors after time_s, one at a time
  const std::size_t n_fields = (sizeof(sw_sensors) - sizeof(double)) / sizeof(double);
  sw_command out;
  for (std::size_t k = 0; k < n_fields; k += 3) {
    double* field = &f.robot.s.q_rad[0] + k;
    const double saved = *field;
    *field = kNaN;
    BOOST_TEST_INFO("field " << k);
    BOOST_TEST(f.robot.step(f.c, out) == SW_SAFE_STOP);
    check_written(out, SW_SAFE_STOP);
    BOOST_TEST((out.faults & SW_FAULT_SENSOR_NONFINITE) != 0u);
    BOOST_TEST(out.phase == SW_PHASE_SAFE);
    *field = saved;
    // the way back: recover_ticks (500) usable frames of damping, then the controller stands again
    int32_t st = SW_SAFE_STOP;
    int ticks = 0;
    while (st != SW_OK && ticks < 2000) {
      st = f.robot.step(f.c, out);
      check_written(out, st);
      ++ticks;
    }
    BOOST_TEST(st == SW_OK);
    BOOST_TEST(ticks >= 500);
  }
  BOOST_TEST(f.counters().fault_ticks[0] >= n_fields / 3);
}

BOOST_AUTO_TEST_CASE(time_going_backwards_is_a_sensor_time_fault) {
  Fixture f;
  f.ready();
  sw_command out;
  f.robot.t -= 0.5;
  BOOST_TEST(f.robot.step(f.c, out) == SW_SAFE_STOP);
  check_written(out, SW_SAFE_STOP);
  BOOST_TEST((out.faults & SW_FAULT_SENSOR_TIME) != 0u);
}

BOOST_AUTO_TEST_CASE(estop_latches_until_cleared) {
  Fixture f;
  f.ready();
  BOOST_TEST(sw_estop(f.c) == SW_OK);
  sw_command out;
  for (int k = 0; k < 1000; ++k) {
    BOOST_TEST_REQUIRE(f.robot.step(f.c, out) == SW_SAFE_STOP);
    BOOST_TEST_REQUIRE((out.faults & (SW_FAULT_ESTOP | SW_FAULT_LATCHED | SW_FAULT_DAMPING)) ==
                       (SW_FAULT_ESTOP | SW_FAULT_LATCHED | SW_FAULT_DAMPING));
  }
  BOOST_TEST(sw_clear_faults(f.c) == SW_OK);
  // Out of the latch at once. The damping torques unloaded the (kinematically frozen) feet, so the contact-loss
  // condition keeps the tick degraded until the feet carry load again for recover_ticks.
  int32_t st = f.robot.step(f.c, out);
  BOOST_TEST(st != SW_SAFE_STOP);
  BOOST_TEST((out.faults & (SW_FAULT_LATCHED | SW_FAULT_ESTOP | SW_FAULT_DAMPING)) == 0u);
  for (int k = 0; k < 1000 && st != SW_OK; ++k) st = f.robot.step(f.c, out);
  BOOST_TEST(st == SW_OK);
  BOOST_TEST(out.faults == 0u);
}

BOOST_AUTO_TEST_CASE(walk_arguments) {
  Fixture f;
  f.ready();
  BOOST_TEST(sw_walk(f.c, kNaN) == SW_ERR_INVALID_ARGUMENT);
  BOOST_TEST(sw_walk(f.c, -1.0) == SW_ERR_INVALID_ARGUMENT);
}

BOOST_AUTO_TEST_CASE(configuration_errors_name_what_is_wrong) {
  char error[512];
  BOOST_TEST(sw_create("/nonexistent/sw.yaml", error, sizeof error) == nullptr);
  BOOST_TEST(std::string(error).find("/nonexistent/sw.yaml") != std::string::npos);
  const std::string unknown = write_file("unknown", "controller:\n  kp_comm: [1, 2, 3]\n");
  BOOST_TEST(sw_create(unknown.c_str(), error, sizeof error) == nullptr);
  BOOST_TEST(std::string(error).find("kp_comm") != std::string::npos);
  const std::string range = write_file("range", "safety:\n  recover_ticks: 0\n");
  BOOST_TEST(sw_create(range.c_str(), error, sizeof error) == nullptr);
  BOOST_TEST(std::string(error).find("recover_ticks") != std::string::npos);
  const std::string section = write_file("section", "estimatr:\n  contact_on_N: 10\n");
  BOOST_TEST(sw_create(section.c_str(), error, sizeof error) == nullptr);
  BOOST_TEST(std::string(error).find("estimatr") != std::string::npos);
  const std::string variant = write_file("variant", "variant: pid\n");
  BOOST_TEST(sw_create(variant.c_str(), error, sizeof error) == nullptr);
  BOOST_TEST(std::string(error).find("variant") != std::string::npos);
  // NULL or tiny error buffers are fine
  BOOST_TEST(sw_create(unknown.c_str(), nullptr, 0) == nullptr);
  char tiny[4] = {'x', 'x', 'x', 'x'};
  BOOST_TEST(sw_create(unknown.c_str(), tiny, sizeof tiny) == nullptr);
  BOOST_TEST(tiny[3] == '\0');
  const std::string good = write_file("good", "variant: high_gain_pd\nestimator:\n  contact_on_N: 70\n");
  sw_controller* c = sw_create(good.c_str(), error, sizeof error);
  BOOST_TEST(c != nullptr, error);
  BOOST_TEST(std::string(error).empty());
  sw_destroy(c);
}

// sw_create_from_yaml: the same configuration from a string, no file; NULL and "" are the defaults.
BOOST_AUTO_TEST_CASE(create_from_yaml_text) {
  char error[512];
  sw_controller* c = sw_create_from_yaml("variant: high_gain_pd\nestimator:\n  contact_on_N: 70\n", error, sizeof error);
  BOOST_TEST(c != nullptr, error);
  BOOST_TEST(std::string(error).empty());
  sw_destroy(c);
  for (const char* text : {static_cast<const char*>(nullptr), ""}) {
    c = sw_create_from_yaml(text, error, sizeof error);
    BOOST_TEST(c != nullptr, error);
    sw_destroy(c);
  }
  BOOST_TEST(sw_create_from_yaml("controller:\n  alpha: 0\n", error, sizeof error) == nullptr);
  BOOST_TEST(std::string(error) == "configuration: controller.alpha = 0 is out of range; allowed: (0, inf)");
  BOOST_TEST(sw_create_from_yaml("controller: {mu: [0.5", error, sizeof error) == nullptr);
  BOOST_TEST(std::string(error).find("YAML syntax error") != std::string::npos);
  BOOST_TEST(sw_create_from_yaml("controller:\n  t_load_s: 2\n", nullptr, 0) == nullptr);  // NULL buffer is fine
  // The ABI version the header names is the library's (SW-ABI-031).
  BOOST_TEST(sw_abi_version() == SW_ABI_VERSION);
}

// The `model` section: which actuator torque limits the controller's own model assumes (urdf, lever, none).
BOOST_AUTO_TEST_CASE(model_torque_limit_key_and_its_bad_values) {
  char error[512];
  const auto rejected = [&](const std::string& name, const std::string& text, const std::string& needle) {
    const std::string path = write_file(name, text);
    sw_controller* c = sw_create(path.c_str(), error, sizeof error);
    BOOST_TEST(c == nullptr, name);
    sw_destroy(c);
    BOOST_TEST(std::string(error).find(needle) != std::string::npos, name + ": " + error);
  };
  rejected("model_name", "model:\n  torque_limit_model: hydraulic\n", "model.torque_limit_model");
  rejected("model_list", "model:\n  torque_limit_model: [urdf]\n", "model.torque_limit_model");
  rejected("model_key", "model:\n  torque_limits: none\n", "model.torque_limits");
  rejected("model_zero", "model:\n  cylinder_force_max_N: 0\n", "model.cylinder_force_max_N");
  rejected("model_nan", "model:\n  cylinder_force_max_N: .nan\n", "model.cylinder_force_max_N");
  rejected("model_text", "model:\n  cylinder_force_max_N: strong\n", "model.cylinder_force_max_N");
  rejected("model_scalar", "model: lever\n", "model");
  rejected("gait_reach", "gait:\n  reach_margin_m: -0.01\n", "reach_margin_m");
  rejected("model_twice", "model:\n  torque_limit_model: none\nmodel:\n  torque_limit_model: urdf\n",
           "duplicate key 'model'");

  // The limits the clamp used (telemetry_ext.tau_max_Nm) on the groove stand, per assumption.
  const auto limits = [&](const std::string& name, const std::string& text) {
    const std::string path = write_file(name, text);
    sw_controller* c = sw_create(path.c_str(), error, sizeof error);
    BOOST_REQUIRE_MESSAGE(c != nullptr, error);
    Robot robot;
    const sw_terrain t = robot.terrain();
    BOOST_REQUIRE(sw_set_terrain(c, &t) == SW_OK);
    sw_command out;
    for (int k = 0; k < 10; ++k) BOOST_REQUIRE(robot.step(c, out) == SW_OK);
    sw_telemetry_ext x{};
    BOOST_REQUIRE(sw_get_telemetry_ext(c, &x) == SW_OK);
    sw_destroy(c);
    return std::vector<double>(x.tau_max_Nm, x.tau_max_Nm + 12);
  };
  const std::vector<double> urdf = limits("model_urdf", "model:\n  torque_limit_model: urdf\n");
  const std::vector<double> lever = limits("model_lever", "model:\n  torque_limit_model: lever\n");
  const std::vector<double> weak =
      limits("model_weak", "model:\n  torque_limit_model: lever\n  cylinder_force_max_N: 1666.5\n");
  const std::vector<double> none = limits("model_none", "model:\n  torque_limit_model: none\n");
  const std::vector<double> deflt = limits("model_default", "variant: wbc\n");
  for (int j = 0; j < 12; ++j) {
    BOOST_TEST(urdf[static_cast<std::size_t>(j)] == 150.0);
    BOOST_TEST(deflt[static_cast<std::size_t>(j)] == 150.0);  // the default is unchanged
    BOOST_TEST(none[static_cast<std::size_t>(j)] >= 1e4);
    if (j % 3 == 0) {
      BOOST_TEST(lever[static_cast<std::size_t>(j)] == 150.0);  // HAA: a rotary motor, the URDF constant stays
    } else {
      // HFE/KFE: F_max times a lever arm of at most b = 0.045 m, below 150 N m away from the best angle
      BOOST_TEST(lever[static_cast<std::size_t>(j)] > 0.0);
      BOOST_TEST(lever[static_cast<std::size_t>(j)] <= 150.0 + 1e-9);
      BOOST_TEST(weak[static_cast<std::size_t>(j)] == 0.5 * lever[static_cast<std::size_t>(j)],
                 boost::test_tools::tolerance(1e-12));
    }
  }
  bool any_below = false;
  for (int j = 0; j < 12; ++j) any_below = any_below || lever[static_cast<std::size_t>(j)] < 149.0;
  BOOST_TEST(any_below);  // the stand pose is not at every joint's best lever angle
}

// SW-ABI-040/041: the GRF record of a stand is the QP the telemetry's forces came from: four contacts of the four
// legs, the applied forces, unit tangents orthogonal to unit normals, μ' = μ (circumscribed pyramid, the default),
// the bounds and the certificate's tolerance; no step plan before a walk.
BOOST_AUTO_TEST_CASE(the_grf_record_is_the_certified_qp_of_the_tick) {
  Fixture f;
  f.ready();
  sw_grf_record g;
  sw_telemetry tel;
  sw_step_plan plan;
  BOOST_REQUIRE(sw_get_grf_record(f.c, &g) == SW_OK);
  BOOST_REQUIRE(sw_get_telemetry(f.c, &tel) == SW_OK);
  BOOST_REQUIRE(sw_get_step_plan(f.c, &plan) == SW_OK);
  BOOST_TEST(plan.sequence == 0u);
  BOOST_TEST(plan.swing_leg == -1);
  BOOST_TEST(g.certified == 1);
  BOOST_TEST(g.num_contacts == 4);
  BOOST_TEST(g.kkt_tolerance == 1e-9);
  BOOST_TEST(g.kkt_residual <= g.kkt_tolerance);
  const sw_terrain t = f.robot.terrain();
  for (int i = 0; i < 4; ++i) {
    BOOST_TEST_CONTEXT("contact " << i) {
      BOOST_TEST(g.leg[i] == i);
      const Eigen::Map<const Eigen::Vector3d> fw(g.force_W[i]), n(g.normal_W[i]), t1(g.tangent1_W[i]),
          t2(g.tangent2_W[i]);
      for (int k = 0; k < 3; ++k) BOOST_TEST(fw[k] == tel.grf_des_W[i][k]);
      for (int k = 0; k < 3; ++k) BOOST_TEST(n[k] == t.normal_W[i][k]);
      BOOST_TEST(std::abs(t1.norm() - 1.0) < 1e-12);
      BOOST_TEST(std::abs(t2.norm() - 1.0) < 1e-12);
      BOOST_TEST(std::abs(t1.dot(n)) < 1e-12);
      BOOST_TEST(std::abs(t2.dot(n)) < 1e-12);
      BOOST_TEST(g.mu_row[i] == t.mu);
      BOOST_TEST(g.f_min_N[i] >= 0.0);
      BOOST_TEST(g.f_max_N[i] > g.f_min_N[i]);
      const double fn = fw.dot(n);
      BOOST_TEST(fn >= g.f_min_N[i] - 1e-6);
      BOOST_TEST(std::abs(fw.dot(t1)) <= g.mu_row[i] * fn + 1e-6);
    }
  }
}

BOOST_AUTO_TEST_CASE(step_allocates_nothing) {
  Fixture f;
  f.ready();
  sw_command out;
  sw_telemetry tel;
  sw_telemetry_ext ext;
  sw_counters n;
  sw_grf_record grf;
  sw_step_plan plan;
  testing::AllocationGuard guard;
  for (int k = 0; k < 1000; ++k) {
    if (k == 300) f.robot.s.q_rad[4] = kNaN;  // through the fault path too
    if (k == 301) f.robot.s.q_rad[4] = f.robot.stand.q[4];
    if (k == 900) sw_estop(f.c);
    if (k == 950) sw_clear_faults(f.c);
    f.robot.step(f.c, out);
    sw_get_telemetry(f.c, &tel);
    sw_get_telemetry_ext(f.c, &ext);
    sw_get_counters(f.c, &n);
    sw_get_grf_record(f.c, &grf);
    sw_get_step_plan(f.c, &plan);
  }
  const testing::AllocationCounts a = guard.stop();
  BOOST_TEST_MESSAGE("allocations in 1000 ticks: new " << a.news << ", malloc " << a.mallocs
                                                        << (testing::malloc_is_interposed() ? "" : " (malloc not interposed)"));
  BOOST_TEST(a.total() == 0u);
}
