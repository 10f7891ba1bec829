// `steepwalk sim`: runs the simulator's stiff-PD stand (SW-SIM-040 … 042) and prints one JSON object. No controller is
// involved: the joints are held by a PD on the sensor readings (sim/include/steepwalk/sim/stand.hpp).
#include "args.hpp"
#include "command.hpp"

#include <steepwalk/model/hyq_model.hpp>
#include <steepwalk/sim/stand.hpp>

#include <charconv>
#include <cstdio>
#include <limits>
#include <string>
#include <system_error>

namespace steepwalk::cli {

const std::string_view kSimUsage =
    "usage: steepwalk sim --terrain flat|slope|groove [--angle-deg A] [--mu-sim M] --pd-stand T [--json]\n"
    "                     [--seed S] [--substeps N] [--log FILE.csv]\n"
    "\n"
    "Holds HyQ at its stand pose on the terrain with a stiff joint PD for T seconds of simulated time (no\n"
    "controller) and prints one JSON object: max_foot_slip_m (largest tangential displacement of a foot's contact\n"
    "point since touchdown), base_drop_m, sim_time_s, wall_s, steps_per_s (1 ms control periods per wall second),\n"
    "all_feet_in_contact. A progress bar goes to stderr for runs longer than a few seconds of wall time.\n"
    "\n"
    "  --terrain      flat ground, a single inclined plane (slope) or the V-groove (walls z = |y| tan A)\n"
    "  --angle-deg A  slope or wall inclination in degrees (default 50; groove 0..70)\n"
    "  --mu-sim M     friction coefficient of the simulated ground (default 1.0)\n"
    "  --pd-stand T   simulated seconds (required)\n"
    "  --json         print the JSON object (the only output format; accepted for clarity)\n"
    "  --seed S       sensor-noise seed (default 1)\n"
    "  --substeps N   integrator substeps per 1 ms control period (default 1)\n"
    "  --log FILE     CSV log at 100 Hz\n"
    "\n"
    "exit status: 0 when the run completed, 1 for an invalid configuration, 2 for a bad command line.\n";

int run_sim_command(Args args) {
  sim::StandConfig config;
  bool have_terrain = false;
  bool have_duration = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string_view a = args[i];
    const auto value = [&]() -> std::string_view {
      if (i + 1 >= args.size()) throw UsageError(std::string(a) + " expects a value");
      return args[++i];
    };
    if (a == "--terrain") {
      const std::string_view v = value();
      if (v == "flat") {
        config.terrain = sim::StandConfig::TerrainKind::kFlat;
      } else if (v == "slope") {
        config.terrain = sim::StandConfig::TerrainKind::kSlope;
      } else if (v == "groove") {
        config.terrain = sim::StandConfig::TerrainKind::kGroove;
      } else {
        throw UsageError("--terrain expects flat, slope or groove, got '" + std::string(v) + "'");
      }
      have_terrain = true;
    } else if (a == "--angle-deg") {
      config.angle_deg = parse_number(a, value());
    } else if (a == "--mu-sim") {
      config.mu = parse_number(a, value());
    } else if (a == "--pd-stand") {
      config.duration_s = parse_number(a, value());
      if (!(config.duration_s > 0.0)) throw UsageError("--pd-stand expects a positive duration in seconds");
      have_duration = true;
    } else if (a == "--json") {
      // JSON is the only output format.
    } else if (a == "--seed") {
      config.seed = static_cast<std::uint64_t>(parse_integer(a, value(), 0, std::numeric_limits<long>::max()));
    } else if (a == "--substeps") {
      config.substeps = static_cast<int>(parse_integer(a, value(), 1, 64));
    } else if (a == "--log") {
      config.log_path = std::string(value());
    } else {
      throw UsageError("unknown option '" + std::string(a) + "'");
    }
  }
  if (!have_terrain) throw UsageError("--terrain is required");
  if (!have_duration) throw UsageError("--pd-stand T is required");
  config.progress = true;

  const model::HyqModel model;
  const sim::StandResult result = sim::run_pd_stand(model, config);  // std::invalid_argument → exit 1 in main
  std::printf("%s\n", sim::to_json(result).c_str());
  return kExitOk;
}

}  // namespace steepwalk::cli
