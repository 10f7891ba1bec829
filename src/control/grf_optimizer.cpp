// The GRF QP of paper eq. 6–8 (grf_optimizer.hpp).
#include <steepwalk/control/grf_optimizer.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <span>

namespace steepwalk::control {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Mat3 skew(const Vec3& v) noexcept {
  Mat3 S;
  S << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return S;
}

qp::Settings qp_settings(const GrfSettings& c) {
  qp::Settings s;
  s.kkt_tolerance = c.qp_kkt_tolerance;
  s.max_iterations = c.qp_max_iterations;
  return s;
}

}  // namespace

void contact_tangents(const Vec3& normal_W, const Vec3& walk_direction_W, Vec3& t1_W, Vec3& t2_W) noexcept {
  // t₁: the walking direction projected on the contact plane (SW-CTRL-010), so the pyramid's edges follow the
  // walk; degenerate directions fall back to e_x, then e_y (never both within 1e-6 of a unit n).
  const std::array<Vec3, 3> candidates{walk_direction_W, Vec3::UnitX(), Vec3::UnitY()};
  for (const Vec3& d : candidates) {
    const Vec3 t = d - d.dot(normal_W) * normal_W;
    const double len = t.norm();
    if (std::isfinite(len) && len > 1e-6 * std::max(1.0, d.norm())) {
      t1_W = t / len;
      t2_W = normal_W.cross(t1_W);
      return;
    }
  }
  t1_W = Vec3::UnitX();
  t2_W = normal_W.cross(t1_W);
}

double pyramid_mu(double mu, FrictionPyramid pyramid) noexcept {
  return pyramid == FrictionPyramid::kInscribed ? mu / std::numbers::sqrt2 : mu;
}

std::array<Vec3, kPyramidRows> pyramid_rows(const Vec3& normal_W, const Vec3& t1_W, const Vec3& t2_W, double mu_eff,
                                            FrictionPyramid pyramid) noexcept {
  const Vec3 mn = mu_eff * normal_W;
  if (pyramid == FrictionPyramid::kDiamond)
    return {t1_W + t2_W - mn, t1_W - t2_W - mn, -t1_W + t2_W - mn, -t1_W - t2_W - mn};
  return {t1_W - mn, t2_W - mn, -t2_W - mn, -t1_W - mn};
}

std::array<Vec3, kPyramidRows> pyramid_edges(const Vec3& normal_W, const Vec3& t1_W, const Vec3& t2_W, double mu_eff,
                                             FrictionPyramid pyramid) noexcept {
  if (pyramid == FrictionPyramid::kDiamond)
    return {normal_W + mu_eff * t1_W, normal_W + mu_eff * t2_W, normal_W - mu_eff * t2_W, normal_W - mu_eff * t1_W};
  return {normal_W + mu_eff * (t1_W + t2_W), normal_W + mu_eff * (-t1_W + t2_W), normal_W + mu_eff * (t1_W - t2_W),
          normal_W - mu_eff * (t1_W + t2_W)};
}

double contact_margin(const GrfContact& c, const Vec3& t1_W, const Vec3& t2_W, double mu_eff, const Vec3& f_W,
                      FrictionPyramid pyramid) noexcept {
  const double fn = c.normal_W.dot(f_W);
  const double ft1 = t1_W.dot(f_W);
  const double ft2 = t2_W.dot(f_W);
  // The four pyramid rows of eq. 8, each as the slack −rᵀf ≥ 0, then both sides of the normal row.
  double m = pyramid == FrictionPyramid::kDiamond ? mu_eff * fn - std::abs(ft1) - std::abs(ft2)
                                                  : mu_eff * fn - std::max(std::abs(ft1), std::abs(ft2));
  m = std::min(m, fn - c.f_min_N);
  m = std::min(m, c.f_max_N - fn);
  return m;
}

Vec3 project_to_contact_set(const GrfContact& c, const Vec3& t1_W, const Vec3& t2_W, double mu_eff, const Vec3& f_W,
                            FrictionPyramid pyramid) noexcept {
  double fn = c.normal_W.dot(f_W);
  fn = std::min(std::max(fn, c.f_min_N), c.f_max_N);
  fn = std::max(fn, 0.0);
  const double lim = mu_eff * fn;
  double ft1 = t1_W.dot(f_W);
  double ft2 = t2_W.dot(f_W);
  if (pyramid == FrictionPyramid::kDiamond) {
    const double l1 = std::abs(ft1) + std::abs(ft2);
    if (l1 > lim) {  // l1 > lim ≥ 0, so the division is safe; NaN components fail the test and are zeroed below
      ft1 *= lim / l1;
      ft2 *= lim / l1;
    }
    if (!std::isfinite(ft1) || !std::isfinite(ft2)) ft1 = ft2 = 0.0;
  } else {
    ft1 = std::clamp(ft1, -lim, lim);
    ft2 = std::clamp(ft2, -lim, lim);
  }
  return fn * c.normal_W + ft1 * t1_W + ft2 * t2_W;
}

