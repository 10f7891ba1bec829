// Closed loop in the simulator (sim/, SW-SIM-040): HyQ held by a stiff joint PD on the sensor readings while the
// base is moved slowly (the stance references follow IK of the world-fixed feet), the simulator's sensor noise
// on. The estimator runs on the sensor frames only; its base displacement, velocity, foot forces and contacts
// are compared with the simulator's ground truth, on flat ground and on a 30° slope.
#define BOOST_TEST_MODULE estimation_sim_stand
#define BOOST_TEST_DYN_LINK
#include <boost/test/unit_test.hpp>

#include <numbers>

#include "estimation_test_support.hpp"
#include "steepwalk/sim/simulator.hpp"

namespace se = steepwalk::estimation;
namespace ss = steepwalk::sim;
namespace st = steepwalk::estimation::test;
using se::Mat3;
using se::Vec3;
using steepwalk::model::HyqModel;
using steepwalk::model::JointVector;
using steepwalk::model::kAllLegs;
using steepwalk::model::Leg;

namespace {
const HyqModel& hyq() {
  static const HyqModel m;
  return m;
}

se::SensorFrame to_frame(const sw_sensors& s) {
  se::SensorFrame f;
  f.time_s = s.time_s;
  for (int j = 0; j < 12; ++j) {
    f.q[j] = s.q_rad[j];
    f.qd[j] = s.qd_rad_s[j];
    f.tau[j] = s.tau_Nm[j];
  }
  f.quat_WB = Eigen::Quaterniond(s.base_quat_wxyz[0], s.base_quat_wxyz[1], s.base_quat_wxyz[2], s.base_quat_wxyz[3]);
  f.gyro_B = Vec3(s.base_gyro_B[0], s.base_gyro_B[1], s.base_gyro_B[2]);
  f.acc_B = Vec3(s.base_acc_B[0], s.base_acc_B[1], s.base_acc_B[2]);
  return f;
}

struct StandStats {
  double max_pos_err_m = 0.0;
  double max_motion_m = 0.0;
  double rms_vel_err_mps = 0.0;
  double max_force_err_N = 0.0;
  double max_normal_err_N = 0.0;
  bool all_contact = true;
  std::uint64_t rejected = 0;
};

// normal_of(foot_W) is the terrain normal under a foot; each foot's feed-forward force is along it with a
// vertical component of a quarter of the weight (flat: vertical; groove: the stand driver's wall forces, which
// need no friction).
template <typename NormalOf>
StandStats run_stand(const ss::Terrain& terrain, NormalOf normal_of, double duration_s, double sway_m) {
  const HyqModel& m = hyq();
  ss::SimulatorOptions o;
  o.sensors.enabled = true;  // the simulator's default noise (SW-SIM-044): q 1e-4 rad, q̇ 1e-2 rad/s, τ 0.5 N m, IMU …
  o.seed = 7;
  o.contact.mu_static = 1.0;  // the paper's estimated μ (Sec. 5.1): vertical feet forces hold on the 30° slope
  o.contact.mu_kinetic = 1.0;
  ss::Simulator sim(m, terrain, o);
  // Read through data(): in the Debug/ASan build the copy of State::q into a fixed-size vector trips Eigen's size
  // assertion (its runtime size is printed below; the simulator's business, reported to the lead).
  BOOST_TEST_MESSAGE("simulator State q size " << sim.state().q.size() << ", u size " << sim.state().u.size());
  const JointVector q0 = Eigen::Map<const JointVector>(sim.state().q.data());
  const Mat3 R0 = sim.state().quat_WB.toRotationMatrix();
  const Vec3 p0 = sim.state().p_WB;
  const double weight = m.total_mass() * steepwalk::model::kStandardGravity;
  JointVector tau_ff;
  std::array<Vec3, 4> feet_B{};
  std::array<Vec3, 4> normals{};
  for (Leg leg : kAllLegs) {
    const auto i = static_cast<std::size_t>(leg);
    const Vec3 q_leg = steepwalk::model::leg_joints(q0, leg);
    feet_B[i] = m.foot_position(leg, q_leg);
    normals[i] = normal_of(p0 + R0 * feet_B[i]);
    const Vec3 f_W = 0.25 * weight / normals[i].z() * normals[i];
    steepwalk::model::set_leg_joints(tau_ff, leg, st::leg_torques(m, leg, q_leg, R0, f_W));
  }
  sim.set_applied_torques(tau_ff);

  const se::EstimatorConfig default_cfg{};

  se::StateEstimator est(default_cfg, m);
  constexpr double kp = 3000.0;
  constexpr double kd = 30.0;
  StandStats r;
  sw_sensors s = sim.step(tau_ff);
  est.reset(to_frame(s), normals);
  const Vec3 est0 = est.state().base_pos_W;
  const Vec3 truth0 = sim.state().p_WB;
  const long ticks = std::lround(duration_s / o.control_period_s);
  double vel_sq = 0.0;
  long n_vel = 0;
  for (long k = 0; k < ticks; ++k) {
    // Base reference: a slow sway (4 cm, period 4 s) forward, sideways and down, feet fixed in W.
    const double t = sim.time_s();
    const double a = 0.5 * sway_m * (1.0 - std::cos(2.0 * std::numbers::pi * t / 4.0));
    const Vec3 shift_W(a, 0.5 * a, -0.5 * a);
    JointVector q_ref = q0;
    for (Leg leg : kAllLegs) {
      Vec3 q_leg;
      const Vec3 target_B = feet_B[static_cast<std::size_t>(leg)] - R0.transpose() * shift_W;
      if (m.inverse_kinematics(leg, target_B, q_leg) == HyqModel::IkStatus::kOk) {
        steepwalk::model::set_leg_joints(q_ref, leg, q_leg);
      }
    }
    JointVector tau;
    for (int j = 0; j < 12; ++j) tau[j] = tau_ff[j] + kp * (q_ref[j] - s.q_rad[j]) - kd * s.qd_rad_s[j];
    s = sim.step(tau);
    est.update(to_frame(s), normals);

    const se::EstimatorState& e = est.state();
    const Vec3 truth_disp = sim.state().p_WB - truth0;
    r.max_motion_m = std::max(r.max_motion_m, truth_disp.norm());
    r.max_pos_err_m = std::max(r.max_pos_err_m, ((e.base_pos_W - est0) - truth_disp).norm());
    const Vec3 v_W = sim.state().quat_WB * Vec3(Eigen::Map<const Vec3>(sim.state().u.data() + 3));
    vel_sq += (e.base_vel_W - v_W).squaredNorm();
    ++n_vel;
    if (t > 0.2) {  // after the first contact transient
      for (Leg leg : kAllLegs) {
        const auto i = static_cast<std::size_t>(leg);
        const Vec3 f_true = sim.foot_force_W(leg);
        r.max_force_err_N = std::max(r.max_force_err_N, (e.foot_force_W[i] - f_true).norm());
        r.max_normal_err_N = std::max(r.max_normal_err_N, std::abs(e.normal_force_N[i] - f_true.dot(normals[i])));
        r.all_contact = r.all_contact && e.contact[i];
      }
    }
  }
  r.rms_vel_err_mps = std::sqrt(vel_sq / static_cast<double>(n_vel));
  r.rejected = est.counters().rejected_frames;
  BOOST_TEST_MESSAGE("sim stand: base motion " << r.max_motion_m << " m, max displacement error " << r.max_pos_err_m
                                               << " m, rms velocity error " << r.rms_vel_err_mps
                                               << " m/s, max foot-force error " << r.max_force_err_N << " N (normal "
                                               << r.max_normal_err_N << " N)");
  return r;
}
}  // namespace

