// The 1 kHz tick (tick.hpp): TickModel, TickData and the named steps of step().
#include <steepwalk/tick/tick.hpp>

#include <steepwalk/control/baselines.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace steepwalk::tick {
namespace {

// |‖n‖ − 1| accepted for a terrain normal: the whole-body controller's own input tolerance.
constexpr double kNormalTolerance = 1e-6;
constexpr double kMuMax = 10.0;

bool finite(const double* v, int n) noexcept {
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}

}  // namespace

const char* status_name(Status s) noexcept {
  switch (s) {
    case Status::kOk:
      return "ok";
    case Status::kDegraded:
      return "degraded";
    case Status::kSafeStop:
      return "safe_stop";
    case Status::kInvalidArgument:
      return "invalid_argument";
    case Status::kNotReady:
      return "not_ready";
  }
  return "unknown";
}

const char* phase_name(Phase p) noexcept {
  switch (p) {
    case Phase::kStand:
      return "stand";
    case Phase::kMoveCom:
      return "move_com";
    case Phase::kUnload:
      return "unload";
    case Phase::kSwing:
      return "swing";
    case Phase::kLoad:
      return "load";
    case Phase::kSafe:
      return "safe";
  }
  return "unknown";
}

TickModel::TickModel(const TickConfig& config)
    : config_((config.validate(), config)), robot_(config.model.parameters()) {}

TickData::TickData(const TickModel& model)
    : model_(&model),
      wbc_(model.config().controller, model.robot()),
      estimator_(model.config().estimator, model.robot()),
      safety_(model.config().safety, model.robot()),
      gait_(model.config().controller, model.config().gait, model.robot()) {
  for (auto& n : normal_W_) n = Vec3::UnitZ();
  in_ = wbc_.standing_input();
}

// The named steps of step(), each a few lines, in the order of the file comment of tick.hpp.
struct TickSteps {
  // Counts the call by its status and fault bits and stamps the status into the command.
  static Status finish(TickData& d, Command& out, Status status) noexcept {
    Counters& c = d.counters_;
    ++c.steps;
    switch (status) {
      case Status::kOk:
        ++c.status_ok;
        break;
      case Status::kDegraded:
        ++c.status_degraded;
        break;
      case Status::kSafeStop:
        ++c.status_safe_stop;
        break;
      case Status::kInvalidArgument:
        ++c.status_invalid_argument;
        break;
      case Status::kNotReady:
        ++c.status_not_ready;
        break;
    }
    for (int k = 0; k < kNumFaultBits; ++k)
      if (out.faults & (1u << k)) ++c.fault_ticks[static_cast<std::size_t>(k)];
    out.status = status;
    return status;
  }

