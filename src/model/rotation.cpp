// The log map of a rotation (rotation.hpp; SW-MODEL-030).
#include <steepwalk/model/rotation.hpp>

#include <Eigen/Geometry>

#include <cmath>

namespace steepwalk::model {

Eigen::Vector3d rotation_vector(const Eigen::Matrix3d& R) noexcept {
  // (R − Rᵀ)/2 = sin θ [u]×, (tr R − 1)/2 = cos θ.
  const Eigen::Vector3d v(0.5 * (R(2, 1) - R(1, 2)), 0.5 * (R(0, 2) - R(2, 0)), 0.5 * (R(1, 0) - R(0, 1)));
  const double c = 0.5 * (R.trace() - 1.0);
  if (c > 0.0) {
    const double s2 = v.squaredNorm();
    if (s2 < 0.05 * 0.05) {
      // θ / sin θ = asin(s)/s = 1 + s²/6 + 3s⁴/40 + 5s⁶/112 + 35s⁸/1152 + …; the next term is < 3e-15 here.
      const double k = 1.0 + s2 * (1.0 / 6.0 + s2 * (3.0 / 40.0 + s2 * (5.0 / 112.0 + s2 * (35.0 / 1152.0))));
      return k * v;
    }
    const double s = std::sqrt(s2);
    return (std::atan2(s, c) / s) * v;
  }
  // θ ≥ 90°: the skew part loses precision towards π; the quaternion does not.
  Eigen::Quaterniond q(R);
  q.normalize();
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();  // angle in [0, π]
  const double s = q.vec().norm();
  if (s < 1e-300) return Eigen::Vector3d::Zero();
  return (2.0 * std::atan2(s, q.w()) / s) * q.vec();
}

}  // namespace steepwalk::model
