// Swing collisions with FCL (SW-VER-020 … 023): every planned swing of the acceptance walks (their swings.csv: the
// swing leg's joint references, the controller's planned joint path, placed at the true base pose every 5 ms), of
// short walks over random grooves (30–65°) and of walks over a box step is checked with FCL's continuous collision
// against the terrain, and every logged configuration for interference between the legs and the trunk.
//
// Geometry: the simulator's collision shapes (sim::hyq_contact_spheres, whose sizes are documented assumptions):
// the foot sphere, the thigh capsule (r 0.04 m, HFE to KFE), the shin capsule (r 0.02 m, KFE to 0.06 m short of the
// foot centre), the trunk box. Terrain: the union of fcl::Halfspace solids (the V-groove z ≤ |y| tan θ is the union
// of its two walls' half-spaces; flat ground and slopes are one; a box step adds an fcl::Box).
//
// Rules, per swing, between consecutive samples (fcl::continuousCollide, 10 sub-samples per 5 ms step, the links'
// translation interpolated and their rotation the step's start: FCL's linear-motion interpolation needs a finite
// bounding box, which a half-space has not; the fastest swing joint rate, ≈ 1.5 rad/s, turns a 0.35 m link by
// ≤ 2.6 mm within a step, and the next step starts from the exact pose):
//   - thigh and shin never touch the terrain during a swing, up to the step in which the planned foot reaches the
//     terrain in the touchdown phase (after it, the reference presses on into the surface by design: the search of
//     Sec. 3.3 stops on the measured contact force, not on the plan);
//   - the foot sphere does not touch it between the lift-off knot and the pre-touchdown knot (τ in [0.2, 0.8]·t_sw,
//     GaitConfig's liftoff_fraction and approach_fraction): before, it is leaving its foothold; after, it is in the
//     touchdown phase, where contact is the goal;
//   - in every logged configuration (measured joint angles), no leg's thigh or shin capsule touches another leg's,
//     and no shin touches the trunk box.
#ifndef BOOST_TEST_DYN_LINK
#define BOOST_TEST_DYN_LINK
#endif
#define BOOST_TEST_MODULE verification_swing_collision
#include <boost/test/unit_test.hpp>

#include "property.hpp"

#include <steepwalk/gait/config.hpp>
#include <steepwalk/harness/certificate_log.hpp>
#include <steepwalk/harness/run.hpp>
#include <steepwalk/model/hyq_model.hpp>
#include <steepwalk/sim/contact.hpp>

#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/continuous_collision.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace {

namespace harness = steepwalk::harness;
namespace model = steepwalk::model;
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Tf = fcl::Transform3d;

constexpr double kPi = 3.14159265358979323846;

const model::HyqModel& hyq() {
  static const model::HyqModel m;
  return m;
}

// The collision shapes of one leg in its body frames (from the simulator's sphere list).
struct LegShapes {
  int upper = 0, lower = 0;
  Vec3 thigh_a, thigh_b, shin_a, shin_b, foot;
  double thigh_r = 0.0, shin_r = 0.0, foot_r = 0.0;
};
struct RobotShapes {
  std::array<LegShapes, 4> legs{};
  Vec3 trunk_lo = Vec3::Zero(), trunk_hi = Vec3::Zero();
};

