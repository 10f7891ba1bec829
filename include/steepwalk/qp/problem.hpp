// steepwalk::qp — dense convex quadratic programs.
//
// This module owns the QP data types, the solver (solver.hpp), the optimality certificate (certificate.hpp)
// and the `.qp` text format (qp_file.hpp, ../shared/qp/FORMAT.md). It depends on Eigen alone and knows nothing
// about robots: the controller builds its ground-reaction-force problems (paper eq. 6-8) on top of it.
#pragma once

#include <Eigen/Core>

#include <optional>
#include <string>

namespace steepwalk::qp {

/// Non-owning view of one problem:
///
///     minimise  ½ xᵀ H x + gᵀ x     subject to  lo ≤ C x ≤ hi,   xlo ≤ x ≤ xhi
///
/// n variables, m general rows. lo_i == hi_i makes row i an equality. A bound whose magnitude is at least
/// Settings::infinity (±inf included) is absent. H must be symmetric positive semidefinite (the solver checks).
/// Bind the references to column-major Eigen objects (MatrixXd, fixed or max-size matrices, Maps, blocks with unit
/// inner stride): anything else makes Eigen copy into a temporary, which allocates.
struct ProblemView {
  Eigen::Ref<const Eigen::MatrixXd> H;    ///< n×n
  Eigen::Ref<const Eigen::VectorXd> g;    ///< n
  Eigen::Ref<const Eigen::MatrixXd> C;    ///< m×n (m may be 0)
  Eigen::Ref<const Eigen::VectorXd> lo;   ///< m
  Eigen::Ref<const Eigen::VectorXd> hi;   ///< m
  Eigen::Ref<const Eigen::VectorXd> xlo;  ///< n
  Eigen::Ref<const Eigen::VectorXd> xhi;  ///< n

  [[nodiscard]] Eigen::Index n() const noexcept { return g.size(); }
  [[nodiscard]] Eigen::Index m() const noexcept { return C.rows(); }
};

/// An owning problem, as read from a `.qp` file (FORMAT.md). Only the checking step of the tools reads
/// fstar/xstar; the solver never sees them.
struct Problem {
  std::string name;
  Eigen::MatrixXd H;
  Eigen::VectorXd g;
  Eigen::MatrixXd C;
  Eigen::VectorXd lo, hi;
  Eigen::VectorXd xlo, xhi;
  double c0 = 0.0;
  std::optional<double> fstar;
  std::optional<Eigen::VectorXd> xstar;
  int seq = -1;   ///< sequence number of consecutive control ticks, -1 when absent
  int step = -1;  ///< tick within the sequence, -1 when absent

  [[nodiscard]] Eigen::Index n() const noexcept { return g.size(); }
  [[nodiscard]] Eigen::Index m() const noexcept { return C.rows(); }
  [[nodiscard]] ProblemView view() const { return ProblemView{H, g, C, lo, hi, xlo, xhi}; }
  /// ½ xᵀHx + gᵀx + c0, the objective as the file states it.
  [[nodiscard]] double objective(const Eigen::VectorXd& x) const { return 0.5 * x.dot(H * x) + g.dot(x) + c0; }
};

}  // namespace steepwalk::qp
