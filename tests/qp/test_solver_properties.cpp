// Properties of the dense QP solver on random strictly convex problems (RapidCheck; ctest fixes seed and case
// count through RC_PARAMS and the first line of output states them).
//
// A problem is drawn from a 64-bit seed that RapidCheck generates (so a failure replays from the printed seed):
// H = MᵀM/n + εI, rows of every kind (lower, upper, two-sided, equality, free) placed around a random point x₀ so
// that the problem is feasible by construction, and a linear term large enough to make constraints active.
#define BOOST_TEST_MODULE qp_solver_properties
#define BOOST_TEST_DYN_LINK
#include <boost/test/unit_test.hpp>

#include <property.hpp>
#include "qp_oracle.hpp"
#include "qp_random.hpp"
#include <steepwalk/qp/solver.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <random>
#include <vector>

namespace qp = steepwalk::qp;
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Qp {
  MatrixXd H;
  VectorXd g;
  MatrixXd C;
  VectorXd lo, hi, xlo, xhi;
  VectorXd x0;  // a feasible point by construction
  [[nodiscard]] qp::ProblemView view() const { return {H, g, C, lo, hi, xlo, xhi}; }
};

using qp::testing::Gen;

// Feasible random problem with n variables and m rows; `bounded` rows all get a finite upper side.
Qp random_qp(std::uint64_t seed, int n, int m, bool all_rows_have_hi = false) {
  Gen r(seed);
  Qp p;
  p.H = qp::testing::random_spd(r, n, 0.1);
  p.x0.resize(n);
  for (int i = 0; i < n; ++i) p.x0(i) = r.uniform(-1.0, 1.0);
  p.g.resize(n);
  for (int i = 0; i < n; ++i) p.g(i) = 3.0 * r.normal();
  p.C.resize(m, n);
  p.lo.resize(m);
  p.hi.resize(m);
  int equalities = 0;
  for (int k = 0; k < m; ++k) {
    for (int j = 0; j < n; ++j) p.C(k, j) = r.normal();
    const double v = p.C.row(k).dot(p.x0);
    // Slack 0 (active at x₀) one time in four: degenerate vertices on purpose.
    const auto slack = [&r]() { return r.integer(0, 3) == 0 ? 0.0 : r.uniform(0.0, 1.0); };
    int kind = r.integer(0, 4);
    if (kind == 3 && equalities >= n / 2) kind = 2;
    if (all_rows_have_hi && (kind == 0 || kind == 4)) kind = 1;
    p.lo(k) = -kInf;
    p.hi(k) = kInf;
    switch (kind) {
      case 0: p.lo(k) = v - slack(); break;
      case 1: p.hi(k) = v + slack(); break;
      case 2:
        p.lo(k) = v - slack();
        p.hi(k) = v + slack();
        break;
      case 3:
        p.lo(k) = p.hi(k) = v;
        ++equalities;
        break;
      default: break;  // free row
    }
  }
  p.xlo = VectorXd::Constant(n, -kInf);
  p.xhi = VectorXd::Constant(n, kInf);
  for (int j = 0; j < n; ++j) {
    const int kind = r.integer(0, 3);
    if (kind == 0 || kind == 2) p.xlo(j) = p.x0(j) - r.uniform(0.0, 1.0);
    if (kind == 1 || kind == 2) p.xhi(j) = p.x0(j) + r.uniform(0.0, 1.0);
  }
  return p;
}

double rel_diff(const VectorXd& a, const VectorXd& b) {
  return (a - b).lpNorm<Eigen::Infinity>() / (1.0 + b.lpNorm<Eigen::Infinity>());
}

std::uint64_t draw_seed() { return *rc::gen::arbitrary<std::uint64_t>(); }
int draw(int lo, int hi) { return *rc::gen::inRange(lo, hi + 1); }

}  // namespace