RobotShapes robot_shapes() {
  const std::vector<steepwalk::sim::ContactSphere> s = steepwalk::sim::hyq_contact_spheres(hyq());
  RobotShapes r;
  // Layout of hyq_contact_spheres: 4 feet, then per leg thigh (2) and shin (2), then the 8 trunk corners.
  for (int l = 0; l < 4; ++l) {
    LegShapes& g = r.legs[static_cast<std::size_t>(l)];
    const auto& f = s[static_cast<std::size_t>(l)];
    g.lower = f.body;
    g.foot = f.center_B;
    g.foot_r = f.radius;
    const std::size_t k = 4 + 4 * static_cast<std::size_t>(l);
    g.upper = s[k].body;
    g.thigh_a = s[k].center_B, g.thigh_b = s[k + 1].center_B, g.thigh_r = s[k].radius;
    g.shin_a = s[k + 2].center_B, g.shin_b = s[k + 3].center_B, g.shin_r = s[k + 2].radius;
  }
  r.trunk_lo = Vec3::Constant(1e9), r.trunk_hi = Vec3::Constant(-1e9);
  for (std::size_t k = 20; k < s.size(); ++k) {
    r.trunk_lo = r.trunk_lo.cwiseMin(s[k].center_B);
    r.trunk_hi = r.trunk_hi.cwiseMax(s[k].center_B);
  }
  return r;
}

// A capsule from a to b (W) as FCL's z-aligned, origin-centred capsule and its pose.
Tf capsule_pose(const Vec3& a, const Vec3& b) {
  Tf t = Tf::Identity();
  t.translation() = 0.5 * (a + b);
  const Vec3 d = (b - a).normalized();
  t.linear() = Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), d).toRotationMatrix();
  return t;
}

// Poses (W) of one leg's shapes at joint angles q (12) and the base pose.
struct LegPoses {
  Vec3 thigh_a, thigh_b, shin_a, shin_b, foot;
};
std::array<LegPoses, 4> leg_poses(const RobotShapes& r, const std::array<double, 12>& q, const Vec3& p_WB,
                                  const Mat3& R_WB) {
  model::JointVector qv;
  for (int j = 0; j < 12; ++j) qv[j] = q[static_cast<std::size_t>(j)];
  std::array<Mat3, model::kNumBodies> R_B{};
  std::array<Vec3, model::kNumBodies> p_B{};
  hyq().body_poses(qv, R_B, p_B);
  const auto to_W = [&](int body, const Vec3& c) {
    return Vec3(p_WB + R_WB * (p_B[static_cast<std::size_t>(body)] + R_B[static_cast<std::size_t>(body)] * c));
  };
  std::array<LegPoses, 4> out{};
  for (std::size_t l = 0; l < 4; ++l) {
    const LegShapes& g = r.legs[l];
    out[l] = {to_W(g.upper, g.thigh_a), to_W(g.upper, g.thigh_b), to_W(g.lower, g.shin_a), to_W(g.lower, g.shin_b),
              to_W(g.lower, g.foot)};
  }
  return out;
}

// One solid of the terrain and its pose (the solid ground is the union of a terrain's solids).
struct Solid {
  std::shared_ptr<fcl::CollisionGeometryd> shape;
  Tf pose = Tf::Identity();
};
// The terrain as FCL solids: half-spaces for planes, and the box of a box step.
std::vector<Solid> terrain_solids(const harness::SwingLogData& d) {
  const double a = d.angle_deg * kPi / 180.0;
  std::vector<Solid> h;
  const auto half = [&](const Vec3& n) { h.push_back({std::make_shared<fcl::Halfspaced>(n, 0.0), Tf::Identity()}); };
  if (d.terrain == "flat") {
    half(Vec3(0, 0, 1));
  } else if (d.terrain == "groove") {
    half(Vec3(0, -std::sin(a), std::cos(a)));  // wall y > 0
    half(Vec3(0, std::sin(a), std::cos(a)));   // wall y < 0
  } else if (d.terrain == "slope") {
    half(Vec3(0, -std::sin(a), std::cos(a)));
  } else if (d.terrain == "slope-up") {
    half(Vec3(-std::sin(a), 0, std::cos(a)));
  } else if (d.terrain == "box-step") {
    half(Vec3(0, 0, 1));
    const auto& b = d.box_step;  // x, length, width, height
    Solid box{std::make_shared<fcl::Boxd>(b[1], b[2], b[3]), Tf::Identity()};
    box.pose.translation() = Vec3(b[0] + 0.5 * b[1], 0.0, 0.5 * b[3]);
    h.push_back(box);
  }
  return h;
}