  // τ = −D q̇ where q̇ is finite, clamped to the torque limits at q (the URDF constants where q is not finite).
  static void damping(const TickModel& m, const Sensors& s, Command& out) noexcept {
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const model::Leg l = static_cast<model::Leg>(leg);
      const Vec3 q_leg(s.q_rad[3 * leg], s.q_rad[3 * leg + 1], s.q_rad[3 * leg + 2]);
      const Vec3 lim = q_leg.allFinite() ? m.robot().torque_limits(l, q_leg)
                                         : m.robot().torque_limits(l, q_leg, model::TorqueLimitModel::kUrdfConstant);
      for (int j = 0; j < 3; ++j) {
        const double qd = s.qd_rad_s[3 * leg + j];
        const double t = std::isfinite(qd) ? -m.config().damping_Nm_s_per_rad * qd : 0.0;
        out.tau_Nm[3 * leg + j] = std::clamp(t, -lim[j], lim[j]);
      }
    }
  }

  static safety::SafetyInput safety_input(const Sensors& s, const TickData& d) noexcept {
    safety::SafetyInput si;
    si.time_s = s.time_s;
    si.q = s.q_rad.data();
    si.qd = s.qd_rad_s.data();
    si.tau = s.tau_Nm.data();
    si.quat_wxyz = s.base_quat_wxyz.data();
    si.gyro_B = s.base_gyro_B.data();
    si.acc_B = s.base_acc_B.data();
    si.controller_faults = d.prev_controller_faults_;
    si.saturated = d.prev_saturated_;
    // the gait's loaded legs; the leg of the current step (unloading, swinging or loading) is expected to change
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const std::size_t u = static_cast<std::size_t>(leg);
      si.expected_stance[u] = d.in_.stance[u] && leg != d.gait_.swing_leg();
    }
    si.contact_est = d.estimator_.state().contact;
    si.foot_slip_speed = d.estimator_.state().foot_slip_speed;
    si.no_ground = d.gait_.no_ground();
    si.estop = d.estop_;
    return si;
  }

  static void read_frame(const Sensors& s, estimation::SensorFrame& f) noexcept {
    f.time_s = s.time_s;
    for (int j = 0; j < kNumJoints; ++j) {
      f.q[j] = s.q_rad[static_cast<std::size_t>(j)];
      f.qd[j] = s.qd_rad_s[static_cast<std::size_t>(j)];
      f.tau[j] = s.tau_Nm[static_cast<std::size_t>(j)];
    }
    f.quat_WB = Eigen::Quaterniond(s.base_quat_wxyz[0], s.base_quat_wxyz[1], s.base_quat_wxyz[2], s.base_quat_wxyz[3]);
    f.gyro_B = Vec3(s.base_gyro_B[0], s.base_gyro_B[1], s.base_gyro_B[2]);
    f.acc_B = Vec3(s.base_acc_B[0], s.base_acc_B[1], s.base_acc_B[2]);
  }

  // The estimator starts standing, four feet down, where the frame puts the robot; a walk asked for before starts.
  static void initialise(const TickModel& m, TickData& d) noexcept {
    d.estimator_.set_expected_stance({true, true, true, true});
    d.estimator_.reset(d.frame_, d.normal_W_, &d.kinematics_);
    d.wbc_.reset();
    d.in_ = d.wbc_.standing_input();
    d.need_init_ = !d.estimator_.state().initialised;
    if (d.need_init_) return;
    d.gait_.reset(gait_input(m, d));
    d.stand_pending_ = false;
    d.walk_active_ = false;
    if (d.pending_walk_m_ >= 0.0) {
      const double distance = d.pending_walk_m_;
      d.pending_walk_m_ = -1.0;
      (void)walk(m, distance, d);
    }
  }

  // The measured configuration's kinematics, once per tick, for the estimator and the controller (SW-TICK-003).
  static void kinematics(const TickModel& m, TickData& d) noexcept {
    const Mat3 R_WB = estimation::StateEstimator::orientation(d.frame_);
    m.robot().kinematics(d.frame_.q, R_WB.transpose() * model::HyqModel::standard_gravity_W(), d.kinematics_);
  }

  static void estimate(const TickModel& m, const Sensors& s, TickData& d) noexcept {
    read_frame(s, d.frame_);
    kinematics(m, d);
    if (d.need_init_) {
      initialise(m, d);
    } else {
      d.estimator_.set_expected_stance(d.in_.stance);
      d.estimator_.update(d.frame_, d.normal_W_, &d.kinematics_);
    }
  }

  static gait::GaitInput gait_input(const TickModel& m, const TickData& d) noexcept {
    gait::GaitInput g;
    fill_gait_input(m, d, g);
    return g;
  }

  static void fill_gait_input(const TickModel& m, const TickData& d, gait::GaitInput& g) noexcept {
    const estimation::EstimatorState& e = d.estimator_.state();
    g.time_s = e.time_s;
    g.base_pos_W = e.base_pos_W;
    g.base_vel_W = e.base_vel_W;
    g.R_WB = e.R_WB;
    g.omega_W = e.omega_W;
    // the CoM as the whole-body controller uses it: the fixed point Bx_com of the base
    const Vec3 r = e.R_WB * d.wbc_.com_offset_B();
    g.com_W = e.base_pos_W + r;
    g.com_vel_W = e.base_vel_W + e.omega_W.cross(r);
    g.q = d.frame_.q;
    g.qd = d.frame_.qd;
    g.foot_pos_W = e.foot_pos_W;
    g.normal_force_N = e.normal_force_N;
    g.contact = e.contact;
    const bool flat = m.config().variant == control::ControllerVariant::kFlatNormals;
    for (std::size_t u = 0; u < kNumLegs; ++u) g.normal_W[u] = flat ? Vec3::UnitZ() : d.normal_W_[u];
    g.mu = d.mu_;
  }

  // Damping-only torques with the monitor's faults: the robot is not controlled this tick.
  static Status safe_stop(const TickModel& m, const Sensors& s, std::uint32_t faults, TickData& d,
                          Command& out) noexcept {
    damping(m, s, out);
    out.faults = faults | SW_FAULT_DAMPING;
    d.phase_ = Phase::kSafe;
    out.phase = d.phase_;
    d.prev_controller_faults_ = 0;
    d.prev_saturated_ = {};
    d.stand_pending_ = true;  // leaving damping restarts from a stand where the robot then is
    update_telemetry(d);
    return finish(d, out, Status::kSafeStop);
  }

  // Sec. 3: degraded → the gait halts and holds stance; back to continue → the walk the caller asked for resumes
  // from a fresh stand (the sequence goes on with the next leg, to the distance the caller asked for).
  static void plan(const TickModel& m, safety::Level level, TickData& d) noexcept {
    if (d.stand_pending_) {
      // after damping: stand where the robot now is; the walk is over
      d.wbc_.reset();
      d.gait_.reset(gait_input(m, d));
      d.walk_active_ = false;
      d.stand_pending_ = false;
    }
    const bool controller_halt = (d.prev_controller_faults_ & SW_FAULT_HALT) != 0;
    const double walked_m = d.estimator_.state().distance_walked_m;
    if (level == safety::Level::kDegraded || controller_halt) {
      if (!d.gait_.halted()) d.gait_.halt();
    } else if (d.gait_.halted() && d.gait_.phase() == gait::Phase::kStand && !d.gait_.no_ground() && d.gait_.resume()) {
      const double remaining = d.walk_end_m_ - walked_m;
      if (d.walk_active_ && remaining > 0.0 && d.gait_.walk(remaining)) {
        d.walk_end_m_ = walked_m + remaining;
      } else {
        d.walk_active_ = false;
      }
    }
    fill_gait_input(m, d, d.gait_in_);
    d.gait_.update(d.gait_in_, d.in_);
    if (d.walk_active_ && !d.gait_.walking() && d.gait_.phase() == gait::Phase::kStand && !d.gait_.halted())
      d.walk_active_ = false;
    d.phase_ = static_cast<Phase>(d.gait_.phase());
    d.swing_leg_ = d.gait_.swing_leg();
  }

  // Eq. 3–10 on the estimate, then a baseline's torque law when the variant asks for one (Sec. 4.2.4).
  static void control(const TickModel& m, TickData& d) noexcept {
    const estimation::EstimatorState& e = d.estimator_.state();
    control::ControlInput& in = d.in_;
    in.base_pos_W = e.base_pos_W;
    in.R_WB = e.R_WB;
    in.base_vel_W = e.base_vel_W;
    in.omega_W = e.omega_W;
    in.q = d.frame_.q;
    in.qd = d.frame_.qd;
    const bool flat = m.config().variant == control::ControllerVariant::kFlatNormals;
    for (std::size_t u = 0; u < kNumLegs; ++u) {
      in.normal_W[u] = flat ? Vec3::UnitZ() : d.normal_W_[u];
      in.mu[u] = d.mu_;
    }
    d.wbc_.compute(in, d.kinematics_, d.out_);
    d.counters_.qp_solves += d.out_.wbc_updated ? 1u : 0u;
    d.counters_.qp_fallbacks += d.out_.fallback && d.out_.wbc_updated ? 1u : 0u;
    control::apply_baseline(m.config().variant, m.config().baseline_gains, m.robot(), in, d.out_);
    d.prev_controller_faults_ = d.out_.faults;
    d.prev_saturated_ = d.out_.saturated;
  }

  static Status command(std::uint32_t monitor_faults, safety::Level level, TickData& d, Command& out) noexcept {
    const control::ControlOutput& o = d.out_;
    for (int j = 0; j < kNumJoints; ++j) out.tau_Nm[static_cast<std::size_t>(j)] = o.tau[j];
    out.faults = monitor_faults | o.faults;
    out.swing_leg = d.swing_leg_;
    Status status = Status::kOk;
    if (o.status == control::TickStatus::kInvalidInput) {
      out.faults |= SW_FAULT_DAMPING;  // the controller refused its input: its damping-only torques
      d.phase_ = Phase::kSafe;
      status = Status::kSafeStop;
    } else if (level == safety::Level::kDegraded || o.status == control::TickStatus::kDegraded) {
      status = Status::kDegraded;
    }
    out.phase = d.phase_;
    update_telemetry(d);
    return finish(d, out, status);
  }

  template <class V>
  static void put(std::array<double, 3>& a, const V& v) noexcept {
    for (int i = 0; i < 3; ++i) a[static_cast<std::size_t>(i)] = v[i];
  }

  static void update_telemetry(TickData& d) noexcept {
    const estimation::EstimatorState& e = d.estimator_.state();
    const control::ControlOutput& o = d.out_;
    const control::ControlInput& in = d.in_;
    Telemetry& t = d.telemetry_;
    put(t.base_pos_W, e.base_pos_W);
    put(t.base_vel_W, e.base_vel_W);
    put(t.com_des_W, in.desired.com_W);
    put(t.com_est_W, e.com_W);
    if (d.swing_leg_ >= 0) {
      put(t.swing_foot_des_W, d.gait_.swing_foot_reference_W());
    } else {
      t.swing_foot_des_W = {};
    }
    for (std::size_t u = 0; u < kNumLegs; ++u) {
      put(t.grf_des_W[u], o.grf_W[u]);
      put(t.grf_est_W[u], e.foot_force_W[u]);
      t.contact_est[u] = e.contact[u] ? 1 : 0;
      t.stance[u] = in.stance[u] ? 1 : 0;
      t.cone_margin_N[u] = o.cone_margin_N[u];
      t.f_max_N[u] = in.f_max_N[u];
    }
    t.qp_kkt_residual = o.qp_kkt_residual;
    t.qp_status = static_cast<std::int32_t>(o.qp_status);
    t.qp_iterations = o.qp_iterations;
    t.distance_walked_m = e.distance_walked_m;
    for (int j = 0; j < kNumJoints; ++j) {
      const std::size_t u = static_cast<std::size_t>(j);
      t.tau_ff_Nm[u] = o.tau_ff[j];
      t.tau_pd_Nm[u] = o.tau_pd[j];
      t.tau_max_Nm[u] = o.tau_max[j];
      t.q_ref_rad[u] = o.q_ref[j];
    }
    for (int i = 0; i < 6; ++i) t.wrench_des[static_cast<std::size_t>(i)] = o.wrench_desired[i];
    t.wrench_residual = o.wrench_residual;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) t.R_WB[static_cast<std::size_t>(3 * r + c)] = e.R_WB(r, c);
    t.time_s = e.time_s;
  }
};

