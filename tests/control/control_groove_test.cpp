// HyQ standing in the paper's 50° groove (Sec. 4.2): certified forces that carry the weight inside the cones, and
// the regularisers of eq. 6 (W = I, torque minimisation of Sec. 5.3, normal alignment of eq. 16) compared on it.
#define BOOST_TEST_MODULE control_groove
#include <boost/test/unit_test.hpp>

#include "control_test_support.hpp"

#include <steepwalk/control/whole_body_controller.hpp>
#include <steepwalk/qp/qp_file.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <string>
#include <vector>

namespace {

using namespace steepwalk::control;
using namespace steepwalk::control::test;
using steepwalk::model::kAllLegs;

const double kTheta = 50.0 * std::numbers::pi / 180.0;

// ‖τ‖²_{W_τ} of the stance legs' feed-forward torques.
double weighted_torque_norm(const ControllerConfig& cfg, const ControlOutput& out) {
  double s = 0.0;
  for (int j = 0; j < 12; ++j) s += cfg.torque_weights[j % 3] * out.tau_ff[j] * out.tau_ff[j];
  return s;
}

// (A f − b)ᵀ S_w (A f − b): the tracking term of eq. 6.
double tracking_cost(const ControllerConfig& cfg, const ControlOutput& out) {
  const Vec6 r = out.wrench_achieved - out.wrench_desired;
  return r.dot(cfg.wrench_weights.asDiagonal() * r);
}

}  // namespace

BOOST_AUTO_TEST_CASE(groove_forces_carry_the_weight_inside_the_cones) {
  for (const FrictionPyramid pyr :
       {FrictionPyramid::kCircumscribed, FrictionPyramid::kInscribed, FrictionPyramid::kDiamond}) {
    ControllerConfig cfg;  // μ = 0.5, Table 1
    cfg.friction_pyramid = pyr;
    WholeBodyController wbc(cfg, steepwalk::test::hyq());
    const ControlInput in = groove_input(wbc, kTheta);
    for (Leg l : kAllLegs)  // the scene: every contact point on its wall
      BOOST_TEST(std::abs(in.normal_W[static_cast<std::size_t>(l)].dot(contact_point_W(wbc, in, l))) < 1e-9);
    ControlOutput out;
    const double weight = wbc.mass_kg() * 9.81;
    for (int tick = 0; tick < 200; ++tick) {
      wbc.compute(in, out);
      BOOST_TEST(out.qp_status == steepwalk::qp::Status::kSolved);
      BOOST_TEST(out.status == TickStatus::kOk);
      BOOST_TEST(out.faults == 0u);
    }
    Vec3 sum = Vec3::Zero();
    for (Leg l : kAllLegs) {
      const std::size_t i = static_cast<std::size_t>(l);
      const Vec3& f = out.grf_W[i];
      sum += f;
      const Vec3& n = in.normal_W[i];
      const double fn = n.dot(f);
      const double ft = (f - fn * n).norm();
      // Inside the cone: the pyramid's rows (margin), and for the inscribed and diamond pyramids the round cone.
      BOOST_TEST(out.cone_margin_N[i] >= -1e-9 * weight);
      if (pyr != FrictionPyramid::kCircumscribed) BOOST_TEST(ft <= 0.5 * fn + 1e-9 * weight);
      BOOST_TEST(fn > 0.0);
      BOOST_TEST_MESSAGE(friction_pyramid_name(pyr) << " " << leg_name(l) << ": f = " << f.transpose()
                                                    << "  |f_t|/f_n = " << ft / fn);
    }
    BOOST_TEST_MESSAGE("sum " << sum.transpose() << " weight " << weight << " kkt " << out.qp_kkt_residual
                              << " iterations (warm) " << out.qp_iterations);
    BOOST_TEST(std::abs(sum.z() - weight) <= 0.01 * weight);
    BOOST_TEST(std::hypot(sum.x(), sum.y()) <= 0.01 * weight);
    // The walls must be pushed: a vertical force alone would leave every cone (50° > atan 0.5).
    for (Leg l : kAllLegs) BOOST_TEST(std::abs(out.grf_W[static_cast<std::size_t>(l)].y()) > 0.1 * weight / 4);
  }
}

BOOST_AUTO_TEST_CASE(perturbed_base_gets_a_restoring_wrench) {
  ControllerConfig cfg;
  WholeBodyController wbc(cfg, steepwalk::test::hyq());
  const ControlInput nominal = groove_input(wbc, kTheta);
  for (int axis = 0; axis < 3; ++axis) {
    ControlInput in = nominal;
    in.base_pos_W[axis] += 0.01;  // measured base 1 cm off the desired pose; desired unchanged
    ControlOutput out;
    wbc.reset();
    wbc.compute(in, out);
    BOOST_TEST(out.qp_status == steepwalk::qp::Status::kSolved);
    Vec3 sum = Vec3::Zero();
    for (const Vec3& f : out.grf_W) sum += f;
    const double expected = -cfg.kp_com[axis] * 0.01;  // K_pcom e_x
    const double gravity = axis == 2 ? wbc.mass_kg() * 9.81 : 0.0;
    BOOST_TEST(out.wrench_desired[axis] - gravity == expected, boost::test_tools::tolerance(1e-9));
    BOOST_TEST((sum[axis] - gravity) < 0.0);  // the applied forces push back
  }
}

