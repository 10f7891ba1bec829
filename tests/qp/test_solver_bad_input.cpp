// Invalid and hostile input: every case must return its status, a message that names the offending entry, and a
// finite x — never a crash or a NaN. The message texts are part of the behaviour: each check names the status
// prefix and a substring that identifies the entry (std::regex is avoided: g++ 12 warns falsely inside it under
// the sanitizer build, and warnings are errors).
#define BOOST_TEST_MODULE qp_solver_bad_input
#define BOOST_TEST_DYN_LINK
#include <boost/test/unit_test.hpp>

#include <steepwalk/qp/solver.hpp>

#include <cmath>
#include <functional>
#include <limits>
#include <ostream>
#include <string>

namespace steepwalk::qp {
std::ostream& operator<<(std::ostream& os, Status s) { return os << status_name(s); }
}  // namespace steepwalk::qp

namespace qp = steepwalk::qp;
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// A valid 3-variable, 2-row problem that each case breaks in one place.
struct Data {
  MatrixXd H = MatrixXd::Identity(3, 3);
  VectorXd g = VectorXd::Constant(3, -1.0);
  MatrixXd C = MatrixXd::Ones(2, 3);
  VectorXd lo = VectorXd::Constant(2, -1.0);
  VectorXd hi = VectorXd::Constant(2, 1.0);
  VectorXd xlo = VectorXd::Constant(3, -2.0);
  VectorXd xhi = VectorXd::Constant(3, 2.0);
  [[nodiscard]] qp::ProblemView view() const { return {H, g, C, lo, hi, xlo, xhi}; }
};

// The message starts with the status name and contains `part`.
template <class S>
void expect(S& solver, const Data& d, qp::Status status, const std::string& part) {
  const qp::Result& r = solver.solve(d.view());
  const std::string msg = r.message.data();
  const std::string prefix = std::string(qp::status_name(status)) + ": ";
  BOOST_TEST(r.status == status, msg);
  BOOST_TEST(msg.rfind(prefix, 0) == 0u, "message '" << msg << "' should start with '" << prefix << "'");
  BOOST_TEST(msg.find(part) != std::string::npos, "message '" << msg << "' should contain '" << part << "'");
  BOOST_TEST(solver.x().allFinite());
  BOOST_TEST(solver.y().allFinite());
  BOOST_TEST(solver.z().allFinite());
  BOOST_TEST(!std::isnan(r.kkt.max()));
  if (status == qp::Status::kInvalidInput) BOOST_TEST(solver.active_set().empty());
}

void expect_invalid(const std::function<void(Data&)>& breakage, const std::string& part) {
  Data d;
  breakage(d);
  qp::DenseSolver s(5, 5);
  expect(s, d, qp::Status::kInvalidInput, part);
  qp::FixedSolver12x20 f;  // the fixed-size path validates identically
  expect(f, d, qp::Status::kInvalidInput, part);
}

}  // namespace

BOOST_AUTO_TEST_CASE(baseline_is_valid) {
  Data d;
  qp::DenseSolver s(5, 5);
  BOOST_TEST(s.solve(d.view()).status == qp::Status::kSolved);
}

BOOST_AUTO_TEST_CASE(non_finite_matrix_and_vector_entries) {
  expect_invalid([](Data& d) { d.H(1, 2) = d.H(2, 1) = kNan; }, "H(2,1) = nan is not finite");
  expect_invalid([](Data& d) { d.H(0, 0) = kInf; }, "H(0,0) = inf");
  expect_invalid([](Data& d) { d.g(2) = kNan; }, "g[2] = nan");
  expect_invalid([](Data& d) { d.g(1) = -kInf; }, "g[1] = -inf");
  expect_invalid([](Data& d) { d.C(1, 0) = kNan; }, "C(1,0) = nan");
  expect_invalid([](Data& d) { d.C(0, 2) = kInf; }, "C(0,2) = inf");
}

BOOST_AUTO_TEST_CASE(nan_bounds) {
  expect_invalid([](Data& d) { d.lo(1) = kNan; }, "lo[1] = nan");
  expect_invalid([](Data& d) { d.hi(0) = kNan; }, "hi[0] = nan");
  expect_invalid([](Data& d) { d.xlo(2) = kNan; }, "xlo[2] = nan");
  expect_invalid([](Data& d) { d.xhi(1) = kNan; }, "xhi[1] = nan");
}

BOOST_AUTO_TEST_CASE(infinite_bounds_are_absent_not_invalid) {
  Data d;
  d.lo(0) = -kInf;
  d.hi(1) = kInf;
  d.xlo(0) = -1e30;  // beyond Settings::infinity = 1e20: absent
  qp::DenseSolver s(5, 5);
  BOOST_TEST(s.solve(d.view()).status == qp::Status::kSolved);
  // Any |bound| ≥ infinity is absent, whatever its sign (SW-QP-001): lo = +inf is no bound, not a contradiction.
  Data e;
  e.lo(1) = kInf;
  e.xhi(0) = -kInf;
  BOOST_TEST(s.solve(e.view()).status == qp::Status::kSolved);
  Data free_row = e;
  free_row.lo(1) = -kInf;
  free_row.xhi(0) = kInf;
  qp::DenseSolver t(5, 5);
  t.solve(free_row.view());
  BOOST_TEST((s.x() - t.x()).lpNorm<Eigen::Infinity>() == 0.0);
}

