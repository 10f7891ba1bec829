// The certificates must catch wrong answers: a perturbed optimum, wrong-sign multipliers, a non-certificate; and
// they return +inf (never NaN) on non-finite input or wrong sizes. Exact answers below are derived by hand.
#define BOOST_TEST_MODULE qp_certificate_unit
#define BOOST_TEST_DYN_LINK
#include <boost/test/unit_test.hpp>

#include <steepwalk/qp/certificate.hpp>

#include <cmath>
#include <limits>

namespace qp = steepwalk::qp;
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// min ½‖x‖² − 2x0 − 2x1 s.t. x0 + x1 ≤ 1 (row), x0 ≥ 0, x1 ≥ −5 (bounds).
// Optimum x = (½, ½), y = 1.5 (row at its upper bound), z = 0: x − (2, 2) + 1.5·(1, 1) = 0.
struct Example {
  MatrixXd H = MatrixXd::Identity(2, 2);
  VectorXd g = VectorXd::Constant(2, -2.0);
  MatrixXd C = MatrixXd::Ones(1, 2);
  VectorXd lo = VectorXd::Constant(1, -kInf);
  VectorXd hi = VectorXd::Constant(1, 1.0);
  VectorXd xlo = (VectorXd(2) << 0.0, -5.0).finished();
  VectorXd xhi = VectorXd::Constant(2, kInf);
  VectorXd x = VectorXd::Constant(2, 0.5);
  VectorXd y = VectorXd::Constant(1, 1.5);
  VectorXd z = VectorXd::Zero(2);
  [[nodiscard]] qp::ProblemView view() const { return {H, g, C, lo, hi, xlo, xhi}; }
};

}  // namespace

BOOST_AUTO_TEST_CASE(exact_optimum_passes) {
  const Example e;
  const qp::KktResiduals k = qp::kkt_residuals(e.view(), e.x, e.y, e.z);
  BOOST_TEST(k.max() == 0.0);
}

BOOST_AUTO_TEST_CASE(perturbed_optimum_fails) {
  const Example e;
  // Moving along the active row keeps feasibility and complementarity but breaks stationarity.
  VectorXd x = e.x;
  x(0) += 1e-6;
  x(1) -= 1e-6;
  qp::KktResiduals k = qp::kkt_residuals(e.view(), x, e.y, e.z);
  BOOST_TEST(k.stationarity > 1e-7);
  BOOST_TEST(k.primal == 0.0);
  // Moving out of the feasible set: primal residual = violation / (1 + max(‖x‖, (|C||x|)_row)).
  x = e.x + VectorXd::Constant(2, 1e-3);
  k = qp::kkt_residuals(e.view(), x, e.y, e.z);
  BOOST_TEST(std::abs(k.primal - 2e-3 / (1.0 + 1.002)) < 1e-15);
  BOOST_TEST(k.max() > 1e-9);
  // Inside the set with the row multiplier kept: complementarity is violated.
  x = e.x - VectorXd::Constant(2, 0.1);
  k = qp::kkt_residuals(e.view(), x, e.y, e.z);
  BOOST_TEST(k.complementarity > 1e-3);
}

BOOST_AUTO_TEST_CASE(wrong_sign_multipliers_fail) {
  Example e;
  // The row has no lower bound: a negative y is wrong-signed.
  VectorXd y = -e.y;
  qp::KktResiduals k = qp::kkt_residuals(e.view(), e.x, y, e.z);
  BOOST_TEST(k.dual_sign == 1.5 / 2.5);
  BOOST_TEST(k.complementarity == kInf);
  // x0 has no upper bound: z0 > 0 is wrong-signed even if stationarity is restored by hand.
  VectorXd z = VectorXd::Zero(2);
  z(0) = 1.0;
  e.g(0) = -3.0;
  k = qp::kkt_residuals(e.view(), e.x, e.y, z);
  BOOST_TEST(k.stationarity < 1e-15);
  BOOST_TEST(k.dual_sign > 0.1);
}

BOOST_AUTO_TEST_CASE(non_finite_or_missized_input_gives_inf) {
  const Example e;
  VectorXd x = e.x;
  x(1) = kNan;
  qp::KktResiduals k = qp::kkt_residuals(e.view(), x, e.y, e.z);
  BOOST_TEST(k.max() == kInf);
  BOOST_TEST(!std::isnan(k.stationarity));
  k = qp::kkt_residuals(e.view(), e.x.head(1), e.y, e.z);
  BOOST_TEST(k.max() == kInf);
  Example bad;
  bad.H(0, 1) = kInf;
  BOOST_TEST(qp::kkt_residuals(bad.view(), bad.x, bad.y, bad.z).max() == kInf);
  BOOST_TEST(!qp::check_farkas(bad.view(), bad.y, bad.z).valid);
  BOOST_TEST(qp::check_farkas(bad.view(), bad.y, bad.z).residual == kInf);
  VectorXd d = VectorXd::Constant(2, kNan);
  const qp::RayCheck rc = qp::check_unbounded_ray(e.view(), d);
  BOOST_TEST(!rc.valid);
  BOOST_TEST(rc.curvature == kInf);
  const qp::KktResiduals with_nan{kNan, 0.0, 0.0, 0.0};
  BOOST_TEST(with_nan.max() == kInf);
}

