// steepwalk::control — the paper's three baseline controllers (Sec. 4.2.4), for the comparisons of the acceptance walks
// (SW-HARN-014).
//
// The baselines reuse the whole-body controller's references (the closed-form stance references of Sec. 3.1 and
// the gait's swing references, ControlOutput::q_ref/qd_ref) and replace only the torque law:
//   kHighGainPd            (1) τ = K_h (q_ref − q) + D_h (q̇_ref − q̇), K_h = 500 N m/rad, D_h = 6 N m s/rad: no GRF
//                              optimisation, no feed-forward;
//   kFlatNormals           (2) our controller "without considering the terrain inclination (θ = 0°)": every
//                              contact normal set vertical before the tick (the caller does this: flat_normals());
//   kGravityCompensation   (3) τ = K_l (q_ref − q) + D_l (q̇_ref − q̇) + τ_ff with K_l = 150, D_l = 3 and the
//                              floating-base gravity compensation through the contact null space of eq. 13,
//                              τ_ff = (N_c Sᵀ)^# N_c g,  N_c = I − J_c^# J_c.
// Everything here is noexcept and allocation-free (fixed-size SVDs), so a baseline runs inside the same 1 kHz tick.
#pragma once

#include <steepwalk/control/whole_body_controller.hpp>

#include <string_view>

namespace steepwalk::control {

enum class ControllerVariant : int {
  kWbc = 0,                  ///< the paper's controller (the default)
  kHighGainPd = 1,           ///< baseline (1)
  kFlatNormals = 2,          ///< baseline (2)
  kGravityCompensation = 3,  ///< baseline (3)
};
inline constexpr std::array<base::Named<ControllerVariant>, 4> kVariantNames{{
    {ControllerVariant::kWbc, "wbc"},
    {ControllerVariant::kHighGainPd, "high_gain_pd"},
    {ControllerVariant::kFlatNormals, "flat_normals"},
    {ControllerVariant::kGravityCompensation, "gravity_compensation"},
}};
/// "wbc", "high_gain_pd", "flat_normals", "gravity_compensation"
[[nodiscard]] const char* variant_name(ControllerVariant v) noexcept;
/// Inverse of variant_name; false (v untouched) for any other string.
[[nodiscard]] bool parse_variant(std::string_view name, ControllerVariant& v) noexcept;

/// Gains of the baselines (Sec. 4.2.4).
struct BaselineGains {
  double kp_high = 500.0;  ///< N m/rad, baseline (1)
  double kd_high = 6.0;    ///< N m s/rad
  double kp_low = 150.0;   ///< N m/rad, baseline (3)
  double kd_low = 3.0;     ///< N m s/rad
};

/// The keys of BaselineGains (base/fields.hpp): the `baseline` section of the tick's configuration.
template <class Self, class V>
requires base::SectionOf<Self, BaselineGains>
void visit_fields(Self& b, V&& v) {
  v("kp_high", b.kp_high);
  v("kd_high", b.kd_high);
  v("kp_low", b.kp_low);
  v("kd_low", b.kd_low);
}

/// Eq. 13: joint torques (12, N m) that balance gravity g (model.generalized_gravity) in the null space of the
/// stance feet's contact constraints. stance selects the rows of J_c (at least one leg; none → the joints'
/// own gravity torques g_q). normal_W places each contact point on its foot sphere.
[[nodiscard]] JointVector floating_base_gravity_compensation(const model::HyqModel& model, const JointVector& q,
                                                             const Mat3& R_WB, const std::array<bool, kNumLegs>& stance,
                                                             const std::array<Vec3, kNumLegs>& normal_W) noexcept;

/// Replaces out.tau_ff, out.tau_pd and out.tau of a WholeBodyController tick by the baseline's torque law (kWbc and
/// kFlatNormals leave out unchanged), clamped to out.tau_max (out.saturated updated). Only for ticks whose status
/// is not kInvalidInput (those keep their damping-only torques).
void apply_baseline(ControllerVariant variant, const BaselineGains& gains, const model::HyqModel& model,
                    const ControlInput& in, ControlOutput& out) noexcept;

}  // namespace steepwalk::control
