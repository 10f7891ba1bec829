// steepwalk::estimation — what the controller knows about the robot, computed from its sensors alone (joint q, q̇,
// measured τ, IMU orientation, angular velocity and specific force): foot forces (Sec. 4.1), contact state, base
// position and velocity (leg odometry fused with the IMU), whole-body CoM and the distance walked.
//
// Depends on steepwalk::model only; it never reads simulator ground truth. The StateEstimator is sized at
// construction and holds no heap memory; reset() and update() are noexcept and allocation-free (1 kHz tick).
// Method, filter and assumptions: docs/estimation.md. Requirements SW-EST-0xx (spec/requirements.yaml).
//
// Method in brief (per tick, in this order):
//  1. Foot force (Sec. 4.1, with the leg's own weight removed): f_i,B = −J_i⁻ᵀ(τ_leg,i − g_leg,i(q)) with gravity in
//     B = R_WBᵀ(0, 0, −9.81); J_iᵀ x = τ − g solved by Cramer's rule (model::solve_3x3), well conditioned below. If
//     σ_min(J_i) < sigma_min_m the estimate is marked invalid and the last valid one is kept. Rotated to W.
//  2. Contact: hysteresis (contact_on_N > contact_off_N) plus debounce (contact_debounce_ticks) on n_iᵀ f_i,W.
//  3. Stance set = expected stance (from the controller) AND contact. A foot's sphere centre is latched in W
//     (its anchor) when it enters the stance set, where the feet already in stance put the base:
//     anchor = mean_j(anchor_j − R p_foot,j) + R_WB p_foot,B(q) (p̂ if no foot is in stance). Kinematics only, so
//     an accelerometer bias, which offsets p̂ slightly, does not creep into the anchors step after step.
//  4. Complementary filter on base position p̂ and velocity v̂ (W), run at the tick rate:
//       predict  v̂ ← v̂ + a_W dt,  p̂ ← p̂ + v̂ dt + ½ a_W dt²,  a_W = R_WB acc_B + g_W;
//       correct  v̂ ← v̂ + k_v (v_leg − v̂),  p̂ ← p̂ + k_p (p_leg − p̂),
//     v_leg = mean over stance of (−R J q̇ − ω_W × R p_foot,B), p_leg = mean over stance of (anchor − R p_foot,B),
//     k = 1 − (1 − blend)^(dt / 1 ms) so that the crossover does not depend on the tick rate. No stance foot:
//     prediction only (counted).
//  5. Orientation and ω_W = R_WB gyro_B straight from the IMU.
//  6. Outputs: foot positions p̂ + R p_foot, slip speeds (low-passed tangential foot velocity of stance feet),
//     CoM p̂ + R com_B(q) (model.com: legs included) and its velocity, distance (p̂ − p̂_reset) · heading.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cstdint>

#include "steepwalk/base/fields.hpp"
#include "steepwalk/model/hyq_model.hpp"

