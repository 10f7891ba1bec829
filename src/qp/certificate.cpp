// Optimality and infeasibility certificates (certificate.hpp). Everything here is computed from the problem data
// and the candidate answer alone, with plain loops: solve() calls these on its real-time path, so they must not
// allocate (no Eigen temporaries) and must not throw. Any non-finite input or wrong size gives +inf residuals.
#include <steepwalk/qp/certificate.hpp>

#include "kkt_terms.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace steepwalk::qp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

using Index = Eigen::Index;

bool all_finite(const Eigen::Ref<const Eigen::MatrixXd>& a) noexcept {
  for (Index j = 0; j < a.cols(); ++j) {
    for (Index i = 0; i < a.rows(); ++i) {
      if (!std::isfinite(a(i, j))) return false;
    }
  }
  return true;
}

bool all_finite(const Eigen::Ref<const Eigen::VectorXd>& v) noexcept {
  for (Index i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v(i))) return false;
  }
  return true;
}

bool no_nan(const Eigen::Ref<const Eigen::VectorXd>& v) noexcept {
  for (Index i = 0; i < v.size(); ++i) {
    if (std::isnan(v(i))) return false;
  }
  return true;
}

// Problem shapes agree with n = g.size(), m = C.rows(); an m = 0 problem may carry a 0×0 C.
bool shapes_ok(const ProblemView& p) noexcept {
  const Index n = p.n();
  const Index m = p.m();
  if (p.H.rows() != n || p.H.cols() != n) return false;
  if (m > 0 && p.C.cols() != n) return false;
  return p.lo.size() == m && p.hi.size() == m && p.xlo.size() == n && p.xhi.size() == n;
}

bool data_ok(const ProblemView& p) noexcept {
  return shapes_ok(p) && all_finite(p.H) && all_finite(p.g) && all_finite(p.C) && no_nan(p.lo) && no_nan(p.hi) &&
         no_nan(p.xlo) && no_nan(p.xhi);
}

double finite_or_inf(double v) noexcept { return std::isnan(v) ? kInf : v; }

// (A v)_i for every row i (and (|A| |v|)_i when kAbs), handed to sink(i, value[, abs_value]). Rows go in blocks of
// kBlock so that the inner loop runs down contiguous columns of the column-major A; no scratch vector is needed
// (and nothing is allocated).
template <bool kAbs, class Sink>
void for_each_row_product(const Eigen::Ref<const Eigen::MatrixXd>& a, const Eigen::Ref<const Eigen::VectorXd>& v,
                          Sink&& sink) noexcept {
  constexpr Index kBlock = 8;
  const Index rows = a.rows(), cols = a.cols();
  for (Index i0 = 0; i0 < rows; i0 += kBlock) {
    const Index len = std::min(kBlock, rows - i0);
    double acc[kBlock] = {0, 0, 0, 0, 0, 0, 0, 0};
    double acc_abs[kBlock] = {0, 0, 0, 0, 0, 0, 0, 0};
    for (Index j = 0; j < cols; ++j) {
      const double vj = v(j);
      const double* col = a.data() + j * a.outerStride() + i0;
      for (Index r = 0; r < len; ++r) {
        acc[r] += col[r] * vj;
        if constexpr (kAbs) acc_abs[r] += std::abs(col[r] * vj);
      }
    }
    for (Index r = 0; r < len; ++r) {
      if constexpr (kAbs) {
        sink(i0 + r, acc[r], acc_abs[r]);
      } else {
        sink(i0 + r, acc[r]);
      }
    }
  }
}

}  // namespace

double KktResiduals::max() const noexcept {
  const double a = std::max(stationarity, primal);
  const double b = std::max(dual_sign, complementarity);
  const double r = std::max(a, b);
  if (std::isnan(stationarity) || std::isnan(primal) || std::isnan(dual_sign) || std::isnan(complementarity)) {
    return kInf;
  }
  return r;
}

