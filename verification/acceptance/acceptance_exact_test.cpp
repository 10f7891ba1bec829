// The acceptance walks' decisions rechecked exactly from their logs (SW-VER-012, SW-VER-013). Every run directory
// under the directory given as the first argument (the acceptance walks' acceptance-out/) that holds a plans.csv is
// checked; each must also hold its grf.bin (harness::RunOptions::grf_log).
//
//  - Every move-CoM target (plans.csv): the projected stance triangle is not degenerate, the target is strictly
//    inside it, with at least the margin the planner claims (up to the rounding bound ε of support_geometry.hpp's
//    double margin, SW-VER-010: the claim is a double computation, the check is exact), and inside the support
//    region it was placed in, with at least the claimed region margin (same ε).
//  - Every certified force (grf.bin): inside its friction pyramid and normal-force bounds, checked exactly on the
//    logged numbers against the certificate's own promise — a row's violation is at most kkt_tolerance ·
//    (1 + max(‖f‖∞, (|C||f|)_k)) (qp/certificate.hpp) — and counted strictly inside when every row holds with no
//    tolerance at all. Each row is evaluated in double with a rigorous error bound (γ_k Σ|terms|); only when that
//    does not decide the comparison is it decided in rationals (CGAL::Gmpq), so every verdict is exact.
#ifndef BOOST_TEST_DYN_LINK
#define BOOST_TEST_DYN_LINK
#endif
#define BOOST_TEST_MODULE verification_acceptance_exact
#include <boost/test/unit_test.hpp>

#include <steepwalk/gait/support_geometry.hpp>
#include <steepwalk/gait/support_region.hpp>
#include <steepwalk/harness/certificate_log.hpp>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Gmpq.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

