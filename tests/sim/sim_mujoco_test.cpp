// Cross-check of steepwalk::sim against an independent engine, MuJoCo 2.2 (headless), on HyQ described by an
// MJCF that sim::hyq_mjcf() writes from the same HyqModel (one source of numbers):
//  - M(q) (mj_fullM after mj_forward) and the gravity torques (qfrc_bias at zero velocity) over random
//    configurations, to 1e-9;
//  - contact-free trajectories over 1 s from random states under random constant joint torques, gravity and joint
//    damping on, limits off: MuJoCo's RK4 against ours at 0.1 ms and 0.05 ms (reached: base position 1e-10 m,
//    orientation 2e-9 rad, joints 1e-14 rad, velocities 4e-10 at 0.1 ms; asserted with a 10× margin);
//  - a negative control: an MJCF whose upper-leg inertia is rotated by 90° must fail the M comparison (the error
//    this test exists to catch, invisible to every internal identity).
// Velocity conventions: ours u = [ω_B; v_B; q̇] (base twist in base coordinates); MuJoCo's free joint
// qvel = [ṗ_WB (world); ω_B (body)]. With u = T u_mj, T = [0 I 0; Rᵀ 0 0; 0 0 I], M_mj = Tᵀ M T and g_mj = Tᵀ g.
#define BOOST_TEST_MODULE sim_mujoco
#define BOOST_TEST_DYN_LINK
#include <boost/test/unit_test.hpp>

#include <property.hpp>

#include "sim_test_support.hpp"

#include <steepwalk/sim/integrator.hpp>
#include <steepwalk/sim/mjcf.hpp>

#include <mujoco/mujoco.h>

#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>

namespace sim = steepwalk::sim;
namespace model = steepwalk::model;
using sim::Mat3;
using sim::Vec3;
using Mat18 = Eigen::Matrix<double, 18, 18>;
using Vec18 = Eigen::Matrix<double, 18, 1>;

namespace {

const model::HyqModel& hyq() {
  static const model::HyqModel m;
  return m;
}
const sim::MultibodyTree& tree() {
  static const sim::MultibodyTree t = sim::MultibodyTree::from_hyq(hyq());
  return t;
}

struct MjDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using MjModelPtr = std::unique_ptr<mjModel, MjDeleter>;
using MjDataPtr = std::unique_ptr<mjData, MjDeleter>;

MjModelPtr load(const std::string& xml) {
  static int counter = 0;
  const std::filesystem::path path = std::filesystem::temp_directory_path() /
                                     ("steepwalk_sim_hyq_" + std::to_string(getpid()) + "_" +
                                      std::to_string(counter++) + ".xml");
  {
    std::ofstream out(path);
    out << xml;
  }
  std::array<char, 1000> error{};
  MjModelPtr m(mj_loadXML(path.c_str(), nullptr, error.data(), static_cast<int>(error.size())));
  std::filesystem::remove(path);
  if (!m) throw std::runtime_error(std::string("mj_loadXML: ") + error.data() + "\n" + xml);
  return m;
}

// T with u_ours = T u_mj.
Mat18 velocity_map(const Mat3& R_WB) {
  Mat18 T = Mat18::Zero();
  T.block<3, 3>(0, 3) = Mat3::Identity();
  T.block<3, 3>(3, 0) = R_WB.transpose();
  T.block<12, 12>(6, 6).setIdentity();
  return T;
}

void set_mujoco_state(const mjModel* m, mjData* d, const sim::State& s) {
  d->qpos[0] = s.p_WB.x();
  d->qpos[1] = s.p_WB.y();
  d->qpos[2] = s.p_WB.z();
  d->qpos[3] = s.quat_WB.w();
  d->qpos[4] = s.quat_WB.x();
  d->qpos[5] = s.quat_WB.y();
  d->qpos[6] = s.quat_WB.z();
  for (int j = 0; j < 12; ++j) d->qpos[7 + j] = s.q[j];
  const Mat3 R = s.quat_WB.toRotationMatrix();
  const Vec3 v_W = R * Vec3(s.u.segment<3>(3));
  for (int k = 0; k < 3; ++k) {
    d->qvel[k] = v_W[k];
    d->qvel[3 + k] = s.u[k];
  }
  for (int j = 0; j < 12; ++j) d->qvel[6 + j] = s.u[6 + j];
  for (int k = 0; k < m->nv; ++k) d->qfrc_applied[k] = 0.0;
}

// Largest |M_mj − Tᵀ M T| and |g_mj − Tᵀ g| at the state s (velocity zeroed for g).
std::pair<double, double> compare_M_and_gravity(const mjModel* m, mjData* d, sim::Dynamics& dyn, sim::State s) {
  s.u.setZero();
  set_mujoco_state(m, d, s);
  mj_forward(m, d);
  Mat18 M_mj;
  std::array<mjtNum, 18 * 18> dense{};
  mj_fullM(m, dense.data(), d->qM);
  for (int r = 0; r < 18; ++r)
    for (int c = 0; c < 18; ++c) M_mj(r, c) = dense[static_cast<std::size_t>(18 * r + c)];
  Vec18 g_mj;
  for (int k = 0; k < 18; ++k) g_mj[k] = d->qfrc_bias[k];

  sim::GenMatrix M;
  dyn.crba(s, M);
  sim::GenVector h;
  dyn.bias(s, h);
  const Mat18 T = velocity_map(s.quat_WB.toRotationMatrix());
  const Mat18 M_ours = T.transpose() * Mat18(M) * T;
  const Vec18 g_ours = T.transpose() * Vec18(h);
  return {(M_ours - M_mj).cwiseAbs().maxCoeff(), (g_ours - g_mj).cwiseAbs().maxCoeff()};
}

}  // namespace

