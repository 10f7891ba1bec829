// Leg kinematics: foot Jacobian against central differences, IK∘FK and FK∘IK, IK status on unreachable and
// non-finite targets, the σ_min singularity guard (Sec. 3.3), body poses, and the left/right and front/hind
// mirror identities of the URDF sign conventions.
#define BOOST_TEST_MODULE model_kinematics
#define BOOST_TEST_DYN_LINK
#include <boost/test/unit_test.hpp>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "model_test_support.hpp"
#include <steepwalk/model/rotation.hpp>
#include "property.hpp"

namespace sm = steepwalk::model;
using sm::HyqModel;
using sm::Leg;
using sm::Mat3;
using sm::Vec3;
using Status = sm::HyqModel::IkStatus;

namespace {

const HyqModel& model() {
  static const HyqModel m;
  return m;
}

// Central differences of the foot position with respect to q_leg (m/rad).
Mat3 numeric_foot_jacobian(Leg leg, const Vec3& q, double h) {
  Mat3 J;
  for (int j = 0; j < 3; ++j) {
    const Vec3 dq = h * Vec3::Unit(j);
    J.col(j) = (model().foot_position(leg, q + dq) - model().foot_position(leg, q - dq)) / (2.0 * h);
  }
  return J;
}

// Upper-leg (HFE) origin in B at q_leg.
Vec3 hfe_origin(Leg leg, const Vec3& q_leg) {
  sm::JointVector q = sm::JointVector::Zero();
  sm::set_leg_joints(q, leg, q_leg);
  std::array<Mat3, sm::kNumBodies> R;
  std::array<Vec3, sm::kNumBodies> p;
  model().body_poses(q, R, p);
  return p[sm::body_index(leg, 1)];
}

double leg_reach() {
  const sm::LegParameters& lp = model().parameters().legs[0];
  return lp.joint_origin[2].xyz.norm() + lp.foot_origin.xyz.norm();  // |HFE→KFE| + |KFE→foot|
}

}  // namespace

RC_BOOST_PROP(foot_jacobian_matches_central_differences, ()) {
  steepwalk::testing::print_rapidcheck_configuration();
  const Leg leg = sm::test::gen_leg();
  const Vec3 q = sm::test::gen_leg_joints(model(), leg);
  const Mat3 J = model().foot_jacobian(leg, q);
  const Mat3 J_fd = numeric_foot_jacobian(leg, q, 1e-6);
  RC_ASSERT((J - J_fd).cwiseAbs().maxCoeff() <= 1e-7);
}

RC_BOOST_PROP(ik_inverts_fk_within_the_joint_limits, ()) {
  steepwalk::testing::print_rapidcheck_configuration();
  const Leg leg = sm::test::gen_leg();
  const Vec3 q = sm::test::gen_leg_joints(model(), leg, 1e-7);
  Vec3 q_ik = Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
  const Status status = model().inverse_kinematics(leg, model().foot_position(leg, q), q_ik);
  RC_ASSERT(status == Status::kOk);
  RC_ASSERT((q_ik - q).cwiseAbs().maxCoeff() <= 1e-8);
}

RC_BOOST_PROP(fk_of_ik_reaches_every_reachable_target, ()) {
  // Targets produced by FK over the full HFE/KFE circle (HAA within limits): all reachable, many outside the
  // HFE/KFE limits. The IK must land on the target and report the limit violation exactly when there is one.
  steepwalk::testing::print_rapidcheck_configuration();
  const Leg leg = sm::test::gen_leg();
  const Vec3 lo = model().joint_lower(leg), hi = model().joint_upper(leg);
  const Vec3 q(sm::test::gen_uniform(lo[0], hi[0]), sm::test::gen_uniform(-3.1, 3.1), sm::test::gen_uniform(-3.1, 3.1));
  const Vec3 target = model().foot_position(leg, q);
  Vec3 q_ik;
  const Status status = model().inverse_kinematics(leg, target, q_ik);
  RC_CLASSIFY(status == Status::kOk, "within limits");
  RC_ASSERT(status == Status::kOk || status == Status::kOutsideJointLimits);
  RC_ASSERT((model().foot_position(leg, q_ik) - target).norm() <= 1e-9);
  RC_ASSERT((status == Status::kOk) == model().within_joint_limits(leg, q_ik));
}

