#include "steepwalk/model/hyq_model.hpp"

#include <steepwalk/base/contract.hpp>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace steepwalk::model {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr const char* kLinkNames[kJointsPerLeg] = {"hipassembly", "upperleg", "lowerleg"};
constexpr const char* kJointNames[kJointsPerLeg] = {"HAA", "HFE", "KFE"};
// Geometric tolerance for the leg-structure checks behind the closed-form IK (m, or unit-vector components).
constexpr double kStructureTol = 1e-9;
// Slack on |cos| ≤ 1 in the IK's law of cosines, so a target exactly on the workspace boundary is reachable.
constexpr double kCosineSlack = 1e-12;

Mat3 skew(const Vec3& v) noexcept {
  Mat3 s;
  s << 0.0, -v.z(), v.y(),  //
      v.z(), 0.0, -v.x(),   //
      -v.y(), v.x(), 0.0;
  return s;
}

// Angle wrapped to [−π, π]: std::remainder(a, 2π), bit for bit; it returns a itself for |a| ≤ π (the quotient rounds
// to 0; π is exactly half of the double 2π), so the libm call is only made for an angle more than a turn outside.
double wrap_angle(double a) noexcept {
  if (a >= -kPi && a <= kPi) return a;
  // One turn away (the IK's flipped branch, psi ± π): a ∓ 2π is exact (Sterbenz, |a| ≤ 4π) and is remainder's
  // answer whenever it lies strictly inside (−π, π) (the quotient then rounds to ±1, no tie).
  const double b = a > 0.0 ? a - 2.0 * kPi : a + 2.0 * kPi;
  if (b > -kPi && b < kPi) return b;
  return std::remainder(a, 2.0 * kPi);
}

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) noexcept { return a.x() * b.y() - a.y() * b.x(); }

// Triangle side from two sides and the included angle, and the distance from the common vertex of a and b to the
// third side (the lever arm of a cylinder along that side): S2 p.7, l = a·sin(acos((a² + c² − b²)/(2ac))).
double lever_arm(double a, double b, double included_angle) noexcept {
  const double c = std::sqrt(std::max(0.0, a * a + b * b - 2.0 * a * b * std::cos(included_angle)));
  if (c <= 0.0) return 0.0;
  const double cos_ac = std::clamp((a * a + c * c - b * b) / (2.0 * a * c), -1.0, 1.0);
  return a * std::sin(std::acos(cos_ac));
}

// ---- configuration-time validation: every failure names the key and the value (base/contract.hpp) ----

constexpr std::string_view kWho = "HyqModel";

// Concatenates string-like parts into one string (configuration time only).
template <typename... Parts>
std::string cat(const Parts&... parts) {
  std::string s;
  (s.append(parts), ...);
  return s;
}

[[noreturn]] void fail(const std::string& key, const std::string& what) {
  throw std::invalid_argument(cat(std::string(kWho), ": ", key, " ", what));
}

void check_finite(const std::string& key, double v) {
  if (!std::isfinite(v)) base::fail(kWho, key, base::format_number(v), "is not finite");
}
void check_positive(const std::string& key, double v) {
  check_finite(key, v);
  if (!(v > 0.0)) base::fail(kWho, key, base::format_number(v), "must be > 0");
}
void check_nonnegative(const std::string& key, double v) {
  check_finite(key, v);
  if (!(v >= 0.0)) base::fail(kWho, key, base::format_number(v), "must be >= 0");
}
void check_finite(const std::string& key, const Vec3& v) {
  for (int i = 0; i < 3; ++i) check_finite(base::indexed(key, i), v[i]);
}
void check_unit(const std::string& key, const Vec3& v) {
  check_finite(key, v);
  if (std::abs(v.norm() - 1.0) > kStructureTol)
    fail(key, cat("has norm ", base::format_number(v.norm()), ", must be a unit vector"));
}

