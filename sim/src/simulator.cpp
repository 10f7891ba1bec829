#include "steepwalk/sim/simulator.hpp"

#include "steepwalk/sim/integrator.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>

namespace steepwalk::sim {
namespace {

[[noreturn]] void fail(const std::string& what) { throw std::invalid_argument("steepwalk::sim::Simulator: " + what); }

void check_non_negative(double v, const char* name) {
  if (!std::isfinite(v) || v < 0.0) fail(std::string(name) + " must be >= 0, got " + std::to_string(v));
}

SimulatorOptions validated(const SimulatorOptions& o) {
  if (!std::isfinite(o.control_period_s) || o.control_period_s <= 0.0)
    fail("control_period_s must be > 0, got " + std::to_string(o.control_period_s));
  if (o.substeps < 1) fail("substeps must be >= 1, got " + std::to_string(o.substeps));
  check_non_negative(o.torque_lag_s, "torque_lag_s");
  const SensorNoise& n = o.sensors;
  check_non_negative(n.q_rad, "sensors.q_rad");
  check_non_negative(n.qd_rad_s, "sensors.qd_rad_s");
  check_non_negative(n.tau_Nm, "sensors.tau_Nm");
  check_non_negative(n.gyro_rad_s, "sensors.gyro_rad_s");
  check_non_negative(n.orientation_rad, "sensors.orientation_rad");
  check_non_negative(n.acc_m_s2, "sensors.acc_m_s2");
  check_non_negative(n.q_quantum, "sensors.q_quantum");
  check_non_negative(n.qd_quantum, "sensors.qd_quantum");
  check_non_negative(n.tau_quantum, "sensors.tau_quantum");
  if (n.delay_ticks < 0 || n.delay_ticks > kMaxSensorDelayTicks)
    fail("sensors.delay_ticks must be in [0, " + std::to_string(kMaxSensorDelayTicks) + "], got " +
         std::to_string(n.delay_ticks));
  if (!n.q_bias.allFinite() || !n.qd_bias.allFinite() || !n.tau_bias.allFinite() || !n.gyro_bias.allFinite() ||
      !n.acc_bias.allFinite())
    fail("sensor biases must be finite");
  return o;
}

double quantise(double v, double quantum) noexcept { return quantum > 0.0 ? quantum * std::round(v / quantum) : v; }

}  // namespace

Simulator::Simulator(const model::HyqModel& m, const Terrain& terrain, const SimulatorOptions& options)
    : model_(m),
      options_(validated(options)),
      tree_(MultibodyTree::from_hyq(m)),
      dyn_(tree_, options_.dynamics),
      contacts_(hyq_contact_spheres(m), terrain, options_.contact, tree_.num_bodies()),
      state_(State::zero(tree_)),
      rng_(options_.seed) {
  reset_stand();
}

Simulator::~Simulator() { close_log(); }

void Simulator::reset(const State& s) {
  if (s.q.size() != tree_.num_joints() || s.u.size() != tree_.num_dofs() || !s.p_WB.allFinite() || !s.q.allFinite() ||
      !s.u.allFinite() || !s.quat_WB.coeffs().allFinite() || s.quat_WB.norm() < 1e-9)
    fail("reset: the state must be finite and sized for HyQ (12 joints, 18 velocities)");
  state_ = s;
  state_.quat_WB.normalize();
  time_ = 0.0;
  tick_ = 0;
  tau_cmd_.setZero();
  tau_applied_.setZero();
  contacts_.reset();
  rng_.seed(options_.seed);
  dyn_.kinematics(state_);
  (void)contacts_.compute(dyn_, 0.0);  // contact states of the initial pose (touchdown points for the slip)
  touched_.fill(false);
  max_slip_.fill(0.0);
  track_slip();
  sense(Vec6::Zero());
  // Until the delay line has filled, a delayed reading repeats the first frame.
  const int size = kMaxSensorDelayTicks + 1;
  const sw_sensors first = delay_line_[static_cast<std::size_t>((delay_head_ + size - 1) % size)];
  delay_line_.fill(first);
}

void Simulator::reset_stand() {
  if (contacts_.terrain().kind() == Terrain::Kind::kGroove) {
    reset_stand_groove();
    return;
  }
  const Terrain& t = contacts_.terrain();
  std::array<TerrainFeature, kMaxTerrainFeatures> f;
  Vec3 n = Vec3::UnitZ();
  Vec3 surface = Vec3(0.0, 0.0, t.height(0.0, 0.0));
  if (t.kind() == Terrain::Kind::kPlane) {
    const Vec3 above(0.0, 0.0, 100.0);
    if (t.query(above, 1e9, f) > 0) n = f[0].normal_W;  // the plane's normal; surface = the point below the origin
  }
  State s = State::zero(tree_);
  s.q = model_.parameters().default_pose;
  double foot_z_B = 0.0;
  for (model::Leg leg : model::kAllLegs)
    foot_z_B += 0.25 * model_.foot_position(leg, model::leg_joints(model_.parameters().default_pose, leg)).z();
  const double penetration = model_.total_mass() * 9.81 / (4.0 * options_.contact.stiffness_normal);
  s.quat_WB = Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), n);
  s.p_WB = surface + n * (model_.foot_radius() - penetration - foot_z_B);
  reset(s);
}

