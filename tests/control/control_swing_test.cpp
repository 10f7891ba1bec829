// The swing-leg law (swing_leg.hpp) and the bumpless stance entry (config.hpp, stance_entry_blend_s):
//  - the leg's joint-space inertia against the simulator's independent CRBA;
//  - the two swing laws' formulas, through the controller;
//  - the root cause of the swing-knee oscillation (the groove50 acceptance seeds 5, 8, 9): a linear analysis of one leg
//    (M(q) at the swing pose, first-order torque lag, sensor delay, 1 kHz sampling) in which the paper's K_sw, D_sw
//    diverge for the lags a real robot carries and the inertia-scaled law converges for all of them;
//  - a leg that touches down starts with zero PD error and ends on the Sec. 3.1 reference;
//  - no allocation.
#define BOOST_TEST_MODULE control_swing
#define BOOST_TEST_DYN_LINK
#include <boost/test/unit_test.hpp>

#include "alloc_guard.hpp"
#include "hyq.hpp"

#include <steepwalk/control/swing_leg.hpp>
#include <steepwalk/control/whole_body_controller.hpp>
#include <steepwalk/sim/dynamics.hpp>

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <deque>
#include <random>
#include <string>

using namespace steepwalk::control;
using steepwalk::model::HyqModel;
using steepwalk::model::Leg;

namespace {

Vec3 leg_q(const steepwalk::model::JointVector& q, Leg leg) { return steepwalk::model::leg_joints(q, leg); }

// Linear closed loop of one swing leg held at q0: M ë = τ_applied (gravity and feed-forward cancel exactly, so
// the error dynamics are those of the feedback alone); τ_applied follows τ_cmd through the first-order lag T
// (exact per 0.5 ms substep, as in the simulator); the controller runs at 1 kHz on readings delay_ticks old.
// Returns the largest |ė| over the last second of a 3 s response to a 0.05 rad error on every joint, and the
// final |e|.
struct Response {
  double late_speed = 0.0;   // rad/s, max over t ∈ [2, 3] s
  double final_error = 0.0;  // rad
};
Response simulate_leg(const ControllerConfig& cfg, const Mat3& M, double lag_s, int delay_ticks) {
  const Mat3 Minv = M.inverse();
  Vec3 e = Vec3::Constant(0.05);
  Vec3 ed = Vec3::Zero();
  Vec3 tau = Vec3::Zero();
  std::deque<std::pair<Vec3, Vec3>> readings(static_cast<std::size_t>(delay_ticks) + 1, {e, ed});
  const double h = 0.5e-3;
  const double alpha = lag_s > 0.0 ? 1.0 - std::exp(-h / lag_s) : 1.0;
  Response r;
  for (int tick = 0; tick < 3000; ++tick) {
    readings.emplace_back(e, ed);
    readings.pop_front();
    const auto& [em, edm] = readings.front();
    Vec3 cmd;
    if (cfg.swing_gains == SwingGains::kJointPd) {
      cmd = -(cfg.k_swing * em + cfg.d_swing * edm);
    } else {
      const double w = cfg.swing_bandwidth_rad_s;
      cmd = -(M * (w * w * em + 2.0 * cfg.swing_damping_ratio * w * edm));
    }
    for (int k = 0; k < 2; ++k) {
      tau += alpha * (cmd - tau);
      ed += h * (Minv * tau);  // semi-implicit Euler, as the simulator's contact step
      e += h * ed;
    }
    if (!e.allFinite() || e.norm() > 1e3) return {1e9, 1e9};
    if (tick >= 2000) r.late_speed = std::max(r.late_speed, ed.cwiseAbs().maxCoeff());
  }
  r.final_error = e.cwiseAbs().maxCoeff();
  return r;
}

}  // namespace

