// The whole-body controller tick: desired wrench (eq. 3–5), torque map (eq. 9) against finite differences of the
// virtual work, stance references (Sec. 3.1), swing impedance, output protection, QP-failure fallback, rates,
// invalid input, and the allocation-free tick.
#define BOOST_TEST_MODULE control_wbc
#include <boost/test/unit_test.hpp>

#include "alloc_guard.hpp"
#include "control_test_support.hpp"

#include <steepwalk/control/whole_body_controller.hpp>

#include <Eigen/Geometry>

#include <draw.hpp>

#include <cmath>
#include <limits>
#include <random>

namespace {

using namespace steepwalk::control;
using namespace steepwalk::control::test;
using steepwalk::test::draw_vec2;
using steepwalk::test::draw_vec3;
using steepwalk::model::kAllLegs;
using steepwalk::model::HyqModel;

Mat3 rot(double angle, const Vec3& axis) { return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix(); }

// A seeded random perturbation of the standing input: base pose and velocity, joint angles and rates, normals.
ControlInput perturbed(const WholeBodyController& wbc, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  ControlInput in = wbc.standing_input();
  const Vec3 axis = draw_vec3(u, rng);
  in.R_WB = rot(0.2 * std::abs(u(rng)) + 0.01, axis);
  in.base_pos_W += draw_vec3(u, rng, 0.1, 0.1, 0.03);
  in.base_vel_W = draw_vec3(u, rng, 0.1, 0.1, 0.1);
  in.omega_W = draw_vec3(u, rng, 0.2, 0.2, 0.2);
  for (int j = 0; j < 12; ++j) {
    in.q[j] += 0.1 * u(rng);
    in.qd[j] = 0.3 * u(rng);
  }
  for (auto& n : in.normal_W) {
    const Eigen::Vector2d t = draw_vec2(u, rng);
    n = (Vec3::UnitZ() + 0.3 * Vec3(t.x(), t.y(), 0.0)).normalized();
  }
  in.mu = {0.8, 0.8, 0.8, 0.8};
  return in;
}

}  // namespace

BOOST_AUTO_TEST_CASE(desired_wrench_is_eq3_eq4_times_m_and_inertia) {
  const ControllerConfig cfg;
  const double m = 84.756;
  const Mat3 I = (Mat3() << 4.0, 0.1, -0.2, 0.1, 11.0, 0.05, -0.2, 0.05, 13.0).finished();
  CentroidalState s;
  CentroidalReference r;
  s.R_WB = rot(0.3, Vec3(0, 0, 1));
  // At rest on target: b = [−m g_W; 0].
  r.R_WB = s.R_WB;
  Vec6 b = desired_wrench(cfg, m, I, s, r);
  BOOST_TEST((b.head<3>() - Vec3(0, 0, m * 9.81)).norm() < 1e-12);
  BOOST_TEST(b.tail<3>().norm() < 1e-12);
  // Each term separately.
  s.com_W = Vec3(0.1, -0.2, 0.55);
  r.com_W = Vec3(0.12, -0.25, 0.6);
  s.com_vel_W = Vec3(0.3, 0.1, -0.2);
  r.com_vel_W = Vec3(0.1, 0.2, 0.3);
  r.com_acc_W = Vec3(0.5, -0.5, 1.0);
  const Vec3 axis = Vec3(0.3, -0.5, 0.8).normalized();
  r.R_WB = rot(0.25, axis) * s.R_WB;  // the desired base is the actual one turned by 0.25 rad about axis, in W
  s.omega_W = Vec3(0.1, 0.2, -0.3);
  r.omega_W = Vec3(-0.1, 0.0, 0.2);
  r.omega_dot_W = Vec3(1.0, -2.0, 0.5);
  b = desired_wrench(cfg, m, I, s, r);
  const Vec3 f = cfg.kp_com.cwiseProduct(r.com_W - s.com_W) + cfg.kd_com.cwiseProduct(r.com_vel_W - s.com_vel_W) +
                 m * (r.com_acc_W - Vec3(0, 0, -9.81));
  const Vec3 t = cfg.kp_base.cwiseProduct(0.25 * axis) + cfg.kd_base.cwiseProduct(r.omega_W - s.omega_W) + I * r.omega_dot_W;
  BOOST_TEST((b.head<3>() - f).norm() < 1e-9);
  BOOST_TEST((b.tail<3>() - t).norm() < 1e-9);
  // K_dcom,z = 0 (Table 1): a vertical velocity error gives no force.
  CentroidalState s2 = s;
  s2.com_vel_W.z() += 1.0;
  BOOST_TEST(std::abs(desired_wrench(cfg, m, I, s2, r)[2] - b[2]) < 1e-9);
}