// Every random feasible problem is solved and certified (never reported infeasible).
RC_BOOST_PROP(feasible_problems_are_certified, ()) {
  steepwalk::testing::print_rapidcheck_configuration();
  const int n = draw(1, 30);
  const int m = draw(0, 60);
  const Qp p = random_qp(draw_seed(), n, m);
  qp::DenseSolver s(30, 60);
  const qp::Result& r = s.solve(p.view());
  RC_LOG() << "n=" << n << " m=" << m << " status=" << qp::status_name(r.status) << " " << r.message.data() << "\n";
  RC_ASSERT(r.status != qp::Status::kPrimalInfeasible);
  RC_ASSERT(r.status == qp::Status::kSolved);
  RC_ASSERT(r.kkt.max() <= 1e-9);
  RC_ASSERT(qp::kkt_residuals(p.view(), s.x(), s.y(), s.z()).max() <= 1e-9);
  RC_ASSERT(r.active_count <= n);
  // SW-QP-130: the independent oracle (no code shared with the solver or kkt_residuals) agrees.
  const qp::testing::OracleVerdict o = qp::testing::independent_optimality(p.view(), s.x(), s.y(), s.z());
  RC_LOG() << "oracle: " << (o.ok ? "ok" : o.what) << ", active " << o.active << ", active set re-solved "
           << o.active_set_checked << "\n";
  RC_TAG(o.active_set_checked ? "active set re-solved" : "degenerate vertex (KKT only)");
  RC_ASSERT(o.ok);
}

// SW-QP-130: the oracle is not vacuous: a certified answer with x moved by 1e-5 (in a direction that changes an
// active row or the objective's gradient), or with the largest multiplier's sign flipped, is refused.
RC_BOOST_PROP(the_independent_oracle_refuses_wrong_answers, ()) {
  steepwalk::testing::print_rapidcheck_configuration();
  const int n = draw(1, 30);
  const int m = draw(0, 60);
  const Qp p = random_qp(draw_seed(), n, m);
  qp::DenseSolver s(30, 60);
  RC_PRE(s.solve(p.view()).status == qp::Status::kSolved);
  const VectorXd x = s.x(), y = s.y(), z = s.z();
  RC_ASSERT(qp::testing::independent_optimality(p.view(), x, y, z).ok);
  // x moved along −(the objective's gradient at x): it then violates stationarity or leaves a row.
  VectorXd grad = p.H * x + p.g;
  RC_PRE(grad.lpNorm<Eigen::Infinity>() > 1e-3);
  const VectorXd x_bad = x - 1e-5 * (1.0 + x.lpNorm<Eigen::Infinity>()) * grad / grad.lpNorm<Eigen::Infinity>();
  const qp::testing::OracleVerdict moved = qp::testing::independent_optimality(p.view(), x_bad, y, z);
  RC_LOG() << "moved: " << moved.what << "\n";
  RC_ASSERT(!moved.ok);
  // The largest multiplier's sign flipped (stationarity breaks, or the row is held at the wrong side).
  Eigen::Index k = 0, j = 0;
  const double ymax = m > 0 ? y.cwiseAbs().maxCoeff(&k) : 0.0, zmax = z.cwiseAbs().maxCoeff(&j);
  RC_PRE(std::max(ymax, zmax) > 1e-3);
  VectorXd y_bad = y, z_bad = z;
  if (ymax >= zmax)
    y_bad(k) = -y_bad(k);
  else
    z_bad(j) = -z_bad(j);
  const qp::testing::OracleVerdict flipped = qp::testing::independent_optimality(p.view(), x, y_bad, z_bad);
  RC_LOG() << "flipped: " << flipped.what << "\n";
  RC_ASSERT(!flipped.ok);
}

// The fixed-size instantiations give the dynamic solver's answer.
RC_BOOST_PROP(fixed_size_solvers_agree_with_dynamic, ()) {
  steepwalk::testing::print_rapidcheck_configuration();
  const bool four = *rc::gen::arbitrary<bool>();
  const int n = four ? draw(1, 12) : draw(1, 9);
  const int m = four ? draw(0, 20) : draw(0, 15);
  const Qp p = random_qp(draw_seed(), n, m);
  qp::DenseSolver dyn(n, m);
  dyn.solve(p.view());
  RC_ASSERT(dyn.result().status == qp::Status::kSolved);
  VectorXd x_fixed;
  qp::Status st{};
  if (four) {
    qp::FixedSolver12x20 s;
    st = s.solve(p.view()).status;
    x_fixed = s.x();
  } else {
    qp::FixedSolver9x15 s;
    st = s.solve(p.view()).status;
    x_fixed = s.x();
  }
  RC_ASSERT(st == qp::Status::kSolved);
  RC_ASSERT(rel_diff(x_fixed, dyn.x()) <= 1e-12);
}