KktResiduals kkt_residuals(const ProblemView& p, const Eigen::Ref<const Eigen::VectorXd>& x,
                           const Eigen::Ref<const Eigen::VectorXd>& y, const Eigen::Ref<const Eigen::VectorXd>& z,
                           double infinity) noexcept {
  KktResiduals bad{kInf, kInf, kInf, kInf};
  const Index n = p.n();
  const Index m = p.m();
  if (n == 0 || !shapes_ok(p) || x.size() != n || y.size() != m || z.size() != n) return bad;
  if (!no_nan(p.lo) || !no_nan(p.hi) || !no_nan(p.xlo) || !no_nan(p.xhi)) return bad;
  if (!all_finite(x) || !all_finite(y) || !all_finite(z)) return bad;
  // H, g and C are not scanned separately (this runs on every solve): a non-finite entry makes some product
  // below non-finite (inf·0 = NaN included), which `finite` records.
  bool finite = true;

  // Stationarity H x + g + Cᵀy + z = 0, scaled by the largest of its terms.
  double stat = 0.0, hx_norm = 0.0, cty_norm = 0.0, g_norm = 0.0, z_norm = 0.0;
  for_each_row_product<false>(p.H, x, [&](Index i, double hx) {
    const double cty = m > 0 ? p.C.col(i).dot(y) : 0.0;
    finite = finite && std::isfinite(hx) && std::isfinite(cty) && std::isfinite(p.g(i));
    stat = std::max(stat, std::abs(hx + p.g(i) + cty + z(i)));
    hx_norm = std::max(hx_norm, std::abs(hx));
    cty_norm = std::max(cty_norm, std::abs(cty));
    g_norm = std::max(g_norm, std::abs(p.g(i)));
    z_norm = std::max(z_norm, std::abs(z(i)));
  });

  double x_norm = 0.0;
  for (Index j = 0; j < n; ++j) x_norm = std::max(x_norm, std::abs(x(j)));
  double yz_norm = z_norm;
  for (Index k = 0; k < m; ++k) yz_norm = std::max(yz_norm, std::abs(y(k)));

  // One pass over rows then bounds: (value, lo, hi, multiplier, the row's own primal scale). Each row is judged
  // against 1 + max(‖x‖∞, (|C||x|)_k), not against the largest |C_k x| of all rows: one row with entries 1e11
  // (a fuzz input) or a free row would otherwise loosen every other row's tolerance (an infeasible pair x1 ≥ 1,
  // x1 ≤ 0 next to a row 1e11·x0 ≤ 1e11 was "solved" at x1 = 1).
  detail::BoundTerms terms{infinity};
  if (m > 0) {
    for_each_row_product<true>(p.C, x, [&](Index k, double cx, double cx_abs) {
      finite = finite && std::isfinite(cx) && std::isfinite(cx_abs);  // an infinite scale would excuse anything
      terms.visit(cx, p.lo(k), p.hi(k), y(k), detail::row_scale(x_norm, cx_abs));
    });
  }
  for (Index j = 0; j < n; ++j) terms.visit(x(j), p.xlo(j), p.xhi(j), z(j), detail::bound_scale(x(j)));
  if (!finite) return bad;
  return detail::scaled_residuals(stat, std::max({hx_norm, g_norm, cty_norm, z_norm}), terms, yz_norm);
}

FarkasCheck check_farkas(const ProblemView& p, const Eigen::Ref<const Eigen::VectorXd>& y,
                         const Eigen::Ref<const Eigen::VectorXd>& z, double infinity, double tol) noexcept {
  FarkasCheck bad{kInf, kInf, kInf, false};
  const Index n = p.n();
  const Index m = p.m();
  if (n == 0 || !data_ok(p) || y.size() != m || z.size() != n || !all_finite(y) || !all_finite(z)) return bad;
  const auto present = [infinity](double b) { return std::abs(b) < infinity; };

  double yz_norm = 0.0;
  for (Index k = 0; k < m; ++k) yz_norm = std::max(yz_norm, std::abs(y(k)));
  for (Index j = 0; j < n; ++j) yz_norm = std::max(yz_norm, std::abs(z(j)));
  if (!(yz_norm > 0.0)) return bad;  // the zero vector certifies nothing

  // (Cᵀy + z)_j against ‖(y,z)‖∞ + (|Cᵀ||y| + |z|)_j, column by column (the ray's per-row rule, check_unbounded_ray):
  // a huge entry of C in one column must not excuse the residual of the others.
  double res = 0.0;
  for (Index j = 0; j < n; ++j) {
    double s = z(j), s_abs = std::abs(z(j));
    for (Index k = 0; k < m; ++k) {
      s += p.C(k, j) * y(k);
      s_abs += std::abs(p.C(k, j) * y(k));
    }
    res = std::max(res, std::abs(s) / (yz_norm + s_abs));
  }

  // Σ y⁺hi − y⁻lo: with y < 0 the term −y⁻·lo equals y·lo. The gap is judged against the terms of that sum,
  // Σ |y_k b_k|, not against the largest bound of all rows: a bound 1e11 whose row has no multiplier (a fuzz-like
  // problem: x1 ≥ 1, x1 ≤ 0 next to 1e11·x0 ≤ 1e11) made a gap of −1 look like −1e-11 and lose the certificate.
  double sum = 0.0, sum_abs = 0.0, wrong = 0.0;
  const auto visit = [&](double lo, double hi, double mult) {
    if (mult > 0.0) {
      if (present(hi)) {
        sum += mult * hi;
        sum_abs += std::abs(mult * hi);
      } else {
        wrong = std::max(wrong, mult);
      }
    } else if (mult < 0.0) {
      if (present(lo)) {
        sum += mult * lo;
        sum_abs += std::abs(mult * lo);
      } else {
        wrong = std::max(wrong, -mult);
      }
    }
  };
  for (Index k = 0; k < m; ++k) visit(p.lo(k), p.hi(k), y(k));
  for (Index j = 0; j < n; ++j) visit(p.xlo(j), p.xhi(j), z(j));

  FarkasCheck r;
  r.residual = finite_or_inf(res);
  r.gap = std::isnan(sum) ? kInf : sum / (yz_norm + sum_abs);
  r.wrong_sign = finite_or_inf(wrong / yz_norm);
  r.valid = r.residual <= tol && r.wrong_sign <= tol && r.gap < -tol;
  return r;
}

