// The swing-leg joint law and the leg's joint-space inertia (swing_leg.hpp).
#include <steepwalk/control/swing_leg.hpp>

#include <Eigen/Geometry>

#include <array>

namespace steepwalk::control {

Mat3 leg_mass_matrix(const model::HyqModel& model, model::Leg leg, const Vec3& q_leg) noexcept {
  const auto bodies = model.bodies();
  // Forward kinematics of the three links in B (the trunk frame), as the model's tree defines it: a body's frame
  // is R_parent_joint · Rot(axis, q) at p_parent_joint in its parent's frame.
  std::array<Mat3, model::kJointsPerLeg> R;
  std::array<Vec3, model::kJointsPerLeg> origin;  // joint j's origin in B
  std::array<Vec3, model::kJointsPerLeg> axis;    // joint j's axis in B
  Mat3 R_prev = Mat3::Identity();
  Vec3 p_prev = Vec3::Zero();
  for (int j = 0; j < model::kJointsPerLeg; ++j) {
    const model::Body& b = bodies[static_cast<std::size_t>(model::body_index(leg, j))];
    const std::size_t u = static_cast<std::size_t>(j);
    origin[u] = p_prev + R_prev * b.p_parent_joint;
    const Mat3 R_joint = R_prev * b.R_parent_joint;
    axis[u] = R_joint * b.axis_joint;
    R[u] = R_joint * Eigen::AngleAxisd(q_leg[j], b.axis_joint).toRotationMatrix();
    R_prev = R[u];
    p_prev = origin[u];
  }
  Mat3 M = Mat3::Zero();
  for (int k = 0; k < model::kJointsPerLeg; ++k) {
    const std::size_t uk = static_cast<std::size_t>(k);
    const model::RigidBodyInertia& in = bodies[static_cast<std::size_t>(model::body_index(leg, k))].inertia;
    const Vec3 c = origin[uk] + R[uk] * in.com;
    Mat3 Jv = Mat3::Zero();
    Mat3 Jw = Mat3::Zero();
    for (int j = 0; j <= k; ++j) {
      const std::size_t uj = static_cast<std::size_t>(j);
      Jv.col(j) = axis[uj].cross(c - origin[uj]);
      Jw.col(j) = axis[uj];
    }
    const Mat3 I_B = R[uk] * in.inertia_com * R[uk].transpose();
    M.noalias() += in.mass * Jv.transpose() * Jv + Jw.transpose() * I_B * Jw;
  }
  return 0.5 * (M + M.transpose());
}

SwingTorques swing_leg_torques(const ControllerConfig& config, const model::HyqModel& model, model::Leg leg,
                               const Vec3& q, const Vec3& qd, const Vec3& q_ref, const Vec3& qd_ref,
                               const Vec3& qdd_ref, const Vec3& gravity_B) noexcept {
  SwingTorques t;
  t.tau_ff = model.leg_gravity_torques(leg, q, gravity_B);
  const bool scaled = config.swing_gains == SwingGains::kInertiaScaled;
  if (!scaled && !config.swing_feedforward) {
    t.tau_pd = config.k_swing * (q_ref - q) + config.d_swing * (qd_ref - qd);
    return t;
  }
  // Velocity-product (Coriolis) terms are left out: the swing's joint rates stay below ≈ 2 rad/s, where they are
  // below 0.1 N m, under the torque noise.
  const Mat3 M = leg_mass_matrix(model, leg, q);
  if (config.swing_feedforward) t.tau_ff += M * qdd_ref;
  if (scaled) {
    const double w = config.swing_bandwidth_rad_s;
    const double z = config.swing_damping_ratio;
    t.tau_pd = M * (w * w * (q_ref - q) + 2.0 * z * w * (qd_ref - qd));
  } else {
    t.tau_pd = config.k_swing * (q_ref - q) + config.d_swing * (qd_ref - qd);
  }
  return t;
}

}  // namespace steepwalk::control
