// Properties of the GRF QP (eq. 6–8) over random centroidal scenes: certified forces lie in their pyramids and
// bounds; the wrench is tracked exactly in the limit α → 0 when it is achievable; and the symmetries of the
// problem (rotation about the vertical, left/right mirror, scaling) carry over to the forces.
#define BOOST_TEST_MODULE control_grf_properties
#include <boost/test/unit_test.hpp>

#include "alloc_guard.hpp"
#include "control_test_support.hpp"
#include "property.hpp"

#include <steepwalk/control/centroidal.hpp>
#include <steepwalk/control/grf_optimizer.hpp>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace {

using namespace steepwalk::control;
using namespace steepwalk::control::test;
using steepwalk::model::kAllLegs;

// Everything that defines one GRF problem, kept per leg so that it can be rotated, mirrored and scaled.
struct Case {
  ControllerConfig cfg;
  double mass = 85.0;
  Mat3 inertia_B = Mat3::Identity();
  CentroidalState state;
  CentroidalReference ref;
  std::array<bool, 4> stance{};
  std::array<GrfContact, 4> contact{};  // by leg
  Vec3 walk = Vec3::UnitX();
};

GrfScene scene_of(const Case& c) {
  GrfScene s;
  const Mat3 inertia_W = c.state.R_WB * c.inertia_B * c.state.R_WB.transpose();
  s.b = desired_wrench(c.cfg, c.mass, inertia_W, c.state, c.ref);
  s.walk_direction_W = c.walk;
  for (int leg = 0; leg < 4; ++leg)
    if (c.stance[static_cast<std::size_t>(leg)]) s.contacts[static_cast<std::size_t>(s.num_contacts++)] = c.contact[static_cast<std::size_t>(leg)];
  return s;
}

// Forces by leg (zero for swing legs).
std::array<Vec3, 4> by_leg(const Case& c, const GrfResult& r) {
  std::array<Vec3, 4> f{};
  int k = 0;
  for (int leg = 0; leg < 4; ++leg) {
    f[static_cast<std::size_t>(leg)].setZero();
    if (c.stance[static_cast<std::size_t>(leg)]) f[static_cast<std::size_t>(leg)] = r.force_W[static_cast<std::size_t>(k++)];
  }
  return f;
}

// mirror-symmetric_inertia: I_xy = I_yz = 0 (needed by the mirror property, harmless for the others).
Case gen_case(bool mirror_symmetric_inertia) {
  Case c;
  c.cfg.regularization = static_cast<Regularization>(*rc::gen::inRange(0, 3));
  c.cfg.friction_pyramid = static_cast<FrictionPyramid>(*rc::gen::inRange(0, 3));
  c.mass = gen_uniform(40.0, 120.0);
  const Vec3 d(gen_uniform(2.0, 6.0), gen_uniform(5.0, 12.0), gen_uniform(5.0, 14.0));
  const double ixz = gen_uniform(-0.5, 0.5);
  c.inertia_B = d.asDiagonal();
  c.inertia_B(0, 2) = c.inertia_B(2, 0) = ixz;
  if (!mirror_symmetric_inertia) {
    c.inertia_B(0, 1) = c.inertia_B(1, 0) = gen_uniform(-0.5, 0.5);
    c.inertia_B(1, 2) = c.inertia_B(2, 1) = gen_uniform(-0.5, 0.5);
  }
  // CoM offset (shifts every contact relative to the CoM) and desired accelerations.
  const Vec3 com_offset(gen_uniform(-0.08, 0.08), gen_uniform(-0.05, 0.05), gen_uniform(-0.05, 0.05));
  c.state.com_W = Vec3(gen_uniform(-1, 1), gen_uniform(-1, 1), gen_uniform(0.4, 0.8));
  c.state.com_vel_W = Vec3(gen_uniform(-0.2, 0.2), gen_uniform(-0.2, 0.2), gen_uniform(-0.1, 0.1));
  c.state.R_WB = gen_rotation(0.3);
  c.state.omega_W = Vec3(gen_uniform(-0.3, 0.3), gen_uniform(-0.3, 0.3), gen_uniform(-0.3, 0.3));
  c.ref.com_W = c.state.com_W + Vec3(gen_uniform(-0.05, 0.05), gen_uniform(-0.05, 0.05), gen_uniform(-0.05, 0.05));
  c.ref.com_vel_W = Vec3(gen_uniform(-0.1, 0.1), gen_uniform(-0.1, 0.1), 0.0);
  c.ref.com_acc_W = Vec3(gen_uniform(-2, 2), gen_uniform(-2, 2), gen_uniform(-3, 3));
  c.ref.R_WB = gen_rotation(0.2) * c.state.R_WB;
  c.ref.omega_W = Vec3(gen_uniform(-0.2, 0.2), gen_uniform(-0.2, 0.2), gen_uniform(-0.2, 0.2));
  c.ref.omega_dot_W = Vec3(gen_uniform(-1, 1), gen_uniform(-1, 1), gen_uniform(-1, 1));
  const int swing = *rc::gen::inRange(-1, 4);  // −1: four feet in stance
  for (Leg l : kAllLegs) {
    const std::size_t i = static_cast<std::size_t>(l);
    c.stance[i] = static_cast<int>(i) != swing;
    GrfContact& k = c.contact[i];
    k.p_com_W = gen_contact_position(l, com_offset);
    k.normal_W = gen_normal(1.0);
    k.mu = gen_uniform(0.2, 1.2);
    k.f_min_N = *rc::gen::element(0.0, gen_uniform(0.0, 50.0));
    k.f_max_N = k.f_min_N + gen_uniform(1.0, 1500.0);
    k.jacobian_W = gen_jacobian(0.1, 0.6);
  }
  const double az = gen_uniform(-std::numbers::pi, std::numbers::pi);
  c.walk = Vec3(std::cos(az), std::sin(az), gen_uniform(-0.3, 0.3));
  return c;
}

