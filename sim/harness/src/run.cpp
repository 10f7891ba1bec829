// run_walk: the closed loop simulator ⇄ controller through the C ABI (run.hpp). The only harness file that calls
// sw_* functions.
#include "steepwalk/harness/run.hpp"

#include "steepwalk/harness/start.hpp"
#include "steepwalk/harness/summary.hpp"

#include <steepwalk/sim/contact.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>

namespace steepwalk::harness {
namespace {

[[noreturn]] void fail(const std::string& what) { throw std::invalid_argument("harness::run_walk: " + what); }

void check_options(const RunOptions& o) {
  const auto finite_range = [](double v, double lo, double hi, const char* name) {
    if (!std::isfinite(v) || v < lo || v > hi)
      fail(std::string(name) + " must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
           std::to_string(v));
  };
  finite_range(o.angle_deg, 0.0, o.terrain == TerrainKind::kGroove ? 70.0 : 89.0, "angle_deg");
  finite_range(o.mu_sim, 1e-3, 10.0, "mu_sim");
  finite_range(o.mu_ctrl, 1e-3, 10.0, "mu_ctrl");
  finite_range(o.distance_m, 0.0, 4.5, "distance_m");  // the groove is 10 m long, the robot starts at its middle
  finite_range(o.max_time_s, 0.0, 1e5, "max_time_s");
  finite_range(o.settle_s, 0.0, 600.0, "settle_s");
  finite_range(o.linger_s, 0.0, 600.0, "linger_s");
  finite_range(o.normal_error_deg, -89.0, 89.0, "normal_error_deg");
  finite_range(o.truth.torque_lag_s, 0.0, 0.1, "truth.torque_lag_s");
  finite_range(o.truth.sensor_delay_s, 0.0, sim::kMaxSensorDelayTicks * 1e-3, "truth.sensor_delay_s");
  finite_range(o.log_rate_hz, 1e-3, 1000.0, "log_rate_hz");
  if (o.substeps < 1 || o.substeps > 64) fail("substeps must be in [1, 64], got " + std::to_string(o.substeps));
  (void)abi_variant_name(o.variant);
  if (o.preset != "default" && o.preset != "paper") fail("preset must be default or paper, got '" + o.preset + "'");
}

std::string status_text(std::int32_t s) {
  const char* n = sw_status_name(s);
  return n != nullptr ? n : std::to_string(s);
}

// The controller's configuration of a run: only what the run changes (an empty document is the defaults).
std::string controller_yaml(const RunOptions& o) {
  std::string y;
  if (o.preset != "default") y += "preset: " + o.preset + "\n";
  const std::string variant = abi_variant_name(o.variant);
  if (variant != "wbc") y += "variant: " + variant + "\n";
  // (a `controller:` or `model:` section of the extra YAML then must not repeat: the duplicate key is an error
  // naming it)
  if (o.torque_rows)
    y += std::string("controller:\n  torque_limit_constraints: ") + (*o.torque_rows ? "true" : "false") + "\n";
  // The controller knows the robot's actuators: the run's torque-limit mode is also its model's (section `model`,
  // key torque_limit_model), so its torque rows, clamp and saturation flags bound what the actuators can deliver.
  if (o.torque_limits != TorqueLimitMode::kOn)
    y += std::string("model:\n  torque_limit_model: ") + (o.torque_limits == TorqueLimitMode::kOff ? "none" : "lever") +
         "\n";
  if (!o.controller_yaml.empty()) y += o.controller_yaml + (o.controller_yaml.back() == '\n' ? "" : "\n");
  return y;
}

struct ControllerDeleter {
  void operator()(sw_controller* c) const noexcept { sw_destroy(c); }
};

}  // namespace

RunResult run_walk(const RunOptions& o, const ProgressFn& progress) {
  check_options(o);
  RunResult res;
  res.options = o;
  for (int b = 0; b < SW_NUM_FAULT_BITS; ++b) {
    const char* n = sw_fault_name(1u << b);
    res.fault_names[static_cast<std::size_t>(b)] = n != nullptr ? n : "bit" + std::to_string(b);
  }

  // ---- truth: model, terrain, simulator, start pose ----
  const model::HyqModel truth = perturbed_model(o.truth);
  const sim::Terrain terrain = make_terrain(o);
  sim::SimulatorOptions so;
  so.seed = o.seed;
  so.substeps = o.substeps;
  so.contact.mu_static = o.mu_sim;
  so.contact.mu_kinetic = o.mu_sim;
  so.torque_limits = o.torque_limits != TorqueLimitMode::kOff;
  so.torque_limit_model = o.torque_limits == TorqueLimitMode::kLever ? model::TorqueLimitModel::kLeverArm
                                                                     : model::TorqueLimitModel::kUrdfConstant;
  so.torque_lag_s = o.truth.torque_lag_s;
  so.sensors.enabled = o.sensor_noise;
  so.sensors.delay_ticks = static_cast<int>(std::lround(o.truth.sensor_delay_s / so.control_period_s));
  sim::Simulator simulator(truth, terrain, so);  // starts in reset_stand(): groove stand or the plane's stand
  if (o.terrain == TerrainKind::kSlope || o.terrain == TerrainKind::kSlopeUp) {
    // Base level, as the walk keeps it (Sec. 4.2.1), or as level as the legs allow; if nothing works, the
    // simulator's stand aligned with the plane stays.
    const double tilt = reset_stand_level(simulator);
    res.start_tilt_rad = tilt >= 0.0 ? tilt : o.angle_deg * std::acos(-1.0) / 180.0;
  }
  const model::JointVector tau_hold = holding_torques(simulator);
  simulator.set_applied_torques(tau_hold);
  res.start_base_z_m = simulator.state().p_WB.z();
  const double start_x = simulator.state().p_WB.x();

  // ---- output files ----
  if (!o.output_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(o.output_dir, ec);
    if (ec) fail("cannot create the output directory '" + o.output_dir + "': " + ec.message());
    res.summary_path = (std::filesystem::path(o.output_dir) / "summary.json").string();
    res.controller_log_path = (std::filesystem::path(o.output_dir) / "controller.csv").string();
    res.sim_log_path = (std::filesystem::path(o.output_dir) / "sim.csv").string();
  }
  res.controller_config = controller_yaml(o);
  if (!o.output_dir.empty()) {
    const std::filesystem::path p = std::filesystem::path(o.output_dir) / "controller.yaml";
    std::error_code ec;  // a controller.yaml of an earlier run in the same directory would mislead
    std::filesystem::remove(p, ec);
    if (!res.controller_config.empty()) {
      std::ofstream f(p);
      if (!f) fail("cannot write the controller configuration '" + p.string() + "'");
      f << res.controller_config;
      res.controller_config_path = p.string();
    }
  }

  // ---- the controller, through the C ABI only ----
  char error[512] = {0};
  std::unique_ptr<sw_controller, ControllerDeleter> controller(
      sw_create_from_yaml(res.controller_config.c_str(), error, sizeof error));

  const sw_terrain assumed = assumed_terrain(simulator, o);
  for (int k = 0; k < kNumLegs; ++k)
    res.assumed_normal_W[k] = Vec3(assumed.normal_W[k][0], assumed.normal_W[k][1], assumed.normal_W[k][2]);

  JudgeCriteria criteria = o.criteria_overrides;
  criteria.distance_m = o.distance_m;
  criteria.mu_sim = o.mu_sim;
  criteria.mu_ctrl = o.mu_ctrl;
  criteria.assumed_normal_W = res.assumed_normal_W;
  criteria.control_period_s = so.control_period_s;
  criteria.sphere_names = hyq_sphere_names(truth);
  Judge judge(criteria);
  judge.start(truth_sample(simulator));

  const auto finish = [&](const std::string& reason) {
    res.end_reason = reason;
    judge.finish(truth_sample(simulator));
    res.judge = judge.report();
    res.pass = res.judge.pass;
    res.sim_s = simulator.time_s();
    if (!res.summary_path.empty()) write_summary_json(res, res.summary_path);
    return res;
  };
  if (!controller) {
    res.controller_error = error;
    return finish("create_failed");
  }
  res.terrain_status = sw_set_terrain(controller.get(), &assumed);
  if (res.terrain_status != SW_OK) {
    res.controller_error = "sw_set_terrain returned " + status_text(res.terrain_status);
    return finish("terrain_rejected");
  }

  std::unique_ptr<ControllerLog> clog;
  if (!o.output_dir.empty()) {
    simulator.open_log(res.sim_log_path, o.log_rate_hz);
    clog = std::make_unique<ControllerLog>(res.controller_log_path, o.log_rate_hz, res.assumed_normal_W);
  }

  // ---- the loop ----
  const double max_time = effective_max_time_s(o);
  const double dt = so.control_period_s;
  // The walk is requested after a short stand (the estimator initialises on the first ticks) and again every
  // second while the controller answers SW_ERR_NOT_READY (a controller without a gait keeps answering so: then the
  // robot stands for the whole max time).
  constexpr double kWalkRequestAfter_s = 0.5;
  bool walk_accepted = o.distance_m <= 0.0;
  double next_walk_request_s = kWalkRequestAfter_s;
  res.walk_status = o.distance_m <= 0.0 ? SW_OK : SW_ERR_NOT_READY;

  using Clock = std::chrono::steady_clock;
  const Clock::time_point wall0 = Clock::now();
  // The first reading: 1 ms under the holding torques, plus the sensor delay, so that the delayed readings the
  // controller sees start fresh (the simulator repeats its first frame until its delay line has filled, and a
  // repeated time stamp is a sensor fault for the controller).
  sw_sensors sensors = simulator.step(tau_hold);
  for (int k = 0; k < so.sensors.delay_ticks; ++k) sensors = simulator.step(tau_hold);
  ControllerSample cs;
  model::JointVector tau = tau_hold;
  double t_reached = -1.0, t_stand_since = -1.0, t_event = -1.0;
  std::string event;
  for (long tick = 0;; ++tick) {
    const Clock::time_point a = Clock::now();
    cs.step_status = sw_step(controller.get(), &sensors, &cs.command);
    const Clock::time_point b = Clock::now();
    cs.tick_wall_s = std::chrono::duration<double>(b - a).count();
    cs.have_telemetry = sw_get_telemetry(controller.get(), &cs.telemetry) == SW_OK &&
                        sw_get_telemetry_ext(controller.get(), &cs.telemetry_ext) == SW_OK;
    for (int j = 0; j < kNumJoints; ++j) tau[j] = cs.command.tau_Nm[j];
    sensors = simulator.step(tau);
    const TruthSample truth_now = truth_sample(simulator);
    judge.observe(truth_now, &cs);
    if (clog) clog->maybe_write(tick, truth_now, cs);
    const double t = simulator.time_s();

    if (!walk_accepted && t >= next_walk_request_s) {
      res.walk_status = sw_walk(controller.get(), o.distance_m);
      walk_accepted = res.walk_status == SW_OK;
      next_walk_request_s = t + 1.0;
    }
    if (progress && tick % 100 == 0) {
      Progress p;
      p.sim_s = t;
      p.max_sim_s = max_time;
      p.distance_m = truth_now.base_pos_W.x() - start_x;
      p.phase = cs.command.phase;
      p.status = cs.step_status;
      const double by_time = t / max_time;
      p.fraction = o.distance_m > 0.0 && walk_accepted ? std::max(0.0, p.distance_m / o.distance_m) : by_time;
      p.fraction = std::min(1.0, std::max(p.fraction, 0.0));
      progress(p);
    }

    // ---- termination ----
    if (event.empty() && judge.fell()) {
      event = "fall";
      t_event = t;
    }
    if (event.empty() && judge.safe_stop()) {
      event = "safe_stop";
      t_event = t;
    }
    if (!event.empty() && t - t_event >= o.linger_s) break;
    if (event.empty() && o.distance_m > 0.0 && walk_accepted) {
      const double travel = truth_now.base_pos_W.x() - start_x;
      const bool reached =
          travel >= o.distance_m || (cs.have_telemetry && cs.telemetry.distance_walked_m >= o.distance_m);
      if (reached && t_reached < 0.0) t_reached = t;
      if (t_reached >= 0.0) {
        if (cs.command.phase == SW_PHASE_STAND) {
          if (t_stand_since < 0.0) t_stand_since = t;
        } else {
          t_stand_since = -1.0;
        }
        // Done when the controller has stood for settle_s, or 60 s after the distance was reached at the latest.
        if ((t_stand_since >= 0.0 && t - t_stand_since >= o.settle_s) || t - t_reached >= 60.0) {
          event = "distance";
          break;
        }
      }
    }
    if (t >= max_time - 0.5 * dt) {
      if (event.empty()) event = "max_time";
      break;
    }
  }
  res.wall_s = std::chrono::duration<double>(Clock::now() - wall0).count();
  res.have_counters = sw_get_counters(controller.get(), &res.counters) == SW_OK;
  if (cs.have_telemetry) res.distance_est_m = cs.telemetry.distance_walked_m;
  simulator.close_log();
  clog.reset();
  res.sim_s = simulator.time_s();
  res.realtime_factor = res.wall_s > 0.0 ? res.sim_s / res.wall_s : 0.0;
  return finish(event);
}

}  // namespace steepwalk::harness
