// Test rig for the safety monitor: a nominal sensor frame of HyQ standing still (owned arrays, so single fields
// can be poisoned) and a clock that advances 1 ms per tick, as the ABI calls the monitor at 1 kHz.
#pragma once

#include <steepwalk/model/hyq_model.hpp>
#include <steepwalk/safety/safety_monitor.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>

namespace steepwalk::safety::test {

inline constexpr double kTick_s = 1e-3;

/// HyQ standing still, level, at the model's default pose; every leg in stance and in contact, nothing slipping.
struct Frame {
  double time_s = 0.0;
  std::array<double, kNumJoints> q{};
  std::array<double, kNumJoints> qd{};
  std::array<double, kNumJoints> tau{};
  std::array<double, 4> quat{1.0, 0.0, 0.0, 0.0};
  std::array<double, 3> gyro{};
  std::array<double, 3> acc{0.0, 0.0, model::kStandardGravity};
  std::uint32_t controller_faults = 0;
  std::array<bool, kNumJoints> saturated{};
  std::array<bool, kNumLegs> expected_stance{true, true, true, true};
  std::array<bool, kNumLegs> contact_est{true, true, true, true};
  std::array<double, kNumLegs> slip{};
  bool no_ground = false;
  bool estop = false;

  explicit Frame(const model::HyqModel& m) {
    for (int i = 0; i < kNumJoints; ++i) {
      q[static_cast<std::size_t>(i)] = m.parameters().default_pose[i];
      tau[static_cast<std::size_t>(i)] = 20.0;
    }
  }
  [[nodiscard]] SafetyInput input() const {
    SafetyInput in;
    in.time_s = time_s;
    in.q = q.data();
    in.qd = qd.data();
    in.tau = tau.data();
    in.quat_wxyz = quat.data();
    in.gyro_B = gyro.data();
    in.acc_B = acc.data();
    in.controller_faults = controller_faults;
    in.saturated = saturated;
    in.expected_stance = expected_stance;
    in.contact_est = contact_est;
    in.foot_slip_speed = slip;
    in.no_ground = no_ground;
    in.estop = estop;
    return in;
  }
  /// Base orientation from ZYX roll, pitch, yaw (rad): q = qz(yaw) qy(pitch) qx(roll).
  void set_rpy(double roll, double pitch, double yaw) {
    const double cr = std::cos(roll / 2), sr = std::sin(roll / 2);
    const double cp = std::cos(pitch / 2), sp = std::sin(pitch / 2);
    const double cy = std::cos(yaw / 2), sy = std::sin(yaw / 2);
    quat = {cr * cp * cy + sr * sp * sy, sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy,
            cr * cp * sy - sr * sp * cy};
  }
};

inline double deg(double d) { return d * std::numbers::pi / 180.0; }

/// A monitor and a frame; tick() advances the sensor clock by 1 ms and checks the frame.
struct Rig {
  model::HyqModel model;
  SafetyConfig config;
  SafetyMonitor monitor;
  Frame frame;
  SafetyDecision last{};

  explicit Rig(const SafetyConfig& c = {}) : model(), config(c), monitor(config, model), frame(model) {}
  SafetyDecision tick() {
    frame.time_s += kTick_s;
    last = monitor.check(frame.input());
    return last;
  }
  /// n ticks; returns the last decision.
  SafetyDecision run(int n) {
    for (int i = 0; i < n; ++i) tick();
    return last;
  }
  /// Checks the current frame without advancing the clock.
  SafetyDecision check_same_time() {
    last = monitor.check(frame.input());
    return last;
  }
  [[nodiscard]] std::uint64_t fault_ticks(std::uint32_t bit) const {
    int k = 0;
    while ((bit >> k) != 1u) ++k;
    return monitor.counters().fault_ticks[static_cast<std::size_t>(k)];
  }
};

[[nodiscard]] inline bool has(const SafetyDecision& d, std::uint32_t bits) { return (d.faults & bits) == bits; }

}  // namespace steepwalk::safety::test
