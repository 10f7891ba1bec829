// Optimality and infeasibility certificates, computed from the problem data and a candidate answer only —
// never from a solver's internal state — so that they can judge any solver (jrl-qp's kkt test is the model).
#pragma once

#include <steepwalk/qp/problem.hpp>

namespace steepwalk::qp {

/// Multiplier sign convention (used by the solver and by these checks): the Lagrangian is
///     L(x, y, z) = ½ xᵀHx + gᵀx + yᵀ C x + zᵀ x   (plus constants),
/// stationarity is H x + g + Cᵀ y + z = 0, and y_i > 0 means row i is held at its upper bound hi_i, y_i < 0 at its
/// lower bound lo_i (likewise z_j for xhi_j / xlo_j). Equality rows take either sign.
///
/// Scaled KKT residuals, each dimensionless (∞-norms throughout; ‖Cx‖ means ‖C x‖∞):
///   stationarity    = ‖Hx + g + Cᵀy + z‖ / (1 + max(‖Hx‖, ‖g‖, ‖Cᵀy‖, ‖z‖))
///   primal          = max over rows k of the violation of lo_k ≤ C_k x ≤ hi_k / P_k, and over bounds of the
///                     violation of xlo_j ≤ x_j ≤ xhi_j / P, with the row's own primal scale
///                     P_k = 1 + max(‖x‖, (|C||x|)_k), and P_j = 1 + |x_j| for the bound of x_j
///   dual_sign       = largest multiplier of the wrong sign (y_i > 0 with no upper bound, y_i < 0 with no lower
///                     bound, same for z) / (1 + ‖(y, z)‖)
///   complementarity = max over rows k of (y_k⁺ |hi_k − C_k x| + y_k⁻ |C_k x − lo_k|) / ((1 + ‖(y,z)‖) P_k), the
///                     same for z with P_j
/// Each row has its own scale so that one row with huge entries (or a free row, which constrains nothing) cannot
/// loosen the tolerance of the others: a fuzz input was "solved" with rows violated by 0.47 next to a free row
/// 1e11·x6, and the pair x1 ≥ 1, x1 ≤ 0 next to a row 1e11·x0 ≤ 1e11 was "solved" at x1 = 1; with one scale
/// 1 + ‖x‖ for the bounds, components x₄ = −x₅ = 5e14 had excused the violated bound x₂ ≥ 8e-4.
/// A product with an infinite bound counts as 0 when its multiplier is 0 and as +inf otherwise (caught by dual_sign).
struct KktResiduals {
  double stationarity = 0.0;
  double primal = 0.0;
  double dual_sign = 0.0;
  double complementarity = 0.0;
  /// The largest of the four: the single figure `kkt` that the tools print.
  [[nodiscard]] double max() const noexcept;
};

/// Residuals of (x, y, z) for problem p. x and z have n entries, y has m. Bounds of magnitude ≥ infinity are absent.
/// Returns +inf residuals (never NaN) when an input is non-finite or has the wrong size.
[[nodiscard]] KktResiduals kkt_residuals(const ProblemView& p, const Eigen::Ref<const Eigen::VectorXd>& x,
                                         const Eigen::Ref<const Eigen::VectorXd>& y,
                                         const Eigen::Ref<const Eigen::VectorXd>& z, double infinity = 1e20) noexcept;

/// Check of a Farkas certificate of primal infeasibility: multipliers (y, z), not all zero, with
///     Cᵀy + z = 0   and   Σ_i (y_i⁺ hi_i − y_i⁻ lo_i) + Σ_j (z_j⁺ xhi_j − z_j⁻ xlo_j) < 0,
/// where a multiplier that would multiply an absent bound must be zero. For any feasible x, yᵀCx + zᵀx = 0 would be
/// bounded above by that negative sum: a contradiction, so no feasible x exists.
struct FarkasCheck {
  double residual = 0.0;  ///< max over columns j of |(Cᵀy + z)_j| / (‖(y,z)‖∞ + (|Cᵀ||y| + |z|)_j), dimensionless
  double gap = 0.0;       ///< the bound sum divided by ‖(y,z)‖∞ + Σ |multiplier · its bound|; must be < 0
  double wrong_sign = 0.0;  ///< largest multiplier (relative to ‖(y,z)‖∞) that multiplies an absent bound
  bool valid = false;       ///< residual ≤ tol, wrong_sign ≤ tol and gap < −tol
};
[[nodiscard]] FarkasCheck check_farkas(const ProblemView& p, const Eigen::Ref<const Eigen::VectorXd>& y,
                                       const Eigen::Ref<const Eigen::VectorXd>& z, double infinity = 1e20,
                                       double tol = 1e-9) noexcept;

/// Check of an unboundedness certificate: a direction d (n entries) with H d = 0, gᵀd < 0 and d in the recession
/// cone of the constraints (C_i d ≤ 0 when hi_i is finite, ≥ 0 when lo_i is finite; same for the bounds).
/// Curvature and recession are measured row by row against the terms of that row, so that one huge entry of H or
/// C cannot excuse the other rows.
struct RayCheck {
  double curvature = 0.0;  ///< max over rows i of |(H d)_i| / (‖d‖∞ + (|H| |d|)_i)
  double descent = 0.0;    ///< gᵀd / (‖d‖∞ (1 + ‖g‖∞)); must be < 0
  double recession = 0.0;  ///< max over bounded rows k of the violation of the recession cone / (‖d‖∞ + (|C| |d|)_k),
                           ///< the same for the variable bounds with (|d|)_j
  bool valid = false;
};
[[nodiscard]] RayCheck check_unbounded_ray(const ProblemView& p, const Eigen::Ref<const Eigen::VectorXd>& d,
                                           double infinity = 1e20, double tol = 1e-9) noexcept;

}  // namespace steepwalk::qp
