// Unit tests of steepwalk::gait (helper "gait"): splines, configuration checks, the Fig. 4 state machine's timings
// and sequence, unload/load ramps, CoM target placement, swing shape, the search and its no-ground event, halt,
// the walk distance, the torque continuity across lift-off and touchdown, and the allocation-free tick.
#define BOOST_TEST_MODULE gait_unit
#define BOOST_TEST_DYN_LINK
#include <boost/test/unit_test.hpp>

#include "gait_test_support.hpp"

#include <alloc_guard.hpp>

#include <steepwalk/gait/spline.hpp>
#include <steepwalk/gait/static_walk.hpp>

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

using namespace steepwalk;
using gait::Phase;
using gait::test::FakeRobot;
using model::Leg;
using Vec3 = Eigen::Vector3d;

namespace {

constexpr double kDt = 1e-3;

struct Event {
  double t;
  Phase phase;
  int leg;
};

// One gait + fake robot + optional controller, ticking at 1 kHz.
struct Rig {
  model::HyqModel m;
  control::ControllerConfig cc;
  gait::GaitConfig gc;
  control::WholeBodyController wbc{cc, m};
  gait::StaticWalk walk{cc, gc, m};
  FakeRobot robot{m, wbc.com_offset_B()};
  control::ControlInput ctrl = wbc.standing_input();
  control::ControlOutput out{};
  double t = 0.0;
  std::vector<Event> events;

  Rig() { walk.reset(robot.input(t)); }
  explicit Rig(const gait::GaitConfig& g) : gc(g), walk(cc, gc, m) { walk.reset(robot.input(t)); }

  void tick() {
    const gait::GaitInput in = robot.input(t);
    walk.update(in, ctrl);
    walk.plan_ahead(in);  // the tick module's background step
    if (events.empty() || events.back().phase != walk.phase() || events.back().leg != walk.swing_leg())
      events.push_back({t, walk.phase(), walk.swing_leg()});
    robot.apply(walk, ctrl);
    t += kDt;
  }
  // Controller input from the fake's state (the estimated fields the ABI copies), then one controller tick.
  void control_tick() {
    const gait::GaitInput in = robot.input(t - kDt);
    ctrl.base_pos_W = in.base_pos_W;
    ctrl.R_WB = in.R_WB;
    ctrl.q = robot.q();
    ctrl.qd.setZero();
    ctrl.base_vel_W = ctrl.desired.com_vel_W;
    ctrl.omega_W.setZero();
    wbc.compute(ctrl, out);
    // The estimator would see the forces the controller applies.
    robot.use_stance_forces = true;
    for (std::size_t i = 0; i < 4; ++i) robot.stance_force_N[i] = out.grf_W[i].z();
  }
  void run(double seconds) {
    const long n = std::lround(seconds / kDt);
    for (long k = 0; k < n; ++k) tick();
  }
  template <class Pred>
  bool run_until(double max_s, Pred&& p) {
    const long n = std::lround(max_s / kDt);
    for (long k = 0; k < n; ++k) {
      tick();
      if (p()) return true;
    }
    return false;
  }
};

}  // namespace

// ---------------------------------------------------------------------------------------------------------------
BOOST_AUTO_TEST_CASE(min_jerk_spline_meets_its_boundary_conditions) {
  BOOST_TEST(gait::min_jerk(0.0) == 0.0);
  BOOST_TEST(gait::min_jerk(1.0) == 1.0);
  BOOST_TEST(std::abs(gait::min_jerk(0.5) - 0.5) < 1e-15);
  BOOST_TEST(gait::min_jerk(-1.0) == 0.0);
  BOOST_TEST(gait::min_jerk(2.0) == 1.0);
  // Rest-to-rest minimum jerk: peak speed 15/8 Δ/T at T/2, zero acceleration there.
  gait::Quintic<3> q;
  const Vec3 p0(0.1, -0.2, 0.5), p1(0.4, 0.1, 0.6);
  q.set_rest_to_rest(p0, p1, 4.0);
  Vec3 p, v, a;
  q.evaluate(2.0, p, v, a);
  BOOST_TEST((p - 0.5 * (p0 + p1)).norm() < 1e-12);
  BOOST_TEST((v - 15.0 / 8.0 * (p1 - p0) / 4.0).norm() < 1e-12);
  BOOST_TEST(a.norm() < 1e-12);
  // General boundary states.
  const Vec3 v0(0.3, -0.1, 0.2), a0(1.0, 0.5, -2.0), v1(-0.2, 0.4, 0.0), a1(0.0, -1.0, 3.0);
  q.set(p0, v0, a0, p1, v1, a1, 1.7);
  q.evaluate(0.0, p, v, a);
  BOOST_TEST((p - p0).norm() < 1e-12);
  BOOST_TEST((v - v0).norm() < 1e-12);
  BOOST_TEST((a - a0).norm() < 1e-12);
  q.evaluate(1.7, p, v, a);
  BOOST_TEST((p - p1).norm() < 1e-10);
  BOOST_TEST((v - v1).norm() < 1e-10);
  BOOST_TEST((a - a1).norm() < 1e-9);
  // Velocity is the derivative of position (central difference).
  const double h = 1e-6;
  Vec3 pa, pb, va;
  q.evaluate(0.8, p, va, a);
  pa = q.position(0.8 - h);
  pb = q.position(0.8 + h);
  BOOST_TEST(((pb - pa) / (2 * h) - va).norm() < 1e-6);
}

BOOST_AUTO_TEST_CASE(gait_config_validation_names_the_key) {
  const auto expect_throw = [](gait::GaitConfig c, const std::string& key) {
    try {
      c.validate();
      BOOST_ERROR("no throw for " << key);
    } catch (const std::invalid_argument& e) {
      BOOST_TEST(std::string(e.what()).find(key) != std::string::npos, "message: " << e.what());
    }
  };
  BOOST_CHECK_NO_THROW(gait::GaitConfig{}.validate());
  gait::GaitConfig c;
  c.touchdown_force_N = 0.0;
  expect_throw(c, "touchdown_force_N");
  c = {};
  c.search_speed_m_s = -1.0;
  expect_throw(c, "search_speed_m_s");
  c = {};
  c.search_limit_m = std::nan("");
  expect_throw(c, "search_limit_m");
  c = {};
  c.sigma_min_stop_m = -0.1;
  expect_throw(c, "sigma_min_stop_m");
  c = {};
  c.liftoff_fraction = 0.6;  // after the apex
  expect_throw(c, "liftoff_fraction");
  c = {};
  c.approach_fraction = 0.4;
  expect_throw(c, "approach_fraction");
  c = {};
  c.region_max_vertices = 2;
  expect_throw(c, "region_max_vertices");
  c = {};
  c.target_move_fraction = 0.0;
  expect_throw(c, "target_move_fraction");
  c = {};
  c.target_max_moves = -1;
  expect_throw(c, "target_max_moves");
  // Table 1's walk parameters are the gait's too.
  c = {};
  c.t_swing_s = -1.0;
  expect_throw(c, "t_swing_s");
  c = {};
  c.gait_sequence[2] = c.gait_sequence[0];
  expect_throw(c, "gait_sequence[2]");
  c = {};
  c.height_m = 3.0;
  expect_throw(c, "height_m");
}