RC_BOOST_PROP(targets_beyond_the_leg_reach_are_unreachable, ()) {
  // Move a reachable foot along the ray from the HFE origin: beyond |upper| + |lower| it is unreachable, just
  // inside it is reached; closer than ||upper| − |lower|| (knee folded flat) it is unreachable again.
  steepwalk::testing::print_rapidcheck_configuration();
  const Leg leg = sm::test::gen_leg();
  const Vec3 q = sm::test::gen_leg_joints(model(), leg);
  const Vec3 o = hfe_origin(leg, q);
  const Vec3 dir = (model().foot_position(leg, q) - o).normalized();
  const double stretch = sm::test::gen_uniform(1e-6, 1.0);
  const Vec3 q_before(0.1, 0.2, 0.3);
  Vec3 q_ik = q_before;
  RC_ASSERT(model().inverse_kinematics(leg, o + leg_reach() * (1.0 + stretch) * dir, q_ik) == Status::kUnreachable);
  RC_ASSERT(q_ik == q_before);  // untouched
  const Vec3 inside = o + leg_reach() * (1.0 - 1e-3 * stretch) * dir;
  const Status status = model().inverse_kinematics(leg, inside, q_ik);
  RC_ASSERT(status == Status::kOk || status == Status::kOutsideJointLimits);
  RC_ASSERT((model().foot_position(leg, q_ik) - inside).norm() <= 1e-9);
  const sm::LegParameters& lp = model().parameters().legs[static_cast<int>(leg)];
  const double fold = std::abs(lp.joint_origin[2].xyz.norm() - lp.foot_origin.xyz.norm());
  q_ik = q_before;
  RC_ASSERT(model().inverse_kinematics(leg, o + fold * (1.0 - 0.5 * stretch) * dir, q_ik) == Status::kUnreachable);
  RC_ASSERT(q_ik == q_before);
}

BOOST_AUTO_TEST_CASE(ik_of_the_default_pose_feet_has_the_urdf_knee_configuration) {
  const sm::JointVector q = sm::test::reference_default_pose();
  for (Leg leg : sm::kAllLegs) {
    Vec3 q_ik;
    BOOST_TEST_CONTEXT(sm::leg_name(leg)) {
      BOOST_TEST_REQUIRE(
          (model().inverse_kinematics(leg, model().foot_position(leg, sm::leg_joints(q, leg)), q_ik) == Status::kOk));
      BOOST_TEST((q_ik - sm::leg_joints(q, leg)).cwiseAbs().maxCoeff() <= 1e-12);
      // "><": front knees bend backward (KFE < 0), hind knees forward (KFE > 0).
      BOOST_TEST((sm::is_front(leg) ? q_ik[2] < 0.0 : q_ik[2] > 0.0));
    }
  }
}

BOOST_AUTO_TEST_CASE(ik_rejects_non_finite_and_far_targets) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (Leg leg : sm::kAllLegs) {
    const Vec3 q_before(0.1, 0.2, 0.3);
    Vec3 q = q_before;
    BOOST_TEST((model().inverse_kinematics(leg, Vec3(nan, 0.0, -0.5), q) == Status::kInvalidInput));
    BOOST_TEST((model().inverse_kinematics(leg, Vec3(0.0, inf, -0.5), q) == Status::kInvalidInput));
    BOOST_TEST(
        (model().inverse_kinematics(leg, model().hip_position(leg) + Vec3(0.0, 0.0, -2.0), q) == Status::kUnreachable));
    BOOST_TEST((q == q_before));
    // Reachable, but only beyond the HAA range or with the knee folded past its stop: the solution is still
    // written and lands on the target.
    const double sign = sm::is_front(leg) ? 1.0 : -1.0;
    for (const Vec3& q_out : {Vec3(0.8, 0.75 * sign, -1.5 * sign), Vec3(-0.2, 0.75 * sign, -2.8 * sign)}) {
      BOOST_TEST(
          (model().inverse_kinematics(leg, model().foot_position(leg, q_out), q) == Status::kOutsideJointLimits));
      BOOST_TEST((q - q_out).cwiseAbs().maxCoeff() <= 1e-12);
    }
  }
}