double force_scale(const std::array<Vec3, 4>& f) {
  double s = 1.0;
  for (const Vec3& v : f) s = std::max(s, v.cwiseAbs().maxCoeff());
  return s;
}

// Every certified force inside its pyramid rows and normal bounds, to 1e-9 of the force scale.
void check_inside(const GrfOptimizer& opt, const GrfScene& s, const GrfResult& r, FrictionPyramid pyramid) {
  double scale = 1.0;
  for (int i = 0; i < s.num_contacts; ++i) scale = std::max(scale, r.force_W[static_cast<std::size_t>(i)].cwiseAbs().maxCoeff());
  for (int i = 0; i < s.num_contacts; ++i) {
    const std::size_t u = static_cast<std::size_t>(i);
    const GrfContact& k = s.contacts[u];
    const Vec3& f = r.force_W[u];
    const double mu = opt.mu_effective(i);
    const double fn = k.normal_W.dot(f);
    RC_ASSERT(std::abs(opt.t1(i).dot(k.normal_W)) < 1e-12);
    RC_ASSERT(std::abs(opt.t2(i).dot(k.normal_W)) < 1e-12);
    RC_ASSERT(std::abs(opt.t1(i).norm() - 1.0) < 1e-12);
    RC_ASSERT(std::abs(opt.t1(i).dot(f)) <= mu * fn + 1e-9 * scale);
    RC_ASSERT(std::abs(opt.t2(i).dot(f)) <= mu * fn + 1e-9 * scale);
    RC_ASSERT(fn >= k.f_min_N - 1e-9 * scale);
    RC_ASSERT(fn <= k.f_max_N + 1e-9 * scale);
    RC_ASSERT(r.cone_margin_N[u] >= -1e-9 * scale);
    // Diamond: |f·t₁| + |f·t₂| ≤ μ f_n (its four rows).
    if (pyramid == FrictionPyramid::kDiamond)
      RC_ASSERT(std::abs(opt.t1(i).dot(f)) + std::abs(opt.t2(i).dot(f)) <= mu * fn + 1e-9 * scale);
    if (pyramid == FrictionPyramid::kCircumscribed) continue;
    // Inscribed and diamond pyramids: the force is inside the true cone |f_t| ≤ μ f_n.
    const Vec3 ft = f - fn * k.normal_W;
    RC_ASSERT(ft.norm() <= k.mu * fn + 1e-9 * scale);
  }
}

