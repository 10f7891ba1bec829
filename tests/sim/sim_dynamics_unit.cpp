// Unit tests of steepwalk::sim's spatial algebra and dynamics: the Plücker transforms against their 6×6
// matrices, the HyQ tree against the model module (poses, mass, gravity vector — an independent implementation),
// a single free body against Newton–Euler, passive joint torques (damping, one-sided limits), input validation,
// and that the algorithms neither allocate nor throw.
#define BOOST_TEST_MODULE sim_dynamics_unit
#define BOOST_TEST_DYN_LINK
#include <boost/test/unit_test.hpp>

#include <alloc_guard.hpp>

#include "sim_test_support.hpp"

#include <steepwalk/sim/integrator.hpp>
#include <steepwalk/sim/spatial.hpp>

#include <stdexcept>
#include <string>

namespace sim = steepwalk::sim;
namespace model = steepwalk::model;
using sim::GenMatrix;
using sim::GenVector;
using sim::Mat3;
using sim::Mat6;
using sim::Vec3;
using sim::Vec6;

namespace {

const model::HyqModel& hyq() {
  static const model::HyqModel m;
  return m;
}

bool message_contains(const std::invalid_argument& e, const std::string& part) {
  const std::string what = e.what();
  BOOST_TEST_MESSAGE("message: " << what);
  return what.find(part) != std::string::npos;
}

Vec6 random6(sim::testing::RandomSource& r) {
  Vec6 v;
  v << r.vec3(1.0), r.vec3(1.0);
  return v;
}

}  // namespace

BOOST_AUTO_TEST_CASE(transforms_match_their_matrices) {
  sim::testing::RandomSource r(7);
  for (int k = 0; k < 50; ++k) {
    sim::Transform X;
    X.E = r.quaternion().toRotationMatrix();
    X.r = r.vec3(0.5);
    const Mat6 Xm = X.matrix();
    const Vec6 m = random6(r);
    const Vec6 f = random6(r);
    BOOST_TEST((X.apply_motion(m) - Xm * m).norm() < 1e-14);
    BOOST_TEST((X.apply_transpose_force(f) - Xm.transpose() * f).norm() < 1e-14);
    Mat6 A = Mat6::Random();
    A = (A * A.transpose()).eval();
    BOOST_TEST((X.transform_inertia_to_parent(A) - Xm.transpose() * A * Xm).norm() < 1e-13);
    // Duality of the cross products: (v ×* f)·m = −f·(v × m).
    const Vec6 v = random6(r);
    BOOST_TEST(std::abs(sim::cross_force(v, f).dot(m) + f.dot(sim::cross_motion(v, m))) < 1e-14);
  }
}

BOOST_AUTO_TEST_CASE(hyq_tree_reproduces_the_model) {
  const sim::MultibodyTree tree = sim::MultibodyTree::from_hyq(hyq());
  BOOST_TEST(tree.num_bodies() == 13);
  BOOST_TEST(tree.num_dofs() == 18);
  BOOST_TEST(std::abs(tree.total_mass() - hyq().total_mass()) < 1e-12);
  BOOST_TEST(tree.joint(0).damping == hyq().parameters().legs[0].damping[0]);
  BOOST_TEST(tree.joint(11).upper == hyq().joint_upper(model::Leg::kRH)[2]);

  sim::Dynamics dyn(tree);
  sim::testing::RandomSource r(11);
  for (int k = 0; k < 20; ++k) {
    sim::State s = r.state(tree);
    dyn.kinematics(s);
    model::JointVector q = s.q;
    std::array<Mat3, model::kNumBodies> R_B;
    std::array<Vec3, model::kNumBodies> p_B;
    hyq().body_poses(q, R_B, p_B);
    const Mat3 R_WB = s.quat_WB.toRotationMatrix();
    for (int i = 0; i < 13; ++i) {
      BOOST_TEST((dyn.body_rotation_W(i) - R_WB * R_B[i]).norm() < 1e-12);
      BOOST_TEST((dyn.body_position_W(i) - (s.p_WB + R_WB * p_B[i])).norm() < 1e-12);
    }
    // Foot positions through the tree agree with the model's leg kinematics.
    for (model::Leg leg : model::kAllLegs) {
      const int i = model::body_index(leg, 2);
      const Vec3 foot_W = dyn.body_position_W(i) + dyn.body_rotation_W(i) * hyq().foot_offset(leg);
      const Vec3 foot_model = s.p_WB + R_WB * hyq().foot_position(leg, model::leg_joints(q, leg));
      BOOST_TEST((foot_W - foot_model).norm() < 1e-12);
    }
  }
}

