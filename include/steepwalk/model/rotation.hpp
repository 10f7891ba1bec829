// steepwalk::model rotation helpers shared by the estimator and the controller (SW-MODEL-030).
#pragma once

#include <Eigen/Core>

namespace steepwalk::model {

/// Rotation vector (axis·angle, angle ∈ [0, π]) of a rotation matrix: the log map, the e(·) of the paper's eq. 4.
/// Below 90° from the skew part and the trace (θ = atan2(sin θ, cos θ), a series of θ / sin θ below 0.05 rad with
/// no trigonometric call); beyond, through the quaternion (well conditioned up to π). Within 1e-12 rad of
/// Eigen::AngleAxisd at every angle. noexcept, allocation-free.
[[nodiscard]] Eigen::Vector3d rotation_vector(const Eigen::Matrix3d& R) noexcept;

}  // namespace steepwalk::model