BOOST_AUTO_TEST_CASE(rotation_vector_is_the_inverse_of_angle_axis) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 200; ++k) {
    const Vec3 axis = draw_vec3(u, rng).normalized();
    const double angle = (k < 5) ? 1e-9 * k : (k < 10 ? std::numbers::pi - 1e-7 * (k - 5) : std::abs(u(rng)) * 3.1);
    const Vec3 e = rotation_vector(rot(angle, axis));
    BOOST_TEST((e - angle * axis).norm() < 1e-8);
  }
}

BOOST_AUTO_TEST_CASE(centroidal_map_uses_contact_points_relative_to_the_com) {
  ControllerConfig cfg;
  cfg.com_offset_B = Vec3(0.03, -0.01, -0.02);  // a parameter (Sec. 5.2), not the model's value
  WholeBodyController wbc(cfg, steepwalk::test::hyq());
  std::mt19937 rng(11);
  ControlInput in = perturbed(wbc, rng);
  ControlOutput out;
  wbc.compute(in, out);
  BOOST_REQUIRE(out.qp_status == steepwalk::qp::Status::kSolved);
  const Vec3 com_W = in.base_pos_W + in.R_WB * *cfg.com_offset_B;
  const auto& A = wbc.grf_optimizer().centroidal_map();
  int k = 0;
  for (Leg l : kAllLegs) {
    const Vec3 p = contact_point_W(wbc, in, l) - com_W;  // sphere centre − r·n, minus the CoM
    const Mat3 blk = A.block<3, 3>(3, 3 * k);
    const Vec3 v(0.3, -0.7, 1.1);
    BOOST_TEST((blk * v - p.cross(v)).norm() < 1e-12);
    BOOST_TEST((A.block<3, 3>(0, 3 * k) - Mat3::Identity()).norm() == 0.0);
    ++k;
  }
  // The applied forces give the reported wrench about the CoM.
  Vec6 w = Vec6::Zero();
  for (Leg l : kAllLegs) {
    const Vec3& f = out.grf_W[static_cast<std::size_t>(l)];
    w.head<3>() += f;
    w.tail<3>() += (contact_point_W(wbc, in, l) - com_W).cross(f);
  }
  BOOST_TEST((w - out.wrench_achieved).norm() < 1e-9 * (1.0 + w.norm()));
  BOOST_TEST(std::abs((out.wrench_achieved - out.wrench_desired).norm() - out.wrench_residual) < 1e-9);
}