void check_inertia(const std::string& key, const RigidBodyInertia& b) {
  check_positive(cat(key, ".mass"), b.mass);
  check_finite(cat(key, ".com"), b.com);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      check_finite(base::indexed(cat(key, ".inertia_com"), i, j), b.inertia_com(i, j));
    }
  }
  const std::string ikey = cat(key, ".inertia_com");
  const Mat3& inertia = b.inertia_com;
  const double scale = std::max(1.0, inertia.cwiseAbs().maxCoeff());
  if ((inertia - inertia.transpose()).cwiseAbs().maxCoeff() > 1e-12 * scale) fail(ikey, "is not symmetric");
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(inertia, Eigen::EigenvaluesOnly);
  const Vec3& lambda = eig.eigenvalues();  // ascending
  if (!(lambda[0] > 0.0)) {
    fail(ikey, cat("is not positive definite (smallest eigenvalue ", base::format_number(lambda[0]), ")"));
  }
  // Principal moments of a real mass distribution satisfy I1 + I2 ≥ I3.
  if (lambda[0] + lambda[1] < lambda[2] * (1.0 - 1e-9)) {
    fail(ikey, cat("violates the triangle inequality (principal moments ", base::format_number(lambda[0]), ", ",
                   base::format_number(lambda[1]), ", ", base::format_number(lambda[2]), ")"));
  }
}

void validate_leg(const LegParameters& lp, const std::string& k) {
  for (int j = 0; j < kJointsPerLeg; ++j) {
    const std::string jn = cat(".", kJointNames[j]);
    check_finite(cat(k, ".joint_origin", jn, ".xyz"), lp.joint_origin[j].xyz);
    check_finite(cat(k, ".joint_origin", jn, ".rpy"), lp.joint_origin[j].rpy);
    check_unit(cat(k, ".joint_axis", jn), lp.joint_axis[j]);
    check_inertia(cat(k, ".link_inertia.", kLinkNames[j]), lp.link_inertia[j]);
    const double lo = lp.position_lower[j];
    const double hi = lp.position_upper[j];
    check_finite(cat(k, ".position_lower", jn), lo);
    check_finite(cat(k, ".position_upper", jn), hi);
    if (!(lo < hi)) {
      fail(cat(k, ".position_lower", jn),
           cat("= ", base::format_number(lo), " must be < position_upper", jn, " = ", base::format_number(hi)));
    }
    if (lo < -kPi || hi > kPi) {
      fail(cat(k, ".position", jn),
           cat("range [", base::format_number(lo), ", ", base::format_number(hi), "] must lie within [-pi, pi]"));
    }
    check_positive(cat(k, ".effort_limit_Nm", jn), lp.effort_limit_Nm[j]);
    check_positive(cat(k, ".velocity_limit", jn), lp.velocity_limit[j]);
    check_nonnegative(cat(k, ".damping", jn), lp.damping[j]);
    check_nonnegative(cat(k, ".friction_Nm", jn), lp.friction_Nm[j]);
  }
  check_finite(cat(k, ".foot_origin.xyz"), lp.foot_origin.xyz);
  check_finite(cat(k, ".foot_origin.rpy"), lp.foot_origin.rpy);
  if (lp.lever_theta_sign != 1.0 && lp.lever_theta_sign != -1.0) {
    fail(cat(k, ".lever_theta_sign"), cat("= ", base::format_number(lp.lever_theta_sign), " must be +1 or -1"));
  }
}

void validate(const ModelParameters& p) {
  check_inertia("trunk", p.trunk);
  for (Leg leg : kAllLegs) validate_leg(p.legs[static_cast<int>(leg)], cat("legs.", leg_name(leg)));
  check_nonnegative("foot_radius", p.foot_radius);
  const LeverGeometry& g = p.lever;
  check_positive("lever.d11", g.d11);
  check_nonnegative("lever.d12", g.d12);
  check_nonnegative("lever.d13", g.d13);
  check_positive("lever.b1", g.b1);
  check_positive("lever.d21", g.d21);
  check_nonnegative("lever.d22", g.d22);
  check_positive("lever.b2", g.b2);
  check_finite("lever.eps22", g.eps22);
  if (p.torque_limit_model != TorqueLimitModel::kUrdfConstant && p.torque_limit_model != TorqueLimitModel::kLeverArm) {
    base::fail(kWho, "torque_limit_model", base::format_number(static_cast<int>(p.torque_limit_model)),
               "is not a known model");
  }
  check_positive("cylinder_force_max_N", p.cylinder_force_max_N);
  for (int i = 0; i < kNumJoints; ++i) {
    const std::string key = base::indexed("default_pose", i);
    const double q = p.default_pose[i];
    check_finite(key, q);
    const LegParameters& lp = p.legs[i / kJointsPerLeg];
    const int j = i % kJointsPerLeg;
    if (q < lp.position_lower[j] || q > lp.position_upper[j]) {
      fail(key, cat("= ", base::format_number(q), " is outside the joint limits [",
                    base::format_number(lp.position_lower[j]), ", ", base::format_number(lp.position_upper[j]), "]"));
    }
  }
}

}  // namespace

