// Degenerate vertices (SW-QP-100, fuzz finding grf_all_fmax_zero_nonfinite_x): problems whose optimum x* is known by
// construction and where more constraints are active at x* than the face can carry — rows that are linear
// combinations of other active rows, duplicated and negated rows, bounds that pin a variable (lo = hi), equality rows
// repeated by bounds, rows active with a zero multiplier. Every instantiation (dynamic, and <12,20> / <9,15> with
// and without the fast path), cold and warm, must certify the optimum (kkt ≤ 1e-9) and find x*; no status may carry
// a non-finite vector; the iteration limit is never exceeded.
//
// Construction: H = MᵀM/n + 0.5 I (strictly convex, so x* is the unique optimum), rows and bounds placed at x*
// (active) or away from it (inactive), multipliers (y, z) of the right sign on the active ones, and g chosen so that
// Hx* + g + Cᵀy + z = 0: x* then satisfies the KKT conditions.
#define BOOST_TEST_MODULE qp_solver_degenerate
#define BOOST_TEST_DYN_LINK
#include <boost/test/unit_test.hpp>

#include <property.hpp>
#include "qp_oracle.hpp"
#include "qp_random.hpp"
#include <steepwalk/qp/qp_file.hpp>
#include <steepwalk/qp/solver.hpp>

#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace qp = steepwalk::qp;
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kTol = 1e-9;

// A problem with its optimum by construction in xstar.
using Qp = qp::Problem;

using qp::testing::Gen;

// n variables, m rows; `mult_scale` sets the size of the multipliers (and so of g) against H·x* (the GRF problems
// have |g| ≈ 1e4 with H ≈ 10: the round-off in x is then far above the feasibility tolerance of a unit problem).
Qp degenerate_qp(std::uint64_t seed, int n, int m, double mult_scale) {
  Gen r(seed);
  Qp p;
  p.H = qp::testing::random_spd(r, n, 0.5);
  VectorXd& x_star = p.xstar.emplace(n);
  // A quarter of the optima sit at the origin with all data zero there (the finding: f_min = f_max = 0).
  const bool at_origin = r.integer(0, 3) == 0;
  for (int i = 0; i < n; ++i) x_star(i) = at_origin ? 0.0 : r.uniform(-2.0, 2.0);
  p.C.setZero(m, n);
  p.lo = VectorXd::Constant(m, -kInf);
  p.hi = VectorXd::Constant(m, kInf);
  VectorXd y = VectorXd::Zero(m);
  VectorXd z = VectorXd::Zero(n);
  // Multiplier of an active side: zero one time in five (weakly active), else positive.
  const auto lambda = [&]() { return r.integer(0, 4) == 0 ? 0.0 : mult_scale * r.uniform(0.1, 1.0); };
  for (int k = 0; k < m; ++k) {
    // Rows after the first few repeat earlier ones: dependent at x* by construction.
    const int kind = k < 2 ? r.integer(0, 1) : r.integer(0, 5);
    switch (kind) {
      case 0:  // a fresh random row
      case 1:
        for (int j = 0; j < n; ++j) p.C(k, j) = r.integer(0, 2) == 0 ? 0.0 : r.normal();
        break;
      case 2: {  // a linear combination of two earlier rows
        const int a = r.integer(0, k - 1), b = r.integer(0, k - 1);
        p.C.row(k) = r.normal() * p.C.row(a) + r.normal() * p.C.row(b);
        break;
      }
      case 3:  // a scaled or negated copy
        p.C.row(k) = (r.integer(0, 1) == 0 ? -1.0 : 1.0) * r.uniform(0.5, 3.0) * p.C.row(r.integer(0, k - 1));
        break;
      case 4:  // a unit row: repeats a variable bound
        p.C(k, r.integer(0, n - 1)) = 1.0;
        break;
      default:  // the sum of two unit rows
        p.C(k, r.integer(0, n - 1)) += 1.0;
        p.C(k, r.integer(0, n - 1)) += 1.0;
        break;
    }
    const double v = p.C.row(k).dot(x_star);
    switch (r.integer(0, 5)) {
      case 0:  // active lower side (y ≤ 0), upper side away or absent
        p.lo(k) = v;
        p.hi(k) = r.integer(0, 1) == 0 ? kInf : v + r.uniform(0.1, 1.0);
        y(k) = -lambda();
        break;
      case 1:  // active upper side (y ≥ 0)
        p.hi(k) = v;
        p.lo(k) = r.integer(0, 1) == 0 ? -kInf : v - r.uniform(0.1, 1.0);
        y(k) = lambda();
        break;
      case 2:  // equality, multiplier of either sign
        p.lo(k) = p.hi(k) = v;
        y(k) = (r.integer(0, 1) == 0 ? -1.0 : 1.0) * lambda();
        break;
      case 3:  // equality with a zero multiplier (holds without being needed)
        p.lo(k) = p.hi(k) = v;
        break;
      default:  // inactive
        p.lo(k) = v - r.uniform(0.1, 1.0);
        p.hi(k) = r.integer(0, 1) == 0 ? kInf : v + r.uniform(0.1, 1.0);
        break;
    }
  }
  p.xlo = VectorXd::Constant(n, -kInf);
  p.xhi = VectorXd::Constant(n, kInf);
  for (int j = 0; j < n; ++j) {
    const double v = x_star(j);
    switch (r.integer(0, 5)) {
      case 0:  // pinned: xlo = xhi
        p.xlo(j) = p.xhi(j) = v;
        z(j) = (r.integer(0, 1) == 0 ? -1.0 : 1.0) * lambda();
        break;
      case 1:
        p.xlo(j) = v;
        z(j) = -lambda();
        break;
      case 2:
        p.xhi(j) = v;
        p.xlo(j) = r.integer(0, 1) == 0 ? -kInf : v - 1.0;
        z(j) = lambda();
        break;
      case 3:
        p.xlo(j) = v - r.uniform(0.1, 1.0);
        p.xhi(j) = v + r.uniform(0.1, 1.0);
        break;
      default:
        break;  // free
    }
  }
  // Stationarity at x*: Hx* + g + Cᵀy + z = 0.
  p.g = -(p.H * x_star + p.C.transpose() * y + z);
  return p;
}

