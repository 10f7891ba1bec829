// ControllerConfig: validation and the names of its enums (config.hpp, docs/configuration.md).
#include <steepwalk/control/config.hpp>

#include <steepwalk/base/contract.hpp>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <stdexcept>
#include <string>

namespace steepwalk::control {
namespace {

constexpr std::string_view kWho = "ControllerConfig";
using base::Range;
constexpr Range kPositive = base::kPositive;
constexpr Range kNonNegative = base::kNonNegative;
constexpr Range kPositiveOrInf = base::kPositiveOrInf;

[[noreturn]] void fail(const std::string& key, const std::string& value, const std::string& allowed) {
  base::fail_range(kWho, key, value, allowed);
}

void check(const std::string& key, double v, const Range& r) { base::require_in(kWho, key, v, r); }

template <int N>
void check_vec(const std::string& key, const Eigen::Matrix<double, N, 1>& v, const Range& r) {
  for (int i = 0; i < N; ++i) check(base::indexed(key, i), v[i], r);
}

void check_int(const std::string& key, int v, int lo, int hi) { base::require_in(kWho, key, v, lo, hi); }

}  // namespace

const char* regularization_name(Regularization r) noexcept {
  return base::name_of(base::names(kRegularizationNames), r);
}

const char* friction_pyramid_name(FrictionPyramid p) noexcept {
  return base::name_of(base::names(kFrictionPyramidNames), p);
}

const char* swing_gains_name(SwingGains g) noexcept { return base::name_of(base::names(kSwingGainsNames), g); }

void ControllerConfig::validate() const {
  check_vec<3>("kp_com", kp_com, kPositive);
  check_vec<3>("kd_com", kd_com, kNonNegative);  // K_dcom,z = 0 in Table 1
  check_vec<3>("kp_base", kp_base, kPositive);
  check_vec<3>("kd_base", kd_base, kNonNegative);
  check("mu", mu, kPositive);
  check_vec<6>("wrench_weights", wrench_weights, kPositive);
  check("alpha", alpha, kPositive);
  if (!base::is_named(base::names(kRegularizationNames), regularization)) {
    fail("regularization", base::format_number(static_cast<int>(regularization)),
         base::names_list(base::names(kRegularizationNames)));
  }
  check_vec<3>("torque_weights", torque_weights, kPositive);
  check("normal_alignment_kt1", normal_alignment_kt1, kPositive);
  check("normal_alignment_kt2", normal_alignment_kt2, kPositive);
  if (!base::is_named(base::names(kFrictionPyramidNames), friction_pyramid)) {
    fail("friction_pyramid", base::format_number(static_cast<int>(friction_pyramid)),
         base::names_list(base::names(kFrictionPyramidNames)));
  }
  check("walk_tangent_weight", walk_tangent_weight, kNonNegative);
  check("f_min_N", f_min_N, kNonNegative);
  check("f_max_mass_multiple", f_max_mass_multiple, kPositive);
  check("qp_kkt_tolerance", qp_kkt_tolerance, Range::open_closed(0.0, 1e-3));
  check_int("qp_max_iterations", qp_max_iterations, 0, 1000000);
  if (com_offset_B) check_vec<3>("com_offset_B", *com_offset_B, Range::closed(-1.0, 1.0));
  if (inertia_B) {
    const Mat3& I = *inertia_B;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) {
        if (!std::isfinite(I(r, c)))
          fail(base::indexed("inertia_B", r, c), base::format_number(I(r, c)), "finite numbers");
      }
    }
    for (int r = 0; r < 3; ++r) {
      for (int c = r + 1; c < 3; ++c) {
        if (std::abs(I(r, c) - I(c, r)) > 1e-9 * (1.0 + I.cwiseAbs().maxCoeff())) {
          fail(base::indexed("inertia_B", r, c), base::format_number(I(r, c)),
               "a symmetric matrix (" + base::indexed("inertia_B", c, r) + " = " + base::format_number(I(c, r)) + ")");
        }
      }
    }
    const Eigen::SelfAdjointEigenSolver<Mat3> eig(I, Eigen::EigenvaluesOnly);
    if (!(eig.eigenvalues()[0] > 0.0)) {
      fail("inertia_B", "a matrix with smallest eigenvalue " + base::format_number(eig.eigenvalues()[0]),
           "symmetric positive definite matrices");
    }
  }
  check_vec<3>("kp_stance", kp_stance, kNonNegative);
  check_vec<3>("kd_stance", kd_stance, kNonNegative);
  check("k_swing", k_swing, kPositive);
  check("d_swing", d_swing, kNonNegative);
  if (!base::is_named(base::names(kSwingGainsNames), swing_gains)) {
    fail("swing_gains", base::format_number(static_cast<int>(swing_gains)),
         base::names_list(base::names(kSwingGainsNames)));
  }
  check("swing_bandwidth_rad_s", swing_bandwidth_rad_s, Range::open_closed(0.0, 200.0));
  check("swing_damping_ratio", swing_damping_ratio, Range::closed(0.1, 5.0));
  check("torque_slew_limit_Nm_per_s", torque_slew_limit_Nm_per_s, kPositiveOrInf);
  check("stance_entry_blend_s", stance_entry_blend_s, Range::closed(0.0, 100.0));
  check("torque_limit_row_fraction", torque_limit_row_fraction, Range::open_closed(0.0, 1.0));
  check_int("max_fallback_ticks", max_fallback_ticks, 1, 1000000);
  check("wrench_residual_threshold", wrench_residual_threshold, kPositive);
  check_int("wrench_residual_ticks", wrench_residual_ticks, 1, 1000000);
  check("control_rate_hz", control_rate_hz, Range::closed(1.0, 1e5));
  check("wbc_rate_hz", wbc_rate_hz, Range::closed(1.0, control_rate_hz));
}

}  // namespace steepwalk::control