const char* leg_name(Leg leg) noexcept {
  switch (leg) {
    case Leg::kLF:
      return "LF";
    case Leg::kRF:
      return "RF";
    case Leg::kLH:
      return "LH";
    case Leg::kRH:
      return "RH";
  }
  return "?";
}

Mat3 rotation_from_rpy(const Vec3& rpy) noexcept {
  return rotation_about_axis(Vec3::UnitZ(), rpy.z()) * rotation_about_axis(Vec3::UnitY(), rpy.y()) *
         rotation_about_axis(Vec3::UnitX(), rpy.x());
}

Mat3 rotation_about_axis(const Vec3& axis, double angle) noexcept {
  const Mat3 k = skew(axis);
  return Mat3::Identity() + std::sin(angle) * k + (1.0 - std::cos(angle)) * (k * k);
}

HyqModel::HyqModel(const ModelParameters& p) : params_(p) {
  validate(params_);

  bodies_[0].inertia = params_.trunk;
  total_mass_ = params_.trunk.mass;
  for (Leg leg : kAllLegs) {
    const LegParameters& lp = params_.legs[static_cast<int>(leg)];
    for (int j = 0; j < kJointsPerLeg; ++j) {
      Body& b = bodies_[body_index(leg, j)];
      b.parent = j == 0 ? 0 : body_index(leg, j - 1);
      b.joint = joint_index(leg, j);
      b.R_parent_joint = rotation_from_rpy(lp.joint_origin[j].rpy);
      b.p_parent_joint = lp.joint_origin[j].xyz;
      b.axis_joint = lp.joint_axis[j];
      z_axis_[static_cast<std::size_t>(body_index(leg, j))] = b.axis_joint == Vec3::UnitZ();
      b.inertia = lp.link_inertia[j];
      total_mass_ += b.inertia.mass;
    }
  }

  // Leg geometry at q = 0 for the closed-form IK, and the structure it assumes: HFE axis ⟂ HAA axis, KFE axis ∥
  // HFE axis, and the whole leg in the plane through the HAA axis normal to the HFE axis (HyQ: S2 p.2-6).
  for (Leg leg : kAllLegs) {
    const std::string k = cat("legs.", leg_name(leg));
    LegKinematics f;
    leg_kinematics(leg, Vec3::Zero(), f);
    const Vec3& foot = f.foot_B;
    IkGeometry& g = ik_[static_cast<int>(leg)];
    g.hip_B = f.origin_B[0];
    g.e_a = f.axis_B[0];
    const Vec3 u = f.axis_B[1];
    if (std::abs(g.e_a.dot(u)) > kStructureTol) {
      fail(cat(k, ".joint_axis"), cat("HFE must be perpendicular to HAA for the closed-form IK (cos = ",
                                      base::format_number(g.e_a.dot(u)), ")"));
    }
    if (f.axis_B[2].cross(u).norm() > kStructureTol) {
      fail(cat(k, ".joint_axis"), "KFE must be parallel to HFE for the closed-form IK");
    }
    g.kfe_sign = f.axis_B[2].dot(u) > 0.0 ? 1.0 : -1.0;
    g.e_n = g.e_a.cross(u);
    const Vec3 hfe = f.origin_B[1] - g.hip_B;
    const Vec3 upper = f.origin_B[2] - f.origin_B[1];
    const Vec3 lower = foot - f.origin_B[2];
    const std::array<const char*, 3> names{"HAA->HFE", "HFE->KFE", "KFE->foot"};
    const std::array<const Vec3*, 3> offsets{&hfe, &upper, &lower};
    for (int i = 0; i < 3; ++i) {
      if (std::abs(offsets[i]->dot(u)) > kStructureTol) {
        fail(k, cat("offset ", names[i], " has a component ", base::format_number(offsets[i]->dot(u)),
                    " m along the HFE axis; the closed-form IK needs a planar leg"));
      }
    }
    g.hfe_a = hfe.dot(g.e_a);
    g.hfe_n = hfe.dot(g.e_n);
    g.upper = {upper.dot(g.e_n), upper.dot(g.e_a)};
    g.lower = {lower.dot(g.e_n), lower.dot(g.e_a)};
    if (g.upper.norm() < kStructureTol || g.lower.norm() < kStructureTol)
      fail(k, "has a zero-length upper or lower leg");
    g.beta = std::atan2(cross2(g.upper, g.lower), g.upper.dot(g.lower));
    g.cos_beta = std::cos(g.beta);
    g.sin_beta = std::sin(g.beta);
    g.l1 = g.upper.norm();
    g.l2 = g.lower.norm();
  }
}

