// Shared pieces of the tick tests: the simulator's sensor frame (the C ABI's plain struct) as tick::Sensors.
#pragma once

#include <steepwalk/steepwalk.h>
#include <steepwalk/tick/tick.hpp>

#include <algorithm>

namespace steepwalk::tick::test {

inline Sensors to_sensors(const sw_sensors& s) {
  Sensors t;
  t.time_s = s.time_s;
  std::copy(std::begin(s.q_rad), std::end(s.q_rad), t.q_rad.begin());
  std::copy(std::begin(s.qd_rad_s), std::end(s.qd_rad_s), t.qd_rad_s.begin());
  std::copy(std::begin(s.tau_Nm), std::end(s.tau_Nm), t.tau_Nm.begin());
  std::copy(std::begin(s.base_quat_wxyz), std::end(s.base_quat_wxyz), t.base_quat_wxyz.begin());
  std::copy(std::begin(s.base_gyro_B), std::end(s.base_gyro_B), t.base_gyro_B.begin());
  std::copy(std::begin(s.base_acc_B), std::end(s.base_acc_B), t.base_acc_B.begin());
  return t;
}

}  // namespace steepwalk::tick::test