BOOST_AUTO_TEST_CASE(flat_ground) {
  const StandStats r = run_stand(
      ss::Terrain::flat(), [](const Vec3&) { return Vec3(Vec3::UnitZ()); }, 6.0, 0.04);
  BOOST_TEST(r.max_motion_m > 0.03);  // the base really moved
  BOOST_TEST(r.max_pos_err_m < 5e-3);
  BOOST_TEST(r.rms_vel_err_mps < 0.01);
  BOOST_TEST(r.max_normal_err_N < 25.0);  // observed ≈ 9 N: τ noise 0.5 N m, the 5 ms torque lag, leg dynamics
  BOOST_TEST(r.all_contact);
  BOOST_TEST(r.rejected == 0u);
}

// The paper's groove (Sec. 4.2, walls at 50°): the feet push against the walls.
BOOST_AUTO_TEST_CASE(groove_of_50_degrees) {
  const double th = 50.0 * std::numbers::pi / 180.0;
  const auto wall_normal = [th](const Vec3& foot_W) {
    const double side = foot_W.y() >= 0.0 ? 1.0 : -1.0;  // left legs on the y > 0 wall
    return Vec3(0.0, -side * std::sin(th), std::cos(th));
  };
  const StandStats r = run_stand(ss::Terrain::groove(th), wall_normal, 6.0, 0.04);
  BOOST_TEST(r.max_motion_m > 0.03);
  BOOST_TEST(r.max_pos_err_m < 5e-3);
  BOOST_TEST(r.rms_vel_err_mps < 0.01);
  BOOST_TEST(r.max_normal_err_N < 25.0);  // observed ≈ 9 N: τ noise 0.5 N m, the 5 ms torque lag, leg dynamics
  BOOST_TEST(r.all_contact);
  BOOST_TEST(r.rejected == 0u);
}
