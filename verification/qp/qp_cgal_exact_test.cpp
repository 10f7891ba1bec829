// Exact-arithmetic oracle for the QP solver (SW-VER-001): random small problems whose data are small integers
// (so the doubles the solver sees are exactly the rationals CGAL sees) are solved by steepwalk::qp::DenseSolver and
// by CGAL's exact QP solver (rational arithmetic, CGAL::Gmpq), and the two answers must agree: status, objective
// (1e-9 relative), x (H is positive definite, so x* is unique) and — when the exact solution shows that the active
// set is unique (strict complementarity and linearly independent active normals) — the active set itself.
// Each problem is solved cold, then warm-started twice (SW-VER-002). A second case compares the objective on the
// Maros–Mészáros problems (SW-VER-003).
//
// CGAL's form is  min xᵀDx + cᵀx + c0  s.t.  A x (≤ | = | ≥) b,  l ≤ x ≤ u,  and Quadratic_program::set_d(i, j, v)
// sets the entries 2D_ij = 2D_ji (lower triangle, j ≤ i). Our ½xᵀHx is xᵀ(H/2)x, so set_d receives H_ij unchanged;
// the exact objective check below (CGAL's objective_value against ½xᵀHx + gᵀx evaluated exactly at CGAL's x)
// would catch a wrong factor. CGAL's multiplier convention (QP_solution_impl.h: λ ≥ 0 on ≤ rows, λ ≤ 0 on ≥ rows,
// reduced costs q = 2Dx + c + Aᵀλ ≥ 0 at a lower bound) maps onto ours (certificate.hpp) as y_i = Σ λ over the CGAL
// rows of row i, and z = −q.
//
// This translation unit is the only one that includes CGAL (its headers are slow to compile).
#ifndef BOOST_TEST_DYN_LINK
#define BOOST_TEST_DYN_LINK
#endif
#define BOOST_TEST_MODULE verification_qp_cgal_exact
#include <boost/test/unit_test.hpp>

#include "property.hpp"

#include <steepwalk/qp/certificate.hpp>
#include <steepwalk/qp/problem.hpp>
#include <steepwalk/qp/qp_file.hpp>
#include <steepwalk/qp/solver.hpp>

#include <CGAL/Gmpq.h>
#include <CGAL/QP_functions.h>
#include <CGAL/QP_models.h>

#include <Eigen/Core>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace {

using steepwalk::qp::ActiveConstraint;
using steepwalk::qp::Problem;
using steepwalk::qp::Side;
using steepwalk::qp::Status;
using Rational = CGAL::Gmpq;
using CgalProgram = CGAL::Quadratic_program<double>;
using CgalSolution = CGAL::Quadratic_program_solution<Rational>;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kMaxN = 6;
constexpr int kMaxM = 8;
constexpr double kObjectiveTolerance = 1e-9;  // relative: |f − f*| ≤ tol · max(1, |f*|)
constexpr double kPrimalTolerance = 1e-9;     // ‖x − x*‖∞ ≤ tol · (1 + ‖x*‖∞)
// Multipliers are compared only where they are unique (same condition as the active set); they inherit the
// conditioning of the active normals, hence a looser bound than x.
constexpr double kMultiplierTolerance = 1e-6;  // ‖(y, z) − (y*, z*)‖∞ ≤ tol · (1 + ‖(y*, z*)‖∞)

// What the property saw, printed by the summary case so that a run states how much it compared.
struct Tally {
  int cases = 0;
  int optimal = 0;
  int infeasible = 0;
  int infeasible_by_construction = 0;
  int active_set_compared = 0;
  int skipped_not_strictly_complementary = 0;
  int skipped_dependent_normals = 0;
  int empty_active_set = 0;
  // Largest scaled errors seen over all solves (each divided by its tolerance's scale), to show the margin.
  double max_objective_error = 0.0;
  double max_x_error = 0.0;
  double max_multiplier_error = 0.0;
};
Tally g_tally;

// Uniform on [lo, hi_inclusive] whatever RapidCheck's current size (inRange alone scales its range by the size,
// which would make the early cases all small and alike); shrinking still moves towards lo.
int pick(int lo, int hi_inclusive) { return *rc::gen::resize(100, rc::gen::inRange(lo, hi_inclusive + 1)); }

int nonzero_entry() { return pick(0, 1) == 0 ? -pick(1, 3) : pick(1, 3); }

// Settings::infinity's default: bounds at least this large are absent.
bool is_finite_bound(double b) { return std::abs(b) < 1e20; }

