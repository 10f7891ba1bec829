// Small hand-checkable problems for the dense QP solver: each answer below follows from the KKT conditions by hand
// (stated in the comment of each case), and every solve is also judged by the independent certificate.
#define BOOST_TEST_MODULE qp_solver_unit
#define BOOST_TEST_DYN_LINK
#include <boost/test/unit_test.hpp>

#include <steepwalk/qp/solver.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <ostream>

namespace steepwalk::qp {
// Boost.Test prints the operands of a failed comparison.
std::ostream& operator<<(std::ostream& os, Status s) { return os << status_name(s); }
std::ostream& operator<<(std::ostream& os, Side s) { return os << static_cast<int>(s); }
}  // namespace steepwalk::qp

namespace qp = steepwalk::qp;
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Data {
  MatrixXd H;
  VectorXd g;
  MatrixXd C;
  VectorXd lo, hi, xlo, xhi;
  Data(Eigen::Index n, Eigen::Index m)
      : H(MatrixXd::Identity(n, n)),
        g(VectorXd::Zero(n)),
        C(MatrixXd::Zero(m, n)),
        lo(VectorXd::Constant(m, -kInf)),
        hi(VectorXd::Constant(m, kInf)),
        xlo(VectorXd::Constant(n, -kInf)),
        xhi(VectorXd::Constant(n, kInf)) {}
  [[nodiscard]] qp::ProblemView view() const { return {H, g, C, lo, hi, xlo, xhi}; }
};

bool has_active(const qp::DenseSolver& s, int index, qp::Side side) {
  for (const qp::ActiveConstraint& a : s.active_set()) {
    if (a.index == index && a.side == side) return true;
  }
  return false;
}

void expect_certified(const qp::DenseSolver& s, const Data& d) {
  const qp::Result& r = s.result();
  BOOST_TEST(r.status == qp::Status::kSolved, "status " << qp::status_name(r.status) << ": " << r.message.data());
  // The stored certificate is the one an outside check computes.
  const qp::KktResiduals k = qp::kkt_residuals(d.view(), s.x(), s.y(), s.z());
  BOOST_TEST(k.max() <= 1e-9);
  BOOST_TEST(r.kkt.max() == k.max());
}

}  // namespace

BOOST_AUTO_TEST_CASE(status_names) {
  BOOST_TEST(std::string(qp::status_name(qp::Status::kSolved)) == "solved");
  BOOST_TEST(std::string(qp::status_name(qp::Status::kSolvedInaccurate)) == "solved-inaccurate");
  BOOST_TEST(std::string(qp::status_name(qp::Status::kPrimalInfeasible)) == "primal-infeasible");
  BOOST_TEST(std::string(qp::status_name(qp::Status::kUnbounded)) == "unbounded");
  BOOST_TEST(std::string(qp::status_name(qp::Status::kNonConvex)) == "non-convex");
  BOOST_TEST(std::string(qp::status_name(qp::Status::kMaxIterations)) == "max-iterations");
  BOOST_TEST(std::string(qp::status_name(qp::Status::kInvalidInput)) == "invalid-input");
  BOOST_TEST(std::string(qp::status_name(static_cast<qp::Status>(42))) == "unknown");
}

// min x0² + 2x1² − 2x0 − 4x1: stationarity 2x0 − 2 = 0, 4x1 − 4 = 0 → x = (1, 1), f = −3.
BOOST_AUTO_TEST_CASE(unconstrained) {
  Data d(2, 0);
  d.H << 2, 0, 0, 4;
  d.g << -2, -4;
  qp::DenseSolver s(2, 0);
  s.solve(d.view());
  expect_certified(s, d);
  BOOST_TEST(std::abs(s.x()(0) - 1.0) < 1e-14);
  BOOST_TEST(std::abs(s.x()(1) - 1.0) < 1e-14);
  BOOST_TEST(std::abs(s.result().objective + 3.0) < 1e-14);
  BOOST_TEST(s.result().active_count == 0);
  BOOST_TEST(s.result().outer_iterations == 0);
  BOOST_TEST(s.y().size() == 0);
}

