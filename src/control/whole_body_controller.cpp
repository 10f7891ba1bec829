// The whole-body controller tick (whole_body_controller.hpp).
#include <steepwalk/control/whole_body_controller.hpp>

#include <steepwalk/control/swing_leg.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>

namespace steepwalk::control {
namespace {

using model::Leg;

constexpr double kUnitTolerance = 1e-6;  // |‖n‖ − 1| and ‖RᵀR − I‖ accepted on input

bool finite3(const Vec3& v) noexcept { return v.allFinite(); }

template <class Derived>
double nan_of(const Eigen::MatrixBase<Derived>& v) noexcept {
  return (v.array() - v.array()).sum();
}

bool is_rotation(const Mat3& R) noexcept {  // R is finite (checked before)
  return (R.transpose() * R - Mat3::Identity()).cwiseAbs().maxCoeff() <= kUnitTolerance && R.determinant() > 0.0;
}

Vec3 leg_vec(const JointVector& v, int leg) noexcept { return v.segment<3>(3 * leg); }

}  // namespace

const char* tick_status_name(TickStatus s) noexcept {
  switch (s) {
    case TickStatus::kOk:
      return "ok";
    case TickStatus::kDegraded:
      return "degraded";
    case TickStatus::kInvalidInput:
      return "invalid-input";
  }
  return "unknown";
}

WholeBodyController::WholeBodyController(const ControllerConfig& config, const model::HyqModel& model)
    : config_(config),
      model_(model),
      mass_(model.total_mass()),
      com_offset_B_(config.com_offset_B.value_or(model.com(model.parameters().default_pose))),
      inertia_B_(config.inertia_B.value_or(model.composite_inertia(model.parameters().default_pose))),
      grf_(config) {
  reset();
}

void WholeBodyController::reset() noexcept {
  grf_.reset();
  prev_stance_ = {};
  have_prev_stance_ = false;
  for (StanceReference& r : stance_ref_) r.valid = false;
  for (auto& a : anchor_W_) a.setZero();
  for (auto& o : entry_offset_B_) o.setZero();
  entry_age_s_.fill(0.0);
  for (auto& f : held_f_W_) f.setZero();
  for (auto& f : certified_f_W_) f.setZero();
  have_certified_ = {};
  wbc_phase_ = 1.0;
  have_held_ = false;
  last_wbc_ = ControlOutput{};
  prev_tau_.setZero();
  have_prev_tau_ = false;
  consecutive_fallbacks_ = 0;
  consecutive_residual_ = 0;
  halt_ = false;
  counters_ = ControllerCounters{};
}

void WholeBodyController::clear_halt() noexcept {
  halt_ = false;
  consecutive_fallbacks_ = 0;
}

ControlInput WholeBodyController::standing_input() const noexcept {
  ControlInput in;
  in.q = model_.parameters().default_pose;
  double z = 0.0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Vec3 c = model_.contact_point(static_cast<Leg>(leg), leg_vec(in.q, leg), Vec3::UnitZ());
    z += c.z() / kNumLegs;
  }
  in.base_pos_W = Vec3(0.0, 0.0, -z);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const std::size_t u = static_cast<std::size_t>(leg);
    in.mu[u] = config_.mu;
    in.f_min_N[u] = config_.f_min_N;
    in.f_max_N[u] = default_f_max_N();
  }
  in.desired.com_W = in.base_pos_W + com_offset_B_;
  in.q_swing_ref = in.q;
  return in;
}

