// solve() allocates nothing — on every path (cold, warm, semidefinite with outer iterations, infeasible, unbounded,
// non-convex, invalid input) and for all three instantiations. AllocationGuard counts operator new/delete
// everywhere and malloc/free in builds without sanitizers, and switches on Eigen's runtime no-malloc assertion.
#define BOOST_TEST_MODULE qp_solver_no_alloc
#define BOOST_TEST_DYN_LINK
#include <boost/test/unit_test.hpp>

#include <alloc_guard.hpp>
#include <steepwalk/qp/solver.hpp>

#include <limits>
#include <ostream>
#include <string>
#include <vector>

namespace steepwalk::qp {
std::ostream& operator<<(std::ostream& os, Status s) { return os << status_name(s); }
}  // namespace steepwalk::qp

namespace qp = steepwalk::qp;
using Eigen::MatrixXd;
using Eigen::VectorXd;
using steepwalk::testing::AllocationCounts;
using steepwalk::testing::AllocationGuard;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Case {
  std::string name;
  MatrixXd H;
  VectorXd g;
  MatrixXd C;
  VectorXd lo, hi, xlo, xhi;
  qp::Status expected;
  [[nodiscard]] qp::ProblemView view() const { return {H, g, C, lo, hi, xlo, xhi}; }
};

// Problems of size n × m (n ≤ 9, m ≤ 15 so that every instantiation takes them), one per solver path.
std::vector<Case> cases(int n, int m) {
  std::vector<Case> out;
  Case base;
  base.H = MatrixXd::Identity(n, n) * 2.0;
  for (int i = 0; i + 1 < n; ++i) base.H(i, i + 1) = base.H(i + 1, i) = 0.5;
  base.g = VectorXd::LinSpaced(n, -3.0, 2.0);
  base.C = MatrixXd::Zero(m, n);
  for (int k = 0; k < m; ++k)
    for (int j = 0; j < n; ++j) base.C(k, j) = ((k + 2 * j) % 5) - 2.0;
  base.lo = VectorXd::Constant(m, -1.0);
  base.hi = VectorXd::Constant(m, 0.5);
  base.xlo = VectorXd::Constant(n, -0.3);
  base.xhi = VectorXd::Constant(n, kInf);

  Case strict = base;
  strict.name = "strictly convex";
  strict.expected = qp::Status::kSolved;
  out.push_back(strict);

  Case semi = base;
  semi.name = "semidefinite";
  semi.H.setZero();
  semi.H(0, 0) = 1.0;
  semi.xhi = VectorXd::Constant(n, 1.0);
  semi.expected = qp::Status::kSolved;
  out.push_back(semi);

  Case infeasible = base;
  infeasible.name = "infeasible";
  infeasible.xlo(0) = 2.0;
  infeasible.xhi(0) = kInf;
  infeasible.C.row(0).setZero();
  infeasible.C(0, 0) = 1.0;
  infeasible.lo(0) = -kInf;
  infeasible.hi(0) = 1.0;
  infeasible.expected = qp::Status::kPrimalInfeasible;
  out.push_back(infeasible);

  Case unbounded = base;
  unbounded.name = "unbounded";
  unbounded.H.setZero();
  unbounded.C.setZero();
  unbounded.xlo.setConstant(-kInf);
  unbounded.xhi.setConstant(kInf);
  unbounded.expected = qp::Status::kUnbounded;
  out.push_back(unbounded);

  Case nonconvex = base;
  nonconvex.name = "non-convex";
  nonconvex.H(n - 1, n - 1) = -5.0;
  nonconvex.expected = qp::Status::kNonConvex;
  out.push_back(nonconvex);

  Case invalid = base;
  invalid.name = "invalid";
  invalid.g(0) = std::numeric_limits<double>::quiet_NaN();
  invalid.expected = qp::Status::kInvalidInput;
  out.push_back(invalid);
  return out;
}

template <class S>
void check_no_allocation(S& solver, const char* label) {
  // Two sizes in turn, so that the dynamic solver's outputs change size between calls.
  for (const auto& [n, m] : {std::pair{9, 15}, std::pair{4, 6}, std::pair{9, 15}}) {
    for (const Case& c : cases(n, m)) {
      for (const bool warm : {false, true, true}) {
        const qp::ProblemView view = c.view();
        AllocationGuard guard;
        const qp::Result& r = solver.solve(view, warm);
        const AllocationCounts counts = guard.stop();
        BOOST_TEST_CONTEXT(label << ", " << c.name << ", n=" << n << " m=" << m << (warm ? ", warm" : ", cold")) {
          BOOST_TEST(r.status == c.expected, r.message.data());
          BOOST_TEST(counts.news == 0u);
          BOOST_TEST(counts.deletes == 0u);
          if (steepwalk::testing::malloc_is_interposed()) {
            BOOST_TEST(counts.mallocs == 0u);
            BOOST_TEST(counts.frees == 0u);
          }
          BOOST_TEST(solver.x().size() == n);
          BOOST_TEST(solver.y().size() == m);
        }
      }
    }
  }
}

}  // namespace

BOOST_AUTO_TEST_CASE(guard_detects_allocations) {
  // The guard itself must see an allocation, or a zero count proves nothing.
  AllocationGuard guard;
  auto* p = new std::vector<int>(100);
  delete p;
  const AllocationCounts counts = guard.stop();
  BOOST_TEST(counts.news >= 1u);
}

BOOST_AUTO_TEST_CASE(dynamic_solver) {
  qp::DenseSolver s(9, 15);
  check_no_allocation(s, "Solver<>");
}

BOOST_AUTO_TEST_CASE(fixed_12_20) {
  qp::FixedSolver12x20 s;
  check_no_allocation(s, "Solver<12,20>");
}

BOOST_AUTO_TEST_CASE(fixed_9_15) {
  qp::FixedSolver9x15 s;
  check_no_allocation(s, "Solver<9,15>");
}