namespace steepwalk::estimation {

using model::kNumLegs;
using model::Mat3;
using model::Vec3;

namespace detail {
/// Four zero vectors (Eigen leaves a default-constructed Vec3 uninitialised, also inside std::array{}).
[[nodiscard]] inline std::array<Vec3, kNumLegs> zero_leg_vectors() noexcept {
  std::array<Vec3, kNumLegs> a;
  a.fill(Vec3::Zero());
  return a;
}
}  // namespace detail

/// One frame of the robot's sensors (the C ABI's sw_sensors as Eigen types). SI units.
struct SensorFrame {
  double time_s = 0.0;                                          ///< s, monotonic
  model::JointVector q = model::JointVector::Zero();            ///< joint angles (12), rad
  model::JointVector qd = model::JointVector::Zero();           ///< joint rates (12), rad/s
  model::JointVector tau = model::JointVector::Zero();          ///< measured joint torques (12), N m
  Eigen::Quaterniond quat_WB = Eigen::Quaterniond::Identity();  ///< IMU orientation of B in W (unit)
  Vec3 gyro_B = Vec3::Zero();                                   ///< base angular velocity (3), B, rad/s
  Vec3 acc_B = Vec3::Zero();  ///< specific force a − g (3), B, m/s² (standing still: (0, 0, +9.81) rotated)
};

/// Estimator parameters. Defaults are the values documented in docs/estimation.md.
struct EstimatorConfig {
  double contact_on_N = 60.0;      ///< normal force above which a foot enters contact (N, > contact_off_N)
  double contact_off_N = 25.0;     ///< normal force below which it leaves (N, ≥ 0)
  int contact_debounce_ticks = 3;  ///< consecutive ticks beyond a threshold before the state flips (≥ 1)
  double sigma_min_m = 0.02;       ///< foot-Jacobian σ_min below which the force estimate is invalid (m/rad, > 0)
  /// Weight of the leg-odometry velocity per 1 ms in the complementary filter, (0, 1]: 1 = leg odometry only,
  /// small = trust the IMU integration longer. 0.02 → time constant ≈ 50 ms.
  double velocity_blend = 0.02;
  /// Weight of the leg-odometry position per 1 ms, (0, 1]. 0.01 → time constant ≈ 0.1 s.
  double position_blend = 0.01;
  /// Weight of the new sample per 1 ms in the first-order low-pass on each stance foot's tangential velocity,
  /// (0, 1]. 0.05 → time constant ≈ 20 ms: q̇ from differentiated encoders is noisy and the slip check needs
  /// a sustained slide, not one noisy tick.
  double slip_filter_blend = 0.05;
  /// dt substituted when the frame time does not advance or is not finite (s, > 0).
  double nominal_dt_s = 1e-3;
  /// Largest dt integrated in one update (s, ≥ nominal_dt_s); a longer gap is clamped and counted.
  double max_dt_s = 0.05;
  /// |‖q_WB‖ − 1| above which the IMU quaternion is rejected (the frame is dropped and counted), (0, 1).
  double quat_norm_tolerance = 0.1;
  /// Frames with |acc_B| above this are dropped and counted (m/s², > 0; 10 g: a glitch, not a walk).
  double max_specific_force_mps2 = 100.0;
  /// Frames with |gyro_B| above this are dropped and counted (rad/s, > 0).
  double max_gyro_rad_s = 20.0;