GrfSettings GrfSettings::from(const ControllerConfig& c) noexcept {
  GrfSettings s;
  s.wrench_weights = c.wrench_weights;
  s.alpha = c.alpha;
  s.regularization = c.regularization;
  s.torque_weights = c.torque_weights;
  s.normal_alignment_kt1 = c.normal_alignment_kt1;
  s.normal_alignment_kt2 = c.normal_alignment_kt2;
  s.friction_pyramid = c.friction_pyramid;
  s.walk_tangent_weight = c.walk_tangent_weight;
  s.torque_limit_constraints = c.torque_limit_constraints;
  s.qp_kkt_tolerance = c.qp_kkt_tolerance;
  s.qp_max_iterations = c.qp_max_iterations;
  return s;
}

GrfOptimizer::GrfOptimizer(const GrfSettings& settings) : settings_(settings) {
  const qp::Settings s = qp_settings(settings_);
  solver4_ = std::make_unique<GrfSolver4>(12, 20, s);
  solver3_ = std::make_unique<GrfSolver3>(9, 15, s);
  dense_ = std::make_unique<qp::DenseSolver>(kMaxVariables, kMaxRows, s);
  // Size every buffer once at its capacity so later resizes stay in place.
  A_.setZero(6, kMaxVariables);
  W_.setZero(kMaxVariables, kMaxVariables);
  H_.setZero(kMaxVariables, kMaxVariables);
  g_.setZero(kMaxVariables);
  C_.setZero(kMaxRows, kMaxVariables);
  lo_.setZero(kMaxRows);
  hi_.setZero(kMaxRows);
  xlo_.setConstant(kMaxVariables, -kInf);
  xhi_.setConstant(kMaxVariables, kInf);
  x_.setZero(kMaxVariables);
}

GrfOptimizer::~GrfOptimizer() = default;
GrfOptimizer::GrfOptimizer(GrfOptimizer&&) noexcept = default;
GrfOptimizer& GrfOptimizer::operator=(GrfOptimizer&&) noexcept = default;

void GrfOptimizer::reset() noexcept {
  torque_rows_active_ = false;
  solver4_->reset();
  solver3_->reset();
  dense_->reset();
}

void GrfOptimizer::set_layout(int c) noexcept {
  const int n = 3 * c;
  const int m = kRowsPerContact * c;
  const int m_full = settings_.torque_limit_constraints ? (kRowsPerContact + kTorqueRowsPerContact) * c : m;
  if (n == n_ && m_full == m_full_ && layout_valid_) return;
  // Everything outside the per-contact blocks is zero for a layout; build() writes only the blocks.
  n_ = n;
  m_ = m;
  m_full_ = m_full;
  layout_valid_ = true;
  A_.setZero(6, n_);
  for (int i = 0; i < c; ++i) A_.block<3, 3>(0, 3 * i).setIdentity();
  W_.setZero(n_, n_);
  C_.setZero(m_full_, n_);
  lo_.resize(m_full_);
  hi_.resize(m_full_);
  H_.resize(n_, n_);
  g_.resize(n_);
  xlo_.setConstant(n_, -kInf);
  xhi_.setConstant(n_, kInf);
}