// One CGAL row and where it came from: row `index` of C at `side` (two-sided rows give two CGAL rows).
struct CgalRow {
  Eigen::Index index = 0;
  Side side = Side::kUpper;
};

// A random strictly convex problem with small integer (or dyadic) data. Its rows and bounds are built around an
// integer point x0, which satisfies them all, except for (a) rows "not anchored at x0" (random bounds, so CGAL
// decides feasibility) and (b) when `infeasible_by_construction`, the last row, which contradicts a nonnegative
// combination of the other constraints.
struct Generated {
  Problem p;
  Eigen::VectorXd x0;
  bool infeasible_by_construction = false;
};

Generated generate_problem() {
  Generated out;
  Problem& p = out.p;
  const int n = pick(2, kMaxN);
  out.infeasible_by_construction = pick(0, 6) == 0;
  const int m = pick(out.infeasible_by_construction ? 1 : 0, kMaxM);
  const int m_base = out.infeasible_by_construction ? m - 1 : m;

  // H = MᵀM + diag(d), d_j ≥ 1: positive definite with integer entries.
  const int k = pick(0, n);
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(k, n);
  for (Eigen::Index r = 0; r < k; ++r)
    for (Eigen::Index c = 0; c < n; ++c) M(r, c) = pick(-2, 2);
  p.H = M.transpose() * M;
  for (Eigen::Index j = 0; j < n; ++j) p.H(j, j) += pick(1, 4);
  p.g.resize(n);
  // Halves: dyadic, still exact in double.
  for (Eigen::Index j = 0; j < n; ++j) p.g(j) = pick(-20, 20) / 2.0;

  out.x0.resize(n);
  for (Eigen::Index j = 0; j < n; ++j) out.x0(j) = pick(-3, 3);

  p.xlo = Eigen::VectorXd::Constant(n, -kInf);
  p.xhi = Eigen::VectorXd::Constant(n, kInf);
  if (pick(0, 1) == 1) {
    for (Eigen::Index j = 0; j < n; ++j) {
      const int kind = pick(0, 3);  // 0 free, 1 lower, 2 upper, 3 both
      if (kind == 1 || kind == 3) p.xlo(j) = out.x0(j) - pick(0, 3);
      if (kind == 2 || kind == 3) p.xhi(j) = out.x0(j) + pick(0, 3);
      // Fixed variables (xlo == xhi) are left out: the header does not say which Side reports them.
      if (p.xlo(j) == p.xhi(j)) p.xhi(j) += 1.0;
    }
  }

  p.C = Eigen::MatrixXd::Zero(m, n);
  p.lo = Eigen::VectorXd::Constant(m, -kInf);
  p.hi = Eigen::VectorXd::Constant(m, kInf);
  for (Eigen::Index i = 0; i < m_base; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) p.C(i, j) = pick(0, 3) == 0 ? 0 : nonzero_entry();
    // All-zero rows (0 ≤ 0, or 0 = 0 when both slacks are 0) are legal but degenerate; keep a few of them.
    if (p.C.row(i).isZero() && pick(0, 3) != 0) p.C(i, pick(0, n - 1)) = nonzero_entry();
    const double v = p.C.row(i).dot(out.x0);
    const int kind = pick(0, 22);
    if (kind >= 20) {
      // Not anchored at x0: the problem may become infeasible (or the row redundant) without our saying so.
      const int a = pick(-12, 12);
      if (kind == 20) p.hi(i) = a;
      if (kind == 21) p.lo(i) = a;
      if (kind == 22) {
        p.lo(i) = a;
        p.hi(i) = a + pick(0, 6);
      }
    } else if (kind <= 5) {
      p.hi(i) = v + pick(0, 3);
    } else if (kind <= 11) {
      p.lo(i) = v - pick(0, 3);
    } else if (kind <= 16) {
      p.lo(i) = v - pick(0, 3);  // lo == hi when both slacks are 0: an equality written as a two-sided row
      p.hi(i) = v + pick(0, 3);
    } else if (kind <= 18) {
      p.lo(i) = v;
      p.hi(i) = v;
    }  // kind 19: both bounds absent, the row constrains nothing
    if (pick(0, 5) == 0) {
      // A dyadic row: scaling a row and its bounds by 2^-k keeps every number exact and the feasible set the same.
      const double scale = std::ldexp(1.0, -pick(1, 3));
      p.C.row(i) *= scale;
      p.lo(i) *= scale;
      p.hi(i) *= scale;
    }
  }

  if (out.infeasible_by_construction) {
    // Every feasible x has a_k x ≤ β_k for each finite side k (a row's upper side, the negated lower side, or a
    // variable bound); the new row asks a x ≥ β + t with a = Σ w_k a_k, β = Σ w_k β_k, w_k ≥ 0, t ≥ 1.
    std::vector<std::pair<Eigen::VectorXd, double>> sides;
    for (Eigen::Index i = 0; i < m_base; ++i) {
      if (is_finite_bound(p.hi(i))) sides.emplace_back(p.C.row(i).transpose(), p.hi(i));
      if (is_finite_bound(p.lo(i))) sides.emplace_back(-p.C.row(i).transpose(), -p.lo(i));
    }
    for (Eigen::Index j = 0; j < n; ++j) {
      if (is_finite_bound(p.xhi(j))) sides.emplace_back(Eigen::VectorXd::Unit(n, j), p.xhi(j));
      if (is_finite_bound(p.xlo(j))) sides.emplace_back(-Eigen::VectorXd::Unit(n, j), -p.xlo(j));
    }
    if (sides.empty()) {
      const auto j = static_cast<Eigen::Index>(pick(0, n - 1));
      p.xhi(j) = out.x0(j) + pick(0, 3);
      sides.emplace_back(Eigen::VectorXd::Unit(n, j), p.xhi(j));
    }
    Eigen::VectorXd a = Eigen::VectorXd::Zero(n);
    double beta = 0.0;
    const int terms = pick(1, 3);
    for (int t = 0; t < terms; ++t) {
      const auto& side = sides[static_cast<std::size_t>(pick(0, static_cast<int>(sides.size()) - 1))];
      const double w = pick(1, 2);
      a += w * side.first;
      beta += w * side.second;
    }
    const Eigen::Index last = m - 1;
    p.C.row(last) = a.transpose();
    p.lo(last) = beta + pick(1, 3);
    const int form = pick(0, 2);  // one-sided, two-sided or equality
    if (form == 1) p.hi(last) = p.lo(last) + pick(1, 3);
    if (form == 2) p.hi(last) = p.lo(last);
  }
  return out;
}

