// Leg odometry fused with the IMU, against synthetic walks built from the model alone: feet fixed in W while in
// stance, the base moving along a trajectory with sway, bob and attitude oscillations, the legs swinging one at a
// time (the static walk of Sec. 3), q from the model's IK, q̇ by finite differences of the measured q, torques
// from the known foot loads (τ = g_leg − Jᵀf), the IMU from the truth plus white noise and bias. The estimator
// never sees the truth; the test compares displacements (the estimator's world origin is its own, Sec. 4.2).
#define BOOST_TEST_MODULE estimation_odometry
#define BOOST_TEST_DYN_LINK
#include <boost/test/unit_test.hpp>

#include <draw.hpp>

#include <cstdint>
#include <random>

#include "estimation_test_support.hpp"
#include "property.hpp"

namespace se = steepwalk::estimation;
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
constexpr double kPi = std::numbers::pi;

struct WalkOptions {
  double speed_mps = 0.01;
  double distance_m = 2.5;
  double dt_s = 1e-3;
  double cycle_s = 20.0;  // one swing of every leg
  double swing_s = 1.0;
  double ramp_s = 0.25;  // load / unload ramps around the swing
  double step_height_m = 0.08;
  bool noise = true;
  double q_noise_rad = 2e-5;
  double tau_noise_Nm = 0.5;
  double orientation_noise_rad = 2e-4;
  double gyro_noise_rad_s = 5e-3;
  double acc_noise_mps2 = 0.05;
  Vec3 acc_bias_mps2 = Vec3(0.03, -0.02, 0.04);
  std::uint64_t seed = 2017;
};

struct WalkResult {
  double distance_true_m = 0.0;
  double distance_est_m = 0.0;
  double max_pos_err_m = 0.0;  // |estimated − true base displacement| over the run
  double final_pos_err_m = 0.0;
  double reset_z_err_m = 0.0;  // estimated − true base height at reset (ground at z = 0)
  double rms_vel_err_mps = 0.0;
  double rms_com_vel_err_mps = 0.0;
  double max_slip_speed_mps = 0.0;
  std::uint64_t touchdowns_true = 0;
  std::uint64_t touchdowns_est = 0;
  int ik_failures = 0;
  se::EstimatorCounters counters{};
};

// The walk's truth: base trajectory, attitude, gait timing and foot placements.
class Walk {
 public:
  explicit Walk(const WalkOptions& o) : o_(o) {
    const JointVector q0 = hyq().parameters().default_pose;
    double mean_z = 0.0;
    for (Leg leg : kAllLegs) {
      p_nom_B_[idx(leg)] = hyq().foot_position(leg, steepwalk::model::leg_joints(q0, leg));
      mean_z += p_nom_B_[idx(leg)].z() / 4.0;
    }
    b0_ = Vec3(0.3, -0.2, hyq().foot_radius() - mean_z);  // feet (sphere centres) at z = r on the ground z = 0
    h0_ = Vec3(std::cos(kYaw0), std::sin(kYaw0), 0.0);
    l0_ = Vec3(-std::sin(kYaw0), std::cos(kYaw0), 0.0);
  }
  static std::size_t idx(Leg leg) { return static_cast<std::size_t>(leg); }

  // The robot starts at rest (Sec. 4.2): the speed rises as 1 − exp(−t/τ), and sway and bob start with zero rate.
  Vec3 base_line(double t) const {
    constexpr double tau = 0.5;
    // Before t = 0 (only the initial foot placements use it) as if it had walked at full speed.
    const double s = t < 0.0 ? t : t - tau * (1.0 - std::exp(-t / tau));
    return b0_ + o_.speed_mps * s * h0_;
  }
  Vec3 base(double t) const {
    return base_line(t) + 0.01 * (1.0 - std::cos(2.0 * kPi * t / o_.cycle_s)) * l0_ +
           0.005 * (1.0 - std::cos(2.0 * kPi * t / 3.3)) * Vec3::UnitZ();
  }
  Mat3 R(double t) const {
    return steepwalk::model::rotation_from_rpy(Vec3(0.04 * std::sin(2.0 * kPi * t / 7.3),
                                                    0.03 * std::sin(2.0 * kPi * t / 5.1),
                                                    kYaw0 + 0.03 * std::sin(2.0 * kPi * t / 11.7)));
  }
  Vec3 omega_W(double t) const {
    constexpr double d = 1e-5;
    const Eigen::AngleAxisd aa(R(t + d) * R(t - d).transpose());
    return aa.axis() * aa.angle() / (2.0 * d);
  }
  Vec3 vel(double t) const {
    constexpr double d = 1e-4;
    return (base(t + d) - base(t - d)) / (2.0 * d);
  }
  Vec3 acc(double t) const {
    constexpr double d = 1e-3;
    return (base(t + d) - 2.0 * base(t) + base(t - d)) / (d * d);
  }
  Vec3 heading_at_reset() const {
    const Mat3 R0 = R(0.0);
    return Vec3(R0(0, 0), R0(1, 0), 0.0).normalized();
  }

