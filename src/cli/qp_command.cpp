// `steepwalk qp solve` and `steepwalk qp bench`: run the steepwalk::qp solver over every problem of a `.qp` file.
//
// solve: one JSON object per problem on stdout (fields in kQpUsage), and, when the file holds references, the
//   errors against them. Only this checking step reads fstar/xstar; the solver sees ProblemView (H, g, C, bounds).
// bench: parse once, then sweep the file R times in file order, timing every solve; the sweep loop (and nothing
//   else) is bracketed by CALLGRIND_START_INSTRUMENTATION + CALLGRIND_TOGGLE_COLLECT and the reverse, so that
//   under `valgrind --tool=callgrind --collect-atstart=no [--instr-atstart=no]` the total instruction count
//   ÷ (R × problems) is the cost of one solve, certificate included (scripts/callgrind-qp). START/STOP alone would
//   count nothing with --collect-atstart=no: they switch instrumentation, not collection.
//
// Solvers (--solver): `dense` (default) is one DenseSolver sized for the largest n and m in the file; `fixed`
// sends each problem to the smallest fixed-size GRF solver that holds it (Solver<9, 15>, then
// Solver<12, 20>) and fails for anything larger. With --warm every problem starts from the active set
// left by the previous problem in file order (for `fixed`: the previous problem given to the same solver).
#include "args.hpp"
#include "command.hpp"

#include <steepwalk/qp/qp_file.hpp>
#include <steepwalk/qp/solver.hpp>

#include <valgrind/callgrind.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cinttypes>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace steepwalk::cli {

const std::string_view kQpUsage =
    "usage: steepwalk qp solve FILE.qp [--warm] [--solver dense|fixed]\n"
    "       steepwalk qp bench FILE.qp [--warm] [--reps R] [--filter-n N] [--solver dense|fixed] [--no-timing]\n"
    "\n"
    "solve   solves every problem of FILE.qp in file order and prints one JSON object per problem on stdout:\n"
    "        name, status, objective (1/2 x'Hx + g'x + c0), kkt (largest scaled KKT residual), stationarity,\n"
    "        primal, dual_sign, complementarity, iterations, outer_iterations, active (active-set size),\n"
    "        warm_started, solve_ns, n, m; obj_err = |f - f(xstar)|/(1 + |f(xstar)|) and\n"
    "        x_err = |x - xstar|_inf/(1 + |xstar|_inf) when the file gives xstar, fstar_err = |f - fstar|/(1 + "
    "|fstar|)\n"
    "        when it gives fstar; seq and step when given; message unless solved; x (the answer, %.17g);\n"
    "        direction (the ray, %.17g) when unbounded.\n"
    "        Non-finite numbers print as null.\n"
    "        A summary goes to stderr.\n"
    "bench   parses once, then solves the whole file R times in file order (default R = 100) and prints one JSON\n"
    "        line: solves, failures, median_ns, p99_ns (nearest rank), mean_ns, min_ns, max_ns and the same per\n"
    "        class (n, m, group), where group is cold (cold mode), warm (--warm, a tick continuing the sequence of\n"
    "        the previous problem: seq equal, step + 1) or warm-other (--warm, any other problem).\n"
    "\n"
    "options:\n"
    "  --warm          start each problem from the previous problem's active set (one solver reused)\n"
    "  --solver KIND   dense (default): one DenseSolver sized for the largest problem in the file;\n"
    "                  fixed: Solver<9,15> or Solver<12,20>, whichever is the smallest that holds the problem\n"
    "  --reps R        bench: number of sweeps over the file (default 100)\n"
    "  --filter-n N    bench: only the problems with n = N\n"
    "  --no-timing     bench: no clock reads in the sweep (for instruction counts under callgrind)\n"
    "\n"
    "exit status: 0 when the file was processed (whatever the solver statuses), 1 for a malformed or unreadable\n"
    "file (the message names FILE:LINE), 2 for a bad command line.\n";