// W = I: the built QP is exactly H = 2(AᵀS_wA + αI), g = −2AᵀS_w b.
BOOST_AUTO_TEST_CASE(force_norm_builds_the_stated_problem) {
  ControllerConfig cfg;
  cfg.regularization = Regularization::kForceNorm;
  cfg.walk_tangent_weight = 0.0;                          // W = I exactly
  cfg.friction_pyramid = FrictionPyramid::kCircumscribed;  // eq. 8 as printed (the diamond is checked below)
  WholeBodyController wbc(cfg, steepwalk::test::hyq());
  const ControlInput in = groove_input(wbc, kTheta);
  ControlOutput out;
  wbc.compute(in, out);
  const auto& opt = wbc.grf_optimizer();
  const auto p = opt.problem();
  const Eigen::MatrixXd A = opt.centroidal_map();
  const Eigen::MatrixXd S = cfg.wrench_weights.asDiagonal();
  const Eigen::MatrixXd H = 2.0 * (A.transpose() * S * A + cfg.alpha * Eigen::MatrixXd::Identity(12, 12));
  const Eigen::VectorXd g = -2.0 * A.transpose() * S * out.wrench_desired;
  BOOST_TEST((p.H - H).cwiseAbs().maxCoeff() < 1e-12 * H.cwiseAbs().maxCoeff());
  BOOST_TEST((p.g - g).cwiseAbs().maxCoeff() < 1e-12 * g.cwiseAbs().maxCoeff());
  BOOST_TEST((opt.regularizer() - Eigen::MatrixXd::Identity(12, 12)).norm() == 0.0);
  // Rows of eq. 7–8 in the layout of grf-groove-dev.qp: per foot t₁−μn, t₂−μn, −t₂−μn, −t₁−μn ≤ 0, then n.
  BOOST_TEST(p.m() == 20);
  for (int i = 0; i < 4; ++i) {
    const Vec3 n = in.normal_W[static_cast<std::size_t>(i)];
    const Vec3 t1 = (Vec3::UnitX() - n.x() * n).normalized();
    const Vec3 t2 = n.cross(t1);
    const Vec3 rows[5] = {t1 - 0.5 * n, t2 - 0.5 * n, -t2 - 0.5 * n, -t1 - 0.5 * n, n};
    for (int r = 0; r < 5; ++r) {
      BOOST_TEST((p.C.block<1, 3>(5 * i + r, 3 * i).transpose() - rows[r]).norm() < 1e-12);
      BOOST_TEST(p.C.row(5 * i + r).norm() == rows[r].norm(), boost::test_tools::tolerance(1e-12));
    }
    BOOST_TEST(p.hi[5 * i] == 0.0);
    BOOST_TEST(p.lo[5 * i + 4] == 0.0);
    BOOST_TEST(p.hi[5 * i + 4] == wbc.default_f_max_N());
  }
}

// The diamond pyramid: rows (±t₁ ± t₂ − μn)ᵀ f ≤ 0, so every certified force lies inside the round cone
// |f_t| ≤ μ f_n of eq. 7 with μ available in full along t₁ and along t₂ (the wall's slope).
BOOST_AUTO_TEST_CASE(diamond_pyramid_builds_its_rows_and_keeps_forces_in_the_round_cone) {
  ControllerConfig cfg;
  cfg.friction_pyramid = FrictionPyramid::kDiamond;
  WholeBodyController wbc(cfg, steepwalk::test::hyq());
  const ControlInput in = groove_input(wbc, kTheta);
  ControlOutput out;
  wbc.compute(in, out);
  BOOST_TEST(out.qp_status == steepwalk::qp::Status::kSolved);
  const auto p = wbc.grf_optimizer().problem();
  const double weight = wbc.mass_kg() * 9.81;
  for (int i = 0; i < 4; ++i) {
    const Vec3 n = in.normal_W[static_cast<std::size_t>(i)];
    const Vec3 t1 = (Vec3::UnitX() - n.x() * n).normalized();
    const Vec3 t2 = n.cross(t1);
    const Vec3 rows[5] = {t1 + t2 - 0.5 * n, t1 - t2 - 0.5 * n, -t1 + t2 - 0.5 * n, -t1 - t2 - 0.5 * n, n};
    for (int r = 0; r < 5; ++r) BOOST_TEST((p.C.block<1, 3>(5 * i + r, 3 * i).transpose() - rows[r]).norm() < 1e-12);
    const Vec3& f = out.grf_W[static_cast<std::size_t>(i)];
    const double fn = n.dot(f);
    BOOST_TEST((f - fn * n).norm() <= 0.5 * fn + 1e-9 * weight);
    BOOST_TEST(out.cone_margin_N[static_cast<std::size_t>(i)] >= -1e-9 * weight);
    // The slope direction keeps the full μ: the answer pushes the wall with |f·t₂| beyond the inscribed μ/√2.
    BOOST_TEST(std::abs(t2.dot(f)) > 0.5 / std::sqrt(2.0) * fn);
  }
}