bool WholeBodyController::check_input(const ControlInput& in) const noexcept {
  // One accumulated x − x over every value (0 when all are finite, NaN otherwise): no branch per value.
  const CentroidalReference& d = in.desired;
  const double poison = nan_of(in.base_pos_W) + nan_of(in.R_WB) + nan_of(in.base_vel_W) + nan_of(in.omega_W) +
                        nan_of(in.q) + nan_of(in.qd) + nan_of(in.walk_direction_W) + nan_of(d.com_W) +
                        nan_of(d.com_vel_W) + nan_of(d.com_acc_W) + nan_of(d.R_WB) + nan_of(d.omega_W) +
                        nan_of(d.omega_dot_W) + nan_of(in.q_swing_ref) + nan_of(in.qd_swing_ref) +
                        nan_of(in.qdd_swing_ref);
  if (!(poison == 0.0) || !is_rotation(in.R_WB) || !is_rotation(d.R_WB)) return false;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const std::size_t u = static_cast<std::size_t>(leg);
    if (!in.stance[u]) continue;
    const Vec3& n = in.normal_W[u];
    // Crossing bounds (f_min > f_max) are not rejected here: the QP reports them and the fallback handles them.
    if (!finite3(n) || std::abs(n.norm() - 1.0) > kUnitTolerance || !(in.mu[u] > 0.0) || !std::isfinite(in.mu[u]) ||
        !(in.f_min_N[u] >= 0.0) || !(in.f_max_N[u] >= 0.0) || !std::isfinite(in.f_min_N[u]) ||
        !std::isfinite(in.f_max_N[u]))
      return false;
  }
  return true;
}

void WholeBodyController::damping_only(const ControlInput& in, ControlOutput& out) noexcept {
  // Safe command for an input we cannot trust: joint damping with the stance damping gains where q̇ is finite.
  for (int j = 0; j < kNumJoints; ++j) {
    const double qd = in.qd[j];
    out.tau_pd[j] = std::isfinite(qd) ? -config_.kd_stance[j % 3] * qd : 0.0;
  }
  out.tau_ff.setZero();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Vec3 q_leg = leg_vec(in.q, leg);
    const Leg l = static_cast<Leg>(leg);
    const Vec3 lim = q_leg.allFinite() ? model_.torque_limits(l, q_leg)
                                       : model_.torque_limits(l, q_leg, model::TorqueLimitModel::kUrdfConstant);
    out.tau_max.segment<3>(3 * leg) = lim;
  }
  for (int j = 0; j < kNumJoints; ++j) {
    const double t = out.tau_pd[j];
    const double lim = out.tau_max[j];
    out.saturated[static_cast<std::size_t>(j)] = std::abs(t) > lim;
    out.tau[j] = std::clamp(t, -lim, lim);
  }
  prev_tau_ = out.tau;
  have_prev_tau_ = true;
  out.status = TickStatus::kInvalidInput;
  out.faults = kFaultInvalidInput | (halt_ ? kFaultHalt : 0u);
  out.halt = halt_;
  out.consecutive_fallbacks = consecutive_fallbacks_;
  ++counters_.invalid_inputs;
}

const WholeBodyController::StanceReference& WholeBodyController::stance_reference(Leg l, const Vec3& p_B) noexcept {
  StanceReference& r = stance_ref_[static_cast<std::size_t>(l)];
  if (r.valid && r.p_B == p_B) return r;  // the same foot target (a still desired pose): the same answer
  model::LegKinematics k;                 // the leg at its reference (the IK fills it from its own cosines and sines)
  r.q_ref.setZero();
  r.status = model_.inverse_kinematics(l, p_B, r.q_ref, &k);
  r.J = k.J_B;
  r.p_B = p_B;
  r.valid = p_B.allFinite();
  return r;
}

Mat3 WholeBodyController::contact_jacobian_W(const ControlInput& in, const model::RobotKinematics& kin,
                                             int leg) const noexcept {
  const std::size_t u = static_cast<std::size_t>(leg);
  return in.R_WB * model_.contact_jacobian_B(kin.legs[u], in.R_WB.transpose() * in.normal_W[u]);
}

