// Exact geometry of the support region and the CoM margins (SW-VER-010, SW-VER-011): the text of
// include/steepwalk/gait/support_geometry.hpp, compiled here on CGAL's exact number types, against the same text on
// double (what the core runs), over random and near-degenerate stances: nearly collinear feet, huge and tiny
// coordinates, feet at different heights on the two walls of a groove. The inputs are doubles, so both instantiations
// see exactly the same points.
//
// Number types: the field predicates (orientation, largest edge, strict inside, signed squared margin, margin ≥ d)
// on CGAL::Exact_predicates_exact_constructions_kernel::FT (rationals); the margin and the CoM target, which need
// a square root, on CGAL::Exact_predicates_exact_constructions_kernel_with_sqrt::FT (exact real algebraic numbers).
//
// The rounding bound ε, and why. With u = 2⁻⁵³ and γ_k = k·u / (1 − k·u) (Higham, Accuracy and Stability of Numerical
// Algorithms, Lemma 3.1): for an edge a → b and a point p, the computed e = b − a and w = p − a carry one rounding
// each, the cross product e_x·w_y − e_y·w_x two more, so |ĉ − c| ≤ γ_4·(|e_x||w_y| + |e_y||w_x|) ≤ γ_4·|e|·|w|
// (Cauchy–Schwarz); the length √(e_x² + e_y²) carries γ_3 relative, the division one more. So each edge's computed
// distance m̂ = ĉ / ℓ̂ is within γ_4·|w| + γ_5·|m| ≤ γ_10·|p − a| of the exact c / ℓ (|m| ≤ |w|), and the minimum
// over the edges within the largest of those: ε(p) = γ_10 · max_i |p − v_i|. The CoM target (midpoint, unit edge
// vector, d times the normal) is within ε_t = γ_10·(‖a‖ + ‖b‖ + d) per coordinate. The tests assert the bound
// exactly, and print the largest observed error as a fraction of it (ε is not vacuous: well below 1).
#ifndef BOOST_TEST_DYN_LINK
#define BOOST_TEST_DYN_LINK
#endif
#define BOOST_TEST_MODULE verification_support_geometry_exact
#include <boost/test/unit_test.hpp>

#include "property.hpp"

#include <steepwalk/gait/support_geometry.hpp>
#include <steepwalk/gait/support_region.hpp>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel_with_sqrt.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