RayCheck check_unbounded_ray(const ProblemView& p, const Eigen::Ref<const Eigen::VectorXd>& d, double infinity,
                             double tol) noexcept {
  RayCheck bad{kInf, kInf, kInf, false};
  const Index n = p.n();
  const Index m = p.m();
  if (n == 0 || !data_ok(p) || d.size() != n || !all_finite(d)) return bad;
  const auto present = [infinity](double b) { return std::abs(b) < infinity; };

  double d_norm = 0.0;
  for (Index j = 0; j < n; ++j) d_norm = std::max(d_norm, std::abs(d(j)));
  if (!(d_norm > 0.0)) return bad;

  // Row by row, each residual is measured against the terms that form it (|H||d|)_i, plus ‖d‖∞: the ray is then an
  // exact null direction of some H + E with |E_ij| ≲ tol (|H_ij| + 1/n) (Oettli–Prager). A normwise scale
  // ‖H‖∞ ‖d‖∞ would not do: one huge entry (a fuzz input: H_11 = 1e19) made every other row's |H d| look negligible,
  // and a prox step that was no ray at all (|H d| = 2e8, boxed variables moving) was certified.
  double curv = 0.0, gd = 0.0, g_norm = 0.0;
  for (Index i = 0; i < n; ++i) {
    double s = 0.0, s_abs = 0.0;
    for (Index j = 0; j < n; ++j) {
      s += p.H(i, j) * d(j);
      s_abs += std::abs(p.H(i, j) * d(j));
    }
    curv = std::max(curv, std::abs(s) / (d_norm + s_abs));
    gd += p.g(i) * d(i);
    g_norm = std::max(g_norm, std::abs(p.g(i)));
  }

  // Recession cone: C_k d ≤ 0 where hi_k is finite, ≥ 0 where lo_k is finite; each violation against
  // ‖d‖∞ + (|C||d|)_k, the same per-row rule (one row with entries 1e11 must not excuse the others).
  double rec = 0.0;
  const auto visit = [&](double v, double v_abs, double lo, double hi) {
    double viol = 0.0;
    if (present(hi)) viol = std::max(viol, v);
    if (present(lo)) viol = std::max(viol, -v);
    rec = std::max(rec, viol / (d_norm + v_abs));
  };
  for (Index k = 0; k < m; ++k) {
    double s = 0.0, s_abs = 0.0;
    for (Index j = 0; j < n; ++j) {
      s += p.C(k, j) * d(j);
      s_abs += std::abs(p.C(k, j) * d(j));
    }
    visit(s, s_abs, p.lo(k), p.hi(k));
  }
  for (Index j = 0; j < n; ++j) visit(d(j), std::abs(d(j)), p.xlo(j), p.xhi(j));

  RayCheck r;
  r.curvature = finite_or_inf(curv);
  r.descent = std::isnan(gd) ? kInf : gd / (d_norm * (1.0 + g_norm));
  r.recession = finite_or_inf(rec);
  r.valid = r.curvature <= tol && r.recession <= tol && r.descent < -tol;
  return r;
}

}  // namespace steepwalk::qp