RC_BOOST_PROP(mass_matrix_and_gravity_match_mujoco, ()) {
  steepwalk::testing::print_rapidcheck_configuration();
  static const MjModelPtr m = load(sim::hyq_mjcf(hyq()));
  static const MjDataPtr d(mj_makeData(m.get()));
  RC_ASSERT(m->nv == 18);
  RC_ASSERT(m->nq == 19);
  sim::testing::RandomSource r(*rc::gen::arbitrary<std::uint64_t>());
  sim::Dynamics dyn(tree(), sim::testing::pure_dynamics(true));
  const sim::State s = r.state(tree());
  const auto [dM, dg] = compare_M_and_gravity(m.get(), d.get(), dyn, s);
  RC_LOG() << "max |dM| = " << dM << ", max |dg| = " << dg << "\n";
  RC_ASSERT(dM <= 1e-9);
  RC_ASSERT(dg <= 1e-9);
}

BOOST_AUTO_TEST_CASE(report_the_agreement_and_catch_a_rotated_inertia) {
  const MjModelPtr m = load(sim::hyq_mjcf(hyq()));
  const MjDataPtr d(mj_makeData(m.get()));
  sim::Dynamics dyn(tree(), sim::testing::pure_dynamics(true));
  sim::testing::RandomSource r(4242);
  double worst_M = 0.0;
  double worst_g = 0.0;
  for (int k = 0; k < 200; ++k) {
    const auto [dM, dg] = compare_M_and_gravity(m.get(), d.get(), dyn, r.state(tree()));
    worst_M = std::max(worst_M, dM);
    worst_g = std::max(worst_g, dg);
  }
  std::printf("MuJoCo vs sim over 200 random configurations: max |dM| = %.3e, max |dg| = %.3e (N m / kg m^2)\n",
              worst_M, worst_g);
  BOOST_TEST(worst_M <= 1e-9);
  BOOST_TEST(worst_g <= 1e-9);

  // Negative control: the LF upper-leg inertia rotated by 90° about its x axis (same mass, CoM and principal
  // moments, so every internal identity still holds) must be seen.
  model::ModelParameters p = model::ModelParameters::hyq();
  Mat3& I = p.legs[0].link_inertia[1].inertia_com;
  const Mat3 Rx = model::rotation_about_axis(Vec3::UnitX(), 0.5 * 3.14159265358979323846);
  I = Rx * I * Rx.transpose();
  const model::HyqModel wrong(p);
  const MjModelPtr m_wrong = load(sim::hyq_mjcf(wrong));
  const MjDataPtr d_wrong(mj_makeData(m_wrong.get()));
  double wrong_M = 0.0;
  for (int k = 0; k < 20; ++k) wrong_M = std::max(wrong_M, compare_M_and_gravity(m_wrong.get(), d_wrong.get(), dyn,
                                                                                 r.state(tree())).first);
  std::printf("with a 90-degree rotated LF upper-leg inertia in the MJCF: max |dM| = %.3e\n", wrong_M);
  BOOST_TEST(wrong_M > 1e-3);
}

