// An optimality oracle for the QP properties that shares no code with the solver or its certificate (SW-QP-130):
// written from the KKT conditions alone, in long double, with its own scales, and with the active set verified by
// re-solving the equality-constrained problem it defines.
//
// For an answer (x, y, z) of  min ½xᵀHx + gᵀx  s.t.  lo ≤ Cx ≤ hi, xlo ≤ x ≤ xhi  (the sign convention of the problem
// statement: y_k > 0 holds row k at hi_k, y_k < 0 at lo_k; likewise z for the bounds):
//  1. KKT, each condition against the terms it sums (never a norm of the whole problem):
//     primal   violation of row k ≤ τ·(1 + Σ_j |C_kj x_j| + |bound|), of bound j ≤ τ·(1 + |x_j| + |bound|);
//     signs    a multiplier above the noise floor ν = τ·(1 + ‖(y, z)‖∞) has a finite bound on its side and that
//              bound is attained within the primal tolerance (complementarity);
//     stationarity |(Hx + g + Cᵀy + z)_j| ≤ τ·(1 + Σ_i |H_ji x_i| + |g_j| + Σ_k |C_kj y_k| + |z_j|).
//  2. The active set: the rows and bounds with nonzero multipliers, held at their bounds, define an equality QP;
//     when its KKT matrix K = [H Aᵀ; A 0] (active rows scaled to unit norm) is not singular (reciprocal condition
//     estimate of its full-pivot LU in long double ≥ 1e-12), its solution x̃ with its multipliers must satisfy 1
//     (feasible for the inactive rows, signs right): then x̃ is the optimum (a strictly convex QP has one), and x
//     must be within ‖K⁻¹‖∞·‖K[x; λ] − b‖∞ of it (the exact relation between the two, so the answer is as close
//     as its own residual and the system's conditioning allow). A singular system (a degenerate vertex) skips
//     this step and says so.
// τ = 1e-8 (the solver certifies 1e-9 on its own scales; the oracle's differ).
#pragma once

#include <steepwalk/qp/problem.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace steepwalk::qp::testing {

struct OracleVerdict {
  bool ok = true;
  bool active_set_checked = false;  ///< step 2 ran (the active set's KKT matrix is nonsingular)
  int active = 0;                   ///< rows and bounds in the active set
  double distance_to_optimum = 0.0;  ///< ‖x − x̃‖∞ when the active set was re-solved
  std::string what;                 ///< the first failure
  void fail(const std::string& w) {
    if (ok) what = w;
    ok = false;
  }
};

