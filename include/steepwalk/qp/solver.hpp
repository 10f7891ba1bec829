// The dense convex QP solver that the whole-body controller calls every tick.
//
// Real-time contract: every buffer is sized at construction (for max_n variables and max_m rows, or at compile
// time for the fixed-size instantiations); solve() allocates nothing, never throws, and always returns a status
// with a message and an independently computed certificate (certificate.hpp).
#pragma once

#include <steepwalk/qp/certificate.hpp>
#include <steepwalk/qp/problem.hpp>

#include <array>
#include <cstdint>
#include <memory>
#include <span>

namespace steepwalk::qp {

/// Outcome of a solve. Only kSolved is success: no caller can take kSolvedInaccurate for it by accident.
enum class Status : std::int8_t {
  kSolved = 0,            ///< certified: every scaled KKT residual ≤ Settings::kkt_tolerance
  kSolvedInaccurate = 1,  ///< an answer, but its certificate exceeds the tolerance
  kPrimalInfeasible = 2,  ///< no feasible point; y()/z() hold a Farkas certificate (check_farkas)
  kUnbounded = 3,         ///< objective unbounded below; direction() holds the ray (check_unbounded_ray)
  kNonConvex = 4,      ///< H has an eigenvalue below −nonconvex_tolerance·‖H‖; Result::min_eigenvalue holds it
  kMaxIterations = 5,  ///< iteration limit reached; x() is the last iterate, not an answer
  kInvalidInput = 6,   ///< NaN/Inf, lo > hi, wrong sizes, n = 0, absurd magnitudes, asymmetric H
};

/// "solved", "solved-inaccurate", "primal-infeasible", "unbounded", "non-convex", "max-iterations",
/// "invalid-input"; "unknown" for any other value.
[[nodiscard]] const char* status_name(Status s) noexcept;

/// Which bound of a constraint is active. Constraint index k < m is row k of C; k ≥ m is the bound on x[k − m].
enum class Side : std::int8_t { kLower = -1, kEquality = 0, kUpper = 1 };
struct ActiveConstraint {
  std::int32_t index = 0;
  Side side = Side::kLower;
  friend bool operator==(const ActiveConstraint&, const ActiveConstraint&) = default;
};

struct Settings {
  double kkt_tolerance = 1e-9;        ///< solved ⇔ KktResiduals::max() ≤ this
  double infinity = 1e20;             ///< bounds with |b| ≥ infinity are absent
  double max_magnitude = 1e100;       ///< |entry| of H, g, C or of a finite bound above this → invalid-input
  double nonconvex_tolerance = 1e-9;  ///< relative to ‖H‖ (see Status::kNonConvex)
  double symmetry_tolerance = 1e-9;   ///< |H_ij − H_ji| ≤ tol · (1 + ‖H‖max), else invalid-input
  int max_iterations = 0;             ///< active-set iterations per solve; 0 = automatic (documented in solver.cpp)
  int max_outer_iterations = 200;     ///< proximal-point outer iterations for semidefinite H
  /// Fixed instantiations only: try the fixed-size fast path (src/qp/fastpath.hpp) when n == MaxN and m == MaxM.
  /// It returns the same optimum and certificate as the general path, or hands the problem to it. false: always
  /// the general path (for comparisons).
  bool use_fast_path = true;
};

/// Everything a caller needs to judge one solve. Always fully written by solve().
struct Result {
  Status status = Status::kInvalidInput;
  double objective = 0.0;           ///< ½ xᵀHx + gᵀx (no constant term)
  KktResiduals kkt;                 ///< computed by kkt_residuals() from (problem, x, y, z) after the solve
  int iterations = 0;               ///< active-set iterations (additions + deletions), all outer iterations included
  int outer_iterations = 0;         ///< proximal-point iterations; 0 on the strictly convex path
  int active_count = 0;             ///< size of the final active set
  bool warm_started = false;        ///< the solve started from a previous active set
  double min_eigenvalue = 0.0;      ///< for kNonConvex: the offending eigenvalue of H; otherwise 0
  std::array<char, 256> message{};  ///< NUL-terminated, human-readable, names offending values
  bool fast_path = false;           ///< the answer came from the fixed-size fast path (Settings::use_fast_path)
};

/// Dense dual active-set solver (the algorithm: src/qp/workspace.hpp and the files it lists). MaxN/MaxM =
/// Eigen::Dynamic gives a solver whose workspace is allocated once, at construction, for max_n × max_m; fixed MaxN/MaxM
/// make every buffer fixed-capacity (the workspace is one object, allocated at construction). Explicitly instantiated
/// for <Dynamic, Dynamic>, <12, 20> and <9, 15>.
template <int MaxN = Eigen::Dynamic, int MaxM = Eigen::Dynamic>
class Solver {
 public:
  using Vector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, MaxN, 1>;
  using RowVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, MaxM, 1>;

  /// Throws std::invalid_argument naming the offending value when sizes or settings are out of range
  /// (configuration time only). For fixed MaxN/MaxM, max_n/max_m must not exceed them.
  explicit Solver(int max_n = (MaxN == Eigen::Dynamic ? 0 : MaxN), int max_m = (MaxM == Eigen::Dynamic ? 0 : MaxM),
                  const Settings& settings = {});
  ~Solver();
  Solver(Solver&&) noexcept;
  Solver& operator=(Solver&&) noexcept;
  Solver(const Solver&) = delete;
  Solver& operator=(const Solver&) = delete;

  /// Solve p. With warm_start, start from the active set of the previous solve (or the one given to
  /// set_active_set()); the answer equals a cold start's. Allocation-free, never throws.
  const Result& solve(const ProblemView& p, bool warm_start = false) noexcept;

  [[nodiscard]] const Result& result() const noexcept;
  [[nodiscard]] const Vector& x() const noexcept;          ///< primal answer (n)
  [[nodiscard]] const RowVector& y() const noexcept;       ///< row multipliers (m), sign convention of certificate.hpp
  [[nodiscard]] const Vector& z() const noexcept;          ///< bound multipliers (n)
  [[nodiscard]] const Vector& direction() const noexcept;  ///< unbounded ray when status is kUnbounded
  [[nodiscard]] std::span<const ActiveConstraint> active_set() const noexcept;

  /// Seed the next warm start. Entries out of range for the next problem are ignored by it.
  void set_active_set(std::span<const ActiveConstraint> active) noexcept;
  /// Forget the warm-start active set.
  void reset() noexcept;

  [[nodiscard]] int max_n() const noexcept;
  [[nodiscard]] int max_m() const noexcept;
  [[nodiscard]] const Settings& settings() const noexcept;

  struct Workspace;  // defined in src/qp; sized at construction

 private:
  std::unique_ptr<Workspace> ws_;
};

using DenseSolver = Solver<>;
/// The fixed sizes this library instantiates (with a fixed-size fast path each): n = 3k variables with m = 5k rows,
/// for k = 4 and 3 (e.g. k three-dimensional unknowns with five rows each).
using FixedSolver12x20 = Solver<12, 20>;
using FixedSolver9x15 = Solver<9, 15>;

extern template class Solver<Eigen::Dynamic, Eigen::Dynamic>;
extern template class Solver<12, 20>;
extern template class Solver<9, 15>;

}  // namespace steepwalk::qp