// Fig. 4 timings and the sequence RH, RF, LH, LF of Table 1 / Appendix A.
BOOST_AUTO_TEST_CASE(state_machine_timings_and_sequence) {
  Rig r;
  BOOST_TEST(r.walk.walk(10.0));
  r.run(4 * 11.5);
  const auto& gc = r.gc;
  std::vector<int> swing_legs;
  for (std::size_t k = 0; k + 1 < r.events.size(); ++k) {
    const Event& e = r.events[k];
    const double dur = r.events[k + 1].t - e.t;
    if (e.phase == Phase::kMoveCom) BOOST_TEST(std::abs(dur - gc.t_move_com_s) < 1.5 * kDt);
    if (e.phase == Phase::kUnload) BOOST_TEST(std::abs(dur - gc.t_load_s) < 1.5 * kDt);
    if (e.phase == Phase::kLoad) BOOST_TEST(std::abs(dur - gc.t_load_s) < 1.5 * kDt);
    if (e.phase == Phase::kSwing) {
      swing_legs.push_back(e.leg);
      // Nominal swing, then a short search until the fake ground reports touchdown_force_N.
      BOOST_TEST(dur >= gc.t_swing_s - 1.5 * kDt);
      BOOST_TEST(dur < gc.t_swing_s + 0.5);
    }
    // Order of Fig. 4.
    const Phase next = r.events[k + 1].phase;
    if (e.phase == Phase::kMoveCom) BOOST_TEST((next == Phase::kUnload));
    if (e.phase == Phase::kUnload) BOOST_TEST((next == Phase::kSwing));
    if (e.phase == Phase::kSwing) BOOST_TEST((next == Phase::kLoad));
    if (e.phase == Phase::kLoad) BOOST_TEST((next == Phase::kMoveCom));
  }
  BOOST_REQUIRE(swing_legs.size() >= 4u);
  BOOST_TEST(swing_legs[0] == static_cast<int>(Leg::kRH));
  BOOST_TEST(swing_legs[1] == static_cast<int>(Leg::kRF));
  BOOST_TEST(swing_legs[2] == static_cast<int>(Leg::kLH));
  BOOST_TEST(swing_legs[3] == static_cast<int>(Leg::kLF));
  BOOST_TEST(r.walk.counters().steps >= 3u);
  BOOST_TEST(r.walk.counters().searches >= 3u);
}

// Sec. 3.2: f_max of the swing leg splined from its current normal force to 0 (unload) and from the touchdown
// force to 10 m (load); f_min follows; the other legs keep the defaults.
BOOST_AUTO_TEST_CASE(unload_and_load_ramps) {
  Rig r;
  r.robot.share_N = 180.0;
  r.walk.walk(10.0);
  BOOST_REQUIRE(r.run_until(10.0, [&] { return r.walk.phase() == Phase::kUnload; }));
  const double t0 = r.t - kDt;
  const int leg = r.walk.swing_leg();
  const std::size_t u = static_cast<std::size_t>(leg);
  const double f0 = r.ctrl.f_max_N[u];
  BOOST_TEST(std::abs(f0 - 180.0) < 1e-9);  // the normal force the estimator reported
  const double T = r.gc.t_load_s;
  const double f_default = r.cc.f_max_mass_multiple * r.m.total_mass();
  double prev = f0;
  while (r.walk.phase() == Phase::kUnload) {
    const double tau = (r.t - kDt - t0) / T;
    const double expected = f0 * (1.0 - (10 * std::pow(tau, 3) - 15 * std::pow(tau, 4) + 6 * std::pow(tau, 5)));
    BOOST_TEST(std::abs(r.ctrl.f_max_N[u] - expected) < 1e-6 * f0);
    BOOST_TEST(r.ctrl.f_max_N[u] <= prev + 1e-12);
    BOOST_TEST(r.ctrl.f_min_N[u] >= 0.0);
    BOOST_TEST(r.ctrl.stance[u]);
    for (std::size_t o = 0; o < 4; ++o)
      if (o != u) BOOST_TEST(std::abs(r.ctrl.f_max_N[o] - f_default) < 1e-9);
    prev = r.ctrl.f_max_N[u];
    r.tick();
  }
  BOOST_TEST((r.walk.phase() == Phase::kSwing));
  BOOST_TEST(!r.ctrl.stance[u]);
  BOOST_REQUIRE(r.run_until(5.0, [&] { return r.walk.phase() == Phase::kLoad; }));
  const double f_td = r.ctrl.f_max_N[u];
  BOOST_TEST(f_td == 0.0);  // Sec. 3.2 / SW-GAIT-007: load from 0 to 10 m
  const double t_load0 = r.t - kDt;
  BOOST_TEST(r.ctrl.stance[u]);
  prev = f_td;
  while (r.walk.phase() == Phase::kLoad) {
    const double tau = (r.t - kDt - t_load0) / T;
    const double expected = f_default * (10 * std::pow(tau, 3) - 15 * std::pow(tau, 4) + 6 * std::pow(tau, 5));
    BOOST_TEST(std::abs(r.ctrl.f_max_N[u] - expected) < 1e-6 * f_default);
    BOOST_TEST(r.ctrl.f_max_N[u] >= prev - 1e-12);
    BOOST_TEST(r.ctrl.f_min_N[u] <= r.ctrl.f_max_N[u] + 1e-12);
    BOOST_TEST(r.ctrl.f_min_N[u] >= 0.0);
    prev = r.ctrl.f_max_N[u];
    r.tick();
  }
  BOOST_TEST(std::abs(r.ctrl.f_max_N[u] - f_default) < 1e-9);
}

// Sec. 3.1 and Fig. 10: the CoM target is d from the midpoint of the support triangle's largest edge, towards the
// interior; the move-CoM spline reaches it in t_mcom with zero velocity; the 3-foot QP holds the robot there.
BOOST_AUTO_TEST_CASE(com_target_placement_and_spline) {
  Rig r;
  const gait::GaitInput in = r.robot.input(0.0);
  const Vec3 target = r.walk.plan_com_target(in, Leg::kRH);
  // Independent: contact points of LF, RF, LH on z = 0; the largest edge is the diagonal RF–LH.
  std::array<Eigen::Vector2d, 3> p{};
  const std::array<Leg, 3> stance{Leg::kLF, Leg::kRF, Leg::kLH};
  for (std::size_t k = 0; k < 3; ++k) p[k] = in.foot_pos_W[static_cast<std::size_t>(stance[k])].head<2>();
  const Eigen::Vector2d a = p[1], b = p[2];  // RF, LH
  BOOST_REQUIRE((b - a).norm() > (p[0] - p[1]).norm());
  BOOST_REQUIRE((b - a).norm() > (p[0] - p[2]).norm());
  const Eigen::Vector2d mid = 0.5 * (a + b);
  const Eigen::Vector2d t_xy = target.head<2>();
  const Eigen::Vector2d e = (b - a).normalized();
  const double dist_to_edge = std::abs(e.x() * (t_xy - a).y() - e.y() * (t_xy - a).x());
  BOOST_TEST(std::abs(dist_to_edge - r.gc.stability_margin_m) < 1e-9);
  BOOST_TEST(std::abs((t_xy - mid).dot(e)) < 1e-9);        // on the perpendicular through the midpoint
  BOOST_TEST((t_xy - p[0]).norm() < (mid - p[0]).norm());  // towards the interior (the LF side)
  BOOST_TEST(std::abs(target.z() - in.com_W.z()) < 1e-12);
  BOOST_TEST(r.walk.forces_exist(in, Leg::kRH, target));
  BOOST_TEST(r.walk.counters().target_checks >= 1u);
  BOOST_TEST(r.walk.counters().target_moves == 0u);
  // A CoM far outside the triangle: no forces.
  BOOST_TEST(!r.walk.forces_exist(in, Leg::kRH, Vec3(-0.5, -0.5, in.com_W.z())));

  // The move-CoM spline: starts at the current CoM with zero velocity, ends at the target at rest.
  r.walk.walk(10.0);
  r.tick();
  BOOST_TEST((r.walk.phase() == Phase::kMoveCom));
  BOOST_TEST((r.ctrl.desired.com_W - in.com_W).norm() < 1e-6);
  double vmax = 0.0;
  while (r.walk.phase() == Phase::kMoveCom) {
    vmax = std::max(vmax, r.ctrl.desired.com_vel_W.norm());
    r.tick();
  }
  BOOST_TEST((r.ctrl.desired.com_W - r.walk.com_target_W()).norm() < 1e-9);
  BOOST_TEST(r.ctrl.desired.com_vel_W.norm() < 1e-9);
  const double expected_peak = 15.0 / 8.0 * (r.walk.com_target_W() - in.com_W).norm() / r.gc.t_move_com_s;
  BOOST_TEST(std::abs(vmax - expected_peak) < 1e-3 * expected_peak + 1e-6);
  // Base held horizontal at the start yaw.
  BOOST_TEST((r.ctrl.desired.R_WB - Eigen::Matrix3d::Identity()).norm() < 1e-12);
}