void GrfOptimizer::build(const GrfScene& scene) noexcept {
  const int c = std::clamp(scene.num_contacts, 0, kMaxContacts);
  set_layout(c);

  // Eq. 5: A = [I … I; [p_com,1×] … [p_com,c×]], p_com,i from the CoM to the contact point (W).
  const Vec3 S_f = settings_.wrench_weights.head<3>();
  const Vec3 S_m = settings_.wrench_weights.tail<3>();
  std::array<Mat3, kMaxContacts> P;    // [p_com,i×]
  std::array<Mat3, kMaxContacts> SmP;  // S_m [p_com,i×]
  for (int i = 0; i < c; ++i) {
    const GrfContact& k = scene.contacts[static_cast<std::size_t>(i)];
    const std::size_t ui = static_cast<std::size_t>(i);
    P[ui] = skew(k.p_com_W);
    SmP[ui] = S_m.asDiagonal() * P[ui];
    A_.block<3, 3>(3, 3 * i) = P[ui];

    Vec3& t1 = t1_[ui];
    Vec3& t2 = t2_[ui];
    ContactRows& cr = contact_rows_[ui];
    if (!(cr.normal_W == k.normal_W && cr.walk_W == scene.walk_direction_W && cr.mu == k.mu)) {
      contact_tangents(k.normal_W, scene.walk_direction_W, t1, t2);
      mu_eff_[ui] = pyramid_mu(k.mu, settings_.friction_pyramid);
      cr.rows = pyramid_rows(k.normal_W, t1, t2, mu_eff_[ui], settings_.friction_pyramid);
      cr.normal_W = k.normal_W;
      cr.walk_W = scene.walk_direction_W;
      cr.mu = k.mu;
    }

    // Regulariser W of eq. 6, block-diagonal in the contacts.
    Mat3 Wi = Mat3::Identity();  // kForceNorm
    switch (settings_.regularization) {
      case Regularization::kForceNorm:
        break;
      case Regularization::kTorqueMin:
        // Sec. 5.3: W = J_c Sᵀ W_τ S J_cᵀ; leg i's joint columns of J_c are jacobian_W, so the block is J W_τ Jᵀ.
        Wi.noalias() = k.jacobian_W * settings_.torque_weights.asDiagonal() * k.jacobian_W.transpose();
        break;
      case Regularization::kNormalAlignment: {
        // Eq. 16: T W_n Tᵀ with T = [t₁ t₂ n], W_n = diag(K_t1, K_t2, 1).
        Mat3 T;
        T.col(0) = t1;
        T.col(1) = t2;
        T.col(2) = k.normal_W;
        const Vec3 wn(settings_.normal_alignment_kt1, settings_.normal_alignment_kt2, 1.0);
        Wi.noalias() = T * wn.asDiagonal() * T.transpose();
        break;
      }
    }

    // Soft penalty on the along-walk friction component (config.hpp, walk_tangent_weight): keeps the force off
    // the pyramid's corners when the wrench leaves it the freedom. Only with the torque rows: without them W is the
    // only torque protection (Sec. 5.3) and stays as the paper has it.
    if (settings_.walk_tangent_weight > 0.0 && settings_.torque_limit_constraints)
      Wi.noalias() += settings_.walk_tangent_weight * (t1 * t1.transpose());
    W_.block<3, 3>(3 * i, 3 * i) = Wi;

    // Eq. 7–8 in the row layout of shared/qp/grf-groove-dev.qp: the ≥ 0 rows of eq. 8 negated to ≤ 0.
    const int r = kRowsPerContact * i;
    const std::array<Vec3, kPyramidRows>& rows = cr.rows;
    for (int j = 0; j < kPyramidRows; ++j) C_.block<1, 3>(r + j, 3 * i) = rows[static_cast<std::size_t>(j)].transpose();
    C_.block<1, 3>(r + 4, 3 * i) = k.normal_W.transpose();
    for (int j = 0; j < kPyramidRows; ++j) {
      lo_[r + j] = -kInf;
      hi_[r + j] = 0.0;
    }
    lo_[r + 4] = k.f_min_N;
    hi_[r + 4] = k.f_max_N;

    if (settings_.torque_limit_constraints) {
      // −τ_max ≤ τ_i = τ_offset − J_iᵀ f_i ≤ τ_max (eq. 9 per leg), after all friction rows.
      const int rt = m_ + kTorqueRowsPerContact * i;
      C_.block<3, 3>(rt, 3 * i) = -k.jacobian_W.transpose();
      lo_.segment<3>(rt) = -k.tau_max_Nm - k.tau_offset_Nm;
      hi_.segment<3>(rt) = k.tau_max_Nm - k.tau_offset_Nm;
    }
  }

  // Eq. 6 expanded, H = 2(AᵀS_wA + αW) and g = −2AᵀS_w b (the constant bᵀS_w b dropped), block by block: A's force
  // rows are identities, so H_ij = 2(S_f + [p_i×]ᵀ S_m [p_j×] + α W_i δ_ij) and g_i = −2(S_f b_f + [p_i×]ᵀ S_m b_m).
  // H_ji is written as H_ijᵀ and each diagonal block symmetrised, so H is exactly symmetric (the solver checks it).
  const Vec3 Sb_f = S_f.cwiseProduct(scene.b.head<3>());
  const Vec3 Sb_m = S_m.cwiseProduct(scene.b.tail<3>());
  const double two_alpha = 2.0 * settings_.alpha;
  for (int i = 0; i < c; ++i) {
    const std::size_t ui = static_cast<std::size_t>(i);
    for (int j = i; j < c; ++j) {
      Mat3 Hij = 2.0 * (P[ui].transpose() * SmP[static_cast<std::size_t>(j)]);
      Hij.diagonal() += 2.0 * S_f;
      if (j == i) {
        Hij.noalias() += two_alpha * W_.block<3, 3>(3 * i, 3 * i);
        const Mat3 sym = 0.5 * (Hij + Hij.transpose());
        H_.block<3, 3>(3 * i, 3 * i) = sym;
      } else {
        H_.block<3, 3>(3 * i, 3 * j) = Hij;
        H_.block<3, 3>(3 * j, 3 * i) = Hij.transpose();
      }
    }
    g_.segment<3>(3 * i) = -2.0 * (Sb_f + P[ui].transpose() * Sb_m);
  }
}