namespace {

enum class SolverKind { kDense, kFixed };

struct Options {
  std::string file;
  bool warm = false;
  SolverKind solver = SolverKind::kDense;
  long reps = 100;
  std::optional<long> filter_n;
  bool timing = true;
};

Options parse_options(Args args, bool bench) {
  Options o;
  bool have_file = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string_view a = args[i];
    const auto value = [&]() -> std::string_view {
      if (i + 1 >= args.size()) throw UsageError(std::string(a) + " expects a value");
      return args[++i];
    };
    if (a == "--warm") {
      o.warm = true;
    } else if (a == "--solver") {
      const std::string_view v = value();
      if (v == "dense") {
        o.solver = SolverKind::kDense;
      } else if (v == "fixed") {
        o.solver = SolverKind::kFixed;
      } else {
        throw UsageError("--solver expects 'dense' or 'fixed', got '" + std::string(v) + "'");
      }
    } else if (bench && a == "--reps") {
      o.reps = parse_integer(a, value(), 1, std::numeric_limits<long>::max());
    } else if (bench && a == "--filter-n") {
      o.filter_n = parse_integer(a, value(), 1, std::numeric_limits<long>::max());
    } else if (bench && a == "--no-timing") {
      o.timing = false;
    } else if (a.size() > 1 && a[0] == '-') {
      throw UsageError("unknown option '" + std::string(a) + "'");
    } else if (have_file) {
      throw UsageError("more than one FILE given ('" + o.file + "' and '" + std::string(a) + "')");
    } else {
      o.file = std::string(a);
      have_file = true;
    }
  }
  if (!have_file) throw UsageError("no FILE given");
  return o;
}

// The solver (or pair of fixed-size solvers) that a run uses; built once, reused for every problem.
class SolverBank {
 public:
  SolverBank(SolverKind kind, const std::vector<const qp::Problem*>& problems) : kind_(kind) {
    if (kind == SolverKind::kDense) {
      Eigen::Index max_n = 1;
      Eigen::Index max_m = 0;
      for (const qp::Problem* p : problems) {
        max_n = std::max(max_n, p->n());
        max_m = std::max(max_m, p->m());
      }
      dense_.emplace(static_cast<int>(max_n), static_cast<int>(max_m));
      description_ = "dense " + std::to_string(max_n) + "x" + std::to_string(max_m);
      return;
    }
    for (const qp::Problem* p : problems) {
      if (!fits(*p, 12, 20)) {
        throw std::invalid_argument("--solver fixed: problem '" + p->name + "' has n = " + std::to_string(p->n()) +
                                    ", m = " + std::to_string(p->m()) + ", larger than Solver<12, 20>");
      }
    }
    grf3_.emplace();
    grf4_.emplace();
    description_ = "fixed 9x15/12x20";
  }

  const qp::Result& solve(const qp::ProblemView& p, bool warm) noexcept {
    if (kind_ == SolverKind::kDense) {
      last_ = 0;
      return dense_->solve(p, warm);
    }
    if (p.n() <= 9 && p.m() <= 15) {
      last_ = 1;
      return grf3_->solve(p, warm);
    }
    last_ = 2;
    return grf4_->solve(p, warm);
  }

  /// Primal answer of the last solve (n entries).
  [[nodiscard]] Eigen::VectorXd x() const {
    if (last_ == 1) return grf3_->x();
    if (last_ == 2) return grf4_->x();
    return dense_->x();
  }

  /// Unbounded ray of the last solve when its status is unbounded (n entries; qp::check_unbounded_ray).
  [[nodiscard]] Eigen::VectorXd direction() const {
    if (last_ == 1) return grf3_->direction();
    if (last_ == 2) return grf4_->direction();
    return dense_->direction();
  }

  [[nodiscard]] const std::string& description() const noexcept { return description_; }

 private:
  static bool fits(const qp::Problem& p, Eigen::Index n, Eigen::Index m) noexcept { return p.n() <= n && p.m() <= m; }

