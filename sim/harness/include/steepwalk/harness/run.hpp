// steepwalk::harness run — the closed loop in which every walk is judged (SW-HARN-001): the simulator
// (steepwalk::sim) and the controller, driven only through its C ABI (steepwalk.h), exactly as another simulator
// would drive it. No other part of the controller is linked (tests/spec/check_module_graph.py).
//
// run_walk(options):
//  1. builds the truth: the HyQ model (optionally perturbed: mass scale, CoM offset), the terrain, and the
//     simulator (wall μ, torque limits on/off/lever, torque lag, sensor noise and delay, seed), and starts it in
//     the stand pose of the terrain (groove: every foot on its wall; flat: the default stand; slopes: base level,
//     feet placed by IK on the plane) with the actuators already delivering the torques that hold that stand;
//  2. creates the controller (sw_create_from_yaml with only what the run changes: the preset, the variant, the
//     torque handling, the model's torque limits, the extra YAML; an empty document is the defaults, the tested
//     configuration; a copy goes to the output directory as controller.yaml), gives it the operator's terrain
//     (sw_set_terrain: the normal of the surface under each foot from the terrain geometry, rotated by the
//     configured normal error, and the controller's μ) and the walk (sw_walk; SW_ERR_NOT_READY from a controller
//     without a gait is tolerated: the robot then stands for the whole max time);
//  3. loops sim.step(τ) → sensors → sw_step → τ at 1 kHz until the walk is done (true or estimated travel reached
//     and the controller standing for settle_s), a fall, a SW_SAFE_STOP (each followed by linger_s more seconds
//     so the logs show what happened), or max time;
//  4. judges from ground truth (judge.hpp) and, with an output directory, writes the CSV logs (100 Hz) and
//     summary.json (summary.hpp). report.html is made afterwards by scripts/report/make_report.py.
#pragma once

#include "steepwalk/harness/judge.hpp"

#include <steepwalk/steepwalk.h>

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

