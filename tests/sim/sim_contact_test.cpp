// Contact and friction checks against physics: terrain distances and normals; a block on an inclined plane stays
// put when tan θ < μ and slides with g(sin θ − μ_k cos θ) when tan θ > μ; a foot pushed tangentially just below
// μ f_n does not move and just above it slides; a dropped sphere settles at the predicted penetration m g / k_n and
// rebounds with the restitution that the clamped spring–damper model predicts (1-D reference integration).
#define BOOST_TEST_MODULE sim_contact
#define BOOST_TEST_DYN_LINK
#include <boost/test/unit_test.hpp>

#include <alloc_guard.hpp>

#include "sim_test_support.hpp"

#include <steepwalk/sim/contact.hpp>
#include <steepwalk/sim/terrain.hpp>

#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

namespace sim = steepwalk::sim;
namespace model = steepwalk::model;
using sim::Mat3;
using sim::Vec3;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
// The physics checks run at the simulator's default step (one per 1 ms period) and at half of it (2 substeps).
constexpr std::array<double, 2> kSteps{1e-3, 5e-4};
static_assert(kSteps[0] == 1e-3, "the simulator's default: SimulatorOptions control_period_s / substeps");

struct Block {
  sim::MultibodyTree tree;
  std::vector<sim::ContactSphere> corners;
};

Block make_block(double mass, double side) {
  model::RigidBodyInertia in;
  in.mass = mass;
  in.inertia_com = Mat3::Identity() * mass * side * side / 6.0;
  Block b{sim::MultibodyTree::single_body(in), {}};
  const double a = 0.5 * side;
  for (double x : {-a, a})
    for (double y : {-a, a})
      for (double z : {-a, a}) b.corners.push_back({0, Vec3(x, y, z), 0.0});
  return b;
}

// A cube resting on the slope z = y tan θ, its faces aligned with the slope, lifted by `gap` along the normal.
sim::State block_on_slope(const sim::MultibodyTree& tree, double theta, double half_side, double gap) {
  sim::State s = sim::State::zero(tree);
  s.quat_WB = Eigen::Quaterniond(Eigen::AngleAxisd(theta, Vec3::UnitX()));
  const Vec3 n(0.0, -std::sin(theta), std::cos(theta));
  s.p_WB = (half_side + gap) * n;
  return s;
}

void run(sim::Dynamics& dyn, sim::ContactModel& cm, sim::State& s, double seconds, double h,
         std::span<const sim::ExternalForce> extra = {}) {
  const sim::JointVec tau = sim::JointVec::Zero(dyn.tree().num_joints());
  const int steps = static_cast<int>(std::lround(seconds / h));
  for (int k = 0; k < steps; ++k) sim::contact_euler_step(dyn, cm, s, tau, extra, h);
}

Vec3 velocity_W(const sim::State& s) { return s.quat_WB * Vec3(s.u.segment<3>(3)); }

bool message_contains(const std::invalid_argument& e, const std::string& part) {
  BOOST_TEST_MESSAGE("message: " << e.what());
  return std::string(e.what()).find(part) != std::string::npos;
}

}  // namespace

