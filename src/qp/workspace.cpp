// Solver<MaxN, MaxM>::Workspace (workspace.hpp): construction, where every buffer is sized once (SW-QP-008), and the
// publishing of answers: x, y, z copied out with their certificate from kkt_residuals() (SW-QP-002), and the status
// and message of the endings shared by both methods. It must not run an algorithm step or change the iterate; only
// the output vectors, Result and the stored active set are written here.
//
// This is also the one translation unit of the general path: it includes the member definitions of active_set.hpp,
// proximal.hpp and validation.hpp and instantiates, for the three solvers, the members solver.cpp calls. One unit
// for the general path and one for solver.cpp (with the fast path) shortens the qp library's compile on two cores
// the most; one unit per file shortened it less, and not at all with g++ -O3, because every unit parses and
// instantiates the shared headers again (measured: docs/performance.md).
#include "workspace.hpp"

#include "active_set.hpp"
#include "proximal.hpp"
#include "validation.hpp"

#include <algorithm>
#include <cstdarg>
#include <cstdio>

namespace steepwalk::qp {

namespace detail {
void write_message(std::array<char, 256>& buf, const char* fmt, ...) noexcept {
  va_list args;
  va_start(args, fmt);
  // NOLINTNEXTLINE(clang-analyzer-valist.Uninitialized): va_start above; the analyzer misses it through glibc's macro
  std::vsnprintf(buf.data(), buf.size(), fmt, args);
  va_end(args);
}
}  // namespace detail

template <int MaxN, int MaxM>
Solver<MaxN, MaxM>::Workspace::Workspace(int max_n_in, int max_m_in, const Settings& s)
    : settings(s), max_n(max_n_in), max_m(max_m_in) {
  const Index nn = max_n, mm = max_m;
  for (Mat* mat : {&L, &J, &R, &A}) mat->setZero(nn, nn);
  for (VecN* v : {&x, &xk, &zstep, &d, &r, &u, &w1, &wg, &ctmp, &hx, &geff, &nvec, &zmul, &dxs, &dus, &act_sigma}) {
    v->setZero(nn);
  }
  for (VecM* v : {&cx, &inv_norm, &ymul}) v->setZero(mm);
  for (IntN* v : {&act_k, &act_eq}) v->setZero(nn);
  best_snap.init(nn);
  alt_snap.init(nn);
  pos.setConstant(nn + mm, -1);
  K.setZero(2 * nn, 2 * nn);
  kb.setZero(2 * nn);
  ksol.setZero(2 * nn);
  pcol.setZero(2 * nn);
  x_out.init(nn);
  z_out.init(nn);
  dir_out.init(nn);
  y_out.init(mm);
  active_out.resize(static_cast<std::size_t>(nn));
  warm.resize(static_cast<std::size_t>(nn + mm));
}

template <int MaxN, int MaxM>
double Solver<MaxN, MaxM>::Workspace::objective_at(const VecN& v) const noexcept {
  double f = 0.0;
  for (Index i = 0; i < n; ++i) f += v(i) * (0.5 * p->H.row(i).dot(v.head(n)) + p->g(i));
  return f;
}

// Publish x, (y, z) and the certificate; kSolved only when the certificate meets the tolerance.
// `known`: the certificate already computed by kkt_residuals() on these very (x, y, z), to avoid a second pass.
template <int MaxN, int MaxM>
void Solver<MaxN, MaxM>::Workspace::publish(const VecN& xx, const VecM& yy, const VecN& zz,
                                            const KktResiduals* known) noexcept {
  Vector& xo = x_out.sized(n);
  RowVector& yo = y_out.sized(m);
  Vector& zo = z_out.sized(n);
  xo = xx.head(n);
  yo = yy.head(m);
  zo = zz.head(n);
  if (scrub_non_finite(xo, yo, zo)) known = nullptr;  // the certificate below judges what is left
  result.kkt = known != nullptr ? *known : kkt_residuals(*p, xo, yo, zo, settings.infinity);
  result.objective = objective_at(xo);
}

// Finite zeros of consistent sizes, and their certificate, for failure statuses that have no iterate.
template <int MaxN, int MaxM>
void Solver<MaxN, MaxM>::Workspace::publish_zero(Index nn, Index mm) noexcept {
  const Index n_out = std::clamp<Index>(nn, 0, max_n);
  const Index m_out = std::clamp<Index>(mm, 0, max_m);
  x_out.sized(n_out).setZero();
  z_out.sized(n_out).setZero();
  y_out.sized(m_out).setZero();
  dir_out.sized(n_out).setZero();
  result.objective = 0.0;
  active_out_count = 0;
  result.kkt = kkt_residuals(*p, x_out.get(), y_out.get(), z_out.get(), settings.infinity);
}

template <int MaxN, int MaxM>
void Solver<MaxN, MaxM>::Workspace::finish_infeasible() noexcept {
  // x: the last iterate (finite); y, z: the Farkas certificate.
  publish(x, ymul, zmul);
  result.status = Status::kPrimalInfeasible;
  const FarkasCheck fc = check_farkas(*p, y_out.get(), z_out.get(), settings.infinity);
  detail::write_message(result.message, "primal-infeasible: Farkas certificate residual %.2g, gap %.3g%s", fc.residual,
                        fc.gap, fc.valid ? "" : " (certificate not valid to tolerance)");
  q = 0;
  store_active_set();
  active_out_count = 0;
  have_warm = false;
}

template <int MaxN, int MaxM>
void Solver<MaxN, MaxM>::Workspace::finish_max_iterations() noexcept {
  map_multipliers(u, ymul, zmul);
  publish(x, ymul, zmul);
  result.status = Status::kMaxIterations;
  detail::write_message(result.message, "max-iterations: %d active-set iterations (limit %d), kkt = %.3g", iterations,
                        iteration_limit, result.kkt.max());
  store_active_set();
}

template <int MaxN, int MaxM>
void Solver<MaxN, MaxM>::Workspace::finish_solved(const KktResiduals* known) noexcept {
  map_multipliers(u, ymul, zmul);
  publish(x, ymul, zmul, known);
  const double kkt = result.kkt.max();
  if (kkt <= settings.kkt_tolerance) {
    result.status = Status::kSolved;
    detail::write_message(result.message, "solved: kkt = %.3g, %d iterations, %d active", kkt, iterations, q);
  } else {
    result.status = Status::kSolvedInaccurate;
    detail::write_message(result.message, "solved-inaccurate: kkt = %.3g > tolerance %.3g (%d iterations, %d active)",
                          kkt, settings.kkt_tolerance, iterations, q);
  }
  store_active_set();
}

// The members that solver.cpp calls, for the three solvers (solver.cpp instantiates Solver<> itself, and with it the
// members defined inline in workspace.hpp).
#define STEEPWALK_QP_GENERAL_PATH(N, M)                                                       \
  template Solver<N, M>::Workspace::Workspace(int, int, const Settings&);                     \
  template bool Solver<N, M>::Workspace::validate(const ProblemView&) noexcept;               \
  template void Solver<N, M>::Workspace::publish_zero(Index, Index) noexcept;                 \
  template void Solver<N, M>::Workspace::scale_rows() noexcept;                               \
  template bool Solver<N, M>::Workspace::cholesky(double) noexcept;                           \
  template void Solver<N, M>::Workspace::solve_strict(const ActiveConstraint*, int) noexcept; \
  template void Solver<N, M>::Workspace::solve_semidefinite(const ActiveConstraint*, int) noexcept;
STEEPWALK_QP_GENERAL_PATH(Eigen::Dynamic, Eigen::Dynamic)
STEEPWALK_QP_GENERAL_PATH(12, 20)
STEEPWALK_QP_GENERAL_PATH(9, 15)
#undef STEEPWALK_QP_GENERAL_PATH

}  // namespace steepwalk::qp
