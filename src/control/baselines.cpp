// The paper's baseline controllers (baselines.hpp).
#include <steepwalk/control/baselines.hpp>

#include <Eigen/SVD>

#include <algorithm>
#include <cmath>

namespace steepwalk::control {

const char* variant_name(ControllerVariant v) noexcept { return base::name_of(base::names(kVariantNames), v); }

bool parse_variant(std::string_view name, ControllerVariant& v) noexcept {
  const ControllerVariant* found = base::value_of(base::names(kVariantNames), name);
  if (found == nullptr) return false;
  v = *found;
  return true;
}

JointVector floating_base_gravity_compensation(const model::HyqModel& model, const JointVector& q, const Mat3& R_WB,
                                               const std::array<bool, kNumLegs>& stance,
                                               const std::array<Vec3, kNumLegs>& normal_W) noexcept {
  using Mat12x18 = Eigen::Matrix<double, 12, model::kNumDofs>;
  using Mat18 = Eigen::Matrix<double, model::kNumDofs, model::kNumDofs>;
  using Mat18x12 = Eigen::Matrix<double, model::kNumDofs, kNumJoints>;
  const model::GeneralizedVector g = model.generalized_gravity(q, R_WB);
  // J_c: the stance feet's 3×18 Jacobians stacked; swing rows stay zero (they do not change J_c^# J_c).
  Mat12x18 Jc = Mat12x18::Zero();
  int rows = 0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const std::size_t u = static_cast<std::size_t>(leg);
    if (!stance[u]) continue;
    Jc.block<3, model::kNumDofs>(3 * leg, 0) =
        model.contact_jacobian(static_cast<model::Leg>(leg), q, R_WB, normal_W[u]);
    rows += 3;
  }
  if (rows == 0) return g.tail<kNumJoints>();
  // N_c = I − J_c^# J_c = I − V_r V_rᵀ, V_r the right singular vectors of J_c with non-zero singular values.
  const Eigen::JacobiSVD<Mat12x18> svd_j(Jc, Eigen::ComputeFullV);
  const double tol_j = 1e-9 * std::max(1.0, svd_j.singularValues()(0));
  Mat18 Nc = Mat18::Identity();
  for (int k = 0; k < 12; ++k) {
    if (svd_j.singularValues()(k) > tol_j) Nc.noalias() -= svd_j.matrixV().col(k) * svd_j.matrixV().col(k).transpose();
  }
  // (N_c Sᵀ)^# N_c g: the minimum-norm least-squares solution of N_c Sᵀ τ = N_c g. S = [0 I] picks the joints.
  const Mat18x12 NcSt = Nc.rightCols<kNumJoints>();
  Eigen::JacobiSVD<Mat18x12> svd(NcSt, Eigen::ComputeFullU | Eigen::ComputeFullV);
  svd.setThreshold(1e-9);
  const model::GeneralizedVector rhs = Nc * g;
  return svd.solve(rhs);
}

void apply_baseline(ControllerVariant variant, const BaselineGains& gains, const model::HyqModel& model,
                    const ControlInput& in, ControlOutput& out) noexcept {
  if (variant == ControllerVariant::kWbc || variant == ControllerVariant::kFlatNormals) return;
  if (out.status == TickStatus::kInvalidInput) return;
  const bool high = variant == ControllerVariant::kHighGainPd;
  const double kp = high ? gains.kp_high : gains.kp_low;
  const double kd = high ? gains.kd_high : gains.kd_low;
  out.tau_pd = kp * (out.q_ref - in.q) + kd * (out.qd_ref - in.qd);
  if (high) {
    out.tau_ff.setZero();
  } else {
    out.tau_ff = floating_base_gravity_compensation(model, in.q, in.R_WB, in.stance, in.normal_W);
  }
  bool any = false;
  for (int j = 0; j < kNumJoints; ++j) {
    const double t = out.tau_ff[j] + out.tau_pd[j];
    const double lim = out.tau_max[j];
    const bool sat = std::abs(t) > lim;
    out.saturated[static_cast<std::size_t>(j)] = sat;
    any = any || sat;
    out.tau[j] = std::clamp(t, -lim, lim);
  }
  if (any) {
    out.faults |= kFaultTorqueSaturation;
  } else {
    out.faults &= ~static_cast<std::uint32_t>(kFaultTorqueSaturation);
  }
}

}  // namespace steepwalk::control