std::string describe(const Problem& p) {
  std::ostringstream os;
  os.precision(17);
  const Eigen::IOFormat fmt(Eigen::FullPrecision, 0, ", ", ";\n", "[", "]");
  os << "n = " << p.n() << ", m = " << p.m() << "\nH =\n"
     << p.H.format(fmt) << "\ng = " << p.g.transpose().format(fmt) << "\nC =\n"
     << p.C.format(fmt) << "\nlo = " << p.lo.transpose().format(fmt) << "\nhi = " << p.hi.transpose().format(fmt)
     << "\nxlo = " << p.xlo.transpose().format(fmt) << "\nxhi = " << p.xhi.transpose().format(fmt) << "\n";
  return os.str();
}

std::string describe(std::vector<ActiveConstraint> set) {
  std::sort(set.begin(), set.end(), [](const auto& l, const auto& r) { return l.index < r.index; });
  std::ostringstream os;
  os << "{";
  for (const auto& a : set)
    os << " " << a.index << (a.side == Side::kLower ? "L" : a.side == Side::kUpper ? "U" : "E");
  os << " }";
  return os.str();
}

// CGAL's program for p; `rows` receives the origin of each CGAL row.
CgalProgram to_cgal(const Problem& p, std::vector<CgalRow>& rows) {
  // Defaults: relation ≤, no finite bounds (CGAL's own default is x ≥ 0, which would be wrong here).
  CgalProgram qp(CGAL::SMALLER, false, 0.0, false, 0.0);
  const Eigen::Index n = p.n();
  rows.clear();
  auto add_row = [&](Eigen::Index i, CGAL::Comparison_result rel, double b, Side side) {
    const int r = static_cast<int>(rows.size());
    for (Eigen::Index j = 0; j < n; ++j)
      if (p.C(i, j) != 0.0) qp.set_a(static_cast<int>(j), r, p.C(i, j));
    qp.set_b(r, b);
    qp.set_r(r, rel);
    rows.push_back(CgalRow{i, side});
  };
  for (Eigen::Index i = 0; i < p.m(); ++i) {
    const bool lo_finite = is_finite_bound(p.lo(i));
    const bool hi_finite = is_finite_bound(p.hi(i));
    if (lo_finite && hi_finite && p.lo(i) == p.hi(i)) {
      add_row(i, CGAL::EQUAL, p.hi(i), Side::kEquality);
      continue;
    }
    if (hi_finite) add_row(i, CGAL::SMALLER, p.hi(i), Side::kUpper);
    if (lo_finite) add_row(i, CGAL::LARGER, p.lo(i), Side::kLower);
  }
  for (Eigen::Index j = 0; j < n; ++j) {
    const int jj = static_cast<int>(j);
    qp.set_l(jj, is_finite_bound(p.xlo(j)), is_finite_bound(p.xlo(j)) ? p.xlo(j) : 0.0);
    qp.set_u(jj, is_finite_bound(p.xhi(j)), is_finite_bound(p.xhi(j)) ? p.xhi(j) : 0.0);
    qp.set_c(jj, p.g(j));
    for (Eigen::Index i = j; i < n; ++i)
      if (p.H(i, j) != 0.0) qp.set_d(static_cast<int>(i), jj, p.H(i, j));  // 2D_ij = H_ij
  }
  return qp;
}

