// Internal, included by workspace.cpp only (the general path's translation unit).
//
// The boundary of the general solver (workspace.hpp), what comes in and what goes out:
//   * validate(): input validation, SW-QP-009: sizes, finite entries within max_magnitude, bounds and the symmetry
//     of H. The first offending value found is named in Result::message; solve() then publishes finite zeros with
//     status invalid-input.
//   * scale_rows(): the row scale 1/‖C_k‖₂ of the most-violated choice, SW-QP-011.
//   * scrub_non_finite(): the cleaning of published vectors, SW-QP-102.
// This file reads the problem only; it writes Result::message, the row scale inv_norm and the vectors it is given.
#pragma once

#include "workspace.hpp"

#include <cmath>

namespace steepwalk::qp {

// Writes the message and returns false on the first offending value.
template <int MaxN, int MaxM>
bool Solver<MaxN, MaxM>::Workspace::validate(const ProblemView& pv) noexcept {
  double hmax = 0.0;
  return valid_sizes(pv) && valid_entries(pv, hmax) && valid_bounds(pv) && valid_symmetry(pv, hmax);
}

// n ≥ 1 within the capacity, m within it, and every array sized for (n, m).
template <int MaxN, int MaxM>
bool Solver<MaxN, MaxM>::Workspace::valid_sizes(const ProblemView& pv) noexcept {
  auto& msg = result.message;
  const Index nn = pv.n(), mm = pv.m();
  if (nn == 0) return detail::write_message(msg, "invalid-input: n = 0 (no variables)"), false;
  if (nn > max_n) return detail::write_message(msg, "invalid-input: n = %td > max_n = %d", nn, max_n), false;
  if (mm > max_m) return detail::write_message(msg, "invalid-input: m = %td > max_m = %d", mm, max_m), false;
  if (pv.H.rows() != nn || pv.H.cols() != nn) {
    return detail::write_message(msg, "invalid-input: H is %tdx%td but n = %td", pv.H.rows(), pv.H.cols(), nn), false;
  }
  if (mm > 0 && pv.C.cols() != nn) {
    return detail::write_message(msg, "invalid-input: C has %td columns but n = %td", pv.C.cols(), nn), false;
  }
  if (pv.lo.size() != mm)
    return detail::write_message(msg, "invalid-input: lo has %td entries but m = %td", pv.lo.size(), mm), false;
  if (pv.hi.size() != mm)
    return detail::write_message(msg, "invalid-input: hi has %td entries but m = %td", pv.hi.size(), mm), false;
  if (pv.xlo.size() != nn) {
    return detail::write_message(msg, "invalid-input: xlo has %td entries but n = %td", pv.xlo.size(), nn), false;
  }
  if (pv.xhi.size() != nn) {
    return detail::write_message(msg, "invalid-input: xhi has %td entries but n = %td", pv.xhi.size(), nn), false;
  }
  return true;
}

// Every entry of H, g and C finite and within max_magnitude; hmax = max |H_ij| (for the symmetry test).
template <int MaxN, int MaxM>
bool Solver<MaxN, MaxM>::Workspace::valid_entries(const ProblemView& pv, double& hmax) noexcept {
  const double big = settings.max_magnitude;
  // Fast scan first (|v| ≤ big is false for NaN and ±inf); the slow scan only runs to name the culprit.
  // One vectorised pass per matrix: the NaN-propagating max of |v| is ≤ big only when every entry is finite and
  // within max_magnitude.
  hmax = pv.H.cwiseAbs().template maxCoeff<Eigen::PropagateNaN>();
  const bool ok = hmax <= big && pv.g.cwiseAbs().template maxCoeff<Eigen::PropagateNaN>() <= big &&
                  (pv.C.size() == 0 || pv.C.cwiseAbs().template maxCoeff<Eigen::PropagateNaN>() <= big);
  if (ok) return true;
  const Index nn = pv.n(), mm = pv.m();
  for (Index j = 0; j < nn; ++j) {
    for (Index i = 0; i < nn; ++i) {
      if (!entry_ok(pv.H(i, j), "H", i, j, true)) return false;
    }
  }
  for (Index i = 0; i < nn; ++i)
    if (!entry_ok(pv.g(i), "g", i, 0, false)) return false;
  for (Index j = 0; j < pv.C.cols(); ++j) {
    for (Index i = 0; i < mm; ++i) {
      if (!entry_ok(pv.C(i, j), "C", i, j, true)) return false;
    }
  }
  return true;
}

// One entry of H, g or C (matrix: named name(i,j), else name[i]); false with the message when it is bad.
template <int MaxN, int MaxM>
bool Solver<MaxN, MaxM>::Workspace::entry_ok(double v, const char* name, Index i, Index j, bool matrix) noexcept {
  const double big = settings.max_magnitude;
  if (std::isfinite(v) && std::abs(v) <= big) return true;
  auto& msg = result.message;
  if (!std::isfinite(v)) {
    if (matrix) {
      detail::write_message(msg, "invalid-input: %s(%td,%td) = %g is not finite", name, i, j, v);
    } else {
      detail::write_message(msg, "invalid-input: %s[%td] = %g is not finite", name, i, v);
    }
  } else if (matrix) {
    detail::write_message(msg, "invalid-input: %s(%td,%td) = %g exceeds max_magnitude = %g", name, i, j, v, big);
  } else {
    detail::write_message(msg, "invalid-input: %s[%td] = %g exceeds max_magnitude = %g", name, i, v, big);
  }
  return false;
}

// Bounds: no NaN, finite ones within max_magnitude, lo ≤ hi where both are present.
template <int MaxN, int MaxM>
bool Solver<MaxN, MaxM>::Workspace::valid_bounds(const ProblemView& pv) noexcept {
  auto& msg = result.message;
  for (Index i = 0; i < pv.m(); ++i) {
    if (!bound_ok(pv.lo(i), "lo", i) || !bound_ok(pv.hi(i), "hi", i)) return false;
    const double lo = pv.lo(i), hi = pv.hi(i);
    if (present(lo) && present(hi) && lo > hi) {
      return detail::write_message(msg, "invalid-input: lo[%td] = %g > hi[%td] = %g", i, lo, i, hi), false;
    }
  }
  for (Index j = 0; j < pv.n(); ++j) {
    if (!bound_ok(pv.xlo(j), "xlo", j) || !bound_ok(pv.xhi(j), "xhi", j)) return false;
    const double lo = pv.xlo(j), hi = pv.xhi(j);
    if (present(lo) && present(hi) && lo > hi) {
      return detail::write_message(msg, "invalid-input: xlo[%td] = %g > xhi[%td] = %g", j, lo, j, hi), false;
    }
  }
  return true;
}

template <int MaxN, int MaxM>
bool Solver<MaxN, MaxM>::Workspace::bound_ok(double v, const char* name, Index i) noexcept {
  auto& msg = result.message;
  if (std::isnan(v)) return detail::write_message(msg, "invalid-input: %s[%td] = nan", name, i), false;
  if (std::abs(v) < settings.infinity && std::abs(v) > settings.max_magnitude) {
    return detail::write_message(msg, "invalid-input: %s[%td] = %g exceeds max_magnitude = %g", name, i, v,
                                 settings.max_magnitude),
           false;
  }
  return true;
}

// |H_ij − H_ji| ≤ symmetry_tolerance·(1 + max |H_ij|).
template <int MaxN, int MaxM>
bool Solver<MaxN, MaxM>::Workspace::valid_symmetry(const ProblemView& pv, double hmax) noexcept {
  const Index nn = pv.n();
  const double sym_tol = settings.symmetry_tolerance * (1.0 + hmax);
  if ((pv.H - pv.H.transpose()).cwiseAbs().maxCoeff() <= sym_tol) return true;
  for (Index j = 0; j < nn; ++j) {
    for (Index i = j + 1; i < nn; ++i) {
      if (std::abs(pv.H(i, j) - pv.H(j, i)) > sym_tol) {
        return detail::write_message(result.message,
                                     "invalid-input: H is not symmetric: H(%td,%td) = %g but H(%td,%td) = %g", i, j,
                                     pv.H(i, j), j, i, pv.H(j, i)),
               false;
      }
    }
  }
  return true;
}

// The row scale 1/‖C_k‖₂ of the most-violated choice (1 for a zero row): invariance under row scaling, SW-QP-011.
template <int MaxN, int MaxM>
void Solver<MaxN, MaxM>::Workspace::scale_rows() noexcept {
  for (Index i = 0; i < m; ++i) {
    double s = 0.0;
    for (Index j = 0; j < n; ++j) s += p->C(i, j) * p->C(i, j);
    inv_norm(i) = s > 0.0 ? 1.0 / std::sqrt(s) : 1.0;
  }
}

// No status ever carries a non-finite vector (SW-QP-102; a guard: the iterates stay finite for valid input, but an
// overflow in a huge, badly scaled problem must not reach the caller as NaN). Such entries become 0; true when
// there were any.
template <int MaxN, int MaxM>
bool Solver<MaxN, MaxM>::Workspace::scrub_non_finite(Vector& xo, RowVector& yo, Vector& zo) noexcept {
  if (xo.allFinite() && yo.allFinite() && zo.allFinite()) return false;
  xo = xo.unaryExpr([](double v) { return std::isfinite(v) ? v : 0.0; });
  yo = yo.unaryExpr([](double v) { return std::isfinite(v) ? v : 0.0; });
  zo = zo.unaryExpr([](double v) { return std::isfinite(v) ? v : 0.0; });
  return true;
}

}  // namespace steepwalk::qp
