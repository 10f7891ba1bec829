// The fixed-size fast path of Solver<12, 20> / Solver<9, 15> (src/qp/fastpath.hpp): its certificate is the one
// of certificate.hpp, it gives the general path's answers (random GRF-like problems and the whole GRF file, cold
// and warm), it hands every input it does not handle to the general path, it allocates nothing, and its test for
// the block pattern of C is exact (block loops = dense loops bit for bit; a C without the pattern takes the dense
// loops and still gets the general path's answer).
#define BOOST_TEST_MODULE qp_solver_fastpath
#define BOOST_TEST_DYN_LINK
#include <boost/test/unit_test.hpp>

#include <alloc_guard.hpp>
#include <property.hpp>
#include <steepwalk/qp/qp_file.hpp>
#include <steepwalk/qp/solver.hpp>

#include "fastpath.hpp"

#include <Eigen/Geometry>

#include <draw.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <ostream>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace steepwalk::qp {
std::ostream& operator<<(std::ostream& os, Status s) { return os << status_name(s); }
}  // namespace steepwalk::qp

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
  [[nodiscard]] qp::ProblemView view() const { return {H, g, C, lo, hi, xlo, xhi}; }
};

std::uint64_t draw_seed() { return *rc::gen::arbitrary<std::uint64_t>(); }

// A GRF-like problem with `feet` stance feet (paper eq. 6-8 shape): H = 2(AᵀSA + αW) with a random 6×3·feet
// wrench map A, g = −2AᵀSb; per foot 4 friction-pyramid rows (≤ 0) in a random contact frame and fmin ≤ n·f ≤ fmax.
Qp random_grf(std::uint64_t seed, int feet) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> nd(0.0, 1.0);
  std::uniform_real_distribution<double> ud(0.0, 1.0);
  const int n = 3 * feet, m = 5 * feet;
  MatrixXd A(6, n);
  for (int f = 0; f < feet; ++f) {
    const Eigen::Vector3d p = steepwalk::test::draw_vec3(nd, rng, 0.4, 0.3, 0.05) + Eigen::Vector3d(0.0, 0.0, -0.55);
    A.block(0, 3 * f, 3, 3).setIdentity();
    Eigen::Matrix3d skew;
    skew << 0, -p.z(), p.y(), p.z(), 0, -p.x(), -p.y(), p.x(), 0;
    A.block(3, 3 * f, 3, 3) = skew;
  }
  const double alpha = 0.01 * (0.5 + ud(rng));
  Qp q;
  q.H = 2.0 * (A.transpose() * A + alpha * 1e-3 * MatrixXd::Identity(n, n));
  q.H = 0.5 * (q.H + q.H.transpose()).eval();
  VectorXd b(6);
  b << 30 * nd(rng), 30 * nd(rng), 800.0 + 50 * nd(rng), 20 * nd(rng), 20 * nd(rng), 5 * nd(rng);
  q.g = -2.0 * A.transpose() * b;
  q.C = MatrixXd::Zero(m, n);
  q.lo = VectorXd::Constant(m, -kInf);
  q.hi = VectorXd::Zero(m);
  const double mu = 0.4 + 0.6 * ud(rng);
  for (int f = 0; f < feet; ++f) {
    const Eigen::Vector2d t = steepwalk::test::draw_vec2(nd, rng, 0.5, 0.5);
    Eigen::Vector3d nrm(t.x(), t.y(), 1.0);
    nrm.normalize();
    const Eigen::Vector3d t1 = nrm.cross(Eigen::Vector3d::UnitY()).normalized();
    const Eigen::Vector3d t2 = nrm.cross(t1);
    const Eigen::Vector3d rows[4] = {t1 - mu * nrm, -t1 - mu * nrm, t2 - mu * nrm, -t2 - mu * nrm};
    for (int r = 0; r < 4; ++r) q.C.block(5 * f + r, 3 * f, 1, 3) = rows[r].transpose();
    q.C.block(5 * f + 4, 3 * f, 1, 3) = nrm.transpose();
    q.lo(5 * f + 4) = ud(rng) < 0.5 ? 0.0 : 20.0 * ud(rng);
    q.hi(5 * f + 4) = ud(rng) < 0.2 ? 150.0 + 100.0 * ud(rng) : 1000.0;
  }
  q.xlo = VectorXd::Constant(n, -kInf);
  q.xhi = VectorXd::Constant(n, kInf);
  return q;
}

