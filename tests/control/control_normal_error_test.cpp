// Slope-estimate error (SW-CTRL-120 … 122; the paper's Sec. 4.2.1: μ = 0.5 in the controller against an estimated μ = 1
// "ensured a tolerance to slope estimation errors of up to 18°"). The controller is given wall normals turned away
// from the true ones about the groove axis, as the harness's "steeper" mode does (each wall believed at θ + δ).
//
//  - The diamond pyramid keeps every commanded force inside the round cone of μ about the believed normal, so the
//    force stays inside the true cone of μ_true for |δ| < atan μ_true − atan μ (18.4° for 1 and 0.5); the
//    circumscribed pyramid's corners lie atan(μ√2) = 35.3° off the believed normal, and at δ = −18° the answer
//    leaves the true cone.
//  - A static analysis of the 3-foot stances at the paper's stand pose: the smallest uniform fraction of the joint
//    torque limits for which some CoM position in the support triangle admits forces in the believed cones with
//    a wrench residual within 1 % of the weight. It is below the torque rows' 0.9 at the true 50° and above 1 at a
//    believed 68° (δ = +18°): no controller that trusts the believed cones can hold the 3-foot stance within
//    HyQ's 150 N m there.
#define BOOST_TEST_MODULE control_normal_error
#include <boost/test/unit_test.hpp>

#include "control_test_support.hpp"

#include <steepwalk/control/whole_body_controller.hpp>
#include <steepwalk/gait/static_walk.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace {

using namespace steepwalk::control;
using namespace steepwalk::control::test;
using steepwalk::model::kAllLegs;

constexpr double kDeg = std::numbers::pi / 180.0;
const double kTheta = 50.0 * kDeg;

// Angle between a force and a unit normal, rad.
double angle_to(const Vec3& f, const Vec3& n) { return std::atan2((f - n.dot(f) * n).norm(), n.dot(f)); }

// A GRF scene of the stand pose in the true groove (feet on the true walls, q from IK) with the believed normals,
// the given stance legs and the CoM at com_W; b = the weight. Torque rows at frac · τ_max(q).
GrfScene stance_scene(const WholeBodyController& wbc, const ControlInput& in, const std::array<bool, 4>& stance,
                      const Vec3& com_W, double frac) {
  const steepwalk::model::HyqModel& m = wbc.model();
  GrfScene s;
  int c = 0;
  for (Leg l : kAllLegs) {
    const std::size_t u = static_cast<std::size_t>(l);
    if (!stance[u]) continue;
    GrfContact& k = s.contacts[static_cast<std::size_t>(c++)];
    const Vec3 q_leg = steepwalk::model::leg_joints(in.q, l);
    k.normal_W = in.normal_W[u];
    k.p_com_W = in.base_pos_W + m.contact_point(l, q_leg, k.normal_W) - com_W;  // R = I
    k.mu = 0.5;
    k.f_min_N = 0.0;
    k.f_max_N = wbc.default_f_max_N();
    k.jacobian_W =
        m.contact_jacobian(l, in.q, Mat3::Identity(), k.normal_W).block<3, 3>(0, 6 + 3 * static_cast<int>(l));
    k.tau_max_Nm = frac * m.torque_limits(l, q_leg);
    k.tau_offset_Nm = m.leg_gravity_torques(l, q_leg, kGravityW);
  }
  s.num_contacts = c;
  s.b << 0.0, 0.0, wbc.mass_kg() * 9.81, 0.0, 0.0, 0.0;
  return s;
}

// Normal force of contact i of the optimiser's last solve: the normal is t₁ × t₂.
double s_normal(const GrfOptimizer& opt, const GrfResult& r, int i) {
  return opt.t1(i).cross(opt.t2(i)).dot(r.force_W[static_cast<std::size_t>(i)]);
}

// The controller's input in the true 50° groove with every wall believed at 50° + delta ("steeper" mode).
ControlInput believed_input(const WholeBodyController& wbc, double delta) {
  ControlInput in = groove_input(wbc, kTheta);
  for (Leg l : kAllLegs) in.normal_W[static_cast<std::size_t>(l)] = groove_normal(kTheta + delta, is_left(l));
  return in;
}

// Every leg in stance but `swing` (−1: all four).
std::array<bool, 4> stance_without(int swing) {
  std::array<bool, 4> stance{true, true, true, true};
  if (swing >= 0) stance[static_cast<std::size_t>(swing)] = false;
  return stance;
}

