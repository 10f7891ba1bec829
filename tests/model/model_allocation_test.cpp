// The query functions run in the 1 kHz tick: none of them may allocate. AllocationGuard counts operator new/delete
// (and malloc/free in non-sanitizer builds) and switches on Eigen's runtime no-malloc assertion.
#define BOOST_TEST_MODULE model_allocation
#define BOOST_TEST_DYN_LINK
#include <boost/test/unit_test.hpp>

#include <limits>
#include <type_traits>

#include "alloc_guard.hpp"
#include "steepwalk/model/hyq_model.hpp"

namespace sm = steepwalk::model;
using sm::HyqModel;
using sm::Leg;
using sm::Mat3;
using sm::Vec3;

namespace {
// Keeps results alive so the optimiser cannot drop the calls.
template <typename T>
void keep(const T& value) {
  asm volatile("" : : "r"(&value) : "memory");
}
}  // namespace

BOOST_AUTO_TEST_CASE(query_functions_are_noexcept) {
  const HyqModel m;
  const Vec3 v = Vec3::Zero();
  const sm::JointVector q = sm::JointVector::Zero();
  const Mat3 R = Mat3::Identity();
  std::array<Mat3, sm::kNumBodies> Rs;
  std::array<Vec3, sm::kNumBodies> ps;
  static_assert(noexcept(m.body_poses(q, Rs, ps)));
  static_assert(noexcept(m.foot_position(Leg::kLF, v)));
  static_assert(noexcept(m.contact_point(Leg::kLF, v, v)));
  static_assert(noexcept(m.foot_jacobian(Leg::kLF, v)));
  static_assert(noexcept(m.jacobian_sigma_min(Leg::kLF, v)));
  Vec3 out;
  static_assert(noexcept(m.inverse_kinematics(Leg::kLF, v, out)));
  static_assert(noexcept(m.within_joint_limits(Leg::kLF, v)));
  static_assert(noexcept(m.com(q)));
  static_assert(noexcept(m.composite_inertia(q)));
  static_assert(noexcept(m.leg_gravity_torques(Leg::kLF, v, v)));
  static_assert(noexcept(m.generalized_gravity(q, R)));
  static_assert(noexcept(m.contact_jacobian(Leg::kLF, q, R, v)));
  static_assert(noexcept(m.torque_limits(Leg::kLF, v)));
  static_assert(noexcept(HyqModel::hfe_lever_arm(0.0)));
  static_assert(noexcept(HyqModel::kfe_lever_arm(0.0)));
  BOOST_TEST(true);
}

BOOST_AUTO_TEST_CASE(query_functions_do_not_allocate) {
  sm::ModelParameters p = sm::ModelParameters::hyq();
  p.torque_limit_model = sm::TorqueLimitModel::kLeverArm;
  const HyqModel m(p);
  const sm::JointVector q = m.parameters().default_pose;
  const Mat3 R_WB = sm::rotation_about_axis(Vec3(0.0, 0.6, 0.8), 0.4);
  const Vec3 n = Vec3(0.0, -0.766, 0.643).normalized();
  std::array<Mat3, sm::kNumBodies> Rs;
  std::array<Vec3, sm::kNumBodies> ps;
  int ik_ok = 0;

  steepwalk::testing::AllocationGuard guard;
  for (int rep = 0; rep < 3; ++rep) {
    m.body_poses(q, Rs, ps);
    keep(Rs);
    keep(ps);
    for (Leg leg : sm::kAllLegs) {
      const Vec3 q_leg = sm::leg_joints(q, leg);
      const Vec3 foot = m.foot_position(leg, q_leg);
      keep(foot);
      keep(m.contact_point(leg, q_leg, n));
      keep(m.foot_jacobian(leg, q_leg));
      keep(m.jacobian_sigma_min(leg, q_leg));
      Vec3 q_ik;
      ik_ok += m.inverse_kinematics(leg, foot, q_ik) == HyqModel::IkStatus::kOk ? 1 : 0;
      keep(q_ik);
      keep(m.inverse_kinematics(leg, Vec3::Constant(std::numeric_limits<double>::quiet_NaN()), q_ik));
      keep(m.inverse_kinematics(leg, Vec3(0.0, 0.0, -3.0), q_ik));
      keep(m.within_joint_limits(leg, q_leg));
      keep(m.leg_gravity_torques(leg, q_leg, Vec3(0.0, 0.0, -9.81)));
      keep(m.contact_jacobian(leg, q, R_WB, n));
      keep(m.torque_limits(leg, q_leg));
      keep(m.torque_limits(leg, q_leg, sm::TorqueLimitModel::kUrdfConstant));
      keep(m.joint_lower(leg));
      keep(m.joint_upper(leg));
      keep(m.hip_position(leg));
    }
    keep(m.com(q));
    keep(m.composite_inertia(q));
    keep(m.generalized_gravity(q, R_WB));
    keep(m.total_mass());
    keep(HyqModel::hfe_lever_arm(0.1));
    keep(HyqModel::kfe_lever_arm(1.0));
  }
  const steepwalk::testing::AllocationCounts counts = guard.stop();

  BOOST_TEST(ik_ok == 12);  // the guarded calls did real work
  BOOST_TEST(counts.news == 0u);
  BOOST_TEST(counts.deletes == 0u);
  BOOST_TEST(counts.mallocs == 0u);
  BOOST_TEST(counts.frees == 0u);
  BOOST_TEST_MESSAGE("malloc interposed: " << steepwalk::testing::malloc_is_interposed());
}

BOOST_AUTO_TEST_CASE(the_guard_sees_an_allocation) {
  // The oracle can fail: a deliberate allocation under the guard is counted.
  steepwalk::testing::AllocationGuard guard;
  auto* p = new int(3);  // NOLINT
  keep(*p);
  delete p;
  const auto counts = guard.stop();
  BOOST_TEST(counts.news == 1u);
  BOOST_TEST(counts.deletes == 1u);
}