  SolverKind kind_;
  std::optional<qp::DenseSolver> dense_;
  std::optional<qp::FixedSolver9x15> grf3_;
  std::optional<qp::FixedSolver12x20> grf4_;
  int last_ = 0;
  std::string description_;
};

// Minimal JSON object writer for one output line.
// A vector as a JSON array of %.17g numbers (null for a non-finite entry: JSON has no inf/NaN).
std::string json_array(const Eigen::VectorXd& v) {
  std::string out = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    char buf[40];
    const int len =
        std::isfinite(v(i)) ? std::snprintf(buf, sizeof buf, "%.17g", v(i)) : std::snprintf(buf, sizeof buf, "null");
    if (i > 0) out += ',';
    out.append(buf, static_cast<std::size_t>(len));
  }
  out += ']';
  return out;
}

class JsonLine {
 public:
  JsonLine() : text_("{") {}
  JsonLine& key(std::string_view k) {
    if (text_.size() > 1) text_ += ',';
    string_value(k);
    text_ += ':';
    return *this;
  }
  JsonLine& str(std::string_view k, std::string_view v) {
    key(k);
    string_value(v);
    return *this;
  }
  JsonLine& num(std::string_view k, double v, const char* format = "%.17g") {
    key(k);
    raw_number(v, format);
    return *this;
  }
  JsonLine& integer(std::string_view k, std::int64_t v) {
    key(k);
    text_ += std::to_string(v);
    return *this;
  }
  JsonLine& boolean(std::string_view k, bool v) {
    key(k);
    text_ += v ? "true" : "false";
    return *this;
  }
  JsonLine& raw(std::string_view k, std::string_view json) {
    key(k);
    text_ += json;
    return *this;
  }
  std::string finish() {
    text_ += '}';
    return std::move(text_);
  }

 private:
  void raw_number(double v, const char* format) {
    if (!std::isfinite(v)) {  // JSON has no inf/NaN
      text_ += "null";
      return;
    }
    char buf[40];
    const int len = std::snprintf(buf, sizeof buf, format, v);
    text_.append(buf, static_cast<std::size_t>(len));
  }
  void string_value(std::string_view s) {
    text_ += '"';
    for (const char c : s) {
      if (c == '"' || c == '\\') {
        text_ += '\\';
        text_ += c;
      } else if (static_cast<unsigned char>(c) < 0x20) {
        char buf[8];
        std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
        text_ += buf;
      } else {
        text_ += c;
      }
    }
    text_ += '"';
  }
  std::string text_;
};

std::vector<const qp::Problem*> all_problems(const std::vector<qp::Problem>& problems) {
  std::vector<const qp::Problem*> out;
  out.reserve(problems.size());
  for (const qp::Problem& p : problems) out.push_back(&p);
  return out;
}

std::int64_t elapsed_ns(std::chrono::steady_clock::time_point t0, std::chrono::steady_clock::time_point t1) {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(t1 - t0).count();
}

// The worst value of one error measure and the problem it belongs to.
struct Worst {
  double value = 0.0;
  const qp::Problem* problem = nullptr;
  void add(double v, const qp::Problem& p) {
    const double key = std::isnan(v) ? HUGE_VAL : v;  // NaN counts as worst of all
    if (problem == nullptr || key > value) {
      value = key;
      problem = &p;
    }
  }
  void print(const char* label) const {
    if (problem == nullptr) return;
    std::fprintf(stderr, "; worst %s %.3e (%s)", label, value, problem->name.c_str());
  }
};

