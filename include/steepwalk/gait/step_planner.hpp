// steepwalk::gait step planning in bounded slices (SW-GAIT-022): the Sec. 3.1 CoM target of the next step (support
// region of the three stance feet, the target d inside its largest edge, the 3-foot GRF QP checks) and the
// reach-limited CoM height (docs/gait.md, "Height on a slope"), each resumable one unit of work at a time, so that
// the walk can plan ahead while it stands or loads and no 1 kHz tick carries a whole plan.
//
// A plan is a pure function of the inputs it snapshots at begin(): run to the end in one call it gives exactly what
// a slice-by-slice run gives (the same floating-point operations in the same order). StaticWalk keeps the plan it
// made ahead only if the inputs at the step's start still match the snapshot (StepPlanner::matches); otherwise it
// plans in that tick. Fixed-size, noexcept after construction, allocation-free.
#pragma once

#include <steepwalk/control/grf_optimizer.hpp>
#include <steepwalk/gait/config.hpp>
#include <steepwalk/gait/support_region.hpp>
#include <steepwalk/model/hyq_model.hpp>

#include <array>
#include <cstdint>

namespace steepwalk::gait {

/// The scan of GaitConfig::reach_margin_m: the highest CoM height ≤ z_max, in 5 mm steps down to z_max − 0.25 m,
/// at which every leg but skip_leg keeps the margin (both IKs of its Sec. 3.1 stance reference moved reach_margin_m
/// further from and closer to its hip succeed) with the CoM at (com_xy, z) and the base at R_des.
class HeightSearch {
 public:
  static constexpr double kStep_m = 0.005;
  static constexpr int kSteps = 50;  // 0.25 m
  enum class Outcome : int { kPending, kUnchanged, kLowered, kFailed };

  /// Snapshots what the scan reads of in (feet, q, the CoM offset in B); scans nothing yet. margin_m ≤ 0: done at
  /// once with height() = z_max (kUnchanged).
  void begin(const model::HyqModel& m, const GaitInput& in, const Mat3& R_des, const Vec2& com_xy, double z_max,
             int skip_leg, double margin_m) noexcept;
  /// Tries up to max_heights more heights; true once done.
  bool advance(int max_heights) noexcept;
  [[nodiscard]] bool done() const noexcept { return outcome_ != Outcome::kPending; }
  [[nodiscard]] bool active() const noexcept { return model_ != nullptr && !done(); }
  /// The result once done: the first height that keeps the margin, or z_max (kUnchanged, kFailed).
  [[nodiscard]] double height() const noexcept { return height_; }
  [[nodiscard]] Outcome outcome() const noexcept { return outcome_; }
  /// Heights tried so far (each up to 2 IKs per leg).
  [[nodiscard]] int heights_tried() const noexcept { return next_; }
  /// Forgets the search (active() false, done() false).
  void cancel() noexcept {
    model_ = nullptr;
    outcome_ = Outcome::kPending;
  }

 private:
  [[nodiscard]] bool keeps_margin(double z) const noexcept;

  const model::HyqModel* model_ = nullptr;
  Mat3 R_des_ = Mat3::Identity();
  Vec3 com_offset_B_ = Vec3::Zero();
  std::array<Vec3, model::kNumLegs> foot_W_{};
  model::JointVector q_ = model::JointVector::Zero();
  Vec2 com_xy_ = Vec2::Zero();
  double z_max_ = 0.0;
  double margin_ = 0.0;
  int skip_leg_ = -1;
  int next_ = 0;
  double height_ = 0.0;
  Outcome outcome_ = Outcome::kPending;
};

/// What a finished plan gives, with the work it did (added to GaitCounters by the walk that uses it).
struct StepPlan {
  model::Leg leg = model::Leg::kLF;
  Vec3 com_target_W = Vec3::Zero();  ///< the Sec. 3.1 target (z: the height the plan was begun with)
  double height = 0.0;               ///< the reach-limited CoM height at the target (HeightSearch)
  SupportRegion region{};
  std::uint32_t target_checks = 0;
  std::uint32_t target_moves = 0;
  bool region_failed = false;
  HeightSearch::Outcome height_outcome = HeightSearch::Outcome::kUnchanged;
  int units = 0;  ///< slices the plan took
  // What the target was chosen from and what the planner claims for it (SW-GAIT-031; rechecked exactly in
  // verification/): the three stance contact points (leg order without the swing leg), and the target's margins
  // in their projected triangle and in the support region (geometry::margin; −∞ without an interior).
  std::array<Vec3, 3> stance_p_W{};
  std::array<int, 3> stance_leg{};
  double triangle_margin_m = 0.0;
  double region_margin_m = 0.0;
};

/// The plan of one step (leg, stance contacts, CoM height z and heading), one unit of work per step() call: an LP
/// of the region projection (the last with the target placement), one 3-foot QP check, or kUnitHeights heights.
class StepPlanner {
 public:
  /// Heights of HeightSearch per unit: 4 × up to 8 IKs.
  static constexpr int kUnitHeights = 4;