// Symmetry comparisons. The QP has a unique optimum (H ≻ 0) but two solves of problems that agree only up to
// rounding (a rotated scene is rounded differently) agree only to the forward error of the solve, ≈ κ(H)·ε: with the
// paper's α = 0.01 and W_τ ~ 1e-3 the force directions in the null space of A are weakly regularised (κ(H) reaches
// 1e8 for torque minimisation), and 1000 cases showed errors up to 4e-8 of the force scale at κ(H) = 6e7, i.e. 3κε.
// The agreement asked for is therefore 1e-10 + 32·κ(H)·ε (relative to the force scale): not a loosened constant, the
// accuracy the problem's conditioning allows; well-conditioned cases (most of them) agree to 1e-12.
constexpr double kSymmetryFloor = 1e-10;
constexpr double kConditioningFactor = 32.0;

// Condition number of the QP's Hessian (eigenvalues of the symmetric H).
double hessian_condition(const GrfOptimizer& opt) {
  const Eigen::MatrixXd H = opt.problem().H;
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(H, Eigen::EigenvaluesOnly);
  return eig.eigenvalues().maxCoeff() / eig.eigenvalues().minCoeff();
}

void check_same(const std::array<Vec3, 4>& expected, const std::array<Vec3, 4>& got, double kappa) {
  const double scale = force_scale(expected);
  double worst = 0.0;
  for (std::size_t i = 0; i < 4; ++i) worst = std::max(worst, (expected[i] - got[i]).cwiseAbs().maxCoeff() / scale);
  const double ratio = worst / (kappa * std::numeric_limits<double>::epsilon());
  RC_TAG(worst < 1e-12 ? "err<1e-12" : ratio < 1.0 ? "err<k*eps" : ratio < 4.0 ? "err<4k*eps" : "err>=4k*eps");
  if (worst > kSymmetryFloor + kConditioningFactor * kappa * std::numeric_limits<double>::epsilon()) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "relative force error %.3e, cond(H) %.3e", worst, kappa);
    RC_FAIL(buf);
  }
}

}  // namespace

RC_BOOST_PROP(certified_forces_lie_in_cones_and_bounds, ()) {
  steepwalk::testing::print_rapidcheck_configuration();
  const Case c = gen_case(false);
  GrfOptimizer opt(c.cfg);
  const GrfScene s = scene_of(c);
  const GrfResult& r = opt.solve(s, false);
  RC_TAG(regularization_name(c.cfg.regularization));
  RC_TAG(s.num_contacts);
  // The problem is always feasible (f = f_min·n on every foot) and strictly convex: it must certify.
  RC_ASSERT(r.qp_status == steepwalk::qp::Status::kSolved);
  RC_ASSERT(r.certified);
  RC_ASSERT(r.num_variables == 3 * s.num_contacts);
  RC_ASSERT(r.num_rows == 5 * s.num_contacts);
  check_inside(opt, s, r, c.cfg.friction_pyramid);
  // The reported residual is ‖A f − b‖ of the reported forces.
  Vec6 Af = Vec6::Zero();
  for (int i = 0; i < s.num_contacts; ++i) {
    const Vec3& f = r.force_W[static_cast<std::size_t>(i)];
    Af.head<3>() += f;
    Af.tail<3>() += s.contacts[static_cast<std::size_t>(i)].p_com_W.cross(f);
  }
  RC_ASSERT(std::abs((Af - s.b).norm() - r.wrench_residual) <= 1e-9 * (1.0 + s.b.norm()));
  // A warm start from this answer gives the same forces.
  std::array<Vec3, 4> cold{};
  for (std::size_t i = 0; i < 4; ++i) cold[i] = r.force_W[i];
  const GrfResult& w = opt.solve(s, true);
  RC_ASSERT(w.certified);
  RC_ASSERT(w.iterations <= r.iterations);
  std::array<Vec3, 4> warm{};
  for (std::size_t i = 0; i < 4; ++i) warm[i] = w.force_W[i];
  check_same(cold, warm, hessian_condition(opt));
}

