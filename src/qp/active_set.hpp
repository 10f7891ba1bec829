// Internal, included by workspace.cpp only (the general path's translation unit).
//
// The dual active-set core of the general solver (workspace.hpp) on the Cholesky factor of H, with its refinement
// and Farkas certificates: SW-QP-001 … 003, SW-QP-007, SW-QP-013, SW-QP-015, SW-QP-100, SW-QP-101.
//
// Strictly convex H: the dual method of Goldfarb & Idnani (Math. Prog. 27, 1983). With H = LLᵀ (Cholesky) and the
// active normals N (n×q), the solver keeps J = L⁻ᵀQ and upper-triangular R with JᵀN = [R; 0] (so JᵀHJ = I).
//   * Start: add every equality to (J, R) by Givens rotations (skipping linearly dependent ones after checking
//     they are consistent), then the warm-start constraints (treated as equalities, skipping dependent ones), then
//     put x on the optimum of that face:  x = J₁R⁻ᵀb − J₂J₂ᵀg,  u = R⁻¹(R⁻ᵀb + J₁ᵀg).  While an inequality
//     multiplier is negative, the most negative one is dropped and the face optimum recomputed; the result is a
//     dual-feasible "S-pair" from which the dual method may start. Cold start: the face of the equalities
//     (no equalities: the unconstrained minimiser −H⁻¹g).
//   * Iteration: pick the most violated constraint (violation divided by the row's Euclidean norm; only the
//     violated side of a two-sided row); primal step z = J₂J₂ᵀa, dual step r = R⁻¹J₁ᵀa; full step t₂ = (b −
//     aᵀx)/aᵀz adds the constraint, partial step t₁ = min u_i/r_i (r_i > 0, inequalities) drops constraint i
//     and retries. Adding/dropping updates (J, R) with Givens rotations, O(n²) each; equalities are never dropped.
//   * Infeasibility: a violated constraint with no primal step (a ∈ span N) and no multiplier to drop (r ≤ 0 on
//     the inequalities) proves infeasibility: a = Nr, so the weights (1, −r) form a Farkas certificate, stored
//     in y()/z() in the convention of check_farkas. It is reported only when check_farkas() accepts it; otherwise
//     the "violation" is round-off at a degenerate vertex (aᵀx = b holds on the face) and the constraint is set
//     aside until the active set next loses a constraint. A dependent equality is checked the same way.
//   * Ending: the multipliers are mapped to (y, z) and kkt_residuals() judges the answer; if it misses
//     kkt_tolerance, one or two steps of iterative refinement on the active face's KKT system (same J, R) follow.
//
// This file owns the factor L, (J, R), the working set (act_k, act_sigma, act_eq, pos, q, set_aside) and the iterate
// (x, u) while core() runs, and the Farkas weights (ymul, zmul) it builds. It must not write the outputs other than
// through the finish_*() of workspace.cpp, nor the proximal loop's state (xk, A, K; proximal.hpp), which calls
// core() on the factor of H + ρI.
#pragma once

#include "workspace.hpp"

#include <algorithm>
#include <cmath>

