// Internal: Solver<MaxN, MaxM>::Workspace, the state of the general dense dual active-set solver (solver.hpp).
// Not a public header.
//
// Problem: minimise ½xᵀHx + gᵀx  s.t.  lo ≤ Cx ≤ hi,  xlo ≤ x ≤ xhi  (SW-QP-001; the GRF problems of paper eq. 6-8).
//
// Constraints. Constraint k < m is row k of C, k ≥ m the bound on x[k − m]; neither is ever formed as a dense
// row (a bound's normal is ±e_j, used by index). A two-sided row is one constraint: when it enters the active set
// its orientation σ is chosen by the violated side, so its oriented normal and right-hand side are
//     σ = +1 (lower side):  a = C_k,  b = lo_k        σ = −1 (upper side):  a = −C_k,  b = −hi_k
// and the active constraint reads aᵀx ≥ b with multiplier u ≥ 0 (equalities: σ = +1, u of any sign). In the sign
// convention of certificate.hpp this is y_k = −σ u (z likewise), so y_k > 0 at an upper bound.
//
// Real time: all buffers are sized in the constructor; the fixed instantiations use Eigen max-size types and the
// dynamic one fixed-capacity dynamic matrices used through blocks. The output vectors of the dynamic solver come
// from a pool holding one vector per possible size (memory O(max_n² + max_m²)), because resizing a VectorXd
// allocates.
//
// This file owns the workspace: every buffer, the per-solve state, the output-vector pools, snapshots of the iterate
// and the bookkeeping of the active set (inline below). It must not hold algorithm steps; the members declared below
// are defined, one responsibility per file, in
//   workspace.cpp    construction and the publishing of answers,
//   active_set.hpp   the dual active-set core for strictly convex H (and the factorisation of H or H + ρI),
//   proximal.hpp     the proximal-point outer loop for semidefinite H,
//   validation.hpp   input validation, the row scaling and the cleaning of published vectors,
//   solver.cpp       solve(): the fast path and the choice of method; the Solver<> members.
// The library compiles them as two translation units: solver.cpp, which instantiates Solver<> and with it the
// members defined inline here, and workspace.cpp, which includes the three .hpp files above and instantiates the
// members solver.cpp calls.
#pragma once

#include <steepwalk/qp/certificate.hpp>
#include <steepwalk/qp/problem.hpp>
#include <steepwalk/qp/solver.hpp>

#include "fastpath.hpp"

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <vector>

namespace steepwalk::qp {
namespace detail {

// An output vector whose size follows the problem. Fixed-capacity types resize in place; dynamic ones come from a
// pool of one vector per size, since resizing a VectorXd reallocates.
template <class V, bool kPooled>
class OutputVector {
 public:
  void init(Eigen::Index capacity) {
    if constexpr (kPooled) {
      pool_.resize(static_cast<std::size_t>(capacity) + 1);
      for (Eigen::Index k = 0; k <= capacity; ++k) pool_[static_cast<std::size_t>(k)].setZero(k);
      cur_ = &pool_[0];
    } else {
      pool_.resize(1);
      pool_[0].resize(0);
      cur_ = &pool_[0];
    }
  }
  V& sized(Eigen::Index k) noexcept {
    if constexpr (kPooled) {
      cur_ = &pool_[static_cast<std::size_t>(k)];
    } else {
      pool_[0].resize(k);
    }
    return *cur_;
  }
  [[nodiscard]] const V& get() const noexcept { return *cur_; }
  // Pointers into pool_ stay valid when the OutputVector moves (std::vector moves its buffer).
 private:
  std::vector<V> pool_;
  V* cur_ = nullptr;
};

// printf-style formatting into a Result message (vsnprintf: always NUL-terminated, truncated to fit).
void write_message(std::array<char, 256>& buf, const char* fmt, ...) noexcept __attribute__((format(printf, 2, 3)));

}  // namespace detail

template <int MaxN, int MaxM>
struct Solver<MaxN, MaxM>::Workspace {
  using Index = Eigen::Index;
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  static constexpr bool kDynamic = (MaxN == Eigen::Dynamic || MaxM == Eigen::Dynamic);
  static constexpr int kMaxK = kDynamic ? Eigen::Dynamic : MaxN + MaxM;
  static constexpr int kMaxKkt = MaxN == Eigen::Dynamic ? Eigen::Dynamic : 2 * MaxN;
  using Mat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, MaxN, MaxN>;
  using VecN = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, MaxN, 1>;
  using VecM = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, MaxM, 1>;
  using IntN = Eigen::Matrix<int, Eigen::Dynamic, 1, 0, MaxN, 1>;
  using IntK = Eigen::Matrix<int, Eigen::Dynamic, 1, 0, kMaxK, 1>;
  using MatKkt = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxKkt, kMaxKkt>;
  using VecKkt = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxKkt, 1>;
  using IntKkt = Eigen::Matrix<int, Eigen::Dynamic, 1, 0, kMaxKkt, 1>;

  enum class CoreStatus { kOptimal, kInfeasible, kMaxIterations };

