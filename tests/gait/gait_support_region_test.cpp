// Support region of three feet with friction (Bretl & Lall's iterative projection, support_region.hpp) against
// independent oracles: the geometric triangle (frictionless limit: with μ large on flat ground the region is the
// triangle), the static-equilibrium equations checked directly on each vertex's forces, the controller's GRF QP,
// and shrinking with smaller μ on slopes.
#define BOOST_TEST_MODULE gait_support_region
#define BOOST_TEST_DYN_LINK
#include <boost/test/unit_test.hpp>

#include <property.hpp>

#include <steepwalk/control/grf_optimizer.hpp>
#include <steepwalk/gait/support_region.hpp>

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>

using namespace steepwalk;
using gait::RegionContact;
using gait::SupportRegion;
using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;

namespace {

constexpr double kMass = 84.756;
constexpr double kG = 9.81;

double cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

double triangle_area(const std::array<RegionContact, 3>& c) {
  return 0.5 * std::abs(cross2(c[1].p_W.head<2>() - c[0].p_W.head<2>(), c[2].p_W.head<2>() - c[0].p_W.head<2>()));
}

// Signed distance of p inside the triangle (> 0 inside).
double triangle_margin(const std::array<RegionContact, 3>& c, const Vec2& p) {
  std::array<Vec2, 3> v{c[0].p_W.head<2>(), c[1].p_W.head<2>(), c[2].p_W.head<2>()};
  if (cross2(v[1] - v[0], v[2] - v[0]) < 0) std::swap(v[1], v[2]);
  double m = 1e9;
  for (int i = 0; i < 3; ++i) {
    const Vec2 a = v[static_cast<std::size_t>(i)], b = v[static_cast<std::size_t>((i + 1) % 3)];
    m = std::min(m, cross2(b - a, p - a) / (b - a).norm());
  }
  return m;
}

// The equations of the region, checked on a vertex's forces: Σf = m g ẑ, Σ(p_i − c) × f_i = 0 (x, y and z), each
// force in its pyramid and bounds.
double equilibrium_violation(const std::array<RegionContact, 3>& contacts, const Vec2& c_xy,
                             const std::array<Vec3, 3>& f, control::FrictionPyramid pyramid, const Vec3& walk_dir) {
  Vec3 force = Vec3::Zero(), moment = Vec3::Zero();
  const Vec3 c(c_xy.x(), c_xy.y(), 0.7);  // any height: the moment balance does not depend on it
  double worst = 0.0;
  for (std::size_t i = 0; i < 3; ++i) {
    force += f[i];
    moment += (contacts[i].p_W - c).cross(f[i]);
    control::GrfContact k;
    k.normal_W = contacts[i].normal_W;
    k.f_min_N = contacts[i].f_min_N;
    k.f_max_N = contacts[i].f_max_N;
    Vec3 t1, t2;
    control::contact_tangents(k.normal_W, walk_dir, t1, t2);
    const double margin = control::contact_margin(k, t1, t2, control::pyramid_mu(contacts[i].mu, pyramid), f[i]);
    worst = std::max(worst, -margin);
  }
  worst = std::max(worst, (force - Vec3(0, 0, kMass * kG)).norm());
  worst = std::max(worst, moment.norm());
  return worst;
}

std::array<RegionContact, 3> hyq_flat(double mu) {
  // LF, RF, LH contact points of HyQ's default stand (feet at ±0.367, ±0.323).
  std::array<RegionContact, 3> c{};
  c[0].p_W = Vec3(0.367, 0.323, 0.0);
  c[1].p_W = Vec3(0.367, -0.323, 0.0);
  c[2].p_W = Vec3(-0.367, 0.323, 0.0);
  for (auto& k : c) {
    k.mu = mu;
    k.f_max_N = 10.0 * kMass;
  }
  return c;
}

Vec3 groove_normal(double theta, bool left) {
  return left ? Vec3(0.0, -std::sin(theta), std::cos(theta)) : Vec3(0.0, std::sin(theta), std::cos(theta));
}

}  // namespace