// Sec. 3.3: stepL = stepLoff forward of the hip on the surface, height stepH along the normal, a lift-off, a via
// point and a pre-touchdown approach; the joint references put the foot on the path.
BOOST_AUTO_TEST_CASE(swing_shape_clearance_and_touchdown_point) {
  Rig r;
  r.walk.walk(10.0);
  BOOST_REQUIRE(r.run_until(12.0, [&] { return r.walk.phase() == Phase::kSwing; }));
  const int leg = r.walk.swing_leg();
  const std::size_t u = static_cast<std::size_t>(leg);
  const Vec3 p0 = r.walk.swing_foot_reference_W();
  const gait::GaitInput in = r.robot.input(r.t);
  const Vec3 hip_W = in.base_pos_W + r.m.hip_position(static_cast<Leg>(leg));
  const Vec3 target = r.walk.swing_target_W();
  BOOST_TEST(std::abs(target.x() - (hip_W.x() + r.gc.step_length_offset_m)) < 1e-9);
  BOOST_TEST(std::abs(target.y() - p0.y()) < 1e-9);
  BOOST_TEST(std::abs(target.z() - p0.z()) < 1e-9);
  const double t_start = r.t - kDt;
  double max_h = -1.0, min_h_before_end = 1.0, h_at_apex = 0.0;
  double max_fk_error = 0.0;
  double max_back = 0.0;
  double prev_x = p0.x();
  while (r.walk.phase() == Phase::kSwing && r.t - t_start < r.gc.t_swing_s - kDt) {
    r.tick();
    const Vec3 p = r.walk.swing_foot_reference_W();
    const double h = p.z() - p0.z();
    const double s = r.t - kDt - t_start;
    max_h = std::max(max_h, h);
    if (s > 0.05 && s < r.gc.t_swing_s - 0.05) min_h_before_end = std::min(min_h_before_end, h);
    if (std::abs(s - r.gc.apex_fraction * r.gc.t_swing_s) < 0.5 * kDt) h_at_apex = h;
    max_back = std::max(max_back, prev_x - p.x());
    prev_x = p.x();
    // FK of the joint reference = the foot reference (in B, the base is horizontal at base_W).
    const Vec3 q_leg = r.ctrl.q_swing_ref.segment<3>(3 * leg);
    const Vec3 fk_W = r.robot.base_W() + r.m.foot_position(static_cast<Leg>(leg), q_leg);
    max_fk_error = std::max(max_fk_error, (fk_W - p).norm());
    BOOST_TEST(!r.ctrl.stance[u]);
  }
  BOOST_TEST(std::abs(h_at_apex - r.gc.step_height_m) < 1e-6);  // the via point at stepH
  BOOST_TEST(max_h >= r.gc.step_height_m - 1e-9);
  BOOST_TEST(max_h < r.gc.step_height_m + 0.03);
  BOOST_TEST(min_h_before_end > 0.0);  // clearance: never back on the surface before the end
  BOOST_TEST(max_back < 1e-4);         // no backward motion along the walking direction
  BOOST_TEST(max_fk_error < 1e-9);
  // Nominal end: at the target.
  r.tick();
  BOOST_TEST((r.walk.swing_foot_reference_W() - target).norm() < 2e-4);
}

// The swing's joint acceleration reference (the feed-forward of the swing law, control/swing_leg.hpp) is the time
// derivative of the joint rate reference: compared with central differences of qd_swing_ref over the swing; zero
// on the stance legs.
BOOST_AUTO_TEST_CASE(swing_acceleration_reference_is_the_rate_derivative) {
  Rig r;
  r.walk.walk(10.0);
  BOOST_REQUIRE(r.run_until(12.0, [&] { return r.walk.phase() == Phase::kSwing; }));
  const int leg = r.walk.swing_leg();
  const double t_start = r.t - kDt;
  std::vector<Vec3> qd, qdd;
  while (r.walk.phase() == Phase::kSwing && r.t - t_start < r.gc.t_swing_s - 2 * kDt) {
    r.tick();
    qd.push_back(r.ctrl.qd_swing_ref.segment<3>(3 * leg));
    qdd.push_back(r.ctrl.qdd_swing_ref.segment<3>(3 * leg));
    for (int other = 0; other < 4; ++other)
      if (other != leg) BOOST_TEST(r.ctrl.qdd_swing_ref.segment<3>(3 * other).norm() == 0.0);
  }
  BOOST_REQUIRE(qd.size() > 100u);
  double worst = 0.0, peak = 0.0;
  for (std::size_t k = 1; k + 1 < qd.size(); ++k) {
    const Vec3 fd = (qd[k + 1] - qd[k - 1]) / (2.0 * kDt);
    worst = std::max(worst, (fd - qdd[k]).cwiseAbs().maxCoeff());
    peak = std::max(peak, qdd[k].cwiseAbs().maxCoeff());
  }
  BOOST_TEST_MESSAGE("swing qdd reference: peak " << peak << " rad/s^2, largest difference to the rate's derivative "
                                                  << worst);
  BOOST_TEST(peak > 0.1);  // the swing accelerates the leg
  BOOST_TEST(worst < 0.02 * peak + 1e-3);
}

// Sec. 3.3: an early contact ends the swing; a late one is found by the search along −n.
BOOST_AUTO_TEST_CASE(early_touchdown_ends_the_swing) {
  Rig r;
  r.walk.walk(10.0);
  BOOST_REQUIRE(r.run_until(12.0, [&] { return r.walk.phase() == Phase::kSwing; }));
  const int leg = r.walk.swing_leg();
  const double t_start = r.t - kDt;
  // Raise the fake ground under the swing foot: it is met during the pre-touchdown descent.
  r.robot.ground_stiffness_N_m = 2e4;
  gait::test::FakeRobot& fake = r.robot;
  (void)fake;
  BOOST_REQUIRE(r.run_until(r.gc.t_swing_s * 0.95, [&] { return r.t - t_start > 0.85 * r.gc.t_swing_s; }));
  // Now report a large force as if the ground were here.
  gait::GaitInput in = r.robot.input(r.t);
  in.normal_force_N[static_cast<std::size_t>(leg)] = 2.0 * r.gc.touchdown_force_N;
  r.walk.update(in, r.ctrl);
  BOOST_TEST((r.walk.phase() == Phase::kLoad));
  BOOST_TEST(r.ctrl.stance[static_cast<std::size_t>(leg)]);
  BOOST_TEST(r.walk.counters().early_touchdowns == 1u);
  BOOST_TEST(r.walk.counters().searches == 0u);
}