Vec3 HyqModel::foot_offset(Leg leg) const noexcept { return params_.legs[static_cast<int>(leg)].foot_origin.xyz; }

void HyqModel::leg_frames(Leg leg, const Vec3& q_leg, LegKinematics& f) const noexcept {
  Vec3 c, s;
  for (int j = 0; j < kJointsPerLeg; ++j) {
    c[j] = std::cos(q_leg[j]);
    s[j] = std::sin(q_leg[j]);
  }
  leg_frames(leg, q_leg, c, s, f);
}

void HyqModel::leg_frames(Leg leg, const Vec3& q_leg, const Vec3& cos_q, const Vec3& sin_q,
                          LegKinematics& f) const noexcept {
  f.q_leg = q_leg;
  Mat3 R_prev = Mat3::Identity();  // the trunk frame is B
  Vec3 p_prev = Vec3::Zero();
  for (int j = 0; j < kJointsPerLeg; ++j) {
    const Body& b = bodies_[body_index(leg, j)];
    const std::size_t u = static_cast<std::size_t>(j);
    // The hip's parent is the trunk (R_prev = I, p_prev = 0): its joint frame is the fixed origin itself.
    f.origin_B[u] = j == 0 ? b.p_parent_joint : Vec3(p_prev + R_prev * b.p_parent_joint);
    const Mat3 R_joint = j == 0 ? b.R_parent_joint : Mat3(R_prev * b.R_parent_joint);
    if (z_axis_[static_cast<std::size_t>(body_index(leg, j))]) {
      // HyQ's joints all turn about their frame's z axis: R_joint · Rz(q) by columns, no Rodrigues (this is the
      // innermost loop of every kinematic query of the tick).
      const double c = cos_q[j];
      const double s = sin_q[j];
      f.axis_B[u] = R_joint.col(2);
      f.R_B[u].col(0) = c * R_joint.col(0) + s * R_joint.col(1);
      f.R_B[u].col(1) = c * R_joint.col(1) - s * R_joint.col(0);
      f.R_B[u].col(2) = R_joint.col(2);
    } else {
      f.axis_B[u] = R_joint * b.axis_joint;
      f.R_B[u] = R_joint * rotation_about_axis(b.axis_joint, q_leg[j]);
    }
    R_prev = f.R_B[u];
    p_prev = f.origin_B[u];
  }
}

void HyqModel::leg_kinematics(Leg leg, const Vec3& q_leg, LegKinematics& k) const noexcept {
  leg_frames(leg, q_leg, k);
  foot_and_jacobian(leg, k);
}

void HyqModel::leg_kinematics(Leg leg, const Vec3& q_leg, const Vec3& cos_q, const Vec3& sin_q,
                              LegKinematics& k) const noexcept {
  leg_frames(leg, q_leg, cos_q, sin_q, k);
  foot_and_jacobian(leg, k);
}

void HyqModel::foot_and_jacobian(Leg leg, LegKinematics& k) const noexcept {
  k.foot_B = k.origin_B[2] + k.R_B[2] * foot_offset(leg);
  for (int j = 0; j < kJointsPerLeg; ++j) {
    const std::size_t u = static_cast<std::size_t>(j);
    k.J_B.col(j) = k.axis_B[u].cross(k.foot_B - k.origin_B[u]);
  }
}

