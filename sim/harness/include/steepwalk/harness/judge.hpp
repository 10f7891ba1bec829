// steepwalk::harness judge — decides from the simulator's ground truth alone whether a walk passed (SW-HARN-002 … 006,
// "Passes means"): true forward travel ≥ distance − 0.05 m; no fall (|roll|, |pitch| < 20°, base never more than
// 0.15 m below its start height); each foot's slip during each stance ≤ 2 cm; no shin, thigh or trunk contact with
// the terrain; no SW_SAFE_STOP, ≥ 99.9 % of ticks SW_OK, every QP solve certified.
//
// The judge also measures what the report shows next to the verdict: friction-cone margins of the simulated
// contact forces on the true circular cone (μ of the simulator) and of the controller's desired forces on its own
// cone (μ and normals the controller was given), the feedback ratio ∫|τ_PD|dt / ∫|τ|dt over the stance legs'
// joints (paper Sec. 4.2.2, Fig. 8: 18 %), torque saturation time per joint, QP statistics, statuses and fault
// ticks. The controller's side comes from the C ABI's telemetry (types of steepwalk.h only; the judge calls no
// controller function), and never decides a ground-truth criterion: the controller's estimates are only logged.
//
// Use: start(first truth sample), then observe() once per 1 ms tick, then finish(last sample) and report(). The
// judge is fed plain samples (TruthSample, ControllerSample) so that its tests can script a slip, a fall or a link
// contact without a simulator; truth_sample() fills one from a Simulator.
#pragma once

