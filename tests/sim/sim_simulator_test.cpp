// The Simulator API: torque limits (switchable), first-order torque lag, sensor fields (accelerometer reads +g at
// rest), noise/bias/quantisation/delay, determinism given a seed, the groove stand pose (all feet on the walls),
// the CSV log, option validation, and an allocation-free step().
#define BOOST_TEST_MODULE sim_simulator
#define BOOST_TEST_DYN_LINK
#include <boost/test/unit_test.hpp>

#include <alloc_guard.hpp>

#include <steepwalk/sim/simulator.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <stdexcept>
#include <string>
#include <unistd.h>

namespace sim = steepwalk::sim;
namespace model = steepwalk::model;
using sim::Vec3;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

const model::HyqModel& hyq() {
  static const model::HyqModel m;
  return m;
}

// A robot in the air with gravity off, so that joint motion is driven by the torques alone.
sim::State floating_state() {
  sim::State s = sim::State::zero(sim::MultibodyTree::from_hyq(hyq()));
  s.q = hyq().parameters().default_pose;
  s.p_WB = Vec3(0.0, 0.0, 5.0);
  return s;
}

bool message_contains(const std::invalid_argument& e, const std::string& part) {
  BOOST_TEST_MESSAGE("message: " << e.what());
  return std::string(e.what()).find(part) != std::string::npos;
}

}  // namespace

BOOST_AUTO_TEST_CASE(torque_limits_and_lag) {
  sim::SimulatorOptions o;
  o.dynamics.gravity_W.setZero();
  o.torque_lag_s = 0.005;
  sim::Simulator s(hyq(), sim::Terrain::flat(), o);
  s.reset(floating_state());
  model::JointVector tau = model::JointVector::Constant(1000.0);  // far above the 150 N m URDF effort
  s.step(tau);
  // After one 1 ms period the lag has reached 1 − e^(−1/5) of the (clamped) command.
  const double expected = 150.0 * (1.0 - std::exp(-1.0 / 5.0));
  BOOST_TEST(s.tau_applied()[4] == expected, boost::test_tools::tolerance(1e-9));
  for (int k = 0; k < 49; ++k) s.step(tau);
  BOOST_TEST(s.tau_applied()[4] == 150.0 * (1.0 - std::exp(-50.0 / 5.0)), boost::test_tools::tolerance(1e-9));
  BOOST_TEST(s.tau_commanded()[4] == 1000.0);

  sim::SimulatorOptions off = o;
  off.torque_limits = false;
  off.torque_lag_s = 0.0;
  sim::Simulator s2(hyq(), sim::Terrain::flat(), off);
  s2.reset(floating_state());
  const sw_sensors m = s2.step(tau);
  BOOST_TEST(s2.tau_applied()[4] == 1000.0);
  BOOST_TEST(m.tau_Nm[4] == 1000.0);
}

BOOST_AUTO_TEST_CASE(sensors_at_rest_on_flat_ground) {
  sim::Simulator s(hyq(), sim::Terrain::flat());
  sw_sensors m{};
  const model::JointVector q_ref = s.state().q;
  for (int k = 0; k < 3000; ++k) {  // 3 s: the PD-held stand's bounce has decayed
    model::JointVector tau;
    for (int j = 0; j < 12; ++j) tau[j] = 3000.0 * (q_ref[j] - s.state().q[j]) - 30.0 * s.state().u[6 + j];
    m = s.step(tau);
  }
  BOOST_TEST(m.time_s == 3.0, boost::test_tools::tolerance(1e-12));
  // Standing still: the accelerometer measures the specific force +g (up) in B, the gyro nothing.
  BOOST_TEST(m.base_acc_B[2] == 9.81, boost::test_tools::tolerance(1e-3));
  BOOST_TEST(std::abs(m.base_acc_B[0]) < 0.05);  // residual sway of the PD-held stand
  BOOST_TEST(std::abs(m.base_gyro_B[0]) < 1e-3);
  BOOST_TEST(m.base_quat_wxyz[0] == 1.0, boost::test_tools::tolerance(1e-6));
  Vec3 total = Vec3::Zero();
  for (model::Leg leg : model::kAllLegs) {
    BOOST_TEST(s.foot_in_contact(leg));
    total += s.foot_force_W(leg);
  }
  BOOST_TEST(total.z() == hyq().total_mass() * 9.81, boost::test_tools::tolerance(1e-3));
}

