// Internal: the fixed-size fast path of Solver<N, M> for problems of exactly N variables and M rows (the GRF
// problems; SW-QP-080, its instruction targets in docs/performance.md). Not a public header.
//
// What it does (and why it is cheap):
//   1. H = LLᵀ by a fixed-size Cholesky; a pivot ≤ kPivotTol·max H_ii (semidefinite, or a NaN/inf in the lower
//      triangle of H, which always reaches a pivot) → general solver.
//   2. One validation pass with compile-time sizes for the rest (H's upper triangle by symmetry, g, C, bounds).
//      It only answers "clean or not": any doubt sends the problem to the general solver, which re-validates and
//      writes the precise message. The same pass tests C, exactly, for BlockPattern (every entry outside the
//      per-foot blocks of the GRF layout is ±0); with it, C x and the row norms are summed over the blocks only
//      — the same sums, bit for bit — and without it the dense loops run.
//   3. Primal active-set search on faces: for the working set W (oriented normals a_i, aᵢᵀx ≥ b_i), with
//      V = L⁻¹A_Wᵀ and t = −L⁻¹g, the face optimum is
//          (VᵀV) u = b_W − Vᵀt,     x = L⁻ᵀ(t + V u)
//      (stationarity Hx + g = A_Wᵀu). Start: the equalities, then the previous active set (warm). A negative
//      inequality multiplier drops its row; otherwise the most violated row (violation / ‖C_k‖) is added. When no
//      multiplier is negative and every row holds, (x, u) satisfies the KKT conditions of the strictly convex QP,
//      so it is THE optimum — the same point the general dual method converges to. The search is bounded
//      (kMaxSteps); running out, a dependent normal or a certificate above 0.01·kkt_tolerance → general solver.
//   4. The certificate: kkt_residuals_fixed(), the formulas of certificate.hpp with fixed sizes, from (p, x, y, z)
//      alone.
#pragma once

#include <steepwalk/qp/certificate.hpp>
#include <steepwalk/qp/problem.hpp>
#include <steepwalk/qp/solver.hpp>

#include "kkt_terms.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>

