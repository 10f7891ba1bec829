// Closed loop (helper "gait"): StaticWalk + WholeBodyController walk HyQ in the simulator, fed from its ground
// truth (gait_sim_support.hpp). First 0.5 m on flat ground, then at least one full gait cycle (44 s) in the 50°
// groove with the paper's μ = 0.5 in the controller and μ = 1.0 on the simulated walls. Judged from ground truth:
// forward progress, no fall (|roll|, |pitch| < 20°), stance-foot slip ≤ 2 cm. Prints the real-time factor.
#define BOOST_TEST_MODULE gait_closed_loop
#define BOOST_TEST_DYN_LINK
#include <boost/test/unit_test.hpp>

#include "gait_sim_support.hpp"

#include <cstdio>

using namespace steepwalk;
using gait::test::ClosedLoop;
using gait::test::RunStats;

namespace {
void report(const char* name, const ClosedLoop& cl, const RunStats& s, double progress) {
  const auto& k = cl.gait_.counters();
  std::printf(
      "%s: sim %.1f s, wall %.2f s, real-time factor %.1f; progress %.3f m; max |roll| %.2f deg, |pitch| %.2f deg; "
      "max stance slip %.4f m; non-ok ticks %ld; torque-saturated ticks %ld; steps %llu, searches %llu, early "
      "touchdowns %llu, target moves %llu; "
      "largest torque step %.1f N m\n",
      name, static_cast<double>(s.ticks) * 1e-3, s.wall_s, static_cast<double>(s.ticks) * 1e-3 / s.wall_s, progress,
      s.max_roll_rad * 180.0 / 3.14159265358979, s.max_pitch_rad * 180.0 / 3.14159265358979, s.max_stance_slip_m,
      s.not_ok_ticks, s.saturated_ticks, static_cast<unsigned long long>(k.steps),
      static_cast<unsigned long long>(k.searches), static_cast<unsigned long long>(k.early_touchdowns),
      static_cast<unsigned long long>(k.target_moves), s.max_torque_step_Nm);
}
constexpr double kMaxTilt = 20.0 * 3.14159265358979 / 180.0;
}  // namespace

BOOST_AUTO_TEST_CASE(flat_ground_half_metre) {
  ClosedLoop cl(-1.0, 1.0, 0.5);
  RunStats s;
  const double x0 = cl.true_com_W().x();
  BOOST_REQUIRE(cl.gait_.walk(0.5));
  cl.run(160.0, s, [] {});
  const double progress = cl.true_com_W().x() - x0;
  report("flat 0.5 m", cl, s, progress);
  BOOST_TEST(!cl.gait_.walking());  // the walk ended by itself once the distance was reached
  BOOST_TEST((cl.gait_.phase() == gait::Phase::kStand));
  BOOST_TEST(progress >= 0.5 - 0.05);
  BOOST_TEST(progress < 0.5 + 0.3);
  BOOST_TEST(s.max_roll_rad < kMaxTilt);
  BOOST_TEST(s.max_pitch_rad < kMaxTilt);
  BOOST_TEST(s.max_stance_slip_m <= 0.02);
  BOOST_TEST(cl.gait_.counters().no_ground_events == 0u);
  BOOST_TEST(s.not_ok_ticks == 0);
}

namespace {
void groove_cycle(const char* name, const control::ControllerConfig& cc) {
  ClosedLoop cl(50.0, 1.0, 0.5, cc);
  RunStats s;
  const double x0 = cl.true_com_W().x();
  BOOST_REQUIRE(cl.gait_.walk(10.0));
  // One gait cycle: 4 × 11 s nominal plus the search that ends each swing (the inertia-scaled swing law presses
  // the 30 N touchdown force softly, ≈ 0.6 s of search per step, docs/gait.md), hence 50 s.
  cl.run(50.0, s, [] {});
  const double progress = cl.true_com_W().x() - x0;
  report(name, cl, s, progress);
  BOOST_TEST(cl.gait_.counters().steps >= 4u);  // one full gait cycle
  BOOST_TEST(progress > 0.08);
  BOOST_TEST(s.max_roll_rad < kMaxTilt);
  BOOST_TEST(s.max_pitch_rad < kMaxTilt);
  BOOST_TEST(s.min_base_height_drop_m < 0.15);
  BOOST_TEST(s.max_stance_slip_m <= 0.02);
  BOOST_TEST(cl.gait_.counters().no_ground_events == 0u);
}
}  // namespace

// The paper's handling of the torque limits: the cost only (the URDF's 150 N m clamp acts in the controller and in
// the simulator; the saturated ticks are reported).
BOOST_AUTO_TEST_CASE(groove_50_deg_one_gait_cycle) {
  control::ControllerConfig cc;
  cc.torque_limit_constraints = false;
  groove_cycle("groove 50 deg, 50 s, torque limits in the cost", cc);
}

// The defaults: the torque limits as hard QP rows (ControllerConfig::torque_limit_constraints).
BOOST_AUTO_TEST_CASE(groove_50_deg_one_gait_cycle_torque_rows) {
  const control::ControllerConfig cc;
  groove_cycle("groove 50 deg, 50 s, torque-limit rows", cc);
}