// τ_ff = g_leg − J_iᵀ f_i (eq. 9 plus the leg's own gravity, config stance_leg_gravity) is the gradient of
// V(q) = U_leg(q) − f_iᵀ p_W(q): U_leg the potential energy of the leg's three links (m_k 9.81 z_k of their CoMs in W),
// p_W the lowerleg point that touches the ground, fixed in the lowerleg frame, f_i the applied force (W). With
// stance_leg_gravity off, U_leg drops out (eq. 9 as printed). Checked against central differences of V computed
// from the model's body poses and link inertias only.
BOOST_AUTO_TEST_CASE(torque_map_matches_finite_differences_of_virtual_work) {
 for (const bool leg_gravity : {true, false}) {
  ControllerConfig cfg;
  cfg.stance_leg_gravity = leg_gravity;
  WholeBodyController wbc(cfg, steepwalk::test::hyq());
  const HyqModel& m = wbc.model();
  std::mt19937 rng(3);
  for (int trial = 0; trial < 10; ++trial) {
    const ControlInput in = perturbed(wbc, rng);
    ControlOutput out;
    wbc.reset();
    wbc.compute(in, out);
    BOOST_REQUIRE(out.qp_status == steepwalk::qp::Status::kSolved);
    std::array<Mat3, 13> R;
    std::array<Vec3, 13> p;
    m.body_poses(in.q, R, p);
    for (Leg l : kAllLegs) {
      const int leg = static_cast<int>(l);
      const int body = steepwalk::model::body_index(l, 2);
      const Vec3 n_B = in.R_WB.transpose() * in.normal_W[static_cast<std::size_t>(leg)];
      const Vec3 contact_B = m.contact_point(l, steepwalk::model::leg_joints(in.q, l), n_B);
      const Vec3 local = R[static_cast<std::size_t>(body)].transpose() * (contact_B - p[static_cast<std::size_t>(body)]);
      const Vec3 f = out.grf_W[static_cast<std::size_t>(leg)];
      BOOST_TEST(f.norm() > 1.0);
      auto V = [&](const JointVector& q) {
        std::array<Mat3, 13> Rq;
        std::array<Vec3, 13> pq;
        m.body_poses(q, Rq, pq);
        const Vec3 pt = pq[static_cast<std::size_t>(body)] + Rq[static_cast<std::size_t>(body)] * local;
        double U = 0.0;
        for (int k = 0; k < 3 && leg_gravity; ++k) {
          const std::size_t b = static_cast<std::size_t>(steepwalk::model::body_index(l, k));
          const auto& I = m.bodies()[b].inertia;
          U += I.mass * 9.81 * (in.base_pos_W + in.R_WB * (pq[b] + Rq[b] * I.com)).z();
        }
        return f.dot(in.base_pos_W + in.R_WB * pt) - U;
      };
      for (int j = 0; j < 3; ++j) {
        const double h = 1e-6;
        JointVector qp = in.q, qm = in.q;
        qp[3 * leg + j] += h;
        qm[3 * leg + j] -= h;
        const double dV = (V(qp) - V(qm)) / (2 * h);
        BOOST_TEST(std::abs(out.tau_ff[3 * leg + j] - (-dV)) < 1e-6 * (1.0 + std::abs(dV)),
                   "leg " << leg << " joint " << j << ": tau_ff " << out.tau_ff[3 * leg + j] << " vs " << -dV
                          << " (leg gravity " << leg_gravity << ")");
      }
    }
  }
 }
}

// Sec. 3.1: the stance references place a world-fixed foot where it is, for any desired base pose; their rates are
// the time derivative of the references (the corrected eq. 11).
BOOST_AUTO_TEST_CASE(stance_references_keep_world_fixed_feet_fixed) {
  WholeBodyController wbc{steepwalk::test::default_config<steepwalk::control::ControllerConfig>(), steepwalk::test::hyq()};
  const HyqModel& m = wbc.model();
  ControlInput in = wbc.standing_input();
  ControlOutput out;
  wbc.compute(in, out);
  std::array<Vec3, 4> anchor{};
  for (Leg l : kAllLegs) {
    anchor[static_cast<std::size_t>(l)] = in.base_pos_W + m.foot_position(l, steepwalk::model::leg_joints(in.q, l));
    BOOST_TEST((wbc.stance_anchor_W(l) - anchor[static_cast<std::size_t>(l)]).norm() < 1e-12);
  }
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    const Vec3 dx = draw_vec3(u, rng, 0.05, 0.05, 0.04);
    const Vec3 axis = draw_vec3(u, rng);
    const double ang = 0.15 * std::abs(u(rng));
    const Vec3 vel = draw_vec3(u, rng, 0.1, 0.1, 0.1);
    const Vec3 om = draw_vec3(u, rng, 0.2, 0.2, 0.2);
    auto refs = [&](double t, ControlOutput& o) {
      ControlInput k = in;  // the measured state stays put; only the desired base pose moves
      k.desired.com_W = in.desired.com_W + dx + t * vel;
      k.desired.R_WB = rot(t * om.norm() + 1e-300, om) * rot(ang, axis);
      k.desired.com_vel_W = vel;
      k.desired.omega_W = om;
      wbc.compute(k, o);
      return k;
    };
    ControlOutput o0, op, om_;
    const ControlInput k0 = refs(0.0, o0);
    for (Leg l : kAllLegs) {
      const std::size_t i = static_cast<std::size_t>(l);
      BOOST_REQUIRE_EQUAL(o0.faults & kFaultReferenceIk, 0u);
      const Vec3 foot_B = m.foot_position(l, o0.q_ref.segment<3>(3 * static_cast<int>(i)));
      const Vec3 foot_W = k0.desired.com_W + k0.desired.R_WB * (foot_B - wbc.com_offset_B());
      BOOST_TEST((foot_W - anchor[i]).norm() < 1e-9, "leg " << i << " moved by " << (foot_W - anchor[i]).norm());
    }
    const double h = 1e-6;
    refs(h, op);
    refs(-h, om_);
    const JointVector qd_fd = (op.q_ref - om_.q_ref) / (2 * h);
    BOOST_TEST((qd_fd - o0.qd_ref).norm() < 1e-5 * (1.0 + qd_fd.norm()));
  }
}