void Simulator::reset_stand_groove(double preload_m) {
  const Terrain& t = contacts_.terrain();
  if (t.kind() != Terrain::Kind::kGroove) fail("reset_stand_groove needs a groove terrain");
  if (!std::isfinite(preload_m) || preload_m < 0.0 || preload_m > 0.01)
    fail("reset_stand_groove preload must be in [0, 0.01] m, got " + std::to_string(preload_m));
  const double th = t.angle_rad();
  const model::JointVector& q0 = model_.parameters().default_pose;
  const double r = model_.foot_radius();
  State s = State::zero(tree_);
  // Base height: the default pose's foot height below the base, above the wall point under the foot.
  double base_z = 0.0;
  std::array<Vec3, model::kNumLegs> wall_point{};
  std::array<Vec3, model::kNumLegs> normal{};
  for (model::Leg leg : model::kAllLegs) {
    const Vec3 f_B = model_.foot_position(leg, model::leg_joints(q0, leg));
    const double side = f_B.y() >= 0.0 ? 1.0 : -1.0;
    const int k = static_cast<int>(leg);
    normal[k] = Vec3(0.0, -side * std::sin(th), std::cos(th));
    wall_point[k] = Vec3(f_B.x(), f_B.y(), std::abs(f_B.y()) * std::tan(th));
    base_z += 0.25 * (wall_point[k].z() + r - f_B.z());
  }
  s.p_WB = Vec3(0.0, 0.0, base_z);
  for (model::Leg leg : model::kAllLegs) {
    const int k = static_cast<int>(leg);
    const Vec3 target_B = wall_point[k] + (r - preload_m) * normal[k] - s.p_WB;
    Vec3 q_leg;
    const auto status = model_.inverse_kinematics(leg, target_B, q_leg);
    if (status != model::HyqModel::IkStatus::kOk)
      fail(std::string("reset_stand_groove: no IK solution within limits for leg ") + model::leg_name(leg) +
           " at angle " + std::to_string(th * 180.0 / 3.14159265358979323846) + " deg");
    for (int j = 0; j < 3; ++j) s.q[model::joint_index(leg, j)] = q_leg[j];
  }
  reset(s);
}

Vec3 Simulator::foot_position_W(model::Leg leg) const noexcept {
  const int b = model::body_index(leg, 2);
  return dyn_.body_position_W(b) + dyn_.body_rotation_W(b) * model_.foot_offset(leg);
}

Vec3 Simulator::foot_force_W(model::Leg leg) const noexcept { return contacts_.sphere_force_W(static_cast<int>(leg)); }

bool Simulator::foot_in_contact(model::Leg leg) const noexcept {
  const int k = static_cast<int>(leg);
  for (int f = 0; f < kMaxTerrainFeatures; ++f)
    if (contacts_.slot(k * kMaxTerrainFeatures + f).active) return true;
  return false;
}