  /// @throws std::invalid_argument naming the key, its value and the allowed range.
  void validate() const;
};

/// The keys of an EstimatorConfig (base/fields.hpp), in the order of docs/estimation.md.
template <class Self, class V>
requires base::SectionOf<Self, EstimatorConfig>
void visit_fields(Self& c, V&& v) {
  v("contact_on_N", c.contact_on_N);
  v("contact_off_N", c.contact_off_N);
  v("contact_debounce_ticks", c.contact_debounce_ticks);
  v("sigma_min_m", c.sigma_min_m);
  v("velocity_blend", c.velocity_blend);
  v("position_blend", c.position_blend);
  v("slip_filter_blend", c.slip_filter_blend);
  v("nominal_dt_s", c.nominal_dt_s);
  v("max_dt_s", c.max_dt_s);
  v("quat_norm_tolerance", c.quat_norm_tolerance);
  v("max_specific_force_mps2", c.max_specific_force_mps2);
  v("max_gyro_rad_s", c.max_gyro_rad_s);
}

/// The estimate. Frames: W world (z up), B base. Leg-indexed arrays in the order LF, RF, LH, RH.
struct EstimatorState {
  Vec3 base_pos_W = Vec3::Zero();  ///< base-frame origin (3), W, m
  Vec3 base_vel_W = Vec3::Zero();  ///< its velocity (3), W, m/s
  Mat3 R_WB = Mat3::Identity();    ///< base orientation from the IMU (base → world)
  Vec3 omega_W = Vec3::Zero();     ///< base angular velocity R_WB gyro_B (3), W, rad/s
  std::array<Vec3, kNumLegs> foot_force_W =
      detail::zero_leg_vectors();                 ///< force of the ground ON each foot (3 each), W, N
  std::array<bool, kNumLegs> force_valid{};       ///< false near a singular leg Jacobian (the last valid value is kept)
  std::array<double, kNumLegs> normal_force_N{};  ///< foot_force_W · normal_W, N
  std::array<bool, kNumLegs> contact{};           ///< hysteresis + debounce state
  std::array<bool, kNumLegs> stance{};            ///< used for odometry this tick: expected stance AND contact
  std::array<Vec3, kNumLegs> foot_pos_W =
      detail::zero_leg_vectors();  ///< foot sphere centres (3 each) from base pose + FK, W, m
  /// |tangential velocity| of each stance foot (stance[i]) in the ground plane, v_foot = v̂ + ω × R p_foot + R J q̇,
  /// low-passed (slip_filter_blend), m/s; 0 for feet not in stance. Input of the safety monitor's slip check.
  /// v̂ averages all stance feet, so one foot sliding at speed u among n stance feet reads about u(n−1)/n and
  /// each of the others about u/n.
  std::array<double, kNumLegs> foot_slip_speed{};
  Vec3 com_W = Vec3::Zero();      ///< whole-robot CoM (legs included, model.com(q)), W, m
  Vec3 com_vel_W = Vec3::Zero();  ///< its velocity, W, m/s
  /// (base_pos_W − base_pos_W at reset) · heading, heading = the base x axis at reset projected on the
  /// horizontal plane (unit), m.
  double distance_walked_m = 0.0;
  Vec3 heading_W = Vec3::UnitX();  ///< that heading (3, unit, horizontal)
  double time_s = 0.0;             ///< time of the last accepted frame, s
  bool initialised = false;        ///< reset() succeeded
};

/// Running totals since construction (never reset by reset()).
struct EstimatorCounters {
  std::uint64_t updates = 0;            ///< update() calls
  std::uint64_t resets = 0;             ///< successful reset() calls
  std::uint64_t rejected_frames = 0;    ///< frames dropped: non-finite value, bad quaternion, or a non-finite result
  std::uint64_t invalid_dt = 0;         ///< dt ≤ 0 or not finite: nominal_dt_s used
  std::uint64_t clamped_dt = 0;         ///< dt > max_dt_s: clamped
  std::uint64_t invalid_normals = 0;    ///< a normal that was not finite or not near unit: the last one kept
  std::uint64_t singular_jacobian = 0;  ///< leg-ticks with σ_min < sigma_min_m
  std::uint64_t contact_flips = 0;      ///< contact state changes (either way)
  std::uint64_t touchdowns = 0;         ///< anchors latched (a foot entering the stance set after reset)
  std::uint64_t no_stance_ticks = 0;    ///< updates with no stance foot: IMU integration only
  std::uint64_t kinematics_mismatches = 0;  ///< a caller's RobotKinematics was not this frame's: recomputed
};

/// Leg odometry + IMU complementary filter + foot-force/contact estimation (see the file comment).
class StateEstimator {
 public:
  /// cfg must be valid (EstimatorConfig::validate()); cfg and model are held by reference and must outlive the
  /// estimator (temporaries are refused at compile time).
  StateEstimator(const EstimatorConfig& cfg, const model::HyqModel& model);
  StateEstimator(EstimatorConfig&&, const model::HyqModel&) = delete;
  StateEstimator(const EstimatorConfig&, model::HyqModel&&) = delete;

  /// Start standing (Sec. 4.2: the robot starts with four feet in contact): all contacts true and all feet
  /// anchored; base (x, y) = (0, 0) and base z such that the mean height of the four contact points (sphere
  /// centre − r·n_i) is 0; velocity zero; heading from the IMU yaw; distance 0. normal_W: the terrain normal
  /// under each foot (unit, W). A frame with a non-finite or invalid value is rejected (counted) and leaves the
  /// estimator uninitialised. Allocation-free.
  /// kinematics: the robot's kinematics at s.q for this frame's orientation (orientation(s)), computed once per tick
  /// by the caller and shared (SW-TICK-003); nullptr, or kinematics of another frame (counted as
  /// kinematics_mismatches), makes the estimator compute its own.
  void reset(const SensorFrame& s, const std::array<Vec3, kNumLegs>& normal_W,
             const model::RobotKinematics* kinematics = nullptr) noexcept;

