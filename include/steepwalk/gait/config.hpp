// steepwalk::gait configuration and input — the static walk's parameters (paper Table 1 and those the paper does
// not give; every key in docs/gait.md) and the estimator's view it reads once per tick (SW-GAIT-*).
#pragma once

#include <steepwalk/base/fields.hpp>
#include <steepwalk/model/hyq_model.hpp>

#include <Eigen/Core>

#include <array>
#include <cmath>

namespace steepwalk::gait {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

/// n / ‖n‖, or +z when n has no direction (zero or not finite): the surface normal as the walk uses it.
[[nodiscard]] inline Vec3 unit_or_z(const Vec3& n) noexcept {
  const double len = n.norm();
  return (len > 1e-9 && std::isfinite(len)) ? Vec3(n / len) : Vec3(Vec3::UnitZ());
}

/// Parameters of the static walk: Table 1's (gait sequence, stepLoff, stepH, d, phase durations, h_d) and those the
/// paper does not give. Every key, its unit and the reason for its default are in docs/gait.md.
struct GaitConfig {
  // ---- Table 1 (Sec. 3) ----
  std::array<model::Leg, model::kNumLegs> gait_sequence{model::Leg::kRH, model::Leg::kRF, model::Leg::kLH,
                                                        model::Leg::kLF};  ///< a permutation of the four legs
  double step_length_offset_m = 0.11;                                      ///< stepLoff, [0, 1]
  double step_height_m = 0.1;                                              ///< stepH, (0, 1]
  double stability_margin_m = 0.09;                                        ///< d, [0, 1]
  double t_move_com_s = 4.0;                                               ///< t_mcom (> 0)
  double t_load_s = 2.5;   ///< t_load, duration of unload and of load (> 0)
  double t_swing_s = 2.0;  ///< t_sw (> 0)
  double height_m = 0.6;   ///< h^d, desired robot height, (0, 2]

  // ---- swing end and search (Sec. 3.3) ----
  double touchdown_force_N = 30.0;  ///< contact when the estimated normal force exceeds this, N (> 0; docs/gait.md)
  double search_speed_m_s = 0.05;   ///< searching motion along −n after the nominal swing, m/s (> 0)
  double search_limit_m = 0.12;     ///< longest search, m (> 0); then no-ground
  double sigma_min_stop_m = 0.03;   ///< stop the search when σ_min(J_foot) of the reference falls below, m/rad (≥ 0)
  /// Load: start f_max (and f_min) at the normal force measured at touchdown instead of 0 (Sec. 3.2 "from the
  /// current value"); off by default: starting from 0 keeps the GRF QP continuous (docs/gait.md).
  bool load_from_touchdown_force = false;
  // ---- swing shape: knots of the foot path on the plane normal to the surface ----
  double liftoff_clearance_m = 0.03;  ///< height along n of the lift-off knot, right above the lift-off point (> 0)
  double liftoff_fraction = 0.2;      ///< time of the lift-off knot as a fraction of t_sw (0 < · < apex)
  double apex_fraction = 0.5;         ///< time of the via point (height stepH, halfway) as a fraction of t_sw
  double approach_height_m = 0.03;    ///< height along n of the pre-touchdown knot above the target (> 0)
  double approach_fraction = 0.8;     ///< time of the pre-touchdown knot (apex < · < 1)
  // ---- support region and CoM target (Sec. 3.1, Fig. 10) ----
  double region_area_tolerance_m2 = 1e-5;  ///< iterative projection stops at this outer − inner area gap (> 0)
  int region_max_vertices = 24;            ///< 3 … kMaxRegionVertices
  double region_margin_m = 0.02;           ///< the target must lie this far inside the region polygon (≥ 0)
  double target_check_residual = 0.01;     ///< 3-foot QP check: ‖A f − b‖ ≤ this · m g (> 0)
  double target_move_fraction = 0.25;      ///< each failed check moves the target this fraction to the centroid
  int target_max_moves = 8;                ///< ≥ 0
  // ---- height correction (Sec. 3.4, eq. 12) and stand ----
  bool height_correction = true;  ///< during load, spline the CoM height to h_d above the feet's mean centre height
  bool stand_recenter = true;     ///< entering stand after a walk or a halt: move the CoM over the 4 feet's centroid
  /// Reach margin of every stance leg, m, [0, 0.2]: the CoM height (load: h_d above the feet's mean; move-CoM and the
  /// stand's recentring: the height at the target) is lowered, in 5 mm steps, until each stance foot's Sec. 3.1
  /// reference, moved this far further from and closer to its hip, is still within the leg's workspace and joint
  /// limits. On a slope walked uphill with the base level the hind hips sit higher above their feet than the front
  /// ones, and h_d measured at the CoM would stretch the hind legs to the end of their reach (docs/gait.md, "Height on
  /// a slope"). 0 = off.
  double reach_margin_m = 0.05;

