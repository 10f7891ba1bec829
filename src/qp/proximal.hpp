// Internal, included by workspace.cpp only (the general path's translation unit).
//
// The proximal-point outer loop of the general solver for semidefinite H (workspace.hpp), SW-QP-004 … 006.
//
// Semidefinite H (Cholesky pivot ≤ kPivotTol·max H_ii, active_set.hpp): the smallest eigenvalue is computed by cyclic
// Jacobi on a workspace copy (no allocation). Below −nonconvex_tolerance·‖H‖₂: kNonConvex. Otherwise proximal-point
// outer iterations x_{k+1} = argmin ½xᵀHx + gᵀx + (ρ/2)‖x − x_k‖², ρ = kProxRel·max(‖H‖₂, 1), each solved by the dual
// method of active_set.hpp (H + ρI is factored once) warm-started from the previous outer active set. Whenever the
// active set repeats, the face's KKT system with the true H, [H N; Nᵀ 0], is solved by LU with complete pivoting (delta
// form around the prox iterate, so a singular face keeps the iterate's free components) and the polished point is kept
// when its certificate is better. The step x_{k+1} − x_k is tested as an unbounded ray with check_unbounded_ray() (for
// an unbounded problem the prox steps line up with the ray).
//
// This file owns the eigenvalue copy A, the prox centre xk, the polish's KKT system (K, kb, ksol, pcol) and the
// choice of the best outer candidate (best_snap). The inner solves are core() of active_set.hpp; this file must not
// change (J, R) or the working set other than through core(), and polish() moves only (x, u).
#pragma once

#include "workspace.hpp"

#include <algorithm>
#include <cmath>