double rel_diff(const VectorXd& a, const VectorXd& b) {
  return (a - b).lpNorm<Eigen::Infinity>() / (1.0 + b.lpNorm<Eigen::Infinity>());
}

// Relative agreement of two residuals (+inf must match +inf).
bool close(double a, double b) {
  if (std::isinf(a) || std::isinf(b)) return a == b;
  return std::abs(a - b) <= 1e-12 * (std::abs(a) + std::abs(b)) + 1e-300;
}

template <int N, int M>
void check_certificate_formula() {
  std::mt19937_64 rng(draw_seed());
  std::normal_distribution<double> nd(0.0, 1.0);
  std::uniform_int_distribution<int> kind(0, 4);
  Qp q;
  q.H = MatrixXd(N, N);
  for (int j = 0; j < N; ++j)
    for (int i = 0; i < N; ++i) q.H(i, j) = nd(rng);
  q.g = VectorXd(N);
  q.C = MatrixXd(M, N);
  q.lo = VectorXd(M);
  q.hi = VectorXd(M);
  q.xlo = VectorXd(N);
  q.xhi = VectorXd(N);
  for (int i = 0; i < N; ++i) q.g(i) = 10 * nd(rng);
  for (int j = 0; j < N; ++j)
    for (int k = 0; k < M; ++k) q.C(k, j) = nd(rng);
  VectorXd x(N), y(M), z(N);
  const auto bounds = [&](double& lo, double& hi, double& mult) {
    const int kd = kind(rng);
    lo = kd == 1 || kd == 4 ? -kInf : nd(rng) - 1.0;
    hi = kd == 2 || kd == 4 ? kInf : nd(rng) + 1.0;
    mult = kind(rng) == 0 ? 0.0 : nd(rng);
  };
  for (int k = 0; k < M; ++k) bounds(q.lo(k), q.hi(k), y(k));
  for (int j = 0; j < N; ++j) bounds(q.xlo(j), q.xhi(j), z(j)), x(j) = nd(rng);
  const qp::KktResiduals a = qp::kkt_residuals(q.view(), x, y, z);
  const qp::KktResiduals b = qp::detail::kkt_residuals_fixed<N, M>(q.view(), x.data(), y.data(), z.data(), 1e20);
  RC_ASSERT(close(a.stationarity, b.stationarity));
  RC_ASSERT(close(a.primal, b.primal));
  RC_ASSERT(close(a.dual_sign, b.dual_sign));
  RC_ASSERT(close(a.complementarity, b.complementarity));
  RC_ASSERT(close(a.max(), b.max()));
}

qp::Settings general_only() {
  qp::Settings s;
  s.use_fast_path = false;
  return s;
}

}  // namespace

// SW-QP-082: the fast-path certificate is kkt_residuals() (same formulas, fixed sizes).
RC_BOOST_PROP(fast_certificate_equals_kkt_residuals, ()) {
  steepwalk::testing::print_rapidcheck_configuration();
  check_certificate_formula<12, 20>();
  check_certificate_formula<9, 15>();
}