std::array<double, 3> Telemetry::base_rpy_rad() const noexcept {
  const auto R = [this](int r, int c) { return R_WB[static_cast<std::size_t>(3 * r + c)]; };
  return {std::atan2(R(2, 1), R(2, 2)), std::asin(std::clamp(-R(2, 0), -1.0, 1.0)), std::atan2(R(1, 0), R(0, 0))};
}

Status step(const TickModel& m, const Sensors& s, TickData& d, Command& out) noexcept {
  out = Command{};
  out.swing_leg = -1;
  out.phase = d.phase_;
  if (&d.model() != &m) {
    out.faults = SW_FAULT_INVALID_INPUT;  // data of another model: nothing of it may run with this one
    return TickSteps::finish(d, out, Status::kInvalidArgument);
  }
  if (!d.terrain_ok_) {
    TickSteps::damping(m, s, out);
    out.faults = SW_FAULT_NOT_READY;  // damping-only torques, but not a safe stop: nothing has failed yet
    out.phase = Phase::kStand;
    return TickSteps::finish(d, out, Status::kNotReady);
  }
  // 2. safety, on the raw frame
  const safety::SafetyDecision dec = d.safety_.check(TickSteps::safety_input(s, d));
  // 3. estimation, on every usable frame (also while damping: the odometry keeps track)
  if (dec.sensors_usable) TickSteps::estimate(m, s, d);
  if (!dec.sensors_usable || dec.level >= safety::Level::kDamping || !d.estimator_.state().initialised)
    return TickSteps::safe_stop(m, s, dec.faults, d, out);
  // 4.–6. motion generation, whole-body control, command
  TickSteps::plan(m, dec.level, d);
  TickSteps::control(m, d);
  // Background work (SW-GAIT-022): a unit of the next step's plan, in ticks whose GRF QP did not need the torque-row
  // stage (the dearest ticks, up to ≈ 2.8× the median), so that no tick carries both.
  if (!d.out_.qp_torque_rows_used) d.gait_.plan_ahead(d.gait_in_);
  return TickSteps::command(dec.faults, dec.level, d, out);
}