// M(q) of one leg equals the leg block of the simulator's CRBA (an independent implementation, spatial algebra)
// at random poses within the joint limits, for all four legs.
BOOST_AUTO_TEST_CASE(leg_mass_matrix_matches_the_simulator) {
  const HyqModel model;
  const steepwalk::sim::MultibodyTree tree = steepwalk::sim::MultibodyTree::from_hyq(model);
  steepwalk::sim::Dynamics dyn(tree);
  steepwalk::sim::State s = steepwalk::sim::State::zero(tree);
  steepwalk::sim::GenMatrix Mfull;
  std::mt19937 rng(20261214);
  double worst = 0.0;
  for (int trial = 0; trial < 50; ++trial) {
    for (Leg leg : steepwalk::model::kAllLegs) {
      const Vec3 lo = model.joint_lower(leg);
      const Vec3 hi = model.joint_upper(leg);
      for (int j = 0; j < 3; ++j)
        s.q[steepwalk::model::joint_index(leg, j)] = std::uniform_real_distribution<double>(lo[j], hi[j])(rng);
    }
    dyn.crba(s, Mfull);
    for (Leg leg : steepwalk::model::kAllLegs) {
      const int j0 = steepwalk::model::joint_index(leg, 0);
      Vec3 q;
      for (int j = 0; j < 3; ++j) q[j] = s.q[j0 + j];
      const Mat3 M = leg_mass_matrix(model, leg, q);
      const Mat3 M_sim = Mfull.block<3, 3>(6 + j0, 6 + j0);
      worst = std::max(worst, (M - M_sim).cwiseAbs().maxCoeff() / M_sim.cwiseAbs().maxCoeff());
      BOOST_TEST(M.isApprox(M.transpose(), 1e-12));
    }
  }
  BOOST_TEST_MESSAGE("largest relative difference to the simulator's CRBA: " << worst);
  BOOST_TEST(worst < 1e-9);
  // The numbers of the diagnosis (docs/gait.md): the knee sees only the shin.
  const Mat3 M0 = leg_mass_matrix(model, Leg::kLF, leg_q(model.parameters().default_pose, Leg::kLF));
  BOOST_TEST_MESSAGE("M(default pose), LF:\n" << M0);
  BOOST_TEST(M0(2, 2) < 0.05);
  BOOST_TEST(M0(1, 1) > 3.0 * M0(2, 2));
}

// The controller applies the configured law on a swing leg; tau = tau_ff + tau_pd (slew and clamp off).
BOOST_AUTO_TEST_CASE(swing_laws_through_the_controller) {
  for (const SwingGains law : {SwingGains::kJointPd, SwingGains::kInertiaScaled}) {
    for (const bool ff : {false, true}) {
      ControllerConfig cfg;
      cfg.torque_slew_limit_Nm_per_s = std::numeric_limits<double>::infinity();
      cfg.swing_gains = law;
      cfg.swing_feedforward = ff;
      cfg.swing_bandwidth_rad_s = 30.0;
      cfg.swing_damping_ratio = 0.8;
      WholeBodyController wbc(cfg, steepwalk::test::hyq());
      ControlInput in = wbc.standing_input();
      in.stance = {true, true, true, false};  // RH swings
      const int rh = 9;
      in.q_swing_ref = in.q;
      in.q_swing_ref.segment<3>(rh) += Vec3(0.05, -0.1, 0.2);
      in.qd_swing_ref.segment<3>(rh) = Vec3(0.1, 0.0, -0.2);
      in.qdd_swing_ref.segment<3>(rh) = Vec3(2.0, -1.0, 3.0);
      in.qd.segment<3>(rh) = Vec3(-0.3, 0.2, 0.1);
      ControlOutput out;
      wbc.compute(in, out);
      const Vec3 q = in.q.segment<3>(rh);
      const Vec3 e = in.q_swing_ref.segment<3>(rh) - q;
      const Vec3 ed = in.qd_swing_ref.segment<3>(rh) - in.qd.segment<3>(rh);
      const Mat3 M = leg_mass_matrix(wbc.model(), Leg::kRH, q);
      const Vec3 g = wbc.model().leg_gravity_torques(Leg::kRH, q, Vec3(0, 0, -9.81));
      const Vec3 ff_expected = g + (ff ? Vec3(M * in.qdd_swing_ref.segment<3>(rh)) : Vec3::Zero());
      const Vec3 pd_expected =
          law == SwingGains::kJointPd ? Vec3(300.0 * e + 6.0 * ed) : Vec3(M * (900.0 * e + 2.0 * 0.8 * 30.0 * ed));
      BOOST_TEST((out.tau_ff.segment<3>(rh) - ff_expected).norm() < 1e-9);
      BOOST_TEST((out.tau_pd.segment<3>(rh) - pd_expected).norm() < 1e-9);
      BOOST_TEST((out.tau - (out.tau_ff + out.tau_pd)).norm() < 1e-12);
    }
  }
}