// SW-QP-081: on random GRF-like problems the fast path answers like the general path, cold and warm.
RC_BOOST_PROP(fast_path_equals_general_on_random_grf, ()) {
  steepwalk::testing::print_rapidcheck_configuration();
  const std::uint64_t seed = draw_seed();
  for (const int feet : {4, 3}) {
    const Qp a = random_grf(seed, feet), b = random_grf(seed + 1, feet);
    const auto run = [&](auto& fast, auto& general) {
      for (const Qp* q : {&a, &b, &a}) {
        for (const bool warm : {false, true}) {
          const qp::Result rf = fast.solve(q->view(), warm);
          const qp::Result rg = general.solve(q->view(), warm);
          RC_ASSERT(rg.status == qp::Status::kSolved);
          RC_ASSERT(rf.status == qp::Status::kSolved);
          RC_ASSERT(!rg.fast_path);
          RC_ASSERT(rf.kkt.max() <= 1e-9);
          RC_ASSERT(rel_diff(fast.x(), general.x()) <= 1e-9);
        }
      }
    };
    if (feet == 4) {
      qp::FixedSolver12x20 fast, general(12, 20, general_only());
      run(fast, general);
    } else {
      qp::FixedSolver9x15 fast, general(9, 15, general_only());
      run(fast, general);
    }
  }
}

// SW-QP-080, SW-QP-081, SW-QP-082: the whole GRF file, in file order, cold and warm: every answer solved and
// certified, equal to the general path's, and the fast path takes almost every problem.
BOOST_AUTO_TEST_CASE(fast_path_equals_general_on_grf_file) {
  const std::vector<qp::Problem> problems = qp::read_qp_file(STEEPWALK_GRF_FILE);
  BOOST_TEST_REQUIRE(problems.size() == 2500u);
  for (const bool warm : {false, true}) {
    qp::FixedSolver12x20 fast4, general4(12, 20, general_only());
    qp::FixedSolver9x15 fast3, general3(9, 15, general_only());
    int fast_count = 0, worst_index = -1, seen4 = 0, seen3 = 0;
    double worst = 0.0, worst_kkt = 0.0;
    for (std::size_t i = 0; i < problems.size(); ++i) {
      const qp::Problem& p = problems[i];
      const bool four = p.n() == 12;
      const qp::Result rf = four ? fast4.solve(p.view(), warm) : fast3.solve(p.view(), warm);
      const qp::Result rg = four ? general4.solve(p.view(), warm) : general3.solve(p.view(), warm);
      const VectorXd xf = four ? VectorXd(fast4.x()) : VectorXd(fast3.x());
      const VectorXd xg = four ? VectorXd(general4.x()) : VectorXd(general3.x());
      BOOST_TEST_CONTEXT(p.name << (warm ? " warm" : " cold")) {
        BOOST_TEST(rf.status == qp::Status::kSolved, rf.message.data());
        BOOST_TEST(rg.status == qp::Status::kSolved, rg.message.data());
        BOOST_TEST(rf.warm_started == (warm && (four ? seen4 : seen3) > 0));
      }
      ++(four ? seen4 : seen3);
      fast_count += rf.fast_path ? 1 : 0;
      const double d = rel_diff(xf, xg);
      if (d > worst) worst = d, worst_index = static_cast<int>(i);
      worst_kkt = std::max(worst_kkt, rf.kkt.max());
    }
    BOOST_TEST_MESSAGE((warm ? "warm" : "cold") << ": fast path on " << fast_count << " of " << problems.size()
                                                << ", worst |x_fast - x_general| / (1 + |x|) = " << worst
                                                << " (problem " << worst_index << "), worst kkt = " << worst_kkt);
    // H has eigenvalues from 3e-6 to 80 (ANCHORS.md): cond ≈ 3e7, so two correct solvers agree to ~1e-8·(1+|x|);
    // measured: fast vs xstar 4.7e-9, general vs xstar 9.2e-9, fast vs general ≤ 9e-9.
    BOOST_TEST(worst <= 2e-8);
    BOOST_TEST(worst_kkt <= 1e-11);
    BOOST_TEST(fast_count >= 2400);  // the GRF problems are what the fast path is for
  }
}