  Settings settings;
  int max_n = 0;
  int max_m = 0;
  Result result;
  detail::OutputVector<Vector, kDynamic> x_out, z_out, dir_out;
  detail::OutputVector<RowVector, kDynamic> y_out;
  std::vector<ActiveConstraint> active_out;  // capacity max_n
  int active_out_count = 0;
  std::vector<ActiveConstraint> warm;  // capacity max_n + max_m
  int warm_count = 0;
  bool have_warm = false;

  // Per-solve state (blocks of the capacity-sized buffers).
  const ProblemView* p = nullptr;
  Index n = 0, m = 0;
  int q = 0;          // active set size
  int set_aside = 0;  // constraints marked pos = −3 (dependent and satisfied to round-off at a degenerate vertex)
  int iterations = 0, iteration_limit = 0;
  Mat L, J, R, A;
  VecN x, xk, zstep, d, r, u, w1, wg, ctmp, hx, geff, nvec, zmul, dxs, dus;
  VecM cx, inv_norm, ymul;
  IntN act_k, act_eq;
  VecN act_sigma;
  // A copy of the iterate and its active set: (x, u) and the working-set arrays, q entries each.
  struct Snapshot {
    VecN x, u, act_sigma;
    IntN act_k, act_eq;
    int q = 0;
    void init(Index nn) {
      for (VecN* v : {&x, &u, &act_sigma}) v->setZero(nn);
      for (IntN* v : {&act_k, &act_eq}) v->setZero(nn);
    }
  };
  Snapshot best_snap;  // the best certified candidate (refinement, semidefinite outer iterations)
  Snapshot alt_snap;   // the warm answer while the cold retry runs (solve_strict)
  IntK pos;
  MatKkt K;
  VecKkt kb, ksol;
  IntKkt pcol;  // column permutation of the complete-pivoting LU
  // The fixed-size fast path (fastpath.hpp); unused (and 1×1) in the dynamic instantiation.
  using Fast = detail::FastPath<(kDynamic ? 1 : MaxN), (kDynamic ? 1 : MaxM)>;
  Fast fast;
  detail::FastAnswer<(kDynamic ? 1 : MaxN), (kDynamic ? 1 : MaxM)> fast_answer{};
  double d_norm2 = 0.0, d2_norm2 = 0.0;
  bool dependent = false;

  Workspace(int max_n_in, int max_m_in, const Settings& s);

  // ---- constraint data ------------------------------------------------------------------------------------
  [[nodiscard]] bool present(double b) const noexcept { return std::abs(b) < settings.infinity; }
  [[nodiscard]] double lo_of(Index k) const noexcept { return k < m ? p->lo(k) : p->xlo(k - m); }
  [[nodiscard]] double hi_of(Index k) const noexcept { return k < m ? p->hi(k) : p->xhi(k - m); }
  [[nodiscard]] bool is_equality(Index k) const noexcept {
    const double lo = lo_of(k);
    return present(lo) && lo == hi_of(k);
  }
  [[nodiscard]] double rhs(Index k, double sigma) const noexcept { return sigma > 0 ? lo_of(k) : -hi_of(k); }
  // aᵀv for the oriented normal of constraint k.
  [[nodiscard]] double normal_dot(Index k, double sigma, const VecN& v) const noexcept {
    if (k >= m) return sigma * v(k - m);
    double s = 0.0;
    for (Index j = 0; j < n; ++j) s += p->C(k, j) * v(j);
    return sigma * s;
  }

  // ---- bookkeeping ----------------------------------------------------------------------------------------
  // Multipliers u of the active set in the convention of certificate.hpp: y_k = −σu.
  void map_multipliers(const VecN& uu, VecM& yy, VecN& zz) const noexcept {
    yy.head(m).setZero();
    zz.head(n).setZero();
    for (int i = 0; i < q; ++i) {
      const Index k = act_k(i);
      const double v = -act_sigma(i) * uu(i);
      if (k < m) {
        yy(k) = v;
      } else {
        zz(k - m) = v;
      }
    }
  }
  KktResiduals certify(const VecN& xx, const VecM& yy, const VecN& zz) const noexcept {
    return kkt_residuals(*p, xx.head(n), yy.head(m), zz.head(n), settings.infinity);
  }
  // Snapshots (Snapshot): copy the iterate and the active set out, and back.
  void save(Snapshot& to) const noexcept {
    to.x.head(n) = x.head(n);
    to.u.head(q) = u.head(q);
    to.q = q;
    to.act_k.head(q) = act_k.head(q);
    to.act_sigma.head(q) = act_sigma.head(q);
    to.act_eq.head(q) = act_eq.head(q);
  }
  void restore(const Snapshot& from) noexcept {
    x.head(n) = from.x.head(n);
    q = from.q;
    u.head(q) = from.u.head(q);
    act_k.head(q) = from.act_k.head(q);
    act_sigma.head(q) = from.act_sigma.head(q);
    act_eq.head(q) = from.act_eq.head(q);
  }
  void store_active_set() noexcept {
    active_out_count = q;
    for (int i = 0; i < q; ++i) {
      ActiveConstraint& ac = active_out[static_cast<std::size_t>(i)];
      ac.index = act_k(i);
      ac.side = act_eq(i) ? Side::kEquality : (act_sigma(i) > 0 ? Side::kLower : Side::kUpper);
    }
    for (int i = 0; i < q; ++i) warm[static_cast<std::size_t>(i)] = active_out[static_cast<std::size_t>(i)];
    warm_count = q;
    have_warm = true;
  }