// x ≥ 1 (bound) with x ≤ 0 (row): y = 1 on hi = 0, z = −1 on xlo = 1 → Cᵀy + z = 0, bound sum 0 − 1 < 0.
BOOST_AUTO_TEST_CASE(farkas_accepts_a_certificate_and_rejects_others) {
  const MatrixXd H = MatrixXd::Identity(1, 1), C = MatrixXd::Ones(1, 1);
  const VectorXd g = VectorXd::Zero(1), lo = VectorXd::Constant(1, -kInf), hi = VectorXd::Zero(1);
  const VectorXd xlo = VectorXd::Ones(1), xhi = VectorXd::Constant(1, kInf);
  const qp::ProblemView p{H, g, C, lo, hi, xlo, xhi};
  VectorXd y = VectorXd::Ones(1), z = -VectorXd::Ones(1);
  qp::FarkasCheck fc = qp::check_farkas(p, y, z);
  BOOST_TEST(fc.valid);
  BOOST_TEST(fc.residual == 0.0);
  BOOST_TEST(fc.gap == -1.0 / 2.0);  // −1 / (‖(y,z)‖ (1 + max |finite bound| = 1))
  // Cᵀy + z ≠ 0.
  z(0) = -0.5;
  BOOST_TEST(!qp::check_farkas(p, y, z).valid);
  // Multiplier on an absent bound (y < 0 needs a finite lo).
  y(0) = -1.0;
  z(0) = 1.0;
  fc = qp::check_farkas(p, y, z);
  BOOST_TEST(!fc.valid);
  BOOST_TEST(fc.wrong_sign == 1.0);
  // The zero vector certifies nothing.
  BOOST_TEST(!qp::check_farkas(p, VectorXd::Zero(1), VectorXd::Zero(1)).valid);
  // With a feasible problem (x ≤ 2) the same multipliers give a positive gap: rejected.
  const VectorXd hi2 = VectorXd::Constant(1, 2.0);
  const qp::ProblemView feasible{H, g, C, lo, hi2, xlo, xhi};
  fc = qp::check_farkas(feasible, VectorXd::Ones(1), -VectorXd::Ones(1));
  BOOST_TEST(!fc.valid);
  BOOST_TEST(fc.gap > 0.0);
}

// min ½x0² − x1 with x1 ≥ 0, x0 − x1 ≤ 3: d = (0, 1) is a ray; (1, 1) curves, (0, −1) ascends and leaves x1 ≥ 0.
BOOST_AUTO_TEST_CASE(ray_check) {
  MatrixXd H = MatrixXd::Zero(2, 2);
  H(0, 0) = 1.0;
  const VectorXd g = (VectorXd(2) << 0.0, -1.0).finished();
  const MatrixXd C = (MatrixXd(1, 2) << 1.0, -1.0).finished();
  const VectorXd lo = VectorXd::Constant(1, -kInf), hi = VectorXd::Constant(1, 3.0);
  const VectorXd xlo = (VectorXd(2) << -kInf, 0.0).finished(), xhi = VectorXd::Constant(2, kInf);
  const qp::ProblemView p{H, g, C, lo, hi, xlo, xhi};
  qp::RayCheck rc = qp::check_unbounded_ray(p, (VectorXd(2) << 0.0, 1.0).finished());
  BOOST_TEST(rc.valid);
  BOOST_TEST(rc.descent == -0.5);
  rc = qp::check_unbounded_ray(p, (VectorXd(2) << 1.0, 1.0).finished());
  BOOST_TEST(!rc.valid);
  BOOST_TEST(rc.curvature > 0.1);
  rc = qp::check_unbounded_ray(p, (VectorXd(2) << 0.0, -1.0).finished());
  BOOST_TEST(!rc.valid);
  BOOST_TEST(rc.descent > 0.0);
  BOOST_TEST(rc.recession > 0.1);
  BOOST_TEST(!qp::check_unbounded_ray(p, VectorXd::Zero(2)).valid);
}

