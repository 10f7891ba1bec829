// steepwalk::sim::Simulator — HyQ on a Terrain: joint torques in, sw_sensors out, ground truth for the judges.
//
// One step(tau) is one 1 ms control period (SimulatorOptions::control_period_s) made of `substeps` semi-implicit
// Euler substeps (default 1, h = 1 ms: the contact model's stability bound is h < 1.36 ms, contact.hpp).
// In each substep: the commanded torques, clamped to the model's torque limits (switchable off), drive a
// first-order lag τ̇_a = (τ_c − τ_a)/T (hydraulic torque loop, T = 5 ms default, an assumption; exact
// exponential update per substep), contact forces are computed at the substep's start, and the state advances.
// The simulator never sees controller internals: torques in, sensors out.
//
// Sensors (sw_sensors, C ABI): time, q, q̇, applied joint torques, base orientation, gyro (ω_B) and accelerometer
// (specific force of the base origin in B: a − g), with optional Gaussian noise (SensorNoise defaults, SW-SIM-044), constant
// bias, quantisation and a delay in whole ticks, all from one seeded generator: a run is deterministic given the
// seed. Ground truth: the State, body poses, contact states and forces, and per-foot slip (the largest tangential
// displacement of the foot's contact point on the terrain since it touched down).
// step() is noexcept and allocation-free (logging, when enabled, writes with fprintf to an open FILE).
#pragma once

#include "steepwalk/sim/contact.hpp"
#include "steepwalk/sim/dynamics.hpp"
#include "steepwalk/sim/terrain.hpp"

#include <steepwalk/model/hyq_model.hpp>
#include <steepwalk/steepwalk.h>

#include <array>
#include <cstdint>
#include <cstdio>
#include <random>
#include <string>

namespace steepwalk::sim {

inline constexpr int kMaxSensorDelayTicks = 16;

struct SensorNoise {
  bool enabled = false;            ///< noise off by default; bias and quantisation apply regardless
  double q_rad = 1e-4;             ///< standard deviations (SW-SIM-044 defaults)
  double qd_rad_s = 1e-2;
  double tau_Nm = 0.5;
  double gyro_rad_s = 1e-3;
  double orientation_rad = 1e-3;   ///< per axis, as a small rotation applied in B
  double acc_m_s2 = 0.05;
  model::JointVector q_bias = model::JointVector::Zero();
  model::JointVector qd_bias = model::JointVector::Zero();
  model::JointVector tau_bias = model::JointVector::Zero();
  Vec3 gyro_bias = Vec3::Zero();
  Vec3 acc_bias = Vec3::Zero();
  double q_quantum = 0.0;          ///< rad; 0 = none
  double qd_quantum = 0.0;
  double tau_quantum = 0.0;
  int delay_ticks = 0;             ///< 0 … kMaxSensorDelayTicks
};

struct SimulatorOptions {
  double control_period_s = 1e-3;
  int substeps = 1;
  DynamicsOptions dynamics{};
  ContactParameters contact{};
  bool torque_limits = true;
  model::TorqueLimitModel torque_limit_model = model::TorqueLimitModel::kUrdfConstant;
  double torque_lag_s = 0.005;     ///< first-order torque-tracking time constant (0 = none)
  SensorNoise sensors{};
  std::uint64_t seed = 1;
};

class Simulator {
 public:
  /// @throws std::invalid_argument naming the offending option (period ≤ 0, substeps < 1, lag < 0, noise < 0,
  /// delay outside [0, kMaxSensorDelayTicks], quanta < 0) or from the dynamics/contact validation.
  Simulator(const model::HyqModel& model, const Terrain& terrain, const SimulatorOptions& options = SimulatorOptions{});
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;
  ~Simulator();

  /// One control period under commanded joint torques tau_cmd (12, N m). Returns the sensor frame.
  sw_sensors step(const model::JointVector& tau_cmd) noexcept;

  /// Restarts at state s (time 0, torques and anchors cleared, slip counters reset).
  void reset(const State& s);
  /// The default pose standing on a planar terrain (plane/incline: base aligned with the plane's normal, feet on
  /// the surface with the static penetration); on a groove, the groove stand below.
  void reset_stand();
  /// Groove stand: base upright above the apex, every foot placed by IK on its wall (left legs on the y > 0
  /// wall) at the default pose's foot x and |y|, pressed `preload_m` into the wall so that the wall forces can
  /// carry the weight from the first tick. @throws std::invalid_argument if the terrain is not a groove or IK fails.
  void reset_stand_groove(double preload_m = 3e-3);

  /// Sets the actuators' current output (the lag's state), e.g. to start a stand with the torques that hold it;
  /// reset() clears it to zero.
  void set_applied_torques(const model::JointVector& tau) noexcept { tau_applied_ = tau; }

  // ---- ground truth ----
  [[nodiscard]] double time_s() const noexcept { return time_; }
  [[nodiscard]] const State& state() const noexcept { return state_; }
  [[nodiscard]] const Dynamics& dynamics() const noexcept { return dyn_; }  ///< body poses of the current state
  [[nodiscard]] const ContactModel& contacts() const noexcept { return contacts_; }
  [[nodiscard]] const model::JointVector& tau_applied() const noexcept { return tau_applied_; }
  [[nodiscard]] const model::JointVector& tau_commanded() const noexcept { return tau_cmd_; }
  [[nodiscard]] Vec3 foot_position_W(model::Leg leg) const noexcept;
  [[nodiscard]] Vec3 foot_force_W(model::Leg leg) const noexcept;
  [[nodiscard]] bool foot_in_contact(model::Leg leg) const noexcept;
  /// Largest tangential displacement (m) of the foot's contact point since it touched down (0 in the air).
  [[nodiscard]] double foot_slip_m(model::Leg leg) const noexcept { return max_slip_[static_cast<int>(leg)]; }
  [[nodiscard]] const model::HyqModel& model() const noexcept { return model_; }
  [[nodiscard]] const SimulatorOptions& options() const noexcept { return options_; }

  /// CSV log (header + one row every 1/rate_hz s of sim time; default 100 Hz): time, base pose and twist, q, q̇,
  /// τ commanded and applied, foot contact forces and slip. @throws std::invalid_argument if the file cannot be
  /// opened or the rate is not in (0, 1/control_period].
  void open_log(const std::string& path, double rate_hz = 100.0);
  void close_log() noexcept;

 private:
  void sense(const Vec6& udot_last) noexcept;
  void track_slip() noexcept;
  void write_log_row() noexcept;

  model::HyqModel model_;
  SimulatorOptions options_;
  MultibodyTree tree_;
  Dynamics dyn_;
  ContactModel contacts_;
  State state_;
  double time_ = 0.0;
  long tick_ = 0;
  model::JointVector tau_cmd_ = model::JointVector::Zero();
  model::JointVector tau_applied_ = model::JointVector::Zero();
  std::array<bool, model::kNumLegs> touched_{};
  std::array<Vec3, model::kNumLegs> touchdown_W_{};
  std::array<double, model::kNumLegs> max_slip_{};
  std::mt19937_64 rng_;
  std::array<sw_sensors, kMaxSensorDelayTicks + 1> delay_line_{};
  int delay_head_ = 0;
  std::FILE* log_ = nullptr;
  long log_every_ = 10;
};

}  // namespace steepwalk::sim