// A GRF-shaped problem (paper eq. 6-8) with f_min = f_max = 0 on every foot: x = 0 is the optimum and at each foot
// the normal-force equality and all four pyramid rows are active, three normals in three dimensions.
Qp grf_all_feet_unloaded(std::uint64_t seed) {
  Gen r(seed);
  Qp p;
  const int n = 12, m = 20;
  Eigen::Matrix<double, 6, 12> A = Eigen::Matrix<double, 6, 12>::Zero();
  p.C.setZero(m, n);
  p.lo.setZero(m);
  p.hi.setZero(m);
  const double mu = r.uniform(0.2, 1.2);
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3d pos(((i & 2) ? -0.37 : 0.37) + 0.1 * r.normal(), ((i & 1) ? -0.2 : 0.2) + 0.1 * r.normal(),
                              -0.6 + 0.05 * r.normal());
    Eigen::Vector3d nrm(0.3 * r.normal(), 0.3 * r.normal(), 1.0);
    nrm.normalize();
    Eigen::Vector3d t1 = Eigen::Vector3d::UnitX() - nrm.x() * nrm;
    t1.normalize();
    const Eigen::Vector3d t2 = nrm.cross(t1);
    A.block<3, 3>(0, 3 * i).setIdentity();
    Eigen::Matrix3d px;
    px << 0, -pos.z(), pos.y(), pos.z(), 0, -pos.x(), -pos.y(), pos.x(), 0;
    A.block<3, 3>(3, 3 * i) = px;
    const std::array<Eigen::Vector3d, 4> rows = {t1 - mu * nrm, -t1 - mu * nrm, t2 - mu * nrm, -t2 - mu * nrm};
    for (int k = 0; k < 4; ++k) {
      p.C.block<1, 3>(5 * i + k, 3 * i) = rows[static_cast<std::size_t>(k)].transpose();
      p.lo(5 * i + k) = -kInf;
    }
    p.C.block<1, 3>(5 * i + 4, 3 * i) = nrm.transpose();
  }
  Eigen::Matrix<double, 6, 1> b;
  b << 100.0 * r.normal(), 100.0 * r.normal(), 833.8 + 100.0 * r.normal(), 50.0 * r.normal(), 50.0 * r.normal(),
      20.0 * r.normal();
  const Eigen::Matrix<double, 6, 1> s_w = (Eigen::Matrix<double, 6, 1>() << 5, 5, 10, 10, 10, 10).finished();
  p.H = A.transpose() * s_w.asDiagonal() * A + std::pow(10.0, -r.integer(0, 6)) * MatrixXd::Identity(n, n);
  p.H = 0.5 * (p.H + p.H.transpose()).eval();
  p.g = -(A.transpose() * (s_w.asDiagonal() * b));
  p.xlo = VectorXd::Constant(n, -kInf);
  p.xhi = VectorXd::Constant(n, kInf);
  p.xstar = VectorXd::Zero(n);
  return p;
}