namespace steepwalk::qp::detail {

// Column-major views of the problem's data with unit inner stride (ProblemView's documented binding).
struct RawProblem {
  const double* H;
  Eigen::Index hs;  // outer stride of H
  const double* g;
  const double* C;
  Eigen::Index cs;  // outer stride of C
  const double* lo;
  const double* hi;
  const double* xlo;
  const double* xhi;
  explicit RawProblem(const ProblemView& p) noexcept
      : H(p.H.data()),
        hs(p.H.outerStride()),
        g(p.g.data()),
        C(p.C.data()),
        cs(p.C.outerStride()),
        lo(p.lo.data()),
        hi(p.hi.data()),
        xlo(p.xlo.data()),
        xhi(p.xhi.data()) {}
  [[nodiscard]] double h(int i, int j) const noexcept { return H[i + j * hs]; }
  [[nodiscard]] double c(int k, int j) const noexcept { return C[k + j * cs]; }
};

/// The block pattern that the fast path tests C for, exactly, on every solve: kCount = N/3 blocks of kRows =
/// M/kCount rows, column j non-zero only in the rows [kRows·(j/3), kRows·(j/3) + kRows) of its block — the layout
/// of the GRF problems (3 force components and 5 rows per stance foot, paper eq. 8). Nothing is assumed: a C with
/// any other non-zero (or a NaN) outside the blocks takes the dense loops. kCount = 0: no pattern for this size.
template <int N, int M>
struct BlockPattern {
  static constexpr int kCols = 3;
  static constexpr int kCount = (N > 0 && N % kCols == 0 && M % (N / kCols) == 0) ? N / kCols : 0;
  static constexpr int kRows = kCount > 0 ? M / kCount : 0;
  /// First row of column j's block.
  static constexpr int row_begin(int j) noexcept { return kRows * (j / kCols); }
};

template <int R, int Cols>
using MapMat = Eigen::Map<const Eigen::Matrix<double, R, Cols>, Eigen::Unaligned, Eigen::OuterStride<>>;

/// kkt_residuals() (certificate.hpp) for an N-variable, M-row problem, same definitions and summation order for
/// Hx and Cx; (p, x, y, z) are the only inputs. When hx_out is given it receives H x (the caller reuses it for the
/// objective). p must have exactly N variables and M rows. kInputClean: the caller has checked that no bound is
/// NaN and every entry of C is finite (the fast path's clean_input()); the NaN check is then skipped and Cᵀy skips
/// the rows with y_k = 0 (exact: those terms are ±0). cx_known: C x for exactly this x, when the caller has just
/// computed it with the same summation (FastPath::most_violated() at the final x), so that it is not formed twice;
/// cx_abs_known likewise (|C| |x|, the rows' primal scales), given together with cx_known.
template <int N, int M, bool kInputClean = false>
KktResiduals kkt_residuals_fixed(const ProblemView& p, const double* x, const double* y, const double* z,
                                 double infinity, double* hx_out = nullptr, const double* cx_known = nullptr,
                                 const double* cx_abs_known = nullptr) noexcept {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const KktResiduals bad{kInf, kInf, kInf, kInf};
  const RawProblem r(p);
  using VecN = Eigen::Matrix<double, N, 1>;
  using VecM = Eigen::Matrix<double, M, 1>;
  if constexpr (!kInputClean) {
    // A bound may be ±inf but not NaN (b != b only for NaN).
    int nan_bound = 0;
    for (int k = 0; k < M; ++k) {
      nan_bound |= static_cast<int>(r.lo[k] != r.lo[k]) | static_cast<int>(r.hi[k] != r.hi[k]);
    }
    for (int j = 0; j < N; ++j) {
      nan_bound |= static_cast<int>(r.xlo[j] != r.xlo[j]) | static_cast<int>(r.xhi[j] != r.xhi[j]);
    }
    if (nan_bound != 0) return bad;
  }

  // The three products with fixed sizes (vectorised by Eigen; same sums as kkt_residuals(), order may differ by
  // round-off).
  const MapMat<N, N> H(p.H.data(), N, N, Eigen::OuterStride<>(p.H.outerStride()));
  const MapMat<M, N> C(p.C.data(), M, N, Eigen::OuterStride<>(p.C.outerStride()));
  const Eigen::Map<const VecN> xv(x), zv(z), gv(r.g);
  const Eigen::Map<const VecM> yv(y);
  const VecN hx = H.lazyProduct(xv);
  VecN cty;
  if constexpr (kInputClean) {
    // Only the active rows carry a multiplier (q ≤ N of the M rows).
    cty.setZero();
    for (int k = 0; k < M; ++k) {
      const double yk = y[k];
      if (yk == 0.0) continue;
      for (int j = 0; j < N; ++j) cty[j] += r.c(k, j) * yk;
    }
  } else {
    cty = C.transpose().lazyProduct(yv);
  }
  VecM cx;
  if (cx_known != nullptr) {
    for (int k = 0; k < M; ++k) cx[k] = cx_known[k];
  } else {
    cx = C.lazyProduct(xv);
  }
  const VecN res = hx + gv + cty + zv;
  // Non-finite inputs or products: v·0 is 0 exactly when v is finite. res covers hx, g, Cᵀy and z, hence x and y
  // too (0·NaN and 0·inf are NaN, so a non-finite x_j or y_k reaches every entry of Hx or Cᵀy); cx is checked
  // on its own (it can overflow when the others do not).
  const double nonfinite = (res.array() * 0.0).sum() + (cx.array() * 0.0).sum();
  if (nonfinite != 0.0) return bad;
  if (hx_out != nullptr) {
    for (int i = 0; i < N; ++i) hx_out[i] = hx[i];
  }
  const double stat = res.cwiseAbs().maxCoeff();
  const double z_norm = zv.cwiseAbs().maxCoeff();
  const double stat_scale = std::max(std::max(hx.cwiseAbs().maxCoeff(), gv.cwiseAbs().maxCoeff()),
                                     std::max(cty.cwiseAbs().maxCoeff(), z_norm));
  const double x_norm = xv.cwiseAbs().maxCoeff();
  const double yz_norm = std::max(z_norm, yv.cwiseAbs().maxCoeff());
  // Each row against its own primal scale 1 + max(‖x‖∞, (|C||x|)_k) (kkt_residuals() in certificate.cpp).
  VecM cx_abs;
  if (cx_abs_known != nullptr) {
    for (int k = 0; k < M; ++k) cx_abs[k] = cx_abs_known[k];
  } else {
    cx_abs = C.cwiseAbs().lazyProduct(xv.cwiseAbs());
  }
  if (!(cx_abs.maxCoeff() < kInf)) return bad;  // an infinite scale would excuse anything
  BoundTerms terms{infinity};
  for (int k = 0; k < M; ++k) terms.visit(cx[k], r.lo[k], r.hi[k], y[k], row_scale(x_norm, cx_abs[k]));
  for (int j = 0; j < N; ++j) terms.visit(x[j], r.xlo[j], r.xhi[j], z[j], bound_scale(x[j]));
  return scaled_residuals(stat, stat_scale, terms, yz_norm);
}

/// The fast path's answer, written only when solve() returns true.
template <int N, int M>
struct FastAnswer {
  double x[N];
  double y[M];
  double z[N];
  double objective;
  KktResiduals kkt;
  ActiveConstraint active[N];
  int active_count;
  int iterations;
};

template <int N, int M>
class FastPath {
 public:
  // The same tolerances as the general solver (solver.cpp).
  static constexpr double kDependencyTol = 1e-12;
  static constexpr double kFeasibilityTol = 1e-13;
  static constexpr double kPivotTol = 1e-12;
  // Face changes before giving up (the GRF problems need 0–3; the general dual method then takes over).
  static constexpr int kMaxSteps = 2 * N;