// A row that is a positive combination of rows held below their upper bounds, required to exceed the combined
// bound, makes the problem infeasible; the solver must say so with a valid Farkas certificate.
RC_BOOST_PROP(constructed_infeasible_problems_are_detected, ()) {
  steepwalk::testing::print_rapidcheck_configuration();
  const int n = draw(1, 30);
  const int m = draw(1, 59);
  const std::uint64_t seed = draw_seed();
  Qp p = random_qp(seed, n, m, /*all_rows_have_hi=*/true);
  Gen r(seed ^ 0x9e3779b97f4a7c15ULL);
  const int parts = std::min(m, r.integer(1, 3));
  VectorXd row = VectorXd::Zero(n);
  double bound = 0.0;
  for (int t = 0; t < parts; ++t) {
    const int k = r.integer(0, m - 1);
    const double w = r.uniform(0.5, 2.0);
    row += w * p.C.row(k).transpose();
    bound += w * p.hi(k);
  }
  const double gap = 0.1 * (1.0 + std::abs(bound));
  p.C.conservativeResize(m + 1, n);
  p.C.row(m) = row.transpose();
  p.lo.conservativeResize(m + 1);
  p.hi.conservativeResize(m + 1);
  p.lo(m) = bound + gap;
  p.hi(m) = *rc::gen::arbitrary<bool>() ? kInf : bound + 2.0 * gap;
  // Put the contradicting row at a random position so it is not always the last one examined.
  const int at = r.integer(0, m);
  p.C.row(at).swap(p.C.row(m));
  std::swap(p.lo(at), p.lo(m));
  std::swap(p.hi(at), p.hi(m));

  qp::DenseSolver s(30, 60);
  const qp::Result& res = s.solve(p.view());
  RC_LOG() << "status=" << qp::status_name(res.status) << " " << res.message.data() << "\n";
  RC_ASSERT(res.status == qp::Status::kPrimalInfeasible);
  const qp::FarkasCheck fc = qp::check_farkas(p.view(), s.y(), s.z());
  RC_LOG() << "farkas residual=" << fc.residual << " gap=" << fc.gap << " wrong=" << fc.wrong_sign << "\n";
  RC_ASSERT(fc.valid);
  RC_ASSERT(s.x().allFinite());
}

// Warm start = cold start along a sequence of perturbed problems (linear term and bounds drift).
RC_BOOST_PROP(warm_start_equals_cold_start, ()) {
  steepwalk::testing::print_rapidcheck_configuration();
  const int n = draw(1, 30);
  const int m = draw(0, 60);
  const std::uint64_t seed = draw_seed();
  Qp p = random_qp(seed, n, m);
  Gen r(seed + 1);
  qp::DenseSolver warm(30, 60), cold(30, 60);
  const double step = *rc::gen::element(1e-4, 1e-2, 0.3);
  for (int tick = 0; tick < 8; ++tick) {
    const qp::Result& rw = warm.solve(p.view(), tick > 0);
    const qp::Result& rc = cold.solve(p.view(), false);
    RC_ASSERT(rw.status == qp::Status::kSolved);
    RC_ASSERT(rc.status == qp::Status::kSolved);
    RC_ASSERT(rw.warm_started == (tick > 0));
    RC_ASSERT(rel_diff(warm.x(), cold.x()) <= 1e-9);
    const qp::testing::OracleVerdict o = qp::testing::independent_optimality(p.view(), warm.x(), warm.y(), warm.z());
    RC_LOG() << "tick " << tick << " oracle: " << (o.ok ? "ok" : o.what) << "\n";
    RC_ASSERT(o.ok);
    for (int i = 0; i < n; ++i) p.g(i) += step * r.normal();
    // Bounds move with the feasible point, keeping the problem feasible.
    VectorXd shift(n);
    for (int i = 0; i < n; ++i) shift(i) = 0.1 * step * r.normal();
    p.x0 += shift;
    const VectorXd cs = p.C * shift;
    for (int k = 0; k < m; ++k) {
      if (std::isfinite(p.lo(k))) p.lo(k) += cs(k);
      if (std::isfinite(p.hi(k))) p.hi(k) += cs(k);
    }
    p.xlo += shift;
    p.xhi += shift;
  }
}

