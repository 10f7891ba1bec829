// Internal: the row/bound terms and the scaling of the KKT residuals defined in certificate.hpp, shared by
// kkt_residuals() (certificate.cpp, any size) and kkt_residuals_fixed() (fastpath.hpp, the GRF sizes), so that the
// two certificates are one definition.
#pragma once

#include <steepwalk/qp/certificate.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace steepwalk::qp::detail {

/// Accumulates, over rows (value C_k x, lo_k, hi_k, y_k, scale) and bounds (x_j, xlo_j, xhi_j, z_j, scale), the
/// largest primal violation and the largest complementarity product, each divided by its own row's scale, and the
/// largest wrong-sign multiplier (+inf complementarity when a multiplier pushes against an absent bound).
struct BoundTerms {
  double infinity;
  double viol = 0.0;
  double wrong = 0.0;
  double comp = 0.0;

  [[nodiscard]] bool present(double b) const noexcept { return std::abs(b) < infinity; }

  void visit(double v, double lo, double hi, double mult, double scale) noexcept {
    if (present(lo)) viol = std::max(viol, (lo - v) / scale);
    if (present(hi)) viol = std::max(viol, (v - hi) / scale);
    if (mult > 0.0) {
      if (present(hi)) {
        comp = std::max(comp, mult * std::abs(hi - v) / scale);
      } else {
        wrong = std::max(wrong, mult);
        comp = std::numeric_limits<double>::infinity();
      }
    } else if (mult < 0.0) {
      if (present(lo)) {
        comp = std::max(comp, -mult * std::abs(v - lo) / scale);
      } else {
        wrong = std::max(wrong, -mult);
        comp = std::numeric_limits<double>::infinity();
      }
    }
  }
};

/// The primal scale of one row (certificate.hpp): 1 + max(‖x‖∞, (|C||x|)_k).
[[nodiscard]] inline double row_scale(double x_norm, double cx_abs) noexcept { return 1.0 + std::max(x_norm, cx_abs); }

/// The primal scale of a bound xlo_j ≤ x_j ≤ xhi_j: 1 + |x_j|. A bound has no entries that a nearby problem could
/// perturb, so ‖x‖∞ is no scale for it: huge cancelling components elsewhere (x₄ = −x₅ = 5e14 in a fuzz input) had
/// excused x₂ = 0 against its bound x₂ ≥ 8e-4 in a certified "solved" answer of an infeasible problem.
[[nodiscard]] inline double bound_scale(double xj) noexcept { return 1.0 + std::abs(xj); }

/// The four scaled residuals of certificate.hpp from the raw terms: stat = ‖Hx + g + Cᵀy + z‖∞, stat_scale =
/// max(‖Hx‖, ‖g‖, ‖Cᵀy‖, ‖z‖), yz_norm = ‖(y, z)‖∞ (the primal terms come already divided by their row's scale).
/// NaN becomes +inf.
[[nodiscard]] inline KktResiduals scaled_residuals(double stat, double stat_scale, const BoundTerms& b,
                                                   double yz_norm) noexcept {
  const auto finite_or_inf = [](double v) { return std::isnan(v) ? std::numeric_limits<double>::infinity() : v; };
  KktResiduals r;
  r.stationarity = finite_or_inf(stat / (1.0 + stat_scale));
  r.primal = finite_or_inf(b.viol);
  r.dual_sign = finite_or_inf(b.wrong / (1.0 + yz_norm));
  r.complementarity = finite_or_inf(b.comp / (1.0 + yz_norm));
  return r;
}

}  // namespace steepwalk::qp::detail
