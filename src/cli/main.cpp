// steepwalk: dispatch to the subcommands of command.hpp.
#include "command.hpp"

#include <steepwalk/qp/qp_file.hpp>

#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#ifndef STEEPWALK_VERSION
#error "STEEPWALK_VERSION must be defined by the build (src/cli/CMakeLists.txt)"
#endif

namespace steepwalk::cli {
namespace {

// Add a subcommand here (and its source file in src/cli/CMakeLists.txt).
const Command kCommands[] = {
    {"qp", "solve or benchmark the quadratic programs of a .qp file", kQpUsage, run_qp_command},
    {"sim", "run the simulator's stiff-PD stand on flat ground, a slope or the groove", kSimUsage, run_sim_command},
    {"groove", "walk the groove (or flat ground, a slope) with the controller in the simulator, judged", kGrooveUsage,
     run_groove_command},
};

void print_main_usage(std::FILE* out) {
  std::fputs("usage: steepwalk [--help | --version] <command> [<args>]\n\ncommands:\n", out);
  for (const Command& c : kCommands) {
    std::fprintf(out, "  %-8.*s %.*s\n", static_cast<int>(c.name.size()), c.name.data(),
                 static_cast<int>(c.summary.size()), c.summary.data());
  }
  std::fputs("\n'steepwalk <command> --help' describes one command.\n", out);
}

void print_usage(const Command& c, std::FILE* out) { std::fwrite(c.usage.data(), 1, c.usage.size(), out); }

int run(const std::vector<std::string_view>& args) {
  if (args.empty()) {
    std::fputs("steepwalk: no command given\n", stderr);
    print_main_usage(stderr);
    return kExitUsage;
  }
  if (args[0] == "--help" || args[0] == "-h") {
    print_main_usage(stdout);
    return kExitOk;
  }
  if (args[0] == "--version") {
    std::printf("steepwalk %s\n", STEEPWALK_VERSION);
    return kExitOk;
  }
  for (const Command& c : kCommands) {
    if (args[0] != c.name) continue;
    const Args rest = Args(args).subspan(1);
    if (!rest.empty() && (rest[0] == "--help" || rest[0] == "-h")) {
      print_usage(c, stdout);
      return kExitOk;
    }
    try {
      return c.run(rest);
    } catch (const UsageError& e) {
      std::fprintf(stderr, "steepwalk %.*s: %s\n", static_cast<int>(c.name.size()), c.name.data(), e.what());
      print_usage(c, stderr);
      return kExitUsage;
    } catch (const qp::ParseError& e) {
      std::fprintf(stderr, "%s\n", e.what());
      return kExitFailure;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "steepwalk %.*s: %s\n", static_cast<int>(c.name.size()), c.name.data(), e.what());
      return kExitFailure;
    }
  }
  std::fprintf(stderr, "steepwalk: unknown command '%.*s'\n", static_cast<int>(args[0].size()), args[0].data());
  print_main_usage(stderr);
  return kExitUsage;
}

}  // namespace
}  // namespace steepwalk::cli

int main(int argc, char** argv) {
  const std::vector<std::string_view> args(argv + (argc > 0 ? 1 : 0), argv + argc);
  return steepwalk::cli::run(args);
}