// Scaling row i and its bounds by s > 0 leaves x unchanged and divides y_i by s.
RC_BOOST_PROP(invariant_under_positive_row_scaling, ()) {
  steepwalk::testing::print_rapidcheck_configuration();
  const int n = draw(1, 30);
  const int m = draw(1, 60);
  const Qp p = random_qp(draw_seed(), n, m);
  Qp q = p;
  VectorXd s(m);
  for (int k = 0; k < m; ++k) {
    s(k) = std::pow(10.0, *rc::gen::inRange(-3, 4));
    q.C.row(k) *= s(k);
    q.lo(k) *= s(k);  // ±inf stays ±inf
    q.hi(k) *= s(k);
  }
  qp::DenseSolver a(30, 60), b(30, 60);
  a.solve(p.view());
  b.solve(q.view());
  RC_LOG() << "original: " << a.result().message.data() << "\nscaled: " << b.result().message.data() << "\n";
  RC_ASSERT(a.result().status == qp::Status::kSolved);
  RC_ASSERT(b.result().status == qp::Status::kSolved);
  RC_ASSERT(rel_diff(b.x(), a.x()) <= 1e-9);
  // Multipliers need not be unique (degenerate vertices are generated on purpose), so instead of comparing y the
  // scaled-back multipliers s_i·y_i of the scaled problem must certify the original one.
  const VectorXd y_scaled_back = b.y().cwiseProduct(s);
  RC_ASSERT(qp::kkt_residuals(p.view(), b.x(), y_scaled_back, b.z()).max() <= 1e-9);
  const qp::testing::OracleVerdict oq = qp::testing::independent_optimality(q.view(), b.x(), b.y(), b.z());
  const qp::testing::OracleVerdict op = qp::testing::independent_optimality(p.view(), b.x(), y_scaled_back, b.z());
  RC_LOG() << "oracle (scaled): " << (oq.ok ? "ok" : oq.what) << "; (original): " << (op.ok ? "ok" : op.what) << "\n";
  RC_ASSERT(oq.ok);
  RC_ASSERT(op.ok);
}

// Permuting rows and variables permutes x accordingly.
RC_BOOST_PROP(invariant_under_permutation, ()) {
  steepwalk::testing::print_rapidcheck_configuration();
  const int n = draw(1, 30);
  const int m = draw(0, 60);
  const std::uint64_t seed = draw_seed();
  const Qp p = random_qp(seed, n, m);
  std::vector<int> pv(static_cast<std::size_t>(n)), pr(static_cast<std::size_t>(m));
  std::iota(pv.begin(), pv.end(), 0);
  std::iota(pr.begin(), pr.end(), 0);
  std::mt19937_64 rng(seed * 3 + 7);
  std::shuffle(pv.begin(), pv.end(), rng);
  std::shuffle(pr.begin(), pr.end(), rng);
  Qp q = p;  // variable j of q is variable pv[j] of p; row k of q is row pr[k] of p
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) q.H(i, j) = p.H(pv[i], pv[j]);
    q.g(i) = p.g(pv[i]);
    q.xlo(i) = p.xlo(pv[i]);
    q.xhi(i) = p.xhi(pv[i]);
  }
  for (int k = 0; k < m; ++k) {
    for (int j = 0; j < n; ++j) q.C(k, j) = p.C(pr[k], pv[j]);
    q.lo(k) = p.lo(pr[k]);
    q.hi(k) = p.hi(pr[k]);
  }
  qp::DenseSolver a(30, 60), b(30, 60);
  RC_ASSERT(a.solve(p.view()).status == qp::Status::kSolved);
  RC_ASSERT(b.solve(q.view()).status == qp::Status::kSolved);
  VectorXd x_back(n);
  for (int i = 0; i < n; ++i) x_back(pv[i]) = b.x()(i);
  RC_ASSERT(rel_diff(x_back, a.x()) <= 1e-9);
  const qp::testing::OracleVerdict o = qp::testing::independent_optimality(q.view(), b.x(), b.y(), b.z());
  RC_LOG() << "oracle: " << (o.ok ? "ok" : o.what) << "\n";
  RC_ASSERT(o.ok);
}