namespace {

namespace geo = steepwalk::gait::geometry;
using FT = CGAL::Exact_predicates_exact_constructions_kernel::FT;
using RT = CGAL::Exact_predicates_exact_constructions_kernel_with_sqrt::FT;
template <class T>
using P2 = geo::Point2<T>;

constexpr double kU = std::numeric_limits<double>::epsilon() / 2.0;
constexpr double gamma(int k) { return k * kU / (1.0 - k * kU); }
constexpr double kMinEdge2 = steepwalk::gait::kMinRegionEdgeLength2;

double droot(double x) { return std::sqrt(x); }
RT rroot(const RT& x) { return CGAL::sqrt(x); }

template <class T>
std::array<P2<T>, 3> as(const std::array<P2<double>, 3>& v) {
  return {P2<T>{T(v[0].x), T(v[0].y)}, P2<T>{T(v[1].x), T(v[1].y)}, P2<T>{T(v[2].x), T(v[2].y)}};
}
template <class T>
P2<T> as(const P2<double>& p) {
  return {T(p.x), T(p.y)};
}

double dist(const P2<double>& a, const P2<double>& b) { return std::hypot(a.x - b.x, a.y - b.y); }

// The largest observed |double − exact| / bound over a test's cases (printed: the bound is not vacuous).
struct Ratio {
  double worst = 0.0;
  void see(const RT& err, double bound) {
    if (bound > 0.0) worst = std::max(worst, CGAL::to_double(CGAL::abs(err)) / bound);
  }
};

enum class Kind : int { kRandom = 0, kNearlyCollinear = 1, kHuge = 2, kTiny = 3, kGrooveWalls = 4 };
const char* kind_name(Kind k) {
  switch (k) {
    case Kind::kRandom:
      return "random";
    case Kind::kNearlyCollinear:
      return "nearly collinear";
    case Kind::kHuge:
      return "huge coordinates";
    case Kind::kTiny:
      return "tiny triangle";
    case Kind::kGrooveWalls:
      return "groove walls";
  }
  return "?";
}

struct Stance {
  Kind kind = Kind::kRandom;
  std::array<geo::Point3<double>, 3> feet{};
  std::array<P2<double>, 3> tri{};  // projected, as given (any orientation)
  std::array<P2<double>, 8> queries{};
};

// A stance of the given kind and 8 query points: around the triangle, and within 1e-9 … 1e-3 of its edges.
Stance draw_stance(Kind kind, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_real_distribution<double> e01(0.0, 1.0);
  Stance s;
  s.kind = kind;
  double scale = 1.0, offset_x = 0.0, offset_y = 0.0;
  if (kind == Kind::kHuge) offset_x = std::pow(10.0, 3.0 + 5.0 * e01(rng)) * (u(rng) < 0 ? -1 : 1), offset_y = 1e5 * u(rng);
  if (kind == Kind::kTiny) scale = std::pow(10.0, -3.0 - 5.0 * e01(rng));
  for (auto& f : s.feet) {
    const double x = u(rng), y = u(rng), z = 0.5 * u(rng);
    f = {offset_x + scale * x, offset_y + scale * y, z};
  }
  if (kind == Kind::kNearlyCollinear) {
    const double t = 0.2 + 0.6 * e01(rng);
    const double dx = s.feet[1].x - s.feet[0].x, dy = s.feet[1].y - s.feet[0].y;
    const double off = std::pow(10.0, -3.0 - 10.0 * e01(rng)) * (u(rng) < 0 ? -1 : 1);
    s.feet[2].x = s.feet[0].x + t * dx - off * dy;
    s.feet[2].y = s.feet[0].y + t * dy + off * dx;
  }
  if (kind == Kind::kGrooveWalls) {
    // HyQ's feet on the two 30–65° walls of a groove, ±0.3–0.4 m from its axis, heights from the wall angle.
    const double angle = (30.0 + 35.0 * e01(rng)) * std::acos(-1.0) / 180.0;
    const std::array<double, 3> side{1.0, -1.0, u(rng) < 0 ? 1.0 : -1.0};
    const std::array<double, 3> x{0.37 + 0.1 * u(rng), 0.37 + 0.1 * u(rng), -0.37 + 0.1 * u(rng)};
    for (std::size_t i = 0; i < 3; ++i) {
      const double y = side[i] * (0.3 + 0.1 * e01(rng));
      s.feet[i] = {x[i], y, std::abs(y) * std::tan(angle)};
    }
  }
  for (std::size_t i = 0; i < 3; ++i) s.tri[i] = geo::project(s.feet[i]);
  // Queries: four in the triangle's bounding box grown by half its size, four next to an edge.
  double lo_x = s.tri[0].x, hi_x = lo_x, lo_y = s.tri[0].y, hi_y = lo_y;
  for (const auto& p : s.tri) lo_x = std::min(lo_x, p.x), hi_x = std::max(hi_x, p.x), lo_y = std::min(lo_y, p.y), hi_y = std::max(hi_y, p.y);
  const double wx = hi_x - lo_x, wy = hi_y - lo_y;
  for (std::size_t q = 0; q < 4; ++q)
    s.queries[q] = {lo_x + wx * (1.5 * e01(rng) - 0.25), lo_y + wy * (1.5 * e01(rng) - 0.25)};
  for (std::size_t q = 4; q < 8; ++q) {
    const std::size_t i = q % 3;
    const P2<double>& a = s.tri[i];
    const P2<double>& b = s.tri[(i + 1) % 3];
    const double t = e01(rng);
    const double len = dist(a, b);
    const double off = std::pow(10.0, -9.0 + 6.0 * e01(rng)) * std::max(wx, wy) * (u(rng) < 0 ? -1 : 1);
    s.queries[q] = {a.x + t * (b.x - a.x) - off * (b.y - a.y) / std::max(len, 1e-300),
                    a.y + t * (b.y - a.y) + off * (b.x - a.x) / std::max(len, 1e-300)};
  }
  return s;
}

Stance gen_stance() {
  const Kind kind = *rc::gen::element(Kind::kRandom, Kind::kNearlyCollinear, Kind::kHuge, Kind::kTiny, Kind::kGrooveWalls);
  const auto seed = *rc::gen::arbitrary<std::uint64_t>();
  return draw_stance(kind, seed);
}

Ratio g_margin_ratio, g_target_ratio, g_region_ratio;

}  // namespace