  /// cc and gc must be valid and outlive the planner; builds the check QP (allocates).
  StepPlanner(const control::ControllerConfig& cc, const GaitConfig& gc, const model::HyqModel& m);

  /// Starts the plan of a step of leg from in, with the CoM at height z (W) and the base at R_des, walking along
  /// heading_W. Solves nothing yet.
  void begin(const GaitInput& in, model::Leg leg, double z, const Vec3& heading_W, const Mat3& R_des) noexcept;
  /// One unit of work; true while work remains.
  bool step() noexcept;
  /// Runs the plan to its end.
  void finish() noexcept {
    while (step()) {
    }
  }
  [[nodiscard]] bool active() const noexcept { return stage_ != Stage::kIdle; }
  [[nodiscard]] bool done() const noexcept { return stage_ == Stage::kDone; }
  /// Whether the plan (begun, maybe unfinished) is for these inputs: same leg, μ, heading and z, every stance foot
  /// centre within 1 cm and every stance normal within 0.01 of the snapshot (no square root).
  [[nodiscard]] bool matches(const GaitInput& in, model::Leg leg, double z, const Vec3& heading_W) const noexcept;
  /// The result; final once done().
  [[nodiscard]] const StepPlan& plan() const noexcept { return plan_; }
  void cancel() noexcept { stage_ = Stage::kIdle; }

  /// The 3-foot GRF QP check (stance = all legs but swing_leg of in, bounds f_min … f_max_mass_multiple·m): true if
  /// certified and ‖A f − b‖ ≤ target_check_residual · m g with the CoM at com_W.
  bool forces_exist(const GaitInput& in, model::Leg swing_leg, const Vec3& com_W, const Vec3& heading_W) noexcept;

  /// The contact point (foot centre − r·n) of leg in in.
  [[nodiscard]] Vec3 contact_point_W(const GaitInput& in, int leg) const noexcept;

 private:
  enum class Stage : int { kIdle, kRegion, kCheck, kHeight, kDone };
  bool check(const std::array<RegionContact, 3>& contacts, const Vec3& heading_W, const Vec3& com_W) noexcept;
  void stance_contacts(const GaitInput& in, model::Leg swing_leg,
                       std::array<RegionContact, 3>& contacts) const noexcept;
  void place_target() noexcept;
  void claim_margins() noexcept;  // the final target's margins and the stance it was planned from

  const control::ControllerConfig& cc_;
  const GaitConfig& gc_;
  const model::HyqModel& model_;
  const double mass_;
  const double f_max_;
  control::GrfOptimizer check_qp_;
  control::GrfScene check_scene_{};

  Stage stage_ = Stage::kIdle;
  StepPlan plan_{};
  // snapshot of the inputs
  GaitInput in_{};
  Mat3 R_des_ = Mat3::Identity();
  Vec3 heading_W_ = Vec3::UnitX();
  double z_ = 0.0;
  std::array<RegionContact, 3> contacts_{};
  Vec2 feet_mean_ = Vec2::Zero();
  // work in progress
  RegionProjection projection_{};
  Vec2 target_ = Vec2::Zero();
  Vec2 centre_ = Vec2::Zero();
  int check_k_ = 0;
  HeightSearch height_{};
};

}  // namespace steepwalk::gait