BOOST_AUTO_TEST_CASE(contact_before_the_apex_is_ignored) {
  Rig r;
  r.walk.walk(10.0);
  BOOST_REQUIRE(r.run_until(12.0, [&] { return r.walk.phase() == Phase::kSwing; }));
  const int leg = r.walk.swing_leg();
  r.run(0.2);  // lift-off part
  gait::GaitInput in = r.robot.input(r.t);
  in.normal_force_N[static_cast<std::size_t>(leg)] = 500.0;  // e.g. a foot still dragging on the surface
  r.walk.update(in, r.ctrl);
  BOOST_TEST((r.walk.phase() == Phase::kSwing));
}

// Sec. 3.3 / SW-GAIT-010: no ground → a defined event, the search stops at the limit (or σ_min / workspace).
BOOST_AUTO_TEST_CASE(no_ground_search_is_a_defined_event) {
  Rig r;
  r.robot.no_ground = true;
  r.walk.walk(10.0);
  BOOST_REQUIRE(r.run_until(12.0, [&] { return r.walk.phase() == Phase::kSwing; }));
  const int leg = r.walk.swing_leg();
  const std::size_t u = static_cast<std::size_t>(leg);
  const double t_start = r.t - kDt;
  const Vec3 target = r.walk.swing_target_W();
  double last_depth = 0.0;
  double prev_z = 1e9;
  BOOST_REQUIRE(r.run_until(10.0, [&] {
    const double s = r.t - kDt - t_start;
    if (s > r.gc.t_swing_s + kDt && !r.walk.no_ground()) {
      const Vec3 p = r.walk.swing_foot_reference_W();
      // Constant speed along −n (n = +z here), from the target down.
      BOOST_TEST(std::abs(p.x() - target.x()) < 1e-9);
      BOOST_TEST(p.z() <= prev_z + 1e-12);
      prev_z = p.z();
      last_depth = target.z() - p.z();
      BOOST_TEST(std::abs(last_depth - r.gc.search_speed_m_s * (s - r.gc.t_swing_s)) <
                 1.5 * kDt * r.gc.search_speed_m_s);
    }
    return r.walk.no_ground();
  }));
  const double stop_s = r.t - kDt - t_start;
  // With the defaults the search limit ends it (0.12 m), before the leg's reach or the σ_min guard would.
  BOOST_TEST((r.walk.search_stop() == gait::SearchStop::kSearchLimit), gait::search_stop_name(r.walk.search_stop()));
  BOOST_TEST(std::abs(stop_s - (r.gc.t_swing_s + r.gc.search_limit_m / r.gc.search_speed_m_s)) <= 2 * kDt);
  BOOST_TEST(r.walk.no_ground());
  BOOST_TEST(r.walk.counters().no_ground_events == 1u);
  BOOST_TEST(r.walk.counters().searches == 1u);
  BOOST_TEST(!r.walk.walking());
  BOOST_TEST((r.walk.phase() == Phase::kStand));
  BOOST_TEST(r.walk.swing_leg() == leg);  // left in the air, reported
  r.run(1.0);
  BOOST_TEST(!r.ctrl.stance[u]);  // never loaded onto nothing
  BOOST_TEST(r.ctrl.qd_swing_ref.norm() == 0.0);
  BOOST_TEST(!r.walk.walk(1.0));  // latched until reset
  BOOST_TEST(r.walk.no_ground());
  r.walk.reset(r.robot.input(r.t));
  BOOST_TEST(!r.walk.no_ground());
}

namespace {
// A no-ground search with a search limit the leg can never reach: what ends it, and the last held reference.
struct LongSearch {
  gait::SearchStop stop = gait::SearchStop::kNone;
  double held_sigma_min = 0.0;  ///< σ_min(J_foot) of the reference the leg holds
  double next_sigma_min = 0.0;  ///< of the next search reference (−1 where the IK cannot reach it)
  double depth_m = 0.0;         ///< how far along −n the held reference is
};
LongSearch long_search(double sigma_min_stop_m) {
  gait::GaitConfig gc;
  gc.search_limit_m = 1.0;
  gc.sigma_min_stop_m = sigma_min_stop_m;
  Rig r(gc);
  r.robot.no_ground = true;
  r.walk.walk(10.0);
  LongSearch out;
  BOOST_REQUIRE(r.run_until(12.0, [&] { return r.walk.phase() == Phase::kSwing; }));
  const int leg = r.walk.swing_leg();
  const Vec3 target = r.walk.swing_target_W();
  BOOST_REQUIRE(r.run_until(40.0, [&] { return r.walk.no_ground(); }));
  out.stop = r.walk.search_stop();
  const Vec3 held = r.walk.swing_foot_reference_W();
  out.depth_m = target.z() - held.z();
  Vec3 q_leg = r.ctrl.q_swing_ref.segment<3>(3 * leg);
  out.held_sigma_min = r.m.jacobian_sigma_min(static_cast<Leg>(leg), q_leg);
  const Vec3 next = held - gc.search_speed_m_s * kDt * Vec3::UnitZ();
  const auto st = r.m.inverse_kinematics(static_cast<Leg>(leg), next - r.robot.base_W(), q_leg);
  out.next_sigma_min = st == model::HyqModel::IkStatus::kOk ? r.m.jacobian_sigma_min(static_cast<Leg>(leg), q_leg) : -1.0;
  return out;
}
}  // namespace

// Sec. 3.3 / SW-GAIT-010: the singularity guard ends a search that would straighten the knee: the held reference
// is at or above the threshold, the next one below it although reachable. HyQ's knee position limit keeps σ_min(J_foot)
// ≈ 0.054 m/rad at full reach, so the default guard (0.03) is a second line behind the IK's joint limits: a search
// that is not limited ends at the reach (asserted), and a guard set above 0.054 ends it earlier (asserted).
BOOST_AUTO_TEST_CASE(a_long_search_ends_at_the_sigma_min_guard) {
  const gait::GaitConfig defaults;
  const LongSearch reach = long_search(defaults.sigma_min_stop_m);
  BOOST_TEST_MESSAGE("guard " << defaults.sigma_min_stop_m << ": " << gait::search_stop_name(reach.stop)
                              << " at depth " << reach.depth_m << " m, sigma_min held " << reach.held_sigma_min);
  BOOST_TEST((reach.stop == gait::SearchStop::kWorkspace), gait::search_stop_name(reach.stop));
  BOOST_TEST(reach.next_sigma_min < 0.0);                            // the IK refused the next reference
  BOOST_TEST(reach.held_sigma_min > defaults.sigma_min_stop_m);      // before the guard would have fired
  BOOST_TEST(reach.depth_m > defaults.search_limit_m);               // the default limit ends searches earlier
  constexpr double kGuard = 0.08;  // above the knee limit's σ_min
  const LongSearch g = long_search(kGuard);
  BOOST_TEST_MESSAGE("guard " << kGuard << ": " << gait::search_stop_name(g.stop) << " at depth " << g.depth_m
                              << " m, sigma_min held " << g.held_sigma_min << ", next " << g.next_sigma_min);
  BOOST_TEST((g.stop == gait::SearchStop::kSigmaMin), gait::search_stop_name(g.stop));
  BOOST_TEST(g.held_sigma_min >= kGuard);
  BOOST_TEST(g.next_sigma_min >= 0.0);  // reachable: the guard, not the reach, stopped it
  BOOST_TEST(g.next_sigma_min < kGuard);
  BOOST_TEST(g.depth_m < reach.depth_m);
}

