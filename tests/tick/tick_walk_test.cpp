// A C++ host drives the tick directly (SW-TICK-001): HyQ walks 2.5 m through the simulated 50° groove with a
// TickModel, a TickData and step(), no C ABI in between, judged from the simulator's ground truth (travel, slip of
// every stance, attitude, height) and from the statuses the tick returned.
#define BOOST_TEST_MODULE tick_walk
#include <boost/test/unit_test.hpp>

#include "tick_test_support.hpp"

#include <steepwalk/harness/start.hpp>
#include <steepwalk/sim/simulator.hpp>

#include "alloc_guard.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>

namespace tick = steepwalk::tick;
namespace sim = steepwalk::sim;
namespace model = steepwalk::model;

BOOST_AUTO_TEST_CASE(groove_50_walk_through_the_tick_api) {
  constexpr double kTheta = 50.0 * std::numbers::pi / 180.0;
  constexpr double kDistance = 2.5;
  // The truth: HyQ standing in the 50° groove (wall μ 1, the URDF's torque limits, a 5 ms torque lag, sensor noise).
  const model::HyqModel truth;
  sim::SimulatorOptions so;
  so.contact.mu_static = so.contact.mu_kinetic = 1.0;
  so.sensors.enabled = true;
  so.seed = 1;
  sim::Simulator simulator(truth, sim::Terrain::groove(kTheta), so);
  simulator.reset_stand_groove();
  const model::JointVector tau_hold = steepwalk::harness::holding_torques(simulator);
  simulator.set_applied_torques(tau_hold);
  const double x0 = simulator.state().p_WB.x();
  const double z0 = simulator.state().p_WB.z();

  // The controller: the defaults (the configuration of the acceptance walks), built once.
  const tick::TickModel m;
  tick::TickData d(m);
  tick::Terrain terrain;
  for (int leg = 0; leg < 4; ++leg) {
    const bool left = leg == 0 || leg == 2;
    terrain.normal_W[static_cast<std::size_t>(leg)] = {0.0, left ? -std::sin(kTheta) : std::sin(kTheta),
                                                       std::cos(kTheta)};
  }
  terrain.mu = 0.5;
  BOOST_TEST_REQUIRE((tick::set_terrain(m, terrain, d) == tick::Status::kOk));

  tick::Command cmd;
  sw_sensors s = simulator.step(tau_hold);
  long ticks = 0, ok = 0;
  double max_slip = 0.0, max_tilt = 0.0, min_z = z0;
  bool walk_started = false, stood_after = false;
  double t_stand = -1.0;
  steepwalk::testing::AllocationGuard guard;
  while (simulator.time_s() < 900.0) {
    const tick::Status st = tick::step(m, tick::test::to_sensors(s), d, cmd);
    ++ticks;
    ok += st == tick::Status::kOk ? 1 : 0;
    if (!walk_started && simulator.time_s() >= 0.5) walk_started = tick::walk(m, kDistance, d) == tick::Status::kOk;
    model::JointVector tau;
    for (int j = 0; j < 12; ++j) tau[j] = cmd.tau_Nm[static_cast<std::size_t>(j)];
    s = simulator.step(tau);
    for (model::Leg leg : model::kAllLegs) max_slip = std::max(max_slip, simulator.foot_slip_m(leg));
    const Eigen::Matrix3d R = simulator.state().quat_WB.toRotationMatrix();
    max_tilt = std::max(max_tilt, std::acos(std::clamp(R(2, 2), -1.0, 1.0)));
    min_z = std::min(min_z, simulator.state().p_WB.z());
    const bool reached = simulator.state().p_WB.x() - x0 >= kDistance || d.telemetry().distance_walked_m >= kDistance;
    if (walk_started && reached && cmd.phase == tick::Phase::kStand) {
      if (t_stand < 0.0) t_stand = simulator.time_s();
      if (simulator.time_s() - t_stand >= 2.0) {
        stood_after = true;
        break;
      }
    } else {
      t_stand = -1.0;
    }
    if (max_tilt > 20.0 * std::numbers::pi / 180.0) break;  // fell
  }
  const steepwalk::testing::AllocationCounts allocations = guard.stop();
  const double travel = simulator.state().p_WB.x() - x0;
  std::printf("tick walk: travel %.3f m in %.0f s, slip %.4f m, tilt %.1f deg, drop %.3f m, %ld of %ld ticks ok\n",
              travel, simulator.time_s(), max_slip, max_tilt * 180.0 / std::numbers::pi, z0 - min_z, ok, ticks);
  BOOST_TEST(walk_started);
  BOOST_TEST(stood_after);
  BOOST_TEST(travel >= kDistance - 0.05);
  BOOST_TEST(max_slip <= 0.02);  // per stance, as the acceptance judge
  BOOST_TEST(max_tilt < 20.0 * std::numbers::pi / 180.0);
  BOOST_TEST(z0 - min_z < 0.15);
  BOOST_TEST(static_cast<double>(ok) >= 0.999 * static_cast<double>(ticks));
  BOOST_TEST(allocations.total() == 0u);  // the simulator and the tick, every one of ~550 000 periods
  BOOST_TEST(d.counters().steps == static_cast<std::uint64_t>(ticks));
  // The kinematics of every tick were computed once and were the estimator's and the controller's (SW-TICK-003).
  BOOST_TEST(d.estimator().counters().kinematics_mismatches == 0u);
  BOOST_TEST(d.controller().counters().kinematics_mismatches == 0u);
  BOOST_TEST(d.kinematics().q == d.control_input().q);
}