int run_solve(Args args) {
  const Options o = parse_options(args, false);
  const std::vector<qp::Problem> problems = qp::read_qp_file(o.file);
  const std::vector<const qp::Problem*> selected = all_problems(problems);
  SolverBank bank(o.solver, selected);

  int counts[8] = {};
  Worst worst_kkt, worst_obj, worst_fstar, worst_x;
  std::int64_t total_ns = 0;
  for (const qp::Problem& p : problems) {
    const qp::ProblemView view = p.view();
    const auto t0 = std::chrono::steady_clock::now();
    const qp::Result& r = bank.solve(view, o.warm);
    const auto t1 = std::chrono::steady_clock::now();
    const std::int64_t ns = elapsed_ns(t0, t1);
    total_ns += ns;
    ++counts[std::clamp(static_cast<int>(r.status), 0, 7)];

    const Eigen::VectorXd x = bank.x();
    // x has n entries by contract; guard anyway so that a broken solver gives null numbers, not a crash.
    const bool x_ok = x.size() == p.n();
    const double f = x_ok ? p.objective(x) : std::nan("");
    const double kkt = r.kkt.max();
    JsonLine j;
    j.str("name", p.name)
        .str("status", qp::status_name(r.status))
        .num("objective", f)
        .num("kkt", kkt, "%.3e")
        .num("stationarity", r.kkt.stationarity, "%.3e")
        .num("primal", r.kkt.primal, "%.3e")
        .num("dual_sign", r.kkt.dual_sign, "%.3e")
        .num("complementarity", r.kkt.complementarity, "%.3e")
        .integer("iterations", r.iterations)
        .integer("outer_iterations", r.outer_iterations)
        .integer("active", r.active_count)
        .boolean("warm_started", r.warm_started)
        .integer("solve_ns", ns)
        .integer("n", p.n())
        .integer("m", p.m());
    worst_kkt.add(kkt, p);
    if (p.xstar) {
      const double f_ref = p.objective(*p.xstar);
      const double obj_err = std::abs(f - f_ref) / (1.0 + std::abs(f_ref));
      const double x_err =
          x_ok ? (x - *p.xstar).lpNorm<Eigen::Infinity>() / (1.0 + p.xstar->lpNorm<Eigen::Infinity>()) : std::nan("");
      j.num("obj_err", obj_err, "%.3e").num("x_err", x_err, "%.3e");
      worst_obj.add(obj_err, p);
      worst_x.add(x_err, p);
    }
    if (p.fstar) {
      const double fstar_err = std::abs(f - *p.fstar) / (1.0 + std::abs(*p.fstar));
      j.num("fstar_err", fstar_err, "%.3e");
      worst_fstar.add(fstar_err, p);
    }
    if (p.seq >= 0) j.integer("seq", p.seq).integer("step", p.step);
    if (r.status != qp::Status::kSolved) j.str("message", std::string_view(r.message.data()));
    // The answer itself, so that a checker can recompute every figure above from the file independently.
    j.raw("x", x_ok ? json_array(x) : std::string("[]"));
    if (r.status == qp::Status::kUnbounded) {
      const Eigen::VectorXd d = bank.direction();
      j.raw("direction", d.size() == p.n() ? json_array(d) : std::string("[]"));
    }
    const std::string line = j.finish();
    std::fwrite(line.data(), 1, line.size(), stdout);
    std::fputc('\n', stdout);
  }

  std::fprintf(stderr, "steepwalk qp solve: %s: %zu problems (%s, %s solver):", o.file.c_str(), problems.size(),
               o.warm ? "warm" : "cold", bank.description().c_str());
  const char* sep = " ";
  for (int s = 0; s < 8; ++s) {
    if (counts[s] == 0) continue;
    std::fprintf(stderr, "%s%s %d", sep, qp::status_name(static_cast<qp::Status>(s)), counts[s]);
    sep = ", ";
  }
  worst_kkt.print("kkt");
  worst_obj.print("obj_err");
  worst_fstar.print("fstar_err");
  worst_x.print("x_err");
  std::fprintf(stderr, "; total solve time %.3f ms\n", static_cast<double>(total_ns) * 1e-6);
  return std::fflush(stdout) == 0 ? kExitOk : kExitFailure;
}