  /// True with `out` written when the fast path certifies the optimum; false (nothing promised about `out`) when
  /// the general solver must handle p. warm/warm_n: the active set to start from (nullptr/0: cold).
  bool solve(const ProblemView& p, const Settings& s, const ActiveConstraint* warm, int warm_n,
             FastAnswer<N, M>& out) noexcept {
    const RawProblem r(p);
    reason_ = Reason::kCholesky;
    blocked_ = false;
    if (!cholesky(r)) return false;
    reason_ = Reason::kInput;
    if (!clean_input(r, s)) return false;
    // t = −L⁻¹g; x₀ = L⁻ᵀt is the unconstrained minimiser.
    {
      double w[N];
      for (int i = 0; i < N; ++i) w[i] = -r.g[i];
      lower_solve(w, 0, t_);
    }
    q_ = 0;
    for (int k = 0; k < N + M; ++k) in_w_[k] = 0;
    have_inv_norm_ = false;
    int iterations = 0;
    const int limit = s.max_iterations > 0 ? s.max_iterations : 50 * (N + M) + 1000;
    // Equalities first, as in core(); a dependent one (rare, and a consistency question) goes to core().
    for (int e = 0; e < eq_count_; ++e) {
      const int k = eq_list_[e];
      const double lo = k < M ? r.lo[k] : r.xlo[k - M];
      // Every addition and drop counts against the limit, which is never exceeded (the general path then reports
      // max-iterations).
      if (iterations >= limit) return reason_ = Reason::kSteps, false;
      if (!add(r, k, 1.0, lo)) return reason_ = Reason::kDependent, false;
      eq_[q_ - 1] = 1;
      ++iterations;
    }
    for (int w = 0; w < warm_n; ++w) {
      const int k = warm[w].index;
      if (k < 0 || k >= N + M || in_w_[k] != 0 || q_ >= N) continue;
      const double lo = k < M ? r.lo[k] : r.xlo[k - M];
      const double hi = k < M ? r.hi[k] : r.xhi[k - M];
      double sigma = 0.0;
      if (warm[w].side == Side::kLower && std::abs(lo) < s.infinity) sigma = 1.0;
      if (warm[w].side == Side::kUpper && std::abs(hi) < s.infinity) sigma = -1.0;
      if (sigma == 0.0 || lo == hi) continue;  // equalities are in W already
      if (iterations >= limit) return reason_ = Reason::kSteps, false;
      if (add(r, k, sigma, sigma > 0 ? lo : -hi)) ++iterations;  // dependent warm rows are skipped, as in core()
    }
    for (int step = 0;; ++step) {
      if (step > kMaxSteps) return reason_ = Reason::kSteps, false;
      face_solve();
      // Dual feasibility first: drop the most negative inequality multiplier (the threshold of core()).
      double umax = 0.0;
      for (int i = 0; i < q_; ++i) umax = std::max(umax, std::abs(u_[i]));
      double worst_u = -1e-14 * (1.0 + umax);
      int worst = -1;
      for (int i = 0; i < q_; ++i) {
        if (eq_[i] == 0 && u_[i] < worst_u) worst_u = u_[i], worst = i;
      }
      if (worst >= 0) {
        if (iterations >= limit) return reason_ = Reason::kSteps, false;
        drop(worst);
        ++iterations;
        continue;
      }
      double sigma = 1.0, b = 0.0;
      const int k = most_violated(r, sigma, b);
      if (k < 0) break;
      if (iterations >= limit) return reason_ = Reason::kSteps, false;
      if (!add(r, k, sigma, b)) return reason_ = Reason::kDependent, false;  // degenerate: leave it to core()
      ++iterations;
    }

    // Multipliers in the convention of certificate.hpp: y_k = −σu (tiny negative u clamped, as core() does).
    for (int k = 0; k < M; ++k) out.y[k] = 0.0;
    for (int j = 0; j < N; ++j) out.z[j] = 0.0, out.x[j] = x_[j];
    for (int i = 0; i < q_; ++i) {
      const double v = -sigma_[i] * (eq_[i] != 0 ? u_[i] : std::max(u_[i], 0.0));
      if (k_[i] < M) {
        out.y[k_[i]] = v;
      } else {
        out.z[k_[i] - M] = v;
      }
      out.active[i] =
          ActiveConstraint{k_[i], eq_[i] != 0 ? Side::kEquality : (sigma_[i] > 0 ? Side::kLower : Side::kUpper)};
    }
    double hx[N];
    out.kkt = kkt_residuals_fixed<N, M, true>(p, out.x, out.y, out.z, s.infinity, hx, cx_, cx_abs_);
    // The general solver refines above this threshold; leave such cases to it.
    if (!(out.kkt.max() <= 0.01 * s.kkt_tolerance)) return reason_ = Reason::kAccuracy, false;
    reason_ = Reason::kTaken;
    double f = 0.0;
    for (int i = 0; i < N; ++i) f += out.x[i] * (0.5 * hx[i] + r.g[i]);
    out.objective = f;
    out.active_count = q_;
    out.iterations = iterations;
    return true;
  }