RC_BOOST_PROP(achievable_wrench_is_tracked_exactly_as_alpha_vanishes, ()) {
  steepwalk::testing::print_rapidcheck_configuration();
  Case c = gen_case(false);
  // A force distribution f* strictly inside every pyramid and bound; b = A f* is then achievable.
  GrfScene s = scene_of(c);
  ControllerConfig cfg = c.cfg;
  GrfOptimizer probe(cfg);
  probe.build(s);
  Eigen::Matrix<double, 12, 1> fstar = Eigen::Matrix<double, 12, 1>::Zero();
  for (int i = 0; i < s.num_contacts; ++i) {
    const GrfContact& k = s.contacts[static_cast<std::size_t>(i)];
    const double fn = k.f_min_N + gen_uniform(0.1, 0.9) * (k.f_max_N - k.f_min_N);
    // The diamond's rows bound |f·t₁| + |f·t₂|: halve each tangential share so f* stays strictly inside it too.
    const double mu = probe.mu_effective(i) * (cfg.friction_pyramid == FrictionPyramid::kDiamond ? 0.5 : 1.0);
    const Vec3 f = fn * k.normal_W + gen_uniform(-0.9, 0.9) * mu * fn * probe.t1(i) + gen_uniform(-0.9, 0.9) * mu * fn * probe.t2(i);
    fstar.segment<3>(3 * i) = f;
  }
  const int n = 3 * s.num_contacts;
  s.b = probe.centroidal_map() * fstar.head(n);
  const Eigen::Matrix<double, 6, 1> sw = cfg.wrench_weights;
  const double bSb = s.b.dot(sw.asDiagonal() * s.b);
  double last = 0.0;
  for (const double alpha : {1e-2, 1e-5, 1e-8}) {
    cfg.alpha = alpha;
    GrfOptimizer opt(cfg);
    const GrfResult& r = opt.solve(s, false);
    RC_ASSERT(r.certified);
    // Optimality against the feasible f*: (Af−b)ᵀS_w(Af−b) + α fᵀWf ≤ α f*ᵀWf*, so
    // ‖A f − b‖² ≤ (α f*ᵀ W f*)/min S_w, plus the solve's accuracy (1e-9 of the objective's scale bᵀS_w b).
    const double fWf = fstar.head(n).dot(opt.regularizer() * fstar.head(n));
    const double bound = std::sqrt((alpha * fWf + 1e-9 * bSb) / sw.minCoeff());
    RC_ASSERT(r.wrench_residual <= bound);
    last = r.wrench_residual;
  }
  // α = 1e-8: the wrench is tracked to 1e-4 of its size (the bound above gives ~1e-5).
  RC_ASSERT(last <= 1e-4 * s.b.norm());
}

// Rotating the whole scene about the vertical axis by Rz rotates the forces: f'_i = Rz f_i. Conditions: every
// position, normal, velocity, acceleration and angular quantity of the scene is rotated; the base orientation
// becomes Rz R (so the inertia, fixed in B, is rotated with it: I_W' = Rz I_W Rzᵀ); t₁ rotates with the scene
// because the walking direction is rotated; leg Jacobians (torque-min W) rotate, J' = Rz J; gravity and the gains
// diag(k, k, k_z) are invariant under rotations about z, and S_w = diag(5,5,10,10,10,10) is too (its force and
// moment blocks are each diag(a, a, b)).
RC_BOOST_PROP(rotation_about_vertical_rotates_forces, ()) {
  steepwalk::testing::print_rapidcheck_configuration();
  const Case c = gen_case(false);
  const double psi = gen_uniform(-std::numbers::pi, std::numbers::pi);
  const Mat3 Rz = Eigen::AngleAxisd(psi, Vec3::UnitZ()).toRotationMatrix();
  Case d = c;
  d.state.com_W = Rz * c.state.com_W;
  d.state.com_vel_W = Rz * c.state.com_vel_W;
  d.state.R_WB = Rz * c.state.R_WB;
  d.state.omega_W = Rz * c.state.omega_W;
  d.ref.com_W = Rz * c.ref.com_W;
  d.ref.com_vel_W = Rz * c.ref.com_vel_W;
  d.ref.com_acc_W = Rz * c.ref.com_acc_W;
  d.ref.R_WB = Rz * c.ref.R_WB;
  d.ref.omega_W = Rz * c.ref.omega_W;
  d.ref.omega_dot_W = Rz * c.ref.omega_dot_W;
  d.walk = Rz * c.walk;
  for (std::size_t i = 0; i < 4; ++i) {
    d.contact[i].p_com_W = Rz * c.contact[i].p_com_W;
    d.contact[i].normal_W = Rz * c.contact[i].normal_W;
    d.contact[i].jacobian_W = Rz * c.contact[i].jacobian_W;
  }
  GrfOptimizer o1(c.cfg), o2(d.cfg);
  const GrfResult r1 = o1.solve(scene_of(c), false);
  const GrfResult r2 = o2.solve(scene_of(d), false);
  RC_ASSERT(r1.certified && r2.certified);
  std::array<Vec3, 4> expected = by_leg(c, r1);
  for (Vec3& f : expected) f = Rz * f;
  check_same(expected, by_leg(d, r2), hessian_condition(o1));
}

