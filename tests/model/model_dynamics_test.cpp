// Gravity and floating-base quantities against finite differences of independently written functions: the leg
// gravity torques and the generalised gravity vector (eq. 13) against the potential energy V = −Σ m_k gᵀ c_k, and
// the contact Jacobian (eq. 9, 13) against the world position of the lower-leg point at the contact.
#define BOOST_TEST_MODULE model_dynamics
#define BOOST_TEST_DYN_LINK
#include <boost/test/unit_test.hpp>

#include <cmath>

#include "model_test_support.hpp"
#include "property.hpp"

namespace sm = steepwalk::model;
using sm::HyqModel;
using sm::JointVector;
using sm::Leg;
using sm::Mat3;
using sm::Vec3;

namespace {

const HyqModel& model() {
  static const HyqModel m;
  return m;
}

// Body CoMs in B from the tree (independent of com()/leg_gravity_torques()).
std::array<Vec3, sm::kNumBodies> body_coms(const JointVector& q) {
  std::array<Mat3, sm::kNumBodies> R;
  std::array<Vec3, sm::kNumBodies> p;
  model().body_poses(q, R, p);
  std::array<Vec3, sm::kNumBodies> c;
  for (int i = 0; i < sm::kNumBodies; ++i) c[i] = p[i] + R[i] * model().bodies()[i].inertia.com;
  return c;
}

// Potential energy of one leg's three links for gravity_B (J).
double leg_potential(Leg leg, const Vec3& q_leg, const Vec3& gravity_B) {
  JointVector q = JointVector::Zero();
  sm::set_leg_joints(q, leg, q_leg);
  const auto c = body_coms(q);
  double v = 0.0;
  for (int j = 0; j < 3; ++j) {
    const int i = sm::body_index(leg, j);
    v -= model().bodies()[i].inertia.mass * gravity_B.dot(c[i]);
  }
  return v;
}

// Potential energy of the whole robot with the base at (p_WB, R_WB) (J).
double robot_potential(const Vec3& p_WB, const Mat3& R_WB, const JointVector& q, const Vec3& gravity_W) {
  const auto c = body_coms(q);
  double v = 0.0;
  for (int i = 0; i < sm::kNumBodies; ++i) v -= model().bodies()[i].inertia.mass * gravity_W.dot(p_WB + R_WB * c[i]);
  return v;
}

// World position of a point fixed in a leg's lower-leg frame (coordinates s_lower).
Vec3 lowerleg_point_W(Leg leg, const Vec3& s_lower, const Vec3& p_WB, const Mat3& R_WB, const JointVector& q) {
  std::array<Mat3, sm::kNumBodies> R;
  std::array<Vec3, sm::kNumBodies> p;
  model().body_poses(q, R, p);
  const int i = sm::body_index(leg, 2);
  return p_WB + R_WB * (p[i] + R[i] * s_lower);
}

Vec3 gen_gravity() { return 9.81 * sm::test::gen_unit_vector(); }

}  // namespace

RC_BOOST_PROP(leg_gravity_torques_are_the_gradient_of_the_leg_potential, ()) {
  steepwalk::testing::print_rapidcheck_configuration();
  const Leg leg = sm::test::gen_leg();
  const Vec3 q = sm::test::gen_leg_joints(model(), leg);
  const Vec3 g_B = gen_gravity();
  const Vec3 tau = model().leg_gravity_torques(leg, q, g_B);
  constexpr double h = 1e-6;
  for (int j = 0; j < 3; ++j) {
    const Vec3 dq = h * Vec3::Unit(j);
    const double fd = (leg_potential(leg, q + dq, g_B) - leg_potential(leg, q - dq, g_B)) / (2.0 * h);
    RC_ASSERT(std::abs(tau[j] - fd) <= 1e-7);
  }
}