// Sec. 5.3: the torque-minimising W gives smaller stance torques ‖τ‖_{W_τ} than W = I on the same scene. Exactly,
// optimality of each answer for its own objective gives J_τ(f_τ) ≤ J_τ(f_I), i.e.
// α‖τ(f_τ)‖² ≤ α‖τ(f_I)‖² + tracking(f_I) − tracking(f_τ): checked on flat ground and in the groove. The strict
// drop is asserted on flat ground, where the six wrench equations leave six directions of the twelve forces free.
// In the 50° groove the pyramids bind (the paper's Fig. 9: forces on the cone boundaries), so almost nothing is
// left to choose and the two answers nearly coincide; there only the exact inequality is asserted.
BOOST_AUTO_TEST_CASE(torque_minimisation_reduces_weighted_torques) {
  ControllerConfig tmin;
  ControllerConfig fnorm;
  fnorm.regularization = Regularization::kForceNorm;
  tmin.walk_tangent_weight = fnorm.walk_tangent_weight = 0.0;  // the regularisers of Sec. 5.3 alone
  for (const bool groove : {false, true}) {
    WholeBodyController wa(tmin, steepwalk::test::hyq()), wb(fnorm, steepwalk::test::hyq());
    const ControlInput in = groove ? groove_input(wa, kTheta) : wa.standing_input();
    ControlOutput a, b;
    wa.compute(in, a);
    wb.compute(in, b);
    BOOST_REQUIRE(a.qp_status == steepwalk::qp::Status::kSolved);
    BOOST_REQUIRE(b.qp_status == steepwalk::qp::Status::kSolved);
    const double ta = weighted_torque_norm(tmin, a);
    const double tb = weighted_torque_norm(tmin, b);
    BOOST_TEST_MESSAGE((groove ? "groove" : "flat") << ": ||tau||^2_Wtau torque_min " << ta << ", force_norm " << tb);
    const double slack = (tracking_cost(tmin, b) - tracking_cost(tmin, a)) / tmin.alpha;
    BOOST_TEST(ta <= tb + slack + 1e-9 * (1.0 + tb));
    if (!groove) BOOST_TEST(ta < 0.99 * tb);
  }
}

// Eq. 16: penalising tangential components (K_t1 = K_t2 = 10 > 1) brings the forces closer to the normals than
// W = I: the largest tangential-to-normal ratio drops. Same exact optimality inequality as above, in eq. 16's norm.
BOOST_AUTO_TEST_CASE(normal_alignment_brings_forces_towards_the_normals) {
  ControllerConfig align;
  align.regularization = Regularization::kNormalAlignment;
  ControllerConfig fnorm;
  fnorm.regularization = Regularization::kForceNorm;
  align.walk_tangent_weight = fnorm.walk_tangent_weight = 0.0;  // eq. 16 and W = I alone
  // Desired lateral acceleration so that the scene is not symmetric and tangential forces matter.
  WholeBodyController wa(align, steepwalk::test::hyq()), wf(fnorm, steepwalk::test::hyq());
  ControlInput in = groove_input(wa, kTheta);
  in.desired.com_acc_W = Vec3(0.5, 0.3, 0.0);
  ControlOutput oa, of;
  wa.compute(in, oa);
  wf.compute(in, of);
  BOOST_REQUIRE(oa.qp_status == steepwalk::qp::Status::kSolved);
  BOOST_REQUIRE(of.qp_status == steepwalk::qp::Status::kSolved);
  auto tangential = [&](const ControlOutput& o, double& max_ratio) {
    double s = 0.0;
    max_ratio = 0.0;
    for (std::size_t i = 0; i < 4; ++i) {
      const Vec3& n = in.normal_W[i];
      const Vec3& f = o.grf_W[i];
      const Vec3 ft = f - n.dot(f) * n;
      s += ft.squaredNorm();
      max_ratio = std::max(max_ratio, ft.norm() / n.dot(f));
    }
    return s;
  };
  double ra = 0.0, rf = 0.0;
  const double sa = tangential(oa, ra);
  const double sf = tangential(of, rf);
  BOOST_TEST_MESSAGE("max |f_t|/f_n: normal_alignment " << ra << ", force_norm " << rf);
  BOOST_TEST(sa < sf);
  BOOST_TEST(ra < rf);
  // Exact: J_16(f_16) ≤ J_16(f_I) with J_16 = tracking + α Σ (K_t |f_t|² + f_n²).
  auto w16 = [&](const ControlOutput& o) {
    double s = 0.0;
    for (std::size_t i = 0; i < 4; ++i) {
      const Vec3& n = in.normal_W[i];
      const Vec3& f = o.grf_W[i];
      const double fn = n.dot(f);
      s += 10.0 * (f - fn * n).squaredNorm() + fn * fn;
    }
    return s;
  };
  const double ja = tracking_cost(align, oa) + align.alpha * w16(oa);
  const double jf = tracking_cost(align, of) + align.alpha * w16(of);
  BOOST_TEST(ja <= jf * (1.0 + 1e-9));
}

