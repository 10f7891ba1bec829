// `steepwalk groove`: one closed-loop walk of the controller (through its C ABI) in the simulator, judged from
// ground truth (sim/harness), with the CSV logs, summary.json and report.html in the output directory. Exit code
// 0 on pass, 1 on fail, 2 on a usage error.
#include "args.hpp"
#include "command.hpp"

#include <steepwalk/harness/run.hpp>

#include <unistd.h>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>

#ifndef STEEPWALK_SOURCE_DIR
#error "STEEPWALK_SOURCE_DIR must be defined by the build (src/cli/CMakeLists.txt)"
#endif

namespace steepwalk::cli {

const std::string_view kGrooveUsage =
    "usage: steepwalk groove [options]\n"
    "\n"
    "Walks HyQ in the simulator with the steepwalk controller, driven only through its C ABI, and judges the run\n"
    "from the simulator's ground truth (SW-HARN-002 … 006: travel >= distance - 0.05 m, no fall, slip <= 2 cm per "
    "stance, no\n"
    "shin/thigh/trunk contact, no safe stop, >= 99.9 % of ticks SW_OK, every QP certified). Writes DIR/sim.csv and\n"
    "DIR/controller.csv (100 Hz), DIR/summary.json and DIR/report.html (docs/groove.md).\n"
    "\n"
    "  --terrain T         flat | slope | slope-up | groove | box-step (default groove; slope rises towards +y,\n"
    "                      slope-up towards +x, the walking direction; box-step: flat ground and a box 0.6 m ahead,\n"
    "                      0.6 m long, 2 m wide)\n"
    "  --step-height H     the box step's height in m (default 0.05)\n"
    "  --angle DEG         groove wall or slope inclination in degrees (default 50)\n"
    "  --mu-sim M          friction coefficient of the simulated terrain (default 1.0)\n"
    "  --mu-ctrl M         friction coefficient the controller is given (default 0.5)\n"
    "  --torque-limits L   on | off | lever: the URDF's 150 N m, none, or the hydraulic lever model (default on),\n"
    "                      in the simulator and in the controller's model (sw_create model.torque_limit_model\n"
    "                      urdf | none | lever; --controller-yaml must then not have a model: section)\n"
    "  --torque-handling H rows | cost: the controller's torque limits as hard QP rows, or the paper's cost\n"
    "                      only (default: the preset's, rows; --controller-yaml must then not have a controller:\n"
    "                      section)\n"
    "  --preset P          default | paper: the controller's configuration preset (default: the tested\n"
    "                      configuration; paper: the paper's choices, docs/configuration.md)\n"
    "  --noise on|off      the simulator's sensor noise (SW-SIM-044; default on)\n"
    "  --seed N            seed of the simulator's noise (default 1)\n"
    "  --distance M        forward travel to walk, m (default 2.5; 0 = stand)\n"
    "  --substeps N        simulator integration substeps per 1 ms control period (default: the simulator's)\n"
    "  --variant V         wbc | high-gain-pd | flat-normals | gravity-comp (default wbc; Sec. 4.2.4 baselines)\n"
    "  --normal-error DEG  rotate the controller's normals about the groove axis (default 0)\n"
    "  --normal-error-mode steeper|roll\n"
    "                      steeper: each wall's normal away from vertical (the controller thinks theta + DEG);\n"
    "                      roll: every normal by +DEG about +x (default steeper)\n"
    "  --max-time S        sim-time limit, s (default 60 + 1.5 x the nominal walk time, 44 s per 0.22 m)\n"
    "  --mass-scale F      truth: every link's mass and inertia times F (default 1)\n"
    "  --com-offset X,Y,Z  truth: whole-robot CoM shift in the base frame, m (default 0,0,0)\n"
    "  --torque-lag S      truth: actuator torque-lag time constant, s (default 0.005)\n"
    "  --sensor-delay S    truth: sensor delay, s, whole ms (default 0)\n"
    "  --controller-yaml F extra YAML of the controller's configuration (its text is copied in)\n"
    "  --out DIR           output directory (default out/groove-50)\n"
    "  --no-report         do not run scripts/report/make_report.py\n"
    "  --quiet             no progress and no summary lines\n"
    "\n"
    "exit status: 0 when the run passes, 1 when it fails (or the report cannot be made), 2 for a bad command line.\n";

namespace {

harness::Vec3 parse_vec3(std::string_view option, std::string_view value) {
  harness::Vec3 v;
  std::size_t start = 0;
  for (int i = 0; i < 3; ++i) {
    const std::size_t comma = value.find(',', start);
    if ((i < 2) == (comma == std::string_view::npos))
      throw UsageError(std::string(option) + " expects X,Y,Z, got '" + std::string(value) + "'");
    v[i] = parse_number(option, value.substr(start, comma == std::string_view::npos ? value.npos : comma - start));
    start = comma + 1;
  }
  return v;
}

std::string read_file(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "r");
  if (f == nullptr) throw UsageError("--controller-yaml: cannot read '" + path + "'");
  std::string text;
  char buf[4096];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) text.append(buf, n);
  std::fclose(f);
  return text;
}