// A halt is left with resume() only once the robot stands; the sequence then goes on with the next leg.
BOOST_AUTO_TEST_CASE(resume_continues_the_sequence_after_a_halt) {
  Rig r;
  BOOST_TEST(!r.walk.resume());  // not halted
  r.walk.walk(10.0);
  BOOST_REQUIRE(r.run_until(12.0, [&] { return r.walk.phase() == Phase::kSwing; }));
  const int first = r.walk.swing_leg();
  r.walk.halt();
  BOOST_TEST(!r.walk.resume());  // still swinging
  BOOST_TEST(r.walk.halted());
  BOOST_REQUIRE(r.run_until(6.0, [&] { return r.walk.phase() == Phase::kStand; }));
  BOOST_TEST(r.walk.resume());
  BOOST_TEST(!r.walk.halted());
  BOOST_TEST(r.walk.walk(1.0));
  BOOST_REQUIRE(r.run_until(12.0, [&] { return r.walk.swing_leg() >= 0; }));
  BOOST_TEST(first == static_cast<int>(gait::GaitConfig{}.gait_sequence[0]));
  BOOST_TEST(r.walk.swing_leg() == static_cast<int>(gait::GaitConfig{}.gait_sequence[1]));
}

BOOST_AUTO_TEST_CASE(halt_finishes_the_step_then_stands) {
  // During a swing: touchdown, load, stand.
  {
    Rig r;
    r.walk.walk(10.0);
    BOOST_REQUIRE(r.run_until(12.0, [&] { return r.walk.phase() == Phase::kSwing; }));
    r.walk.halt();
    BOOST_TEST(!r.walk.walk(1.0));
    BOOST_REQUIRE(r.run_until(6.0, [&] { return r.walk.phase() == Phase::kStand; }));
    BOOST_TEST(r.walk.counters().steps == 1u);
    BOOST_TEST(!r.walk.walking());
    for (bool s : r.ctrl.stance) BOOST_TEST(s);
    r.run(8.0);
    BOOST_TEST((r.walk.phase() == Phase::kStand));
    // Stand: the CoM comes to rest over the four feet's centroid.
    Eigen::Vector2d c = Eigen::Vector2d::Zero();
    for (const Vec3& f : r.robot.feet_W()) c += f.head<2>() / 4.0;
    BOOST_TEST((r.ctrl.desired.com_W.head<2>() - c).norm() < 1e-9);
    BOOST_TEST(r.ctrl.desired.com_vel_W.norm() < 1e-9);
  }
  // During an unload: the leg is loaded again without a swing.
  {
    Rig r;
    r.walk.walk(10.0);
    BOOST_REQUIRE(r.run_until(12.0, [&] { return r.walk.phase() == Phase::kUnload; }));
    r.run(1.0);
    const std::size_t u = static_cast<std::size_t>(r.walk.swing_leg());
    const double f_now = r.ctrl.f_max_N[u];
    r.walk.halt();
    r.tick();
    BOOST_TEST((r.walk.phase() == Phase::kLoad));
    BOOST_TEST(std::abs(r.ctrl.f_max_N[u] - f_now) < 1.0);  // continuous bound
    BOOST_REQUIRE(r.run_until(4.0, [&] { return r.walk.phase() == Phase::kStand; }));
    BOOST_TEST(r.walk.counters().steps == 0u);
    BOOST_TEST(r.ctrl.stance[u]);
  }
  // During a move-CoM: stand at once, the reference comes to rest smoothly.
  {
    Rig r;
    r.walk.walk(10.0);
    r.run(2.0);
    const Vec3 v = r.ctrl.desired.com_vel_W;
    BOOST_TEST(v.norm() > 1e-3);
    r.walk.halt();
    r.tick();
    BOOST_TEST((r.walk.phase() == Phase::kStand));
    BOOST_TEST((r.ctrl.desired.com_vel_W - v).norm() < 1e-3);  // no velocity jump
  }
}

BOOST_AUTO_TEST_CASE(walk_distance_and_arguments) {
  Rig r;
  BOOST_TEST(!r.walk.walk(-0.1));
  BOOST_TEST(!r.walk.walk(std::nan("")));
  BOOST_TEST(!r.walk.walk(INFINITY));
  BOOST_TEST(!r.walk.walking());
  BOOST_TEST(r.walk.walk(0.1));
  BOOST_TEST(r.walk.walk(0.05));  // extends
  BOOST_TEST(std::abs(r.walk.distance_target_m() - 0.15) < 1e-15);
  BOOST_REQUIRE(r.run_until(400.0, [&] { return !r.walk.walking(); }));
  // The walk stopped at the end of the step in which the estimated distance was reached.
  BOOST_TEST(r.walk.distance_travelled_m() >= 0.15);
  BOOST_TEST((r.walk.phase() == Phase::kStand));
  const auto steps = r.walk.counters().steps;
  BOOST_TEST(steps >= 1u);
  r.run(20.0);
  BOOST_TEST(r.walk.counters().steps == steps);
  // A walk of 0 does nothing.
  BOOST_TEST(r.walk.walk(0.0));
  r.run(1.0);
  BOOST_TEST(!r.walk.walking());
  BOOST_TEST(r.walk.counters().steps == steps);
  BOOST_TEST(std::string(gait::phase_name(Phase::kSwing)) == "swing");
}

// Sec. 3.2: the ramps make lift-off and touchdown continuous in the joint torques. The controller is a pure
// function of its input, run here on the fake robot's kinematic state.
BOOST_AUTO_TEST_CASE(no_torque_jump_across_liftoff_and_touchdown) {
  gait::GaitConfig gc;
  Rig r(gc);
  r.walk.walk(10.0);
  double max_step_liftoff = 0.0, max_step_touchdown = 0.0, max_step_other = 0.0;
  bool slew = false;
  model::JointVector prev = model::JointVector::Zero();
  bool have_prev = false;
  Phase prev_phase = Phase::kStand;
  long since_liftoff = 100000, since_touchdown = 100000;
  int liftoffs = 0, touchdowns = 0;
  for (long k = 0; k < 24000; ++k) {
    r.tick();
    r.control_tick();
    BOOST_REQUIRE(r.out.status == control::TickStatus::kOk);
    if (prev_phase == Phase::kUnload && r.walk.phase() == Phase::kSwing) since_liftoff = 0, ++liftoffs;
    if (prev_phase == Phase::kSwing && r.walk.phase() == Phase::kLoad) since_touchdown = 0, ++touchdowns;
    prev_phase = r.walk.phase();
    if (have_prev) {
      const double step = (r.out.tau - prev).cwiseAbs().maxCoeff();
      if (since_liftoff < 50)
        max_step_liftoff = std::max(max_step_liftoff, step);
      else if (since_touchdown < 50) {
        max_step_touchdown = std::max(max_step_touchdown, step);
      } else {
        max_step_other = std::max(max_step_other, step);
      }
    }
    slew = slew || r.out.slew_limited;
    prev = r.out.tau;
    have_prev = true;
    ++since_liftoff;
    ++since_touchdown;
  }
  BOOST_TEST_MESSAGE("largest torque step: lift-off " << max_step_liftoff << " N m, touchdown " << max_step_touchdown
                                                      << " N m, elsewhere " << max_step_other << " N m");
  BOOST_TEST(liftoffs >= 1);
  BOOST_TEST(touchdowns >= 1);
  // Bounds well below the controller's slew limit (20 N m per tick), which must never engage.
  BOOST_TEST(max_step_liftoff < 1.0);
  BOOST_TEST(max_step_touchdown < 3.0);
  BOOST_TEST(max_step_other < 3.0);
  BOOST_TEST(!slew);
}

