// Closed-loop driver of the gait tests: StaticWalk + WholeBodyController on the simulator, fed from the simulator's
// ground truth (base pose and twist, q, q̇, foot positions, and foot normal forces from its contact state), as the
// brief of the gait helper asks. The judges (progress, attitude, stance-foot slip) read ground truth too.
#pragma once

#include <steepwalk/control/whole_body_controller.hpp>
#include <steepwalk/gait/static_walk.hpp>
#include <steepwalk/sim/simulator.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

namespace steepwalk::gait::test {

inline double deg(double d) { return d * std::numbers::pi / 180.0; }

struct RunStats {
  double max_roll_rad = 0.0;
  double max_pitch_rad = 0.0;
  double max_stance_slip_m = 0.0;  ///< largest foot_slip_m of a leg while the gait had it in stance (any phase)
  double min_base_height_drop_m = 0.0;
  long ticks = 0;
  long not_ok_ticks = 0;
  long saturated_ticks = 0;  ///< ticks with a joint clamped to τ_max by the controller
  double wall_s = 0.0;
  double max_torque_step_Nm = 0.0;
};

class ClosedLoop {
 public:
  /// groove_deg < 0: flat ground; otherwise the V-groove of that wall angle (sim wall μ = mu_sim).
  ClosedLoop(double groove_deg, double mu_sim, double mu_ctrl, const control::ControllerConfig& cc = {},
             const GaitConfig& gc = {})
      : cc_(cc),
        gc_(gc),
        wbc_(cc_, model_),
        gait_(cc_, gc_, model_),
        sim_(model_, groove_deg < 0.0 ? sim::Terrain::flat() : sim::Terrain::groove(deg(groove_deg)), options(mu_sim)),
        theta_(groove_deg < 0.0 ? 0.0 : deg(groove_deg)),
        groove_(groove_deg >= 0.0),
        mu_ctrl_(mu_ctrl) {
    if (groove_)
      sim_.reset_stand_groove();
    else
      sim_.reset_stand();
    sense();
    gait_.reset(gin_);
    wbc_.reset();
    start_z_ = sim_.state().p_WB.z();
  }

  static sim::SimulatorOptions options(double mu_sim) {
    sim::SimulatorOptions so;
    so.contact.mu_static = mu_sim;
    so.contact.mu_kinetic = mu_sim;
    return so;
  }

  void sense() {
    const sim::State& st = sim_.state();
    const Mat3 R = st.quat_WB.toRotationMatrix();
    const Vec3 omega_W = R * st.u.segment<3>(0);
    const Vec3 v_W = R * st.u.segment<3>(3);
    gin_.time_s = sim_.time_s();
    gin_.base_pos_W = st.p_WB;
    gin_.base_vel_W = v_W;
    gin_.R_WB = R;
    gin_.omega_W = omega_W;
    for (int j = 0; j < model::kNumJoints; ++j) {
      gin_.q[j] = st.q[j];
      gin_.qd[j] = st.u[6 + j];
    }
    const Vec3 r_com = R * wbc_.com_offset_B();
    gin_.com_W = st.p_WB + r_com;
    gin_.com_vel_W = v_W + omega_W.cross(r_com);
    gin_.mu = mu_ctrl_;
    for (model::Leg l : model::kAllLegs) {
      const std::size_t i = static_cast<std::size_t>(l);
      const bool left = l == model::Leg::kLF || l == model::Leg::kLH;
      gin_.normal_W[i] =
          groove_ ? Vec3(0.0, left ? -std::sin(theta_) : std::sin(theta_), std::cos(theta_)) : Vec3(Vec3::UnitZ());
      gin_.foot_pos_W[i] = sim_.foot_position_W(l);
      gin_.normal_force_N[i] = sim_.foot_force_W(l).dot(gin_.normal_W[i]);
      gin_.contact[i] = sim_.foot_in_contact(l);
    }
    ctrl_.base_pos_W = gin_.base_pos_W;
    ctrl_.R_WB = R;
    ctrl_.base_vel_W = v_W;
    ctrl_.omega_W = omega_W;
    ctrl_.q = gin_.q;
    ctrl_.qd = gin_.qd;
    ctrl_.normal_W = gin_.normal_W;
    ctrl_.mu.fill(mu_ctrl_);
  }

  /// One 1 kHz tick: sense → gait → controller → simulator.
  void tick(RunStats& s) {
    sense();
    gait_.update(gin_, ctrl_);
    wbc_.compute(ctrl_, out_);
    if (s.ticks > 0)
      s.max_torque_step_Nm = std::max(s.max_torque_step_Nm, (out_.tau - prev_tau_).cwiseAbs().maxCoeff());
    prev_tau_ = out_.tau;
    if (out_.status != control::TickStatus::kOk) ++s.not_ok_ticks;
    if (out_.faults & control::kFaultTorqueSaturation) ++s.saturated_ticks;
    sim_.step(out_.tau);
    ++s.ticks;
    const Mat3 R = sim_.state().quat_WB.toRotationMatrix();
    // roll/pitch of a z-up base: the tilt of its axes.
    s.max_roll_rad = std::max(s.max_roll_rad, std::abs(std::atan2(R(2, 1), R(2, 2))));
    s.max_pitch_rad = std::max(s.max_pitch_rad, std::abs(std::asin(std::clamp(-R(2, 0), -1.0, 1.0))));
    s.min_base_height_drop_m = std::max(s.min_base_height_drop_m, start_z_ - sim_.state().p_WB.z());
    // Every leg the gait has in stance, in every phase: the three stance feet of a swing are where a slip on the
    // walls shows first.
    for (model::Leg l : model::kAllLegs)
      if (ctrl_.stance[static_cast<std::size_t>(l)])
        s.max_stance_slip_m = std::max(s.max_stance_slip_m, sim_.foot_slip_m(l));
  }

  /// Runs until the gait stands again after a walk (or max_s of sim time).
  template <class Every>
  void run(double max_s, RunStats& s, Every&& every) {
    const auto t0 = std::chrono::steady_clock::now();
    const long n = static_cast<long>(std::lround(max_s * 1000.0));
    for (long k = 0; k < n; ++k) {
      tick(s);
      every();
    }
    s.wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }

  [[nodiscard]] Vec3 true_com_W() const {
    const sim::State& st = sim_.state();
    return st.p_WB + st.quat_WB.toRotationMatrix() * wbc_.com_offset_B();
  }

  model::HyqModel model_;
  control::ControllerConfig cc_;
  GaitConfig gc_;
  control::WholeBodyController wbc_;
  StaticWalk gait_;
  sim::Simulator sim_;
  double theta_ = 0.0;
  bool groove_ = false;
  double mu_ctrl_ = 0.5;
  double start_z_ = 0.0;
  GaitInput gin_{};
  control::ControlInput ctrl_{};
  control::ControlOutput out_{};
  model::JointVector prev_tau_ = model::JointVector::Zero();
};

}  // namespace steepwalk::gait::test
