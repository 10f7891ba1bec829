// The `steepwalk` command-line program: one table of subcommands (main.cpp). A later subcommand (`sim`,
// `groove`) is one more source file defining its run function and one more entry in kCommands.
#pragma once

#include <span>
#include <stdexcept>
#include <string_view>

namespace steepwalk::cli {

using Args = std::span<const std::string_view>;

/// Exit codes shared by every subcommand.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;  ///< bad input file, I/O error, solver construction failure
inline constexpr int kExitUsage = 2;    ///< bad command line: usage goes to stderr

/// Thrown by a subcommand for a bad command line; main prints the message and the subcommand's usage and exits 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Command {
  std::string_view name;
  std::string_view summary;  ///< one line for `steepwalk --help`
  std::string_view usage;    ///< full usage text, printed for `steepwalk NAME --help` and on usage errors
  int (*run)(Args args);     ///< args exclude the program and command names; returns the exit code
};

/// `steepwalk qp ...` (qp_command.cpp).
int run_qp_command(Args args);
extern const std::string_view kQpUsage;

/// `steepwalk sim ...` (sim_command.cpp): the simulator's stiff-PD stand.
int run_sim_command(Args args);
extern const std::string_view kSimUsage;

/// `steepwalk groove ...` (groove_command.cpp): one closed-loop walk through the C ABI, judged from ground truth.
int run_groove_command(Args args);
extern const std::string_view kGrooveUsage;

}  // namespace steepwalk::cli