namespace steepwalk::qp {
namespace detail {

// Proximal weight relative to ‖H‖₂.
inline constexpr double kProxRel = 1e-6;
// Complete-pivoting LU: a pivot below this × max |K_ij| ends the factorisation (rank found).
inline constexpr double kLuPivotTol = 1e-13;

}  // namespace detail

// Smallest and largest-magnitude eigenvalue of H by cyclic Jacobi on the copy A.
template <int MaxN, int MaxM>
void Solver<MaxN, MaxM>::Workspace::eigen_extremes(double& min_eig, double& norm2) noexcept {
  A.topLeftCorner(n, n) = p->H;
  double total = 0.0;
  for (Index j = 0; j < n; ++j)
    for (Index i = 0; i < n; ++i) total += A(i, j) * A(i, j);
  for (int sweep = 0; sweep < 100; ++sweep) {
    double off = 0.0;
    for (Index j = 0; j < n; ++j)
      for (Index i = 0; i < j; ++i) off += A(i, j) * A(i, j);
    if (off <= 1e-30 * total) break;
    for (Index pp = 0; pp < n - 1; ++pp) {
      for (Index qq = pp + 1; qq < n; ++qq) {
        const double apq = A(pp, qq);
        if (apq == 0.0) continue;
        const double theta = (A(qq, qq) - A(pp, pp)) / (2.0 * apq);
        const double t = (theta >= 0 ? 1.0 : -1.0) / (std::abs(theta) + std::sqrt(theta * theta + 1.0));
        const double c = 1.0 / std::sqrt(t * t + 1.0), s = t * c;
        for (Index k = 0; k < n; ++k) {
          const double akp = A(k, pp), akq = A(k, qq);
          A(k, pp) = c * akp - s * akq;
          A(k, qq) = s * akp + c * akq;
        }
        for (Index k = 0; k < n; ++k) {
          const double apk = A(pp, k), aqk = A(qq, k);
          A(pp, k) = c * apk - s * aqk;
          A(qq, k) = s * apk + c * aqk;
        }
        A(pp, qq) = 0.0;
        A(qq, pp) = 0.0;
      }
    }
  }
  min_eig = kInf;
  norm2 = 0.0;
  for (Index i = 0; i < n; ++i) {
    min_eig = std::min(min_eig, A(i, i));
    norm2 = std::max(norm2, std::abs(A(i, i)));
  }
}

// Semidefinite H: non-convex below −nonconvex_tolerance·‖H‖₂, else proximal-point iterations on the factor of
// H + ρI.
template <int MaxN, int MaxM>
void Solver<MaxN, MaxM>::Workspace::solve_semidefinite(const ActiveConstraint* warm_src, int warm_n) noexcept {
  double min_eig = 0.0, norm2 = 0.0;
  eigen_extremes(min_eig, norm2);
  if (min_eig < -settings.nonconvex_tolerance * norm2) return finish_non_convex(min_eig, norm2);
  const double rho = detail::kProxRel * std::max(norm2, 1.0);
  if (!cholesky(rho)) {
    // Cannot happen for a PSD H (pivots ≥ ρ); kept as a guard against round-off in huge matrices.
    result.status = Status::kSolvedInaccurate;
    detail::write_message(result.message, "solved-inaccurate: Cholesky of H + rho*I failed (rho = %g)", rho);
    return publish_zero(n, m);
  }
  proximal_point(rho, warm_src, warm_n);
}

// The ending for an indefinite H: its smallest eigenvalue (SW-QP-004) and finite zeros.
template <int MaxN, int MaxM>
void Solver<MaxN, MaxM>::Workspace::finish_non_convex(double min_eig, double norm_h) noexcept {
  result.status = Status::kNonConvex;
  result.min_eigenvalue = min_eig;
  detail::write_message(result.message, "non-convex: min eigenvalue of H is %.6g (< -%g * ||H|| = %.6g)", min_eig,
                        settings.nonconvex_tolerance, -settings.nonconvex_tolerance * norm_h);
  publish_zero(n, m);
}

// Outer iterations x_{k+1} = argmin ½xᵀHx + gᵀx + (ρ/2)‖x − x_k‖² on the factor of H + ρI in L, each warm-started
// from the previous outer active set, which the warm buffer holds.
template <int MaxN, int MaxM>
void Solver<MaxN, MaxM>::Workspace::proximal_point(double rho, const ActiveConstraint* warm_src, int warm_n) noexcept {
  xk.head(n).setZero();
  ProxBest best;
  VecN& x_prev = hx;  // scratch: this outer iteration's prox iterate (the polish may move x)
  const ActiveConstraint* src = warm_src;
  int src_n = warm_n;
  int prev_q = -1;
  for (int outer = 1; outer <= settings.max_outer_iterations; ++outer) {
    result.outer_iterations = outer;
    for (Index i = 0; i < n; ++i) geff(i) = p->g(i) - rho * xk(i);
    const CoreStatus cs = core(src, src_n);
    if (cs == CoreStatus::kInfeasible) return finish_infeasible();
    if (cs == CoreStatus::kMaxIterations) {
      if (best.have) restore(best_snap);
      return finish_max_iterations();
    }
    if (finish_if_ray()) return;
    x_prev.head(n) = x.head(n);
    judge_outer_iterate(outer, prev_q, best);
    if (best.kkt <= settings.kkt_tolerance) break;
    xk.head(n) = x_prev.head(n);
    src = warm.data();
    src_n = warm_count;
  }
  restore(best_snap);
  finish_solved();
}

// The prox step x − x_k tested as an unbounded ray with check_unbounded_ray() (for an unbounded problem the prox
// steps line up with the ray); true when it passed and kUnbounded is published.
template <int MaxN, int MaxM>
bool Solver<MaxN, MaxM>::Workspace::finish_if_ray() noexcept {
  for (Index i = 0; i < n; ++i) zstep(i) = x(i) - xk(i);
  const RayCheck rc = check_unbounded_ray(*p, zstep.head(n), settings.infinity, settings.kkt_tolerance);
  if (!rc.valid) return false;
  Vector& dir = dir_out.sized(n);
  dir = zstep.head(n) / zstep.head(n).template lpNorm<Eigen::Infinity>();
  map_multipliers(u, ymul, zmul);
  publish(x, ymul, zmul);
  result.status = Status::kUnbounded;
  detail::write_message(result.message, "unbounded: ray d with g'd = %.3g (relative), H d = %.2g", rc.descent,
                        rc.curvature);
  store_active_set();
  return true;
}

// The candidates of one outer iteration, judged by their certificate with the true H: the prox iterate and, when
// its active set repeats the previous one's (or every 10th iteration), its polish on that face. The active set is
// stored as the next outer start (and warm start of the next solve).
template <int MaxN, int MaxM>
void Solver<MaxN, MaxM>::Workspace::judge_outer_iterate(int outer, int& prev_q, ProxBest& best) noexcept {
  map_multipliers(u, ymul, zmul);
  const double k_prox = certify(x, ymul, zmul).max();
  const bool settled = (q == prev_q) && same_active_as_warm();
  store_active_set();
  prev_q = q;
  keep_if_better(k_prox, best);
  if (k_prox > settings.kkt_tolerance && (settled || outer % 10 == 0)) {
    polish();  // delta form around the prox iterate
    map_multipliers(u, ymul, zmul);
    keep_if_better(certify(x, ymul, zmul).max(), best);
  }
}

template <int MaxN, int MaxM>
void Solver<MaxN, MaxM>::Workspace::keep_if_better(double kkt, ProxBest& best) noexcept {
  if (kkt < best.kkt) best.kkt = kkt, save(best_snap), best.have = true;
}

// The warm buffer holds the previous outer active set; true when the current set equals it.
template <int MaxN, int MaxM>
bool Solver<MaxN, MaxM>::Workspace::same_active_as_warm() const noexcept {
  if (!have_warm || warm_count != q) return false;
  for (int i = 0; i < q; ++i) {
    const ActiveConstraint& w = warm[static_cast<std::size_t>(i)];
    if (pos(w.index) < 0) return false;
    const int ps = pos(w.index);
    const Side side = act_eq(ps) ? Side::kEquality : (act_sigma(ps) > 0 ? Side::kLower : Side::kUpper);
    if (side != w.side) return false;
  }
  return true;
}

// Polish for semidefinite H: solve [H N; Nᵀ 0][dx; dv] = −[Hx + g − Nu; Nᵀx − b] by LU with complete pivoting
// (unknowns beyond the numerical rank are set to zero), then x += dx, u −= dv.
template <int MaxN, int MaxM>
void Solver<MaxN, MaxM>::Workspace::polish() noexcept {
  const Index nk = n + q;
  polish_system(nk);
  // Gaussian elimination of K with complete pivoting, applied to kb alike (column permutation in pcol), up to the
  // first pivot ≤ kLuPivotTol·max |K_ij|: the rank.
  auto KK = K.topLeftCorner(nk, nk);
  for (Index i = 0; i < nk; ++i) pcol(i) = static_cast<int>(i);
  double kmax = 0.0;
  for (Index j = 0; j < nk; ++j)
    for (Index i = 0; i < nk; ++i) kmax = std::max(kmax, std::abs(KK(i, j)));
  Index rank = 0;
  for (Index s = 0; s < nk; ++s) {
    Index bi = s, bj = s;
    double bv = 0.0;
    for (Index j = s; j < nk; ++j) {
      for (Index i = s; i < nk; ++i) {
        if (std::abs(KK(i, j)) > bv) bv = std::abs(KK(i, j)), bi = i, bj = j;
      }
    }
    if (!(bv > detail::kLuPivotTol * kmax)) break;
    if (bi != s) {
      KK.row(s).swap(KK.row(bi));
      std::swap(kb(s), kb(bi));
    }
    if (bj != s) {
      KK.col(s).swap(KK.col(bj));
      std::swap(pcol(s), pcol(bj));
    }
    for (Index i = s + 1; i < nk; ++i) {
      const double f = KK(i, s) / KK(s, s);
      if (f == 0.0) continue;
      KK(i, s) = 0.0;
      for (Index j = s + 1; j < nk; ++j) KK(i, j) -= f * KK(s, j);
      kb(i) -= f * kb(s);
    }
    ++rank;
  }
  back_substitute(nk, rank);
  for (Index i = 0; i < nk; ++i) {
    const Index var = pcol(i);
    if (var < n) {
      x(var) += ksol(i);
    } else {
      u(var - n) -= ksol(i);
    }
  }
}

// K = [H N; Nᵀ 0] and kb = −[Hx + g − Nu; Nᵀx − b] for the active face (the columns of N are the oriented normals).
template <int MaxN, int MaxM>
void Solver<MaxN, MaxM>::Workspace::polish_system(Index nk) noexcept {
  auto KK = K.topLeftCorner(nk, nk);
  KK.setZero();
  KK.topLeftCorner(n, n) = p->H;
  for (int i = 0; i < q; ++i) {
    const Index k = act_k(i);
    const double sg = act_sigma(i);
    if (k < m) {
      for (Index j = 0; j < n; ++j) KK(j, n + i) = KK(n + i, j) = sg * p->C(k, j);
    } else {
      KK(k - m, n + i) = KK(n + i, k - m) = sg;
    }
  }
  for (Index i = 0; i < n; ++i) kb(i) = -(p->H.row(i).dot(x.head(n)) + p->g(i));
  for (int i = 0; i < q; ++i) {
    const Index k = act_k(i);
    const double w = act_sigma(i) * u(i);
    if (k < m) {
      for (Index j = 0; j < n; ++j) kb(j) += w * p->C(k, j);
    } else {
      kb(k - m) += w;
    }
    kb(n + i) = -(normal_dot(k, act_sigma(i), x) - rhs(k, act_sigma(i)));
  }
}

// ksol from the triangular factor: the first `rank` unknowns by back substitution, the ones beyond it 0.
template <int MaxN, int MaxM>
void Solver<MaxN, MaxM>::Workspace::back_substitute(Index nk, Index rank) noexcept {
  const auto KK = K.topLeftCorner(nk, nk);
  for (Index i = nk - 1; i >= 0; --i) {
    if (i >= rank) {
      ksol(i) = 0.0;
      continue;
    }
    double s = kb(i);
    for (Index j = i + 1; j < rank; ++j) s -= KK(i, j) * ksol(j);
    ksol(i) = s / KK(i, i);
  }
}

}  // namespace steepwalk::qp