  /// @throws std::invalid_argument naming the key, its value and the allowed range of the first bad parameter.
  void validate() const;
};

/// The keys of a GaitConfig (base/fields.hpp), in the order of docs/gait.md.
template <class Self, class V>
requires base::SectionOf<Self, GaitConfig>
void visit_fields(Self& g, V&& v) {
  v("gait_sequence", g.gait_sequence, base::names(model::kLegNames));
  v("step_length_offset_m", g.step_length_offset_m);
  v("step_height_m", g.step_height_m);
  v("stability_margin_m", g.stability_margin_m);
  v("t_move_com_s", g.t_move_com_s);
  v("t_load_s", g.t_load_s);
  v("t_swing_s", g.t_swing_s);
  v("height_m", g.height_m);
  v("touchdown_force_N", g.touchdown_force_N);
  v("search_speed_m_s", g.search_speed_m_s);
  v("search_limit_m", g.search_limit_m);
  v("sigma_min_stop_m", g.sigma_min_stop_m);
  v("load_from_touchdown_force", g.load_from_touchdown_force);
  v("liftoff_clearance_m", g.liftoff_clearance_m);
  v("liftoff_fraction", g.liftoff_fraction);
  v("apex_fraction", g.apex_fraction);
  v("approach_height_m", g.approach_height_m);
  v("approach_fraction", g.approach_fraction);
  v("region_area_tolerance_m2", g.region_area_tolerance_m2);
  v("region_max_vertices", g.region_max_vertices);
  v("region_margin_m", g.region_margin_m);
  v("target_check_residual", g.target_check_residual);
  v("target_move_fraction", g.target_move_fraction);
  v("target_max_moves", g.target_max_moves);
  v("height_correction", g.height_correction);
  v("stand_recenter", g.stand_recenter);
  v("reach_margin_m", g.reach_margin_m);
}

/// The estimator's view of the robot, once per tick. Never ground truth. Frames: W world (z up), B base.
struct GaitInput {
  double time_s = 0.0;
  Vec3 base_pos_W = Vec3::Zero();
  Vec3 base_vel_W = Vec3::Zero();
  Mat3 R_WB = Mat3::Identity();
  Vec3 omega_W = Vec3::Zero();
  Vec3 com_W = Vec3::Zero();      ///< CoM as the controller uses it (base + R Bx_com), m
  Vec3 com_vel_W = Vec3::Zero();  ///< m/s
  model::JointVector q = model::JointVector::Zero();
  model::JointVector qd = model::JointVector::Zero();
  std::array<Vec3, model::kNumLegs> foot_pos_W{};        ///< foot sphere centres, m
  std::array<double, model::kNumLegs> normal_force_N{};  ///< estimated normal forces, N
  std::array<bool, model::kNumLegs> contact{};           ///< estimated contact states
  std::array<Vec3, model::kNumLegs> normal_W{Vec3::UnitZ(), Vec3::UnitZ(), Vec3::UnitZ(), Vec3::UnitZ()};  ///< unit
  double mu = 0.5;  ///< friction coefficient assumed by the controller
};

}  // namespace steepwalk::gait