Rational to_rational(const CGAL::Quotient<Rational>& q) { return q.numerator() / q.denominator(); }

// Rank of the rows of A by exact Gaussian elimination.
int exact_rank(std::vector<std::vector<Rational>> A) {
  int rank = 0;
  if (A.empty()) return 0;
  const std::size_t cols = A.front().size();
  for (std::size_t c = 0; c < cols && static_cast<std::size_t>(rank) < A.size(); ++c) {
    std::size_t pivot = static_cast<std::size_t>(rank);
    while (pivot < A.size() && A[pivot][c] == 0) ++pivot;
    if (pivot == A.size()) continue;
    std::swap(A[pivot], A[static_cast<std::size_t>(rank)]);
    const auto& pr = A[static_cast<std::size_t>(rank)];
    for (std::size_t r = static_cast<std::size_t>(rank) + 1; r < A.size(); ++r) {
      if (A[r][c] == 0) continue;
      const Rational f = A[r][c] / pr[c];
      for (std::size_t k = c; k < cols; ++k) A[r][k] -= f * pr[k];
    }
    ++rank;
  }
  return rank;
}

// The exact answer, in our conventions (certificate.hpp).
struct ExactOptimum {
  std::vector<Rational> x, y, z;
  Rational objective;
  std::vector<ActiveConstraint> active;  // meaningful when unique
  bool unique = false;
  bool strictly_complementary = true;
  bool independent = true;
};