Status reject_step(const TickModel& /*model*/, TickData& d, Command& out) noexcept {
  out = Command{};
  out.swing_leg = -1;
  out.phase = d.phase_;
  out.faults = SW_FAULT_INVALID_INPUT;  // zero torques: no rates to damp
  return TickSteps::finish(d, out, Status::kInvalidArgument);
}

Status set_terrain(const TickModel& m, const Terrain& t, TickData& d) noexcept {
  bool ok = &d.model() == &m && std::isfinite(t.mu) && t.mu > 0.0 && t.mu <= kMuMax;
  for (std::size_t leg = 0; ok && leg < kNumLegs; ++leg) {
    const std::array<double, 3>& n = t.normal_W[leg];
    ok = finite(n.data(), 3) && std::abs(Vec3(n[0], n[1], n[2]).norm() - 1.0) <= kNormalTolerance;
  }
  if (!ok) {
    ++d.counters_.terrain_rejected;
    return Status::kInvalidArgument;  // the previous terrain (if any) stays in force
  }
  for (std::size_t leg = 0; leg < kNumLegs; ++leg)
    d.normal_W_[leg] = Vec3(t.normal_W[leg][0], t.normal_W[leg][1], t.normal_W[leg][2]);
  d.mu_ = t.mu;
  if (!d.terrain_ok_) d.need_init_ = true;  // the first terrain arms the initialisation; later ones update normals
  d.terrain_ok_ = true;
  return Status::kOk;
}

