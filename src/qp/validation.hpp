// Internal, included by workspace.cpp only (the general path's translation unit).
//
// Input validation of the general solver (workspace.hpp), SW-QP-009: sizes, finite entries within max_magnitude,
// bounds and the symmetry of H. The first offending value found is named in Result::message; solve() then
// publishes finite zeros with status invalid-input. This file reads the problem only and writes nothing but the
// message.
#pragma once

#include "workspace.hpp"

#include <cmath>

namespace steepwalk::qp {

template <int MaxN, int MaxM>
bool Solver<MaxN, MaxM>::Workspace::validate(const ProblemView& pv) noexcept {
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
  const double big = settings.max_magnitude;
  const auto entry_ok = [&](double v, const char* name, Index i, Index j, bool matrix) {
    if (std::isfinite(v) && std::abs(v) <= big) return true;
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
  };
  // Fast scan first (|v| ≤ big is false for NaN and ±inf); the slow scan only runs to name the culprit.
  // One vectorised pass per matrix: the NaN-propagating max of |v| is ≤ big only when every entry is finite and
  // within max_magnitude.
  const double hmax = pv.H.cwiseAbs().template maxCoeff<Eigen::PropagateNaN>();
  const bool ok = hmax <= big && pv.g.cwiseAbs().template maxCoeff<Eigen::PropagateNaN>() <= big &&
                  (pv.C.size() == 0 || pv.C.cwiseAbs().template maxCoeff<Eigen::PropagateNaN>() <= big);
  if (!ok) {
    for (Index j = 0; j < nn; ++j)
      for (Index i = 0; i < nn; ++i)
        if (!entry_ok(pv.H(i, j), "H", i, j, true)) return false;
    for (Index i = 0; i < nn; ++i)
      if (!entry_ok(pv.g(i), "g", i, 0, false)) return false;
    for (Index j = 0; j < pv.C.cols(); ++j)
      for (Index i = 0; i < mm; ++i)
        if (!entry_ok(pv.C(i, j), "C", i, j, true)) return false;
  }
  const auto bound_ok = [&](double v, const char* name, Index i) {
    if (std::isnan(v)) return detail::write_message(msg, "invalid-input: %s[%td] = nan", name, i), false;
    if (std::abs(v) < settings.infinity && std::abs(v) > big) {
      return detail::write_message(msg, "invalid-input: %s[%td] = %g exceeds max_magnitude = %g", name, i, v, big),
             false;
    }
    return true;
  };
  for (Index i = 0; i < mm; ++i) {
    if (!bound_ok(pv.lo(i), "lo", i) || !bound_ok(pv.hi(i), "hi", i)) return false;
    const double lo = pv.lo(i), hi = pv.hi(i);
    if (present(lo) && present(hi) && lo > hi) {
      return detail::write_message(msg, "invalid-input: lo[%td] = %g > hi[%td] = %g", i, lo, i, hi), false;
    }
  }
  for (Index j = 0; j < nn; ++j) {
    if (!bound_ok(pv.xlo(j), "xlo", j) || !bound_ok(pv.xhi(j), "xhi", j)) return false;
    const double lo = pv.xlo(j), hi = pv.xhi(j);
    if (present(lo) && present(hi) && lo > hi) {
      return detail::write_message(msg, "invalid-input: xlo[%td] = %g > xhi[%td] = %g", j, lo, j, hi), false;
    }
  }
  const double sym_tol = settings.symmetry_tolerance * (1.0 + hmax);
  if ((pv.H - pv.H.transpose()).cwiseAbs().maxCoeff() <= sym_tol) return true;
  for (Index j = 0; j < nn; ++j)
    for (Index i = j + 1; i < nn; ++i) {
      if (std::abs(pv.H(i, j) - pv.H(j, i)) > sym_tol) {
        return detail::write_message(msg, "invalid-input: H is not symmetric: H(%td,%td) = %g but H(%td,%td) = %g", i,
                                     j, pv.H(i, j), j, i, pv.H(j, i)),
               false;
      }
    }
  return true;
}

}  // namespace steepwalk::qp