// Same objective with x0 ≤ 0.5: x = (0.5, 1), z0 = −(2·0.5 − 2) = 1 > 0 (upper side).
BOOST_AUTO_TEST_CASE(one_active_bound) {
  Data d(2, 0);
  d.H << 2, 0, 0, 4;
  d.g << -2, -4;
  d.xhi(0) = 0.5;
  qp::DenseSolver s(2, 0);
  s.solve(d.view());
  expect_certified(s, d);
  BOOST_TEST(std::abs(s.x()(0) - 0.5) < 1e-14);
  BOOST_TEST(std::abs(s.x()(1) - 1.0) < 1e-14);
  BOOST_TEST(std::abs(s.z()(0) - 1.0) < 1e-13);
  BOOST_TEST(s.z()(1) == 0.0);
  BOOST_TEST(s.result().active_count == 1);
  // With m = 0 the bound on x0 is constraint index m + 0 = 0.
  BOOST_TEST(s.active_set().size() == 1u);
  BOOST_TEST(s.active_set()[0].index == 0);
  BOOST_TEST(s.active_set()[0].side == qp::Side::kUpper);
}

// min ½‖x‖² s.t. x0 + x1 = 2: x = (1, 1); x + Cᵀy = 0 → y = −1.
BOOST_AUTO_TEST_CASE(equality) {
  Data d(2, 1);
  d.C << 1, 1;
  d.lo << 2;
  d.hi << 2;
  qp::DenseSolver s(2, 1);
  s.solve(d.view());
  expect_certified(s, d);
  BOOST_TEST(std::abs(s.x()(0) - 1.0) < 1e-14);
  BOOST_TEST(std::abs(s.x()(1) - 1.0) < 1e-14);
  BOOST_TEST(std::abs(s.y()(0) + 1.0) < 1e-14);
  BOOST_TEST(has_active(s, 0, qp::Side::kEquality));
}

// min ½‖x − c‖² s.t. 0 ≤ x0 + x1 ≤ 1 (g = −c). c = (2, 2): upper side, x = (½, ½), x − c + y·1 = 0 → y = 1.5.
// c = (−2, −2): lower side, x = (0, 0), y = −2.
BOOST_AUTO_TEST_CASE(two_sided_row_each_side) {
  Data d(2, 1);
  d.C << 1, 1;
  d.lo << 0;
  d.hi << 1;
  qp::DenseSolver s(2, 1);

  d.g << -2, -2;
  s.solve(d.view());
  expect_certified(s, d);
  BOOST_TEST(std::abs(s.x()(0) - 0.5) < 1e-14);
  BOOST_TEST(std::abs(s.y()(0) - 1.5) < 1e-14);
  BOOST_TEST(has_active(s, 0, qp::Side::kUpper));
  BOOST_TEST(s.result().active_count == 1);

  d.g << 2, 2;
  s.solve(d.view());
  expect_certified(s, d);
  BOOST_TEST(std::abs(s.x()(0)) < 1e-14);
  BOOST_TEST(std::abs(s.x()(1)) < 1e-14);
  BOOST_TEST(std::abs(s.y()(0) + 2.0) < 1e-14);
  BOOST_TEST(has_active(s, 0, qp::Side::kLower));

  // Inside the band nothing is active.
  d.g << -0.25, -0.25;
  s.solve(d.view());
  expect_certified(s, d);
  BOOST_TEST(s.result().active_count == 0);
  BOOST_TEST(s.y()(0) == 0.0);
}

// HS21 (Maros–Mészáros): min 0.01x0² + x1² s.t. 10x0 − x1 ≥ 10, 2 ≤ x0 ≤ 50, −50 ≤ x1 ≤ 50.
// x = (2, 0): x0 at its lower bound (z0 = −0.04), the row inactive (20 > 10); f = 0.04 (−99.96 with c0 = −100).
BOOST_AUTO_TEST_CASE(hs21) {
  Data d(2, 1);
  d.H << 0.02, 0, 0, 2;
  d.C << 10, -1;
  d.lo << 10;
  d.xlo << 2, -50;
  d.xhi << 50, 50;
  qp::DenseSolver s(2, 1);
  s.solve(d.view());
  expect_certified(s, d);
  BOOST_TEST(std::abs(s.x()(0) - 2.0) < 1e-14);
  BOOST_TEST(std::abs(s.x()(1)) < 1e-14);
  BOOST_TEST(std::abs(s.result().objective - 0.04) < 1e-14);
  BOOST_TEST(std::abs(s.z()(0) + 0.04) < 1e-14);
  BOOST_TEST(has_active(s, 1 + 0, qp::Side::kLower));  // bound on x0 is index m + 0 = 1
}