// Progress on stderr: a bar redrawn in place on a terminal, otherwise one line per 10 %.
class ProgressPrinter {
 public:
  explicit ProgressPrinter(bool enabled) : enabled_(enabled), tty_(::isatty(2) == 1) {}
  void operator()(const harness::Progress& p) {
    if (!enabled_) return;
    const int percent = static_cast<int>(std::floor(100.0 * p.fraction));
    if (tty_) {
      if (percent == last_percent_ && p.sim_s - last_sim_s_ < 1.0) return;
      const int filled = percent / 2;
      std::fprintf(stderr, "\r[%-50s] %3d%%  t = %6.1f / %.0f s  x = %5.2f m  %-8s", std::string(filled, '#').c_str(),
                   percent, p.sim_s, p.max_sim_s, p.distance_m, phase_name(p.phase));
      std::fflush(stderr);
      drawn_ = true;
    } else {
      if (percent / 10 == last_percent_ / 10) return;
      std::fprintf(stderr, "groove: %3d%%  t = %.1f s  x = %.3f m  phase %s\n", percent / 10 * 10, p.sim_s,
                   p.distance_m, phase_name(p.phase));
    }
    last_percent_ = percent;
    last_sim_s_ = p.sim_s;
  }
  void done() {
    if (enabled_ && tty_ && drawn_) std::fputc('\n', stderr);
  }

 private:
  static const char* phase_name(int p) {
    static constexpr const char* kNames[] = {"stand", "move_com", "unload", "swing", "load", "safe"};
    return p >= 0 && p <= 5 ? kNames[p] : "?";
  }
  bool enabled_;
  bool tty_;
  bool drawn_ = false;
  int last_percent_ = -1;
  double last_sim_s_ = -1e9;
};

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (const char c : s) {
    if (c == '\'') {
      q += "'\\''";
    } else {
      q += c;
    }
  }
  return q + "'";
}

// The command line of `steepwalk groove` (kGrooveUsage); range checks of run_walk as usage errors (exit 2) before
// anything runs.
struct GrooveCommand {
  harness::RunOptions run;
  bool report = true;
  bool quiet = false;
};