// Summary of a set of timings (nearest-rank percentiles); sorts `ns`.
struct TimingSummary {
  std::int64_t median = 0, p99 = 0, min = 0, max = 0;
  double mean = 0.0;
};
TimingSummary summarise(std::vector<std::int64_t>& ns) {
  TimingSummary s;
  if (ns.empty()) return s;
  std::sort(ns.begin(), ns.end());
  const auto rank = [&ns](double q) {
    const auto k = static_cast<std::size_t>(std::ceil(q * static_cast<double>(ns.size())));
    return ns[std::clamp<std::size_t>(k, 1, ns.size()) - 1];
  };
  s.median = rank(0.5);
  s.p99 = rank(0.99);
  s.min = ns.front();
  s.max = ns.back();
  double sum = 0.0;
  for (const std::int64_t v : ns) sum += static_cast<double>(v);
  s.mean = sum / static_cast<double>(ns.size());
  return s;
}

void add_timings(JsonLine& j, std::vector<std::int64_t>& ns, bool timed) {
  if (!timed) {
    j.raw("median_ns", "null").raw("p99_ns", "null").raw("mean_ns", "null");
    return;
  }
  const TimingSummary s = summarise(ns);
  j.integer("median_ns", s.median)
      .integer("p99_ns", s.p99)
      .num("mean_ns", s.mean, "%.1f")
      .integer("min_ns", s.min)
      .integer("max_ns", s.max);
}

// The sweep that callgrind measures. kTimed = false leaves out the clock reads (--no-timing).
template <bool kTimed>
std::int64_t sweep(SolverBank& bank, const std::vector<qp::ProblemView>& views, long reps, bool warm, std::int64_t* ns,
                   std::uint8_t* failed) noexcept {
  std::int64_t failures = 0;
  std::size_t k = 0;
  // The solver promises not to allocate: let Eigen's runtime check (EIGEN_RUNTIME_NO_MALLOC, asserts in Debug and
  // sanitizer builds) hold it to that for the whole sweep. Outside the callgrind bracket.
  Eigen::internal::set_is_malloc_allowed(false);
  // Instrumentation on (a no-op unless valgrind runs with --instr-atstart=no), then collection on: valgrind runs
  // with --collect-atstart=no, so only the sweep is counted. Harmless outside valgrind.
  CALLGRIND_START_INSTRUMENTATION;
  CALLGRIND_TOGGLE_COLLECT;
  for (long r = 0; r < reps; ++r) {
    for (const qp::ProblemView& v : views) {
      if constexpr (kTimed) {
        const auto t0 = std::chrono::steady_clock::now();
        const qp::Result& res = bank.solve(v, warm);
        const auto t1 = std::chrono::steady_clock::now();
        ns[k] = elapsed_ns(t0, t1);
        failed[k] = res.status != qp::Status::kSolved;
      } else {
        failed[k] = bank.solve(v, warm).status != qp::Status::kSolved;
      }
      failures += failed[k];
      ++k;
    }
  }
  CALLGRIND_TOGGLE_COLLECT;
  CALLGRIND_STOP_INSTRUMENTATION;
  Eigen::internal::set_is_malloc_allowed(true);
  return failures;
}