std::uint64_t draw_seed() { return *rc::gen::arbitrary<std::uint64_t>(); }
int draw(int lo, int hi) { return *rc::gen::inRange(lo, hi + 1); }

// Solve cold then warm with solver s; both must certify x*.
template <class S>
void check_certified(S& s, const Qp& p, const char* label) {
  // ‖x − x*‖ ≤ √(ε·cond)·(1 + ‖x*‖)-ish for an ε-KKT point; cond(H) ≤ (λ_max)/0.5 here.
  const double lmax = p.H.cwiseAbs().rowwise().sum().maxCoeff();
  const double x_tol = 1e-6 * std::sqrt(1.0 + lmax) * (1.0 + p.xstar->lpNorm<Eigen::Infinity>());
  for (const bool warm : {false, true}) {
    const qp::Result& r = s.solve(p.view(), warm);
    RC_LOG() << label << (warm ? " warm: " : " cold: ") << qp::status_name(r.status) << ", " << r.iterations
             << " iterations, fast path " << r.fast_path << ": " << r.message.data() << "\n";
    RC_ASSERT(s.x().allFinite());
    RC_ASSERT(s.y().allFinite());
    RC_ASSERT(s.z().allFinite());
    RC_ASSERT(r.status == qp::Status::kSolved);
    RC_ASSERT(r.kkt.max() <= kTol);
    RC_ASSERT(qp::kkt_residuals(p.view(), s.x(), s.y(), s.z()).max() <= kTol);
    RC_ASSERT((s.x() - *p.xstar).template lpNorm<Eigen::Infinity>() <= x_tol);
    // SW-QP-130: the independent oracle on the same answer (the KKT conditions on its own scales; the active set
    // re-solved where its system is not singular).
    const qp::testing::OracleVerdict o = qp::testing::independent_optimality(p.view(), s.x(), s.y(), s.z());
    RC_LOG() << "oracle: " << (o.ok ? "ok" : o.what) << " (active set re-solved " << o.active_set_checked << ")\n";
    RC_ASSERT(o.ok);
  }
}

void check_all_solvers(const Qp& p) {
  const int n = static_cast<int>(p.g.size()), m = static_cast<int>(p.lo.size());
  qp::DenseSolver dense(12, 20);
  check_certified(dense, p, "dense");
  for (const bool fast : {true, false}) {
    qp::Settings st;
    st.use_fast_path = fast;
    if (n == 12 && m == 20) {
      qp::FixedSolver12x20 s(12, 20, st);
      check_certified(s, p, fast ? "<12,20>" : "<12,20> general");
    }
    if (n <= 9 && m <= 15) {
      qp::FixedSolver9x15 s(9, 15, st);
      check_certified(s, p, fast ? "<9,15>" : "<9,15> general");
    }
  }
}

}  // namespace

// SW-QP-100: optima at degenerate vertices (dependent active rows, pinned bounds, equalities repeated by bounds) are
// certified by every instantiation, cold and warm, and equal x*.
RC_BOOST_PROP(degenerate_vertices_are_certified, ()) {
  steepwalk::testing::print_rapidcheck_configuration();
  // One case in three at exactly the fixed solvers' sizes (so that the fast path sees it).
  const int shape = draw(0, 2);
  const int n = shape == 0 ? 12 : (shape == 1 ? 9 : draw(1, 12));
  const int m = shape == 0 ? 20 : (shape == 1 ? 15 : draw(0, 20));
  const double mult_scale = std::pow(10.0, draw(0, 4));
  const Qp p = degenerate_qp(draw_seed(), n, m, mult_scale);
  RC_LOG() << "n=" << n << " m=" << m << " multiplier scale " << mult_scale << "\n";
  check_all_solvers(p);
}

// SW-QP-100: the GRF problem with every foot unloaded (f_min = f_max = 0, the fuzz finding's family).
RC_BOOST_PROP(grf_with_all_feet_unloaded_is_certified, ()) {
  steepwalk::testing::print_rapidcheck_configuration();
  check_all_solvers(grf_all_feet_unloaded(draw_seed()));
}