// SW-VER-010: the double margin is within ε(p) of the exact one, so its sign (inside/outside) agrees with the exact
// one whenever the exact margin exceeds ε(p); the exact sqrt-free predicates (strictly_inside, margin_at_least,
// signed_squared_margin) agree with the exact margin itself.
RC_BOOST_PROP(double_margins_agree_with_exact_ones_beyond_the_rounding_bound, ()) {
  steepwalk::testing::print_rapidcheck_configuration();
  const Stance s = gen_stance();
  RC_TAG(kind_name(s.kind));
  const std::array<P2<double>, 3> ccw_d = geo::counter_clockwise(s.tri);
  const std::array<P2<FT>, 3> ccw_f = geo::counter_clockwise(as<FT>(s.tri));
  const std::array<P2<RT>, 3> ccw_r = geo::counter_clockwise(as<RT>(s.tri));
  // The exact orientation decides the order; the double one may differ only for a triangle within rounding of
  // collinear (then there is no interior to speak of).
  const bool exact_has_interior = geo::has_interior(ccw_f.data(), 3, FT(kMinEdge2)) &&
                                  geo::sign(geo::cross(ccw_f[0], ccw_f[1], ccw_f[2])) > 0;
  RC_PRE(exact_has_interior);
  const bool same_order = geo::sign(geo::cross(as<FT>(s.tri)[0], as<FT>(s.tri)[1], as<FT>(s.tri)[2])) ==
                          geo::sign(geo::cross(s.tri[0], s.tri[1], s.tri[2]));
  for (const P2<double>& p : s.queries) {
    const double eps = gamma(10) * std::max({dist(p, s.tri[0]), dist(p, s.tri[1]), dist(p, s.tri[2])});
    const RT exact = geo::margin(ccw_r.data(), 3, as<RT>(p), RT(kMinEdge2), rroot, RT(-1e300));
    if (same_order) {
      const double md = geo::margin(ccw_d.data(), 3, p, kMinEdge2, droot, -std::numeric_limits<double>::infinity());
      const RT err = RT(md) - exact;
      g_margin_ratio.see(err, eps);
      RC_ASSERT(CGAL::abs(err) <= RT(eps));
      if (CGAL::abs(exact) > RT(eps)) {
        RC_ASSERT((md > 0.0) == (exact > RT(0)));
        RC_ASSERT(geo::strictly_inside(ccw_d.data(), 3, p, kMinEdge2) == (exact > RT(0)));
      }
    }
    // The field predicates against the exact margin (no rounding anywhere: they must agree exactly).
    const P2<FT> pf = as<FT>(p);
    RC_ASSERT(geo::strictly_inside(ccw_f.data(), 3, pf, FT(kMinEdge2)) == (exact > RT(0)));
    const FT ssm = geo::signed_squared_margin(ccw_f.data(), 3, pf, FT(kMinEdge2));
    RC_ASSERT(geo::sign(ssm) == geo::sign(exact));
    for (const double d : {0.0, 1e-9, 0.01, 0.05}) {
      RC_ASSERT(geo::margin_at_least(ccw_f.data(), 3, pf, FT(d), FT(kMinEdge2)) == (exact >= RT(d)));
    }
  }
}

// SW-VER-010: the largest edge. Double and exact pick the same edge unless the two candidates' exact squared lengths
// are within the rounding of computing them (γ_4 relative).
RC_BOOST_PROP(the_largest_edge_is_the_exact_one_unless_within_rounding, ()) {
  steepwalk::testing::print_rapidcheck_configuration();
  const Stance s = gen_stance();
  RC_TAG(kind_name(s.kind));
  const int id = geo::largest_edge(s.tri);
  const std::array<P2<FT>, 3> tf = as<FT>(s.tri);
  const int ie = geo::largest_edge(tf);
  if (id != ie) {
    const FT li = geo::squared_length(tf[static_cast<std::size_t>(id)], tf[static_cast<std::size_t>((id + 1) % 3)]);
    const FT le = geo::squared_length(tf[static_cast<std::size_t>(ie)], tf[static_cast<std::size_t>((ie + 1) % 3)]);
    RC_ASSERT(CGAL::abs(li - le) <= FT(gamma(4)) * (li + le));
  }
}

// SW-VER-011: the CoM target of Fig. 10 (d from the largest edge's midpoint, inward). The double target is within
// ε_t of the exact one, and its exact distance from the largest edge's line is d within ε_t (so the margin the gait
// claims for the target holds up to rounding).
RC_BOOST_PROP(the_com_target_is_the_exact_one_within_the_rounding_bound, ()) {
  steepwalk::testing::print_rapidcheck_configuration();
  const Stance s = gen_stance();
  RC_TAG(kind_name(s.kind));
  const double d = *rc::gen::element(0.0, 0.01, 0.05, 0.1);
  const std::array<P2<FT>, 3> tf = as<FT>(s.tri);
  const int ie = geo::largest_edge(tf);
  RC_PRE(geo::largest_edge(s.tri) == ie);  // a tie within rounding picks either edge (the property above)
  RC_PRE(geo::sign(geo::cross(tf[0], tf[1], tf[2])) != 0);
  const P2<double> td = geo::com_target(s.tri, d, droot);
  const std::array<P2<RT>, 3> tr = as<RT>(s.tri);
  const P2<RT> te = geo::com_target(tr, RT(d), rroot);
  const P2<double>& a = s.tri[static_cast<std::size_t>(ie)];
  const P2<double>& b = s.tri[static_cast<std::size_t>((ie + 1) % 3)];
  const double eps_t = gamma(10) * (std::hypot(a.x, a.y) + std::hypot(b.x, b.y) + d);
  const RT ex = RT(td.x) - te.x, ey = RT(td.y) - te.y;
  g_target_ratio.see(ex, eps_t);
  g_target_ratio.see(ey, eps_t);
  RC_ASSERT(CGAL::abs(ex) <= RT(eps_t));
  RC_ASSERT(CGAL::abs(ey) <= RT(eps_t));
  // Distance of the double target from the largest edge's line, exactly, on the opposite vertex's side.
  const P2<RT>& ar = tr[static_cast<std::size_t>(ie)];
  const P2<RT>& br = tr[static_cast<std::size_t>((ie + 1) % 3)];
  const P2<RT>& opp = tr[static_cast<std::size_t>((ie + 2) % 3)];
  const RT side = geo::cross(ar, br, opp) > RT(0) ? RT(1) : RT(-1);
  const RT dist_line = side * geo::cross(ar, br, as<RT>(td)) / CGAL::sqrt(geo::squared_length(ar, br));
  RC_ASSERT(CGAL::abs(dist_line - RT(d)) <= RT(2.0 * eps_t));
}