  // ---- publishing (workspace.cpp) ---------------------------------------------------------------------------
  [[nodiscard]] double objective_at(const VecN& v) const noexcept;
  void publish(const VecN& xx, const VecM& yy, const VecN& zz, const KktResiduals* known = nullptr) noexcept;
  void publish_zero(Index nn, Index mm) noexcept;
  void finish_infeasible() noexcept;
  void finish_max_iterations() noexcept;
  void finish_solved(const KktResiduals* known = nullptr) noexcept;

  // ---- the dual active-set core (active_set.hpp) -------------------------------------------------------------
  void compute_d(Index k, double sigma) noexcept;
  void compute_r() noexcept;
  void compute_z() noexcept;
  void add_active(Index k, double sigma, bool eq) noexcept;
  void release_set_aside() noexcept;
  [[nodiscard]] bool farkas_valid() const noexcept;
  void drop_active(int l) noexcept;
  void face_solve(const VecN& gv, const VecN& bv, VecN& out_x, VecN& out_u) noexcept;
  void active_rhs(VecN& bv) const noexcept;
  [[nodiscard]] bool implied_satisfied(double b) const noexcept;
  void fold_pending(double u_plus) noexcept;
  void build_farkas(Index k, double sigma, double scale) noexcept;
  void compute_cx(const VecN& v) noexcept;
  Index most_violated(double& sigma_out) noexcept;
  void init_j() noexcept;
  bool cholesky(double shift) noexcept;
  CoreStatus stop_in_setup() noexcept;
  CoreStatus core(const ActiveConstraint* warm_src, int warm_n) noexcept;
  void clear_active_set() noexcept;
  std::optional<CoreStatus> add_equalities() noexcept;
  [[nodiscard]] double equality_mismatch(Index k) const noexcept;
  std::optional<CoreStatus> add_warm_start(const ActiveConstraint* warm_src, int warm_n) noexcept;
  std::optional<CoreStatus> make_dual_feasible() noexcept;
  [[nodiscard]] int most_negative_multiplier() const noexcept;
  CoreStatus dual_iterations() noexcept;
  std::optional<CoreStatus> enter(Index k, double sigma) noexcept;
  [[nodiscard]] double partial_step(int& l) const noexcept;
  double full_step(Index k, double sigma, double b) noexcept;
  void set_aside_pending(Index k, double u_plus) noexcept;
  void refine() noexcept;
  void solve_strict(const ActiveConstraint* warm_src, int warm_n) noexcept;
  KktResiduals refined_certificate() noexcept;

  // ---- the proximal-point outer loop for semidefinite H (proximal.hpp) ---------------------------------------
  void eigen_extremes(double& min_eig, double& norm2) noexcept;
  // The best candidate of the outer iterations so far: its certificate with the true H (the candidate is best_snap).
  struct ProxBest {
    double kkt = kInf;
    bool have = false;
  };
  void solve_semidefinite(const ActiveConstraint* warm_src, int warm_n) noexcept;
  void finish_non_convex(double min_eig, double norm_h) noexcept;
  void proximal_point(double rho, const ActiveConstraint* warm_src, int warm_n) noexcept;
  bool finish_if_ray() noexcept;
  void judge_outer_iterate(int outer, int& prev_q, ProxBest& best) noexcept;
  void keep_if_better(double kkt, ProxBest& best) noexcept;
  [[nodiscard]] bool same_active_as_warm() const noexcept;
  void polish() noexcept;
  void polish_system(Index nk) noexcept;
  void back_substitute(Index nk, Index rank) noexcept;

  // ---- input validation, row scaling, cleaning of outputs (validation.hpp) ---------------------------------
  bool validate(const ProblemView& pv) noexcept;
  bool valid_sizes(const ProblemView& pv) noexcept;
  bool valid_entries(const ProblemView& pv, double& hmax) noexcept;
  bool entry_ok(double v, const char* name, Index i, Index j, bool matrix) noexcept;
  bool valid_bounds(const ProblemView& pv) noexcept;
  bool bound_ok(double v, const char* name, Index i) noexcept;
  bool valid_symmetry(const ProblemView& pv, double hmax) noexcept;
  void scale_rows() noexcept;
  static bool scrub_non_finite(Vector& xo, RowVector& yo, Vector& zo) noexcept;

  // ---- solve (solver.cpp) -----------------------------------------------------------------------------------
  bool solve_fast(const ProblemView& pv, bool warm_start) noexcept;
  const Result& solve(const ProblemView& pv, bool warm_start) noexcept;
  void reject_input() noexcept;
  void solve_general(bool warm_start) noexcept;
  void solve_from(bool strict, const ActiveConstraint* warm_src, int warm_n) noexcept;
};

}  // namespace steepwalk::qp