// x ≥ 1 (bound) and x ≤ 0 (row): infeasible. Certificate: z = −1 (on xlo = 1), y = +1 (on hi = 0):
// Cᵀy + z = 0 and y·hi + z·xlo = −1 < 0.
BOOST_AUTO_TEST_CASE(infeasible_pair) {
  Data d(1, 1);
  d.C << 1;
  d.hi << 0;
  d.xlo << 1;
  qp::DenseSolver s(1, 1);
  const qp::Result& r = s.solve(d.view());
  BOOST_TEST(r.status == qp::Status::kPrimalInfeasible, r.message.data());
  const qp::FarkasCheck fc = qp::check_farkas(d.view(), s.y(), s.z());
  BOOST_TEST(fc.valid, "residual " << fc.residual << " gap " << fc.gap << " wrong " << fc.wrong_sign);
  BOOST_TEST(s.y()(0) > 0.0);
  BOOST_TEST(s.z()(0) < 0.0);
  BOOST_TEST(std::isfinite(s.x()(0)));
  BOOST_TEST(std::strstr(r.message.data(), "primal-infeasible") != nullptr);
}

// The same contradiction (x1 ≥ 1 and x1 ≤ 0, as rows) next to a row 1e11·x0 ≤ 1e11 that the optimum holds at its
// bound, for every instantiation. A single primal scale 1 + ‖Cx‖ = 1e11 had certified x = (1, 1) as "solved"
// (violation 1, relative 1e-11), and a Farkas gap divided by the largest bound 1e11 had lost the true certificate.
BOOST_AUTO_TEST_CASE(infeasible_pair_next_to_a_huge_row) {
  Data d(2, 3);
  d.g << -10, 0;
  d.C << 1e11, 0, 0, 1, 0, 1;
  d.hi << 1e11, kInf, 0;
  d.lo << -kInf, 1, -kInf;
  const auto check = [&](auto& s, const char* which) {
    const qp::Result& r = s.solve(d.view());
    BOOST_TEST(r.status == qp::Status::kPrimalInfeasible, which << ": " << r.message.data());
    const qp::FarkasCheck fc = qp::check_farkas(d.view(), s.y(), s.z());
    BOOST_TEST(fc.valid, which << ": residual " << fc.residual << " gap " << fc.gap << " wrong " << fc.wrong_sign);
    // The point the old scale accepted is far from feasible under the per-row scale: 1/(1 + max(1, 1)).
    const qp::KktResiduals k = qp::kkt_residuals(d.view(), VectorXd::Ones(2), VectorXd::Zero(3), VectorXd::Zero(2));
    BOOST_TEST(k.primal == 0.5);
  };
  qp::DenseSolver dense(2, 3);
  check(dense, "Solver<Dynamic>");
  qp::Solver<9, 15> fixed(2, 3);
  check(fixed, "Solver<9,15>");
}

// Two equal equalities are consistent (x0 + x1 = 2 twice); 2x0 + 2x1 = 5 contradicts them.
BOOST_AUTO_TEST_CASE(dependent_equalities) {
  Data d(2, 2);
  d.C << 1, 1, 1, 1;
  d.lo << 2, 2;
  d.hi << 2, 2;
  qp::DenseSolver s(2, 2);
  s.solve(d.view());
  expect_certified(s, d);
  BOOST_TEST(std::abs(s.x()(0) - 1.0) < 1e-14);

  d.C << 1, 1, 2, 2;
  d.lo << 2, 5;
  d.hi << 2, 5;
  const qp::Result& r = s.solve(d.view());
  BOOST_TEST(r.status == qp::Status::kPrimalInfeasible, r.message.data());
  BOOST_TEST(qp::check_farkas(d.view(), s.y(), s.z()).valid);
}

// Semidefinite: min ½x0² + x1 s.t. x1 ≥ −1 (H = diag(1, 0), no Cholesky factor): x = (0, −1), z1 = −1.
BOOST_AUTO_TEST_CASE(semidefinite) {
  Data d(2, 0);
  d.H << 1, 0, 0, 0;
  d.g << 0, 1;
  d.xlo(1) = -1;
  qp::DenseSolver s(2, 0);
  s.solve(d.view());
  expect_certified(s, d);
  BOOST_TEST(std::abs(s.x()(0)) < 1e-12);
  BOOST_TEST(std::abs(s.x()(1) + 1.0) < 1e-12);
  BOOST_TEST(std::abs(s.z()(1) + 1.0) < 1e-12);
  BOOST_TEST(s.result().outer_iterations >= 1);
}

// An LP in disguise (H = 0): min −x0 − x1 s.t. x0 + 2x1 ≤ 4, 3x0 + x1 ≤ 6, x ≥ 0 → vertex (1.6, 1.2), f = −2.8.
BOOST_AUTO_TEST_CASE(linear_program) {
  Data d(2, 2);
  d.H.setZero();
  d.g << -1, -1;
  d.C << 1, 2, 3, 1;
  d.hi << 4, 6;
  d.xlo << 0, 0;
  qp::DenseSolver s(2, 2);
  s.solve(d.view());
  expect_certified(s, d);
  BOOST_TEST(std::abs(s.x()(0) - 1.6) < 1e-10);
  BOOST_TEST(std::abs(s.x()(1) - 1.2) < 1e-10);
  BOOST_TEST(std::abs(s.result().objective + 2.8) < 1e-10);
}