int run_bench(Args args) {
  const Options o = parse_options(args, true);
  const std::vector<qp::Problem> problems = qp::read_qp_file(o.file);
  std::vector<const qp::Problem*> selected;
  for (const qp::Problem& p : problems) {
    if (!o.filter_n || p.n() == *o.filter_n) selected.push_back(&p);
  }
  if (selected.empty()) {
    throw std::invalid_argument("no problem in '" + o.file + "' has n = " + std::to_string(*o.filter_n));
  }
  SolverBank bank(o.solver, selected);

  // Class of each problem: (n, m, group). Group: 0 cold, 1 warm (continues the previous problem's sequence),
  // 2 warm-other.
  struct Class {
    Eigen::Index n, m;
    int group;
  };
  static constexpr const char* kGroupNames[] = {"cold", "warm", "warm-other"};
  std::vector<Class> classes;
  std::vector<std::size_t> class_of(selected.size());
  std::vector<qp::ProblemView> views;
  views.reserve(selected.size());
  for (std::size_t i = 0; i < selected.size(); ++i) {
    const qp::Problem& p = *selected[i];
    views.push_back(p.view());
    int group = 0;
    if (o.warm) {
      const qp::Problem* prev = i > 0 ? selected[i - 1] : nullptr;
      const bool continues = prev != nullptr && p.seq >= 0 && prev->seq == p.seq && p.step == prev->step + 1;
      group = continues ? 1 : 2;
    }
    const auto it = std::find_if(classes.begin(), classes.end(),
                                 [&](const Class& c) { return c.n == p.n() && c.m == p.m() && c.group == group; });
    class_of[i] = static_cast<std::size_t>(it - classes.begin());
    if (it == classes.end()) classes.push_back(Class{p.n(), p.m(), group});
  }

  // Everything the sweep writes is allocated here, before it starts.
  const std::size_t solves = static_cast<std::size_t>(o.reps) * selected.size();
  std::vector<std::int64_t> ns(o.timing ? solves : 0);
  std::vector<std::uint8_t> failed(solves);
  const auto wall0 = std::chrono::steady_clock::now();
  const std::int64_t failures = o.timing ? sweep<true>(bank, views, o.reps, o.warm, ns.data(), failed.data())
                                         : sweep<false>(bank, views, o.reps, o.warm, nullptr, failed.data());
  const auto wall1 = std::chrono::steady_clock::now();

  JsonLine j;
  j.str("file", o.file)
      .str("mode", o.warm ? "warm" : "cold")
      .str("solver", bank.description())
      .integer("reps", o.reps)
      .integer("problems", static_cast<std::int64_t>(selected.size()))
      .integer("solves", static_cast<std::int64_t>(solves))
      .integer("failures", failures)
      .boolean("timed", o.timing)
      .num("wall_s", static_cast<double>(elapsed_ns(wall0, wall1)) * 1e-9, "%.6f");
  if (o.filter_n) j.integer("filter_n", *o.filter_n);
  std::vector<std::int64_t> all = ns;
  add_timings(j, all, o.timing);
  std::string class_json = "[";
  for (std::size_t c = 0; c < classes.size(); ++c) {
    std::vector<std::int64_t> class_ns;
    std::int64_t class_solves = 0, class_failures = 0;
    for (std::size_t k = 0; k < solves; ++k) {
      if (class_of[k % selected.size()] != c) continue;
      ++class_solves;
      class_failures += failed[k];
      if (o.timing) class_ns.push_back(ns[k]);
    }
    JsonLine cj;
    cj.integer("n", classes[c].n)
        .integer("m", classes[c].m)
        .str("group", kGroupNames[classes[c].group])
        .integer("solves", class_solves)
        .integer("failures", class_failures);
    add_timings(cj, class_ns, o.timing);
    if (c > 0) class_json += ',';
    class_json += cj.finish();
  }
  class_json += ']';
  j.raw("classes", class_json);
  const std::string line = j.finish();
  std::fwrite(line.data(), 1, line.size(), stdout);
  std::fputc('\n', stdout);

  std::fprintf(
      stderr, "steepwalk qp bench: %s: %zu problems x %ld reps = %zu solves (%s, %s solver), %" PRId64 " not solved",
      o.file.c_str(), selected.size(), o.reps, solves, o.warm ? "warm" : "cold", bank.description().c_str(), failures);
  if (o.timing) {
    std::vector<std::int64_t> copy = ns;
    const TimingSummary s = summarise(copy);
    std::fprintf(stderr, "; median %" PRId64 " ns, p99 %" PRId64 " ns", s.median, s.p99);
  }
  std::fputc('\n', stderr);
  return std::fflush(stdout) == 0 ? kExitOk : kExitFailure;
}

}  // namespace

int run_qp_command(Args args) {
  if (args.empty()) throw UsageError("no subcommand given (solve or bench)");
  if (args[0] == "solve") return run_solve(args.subspan(1));
  if (args[0] == "bench") return run_bench(args.subspan(1));
  throw UsageError("unknown subcommand '" + std::string(args[0]) + "'");
}

}  // namespace steepwalk::cli