// The CoM over the centroid of the stance feet's contact points, at the stand's CoM height.
Vec3 stance_centroid(const WholeBodyController& wbc, const ControlInput& in, const std::array<bool, 4>& stance) {
  Vec3 com = Vec3::Zero();
  int c = 0;
  for (Leg l : kAllLegs)
    if (stance[static_cast<std::size_t>(l)]) {
      com += contact_point_W(wbc, in, l);
      ++c;
    }
  com /= c;
  com.z() = in.base_pos_W.z() + wbc.com_offset_B().z();
  return com;
}

}  // namespace

// Sec. 4.2.1 with the diamond pyramid: every force within atan μ of the believed normal, hence inside the true
// μ_sim = 1 cone for |δ| ≤ 18°; with the circumscribed pyramid the −18° answer leaves it. Four-foot stand and the
// four 3-foot stances (CoM at the triangle's centroid).
BOOST_AUTO_TEST_CASE(diamond_pyramid_keeps_forces_inside_the_true_cone) {
  const double kTrueCone = std::atan(1.0);
  for (const double delta_deg : {-18.0, -14.0, -10.0, 0.0, 10.0, 18.0}) {
    for (const FrictionPyramid pyr : {FrictionPyramid::kCircumscribed, FrictionPyramid::kDiamond}) {
      ControllerConfig cfg;
      cfg.friction_pyramid = pyr;
      cfg.torque_limit_constraints = false;  // the cone geometry alone
      WholeBodyController wbc(cfg, steepwalk::test::hyq());
      const ControlInput in = believed_input(wbc, delta_deg * kDeg);
      GrfOptimizer opt(cfg);
      double worst_true = 0.0, worst_believed = 0.0;
      for (int swing = -1; swing < 4; ++swing) {
        const std::array<bool, 4> stance = stance_without(swing);
        const Vec3 com = stance_centroid(wbc, in, stance);
        const GrfScene s = stance_scene(wbc, in, stance, com, 1.0);
        const GrfResult& r = opt.solve(s, false);
        BOOST_TEST(r.certified);
        BOOST_TEST(r.wrench_residual <= 1e-2 * wbc.mass_kg() * 9.81);
        int k = 0;
        for (Leg l : kAllLegs) {
          const std::size_t u = static_cast<std::size_t>(l);
          if (!stance[u]) continue;
          const Vec3& f = r.force_W[static_cast<std::size_t>(k++)];
          if (f.norm() < 1.0) continue;  // an unloaded foot has no direction
          worst_believed = std::max(worst_believed, angle_to(f, in.normal_W[u]));
          worst_true = std::max(worst_true, angle_to(f, groove_normal(kTheta, is_left(l))));
        }
      }
      BOOST_TEST_MESSAGE("delta " << delta_deg << " deg, " << friction_pyramid_name(pyr)
                                  << ": largest force angle to the believed normal " << worst_believed / kDeg
                                  << " deg, to the true normal " << worst_true / kDeg << " deg");
      if (pyr == FrictionPyramid::kDiamond) {
        // Inside the round cone of μ about the believed normal, so at most atan μ + |δ| off the true one.
        BOOST_TEST(worst_believed <= std::atan(0.5) + 1e-9);
        BOOST_TEST(worst_true <= std::atan(0.5) + std::abs(delta_deg) * kDeg + 1e-9);
        if (std::abs(delta_deg) <= 18.0) BOOST_TEST(worst_true < kTrueCone);
      }
    }
  }
}