// Stance PD (eq. 10) acts around the references; with swing_gains = joint_pd (Table 1 as printed) swing legs get
// K_sw, D_sw plus their own gravity torques (the default inertia-scaled law: control_swing_test.cpp).
BOOST_AUTO_TEST_CASE(stance_pd_and_swing_impedance) {
  ControllerConfig cfg;
  cfg.swing_gains = SwingGains::kJointPd;
  cfg.swing_feedforward = false;
  cfg.torque_slew_limit_Nm_per_s = std::numeric_limits<double>::infinity();
  WholeBodyController wbc(cfg, steepwalk::test::hyq());
  ControlInput in = wbc.standing_input();
  in.stance = {true, true, true, false};  // RH swings
  in.q_swing_ref = in.q;
  const int rh = 9;
  in.q_swing_ref.segment<3>(rh) += Vec3(0.05, -0.1, 0.2);
  in.qd_swing_ref.segment<3>(rh) = Vec3(0.1, 0.0, -0.2);
  in.qd.segment<3>(rh) = Vec3(-0.3, 0.2, 0.1);
  ControlOutput out;
  wbc.compute(in, out);
  const Vec3 q_leg = in.q.segment<3>(rh);
  const Vec3 g_leg = wbc.model().leg_gravity_torques(Leg::kRH, q_leg, in.R_WB.transpose() * Vec3(0, 0, -9.81));
  BOOST_TEST((out.tau_ff.segment<3>(rh) - g_leg).norm() < 1e-12);
  const Vec3 pd = 300.0 * (in.q_swing_ref.segment<3>(rh) - q_leg) + 6.0 * (in.qd_swing_ref.segment<3>(rh) - in.qd.segment<3>(rh));
  BOOST_TEST((out.tau_pd.segment<3>(rh) - pd).norm() < 1e-12);
  BOOST_TEST(out.grf_W[3].norm() == 0.0);
  BOOST_TEST(out.num_stance == 3);
  // Stance legs at their references: PD = kd (qd_ref − qd) only, and qd_ref = 0 for a still desired pose.
  for (int j = 0; j < 9; ++j) BOOST_TEST(std::abs(out.tau_pd[j] + cfg.kd_stance[j % 3] * in.qd[j]) < 1e-6);
  BOOST_TEST((out.tau - (out.tau_ff + out.tau_pd)).norm() < 1e-12);  // nothing clamped, slew off
}

BOOST_AUTO_TEST_CASE(output_is_clamped_and_slew_limited) {
  ControllerConfig cfg;
  cfg.torque_slew_limit_Nm_per_s = 5000.0;  // 5 N m per 1 ms tick
  cfg.swing_gains = SwingGains::kJointPd;   // K_sw = 300: the swing error below demands 600 N m
  WholeBodyController wbc(cfg, steepwalk::test::hyq());
  ControlInput in = wbc.standing_input();
  in.stance = {true, true, true, false};
  in.q_swing_ref = in.q;
  in.q_swing_ref.segment<3>(9) += Vec3(2.0, -2.0, 2.0);  // 600 N m demanded > 150 N m
  ControlOutput out;
  wbc.compute(in, out);  // first tick: no previous command, no slew limit
  for (int j = 9; j < 12; ++j) {
    BOOST_TEST(out.saturated[static_cast<std::size_t>(j)]);
    BOOST_TEST(std::abs(out.tau[j]) == out.tau_max[j]);
    BOOST_TEST(std::abs(out.tau_ff[j] + out.tau_pd[j]) > out.tau_max[j]);
  }
  BOOST_TEST((out.faults & kFaultTorqueSaturation) != 0u);
  BOOST_TEST(wbc.counters().saturated_ticks == 1u);
  // Jump the demand to the other side: the command moves by at most 5 N m per tick.
  JointVector prev = out.tau;
  in.q_swing_ref.segment<3>(9) = in.q.segment<3>(9) - Vec3(2.0, -2.0, 2.0);
  for (int k = 0; k < 10; ++k) {
    wbc.compute(in, out);
    BOOST_TEST((out.tau - prev).cwiseAbs().maxCoeff() <= 5.0 + 1e-12);
    BOOST_TEST(out.slew_limited);
    for (int j = 0; j < 12; ++j) BOOST_TEST(std::abs(out.tau[j]) <= out.tau_max[j]);
    prev = out.tau;
  }
}

