// Integrator checks against physics (no controller involved):
//  - free fall of HyQ (all joints at rest) against z = z0 − g t²/2: semi-implicit Euler's error is exactly g t h/2
//    (first order), RK4's is round-off; the substep count N inside the 1 ms control period sets h = 1 ms / N;
//  - with gravity, damping, limits and contacts off and zero torque but non-zero initial velocities, the energy
//    error shrinks at each integrator's order as the step is halved (ratios printed), and with RK4 at the finest
//    step the relative energy drift over 10 s is below 1e-4 (semi-implicit Euler would need h ≈ 1e-6 s for that:
//    its drift is printed for the record);
//  - linear and angular momentum of the free-floating robot are conserved along the trajectory.
#define BOOST_TEST_MODULE sim_integrator
#define BOOST_TEST_DYN_LINK
#include <boost/test/unit_test.hpp>

#include "sim_test_support.hpp"

#include <steepwalk/sim/integrator.hpp>

#include <cmath>
#include <cstdio>
#include <vector>

namespace sim = steepwalk::sim;
namespace model = steepwalk::model;
using sim::Vec3;
using sim::Vec6;

namespace {

const sim::MultibodyTree& tree() {
  static const model::HyqModel m;
  static const sim::MultibodyTree t = sim::MultibodyTree::from_hyq(m);
  return t;
}

sim::State moving_state() {
  sim::testing::RandomSource r(20261214);
  sim::State s = sim::State::zero(tree());
  s.p_WB = Vec3(0.1, -0.2, 0.7);
  s.quat_WB = r.quaternion();
  s.q = model::HyqModel().parameters().default_pose;
  for (int k = 0; k < 6; ++k) s.u[k] = r.uniform(-0.5, 0.5);
  for (int k = 6; k < 18; ++k) s.u[k] = r.uniform(-2.0, 2.0);
  return s;
}

struct EnergyRun {
  double max_rel_error = 0.0;
  double final_rel_error = 0.0;
  double max_linear_momentum_change = 0.0;
  double max_angular_momentum_change = 0.0;  // about the CoM
  double p_norm = 0.0;
  double l_norm = 0.0;
};

// Zero-torque, conservative motion of duration T with `substeps` steps per 1 ms period.
EnergyRun energy_run(sim::IntegratorKind kind, double period, int substeps, double duration) {
  sim::Dynamics dyn(tree(), sim::testing::pure_dynamics(false));
  sim::State s = moving_state();
  const double e0 = dyn.kinetic_energy(s);
  const Vec6 h0 = dyn.momentum_W(s);
  const Vec3 c0 = dyn.com_W(s);
  const Vec3 l0 = h0.head<3>() - c0.cross(h0.tail<3>());
  EnergyRun out;
  out.p_norm = h0.tail<3>().norm();
  out.l_norm = l0.norm();
  const sim::JointVec tau = sim::JointVec::Zero(12);
  const int periods = static_cast<int>(std::lround(duration / period));
  for (int k = 0; k < periods; ++k) {
    sim::integrate_period(dyn, s, tau, {}, period, substeps, kind);
    const double e = dyn.kinetic_energy(s);
    out.max_rel_error = std::max(out.max_rel_error, std::abs(e - e0) / e0);
    out.final_rel_error = std::abs(e - e0) / e0;
    const Vec6 h = dyn.momentum_W(s);
    const Vec3 c = dyn.com_W(s);
    out.max_linear_momentum_change = std::max(out.max_linear_momentum_change, (h.tail<3>() - h0.tail<3>()).norm());
    const Vec3 l = h.head<3>() - c.cross(h.tail<3>());
    out.max_angular_momentum_change = std::max(out.max_angular_momentum_change, (l - l0).norm());
  }
  return out;
}

}  // namespace