void HyqModel::kinematics(const JointVector& q, const Vec3& gravity_B, RobotKinematics& k) const noexcept {
  k.q = q;
  k.gravity_B = gravity_B;
  for (Leg leg : kAllLegs) {
    const std::size_t i = static_cast<std::size_t>(leg);
    leg_kinematics(leg, leg_joints(q, leg), k.legs[i]);
    k.gravity_torques[i] = leg_gravity_torques(leg, k.legs[i], gravity_B);
  }
  k.com_B = com(k.legs);
}

Mat3 HyqModel::contact_jacobian_B(const LegKinematics& k, const Vec3& normal_B) const noexcept {
  const Vec3 contact_B = contact_point(k, normal_B);
  Mat3 J;
  for (int j = 0; j < kJointsPerLeg; ++j) {
    const std::size_t u = static_cast<std::size_t>(j);
    J.col(j) = k.axis_B[u].cross(contact_B - k.origin_B[u]);
  }
  return J;
}

bool HyqModel::sigma_min_at_least(const Mat3& J, double s) noexcept {
  if (!(s > 0.0)) return J.allFinite();  // every singular value is ≥ 0
  // σ_min ≥ s ⇔ λ_min(JᵀJ) ≥ s² ⇔ M = JᵀJ − s²I is positive semidefinite; the Cholesky factor of M exists with
  // positive pivots exactly when M is positive definite (the boundary λ_min = s² has measure zero). NaN fails.
  Mat3 M = J.transpose() * J;
  M.diagonal().array() -= s * s;
  const double d0 = M(0, 0);
  if (!(d0 > 0.0)) return false;
  const double l10 = M(1, 0) / d0, l20 = M(2, 0) / d0;
  const double d1 = M(1, 1) - l10 * M(1, 0);
  if (!(d1 > 0.0)) return false;
  const double m21 = M(2, 1) - l20 * M(1, 0);
  const double d2 = M(2, 2) - l20 * M(2, 0) - m21 * m21 / d1;
  return d2 > 0.0;
}

void HyqModel::body_poses(const JointVector& q, std::array<Mat3, kNumBodies>& R_B,
                          std::array<Vec3, kNumBodies>& p_B) const noexcept {
  R_B[0].setIdentity();
  p_B[0].setZero();
  for (Leg leg : kAllLegs) {
    LegKinematics f;
    leg_frames(leg, leg_joints(q, leg), f);
    for (int j = 0; j < kJointsPerLeg; ++j) {
      R_B[static_cast<std::size_t>(body_index(leg, j))] = f.R_B[static_cast<std::size_t>(j)];
      p_B[static_cast<std::size_t>(body_index(leg, j))] = f.origin_B[static_cast<std::size_t>(j)];
    }
  }
}

Vec3 HyqModel::foot_position(Leg leg, const Vec3& q_leg) const noexcept {
  LegKinematics k;
  leg_frames(leg, q_leg, k);
  return k.origin_B[2] + k.R_B[2] * foot_offset(leg);
}

Vec3 HyqModel::contact_point(Leg leg, const Vec3& q_leg, const Vec3& normal_B) const noexcept {
  return foot_position(leg, q_leg) - params_.foot_radius * normal_B;
}

Mat3 HyqModel::foot_jacobian(Leg leg, const Vec3& q_leg) const noexcept {
  LegKinematics k;
  leg_kinematics(leg, q_leg, k);
  return k.J_B;
}

double HyqModel::jacobian_sigma_min(Leg leg, const Vec3& q_leg) const noexcept {
  // σ_min² is the smallest eigenvalue of JᵀJ (the 3×3 symmetric QR iteration; JacobiSVD trips g++ 12's
  // -Wmaybe-uninitialized inside Eigen).
  const Mat3 J = foot_jacobian(leg, q_leg);
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(J.transpose() * J, Eigen::EigenvaluesOnly);
  return std::sqrt(std::max(0.0, eig.eigenvalues()[0]));  // ascending order
}