BOOST_AUTO_TEST_CASE(large_mu_on_flat_ground_gives_the_triangle) {
  const auto c = hyq_flat(50.0);
  SupportRegion r;
  BOOST_REQUIRE(gait::compute_support_region(c, kMass, gait::RegionSettings{}, r));
  BOOST_TEST(r.valid);
  BOOST_TEST(std::abs(r.inner_area_m2 - triangle_area(c)) < 1e-3 * triangle_area(c));
  BOOST_TEST(r.num_vertices == 3);  // collinear LP answers merged away
  for (int i = 0; i < r.num_vertices; ++i) {
    const Vec2 v = r.vertex[static_cast<std::size_t>(i)];
    double nearest = 1e9;
    for (const auto& k : c) nearest = std::min(nearest, (k.p_W.head<2>() - v).norm());
    BOOST_TEST(nearest < 1e-6);  // the vertices are the feet
  }
  // Flat ground: friction is not needed at all, so even small μ leaves the triangle.
  const auto c_small = hyq_flat(0.05);
  BOOST_REQUIRE(gait::compute_support_region(c_small, kMass, gait::RegionSettings{}, r));
  BOOST_TEST(std::abs(r.inner_area_m2 - triangle_area(c)) < 1e-3 * triangle_area(c));
}

BOOST_AUTO_TEST_CASE(small_mu_on_slopes_shrinks_the_region) {
  // All three feet on a 30° slope rising towards +y: static equilibrium needs μ ≥ tan 30° ≈ 0.577.
  const double th = 30.0 * std::numbers::pi / 180.0;
  auto c = hyq_flat(1.0);
  for (auto& k : c) {
    k.normal_W = Vec3(0.0, -std::sin(th), std::cos(th));
    k.p_W.z() = k.p_W.y() * std::tan(th);
  }
  SupportRegion r1, r06;
  BOOST_REQUIRE(gait::compute_support_region(c, kMass, gait::RegionSettings{}, r1));
  for (auto& k : c) k.mu = 0.6;
  BOOST_REQUIRE(gait::compute_support_region(c, kMass, gait::RegionSettings{}, r06));
  BOOST_TEST(r06.inner_area_m2 < r1.inner_area_m2);
  BOOST_TEST(r1.inner_area_m2 <= triangle_area(c) * (1.0 + 1e-9));
  for (auto& k : c) k.mu = 0.5;
  SupportRegion r05;
  BOOST_TEST(!gait::compute_support_region(c, kMass, gait::RegionSettings{}, r05));
  BOOST_TEST((r05.last_lp_status == gait::LpStatus::kInfeasible));
}

BOOST_AUTO_TEST_CASE(groove_region_and_its_vertex_forces) {
  // The paper's case: 50° groove, μ = 0.5, RH about to swing (LF, LH on the left wall, RF on the right one).
  const double th = 50.0 * std::numbers::pi / 180.0;
  std::array<RegionContact, 3> c{};
  const std::array<Vec3, 3> p{Vec3(0.367, 0.324, 0.0), Vec3(0.367, -0.324, 0.0), Vec3(-0.367, 0.324, 0.0)};
  const std::array<bool, 3> left{true, false, true};
  for (std::size_t i = 0; i < 3; ++i) {
    c[i].p_W = p[i];
    c[i].p_W.z() = std::abs(p[i].y()) * std::tan(th);
    c[i].normal_W = groove_normal(th, left[i]);
    c[i].mu = 0.5;
    c[i].f_max_N = 10.0 * kMass;
  }
  for (auto pyr : {control::FrictionPyramid::kCircumscribed, control::FrictionPyramid::kInscribed}) {
    gait::RegionSettings s;
    s.pyramid = pyr;
    SupportRegion r;
    BOOST_REQUIRE(gait::compute_support_region(c, kMass, s, r));
    BOOST_TEST(r.inner_area_m2 > 0.01);
    BOOST_TEST(r.inner_area_m2 < triangle_area(c));  // friction-limited
    BOOST_TEST(r.outer_area_m2 - r.inner_area_m2 <= s.area_tolerance_m2 + 1e-12);
    for (int i = 0; i < r.num_vertices; ++i) {
      const std::size_t u = static_cast<std::size_t>(i);
      BOOST_TEST(equilibrium_violation(c, r.vertex[u], r.vertex_forces_W[u], pyr, s.walk_direction_W) < 1e-6);
    }
    // The controller's own QP finds forces at the centroid (an independent solver on the same rows).
    control::ControllerConfig cc;
    cc.regularization = control::Regularization::kForceNorm;
    cc.alpha = 1e-6;
    cc.friction_pyramid = pyr;
    control::GrfOptimizer qp(cc);
    control::GrfScene scene;
    scene.num_contacts = 3;
    const Vec2 cen = r.centroid();
    BOOST_TEST(r.inside_margin(cen) > 0.0);
    const Vec3 com(cen.x(), cen.y(), 0.9);
    for (std::size_t i = 0; i < 3; ++i) {
      scene.contacts[i].p_com_W = c[i].p_W - com;
      scene.contacts[i].normal_W = c[i].normal_W;
      scene.contacts[i].mu = 0.5;
      scene.contacts[i].f_max_N = 10.0 * kMass;
    }
    scene.b << 0, 0, kMass * kG, 0, 0, 0;
    const auto& res = qp.solve(scene, false);
    BOOST_TEST(res.certified);
    BOOST_TEST(res.wrench_residual < 1e-3 * kMass * kG);
    // And none 3 cm outside the region along an edge normal: the region is the whole equilibrium set (up to the
    // area tolerance).
    const Vec2 a = r.vertex[0], b = r.vertex[1];
    const Vec2 n_out = Vec2((b - a).y(), -(b - a).x()).normalized();
    const Vec2 outside = 0.5 * (a + b) + 0.03 * n_out;
    const Vec3 com_out(outside.x(), outside.y(), 0.9);
    for (std::size_t i = 0; i < 3; ++i) scene.contacts[i].p_com_W = c[i].p_W - com_out;
    const auto& res_out = qp.solve(scene, false);
    BOOST_TEST(!(res_out.certified && res_out.wrench_residual < 1e-3 * kMass * kG));
  }
}