// Real time: a whole step (region LPs, QP checks, spline and IK) allocates nothing.
BOOST_AUTO_TEST_CASE(update_allocates_nothing) {
  Rig r;
  r.walk.walk(10.0);
  r.tick();  // first tick outside (Boost may allocate for its own bookkeeping)
  steepwalk::testing::AllocationGuard guard;
  for (int k = 0; k < 12000; ++k) {
    const gait::GaitInput in = r.robot.input(r.t);
    r.walk.update(in, r.ctrl);
    r.walk.plan_ahead(in);
    r.robot.apply(r.walk, r.ctrl);
    r.t += kDt;
  }
  const auto counts = guard.stop();
  BOOST_TEST(counts.total() == 0u);
  BOOST_TEST(r.walk.counters().steps >= 1u);
}

// Sec. 3.4, eq. 12 at the CoM: during load the desired CoM height is splined to h_d above the feet's mean centre
// height (the controller's stance references then lengthen or shorten the legs).
BOOST_AUTO_TEST_CASE(height_correction_during_load) {
  Rig r;
  const double z0 = r.robot.input(0.0).com_W.z();
  r.walk.walk(10.0);
  BOOST_REQUIRE(r.run_until(12.0, [&] { return r.walk.phase() == Phase::kLoad; }));
  const double t0 = r.t - kDt;
  const double z_start = r.ctrl.desired.com_W.z();
  BOOST_TEST(std::abs(z_start - z0) < 1e-9);  // continuous at the start of the load
  double z_feet = 0.0;
  for (const Vec3& f : r.robot.feet_W()) z_feet += f.z() / 4.0;
  const double z_goal = z_feet + r.gc.height_m;
  BOOST_REQUIRE(std::abs(z_goal - z0) > 0.01);  // the stand pose is not at h_d, so there is something to correct
  while (r.walk.phase() == Phase::kLoad) {
    const double tau = (r.t - kDt - t0) / r.gc.t_load_s;
    const double s = 10 * std::pow(tau, 3) - 15 * std::pow(tau, 4) + 6 * std::pow(tau, 5);
    BOOST_TEST(std::abs(r.ctrl.desired.com_W.z() - (z_start + (z_goal - z_start) * s)) < 1e-6);
    r.tick();
  }
  BOOST_TEST(std::abs(r.ctrl.desired.com_W.z() - z_goal) < 1e-9);
  // Disabled: the height stays.
  gait::GaitConfig gc;
  gc.height_correction = false;
  Rig q(gc);
  q.walk.walk(10.0);
  BOOST_REQUIRE(q.run_until(20.0, [&] { return q.walk.phase() == Phase::kMoveCom && q.walk.counters().steps == 1u; }));
  BOOST_TEST(std::abs(q.ctrl.desired.com_W.z() - z0) < 1e-9);
}

// An unusable estimate advances nothing: the outputs of the last good tick are repeated.
BOOST_AUTO_TEST_CASE(non_finite_input_holds_the_outputs) {
  Rig r;
  r.walk.walk(10.0);
  r.run(1.0);
  const control::ControlInput before = r.ctrl;
  const Phase phase = r.walk.phase();
  for (int field = 0; field < 5; ++field) {
    gait::GaitInput in = r.robot.input(r.t + 5.0);
    if (field == 0) in.time_s = std::nan("");
    if (field == 1) in.com_W.x() = INFINITY;
    if (field == 2) in.q[4] = std::nan("");
    if (field == 3) in.foot_pos_W[2].z() = std::nan("");
    if (field == 4) in.mu = 0.0;
    r.walk.update(in, r.ctrl);
    BOOST_TEST((r.ctrl.desired.com_W - before.desired.com_W).norm() == 0.0);
    BOOST_TEST((r.ctrl.desired.com_vel_W - before.desired.com_vel_W).norm() == 0.0);
    BOOST_TEST((r.ctrl.stance == before.stance));
    BOOST_TEST((r.ctrl.f_max_N == before.f_max_N));
    BOOST_TEST(r.ctrl.q_swing_ref.allFinite());
    BOOST_TEST((r.walk.phase() == phase));
  }
  BOOST_TEST(r.walk.counters().invalid_inputs == 5u);
  // A fresh walk ignores an unusable reset and leaves the caller's input alone until a usable one arrives.
  const model::HyqModel m;
  const control::ControllerConfig cc;
  const gait::GaitConfig gc;
  gait::StaticWalk w(cc, gc, m);
  gait::GaitInput bad = r.robot.input(0.0);
  bad.base_pos_W.y() = std::nan("");
  control::ControlInput c;
  c.desired.com_W = Vec3(1.0, 2.0, 3.0);
  w.reset(bad);
  w.update(bad, c);
  BOOST_TEST((c.desired.com_W - Vec3(1.0, 2.0, 3.0)).norm() == 0.0);
  BOOST_TEST(w.counters().invalid_inputs == 2u);
  w.update(r.robot.input(0.0), c);  // first usable input: stand where the robot is
  BOOST_TEST((c.desired.com_W - r.robot.input(0.0).com_W).norm() < 1e-12);
}

// Height on a slope (docs/gait.md): h_d measured at the CoM along gravity would stretch the hind legs of a robot
// walking 15° uphill with its base level to the end of their reach; reach_limited_height lowers the CoM until every
// stance foot, moved reach_margin_m further from and closer to its hip, is still reachable within the joint limits.
BOOST_AUTO_TEST_CASE(height_keeps_every_stance_leg_a_reach_margin_on_a_slope) {
  Rig r;
  const auto margin_ok = [&](const gait::GaitInput& in, const Vec3& com_W, double margin) {
    const Vec3 off_B = in.com_W - in.base_pos_W;  // base level, yaw 0: R = I
    for (Leg l : model::kAllLegs) {
      const Vec3 foot_B = in.foot_pos_W[static_cast<std::size_t>(l)] - com_W + off_B;
      const Vec3 u = (foot_B - r.m.hip_position(l)).normalized();
      for (double s : {1.0, -1.0}) {
        Vec3 q = model::leg_joints(in.q, l);
        if (r.m.inverse_kinematics(l, foot_B + s * margin * u, q) != model::HyqModel::IkStatus::kOk) return false;
      }
    }
    return true;
  };
  // Flat ground: h_d is reachable with the margin, so eq. 12's height stays.
  gait::GaitInput flat = r.robot.input(0.0);
  double z_feet = 0.0;
  for (const Vec3& f : flat.foot_pos_W) z_feet += f.z() / 4.0;
  const double z_flat = r.walk.reach_limited_height(flat, flat.com_W.head<2>(), z_feet + r.gc.height_m, -1);
  BOOST_TEST(z_flat == z_feet + r.gc.height_m);
  BOOST_TEST(r.walk.counters().height_limits == 0u);

  // 15° uphill along +x: every foot on the plane z = x tan 15° (the base stays level above the origin).
  gait::GaitInput slope = flat;
  const double k = std::tan(15.0 * std::numbers::pi / 180.0);
  z_feet = 0.0;
  for (Vec3& f : slope.foot_pos_W) {
    f.z() += k * f.x();
    z_feet += f.z() / 4.0;
  }
  const double z_hd = z_feet + r.gc.height_m;
  const Vec3 hd_com(slope.com_W.x(), slope.com_W.y(), z_hd);
  BOOST_TEST(!margin_ok(slope, hd_com, r.gc.reach_margin_m));  // the bug: h_d leaves the hind legs no margin
  const double z = r.walk.reach_limited_height(slope, slope.com_W.head<2>(), z_hd, -1);
  BOOST_TEST(z < z_hd - 0.01);
  BOOST_TEST(z > z_hd - 0.25);
  const Vec3 com(slope.com_W.x(), slope.com_W.y(), z);
  BOOST_TEST(margin_ok(slope, com, r.gc.reach_margin_m));
  BOOST_TEST(!margin_ok(slope, com + Vec3(0, 0, 0.005), r.gc.reach_margin_m));  // the highest 5 mm step that keeps it
  BOOST_TEST(r.walk.counters().height_limits == 1u);
  BOOST_TEST(r.walk.counters().reach_failures == 0u);

  // Margin 0 is off: the wanted height is returned as it is.
  gait::GaitConfig off;
  off.reach_margin_m = 0.0;
  Rig q(off);
  BOOST_TEST(q.walk.reach_limited_height(slope, slope.com_W.head<2>(), z_hd, -1) == z_hd);
  gait::GaitConfig bad;
  bad.reach_margin_m = 0.3;
  BOOST_CHECK_THROW(bad.validate(), std::invalid_argument);
}