qp::ProblemView GrfOptimizer::problem() const noexcept {
  return qp::ProblemView{H_, g_, C_.topRows(m_), lo_.head(m_), hi_.head(m_), xlo_, xhi_};
}

qp::ProblemView GrfOptimizer::problem_with_torque_rows() const noexcept {
  return qp::ProblemView{H_, g_, C_, lo_, hi_, xlo_, xhi_};
}

const GrfResult& GrfOptimizer::solve(const GrfScene& scene, bool warm_start) noexcept {
  result_ = GrfResult{};
  if (scene.num_contacts < 1 || scene.num_contacts > kMaxContacts) {
    set_layout(0);
    result_.qp_status = qp::Status::kInvalidInput;
    return result_;
  }
  build(scene);
  const qp::ProblemView p = problem();
  const qp::Result* r = nullptr;
  int iterations = 0;
  // While the torque rows bound on the previous tick (same contacts), go straight to the full problem on the dense
  // solver, warm-started from its own active set; the 5c-row fast path resumes once no torque row is active.
  if (settings_.torque_limit_constraints && warm_start && torque_rows_active_) {
    r = &dense_->solve(problem_with_torque_rows(), true);
    x_ = dense_->x();
    iterations += r->iterations;
    result_.torque_rows_used = true;
  } else {
    // Stage 1: the 5c-row problem on the fixed-size solver the QP fast path was tuned for.
    std::span<const qp::ActiveConstraint> active;
    if (scene.num_contacts == 4) {
      r = &solver4_->solve(p, warm_start);
      x_ = solver4_->x();
      active = solver4_->active_set();
    } else if (scene.num_contacts == 3) {
      r = &solver3_->solve(p, warm_start);
      x_ = solver3_->x();
      active = solver3_->active_set();
    } else {
      r = &dense_->solve(p, false);
      x_ = dense_->x();
      active = dense_->active_set();
    }
    iterations += r->iterations;

    if (settings_.torque_limit_constraints && r->status == qp::Status::kSolved) {
      // Stage 2 only if a limit is violated: the relaxation's optimum is then not feasible for the full problem.
      bool violated = false;
      for (int i = 0; i < scene.num_contacts && !violated; ++i) {
        const GrfContact& k = scene.contacts[static_cast<std::size_t>(i)];
        const Vec3 tau = k.tau_offset_Nm - k.jacobian_W.transpose() * x_.segment<3>(3 * i);
        for (int j = 0; j < 3; ++j)
          if (std::abs(tau[j]) > k.tau_max_Nm[j]) violated = true;
      }
      if (violated) {
        dense_->set_active_set(active);
        r = &dense_->solve(problem_with_torque_rows(), true);
        x_ = dense_->x();
        iterations += r->iterations;
        result_.torque_rows_used = true;
      }
    }
  }
  torque_rows_active_ = false;
  if (result_.torque_rows_used && r->status == qp::Status::kSolved) {
    for (const qp::ActiveConstraint& a : dense_->active_set())
      if (a.index >= m_ && a.index < m_full_) torque_rows_active_ = true;
  }
  result_.qp_status = r->status;
  result_.certified = r->status == qp::Status::kSolved;
  result_.iterations = iterations;
  result_.kkt_residual = r->kkt.max();
  result_.num_variables = n_;
  result_.num_rows = result_.torque_rows_used ? m_full_ : m_;
  for (int i = 0; i < scene.num_contacts; ++i) {
    const std::size_t ui = static_cast<std::size_t>(i);
    result_.force_W[ui] = x_.allFinite() ? Vec3(x_.segment<3>(3 * i)) : Vec3::Zero();
  }
  const VVector f = x_.allFinite() ? x_ : VVector::Zero(n_);
  result_.wrench_achieved.noalias() = A_.lazyProduct(f);
  result_.wrench_residual = (result_.wrench_achieved - scene.b).norm();
  for (int i = 0; i < scene.num_contacts; ++i) {
    const std::size_t ui = static_cast<std::size_t>(i);
    result_.cone_margin_N[ui] = contact_margin(scene.contacts[ui], t1_[ui], t2_[ui], mu_eff_[ui], result_.force_W[ui],
                                               settings_.friction_pyramid);
  }
  return result_;
}

}  // namespace steepwalk::control