// SW-QP-083: inputs the fast path does not handle reach the general path, with its statuses and messages.
BOOST_AUTO_TEST_CASE(fast_size_bad_input_reaches_general_path) {
  const Qp base = random_grf(7, 4);
  {
    qp::FixedSolver12x20 s;
    BOOST_TEST(s.solve(base.view()).fast_path);
  }
  const auto expect = [&](const Qp& q, qp::Status st, const std::string& words) {
    qp::FixedSolver12x20 s;
    const qp::Result& r = s.solve(q.view());
    BOOST_TEST(r.status == st, r.message.data());
    BOOST_TEST(!r.fast_path);
    BOOST_TEST(std::string(r.message.data()).find(words) != std::string::npos, r.message.data());
    BOOST_TEST(s.x().allFinite());
  };
  Qp q = base;
  q.H(3, 5) = std::numeric_limits<double>::quiet_NaN();
  expect(q, qp::Status::kInvalidInput, "H(3,5)");
  q = base;
  q.g(2) = kInf;
  expect(q, qp::Status::kInvalidInput, "g[2]");
  q = base;
  q.C(4, 1) = 1e300;
  q.C(4, 0) = 1.0;
  expect(q, qp::Status::kInvalidInput, "max_magnitude");
  q = base;
  q.H(0, 1) += 1.0;
  expect(q, qp::Status::kInvalidInput, "not symmetric");
  q = base;
  q.lo(4) = 5.0;
  q.hi(4) = 1.0;
  expect(q, qp::Status::kInvalidInput, "lo[4]");
  q = base;
  q.xhi(0) = std::numeric_limits<double>::quiet_NaN();
  expect(q, qp::Status::kInvalidInput, "xhi[0]");
  q = base;
  q.H(11, 11) = -1e4;
  expect(q, qp::Status::kNonConvex, "non-convex");
  // An equality row (an unloading foot with fmin = fmax) stays on the fast path, with the general path's answer.
  q = base;
  q.lo(4) = q.hi(4) = 200.0;
  {
    qp::FixedSolver12x20 s, g(12, 20, general_only());
    const qp::Result r = s.solve(q.view());
    BOOST_TEST(r.status == qp::Status::kSolved, r.message.data());
    BOOST_TEST(r.fast_path);
    BOOST_TEST(s.active_set().size() >= 1u);
    BOOST_TEST((s.active_set()[0] == qp::ActiveConstraint{4, qp::Side::kEquality}));
    BOOST_TEST(g.solve(q.view()).status == qp::Status::kSolved);
    BOOST_TEST(rel_diff(s.x(), g.x()) <= 1e-9);
  }
}

// SW-QP-084: the fast path allocates nothing (cold and warm, both instantiations; problems of the GRF file).
BOOST_AUTO_TEST_CASE(fast_path_allocates_nothing) {
  const std::vector<qp::Problem> problems = qp::read_qp_file(STEEPWALK_GRF_FILE);
  std::vector<const qp::Problem*> four, three;
  for (const qp::Problem& p : problems) {
    if (p.n() == 12 && four.size() < 3) four.push_back(&p);
    if (p.n() == 9 && three.size() < 3) three.push_back(&p);
  }
  BOOST_TEST_REQUIRE(four.size() == 3u);
  BOOST_TEST_REQUIRE(three.size() == 3u);
  qp::FixedSolver12x20 s4;
  qp::FixedSolver9x15 s3;
  for (const bool warm : {false, true, true}) {
    for (std::size_t i = 0; i < 3; ++i) {
      const qp::ProblemView v4 = four[i]->view(), v3 = three[i]->view();
      steepwalk::testing::AllocationGuard guard;
      const bool fast4 = s4.solve(v4, warm).fast_path;
      const bool fast3 = s3.solve(v3, warm).fast_path;
      const auto counts = guard.stop();
      BOOST_TEST(fast4);
      BOOST_TEST(fast3);
      BOOST_TEST(s4.result().status == qp::Status::kSolved);
      BOOST_TEST(s3.result().status == qp::Status::kSolved);
      BOOST_TEST(counts.news == 0u);
      BOOST_TEST(counts.deletes == 0u);
      if (steepwalk::testing::malloc_is_interposed()) {
        BOOST_TEST(counts.mallocs == 0u);
        BOOST_TEST(counts.frees == 0u);
      }
    }
  }
}