  /// Why the last solve() returned false (for tests and profiling).
  enum class Reason : std::int8_t { kTaken, kInput, kCholesky, kSteps, kDependent, kAccuracy };
  [[nodiscard]] Reason reason() const noexcept { return reason_; }
  /// Whether the last solve() found BlockPattern<N, M> in C and used the block loops (for tests and profiling).
  [[nodiscard]] bool blocked() const noexcept { return blocked_; }
  /// false: the dense loops even for a C with the block pattern (for tests that compare the two; default true).
  void set_use_block_pattern(bool use) noexcept { use_blocks_ = use; }

 private:
  Reason reason_ = Reason::kTaken;
  // Everything the general validate() checks, as one yes/no, conservatively (a "no" only costs the general
  // path). H's lower triangle is checked by the Cholesky (a NaN or ±inf there makes some pivot NaN or −inf; a PD
  // matrix has max |H_ij| = max H_ii), so this runs after it and checks H's upper triangle by symmetry.
  bool clean_input(const RawProblem& r, const Settings& s) noexcept {
    const double big = s.max_magnitude;
    // |H_ij| ≤ max_diag for i ≥ j (PD) and the upper triangle lies within sym_tol of it.
    const double sym_tol = s.symmetry_tolerance * (1.0 + max_diag_);
    if (!(max_diag_ + sym_tol <= big)) return false;
    int bad = asymmetric(r, sym_tol, std::make_integer_sequence<int, N>{});
    for (int i = 0; i < N; ++i) bad |= static_cast<int>(!(std::abs(r.g[i]) <= big));
    // C: Σ|C_kj| ≤ max_magnitude, false for a NaN or ±inf entry, so every entry is finite and within range (a sum
    // above it only sends a valid problem to the general path). The same pass sums |C_kj| outside the blocks of
    // BlockPattern: that sum is 0 exactly when every such entry is ±0 (a NaN or inf makes it NaN or inf).
    double in_sum = 0.0, off_sum = 0.0;
    abs_sums(r, in_sum, off_sum);
    blocked_ = Blocks::kCount > 0 && use_blocks_ && off_sum == 0.0;
    if (bad != 0 || !(in_sum + off_sum <= big)) return false;
    const double inf = s.infinity;
    // A bound passes when it is absent (|b| ≥ infinity, NaN excluded) or within max_magnitude; lo > hi is invalid
    // input (the general path writes the message). The same pass lists the equalities (lo = hi present), rows
    // first, in index order as core() takes them.
    // lo_eff_/hi_eff_: the bounds with absent ones as ∓inf (for most_violated()); lo_eff > hi_eff is exactly
    // "both present and lo > hi". The same pass lists the equalities (lo = hi present), rows first, in index order
    // as core() takes them.
    constexpr double kInfD = std::numeric_limits<double>::infinity();
    bool any_bad = false;
    eq_count_ = 0;
    // Plain branches: the common cases (an absent bound, a present one in range) take one or two of them.
    const auto visit = [&](int k, double lo, double hi) {
      double le = -kInfD, he = kInfD;
      if (std::abs(lo) < inf) {
        le = lo;
        any_bad |= std::abs(lo) > big;
      } else {
        any_bad |= lo != lo;  // NaN
      }
      if (std::abs(hi) < inf) {
        he = hi;
        any_bad |= std::abs(hi) > big;
      } else {
        any_bad |= hi != hi;
      }
      any_bad |= le > he;
      lo_eff_[k] = le;
      hi_eff_[k] = he;
      if (le == he) eq_list_[eq_count_++] = k;  // both present and equal (−inf ≠ +inf)
    };
    for (int k = 0; k < M; ++k) visit(k, r.lo[k], r.hi[k]);
    for (int j = 0; j < N; ++j) visit(M + j, r.xlo[j], r.xhi[j]);
    return !any_bad;
  }