const model::RobotKinematics& WholeBodyController::kinematics_of(const ControlInput& in,
                                                                 const model::RobotKinematics* given) noexcept {
  const Vec3 gravity_B = in.R_WB.transpose() * kGravityW;
  // The invariant of a shared RobotKinematics: it is this input's (q and the gravity direction of R_WB, bit for
  // bit); otherwise the controller computes its own (counted).
  if (given != nullptr && given->q == in.q && given->gravity_B == gravity_B) return *given;
  if (given != nullptr) ++counters_.kinematics_mismatches;
  model_.kinematics(in.q, gravity_B, kin_);
  return kin_;
}

void WholeBodyController::solve_grf(const ControlInput& in, const model::RobotKinematics& kin,
                                    const CentroidalState& state, ControlOutput& out) noexcept {
  const Mat3& R = in.R_WB;
  int c = 0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const std::size_t u = static_cast<std::size_t>(leg);
    if (!in.stance[u]) continue;
    const Leg l = static_cast<Leg>(leg);
    const Vec3 q_leg = leg_vec(in.q, leg);
    GrfContact& k = scene_.contacts[static_cast<std::size_t>(c)];
    const Vec3 contact_B = model_.contact_point(kin.legs[u], R.transpose() * in.normal_W[u]);
    k.p_com_W = R * (contact_B - com_offset_B_);  // eq. 5: contact point (sphere centre − r·n) minus the CoM
    k.normal_W = in.normal_W[u];
    k.mu = in.mu[u];
    k.f_min_N = in.f_min_N[u];
    k.f_max_N = in.f_max_N[u];
    k.jacobian_W = contact_jacobian_W(in, kin, leg);
    jacobian_W_[u] = k.jacobian_W;
    if (config_.torque_limit_constraints)
      k.tau_max_Nm = config_.torque_limit_row_fraction * model_.torque_limits(l, q_leg);
    k.tau_offset_Nm = config_.stance_leg_gravity ? kin.gravity_torques[u] : Vec3::Zero();
    scene_leg_[static_cast<std::size_t>(c)] = leg;
    ++c;
  }
  scene_.num_contacts = c;
  scene_.walk_direction_W = in.walk_direction_W;
  const Mat3 inertia_W = R * inertia_B_ * R.transpose();
  scene_.b = desired_wrench(config_, mass_, inertia_W, state, in.desired);
  out.wrench_desired = scene_.b;
  out.wbc_updated = true;
  for (auto& f : held_f_W_) f.setZero();
  ++counters_.qp_solves;

  if (c == 0) {
    out.faults |= kFaultNoStance;
    out.qp_status = qp::Status::kInvalidInput;
    out.wrench_achieved.setZero();
    out.wrench_residual = scene_.b.norm();
    have_held_ = true;
    return;
  }

  const bool stance_changed = !have_prev_stance_ || in.stance != prev_stance_;
  const GrfResult& r = grf_.solve(scene_, !stance_changed);
  out.qp_status = r.qp_status;
  out.qp_iterations = r.iterations;
  out.qp_kkt_residual = r.kkt_residual;
  out.qp_torque_rows_used = r.torque_rows_used;

  if (r.certified) {
    for (int i = 0; i < c; ++i) {
      const std::size_t leg = static_cast<std::size_t>(scene_leg_[static_cast<std::size_t>(i)]);
      held_f_W_[leg] = r.force_W[static_cast<std::size_t>(i)];
      certified_f_W_[leg] = held_f_W_[leg];
      have_certified_[leg] = true;
      out.cone_margin_N[leg] = r.cone_margin_N[static_cast<std::size_t>(i)];
    }
    out.wrench_achieved = r.wrench_achieved;
    out.wrench_residual = r.wrench_residual;
    consecutive_fallbacks_ = 0;
  } else {
    // Fallback: the last certified forces, re-projected onto the current cones and bounds; a leg without one
    // starts from an equal share of the desired force. Never an uncertified QP iterate.
    const Vec3 share = scene_.b.head<3>() / static_cast<double>(c);
    Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxVariables, 1> f(3 * c);
    for (int i = 0; i < c; ++i) {
      const std::size_t ui = static_cast<std::size_t>(i);
      const std::size_t leg = static_cast<std::size_t>(scene_leg_[ui]);
      const Vec3 start = have_certified_[leg] ? certified_f_W_[leg] : share;
      const Vec3 fi = project_to_contact_set(scene_.contacts[ui], grf_.t1(i), grf_.t2(i), grf_.mu_effective(i), start,
                                             config_.friction_pyramid);
      held_f_W_[leg] = fi;
      f.segment<3>(3 * i) = fi;
      out.cone_margin_N[leg] = contact_margin(scene_.contacts[ui], grf_.t1(i), grf_.t2(i), grf_.mu_effective(i), fi,
                                              config_.friction_pyramid);
    }
    out.wrench_achieved.noalias() = grf_.centroidal_map().lazyProduct(f);
    out.wrench_residual = (out.wrench_achieved - scene_.b).norm();
    out.fallback = true;
    out.faults |= kFaultQpFallback;
    ++counters_.fallbacks;
    ++consecutive_fallbacks_;
    if (consecutive_fallbacks_ >= config_.max_fallback_ticks && !halt_) {
      halt_ = true;
      ++counters_.halts;
    }
  }

  // Remark 4: a residual that stays large means the terrain cannot hold the robot.
  if (out.wrench_residual > config_.wrench_residual_threshold * mass_ * 9.81) {
    ++consecutive_residual_;
  } else {
    consecutive_residual_ = 0;
  }
  have_held_ = true;
}