// SW-QP-101: Settings::max_iterations is a hard limit: no solve reports more iterations, and every status carries
// finite vectors.
RC_BOOST_PROP(iteration_limit_is_never_exceeded, ()) {
  steepwalk::testing::print_rapidcheck_configuration();
  const int limit = draw(1, 12);
  const int shape = draw(0, 1);
  const Qp p = shape == 0 ? grf_all_feet_unloaded(draw_seed()) : degenerate_qp(draw_seed(), 12, 20, 100.0);
  qp::Settings st;
  st.max_iterations = limit;
  qp::DenseSolver dense(12, 20, st);
  qp::FixedSolver12x20 fixed(12, 20, st);
  for (const bool warm : {false, true}) {
    const qp::Result& rd = dense.solve(p.view(), warm);
    RC_LOG() << "limit " << limit << " dense: " << rd.message.data() << "\n";
    RC_ASSERT(rd.iterations <= limit);
    RC_ASSERT(rd.status == qp::Status::kSolved || rd.status == qp::Status::kSolvedInaccurate ||
              rd.status == qp::Status::kMaxIterations);
    RC_ASSERT(dense.x().allFinite() && dense.y().allFinite() && dense.z().allFinite());
    const qp::Result& rf = fixed.solve(p.view(), warm);
    RC_LOG() << "limit " << limit << " <12,20>: " << rf.message.data() << "\n";
    RC_ASSERT(rf.iterations <= limit);
    RC_ASSERT(fixed.x().allFinite() && fixed.y().allFinite() && fixed.z().allFinite());
    // kMaxIterations only when the limit was used up.
    if (rd.status == qp::Status::kMaxIterations) RC_ASSERT(rd.iterations == limit);
    if (rf.status == qp::Status::kMaxIterations) RC_ASSERT(rf.iterations == limit);
  }
}

// SW-QP-101: a limit of 3 on a problem with 4 equalities stops after 3 (the report that prompted the check).
BOOST_AUTO_TEST_CASE(limit_of_three_with_four_equalities) {
  Qp p = grf_all_feet_unloaded(7);
  qp::Settings st;
  st.max_iterations = 3;
  qp::FixedSolver12x20 s(12, 20, st);
  const qp::Result& r = s.solve(p.view());
  BOOST_TEST(r.iterations == 3);
  BOOST_TEST(static_cast<int>(r.status) == static_cast<int>(qp::Status::kMaxIterations));
  BOOST_TEST(s.x().allFinite());
  // With the automatic limit the same problem is certified at x = 0.
  qp::FixedSolver12x20 s2(12, 20);
  const qp::Result& r2 = s2.solve(p.view());
  BOOST_TEST(static_cast<int>(r2.status) == static_cast<int>(qp::Status::kSolved));
  BOOST_TEST(s2.x().lpNorm<Eigen::Infinity>() <= 1e-9);
}

// SW-QP-100: the fuzz finding itself (fuzz/corpus/fuzz_qp/grf_all_fmax_zero_degenerate, decoded): both problems of
// the file, every instantiation, cold and warm, are certified at x = 0. Before the fix: solved-inaccurate with
// kkt = 1, and 2 600 iterations ending in max-iterations for the second problem.
BOOST_AUTO_TEST_CASE(fuzz_finding_grf_all_fmax_zero) {
  const std::vector<qp::Problem> problems = qp::read_qp_file(STEEPWALK_DEGENERATE_QP);
  BOOST_TEST_REQUIRE(problems.size() == 2U);
  for (const qp::Problem& p : problems) {
    for (const bool fast : {true, false}) {
      qp::Settings st;
      st.use_fast_path = fast;
      qp::FixedSolver12x20 fixed(12, 20, st);
      qp::DenseSolver dense(12, 20, st);
      for (const bool warm : {false, true}) {
        const qp::Result& rf = fixed.solve(p.view(), warm);
        BOOST_TEST_INFO(p.name << " <12,20> fast " << fast << " warm " << warm << ": " << rf.message.data());
        BOOST_TEST(static_cast<int>(rf.status) == static_cast<int>(qp::Status::kSolved));
        BOOST_TEST(rf.kkt.max() <= kTol);
        BOOST_TEST(fixed.x().lpNorm<Eigen::Infinity>() <= 1e-9);
        const qp::Result& rd = dense.solve(p.view(), warm);
        BOOST_TEST_INFO(p.name << " dense warm " << warm << ": " << rd.message.data());
        BOOST_TEST(static_cast<int>(rd.status) == static_cast<int>(qp::Status::kSolved));
        BOOST_TEST(rd.kkt.max() <= kTol);
        BOOST_TEST(dense.x().lpNorm<Eigen::Infinity>() <= 1e-9);
      }
    }
  }
}