// Static analysis of the +18° case (SW-CTRL-122): smallest uniform torque-limit fraction s for which some CoM in the
// 3-foot support triangle has certified forces in the believed cones (the circumscribed pyramid, the most
// permissive of the three, and the default diamond) with |τ| ≤ s τ_max(q) and a wrench residual within 1 % of m g; also
// at the gait's CoM target.
BOOST_AUTO_TEST_CASE(three_foot_stance_torque_need_grows_with_the_believed_wall_angle) {
  for (const FrictionPyramid pyr : {FrictionPyramid::kCircumscribed, FrictionPyramid::kDiamond}) {
    ControllerConfig cfg;
    cfg.torque_limit_constraints = true;
    cfg.friction_pyramid = pyr;
    WholeBodyController wbc(cfg, steepwalk::test::hyq());
    GrfOptimizer opt(cfg);
    // Forces that hold the robot: residual within 1 % of the weight (the controller's fault threshold is 5 %).
    const double threshold = 0.01 * wbc.mass_kg() * 9.81;
    constexpr int kGrid = 12;  // barycentric grid over the support triangle
    double need_true = 0.0, need_68 = 0.0, target_true = 0.0, target_68 = 0.0;
    for (const double delta_deg : {0.0, 5.0, 10.0, 14.0, 18.0}) {
      const ControlInput in = believed_input(wbc, delta_deg * kDeg);
      double worst_leg = 0.0, worst_target = 0.0;
      for (Leg swing : kAllLegs) {
        std::array<bool, 4> stance{true, true, true, true};
        stance[static_cast<std::size_t>(swing)] = false;
        std::array<Vec3, 3> v{};
        int c = 0;
        for (Leg l : kAllLegs)
          if (stance[static_cast<std::size_t>(l)]) v[static_cast<std::size_t>(c++)] = contact_point_W(wbc, in, l);
        const double com_z = in.base_pos_W.z() + wbc.com_offset_B().z();
        auto feasible = [&](const Vec3& com, double frac) {
          const GrfScene s = stance_scene(wbc, in, stance, com, frac);
          const GrfResult& r = opt.solve(s, false);
          return r.certified && r.wrench_residual <= threshold;
        };
        // Smallest feasible fraction at one CoM (bisection: the feasible set only grows with the fraction).
        auto need = [&](const Vec3& com) {
          double lo = 0.05, hi = 4.0;
          if (!feasible(com, hi)) return hi;
          if (feasible(com, lo)) return lo;
          while (hi - lo > 1e-3) {
            const double mid = 0.5 * (lo + hi);
            (feasible(com, mid) ? hi : lo) = mid;
          }
          return hi;
        };
        double best = 1e9;  // over the CoM positions
        Vec3 best_com = Vec3::Zero();
        for (int a = 1; a < kGrid; ++a)
          for (int b = 1; a + b < kGrid; ++b) {
            const double wa = static_cast<double>(a) / kGrid, wb = static_cast<double>(b) / kGrid;
            Vec3 com = wa * v[0] + wb * v[1] + (1.0 - wa - wb) * v[2];
            com.z() = com_z;
            const double n = need(com);
            if (n < best) {
              best = n;
              best_com = com;
            }
          }
        // The gait's rule on the geometric triangle: d = 0.09 m from the largest edge's midpoint towards the inside.
        int e = 0;
        for (int i = 1; i < 3; ++i)
          if ((v[static_cast<std::size_t>((i + 1) % 3)] - v[static_cast<std::size_t>(i)]).head<2>().norm() >
              (v[static_cast<std::size_t>((e + 1) % 3)] - v[static_cast<std::size_t>(e)]).head<2>().norm())
            e = i;
        const Vec3 p0 = v[static_cast<std::size_t>(e)], p1 = v[static_cast<std::size_t>((e + 1) % 3)];
        const Vec3 opp = v[static_cast<std::size_t>((e + 2) % 3)];
        const Vec3 mid = 0.5 * (p0 + p1);
        const Vec3 along = Vec3(p1.x() - p0.x(), p1.y() - p0.y(), 0.0).normalized();
        Vec3 inward = Vec3(-along.y(), along.x(), 0.0);
        if (inward.dot(opp - mid) < 0.0) inward = -inward;
        Vec3 target = mid + steepwalk::gait::GaitConfig{}.stability_margin_m * inward;
        target.z() = com_z;
        const double at_target = need(target);
        BOOST_TEST_MESSAGE("believed " << 50.0 + delta_deg << " deg, " << leg_name(swing) << " swinging: needs " << best
                                       << " of tau_max (" << best * 150.0 << " N m at 150) with the CoM at "
                                       << best_com.head<2>().transpose() << ", " << at_target
                                       << " at the gait's target " << target.head<2>().transpose());
        worst_target = std::max(worst_target, at_target);
        worst_leg = std::max(worst_leg, best);
      }
      std::printf(
          "%s pyramid, believed wall %.0f deg (delta %+.0f): the 3-foot stances need %.3f of the torque "
          "limits with the best CoM in the triangle, %.3f at the gait's CoM target\n",
          friction_pyramid_name(pyr), 50.0 + delta_deg, delta_deg, worst_leg, worst_target);
      if (delta_deg == 0.0) {
        need_true = worst_leg;
        target_true = worst_target;
      }
      if (delta_deg == 18.0) {
        need_68 = worst_leg;
        target_68 = worst_target;
      }
    }
    // The true 50° groove: feasible within the torque rows (0.9 τ_max). The geometric target (largest edge's midpoint
    // + d) is checked for the circumscribed pyramid only: the diamond's friction-limited equilibrium region is
    // smaller than the triangle and does not contain it (4 = infeasible at any fraction); the gait places the CoM in
    // the friction-aware region of the controller's own pyramid (gait::support_region, pyramid_edges()).
    BOOST_TEST(need_true < cfg.torque_limit_row_fraction);
    if (pyr == FrictionPyramid::kCircumscribed) BOOST_TEST(target_true < cfg.torque_limit_row_fraction);
    // Believed 68°: no CoM position in the triangle makes the stance feasible even at the full 150 N m (the diamond
    // lies inside the circumscribed pyramid, so it needs at least as much).
    BOOST_TEST(need_68 > 1.0);
    BOOST_TEST(target_68 >= need_68);
  }
}