struct Stats {
  long swings = 0, samples = 0, ccd_queries = 0, configurations = 0;
  long terrain_hits = 0, self_hits = 0;
  std::string first_hit;
};

bool ccd_hits(const fcl::CollisionGeometryd* shape, const Tf& a, const Tf& b, const Solid& ground, Stats& st) {
  ++st.ccd_queries;
  fcl::ContinuousCollisionRequestd req(10, 1e-4, fcl::CCDM_TRANS, fcl::GST_LIBCCD, fcl::CCDC_NAIVE);
  fcl::ContinuousCollisionResultd res;
  fcl::continuousCollide(shape, a, b, ground.shape.get(), ground.pose, ground.pose, req, res);
  return res.is_collide;
}

bool discrete_hit(const fcl::CollisionGeometryd* s1, const Tf& t1, const fcl::CollisionGeometryd* s2, const Tf& t2) {
  fcl::CollisionRequestd req;
  fcl::CollisionResultd res;
  return fcl::collide(s1, t1, s2, t2, req, res) > 0;
}

// Every rule of the file comment over one swing log.
Stats check_swings(const harness::SwingLogData& d, const std::string& where) {
  const RobotShapes shapes = robot_shapes();
  const auto grounds = terrain_solids(d);
  BOOST_TEST_REQUIRE(!grounds.empty(), where << ": terrain '" << d.terrain << "' has no collision model here");
  const steepwalk::gait::GaitConfig gc;
  const double t_lo = gc.liftoff_fraction * gc.t_swing_s, t_hi = gc.approach_fraction * gc.t_swing_s;
  Stats st;
  std::array<std::shared_ptr<fcl::Capsuled>, 4> thigh{}, shin{};
  for (std::size_t l = 0; l < 4; ++l) {
    const LegShapes& g = shapes.legs[l];
    thigh[l] = std::make_shared<fcl::Capsuled>(g.thigh_r, (g.thigh_b - g.thigh_a).norm());
    shin[l] = std::make_shared<fcl::Capsuled>(g.shin_r, (g.shin_b - g.shin_a).norm());
  }
  const auto foot = std::make_shared<fcl::Sphered>(shapes.legs[0].foot_r);
  const auto trunk = std::make_shared<fcl::Boxd>(shapes.trunk_hi - shapes.trunk_lo);
  const auto hit = [&](long& counter, const std::string& what, double t, double tau = -1.0) {
    if (counter++ == 0 && st.first_hit.empty())
      st.first_hit = what + " at t = " + std::to_string(t) + " s" +
                     (tau >= 0.0 ? " (" + std::to_string(tau) + " s into the swing)" : std::string());
  };
  int last_swing = -1;
  bool foot_down = false;  // the planned foot has reached the terrain in this swing's touchdown phase
  for (std::size_t i = 0; i < d.samples.size(); ++i) {
    const harness::SwingSample& s = d.samples[i];
    ++st.samples;
    if (s.swing != last_swing) ++st.swings, last_swing = s.swing, foot_down = false;
    const Mat3 R = model::rotation_from_rpy(Vec3(s.base_rpy[0], s.base_rpy[1], s.base_rpy[2]));
    const Vec3 p(s.base_pos_W[0], s.base_pos_W[1], s.base_pos_W[2]);
    // Interference in the measured configuration.
    ++st.configurations;
    const std::array<LegPoses, 4> meas = leg_poses(shapes, s.q, p, R);
    Tf trunk_tf = Tf::Identity();
    trunk_tf.linear() = R;
    trunk_tf.translation() = p + R * (0.5 * (shapes.trunk_lo + shapes.trunk_hi));
    for (std::size_t a = 0; a < 4; ++a) {
      if (discrete_hit(shin[a].get(), capsule_pose(meas[a].shin_a, meas[a].shin_b), trunk.get(), trunk_tf))
        hit(st.self_hits, "leg " + std::to_string(a) + " shin vs trunk", s.t_s);
      for (std::size_t b = a + 1; b < 4; ++b) {
        const std::array<std::pair<const fcl::Capsuled*, Tf>, 2> A{
            std::pair{thigh[a].get(), capsule_pose(meas[a].thigh_a, meas[a].thigh_b)},
            std::pair{shin[a].get(), capsule_pose(meas[a].shin_a, meas[a].shin_b)}};
        const std::array<std::pair<const fcl::Capsuled*, Tf>, 2> B{
            std::pair{thigh[b].get(), capsule_pose(meas[b].thigh_a, meas[b].thigh_b)},
            std::pair{shin[b].get(), capsule_pose(meas[b].shin_a, meas[b].shin_b)}};
        for (const auto& x : A)
          for (const auto& y : B)
            if (discrete_hit(x.first, x.second, y.first, y.second))
              hit(st.self_hits, "legs " + std::to_string(a) + " and " + std::to_string(b) + " interfere", s.t_s);
      }
    }
    // The planned swing between this sample and the next of the same swing, until its foot reaches the terrain in
    // the touchdown phase (from there on the reference presses on into the surface by design, Sec. 3.3's search).
    if (i + 1 >= d.samples.size() || d.samples[i + 1].swing != s.swing || foot_down) continue;
    const harness::SwingSample& n = d.samples[i + 1];
    const std::size_t l = static_cast<std::size_t>(s.leg);
    const Mat3 Rn = model::rotation_from_rpy(Vec3(n.base_rpy[0], n.base_rpy[1], n.base_rpy[2]));
    const Vec3 pn(n.base_pos_W[0], n.base_pos_W[1], n.base_pos_W[2]);
    const LegPoses a = leg_poses(shapes, s.q_ref, p, R)[l];
    const LegPoses b = leg_poses(shapes, n.q_ref, pn, Rn)[l];
    if (n.tau_s > t_hi) {
      Tf fa = Tf::Identity(), fb = Tf::Identity();
      fa.translation() = a.foot;
      fb.translation() = b.foot;
      for (const auto& g : grounds) foot_down = foot_down || ccd_hits(foot.get(), fa, fb, g, st);
    }
    for (const auto& g : grounds) {
      if (ccd_hits(thigh[l].get(), capsule_pose(a.thigh_a, a.thigh_b), capsule_pose(b.thigh_a, b.thigh_b), g, st))
        hit(st.terrain_hits, "leg " + std::to_string(l) + " thigh touches the terrain", s.t_s, s.tau_s);
      if (ccd_hits(shin[l].get(), capsule_pose(a.shin_a, a.shin_b), capsule_pose(b.shin_a, b.shin_b), g, st))
        hit(st.terrain_hits, "leg " + std::to_string(l) + " shin touches the terrain", s.t_s, s.tau_s);
      if (s.tau_s >= t_lo && n.tau_s <= t_hi) {
        Tf fa = Tf::Identity(), fb = Tf::Identity();
        fa.translation() = a.foot;
        fb.translation() = b.foot;
        if (ccd_hits(foot.get(), fa, fb, g, st))
          hit(st.terrain_hits, "leg " + std::to_string(l) + " foot touches the terrain before touchdown", s.t_s, s.tau_s);
      }
    }
  }
  return st;
}