BOOST_AUTO_TEST_CASE(within_joint_limits_is_inclusive_and_rejects_nan) {
  for (Leg leg : sm::kAllLegs) {
    const Vec3 lo = model().joint_lower(leg), hi = model().joint_upper(leg);
    BOOST_TEST(model().within_joint_limits(leg, lo));
    BOOST_TEST(model().within_joint_limits(leg, hi));
    for (int j = 0; j < 3; ++j) {
      Vec3 q = 0.5 * (lo + hi);
      q[j] = std::nextafter(lo[j], -10.0);
      BOOST_TEST(!model().within_joint_limits(leg, q));
      q[j] = std::nextafter(hi[j], 10.0);
      BOOST_TEST(!model().within_joint_limits(leg, q));
      q[j] = std::numeric_limits<double>::quiet_NaN();
      BOOST_TEST(!model().within_joint_limits(leg, q));
    }
  }
}

BOOST_AUTO_TEST_CASE(sigma_min_vanishes_at_a_straight_knee_and_is_positive_at_the_stand) {
  const sm::JointVector q_stand = sm::test::reference_default_pose();
  for (Leg leg : sm::kAllLegs) {
    BOOST_TEST_CONTEXT(sm::leg_name(leg)) {
      Vec3 q = sm::leg_joints(q_stand, leg);
      const double stand = model().jacobian_sigma_min(leg, q);
      BOOST_TEST(stand > 0.05);  // m/rad: the stand pose is far from any singularity
      q[2] = 0.0;                // stretched knee: the foot cannot move along the leg
      BOOST_TEST(model().jacobian_sigma_min(leg, q) <= 1e-8);
      // σ_min shrinks monotonically as the knee straightens towards the singularity
      double previous = stand;
      for (double k : {0.3, 0.1, 0.03, 0.01, 1e-3}) {
        q[2] = std::copysign(k, sm::leg_joints(q_stand, leg)[2]);
        const double s = model().jacobian_sigma_min(leg, q);
        BOOST_TEST(s < previous);
        previous = s;
      }
      BOOST_TEST(previous < 1e-3);
    }
  }
}

RC_BOOST_PROP(sigma_min_is_the_smallest_gain_of_the_jacobian, ()) {
  steepwalk::testing::print_rapidcheck_configuration();
  const Leg leg = sm::test::gen_leg();
  const Vec3 q = sm::test::gen_leg_joints(model(), leg);
  const Mat3 J = model().foot_jacobian(leg, q);
  const double s = model().jacobian_sigma_min(leg, q);
  RC_ASSERT(s >= 0.0);
  RC_ASSERT((J * sm::test::gen_unit_vector()).norm() >= s - 1e-12);  // ‖J v‖ ≥ σ_min for every unit v
  RC_ASSERT(s * s * s <= std::abs(J.determinant()) + 1e-12);         // σ1 σ2 σ3 = |det J|
  // and the bound is attained: the eigenvector of JᵀJ for its smallest eigenvalue has gain σ_min
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(J.transpose() * J);
  RC_ASSERT(std::abs((J * eig.eigenvectors().col(0)).norm() - s) <= 1e-9);
}