void WholeBodyController::protect(const ControlInput& in, ControlOutput& out) noexcept {
  JointVector tau = out.tau_ff + out.tau_pd;
  if (have_prev_tau_ && std::isfinite(config_.torque_slew_limit_Nm_per_s)) {
    const double dmax = config_.torque_slew_limit_Nm_per_s / config_.control_rate_hz;
    for (int j = 0; j < kNumJoints; ++j) {
      const double d = tau[j] - prev_tau_[j];
      if (std::abs(d) > dmax) {
        tau[j] = prev_tau_[j] + std::copysign(dmax, d);
        out.slew_limited = true;
      }
    }
  }
  bool any = false;
  for (int leg = 0; leg < kNumLegs; ++leg)
    out.tau_max.segment<3>(3 * leg) = model_.torque_limits(static_cast<Leg>(leg), leg_vec(in.q, leg));
  for (int j = 0; j < kNumJoints; ++j) {
    const double lim = out.tau_max[j];
    const bool sat = std::abs(tau[j]) > lim;
    out.saturated[static_cast<std::size_t>(j)] = sat;
    any = any || sat;
    out.tau[j] = std::clamp(tau[j], -lim, lim);
  }
  if (any) {
    out.faults |= kFaultTorqueSaturation;
    ++counters_.saturated_ticks;
  }
  prev_tau_ = out.tau;
  have_prev_tau_ = true;
}

void WholeBodyController::compute(const ControlInput& in, ControlOutput& out) noexcept { compute(in, nullptr, out); }

void WholeBodyController::compute(const ControlInput& in, const model::RobotKinematics& kinematics,
                                  ControlOutput& out) noexcept {
  compute(in, &kinematics, out);
}

