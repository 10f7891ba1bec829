// Dense dual active-set QP solver (solver.hpp): solve(), the Solver<> members and the explicit instantiations
// Solver<Dynamic, Dynamic>, Solver<12, 20> and Solver<9, 15> (SW-QP-010). The workspace and the conventions of the
// method are in workspace.hpp.
//
// solve(): the fast path; else validation (validation.hpp), then the strictly convex method (active_set.hpp) when H
// has a Cholesky factor and the proximal-point one (proximal.hpp) when it has none.
//
// Fast path: Solver<12, 20> and Solver<9, 15> first try the fixed-size path of fastpath.hpp on problems of exactly
// their size (Settings::use_fast_path); it certifies the same optimum or returns without publishing anything, and
// the general path then runs from scratch.
//
// Iteration limit: Settings::max_iterations, or when 0 the automatic 50·(n + m) + 1000 active-set iterations
// (additions + drops) per solve, all outer iterations included — about 25× the n + m additions a cold start
// can need, so it only stops genuine cycling.
//
// This file owns the order of those steps and the public API; it must not hold the steps themselves.
#include <steepwalk/qp/solver.hpp>

#include "workspace.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

namespace steepwalk::qp {

const char* status_name(Status s) noexcept {
  switch (s) {
    case Status::kSolved:
      return "solved";
    case Status::kSolvedInaccurate:
      return "solved-inaccurate";
    case Status::kPrimalInfeasible:
      return "primal-infeasible";
    case Status::kUnbounded:
      return "unbounded";
    case Status::kNonConvex:
      return "non-convex";
    case Status::kMaxIterations:
      return "max-iterations";
    case Status::kInvalidInput:
      return "invalid-input";
  }
  return "unknown";
}

// The fast path for problems of exactly MaxN × MaxM (fastpath.hpp). False: not taken, nothing published, the
// general path below runs from scratch.
template <int MaxN, int MaxM>
bool Solver<MaxN, MaxM>::Workspace::solve_fast(const ProblemView& pv, bool warm_start) noexcept {
  if constexpr (kDynamic) {
    return false;
  } else {
    if (!settings.use_fast_path || pv.n() != MaxN || pv.m() != MaxM || pv.H.rows() != MaxN || pv.H.cols() != MaxN ||
        pv.C.cols() != MaxN || pv.lo.size() != MaxM || pv.hi.size() != MaxM || pv.xlo.size() != MaxN ||
        pv.xhi.size() != MaxN) {
      return false;
    }
    const bool warm_used = warm_start && have_warm;
    if (!fast.solve(pv, settings, warm_used ? warm.data() : nullptr, warm_used ? warm_count : 0, fast_answer)) {
      return false;
    }
    const auto& a = fast_answer;
    // Every field is written below (no Result{} first: clearing the 256-byte message costs more than the rest).
    n = MaxN;
    m = MaxM;
    Vector& xo = x_out.sized(n);
    RowVector& yo = y_out.sized(m);
    Vector& zo = z_out.sized(n);
    for (int i = 0; i < MaxN; ++i) xo(i) = a.x[i], zo(i) = a.z[i];
    for (int k = 0; k < MaxM; ++k) yo(k) = a.y[k];
    dir_out.sized(n).setZero();
    for (int i = 0; i < a.active_count; ++i) {
      active_out[static_cast<std::size_t>(i)] = a.active[i];
      warm[static_cast<std::size_t>(i)] = a.active[i];
    }
    active_out_count = a.active_count;
    warm_count = a.active_count;
    have_warm = true;
    result.status = Status::kSolved;
    result.objective = a.objective;
    result.kkt = a.kkt;
    result.iterations = a.iterations;
    result.outer_iterations = 0;
    result.active_count = a.active_count;
    result.warm_started = warm_used;
    result.min_eigenvalue = 0.0;
    result.fast_path = true;
    // A constant message: the figures are in the Result itself (no formatting on the real-time path).
    static constexpr char kMessage[] = "solved (fast path): kkt <= 0.01 * kkt_tolerance";
    std::memcpy(result.message.data(), kMessage, sizeof(kMessage));
    return true;
  }
}

// The fast path, else the general path on validated input.
template <int MaxN, int MaxM>
const Result& Solver<MaxN, MaxM>::Workspace::solve(const ProblemView& pv, bool warm_start) noexcept {
  if (solve_fast(pv, warm_start)) return result;
  result = Result{};
  result.status = Status::kInvalidInput;
  p = &pv;
  if (validate(pv)) {
    solve_general(warm_start);
  } else {
    reject_input();
  }
  p = nullptr;
  return result;
}

// Invalid input: finite zeros of the sizes given (within the capacity) and their certificate.
template <int MaxN, int MaxM>
void Solver<MaxN, MaxM>::Workspace::reject_input() noexcept {
  n = std::clamp<Index>(p->n(), 0, max_n);
  m = std::clamp<Index>(p->m(), 0, max_m);
  publish_zero(p->n(), p->m());
}

// The general path on validated input: the strictly convex method when H has a Cholesky factor, else the
// proximal-point one; an unsatisfactory warm answer is replaced by a cold one.
template <int MaxN, int MaxM>
void Solver<MaxN, MaxM>::Workspace::solve_general(bool warm_start) noexcept {
  n = p->n();
  m = p->m();
  iterations = 0;
  iteration_limit = settings.max_iterations > 0 ? settings.max_iterations : static_cast<int>(50 * (n + m) + 1000);
  scale_rows();
  const ActiveConstraint* warm_src = nullptr;
  int warm_n = 0;
  if (warm_start && have_warm) {
    warm_src = warm.data();
    warm_n = warm_count;
    result.warm_started = true;
  }
  dir_out.sized(n).setZero();

  const bool strict = cholesky(0.0);
  solve_from(strict, warm_src, warm_n);
  if (warm_n > 0 && result.status != Status::kSolved && result.status != Status::kNonConvex &&
      result.status != Status::kPrimalInfeasible) {
    // A warm start must not answer worse than a cold one (solver.hpp, SW-QP-103): on badly conditioned problems
    // the warm face can end uncertified, or with a ray that passes the relative ray test while a cold start
    // certifies an optimum. Such a warm answer is replaced by a cold solve (the iteration count goes on: the limit
    // is per solve). A verified Farkas certificate is kept.
    result.outer_iterations = 0;
    dir_out.sized(n).setZero();
    solve_from(strict, nullptr, 0);
  }
  result.iterations = iterations;
  result.active_count = active_out_count;
}

template <int MaxN, int MaxM>
void Solver<MaxN, MaxM>::Workspace::solve_from(bool strict, const ActiveConstraint* warm_src, int warm_n) noexcept {
  if (strict) {
    solve_strict(warm_src, warm_n);
  } else {
    solve_semidefinite(warm_src, warm_n);
  }
}

// ---- Solver ----------------------------------------------------------------------------------------------------

template <int MaxN, int MaxM>
Solver<MaxN, MaxM>::Solver(int max_n, int max_m, const Settings& settings) {
  if (max_n < 1) throw std::invalid_argument("Solver: max_n = " + std::to_string(max_n) + " must be at least 1");
  if (max_m < 0) throw std::invalid_argument("Solver: max_m = " + std::to_string(max_m) + " must not be negative");
  if (MaxN != Eigen::Dynamic && max_n > MaxN) {
    throw std::invalid_argument("Solver: max_n = " + std::to_string(max_n) +
                                " exceeds the compile-time MaxN = " + std::to_string(MaxN));
  }
  if (MaxM != Eigen::Dynamic && max_m > MaxM) {
    throw std::invalid_argument("Solver: max_m = " + std::to_string(max_m) +
                                " exceeds the compile-time MaxM = " + std::to_string(MaxM));
  }
  const auto positive = [](double v, const char* name) {
    if (!(v > 0.0) || !std::isfinite(v)) {
      throw std::invalid_argument(std::string("Solver: settings.") + name + " = " + std::to_string(v) +
                                  " must be positive and finite");
    }
  };
  positive(settings.kkt_tolerance, "kkt_tolerance");
  positive(settings.infinity, "infinity");
  positive(settings.max_magnitude, "max_magnitude");
  positive(settings.nonconvex_tolerance, "nonconvex_tolerance");
  positive(settings.symmetry_tolerance, "symmetry_tolerance");
  if (settings.max_iterations < 0) {
    throw std::invalid_argument("Solver: settings.max_iterations = " + std::to_string(settings.max_iterations) +
                                " must be >= 0 (0 = automatic)");
  }
  if (settings.max_outer_iterations < 1) {
    throw std::invalid_argument(
        "Solver: settings.max_outer_iterations = " + std::to_string(settings.max_outer_iterations) + " must be >= 1");
  }
  ws_ = std::make_unique<Workspace>(max_n, max_m, settings);
}

template <int MaxN, int MaxM>
Solver<MaxN, MaxM>::~Solver() = default;
template <int MaxN, int MaxM>
Solver<MaxN, MaxM>::Solver(Solver&&) noexcept = default;
template <int MaxN, int MaxM>
Solver<MaxN, MaxM>& Solver<MaxN, MaxM>::operator=(Solver&&) noexcept = default;

template <int MaxN, int MaxM>
const Result& Solver<MaxN, MaxM>::solve(const ProblemView& p, bool warm_start) noexcept {
  return ws_->solve(p, warm_start);
}
template <int MaxN, int MaxM>
const Result& Solver<MaxN, MaxM>::result() const noexcept {
  return ws_->result;
}
template <int MaxN, int MaxM>
auto Solver<MaxN, MaxM>::x() const noexcept -> const Vector& {
  return ws_->x_out.get();
}
template <int MaxN, int MaxM>
auto Solver<MaxN, MaxM>::y() const noexcept -> const RowVector& {
  return ws_->y_out.get();
}
template <int MaxN, int MaxM>
auto Solver<MaxN, MaxM>::z() const noexcept -> const Vector& {
  return ws_->z_out.get();
}
template <int MaxN, int MaxM>
auto Solver<MaxN, MaxM>::direction() const noexcept -> const Vector& {
  return ws_->dir_out.get();
}
template <int MaxN, int MaxM>
std::span<const ActiveConstraint> Solver<MaxN, MaxM>::active_set() const noexcept {
  return {ws_->active_out.data(), static_cast<std::size_t>(ws_->active_out_count)};
}
template <int MaxN, int MaxM>
void Solver<MaxN, MaxM>::set_active_set(std::span<const ActiveConstraint> active) noexcept {
  Workspace& w = *ws_;
  const std::size_t count = std::min(active.size(), w.warm.size());
  for (std::size_t i = 0; i < count; ++i) w.warm[i] = active[i];
  w.warm_count = static_cast<int>(count);
  w.have_warm = true;
}
template <int MaxN, int MaxM>
void Solver<MaxN, MaxM>::reset() noexcept {
  ws_->warm_count = 0;
  ws_->have_warm = false;
}
template <int MaxN, int MaxM>
int Solver<MaxN, MaxM>::max_n() const noexcept {
  return ws_->max_n;
}
template <int MaxN, int MaxM>
int Solver<MaxN, MaxM>::max_m() const noexcept {
  return ws_->max_m;
}
template <int MaxN, int MaxM>
const Settings& Solver<MaxN, MaxM>::settings() const noexcept {
  return ws_->settings;
}

template class Solver<Eigen::Dynamic, Eigen::Dynamic>;
template class Solver<12, 20>;
template class Solver<9, 15>;

}  // namespace steepwalk::qp
