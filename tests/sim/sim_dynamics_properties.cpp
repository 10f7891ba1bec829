// Dynamics identities of steepwalk::sim on random HyQ states (RapidCheck; ctest fixes seed and case count through
// RC_PARAMS and the first line of output states them). Each case draws a 64-bit seed from RapidCheck and builds
// the state from it (tests/sim/sim_test_support.hpp), so a failure replays from the printed seed.
//  - ABA forward dynamics then RNEA inverse dynamics returns the applied generalised forces;
//  - M(q) from CRBA is symmetric positive definite, M⁻¹'s columns are ABA's responses to unit generalised forces
//    (gravity and velocity zeroed), ½uᵀMu is the kinetic energy, and M u̇ + h = τ for ABA's u̇;
//  - the rate of total spatial momentum implied by ABA's u̇ equals the external and gravity wrenches: zero with
//    gravity and contacts off while the joints move under torques (internal torques cannot change momentum).
#define BOOST_TEST_MODULE sim_dynamics_properties
#define BOOST_TEST_DYN_LINK
#include <boost/test/unit_test.hpp>

#include <property.hpp>

#include "sim_test_support.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <cstdint>
#include <vector>

namespace sim = steepwalk::sim;
namespace model = steepwalk::model;
using sim::GenMatrix;
using sim::GenVector;
using sim::Vec3;
using sim::Vec6;

namespace {

const model::HyqModel& hyq() {
  static const model::HyqModel m;
  return m;
}
const sim::MultibodyTree& tree() {
  static const sim::MultibodyTree t = sim::MultibodyTree::from_hyq(hyq());
  return t;
}

std::vector<sim::ExternalForce> random_forces(sim::testing::RandomSource& r, int count) {
  std::vector<sim::ExternalForce> f;
  for (int k = 0; k < count; ++k) {
    sim::ExternalForce e;
    e.body = static_cast<int>(r.uniform(0.0, 12.999));
    e.force_W = r.vec3(200.0);
    e.point_W = r.vec3(1.5);
    f.push_back(e);
  }
  return f;
}

}  // namespace

RC_BOOST_PROP(aba_then_rnea_returns_the_generalised_forces, ()) {
  steepwalk::testing::print_rapidcheck_configuration();
  sim::testing::RandomSource r(*rc::gen::arbitrary<std::uint64_t>());
  sim::Dynamics dyn(tree(), sim::testing::pure_dynamics(true));
  const sim::State s = r.state(tree(), 2.0);
  GenVector tau = GenVector::Zero(18);
  for (int k = 0; k < 18; ++k) tau[k] = r.uniform(-100.0, 100.0);
  // Half the cases with an unactuated base (the simulator's case), half with a base wrench too.
  if (r.uniform(0.0, 1.0) < 0.5) tau.head<6>().setZero();
  const auto f_ext = random_forces(r, 3);
  GenVector udot;
  dyn.aba(s, tau, f_ext, udot);
  GenVector tau_back;
  dyn.rnea(s, udot, f_ext, tau_back);
  const double err = (tau_back - tau).lpNorm<Eigen::Infinity>();
  RC_LOG() << "max |rnea(aba(tau)) - tau| = " << err << "\n";
  RC_ASSERT(udot.allFinite());
  RC_ASSERT(err <= 1e-9 * (1.0 + tau.lpNorm<Eigen::Infinity>() + 200.0));
}