  /// One tick (see the file comment). dt is the difference of frame times; dt ≤ 0 or non-finite → nominal_dt_s
  /// (counted), dt > max_dt_s → clamped (counted). A frame with a non-finite value, a non-unit quaternion, or
  /// one whose result would not be finite is dropped whole (counted): the state never becomes NaN. Calls
  /// reset() if not yet initialised. Allocation-free.
  void update(const SensorFrame& s, const std::array<Vec3, kNumLegs>& normal_W,
              const model::RobotKinematics* kinematics = nullptr) noexcept;

  /// The base orientation R_WB the estimator takes from a frame: its quaternion normalised (the gravity direction
  /// of the frame's RobotKinematics is R_WBᵀ g).
  [[nodiscard]] static Mat3 orientation(const SensorFrame& s) noexcept;

  /// Legs the controller treats as stance (a swing leg is never used for odometry). All true after construction.
  void set_expected_stance(const std::array<bool, kNumLegs>& stance) noexcept { expected_stance_ = stance; }

  [[nodiscard]] const EstimatorState& state() const noexcept { return state_; }
  [[nodiscard]] const EstimatorCounters& counters() const noexcept { return counters_; }
  [[nodiscard]] const EstimatorConfig& config() const noexcept { return cfg_; }
  [[nodiscard]] const model::HyqModel& model() const noexcept { return model_; }
  /// Latched world position of each stance foot's sphere centre (3 each, W, m); meaningful where stance[i].
  [[nodiscard]] const std::array<Vec3, kNumLegs>& anchors_W() const noexcept { return filter_.anchor_W; }

 private:
  // Everything an update may change, committed together only when it is finite.
  struct Filter {
    std::array<Vec3, kNumLegs> anchor_W = detail::zero_leg_vectors();
    std::array<int, kNumLegs> debounce{};  // consecutive ticks beyond the threshold opposite to the state
    std::array<Vec3, kNumLegs> normal_W = detail::zero_leg_vectors();
    std::array<Vec3, kNumLegs> slip_vel_W = detail::zero_leg_vectors();  // low-passed tangential foot velocity
    // lowerleg orientation in W when the anchor was latched: the foot sphere rolls from there (rolling_W())
    std::array<Mat3, kNumLegs> lower_R_W{Mat3::Identity(), Mat3::Identity(), Mat3::Identity(), Mat3::Identity()};
    Vec3 com_B = Vec3::Zero();
    Vec3 start_pos_W = Vec3::Zero();
  };

  // Frame checks shared by reset() and update(); R_WB from the normalised quaternion.
  [[nodiscard]] bool frame_is_usable(const SensorFrame& s, Mat3& R_WB) const noexcept;
  // Keeps the last valid normal for a non-finite or far-from-unit one; returns how many were replaced.
  int accept_normals(const std::array<Vec3, kNumLegs>& normal_W, Filter& f) const noexcept;
  // Every output and internal value finite (the commit condition of reset() and update()).
  [[nodiscard]] static bool state_is_finite(const EstimatorState& st, const Filter& f) noexcept;
  // The kinematics of this frame: the caller's when they are this frame's, else computed into kin_.
  const model::RobotKinematics& kinematics_of(const SensorFrame& s, const Mat3& R_WB,
                                              const model::RobotKinematics* given) noexcept;
  // Step 1 into st (keeps the previous force where the Jacobian is singular); returns singular legs.
  int estimate_forces(const SensorFrame& s, const model::RobotKinematics& kin, const Filter& f,
                      EstimatorState& st) const noexcept;

  const EstimatorConfig& cfg_;
  const model::HyqModel& model_;
  EstimatorState state_{};
  EstimatorCounters counters_{};
  Filter filter_{};
  std::array<bool, kNumLegs> expected_stance_{true, true, true, true};
  model::RobotKinematics kin_{};  // this frame's kinematics when the caller gave none
  // The complementary filter's gains 1 − (1 − blend)^(dt / 1 ms) of the last dt.
  struct Gains {
    double dt = -1.0;
    double velocity = 0.0;
    double position = 0.0;
    double slip = 0.0;
  };
  Gains gains_{};
};

}  // namespace steepwalk::estimation