HyqModel::IkStatus HyqModel::inverse_kinematics(Leg leg, const Vec3& foot_B, Vec3& q_leg,
                                                LegKinematics* k) const noexcept {
  if (!foot_B.allFinite()) return IkStatus::kInvalidInput;
  const IkGeometry& g = ik_[static_cast<int>(leg)];
  const Vec3 lo = joint_lower(leg);
  const Vec3 hi = joint_upper(leg);
  const Vec3 mid = 0.5 * (lo + hi);

  // HAA: the leg plane contains the HAA axis, so HAA turns e_n onto the foot's component normal to that axis. Of
  // the two solutions (foot on the +e_n or −e_n side) keep the one nearer the middle of the HAA range.
  const Vec3 d = foot_B - g.hip_B;
  const double x_a = d.dot(g.e_a);
  const Vec3 d_perp = d - x_a * g.e_a;
  const double rho = d_perp.norm();
  const double psi_x = d_perp.dot(g.e_n);
  const double psi_y = d_perp.dot(g.e_a.cross(g.e_n));
  const double psi = rho > 0.0 ? std::atan2(psi_y, psi_x) : 0.0;
  double q0 = wrap_angle(psi);
  double w = rho;
  double c0 = rho > 0.0 ? psi_x / rho : 1.0;  // cos and sin of q0, from the geometry (no trigonometric call)
  double s0 = rho > 0.0 ? psi_y / rho : 0.0;
  const double q0_flipped = wrap_angle(psi + kPi);
  if (std::abs(wrap_angle(q0_flipped - mid[0])) < std::abs(wrap_angle(q0 - mid[0]))) {
    q0 = q0_flipped;
    w = -rho;
    c0 = -c0;
    s0 = -s0;
  }

  // HFE/KFE: planar two-link problem in (e_n(q0), e_a) coordinates; rotation about the HFE axis by θ maps
  // e_n → cos θ e_n + sin θ e_a. Target relative to the HFE origin:
  const Eigen::Vector2d target(w - g.hfe_n, x_a - g.hfe_a);
  const double l1 = g.l1;
  const double l2 = g.l2;
  double c = (target.squaredNorm() - l1 * l1 - l2 * l2) / (2.0 * l1 * l2);
  if (c > 1.0 + kCosineSlack || c < -1.0 - kCosineSlack) return IkStatus::kUnreachable;
  c = std::clamp(c, -1.0, 1.0);
  // Relative angle φ of the lower leg to the upper leg satisfies cos(φ + β) = c, β = their angle at q = 0; the
  // knee branch is the one nearer the middle of the KFE range (front knees backward, hind knees forward).
  const double beta = g.beta;
  const double knee = std::acos(c);
  double q2 = wrap_angle(g.kfe_sign * (knee - beta));
  const double q2_other = wrap_angle(g.kfe_sign * (-knee - beta));
  double branch = 1.0;  // the chosen q2 is kfe_sign (branch·knee − β)
  if (std::abs(wrap_angle(q2_other - mid[2])) < std::abs(wrap_angle(q2 - mid[2]))) {
    q2 = q2_other;
    branch = -1.0;
  }
  // cos and sin of branch·knee − β by the angle difference (sin knee ≥ 0: knee ∈ [0, π]); the lower leg turns by
  // that angle relative to the upper leg, and q2 = kfe_sign·(that angle).
  const double sk = std::sqrt(std::max(0.0, 1.0 - c * c));
  const double c_phi = c * g.cos_beta + branch * sk * g.sin_beta;
  const double s_phi = branch * sk * g.cos_beta - c * g.sin_beta;
  const Eigen::Vector2d v =
      g.upper + Eigen::Vector2d(c_phi * g.lower.x() - s_phi * g.lower.y(), s_phi * g.lower.x() + c_phi * g.lower.y());
  const double cross_vt = cross2(v, target);
  const double dot_vt = v.dot(target);
  const double q1 = std::atan2(cross_vt, dot_vt);

  q_leg = Vec3(q0, q1, q2);
  if (k != nullptr) {
    const double vt = std::sqrt(v.squaredNorm() * target.squaredNorm());
    const Vec3 cos_q(c0, vt > 0.0 ? dot_vt / vt : 1.0, c_phi);
    const Vec3 sin_q(s0, vt > 0.0 ? cross_vt / vt : 0.0, g.kfe_sign * s_phi);
    leg_kinematics(leg, q_leg, cos_q, sin_q, *k);
  }
  return within_joint_limits(leg, q_leg) ? IkStatus::kOk : IkStatus::kOutsideJointLimits;
}