RC_BOOST_PROP(generalized_gravity_is_the_gradient_of_the_potential, ()) {
  steepwalk::testing::print_rapidcheck_configuration();
  const JointVector q = sm::test::gen_joint_vector(model());
  const Mat3 R_WB = sm::test::gen_rotation();
  const Vec3 p_WB(sm::test::gen_uniform(-2.0, 2.0), sm::test::gen_uniform(-2.0, 2.0), sm::test::gen_uniform(0.0, 1.0));
  const bool standard_gravity = *rc::gen::arbitrary<bool>();
  const Vec3 g_W = standard_gravity ? HyqModel::standard_gravity_W() : gen_gravity();
  const sm::GeneralizedVector g =
      standard_gravity ? model().generalized_gravity(q, R_WB) : model().generalized_gravity(q, R_WB, g_W);
  // The potential is ~1e3 J: h = 1e-5 keeps the rounding error of the quotient near 1e-8.
  constexpr double h = 1e-5;
  constexpr double tol = 1e-6;
  for (int i = 0; i < 3; ++i) {
    const Vec3 dp = h * Vec3::Unit(i);
    const double fd = (robot_potential(p_WB + dp, R_WB, q, g_W) - robot_potential(p_WB - dp, R_WB, q, g_W)) / (2 * h);
    RC_ASSERT(std::abs(g[i] - fd) <= tol);
    // ω is in W: a small rotation δθ about world axis i left-multiplies R_WB.
    const double fd_rot = (robot_potential(p_WB, sm::rotation_about_axis(Vec3::Unit(i), h) * R_WB, q, g_W) -
                           robot_potential(p_WB, sm::rotation_about_axis(Vec3::Unit(i), -h) * R_WB, q, g_W)) /
                          (2 * h);
    RC_ASSERT(std::abs(g[3 + i] - fd_rot) <= tol);
  }
  for (int j = 0; j < sm::kNumJoints; ++j) {
    const JointVector dq = h * JointVector::Unit(j);
    const double fd = (robot_potential(p_WB, R_WB, q + dq, g_W) - robot_potential(p_WB, R_WB, q - dq, g_W)) / (2 * h);
    RC_ASSERT(std::abs(g[6 + j] - fd) <= tol);
  }
  // Quasi-static identity behind eq. 13: the base rows are the total weight and its moment about the base origin.
  RC_ASSERT((g.head<3>() + model().total_mass() * g_W).norm() <= 1e-9);
}

RC_BOOST_PROP(contact_jacobian_is_the_velocity_map_of_the_contact_point, ()) {
  steepwalk::testing::print_rapidcheck_configuration();
  const Leg leg = sm::test::gen_leg();
  const JointVector q = sm::test::gen_joint_vector(model());
  const Mat3 R_WB = sm::test::gen_rotation();
  const Vec3 p_WB(sm::test::gen_uniform(-2.0, 2.0), sm::test::gen_uniform(-2.0, 2.0), sm::test::gen_uniform(0.0, 1.0));
  const Vec3 n_W = sm::test::gen_unit_vector();
  const sm::ContactJacobian J = model().contact_jacobian(leg, q, R_WB, n_W);

  // The contact point, and its coordinates in the lower-leg frame (the material point that touches the ground).
  const Vec3 q_leg = sm::leg_joints(q, leg);
  const Vec3 contact_B = model().contact_point(leg, q_leg, R_WB.transpose() * n_W);
  std::array<Mat3, sm::kNumBodies> R;
  std::array<Vec3, sm::kNumBodies> p;
  model().body_poses(q, R, p);
  const int lower = sm::body_index(leg, 2);
  const Vec3 s = R[lower].transpose() * (contact_B - p[lower]);
  RC_ASSERT((lowerleg_point_W(leg, s, p_WB, R_WB, q) - (p_WB + R_WB * contact_B)).norm() <= 1e-14);

  constexpr double h = 1e-6;
  constexpr double tol = 1e-7;
  for (int i = 0; i < 3; ++i) {
    const Vec3 dp = h * Vec3::Unit(i);
    const Vec3 fd =
        (lowerleg_point_W(leg, s, p_WB + dp, R_WB, q) - lowerleg_point_W(leg, s, p_WB - dp, R_WB, q)) / (2 * h);
    RC_ASSERT((J.col(i) - fd).cwiseAbs().maxCoeff() <= tol);
    const Vec3 fd_rot = (lowerleg_point_W(leg, s, p_WB, sm::rotation_about_axis(Vec3::Unit(i), h) * R_WB, q) -
                         lowerleg_point_W(leg, s, p_WB, sm::rotation_about_axis(Vec3::Unit(i), -h) * R_WB, q)) /
                        (2 * h);
    RC_ASSERT((J.col(3 + i) - fd_rot).cwiseAbs().maxCoeff() <= tol);
  }
  for (int j = 0; j < sm::kNumJoints; ++j) {
    const JointVector dq = h * JointVector::Unit(j);
    const Vec3 fd =
        (lowerleg_point_W(leg, s, p_WB, R_WB, q + dq) - lowerleg_point_W(leg, s, p_WB, R_WB, q - dq)) / (2 * h);
    RC_ASSERT((J.col(6 + j) - fd).cwiseAbs().maxCoeff() <= tol);
  }
  // The joint block differs from the foot-centre Jacobian (rotated to W) by a_j × (−r n) per column: at most r.
  const Mat3 J_leg_W = J.block<3, 3>(0, 6 + sm::joint_index(leg, 0));
  const Mat3 J_foot_W = R_WB * model().foot_jacobian(leg, q_leg);
  RC_ASSERT((J_leg_W - J_foot_W).cwiseAbs().maxCoeff() <= model().foot_radius() + 1e-12);
}