// A free row (no finite bound) constrains nothing and must not set the scale of the others: min −x1 with the
// equality x1 = 0 and a free row 1e11·x0. The ray d = (0, 1) leaves the equality by 1 (relative 1/(‖d‖ + |C_0||d|) =
// 0.5); scaled by the free row's norm it would look like 1e-11 and pass. The same for a Farkas certificate: y = (1, 0),
// z = (0, −1) on the infeasible pair x1 = 0, x1 ≥ 1 misses C'y + z = 0 by 1 (the fuzz_qp input
// fuzz/corpus/fuzz_qp/free_row_1e11_false_ray: a solver answered "unbounded" with such a ray).
BOOST_AUTO_TEST_CASE(free_rows_do_not_scale_the_certificates) {
  const MatrixXd H = MatrixXd::Zero(2, 2);
  const VectorXd g = (VectorXd(2) << 0.0, -1.0).finished();
  const MatrixXd C = (MatrixXd(2, 2) << 0.0, 1.0, 1e11, 0.0).finished();
  const VectorXd lo = (VectorXd(2) << 0.0, -kInf).finished(), hi = (VectorXd(2) << 0.0, kInf).finished();
  const VectorXd xlo = VectorXd::Constant(2, -kInf), xhi = VectorXd::Constant(2, kInf);
  const qp::ProblemView p{H, g, C, lo, hi, xlo, xhi};
  const qp::RayCheck rc = qp::check_unbounded_ray(p, (VectorXd(2) << 0.0, 1.0).finished());
  BOOST_TEST(!rc.valid);
  BOOST_TEST(rc.recession == 0.5);
  // The free row does not hide a Farkas residual either: x1 ≥ 1 (bound) against the row x1 = 0.
  const VectorXd xlo1 = (VectorXd(2) << -kInf, 1.0).finished();
  const qp::ProblemView q{H, g, C, lo, hi, xlo1, xhi};
  const qp::FarkasCheck ok =
      qp::check_farkas(q, (VectorXd(2) << 1.0, 0.0).finished(), (VectorXd(2) << 0.0, -1.0).finished());
  BOOST_TEST(ok.valid);  // y·hi − z·xlo = 0 − 1 < 0 and C'y + z = 0 exactly
  const qp::FarkasCheck off =
      qp::check_farkas(q, (VectorXd(2) << 1.0, 0.0).finished(), (VectorXd(2) << 0.0, 0.0).finished());
  BOOST_TEST(!off.valid);
  BOOST_TEST(off.residual == 0.5);  // |(C'y + z)_1| = 1 over ‖(y, z)‖ + (|C'||y| + |z|)_1 = 1 + 1
}

// The KKT primal residual judges each row against its own scale 1 + max(‖x‖, (|C||x|)_k). The example with a free
// row 1e11·x0 added: x = optimum + 1e-3 violates x0 + x1 ≤ 1 by 2e-3, relative 2e-3/(1 + 1.002) as without the
// free row; one scale 1 + ‖Cx‖ with its C_1 x = 5e10 would have made that 4e-14 (the fuzz_qp input
// free_row_1e11_false_ray was "solved" with rows violated by 0.47).
BOOST_AUTO_TEST_CASE(free_rows_do_not_scale_the_primal_residual) {
  Example e;
  e.C = (MatrixXd(2, 2) << 1.0, 1.0, 1e11, 0.0).finished();
  e.lo = VectorXd::Constant(2, -kInf);
  e.hi = (VectorXd(2) << 1.0, kInf).finished();
  e.y = (VectorXd(2) << 1.5, 0.0).finished();
  BOOST_TEST(qp::kkt_residuals(e.view(), e.x, e.y, e.z).max() == 0.0);
  const VectorXd x = e.x + VectorXd::Constant(2, 1e-3);
  const qp::KktResiduals k = qp::kkt_residuals(e.view(), x, e.y, e.z);
  BOOST_TEST(std::abs(k.primal - 2e-3 / (1.0 + 1.002)) < 1e-15);
  // Nor does it when it constrains (hi_1 = 1e12): each row has its own scale 1 + max(‖x‖, (|C||x|)_k), so the
  // huge row's C_1 x = 5e10 scales only its own residual.
  e.hi(1) = 1e12;
  const qp::KktResiduals k2 = qp::kkt_residuals(e.view(), x, e.y, e.z);
  BOOST_TEST(std::abs(k2.primal - 2e-3 / (1.0 + 1.002)) < 1e-15);
}