RC_BOOST_PROP(crba_is_spd_and_its_inverse_is_aba_unit_response, ()) {
  steepwalk::testing::print_rapidcheck_configuration();
  sim::testing::RandomSource r(*rc::gen::arbitrary<std::uint64_t>());
  sim::Dynamics dyn(tree(), sim::testing::pure_dynamics(false));
  sim::State s = r.state(tree(), 2.0);
  GenMatrix M;
  dyn.crba(s, M);
  RC_ASSERT(M.rows() == 18 && M.cols() == 18);
  RC_ASSERT((M - M.transpose()).norm() <= 1e-13 * M.norm());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 18, 18>> eig(M);
  RC_LOG() << "eig(M) in [" << eig.eigenvalues().minCoeff() << ", " << eig.eigenvalues().maxCoeff() << "]\n";
  RC_ASSERT(eig.eigenvalues().minCoeff() > 0.0);

  // Kinetic energy from body velocities equals ½uᵀMu (checks M against an independent formula).
  const double ke = dyn.kinetic_energy(s);
  RC_ASSERT(std::abs(ke - 0.5 * s.u.dot(M * s.u)) <= 1e-12 * (1.0 + ke));

  // With gravity and velocity zero ABA(e_k) is column k of M⁻¹.
  sim::State s0 = s;
  s0.u.setZero();
  Eigen::Matrix<double, 18, 18> Minv_aba;
  for (int k = 0; k < 18; ++k) {
    GenVector e = GenVector::Zero(18);
    e[k] = 1.0;
    GenVector udot;
    dyn.aba(s0, e, {}, udot);
    Minv_aba.col(k) = udot;
  }
  const Eigen::Matrix<double, 18, 18> Minv = Eigen::Matrix<double, 18, 18>(M).llt().solve(
      Eigen::Matrix<double, 18, 18>::Identity());
  const double rel = (Minv_aba - Minv).norm() / Minv.norm();
  RC_LOG() << "|ABA unit response - M^-1| / |M^-1| = " << rel << "\n";
  RC_ASSERT(rel <= 1e-10);
  RC_ASSERT((Eigen::Matrix<double, 18, 18>(M) * Minv_aba - Eigen::Matrix<double, 18, 18>::Identity()).norm() <=
            1e-9);

  // With velocity and gravity on: M u̇ + h(q, u) = τ.
  sim::Dynamics dyn_g(tree(), sim::testing::pure_dynamics(true));
  GenVector tau = GenVector::Zero(18);
  for (int k = 6; k < 18; ++k) tau[k] = r.uniform(-100.0, 100.0);
  GenVector udot, h;
  dyn_g.aba(s, tau, {}, udot);
  dyn_g.bias(s, h);
  const double res = (M * udot + h - tau).lpNorm<Eigen::Infinity>();
  RC_LOG() << "|M udot + h - tau| = " << res << "\n";
  RC_ASSERT(res <= 1e-9 * (1.0 + tau.lpNorm<Eigen::Infinity>() + h.lpNorm<Eigen::Infinity>()));
}

RC_BOOST_PROP(momentum_rate_equals_external_wrench, ()) {
  steepwalk::testing::print_rapidcheck_configuration();
  sim::testing::RandomSource r(*rc::gen::arbitrary<std::uint64_t>());
  const sim::State s = r.state(tree(), 2.0);
  GenVector tau = GenVector::Zero(18);
  for (int k = 6; k < 18; ++k) tau[k] = r.uniform(-150.0, 150.0);

  // Gravity, damping and contacts off, joints driven by torques: momentum is constant (ḣ = 0) although the
  // bodies accelerate hard.
  sim::Dynamics dyn(tree(), sim::testing::pure_dynamics(false));
  GenVector udot;
  dyn.aba(s, tau, {}, udot);
  const Vec6 hdot = dyn.momentum_rate_W(s, udot);
  RC_LOG() << "free: |dh/dt| = " << hdot.norm() << " with |udot| = " << udot.norm() << "\n";
  RC_ASSERT(udot.tail<12>().norm() > 1.0);  // the joints really move
  RC_ASSERT(hdot.tail<3>().norm() <= 1e-10 * (1.0 + tau.norm()));
  // Angular momentum about the CoM: with no external force the rate about any point is the same.
  RC_ASSERT(hdot.head<3>().norm() <= 1e-10 * (1.0 + tau.norm()));

  // With gravity and external forces: ḣ = Σ [p × F; F] + [c × m g; m g].
  sim::Dynamics dyn_g(tree(), sim::testing::pure_dynamics(true));
  const auto f_ext = random_forces(r, 4);
  dyn_g.aba(s, tau, f_ext, udot);
  const Vec6 hdot_g = dyn_g.momentum_rate_W(s, udot);
  Vec6 expected = Vec6::Zero();
  for (const auto& e : f_ext) {
    expected.head<3>() += e.point_W.cross(e.force_W);
    expected.tail<3>() += e.force_W;
  }
  const Vec3 mg = tree().total_mass() * dyn_g.options().gravity_W;
  expected.head<3>() += dyn_g.com_W(s).cross(mg);
  expected.tail<3>() += mg;
  const double err = (hdot_g - expected).norm();
  RC_LOG() << "forced: |dh/dt - wrench| = " << err << "\n";
  RC_ASSERT(err <= 1e-9 * (1.0 + expected.norm() + tau.norm()));
}