void Simulator::track_slip() noexcept {
  for (model::Leg leg : model::kAllLegs) {
    const int k = static_cast<int>(leg);
    const ContactState* active = nullptr;
    for (int f = 0; f < kMaxTerrainFeatures; ++f) {
      const ContactState& st = contacts_.slot(k * kMaxTerrainFeatures + f);
      if (st.active && (active == nullptr || st.penetration > active->penetration)) active = &st;
    }
    if (active == nullptr) {
      touched_[k] = false;
      continue;
    }
    if (!touched_[k]) {
      touched_[k] = true;
      touchdown_W_[k] = active->point_W;
      max_slip_[k] = 0.0;
    }
    Vec3 d = active->point_W - touchdown_W_[k];
    d -= d.dot(active->normal_W) * active->normal_W;
    max_slip_[k] = std::max(max_slip_[k], d.norm());
  }
}

sw_sensors Simulator::step(const model::JointVector& tau_cmd) noexcept {
  tau_cmd_ = tau_cmd;
  model::JointVector tau_target = tau_cmd;
  for (int j = 0; j < model::kNumJoints; ++j)
    if (!std::isfinite(tau_target[j])) tau_target[j] = 0.0;  // a NaN command applies no torque
  if (options_.torque_limits) {
    for (model::Leg leg : model::kAllLegs) {
      const Vec3 lim =
          model_.torque_limits(leg, model::leg_joints(model::JointVector(state_.q), leg), options_.torque_limit_model);
      for (int j = 0; j < 3; ++j) {
        double& t = tau_target[model::joint_index(leg, j)];
        t = std::clamp(t, -lim[j], lim[j]);
      }
    }
  }
  const int n = options_.substeps;
  const double h = options_.control_period_s / n;
  const double alpha = options_.torque_lag_s > 0.0 ? 1.0 - std::exp(-h / options_.torque_lag_s) : 1.0;
  JointVec tau(model::kNumJoints);
  Vec6 udot_last = Vec6::Zero();
  for (int k = 0; k < n; ++k) {
    tau_applied_ += alpha * (tau_target - tau_applied_);
    tau = tau_applied_;
    const Vec6 u_before = state_.u.head<6>();
    // dyn_ always holds the kinematics of state_ between periods (reset() and the end of step() make them), so
    // the first substep reuses them.
    contact_euler_step(dyn_, contacts_, state_, tau, {}, h, k == 0);
    if (k == n - 1) udot_last = (state_.u.head<6>() - u_before) / h;
  }
  time_ += options_.control_period_s;
  ++tick_;
  dyn_.kinematics(state_);
  track_slip();
  sense(udot_last);
  const int d = options_.sensors.delay_ticks;
  const int size = kMaxSensorDelayTicks + 1;
  const int newest = (delay_head_ + size - 1) % size;
  const sw_sensors out = delay_line_[static_cast<std::size_t>((newest - d + size) % size)];
  if (log_ != nullptr && tick_ % log_every_ == 0) write_log_row();
  return out;
}

void Simulator::sense(const Vec6& udot_last) noexcept {
  const SensorNoise& c = options_.sensors;
  std::normal_distribution<double> normal(0.0, 1.0);
  const auto noise = [&](double sigma) { return c.enabled && sigma > 0.0 ? sigma * normal(rng_) : 0.0; };
  sw_sensors m{};
  m.time_s = time_;
  for (int j = 0; j < model::kNumJoints; ++j) {
    m.q_rad[j] = quantise(state_.q[j] + c.q_bias[j] + noise(c.q_rad), c.q_quantum);
    m.qd_rad_s[j] = quantise(state_.u[6 + j] + c.qd_bias[j] + noise(c.qd_rad_s), c.qd_quantum);
    m.tau_Nm[j] = quantise(tau_applied_[j] + c.tau_bias[j] + noise(c.tau_Nm), c.tau_quantum);
  }
  Eigen::Quaterniond quat = state_.quat_WB;
  if (c.enabled && c.orientation_rad > 0.0) {
    const Vec3 dtheta(noise(c.orientation_rad), noise(c.orientation_rad), noise(c.orientation_rad));
    if (dtheta.norm() > 0.0) quat = quat * Eigen::Quaterniond(Eigen::AngleAxisd(dtheta.norm(), dtheta.normalized()));
  }
  m.base_quat_wxyz[0] = quat.w();
  m.base_quat_wxyz[1] = quat.x();
  m.base_quat_wxyz[2] = quat.y();
  m.base_quat_wxyz[3] = quat.z();
  const Vec3 w_B = state_.u.head<3>();
  const Vec3 v_B = state_.u.segment<3>(3);
  // Specific force of the base origin in B: classical acceleration v̇_B + ω × v_B minus gravity.
  const Vec3 acc =
      Vec3(udot_last.tail<3>()) + w_B.cross(v_B) - state_.quat_WB.conjugate() * options_.dynamics.gravity_W;
  for (int k = 0; k < 3; ++k) {
    m.base_gyro_B[k] = w_B[k] + c.gyro_bias[k] + noise(c.gyro_rad_s);
    m.base_acc_B[k] = acc[k] + c.acc_bias[k] + noise(c.acc_m_s2);
  }
  delay_line_[static_cast<std::size_t>(delay_head_)] = m;
  delay_head_ = (delay_head_ + 1) % (kMaxSensorDelayTicks + 1);
}

