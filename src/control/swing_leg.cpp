// The swing-leg joint law and the leg's joint-space inertia (swing_leg.hpp).
#include <steepwalk/control/swing_leg.hpp>

#include <Eigen/Geometry>

#include <array>

namespace steepwalk::control {

Mat3 leg_mass_matrix(const model::HyqModel& model, model::Leg leg, const Vec3& q_leg) noexcept {
  model::LegKinematics k;
  model.leg_kinematics(leg, q_leg, k);
  return leg_mass_matrix(model, leg, k);
}

Mat3 leg_mass_matrix(const model::HyqModel& model, model::Leg leg, const model::LegKinematics& k) noexcept {
  const auto bodies = model.bodies();
  Mat3 M = Mat3::Zero();
  for (int b = 0; b < model::kJointsPerLeg; ++b) {
    const std::size_t ub = static_cast<std::size_t>(b);
    const model::RigidBodyInertia& in = bodies[static_cast<std::size_t>(model::body_index(leg, b))].inertia;
    const Vec3 c = k.origin_B[ub] + k.R_B[ub] * in.com;
    Mat3 Jv = Mat3::Zero();
    Mat3 Jw = Mat3::Zero();
    for (int j = 0; j <= b; ++j) {
      const std::size_t uj = static_cast<std::size_t>(j);
      Jv.col(j) = k.axis_B[uj].cross(c - k.origin_B[uj]);
      Jw.col(j) = k.axis_B[uj];
    }
    const Mat3 I_B = k.R_B[ub] * in.inertia_com * k.R_B[ub].transpose();
    M.noalias() += in.mass * Jv.transpose() * Jv + Jw.transpose() * I_B * Jw;
  }
  return 0.5 * (M + M.transpose());
}

SwingTorques swing_leg_torques(const ControllerConfig& config, const model::HyqModel& model, model::Leg leg,
                               const Vec3& q, const Vec3& qd, const Vec3& q_ref, const Vec3& qd_ref,
                               const Vec3& qdd_ref, const Vec3& gravity_B) noexcept {
  model::LegKinematics k;
  model.leg_kinematics(leg, q, k);
  return swing_leg_torques(config, model, leg, k, model.leg_gravity_torques(leg, k, gravity_B), qd, q_ref, qd_ref,
                           qdd_ref);
}

SwingTorques swing_leg_torques(const ControllerConfig& config, const model::HyqModel& model, model::Leg leg,
                               const model::LegKinematics& k, const Vec3& gravity_torques, const Vec3& qd,
                               const Vec3& q_ref, const Vec3& qd_ref, const Vec3& qdd_ref) noexcept {
  const Vec3& q = k.q_leg;
  SwingTorques t;
  t.tau_ff = gravity_torques;
  const bool scaled = config.swing_gains == SwingGains::kInertiaScaled;
  if (!scaled && !config.swing_feedforward) {
    t.tau_pd = config.k_swing * (q_ref - q) + config.d_swing * (qd_ref - qd);
    return t;
  }
  // Velocity-product (Coriolis) terms are left out: the swing's joint rates stay below ≈ 2 rad/s, where they are
  // below 0.1 N m, under the torque noise.
  const Mat3 M = leg_mass_matrix(model, leg, k);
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