// walk_tangent_weight κ: with the torque rows W gains exactly κ t₁t₁ᵀ per contact block (without them W is left
// as it was), and on the believed-32° groove (δ = −18°) the
// along-walk friction share max |f·t₁|/f_n of the stand and the 3-foot stances does not grow (it is what takes the
// circumscribed pyramid's answer towards its corners), while the wrench is still tracked.
BOOST_AUTO_TEST_CASE(walk_tangent_weight_penalises_the_along_walk_friction) {
  ControllerConfig base;
  base.regularization = Regularization::kForceNorm;
  base.walk_tangent_weight = 0.0;
  ControllerConfig weighted;  // built, not copied (GCC 12 -Wmaybe-uninitialized on copying the empty optionals)
  weighted.regularization = Regularization::kForceNorm;
  weighted.walk_tangent_weight = 0.5;
  weighted.torque_limit_constraints = true;  // κ acts only with the torque rows
  ControllerConfig cost_only;                // the same κ without the rows: W stays the paper's
  cost_only.regularization = Regularization::kForceNorm;
  cost_only.walk_tangent_weight = 0.5;
  cost_only.torque_limit_constraints = false;
  WholeBodyController wbc(base, steepwalk::test::hyq());
  const ControlInput in = believed_input(wbc, -18.0 * kDeg);
  {
    GrfOptimizer a(base), b(weighted), d(cost_only);
    const std::array<bool, 4> all{true, true, true, true};
    const GrfScene s = stance_scene(wbc, in, all, in.base_pos_W + wbc.com_offset_B(), 1.0);
    a.build(s);
    b.build(s);
    d.build(s);
    for (int i = 0; i < 4; ++i) {
      const Mat3 expected = Mat3::Identity() + 0.5 * b.t1(i) * b.t1(i).transpose();
      BOOST_TEST((b.regularizer().block<3, 3>(3 * i, 3 * i) - expected).norm() < 1e-15);
      BOOST_TEST((a.regularizer().block<3, 3>(3 * i, 3 * i) - Mat3::Identity()).norm() == 0.0);
      BOOST_TEST((d.regularizer().block<3, 3>(3 * i, 3 * i) - Mat3::Identity()).norm() == 0.0);
    }
  }
  for (const Regularization reg : {Regularization::kForceNorm, Regularization::kTorqueMin}) {
    double share[2] = {0.0, 0.0};
    for (int w = 0; w < 2; ++w) {
      ControllerConfig cfg;
      cfg.regularization = reg;
      cfg.torque_limit_constraints = true;
      cfg.walk_tangent_weight = w == 0 ? 0.0 : 0.5;
      GrfOptimizer opt(cfg);
      for (int swing = -1; swing < 4; ++swing) {
        const std::array<bool, 4> stance = stance_without(swing);
        const int c = swing >= 0 ? 3 : 4;
        const Vec3 com = stance_centroid(wbc, in, stance);
        const GrfResult& r = opt.solve(stance_scene(wbc, in, stance, com, 1.0), false);
        BOOST_TEST(r.certified);
        BOOST_TEST(r.wrench_residual <= 1e-2 * wbc.mass_kg() * 9.81);
        for (int i = 0; i < c; ++i) {
          const Vec3& f = r.force_W[static_cast<std::size_t>(i)];
          const double fn = s_normal(opt, r, i);
          if (fn > 1.0) share[w] = std::max(share[w], std::abs(opt.t1(i).dot(f)) / fn);
        }
      }
    }
    BOOST_TEST_MESSAGE(regularization_name(reg) << ": largest |f.t1|/f_n " << share[0] << " without, " << share[1]
                                                << " with walk_tangent_weight 0.5");
    BOOST_TEST(share[1] <= share[0] + 1e-9);
  }
}