namespace {

struct TrajectoryError {
  double pos = 0.0;  // base position, m
  double rot = 0.0;  // base orientation, rad
  double q = 0.0;    // joint angles, rad
  double vel = 0.0;  // every velocity coordinate (m/s, rad/s)
  double joint_travel = 0.0;
};

// Both engines from state s0 under constant joint torques tau for 1 s with RK4 at step h.
TrajectoryError run_both(const sim::State& s0, const sim::JointVec& tau, double h) {
  sim::MjcfOptions mo;
  mo.timestep_s = h;
  mo.integrator = "RK4";
  mo.joint_damping = true;
  mo.joint_limits = false;
  const MjModelPtr m = load(sim::hyq_mjcf(hyq(), mo));
  const MjDataPtr d(mj_makeData(m.get()));
  sim::DynamicsOptions o;
  o.joint_limits = false;  // gravity and damping (0.1 N m s/rad) on; the model's joint friction is 0
  sim::Dynamics dyn(tree(), o);
  sim::State s = s0;
  set_mujoco_state(m.get(), d.get(), s);
  for (int j = 0; j < 12; ++j) d->qfrc_applied[6 + j] = tau[j];
  const int steps = static_cast<int>(std::lround(1.0 / h));
  for (int k = 0; k < steps; ++k) {
    mj_step(m.get(), d.get());
    sim::rk4_step(dyn, s, tau, {}, h);
  }
  TrajectoryError e;
  const Vec3 p_mj(d->qpos[0], d->qpos[1], d->qpos[2]);
  const Eigen::Quaterniond quat_mj(d->qpos[3], d->qpos[4], d->qpos[5], d->qpos[6]);
  e.pos = (s.p_WB - p_mj).norm();
  e.rot = s.quat_WB.angularDistance(quat_mj.normalized());
  for (int j = 0; j < 12; ++j) e.q = std::max(e.q, std::abs(s.q[j] - d->qpos[7 + j]));
  const Vec3 v_W = s.quat_WB.toRotationMatrix() * Vec3(s.u.segment<3>(3));
  for (int k = 0; k < 3; ++k) {
    e.vel = std::max(e.vel, std::abs(v_W[k] - d->qvel[k]));
    e.vel = std::max(e.vel, std::abs(s.u[k] - d->qvel[3 + k]));
  }
  for (int j = 0; j < 12; ++j) e.vel = std::max(e.vel, std::abs(s.u[6 + j] - d->qvel[6 + j]));
  e.joint_travel = (s.q - s0.q).cwiseAbs().maxCoeff();
  return e;
}

}  // namespace

// The two engines differ only by their integration errors: at h = 0.1 ms the trajectories agree to the tolerances
// below, and halving h shrinks the difference (≥ 3×, i.e. at least second order), which a modelling difference
// would not do.
BOOST_AUTO_TEST_CASE(contact_free_trajectories_match_mujoco_rk4) {
  sim::testing::RandomSource r(777);
  for (int trial = 0; trial < 4; ++trial) {
    sim::State s = r.state(tree(), 0.5);
    s.p_WB = Vec3(0.0, 0.0, 1.0);
    sim::JointVec tau(12);
    for (int j = 0; j < 12; ++j) tau[j] = r.uniform(-3.0, 3.0);
    const TrajectoryError e1 = run_both(s, tau, 1e-4);
    const TrajectoryError e2 = run_both(s, tau, 5e-5);
    std::printf("trajectory %d, 1 s, joint travel up to %.1f rad. RK4 h = 0.1 ms: |dp| = %.2e m, rot %.2e rad, "
                "|dq| = %.2e rad, |dv| = %.2e; h = 0.05 ms: |dp| = %.2e, rot %.2e, |dq| = %.2e, |dv| = %.2e "
                "(ratios %.1f on rotation, %.1f on velocity)\n",
                trial, e1.joint_travel, e1.pos, e1.rot, e1.q, e1.vel, e2.pos, e2.rot, e2.q, e2.vel, e1.rot / e2.rot,
                e1.vel / e2.vel);
    BOOST_TEST(e1.pos < 1e-9);
    BOOST_TEST(e1.rot < 1e-8);
    BOOST_TEST(e1.q < 1e-10);
    BOOST_TEST(e1.vel < 1e-8);
    // The joint angles agree to round-off already; the base orientation differs by a second-order term (ratio
    // 4 per halving), which is MuJoCo's: its RK4 advances the free joint's quaternion by the exponential of the
    // weighted-mean angular velocity, second order on SO(3), where ours is RK4 on the quaternion coefficients.
    BOOST_TEST(e2.rot < e1.rot / 3.0);
    BOOST_TEST(e2.vel < e1.vel / 3.0);
  }
}