BOOST_AUTO_TEST_CASE(free_fall_matches_g_t2_over_2) {
  sim::Dynamics dyn(tree(), sim::testing::pure_dynamics(true));
  const double g = -dyn.options().gravity_W.z();
  const double T = 1.0;
  const double period = 1e-3;
  double previous = 0.0;
  for (int n : {1, 2, 4, 8}) {
    sim::State s = sim::State::zero(tree());
    s.q = model::HyqModel().parameters().default_pose;
    s.p_WB = Vec3(0.0, 0.0, 10.0);
    const sim::JointVec tau = sim::JointVec::Zero(12);
    for (int k = 0; k < 1000; ++k)
      sim::integrate_period(dyn, s, tau, {}, period, n, sim::IntegratorKind::kSemiImplicitEuler);
    const double h = period / n;
    const double error = std::abs(s.p_WB.z() - (10.0 - 0.5 * g * T * T));
    const double predicted = 0.5 * g * T * h;  // Σ_{k=1..K} k g h² − g T²/2 = g T h / 2
    std::printf("free fall, semi-implicit Euler, N = %d substeps (h = %.3g s): |z error| = %.6e m, g t h/2 = %.6e",
                n, h, error, predicted);
    if (previous > 0.0) std::printf(", ratio to N/2: %.4f", previous / error);
    std::printf("\n");
    BOOST_TEST(error == predicted, boost::test_tools::tolerance(1e-6));
    if (previous > 0.0) BOOST_TEST(previous / error == 2.0, boost::test_tools::tolerance(1e-4));
    previous = error;
    // The joints do not move in free fall (no relative acceleration), and the base does not rotate.
    BOOST_TEST(s.u.tail<12>().norm() < 1e-9);
    BOOST_TEST(s.u.head<3>().norm() < 1e-9);
  }
  sim::State s = sim::State::zero(tree());
  s.p_WB = Vec3(0.0, 0.0, 10.0);
  for (int k = 0; k < 1000; ++k)
    sim::integrate_period(dyn, s, sim::JointVec::Zero(12), {}, period, 1, sim::IntegratorKind::kRk4);
  const double rk4_error = std::abs(s.p_WB.z() - (10.0 - 0.5 * g * T * T));
  std::printf("free fall, RK4, h = 1 ms: |z error| = %.3e m (exact for a quadratic)\n", rk4_error);
  BOOST_TEST(rk4_error < 1e-10);
}

BOOST_AUTO_TEST_CASE(energy_error_shrinks_at_the_integrators_order) {
  const double T = 1.0;
  struct Case {
    sim::IntegratorKind kind;
    const char* name;
    double order;
    double period;
    std::vector<int> substeps;
  };
  // RK4 from h = 4 ms down: at 0.25 ms its error is already at round-off (2e-15), where no ratio is measurable.
  const std::vector<Case> cases{
      {sim::IntegratorKind::kSemiImplicitEuler, "semi-implicit Euler", 1.0, 1e-3, {2, 4, 8, 16}},
      {sim::IntegratorKind::kRk4, "RK4", 4.0, 4e-3, {1, 2, 4}}};
  for (const Case& c : cases) {
    double previous = 0.0;
    for (int n : c.substeps) {
      const EnergyRun run = energy_run(c.kind, c.period, n, T);
      std::printf("%s, h = %.4g s: max relative energy error over %.0f s = %.4e", c.name, c.period / n, T,
                  run.max_rel_error);
      if (previous > 0.0) {
        const double ratio = previous / run.max_rel_error;
        std::printf(", ratio (h doubled / h) = %.3f (2^order = %.0f)", ratio, std::pow(2.0, c.order));
        // The ratio must be within a factor 1.4 of 2^order (asymptotic regime).
        BOOST_TEST(ratio > std::pow(2.0, c.order) / 1.4);
        BOOST_TEST(ratio < std::pow(2.0, c.order) * 1.4);
      }
      std::printf("\n");
      previous = run.max_rel_error;
    }
  }
}

BOOST_AUTO_TEST_CASE(energy_drift_over_10_s_is_below_1e_4_at_the_finest_step) {
  const EnergyRun rk4 = energy_run(sim::IntegratorKind::kRk4, 1e-3, 4, 10.0);
  std::printf("RK4, h = 0.25 ms, 10 s: relative energy drift %.3e (max %.3e); |dP| = %.3e of |P| = %.3e N s; "
              "|dL_com| = %.3e of %.3e N m s\n",
              rk4.final_rel_error, rk4.max_rel_error, rk4.max_linear_momentum_change, rk4.p_norm,
              rk4.max_angular_momentum_change, rk4.l_norm);
  BOOST_TEST(rk4.max_rel_error < 1e-4);
  BOOST_TEST(rk4.max_linear_momentum_change < 1e-9 * (1.0 + rk4.p_norm));
  BOOST_TEST(rk4.max_angular_momentum_change < 1e-6 * (1.0 + rk4.l_norm));
  const EnergyRun sie = energy_run(sim::IntegratorKind::kSemiImplicitEuler, 1e-3, 16, 10.0);
  std::printf("semi-implicit Euler, h = 62.5 us, 10 s: relative energy drift %.3e (max %.3e); |dP| = %.3e; "
              "|dL_com| = %.3e\n",
              sie.final_rel_error, sie.max_rel_error, sie.max_linear_momentum_change, sie.max_angular_momentum_change);
  // Semi-implicit Euler is first order: it stays bounded at the percent level at this step (recorded, not the
  // 1e-4 criterion, which RK4 carries).
  BOOST_TEST(sie.max_rel_error < 0.05);
}
