// run_walk: the closed loop simulator ⇄ controller through the C ABI (run.hpp). The only harness file that calls
// sw_* functions.
#include "steepwalk/harness/run.hpp"

#include "steepwalk/harness/certificate_log.hpp"
#include "steepwalk/harness/start.hpp"
#include "steepwalk/harness/summary.hpp"

#include <steepwalk/sim/contact.hpp>

#include <algorithm>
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
  if (o.terrain == TerrainKind::kBoxStep) {
    finite_range(o.box_step.x_m, 0.3, 100.0, "box_step.x_m");  // ahead of the start stand's front feet
    finite_range(o.box_step.length_m, 0.01, 100.0, "box_step.length_m");
    finite_range(o.box_step.width_m, 0.01, 100.0, "box_step.width_m");
    finite_range(o.box_step.height_m, 0.001, 0.5, "box_step.height_m");
  }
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

sim::SimulatorOptions simulator_options(const RunOptions& o) {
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
  return so;
}

// The stand the run starts from: on a slope the base as level as the legs allow (Sec. 4.2.1), or the simulator's
// plane-aligned stand; the actuators already deliver the torques that hold it.
model::JointVector start_stand(const RunOptions& o, sim::Simulator& simulator, RunResult& res) {
  if (o.terrain == TerrainKind::kSlope || o.terrain == TerrainKind::kSlopeUp) {
    const double tilt = reset_stand_level(simulator);
    res.start_tilt_rad = tilt >= 0.0 ? tilt : o.angle_deg * std::acos(-1.0) / 180.0;
  }
  const model::JointVector tau_hold = holding_torques(simulator);
  simulator.set_applied_torques(tau_hold);
  res.start_base_z_m = simulator.state().p_WB.z();
  return tau_hold;
}

// The output files' paths, and the controller's configuration (copied to controller.yaml when not empty).
void prepare_outputs(const RunOptions& o, RunResult& res) {
  res.controller_config = controller_yaml(o);
  if (o.output_dir.empty()) return;
  const std::filesystem::path dir(o.output_dir);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) fail("cannot create the output directory '" + o.output_dir + "': " + ec.message());
  res.summary_path = (dir / "summary.json").string();
  res.controller_log_path = (dir / "controller.csv").string();
  res.sim_log_path = (dir / "sim.csv").string();
  res.plan_log_path = (dir / "plans.csv").string();
  res.swing_log_path = (dir / "swings.csv").string();
  if (o.grf_log) res.grf_log_path = (dir / "grf.bin").string();
  std::error_code ignored;
  if (!o.grf_log) std::filesystem::remove(dir / "grf.bin", ignored);  // an earlier run's would mislead
  const std::filesystem::path p = dir / "controller.yaml";
  std::filesystem::remove(p, ec);  // a controller.yaml of an earlier run in the same directory would mislead
  if (res.controller_config.empty()) return;
  std::ofstream f(p);
  if (!f) fail("cannot write the controller configuration '" + p.string() + "'");
  f << res.controller_config;
  res.controller_config_path = p.string();
}

JudgeCriteria criteria_of(const RunOptions& o, const RunResult& res, const sim::Simulator& simulator,
                          const model::HyqModel& truth) {
  JudgeCriteria c = o.criteria_overrides;
  c.distance_m = o.distance_m;
  c.mu_sim = o.mu_sim;
  c.mu_ctrl = o.mu_ctrl;
  c.assumed_normal_W = res.assumed_normal_W;
  c.control_period_s = simulator.options().control_period_s;
  c.sphere_names = hyq_sphere_names(truth);
  return c;
}

// The 1 kHz loop and its ending: the walk asked for after a short stand (the estimator initialises on the first
// ticks) and again every second while the controller answers SW_ERR_NOT_READY (a controller without a gait keeps
// answering so: then the robot stands for the whole max time); done when the controller has stood for settle_s
// after the distance was reached (60 s after it at the latest), linger_s after a fall or a safe stop, or at the max
// time.
class Loop {
 public:
  Loop(const RunOptions& o, sim::Simulator& simulator, sw_controller* controller, Judge& judge, ControllerLog* log,
       PlanLog* plan_log, GrfLog* grf_log, SwingLog* swing_log, const model::JointVector& tau_hold,
       const ProgressFn& progress)
      : o_(o),
        simulator_(simulator),
        controller_(controller),
        judge_(judge),
        log_(log),
        plan_log_(plan_log),
        grf_log_(grf_log),
        swing_log_(swing_log),
        progress_(progress),
        tau_(tau_hold),
        start_x_(simulator.state().p_WB.x()),
        max_time_(effective_max_time_s(o)),
        walk_accepted_(o.distance_m <= 0.0) {
    // The first reading: 1 ms under the holding torques, plus the sensor delay, so that the delayed readings the
    // controller sees start fresh (the simulator repeats its first frame until its delay line has filled, and a
    // repeated time stamp is a sensor fault for the controller).
    sensors_ = simulator_.step(tau_hold);
    for (int k = 0; k < simulator_.options().sensors.delay_ticks; ++k) sensors_ = simulator_.step(tau_hold);
  }