// A bound has no entries a nearby problem could perturb: its violation is judged against 1 + |x_j|, not 1 + ‖x‖.
// x = (0, 1e14, −1e14) violates x0 ≥ 1 by 1, relative 1/(1 + 0); against ‖x‖ it would be 1e-14 (the fuzz_qp input
// cancelling_1e14_components_hide_a_bound: components ±5e14 had excused such a bound in a "solved" answer of an
// infeasible problem).
BOOST_AUTO_TEST_CASE(bounds_have_their_own_scale) {
  const MatrixXd H = MatrixXd::Identity(3, 3);
  const VectorXd g = VectorXd::Zero(3);
  const MatrixXd C = MatrixXd::Zero(0, 3);
  const VectorXd none = VectorXd::Zero(0);
  const VectorXd xlo = (VectorXd(3) << 1.0, -kInf, -kInf).finished(), xhi = VectorXd::Constant(3, kInf);
  const qp::ProblemView p{H, g, C, none, none, xlo, xhi};
  const VectorXd x = (VectorXd(3) << 0.0, 1e14, -1e14).finished();
  const qp::KktResiduals k = qp::kkt_residuals(p, x, none, VectorXd::Zero(3));
  BOOST_TEST(k.primal == 1.0);
}

// One huge entry of H or C must not excuse the other rows (a fuzz_qp input: H_11 = 1e19 and a constrained row with
// an entry 1e11 let a prox step that moved boxed variables pass as a ray of a bounded problem,
// fuzz/corpus/fuzz_qp/near_singular_ray_vs_solved). Each row is judged against its own terms ‖d‖∞ + (|H||d|)_i.
BOOST_AUTO_TEST_CASE(one_huge_entry_does_not_excuse_the_other_rows) {
  const VectorXd g = (VectorXd(2) << -1.0, 0.0).finished();
  const MatrixXd C0 = MatrixXd::Zero(0, 2);
  const VectorXd none = VectorXd::Zero(0), free2 = VectorXd::Constant(2, kInf);
  // min ½x0² − x0 + ½·1e19·x1² is strictly convex: d = (1, 0) curves in row 0 by 1, relative 1/(1 + 1). A
  // normwise scale ‖H‖∞ = 1e19 would have called that 1e-19 and certified the ray.
  const MatrixXd Hpd = (MatrixXd(2, 2) << 1.0, 0.0, 0.0, 1e19).finished();
  const qp::ProblemView pd{Hpd, g, C0, none, none, -free2, free2};
  qp::RayCheck rc = qp::check_unbounded_ray(pd, (VectorXd(2) << 1.0, 0.0).finished());
  BOOST_TEST(!rc.valid);
  BOOST_TEST(rc.curvature == 0.5);
  // With H = diag(0, 1e19) the same d is a ray, and so is d = (1, 1e-30), whose row 1 has |H d| = 1e-11: the
  // ‖d‖∞ term keeps a negligible component along the huge entry from failing the check.
  const MatrixXd Hsd = (MatrixXd(2, 2) << 0.0, 0.0, 0.0, 1e19).finished();
  const qp::ProblemView sd{Hsd, g, C0, none, none, -free2, free2};
  rc = qp::check_unbounded_ray(sd, (VectorXd(2) << 1.0, 0.0).finished());
  BOOST_TEST(rc.valid);
  BOOST_TEST(rc.curvature == 0.0);
  rc = qp::check_unbounded_ray(sd, (VectorXd(2) << 1.0, 1e-30).finished());
  BOOST_TEST(rc.valid);
  BOOST_TEST(std::abs(rc.curvature - 1e-11) < 1e-20);
  // Recession: rows x0 ≤ 0 and 1e11·x1 ≤ 0 (both constrain). d = (1, 0) leaves the first by 1, relative 1/(1 + 1).
  const MatrixXd H0 = MatrixXd::Zero(2, 2);
  const MatrixXd C = (MatrixXd(2, 2) << 1.0, 0.0, 0.0, 1e11).finished();
  const VectorXd lo = VectorXd::Constant(2, -kInf), hi = VectorXd::Zero(2);
  const qp::ProblemView lp{H0, g, C, lo, hi, -free2, free2};
  rc = qp::check_unbounded_ray(lp, (VectorXd(2) << 1.0, 0.0).finished());
  BOOST_TEST(!rc.valid);
  BOOST_TEST(rc.recession == 0.5);
  // Farkas: the feasible rows x0 ≤ −1, 1e11·x1 ≤ 0 (x0 = −2 satisfies them). y = (1, 0), z = 0 has a negative bound
  // sum (−1) but misses C'y + z = 0 in column 0 by 1, relative 1/(1 + 1); scaled by the row norm 1e11 it would
  // have certified this feasible problem infeasible.
  const VectorXd hi1 = (VectorXd(2) << -1.0, 0.0).finished();
  const qp::ProblemView fe{H0, g, C, lo, hi1, -free2, free2};
  const qp::FarkasCheck fc = qp::check_farkas(fe, (VectorXd(2) << 1.0, 0.0).finished(), VectorXd::Zero(2));
  BOOST_TEST(!fc.valid);
  BOOST_TEST(fc.residual == 0.5);
  BOOST_TEST(fc.gap < 0.0);
}