namespace steepwalk::qp {
namespace detail {

// √(a² + b²) without libm's hypot (slow, and overflow cannot occur for entries ≤ max_magnitude = 1e100 unless
// the squares exceed 1e308, which the fallback handles).
inline double norm2(double a, double b) noexcept {
  const double h = std::sqrt(a * a + b * b);
  return std::isfinite(h) && h > 0.0 ? h : std::hypot(a, b);
}
// A normal whose component outside span N is below this fraction of its (H⁻¹-metric) length is dependent.
inline constexpr double kDependencyTol = 1e-12;
// Constraints violated by less than this × (1 + max(‖Cx‖, ‖x‖)) count as satisfied.
inline constexpr double kFeasibilityTol = 1e-13;
// Cholesky pivot below this × max H_ii: H is treated as semidefinite.
inline constexpr double kPivotTol = 1e-12;
// A dependent normal a = N r whose face value Σ r_i b_i is within this × (1 + max |r_i b_i|) of b is satisfied
// (degenerate vertex).
inline constexpr double kImpliedTol = 1e-12;

}  // namespace detail

// d = Jᵀa and the split ‖d‖², ‖d₂‖² (d₂ = components q..n−1: the part of a outside span N).
template <int MaxN, int MaxM>
void Solver<MaxN, MaxM>::Workspace::compute_d(Index k, double sigma) noexcept {
  if (k < m) {
    for (Index i = 0; i < n; ++i) ctmp(i) = sigma * p->C(k, i);
    for (Index j = 0; j < n; ++j) d(j) = J.col(j).head(n).dot(ctmp.head(n));
  } else {
    const Index i = k - m;
    for (Index j = 0; j < n; ++j) d(j) = sigma * J(i, j);
  }
  d_norm2 = 0.0;
  d2_norm2 = 0.0;
  for (Index j = 0; j < n; ++j) {
    d_norm2 += d(j) * d(j);
    if (j >= q) d2_norm2 += d(j) * d(j);
  }
  dependent = !(d2_norm2 > detail::kDependencyTol * detail::kDependencyTol * d_norm2) || d_norm2 == 0.0;
}

// r = R⁻¹ d₁ (the dual step; also a = N r when a is dependent).
template <int MaxN, int MaxM>
void Solver<MaxN, MaxM>::Workspace::compute_r() noexcept {
  for (int i = q - 1; i >= 0; --i) {
    double s = d(i);
    for (int j = i + 1; j < q; ++j) s -= R(i, j) * r(j);
    r(i) = s / R(i, i);
  }
}

// z = J₂ d₂ (the primal step).
template <int MaxN, int MaxM>
void Solver<MaxN, MaxM>::Workspace::compute_z() noexcept {
  zstep.head(n).setZero();
  for (Index j = q; j < n; ++j) zstep.head(n) += d(j) * J.col(j).head(n);
}

// Append constraint k (d = Jᵀa must be current): Givens rotations zero d(q+1..n−1) into d(q).
template <int MaxN, int MaxM>
void Solver<MaxN, MaxM>::Workspace::add_active(Index k, double sigma, bool eq) noexcept {
  for (Index j = n - 1; j > q; --j) {
    const double a = d(j - 1), b = d(j);
    if (b == 0.0) continue;
    const double h = detail::norm2(a, b);
    const double c = a / h, s = b / h;
    d(j - 1) = h;
    d(j) = 0.0;
    for (Index i = 0; i < n; ++i) {
      const double t1 = J(i, j - 1), t2 = J(i, j);
      J(i, j - 1) = c * t1 + s * t2;
      J(i, j) = -s * t1 + c * t2;
    }
  }
  for (int i = 0; i <= q; ++i) R(i, q) = d(i);
  act_k(q) = static_cast<int>(k);
  act_sigma(q) = sigma;
  act_eq(q) = eq ? 1 : 0;
  pos(k) = q;
  ++q;
}

// Constraints set aside at a degenerate vertex become candidates again once the active set shrinks.
template <int MaxN, int MaxM>
void Solver<MaxN, MaxM>::Workspace::release_set_aside() noexcept {
  if (set_aside == 0) return;
  for (Index k = 0; k < n + m; ++k) {
    if (pos(k) == -3) pos(k) = -1;
  }
  set_aside = 0;
}

template <int MaxN, int MaxM>
bool Solver<MaxN, MaxM>::Workspace::farkas_valid() const noexcept {
  return check_farkas(*p, ymul.head(m), zmul.head(n), settings.infinity, settings.kkt_tolerance).valid;
}

// Remove active position l; Givens rotations restore R's triangle (rows l..q−1) and J's columns alike.
template <int MaxN, int MaxM>
void Solver<MaxN, MaxM>::Workspace::drop_active(int l) noexcept {
  release_set_aside();
  pos(act_k(l)) = -1;
  for (int c = l; c < q - 1; ++c) {
    for (int i = 0; i <= c + 1; ++i) R(i, c) = R(i, c + 1);
    act_k(c) = act_k(c + 1);
    act_sigma(c) = act_sigma(c + 1);
    act_eq(c) = act_eq(c + 1);
    u(c) = u(c + 1);
    pos(act_k(c)) = c;
  }
  --q;
  for (int j = l; j < q; ++j) {
    const double a = R(j, j), b = R(j + 1, j);
    if (b == 0.0) continue;
    const double h = detail::norm2(a, b);
    const double c = a / h, s = b / h;
    R(j, j) = h;
    R(j + 1, j) = 0.0;
    for (int col = j + 1; col < q; ++col) {
      const double t1 = R(j, col), t2 = R(j + 1, col);
      R(j, col) = c * t1 + s * t2;
      R(j + 1, col) = -s * t1 + c * t2;
    }
    for (Index i = 0; i < n; ++i) {
      const double t1 = J(i, j), t2 = J(i, j + 1);
      J(i, j) = c * t1 + s * t2;
      J(i, j + 1) = -s * t1 + c * t2;
    }
  }
}

// The optimum of ½xᵀHx + gvᵀx on the face {a_pᵀx = bv_p}: out_x = J₁R⁻ᵀbv − J₂J₂ᵀgv, out_u = R⁻¹(R⁻ᵀbv + J₁ᵀgv).
template <int MaxN, int MaxM>
void Solver<MaxN, MaxM>::Workspace::face_solve(const VecN& gv, const VecN& bv, VecN& out_x, VecN& out_u) noexcept {
  for (Index j = 0; j < n; ++j) wg(j) = J.col(j).head(n).dot(gv.head(n));
  for (int i = 0; i < q; ++i) {
    double s = bv(i);
    for (int k = 0; k < i; ++k) s -= R(k, i) * w1(k);
    w1(i) = s / R(i, i);
  }
  out_x.head(n).setZero();
  for (int j = 0; j < q; ++j) out_x.head(n) += w1(j) * J.col(j).head(n);
  for (Index j = q; j < n; ++j) out_x.head(n) -= wg(j) * J.col(j).head(n);
  for (int i = q - 1; i >= 0; --i) {
    double s = w1(i) + wg(i);
    for (int j = i + 1; j < q; ++j) s -= R(i, j) * out_u(j);
    out_u(i) = s / R(i, i);
  }
}

template <int MaxN, int MaxM>
void Solver<MaxN, MaxM>::Workspace::active_rhs(VecN& bv) const noexcept {
  for (int i = 0; i < q; ++i) bv(i) = rhs(act_k(i), act_sigma(i));
}

// For a dependent pending normal a = N r (r current): is aᵀx ≥ b implied by the active constraints on the face,
// aᵀx = Σ r_i b_i, up to the round-off of that sum?
template <int MaxN, int MaxM>
bool Solver<MaxN, MaxM>::Workspace::implied_satisfied(double b) const noexcept {
  double implied = 0.0, scale = std::abs(b);
  for (int i = 0; i < q; ++i) {
    const double t = r(i) * rhs(act_k(i), act_sigma(i));
    implied += t;
    scale = std::max(scale, std::abs(t));
  }
  return implied >= b - detail::kImpliedTol * (1.0 + scale);
}

// The pending constraint (normal a = N r) leaves without entering: its multiplier u_plus goes to the active
// normals (u += u_plus r), clamped at zero for inequalities.
template <int MaxN, int MaxM>
void Solver<MaxN, MaxM>::Workspace::fold_pending(double u_plus) noexcept {
  if (!(u_plus > 0.0)) return;
  for (int i = 0; i < q; ++i) {
    u(i) += u_plus * r(i);
    if (!act_eq(i)) u(i) = std::max(u(i), 0.0);
  }
}

// Farkas weights: `scale` on the pending constraint (k, σ), −scale·r on the active ones (r = R⁻¹d₁, a = Nr).
template <int MaxN, int MaxM>
void Solver<MaxN, MaxM>::Workspace::build_farkas(Index k, double sigma, double scale) noexcept {
  ymul.head(m).setZero();
  zmul.head(n).setZero();
  const auto put = [&](Index kk, double sg, double w) {
    if (kk < m) {
      ymul(kk) += -sg * w;
    } else {
      zmul(kk - m) += -sg * w;
    }
  };
  put(k, sigma, scale);
  for (int i = 0; i < q; ++i) put(act_k(i), act_sigma(i), -scale * r(i));
  double norm = 0.0;
  for (Index i = 0; i < m; ++i) norm = std::max(norm, std::abs(ymul(i)));
  for (Index i = 0; i < n; ++i) norm = std::max(norm, std::abs(zmul(i)));
  if (norm > 0.0) {
    ymul.head(m) /= norm;
    zmul.head(n) /= norm;
  }
}

template <int MaxN, int MaxM>
void Solver<MaxN, MaxM>::Workspace::compute_cx(const VecN& v) noexcept {
  cx.head(m).setZero();
  for (Index j = 0; j < n; ++j) cx.head(m) += v(j) * p->C.col(j);
}

// Most violated inactive inequality at x: returns its index (−1 when none) and orientation.
template <int MaxN, int MaxM>
auto Solver<MaxN, MaxM>::Workspace::most_violated(double& sigma_out) noexcept -> Index {
  compute_cx(x);
  double scale = 0.0;
  for (Index i = 0; i < m; ++i) scale = std::max(scale, std::abs(cx(i)));
  for (Index j = 0; j < n; ++j) scale = std::max(scale, std::abs(x(j)));
  const double tol = detail::kFeasibilityTol * (1.0 + scale);
  Index best = -1;
  double best_v = 0.0;
  const auto visit = [&](Index k, double v, double lo, double hi, double w) {
    if (pos(k) != -1) return;  // active, or a dependent (consistent) equality
    if (present(lo) && v < lo - tol) {
      const double viol = (lo - v) * w;
      if (viol > best_v) best_v = viol, best = k, sigma_out = 1.0;
    }
    if (present(hi) && v > hi + tol) {
      const double viol = (v - hi) * w;
      if (viol > best_v) best_v = viol, best = k, sigma_out = -1.0;
    }
  };
  for (Index i = 0; i < m; ++i) visit(i, cx(i), p->lo(i), p->hi(i), inv_norm(i));
  for (Index j = 0; j < n; ++j) visit(m + j, x(j), p->xlo(j), p->xhi(j), 1.0);
  return best;
}

// J = L⁻ᵀ: solve L X = I column by column (X lower triangular), J = Xᵀ.
template <int MaxN, int MaxM>
void Solver<MaxN, MaxM>::Workspace::init_j() noexcept {
  J.topLeftCorner(n, n).setZero();
  for (Index c = 0; c < n; ++c) {
    // Row c of J = column c of L⁻¹ ... stored directly as J(c, i) = X(i, c).
    for (Index i = c; i < n; ++i) {
      double s = (i == c) ? 1.0 : 0.0;
      for (Index k = c; k < i; ++k) s -= L(i, k) * J(c, k);
      J(c, i) = s / L(i, i);
    }
  }
}

// Cholesky of H + shift·I into L; false when a pivot is ≤ kPivotTol·max diagonal.
template <int MaxN, int MaxM>
bool Solver<MaxN, MaxM>::Workspace::cholesky(double shift) noexcept {
  double max_diag = 0.0;
  for (Index i = 0; i < n; ++i) max_diag = std::max(max_diag, p->H(i, i) + shift);
  if (!(max_diag > 0.0)) return false;
  const double threshold = detail::kPivotTol * max_diag;
  for (Index j = 0; j < n; ++j) {
    double s = p->H(j, j) + shift;
    for (Index k = 0; k < j; ++k) s -= L(j, k) * L(j, k);
    if (!(s > threshold)) return false;
    const double ljj = std::sqrt(s);
    L(j, j) = ljj;
    for (Index i = j + 1; i < n; ++i) {
      double t = p->H(i, j);
      for (Index k = 0; k < j; ++k) t -= L(i, k) * L(j, k);
      L(i, j) = t / ljj;
    }
  }
  return true;
}

// The iteration limit struck while the start face was being assembled: x, u become the optimum of the face
// built so far (finite, like every published iterate).
template <int MaxN, int MaxM>
auto Solver<MaxN, MaxM>::Workspace::stop_in_setup() noexcept -> CoreStatus {
  active_rhs(nvec);
  face_solve(geff, nvec, x, u);
  return CoreStatus::kMaxIterations;
}

// The dual active-set core on the factor in L (H or H + ρI) with linear term geff. warm_src: constraints to
// start from (nullptr/0: cold). On kInfeasible, ymul/zmul hold the Farkas certificate.
template <int MaxN, int MaxM>
auto Solver<MaxN, MaxM>::Workspace::core(const ActiveConstraint* warm_src, int warm_n) noexcept -> CoreStatus {
  init_j();
  clear_active_set();
  if (const auto stop = add_equalities()) return *stop;
  if (const auto stop = add_warm_start(warm_src, warm_n)) return *stop;
  if (const auto stop = make_dual_feasible()) return *stop;
  return dual_iterations();
}

template <int MaxN, int MaxM>
void Solver<MaxN, MaxM>::Workspace::clear_active_set() noexcept {
  q = 0;
  set_aside = 0;
  for (Index k = 0; k < n + m; ++k) pos(k) = -1;
}

// Start face, part 1: every equality (never dropped later). A dependent one (a = Nr ⇒ aᵀx = rᵀb on the face) must
// agree with the earlier ones; one that does not is a contradiction when its Farkas certificate verifies.
template <int MaxN, int MaxM>
auto Solver<MaxN, MaxM>::Workspace::add_equalities() noexcept -> std::optional<CoreStatus> {
  for (Index k = 0; k < n + m; ++k) {
    if (!is_equality(k)) continue;
    compute_d(k, 1.0);
    if (dependent) {
      compute_r();
      if (const double mismatch = equality_mismatch(k); mismatch != 0.0) {
        build_farkas(k, 1.0, mismatch > 0 ? 1.0 : -1.0);
        if (farkas_valid()) return CoreStatus::kInfeasible;
      }
      pos(k) = -2;  // dependent and consistent: satisfied on the face, never a candidate
      continue;
    }
    if (iterations >= iteration_limit) return stop_in_setup();
    add_active(k, 1.0, true);
    ++iterations;
  }
  return std::nullopt;
}

// For a dependent equality k (r = R⁻¹d₁ current): lo_k − Σ r_i b_i when it exceeds 1e-9·(1 + max(|lo_k|,
// |r_i b_i|)), else 0.
template <int MaxN, int MaxM>
double Solver<MaxN, MaxM>::Workspace::equality_mismatch(Index k) const noexcept {
  double implied = 0.0, scale = std::abs(lo_of(k));
  for (int i = 0; i < q; ++i) {
    const double b = rhs(act_k(i), act_sigma(i));
    implied += r(i) * b;
    scale = std::max(scale, std::abs(r(i) * b));
  }
  const double mismatch = lo_of(k) - implied;
  return std::abs(mismatch) > 1e-9 * (1.0 + scale) ? mismatch : 0.0;
}

// Start face, part 2: the warm-start constraints, added like equalities (dependent ones are skipped).
template <int MaxN, int MaxM>
auto Solver<MaxN, MaxM>::Workspace::add_warm_start(const ActiveConstraint* warm_src, int warm_n) noexcept
    -> std::optional<CoreStatus> {
  for (int w = 0; w < warm_n; ++w) {
    const ActiveConstraint& ac = warm_src[w];
    const Index k = ac.index;
    if (k < 0 || k >= n + m || pos(k) != -1 || is_equality(k)) continue;
    double sigma = 0.0;
    if (ac.side == Side::kLower && present(lo_of(k))) sigma = 1.0;
    if (ac.side == Side::kUpper && present(hi_of(k))) sigma = -1.0;
    if (sigma == 0.0 || q >= n) continue;
    compute_d(k, sigma);
    if (dependent) continue;
    if (iterations >= iteration_limit) return stop_in_setup();
    add_active(k, sigma, false);
    ++iterations;
  }
  return std::nullopt;
}

// Start face, part 3: x, u on the face optimum; drop inequalities with negative multipliers until dual feasible
// (the S-pair the dual method starts from).
template <int MaxN, int MaxM>
auto Solver<MaxN, MaxM>::Workspace::make_dual_feasible() noexcept -> std::optional<CoreStatus> {
  for (;;) {
    active_rhs(nvec);
    face_solve(geff, nvec, x, u);
    const int worst = most_negative_multiplier();
    if (worst < 0) break;
    if (iterations >= iteration_limit) return CoreStatus::kMaxIterations;  // x, u: the current face's optimum
    drop_active(worst);
    ++iterations;
  }
  for (int i = 0; i < q; ++i) {
    if (!act_eq(i)) u(i) = std::max(u(i), 0.0);
  }
  return std::nullopt;
}

// The active inequality whose multiplier is the most negative below −1e-14·(1 + max |u_i|); −1 when none.
template <int MaxN, int MaxM>
int Solver<MaxN, MaxM>::Workspace::most_negative_multiplier() const noexcept {
  int worst = -1;
  double umax = 0.0;
  for (int i = 0; i < q; ++i) umax = std::max(umax, std::abs(u(i)));
  double worst_u = -1e-14 * (1.0 + umax);
  for (int i = 0; i < q; ++i) {
    if (!act_eq(i) && u(i) < worst_u) worst_u = u(i), worst = i;
  }
  return worst;
}

// Goldfarb–Idnani iterations: the most violated constraint enters until none is left.
template <int MaxN, int MaxM>
auto Solver<MaxN, MaxM>::Workspace::dual_iterations() noexcept -> CoreStatus {
  for (;;) {
    double sigma = 1.0;
    const Index k = most_violated(sigma);
    if (k < 0) return CoreStatus::kOptimal;
    if (const auto stop = enter(k, sigma)) return *stop;
  }
}

// Steps towards the violated constraint (k, σ): partial steps (t₁) drop the blocking active constraint, the full
// step (t₂) adds k. A dependent k leaves without entering (degenerate vertex), or proves infeasibility.
template <int MaxN, int MaxM>
auto Solver<MaxN, MaxM>::Workspace::enter(Index k, double sigma) noexcept -> std::optional<CoreStatus> {
  const double b = rhs(k, sigma);
  double u_plus = 0.0;  // the multiplier moved onto k so far
  for (;;) {
    if (iterations >= iteration_limit) return CoreStatus::kMaxIterations;
    ++iterations;
    compute_d(k, sigma);
    compute_r();
    if (dependent && implied_satisfied(b)) {
      // a = N r, so on the face aᵀx = Σ r_i b_i exactly: the violation measured at x is round-off in x at a
      // degenerate vertex (more active constraints than the face can carry), not a constraint to add. Any
      // multiplier already moved onto a (u_plus, from partial steps that left x unchanged) is handed back to
      // the active normals through a = N r, which keeps Hx + g = N u.
      set_aside_pending(k, u_plus);
      return std::nullopt;
    }
    int l = -1;
    const double t1 = partial_step(l);
    const double t2 = dependent ? kInf : full_step(k, sigma, b);
    if (t1 == kInf && t2 == kInf) {
      build_farkas(k, sigma, 1.0);
      if (farkas_valid()) return CoreStatus::kInfeasible;
      // a ∈ span N and aᵀx = b holds on the face up to round-off: a degenerate vertex, not a contradiction.
      // Set k aside until the active set loses a constraint.
      set_aside_pending(k, u_plus);
      return std::nullopt;
    }
    const double t = std::min(t1, t2);
    if (t2 < kInf) x.head(n) += t * zstep.head(n);
    for (int i = 0; i < q; ++i) u(i) -= t * r(i);
    u_plus += t;
    if (t2 <= t1) {
      add_active(k, sigma, false);
      u(q - 1) = u_plus;
      return std::nullopt;
    }
    u(l) = 0.0;
    drop_active(l);
  }
}

// Partial step t₁ = min u_i / r_i over the active inequalities with r_i > 0, attained at l; +inf when none.
template <int MaxN, int MaxM>
double Solver<MaxN, MaxM>::Workspace::partial_step(int& l) const noexcept {
  double t1 = kInf;
  for (int i = 0; i < q; ++i) {
    if (!act_eq(i) && r(i) > 0.0) {
      const double ratio = u(i) / r(i);
      if (ratio < t1) t1 = ratio, l = i;
    }
  }
  return t1;
}

// Full step t₂ = (b − aᵀx)/aᵀz ≥ 0 along the primal step z (into zstep; aᵀz = ‖d₂‖²) for an independent a.
template <int MaxN, int MaxM>
double Solver<MaxN, MaxM>::Workspace::full_step(Index k, double sigma, double b) noexcept {
  compute_z();
  const double slack = normal_dot(k, sigma, x) - b;
  return std::max(0.0, -slack / d2_norm2);
}

// The pending constraint k is set aside (pos = −3) until the active set next shrinks; its multiplier u_plus goes
// back to the active normals.
template <int MaxN, int MaxM>
void Solver<MaxN, MaxM>::Workspace::set_aside_pending(Index k, double u_plus) noexcept {
  fold_pending(u_plus);
  pos(k) = -3;
  ++set_aside;
}

// One step of iterative refinement on the active face (true H factored in L): (x, u) += face_solve(rs, −rp).
template <int MaxN, int MaxM>
void Solver<MaxN, MaxM>::Workspace::refine() noexcept {
  // rs = Hx + g − Σ u_i a_i ; rp_i = a_iᵀx − b_i.
  for (Index i = 0; i < n; ++i) hx(i) = p->H.row(i).dot(x.head(n)) + p->g(i);
  for (int i = 0; i < q; ++i) {
    const Index k = act_k(i);
    const double w = act_sigma(i) * u(i);
    if (k < m) {
      for (Index j = 0; j < n; ++j) hx(j) -= w * p->C(k, j);
    } else {
      hx(k - m) -= w;
    }
    nvec(i) = rhs(k, act_sigma(i)) - normal_dot(k, act_sigma(i), x);
  }
  face_solve(hx, nvec, dxs, dus);
  x.head(n) += dxs.head(n);
  for (int i = 0; i < q; ++i) u(i) += dus(i);
}

// Strictly convex H (factor in L): core() from geff = g, refinement, and a cold retry of an uncertified warm answer.
template <int MaxN, int MaxM>
void Solver<MaxN, MaxM>::Workspace::solve_strict(const ActiveConstraint* warm_src, int warm_n) noexcept {
  geff.head(n) = p->g;
  const CoreStatus cs = core(warm_src, warm_n);
  if (cs == CoreStatus::kInfeasible) return finish_infeasible();
  if (cs == CoreStatus::kMaxIterations) return finish_max_iterations();
  KktResiduals kkt = refined_certificate();
  if (kkt.max() > settings.kkt_tolerance && warm_n > 0) {
    // A warm start reaches the optimal face by another sequence of rotations than a cold one; on a badly
    // conditioned face the two factorisations differ by more than the tolerance. The answer must not be worse
    // than a cold start's, so an uncertified warm answer is retried cold and the better certificate kept.
    save(alt_snap);
    const CoreStatus cold = core(nullptr, 0);
    if (cold == CoreStatus::kInfeasible) return finish_infeasible();  // its Farkas certificate was verified
    KktResiduals k_cold{kInf, kInf, kInf, kInf};
    if (cold == CoreStatus::kOptimal) k_cold = refined_certificate();
    if (k_cold.max() < kkt.max()) {
      kkt = k_cold;
    } else {
      restore(alt_snap);
    }
  }
  finish_solved(&kkt);
}

// Certificate of the core's answer after up to two steps of iterative refinement (each kept only if it helps).
template <int MaxN, int MaxM>
KktResiduals Solver<MaxN, MaxM>::Workspace::refined_certificate() noexcept {
  map_multipliers(u, ymul, zmul);
  KktResiduals kkt = certify(x, ymul, zmul);
  for (int pass = 0; pass < 2 && kkt.max() > 0.01 * settings.kkt_tolerance; ++pass) {
    save(best_snap);
    refine();
    map_multipliers(u, ymul, zmul);
    const KktResiduals k2 = certify(x, ymul, zmul);
    if (!(k2.max() < kkt.max())) {
      restore(best_snap);
      break;
    }
    kkt = k2;
  }
  return kkt;
}

}  // namespace steepwalk::qp