void print(const std::string& where, const Stats& s) {
  std::printf("%s: %ld swings, %ld samples, %ld FCL continuous queries, %ld configurations: %ld terrain contacts, %ld "
              "interferences%s%s\n",
              where.c_str(), s.swings, s.samples, s.ccd_queries, s.configurations, s.terrain_hits, s.self_hits,
              s.first_hit.empty() ? "" : "; first: ", s.first_hit.c_str());
}

}  // namespace

// SW-VER-020: the acceptance walks' swings (argument: the acceptance walks' acceptance-out/ directory).
BOOST_AUTO_TEST_CASE(acceptance_walk_swings_are_collision_free) {
  const auto& m = boost::unit_test::framework::master_test_suite();
  BOOST_TEST_REQUIRE(m.argc >= 2, "usage: verification_swing_collision <directory of run directories>");
  long walks = 0, swings = 0;
  std::vector<std::filesystem::path> dirs;
  for (const auto& e : std::filesystem::directory_iterator(m.argv[1]))
    if (e.is_directory() && std::filesystem::exists(e.path() / "swings.csv")) dirs.push_back(e.path());
  std::sort(dirs.begin(), dirs.end());
  for (const auto& dir : dirs) {
    const harness::SwingLogData d = harness::read_swings((dir / "swings.csv").string());
    if (terrain_solids(d).empty()) continue;
    const std::string where = dir.filename().string();
    const Stats s = check_swings(d, where);
    print(where, s);
    ++walks;
    swings += s.swings;
    // The baselines fall; what their legs hit then is not a planned swing.
    if (where.rfind("baseline-", 0) == 0 || where == "slope50") continue;
    BOOST_TEST(s.terrain_hits == 0, where << ": " << s.first_hit);
    BOOST_TEST(s.self_hits == 0, where << ": " << s.first_hit);
  }
  std::printf("%ld walks, %ld swings checked\n", walks, swings);
  BOOST_TEST(swings > 100);
}