bool HyqModel::within_joint_limits(Leg leg, const Vec3& q_leg) const noexcept {
  const LegParameters& lp = params_.legs[static_cast<int>(leg)];
  for (int j = 0; j < kJointsPerLeg; ++j)
    if (!(q_leg[j] >= lp.position_lower[j] && q_leg[j] <= lp.position_upper[j])) return false;
  return true;
}

Vec3 HyqModel::joint_lower(Leg leg) const noexcept { return params_.legs[static_cast<int>(leg)].position_lower; }
Vec3 HyqModel::joint_upper(Leg leg) const noexcept { return params_.legs[static_cast<int>(leg)].position_upper; }
Vec3 HyqModel::hip_position(Leg leg) const noexcept { return params_.legs[static_cast<int>(leg)].joint_origin[0].xyz; }

void HyqModel::lowerleg_orientation(Leg leg, const Vec3& q_leg, Mat3& R_B, Mat3& axes_B) const noexcept {
  LegKinematics f;
  leg_frames(leg, q_leg, f);
  R_B = f.R_B[2];
  for (int j = 0; j < kJointsPerLeg; ++j) axes_B.col(j) = f.axis_B[static_cast<std::size_t>(j)];
}

Vec3 HyqModel::com(const std::array<LegKinematics, kNumLegs>& legs) const noexcept {
  // Bodies in their stored order (trunk, then each leg's three links), as com(q) sums them.
  Vec3 moment = bodies_[0].inertia.mass * bodies_[0].inertia.com;
  for (Leg leg : kAllLegs) {
    const LegKinematics& k = legs[static_cast<std::size_t>(leg)];
    for (int j = 0; j < kJointsPerLeg; ++j) {
      const RigidBodyInertia& b = bodies_[body_index(leg, j)].inertia;
      const std::size_t u = static_cast<std::size_t>(j);
      moment += b.mass * (k.origin_B[u] + k.R_B[u] * b.com);
    }
  }
  return moment / total_mass_;
}

Vec3 HyqModel::com(const JointVector& q) const noexcept {
  std::array<LegKinematics, kNumLegs> legs;
  for (Leg leg : kAllLegs) leg_frames(leg, leg_joints(q, leg), legs[static_cast<std::size_t>(leg)]);
  return com(legs);
}

Mat3 HyqModel::composite_inertia(const JointVector& q) const noexcept {
  std::array<Mat3, kNumBodies> R;
  std::array<Vec3, kNumBodies> p;
  body_poses(q, R, p);
  std::array<Vec3, kNumBodies> c;
  Vec3 moment = Vec3::Zero();
  for (int i = 0; i < kNumBodies; ++i) {
    c[i] = p[i] + R[i] * bodies_[i].inertia.com;
    moment += bodies_[i].inertia.mass * c[i];
  }
  const Vec3 com_B = moment / total_mass_;
  Mat3 inertia = Mat3::Zero();
  for (int i = 0; i < kNumBodies; ++i) {
    const RigidBodyInertia& b = bodies_[i].inertia;
    const Vec3 r = c[i] - com_B;
    // Rotated body inertia plus the parallel-axis (Steiner) term.
    inertia +=
        R[i] * b.inertia_com * R[i].transpose() + b.mass * (r.squaredNorm() * Mat3::Identity() - r * r.transpose());
  }
  return inertia;
}

Vec3 HyqModel::leg_gravity_torques(Leg leg, const Vec3& q_leg, const Vec3& gravity_B) const noexcept {
  LegKinematics f;
  leg_frames(leg, q_leg, f);
  return leg_gravity_torques(leg, f, gravity_B);
}

Vec3 HyqModel::leg_gravity_torques(Leg leg, const LegKinematics& f, const Vec3& gravity_B) const noexcept {
  // V = −Σ m_k gᵀ c_k and ∂c_k/∂q_j = a_j × (c_k − o_j) for the links k at or after joint j, so
  // ∂V/∂q_j = −gᵀ (a_j × s_j) with s_j = Σ_k m_k (c_k − o_j).
  std::array<Vec3, kJointsPerLeg> mc;  // m_k c_k
  std::array<double, kJointsPerLeg> m{};
  for (int k = 0; k < kJointsPerLeg; ++k) {
    const RigidBodyInertia& b = bodies_[body_index(leg, k)].inertia;
    m[k] = b.mass;
    mc[k] = b.mass * (f.origin_B[k] + f.R_B[k] * b.com);
  }
  Vec3 tau;
  Vec3 sum_mc = Vec3::Zero();
  double sum_m = 0.0;
  for (int j = kJointsPerLeg - 1; j >= 0; --j) {
    sum_mc += mc[j];
    sum_m += m[j];
    const Vec3 s = sum_mc - sum_m * f.origin_B[j];
    tau[j] = -gravity_B.dot(f.axis_B[j].cross(s));
  }
  return tau;
}