void WholeBodyController::compute(const ControlInput& in, const model::RobotKinematics* kinematics,
                                  ControlOutput& out) noexcept {
  out = ControlOutput{};
  ++counters_.ticks;
  if (!check_input(in)) {
    damping_only(in, out);
    return;
  }
  const Mat3& R = in.R_WB;
  const model::RobotKinematics& kin = kinematics_of(in, kinematics);

  // CoM state from the base state: the CoM is the fixed point Bx_com of the base (the paper's x_com-base, Sec. 2.2).
  CentroidalState state;
  const Vec3 r_com_W = R * com_offset_B_;
  state.com_W = in.base_pos_W + r_com_W;
  state.com_vel_W = in.base_vel_W + in.omega_W.cross(r_com_W);
  state.R_WB = R;
  state.omega_W = in.omega_W;

  // Stance anchors (Sec. 3.1: a stance foot does not move in W): latched when a leg enters stance.
  const bool stance_changed = !have_prev_stance_ || in.stance != prev_stance_;
  std::array<bool, kNumLegs> entered_stance{};  // a swing leg touched down this tick (not the first tick)
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const std::size_t u = static_cast<std::size_t>(leg);
    if (in.stance[u] && (!have_prev_stance_ || !prev_stance_[u])) anchor_W_[u] = in.base_pos_W + R * kin.legs[u].foot_B;
    entered_stance[u] = in.stance[u] && have_prev_stance_ && !prev_stance_[u];
    if (!have_prev_stance_) entry_age_s_[u] = config_.stance_entry_blend_s;  // no blend at the first tick
    if (!in.stance[u]) have_certified_[u] = false;
    if (in.stance[u]) ++out.num_stance;
  }

  // WBC rate: the QP runs when the phase accumulator reaches 1, and at once whenever the stance set changes.
  bool run_wbc = !have_held_ || stance_changed;
  if (wbc_phase_ >= 1.0) {
    wbc_phase_ -= 1.0;
    run_wbc = true;
  } else if (run_wbc) {
    wbc_phase_ = 0.0;
  }
  wbc_phase_ += config_.wbc_rate_hz / config_.control_rate_hz;

  if (run_wbc) {
    solve_grf(in, kin, state, out);
    last_wbc_ = out;
  } else {
    out.wrench_desired = last_wbc_.wrench_desired;
    out.wrench_achieved = last_wbc_.wrench_achieved;
    out.wrench_residual = last_wbc_.wrench_residual;
    out.qp_status = last_wbc_.qp_status;
    out.qp_iterations = last_wbc_.qp_iterations;
    out.qp_kkt_residual = last_wbc_.qp_kkt_residual;
    out.qp_torque_rows_used = last_wbc_.qp_torque_rows_used;
    out.fallback = last_wbc_.fallback;
    out.cone_margin_N = last_wbc_.cone_margin_N;
    out.faults |= last_wbc_.faults & (kFaultQpFallback | kFaultNoStance);
  }
  prev_stance_ = in.stance;
  have_prev_stance_ = true;
  if (consecutive_residual_ >= config_.wrench_residual_ticks) {
    out.faults |= kFaultWrenchResidual;
    ++counters_.residual_faults;
  }

  // Eq. 9–10 per leg.
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const std::size_t u = static_cast<std::size_t>(leg);
    const Leg l = static_cast<Leg>(leg);
    const Vec3 q_leg = leg_vec(in.q, leg);
    const Vec3 qd_leg = leg_vec(in.qd, leg);
    if (in.stance[u]) {
      out.grf_W[u] = held_f_W_[u];
      // Eq. 9: τ_ff = −J_iᵀ f_i (J of the contact point, f in W; the Jacobian carries R_WB, i.e. f rotated into B),
      // plus the leg's own gravity torques when stance_leg_gravity (config.hpp: the joint rows of Sᵀτ = g − J_cᵀ f).
      // The WBC tick already has the Jacobian; held ticks re-map the held force with the current one.
      if (!run_wbc) jacobian_W_[u] = contact_jacobian_W(in, kin, leg);
      out.tau_ff.segment<3>(3 * leg) = -jacobian_W_[u].transpose() * out.grf_W[u];
      if (config_.stance_leg_gravity) out.tau_ff.segment<3>(3 * leg) += kin.gravity_torques[u];
      // Sec. 3.1 references in closed form, then IK.
      Vec3 p_B = stance_foot_reference_B(anchor_W_[u], in.desired.com_W, in.desired.R_WB, com_offset_B_);
      Vec3 v_B = stance_foot_velocity_B(anchor_W_[u], in.desired.com_W, in.desired.com_vel_W, in.desired.R_WB,
                                        in.desired.omega_W);
      // Bumpless stance entry (config.hpp, stance_entry_blend_s): a leg that has just touched down starts with the
      // reference at its foot, and the offset fades out while the gait loads it.
      const double blend_s = config_.stance_entry_blend_s;
      if (blend_s > 0.0) {
        if (entered_stance[u]) {
          entry_offset_B_[u] = kin.legs[u].foot_B - p_B;
          entry_age_s_[u] = 0.0;
        }
        if (entry_age_s_[u] < blend_s) {
          const double x = entry_age_s_[u] / blend_s;
          const double w = 1.0 - x * x * x * (10.0 - 15.0 * x + 6.0 * x * x);  // 1 − minimum-jerk s(x)
          const double dw = -30.0 * x * x * (1.0 - x) * (1.0 - x) / blend_s;   // d/dt of w
          p_B += w * entry_offset_B_[u];
          v_B += dw * entry_offset_B_[u];
          entry_age_s_[u] += 1.0 / config_.control_rate_hz;
        }
      }
      const StanceReference& ref = stance_reference(l, p_B);
      const bool solved =
          ref.status == model::HyqModel::IkStatus::kOk || ref.status == model::HyqModel::IkStatus::kOutsideJointLimits;
      const Vec3 q_ref = solved ? ref.q_ref : q_leg;  // unreachable: hold the measured angles
      Vec3 qd_ref = Vec3::Zero();
      if (ref.status != model::HyqModel::IkStatus::kOk) out.faults |= kFaultReferenceIk;
      if (solved) {
        // q̇_ref = J(q_ref)⁻¹ ṗ_B,ref, the time derivative of the reference (corrected eq. 11). Rates only away from
        // the stretched-knee singularity: |det J| = σ₁σ₂σ₃ (m³/rad³; ≈ 1e-2 at the stand pose) is a cheap guard.
        if (std::abs(ref.J.determinant()) > 1e-6) qd_ref = model::solve_3x3(ref.J, v_B);
      }
      out.q_ref.segment<3>(3 * leg) = q_ref;
      out.qd_ref.segment<3>(3 * leg) = qd_ref;
      out.tau_pd.segment<3>(3 * leg) =
          config_.kp_stance.cwiseProduct(q_ref - q_leg) + config_.kd_stance.cwiseProduct(qd_ref - qd_leg);
    } else {
      out.grf_W[u].setZero();
      out.cone_margin_N[u] = 0.0;
      // Swing: the leg's own gravity torques (and inverse dynamics along the path) plus the swing feedback.
      const Vec3 q_ref = leg_vec(in.q_swing_ref, leg);
      const Vec3 qd_ref = leg_vec(in.qd_swing_ref, leg);
      const SwingTorques st = swing_leg_torques(config_, model_, l, kin.legs[u], kin.gravity_torques[u], qd_leg, q_ref,
                                                qd_ref, leg_vec(in.qdd_swing_ref, leg));
      out.q_ref.segment<3>(3 * leg) = q_ref;
      out.qd_ref.segment<3>(3 * leg) = qd_ref;
      out.tau_ff.segment<3>(3 * leg) = st.tau_ff;
      out.tau_pd.segment<3>(3 * leg) = st.tau_pd;
    }
  }
  if (out.faults & kFaultReferenceIk) ++counters_.reference_ik_faults;

  protect(in, out);

  out.halt = halt_;
  if (halt_) out.faults |= kFaultHalt;
  out.consecutive_fallbacks = consecutive_fallbacks_;
  out.status = (out.faults & kDegradingFaults) ? TickStatus::kDegraded : TickStatus::kOk;
}

}  // namespace steepwalk::control