// Random feet, normals and μ: every vertex carries forces that satisfy the equilibrium equations and lies inside
// the triangle; more friction never shrinks the region; the region is convex and counter-clockwise.
RC_BOOST_PROP(region_vertices_are_certified_equilibria, ()) {
  steepwalk::testing::print_rapidcheck_configuration();
  const auto unit = [](int k) { return static_cast<double>(k) / 1000.0; };
  std::array<RegionContact, 3> c{};
  // With vertical normals the region lies inside the triangle; with tilted ones it may leave it (walls can squeeze
  // the robot: Bretl & Lall), so containment is asserted on flat cases only.
  const bool flat = *rc::gen::arbitrary<bool>();
  const std::array<Vec2, 3> nominal{Vec2(0.37, 0.32), Vec2(0.37, -0.32), Vec2(-0.37, 0.32)};
  for (std::size_t i = 0; i < 3; ++i) {
    const double dx = unit(*rc::gen::inRange(-100, 100));
    const double dy = unit(*rc::gen::inRange(-80, 80));
    const double dz = unit(*rc::gen::inRange(-100, 100));
    c[i].p_W = Vec3(nominal[i].x() + dx, nominal[i].y() + dy, dz);
    const double tilt = flat ? 0.0 : unit(*rc::gen::inRange(0, 700));  // rad, up to 40°
    const double az = unit(*rc::gen::inRange(0, 6283));
    c[i].normal_W = Vec3(std::sin(tilt) * std::cos(az), std::sin(tilt) * std::sin(az), std::cos(tilt));
    c[i].mu = unit(*rc::gen::inRange(300, 1500));
    c[i].f_max_N = 10.0 * kMass;
  }
  const auto pyr = *rc::gen::element(control::FrictionPyramid::kCircumscribed, control::FrictionPyramid::kInscribed);
  gait::RegionSettings s;
  s.pyramid = pyr;
  SupportRegion r;
  if (!gait::compute_support_region(c, kMass, s, r)) {
    RC_TAG("infeasible");
    RC_ASSERT(r.last_lp_status == gait::LpStatus::kInfeasible);
    return;
  }
  RC_ASSERT(r.num_vertices >= 1);
  for (int i = 0; i < r.num_vertices; ++i) {
    const std::size_t u = static_cast<std::size_t>(i);
    if (flat) RC_ASSERT(triangle_margin(c, r.vertex[u]) > -1e-6);
    RC_ASSERT(equilibrium_violation(c, r.vertex[u], r.vertex_forces_W[u], pyr, s.walk_direction_W) < 1e-6);
  }
  for (int i = 0; r.num_vertices >= 3 && i < r.num_vertices; ++i) {
    const std::size_t a = static_cast<std::size_t>(i), b = static_cast<std::size_t>((i + 1) % r.num_vertices),
                      d = static_cast<std::size_t>((i + 2) % r.num_vertices);
    RC_ASSERT(cross2(r.vertex[b] - r.vertex[a], r.vertex[d] - r.vertex[b]) > -1e-9);  // convex, CCW
  }
  RC_ASSERT(r.inner_area_m2 <= r.outer_area_m2 + 1e-12);
  auto more = c;
  for (auto& k : more) k.mu *= 2.0;
  SupportRegion r2;
  RC_ASSERT(gait::compute_support_region(more, kMass, s, r2));
  RC_ASSERT(r2.inner_area_m2 >= r.inner_area_m2 - 2.0 * s.area_tolerance_m2 - 1e-9);
}