  // Where a foot touching down at time td is placed: half a step ahead of its nominal place.
  Vec3 target(Leg leg, double td) const {
    const Vec3 p_nom_G = steepwalk::model::rotation_about_axis(Vec3::UnitZ(), kYaw0) * p_nom_B_[idx(leg)];
    Vec3 p = base_line(td) + p_nom_G + 0.5 * o_.speed_mps * o_.cycle_s * h0_;
    p.z() = hyq().foot_radius();
    return p;
  }
  double swing_offset(Leg leg) const {
    // Static-walk order LH, LF, RH, RF (Sec. 3).
    // Every foot fully loaded at t = 0 (the robot starts on four feet).
    static constexpr std::array<double, 4> kPhase{0.3, 0.8, 0.05, 0.55};  // LF, RF, LH, RH
    return kPhase[idx(leg)] * o_.cycle_s;
  }
  struct Foot {
    Vec3 pos_W;
    bool swing;
    double load;  // 0 … 1
  };
  Foot foot(Leg leg, double t) const {
    const double off = swing_offset(leg);
    const double n = std::floor((t - off) / o_.cycle_s);
    const double t_sw = off + n * o_.cycle_s;  // start of the current cycle's swing, ≤ t
    const double td = t_sw + o_.swing_s;
    if (t < td) {
      const double s = (t - t_sw) / o_.swing_s;
      const double smooth = s * s * (3.0 - 2.0 * s);
      const Vec3 from = target(leg, td - o_.cycle_s);
      const Vec3 to = target(leg, td);
      return {from + smooth * (to - from) + o_.step_height_m * std::sin(kPi * s) * Vec3::UnitZ(), true, 0.0};
    }
    const double load = std::min({1.0, (t - td) / o_.ramp_s, (t_sw + o_.cycle_s - t) / o_.ramp_s});
    return {target(leg, td), false, load};
  }
  // Touchdowns in (0, t_end] whose load ramp is complete by t_end (the estimator sees contact within it).
  std::uint64_t touchdowns(double t_end) const {
    std::uint64_t n = 0;
    for (Leg leg : kAllLegs) {
      for (double td = swing_offset(leg) + o_.swing_s; td + o_.ramp_s <= t_end; td += o_.cycle_s) ++n;
    }
    return n;
  }

 private:
  static constexpr double kYaw0 = 0.4;
  WalkOptions o_;
  std::array<Vec3, 4> p_nom_B_{};
  Vec3 b0_, h0_, l0_;
};

// Small rotation with independent normal components of standard deviation sigma (rad).
Mat3 noise_rotation(std::mt19937_64& rng, double sigma) {
  std::normal_distribution<double> n(0.0, sigma);
  const Vec3 r = steepwalk::test::draw_vec3(n, rng);
  const double a = r.norm();
  return a > 0.0 ? steepwalk::model::rotation_about_axis(r / a, a) : Mat3::Identity();
}

