// Random-problem helpers shared by the QP property tests: a seeded generator (a failure replays from the seed
// RapidCheck prints) and the strictly convex Hessian they all start from.
#pragma once

#include <Eigen/Dense>

#include <cstdint>
#include <random>

namespace steepwalk::qp::testing {

struct Gen {
  std::mt19937_64 rng;
  explicit Gen(std::uint64_t seed) : rng(seed) {}
  double normal() { return std::normal_distribution<double>(0.0, 1.0)(rng); }
  double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); }
  int integer(int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng); }
};

/// H = MᵀM/n + shift·I with M n×n standard normal (drawn column by column), symmetrised exactly.
inline Eigen::MatrixXd random_spd(Gen& r, int n, double shift) {
  Eigen::MatrixXd M(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) M(i, j) = r.normal();
  Eigen::MatrixXd H = M.transpose() * M / n + shift * Eigen::MatrixXd::Identity(n, n);
  return 0.5 * (H + H.transpose());
}

}  // namespace steepwalk::qp::testing