BOOST_AUTO_TEST_CASE(huge_magnitudes) {
  expect_invalid([](Data& d) { d.H(1, 1) = 1e300; }, "H(1,1) = 1e+300 exceeds max_magnitude");
  expect_invalid([](Data& d) { d.g(0) = -1e300; }, "g[0] = -1e+300 exceeds max_magnitude");
  expect_invalid([](Data& d) { d.C(1, 1) = 1e101; }, "C(1,1) = 1e+101 exceeds max_magnitude");
  // A finite bound above max_magnitude needs infinity > max_magnitude.
  Data d;
  d.hi(1) = 1e150;
  qp::Settings st;
  st.infinity = 1e200;
  qp::DenseSolver s(5, 5, st);
  expect(s, d, qp::Status::kInvalidInput, "hi[1] = 1e+150 exceeds max_magnitude");
}

BOOST_AUTO_TEST_CASE(asymmetric_hessian) {
  expect_invalid([](Data& d) { d.H(0, 2) = 0.5; }, "H is not symmetric: H(2,0) = 0 but H(0,2) = 0.5");
  // Within symmetry_tolerance · (1 + max|H|) it is accepted.
  Data d;
  d.H(0, 2) = 1e-12;
  qp::DenseSolver s(5, 5);
  BOOST_TEST(s.solve(d.view()).status == qp::Status::kSolved);
}

BOOST_AUTO_TEST_CASE(indefinite_hessian) {
  Data d;
  d.H(1, 1) = -2.5;
  qp::DenseSolver s(5, 5);
  expect(s, d, qp::Status::kNonConvex, "min eigenvalue of H is -2.5 (< -1e-09 * ||H|| = ");
  BOOST_TEST(std::abs(s.result().min_eigenvalue + 2.5) < 1e-12);
  // Slightly negative beyond the tolerance still counts; a round-off-sized one does not.
  d.H(1, 1) = -1e-6;
  BOOST_TEST(s.solve(d.view()).status == qp::Status::kNonConvex);
  BOOST_TEST(std::abs(s.result().min_eigenvalue + 1e-6) < 1e-15);
  d.H(1, 1) = -1e-12;
  BOOST_TEST(s.solve(d.view()).status == qp::Status::kSolved, s.result().message.data());
}

BOOST_AUTO_TEST_CASE(inconsistent_bounds) {
  expect_invalid([](Data& d) { d.lo(1) = 2.0; }, "lo[1] = 2 > hi[1] = 1");
  expect_invalid([](Data& d) { d.xlo(2) = 3.0; }, "xlo[2] = 3 > xhi[2] = 2");
}

BOOST_AUTO_TEST_CASE(sizes) {
  qp::DenseSolver s(5, 5);
  {
    Data d;
    d.H.resize(0, 0);
    d.g.resize(0);
    d.C.resize(0, 0);
    d.lo.resize(0);
    d.hi.resize(0);
    d.xlo.resize(0);
    d.xhi.resize(0);
    expect(s, d, qp::Status::kInvalidInput, "n = 0");
    BOOST_TEST(s.x().size() == 0);
  }
  {
    Data d;  // n = 3 > max_n = 2
    qp::DenseSolver small(2, 5);
    expect(small, d, qp::Status::kInvalidInput, "n = 3 > max_n = 2");
  }
  {
    Data d;  // m = 2 > max_m = 1
    qp::DenseSolver small(5, 1);
    expect(small, d, qp::Status::kInvalidInput, "m = 2 > max_m = 1");
  }
  {
    // n = 13 > 12 for the fixed 12/20 solver.
    Data d;
    d.H = MatrixXd::Identity(13, 13);
    d.g = VectorXd::Zero(13);
    d.C = MatrixXd::Zero(0, 13);
    d.lo.resize(0);
    d.hi.resize(0);
    d.xlo = VectorXd::Constant(13, -1.0);
    d.xhi = VectorXd::Constant(13, 1.0);
    qp::FixedSolver12x20 f;
    expect(f, d, qp::Status::kInvalidInput, "n = 13 > max_n = 12");
  }
  expect_invalid([](Data& d) { d.H.conservativeResize(3, 2); }, "H is 3x2 but n = 3");
  expect_invalid([](Data& d) { d.C.conservativeResize(2, 4); }, "C has 4 columns but n = 3");
  expect_invalid([](Data& d) { d.lo.conservativeResize(1); }, "lo has 1 entries but m = 2");
  expect_invalid([](Data& d) { d.hi.conservativeResize(3); }, "hi has 3 entries but m = 2");
  expect_invalid([](Data& d) { d.xlo.conservativeResize(2); }, "xlo has 2 entries but n = 3");
  expect_invalid([](Data& d) { d.xhi.conservativeResize(4); }, "xhi has 4 entries but n = 3");
}

// After an invalid call the solver still works, warm or cold.
BOOST_AUTO_TEST_CASE(recovers_after_invalid_input) {
  qp::DenseSolver s(5, 5);
  Data good;
  BOOST_TEST(s.solve(good.view()).status == qp::Status::kSolved);
  Data bad;
  bad.g(0) = kNan;
  BOOST_TEST(s.solve(bad.view(), true).status == qp::Status::kInvalidInput);
  BOOST_TEST(s.solve(good.view(), true).status == qp::Status::kSolved);
}