namespace {

namespace geo = steepwalk::gait::geometry;
namespace harness = steepwalk::harness;
using FT = CGAL::Exact_predicates_exact_constructions_kernel::FT;
using Q = CGAL::Gmpq;

constexpr double kU = std::numeric_limits<double>::epsilon() / 2.0;
constexpr double gamma(int k) { return k * kU / (1.0 - k * kU); }
constexpr double kMinEdge2 = steepwalk::gait::kMinRegionEdgeLength2;

std::filesystem::path logs_root() {
  const auto& m = boost::unit_test::framework::master_test_suite();
  BOOST_REQUIRE_MESSAGE(m.argc >= 2, "usage: verification_acceptance_exact <directory of run directories>");
  return m.argv[1];
}

std::vector<std::filesystem::path> run_dirs() {
  std::vector<std::filesystem::path> dirs;
  for (const auto& e : std::filesystem::directory_iterator(logs_root()))
    if (e.is_directory() && std::filesystem::exists(e.path() / "plans.csv")) dirs.push_back(e.path());
  std::sort(dirs.begin(), dirs.end());
  return dirs;
}

geo::Point2<FT> pf(double x, double y) { return {FT(x), FT(y)}; }

// ---- targets ----

struct PlanStats {
  long targets = 0, with_region = 0, region_not_convex = 0;
  double min_triangle_margin = std::numeric_limits<double>::infinity();
  double min_region_margin = std::numeric_limits<double>::infinity();
};

void check_plan(const harness::PlanRow& r, const std::string& where, PlanStats& s) {
  ++s.targets;
  std::array<geo::Point2<double>, 3> tri_d{};
  for (std::size_t k = 0; k < 3; ++k)
    tri_d[k] = geo::project(geo::Point3<double>{r.stance_p_W[k][0], r.stance_p_W[k][1], r.stance_p_W[k][2]});
  std::array<geo::Point2<FT>, 3> tri{};
  for (std::size_t k = 0; k < 3; ++k) tri[k] = pf(tri_d[k].x, tri_d[k].y);
  BOOST_TEST_CONTEXT(where << " target " << r.sequence) {
    BOOST_TEST(geo::sign(geo::cross(tri[0], tri[1], tri[2])) != 0);  // three feet, not collinear
    const std::array<geo::Point2<FT>, 3> ccw = geo::counter_clockwise(tri);
    const geo::Point2<double> t{r.com_target_W[0], r.com_target_W[1]};
    const geo::Point2<FT> tf = pf(t.x, t.y);
    BOOST_TEST(geo::strictly_inside(ccw.data(), 3, tf, FT(kMinEdge2)));
    double reach = 0.0;
    for (const auto& v : tri_d) reach = std::max(reach, std::hypot(t.x - v.x, t.y - v.y));
    const double eps = gamma(10) * reach * (1.0 + 1e-6);
    const double claim = r.triangle_margin_m - eps;
    s.min_triangle_margin = std::min(s.min_triangle_margin, r.triangle_margin_m);
    BOOST_TEST(r.triangle_margin_m > 0.0);
    if (claim > 0.0) BOOST_TEST(geo::margin_at_least(ccw.data(), 3, tf, FT(claim), FT(kMinEdge2)), "claimed " << r.triangle_margin_m);
    if (!r.region_valid || r.region_xy.size() < 3) return;
    ++s.with_region;
    std::vector<geo::Point2<FT>> poly;
    double reach_r = 0.0;
    for (const auto& v : r.region_xy) {
      poly.push_back(pf(v[0], v[1]));
      reach_r = std::max(reach_r, std::hypot(t.x - v[0], t.y - v[1]));
    }
    const int n = static_cast<int>(poly.size());
    bool convex = true;
    for (int i = 0; i < n; ++i)
      if (geo::cross(poly[static_cast<std::size_t>(i)], poly[static_cast<std::size_t>((i + 1) % n)],
                     poly[static_cast<std::size_t>((i + 2) % n)]) < FT(0))
        convex = false;
    if (!convex) ++s.region_not_convex;
    s.min_region_margin = std::min(s.min_region_margin, r.region_margin_m);
    BOOST_TEST(geo::strictly_inside(poly.data(), n, tf, FT(kMinEdge2)), "region margin claimed " << r.region_margin_m);
    const double claim_r = r.region_margin_m - gamma(10) * reach_r * (1.0 + 1e-6);
    if (claim_r > 0.0) BOOST_TEST(geo::margin_at_least(poly.data(), n, tf, FT(claim_r), FT(kMinEdge2)));
  }
}

// ---- forces ----

// Σ c_i·a_i·b_i over logged numbers, with its double value, a rigorous bound on that value's rounding error, and the
// exact value on demand.
struct Sum {
  std::array<double, 12> c{}, a{}, b{};
  int n = 0;
  void add(double ci, double ai, double bi) {
    const std::size_t k = static_cast<std::size_t>(n++);
    c[k] = ci, a[k] = ai, b[k] = bi;
  }
  [[nodiscard]] double value() const {
    double v = 0.0;
    for (std::size_t k = 0; k < static_cast<std::size_t>(n); ++k) v += c[k] * a[k] * b[k];
    return v;
  }
  // Each term carries two roundings, the sum n − 1 more: |value() − exact| ≤ γ_{n+1} Σ|c a b| (Higham, Lemma 3.1
  // and eq. 3.5); the bound itself is computed in double, hence the (1 + 4u) on top.
  [[nodiscard]] double error_bound() const {
    double s = 0.0;
    for (std::size_t k = 0; k < static_cast<std::size_t>(n); ++k) s += std::abs(c[k] * a[k] * b[k]);
    return gamma(n + 1) * s * (1.0 + 4 * kU);
  }
  [[nodiscard]] Q exact() const {
    Q v(0);
    for (std::size_t k = 0; k < static_cast<std::size_t>(n); ++k) v += Q(c[k]) * Q(a[k]) * Q(b[k]);
    return v;
  }
};

struct ForceStats {
  long ticks = 0, uncertified = 0, forces = 0, strictly_inside = 0, within_tolerance_only = 0, beyond = 0;
  long exact_decisions = 0;  // comparisons the double filter could not decide
  double worst_ratio = 0.0;  // largest violation / (tol · P) seen
};

// Decides value ≤ limit exactly (value a Sum, limit a double), with the filter first.
bool at_most(const Sum& s, double limit, ForceStats& st) {
  const double v = s.value(), e = s.error_bound();
  if (v + e <= limit) return true;
  if (v - e > limit) return false;
  ++st.exact_decisions;
  return s.exact() <= Q(limit);
}

void check_force(const std::array<double, 3>& f, const harness::GrfRows& r, double x_inf, ForceStats& st,
                 const std::string& where) {
  ++st.forces;
  // The rows of eq. 7–8 on the logged numbers, exactly: the pyramid Σ_j (±t1_j [± t2_j] − μ' n_j) f_j ≤ 0 (square:
  // ±t1, ±t2; diamond: ±t1 ± t2), and f_min ≤ nᵀf ≤ f_max. The tolerance's scale P_k uses the row coefficients as
  // the controller computed them in double (its certificate's |C||f|).
  bool strict = true, within = true;
  const auto judge_row = [&](const Sum& value, double hi, double row_abs) {
    if (at_most(value, hi, st)) return;  // holds with no tolerance at all
    strict = false;
    const double scale = 1.0 + std::max(x_inf, row_abs);
    st.worst_ratio = std::max(st.worst_ratio, (value.value() - hi) / (r.kkt_tolerance * scale));
    if (!at_most(value, hi + r.kkt_tolerance * scale * (1.0 - 4 * kU), st)) within = false;
  };
  const std::array<std::array<double, 2>, 4> signs =
      r.diamond ? std::array<std::array<double, 2>, 4>{{{1, 1}, {1, -1}, {-1, 1}, {-1, -1}}}
                : std::array<std::array<double, 2>, 4>{{{1, 0}, {0, 1}, {0, -1}, {-1, 0}}};
  for (const auto& sg : signs) {
    Sum s;
    double row_abs = 0.0;
    for (std::size_t j = 0; j < 3; ++j) {
      if (sg[0] != 0.0) s.add(sg[0], r.t1[j], f[j]);
      if (sg[1] != 0.0) s.add(sg[1], r.t2[j], f[j]);
      s.add(-r.mu_row, r.normal[j], f[j]);
      const double coeff = sg[0] * r.t1[j] + sg[1] * r.t2[j] - r.mu_row * r.normal[j];
      row_abs += std::abs(coeff * f[j]);
    }
    judge_row(s, 0.0, row_abs);
  }
  Sum fn, minus_fn;
  double n_abs = 0.0;
  for (std::size_t j = 0; j < 3; ++j) {
    fn.add(1.0, r.normal[j], f[j]);
    minus_fn.add(-1.0, r.normal[j], f[j]);
    n_abs += std::abs(r.normal[j] * f[j]);
  }
  judge_row(fn, r.f_max_N, n_abs);         // nᵀf ≤ f_max
  judge_row(minus_fn, -r.f_min_N, n_abs);  // −nᵀf ≤ −f_min
  if (strict) {
    ++st.strictly_inside;
  } else if (within) {
    ++st.within_tolerance_only;
  } else {
    ++st.beyond;
    BOOST_ERROR(where << ": a certified force beyond its certificate's tolerance: f = (" << f[0] << ", " << f[1]
                      << ", " << f[2] << ")");
  }
}

}  // namespace

