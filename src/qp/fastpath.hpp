// Internal: the fixed-size fast path of Solver<N, M> for problems of exactly N variables and M rows (the GRF
// problems, issue 2 §4). Not a public header.
//
// What it does (and why it is cheap):
//   1. H = LLᵀ by a fixed-size Cholesky; a pivot ≤ kPivotTol·max H_ii (semidefinite, or a NaN/inf in the lower
//      triangle of H, which always reaches a pivot) → general solver.
//   2. One validation pass with compile-time sizes for the rest (H's upper triangle by symmetry, g, C, bounds).
//      It only answers "clean or not": any doubt sends the problem to the general solver, which re-validates and
//      writes the precise message.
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
#include <cmath>
#include <cstdint>
#include <limits>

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

template <int R, int Cols>
using MapMat = Eigen::Map<const Eigen::Matrix<double, R, Cols>, Eigen::Unaligned, Eigen::OuterStride<>>;

/// kkt_residuals() (certificate.hpp) for an N-variable, M-row problem, same definitions and summation order for
/// Hx and Cx; (p, x, y, z) are the only inputs. When hx_out is given it receives H x (the caller reuses it for the
/// objective). p must have exactly N variables and M rows.
template <int N, int M>
KktResiduals kkt_residuals_fixed(const ProblemView& p, const double* x, const double* y, const double* z,
                                 double infinity, double* hx_out = nullptr) noexcept {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const KktResiduals bad{kInf, kInf, kInf, kInf};
  const RawProblem r(p);
  // Branch-free checks: a bound may be ±inf but not NaN (b != b only for NaN), and v·0 is 0 exactly when v is
  // finite (NaN for ±inf and NaN).
  int nan_bound = 0;
  double nonfinite = 0.0;
  for (int k = 0; k < M; ++k) {
    nan_bound |= static_cast<int>(r.lo[k] != r.lo[k]) | static_cast<int>(r.hi[k] != r.hi[k]);
    nonfinite += y[k] * 0.0;
  }
  for (int j = 0; j < N; ++j) {
    nan_bound |= static_cast<int>(r.xlo[j] != r.xlo[j]) | static_cast<int>(r.xhi[j] != r.xhi[j]);
    nonfinite += x[j] * 0.0 + z[j] * 0.0;
  }
  if (nan_bound != 0 || nonfinite != 0.0) return bad;

  // The three products with fixed sizes (vectorised by Eigen; same sums as kkt_residuals(), order may differ by
  // round-off).
  const MapMat<N, N> H(p.H.data(), N, N, Eigen::OuterStride<>(p.H.outerStride()));
  const MapMat<M, N> C(p.C.data(), M, N, Eigen::OuterStride<>(p.C.outerStride()));
  const Eigen::Map<const Eigen::Matrix<double, N, 1>> xv(x), zv(z);
  const Eigen::Map<const Eigen::Matrix<double, M, 1>> yv(y);
  const Eigen::Matrix<double, N, 1> hx = H.lazyProduct(xv);
  const Eigen::Matrix<double, N, 1> cty = C.transpose().lazyProduct(yv);
  const Eigen::Matrix<double, M, 1> cx = C.lazyProduct(xv);
  double stat = 0.0, hx_norm = 0.0, cty_norm = 0.0, g_norm = 0.0, z_norm = 0.0;
  // nonfinite (above) goes on collecting v·0 of the products.
  for (int i = 0; i < N; ++i) {
    nonfinite += hx[i] * 0.0 + cty[i] * 0.0 + r.g[i] * 0.0;
    stat = std::max(stat, std::abs(hx[i] + r.g[i] + cty[i] + z[i]));
    hx_norm = std::max(hx_norm, std::abs(hx[i]));
    cty_norm = std::max(cty_norm, std::abs(cty[i]));
    g_norm = std::max(g_norm, std::abs(r.g[i]));
    z_norm = std::max(z_norm, std::abs(z[i]));
  }
  if (hx_out != nullptr) {
    for (int i = 0; i < N; ++i) hx_out[i] = hx[i];
  }
  double x_norm = 0.0;
  for (int j = 0; j < N; ++j) x_norm = std::max(x_norm, std::abs(x[j]));
  double yz_norm = z_norm;
  for (int k = 0; k < M; ++k) yz_norm = std::max(yz_norm, std::abs(y[k]));

  double cx_norm = 0.0;
  BoundTerms terms{infinity};
  for (int k = 0; k < M; ++k) {
    nonfinite += cx[k] * 0.0;
    cx_norm = std::max(cx_norm, std::abs(cx[k]));
    terms.visit(cx[k], r.lo[k], r.hi[k], y[k]);
  }
  for (int j = 0; j < N; ++j) terms.visit(x[j], r.xlo[j], r.xhi[j], z[j]);
  if (nonfinite != 0.0) return bad;
  return scaled_residuals(stat, std::max(std::max(hx_norm, g_norm), std::max(cty_norm, z_norm)), terms,
                          1.0 + std::max(cx_norm, x_norm), yz_norm);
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
    for (int k = 0; k < N + M; ++k) {
      const double lo = k < M ? r.lo[k] : r.xlo[k - M];
      const double hi = k < M ? r.hi[k] : r.xhi[k - M];
      if (!(std::abs(lo) < s.infinity && lo == hi)) continue;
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
      if (sigma == 0.0 || lo == hi) continue;                    // equalities are in W already
      if (add(r, k, sigma, sigma > 0 ? lo : -hi)) ++iterations;  // dependent warm rows are skipped, as in core()
    }
    for (int step = 0;; ++step) {
      if (step > kMaxSteps || iterations > limit) return reason_ = Reason::kSteps, false;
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
        drop(worst);
        ++iterations;
        continue;
      }
      double sigma = 1.0, b = 0.0;
      const int k = most_violated(r, s, sigma, b);
      if (k < 0) break;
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
    out.kkt = kkt_residuals_fixed<N, M>(p, out.x, out.y, out.z, s.infinity, hx);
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

 private:
  Reason reason_ = Reason::kTaken;
  // Everything the general validate() checks, as one yes/no, conservatively (a "no" only costs the general
  // path). H's lower triangle is checked by the Cholesky (a NaN or ±inf there makes some pivot NaN or −inf; a PD
  // matrix has max |H_ij| = max H_ii), so this runs after it and checks H's upper triangle by symmetry.
  bool clean_input(const RawProblem& r, const Settings& s) const noexcept {
    const double big = s.max_magnitude;
    // |H_ij| ≤ max_diag for i ≥ j (PD) and the upper triangle lies within sym_tol of it.
    const double sym_tol = s.symmetry_tolerance * (1.0 + max_diag_);
    if (!(max_diag_ + sym_tol <= big)) return false;
    int bad = 0;
    for (int j = 1; j < N; ++j) {
      for (int i = 0; i < j; ++i) bad |= static_cast<int>(!(std::abs(r.h(i, j) - r.h(j, i)) <= sym_tol));
    }
    for (int i = 0; i < N; ++i) bad |= static_cast<int>(!(std::abs(r.g[i]) <= big));
    // C: Eigen's vectorised reductions. The sum is finite when every entry is (an overflow only sends a valid
    // problem to the general path); given that, the plain max of |C_kj| is exact.
    const MapMat<M, N> C(r.C, M, N, Eigen::OuterStride<>(r.cs));
    const double csum = C.sum();
    if (bad != 0 || !std::isfinite(csum) || !(C.cwiseAbs().maxCoeff() <= big)) return false;
    const double inf = s.infinity;
    // A bound passes when it is absent (|b| ≥ infinity, NaN excluded) or within max_magnitude.
    const auto bound_ok = [inf, big](double v) {
      const double a = std::abs(v);
      return a >= inf || a <= big;
    };
    const auto pair_ok = [&](double lo, double hi) {
      if (!bound_ok(lo) || !bound_ok(hi)) return false;
      const bool lp = std::abs(lo) < inf, hp = std::abs(hi) < inf;
      return !(lp && hp && lo > hi);  // lo > hi: invalid input, the general path writes the message
    };
    bool ok = true;
    for (int k = 0; k < M; ++k) ok = ok && pair_ok(r.lo[k], r.hi[k]);
    for (int j = 0; j < N; ++j) ok = ok && pair_ok(r.xlo[j], r.xhi[j]);
    return ok;
  }

  // H = LLᵀ from the lower triangle of H (as the general cholesky()); false on a small or non-finite pivot.
  bool cholesky(const RawProblem& r) noexcept {
    double max_diag = 0.0;
    for (int i = 0; i < N; ++i) max_diag = std::max(max_diag, r.h(i, i));
    max_diag_ = max_diag;
    if (!(max_diag > 0.0)) return false;
    const double threshold = kPivotTol * max_diag;
    // Left-looking, column-major work array: column j −= L(j,k)·column k for k < j, contiguous (vectorised).
    for (int j = 0; j < N; ++j) {
      double col[N];
      for (int i = j; i < N; ++i) col[i] = r.h(i, j);
      for (int k = 0; k < j; ++k) {
        const double ljk = lc_[k][j];
        for (int i = j; i < N; ++i) col[i] -= lc_[k][i] * ljk;
      }
      const double s = col[j];
      if (!(s > threshold)) return false;  // also false for NaN
      const double ljj = std::sqrt(s);
      const double inv = 1.0 / ljj;
      inv_diag_[j] = inv;
      lc_[j][j] = ljj;
      for (int i = j + 1; i < N; ++i) lc_[j][i] = col[i] * inv;
    }
    return true;
  }

  // out[first..N) = (L⁻¹w)[first..N) for w with w[0..first) = 0, column by column (contiguous axpy on lc_);
  // w is overwritten.
  void lower_solve(double* w, int first, double* out) const noexcept {
    for (int j = first; j < N; ++j) {
      const double vj = w[j] * inv_diag_[j];
      out[j] = vj;
      for (int i = j + 1; i < N; ++i) w[i] -= lc_[j][i] * vj;
    }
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
    for (int i = N - 1; i >= 0; --i) {
      double s = y[i];
      for (int k = i + 1; k < N; ++k) s -= lc_[i][k] * x_[k];
      x_[i] = s * inv_diag_[i];
    }
  }

  // The most violated row or bound outside W at x_ (violation / ‖C_k‖, the measure of core()), −1 when none
  // exceeds kFeasibilityTol·(1 + max(‖Cx‖, ‖x‖)).
  int most_violated(const RawProblem& r, const Settings& s, double& sigma, double& b) noexcept {
    double cx[M] = {};
    for (int j = 0; j < N; ++j) {
      const double xj = x_[j];
      for (int k = 0; k < M; ++k) cx[k] += r.c(k, j) * xj;
    }
    double scale = 0.0;
    for (int k = 0; k < M; ++k) scale = std::max(scale, std::abs(cx[k]));
    for (int j = 0; j < N; ++j) scale = std::max(scale, std::abs(x_[j]));
    const double tol = kFeasibilityTol * (1.0 + scale);
    const double inf = s.infinity;
    int best = -1;
    double best_v = 0.0;
    const auto visit = [&](int k, double v, double lo, double hi) {
      if (in_w_[k] != 0) return;
      const bool low = std::abs(lo) < inf && v < lo - tol;
      const bool high = std::abs(hi) < inf && v > hi + tol;
      if (!low && !high) return;
      const double w = k < M ? inv_norm(r, k) : 1.0;
      const double viol = (low ? lo - v : v - hi) * w;
      if (viol > best_v) best_v = viol, best = k, sigma = low ? 1.0 : -1.0, b = low ? lo : -hi;
    };
    for (int k = 0; k < M; ++k) visit(k, cx[k], r.lo[k], r.hi[k]);
    for (int j = 0; j < N; ++j) visit(M + j, x_[j], r.xlo[j], r.xhi[j]);
    return best;
  }

  // 1/‖C_k‖, computed for all rows the first time a violation needs it.
  double inv_norm(const RawProblem& r, int k) noexcept {
    if (!have_inv_norm_) {
      for (int i = 0; i < M; ++i) {
        double s = 0.0;
        for (int j = 0; j < N; ++j) s += r.c(i, j) * r.c(i, j);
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
  bool have_inv_norm_ = false;
};

}  // namespace steepwalk::qp::detail