// Injected QP failure: crossing normal-force bounds on one leg (the QP rejects lo > hi).
BOOST_AUTO_TEST_CASE(qp_failure_falls_back_degrades_counts_and_halts) {
  ControllerConfig cfg;
  cfg.max_fallback_ticks = 5;
  WholeBodyController wbc(cfg, steepwalk::test::hyq());
  const ControlInput good = groove_input(wbc, 50.0 * std::numbers::pi / 180.0);
  ControlOutput out;
  wbc.compute(good, out);
  BOOST_REQUIRE(out.status == TickStatus::kOk);
  const auto certified = out.grf_W;
  ControlInput bad = good;
  bad.f_min_N[1] = 500.0;
  bad.f_max_N[1] = 100.0;
  for (int k = 1; k <= 7; ++k) {
    wbc.compute(bad, out);
    BOOST_TEST(out.status == TickStatus::kDegraded);
    BOOST_TEST(out.fallback);
    BOOST_TEST(out.qp_status != steepwalk::qp::Status::kSolved);
    BOOST_TEST((out.faults & kFaultQpFallback) != 0u);
    BOOST_TEST(out.consecutive_fallbacks == k);
    BOOST_TEST(wbc.counters().fallbacks == static_cast<std::uint64_t>(k));
    BOOST_TEST(out.halt == (k >= 5));
    BOOST_TEST(((out.faults & kFaultHalt) != 0u) == (k >= 5));
    BOOST_TEST(out.tau.allFinite());
    for (Leg l : kAllLegs) {
      const std::size_t i = static_cast<std::size_t>(l);
      BOOST_TEST(out.grf_W[i].allFinite());
      // Legs with consistent bounds keep their certified force (it lies in the unchanged cone); RF's normal force is
      // clamped to its f_max.
      if (i != 1) BOOST_TEST((out.grf_W[i] - certified[i]).norm() < 1e-9 * (1.0 + certified[i].norm()));
    }
    BOOST_TEST(std::abs(good.normal_W[1].dot(out.grf_W[1])) <= 100.0 + 1e-9);
  }
  BOOST_TEST(wbc.counters().halts == 1u);
  // A good problem is certified again, but the halt stays latched until cleared.
  wbc.compute(good, out);
  BOOST_TEST(!out.fallback);
  BOOST_TEST(out.consecutive_fallbacks == 0);
  BOOST_TEST(out.status == TickStatus::kDegraded);
  BOOST_TEST((out.faults & kFaultHalt) != 0u);
  wbc.clear_halt();
  wbc.compute(good, out);
  BOOST_TEST(out.status == TickStatus::kOk);
  BOOST_TEST(out.faults == 0u);
}

// Injected QP failure through the iteration cap: one active-set iteration cannot solve the groove problem from a
// cold start; the first tick has no certified forces, so the fallback is b's force shared equally and projected.
BOOST_AUTO_TEST_CASE(max_iterations_without_history_uses_projected_share) {
  ControllerConfig cfg;
  cfg.qp_max_iterations = 1;
  WholeBodyController wbc(cfg, steepwalk::test::hyq());
  const ControlInput in = groove_input(wbc, 50.0 * std::numbers::pi / 180.0);
  ControlOutput out;
  wbc.compute(in, out);
  BOOST_TEST(out.qp_status == steepwalk::qp::Status::kMaxIterations);
  BOOST_TEST(out.status == TickStatus::kDegraded);
  BOOST_TEST(out.fallback);
  for (Leg l : kAllLegs) {
    const std::size_t i = static_cast<std::size_t>(l);
    BOOST_TEST(out.grf_W[i].allFinite());
    BOOST_TEST(out.cone_margin_N[i] >= -1e-9);  // re-projected: inside its cone and bounds
  }
  BOOST_TEST(out.tau.allFinite());
}