  using Blocks = BlockPattern<N, M>;

  // Σ|C_kj| inside the blocks of BlockPattern (all of C when there is no pattern) and outside them. Column by
  // column with the column index a template parameter (compile-time row ranges, see cholesky()); the running sums
  // are per row of a block (kRows lanes), so they stay in registers.
  static void abs_sums(const RawProblem& r, double& in_sum, double& off_sum) noexcept {
    if constexpr (Blocks::kCount == 0) {
      double acc[M] = {};
      for (int j = 0; j < N; ++j) {
        for (int k = 0; k < M; ++k) acc[k] += std::abs(r.c(k, j));
      }
      for (int k = 0; k < M; ++k) in_sum += acc[k];
    } else {
      double in[Blocks::kRows] = {}, off[Blocks::kRows] = {};
      abs_sums_columns(r, in, off, std::make_integer_sequence<int, N>{});
      for (int i = 0; i < Blocks::kRows; ++i) in_sum += in[i], off_sum += off[i];
    }
  }
  template <int... J>
  static void abs_sums_columns(const RawProblem& r, double* in, double* off,
                               std::integer_sequence<int, J...> /*columns*/) noexcept {
    (abs_sums_column<J>(r, in, off), ...);
  }
  template <int J>
  static void abs_sums_column(const RawProblem& r, double* in, double* off) noexcept {
    const double* col = r.C + J * r.cs;
    for (int b = 0; b < Blocks::kCount; ++b) {
      double* acc = b == J / Blocks::kCols ? in : off;
      for (int i = 0; i < Blocks::kRows; ++i) acc[i] += std::abs(col[b * Blocks::kRows + i]);
    }
  }

  // Nonzero when some |H_ij − H_ji| > tol or is NaN; columns unrolled with compile-time bounds (see cholesky()).
  template <int... J>
  static int asymmetric(const RawProblem& r, double tol, std::integer_sequence<int, J...> /*columns*/) noexcept {
    return (asymmetric_column<J>(r, tol) | ...);
  }
  template <int J>
  static int asymmetric_column(const RawProblem& r, double tol) noexcept {
    for (int i = 0; i < J; ++i) {
      if (!(std::abs(r.h(i, J) - r.h(J, i)) <= tol)) return 1;  // a branch: cheaper than accumulating flags
    }
    return 0;
  }

  // H = LLᵀ from the lower triangle of H (as the general cholesky()); false on a small or non-finite pivot.
  // Left-looking, column by column, with the column index a template parameter: every loop then has a
  // compile-time trip count and the compiler emits straight-line SSE2 code (the runtime-bounded loops spent about
  // 5.5 instructions per multiply-add on prologues and epilogues).
  bool cholesky(const RawProblem& r) noexcept {
    double max_diag = 0.0;
    for (int i = 0; i < N; ++i) max_diag = std::max(max_diag, r.h(i, i));
    max_diag_ = max_diag;
    if (!(max_diag > 0.0)) return false;
    return cholesky_columns(r, kPivotTol * max_diag, std::make_integer_sequence<int, N>{});
  }
  template <int... J>
  bool cholesky_columns(const RawProblem& r, double threshold, std::integer_sequence<int, J...> /*columns*/) noexcept {
    return (cholesky_column<J>(r, threshold) && ...);
  }
  // Column J: col = H(J.., J) − Σ_{k<J} L(J, k)·L(J.., k), then L(J.., J) = col / √col[J].
  template <int J>
  bool cholesky_column(const RawProblem& r, double threshold) noexcept {
    double col[N];
    for (int i = J; i < N; ++i) col[i] = r.h(i, J);
    for (int k = 0; k < J; ++k) {
      const double ljk = lc_[k][J];
      for (int i = J; i < N; ++i) col[i] -= lc_[k][i] * ljk;
    }
    const double s = col[J];
    if (!(s > threshold)) return false;  // also false for NaN
    const double ljj = std::sqrt(s);
    const double inv = 1.0 / ljj;
    inv_diag_[J] = inv;
    lc_[J][J] = ljj;
    for (int i = J + 1; i < N; ++i) lc_[J][i] = col[i] * inv;
    return true;
  }