WalkResult run_walk(const WalkOptions& o) {
  const HyqModel& m = hyq();
  const Walk walk(o);
  const se::EstimatorConfig default_cfg{};
  se::StateEstimator est(default_cfg, m);
  std::mt19937_64 rng(o.seed);
  std::normal_distribution<double> unit(0.0, 1.0);
  const double k = o.noise ? 1.0 : 0.0;
  const auto noise3 = [&](double sigma) -> Vec3 { return steepwalk::test::draw_vec3(unit, rng) * (k * sigma); };

  const auto steps = static_cast<long>(std::llround(o.distance_m / o.speed_mps / o.dt_s));
  WalkResult res;
  JointVector q_prev = JointVector::Zero();
  Vec3 est0 = Vec3::Zero();
  Vec3 com_prev_W = Vec3::Zero();
  double vel_sq = 0.0;
  double com_vel_sq = 0.0;
  long n_vel = 0;
  std::array<Mat3, 4> R_l0{};
  std::array<bool, 4> rolling{};
  for (long i = 0; i <= steps; ++i) {
    const double t = static_cast<double>(i) * o.dt_s;
    const Mat3 R = walk.R(t);
    const Vec3 b = walk.base(t);
    JointVector q = m.parameters().default_pose;
    se::SensorFrame s;
    s.time_s = t;
    std::array<Walk::Foot, 4> feet{};
    double total_load = 0.0;
    for (Leg leg : kAllLegs) {
      feet[Walk::idx(leg)] = walk.foot(leg, t);
      total_load += feet[Walk::idx(leg)].load;
    }
    std::array<bool, 4> expected{};
    for (Leg leg : kAllLegs) {
      const Walk::Foot& ft = feet[Walk::idx(leg)];
      const std::size_t u = Walk::idx(leg);
      Vec3 q_leg;
      if (m.inverse_kinematics(leg, R.transpose() * (ft.pos_W - b), q_leg) != HyqModel::IkStatus::kOk) {
        ++res.ik_failures;
      }
      // A stance foot is a rigid sphere that rolls without slipping: its contact point stays where it touched down
      // and its centre moves by r (e × n), e the lowerleg's rotation vector since touchdown (fixed point: q ↔ e).
      Mat3 R_lB, axes_B;
      if (!ft.swing && rolling[u]) {
        for (int it = 0; it < 4; ++it) {
          m.lowerleg_orientation(leg, q_leg, R_lB, axes_B);
          const Eigen::AngleAxisd aa(Mat3(R * R_lB * R_l0[u].transpose()));
          const Vec3 centre = ft.pos_W + m.foot_radius() * (aa.angle() * aa.axis()).cross(Vec3::UnitZ());
          if (m.inverse_kinematics(leg, R.transpose() * (centre - b), q_leg) != HyqModel::IkStatus::kOk) {
            ++res.ik_failures;
          }
        }
      } else if (!ft.swing) {
        m.lowerleg_orientation(leg, q_leg, R_lB, axes_B);
        R_l0[u] = R * R_lB;  // touchdown (or the start): rolling starts here
      }
      rolling[u] = !ft.swing;
      steepwalk::model::set_leg_joints(q, leg, q_leg);
      const Vec3 f_W = Vec3(0.0, 0.0, m.total_mass() * st::kG * ft.load / total_load);
      steepwalk::model::set_leg_joints(s.tau, leg, st::leg_torques(m, leg, q_leg, R, f_W) + noise3(o.tau_noise_Nm));
      expected[Walk::idx(leg)] = !ft.swing;
    }
    for (int j = 0; j < steepwalk::model::kNumJoints; ++j) s.q[j] = q[j] + k * o.q_noise_rad * unit(rng);
    s.qd = i == 0 ? JointVector(JointVector::Zero()) : JointVector((s.q - q_prev) / o.dt_s);
    q_prev = s.q;
    s.quat_WB = Eigen::Quaterniond(R * noise_rotation(rng, k * o.orientation_noise_rad));
    s.gyro_B = R.transpose() * walk.omega_W(t) + noise3(o.gyro_noise_rad_s);
    s.acc_B = st::specific_force_B(R, walk.acc(t)) + k * o.acc_bias_mps2 + noise3(o.acc_noise_mps2);

    est.set_expected_stance(expected);
    if (i == 0) {
      est.reset(s, st::flat_normals());
      est0 = est.state().base_pos_W;
      res.reset_z_err_m = est0.z() - b.z();
    } else {
      est.update(s, st::flat_normals());
    }
    const se::EstimatorState& e = est.state();
    const double err = ((e.base_pos_W - est0) - (b - walk.base(0.0))).norm();
    res.max_pos_err_m = std::max(res.max_pos_err_m, err);
    // The true CoM from the true joint angles (the legs move it relative to the base).
    const Vec3 com_W = b + R * m.com(q);
    if (t > 0.5) {
      vel_sq += (e.base_vel_W - walk.vel(t)).squaredNorm();
      com_vel_sq += (e.com_vel_W - (com_W - com_prev_W) / o.dt_s).squaredNorm();
      ++n_vel;
      for (std::size_t l = 0; l < 4; ++l)
        res.max_slip_speed_mps = std::max(res.max_slip_speed_mps, e.foot_slip_speed[l]);
    }
    com_prev_W = com_W;
    if (i == steps) {
      res.final_pos_err_m = err;
      res.distance_true_m = (b - walk.base(0.0)).dot(walk.heading_at_reset());
      res.distance_est_m = e.distance_walked_m;
      res.touchdowns_true = walk.touchdowns(t);
    }
  }
  res.rms_vel_err_mps = std::sqrt(vel_sq / static_cast<double>(n_vel));
  res.rms_com_vel_err_mps = std::sqrt(com_vel_sq / static_cast<double>(n_vel));
  res.touchdowns_est = est.counters().touchdowns;
  res.counters = est.counters();
  BOOST_TEST_MESSAGE("walk " << o.distance_m << " m at " << o.speed_mps << " m/s, dt " << o.dt_s << " s, noise "
                             << o.noise << ": distance true " << res.distance_true_m << " est " << res.distance_est_m
                             << " (rel err " << (res.distance_est_m - res.distance_true_m) / res.distance_true_m
                             << "), max pos err " << res.max_pos_err_m << " m, final " << res.final_pos_err_m
                             << " m, reset z err " << res.reset_z_err_m << " m, rms vel err " << res.rms_vel_err_mps
                             << " m/s, rms CoM vel err " << res.rms_com_vel_err_mps << " m/s, max slip speed "
                             << res.max_slip_speed_mps << " m/s, touchdowns " << res.touchdowns_est << "/"
                             << res.touchdowns_true << ", no-stance ticks " << res.counters.no_stance_ticks);
  return res;
}