RC_BOOST_PROP(body_poses_agree_with_the_leg_functions, ()) {
  steepwalk::testing::print_rapidcheck_configuration();
  const sm::JointVector q = sm::test::gen_joint_vector(model());
  std::array<Mat3, sm::kNumBodies> R;
  std::array<Vec3, sm::kNumBodies> p;
  model().body_poses(q, R, p);
  RC_ASSERT((R[0] - Mat3::Identity()).norm() == 0.0);
  for (Leg leg : sm::kAllLegs) {
    const int lower = sm::body_index(leg, 2);
    RC_ASSERT(
        (p[lower] + R[lower] * model().foot_offset(leg) - model().foot_position(leg, sm::leg_joints(q, leg))).norm() <=
        1e-14);
    RC_ASSERT((p[sm::body_index(leg, 0)] - model().hip_position(leg)).norm() == 0.0);
    for (int j = 0; j < 3; ++j) {
      const int i = sm::body_index(leg, j);
      RC_ASSERT((R[i].transpose() * R[i] - Mat3::Identity()).cwiseAbs().maxCoeff() <= 1e-14);
      RC_ASSERT(std::abs(R[i].determinant() - 1.0) <= 1e-14);
    }
  }
  const Vec3 n = sm::test::gen_unit_vector();
  const Leg leg = sm::test::gen_leg();
  const Vec3 c = model().contact_point(leg, sm::leg_joints(q, leg), n);
  RC_ASSERT((model().foot_position(leg, sm::leg_joints(q, leg)) - c - model().foot_radius() * n).norm() <= 1e-15);
}

// SW-MODEL-020: one tick's kinematics, computed once, are the q-based queries' own numbers, bit for bit — so a module
// that reads the shared RobotKinematics computes exactly what it computed from q before.
RC_BOOST_PROP(shared_kinematics_equal_the_q_based_queries_bit_for_bit, ()) {
  steepwalk::testing::print_rapidcheck_configuration();
  const sm::JointVector q = sm::test::gen_joint_vector(model());
  const Mat3 R_WB = sm::test::gen_rotation();
  const Vec3 gravity_B = R_WB.transpose() * HyqModel::standard_gravity_W();
  sm::RobotKinematics k;
  model().kinematics(q, gravity_B, k);
  RC_ASSERT(k.q == q);
  RC_ASSERT(k.gravity_B == gravity_B);
  for (Leg leg : sm::kAllLegs) {
    const std::size_t i = static_cast<std::size_t>(leg);
    const Vec3 q_leg = sm::leg_joints(q, leg);
    const sm::LegKinematics& l = k.legs[i];
    RC_ASSERT(l.q_leg == q_leg);
    RC_ASSERT(l.foot_B == model().foot_position(leg, q_leg));
    RC_ASSERT(l.J_B == model().foot_jacobian(leg, q_leg));
    RC_ASSERT(k.gravity_torques[i] == model().leg_gravity_torques(leg, q_leg, gravity_B));
    const Vec3 n = sm::test::gen_unit_vector();
    RC_ASSERT(model().contact_point(l, n) == model().contact_point(leg, q_leg, n));
    Mat3 R_l, axes;
    model().lowerleg_orientation(leg, q_leg, R_l, axes);
    RC_ASSERT(R_l == l.R_B[2]);
    for (int j = 0; j < 3; ++j) RC_ASSERT(axes.col(j) == l.axis_B[static_cast<std::size_t>(j)]);
    // The contact Jacobian's joint block is R_WB times contact_jacobian_B.
    const Vec3 n_W = sm::test::gen_unit_vector();
    const sm::ContactJacobian Jc = model().contact_jacobian(leg, q, R_WB, n_W);
    RC_ASSERT((Jc.block<3, 3>(0, 6 + 3 * static_cast<int>(leg)) -
               R_WB * model().contact_jacobian_B(l, R_WB.transpose() * n_W))
                  .cwiseAbs()
                  .maxCoeff() == 0.0);
  }
  RC_ASSERT(k.com_B == model().com(q));
  // The CoM is the body poses' mass-weighted mean (an independent sum over body_poses).
  std::array<Mat3, sm::kNumBodies> R;
  std::array<Vec3, sm::kNumBodies> p;
  model().body_poses(q, R, p);
  Vec3 moment = Vec3::Zero();
  for (int b = 0; b < sm::kNumBodies; ++b)
    moment += model().bodies()[static_cast<std::size_t>(b)].inertia.mass *
              (p[static_cast<std::size_t>(b)] +
               R[static_cast<std::size_t>(b)] * model().bodies()[static_cast<std::size_t>(b)].inertia.com);
  RC_ASSERT((moment / model().total_mass() - k.com_B).norm() <= 1e-15);
}