namespace oracle_detail {
using LD = long double;
using MatL = Eigen::Matrix<LD, Eigen::Dynamic, Eigen::Dynamic>;
using VecL = Eigen::Matrix<LD, Eigen::Dynamic, 1>;
inline bool finite_bound(double b, double infinity) { return std::isfinite(b) && std::abs(b) < infinity; }

// Step 1 on (x, y, z) in long double.
inline void check_kkt(const ProblemView& p, const VecL& x, const VecL& y, const VecL& z, double infinity, LD tau,
                      OracleVerdict& v, const char* who) {
  const Eigen::Index n = p.n(), m = p.m();
  LD yz = 0;
  for (Eigen::Index k = 0; k < m; ++k) yz = std::max(yz, std::abs(y(k)));
  for (Eigen::Index j = 0; j < n; ++j) yz = std::max(yz, std::abs(z(j)));
  const LD floor = tau * (1 + yz);
  std::ostringstream os;
  const auto side = [&](LD value, LD scale, double lo, double hi, LD mult, const char* kind, Eigen::Index i) {
    const bool has_lo = finite_bound(lo, infinity), has_hi = finite_bound(hi, infinity);
    const LD tol_lo = tau * (scale + (has_lo ? std::abs(static_cast<LD>(lo)) : 0));
    const LD tol_hi = tau * (scale + (has_hi ? std::abs(static_cast<LD>(hi)) : 0));
    if (has_lo && value < static_cast<LD>(lo) - tol_lo) {
      os << who << ": " << kind << " " << i << " below its lower bound by " << static_cast<double>(lo - value);
      v.fail(os.str());
    }
    if (has_hi && value > static_cast<LD>(hi) + tol_hi) {
      os << who << ": " << kind << " " << i << " above its upper bound by " << static_cast<double>(value - hi);
      v.fail(os.str());
    }
    if (mult > floor) {
      if (!has_hi || std::abs(value - static_cast<LD>(hi)) > tol_hi) {
        os << who << ": " << kind << " " << i << " has multiplier " << static_cast<double>(mult)
           << " > 0 but is not held at an upper bound";
        v.fail(os.str());
      }
    } else if (mult < -floor) {
      if (!has_lo || std::abs(value - static_cast<LD>(lo)) > tol_lo) {
        os << who << ": " << kind << " " << i << " has multiplier " << static_cast<double>(mult)
           << " < 0 but is not held at a lower bound";
        v.fail(os.str());
      }
    }
  };
  for (Eigen::Index k = 0; k < m; ++k) {
    LD cx = 0, scale = 1;
    for (Eigen::Index j = 0; j < n; ++j) {
      const LD t = static_cast<LD>(p.C(k, j)) * x(j);
      cx += t;
      scale += std::abs(t);
    }
    side(cx, scale, p.lo(k), p.hi(k), y(k), "row", k);
  }
  for (Eigen::Index j = 0; j < n; ++j) side(x(j), 1 + std::abs(x(j)), p.xlo(j), p.xhi(j), z(j), "bound", j);
  for (Eigen::Index j = 0; j < n; ++j) {
    LD s = static_cast<LD>(p.g(j)) + z(j), scale = 1 + std::abs(static_cast<LD>(p.g(j))) + std::abs(z(j));
    for (Eigen::Index i = 0; i < n; ++i) {
      const LD t = static_cast<LD>(p.H(j, i)) * x(i);
      s += t;
      scale += std::abs(t);
    }
    for (Eigen::Index k = 0; k < m; ++k) {
      const LD t = static_cast<LD>(p.C(k, j)) * y(k);
      s += t;
      scale += std::abs(t);
    }
    if (std::abs(s) > tau * scale) {
      os << who << ": stationarity of x_" << j << " is " << static_cast<double>(s) << " (scale "
         << static_cast<double>(scale) << ")";
      v.fail(os.str());
    }
  }
}
}  // namespace oracle_detail