// Remark 4: on walls too steep for μ the QP still "succeeds" but cannot produce b; the residual fault follows.
BOOST_AUTO_TEST_CASE(large_wrench_residual_is_a_fault) {
  ControllerConfig cfg;
  cfg.wrench_residual_ticks = 3;
  WholeBodyController wbc(cfg, steepwalk::test::hyq());
  // A single 50° slope (every foot on the same wall, so no wall pushes against another) and μ = 0.05: the
  // friction pyramids cannot hold the weight. (The V-groove itself could hold it with μ = 0: its walls push
  // against each other.)
  ControlInput in = groove_input(wbc, 50.0 * std::numbers::pi / 180.0);
  for (auto& n : in.normal_W) n = groove_normal(50.0 * std::numbers::pi / 180.0, true);
  in.mu = {0.05, 0.05, 0.05, 0.05};
  ControlOutput out;
  for (int k = 1; k <= 4; ++k) {
    wbc.compute(in, out);
    BOOST_TEST(out.qp_status == steepwalk::qp::Status::kSolved);
    BOOST_TEST(out.wrench_residual > cfg.wrench_residual_threshold * wbc.mass_kg() * 9.81);
    BOOST_TEST(((out.faults & kFaultWrenchResidual) != 0u) == (k >= 3));
    BOOST_TEST((out.status == TickStatus::kDegraded) == (k >= 3));
  }
}

BOOST_AUTO_TEST_CASE(invalid_input_gives_damping_only) {
  WholeBodyController wbc{steepwalk::test::default_config<steepwalk::control::ControllerConfig>(), steepwalk::test::hyq()};
  ControlInput in = wbc.standing_input();
  in.qd.setConstant(0.5);
  ControlOutput out;
  auto expect_damping = [&](const ControlInput& k) {
    wbc.compute(k, out);
    BOOST_TEST(out.status == TickStatus::kInvalidInput);
    BOOST_TEST((out.faults & kFaultInvalidInput) != 0u);
    BOOST_TEST(out.tau.allFinite());
    for (int j = 0; j < 12; ++j)
      BOOST_TEST(out.tau[j] == (std::isfinite(k.qd[j]) ? -wbc.config().kd_stance[j % 3] * k.qd[j] : 0.0));
  };
  ControlInput k = in;
  k.q[4] = std::numeric_limits<double>::quiet_NaN();
  expect_damping(k);
  k = in;
  k.qd[2] = std::numeric_limits<double>::infinity();
  expect_damping(k);
  k = in;
  k.normal_W[0] = Vec3(0, 0, 2);
  expect_damping(k);
  k = in;
  k.mu[3] = 0.0;
  expect_damping(k);
  k = in;
  k.R_WB(0, 0) = 1.5;
  expect_damping(k);
  k = in;
  k.desired.com_acc_W.x() = std::numeric_limits<double>::quiet_NaN();
  expect_damping(k);
  BOOST_TEST(wbc.counters().invalid_inputs == 6u);
  // A swing leg's normal is not used and not checked.
  k = in;
  k.stance[2] = false;
  k.normal_W[2] = Vec3::Zero();
  wbc.compute(k, out);
  BOOST_TEST(out.status == TickStatus::kOk);
}

BOOST_AUTO_TEST_CASE(wbc_at_133_hz_with_pd_at_1_khz) {
  ControllerConfig cfg;
  cfg.wbc_rate_hz = 133.0;
  WholeBodyController wbc(cfg, steepwalk::test::hyq());
  ControlInput in = wbc.standing_input();
  ControlOutput out;
  int updates = 0;
  JointVector prev_pd = JointVector::Zero();
  int pd_changes = 0;
  for (int k = 0; k < 1000; ++k) {
    in.qd.setConstant(1e-3 * k);  // the PD sees a new state every tick
    wbc.compute(in, out);
    updates += out.wbc_updated ? 1 : 0;
    pd_changes += (out.tau_pd - prev_pd).norm() > 0.0 ? 1 : 0;
    prev_pd = out.tau_pd;
    BOOST_TEST(out.status == TickStatus::kOk);
    BOOST_TEST(out.qp_status == steepwalk::qp::Status::kSolved);
  }
  BOOST_TEST(std::abs(updates - 133) <= 1);
  BOOST_TEST(pd_changes == 1000);
  // A stance change forces an update at once.
  in.stance[3] = false;
  wbc.compute(in, out);
  BOOST_TEST(out.wbc_updated);
  BOOST_TEST(out.grf_W[3].norm() == 0.0);
}