// Sec. 3.3 on a slope rising along the walk (docs/gait.md, "Height on a slope"): stepL = stepLoff forward of the hip,
// measured from the point of the foot's plane right below the hip, so the foothold lands stepLoff·cos θ ahead of
// the hip horizontally, on the plane, at the lift-off's lateral coordinate.
BOOST_AUTO_TEST_CASE(swing_target_is_step_length_from_below_the_hip_on_a_slope) {
  Rig r;
  const double theta = 15.0 * std::numbers::pi / 180.0;
  const double k = std::tan(theta);
  const Vec3 n(-std::sin(theta), 0.0, std::cos(theta));  // the plane z = x tan θ, rising towards +x
  const auto on_slope = [&](double t) {
    gait::GaitInput in = r.robot.input(t);
    for (std::size_t i = 0; i < 4; ++i) {
      in.foot_pos_W[i].z() += k * in.foot_pos_W[i].x();
      in.normal_W[i] = n;
    }
    return in;
  };
  r.walk.walk(10.0);
  gait::GaitInput lift{};
  for (int tick = 0; tick < 20000 && r.walk.phase() != Phase::kSwing; ++tick) {
    lift = on_slope(r.t);
    r.walk.update(lift, r.ctrl);
    r.robot.apply(r.walk, r.ctrl);
    r.t += kDt;
  }
  BOOST_REQUIRE(r.walk.phase() == Phase::kSwing);
  const int leg = r.walk.swing_leg();
  BOOST_REQUIRE(leg >= 0);
  const Vec3 p0 = lift.foot_pos_W[static_cast<std::size_t>(leg)];
  const Vec3 hip = lift.base_pos_W + lift.R_WB * r.m.hip_position(static_cast<Leg>(leg));
  const Vec3 p1 = r.walk.swing_target_W();
  BOOST_TEST(std::abs(p1.x() - (hip.x() + r.gc.step_length_offset_m * std::cos(theta))) < 1e-9);
  BOOST_TEST(std::abs(p1.y() - p0.y()) < 1e-9);
  BOOST_TEST(std::abs((p1 - p0).dot(n)) < 1e-9);  // on the foot's plane
  // The hip's own coordinate along the tilted direction would put it h·sin θ further forward.
  const Vec3 fwd(std::cos(theta), 0.0, std::sin(theta));
  const Vec3 hip_reading = p0 + ((hip - p0).dot(fwd) + r.gc.step_length_offset_m) * fwd;
  BOOST_TEST(hip_reading.x() - p1.x() > 0.1);
}

// ---------------------------------------------------------------------------------------------------------------
// SW-GAIT-022: planning in bounded slices. The support region one LP per call gives the region of one call, bit for
// bit; a plan in slices is the plan in one call; a walk starts each step with the plan it made while standing or
// loading; a plan whose inputs moved is not used; a load's height search that needs more than its first tick ends
// its spline when the load ends.

BOOST_AUTO_TEST_CASE(region_projection_one_lp_per_step_is_the_whole_projection) {
  Rig r;
  const gait::GaitInput in = r.robot.input(0.0);
  std::array<gait::RegionContact, 3> contacts{};
  int c = 0;
  for (int leg = 1; leg < 4; ++leg) {
    gait::RegionContact& k = contacts[static_cast<std::size_t>(c++)];
    k.p_W = in.foot_pos_W[static_cast<std::size_t>(leg)] - r.m.foot_radius() * Vec3::UnitZ();
    k.mu = 0.5;
    k.f_max_N = 1500.0;
  }
  gait::RegionSettings rs;
  rs.area_tolerance_m2 = r.gc.region_area_tolerance_m2;
  gait::SupportRegion whole;
  BOOST_REQUIRE(gait::compute_support_region(contacts, r.m.total_mass(), rs, whole));
  gait::RegionProjection p;
  p.begin(contacts, r.m.total_mass(), rs);
  BOOST_TEST(p.region().lp_solves == 0);
  int calls = 0;
  for (int last = 0; p.step(); ++calls) {
    BOOST_TEST(p.region().lp_solves - last <= 1);  // at most one LP per call
    last = p.region().lp_solves;
  }
  BOOST_TEST(p.done());
  BOOST_TEST(calls >= 3);
  const gait::SupportRegion& sliced = p.region();
  BOOST_TEST(sliced.lp_solves == whole.lp_solves);
  BOOST_REQUIRE(sliced.num_vertices == whole.num_vertices);
  for (int i = 0; i < whole.num_vertices; ++i)
    BOOST_TEST((sliced.vertex[static_cast<std::size_t>(i)] == whole.vertex[static_cast<std::size_t>(i)]));
  BOOST_TEST(sliced.inner_area_m2 == whole.inner_area_m2);
  BOOST_TEST(sliced.outer_area_m2 == whole.outer_area_m2);
}