// Mirroring left/right (M = diag(1, −1, 1), legs LF↔RF, LH↔RH) mirrors the forces: f'_mirror(i) = M f_i.
// Conditions: positions, normals, linear velocities/accelerations and the walking direction are mirrored (M v);
// angular velocities and accelerations are pseudovectors (−M ω); rotations are conjugated (M R M); the inertia in
// B is mirror-symmetric (I_xy = I_yz = 0, so M I_B M = I_B and I_W' = M I_W M); leg Jacobians mirror (J' = M J D
// with D a diagonal ±1 joint-sign matrix, here D = I; D commutes with the diagonal W_τ). t₂ = n × t₁ flips sign
// under M, which only reorders the symmetric pyramid rows. Gains and S_w are diagonal, so M commutes with them.
RC_BOOST_PROP(left_right_mirror_mirrors_forces, ()) {
  steepwalk::testing::print_rapidcheck_configuration();
  const Case c = gen_case(true);
  const Mat3 M = Vec3(1.0, -1.0, 1.0).asDiagonal();
  auto mirror_leg = [](std::size_t i) -> std::size_t { return i ^ 1u; };  // LF↔RF (0↔1), LH↔RH (2↔3)
  Case d = c;
  d.state.com_W = M * c.state.com_W;
  d.state.com_vel_W = M * c.state.com_vel_W;
  d.state.R_WB = M * c.state.R_WB * M;
  d.state.omega_W = -M * c.state.omega_W;
  d.ref.com_W = M * c.ref.com_W;
  d.ref.com_vel_W = M * c.ref.com_vel_W;
  d.ref.com_acc_W = M * c.ref.com_acc_W;
  d.ref.R_WB = M * c.ref.R_WB * M;
  d.ref.omega_W = -M * c.ref.omega_W;
  d.ref.omega_dot_W = -M * c.ref.omega_dot_W;
  d.walk = M * c.walk;
  for (std::size_t i = 0; i < 4; ++i) {
    const std::size_t j = mirror_leg(i);
    d.stance[j] = c.stance[i];
    d.contact[j] = c.contact[i];
    d.contact[j].p_com_W = M * c.contact[i].p_com_W;
    d.contact[j].normal_W = M * c.contact[i].normal_W;
    d.contact[j].jacobian_W = M * c.contact[i].jacobian_W;
  }
  GrfOptimizer o1(c.cfg), o2(d.cfg);
  const GrfResult r1 = o1.solve(scene_of(c), false);
  const GrfResult r2 = o2.solve(scene_of(d), false);
  RC_ASSERT(r1.certified && r2.certified);
  const std::array<Vec3, 4> f1 = by_leg(c, r1);
  std::array<Vec3, 4> expected{};
  for (std::size_t i = 0; i < 4; ++i) expected[mirror_leg(i)] = M * f1[i];
  check_same(expected, by_leg(d, r2), hessian_condition(o1));
}

// Scaling mass, inertia, the normal-force bounds and the PD gains by k scales the forces by k: b, g and the bounds
// scale by k while H, C and the pyramid rows (bounds 0) do not, so the optimum scales. S_w, α and W are unchanged.
RC_BOOST_PROP(scaling_mass_inertia_bounds_gains_scales_forces, ()) {
  steepwalk::testing::print_rapidcheck_configuration();
  const Case c = gen_case(false);
  const double k = gen_uniform(0.1, 10.0);
  Case d = c;
  d.mass = k * c.mass;
  d.inertia_B = k * c.inertia_B;
  d.cfg.kp_com = k * c.cfg.kp_com;
  d.cfg.kd_com = k * c.cfg.kd_com;
  d.cfg.kp_base = k * c.cfg.kp_base;
  d.cfg.kd_base = k * c.cfg.kd_base;
  for (std::size_t i = 0; i < 4; ++i) {
    d.contact[i].f_min_N = k * c.contact[i].f_min_N;
    d.contact[i].f_max_N = k * c.contact[i].f_max_N;
  }
  GrfOptimizer o1(c.cfg), o2(d.cfg);
  const GrfResult r1 = o1.solve(scene_of(c), false);
  const GrfResult r2 = o2.solve(scene_of(d), false);
  RC_ASSERT(r1.certified && r2.certified);
  std::array<Vec3, 4> expected = by_leg(c, r1);
  for (Vec3& f : expected) f *= k;
  check_same(expected, by_leg(d, r2), hessian_condition(o1));
}