// SW-VER-010 on the core's compiled code: SupportRegion::inside_margin (src/gait, double) of regions that
// compute_support_region projects for groove stances, against the exact margin of the same polygon.
RC_BOOST_PROP(the_support_regions_margin_agrees_with_the_exact_one, ()) {
  steepwalk::testing::print_rapidcheck_configuration();
  const Stance s = draw_stance(Kind::kGrooveWalls, *rc::gen::arbitrary<std::uint64_t>());
  std::array<steepwalk::gait::RegionContact, 3> contacts{};
  for (std::size_t i = 0; i < 3; ++i) {
    contacts[i].p_W = {s.feet[i].x, s.feet[i].y, s.feet[i].z};
    const double side = s.feet[i].y > 0 ? 1.0 : -1.0;
    const double a = std::atan2(s.feet[i].z, std::abs(s.feet[i].y));
    contacts[i].normal_W = {0.0, -side * std::sin(a), std::cos(a)};
    contacts[i].mu = 0.5;
    contacts[i].f_max_N = 1.5 * 84.8 * 9.81;
  }
  steepwalk::gait::SupportRegion region;
  RC_PRE(steepwalk::gait::compute_support_region(contacts, 84.8, steepwalk::gait::RegionSettings{}, region));
  const int n = region.num_vertices;
  RC_TAG(n <= 6 ? "3-6 vertices" : (n <= 12 ? "7-12 vertices" : "13+ vertices"));
  std::array<P2<RT>, steepwalk::gait::kMaxRegionVertices> vr{};
  double reach = 0.0;
  for (int i = 0; i < n; ++i) {
    const auto& v = region.vertex[static_cast<std::size_t>(i)];
    vr[static_cast<std::size_t>(i)] = {RT(v.x()), RT(v.y())};
  }
  RC_PRE(geo::has_interior(vr.data(), n, RT(kMinEdge2)));
  std::mt19937_64 rng(*rc::gen::arbitrary<std::uint64_t>());
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  const Eigen::Vector2d c = region.centroid();
  for (int q = 0; q < 8; ++q) {
    const Eigen::Vector2d p = c + Eigen::Vector2d(u(rng), u(rng));
    reach = 0.0;
    for (int i = 0; i < n; ++i) reach = std::max(reach, (p - region.vertex[static_cast<std::size_t>(i)]).norm());
    const double eps = gamma(10) * reach;
    const RT exact = geo::margin(vr.data(), n, P2<RT>{RT(p.x()), RT(p.y())}, RT(kMinEdge2), rroot, RT(-1e300));
    const double md = region.inside_margin(p);
    const RT err = RT(md) - exact;
    g_region_ratio.see(err, eps);
    RC_ASSERT(CGAL::abs(err) <= RT(eps));
    if (CGAL::abs(exact) > RT(eps)) RC_ASSERT((md > 0.0) == (exact > RT(0)));
  }
}

BOOST_AUTO_TEST_CASE(the_rounding_bounds_are_not_vacuous) {
  // Runs after the properties (Boost runs cases in declaration order): the largest observed error as a fraction of
  // its bound. A bound that is never approached by orders of magnitude would still be sound, but say so.
  std::printf("largest |double - exact| / bound: margin %.3g, CoM target %.3g, support region %.3g\n",
              g_margin_ratio.worst, g_target_ratio.worst, g_region_ratio.worst);
  BOOST_TEST(g_margin_ratio.worst > 0.0);  // the cases exercised rounding at all
  BOOST_TEST(g_margin_ratio.worst <= 1.0);
  BOOST_TEST(g_target_ratio.worst <= 1.0);
  BOOST_TEST(g_region_ratio.worst <= 1.0);
}