  /// Runs to the end; returns the end reason.
  std::string run(RunResult& res) {
    res.walk_status = o_.distance_m <= 0.0 ? SW_OK : SW_ERR_NOT_READY;
    for (long tick = 0;; ++tick) {
      const TruthSample truth = step(tick);
      request_walk(res);
      if (progress_ && tick % 100 == 0) report_progress(truth);
      if (done(truth)) break;
    }
    if (cs_.have_telemetry) res.distance_est_m = cs_.telemetry.distance_walked_m;
    return event_;
  }

 private:
  using Clock = std::chrono::steady_clock;

  TruthSample step(long tick) {
    const Clock::time_point a = Clock::now();
    cs_.step_status = sw_step(controller_, &sensors_, &cs_.command);
    const Clock::time_point b = Clock::now();
    cs_.tick_wall_s = std::chrono::duration<double>(b - a).count();
    cs_.have_telemetry = sw_get_telemetry(controller_, &cs_.telemetry) == SW_OK &&
                         sw_get_telemetry_ext(controller_, &cs_.telemetry_ext) == SW_OK;
    for (int j = 0; j < kNumJoints; ++j) tau_[j] = cs_.command.tau_Nm[j];
    sensors_ = simulator_.step(tau_);
    const TruthSample truth = truth_sample(simulator_);
    judge_.observe(truth, &cs_);
    if (log_ != nullptr) log_->maybe_write(tick, truth, cs_);
    if (plan_log_ != nullptr && sw_get_step_plan(controller_, &plan_) == SW_OK) plan_log_->observe(cs_.telemetry_ext.time_s, plan_);
    if (swing_log_ != nullptr && cs_.have_telemetry) {
      const sim::State& st = simulator_.state();
      double pos[3], rpy[3], q[12];
      for (int i = 0; i < 3; ++i) pos[i] = truth.base_pos_W[i], rpy[i] = truth.base_rpy_rad[i];
      for (int j = 0; j < 12; ++j) q[j] = st.q[j];
      swing_log_->observe(truth.time_s, cs_.command.phase, cs_.command.swing_leg, pos, rpy, cs_.telemetry_ext.q_ref_rad,
                          q);
    }
    // Ticks the whole-body controller ran (a safe stop damps without a QP).
    if (grf_log_ != nullptr && (cs_.step_status == SW_OK || cs_.step_status == SW_DEGRADED) &&
        sw_get_grf_record(controller_, &grf_) == SW_OK)
      grf_log_->observe(static_cast<std::uint32_t>(tick), grf_);
    return truth;
  }

  void request_walk(RunResult& res) {
    const double t = simulator_.time_s();
    if (walk_accepted_ || t < next_walk_request_s_) return;
    res.walk_status = sw_walk(controller_, o_.distance_m);
    walk_accepted_ = res.walk_status == SW_OK;
    next_walk_request_s_ = t + 1.0;
  }

  // The run's progress, 0 … 1, never decreasing: the true travel over the distance for a walk (the robot's x may
  // go back a little while its CoM moves over the next support triangle), the time for a stand.
  void report_progress(const TruthSample& truth) {
    Progress p;
    p.sim_s = simulator_.time_s();
    p.max_sim_s = max_time_;
    p.distance_m = truth.base_pos_W.x() - start_x_;
    p.phase = cs_.command.phase;
    p.status = cs_.step_status;
    const double fraction = o_.distance_m > 0.0 && walk_accepted_ ? p.distance_m / o_.distance_m : p.sim_s / max_time_;
    progress_high_ = std::max(progress_high_, std::clamp(fraction, 0.0, 1.0));
    p.fraction = progress_high_;
    progress_(p);
  }