  // out[first..N) = (L⁻¹w)[first..N) for w with w[0..first) = 0, column by column (contiguous axpy on lc_);
  // w is overwritten.
  // Dispatches on `first` to an instantiation with compile-time loop bounds (see cholesky()).
  void lower_solve(double* w, int first, double* out) const noexcept {
    static constexpr auto kTable = lower_solve_table(std::make_integer_sequence<int, N>{});
    if (first >= N) return;
    (this->*kTable[static_cast<std::size_t>(first)])(w, out);
  }
  using LowerSolveFn = void (FastPath::*)(double*, double*) const noexcept;
  template <int... F>
  static constexpr std::array<LowerSolveFn, N> lower_solve_table(std::integer_sequence<int, F...> /*firsts*/) {
    return {&FastPath::lower_solve_from<F>...};
  }
  template <int First>
  void lower_solve_from(double* w, double* out) const noexcept {
    lower_solve_steps<First>(w, out, std::make_integer_sequence<int, N - First>{});
  }
  template <int First, int... D>
  void lower_solve_steps(double* w, double* out, std::integer_sequence<int, D...> /*offsets*/) const noexcept {
    (lower_solve_step<First + D>(w, out), ...);
  }
  template <int J>
  void lower_solve_step(double* w, double* out) const noexcept {
    const double vj = w[J] * inv_diag_[J];
    out[J] = vj;
    for (int i = J + 1; i < N; ++i) w[i] -= lc_[J][i] * vj;
  }

  // Append constraint k with orientation σ and right-hand side b: v = L⁻¹a, one new row/column of the Gram
  // matrix VᵀV and of its Cholesky factor G. False (W unchanged) when a is dependent on W.
  bool add(const RawProblem& r, int k, double sigma, double b) noexcept {
    if (q_ >= N) return false;  // N independent normals already: any further one is dependent
    double* v = v_[q_];
    double w[N];
    int first = 0;
    if (k < M) {
      while (first < N && r.c(k, first) == 0.0) ++first;  // GRF rows have 3 non-zeros: skip the leading zeros
      for (int i = first; i < N; ++i) w[i] = sigma * r.c(k, i);
    } else {
      first = k - M;
      for (int i = first; i < N; ++i) w[i] = i == first ? sigma : 0.0;
    }
    for (int i = 0; i < first; ++i) v[i] = 0.0;
    lower_solve(w, first, v);
    double vv = 0.0;
    for (int i = 0; i < N; ++i) vv += v[i] * v[i];
    if (!(vv > 0.0)) return false;
    // Row q of G: G_q,i = (v_iᵀv − Σ_{j<i} G_i,j G_q,j) / G_i,i ; pivot² = vᵀv − Σ G_q,i².
    double rest = vv;
    for (int i = 0; i < q_; ++i) {
      double s = 0.0;
      for (int j = 0; j < N; ++j) s += v_[i][j] * v[j];
      for (int j = 0; j < i; ++j) s -= g_[i][j] * g_[q_][j];
      g_[q_][i] = s / g_[i][i];
      rest -= g_[q_][i] * g_[q_][i];
    }
    // The component of a outside span W (H⁻¹ metric), as compute_d's dependency test.
    if (!(rest > kDependencyTol * kDependencyTol * vv)) return false;
    g_[q_][q_] = std::sqrt(rest);
    double vt = 0.0;
    for (int j = 0; j < N; ++j) vt += v[j] * t_[j];
    rhs_[q_] = b - vt;  // b − aᵀx₀ (aᵀx₀ = (L⁻¹a)ᵀ(L⁻ᵀ... ) = vᵀt)
    k_[q_] = k;
    sigma_[q_] = sigma;
    eq_[q_] = 0;
    in_w_[k] = 1;
    ++q_;
    return true;
  }