// Informational only (the benchmark with its budget is bench/, later): the tick's wall time on the groove scene.
BOOST_AUTO_TEST_CASE(tick_time_is_reported) {
  WholeBodyController wbc{steepwalk::test::default_config<steepwalk::control::ControllerConfig>(), steepwalk::test::hyq()};
  ControlInput in = groove_input(wbc, kTheta);
  ControlOutput out;
  std::vector<double> us(2000);
  for (std::size_t k = 0; k < us.size(); ++k) {
    in.base_pos_W.x() = 1e-4 * std::sin(0.01 * static_cast<double>(k));  // a moving state, so warm starts do work
    const auto t0 = std::chrono::steady_clock::now();
    wbc.compute(in, out);
    const auto t1 = std::chrono::steady_clock::now();
    us[k] = std::chrono::duration<double, std::micro>(t1 - t0).count();
    BOOST_TEST(out.status == TickStatus::kOk);
  }
  std::sort(us.begin(), us.end());
  BOOST_TEST_MESSAGE("compute() on the groove: median " << us[us.size() / 2] << " us, p99 " << us[us.size() * 99 / 100]
                                                        << " us (this build; machine shared)");
}

// The rows we build are those of shared/qp/grf-groove-dev.qp (the problems the QP fast path was tuned on): for each
// problem and stance foot, take n from the file's normal row and μ = −(row 1)·n, build our rows for that contact
// (walking direction +x), and compare all five rows and the bounds.
BOOST_AUTO_TEST_CASE(rows_match_the_grf_dev_problem_set) {
  const char* dir = std::getenv("STEEPWALK_SHARED_DIR");
  const std::string path = std::string(dir != nullptr ? dir : "../shared") + "/qp/grf-groove-dev.qp";
  const std::vector<steepwalk::qp::Problem> problems = steepwalk::qp::read_qp_file(path);
  BOOST_REQUIRE(!problems.empty());
  ControllerConfig cfg;
  cfg.friction_pyramid = FrictionPyramid::kCircumscribed;  // the pyramid of the problem set (eq. 8 as printed)
  GrfOptimizer opt(cfg);
  int compared = 0, three = 0;
  for (std::size_t k = 0; k < problems.size(); k += 5) {
    const steepwalk::qp::Problem& p = problems[k];
    const int c = static_cast<int>(p.n()) / 3;
    BOOST_REQUIRE(p.m() == 5 * c);
    GrfScene s;
    s.num_contacts = c;
    for (int i = 0; i < c; ++i) {
      GrfContact& ct = s.contacts[static_cast<std::size_t>(i)];
      ct.normal_W = p.C.block<1, 3>(5 * i + 4, 3 * i).transpose();
      ct.mu = -p.C.block<1, 3>(5 * i, 3 * i).dot(ct.normal_W.transpose());
      ct.f_min_N = p.lo[5 * i + 4];
      ct.f_max_N = p.hi[5 * i + 4];
      ct.p_com_W = Vec3(0.3, 0.2, -0.5);
    }
    opt.build(s);
    const auto q = opt.problem();
    BOOST_REQUIRE(q.m() == p.m());
    const double err = (q.C - p.C).cwiseAbs().maxCoeff();
    BOOST_TEST(err < 1e-12, p.name << ": row error " << err);
    for (int r = 0; r < p.m(); ++r) {
      BOOST_TEST((q.lo[r] == p.lo[r] || (std::isinf(q.lo[r]) && std::isinf(p.lo[r]))));
      BOOST_TEST(q.hi[r] == p.hi[r]);
    }
    ++compared;
    three += c == 3 ? 1 : 0;
  }
  BOOST_TEST_MESSAGE("compared " << compared << " problems of " << path << " (" << three << " with 3 feet)");
  BOOST_TEST(three > 0);
}