BOOST_AUTO_TEST_CASE(gravity_terms_match_the_model_module) {
  // Bias at zero velocity is the generalised gravity; the model module computes it independently in its ν
  // coordinates [force on base origin (W); moment about it (W); τ]. Ours is [moment (B); force (B); τ].
  const sim::MultibodyTree tree = sim::MultibodyTree::from_hyq(hyq());
  sim::Dynamics dyn(tree, sim::testing::pure_dynamics(true));
  sim::testing::RandomSource r(13);
  for (int k = 0; k < 20; ++k) {
    sim::State s = r.state(tree);
    s.u.setZero();
    GenVector h;
    dyn.bias(s, h);
    const Mat3 R = s.quat_WB.toRotationMatrix();
    const model::GeneralizedVector g = hyq().generalized_gravity(model::JointVector(s.q), R);
    BOOST_TEST((h.head<3>() - R.transpose() * g.segment<3>(3)).norm() < 1e-9);
    BOOST_TEST((h.segment<3>(3) - R.transpose() * g.head<3>()).norm() < 1e-9);
    BOOST_TEST((h.tail<12>() - g.tail<12>()).norm() < 1e-9);
  }
}

BOOST_AUTO_TEST_CASE(single_body_obeys_newton_euler) {
  model::RigidBodyInertia in;
  in.mass = 2.5;
  in.com = Vec3(0.1, -0.05, 0.2);
  in.inertia_com = Vec3(0.02, 0.03, 0.04).asDiagonal();
  const sim::MultibodyTree tree = sim::MultibodyTree::single_body(in);
  BOOST_TEST(tree.num_dofs() == 6);
  sim::Dynamics dyn(tree);
  sim::testing::RandomSource r(17);
  for (int k = 0; k < 20; ++k) {
    sim::State s = r.state(tree);
    s.u.setZero();  // at rest, so the Euler terms vanish and the check is linear
    sim::ExternalForce f{0, r.vec3(10.0), r.vec3(1.0)};
    GenVector udot;
    dyn.aba(s, GenVector::Zero(6), std::span<const sim::ExternalForce>(&f, 1), udot);
    const Mat3 R = s.quat_WB.toRotationMatrix();
    const Vec3 c_W = s.p_WB + R * in.com;
    const Vec3 w_dot_W = R * udot.head<3>();
    const Vec3 a_origin_W = R * udot.segment<3>(3);
    const Vec3 a_com_W = a_origin_W + w_dot_W.cross(R * in.com);
    const Mat3 I_W = R * in.inertia_com * R.transpose();
    BOOST_TEST((in.mass * a_com_W - (f.force_W + in.mass * dyn.options().gravity_W)).norm() < 1e-12);
    BOOST_TEST((I_W * w_dot_W - (f.point_W - c_W).cross(f.force_W)).norm() < 1e-12);
  }
}