// SW-QP-080: more equalities than variables (all 20 rows fixed at C·x̄, consistent): the fast path stops at the
// first dependent one (its working set holds at most n normals) and the general path solves the problem.
BOOST_AUTO_TEST_CASE(more_equalities_than_variables) {
  Qp q = random_grf(21, 4);
  VectorXd xbar(12);
  for (int i = 0; i < 12; ++i) xbar(i) = 10.0 + i;
  q.lo = q.C * xbar;
  q.hi = q.lo;
  qp::FixedSolver12x20 s;
  const qp::Result& r = s.solve(q.view());
  BOOST_TEST(r.status == qp::Status::kSolved, r.message.data());
  BOOST_TEST(!r.fast_path);
  BOOST_TEST(rel_diff(s.x(), xbar) <= 1e-9);
}

// ---- the block pattern of C (fastpath.hpp, BlockPattern): an exact test on every solve, dense loops without it ----

namespace {

template <int N, int M>
using Fast = qp::detail::FastPath<N, M>;
template <int N, int M>
using FastAnswer = qp::detail::FastAnswer<N, M>;

// True when a and b are the same double bit for bit (−0 ≠ +0; NaN never occurs here).
bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

template <int N, int M>
bool same_answer(const FastAnswer<N, M>& a, const FastAnswer<N, M>& b) {
  bool same = same_bits(a.objective, b.objective) && a.active_count == b.active_count && a.iterations == b.iterations;
  for (int i = 0; i < N; ++i) same = same && same_bits(a.x[i], b.x[i]) && same_bits(a.z[i], b.z[i]);
  for (int k = 0; k < M; ++k) same = same && same_bits(a.y[k], b.y[k]);
  for (int i = 0; i < a.active_count && same; ++i) same = a.active[i] == b.active[i];
  return same && same_bits(a.kkt.stationarity, b.kkt.stationarity) && same_bits(a.kkt.primal, b.kkt.primal) &&
         same_bits(a.kkt.dual_sign, b.kkt.dual_sign) && same_bits(a.kkt.complementarity, b.kkt.complementarity);
}

// Does entry (k, j) of an M-row, N-column C lie in a block of BlockPattern<N, M>?
template <int N, int M>
bool in_block(int k, int j) {
  using B = qp::detail::BlockPattern<N, M>;
  return k / B::kRows == j / B::kCols;
}

// q with a non-zero coupling term in every entry outside the foot blocks (|c| ≈ 0.02, a small perturbation of the
// friction pyramids and normal-force rows): C then has no block pattern at all.
template <int N, int M>
Qp densify(const Qp& q, std::uint64_t seed) {
  Qp d = q;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> nd(0.0, 1.0);
  for (int j = 0; j < N; ++j)
    for (int k = 0; k < M; ++k)
      if (!in_block<N, M>(k, j)) d.C(k, j) = 0.02 * nd(rng);
  return d;
}

// Every problem of size N×M in the file, in file order, cold or warm (each FastPath warm-started from its own last
// answer): the block loops and the dense loops give the same answer and certificate bit for bit.
template <int N, int M>
void compare_block_and_dense_loops(const std::vector<qp::Problem>& problems, bool warm) {
  const auto blocks = std::make_unique<Fast<N, M>>();
  const auto dense = std::make_unique<Fast<N, M>>();
  dense->set_use_block_pattern(false);
  const auto ab = std::make_unique<FastAnswer<N, M>>();
  const auto ad = std::make_unique<FastAnswer<N, M>>();
  std::vector<qp::ActiveConstraint> start_b, start_d;
  const qp::Settings s;
  int seen = 0, taken = 0, blocked = 0, same = 0;
  for (const qp::Problem& p : problems) {
    if (p.n() != N || p.m() != M) continue;
    ++seen;
    const bool tb =
        blocks->solve(p.view(), s, warm ? start_b.data() : nullptr, warm ? static_cast<int>(start_b.size()) : 0, *ab);
    const bool td =
        dense->solve(p.view(), s, warm ? start_d.data() : nullptr, warm ? static_cast<int>(start_d.size()) : 0, *ad);
    blocked += blocks->blocked() ? 1 : 0;
    BOOST_TEST(!dense->blocked());
    BOOST_TEST_CONTEXT(p.name << (warm ? " warm" : " cold")) {
      BOOST_TEST(tb == td);
      if (tb && td) {
        ++taken;
        const bool eq = same_answer(*ab, *ad);
        BOOST_TEST(eq);
        same += eq ? 1 : 0;
      }
    }
    if (tb) start_b.assign(ab->active, ab->active + ab->active_count);
    if (td) start_d.assign(ad->active, ad->active + ad->active_count);
  }
  BOOST_TEST_MESSAGE(N << "/" << M << (warm ? " warm" : " cold") << ": " << seen << " problems, block pattern found in "
                       << blocked << ", fast path on " << taken << ", bit-identical answers " << same);
  BOOST_TEST(seen > 800);
  BOOST_TEST(blocked == seen);  // the GRF problems have the per-foot layout
  BOOST_TEST(taken >= seen - seen / 25);
}

}  // namespace