void Simulator::open_log(const std::string& path, double rate_hz) {
  const double max_rate = 1.0 / options_.control_period_s;
  if (!std::isfinite(rate_hz) || rate_hz <= 0.0 || rate_hz > max_rate * (1.0 + 1e-9))
    fail("log rate must be in (0, " + std::to_string(max_rate) + "] Hz, got " + std::to_string(rate_hz));
  close_log();
  log_ = std::fopen(path.c_str(), "w");
  if (log_ == nullptr) fail("cannot open log file '" + path + "'");
  log_every_ = std::max(1L, std::lround(max_rate / rate_hz));
  std::fprintf(log_, "t_s,p_x,p_y,p_z,quat_w,quat_x,quat_y,quat_z,v_x_W,v_y_W,v_z_W,w_x_B,w_y_B,w_z_B");
  for (const char* name : {"q", "qd", "tau_cmd", "tau_applied"})
    for (int j = 0; j < model::kNumJoints; ++j) std::fprintf(log_, ",%s_%d", name, j);
  for (model::Leg leg : model::kAllLegs)
    std::fprintf(log_, ",f_%s_x,f_%s_y,f_%s_z,slip_%s", model::leg_name(leg), model::leg_name(leg),
                 model::leg_name(leg), model::leg_name(leg));
  std::fprintf(log_, "\n");
  write_log_row();
}

void Simulator::close_log() noexcept {
  if (log_ != nullptr) std::fclose(log_);
  log_ = nullptr;
}

void Simulator::write_log_row() noexcept {
  // std::to_chars with a precision formats exactly as printf's %.Ng / %.Nf, for a fraction of glibc's fprintf cost
  // (the row is 79 numbers, written every 10 ticks at 100 Hz); one fwrite per row.
  std::array<char, 4096> buf;
  char* p = buf.data();
  char* const end = buf.data() + buf.size();
  const auto put = [&](double v, std::chars_format fmt, int precision) {
    if (p != buf.data() && p < end) *p++ = ',';
    const std::to_chars_result r = std::to_chars(p, end, v, fmt, precision);
    if (r.ec == std::errc{}) p = r.ptr;
  };
  const auto g9 = [&](double v) { put(v, std::chars_format::general, 9); };
  const State& s = state_;
  const Vec3 v_W = s.quat_WB * Vec3(s.u.segment<3>(3));
  put(time_, std::chars_format::fixed, 6);
  for (double v : {s.p_WB.x(), s.p_WB.y(), s.p_WB.z(), s.quat_WB.w(), s.quat_WB.x(), s.quat_WB.y(), s.quat_WB.z(),
                   v_W.x(), v_W.y(), v_W.z(), s.u[0], s.u[1], s.u[2]})
    g9(v);
  for (int j = 0; j < model::kNumJoints; ++j) g9(s.q[j]);
  for (int j = 0; j < model::kNumJoints; ++j) g9(s.u[6 + j]);
  for (int j = 0; j < model::kNumJoints; ++j) g9(tau_cmd_[j]);
  for (int j = 0; j < model::kNumJoints; ++j) g9(tau_applied_[j]);
  for (model::Leg leg : model::kAllLegs) {
    const Vec3 f = foot_force_W(leg);
    g9(f.x());
    g9(f.y());
    g9(f.z());
    g9(foot_slip_m(leg));
  }
  if (p < end) *p++ = '\n';
  std::fwrite(buf.data(), 1, static_cast<std::size_t>(p - buf.data()), log_);
}

}  // namespace steepwalk::sim