// Torque limits as hard QP rows (off by default): with limits low enough to bind, the rows keep |J_iᵀ f_i| ≤ τ_max.
BOOST_AUTO_TEST_CASE(torque_limit_rows_bind_only_when_needed) {
  steepwalk::model::ModelParameters p = steepwalk::model::ModelParameters::hyq();
  for (auto& leg : p.legs) leg.effort_limit_Nm = Vec3(150.0, 150.0, 150.0);
  const HyqModel strong(p);
  for (auto& leg : p.legs) leg.effort_limit_Nm = Vec3(150.0, 150.0, 45.0);
  const HyqModel weak(p);
  ControllerConfig cfg;
  cfg.torque_limit_constraints = true;
  ControlOutput out;
  {
    WholeBodyController wbc(cfg, strong);
    wbc.compute(groove_input(wbc, 50.0 * std::numbers::pi / 180.0), out);
    BOOST_TEST(out.qp_status == steepwalk::qp::Status::kSolved);
    BOOST_TEST(!out.qp_torque_rows_used);  // nothing binds: the 20-row fast path answered
  }
  ControllerConfig off = cfg;
  off.torque_limit_constraints = false;
  WholeBodyController without(off, weak);
  const ControlInput in = groove_input(without, 50.0 * std::numbers::pi / 180.0);
  without.compute(in, out);
  const double excess = (out.tau_ff.cwiseAbs() - out.tau_max).maxCoeff();
  BOOST_TEST_MESSAGE("largest |tau_ff| - tau_max without rows: " << excess);
  BOOST_REQUIRE(excess > 0.0);  // the scene needs the rows
  WholeBodyController with(cfg, weak);
  std::array<Vec3, 4> first{};
  for (int tick = 0; tick < 5; ++tick) {  // tick 0: both stages; later ticks: the full problem directly (warm)
    with.compute(in, out);
    BOOST_TEST(out.qp_status == steepwalk::qp::Status::kSolved);
    BOOST_TEST(out.qp_torque_rows_used);
    // The rows keep torque_limit_row_fraction of τ_max (headroom for the feedback), not τ_max itself.
    for (int j = 0; j < 12; ++j)
      BOOST_TEST(std::abs(out.tau_ff[j]) <= cfg.torque_limit_row_fraction * out.tau_max[j] * (1.0 + 1e-9));
    if (tick == 0) first = out.grf_W;
    for (std::size_t i = 0; i < 4; ++i) BOOST_TEST((out.grf_W[i] - first[i]).norm() < 1e-9 * (1.0 + first[i].norm()));
  }
}

// compute() allocates nothing: a sequence of ticks through every path (stance changes, 3 and 4 feet, fallback,
// invalid input, torque-limit rows, reduced WBC rate) under the allocation guard.
BOOST_AUTO_TEST_CASE(tick_allocates_nothing) {
  for (const bool rows : {false, true}) {
    ControllerConfig cfg;
    cfg.torque_limit_constraints = rows;
    cfg.wbc_rate_hz = rows ? 133.0 : 1000.0;
    steepwalk::model::ModelParameters p = steepwalk::model::ModelParameters::hyq();
    for (auto& leg : p.legs) leg.effort_limit_Nm = Vec3(150.0, 150.0, 45.0);
    const HyqModel model(p);
    WholeBodyController wbc(cfg, model);
    const ControlInput groove = groove_input(wbc, 50.0 * std::numbers::pi / 180.0);
    std::array<ControlInput, 6> inputs{groove, groove, groove, groove, groove, groove};
    inputs[1].stance[3] = false;
    inputs[2].stance[0] = false;
    inputs[3].f_min_N[1] = 500.0;
    inputs[3].f_max_N[1] = 10.0;
    inputs[4].q[0] = std::numeric_limits<double>::quiet_NaN();
    inputs[5].stance = {false, false, true, true};
    ControlOutput out;
    for (const auto& k : inputs) wbc.compute(k, out);  // warm-up
    steepwalk::testing::AllocationGuard guard;
    for (int rep = 0; rep < 20; ++rep)
      for (const auto& k : inputs) wbc.compute(k, out);
    const auto counts = guard.stop();
    BOOST_TEST(counts.total() == 0u, "allocations: news " << counts.news << " mallocs " << counts.mallocs);
  }
}