#include <steepwalk/sim/simulator.hpp>
#include <steepwalk/steepwalk.h>

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace steepwalk::harness {

using Vec3 = Eigen::Vector3d;
inline constexpr int kNumLegs = 4;
inline constexpr int kNumJoints = 12;
inline constexpr double kInf = std::numeric_limits<double>::infinity();

/// Thresholds of the acceptance criteria (SW-HARN-002 … 006) and the physical constants the margins need.
struct JudgeCriteria {
  double distance_m = 2.5;              ///< commanded forward travel (0 for a stand)
  double distance_tolerance_m = 0.05;   ///< pass: travel ≥ distance − this
  double max_tilt_deg = 20.0;           ///< fall: |roll| or |pitch| ≥ this
  double max_drop_m = 0.15;             ///< fall: base z < start z − this
  double max_stance_slip_m = 0.02;      ///< per foot, per stance
  double min_ok_fraction = 0.999;       ///< of sw_step calls returning SW_OK
  double mu_sim = 1.0;                  ///< true friction coefficient (circular cone of the simulated forces)
  double mu_ctrl = 0.5;                 ///< the controller's μ (cone of the desired forces)
  /// Normals the controller was given (sw_terrain), unit, W: the desired forces' cone axes.
  std::array<Vec3, kNumLegs> assumed_normal_W{Vec3::UnitZ(), Vec3::UnitZ(), Vec3::UnitZ(), Vec3::UnitZ()};
  /// Cone margins are scored only for stance forces with a normal component ≥ this (N): a foot being unloaded or
  /// touching down has a margin that tends to 0 with its force, which says nothing about slipping.
  double cone_min_normal_N = 20.0;
  double control_period_s = 1e-3;       ///< dt of one observe()
  /// Names of the simulator's contact spheres (index = sphere), for the link-contact report; may be empty.
  std::vector<std::string> sphere_names;
  int num_foot_spheres = kNumLegs;      ///< spheres 0 … 3 are the feet (contact.hpp); the rest are links
};

/// Ground truth of one tick.
struct TruthSample {
  double time_s = 0.0;
  Vec3 base_pos_W = Vec3::Zero();      ///< base origin, m
  Vec3 base_rpy_rad = Vec3::Zero();    ///< roll, pitch, yaw (Z-Y-X) of the true base orientation
  Vec3 com_W = Vec3::Zero();           ///< true whole-robot CoM, m
  std::array<bool, kNumLegs> foot_contact{};
  std::array<double, kNumLegs> foot_slip_m{};  ///< Simulator::foot_slip_m (largest since touchdown)
  std::array<Vec3, kNumLegs> foot_force_W{};   ///< simulated contact force on the foot, N
  std::array<Vec3, kNumLegs> foot_normal_W{};  ///< true terrain normal at the foot's contact (unit)
  std::uint64_t link_contact_mask = 0;         ///< bit k: contact sphere k (k ≥ num_foot_spheres) touches
  std::array<double, kNumJoints> tau_cmd_Nm{};   ///< torques commanded to the simulator this tick
  std::array<double, kNumJoints> tau_limit_Nm{};  ///< the model's torque limit at q (used even when limits are off)
};

/// The controller's side of one tick (the C ABI's outputs), optional.
struct ControllerSample {
  std::int32_t step_status = SW_OK;  ///< return value of sw_step
  sw_command command{};
  bool have_telemetry = false;
  sw_telemetry telemetry{};
  sw_telemetry_ext telemetry_ext{};
  double tick_wall_s = -1.0;         ///< wall time of the sw_step call (< 0: not measured)
};

/// One stance of one foot: contact from touchdown to lift-off (or to the end of the run).
struct StanceRecord {
  int leg = 0;
  double t_touchdown_s = 0.0;
  double t_liftoff_s = 0.0;
  double slip_m = 0.0;   ///< largest tangential displacement of the contact point during the stance
  bool open = false;     ///< still in contact at the end of the run
  /// The controller treated the leg as stance at some tick of this contact (false: a swing foot touched or scraped
  /// the terrain, or no controller data). Every contact is judged, whatever the controller thought.
  bool controller_stance = false;
};

/// One pass/fail line of the verdict.
struct Criterion {
  std::string name;
  double value = 0.0;
  double threshold = 0.0;
  std::string relation;  ///< "<=", ">=", "<", "==" : value relation threshold must hold
  bool pass = false;
  std::string detail;
};

struct TickTimeStats {
  long samples = 0;
  double mean_us = 0.0;
  double p50_us = 0.0;
  double p99_us = 0.0;
  double max_us = 0.0;
  long max_tick = -1;       ///< index (0-based, in call order) of the slowest sw_step: scripts/callgrind-walk's tick
  double max_time_s = 0.0;  ///< its sensor time
};

struct JudgeReport {
  bool pass = false;
  std::vector<Criterion> criteria;

  // travel and fall
  double distance_m = 0.0;        ///< true forward travel: final − start base x (the heading at start is +x)
  double com_distance_m = 0.0;    ///< the same for the true CoM
  double max_base_drop_m = 0.0;   ///< largest start z − z
  double max_abs_roll_deg = 0.0;
  double max_abs_pitch_deg = 0.0;
  bool fell = false;
  double fall_time_s = -1.0;
  std::string fall_reason;

  // slip
  double max_stance_slip_m = 0.0;
  std::array<double, kNumLegs> max_slip_per_foot_m{};
  std::array<int, kNumLegs> stances_per_foot{};
  double first_slip_violation_s = -1.0;  ///< first time a foot in contact exceeded max_stance_slip_m
  std::vector<StanceRecord> stances;

  // link contact
  bool link_contact = false;
  double first_link_contact_s = -1.0;
  long link_contact_ticks = 0;
  std::uint64_t link_contact_mask = 0;   ///< union over the run
  std::vector<std::string> link_contact_names;

  // controller statuses
  long ticks = 0;
  long status_ok = 0, status_degraded = 0, status_safe_stop = 0, status_not_ready = 0, status_invalid = 0;
  double ok_fraction = 0.0;
  bool safe_stop = false;
  double first_safe_stop_s = -1.0;
  std::array<long, SW_NUM_FAULT_BITS> fault_ticks{};  ///< ticks with fault bit k set (from sw_command.faults)
  std::map<int, long> phase_ticks;                    ///< sw_phase → ticks

  // QP (telemetry)
  long qp_samples = 0;
  std::map<int, long> qp_status_counts;  ///< qp::Status value → ticks
  long qp_uncertified = 0;               ///< ticks whose qp_status is not 0 (qp::Status::kSolved)
  double qp_iterations_mean = 0.0;
  int qp_iterations_max = 0;
  double qp_kkt_max = 0.0;
  double wrench_residual_mean = 0.0;
  double wrench_residual_max = 0.0;
  TickTimeStats tick_time;               ///< wall time of sw_step, measured outside the tick

  // cones (N; +inf when nothing was scored)
  double min_cone_margin_N = kInf;       ///< μ_sim f_n − |f_t| of the simulated forces, true normals
  double min_cone_margin_time_s = -1.0;
  int min_cone_margin_leg = -1;
  double min_cone_margin_des_N = kInf;   ///< μ_ctrl f_n − |f_t| of the desired forces, assumed normals
  double min_cone_margin_des_time_s = -1.0;
  int min_cone_margin_des_leg = -1;

  // torques
  double feedback_ratio = 0.0;  ///< ∫|τ_PD|dt / ∫|τ|dt over the stance legs' joints (NaN without telemetry)
  std::array<double, kNumJoints> saturation_s{};  ///< time with |τ_cmd| ≥ the model's limit, per joint
  double sim_time_s = 0.0;
};

/// The judge. Not real-time code, but it does not allocate per tick except for a new stance record.
class Judge {
 public:
  explicit Judge(JudgeCriteria criteria);

  /// Records the start pose (height and x of the base) and the feet in contact at the start.
  void start(const TruthSample& first);
  /// One tick. ctrl may be null (no controller data for this tick: only the ground-truth criteria are fed).
  void observe(const TruthSample& truth, const ControllerSample* ctrl);
  /// Closes the open stances with the last sample.
  void finish(const TruthSample& last);

  /// True once the fall criterion has fired.
  [[nodiscard]] bool fell() const noexcept { return report_.fell; }
  [[nodiscard]] bool safe_stop() const noexcept { return report_.safe_stop; }
  /// The verdict and the measurements (complete after finish(); call any time for the state so far).
  [[nodiscard]] JudgeReport report() const;
  [[nodiscard]] const JudgeCriteria& criteria() const noexcept { return criteria_; }

 private:
  void close_stance(int leg, double t_s, bool open);

  JudgeCriteria criteria_;
  JudgeReport report_;
  bool started_ = false;
  Vec3 start_base_W_ = Vec3::Zero();
  Vec3 start_com_W_ = Vec3::Zero();
  TruthSample last_;
  std::array<bool, kNumLegs> in_contact_{};
  std::array<double, kNumLegs> touchdown_s_{};
  std::array<double, kNumLegs> stance_slip_m_{};
  std::array<bool, kNumLegs> stance_ctrl_{};
  double pd_integral_ = 0.0;
  double tau_integral_ = 0.0;
  double qp_iterations_sum_ = 0.0;
  double wrench_residual_sum_ = 0.0;
  std::vector<std::uint32_t> tick_us_histogram_;  // 1 µs bins up to kTickHistogramUs, last bin = overflow
  double tick_us_sum_ = 0.0;
};

/// The ground truth of the simulator's current state. tau_limit_Nm uses the simulator's torque-limit model.
TruthSample truth_sample(const sim::Simulator& simulator);

/// Roll, pitch, yaw (Z-Y-X Tait–Bryan) of a rotation: R = Rz(yaw) Ry(pitch) Rx(roll).
Vec3 rpy_from_quaternion(const Eigen::Quaterniond& q) noexcept;

/// Friction-cone margin μ f_n − |f_t| (N) of force f on the circular cone about unit normal n.
double cone_margin(const Vec3& f, const Vec3& n, double mu) noexcept;

/// Names of HyQ's contact spheres in the order of sim::hyq_contact_spheres: "LF_foot", ..., "LF_thigh_0", ...
std::vector<std::string> hyq_sphere_names(const model::HyqModel& model);

}  // namespace steepwalk::harness