  // Remove position l and rebuild G from the kept vectors (q ≤ N, a few rows on the GRF problems).
  void drop(int l) noexcept {
    in_w_[k_[l]] = 0;
    for (int i = l; i + 1 < q_; ++i) {
      for (int j = 0; j < N; ++j) v_[i][j] = v_[i + 1][j];
      rhs_[i] = rhs_[i + 1];
      k_[i] = k_[i + 1];
      sigma_[i] = sigma_[i + 1];
      eq_[i] = eq_[i + 1];
    }
    --q_;
    for (int a = 0; a < q_; ++a) {
      double rest = 0.0;
      for (int j = 0; j < N; ++j) rest += v_[a][j] * v_[a][j];
      for (int i = 0; i < a; ++i) {
        double s = 0.0;
        for (int j = 0; j < N; ++j) s += v_[i][j] * v_[a][j];
        for (int j = 0; j < i; ++j) s -= g_[i][j] * g_[a][j];
        g_[a][i] = s / g_[i][i];
        rest -= g_[a][i] * g_[a][i];
      }
      // A subset of independent vectors stays independent; the guard only keeps the root real.
      g_[a][a] = std::sqrt(std::max(rest, 0.0));
    }
  }

  // u = (GGᵀ)⁻¹ rhs, x = L⁻ᵀ(t + V u).
  void face_solve() noexcept {
    double w[N];
    for (int i = 0; i < q_; ++i) {
      double s = rhs_[i];
      for (int j = 0; j < i; ++j) s -= g_[i][j] * w[j];
      w[i] = s / g_[i][i];
    }
    for (int i = q_ - 1; i >= 0; --i) {
      double s = w[i];
      for (int j = i + 1; j < q_; ++j) s -= g_[j][i] * u_[j];
      u_[i] = s / g_[i][i];
    }
    double y[N];
    for (int j = 0; j < N; ++j) y[j] = t_[j];
    for (int i = 0; i < q_; ++i) {
      for (int j = 0; j < N; ++j) y[j] += u_[i] * v_[i][j];
    }
    back_substitute(y, std::make_integer_sequence<int, N>{});
  }
  // x = L⁻ᵀy, rows N−1 … 0 with compile-time bounds (see cholesky()).
  template <int... D>
  void back_substitute(const double* y, std::integer_sequence<int, D...> /*offsets*/) noexcept {
    (back_substitute_row<N - 1 - D>(y), ...);
  }
  template <int I>
  void back_substitute_row(const double* y) noexcept {
    double s = y[I];
    for (int k = I + 1; k < N; ++k) s -= lc_[I][k] * x_[k];
    x_[I] = s * inv_diag_[I];
  }

  // The most violated row or bound outside W at x_ (violation / ‖C_k‖, the measure of core()), −1 when none
  // exceeds kFeasibilityTol·(1 + max(‖Cx‖, ‖x‖)).
  int most_violated(const RawProblem& r, double& sigma, double& b) noexcept {
    double cx[M] = {};
    if (blocked_) {
      // Each row over its block only: the same sums exactly (the skipped terms are ±0·x_j = ±0, and a sum that
      // starts at +0 never becomes −0).
      if constexpr (Blocks::kCount > 0) cx_blocked(r, cx, std::make_integer_sequence<int, N>{});
    } else {
      for (int j = 0; j < N; ++j) {
        const double xj = x_[j];
        for (int k = 0; k < M; ++k) cx[k] += r.c(k, j) * xj;
      }
    }
    double scale = 0.0;
    for (int k = 0; k < M; ++k) scale = std::max(scale, std::abs(cx[k]));
    for (int j = 0; j < N; ++j) scale = std::max(scale, std::abs(x_[j]));
    const double tol = kFeasibilityTol * (1.0 + scale);
    int best = -1;
    double best_v = 0.0;
    // lo_eff_/hi_eff_ (clean_input()) hold absent bounds as ∓inf, which no finite v violates.
    const auto visit = [&](int k, double v) {
      const double lo = lo_eff_[k], hi = hi_eff_[k];
      const bool low = v < lo - tol;
      const bool high = v > hi + tol;
      if (!(low || high) || in_w_[k] != 0) return;
      const double w = k < M ? inv_norm(r, k) : 1.0;
      const double viol = (low ? lo - v : v - hi) * w;
      if (viol > best_v) best_v = viol, best = k, sigma = low ? 1.0 : -1.0, b = low ? lo : -hi;
    };
    for (int k = 0; k < M; ++k) visit(k, cx[k]);
    for (int j = 0; j < N; ++j) visit(M + j, x_[j]);
    // At the final x (nothing violated) the certificate reuses C x, and gets |C| |x| (its rows' primal scales)
    // from the same loops: over the blocks only when blocked (the same sums exactly).
    if (best < 0) {
      for (int k = 0; k < M; ++k) cx_[k] = cx[k], cx_abs_[k] = 0.0;
      if (blocked_) {
        if constexpr (Blocks::kCount > 0) cx_abs_blocked(r, std::make_integer_sequence<int, N>{});
      } else {
        for (int j = 0; j < N; ++j) {
          const double xj = x_[j];
          for (int k = 0; k < M; ++k) cx_abs_[k] += std::abs(r.c(k, j) * xj);
        }
      }
    }
    return best;
  }