BOOST_AUTO_TEST_CASE(passive_joint_torques) {
  const sim::MultibodyTree tree = sim::MultibodyTree::from_hyq(hyq());
  const sim::DynamicsOptions o;
  sim::Dynamics dyn(tree, o);
  sim::State s = sim::State::zero(tree);
  s.q = hyq().parameters().default_pose;
  for (int j = 0; j < 12; ++j) s.u[6 + j] = 0.5 * (j + 1);
  sim::JointVec tau;
  dyn.passive_torques(s, tau);
  for (int j = 0; j < 12; ++j) BOOST_TEST(tau[j] == -tree.joint(j).damping * s.u[6 + j]);

  // 0.01 rad below the lower limit at rest: the spring pushes back with k·0.01.
  const double lo = tree.joint(2).lower;
  const double hi = tree.joint(2).upper;
  s.u.setZero();
  s.q[2] = lo - 0.01;
  dyn.passive_torques(s, tau);
  BOOST_TEST(tau[2] == o.limit_stiffness * 0.01, boost::test_tools::tolerance(1e-12));
  // Moving out of the limit fast: the damper would pull, so the one-sided force is zero.
  s.u[6 + 2] = 10.0;
  dyn.passive_torques(s, tau);
  BOOST_TEST(tau[2] == -tree.joint(2).damping * 10.0, boost::test_tools::tolerance(1e-12));
  // Above the upper limit, moving further in: spring + damper push back (negative).
  s.q[2] = hi + 0.02;
  s.u[6 + 2] = 1.0;
  dyn.passive_torques(s, tau);
  BOOST_TEST(tau[2] == -o.limit_stiffness * 0.02 - o.limit_damping * 1.0 - tree.joint(2).damping * 1.0,
             boost::test_tools::tolerance(1e-12));
  // Switched off: only damping is left.
  sim::DynamicsOptions off = o;
  off.joint_limits = false;
  dyn.set_options(off);
  dyn.passive_torques(s, tau);
  BOOST_TEST(tau[2] == -tree.joint(2).damping * 1.0, boost::test_tools::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(invalid_trees_and_options_are_rejected_with_the_value) {
  model::RigidBodyInertia good;
  good.mass = 1.0;
  good.inertia_com = Mat3::Identity() * 0.01;
  std::array<sim::TreeBody, 2> bodies{};
  bodies[0].inertia = good;
  bodies[1].parent = 0;
  bodies[1].inertia = good;
  std::array<sim::JointProperties, 1> joints{};
  BOOST_CHECK_NO_THROW(sim::MultibodyTree(bodies, joints));

  auto b = bodies;
  b[1].inertia.mass = -2.0;
  BOOST_CHECK_EXCEPTION(sim::MultibodyTree(b, joints), std::invalid_argument,
                        [](const auto& e) { return message_contains(e, "body 1: mass must be > 0, got -2"); });
  b = bodies;
  b[1].parent = 1;
  BOOST_CHECK_EXCEPTION(sim::MultibodyTree(b, joints), std::invalid_argument,
                        [](const auto& e) { return message_contains(e, "got 1"); });
  b = bodies;
  b[1].axis = Vec3(0.0, 0.0, 2.0);
  BOOST_CHECK_EXCEPTION(sim::MultibodyTree(b, joints), std::invalid_argument,
                        [](const auto& e) { return message_contains(e, "axis must be unit, got 0 0 2"); });
  b = bodies;
  b[0].inertia.inertia_com(2, 2) = -0.01;
  BOOST_CHECK_EXCEPTION(sim::MultibodyTree(b, joints), std::invalid_argument,
                        [](const auto& e) { return message_contains(e, "body 0: inertia_com must be positive definite"); });
  auto j = joints;
  j[0].damping = -0.5;
  BOOST_CHECK_EXCEPTION(sim::MultibodyTree(bodies, j), std::invalid_argument,
                        [](const auto& e) { return message_contains(e, "joint 0: damping must be >= 0, got -0.5"); });
  j = joints;
  j[0].lower = 1.0;
  j[0].upper = 0.5;
  BOOST_CHECK_EXCEPTION(sim::MultibodyTree(bodies, j), std::invalid_argument,
                        [](const auto& e) { return message_contains(e, "need lower < upper, got 1 and 0.5"); });
  BOOST_CHECK_EXCEPTION(sim::MultibodyTree(bodies, std::span<const sim::JointProperties>()), std::invalid_argument,
                        [](const auto& e) { return message_contains(e, "1 expected, got 0"); });

  const sim::MultibodyTree tree(bodies, joints);
  sim::DynamicsOptions o;
  o.limit_stiffness = -1.0;
  BOOST_CHECK_EXCEPTION(sim::Dynamics(tree, o), std::invalid_argument,
                        [](const auto& e) { return message_contains(e, "limit_stiffness must be >= 0, got -1"); });
  o = sim::DynamicsOptions{};
  o.gravity_W.x() = std::numeric_limits<double>::quiet_NaN();
  BOOST_CHECK_EXCEPTION(sim::Dynamics(tree, o), std::invalid_argument,
                        [](const auto& e) { return message_contains(e, "gravity_W must be finite"); });
}

BOOST_AUTO_TEST_CASE(algorithms_do_not_allocate) {
  const sim::MultibodyTree tree = sim::MultibodyTree::from_hyq(hyq());
  sim::Dynamics dyn(tree);
  sim::testing::RandomSource r(19);
  sim::State s = r.state(tree);
  const sim::ExternalForce f{5, Vec3(1.0, 2.0, 3.0), Vec3(0.1, 0.2, 0.3)};
  const std::span<const sim::ExternalForce> fs(&f, 1);
  sim::JointVec tau = sim::JointVec::Zero(12);
  GenVector udot(18), tau_gen(18), h(18);
  GenMatrix M(18, 18);
  static_assert(noexcept(dyn.aba(s, tau_gen, fs, udot)));
  static_assert(noexcept(dyn.rnea(s, udot, fs, tau_gen)));
  static_assert(noexcept(dyn.crba(s, M)));
  static_assert(noexcept(sim::rk4_step(dyn, s, tau, fs, 1e-3)));
  steepwalk::testing::AllocationGuard guard;
  dyn.aba(s, GenVector::Zero(18), fs, udot);
  dyn.rnea(s, udot, fs, tau_gen);
  dyn.crba(s, M);
  dyn.bias(s, h);
  dyn.accelerations(s, tau, fs, udot);
  sim::semi_implicit_euler_step(dyn, s, tau, fs, 1e-4);
  sim::rk4_step(dyn, s, tau, fs, 1e-4);
  sim::integrate_period(dyn, s, tau, fs, 1e-3, 4, sim::IntegratorKind::kSemiImplicitEuler);
  const double e = dyn.kinetic_energy(s) + dyn.potential_energy(s) + dyn.momentum_W(s).norm();
  const auto counts = guard.stop();
  BOOST_TEST(std::isfinite(e));
  BOOST_TEST(counts.total() == 0u);
}