// SW-VER-021: short walks (0.3 m, up to 55 s, torque limits off: a kinematic check) over random grooves of 30–65°;
// each swing planned there is collision-free.
RC_BOOST_PROP(swings_over_random_grooves_are_collision_free, ()) {
  steepwalk::testing::print_rapidcheck_configuration();
  harness::RunOptions o;
  o.terrain = harness::TerrainKind::kGroove;
  static const std::vector<int> angles = [] {
    std::vector<int> a;
    for (int d = 30; d <= 65; ++d) a.push_back(d);
    return a;
  }();
  o.angle_deg = *rc::gen::elementOf(angles);  // uniform (inRange grows with RapidCheck's size)
  o.torque_limits = harness::TorqueLimitMode::kOff;
  o.seed = *rc::gen::inRange<std::uint64_t>(1, 1000000);
  o.distance_m = 0.3;
  o.max_time_s = 55.0;
  o.output_dir = (std::filesystem::temp_directory_path() / "steepwalk-swing-collision").string();
  RC_TAG(o.angle_deg < 45 ? "30-44 deg" : (o.angle_deg < 56 ? "45-55 deg" : "56-65 deg"));
  const harness::RunResult r = harness::run_walk(o);
  const harness::SwingLogData d = harness::read_swings(r.swing_log_path);
  const Stats s = check_swings(d, "groove " + std::to_string(o.angle_deg));
  RC_LOG() << "groove " << o.angle_deg << " deg seed " << o.seed << ": " << s.swings << " swings, terrain "
           << s.terrain_hits << ", self " << s.self_hits << " " << s.first_hit << "\n";
  // Every swing the walk planned is checked; steep grooves may stop the walk early (the controller's μ 0.5 cones
  // leave no support region, docs/groove.md), but a swing was planned in each.
  RC_TAG(s.swings >= 4 ? "a gait cycle or more" : "fewer swings (the walk stopped)");
  RC_ASSERT(s.swings >= 1);
  RC_ASSERT(s.terrain_hits == 0);
  RC_ASSERT(s.self_hits == 0);
}