  template <int... J>
  void cx_abs_blocked(const RawProblem& r, std::integer_sequence<int, J...> /*columns*/) noexcept {
    (cx_abs_blocked_column<J>(r), ...);
  }
  template <int J>
  void cx_abs_blocked_column(const RawProblem& r) noexcept {
    constexpr int k0 = Blocks::row_begin(J);
    const double* col = r.C + J * r.cs + k0;
    const double xj = x_[J];
    for (int i = 0; i < Blocks::kRows; ++i) cx_abs_[k0 + i] += std::abs(col[i] * xj);
  }

  // cx += C x over the blocks only, the column index a template parameter (compile-time row ranges).
  template <int... J>
  void cx_blocked(const RawProblem& r, double* cx, std::integer_sequence<int, J...> /*columns*/) const noexcept {
    (cx_blocked_column<J>(r, cx), ...);
  }
  template <int J>
  void cx_blocked_column(const RawProblem& r, double* cx) const noexcept {
    constexpr int k0 = Blocks::row_begin(J);
    const double* col = r.C + J * r.cs + k0;
    const double xj = x_[J];
    for (int i = 0; i < Blocks::kRows; ++i) cx[k0 + i] += col[i] * xj;
  }

  // 1/‖C_k‖, computed for all rows the first time a violation needs it.
  double inv_norm(const RawProblem& r, int k) noexcept {
    if (!have_inv_norm_) {
      for (int i = 0; i < M; ++i) {
        double s = 0.0;
        int j0 = 0, j1 = N;
        if constexpr (Blocks::kCount > 0) {
          if (blocked_) j0 = Blocks::kCols * (i / Blocks::kRows), j1 = j0 + Blocks::kCols;  // same sum exactly
        }
        for (int j = j0; j < j1; ++j) s += r.c(i, j) * r.c(i, j);
        inv_norm_[i] = s > 0.0 ? 1.0 / std::sqrt(s) : 1.0;
      }
      have_inv_norm_ = true;
    }
    return inv_norm_[k];
  }

  double lc_[N][N] = {};     // Cholesky factor L, column-major: lc_[j][i] = L(i, j), i ≥ j
  double inv_diag_[N] = {};  // 1 / L_ii
  double max_diag_ = 0.0;    // max H_ii
  double t_[N] = {};         // −L⁻¹g
  double x_[N] = {};
  double v_[N][N] = {};  // v_[i] = L⁻¹ a_i for working-set position i
  double g_[N][N] = {};  // Cholesky factor of VᵀV, row-major, lower triangle
  double rhs_[N] = {};   // b_i − a_iᵀx₀
  double u_[N] = {};     // multipliers of the working set (≥ 0 at the optimum)
  double sigma_[N] = {};
  int k_[N] = {};
  std::int8_t eq_[N] = {};  // working-set position holds an equality (never dropped, multiplier of any sign)
  int q_ = 0;
  std::int8_t in_w_[N + M] = {};
  double inv_norm_[M] = {};
  double cx_[M] = {};          // C x_ as of the last most_violated()
  double cx_abs_[M] = {};      // |C| |x_| at the final x (the certificate's per-row primal scales)
  int eq_list_[N + M] = {};    // the equalities found by clean_input()
  double lo_eff_[N + M] = {};  // bounds of rows then variables, absent ones as ∓inf (clean_input())
  double hi_eff_[N + M] = {};
  int eq_count_ = 0;
  bool have_inv_norm_ = false;
  bool blocked_ = false;    // C has BlockPattern<N, M> (clean_input(), every solve)
  bool use_blocks_ = true;  // set_use_block_pattern()
};

}  // namespace steepwalk::qp::detail
