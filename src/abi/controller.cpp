// The tick behind the C ABI (controller.hpp).
#include "controller.hpp"

#include <steepwalk/control/baselines.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace steepwalk::abi {
namespace {

using control::TickStatus;

// |‖n‖ − 1| accepted for a terrain normal: the whole-body controller's own input tolerance.
constexpr double kNormalTolerance = 1e-6;
constexpr double kMuMax = 10.0;

bool finite(const double* v, int n) noexcept {
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}

}  // namespace

Controller::Controller(const AbiConfig& config)
    : config_(config),
      model_((config.validate(), config.model.parameters())),
      wbc_(config.controller, model_),
      estimator_(config.estimator, model_),
      safety_(config.safety, model_),
      gait_(config.controller, config.gait, model_) {
  for (auto& n : normal_W_) n = Vec3::UnitZ();
  in_ = wbc_.standing_input();
}

int32_t Controller::set_terrain(const sw_terrain* t) noexcept {
  bool ok = t != nullptr && std::isfinite(t->mu) && t->mu > 0.0 && t->mu <= kMuMax;
  for (int leg = 0; ok && leg < kNumLegs; ++leg) {
    ok = finite(t->normal_W[leg], 3) &&
         std::abs(Vec3(t->normal_W[leg][0], t->normal_W[leg][1], t->normal_W[leg][2]).norm() - 1.0) <= kNormalTolerance;
  }
  if (!ok) {
    ++counters_.terrain_rejected;
    return SW_ERR_INVALID_ARGUMENT;  // the previous terrain (if any) stays in force
  }
  for (int leg = 0; leg < kNumLegs; ++leg)
    normal_W_[static_cast<std::size_t>(leg)] = Vec3(t->normal_W[leg][0], t->normal_W[leg][1], t->normal_W[leg][2]);
  mu_ = t->mu;
  if (!terrain_ok_) need_init_ = true;  // the first terrain arms the initialisation; later ones update normals
  terrain_ok_ = true;
  return SW_OK;
}

int32_t Controller::walk(double distance_m) noexcept {
  if (!std::isfinite(distance_m) || distance_m < 0.0) return SW_ERR_INVALID_ARGUMENT;
  if (!terrain_ok_) return SW_ERR_NOT_READY;
  if (safety_.level() >= safety::Level::kDamping) return SW_ERR_NOT_READY;
  if (need_init_ || !estimator_.state().initialised) {
    pending_walk_m_ = distance_m;  // started by the first sw_step, once the estimator knows where the robot is
    return SW_OK;
  }
  if (gait_.halted() || gait_.no_ground()) return SW_ERR_NOT_READY;
  if (!gait_.walk(distance_m)) return SW_ERR_INVALID_ARGUMENT;
  // a walk ends at the estimated distance (walk() extends a running walk)
  walk_end_m_ = (walk_active_ ? walk_end_m_ : estimator_.state().distance_walked_m) + distance_m;
  walk_active_ = true;
  return SW_OK;
}

int32_t Controller::estop() noexcept {
  estop_ = true;
  return SW_OK;
}

int32_t Controller::clear_faults() noexcept {
  if (!safety_.clear()) return SW_ERR_NOT_READY;
  estop_ = false;
  wbc_.clear_halt();
  need_init_ = true;
  return SW_OK;
}

int32_t Controller::finish(sw_command& out, int32_t status) noexcept {
  ++counters_.steps;
  switch (status) {
    case SW_OK:
      ++counters_.status_ok;
      break;
    case SW_DEGRADED:
      ++counters_.status_degraded;
      break;
    case SW_SAFE_STOP:
      ++counters_.status_safe_stop;
      break;
    case SW_ERR_INVALID_ARGUMENT:
      ++counters_.status_invalid_argument;
      break;
    default:
      ++counters_.status_not_ready;
      break;
  }
  for (int k = 0; k < SW_NUM_FAULT_BITS; ++k)
    if (out.faults & (1u << k)) ++counters_.fault_ticks[k];
  out.status = status;
  return status;
}