GrooveCommand parse_groove_command(const Args& args) {
  GrooveCommand cmd;
  harness::RunOptions& o = cmd.run;
  o.output_dir = "out/groove-50";
  bool& report = cmd.report;
  bool& quiet = cmd.quiet;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string_view a = args[i];
    const auto value = [&]() -> std::string_view {
      if (i + 1 >= args.size()) throw UsageError(std::string(a) + " expects a value");
      return args[++i];
    };
    if (a == "--terrain") {
      const std::string_view v = value();
      if (v == "flat") {
        o.terrain = harness::TerrainKind::kFlat;
      } else if (v == "slope") {
        o.terrain = harness::TerrainKind::kSlope;
      } else if (v == "slope-up") {
        o.terrain = harness::TerrainKind::kSlopeUp;
      } else if (v == "groove") {
        o.terrain = harness::TerrainKind::kGroove;
      } else if (v == "box-step") {
        o.terrain = harness::TerrainKind::kBoxStep;
      } else {
        throw UsageError("--terrain expects flat, slope, slope-up, groove or box-step, got '" + std::string(v) + "'");
      }
    } else if (a == "--step-height") {
      o.box_step.height_m = parse_number(a, value());
    } else if (a == "--angle") {
      o.angle_deg = parse_number(a, value());
    } else if (a == "--mu-sim") {
      o.mu_sim = parse_number(a, value());
    } else if (a == "--mu-ctrl") {
      o.mu_ctrl = parse_number(a, value());
    } else if (a == "--torque-limits") {
      const std::string_view v = value();
      if (v == "on") {
        o.torque_limits = harness::TorqueLimitMode::kOn;
      } else if (v == "off") {
        o.torque_limits = harness::TorqueLimitMode::kOff;
      } else if (v == "lever") {
        o.torque_limits = harness::TorqueLimitMode::kLever;
      } else {
        throw UsageError("--torque-limits expects on, off or lever, got '" + std::string(v) + "'");
      }
    } else if (a == "--torque-handling") {
      const std::string_view v = value();
      if (v == "rows") {
        o.torque_rows = true;
      } else if (v == "cost") {
        o.torque_rows = false;
      } else {
        throw UsageError("--torque-handling expects rows or cost, got '" + std::string(v) + "'");
      }
    } else if (a == "--preset") {
      const std::string v(value());
      if (v != "default" && v != "paper") throw UsageError("--preset expects default or paper, got '" + v + "'");
      o.preset = v;
    } else if (a == "--noise") {
      o.sensor_noise = parse_on_off(a, value());
    } else if (a == "--seed") {
      const std::string_view v = value();
      std::uint64_t seed = 0;
      const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), seed);
      if (ec != std::errc{} || end != v.data() + v.size())
        throw UsageError("--seed expects a non-negative integer, got '" + std::string(v) + "'");
      o.seed = seed;
    } else if (a == "--distance") {
      o.distance_m = parse_number(a, value());
    } else if (a == "--substeps") {
      o.substeps = static_cast<int>(parse_integer(a, value(), 1, 64));
    } else if (a == "--variant") {
      const std::string v(value());
      if (v != "wbc" && v != "high-gain-pd" && v != "flat-normals" && v != "gravity-comp")
        throw UsageError("--variant expects wbc, high-gain-pd, flat-normals or gravity-comp, got '" + v + "'");
      o.variant = v;
    } else if (a == "--normal-error") {
      o.normal_error_deg = parse_number(a, value());
    } else if (a == "--normal-error-mode") {
      const std::string_view v = value();
      if (v == "steeper") {
        o.normal_error_mode = harness::NormalErrorMode::kSteeper;
      } else if (v == "roll") {
        o.normal_error_mode = harness::NormalErrorMode::kRoll;
      } else {
        throw UsageError("--normal-error-mode expects steeper or roll, got '" + std::string(v) + "'");
      }
    } else if (a == "--max-time") {
      o.max_time_s = parse_number(a, value());
      if (!(o.max_time_s > 0.0)) throw UsageError("--max-time expects a positive number of seconds");
    } else if (a == "--mass-scale") {
      o.truth.mass_scale = parse_number(a, value());
    } else if (a == "--com-offset") {
      o.truth.com_offset_B = parse_vec3(a, value());
    } else if (a == "--torque-lag") {
      o.truth.torque_lag_s = parse_number(a, value());
    } else if (a == "--sensor-delay") {
      o.truth.sensor_delay_s = parse_number(a, value());
    } else if (a == "--controller-yaml") {
      o.controller_yaml = read_file(std::string(value()));
    } else if (a == "--out") {
      o.output_dir = std::string(value());
      if (o.output_dir.empty()) throw UsageError("--out expects a directory");
    } else if (a == "--no-report") {
      report = false;
    } else if (a == "--quiet") {
      quiet = true;
    } else {
      throw UsageError("unknown option '" + std::string(a) + "'");
    }
  }
  try {
    (void)harness::abi_variant_name(o.variant);
    if (o.distance_m < 0.0 || o.distance_m > 4.5) throw std::invalid_argument("--distance must be in [0, 4.5] m");
    if (o.angle_deg < 0.0 || o.angle_deg > (o.terrain == harness::TerrainKind::kGroove ? 70.0 : 89.0))
      throw std::invalid_argument("--angle out of range for the terrain (groove 0..70, slopes 0..89)");
    if (o.mu_sim <= 0.0 || o.mu_ctrl <= 0.0) throw std::invalid_argument("--mu-sim and --mu-ctrl must be > 0");
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }

  return cmd;
}