// The solve allocates nothing, for every contact count and with the torque-row stage.
// SW-CTRL-034: an optimizer reused over scenes whose normals, μ, walk direction and stance set change builds, bit for
// bit, the problem a fresh optimizer builds for each scene (the per-slot tangents, μ' and pyramid rows are
// recomputed whenever their inputs change), and its certified answer is that problem's optimum (the fresh one's
// within check_same's tolerance: the QP's warm state may change the last bits, not the optimum).
RC_BOOST_PROP(reused_optimizer_answers_as_a_fresh_one, ()) {
  steepwalk::testing::print_rapidcheck_configuration();
  const Case a = gen_case(false);
  Case b = gen_case(false);
  b.cfg = a.cfg;  // one optimizer's settings
  const std::array<GrfScene, 3> scenes{scene_of(a), scene_of(b), scene_of(a)};
  GrfOptimizer reused(a.cfg);
  for (const GrfScene& scene : scenes) {
    const GrfResult& r = reused.solve(scene, false);
    GrfOptimizer fresh(a.cfg);
    const GrfResult& f = fresh.solve(scene, false);
    const steepwalk::qp::ProblemView pr = reused.problem_with_torque_rows();
    const steepwalk::qp::ProblemView pf = fresh.problem_with_torque_rows();
    RC_ASSERT(pr.n() == pf.n());
    RC_ASSERT(pr.m() == pf.m());
    RC_ASSERT((pr.H == pf.H));
    RC_ASSERT((pr.g == pf.g));
    RC_ASSERT((pr.C == pf.C));
    RC_ASSERT((pr.lo == pf.lo));
    RC_ASSERT((pr.hi == pf.hi));
    for (int i = 0; i < scene.num_contacts; ++i) {
      RC_ASSERT((reused.t1(i) == fresh.t1(i)));
      RC_ASSERT((reused.t2(i) == fresh.t2(i)));
      RC_ASSERT(reused.mu_effective(i) == fresh.mu_effective(i));
    }
    RC_ASSERT(r.certified == f.certified);
    if (!f.certified) continue;
    std::array<Vec3, 4> expected{}, got{};
    for (std::size_t i = 0; i < 4; ++i) {
      expected[i] = f.force_W[i];
      got[i] = r.force_W[i];
    }
    check_same(expected, got, hessian_condition(fresh));
  }
}

BOOST_AUTO_TEST_CASE(solve_allocates_nothing) {
  ControllerConfig cfg;
  cfg.torque_limit_constraints = true;
  GrfOptimizer opt(cfg);
  GrfScene s;
  s.b << 10.0, -5.0, 800.0, 3.0, -2.0, 1.0;
  const std::array<Vec3, 4> p{Vec3(0.35, 0.3, -0.55), Vec3(0.35, -0.3, -0.55), Vec3(-0.35, 0.3, -0.55),
                              Vec3(-0.35, -0.3, -0.55)};
  for (std::size_t i = 0; i < 4; ++i) {
    s.contacts[i].p_com_W = p[i];
    s.contacts[i].jacobian_W = Mat3::Identity() * 0.3;
    s.contacts[i].tau_max_Nm = Vec3::Constant(20.0);  // binds: the second stage runs
  }
  for (int c = 1; c <= 4; ++c) {  // warm-up so one-time paths are not counted
    s.num_contacts = c;
    opt.solve(s, false);
  }
  steepwalk::testing::AllocationGuard guard;
  int used = 0;
  for (int rep = 0; rep < 3; ++rep)
    for (int c = 1; c <= 4; ++c) {
      s.num_contacts = c;
      used += opt.solve(s, rep > 0).torque_rows_used ? 1 : 0;
    }
  const auto counts = guard.stop();
  BOOST_TEST(counts.total() == 0u);
  BOOST_TEST(used > 0);
}