void Controller::damping(const sw_sensors* s, sw_command& out) noexcept {
  // τ = −D q̇ where q̇ is finite, clamped to the torque limits at q (the URDF constants where q is not finite).
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const model::Leg l = static_cast<model::Leg>(leg);
    const Vec3 q_leg(s->q_rad[3 * leg], s->q_rad[3 * leg + 1], s->q_rad[3 * leg + 2]);
    const Vec3 lim = q_leg.allFinite() ? model_.torque_limits(l, q_leg)
                                       : model_.torque_limits(l, q_leg, model::TorqueLimitModel::kUrdfConstant);
    for (int j = 0; j < 3; ++j) {
      const double qd = s->qd_rad_s[3 * leg + j];
      const double t = std::isfinite(qd) ? -config_.damping_Nm_s_per_rad * qd : 0.0;
      out.tau_Nm[3 * leg + j] = std::clamp(t, -lim[j], lim[j]);
    }
  }
}

void Controller::initialise(const estimation::SensorFrame& frame) noexcept {
  estimator_.set_expected_stance({true, true, true, true});
  estimator_.reset(frame, normal_W_);
  wbc_.reset();
  in_ = wbc_.standing_input();
  need_init_ = !estimator_.state().initialised;
  if (need_init_) return;
  gait_.reset(gait_input());
  stand_pending_ = false;
  walk_active_ = false;
  if (pending_walk_m_ >= 0.0) {
    const double d = pending_walk_m_;
    pending_walk_m_ = -1.0;
    walk(d);
  }
}

gait::GaitInput Controller::gait_input() const noexcept {
  const estimation::EstimatorState& e = estimator_.state();
  gait::GaitInput g;
  g.time_s = e.time_s;
  g.base_pos_W = e.base_pos_W;
  g.base_vel_W = e.base_vel_W;
  g.R_WB = e.R_WB;
  g.omega_W = e.omega_W;
  // the CoM as the whole-body controller uses it: the fixed point Bx_com of the base
  const Vec3 r = e.R_WB * wbc_.com_offset_B();
  g.com_W = e.base_pos_W + r;
  g.com_vel_W = e.base_vel_W + e.omega_W.cross(r);
  g.q = frame_.q;
  g.qd = frame_.qd;
  g.foot_pos_W = e.foot_pos_W;
  g.normal_force_N = e.normal_force_N;
  g.contact = e.contact;
  const bool flat = config_.variant == control::ControllerVariant::kFlatNormals;
  for (std::size_t u = 0; u < kNumLegs; ++u) g.normal_W[u] = flat ? Vec3::UnitZ() : normal_W_[u];
  g.mu = mu_;
  return g;
}

