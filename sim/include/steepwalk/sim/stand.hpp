// steepwalk::sim stiff-PD stand — the simulator's self-test driver (SW-SIM-040 … 042, "the robot held by a stiff joint PD"
// and `steepwalk sim --pd-stand T`): HyQ starts in the stand pose of the chosen terrain and is held by a joint PD
// on the sensor readings, τ = τ_ff + K_p (q_ref − q) − K_d q̇, with q_ref the initial joint angles and τ_ff the
// static torques of the intended foot forces (g_leg − Jᵀ f; flat and slope: the weight shared equally and
// vertically; groove: each foot's force along its wall normal, N = W / (4 cos θ), which needs no friction). No
// controller is involved. The result carries the numbers the CLI prints.
#pragma once

#include "steepwalk/sim/simulator.hpp"

#include <cstdint>
#include <string>

namespace steepwalk::sim {

struct StandConfig {
  enum class TerrainKind : int { kFlat = 0, kSlope = 1, kGroove = 2 };
  TerrainKind terrain = TerrainKind::kFlat;
  double angle_deg = 50.0;   ///< slope or groove angle
  double mu = 1.0;           ///< friction coefficient of the simulated ground (static = kinetic)
  double duration_s = 20.0;  ///< simulated time
  double kp_Nm_rad = 3000.0;
  double kd_Nm_s_rad = 30.0;
  std::uint64_t seed = 1;
  int substeps = 1;          ///< as SimulatorOptions
  std::string log_path;      ///< CSV log when not empty (100 Hz)
  bool progress = false;     ///< progress bar on stderr for runs longer than a few seconds of wall time
};

struct StandResult {
  double max_foot_slip_m = 0.0;  ///< largest tangential displacement of a foot's contact point since touchdown
  double base_drop_m = 0.0;      ///< initial minus final base height
  double sim_time_s = 0.0;
  double wall_s = 0.0;
  double steps_per_s = 0.0;      ///< 1 ms control periods per wall-clock second
  bool all_feet_in_contact = true;  ///< at the end
};

/// Runs the stand. @throws std::invalid_argument for an invalid configuration (from the simulator or terrain).
StandResult run_pd_stand(const model::HyqModel& model, const StandConfig& config);

/// The result as one JSON object (keys as in StandResult).
std::string to_json(const StandResult& r);

}  // namespace steepwalk::sim
