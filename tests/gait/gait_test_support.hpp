// A kinematic stand-in for the robot in the gait unit tests: it tracks the gait's references perfectly (CoM = the
// desired CoM, base horizontal, stance feet fixed in W, the swing foot at the gait's swing reference) on a flat
// ground z = 0 or on planes given per foot, and reports the normal forces an estimator would: stance legs carry
// their share, bounded by the gait's f_max; a swing foot reports ground_stiffness × penetration of its reference
// below its lift-off plane (none with `no_ground`). Expected values in the tests come from the paper's equations,
// never from the code under test.
#pragma once

#include <steepwalk/control/whole_body_controller.hpp>
#include <steepwalk/gait/static_walk.hpp>
#include <steepwalk/model/hyq_model.hpp>

#include <stdexcept>

namespace steepwalk::gait::test {

using Vec3 = Eigen::Vector3d;

class FakeRobot {
 public:
  explicit FakeRobot(const model::HyqModel& m, const Vec3& com_offset_B) : model_(m), com_offset_B_(com_offset_B) {
    const model::JointVector q0 = m.parameters().default_pose;
    const double r = m.foot_radius();
    // Feet at the default pose's x, y with their contact points on z = 0.
    double z = 0.0;
    for (model::Leg l : model::kAllLegs) z += m.foot_position(l, model::leg_joints(q0, l)).z() / 4.0;
    base_W_ = Vec3(0.0, 0.0, r - z);
    for (model::Leg l : model::kAllLegs) {
      const std::size_t i = static_cast<std::size_t>(l);
      foot_W_[i] = base_W_ + m.foot_position(l, model::leg_joints(q0, l));
      foot_W_[i].z() = r;
    }
    ground_z_.fill(r);
    q_ = q0;
    solve_ik();
  }

  /// The estimator's view of the current state.
  GaitInput input(double t) const {
    GaitInput in;
    in.time_s = t;
    in.base_pos_W = base_W_;
    in.R_WB = Mat3::Identity();
    in.com_W = base_W_ + com_offset_B_;
    in.q = q_;
    for (model::Leg l : model::kAllLegs) {
      const std::size_t i = static_cast<std::size_t>(l);
      in.foot_pos_W[i] = foot_W_[i];
      in.normal_W[i] = Vec3::UnitZ();
      in.normal_force_N[i] = force_[i];
      in.contact[i] = force_[i] > 1.0;
    }
    in.mu = mu;
    return in;
  }

  /// Applies the gait's output: the CoM goes where it is desired, the swing foot where the gait wants it.
  void apply(const StaticWalk& gait, const control::ControlInput& ctrl) {
    base_W_ = ctrl.desired.com_W - com_offset_B_;
    const int sw = gait.swing_leg();
    for (model::Leg l : model::kAllLegs) {
      const std::size_t i = static_cast<std::size_t>(l);
      if (!ctrl.stance[i] && static_cast<int>(i) == sw && gait.phase() == Phase::kSwing) {
        foot_W_[i] = gait.swing_foot_reference_W();
        const double pen = ground_z(i) - foot_W_[i].z();
        force_[i] = (no_ground || pen <= 0.0) ? 0.0 : ground_stiffness_N_m * pen;
      } else if (ctrl.stance[i]) {
        force_[i] = std::min(use_stance_forces ? stance_force_N[i] : share_N, ctrl.f_max_N[i]);
      } else {
        force_[i] = 0.0;
      }
    }
    solve_ik();
  }

  double ground_z(std::size_t i) const { return ground_z_[i]; }

  double mu = 0.5;
  double share_N = 200.0;
  double ground_stiffness_N_m = 2e4;
  bool no_ground = false;
  /// When set, stance legs report these normal forces (e.g. the controller's last GRFs) instead of share_N.
  bool use_stance_forces = false;
  std::array<double, 4> stance_force_N{};

 private:
  void solve_ik() {
    for (model::Leg l : model::kAllLegs) {
      const std::size_t i = static_cast<std::size_t>(l);
      Vec3 q_leg = model::leg_joints(q_, l);
      const Vec3 p_B = foot_W_[i] - base_W_;
      if (model_.inverse_kinematics(l, p_B, q_leg) == model::HyqModel::IkStatus::kOk)
        model::set_leg_joints(q_, l, q_leg);
    }
  }

  model::HyqModel model_;
  Vec3 com_offset_B_;
  Vec3 base_W_ = Vec3::Zero();
  std::array<Vec3, 4> foot_W_{};
  std::array<double, 4> force_{200.0, 200.0, 200.0, 200.0};
  std::array<double, 4> ground_z_{0.0, 0.0, 0.0, 0.0};
  model::JointVector q_ = model::JointVector::Zero();

 public:
  /// Foot-centre height of the ground plane under each foot (the lift-off height: sphere centre on z = 0).
  void set_ground_from_feet() {
    for (std::size_t i = 0; i < 4; ++i) ground_z_[i] = foot_W_[i].z();
  }
  const std::array<Vec3, 4>& feet_W() const { return foot_W_; }
  const model::JointVector& q() const { return q_; }
  const Vec3& base_W() const { return base_W_; }
};

}  // namespace steepwalk::gait::test