// Root cause and fix, as a linear analysis: at the swing pose the paper's K_sw = 300, D_sw = 6 on HyQ's light
// shin diverge under the truth perturbations' actuator lag (2–10 ms) with 2 ms sensor delay; the inertia-scaled
// law (default ω = 25 rad/s, ζ = 1) converges for every lag and delay of that range.
BOOST_AUTO_TEST_CASE(swing_loop_is_stable_under_actuator_lag) {
  const HyqModel model;
  const Mat3 M = leg_mass_matrix(model, Leg::kRH, leg_q(model.parameters().default_pose, Leg::kRH));
  ControllerConfig paper;
  paper.swing_gains = SwingGains::kJointPd;
  const ControllerConfig scaled;  // defaults
  BOOST_TEST((scaled.swing_gains == SwingGains::kInertiaScaled));
  // Without lag and delay both laws are stable.
  BOOST_TEST(simulate_leg(paper, M, 0.0, 0).final_error < 1e-4);
  BOOST_TEST(simulate_leg(scaled, M, 0.0, 0).final_error < 1e-4);
  // With the worst perturbation of the acceptance seeds the paper's gains are not.
  const Response bad = simulate_leg(paper, M, 0.010, 2);
  BOOST_TEST_MESSAGE("K_sw 300, D_sw 6, lag 10 ms, delay 2 ms: late |qd| " << bad.late_speed << " rad/s");
  BOOST_TEST(bad.late_speed > 20.0);  // the safety monitor's joint-speed range
  for (const double lag : {0.002, 0.005, 0.0078, 0.010, 0.012}) {
    for (int delay = 0; delay <= 3; ++delay) {
      const Response r = simulate_leg(scaled, M, lag, delay);
      BOOST_TEST_MESSAGE("inertia-scaled, lag " << lag * 1e3 << " ms, delay " << delay << " ms: final |e| "
                                                << r.final_error << " rad, late |qd| " << r.late_speed);
      BOOST_TEST(r.final_error < 1e-3);
      BOOST_TEST(r.late_speed < 0.01);
    }
  }
}