// SW-QP-120: on the GRF file the pattern is found in every problem, and the block loops answer exactly as the dense
// loops do (x, y, z, objective, certificate, active set, iterations; cold and warm).
BOOST_AUTO_TEST_CASE(block_loops_equal_dense_loops_on_grf_file) {
  const std::vector<qp::Problem> problems = qp::read_qp_file(STEEPWALK_GRF_FILE);
  for (const bool warm : {false, true}) {
    compare_block_and_dense_loops<12, 20>(problems, warm);
    compare_block_and_dense_loops<9, 15>(problems, warm);
  }
}

namespace {

template <int N, int M>
void check_pattern_test_is_exact(int feet) {
  const qp::Settings s;
  const Qp base = random_grf(11, feet);
  const auto fast = std::make_unique<Fast<N, M>>();
  const auto a0 = std::make_unique<FastAnswer<N, M>>();
  const auto a1 = std::make_unique<FastAnswer<N, M>>();
  BOOST_TEST_REQUIRE(fast->solve(base.view(), s, nullptr, 0, *a0));
  BOOST_TEST(fast->blocked());
  // Entry (M−1, 0): outside every block for any number of feet ≥ 2 (last row, first foot's column).
  const int k = M - 1, j = 0;
  const bool outside = !in_block<N, M>(k, j);
  BOOST_TEST_REQUIRE(outside);
  Qp q = base;
  q.C(k, j) = -0.0;  // still zero: the pattern holds and the answer is the same bit for bit
  BOOST_TEST_REQUIRE(fast->solve(q.view(), s, nullptr, 0, *a1));
  BOOST_TEST(fast->blocked());
  BOOST_TEST(same_answer(*a0, *a1));
  // The smallest subnormal is not zero: the dense loops run, and their answer is the general path's.
  q.C(k, j) = std::numeric_limits<double>::denorm_min();
  BOOST_TEST_REQUIRE(fast->solve(q.view(), s, nullptr, 0, *a1));
  BOOST_TEST(!fast->blocked());
  {
    qp::Solver<N, M> general(N, M, general_only());
    BOOST_TEST_REQUIRE(general.solve(q.view()).status == qp::Status::kSolved);
    const Eigen::Map<const VectorXd> xf(a1->x, N);
    BOOST_TEST(rel_diff(xf, general.x()) <= 1e-9);
  }
  // NaN or inf outside the blocks: not clean, so the general path names it.
  for (const double bad : {std::numeric_limits<double>::quiet_NaN(), kInf}) {
    q.C(k, j) = bad;
    BOOST_TEST(!fast->solve(q.view(), s, nullptr, 0, *a1));
    BOOST_TEST(!fast->blocked());
    BOOST_TEST((fast->reason() == Fast<N, M>::Reason::kInput));
    qp::Solver<N, M> solver;
    const qp::Result& r = solver.solve(q.view());
    BOOST_TEST(r.status == qp::Status::kInvalidInput);
    BOOST_TEST(!r.fast_path);
    const std::string where = "C(" + std::to_string(k) + "," + std::to_string(j) + ")";
    BOOST_TEST(std::string(r.message.data()).find(where) != std::string::npos, r.message.data());
  }
}

}  // namespace