/// The oracle on the solver's answer (see the file comment).
inline OracleVerdict independent_optimality(const ProblemView& p, const Eigen::VectorXd& x, const Eigen::VectorXd& y,
                                            const Eigen::VectorXd& z, double infinity = 1e20) {
  using namespace oracle_detail;
  OracleVerdict v;
  const Eigen::Index n = p.n(), m = p.m();
  if (x.size() != n || z.size() != n || y.size() != m || !x.allFinite() || !y.allFinite() || !z.allFinite()) {
    v.fail("answer of the wrong size or not finite");
    return v;
  }
  const LD tau = 1e-8L;
  const VecL xl = x.cast<LD>(), yl = y.cast<LD>(), zl = z.cast<LD>();
  check_kkt(p, xl, yl, zl, infinity, tau, v, "answer");
  if (!v.ok) return v;

  // Step 2: the active set's equality QP. The active set is what the answer says it is: the rows and bounds with a
  // nonzero multiplier (an active-set method reports exact zeros elsewhere; a relative noise floor would depend on
  // how the rows are scaled, and a row scaled by 1e-3 has a multiplier 1e3 times smaller), held at the bound of the
  // multiplier's sign.
  std::vector<Eigen::Index> rows, bounds;
  std::vector<LD> rhs;
  for (Eigen::Index k = 0; k < m; ++k)
    if (yl(k) != 0) rows.push_back(k), rhs.push_back(yl(k) > 0 ? p.hi(k) : p.lo(k));
  for (Eigen::Index j = 0; j < n; ++j)
    if (zl(j) != 0) bounds.push_back(j), rhs.push_back(zl(j) > 0 ? p.xhi(j) : p.xlo(j));
  for (const LD r : rhs)
    if (!std::isfinite(static_cast<double>(r)) || std::abs(r) >= infinity) {
      v.fail("a nonzero multiplier on an absent bound");
      return v;
    }
  const Eigen::Index a = static_cast<Eigen::Index>(rows.size() + bounds.size());
  v.active = static_cast<int>(a);
  MatL K = MatL::Zero(n + a, n + a);
  VecL b = VecL::Zero(n + a);
  K.topLeftCorner(n, n) = p.H.cast<LD>();
  b.head(n) = -p.g.cast<LD>();
  // Each active row scaled to unit norm (the same constraint; its multiplier scales inversely), so that the
  // conditioning test below does not depend on how the rows happen to be scaled.
  std::vector<LD> row_scale(rows.size(), 1);
  for (Eigen::Index r = 0; r < static_cast<Eigen::Index>(rows.size()); ++r) {
    const auto k = rows[static_cast<std::size_t>(r)];
    LD norm = 0;
    for (Eigen::Index j = 0; j < n; ++j) norm = std::max(norm, std::abs(static_cast<LD>(p.C(k, j))));
    const LD sc = norm > 0 ? 1 / norm : 1;
    row_scale[static_cast<std::size_t>(r)] = sc;
    for (Eigen::Index j = 0; j < n; ++j) K(n + r, j) = K(j, n + r) = sc * static_cast<LD>(p.C(k, j));
    b(n + r) = sc * rhs[static_cast<std::size_t>(r)];
  }
  for (Eigen::Index r = 0; r < static_cast<Eigen::Index>(bounds.size()); ++r) {
    const Eigen::Index i = static_cast<Eigen::Index>(rows.size()) + r;
    K(n + i, bounds[static_cast<std::size_t>(r)]) = K(bounds[static_cast<std::size_t>(r)], n + i) = 1;
    b(n + i) = rhs[static_cast<std::size_t>(i)];
  }
  Eigen::FullPivLU<MatL> lu(K);
  // A degenerate vertex (dependent active rows) or a nearly singular system: the KKT conditions above are the
  // verdict. rcond is LAPACK-style (1 / (‖K‖₁ ‖K⁻¹‖₁) estimated); 1e-12 leaves x̃ ≈ 1e-7 relative accuracy in long double.
  if (!lu.isInvertible() || lu.rcond() < 1e-12L) return v;
  v.active_set_checked = true;
  const VecL sol = lu.solve(b);
  VecL xt = sol.head(n), yt = VecL::Zero(m), zt = VecL::Zero(n);
  for (Eigen::Index r = 0; r < static_cast<Eigen::Index>(rows.size()); ++r)
    yt(rows[static_cast<std::size_t>(r)]) = sol(n + r) * row_scale[static_cast<std::size_t>(r)];
  for (Eigen::Index r = 0; r < static_cast<Eigen::Index>(bounds.size()); ++r)
    zt(bounds[static_cast<std::size_t>(r)]) = sol(n + static_cast<Eigen::Index>(rows.size()) + r);
  // x̃ is a KKT point (with its own multipliers): the active set is verified, and x̃ is the optimum.
  check_kkt(p, xt, yt, zt, infinity, tau, v, "active-set solution");
  // x against it: [x; λ] − [x̃; λ̃] = K⁻¹ r with r = K [x; λ] − b, so ‖x − x̃‖∞ ≤ ‖K⁻¹‖∞ ‖r‖∞ (the answer's own
  // residual in the active set's system, amplified by the system's conditioning, no more).
  VecL w(n + a);
  w.head(n) = xl;
  for (Eigen::Index r = 0; r < static_cast<Eigen::Index>(rows.size()); ++r)
    w(n + r) = yl(rows[static_cast<std::size_t>(r)]) / row_scale[static_cast<std::size_t>(r)];
  for (Eigen::Index r = 0; r < static_cast<Eigen::Index>(bounds.size()); ++r)
    w(n + static_cast<Eigen::Index>(rows.size()) + r) = zl(bounds[static_cast<std::size_t>(r)]);
  const LD res = (K * w - b).cwiseAbs().maxCoeff();
  const LD kinv = lu.inverse().cwiseAbs().rowwise().sum().maxCoeff();
  const LD dx = n > 0 ? (xt - xl).cwiseAbs().maxCoeff() : 0, scale = 1 + (n > 0 ? xl.cwiseAbs().maxCoeff() : 0);
  v.distance_to_optimum = static_cast<double>(dx);
  if (dx > kinv * res * (1 + 1e-6L) + 1e-12L * scale) {
    std::ostringstream os;
    os << "x is " << static_cast<double>(dx) << " from the active set's optimum, more than its residual "
       << static_cast<double>(res) << " times ||K^-1|| " << static_cast<double>(kinv) << " allows";
    v.fail(os.str());
  }
  return v;
}

}  // namespace steepwalk::qp::testing
