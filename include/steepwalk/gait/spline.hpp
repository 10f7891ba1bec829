// steepwalk::gait splines — the 5th-order (minimum-jerk) polynomials of the static walk (paper Sec. 3.1, 3.2).
//
// A Quintic joins two boundary states (position, velocity, acceleration) over a duration T; with zero boundary
// velocity and acceleration it is the minimum-jerk trajectory p0 + (p1 − p0)·s(t/T), s(τ) = 10τ³ − 15τ⁴ + 6τ⁵.
// Header-only, noexcept, allocation-free. Outside [0, T] the evaluation holds the end state (clamped time).
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cstddef>

namespace steepwalk::gait {

/// Minimum-jerk blend s(τ) = 10τ³ − 15τ⁴ + 6τ⁵ of τ clamped to [0, 1] (s(0) = 0, s(1) = 1, s' = s'' = 0 at both ends).
[[nodiscard]] inline double min_jerk(double tau) noexcept {
  const double t = std::clamp(tau, 0.0, 1.0);
  return t * t * t * (10.0 + t * (-15.0 + 6.0 * t));
}
/// ds/dτ of min_jerk (0 outside [0, 1]).
[[nodiscard]] inline double min_jerk_rate(double tau) noexcept {
  if (tau <= 0.0 || tau >= 1.0) return 0.0;
  return 30.0 * tau * tau * (1.0 - tau) * (1.0 - tau);
}

/// Quintic polynomial in each coordinate of an N-vector, p(t) = Σ_k a_k t^k, t ∈ [0, T].
template <int N>
class Quintic {
 public:
  using Vec = Eigen::Matrix<double, N, 1>;

  /// Constant at zero.
  Quintic() noexcept { set_constant(Vec::Zero()); }

  /// Boundary states (N each) at t = 0 and t = duration. duration ≤ 0 (or not finite) gives the constant p1.
  void set(const Vec& p0, const Vec& v0, const Vec& a0, const Vec& p1, const Vec& v1, const Vec& a1,
           double duration) noexcept {
    if (!(duration > 0.0) || !(duration < 1e12)) {
      set_constant(p1);
      return;
    }
    T_ = duration;
    const double T = duration;
    const double T2 = T * T;
    const double T3 = T2 * T;
    const Vec d = p1 - (p0 + v0 * T + 0.5 * a0 * T2);  // what the cubic-and-higher terms must add
    const Vec dv = v1 - (v0 + a0 * T);
    const Vec da = a1 - a0;
    // Solve [T³ T⁴ T⁵; 3T² 4T³ 5T⁴; 6T 12T² 20T³] [a3 a4 a5]ᵀ = [d dv da]ᵀ in closed form.
    c_[0] = p0;
    c_[1] = v0;
    c_[2] = 0.5 * a0;
    c_[3] = (10.0 * d - 4.0 * dv * T + 0.5 * da * T2) / T3;
    c_[4] = (-15.0 * d + 7.0 * dv * T - da * T2) / (T3 * T);
    c_[5] = (6.0 * d - 3.0 * dv * T + 0.5 * da * T2) / (T3 * T2);
  }
  /// Minimum-jerk move from p0 to p1 (rest to rest).
  void set_rest_to_rest(const Vec& p0, const Vec& p1, double duration) noexcept {
    set(p0, Vec::Zero(), Vec::Zero(), p1, Vec::Zero(), Vec::Zero(), duration);
  }
  void set_constant(const Vec& p) noexcept {
    T_ = 0.0;
    c_[0] = p;
    for (int k = 1; k < 6; ++k) c_[static_cast<std::size_t>(k)].setZero();
  }

  [[nodiscard]] double duration() const noexcept { return T_; }
  /// Position, velocity and acceleration at time t (clamped to [0, T]; beyond T velocity and acceleration are
  /// those of the end state, which for a rest end state are zero).
  void evaluate(double t, Vec& p, Vec& v, Vec& a) const noexcept {
    const double s = std::clamp(t, 0.0, T_);
    p = c_[5];
    v = 5.0 * c_[5];
    a = 20.0 * c_[5];
    for (int k = 4; k >= 0; --k) p = p * s + c_[static_cast<std::size_t>(k)];
    for (int k = 4; k >= 1; --k) v = v * s + static_cast<double>(k) * c_[static_cast<std::size_t>(k)];
    for (int k = 4; k >= 2; --k) a = a * s + static_cast<double>(k * (k - 1)) * c_[static_cast<std::size_t>(k)];
  }
  [[nodiscard]] Vec position(double t) const noexcept {
    Vec p, v, a;
    evaluate(t, p, v, a);
    return p;
  }

 private:
  std::array<Vec, 6> c_{};
  double T_ = 0.0;
};

}  // namespace steepwalk::gait