// Bumpless stance entry: a leg entering stance while the CoM is 2 cm off its desired position has (almost) no PD
// error on that tick; after stance_entry_blend_s it follows the plain Sec. 3.1 reference, the same as with the
// blend off.
BOOST_AUTO_TEST_CASE(stance_entry_starts_at_the_foot) {
  for (const double blend : {0.0, 0.5}) {
    ControllerConfig cfg;
    cfg.stance_entry_blend_s = blend;
    cfg.torque_slew_limit_Nm_per_s = std::numeric_limits<double>::infinity();
    WholeBodyController wbc(cfg, steepwalk::test::hyq());
    ControlInput in = wbc.standing_input();
    ControlOutput out;
    in.stance = {true, true, true, false};
    in.q_swing_ref = in.q;
    wbc.compute(in, out);  // RH in the air
    in.stance = {true, true, true, true};
    in.desired.com_W += Vec3(0.0, 0.0, -0.02);  // a CoM height error, as from a 5 % mass error
    wbc.compute(in, out);                       // RH touches down
    const double entry_error = (out.q_ref.segment<3>(9) - in.q.segment<3>(9)).norm();
    const double other_error = (out.q_ref.segment<3>(0) - in.q.segment<3>(0)).norm();
    BOOST_TEST_MESSAGE("blend " << blend << " s: |q_ref - q| at entry " << entry_error << ", LF " << other_error);
    BOOST_TEST(other_error > 0.01);  // the legs already in stance see the CoM error
    if (blend > 0.0) {
      BOOST_TEST(entry_error < 1e-9);
    } else {
      BOOST_TEST(entry_error > 0.01);
    }
    const ControlOutput at_entry = out;
    for (int k = 0; k < 600; ++k) wbc.compute(in, out);  // 0.6 s > blend
    // After the blend RH's reference is the plain one: its error matches LF's in size (same CoM error).
    BOOST_TEST((out.q_ref.segment<3>(9) - in.q.segment<3>(9)).norm() > 0.5 * other_error);
    if (blend > 0.0) BOOST_TEST((out.q_ref.segment<3>(9) - at_entry.q_ref.segment<3>(9)).norm() > 0.01);
  }
}

BOOST_AUTO_TEST_CASE(swing_law_allocates_nothing) {
  const HyqModel model;
  const ControllerConfig cfg;
  const Vec3 q = leg_q(model.parameters().default_pose, Leg::kLH);
  Vec3 sum = Vec3::Zero();
  steepwalk::testing::AllocationGuard guard;
  for (int k = 0; k < 100; ++k) {
    const SwingTorques t = swing_leg_torques(cfg, model, Leg::kLH, q, Vec3::Zero(), q + Vec3::Constant(1e-3 * k),
                                             Vec3::Zero(), Vec3::Zero(), Vec3(0, 0, -9.81));
    sum += t.tau_pd;
  }
  const auto counts = guard.stop();
  BOOST_TEST(counts.total() == 0u);
  BOOST_TEST(sum.allFinite());
}

// Configuration: bad values of the swing keys are rejected naming the key (their YAML spelling: tick_config).
BOOST_AUTO_TEST_CASE(swing_configuration_keys) {
  BOOST_TEST(std::string(swing_gains_name(SwingGains::kInertiaScaled)) == "inertia_scaled");
  BOOST_TEST(std::string(swing_gains_name(SwingGains::kJointPd)) == "joint_pd");
  using Set = void (*)(ControllerConfig&);
  for (const auto& [set, key] : std::vector<std::pair<Set, std::string>>{
           {[](ControllerConfig& c) { c.swing_gains = static_cast<SwingGains>(5); }, "swing_gains"},
           {[](ControllerConfig& c) { c.swing_bandwidth_rad_s = 0.0; }, "swing_bandwidth_rad_s"},
           {[](ControllerConfig& c) { c.swing_bandwidth_rad_s = 500.0; }, "swing_bandwidth_rad_s"},
           {[](ControllerConfig& c) { c.swing_damping_ratio = 0.01; }, "swing_damping_ratio"},
           {[](ControllerConfig& c) { c.stance_entry_blend_s = -1.0; }, "stance_entry_blend_s"},
           {[](ControllerConfig& c) { c.torque_limit_row_fraction = 0.0; }, "torque_limit_row_fraction"},
           {[](ControllerConfig& c) { c.torque_limit_row_fraction = 1.2; }, "torque_limit_row_fraction"}}) {
    ControllerConfig c;
    set(c);
    std::string message;
    try {
      c.validate();
    } catch (const std::invalid_argument& e) {
      message = e.what();
    }
    BOOST_TEST(message.find(key) != std::string::npos, key << " -> '" << message << "'");
  }
}