GeneralizedVector HyqModel::generalized_gravity(const JointVector& q, const Mat3& R_WB,
                                                const Vec3& gravity_W) const noexcept {
  GeneralizedVector g;
  // V = −Σ m_k g_Wᵀ (p_WB + R_WB c_k): ∂V/∂p_WB = −M g_W; a rotation δθ (W) moves c_k by δθ × R_WB c_k, so
  // ∂V/∂θ = −M (R_WB com_B) × g_W.
  g.segment<3>(0) = -total_mass_ * gravity_W;
  g.segment<3>(3) = -total_mass_ * (R_WB * com(q)).cross(gravity_W);
  const Vec3 gravity_B = R_WB.transpose() * gravity_W;
  for (Leg leg : kAllLegs)
    g.segment<3>(6 + joint_index(leg, 0)) = leg_gravity_torques(leg, leg_joints(q, leg), gravity_B);
  return g;
}

ContactJacobian HyqModel::contact_jacobian(Leg leg, const JointVector& q, const Mat3& R_WB,
                                           const Vec3& normal_W) const noexcept {
  LegKinematics k;
  leg_kinematics(leg, leg_joints(q, leg), k);
  const Vec3 normal_B = R_WB.transpose() * normal_W;
  const Vec3 contact_B = contact_point(k, normal_B);
  ContactJacobian J = ContactJacobian::Zero();
  J.block<3, 3>(0, 0).setIdentity();
  J.block<3, 3>(0, 3) = -skew(R_WB * contact_B);  // ω × r = −[r]× ω
  J.block<3, 3>(0, 6 + joint_index(leg, 0)) = R_WB * contact_jacobian_B(k, normal_B);
  return J;
}

Vec3 HyqModel::torque_limits(Leg leg, const Vec3& q_leg) const noexcept {
  return torque_limits(leg, q_leg, params_.torque_limit_model);
}

Vec3 HyqModel::torque_limits(Leg leg, const Vec3& q_leg, TorqueLimitModel model) const noexcept {
  const LegParameters& lp = params_.legs[static_cast<int>(leg)];
  if (model != TorqueLimitModel::kLeverArm) return lp.effort_limit_Nm;
  // HAA is a rotary vane motor: its URDF constant stays. HFE/KFE: τ_max = F_max · l(θ), θ = ±q (RH convention).
  const double s = lp.lever_theta_sign;
  return Vec3(lp.effort_limit_Nm[0], params_.cylinder_force_max_N * hfe_lever_arm(s * q_leg[1], params_.lever),
              params_.cylinder_force_max_N * kfe_lever_arm(s * q_leg[2], params_.lever));
}

double HyqModel::hfe_lever_arm(double theta1, const LeverGeometry& g) noexcept {
  // S2 p.7: a1 = |(d11, d13 − d12)|, ε11 = atan((d13 − d12)/d11), included angle π/2 + θ1 + ε11.
  const double a1 = std::hypot(g.d11, g.d13 - g.d12);
  const double eps11 = std::atan2(g.d13 - g.d12, g.d11);
  return lever_arm(a1, g.b1, kPi / 2.0 + theta1 + eps11);
}

double HyqModel::kfe_lever_arm(double theta2, const LeverGeometry& g) noexcept {
  // S2 p.7: a2 = |(d21, d22)|, ε21 = atan(d22/d21), included angle π − θ2 − ε21 − ε22.
  const double a2 = std::hypot(g.d21, g.d22);
  const double eps21 = std::atan2(g.d22, g.d21);
  return lever_arm(a2, g.b2, kPi - theta2 - eps21 - g.eps22);
}

}  // namespace steepwalk::model