// The verdict, the headline numbers and each criterion on stdout.
void print_result(const harness::RunOptions& o, const harness::RunResult& r) {
  const harness::JudgeReport& g = r.judge;
  std::printf(
      "groove: %s (%s)  distance %.3f m (estimated %.3f m, target %.2f m)  sim %.1f s  wall %.1f s  "
      "%.1fx real time\n",
      r.pass ? "PASS" : "FAIL", r.end_reason.c_str(), g.distance_m, r.distance_est_m, o.distance_m, r.sim_s, r.wall_s,
      r.realtime_factor);
  std::printf(
      "groove: max stance slip %.4f m  fell %s  min cone margin %.1f N (desired %.1f N)  feedback ratio "
      "%.3f\n",
      g.max_stance_slip_m, g.fell ? "yes" : "no", g.min_cone_margin_N, g.min_cone_margin_des_N, g.feedback_ratio);
  for (const harness::Criterion& c : g.criteria) {
    std::printf("  %-16s %-4s %.6g %s %.6g  %s\n", c.name.c_str(), c.pass ? "ok" : "FAIL", c.value, c.relation.c_str(),
                c.threshold, c.detail.c_str());
  }
  if (!r.controller_error.empty()) std::printf("groove: controller: %s\n", r.controller_error.c_str());
  if (r.walk_status != SW_OK)
    std::printf("groove: sw_walk was not accepted (status %d): the robot stood for the whole run\n", r.walk_status);
}

// scripts/report/make_report.py over the run's directory (STEEPWALK_REPORT_SCRIPT overrides the script).
bool make_report(const harness::RunOptions& o, bool quiet) {
  const char* override_script = std::getenv("STEEPWALK_REPORT_SCRIPT");
  const std::string script = override_script != nullptr && *override_script != '\0'
                                 ? std::string(override_script)
                                 : std::string(STEEPWALK_SOURCE_DIR) + "/scripts/report/make_report.py";
  const std::string python = std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  const std::string cmd =
      python + " " + shell_quote(script) + " " + shell_quote(o.output_dir) + (quiet ? " --quiet" : "");
  if (std::system(cmd.c_str()) != 0) {
    std::fprintf(stderr, "steepwalk groove: the report script failed (%s)\n", cmd.c_str());
    return false;
  }
  if (!quiet) std::printf("groove: report %s/report.html\n", o.output_dir.c_str());
  return true;
}

}  // namespace

int run_groove_command(Args args) {
  const GrooveCommand cmd = parse_groove_command(args);
  ProgressPrinter printer(!cmd.quiet);
  const harness::RunResult r = harness::run_walk(cmd.run, [&printer](const harness::Progress& p) { printer(p); });
  printer.done();
  if (!cmd.quiet) print_result(cmd.run, r);
  if (cmd.report && !make_report(cmd.run, cmd.quiet)) return kExitFailure;
  if (!cmd.quiet) std::printf("groove: summary %s\n", r.summary_path.c_str());
  return r.pass ? kExitOk : kExitFailure;
}

}  // namespace steepwalk::cli