// Reads CGAL's optimal solution, re-derives z from stationarity and checks the exact KKT signs, so that an error
// in the conversion above shows up as a failure of the oracle rather than as a solver "bug". Returns an empty
// string or a description of the inconsistency.
std::string read_exact_optimum(const Problem& p, const CgalSolution& sol, const std::vector<CgalRow>& rows,
                               ExactOptimum& ex) {
  const auto n = static_cast<std::size_t>(p.n());
  const auto m = static_cast<std::size_t>(p.m());
  ex.x.assign(n, Rational(0));
  ex.y.assign(m, Rational(0));
  ex.z.assign(n, Rational(0));
  std::size_t j = 0;
  for (auto it = sol.variable_values_begin(); it != sol.variable_values_end(); ++it, ++j) {
    if (j >= n) return "CGAL returned more variables than n";
    ex.x[j] = to_rational(*it);
  }
  if (j != n) return "CGAL returned fewer variables than n";
  std::size_t r = 0;
  for (auto it = sol.optimality_certificate_begin(); it != sol.optimality_certificate_end(); ++it, ++r) {
    if (r >= rows.size()) return "CGAL returned more multipliers than rows";
    ex.y[static_cast<std::size_t>(rows[r].index)] += to_rational(*it);
  }
  if (r != rows.size()) return "CGAL returned fewer multipliers than rows";

  std::vector<Rational> Cx(m, Rational(0));
  for (std::size_t i = 0; i < m; ++i)
    for (std::size_t k = 0; k < n; ++k)
      Cx[i] += Rational(p.C(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k))) * ex.x[k];
  ex.objective = Rational(0);
  for (std::size_t a = 0; a < n; ++a) {
    Rational Hx_a(0);
    for (std::size_t b = 0; b < n; ++b)
      Hx_a += Rational(p.H(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b))) * ex.x[b];
    const Rational g_a(p.g(static_cast<Eigen::Index>(a)));
    ex.objective += Rational(1, 2) * ex.x[a] * Hx_a + g_a * ex.x[a];
    Rational Cty_a(0);
    for (std::size_t i = 0; i < m; ++i)
      Cty_a += Rational(p.C(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(a))) * ex.y[i];
    ex.z[a] = -(Hx_a + g_a + Cty_a);
  }
  if (ex.objective != to_rational(sol.objective_value()))
    return "CGAL's objective differs from ½xᵀHx + gᵀx at CGAL's x (conversion factor of D?)";

  // Expected active set, with the sign conditions of an exact KKT point.
  std::vector<std::vector<Rational>> normals;
  auto tight_side = [&](double lo, double hi, const Rational& v, const Rational& mult, std::int32_t index,
                        std::vector<Rational> normal) -> std::string {
    const bool lo_f = is_finite_bound(lo);
    const bool hi_f = is_finite_bound(hi);
    if ((hi_f && v > Rational(hi)) || (lo_f && v < Rational(lo))) return "CGAL's x violates constraint";
    if (lo_f && hi_f && lo == hi) {
      ex.active.push_back({index, Side::kEquality});
      normals.push_back(std::move(normal));
      return {};
    }
    const bool at_hi = hi_f && v == Rational(hi);
    const bool at_lo = lo_f && v == Rational(lo);
    if ((mult > 0 && !at_hi) || (mult < 0 && !at_lo)) return "exact multiplier nonzero off its bound";
    if (at_hi || at_lo) {
      if (mult == 0) {
        ex.strictly_complementary = false;
        return {};
      }
      ex.active.push_back({index, mult > 0 ? Side::kUpper : Side::kLower});
      normals.push_back(std::move(normal));
    }
    return {};
  };
  for (std::size_t i = 0; i < m; ++i) {
    std::vector<Rational> normal(n);
    for (std::size_t k = 0; k < n; ++k)
      normal[k] = Rational(p.C(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)));
    const auto ii = static_cast<Eigen::Index>(i);
    std::string err = tight_side(p.lo(ii), p.hi(ii), Cx[i], ex.y[i], static_cast<std::int32_t>(i), normal);
    if (!err.empty()) return err + " (row " + std::to_string(i) + ")";
  }
  for (std::size_t k = 0; k < n; ++k) {
    std::vector<Rational> normal(n, Rational(0));
    normal[k] = Rational(1);
    const auto kk = static_cast<Eigen::Index>(k);
    std::string err =
        tight_side(p.xlo(kk), p.xhi(kk), ex.x[k], ex.z[k], static_cast<std::int32_t>(m + k), normal);
    if (!err.empty()) return err + " (bound " + std::to_string(k) + ")";
  }
  ex.independent = exact_rank(normals) == static_cast<int>(normals.size());
  ex.unique = ex.strictly_complementary && ex.independent;
  return {};
}

double to_d(const Rational& q) { return CGAL::to_double(q); }

// A warm start seed: random constraints, each with a side that exists in p (kEquality for an equality, a finite
// side otherwise), plus indices past m + n that the solver must ignore. The seed need not be consistent with the
// optimum, nor its rows independent: the solver must drop what does not belong.
std::vector<ActiveConstraint> random_active_set(const Problem& p) {
  std::vector<ActiveConstraint> set;
  const auto m = static_cast<int>(p.m());
  const auto total = static_cast<int>(p.m() + p.n());
  const int count = pick(0, static_cast<int>(p.n()) + 2);
  for (int i = 0; i < count; ++i) {
    const int index = pick(0, total + 1);
    if (index >= total) {
      set.push_back({index, Side::kUpper});
      continue;
    }
    const auto k = static_cast<Eigen::Index>(index < m ? index : index - m);
    const double lo = index < m ? p.lo(k) : p.xlo(k);
    const double hi = index < m ? p.hi(k) : p.xhi(k);
    if (is_finite_bound(lo) && lo == hi) {
      set.push_back({index, Side::kEquality});
    } else if (is_finite_bound(lo) && (!is_finite_bound(hi) || pick(0, 1) == 0)) {
      set.push_back({index, Side::kLower});
    } else if (is_finite_bound(hi)) {
      set.push_back({index, Side::kUpper});
    }
  }
  return set;
}