Status walk(const TickModel& m, double distance_m, TickData& d) noexcept {
  if (&d.model() != &m || !std::isfinite(distance_m) || distance_m < 0.0) return Status::kInvalidArgument;
  if (!d.terrain_ok_) return Status::kNotReady;
  if (d.safety_.level() >= safety::Level::kDamping) return Status::kNotReady;
  if (d.need_init_ || !d.estimator_.state().initialised) {
    d.pending_walk_m_ = distance_m;  // started by the first step, once the estimator knows where the robot is
    return Status::kOk;
  }
  if (d.gait_.halted() || d.gait_.no_ground()) return Status::kNotReady;
  if (!d.gait_.walk(distance_m)) return Status::kInvalidArgument;
  // a walk ends at the estimated distance (walk() extends a running walk)
  d.walk_end_m_ = (d.walk_active_ ? d.walk_end_m_ : d.estimator_.state().distance_walked_m) + distance_m;
  d.walk_active_ = true;
  return Status::kOk;
}

Status estop(const TickModel& m, TickData& d) noexcept {
  if (&d.model() != &m) return Status::kInvalidArgument;
  d.estop_ = true;
  return Status::kOk;
}

Status clear_faults(const TickModel& m, TickData& d) noexcept {
  if (&d.model() != &m) return Status::kInvalidArgument;
  if (!d.safety_.clear()) return Status::kNotReady;
  d.estop_ = false;
  d.wbc_.clear_halt();
  d.need_init_ = true;
  return Status::kOk;
}

}  // namespace steepwalk::tick