BOOST_AUTO_TEST_CASE(every_move_com_target_is_inside_with_its_claimed_margin) {
  const std::vector<std::filesystem::path> dirs = run_dirs();
  BOOST_TEST_REQUIRE(!dirs.empty(), "no run directory with a plans.csv under " << logs_root());
  PlanStats total;
  for (const auto& d : dirs) {
    PlanStats s;
    const std::vector<harness::PlanRow> rows = harness::read_plans((d / "plans.csv").string());
    for (const harness::PlanRow& r : rows) check_plan(r, d.filename().string(), s);
    std::printf("%s: %ld targets (%ld with a region; %ld regions not exactly convex), smallest claimed margin %.4f m "
                "in the triangle, %.4f m in the region\n",
                d.filename().c_str(), s.targets, s.with_region, s.region_not_convex, s.min_triangle_margin,
                s.min_region_margin);
    total.targets += s.targets;
    total.with_region += s.with_region;
    total.region_not_convex += s.region_not_convex;
  }
  std::printf("targets: %ld in %zu walks rechecked exactly (%ld with a region)\n", total.targets, dirs.size(),
              total.with_region);
  BOOST_TEST(total.targets > 0);
}

BOOST_AUTO_TEST_CASE(every_certified_force_is_inside_its_pyramid_and_bounds) {
  const std::vector<std::filesystem::path> dirs = run_dirs();
  BOOST_TEST_REQUIRE(!dirs.empty());
  ForceStats total;
  for (const auto& d : dirs) {
    const std::filesystem::path file = d / "grf.bin";
    BOOST_TEST_REQUIRE(std::filesystem::exists(file), d.string() << " has a plans.csv but no grf.bin");
    ForceStats s;
    const std::string where = d.filename().string();
    harness::read_grf_log(file.string(), [&](const harness::GrfTick& t) {
      ++s.ticks;
      if (!t.certified) {
        ++s.uncertified;
        return;
      }
      double x_inf = 0.0;
      for (std::size_t leg = 0; leg < 4; ++leg)
        if ((t.mask & (1U << leg)) != 0)
          for (double v : t.force_W[leg]) x_inf = std::max(x_inf, std::abs(v));
      for (std::size_t leg = 0; leg < 4; ++leg)
        if ((t.mask & (1U << leg)) != 0) check_force(t.force_W[leg], t.rows[leg], x_inf, s, where);
    });
    std::printf("%s: %ld ticks (%ld uncertified, not checked), %ld certified forces: %ld strictly inside, %ld within "
                "the certificate's tolerance only (worst %.3g of it), %ld beyond; %ld comparisons decided in "
                "rationals\n",
                where.c_str(), s.ticks, s.uncertified, s.forces, s.strictly_inside, s.within_tolerance_only,
                s.worst_ratio, s.beyond, s.exact_decisions);
    BOOST_TEST(s.ticks > 0, where);
    BOOST_TEST(s.beyond == 0, where);
    total.forces += s.forces;
    total.beyond += s.beyond;
  }
  std::printf("forces: %ld certified forces of %zu walks rechecked exactly, %ld beyond their certificate\n",
              total.forces, dirs.size(), total.beyond);
  BOOST_TEST(total.forces > 0);
}