// Judges one solve of p (solver's current state) against CGAL's exact answer; `what` names the solve.
void judge(const Problem& p, const CgalSolution& sol, const ExactOptimum* ex,
           const steepwalk::qp::DenseSolver& solver, const std::string& what, bool count) {
  const auto view = p.view();
  const auto& res = solver.result();
  std::ostringstream ctx;
  ctx.precision(17);
  ctx << describe(p) << what << ": status " << steepwalk::qp::status_name(res.status) << ", objective "
      << res.objective << ", kkt " << res.kkt.max() << ", iterations " << res.iterations << ", warm_started "
      << res.warm_started << ", message '" << res.message.data() << "'\n";

  if (sol.is_infeasible()) {
    if (res.status != Status::kPrimalInfeasible) RC_FAIL("CGAL: infeasible; ours is not\n" + ctx.str());
    const auto farkas = steepwalk::qp::check_farkas(view, solver.y(), solver.z());
    if (!farkas.valid) {
      std::ostringstream os;
      os << "our Farkas certificate is rejected: residual " << farkas.residual << ", gap " << farkas.gap
         << ", wrong_sign " << farkas.wrong_sign << "\n";
      RC_FAIL(os.str() + ctx.str());
    }
    return;
  }
  ctx << "exact: objective " << to_d(ex->objective) << " = " << ex->objective << ", x* =";
  for (const auto& v : ex->x) ctx << " " << v;
  ctx << ", active set " << describe(ex->active) << (ex->unique ? " (unique)" : " (not unique)") << "\n";

  if (res.status != Status::kSolved) RC_FAIL("CGAL: optimal; ours is not solved\n" + ctx.str());

  const double f_star = to_d(ex->objective);
  const double f_err = std::abs(res.objective - f_star);
  g_tally.max_objective_error = std::max(g_tally.max_objective_error, f_err / std::max(1.0, std::abs(f_star)));
  if (f_err > kObjectiveTolerance * std::max(1.0, std::abs(f_star))) {
    std::ostringstream os;
    os << "objective differs by " << f_err << " (tolerance " << kObjectiveTolerance << " relative)\n";
    RC_FAIL(os.str() + ctx.str());
  }

  double x_err = 0.0;
  double x_norm = 0.0;
  for (Eigen::Index k = 0; k < p.n(); ++k) {
    const double xs = to_d(ex->x[static_cast<std::size_t>(k)]);
    x_err = std::max(x_err, std::abs(solver.x()(k) - xs));
    x_norm = std::max(x_norm, std::abs(xs));
  }
  g_tally.max_x_error = std::max(g_tally.max_x_error, x_err / (1.0 + x_norm));
  if (x_err > kPrimalTolerance * (1.0 + x_norm)) {
    std::ostringstream os;
    os << "x differs by " << x_err << " (infinity norm; tolerance " << kPrimalTolerance << " * (1 + ‖x*‖))\n"
       << "ours x = " << solver.x().transpose() << "\n";
    RC_FAIL(os.str() + ctx.str());
  }

  if (!ex->unique) return;
  if (count) {
    ++g_tally.active_set_compared;
    if (ex->active.empty()) ++g_tally.empty_active_set;
  }
  std::vector<ActiveConstraint> ours(solver.active_set().begin(), solver.active_set().end());
  auto by_index = [](const ActiveConstraint& l, const ActiveConstraint& r) { return l.index < r.index; };
  std::sort(ours.begin(), ours.end(), by_index);
  std::vector<ActiveConstraint> expected = ex->active;
  std::sort(expected.begin(), expected.end(), by_index);
  if (ours != expected)
    RC_FAIL("active sets differ: ours " + describe(ours) + ", exact " + describe(expected) + "\n" + ctx.str());
  if (res.active_count != static_cast<int>(ours.size()))
    RC_FAIL("Result::active_count " + std::to_string(res.active_count) + " != active_set().size() " +
            std::to_string(ours.size()) + "\n" + ctx.str());

  // With a unique active set the multipliers are unique too.
  double mult_err = 0.0;
  double mult_norm = 0.0;
  for (Eigen::Index i = 0; i < p.m(); ++i) {
    const double ys = to_d(ex->y[static_cast<std::size_t>(i)]);
    mult_err = std::max(mult_err, std::abs(solver.y()(i) - ys));
    mult_norm = std::max(mult_norm, std::abs(ys));
  }
  for (Eigen::Index k = 0; k < p.n(); ++k) {
    const double zs = to_d(ex->z[static_cast<std::size_t>(k)]);
    mult_err = std::max(mult_err, std::abs(solver.z()(k) - zs));
    mult_norm = std::max(mult_norm, std::abs(zs));
  }
  g_tally.max_multiplier_error = std::max(g_tally.max_multiplier_error, mult_err / (1.0 + mult_norm));
  if (mult_err > kMultiplierTolerance * (1.0 + mult_norm)) {
    std::ostringstream os;
    os << "multipliers differ by " << mult_err << " (tolerance " << kMultiplierTolerance << " * (1 + ‖(y*,z*)‖))\n"
       << "ours y = " << solver.y().transpose() << ", z = " << solver.z().transpose() << "\n";
    RC_FAIL(os.str() + ctx.str());
  }
}