// SW-QP-120: the pattern test is exact: −0 outside the blocks keeps it (same answer bit for bit), the smallest
// subnormal breaks it (dense loops, the general path's answer), NaN and inf there reach the general path.
BOOST_AUTO_TEST_CASE(block_pattern_test_is_exact) {
  check_pattern_test_is_exact<12, 20>(4);
  check_pattern_test_is_exact<9, 15>(3);
}

namespace {

// Densified random GRF-like problems through Solver<N, M> (fast path on) and the general path, cold then warm:
// the fast path takes them with the dense loops, gives the general path's optimum, and its certificate is
// kkt_residuals() of its own answer.
template <int N, int M>
void check_dense_c(int feet) {
  qp::Solver<N, M> fast, general(N, M, general_only());
  const auto probe = std::make_unique<Fast<N, M>>();
  const auto answer = std::make_unique<FastAnswer<N, M>>();
  int solves = 0, fast_count = 0;
  double worst_x = 0.0, worst_cert = 0.0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const Qp q = densify<N, M>(random_grf(1000 + seed, feet), seed);
    probe->solve(q.view(), qp::Settings{}, nullptr, 0, *answer);
    BOOST_TEST(!probe->blocked());
    for (const bool warm : {false, true}) {
      const qp::Result rf = fast.solve(q.view(), warm);
      const qp::Result rg = general.solve(q.view(), warm);
      BOOST_TEST_CONTEXT("seed " << seed << (warm ? " warm" : " cold")) {
        BOOST_TEST_REQUIRE(rg.status == qp::Status::kSolved, rg.message.data());
        BOOST_TEST(rf.status == qp::Status::kSolved, rf.message.data());
        ++solves;
        fast_count += rf.fast_path ? 1 : 0;
        worst_x = std::max(worst_x, rel_diff(fast.x(), general.x()));
        if (rf.fast_path) {
          const qp::KktResiduals ref = qp::kkt_residuals(q.view(), fast.x(), fast.y(), fast.z());
          // At the optimum every residual is round-off (≤ 1e-11); the two summation orders agree far below that.
          for (const auto& [a, b] :
               {std::pair{rf.kkt.stationarity, ref.stationarity}, std::pair{rf.kkt.primal, ref.primal},
                std::pair{rf.kkt.dual_sign, ref.dual_sign}, std::pair{rf.kkt.complementarity, ref.complementarity}}) {
            worst_cert = std::max(worst_cert, std::abs(a - b));
          }
          BOOST_TEST(rf.kkt.max() <= 1e-11);
          BOOST_TEST(ref.max() <= 1e-11);
        }
      }
    }
  }
  BOOST_TEST_MESSAGE(N << "/" << M << " dense C: fast path on " << fast_count << " of " << solves
                       << ", worst |x_fast - x_general| / (1 + |x|) = " << worst_x
                       << ", worst |kkt_fast - kkt_residuals| = " << worst_cert);
  BOOST_TEST(fast_count >= solves - solves / 10);
  BOOST_TEST(worst_x <= 1e-9);
  BOOST_TEST(worst_cert <= 1e-13);
}

}  // namespace

// SW-QP-121: C without the block pattern (non-zeros in every entry outside the foot blocks) stays on the fast path
// with the dense loops: the general path's optimum, and the certificate of certificate.hpp for its answer.
BOOST_AUTO_TEST_CASE(dense_c_takes_dense_loops) {
  check_dense_c<12, 20>(4);
  check_dense_c<9, 15>(3);
}