int32_t Controller::step(const sw_sensors* s, sw_command* out) noexcept {
  if (out == nullptr) {
    sw_command scratch{};
    return finish(scratch, SW_ERR_INVALID_ARGUMENT);
  }
  *out = sw_command{};
  out->swing_leg = -1;
  out->phase = phase_;
  if (s == nullptr) {
    out->faults = SW_FAULT_INVALID_INPUT;  // zero torques: no rates to damp
    return finish(*out, SW_ERR_INVALID_ARGUMENT);
  }
  if (!terrain_ok_) {
    damping(s, *out);
    out->faults = SW_FAULT_NOT_READY;  // damping-only torques, but not a safe stop: nothing has failed yet
    out->phase = SW_PHASE_STAND;
    return finish(*out, SW_ERR_NOT_READY);
  }

  // 2. safety, on the raw frame
  safety::SafetyInput si;
  si.time_s = s->time_s;
  si.q = s->q_rad;
  si.qd = s->qd_rad_s;
  si.tau = s->tau_Nm;
  si.quat_wxyz = s->base_quat_wxyz;
  si.gyro_B = s->base_gyro_B;
  si.acc_B = s->base_acc_B;
  si.controller_faults = prev_controller_faults_;
  si.saturated = prev_saturated_;
  // the gait's loaded legs; the leg of the current step (unloading, swinging or loading) is expected to change
  for (int leg = 0; leg < kNumLegs; ++leg)
    si.expected_stance[static_cast<std::size_t>(leg)] = in_.stance[static_cast<std::size_t>(leg)] && leg != gait_.swing_leg();
  si.contact_est = estimator_.state().contact;
  si.foot_slip_speed = estimator_.state().foot_slip_speed;
  si.no_ground = gait_.no_ground();
  si.estop = estop_;
  const safety::SafetyDecision dec = safety_.check(si);

  // 3. estimation, on every usable frame (also while damping: the odometry keeps track)
  if (dec.sensors_usable) {
    frame_.time_s = s->time_s;
    for (int j = 0; j < kNumJoints; ++j) {
      frame_.q[j] = s->q_rad[j];
      frame_.qd[j] = s->qd_rad_s[j];
      frame_.tau[j] = s->tau_Nm[j];
    }
    frame_.quat_WB = Eigen::Quaterniond(s->base_quat_wxyz[0], s->base_quat_wxyz[1], s->base_quat_wxyz[2],
                                        s->base_quat_wxyz[3]);
    frame_.gyro_B = Vec3(s->base_gyro_B[0], s->base_gyro_B[1], s->base_gyro_B[2]);
    frame_.acc_B = Vec3(s->base_acc_B[0], s->base_acc_B[1], s->base_acc_B[2]);
    if (need_init_) {
      initialise(frame_);
    } else {
      estimator_.set_expected_stance(in_.stance);
      estimator_.update(frame_, normal_W_);
    }
  }
  if (!dec.sensors_usable || dec.level >= safety::Level::kDamping || !estimator_.state().initialised) {
    damping(s, *out);
    out->faults = dec.faults | SW_FAULT_DAMPING;
    phase_ = SW_PHASE_SAFE;
    out->phase = phase_;
    prev_controller_faults_ = 0;
    prev_saturated_ = {};
    stand_pending_ = true;  // leaving damping restarts from a stand where the robot then is
    update_telemetry();
    return finish(*out, SW_SAFE_STOP);
  }
  if (stand_pending_) {
    // after damping: stand where the robot now is; the walk is over
    wbc_.reset();
    gait_.reset(gait_input());
    walk_active_ = false;
    stand_pending_ = false;
  }
  const estimation::EstimatorState& e = estimator_.state();

  // 4. motion generation (Sec. 3): degraded → the gait halts and holds stance; back to continue → the walk the
  // caller asked for resumes from a fresh stand
  if (dec.level == safety::Level::kDegraded || (prev_controller_faults_ & SW_FAULT_HALT)) {
    if (!gait_.halted()) gait_.halt();
  } else if (gait_.halted() && gait_.phase() == gait::Phase::kStand && !gait_.no_ground() &&
             !(prev_controller_faults_ & SW_FAULT_HALT) && gait_.resume()) {
    // the sequence goes on with the next leg; the walk continues to the distance the caller asked for
    const double remaining = walk_end_m_ - e.distance_walked_m;
    if (walk_active_ && remaining > 0.0 && gait_.walk(remaining)) {
      walk_end_m_ = e.distance_walked_m + remaining;
    } else {
      walk_active_ = false;
    }
  }
  gait_.update(gait_input(), in_);
  if (walk_active_ && !gait_.walking() && gait_.phase() == gait::Phase::kStand && !gait_.halted()) walk_active_ = false;
  phase_ = static_cast<int32_t>(gait_.phase());
  swing_leg_ = gait_.swing_leg();

  // 5. whole-body control on the estimate
  in_.base_pos_W = e.base_pos_W;
  in_.R_WB = e.R_WB;
  in_.base_vel_W = e.base_vel_W;
  in_.omega_W = e.omega_W;
  in_.q = frame_.q;
  in_.qd = frame_.qd;
  const bool flat = config_.variant == control::ControllerVariant::kFlatNormals;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const std::size_t u = static_cast<std::size_t>(leg);
    in_.normal_W[u] = flat ? Vec3::UnitZ() : normal_W_[u];
    in_.mu[u] = mu_;
  }
  wbc_.compute(in_, out_);
  counters_.qp_solves += out_.wbc_updated ? 1u : 0u;
  counters_.qp_fallbacks += out_.fallback && out_.wbc_updated ? 1u : 0u;
  control::apply_baseline(config_.variant, config_.baseline_gains, model_, in_, out_);
  const std::uint32_t mapped = out_.faults;  // SW_FAULT_* bits already
  prev_controller_faults_ = mapped;
  prev_saturated_ = out_.saturated;

  // 6. command
  for (int j = 0; j < kNumJoints; ++j) out->tau_Nm[j] = out_.tau[j];
  out->faults = dec.faults | mapped;
  out->swing_leg = swing_leg_;
  int32_t status = SW_OK;
  if (out_.status == TickStatus::kInvalidInput) {
    out->faults |= SW_FAULT_DAMPING;  // the controller refused its input: its damping-only torques
    phase_ = SW_PHASE_SAFE;
    status = SW_SAFE_STOP;
  } else if (dec.level == safety::Level::kDegraded || out_.status == TickStatus::kDegraded) {
    status = SW_DEGRADED;
  }
  out->phase = phase_;
  update_telemetry();
  return finish(*out, status);
}