BOOST_AUTO_TEST_CASE(noise_bias_quantisation_delay_and_determinism) {
  sim::SimulatorOptions o;
  o.dynamics.gravity_W.setZero();
  o.sensors.enabled = true;
  o.sensors.q_bias[3] = 0.01;
  o.sensors.tau_quantum = 0.5;
  o.sensors.delay_ticks = 3;
  o.seed = 99;
  const auto run = [&](std::uint64_t seed, std::vector<sw_sensors>& out) {
    sim::SimulatorOptions oo = o;
    oo.seed = seed;
    sim::Simulator s(hyq(), sim::Terrain::flat(), oo);
    s.reset(floating_state());
    out.clear();
    for (int k = 0; k < 200; ++k) out.push_back(s.step(model::JointVector::Constant(std::sin(0.01 * k))));
  };
  std::vector<sw_sensors> a, b, c;
  run(99, a);
  run(99, b);
  run(100, c);
  bool same = true, different = false;
  for (std::size_t k = 0; k < a.size(); ++k) {
    for (int j = 0; j < 12; ++j) {
      same = same && a[k].q_rad[j] == b[k].q_rad[j] && a[k].qd_rad_s[j] == b[k].qd_rad_s[j];
      different = different || a[k].q_rad[j] != c[k].q_rad[j];
    }
  }
  BOOST_TEST(same);       // deterministic given the seed
  BOOST_TEST(different);  // and the seed matters
  // Delay: frame k carries the time of tick k − 3.
  BOOST_TEST(a[10].time_s == 0.008, boost::test_tools::tolerance(1e-12));
  // Quantised torque readings are multiples of 0.5 N m (noise included).
  for (int j = 0; j < 12; ++j) BOOST_TEST(std::abs(std::remainder(a[50].tau_Nm[j], 0.5)) < 1e-12);
  // Bias and noise statistics on q[3] over the run: mean error ≈ bias, spread ≈ 1e-4 rad.
  sim::SimulatorOptions quiet = o;
  quiet.sensors = sim::SensorNoise{};
  quiet.sensors.delay_ticks = 3;
  sim::Simulator truth(hyq(), sim::Terrain::flat(), quiet);
  truth.reset(floating_state());
  double sum = 0.0, sum2 = 0.0;
  for (int k = 0; k < 200; ++k) {
    const sw_sensors t = truth.step(model::JointVector::Constant(std::sin(0.01 * k)));
    const double e = a[static_cast<std::size_t>(k)].q_rad[3] - t.q_rad[3];
    sum += e;
    sum2 += e * e;
  }
  const double mean = sum / 200.0;
  const double sd = std::sqrt(sum2 / 200.0 - mean * mean);
  std::printf("q[3] sensor error: mean %.5f rad (bias 0.01), sd %.2e rad (1e-4)\n", mean, sd);
  BOOST_TEST(std::abs(mean - 0.01) < 3e-5);
  BOOST_TEST(sd > 0.7e-4);
  BOOST_TEST(sd < 1.3e-4);
}