// The singularity guard without an eigen-solve: σ_min(J) ≥ s exactly when the eigenvalue solver says so, away from
// the boundary (within 1e-9 relative of it the two may round either way).
RC_BOOST_PROP(sigma_min_at_least_agrees_with_the_smallest_singular_value, ()) {
  steepwalk::testing::print_rapidcheck_configuration();
  const Leg leg = sm::test::gen_leg();
  const Vec3 q = sm::test::gen_leg_joints(model(), leg);
  const Mat3 J = model().foot_jacobian(leg, q);
  const double sigma = model().jacobian_sigma_min(leg, q);
  const double s = sm::test::gen_uniform(0.0, 0.4);
  if (std::abs(sigma - s) > 1e-9 * (1.0 + s)) RC_ASSERT(HyqModel::sigma_min_at_least(J, s) == (sigma >= s));
  RC_ASSERT(HyqModel::sigma_min_at_least(J, 0.0));
  Mat3 bad = J;
  bad(1, 2) = std::numeric_limits<double>::quiet_NaN();
  RC_ASSERT(!HyqModel::sigma_min_at_least(bad, 0.01));
  RC_ASSERT(!HyqModel::sigma_min_at_least(bad, 0.0));
  // A stretched knee: J loses rank, so no s > 0 holds.
  const Mat3 singular = J * Vec3(1.0, 1.0, 0.0).asDiagonal();
  RC_ASSERT(!HyqModel::sigma_min_at_least(singular, 1e-6));
}

RC_BOOST_PROP(legs_mirror_left_right_and_front_hind, ()) {
  // URDF sign conventions: the same q mirrors a left leg onto the right one (y → −y); a hind leg with HFE and KFE
  // negated mirrors the front one (x → −x).
  steepwalk::testing::print_rapidcheck_configuration();
  const Vec3 q = sm::test::gen_leg_joints(model(), Leg::kLF);
  const Vec3 q_hind(q[0], -q[1], -q[2]);
  const Eigen::DiagonalMatrix<double, 3> mirror_y(1.0, -1.0, 1.0), mirror_x(-1.0, 1.0, 1.0);
  const Vec3 lf = model().foot_position(Leg::kLF, q);
  RC_ASSERT((model().foot_position(Leg::kRF, q) - mirror_y * lf).norm() <= 1e-14);
  RC_ASSERT((model().foot_position(Leg::kLH, q_hind) - mirror_x * lf).norm() <= 1e-14);
  RC_ASSERT((model().foot_position(Leg::kRH, q_hind) - mirror_x * (mirror_y * lf)).norm() <= 1e-14);
  RC_ASSERT(model().within_joint_limits(Leg::kRF, q));
  RC_ASSERT(model().within_joint_limits(Leg::kLH, q_hind));
}