  bool done(const TruthSample& truth) {
    const double t = simulator_.time_s();
    if (event_.empty() && judge_.fell()) event_ = "fall", t_event_ = t;
    if (event_.empty() && judge_.safe_stop()) event_ = "safe_stop", t_event_ = t;
    if (!event_.empty() && t - t_event_ >= o_.linger_s) return true;
    if (event_.empty() && o_.distance_m > 0.0 && walk_accepted_) {
      const double travel = truth.base_pos_W.x() - start_x_;
      const bool reached =
          travel >= o_.distance_m || (cs_.have_telemetry && cs_.telemetry.distance_walked_m >= o_.distance_m);
      if (reached && t_reached_ < 0.0) t_reached_ = t;
      if (t_reached_ >= 0.0) {
        if (cs_.command.phase != SW_PHASE_STAND) {
          t_stand_since_ = -1.0;
        } else if (t_stand_since_ < 0.0) {
          t_stand_since_ = t;
        }
        if ((t_stand_since_ >= 0.0 && t - t_stand_since_ >= o_.settle_s) || t - t_reached_ >= 60.0) {
          event_ = "distance";
          return true;
        }
      }
    }
    if (t >= max_time_ - 0.5 * simulator_.options().control_period_s) {
      if (event_.empty()) event_ = "max_time";
      return true;
    }
    return false;
  }

  const RunOptions& o_;
  sim::Simulator& simulator_;
  sw_controller* controller_;
  Judge& judge_;
  ControllerLog* log_;
  PlanLog* plan_log_;
  GrfLog* grf_log_;
  SwingLog* swing_log_;
  sw_step_plan plan_{};
  sw_grf_record grf_{};
  const ProgressFn& progress_;
  model::JointVector tau_;
  const double start_x_;
  const double max_time_;
  bool walk_accepted_;
  double next_walk_request_s_ = 0.5;  // after a short stand
  sw_sensors sensors_{};
  ControllerSample cs_;
  double t_reached_ = -1.0, t_stand_since_ = -1.0, t_event_ = -1.0;
  double progress_high_ = 0.0;
  std::string event_;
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
  sim::Simulator simulator(truth, make_terrain(o), simulator_options(o));  // starts in reset_stand()
  const model::JointVector tau_hold = start_stand(o, simulator, res);

  // ---- outputs, and the controller through the C ABI only ----
  prepare_outputs(o, res);
  char error[512] = {0};
  std::unique_ptr<sw_controller, ControllerDeleter> controller(
      sw_create_from_yaml(res.controller_config.c_str(), error, sizeof error));
  const sw_terrain assumed = assumed_terrain(simulator, o);
  for (int k = 0; k < kNumLegs; ++k)
    res.assumed_normal_W[k] = Vec3(assumed.normal_W[k][0], assumed.normal_W[k][1], assumed.normal_W[k][2]);

  Judge judge(criteria_of(o, res, simulator, truth));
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

  // ---- the loop ----
  std::unique_ptr<ControllerLog> clog;
  std::unique_ptr<PlanLog> plan_log;
  std::unique_ptr<GrfLog> grf_log;
  std::unique_ptr<SwingLog> swing_log;
  if (!o.output_dir.empty()) {
    swing_log = std::make_unique<SwingLog>(res.swing_log_path, terrain_name(o.terrain), o.angle_deg,
                                           std::array<double, 4>{o.box_step.x_m, o.box_step.length_m,
                                                                 o.box_step.width_m, o.box_step.height_m});
    simulator.open_log(res.sim_log_path, o.log_rate_hz);
    clog = std::make_unique<ControllerLog>(res.controller_log_path, o.log_rate_hz, res.assumed_normal_W);
    plan_log = std::make_unique<PlanLog>(res.plan_log_path);
    if (o.grf_log) grf_log = std::make_unique<GrfLog>(res.grf_log_path);
  }
  const auto wall0 = std::chrono::steady_clock::now();
  Loop loop(o, simulator, controller.get(), judge, clog.get(), plan_log.get(), grf_log.get(), swing_log.get(), tau_hold,
            progress);
  const std::string event = loop.run(res);
  res.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  res.have_counters = sw_get_counters(controller.get(), &res.counters) == SW_OK;
  simulator.close_log();
  clog.reset();
  plan_log.reset();
  grf_log.reset();
  swing_log.reset();
  res.sim_s = simulator.time_s();
  res.realtime_factor = res.wall_s > 0.0 ? res.sim_s / res.wall_s : 0.0;
  return finish(event);
}

}  // namespace steepwalk::harness