BOOST_AUTO_TEST_CASE(groove_stand_puts_every_foot_on_its_wall) {
  for (const double deg : {20.0, 50.0, 70.0}) {
    sim::Simulator s(hyq(), sim::Terrain::groove(deg * kDeg));
    for (model::Leg leg : model::kAllLegs) {
      BOOST_TEST(s.foot_in_contact(leg));
      const Vec3 p = s.foot_position_W(leg);
      const bool left = leg == model::Leg::kLF || leg == model::Leg::kLH;
      BOOST_TEST((left ? p.y() > 0.0 : p.y() < 0.0));
      // The foot sphere centre sits r − preload from its wall.
      const double th = deg * kDeg;
      const Vec3 n(0.0, left ? -std::sin(th) : std::sin(th), std::cos(th));
      BOOST_TEST(n.dot(p) == hyq().foot_radius() - 3e-3, boost::test_tools::tolerance(1e-6));
    }
  }
  BOOST_CHECK_EXCEPTION(sim::Simulator(hyq(), sim::Terrain::flat()).reset_stand_groove(), std::invalid_argument,
                        [](const auto& e) { return message_contains(e, "needs a groove terrain"); });
}

BOOST_AUTO_TEST_CASE(csv_log_has_a_header_and_100_hz_rows) {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("steepwalk_sim_log_" + std::to_string(getpid()) + ".csv");
  {
    sim::Simulator s(hyq(), sim::Terrain::flat());
    s.open_log(path.string());
    for (int k = 0; k < 500; ++k) s.step(model::JointVector::Zero());
  }
  std::ifstream in(path);
  std::string header, line;
  std::getline(in, header);
  int rows = 0;
  std::size_t columns = 0;
  while (std::getline(in, line)) {
    ++rows;
    columns = static_cast<std::size_t>(std::count(line.begin(), line.end(), ',')) + 1;
  }
  std::filesystem::remove(path);
  const std::size_t header_columns = static_cast<std::size_t>(std::count(header.begin(), header.end(), ',')) + 1;
  BOOST_TEST(header.rfind("t_s,p_x,p_y,p_z", 0) == 0u);
  BOOST_TEST(header_columns == 14u + 48u + 16u);
  BOOST_TEST(columns == header_columns);
  BOOST_TEST(rows == 51);  // t = 0 and every 10 ms up to 0.5 s
  sim::Simulator s(hyq(), sim::Terrain::flat());
  BOOST_CHECK_EXCEPTION(s.open_log("/nonexistent-dir/x.csv"), std::invalid_argument,
                        [](const auto& e) { return message_contains(e, "cannot open log file"); });
  BOOST_CHECK_EXCEPTION(s.open_log(path.string(), 2000.0), std::invalid_argument,
                        [](const auto& e) { return message_contains(e, "got 2000"); });
}

BOOST_AUTO_TEST_CASE(options_are_validated) {
  sim::SimulatorOptions o;
  o.substeps = 0;
  BOOST_CHECK_EXCEPTION(sim::Simulator(hyq(), sim::Terrain::flat(), o), std::invalid_argument,
                        [](const auto& e) { return message_contains(e, "substeps must be >= 1, got 0"); });
  o = sim::SimulatorOptions{};
  o.sensors.delay_ticks = 17;
  BOOST_CHECK_EXCEPTION(sim::Simulator(hyq(), sim::Terrain::flat(), o), std::invalid_argument,
                        [](const auto& e) { return message_contains(e, "delay_ticks must be in [0, 16], got 17"); });
  o = sim::SimulatorOptions{};
  o.torque_lag_s = -1.0;
  BOOST_CHECK_EXCEPTION(sim::Simulator(hyq(), sim::Terrain::flat(), o), std::invalid_argument,
                        [](const auto& e) { return message_contains(e, "torque_lag_s must be >= 0"); });
}

BOOST_AUTO_TEST_CASE(step_does_not_allocate) {
  sim::SimulatorOptions o;
  o.sensors.enabled = true;
  o.sensors.delay_ticks = 2;
  sim::Simulator s(hyq(), sim::Terrain::groove(50.0 * kDeg), o);
  model::JointVector tau = model::JointVector::Constant(10.0);
  static_assert(noexcept(s.step(tau)));
  steepwalk::testing::AllocationGuard guard;
  double sum = 0.0;
  for (int k = 0; k < 100; ++k) sum += s.step(tau).q_rad[0];
  const auto counts = guard.stop();
  BOOST_TEST(std::isfinite(sum));
  BOOST_TEST(counts.total() == 0u);
}