BOOST_AUTO_TEST_CASE(bodies_form_the_documented_tree) {
  const auto bodies = model().bodies();
  BOOST_TEST(bodies[0].parent == -1);
  BOOST_TEST(bodies[0].joint == -1);
  for (Leg leg : sm::kAllLegs)
    for (int j = 0; j < 3; ++j) {
      const sm::Body& b = bodies[sm::body_index(leg, j)];
      BOOST_TEST(b.parent == (j == 0 ? 0 : sm::body_index(leg, j - 1)));
      BOOST_TEST(b.joint == sm::joint_index(leg, j));
      BOOST_TEST((b.axis_joint - Vec3::UnitZ()).norm() == 0.0);
      BOOST_TEST((b.R_parent_joint -
                  sm::rotation_from_rpy(model().parameters().legs[static_cast<int>(leg)].joint_origin[j].rpy))
                     .norm() == 0.0);
    }
  BOOST_TEST(std::string(sm::leg_name(Leg::kLF)) == "LF");
  BOOST_TEST(std::string(sm::leg_name(Leg::kRF)) == "RF");
  BOOST_TEST(std::string(sm::leg_name(Leg::kLH)) == "LH");
  BOOST_TEST(std::string(sm::leg_name(Leg::kRH)) == "RH");
}

BOOST_AUTO_TEST_CASE(rpy_follows_the_urdf_fixed_axis_convention) {
  // R = Rz(yaw) Ry(pitch) Rx(roll): check against Eigen's AngleAxis composition.
  const Vec3 rpy(0.3, -0.7, 2.1);
  const Mat3 expected = (Eigen::AngleAxisd(rpy.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Vec3::UnitY()) *
                         Eigen::AngleAxisd(rpy.x(), Vec3::UnitX()))
                            .toRotationMatrix();
  BOOST_TEST((sm::rotation_from_rpy(rpy) - expected).cwiseAbs().maxCoeff() <= 1e-15);
}

// SW-MODEL-030: the log map agrees with Eigen's AngleAxis (through the quaternion) at every angle: the series
// below 0.05 rad, atan2 of the skew part below 90°, the quaternion beyond, and exactly at the switches.
RC_BOOST_PROP(rotation_vector_is_the_log_map_at_every_angle, ()) {
  steepwalk::testing::print_rapidcheck_configuration();
  const double ax = *rc::gen::inRange(-1000, 1001) / 1000.0;
  const double ay = *rc::gen::inRange(-1000, 1001) / 1000.0;
  const double az = *rc::gen::inRange(-1000, 1001) / 1000.0;
  RC_PRE(ax * ax + ay * ay + az * az > 1e-6);
  const Vec3 axis = Vec3(ax, ay, az).normalized();
  // Angles from 1e-12 rad to π, denser near the switches (0.05 rad, π/2) and near 0 and π.
  const int kind = *rc::gen::inRange(0, 5);
  const double t = *rc::gen::inRange(0, 1000001) / 1e6;
  const double pi = std::numbers::pi;
  const double angle = kind == 0   ? std::pow(10.0, -12.0 + 10.0 * t)  // 1e-12 … 1e-2
                       : kind == 1 ? 0.05 + (t - 0.5) * 1e-3
                       : kind == 2 ? pi / 2 + (t - 0.5) * 1e-3
                       : kind == 3 ? pi - std::pow(10.0, -9.0 + 8.0 * t)
                                   : t * pi;
  const Mat3 R = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
  const Vec3 e = sm::rotation_vector(R);
  const Eigen::AngleAxisd ref(R);
  const Vec3 expected = ref.angle() * ref.axis();
  // Near π, ±axis·π are the same rotation: compare the rotations there, the vectors elsewhere.
  if (angle < pi - 1e-6) {
    RC_ASSERT((e - expected).norm() <= 1e-12);
  } else {
    RC_ASSERT((Eigen::AngleAxisd(e.norm(), e.normalized()).toRotationMatrix() - R).norm() <= 1e-9);
  }
  RC_ASSERT((e - angle * axis).norm() <= 1e-9 || angle > pi - 1e-6);
}

BOOST_AUTO_TEST_CASE(rotation_vector_of_the_identity_is_zero) {
  BOOST_TEST(sm::rotation_vector(Mat3::Identity()).norm() == 0.0);
  const Mat3 half = Eigen::AngleAxisd(std::numbers::pi, Vec3::UnitY()).toRotationMatrix();
  BOOST_TEST(std::abs(sm::rotation_vector(half).norm() - std::numbers::pi) < 1e-12);
}