// Unbounded: min ½x0² − x1 with x1 free above: the ray d = (0, 1) has H d = 0, gᵀd = −1.
BOOST_AUTO_TEST_CASE(unbounded_ray) {
  Data d(2, 1);
  d.H << 1, 0, 0, 0;
  d.g << 0, -1;
  d.C << 1, -1;  // x0 − x1 ≤ 3: recedes along (0, 1)
  d.hi << 3;
  d.xlo << -1, -1;
  qp::DenseSolver s(2, 1);
  const qp::Result& r = s.solve(d.view());
  BOOST_TEST(r.status == qp::Status::kUnbounded, r.message.data());
  const qp::RayCheck rc = qp::check_unbounded_ray(d.view(), s.direction());
  BOOST_TEST(rc.valid, "curvature " << rc.curvature << " descent " << rc.descent << " recession " << rc.recession);
  BOOST_TEST(s.direction()(1) > 0.0);
  BOOST_TEST(std::abs(s.direction()(0)) < 1e-9 * std::abs(s.direction()(1)));
  BOOST_TEST(s.x().allFinite());
}

// Indefinite H = diag(1, −3.2): non-convex with the eigenvalue −3.2 in the result and the message.
BOOST_AUTO_TEST_CASE(non_convex) {
  Data d(2, 0);
  d.H << 1, 0, 0, -3.2;
  qp::DenseSolver s(2, 0);
  const qp::Result& r = s.solve(d.view());
  BOOST_TEST(r.status == qp::Status::kNonConvex, r.message.data());
  BOOST_TEST(std::abs(r.min_eigenvalue + 3.2) < 1e-12);
  BOOST_TEST(std::string(r.message.data()).find("-3.2") != std::string::npos, r.message.data());
  BOOST_TEST(s.x().allFinite());
  // A rotated copy has the same spectrum: the eigenvalue is not just a diagonal entry.
  const double c = std::cos(0.3), sn = std::sin(0.3);
  MatrixXd Q(2, 2);
  Q << c, -sn, sn, c;
  d.H = Q * d.H * Q.transpose();
  d.H = 0.5 * (d.H + d.H.transpose()).eval();
  s.solve(d.view());
  BOOST_TEST(s.result().status == qp::Status::kNonConvex);
  BOOST_TEST(std::abs(s.result().min_eigenvalue + 3.2) < 1e-12);
}

// An iteration limit of 1 cannot finish a problem that needs three additions.
BOOST_AUTO_TEST_CASE(max_iterations) {
  Data d(3, 0);
  d.g << -1, -1, -1;
  d.xhi << 0, 0, 0;
  qp::Settings st;
  st.max_iterations = 1;
  qp::DenseSolver s(3, 0, st);
  const qp::Result& r = s.solve(d.view());
  BOOST_TEST(r.status == qp::Status::kMaxIterations, r.message.data());
  BOOST_TEST(s.x().allFinite());
  qp::DenseSolver unlimited(3, 0);
  unlimited.solve(d.view());
  expect_certified(unlimited, d);
  BOOST_TEST(unlimited.result().iterations == 3);
}

// Warm start from a given active set: the same answer as cold, with no more iterations than the set size.
BOOST_AUTO_TEST_CASE(set_active_set_warm_start) {
  Data d(2, 1);
  d.C << 1, 1;
  d.lo << 0;
  d.hi << 1;
  d.g << -2, -2;
  qp::DenseSolver s(2, 1);
  const qp::ActiveConstraint seed[] = {{0, qp::Side::kUpper}, {7, qp::Side::kLower}};  // 7: out of range, ignored
  s.set_active_set(seed);
  const qp::Result& r = s.solve(d.view(), true);
  expect_certified(s, d);
  BOOST_TEST(r.warm_started);
  BOOST_TEST(r.iterations == 1);
  BOOST_TEST(std::abs(s.x()(0) - 0.5) < 1e-14);
  // A wrong seed (lower side) is dropped and the answer is still the optimum.
  const qp::ActiveConstraint wrong[] = {{0, qp::Side::kLower}};
  s.set_active_set(wrong);
  s.solve(d.view(), true);
  expect_certified(s, d);
  BOOST_TEST(std::abs(s.x()(0) - 0.5) < 1e-14);
  s.reset();
  BOOST_TEST(!s.solve(d.view(), true).warm_started);
}