BOOST_AUTO_TEST_CASE(step_plan_in_slices_is_the_plan_in_one_call) {
  Rig r;
  const gait::GaitInput in = r.robot.input(0.0);
  gait::StepPlanner whole(r.cc, r.gc, r.m);
  gait::StepPlanner sliced(r.cc, r.gc, r.m);
  const double z = in.com_W.z();
  whole.begin(in, Leg::kRH, z, Vec3::UnitX(), Eigen::Matrix3d::Identity());
  whole.finish();
  sliced.begin(in, Leg::kRH, z, Vec3::UnitX(), Eigen::Matrix3d::Identity());
  int units = 0;
  while (sliced.step()) {
    ++units;
    BOOST_REQUIRE(units < 200);
  }
  BOOST_TEST(whole.done());
  BOOST_TEST(sliced.done());
  const gait::StepPlan& a = whole.plan();
  const gait::StepPlan& b = sliced.plan();
  BOOST_TEST((a.com_target_W == b.com_target_W));
  BOOST_TEST(a.height == b.height);
  BOOST_TEST(a.target_checks == b.target_checks);
  BOOST_TEST(a.region.num_vertices == b.region.num_vertices);
  // A unit per LP and per check (and one per 4 heights): a plan spans many ticks.
  BOOST_TEST(b.units == units + 1);
  BOOST_TEST(b.units >= b.region.lp_solves + static_cast<int>(b.target_checks) + 1);
  // It is the plan of StaticWalk's own (synchronous) entry points.
  const Vec3 target = r.walk.plan_com_target(in, Leg::kRH);
  BOOST_TEST((target == a.com_target_W));
  BOOST_TEST(r.walk.reach_limited_height(in, target.head<2>(), z, -1) == a.height);
  BOOST_TEST(sliced.matches(in, Leg::kRH, z, Vec3::UnitX()));
  BOOST_TEST(!sliced.matches(in, Leg::kLF, z, Vec3::UnitX()));
  BOOST_TEST(!sliced.matches(in, Leg::kRH, z + 1e-3, Vec3::UnitX()));
  gait::GaitInput moved = in;
  moved.foot_pos_W[0].x() += 0.008;  // LF, a stance foot of the RH step: within the 1 cm of sensor noise
  BOOST_TEST(sliced.matches(moved, Leg::kRH, z, Vec3::UnitX()));
  moved.foot_pos_W[0].x() += 0.004;  // 12 mm: moved
  BOOST_TEST(!sliced.matches(moved, Leg::kRH, z, Vec3::UnitX()));
  moved = in;
  moved.foot_pos_W[3].x() += 0.05;  // RH itself: not part of the plan
  BOOST_TEST(sliced.matches(moved, Leg::kRH, z, Vec3::UnitX()));
}

BOOST_AUTO_TEST_CASE(walk_starts_every_step_with_the_plan_made_ahead) {
  Rig r;
  r.run(0.5);  // standing: the first step is planned while the robot stands
  r.walk.walk(10.0);
  int starts = 0;
  while (r.walk.counters().steps < 5 && r.t < 80.0) {
    const gait::GaitInput in = r.robot.input(r.t);
    const Phase before = r.walk.phase();
    r.walk.update(in, r.ctrl);
    r.walk.plan_ahead(in);
    r.robot.apply(r.walk, r.ctrl);
    r.t += kDt;
    if (r.walk.phase() == Phase::kMoveCom && before != Phase::kMoveCom) {
      ++starts;
      // The target is the one a plan made in this very tick would give (from the CoM height of this tick: where the
      // move-CoM spline starts).
      gait::StepPlanner fresh(r.cc, r.gc, r.m);
      fresh.begin(in, static_cast<Leg>(r.walk.swing_leg()), r.ctrl.desired.com_W.z(), r.walk.walk_direction_W(),
                  Eigen::Matrix3d::Identity());
      fresh.finish();
      BOOST_TEST((fresh.plan().com_target_W.head<2>() == r.walk.com_target_W().head<2>()));
      BOOST_TEST(fresh.plan().height == r.walk.com_target_W().z());
    }
  }
  BOOST_TEST(r.walk.counters().steps == 5u);
  BOOST_TEST(starts == 6);  // the sixth step has begun
  BOOST_TEST(r.walk.counters().plans_ahead == 6u);
  BOOST_TEST(r.walk.counters().synchronous_plans == 0u);
}

BOOST_AUTO_TEST_CASE(a_plan_whose_feet_moved_is_made_again_in_the_tick) {
  Rig r;
  r.run(0.5);  // the plan ahead is done
  gait::GaitInput in = r.robot.input(r.t);
  in.foot_pos_W[0].x() += 0.015;  // LF estimated 15 mm further (a stance foot of the first step, RH)
  r.walk.walk(10.0);
  r.walk.update(in, r.ctrl);
  BOOST_REQUIRE(r.walk.phase() == Phase::kMoveCom);
  BOOST_TEST(r.walk.counters().synchronous_plans == 1u);
  BOOST_TEST(r.walk.counters().plans_ahead == 0u);
  gait::StepPlanner fresh(r.cc, r.gc, r.m);
  fresh.begin(in, Leg::kRH, in.com_W.z(), Vec3::UnitX(), Eigen::Matrix3d::Identity());
  fresh.finish();
  BOOST_TEST((fresh.plan().com_target_W.head<2>() == r.walk.com_target_W().head<2>()));
}

BOOST_AUTO_TEST_CASE(height_search_in_slices_and_a_deferred_load_height) {
  Rig r;
  const double k = std::tan(15.0 * std::numbers::pi / 180.0);
  gait::GaitInput slope = r.robot.input(0.0);
  double z_feet = 0.0;
  for (Vec3& f : slope.foot_pos_W) {
    f.z() += k * f.x();
    z_feet += f.z() / 4.0;
  }
  const double z_hd = z_feet + r.gc.height_m;
  const double whole = r.walk.reach_limited_height(slope, slope.com_W.head<2>(), z_hd, -1);
  gait::HeightSearch s;
  s.begin(r.m, slope, Eigen::Matrix3d::Identity(), slope.com_W.head<2>(), z_hd, -1, r.gc.reach_margin_m);
  int calls = 0;
  while (!s.advance(1)) ++calls;
  BOOST_TEST(s.height() == whole);
  BOOST_TEST((s.outcome() == gait::HeightSearch::Outcome::kLowered));
  BOOST_TEST(s.heights_tried() == static_cast<int>(std::lround((z_hd - whole) / gait::HeightSearch::kStep_m)) + 1);
  BOOST_TEST(calls + 1 == s.heights_tried());

  // A walk whose load height needs more than one tick's 4 heights: the spline starts when the search ends and still
  // comes to rest at the found height when the load ends (t_load after its start).
  gait::GaitConfig gc;
  gc.height_m = 0.6 + 0.1;  // h_d beyond the fake robot's reach with the margin: lowered by ≥ 5 steps
  Rig q(gc);
  q.walk.walk(10.0);
  BOOST_REQUIRE(q.run_until(20.0, [&] { return q.walk.phase() == Phase::kLoad; }));
  const double t_load = q.t - kDt;
  const double z_start = q.ctrl.desired.com_W.z();
  const Eigen::Vector2d xy_start = q.ctrl.desired.com_W.head<2>();
  const gait::GaitInput at_touchdown = q.robot.input(t_load);
  BOOST_TEST(q.walk.counters().deferred_heights == 1u);
  double z_prev = z_start;
  double max_jump = 0.0;
  while (q.walk.phase() == Phase::kLoad) {
    q.tick();
    max_jump = std::max(max_jump, std::abs(q.ctrl.desired.com_W.z() - z_prev));
    z_prev = q.ctrl.desired.com_W.z();
  }
  BOOST_TEST(std::abs(q.t - kDt - t_load - gc.t_load_s) < 1.5 * kDt);  // the load lasts t_load
  BOOST_TEST(q.walk.counters().height_limits >= 1u);
  BOOST_TEST(max_jump < 1e-3);  // continuous (≤ 1 mm per tick)
  // The next move-CoM starts where the load's spline came to rest: at the height the whole search gives, at rest.
  double z_feet_td = 0.0;
  for (const Vec3& f : at_touchdown.foot_pos_W) z_feet_td += f.z() / 4.0;
  const double z_found = q.walk.reach_limited_height(at_touchdown, xy_start, z_feet_td + gc.height_m, -1);
  BOOST_REQUIRE(z_found < z_feet_td + gc.height_m - 4 * gait::HeightSearch::kStep_m);  // really more than 4 heights
  BOOST_TEST(std::abs(q.ctrl.desired.com_W.z() - z_found) < 1e-9);
  BOOST_TEST(std::abs(q.ctrl.desired.com_vel_W.z()) < 1e-9);
}