void check_against_cgal(const Generated& gen) {
  const Problem& p = gen.p;
  const auto view = p.view();
  std::vector<CgalRow> rows;
  const CgalProgram qp = to_cgal(p, rows);
  const CgalSolution sol = CGAL::solve_quadratic_program(qp, Rational());
  if (!sol.is_valid()) RC_FAIL("CGAL's own certificate check failed:\n" + describe(p));
  ++g_tally.cases;

  if (gen.infeasible_by_construction && !sol.is_infeasible())
    RC_FAIL("generator bug: a problem infeasible by construction is not infeasible for CGAL\n" + describe(p));

  ExactOptimum ex;
  if (sol.is_infeasible()) {
    ++g_tally.infeasible;
    if (gen.infeasible_by_construction) ++g_tally.infeasible_by_construction;
    // CGAL's exact Farkas certificate, mapped to (y, z), must pass our checker (a check of check_farkas).
    std::vector<Rational> y_exact(static_cast<std::size_t>(p.m()), Rational(0));
    std::size_t r = 0;
    for (auto it = sol.infeasibility_certificate_begin(); it != sol.infeasibility_certificate_end(); ++it, ++r)
      y_exact[static_cast<std::size_t>(rows[r].index)] += Rational(*it);
    Rational scale(0);
    for (const auto& v : y_exact) scale = std::max(scale, v < 0 ? -v : v);
    if (scale == 0) RC_FAIL("CGAL's infeasibility certificate is zero\n" + describe(p));
    Eigen::VectorXd y_cgal(p.m());
    Eigen::VectorXd z_cgal(p.n());
    for (Eigen::Index k = 0; k < p.n(); ++k) {
      Rational s(0);
      for (Eigen::Index i = 0; i < p.m(); ++i) s += Rational(p.C(i, k)) * y_exact[static_cast<std::size_t>(i)];
      z_cgal(k) = to_d(-s / scale);
    }
    for (Eigen::Index i = 0; i < p.m(); ++i) y_cgal(i) = to_d(y_exact[static_cast<std::size_t>(i)] / scale);
    const auto cgal_farkas = steepwalk::qp::check_farkas(view, y_cgal, z_cgal);
    if (!cgal_farkas.valid) {
      std::ostringstream os;
      os << "check_farkas rejects CGAL's exact certificate: residual " << cgal_farkas.residual << ", gap "
         << cgal_farkas.gap << ", wrong_sign " << cgal_farkas.wrong_sign << "\n";
      RC_FAIL(os.str() + describe(p));
    }
  } else {
    if (!sol.is_optimal()) RC_FAIL("CGAL: neither optimal nor infeasible (H is positive definite)\n" + describe(p));
    ++g_tally.optimal;
    const std::string oracle_error = read_exact_optimum(p, sol, rows, ex);
    if (!oracle_error.empty()) RC_FAIL("oracle inconsistency: " + oracle_error + "\n" + describe(p));
    if (!ex.strictly_complementary) ++g_tally.skipped_not_strictly_complementary;
    else if (!ex.independent) ++g_tally.skipped_dependent_normals;
  }
  const ExactOptimum* exact = sol.is_infeasible() ? nullptr : &ex;

  // Cold start, then a warm start from the cold answer's own active set, then one from a random seed: the
  // header promises the same answer from every start (SW-VER-002).
  steepwalk::qp::DenseSolver solver(kMaxN, kMaxM);
  (void)solver.solve(view);
  judge(p, sol, exact, solver, "cold start", true);
  (void)solver.solve(view, true);
  judge(p, sol, exact, solver, "warm start from its own active set", false);
  const std::vector<ActiveConstraint> seed = random_active_set(p);
  solver.set_active_set(seed);
  (void)solver.solve(view, true);
  judge(p, sol, exact, solver, "warm start from the seed " + describe(seed), false);
}

}  // namespace

BOOST_AUTO_TEST_SUITE(qp_cgal)

RC_BOOST_PROP(agrees_with_exact_rational_solver, ()) {
  steepwalk::testing::print_rapidcheck_configuration();
  check_against_cgal(generate_problem());
}