// The checker is not vacuous: a swing sample sunk 5 cm into the terrain, and two legs' configurations crossed, are
// found.
BOOST_AUTO_TEST_CASE(the_checker_finds_planted_collisions) {
  harness::RunOptions o;
  o.terrain = harness::TerrainKind::kGroove;
  o.distance_m = 0.15;
  o.max_time_s = 30.0;
  o.output_dir = (std::filesystem::temp_directory_path() / "steepwalk-swing-collision-planted").string();
  const harness::RunResult r = harness::run_walk(o);
  harness::SwingLogData d = harness::read_swings(r.swing_log_path);
  BOOST_TEST_REQUIRE(d.samples.size() > 100u);
  const Stats clean = check_swings(d, "clean");
  BOOST_TEST(clean.terrain_hits == 0);
  harness::SwingLogData sunk = d;
  for (auto& s : sunk.samples)
    if (s.swing == 0) s.base_pos_W[2] -= 0.25;  // the whole first swing 25 cm lower: its shin goes into the wall
  const Stats low = check_swings(sunk, "sunk");
  print("sunk", low);
  BOOST_TEST(low.terrain_hits > 0);
  harness::SwingLogData crossed = d;
  for (auto& s : crossed.samples) s.q[0] = 1.2;  // LF HAA rolled far inwards: the LF leg crosses under the trunk
  const Stats self = check_swings(crossed, "crossed");
  print("crossed", self);
  BOOST_TEST(self.self_hits > 0);
}

namespace {
struct StepWalk {
  harness::RunResult run;
  Stats stats;
};
// 1.2 m over flat ground with a 5 cm box step 0.6 m ahead (0.6 m long, 2 m wide), with the given gait YAML.
StepWalk walk_over_a_box_step(const std::string& controller_yaml, const std::string& label) {
  harness::RunOptions o;
  o.terrain = harness::TerrainKind::kBoxStep;
  o.box_step.height_m = 0.05;
  o.distance_m = 1.2;
  o.controller_yaml = controller_yaml;
  o.output_dir = (std::filesystem::temp_directory_path() / ("steepwalk-swing-collision-" + label)).string();
  StepWalk w{harness::run_walk(o), {}};
  w.stats = check_swings(harness::read_swings(w.run.swing_log_path), label);
  print(label, w.stats);
  std::printf("%s walk: pass %d, travel %.3f m, largest stance slip %.3f m, link contact ticks %ld\n", label.c_str(),
              w.run.pass ? 1 : 0, w.run.judge.distance_m, w.run.judge.max_stance_slip_m, w.run.judge.link_contact_ticks);
  return w;
}
}  // namespace

// SW-VER-023, a known limitation: the planner does not see obstacles. Its swing keeps approach_height_m (3 cm) above
// the target, which it takes at the lift-off height; over a 5 cm step the planned foot enters the step before the
// touchdown phase (between the apex and the pre-touchdown knot), and the walk itself fails (a stance slips, a link
// touches the step's edge).
BOOST_AUTO_TEST_CASE(a_box_step_higher_than_the_approach_height_is_hit_before_touchdown) {
  const StepWalk w = walk_over_a_box_step("", "step-default");
  BOOST_TEST(w.stats.swings >= 8);
  BOOST_TEST(w.stats.terrain_hits > 0);
  BOOST_TEST(w.stats.first_hit.find("foot touches the terrain before touchdown") != std::string::npos, w.stats.first_hit);
  BOOST_TEST(!w.run.pass);
  BOOST_TEST(w.run.judge.link_contact);
}

// SW-VER-022: the same step with approach_height_m 0.08 (the step's height plus the foot's radius and a margin): every
// planned swing is collision-free and the walk passes every criterion — the clearance the configuration must give
// until the planner adapts it from a terrain estimate.
BOOST_AUTO_TEST_CASE(a_box_step_within_the_approach_height_is_collision_free) {
  const StepWalk w = walk_over_a_box_step("gait:\n  approach_height_m: 0.08\n", "step-clearance");
  BOOST_TEST(w.stats.swings >= 8);
  BOOST_TEST(w.stats.terrain_hits == 0, w.stats.first_hit);
  BOOST_TEST(w.stats.self_hits == 0, w.stats.first_hit);
  BOOST_TEST(w.run.pass);
}
