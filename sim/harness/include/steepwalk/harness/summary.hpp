// steepwalk::harness outputs — summary.json and the controller CSV log of a run (SW-HARN-008). Both are plain text
// that python's json/csv modules, pandas or gnuplot read without help; scripts/report/make_report.py turns them
// (with the simulator's own CSV log, sim::Simulator::open_log) into report.html. docs/groove.md lists every key
// and column.
#pragma once

#include "steepwalk/harness/judge.hpp"
#include "steepwalk/harness/run.hpp"

#include <cstdio>
#include <string>

namespace steepwalk::harness {

/// summary.json of a run: the verdict ("pass", "criteria"), the headline numbers (distance_m, distance_est_m,
/// max_stance_slip_m, slip_per_foot_m, fell, min_cone_margin_N, min_cone_margin_des_N, feedback_ratio,
/// realtime_factor, wall_s, sim_s), QP statistics, saturation per joint, fault counts, statuses and the options.
/// Non-finite numbers are written as null.
std::string summary_json(const RunResult& r);
/// Writes summary_json(r) to path. @throws std::invalid_argument if the file cannot be written.
void write_summary_json(const RunResult& r, const std::string& path);

/// The controller log: one CSV row per 1/rate s of sim time with the controller's telemetry next to the truth.
/// Columns (docs/groove.md): t_s, status, phase, swing_leg, faults, qp_status, qp_iterations, qp_kkt,
/// wrench_residual, distance_est_m, com_des_{x,y,z}, com_est_{x,y,z}, com_true_{x,y,z}, base_est_{x,y,z},
/// base_true_{x,y,z}, rpy_est_{r,p,y}, rpy_true_{r,p,y}, then per leg L: grf_des_L_{x,y,z}, grf_est_L_{x,y,z},
/// f_sim_L_{x,y,z}, fn_sim_L, ft_sim_L (simulated force along/across the true normal), fn_des_L, ft_des_L (desired
/// force along/across the assumed normal), stance_L, contact_est_L, contact_sim_L, f_max_L, slip_L; then
/// tau_pd_0..11 and tau_0..11 (commanded).
class ControllerLog {
 public:
  /// @throws std::invalid_argument if the file cannot be opened or the rate is not in (0, 1000] Hz.
  ControllerLog(const std::string& path, double rate_hz, const std::array<Vec3, kNumLegs>& assumed_normal_W);
  ~ControllerLog();
  ControllerLog(const ControllerLog&) = delete;
  ControllerLog& operator=(const ControllerLog&) = delete;

  /// Writes a row when tick is a multiple of the logging period (tick 0 included).
  void maybe_write(long tick, const TruthSample& truth, const ControllerSample& ctrl) noexcept;
  /// The header line (without newline), for the schema test.
  static std::string header();

 private:
  std::FILE* file_ = nullptr;
  long every_ = 10;
  std::array<Vec3, kNumLegs> normal_W_{};
};

}  // namespace steepwalk::harness