// Runs after the property (declaration order; depends_on skips it if the property failed): states how much was
// compared, and fails if the generator stopped producing the cases the property is meant to cover.
BOOST_AUTO_TEST_CASE(coverage_summary, *boost::unit_test::depends_on("qp_cgal/agrees_with_exact_rational_solver")) {
  std::printf(
      "cgal cross-check: %d problems (RapidCheck runs, shrinking included): %d optimal, %d infeasible (%d by "
      "construction); active set compared on %d (%d of them empty), skipped %d not strictly complementary, %d "
      "with dependent active normals; largest errors over all solves: objective %.2e (relative), x %.2e, "
      "multipliers %.2e (scaled as the tolerances)\n",
      g_tally.cases, g_tally.optimal, g_tally.infeasible, g_tally.infeasible_by_construction,
      g_tally.active_set_compared, g_tally.empty_active_set, g_tally.skipped_not_strictly_complementary,
      g_tally.skipped_dependent_normals, g_tally.max_objective_error, g_tally.max_x_error,
      g_tally.max_multiplier_error);
  std::fflush(stdout);
  BOOST_TEST(g_tally.infeasible_by_construction > 0);
  BOOST_TEST(g_tally.active_set_compared > g_tally.optimal / 2);
  BOOST_TEST(g_tally.active_set_compared > g_tally.empty_active_set);
}

// Maros–Mészáros problems small enough for exact arithmetic. Their data are decimal, so the doubles are not the
// published rationals, but CGAL solves exactly the double problem our solver sees; the objective (without c0, as
// Result::objective has none) must agree to kMarosMeszarosTolerance relative. Only the objective is compared:
// several of these have singular H, so x* need not be unique. The size limit keeps all 28 problems but KSIP
// (m = 1001), which alone takes CGAL ~10 s; the other 27 take ~5 s together (Release).
constexpr double kMarosMeszarosTolerance = 1e-7;  // |f − f*| ≤ tol · max(1, |f*|)
constexpr Eigen::Index kMarosMeszarosMaxN = 100;
constexpr Eigen::Index kMarosMeszarosMaxM = 600;

BOOST_AUTO_TEST_CASE(maros_meszaros_small_objective) {
  const char* shared = std::getenv("STEEPWALK_SHARED_DIR");
  BOOST_TEST_REQUIRE(shared != nullptr, "STEEPWALK_SHARED_DIR is not set (ctest sets it)");
  const std::filesystem::path dir = std::filesystem::path(shared) / "qp" / "maros-meszaros";
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    if (entry.path().extension() == ".qp") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  int compared = 0;
  for (const auto& file : files) {
    for (const Problem& p : steepwalk::qp::read_qp_file(file.string())) {
      if (p.n() > kMarosMeszarosMaxN || p.m() > kMarosMeszarosMaxM) continue;
      BOOST_TEST_CONTEXT("problem " << p.name << " (n = " << p.n() << ", m = " << p.m() << ")") {
        std::vector<CgalRow> rows;
        const auto t0 = std::chrono::steady_clock::now();
        // The solution refers to the program: keep it alive.
        const CgalProgram qp = to_cgal(p, rows);
        const CgalSolution sol = CGAL::solve_quadratic_program(qp, Rational());
        const double cgal_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        BOOST_TEST_REQUIRE(sol.is_valid());
        BOOST_TEST_REQUIRE(sol.is_optimal());
        ExactOptimum ex;
        const std::string oracle_error = read_exact_optimum(p, sol, rows, ex);
        BOOST_TEST_REQUIRE(oracle_error.empty(), "oracle inconsistency: " << oracle_error);
        const double f_star = to_d(ex.objective);  // to_cgal sets no c0
        steepwalk::qp::DenseSolver solver(static_cast<int>(p.n()), static_cast<int>(p.m()));
        const auto& res = solver.solve(p.view());
        const bool solved = res.status == Status::kSolved;
        BOOST_TEST(solved, "status " << steepwalk::qp::status_name(res.status) << ": " << res.message.data());
        const double err = std::abs(res.objective - f_star);
        BOOST_TEST(err <= kMarosMeszarosTolerance * std::max(1.0, std::abs(f_star)),
                   "objective " << res.objective << " vs exact " << f_star << ": difference " << err);
        std::printf("maros-meszaros %-10s n=%3td m=%3td: exact f - c0 = %.17g, ours %.17g, |diff| %.2e, %s, cgal %.2fs\n",
                    p.name.c_str(), p.n(), p.m(), f_star, res.objective, err, steepwalk::qp::status_name(res.status),
                    cgal_s);
        ++compared;
      }
    }
  }
  std::printf("maros-meszaros: %d problems with n <= %td and m <= %td compared against CGAL\n", compared,
              kMarosMeszarosMaxN, kMarosMeszarosMaxM);
  std::fflush(stdout);
  BOOST_TEST(compared >= 20);
}

BOOST_AUTO_TEST_SUITE_END()