BOOST_AUTO_TEST_CASE(fixed_size_instantiations) {
  Eigen::MatrixXd H = Eigen::MatrixXd::Identity(12, 12);
  Eigen::VectorXd g = Eigen::VectorXd::LinSpaced(12, -1.0, 1.0);
  Eigen::MatrixXd C = Eigen::MatrixXd::Ones(1, 12);
  Eigen::VectorXd lo = Eigen::VectorXd::Constant(1, 1.0), hi = Eigen::VectorXd::Constant(1, kInf);
  Eigen::VectorXd xlo = Eigen::VectorXd::Constant(12, -kInf), xhi = Eigen::VectorXd::Constant(12, kInf);
  qp::FixedSolver12x20 s4;
  BOOST_TEST(s4.max_n() == 12);
  BOOST_TEST(s4.max_m() == 20);
  s4.solve({H, g, C, lo, hi, xlo, xhi});
  BOOST_TEST(s4.result().status == qp::Status::kSolved);
  // Σx = 1 is active: x = −g + t·1 with 12t = 1 (Σg = 0).
  BOOST_TEST((s4.x() - (-g + Eigen::VectorXd::Constant(12, 1.0 / 12))).lpNorm<Eigen::Infinity>() < 1e-14);
  qp::FixedSolver9x15 s3;
  s3.solve({H.topLeftCorner(9, 9), g.head(9), C.leftCols(9), lo, hi, xlo.head(9), xhi.head(9)});
  BOOST_TEST(s3.result().status == qp::Status::kSolved);
  BOOST_TEST(s3.x().size() == 9);
  // Moving keeps the workspace.
  qp::FixedSolver9x15 moved(std::move(s3));
  BOOST_TEST(moved.x().size() == 9);
}

BOOST_AUTO_TEST_CASE(constructor_validation) {
  BOOST_CHECK_THROW(qp::DenseSolver(0, 1), std::invalid_argument);
  BOOST_CHECK_THROW(qp::DenseSolver(2, -1), std::invalid_argument);
  BOOST_CHECK_THROW(qp::FixedSolver12x20(13, 20), std::invalid_argument);
  BOOST_CHECK_THROW(qp::FixedSolver9x15(9, 16), std::invalid_argument);
  qp::Settings bad;
  bad.kkt_tolerance = -1.0;
  try {
    qp::DenseSolver s(2, 2, bad);
    BOOST_TEST(false, "expected std::invalid_argument");
  } catch (const std::invalid_argument& e) {
    BOOST_TEST(std::string(e.what()).find("kkt_tolerance") != std::string::npos, e.what());
  }
  try {
    qp::FixedSolver12x20 s(13, 20);
  } catch (const std::invalid_argument& e) {
    BOOST_TEST(std::string(e.what()).find("max_n = 13") != std::string::npos, e.what());
  }
}

// A degenerate vertex: seven rows through x* = (0.1, 0.7, 0.3) in three dimensions, two of them sums of others,
// bounds computed in floating point (so dependent rows disagree with the face by round-off). g = −H x* − Σ C_i
// puts the optimum at x* with positive multipliers on all rows, which admits many multiplier vectors.
BOOST_AUTO_TEST_CASE(degenerate_vertex) {
  Data d(3, 7);
  d.H << 2, 0.5, 0, 0.5, 1, 0.1, 0, 0.1, 3;
  d.C << 0.1, 0.3, 0.7,  //
      0.7, 0.2, 0.1,     //
      0.3, 0.9, 0.2,     //
      0.8, 0.5, 0.8,     // row 0 + row 1
      0.4, 1.2, 0.9,     // row 0 + row 2
      1.0, 0.1, 0.3,     //
      0.2, 0.2, 0.2;
  const VectorXd xs = (VectorXd(3) << 0.1, 0.7, 0.3).finished();
  d.hi = d.C * xs;
  d.g = -d.H * xs - d.C.colwise().sum().transpose();
  qp::DenseSolver s(3, 7);
  s.solve(d.view());
  expect_certified(s, d);
  BOOST_TEST((s.x() - xs).lpNorm<Eigen::Infinity>() < 1e-12);
  BOOST_TEST(s.result().active_count <= 3);
  // Warm from the full (over-determined) set of rows: dependent ones are skipped, the answer is the same.
  std::vector<qp::ActiveConstraint> all;
  for (int k = 0; k < 7; ++k) all.push_back({k, qp::Side::kUpper});
  s.set_active_set(all);
  s.solve(d.view(), true);
  expect_certified(s, d);
  BOOST_TEST((s.x() - xs).lpNorm<Eigen::Infinity>() < 1e-12);
}
