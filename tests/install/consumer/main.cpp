// Solves  min ½(x0² + x1²) − x0 − x1  s.t.  x0 + x1 ≤ 1,  0 ≤ x ≤ 1  with the installed steepwalk::qp; the
// optimum is x = (½, ½) (the unconstrained minimiser (1, 1) violates the row, which is active at the answer).
#include <steepwalk/qp/solver.hpp>

#include <cmath>
#include <cstdio>

int main() {
  Eigen::MatrixXd H = Eigen::MatrixXd::Identity(2, 2);
  Eigen::VectorXd g = -Eigen::VectorXd::Ones(2);
  Eigen::MatrixXd C = Eigen::MatrixXd::Ones(1, 2);
  Eigen::VectorXd lo = Eigen::VectorXd::Constant(1, -INFINITY);
  Eigen::VectorXd hi = Eigen::VectorXd::Ones(1);
  Eigen::VectorXd xlo = Eigen::VectorXd::Zero(2);
  Eigen::VectorXd xhi = Eigen::VectorXd::Ones(2);
  steepwalk::qp::DenseSolver solver(2, 1);
  const steepwalk::qp::Result& r = solver.solve(steepwalk::qp::ProblemView{H, g, C, lo, hi, xlo, xhi});
  const double err = (solver.x() - Eigen::VectorXd::Constant(2, 0.5)).lpNorm<Eigen::Infinity>();
  std::printf("status %s, x = (%.17g, %.17g), kkt %.3e\n", steepwalk::qp::status_name(r.status), solver.x()(0),
              solver.x()(1), r.kkt.max());
  return r.status == steepwalk::qp::Status::kSolved && err <= 1e-12 ? 0 : 1;
}