void check_walk(const WalkResult& r, double pos_bound_m, double vel_bound_mps) {
  BOOST_TEST(r.ik_failures == 0);  // the scenario itself is valid
  // The requirement: the distance walked within 2 % of the truth.
  BOOST_TEST(std::abs(r.distance_est_m - r.distance_true_m) <= 0.02 * std::abs(r.distance_true_m));
  BOOST_TEST(r.max_pos_err_m <= pos_bound_m);
  BOOST_TEST(std::abs(r.reset_z_err_m) <= 2e-3);
  BOOST_TEST(r.rms_vel_err_mps <= vel_bound_mps);
  BOOST_TEST(r.rms_com_vel_err_mps <= 2.0 * vel_bound_mps);
  BOOST_TEST(r.touchdowns_est == r.touchdowns_true);  // every touchdown re-anchored, no spurious one
  BOOST_TEST(r.counters.no_stance_ticks == 0u);
  BOOST_TEST(r.counters.rejected_frames == 0u);
}
}  // namespace

// Noise-free: the only errors are the finite-difference q̇ and the filter's lag, so the bounds are tight
// (a wrong sign or frame anywhere in the odometry shows up as centimetres).
BOOST_AUTO_TEST_CASE(noise_free_walk_is_tracked_to_the_millimetre) {
  WalkOptions o;
  o.noise = false;
  o.speed_mps = 0.05;
  o.distance_m = 0.6;
  o.cycle_s = 4.0;
  o.swing_s = 0.5;
  o.ramp_s = 0.1;
  const WalkResult r = run_walk(o);
  check_walk(r, 1e-4, 1e-4);
  BOOST_TEST(std::abs(r.distance_est_m - r.distance_true_m) <= 1e-4);
  BOOST_TEST(r.max_slip_speed_mps <= 1e-4);
}

// The groove experiment's length (Sec. 4.2: 2.5 m) at 1 cm/s sampled at 1 kHz, with sensor noise and
// accelerometer bias.
BOOST_AUTO_TEST_CASE(slow_walk_of_2p5_m_at_1_kHz) {
  const WalkResult r = run_walk(WalkOptions{});
  check_walk(r, 5e-3, 6e-3);
  BOOST_TEST(r.max_slip_speed_mps <= 0.05);  // no stance foot appears to slide
}

// Five times faster with a coarse 4 ms tick (the blends are per 1 ms, so the filter keeps its time constants).
BOOST_AUTO_TEST_CASE(faster_walk_with_a_coarse_tick) {
  WalkOptions o;
  o.speed_mps = 0.05;
  o.distance_m = 1.0;
  o.dt_s = 4e-3;
  o.cycle_s = 4.0;
  o.swing_s = 0.5;
  o.ramp_s = 0.1;
  o.seed = 77;
  const WalkResult r = run_walk(o);
  check_walk(r, 5e-3, 6e-3);
  BOOST_TEST(r.max_slip_speed_mps <= 0.05);
}