void Controller::update_telemetry() noexcept {
  const estimation::EstimatorState& e = estimator_.state();
  sw_telemetry& t = telemetry_;
  sw_telemetry_ext& x = telemetry_ext_;
  for (int i = 0; i < 3; ++i) {
    t.base_pos_W[i] = e.base_pos_W[i];
    t.base_vel_W[i] = e.base_vel_W[i];
    t.com_des_W[i] = in_.desired.com_W[i];
    x.com_est_W[i] = e.com_W[i];
    x.swing_foot_des_W[i] = swing_leg_ >= 0 ? gait_.swing_foot_reference_W()[i] : 0.0;
  }
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const std::size_t u = static_cast<std::size_t>(leg);
    for (int i = 0; i < 3; ++i) {
      t.grf_des_W[leg][i] = out_.grf_W[u][i];
      t.grf_est_W[leg][i] = e.foot_force_W[u][i];
    }
    x.contact_est[leg] = e.contact[u] ? 1 : 0;
    x.stance[leg] = in_.stance[u] ? 1 : 0;
    x.cone_margin_N[leg] = out_.cone_margin_N[u];
    x.f_max_N[leg] = in_.f_max_N[u];
  }
  t.qp_kkt_residual = out_.qp_kkt_residual;
  t.qp_status = static_cast<int32_t>(out_.qp_status);
  t.qp_iterations = out_.qp_iterations;
  t.distance_walked_m = e.distance_walked_m;
  for (int j = 0; j < kNumJoints; ++j) {
    x.tau_ff_Nm[j] = out_.tau_ff[j];
    x.tau_pd_Nm[j] = out_.tau_pd[j];
    x.tau_max_Nm[j] = out_.tau_max[j];
    x.q_ref_rad[j] = out_.q_ref[j];
  }
  for (int i = 0; i < 6; ++i) x.wrench_des[i] = out_.wrench_desired[i];
  x.wrench_residual = out_.wrench_residual;
  const Mat3& R = e.R_WB;
  x.base_rpy_rad[0] = std::atan2(R(2, 1), R(2, 2));
  x.base_rpy_rad[1] = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  x.base_rpy_rad[2] = std::atan2(R(1, 0), R(0, 0));
  x.time_s = e.time_s;
}

}  // namespace steepwalk::abi