BOOST_AUTO_TEST_CASE(terrain_distances_and_normals) {
  std::array<sim::TerrainFeature, sim::kMaxTerrainFeatures> f;
  const sim::Terrain flat = sim::Terrain::flat(0.1);
  BOOST_TEST(flat.query(Vec3(3.0, -2.0, 0.15), 1.0, f) == 1);
  BOOST_TEST(f[0].distance == 0.05, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(flat.query(Vec3(3.0, -2.0, 0.15), 0.01, f) == 0);

  const double th = 50.0 * kDeg;
  const sim::Terrain groove = sim::Terrain::groove(th, 6.0);
  // A point at distance 0.1 from the left wall (y > 0), well away from the right one.
  const Vec3 n0(0.0, -std::sin(th), std::cos(th));
  const Vec3 on_wall(1.0, 0.5, 0.5 * std::tan(th));
  BOOST_TEST(groove.query(on_wall + 0.1 * n0, 0.2, f) == 1);
  BOOST_TEST(f[0].feature == 0);
  BOOST_TEST(f[0].distance == 0.1, boost::test_tools::tolerance(1e-12));
  BOOST_TEST((f[0].normal_W - n0).norm() < 1e-12);
  // Mirror image: the right wall.
  BOOST_TEST(groove.query(Vec3(1.0, -0.5, 0.5 * std::tan(th)) + 0.1 * Vec3(0.0, std::sin(th), std::cos(th)), 0.2, f) ==
             1);
  BOOST_TEST(f[0].feature == 1);
  // Near the apex both walls are in range.
  BOOST_TEST(groove.query(Vec3(0.0, 0.0, 0.05), 0.1, f) == 2);
  BOOST_TEST(groove.height(0.0, -0.3) == 0.3 * std::tan(th), boost::test_tools::tolerance(1e-12));
  // Beyond the groove's ends there is no ground.
  BOOST_TEST(groove.query(Vec3(3.5, 0.5, 0.0), 1.0, f) == 0);

  const sim::Terrain step = sim::Terrain::box_step(1.0, 0.5, 2.0, 0.15);
  BOOST_TEST(step.query(Vec3(1.2, 0.0, 0.17), 0.05, f) == 1);  // above the box top: only the box
  BOOST_TEST(f[0].feature == 1);
  BOOST_TEST(f[0].distance == 0.02, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(step.query(Vec3(0.98, 0.0, 0.05), 0.03, f) == 1);  // in front of the riser
  BOOST_TEST((f[0].normal_W - Vec3(-1.0, 0.0, 0.0)).norm() < 1e-12);
  BOOST_TEST(f[0].distance == 0.02, boost::test_tools::tolerance(1e-12));

  // A height map sampled from the 20° incline z = 0.364 y gives the plane's distance.
  std::vector<double> h;
  for (int iy = 0; iy < 5; ++iy)
    for (int ix = 0; ix < 4; ++ix) h.push_back(std::tan(20.0 * kDeg) * (-1.0 + 0.5 * iy));
  const sim::Terrain map = sim::Terrain::height_map(-1.0, -1.0, 0.5, 4, 5, h);
  const sim::Terrain incline = sim::Terrain::inclined(20.0 * kDeg);
  std::array<sim::TerrainFeature, sim::kMaxTerrainFeatures> g;
  BOOST_TEST(map.query(Vec3(0.2, 0.3, 0.4), 1.0, f) == 1);
  BOOST_TEST(incline.query(Vec3(0.2, 0.3, 0.4), 1.0, g) == 1);
  BOOST_TEST(f[0].distance == g[0].distance, boost::test_tools::tolerance(1e-12));
  BOOST_TEST((f[0].normal_W - g[0].normal_W).norm() < 1e-12);

  BOOST_CHECK_EXCEPTION(sim::Terrain::groove(71.0 * kDeg), std::invalid_argument, [](const auto& e) {
    return message_contains(e, "groove angle must be in [0, 70] deg, got 71");
  });
  BOOST_CHECK_EXCEPTION(sim::Terrain::groove(30.0 * kDeg, 4.0), std::invalid_argument,
                        [](const auto& e) { return message_contains(e, "groove length must be >= 5 m, got 4"); });
  BOOST_CHECK_EXCEPTION(sim::Terrain::height_map(0, 0, 0.1, 2, 2, {0.0, 0.0, 0.0}), std::invalid_argument,
                        [](const auto& e) { return message_contains(e, "got 3"); });
  const Block b = make_block(1.0, 0.1);
  sim::ContactParameters bad;
  bad.mu_kinetic = 1.5;
  BOOST_CHECK_EXCEPTION(sim::ContactModel(b.corners, flat, bad, 1), std::invalid_argument,
                        [](const auto& e) { return message_contains(e, "mu_kinetic must be <= mu_static"); });
  BOOST_CHECK_EXCEPTION(sim::ContactModel(b.corners, flat, sim::ContactParameters{}, 0), std::invalid_argument,
                        [](const auto& e) { return message_contains(e, "sphere 0: body must be in [0, -1], got 0"); });
}

BOOST_AUTO_TEST_CASE(block_on_a_slope_flatter_than_the_friction_cone_stays_put) {
  for (const double h : kSteps) {
    BOOST_TEST_CONTEXT("step h = " << h << " s") {
      const Block b = make_block(10.0, 0.2);
      const double theta = 20.0 * kDeg;  // tan θ = 0.364 < μ = 0.5
      sim::ContactParameters p;
      p.mu_static = 0.5;
      p.mu_kinetic = 0.5;
      sim::ContactModel cm(b.corners, sim::Terrain::inclined(theta), p, 1);
      sim::Dynamics dyn(b.tree);
      sim::State s = block_on_slope(b.tree, theta, 0.1, 1e-4);
      run(dyn, cm, s, 1.0, h);  // touch down and settle
      const Vec3 start = s.p_WB;
      run(dyn, cm, s, 10.0, h);
      const double moved = (s.p_WB - start).norm();
      std::printf("block on 20 deg slope, mu = 0.5, h = %.1e s: moved %.3e m in 10 s after settling (speed %.2e m/s)\n",
                  h, moved, velocity_W(s).norm());
      BOOST_TEST(moved < 1e-4);
      int sticking = 0;
      for (int k = 0; k < cm.num_slots(); ++k) sticking += cm.slot(k).active && !cm.slot(k).sliding ? 1 : 0;
      BOOST_TEST(sticking == 4);  // the four bottom corners
    }
  }
}

BOOST_AUTO_TEST_CASE(block_on_a_slope_steeper_than_the_friction_cone_slides_with_kinetic_friction) {
  for (const double h : kSteps) {
    BOOST_TEST_CONTEXT("step h = " << h << " s") {
      const Block b = make_block(10.0, 0.2);
      const double theta = 35.0 * kDeg;  // tan θ = 0.700 > μ_s = 0.5
      sim::ContactParameters p;
      p.mu_static = 0.5;
      p.mu_kinetic = 0.4;
      sim::ContactModel cm(b.corners, sim::Terrain::inclined(theta), p, 1);
      sim::Dynamics dyn(b.tree);
      sim::State s = block_on_slope(b.tree, theta, 0.1, 1e-4);
      const Vec3 downhill(0.0, -std::cos(theta), -std::sin(theta));
      run(dyn, cm, s, 0.5, h);
      const double v1 = velocity_W(s).dot(downhill);
      run(dyn, cm, s, 1.0, h);
      const double v2 = velocity_W(s).dot(downhill);
      const double a = v2 - v1;
      const double expected = 9.81 * (std::sin(theta) - p.mu_kinetic * std::cos(theta));
      std::printf(
          "block on 35 deg slope, mu_s = 0.5, mu_k = 0.4, h = %.1e s: acceleration %.5f m/s^2, "
          "g(sin - mu_k cos) = %.5f (%.3f %%)\n",
          h, a, expected, 100.0 * (a - expected) / expected);
      BOOST_TEST(std::abs(a - expected) < 0.02 * expected);
    }
  }
}

BOOST_AUTO_TEST_CASE(foot_pushed_below_the_cone_holds_and_above_it_slides) {
  const model::HyqModel hyq;
  const double r = hyq.foot_radius();
  const double m = 2.0;
  // The foot sphere on a body whose orientation is held (a huge rotational inertia stands for the leg): a free
  // sphere would roll, which no friction model resists; the robot's foot is fixed to its shin.
  model::RigidBodyInertia in;
  in.mass = m;
  in.inertia_com = Mat3::Identity() * 1e6;
  const sim::MultibodyTree tree = sim::MultibodyTree::single_body(in);
  const std::vector<sim::ContactSphere> foot{{0, Vec3::Zero(), r}};
  sim::ContactParameters p;
  p.mu_static = 0.5;
  p.mu_kinetic = 0.5;
  const double mu = p.mu_static;
  const double fn = m * 9.81;
  for (const double h : kSteps)
    for (const double factor : {0.95, 1.05}) {
      BOOST_TEST_CONTEXT("step h = " << h << " s, push " << factor << " mu f_n") {
        sim::ContactModel cm(foot, sim::Terrain::flat(), p, 1);
        sim::Dynamics dyn(tree);
        sim::State s = sim::State::zero(tree);
        s.p_WB = Vec3(0.0, 0.0, r - fn / p.stiffness_normal);
        run(dyn, cm, s, 0.5, h);
        // The push acts at the contact point (as a leg's push would), so it has no moment about it.
        const sim::ExternalForce push{0, Vec3(factor * mu * fn, 0.0, 0.0), s.p_WB - Vec3(0.0, 0.0, r)};
        // The push's point moves with the foot; re-evaluate it every step.
        const auto run_pushed = [&](double seconds) {
          const int steps = static_cast<int>(std::lround(seconds / h));
          for (int k = 0; k < steps; ++k) {
            sim::ExternalForce f = push;
            f.point_W = s.p_WB - Vec3(0.0, 0.0, r);
            sim::contact_euler_step(dyn, cm, s, sim::JointVec::Zero(0), std::span<const sim::ExternalForce>(&f, 1), h);
          }
        };
        run_pushed(0.2);
        const Vec3 x0 = s.p_WB;
        const double v0 = velocity_W(s).x();
        run_pushed(1.0);
        const double moved = (s.p_WB - x0).norm();
        const double a = velocity_W(s).x() - v0;
        std::printf(
            "foot pushed at %.2f mu f_n, h = %.1e s: moved %.3e m in 1 s, acceleration %.4f m/s^2, sliding = %d\n",
            factor, h, moved, a, static_cast<int>(cm.slot(0).sliding));
        if (factor < 1.0) {
          BOOST_TEST(moved < 1e-6);
          BOOST_TEST(!cm.slot(0).sliding);
        } else {
          const double expected = (factor - 1.0) * mu * 9.81;
          BOOST_TEST(cm.slot(0).sliding);
          BOOST_TEST(std::abs(a - expected) < 0.03 * expected);
          BOOST_TEST(moved > 0.1);
        }
      }
    }
}

BOOST_AUTO_TEST_CASE(dropped_sphere_settles_at_the_predicted_penetration_and_rebounds_as_the_model_says) {
  const double m = 2.0;
  const double r = 0.05;
  model::RigidBodyInertia in;
  in.mass = m;
  in.inertia_com = Mat3::Identity() * 0.4 * m * r * r;
  const sim::MultibodyTree tree = sim::MultibodyTree::single_body(in);
  const std::vector<sim::ContactSphere> ball{{0, Vec3::Zero(), r}};
  for (const double h : kSteps)
    for (const double damping : {1000.0, 50.0}) {
      BOOST_TEST_CONTEXT("step h = " << h << " s, b_n = " << damping) {
        sim::ContactParameters p;
        p.damping_normal = damping;
        sim::ContactModel cm(ball, sim::Terrain::flat(), p, 1);
        sim::Dynamics dyn(tree);
        sim::State s = sim::State::zero(tree);
        s.p_WB = Vec3(0.0, 0.0, 0.3);
        // Track the first impact: speed in, speed out.
        double v_in = 0.0, v_out = 0.0;
        bool in_contact = false, first_done = false;
        const int steps = static_cast<int>(std::lround(3.0 / h));
        for (int k = 0; k < steps; ++k) {
          const double vz = velocity_W(s).z();
          sim::contact_euler_step(dyn, cm, s, sim::JointVec::Zero(0), {}, h);
          const bool now = cm.slot(0).active;
          if (now && !in_contact && !first_done) v_in = -vz;
          if (!now && in_contact && !first_done) {
            v_out = velocity_W(s).z();
            first_done = true;
          }
          in_contact = now;
        }
        const double penetration = r - s.p_WB.z();
        const double predicted = m * 9.81 / p.stiffness_normal;
        // The model's restitution: integrate m δ̈ = m g − max(0, k δ + b δ̇) from δ = 0, δ̇ = v_in with tiny RK4
        // steps until the sphere leaves the ground (δ = 0): e = |δ̇ there| / v_in.
        double d = 0.0, dd = v_in;
        const auto acc = [&](double x, double xd) {
          return 9.81 - std::max(0.0, p.stiffness_normal * x + damping * xd) / m;
        };
        const double hh = 1e-7;
        while (true) {
          const double k1x = dd, k1v = acc(d, dd);
          const double k2x = dd + 0.5 * hh * k1v, k2v = acc(d + 0.5 * hh * k1x, dd + 0.5 * hh * k1v);
          const double k3x = dd + 0.5 * hh * k2v, k3v = acc(d + 0.5 * hh * k2x, dd + 0.5 * hh * k2v);
          const double k4x = dd + hh * k3v, k4v = acc(d + hh * k3x, dd + hh * k3v);
          d += hh / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
          dd += hh / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
          if (d <= 0.0) break;
        }
        const double e_model = -dd / v_in;
        const double e_sim = v_out / v_in;
        std::printf(
            "dropped sphere, b_n = %.0f, h = %.1e s: penetration %.6e m (m g / k_n = %.6e); restitution %.4f, "
            "model %.4f\n",
            damping, h, penetration, predicted, e_sim, e_model);
        // The lightly damped sphere is still bouncing after 3 s; the settling check is for the damped one.
        if (damping > 100.0) BOOST_TEST(std::abs(penetration - predicted) < 1e-3 * predicted);
        BOOST_TEST(first_done);
        BOOST_TEST(std::abs(e_sim - e_model) < 0.03);
      }
    }
}

BOOST_AUTO_TEST_CASE(contact_step_does_not_allocate) {
  const model::HyqModel hyq;
  const sim::MultibodyTree tree = sim::MultibodyTree::from_hyq(hyq);
  const auto spheres = sim::hyq_contact_spheres(hyq);
  BOOST_TEST(spheres.size() == 4u + 16u + 8u);
  sim::ContactModel cm(spheres, sim::Terrain::groove(50.0 * kDeg), sim::ContactParameters{}, tree.num_bodies());
  sim::Dynamics dyn(tree);
  sim::State s = sim::State::zero(tree);
  s.q = hyq.parameters().default_pose;
  s.p_WB = Vec3(0.0, 0.0, 0.3);
  const sim::JointVec tau = sim::JointVec::Zero(12);
  steepwalk::testing::AllocationGuard guard;
  for (int k = 0; k < 100; ++k) sim::contact_euler_step(dyn, cm, s, tau, {}, kSteps[0]);
  const auto counts = guard.stop();
  BOOST_TEST(counts.total() == 0u);
  BOOST_TEST(s.u.allFinite());
}