namespace steepwalk::harness {

enum class TerrainKind : int {
  kFlat = 0,     ///< z = 0
  kSlope = 1,    ///< one plane rising towards +y (the groove's left wall extended, sim::Terrain::inclined)
  kSlopeUp = 2,  ///< one plane rising towards +x: uphill in the walking direction
  kGroove = 3,   ///< V-groove z = |y| tan θ along the x axis
  kBoxStep = 4,  ///< flat ground z = 0 with a box step (RunOptions::box_step) across the path
};

/// The box of TerrainKind::kBoxStep: x ∈ [x_m, x_m + length_m], |y| ≤ width_m / 2, z ∈ [0, height_m] (m, > 0).
struct BoxStep {
  double x_m = 0.6;
  double length_m = 0.6;
  double width_m = 2.0;
  double height_m = 0.05;
};
enum class TorqueLimitMode : int { kOn = 0, kOff = 1, kLever = 2 };
/// How --normal-error rotates the controller's normals about the groove axis (world x).
enum class NormalErrorMode : int {
  kSteeper = 0,  ///< each wall's normal tilted away from vertical by +e (the controller thinks θ + e)
  kRoll = 1,     ///< every normal rotated by the same +e about +x (as if the groove were rolled)
};

/// Perturbations of the simulated truth (the controller keeps its nominal model).
struct TruthPerturbation {
  double mass_scale = 1.0;             ///< every body's mass and inertia times this (e.g. 0.95 … 1.05)
  Vec3 com_offset_B = Vec3::Zero();    ///< shift of the whole robot's CoM (m, base frame), by moving the trunk CoM
  double torque_lag_s = 0.005;         ///< first-order torque-tracking time constant of the actuators
  double sensor_delay_s = 0.0;         ///< sensor delay, rounded to whole 1 ms ticks (≤ 16 ms)
};

struct RunOptions {
  TerrainKind terrain = TerrainKind::kGroove;
  double angle_deg = 50.0;          ///< groove wall or slope inclination
  BoxStep box_step{};               ///< the step of TerrainKind::kBoxStep
  double mu_sim = 1.0;              ///< friction of the simulated terrain (static = kinetic)
  double mu_ctrl = 0.5;             ///< friction coefficient given to the controller (sw_terrain.mu)
  TorqueLimitMode torque_limits = TorqueLimitMode::kOn;
  /// The controller's configuration preset (sw_create's `preset:`): "default", the tested configuration, or
  /// "paper", the paper's choices (docs/configuration.md).
  std::string preset = "default";
  /// The controller's handling of the joint-torque limits, when the run sets it: true = hard rows of the GRF QP
  /// (controller key torque_limit_constraints; the default configuration's: with the paper's cost-only handling
  /// HyQ's lone hind HAA saturates at 150 N m at 50°, docs/groove.md); false = the paper's cost only (W_τ).
  /// Unset: the preset's.
  std::optional<bool> torque_rows;
  bool sensor_noise = true;         ///< the simulator's default noise levels (SW-SIM-044)
  std::uint64_t seed = 1;
  double distance_m = 2.5;          ///< sw_walk(distance); 0: stand only
  double max_time_s = 0.0;          ///< sim-time limit; 0: automatic (60 s + 1.5 × the nominal walk time)
  double settle_s = 2.0;            ///< standing time after the travel is reached before the run ends
  double linger_s = 1.0;            ///< time simulated after a fall or a safe stop before the run ends
  std::string variant = "wbc";      ///< wbc | high-gain-pd | flat-normals | gravity-comp: the YAML's `variant:`
  /// Extra top-level YAML of the controller's configuration (docs/configuration.md), e.g.
  /// "controller:\n  mu: 0.6".
  std::string controller_yaml;
  double normal_error_deg = 0.0;    ///< rotation of the controller's normals about the groove axis
  NormalErrorMode normal_error_mode = NormalErrorMode::kSteeper;
  TruthPerturbation truth{};
  int substeps = 1;                 ///< simulator substeps per 1 ms (the simulator's default)
  std::string output_dir;           ///< CSV logs + summary.json + plans.csv here; empty: no files
  /// Also write grf.bin into output_dir: every controlled tick's GRF QP record (certificate_log.hpp, ≈ 100 bytes
  /// per tick), for the exact recheck of every certified force (verification/).
  bool grf_log = false;
  double log_rate_hz = 100.0;
  JudgeCriteria criteria_overrides{};  ///< thresholds (distance and μ are filled from the options)
};

/// The C ABI's name of a controller variant: "wbc", "high_gain_pd", "flat_normals", "gravity_compensation" for
/// the CLI's wbc, high-gain-pd, flat-normals, gravity-comp (the ABI's spellings are accepted too).
/// @throws std::invalid_argument for any other name.
std::string abi_variant_name(const std::string& variant);

/// The nominal sim time of a walk: 44 s per gait cycle (4 legs × (4 + 2.5 + 2 + 2.5) s) advancing 2·stepLoff.
double nominal_walk_time_s(double distance_m) noexcept;
/// max_time_s, or the automatic limit when it is 0.
double effective_max_time_s(const RunOptions& o) noexcept;

struct Progress {
  double fraction = 0.0;      ///< 0 … 1 of the run (travel for a walk, time for a stand)
  double sim_s = 0.0;
  double max_sim_s = 0.0;
  double distance_m = 0.0;    ///< true travel so far
  std::int32_t phase = 0;
  std::int32_t status = 0;
};
/// Called about every 100 ms of sim time.
using ProgressFn = std::function<void(const Progress&)>;

struct RunResult {
  JudgeReport judge;
  bool pass = false;                ///< judge.pass
  double distance_est_m = 0.0;      ///< the controller's estimate (sw_telemetry.distance_walked_m)
  double sim_s = 0.0;
  double wall_s = 0.0;
  double realtime_factor = 0.0;     ///< sim_s / wall_s
  std::string end_reason;           ///< "distance", "fall", "safe_stop", "max_time", "create_failed", "terrain_rejected"
  std::int32_t terrain_status = SW_OK;  ///< sw_set_terrain's return
  std::int32_t walk_status = SW_OK;     ///< sw_walk's return (SW_ERR_NOT_READY: no gait; the robot stood)
  std::string controller_error;     ///< sw_create's message when it failed
  std::string controller_config;       ///< the YAML given to sw_create_from_yaml ("" = the defaults)
  std::string controller_config_path;  ///< its copy in the output directory ("" when none was written)
  bool have_counters = false;
  sw_counters counters{};
  std::array<std::string, SW_NUM_FAULT_BITS> fault_names{};  ///< sw_fault_name(1 << k)
  std::array<Vec3, kNumLegs> assumed_normal_W{};             ///< what the controller was told
  double start_base_z_m = 0.0;
  double start_tilt_rad = 0.0;      ///< base tilt of the start stand on a slope (0: level)
  RunOptions options;
  std::string summary_path, controller_log_path, sim_log_path;
  std::string plan_log_path, grf_log_path;  ///< plans.csv, grf.bin ("" when not written)
  std::string swing_log_path;               ///< swings.csv ("" when not written)
};

/// Runs one closed-loop walk. @throws std::invalid_argument for invalid options (naming the value) or when the
/// output directory cannot be written; a controller that cannot be created is a failed run, not an exception.
RunResult run_walk(const RunOptions& options, const ProgressFn& progress = {});

/// Option names for summaries and the CLI: "flat", "slope", "slope-up", "groove"; "on", "off", "lever";
/// "steeper", "roll".
const char* terrain_name(TerrainKind k) noexcept;
const char* torque_limit_name(TorqueLimitMode m) noexcept;
const char* normal_error_mode_name(NormalErrorMode m) noexcept;

/// The truth model: nominal HyQ with the perturbation applied. @throws std::invalid_argument for a mass scale
/// outside [0.5, 2] or a CoM offset above 0.1 m.
model::HyqModel perturbed_model(const TruthPerturbation& p);

/// The operator's terrain for the controller: the normal of the surface under each foot of the simulator's
/// current pose, rotated by the normal error. The C struct's mu is mu_ctrl.
sw_terrain assumed_terrain(const sim::Simulator& simulator, const RunOptions& options);

}  // namespace steepwalk::harness
