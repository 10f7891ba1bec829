// Dense dual active-set QP solver (solver.hpp).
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
// Strictly convex H: the dual method of Goldfarb & Idnani (Math. Prog. 27, 1983). With H = LLᵀ (Cholesky) and the
// active normals N (n×q), the solver keeps J = L⁻ᵀQ and upper-triangular R with JᵀN = [R; 0] (so JᵀHJ = I).
//   * Start: add every equality to (J, R) by Givens rotations (skipping linearly dependent ones after checking
//     they are consistent), then the warm-start constraints (treated as equalities, skipping dependent ones), then
//     put x on the optimum of that face:  x = J₁R⁻ᵀb − J₂J₂ᵀg,  u = R⁻¹(R⁻ᵀb + J₁ᵀg).  While an inequality
//     multiplier is negative, the most negative one is dropped and the face optimum recomputed; the result is a
//     dual-feasible "S-pair" from which the dual method may start. Cold start: the face of the equalities
//     (no equalities: the unconstrained minimiser −H⁻¹g).
//   * Iteration: pick the most violated constraint (violation divided by the row's Euclidean norm; only the
//     violated side of a two-sided row); primal step z = J₂J₂ᵀa, dual step r = R⁻¹J₁ᵀa; full step t₂ = (b −
//     aᵀx)/aᵀz adds the constraint, partial step t₁ = min u_i/r_i (r_i > 0, inequalities) drops constraint i
//     and retries. Adding/dropping updates (J, R) with Givens rotations, O(n²) each; equalities are never dropped.
//   * Infeasibility: a violated constraint with no primal step (a ∈ span N) and no multiplier to drop (r ≤ 0 on
//     the inequalities) proves infeasibility: a = Nr, so the weights (1, −r) form a Farkas certificate, stored
//     in y()/z() in the convention of check_farkas. It is reported only when check_farkas() accepts it; otherwise
//     the "violation" is round-off at a degenerate vertex (aᵀx = b holds on the face) and the constraint is set
//     aside until the active set next loses a constraint. A dependent equality is checked the same way.
//   * Ending: the multipliers are mapped to (y, z) and kkt_residuals() judges the answer; if it misses
//     kkt_tolerance, one or two steps of iterative refinement on the active face's KKT system (same J, R) follow.
//
// Semidefinite H (Cholesky pivot ≤ kPivotTol·max H_ii): the smallest eigenvalue is computed by cyclic Jacobi on a
// workspace copy (no allocation). Below −nonconvex_tolerance·‖H‖₂: kNonConvex. Otherwise proximal-point outer
// iterations x_{k+1} = argmin ½xᵀHx + gᵀx + (ρ/2)‖x − x_k‖², ρ = kProxRel·max(‖H‖₂, 1), each solved by the
// method above (H + ρI is factored once) warm-started from the previous outer active set. Whenever the active set
// repeats, the face's KKT system with the true H, [H N; Nᵀ 0], is solved by LU with complete pivoting (delta form
// around the prox iterate, so a singular face keeps the iterate's free components) and the polished point is
// kept when its certificate is better. The step x_{k+1} − x_k is tested as an unbounded ray with
// check_unbounded_ray() (for an unbounded problem the prox steps line up with the ray).
//
// Fast path: Solver<12, 20> and Solver<9, 15> first try the fixed-size path of fastpath.hpp on problems of exactly
// their size (Settings::use_fast_path); it certifies the same optimum or returns without publishing anything, and
// the method above then runs from scratch.
//
// Iteration limit: Settings::max_iterations, or when 0 the automatic 50·(n + m) + 1000 active-set iterations
// (additions + drops) per solve, all outer iterations included — about 25× the n + m additions a cold start
// can need, so it only stops genuine cycling.
//
// Real time: all buffers are sized in the constructor; the fixed instantiations use Eigen max-size types and the
// dynamic one fixed-capacity dynamic matrices used through blocks. The output vectors of the dynamic solver come
// from a pool holding one vector per possible size (memory O(max_n² + max_m²)), because resizing a VectorXd
// allocates.
#include <steepwalk/qp/solver.hpp>

#include "fastpath.hpp"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace steepwalk::qp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// √(a² + b²) without libm's hypot (slow, and overflow cannot occur for entries ≤ max_magnitude = 1e100 unless
// the squares exceed 1e308, which the fallback handles).
inline double norm2(double a, double b) noexcept {
  const double h = std::sqrt(a * a + b * b);
  return std::isfinite(h) && h > 0.0 ? h : std::hypot(a, b);
}
// A normal whose component outside span N is below this fraction of its (H⁻¹-metric) length is dependent.
constexpr double kDependencyTol = 1e-12;
// Constraints violated by less than this × (1 + max(‖Cx‖, ‖x‖)) count as satisfied.
constexpr double kFeasibilityTol = 1e-13;
// Cholesky pivot below this × max H_ii: H is treated as semidefinite.
constexpr double kPivotTol = 1e-12;
// Proximal weight relative to ‖H‖₂.
constexpr double kProxRel = 1e-6;
// A dependent normal a = N r whose face value Σ r_i b_i is within this × (1 + max |r_i b_i|) of b is satisfied
// (degenerate vertex).
constexpr double kImpliedTol = 1e-12;
// Complete-pivoting LU: a pivot below this × max |K_ij| ends the factorisation (rank found).
constexpr double kLuPivotTol = 1e-13;

using Index = Eigen::Index;

// An output vector whose size follows the problem. Fixed-capacity types resize in place; dynamic ones come from a
// pool of one vector per size, since resizing a VectorXd reallocates.
template <class V, bool kPooled>
class OutputVector {
 public:
  void init(Index capacity) {
    if constexpr (kPooled) {
      pool_.resize(static_cast<std::size_t>(capacity) + 1);
      for (Index k = 0; k <= capacity; ++k) pool_[static_cast<std::size_t>(k)].setZero(k);
      cur_ = &pool_[0];
    } else {
      pool_.resize(1);
      pool_[0].resize(0);
      cur_ = &pool_[0];
    }
  }
  V& sized(Index k) noexcept {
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

void write_message(std::array<char, 256>& buf, const char* fmt, ...) noexcept __attribute__((format(printf, 2, 3)));
void write_message(std::array<char, 256>& buf, const char* fmt, ...) noexcept {
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(buf.data(), buf.size(), fmt, args);
  va_end(args);
}

}  // namespace

const char* status_name(Status s) noexcept {
  switch (s) {
    case Status::kSolved:
      return "solved";
    case Status::kSolvedInaccurate:
      return "solved-inaccurate";
    case Status::kPrimalInfeasible:
      return "primal-infeasible";
    case Status::kUnbounded:
      return "unbounded";
    case Status::kNonConvex:
      return "non-convex";
    case Status::kMaxIterations:
      return "max-iterations";
    case Status::kInvalidInput:
      return "invalid-input";
  }
  return "unknown";
}

template <int MaxN, int MaxM>
struct Solver<MaxN, MaxM>::Workspace {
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
  OutputVector<Vector, kDynamic> x_out, z_out, dir_out;
  OutputVector<RowVector, kDynamic> y_out;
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

  Workspace(int max_n_in, int max_m_in, const Settings& s) : settings(s), max_n(max_n_in), max_m(max_m_in) {
    const Index nn = max_n, mm = max_m;
    for (Mat* mat : {&L, &J, &R, &A}) mat->setZero(nn, nn);
    for (VecN* v : {&x, &xk, &zstep, &d, &r, &u, &w1, &wg, &ctmp, &hx, &geff, &nvec, &zmul, &dxs, &dus, &act_sigma}) {
      v->setZero(nn);
    }
    for (VecM* v : {&cx, &inv_norm, &ymul}) v->setZero(mm);
    for (IntN* v : {&act_k, &act_eq}) v->setZero(nn);
    best_snap.init(nn);
    alt_snap.init(nn);
    pos.setConstant(nn + mm, -1);
    K.setZero(2 * nn, 2 * nn);
    kb.setZero(2 * nn);
    ksol.setZero(2 * nn);
    pcol.setZero(2 * nn);
    x_out.init(nn);
    z_out.init(nn);
    dir_out.init(nn);
    y_out.init(mm);
    active_out.resize(static_cast<std::size_t>(nn));
    warm.resize(static_cast<std::size_t>(nn + mm));
  }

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

  // d = Jᵀa and the split ‖d‖², ‖d₂‖² (d₂ = components q..n−1: the part of a outside span N).
  void compute_d(Index k, double sigma) noexcept {
    if (k < m) {
      for (Index i = 0; i < n; ++i) ctmp(i) = sigma * p->C(k, i);
      for (Index j = 0; j < n; ++j) d(j) = J.col(j).head(n).dot(ctmp.head(n));
    } else {
      const Index i = k - m;
      for (Index j = 0; j < n; ++j) d(j) = sigma * J(i, j);
    }
    d_norm2 = 0.0;
    d2_norm2 = 0.0;
    for (Index j = 0; j < n; ++j) {
      d_norm2 += d(j) * d(j);
      if (j >= q) d2_norm2 += d(j) * d(j);
    }
    dependent = !(d2_norm2 > kDependencyTol * kDependencyTol * d_norm2) || d_norm2 == 0.0;
  }

  // r = R⁻¹ d₁ (the dual step; also a = N r when a is dependent).
  void compute_r() noexcept {
    for (int i = q - 1; i >= 0; --i) {
      double s = d(i);
      for (int j = i + 1; j < q; ++j) s -= R(i, j) * r(j);
      r(i) = s / R(i, i);
    }
  }

  // z = J₂ d₂ (the primal step).
  void compute_z() noexcept {
    zstep.head(n).setZero();
    for (Index j = q; j < n; ++j) zstep.head(n) += d(j) * J.col(j).head(n);
  }

  // Append constraint k (d = Jᵀa must be current): Givens rotations zero d(q+1..n−1) into d(q).
  void add_active(Index k, double sigma, bool eq) noexcept {
    for (Index j = n - 1; j > q; --j) {
      const double a = d(j - 1), b = d(j);
      if (b == 0.0) continue;
      const double h = norm2(a, b);
      const double c = a / h, s = b / h;
      d(j - 1) = h;
      d(j) = 0.0;
      for (Index i = 0; i < n; ++i) {
        const double t1 = J(i, j - 1), t2 = J(i, j);
        J(i, j - 1) = c * t1 + s * t2;
        J(i, j) = -s * t1 + c * t2;
      }
    }
    for (int i = 0; i <= q; ++i) R(i, q) = d(i);
    act_k(q) = static_cast<int>(k);
    act_sigma(q) = sigma;
    act_eq(q) = eq ? 1 : 0;
    pos(k) = q;
    ++q;
  }

  // Remove active position l; Givens rotations restore R's triangle (rows l..q−1) and J's columns alike.
  // Constraints set aside at a degenerate vertex become candidates again once the active set shrinks.
  void release_set_aside() noexcept {
    if (set_aside == 0) return;
    for (Index k = 0; k < n + m; ++k) {
      if (pos(k) == -3) pos(k) = -1;
    }
    set_aside = 0;
  }

  [[nodiscard]] bool farkas_valid() const noexcept {
    return check_farkas(*p, ymul.head(m), zmul.head(n), settings.infinity, settings.kkt_tolerance).valid;
  }

  void drop_active(int l) noexcept {
    release_set_aside();
    pos(act_k(l)) = -1;
    for (int c = l; c < q - 1; ++c) {
      for (int i = 0; i <= c + 1; ++i) R(i, c) = R(i, c + 1);
      act_k(c) = act_k(c + 1);
      act_sigma(c) = act_sigma(c + 1);
      act_eq(c) = act_eq(c + 1);
      u(c) = u(c + 1);
      pos(act_k(c)) = c;
    }
    --q;
    for (int j = l; j < q; ++j) {
      const double a = R(j, j), b = R(j + 1, j);
      if (b == 0.0) continue;
      const double h = norm2(a, b);
      const double c = a / h, s = b / h;
      R(j, j) = h;
      R(j + 1, j) = 0.0;
      for (int col = j + 1; col < q; ++col) {
        const double t1 = R(j, col), t2 = R(j + 1, col);
        R(j, col) = c * t1 + s * t2;
        R(j + 1, col) = -s * t1 + c * t2;
      }
      for (Index i = 0; i < n; ++i) {
        const double t1 = J(i, j), t2 = J(i, j + 1);
        J(i, j) = c * t1 + s * t2;
        J(i, j + 1) = -s * t1 + c * t2;
      }
    }
  }

  // The optimum of ½xᵀHx + gvᵀx on the face {a_pᵀx = bv_p}: out_x = J₁R⁻ᵀbv − J₂J₂ᵀgv, out_u = R⁻¹(R⁻ᵀbv + J₁ᵀgv).
  void face_solve(const VecN& gv, const VecN& bv, VecN& out_x, VecN& out_u) noexcept {
    for (Index j = 0; j < n; ++j) wg(j) = J.col(j).head(n).dot(gv.head(n));
    for (int i = 0; i < q; ++i) {
      double s = bv(i);
      for (int k = 0; k < i; ++k) s -= R(k, i) * w1(k);
      w1(i) = s / R(i, i);
    }
    out_x.head(n).setZero();
    for (int j = 0; j < q; ++j) out_x.head(n) += w1(j) * J.col(j).head(n);
    for (Index j = q; j < n; ++j) out_x.head(n) -= wg(j) * J.col(j).head(n);
    for (int i = q - 1; i >= 0; --i) {
      double s = w1(i) + wg(i);
      for (int j = i + 1; j < q; ++j) s -= R(i, j) * out_u(j);
      out_u(i) = s / R(i, i);
    }
  }

  void active_rhs(VecN& bv) const noexcept {
    for (int i = 0; i < q; ++i) bv(i) = rhs(act_k(i), act_sigma(i));
  }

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

  // For a dependent pending normal a = N r (r current): is aᵀx ≥ b implied by the active constraints on the face,
  // aᵀx = Σ r_i b_i, up to the round-off of that sum?
  [[nodiscard]] bool implied_satisfied(double b) const noexcept {
    double implied = 0.0, scale = std::abs(b);
    for (int i = 0; i < q; ++i) {
      const double t = r(i) * rhs(act_k(i), act_sigma(i));
      implied += t;
      scale = std::max(scale, std::abs(t));
    }
    return implied >= b - kImpliedTol * (1.0 + scale);
  }

  // The pending constraint (normal a = N r) leaves without entering: its multiplier u_plus goes to the active
  // normals (u += u_plus r), clamped at zero for inequalities.
  void fold_pending(double u_plus) noexcept {
    if (!(u_plus > 0.0)) return;
    for (int i = 0; i < q; ++i) {
      u(i) += u_plus * r(i);
      if (!act_eq(i)) u(i) = std::max(u(i), 0.0);
    }
  }

  // Farkas weights: `scale` on the pending constraint (k, σ), −scale·r on the active ones (r = R⁻¹d₁, a = Nr).
  void build_farkas(Index k, double sigma, double scale) noexcept {
    ymul.head(m).setZero();
    zmul.head(n).setZero();
    const auto put = [&](Index kk, double sg, double w) {
      if (kk < m) {
        ymul(kk) += -sg * w;
      } else {
        zmul(kk - m) += -sg * w;
      }
    };
    put(k, sigma, scale);
    for (int i = 0; i < q; ++i) put(act_k(i), act_sigma(i), -scale * r(i));
    double norm = 0.0;
    for (Index i = 0; i < m; ++i) norm = std::max(norm, std::abs(ymul(i)));
    for (Index i = 0; i < n; ++i) norm = std::max(norm, std::abs(zmul(i)));
    if (norm > 0.0) {
      ymul.head(m) /= norm;
      zmul.head(n) /= norm;
    }
  }

  void compute_cx(const VecN& v) noexcept {
    cx.head(m).setZero();
    for (Index j = 0; j < n; ++j) cx.head(m) += v(j) * p->C.col(j);
  }

  // Most violated inactive inequality at x: returns its index (−1 when none) and orientation.
  Index most_violated(double& sigma_out) noexcept {
    compute_cx(x);
    double scale = 0.0;
    for (Index i = 0; i < m; ++i) scale = std::max(scale, std::abs(cx(i)));
    for (Index j = 0; j < n; ++j) scale = std::max(scale, std::abs(x(j)));
    const double tol = kFeasibilityTol * (1.0 + scale);
    Index best = -1;
    double best_v = 0.0;
    const auto visit = [&](Index k, double v, double lo, double hi, double w) {
      if (pos(k) != -1) return;  // active, or a dependent (consistent) equality
      if (present(lo) && v < lo - tol) {
        const double viol = (lo - v) * w;
        if (viol > best_v) best_v = viol, best = k, sigma_out = 1.0;
      }
      if (present(hi) && v > hi + tol) {
        const double viol = (v - hi) * w;
        if (viol > best_v) best_v = viol, best = k, sigma_out = -1.0;
      }
    };
    for (Index i = 0; i < m; ++i) visit(i, cx(i), p->lo(i), p->hi(i), inv_norm(i));
    for (Index j = 0; j < n; ++j) visit(m + j, x(j), p->xlo(j), p->xhi(j), 1.0);
    return best;
  }

  // J = L⁻ᵀ: solve L X = I column by column (X lower triangular), J = Xᵀ.
  void init_j() noexcept {
    J.topLeftCorner(n, n).setZero();
    for (Index c = 0; c < n; ++c) {
      // Row c of J = column c of L⁻¹ ... stored directly as J(c, i) = X(i, c).
      for (Index i = c; i < n; ++i) {
        double s = (i == c) ? 1.0 : 0.0;
        for (Index k = c; k < i; ++k) s -= L(i, k) * J(c, k);
        J(c, i) = s / L(i, i);
      }
    }
  }

  // Cholesky of H + shift·I into L; false when a pivot is ≤ kPivotTol·max diagonal.
  bool cholesky(double shift) noexcept {
    double max_diag = 0.0;
    for (Index i = 0; i < n; ++i) max_diag = std::max(max_diag, p->H(i, i) + shift);
    if (!(max_diag > 0.0)) return false;
    const double threshold = kPivotTol * max_diag;
    for (Index j = 0; j < n; ++j) {
      double s = p->H(j, j) + shift;
      for (Index k = 0; k < j; ++k) s -= L(j, k) * L(j, k);
      if (!(s > threshold)) return false;
      const double ljj = std::sqrt(s);
      L(j, j) = ljj;
      for (Index i = j + 1; i < n; ++i) {
        double t = p->H(i, j);
        for (Index k = 0; k < j; ++k) t -= L(i, k) * L(j, k);
        L(i, j) = t / ljj;
      }
    }
    return true;
  }

  // Smallest and largest-magnitude eigenvalue of H by cyclic Jacobi on the copy A.
  void eigen_extremes(double& min_eig, double& norm2) noexcept {
    A.topLeftCorner(n, n) = p->H;
    double total = 0.0;
    for (Index j = 0; j < n; ++j)
      for (Index i = 0; i < n; ++i) total += A(i, j) * A(i, j);
    for (int sweep = 0; sweep < 100; ++sweep) {
      double off = 0.0;
      for (Index j = 0; j < n; ++j)
        for (Index i = 0; i < j; ++i) off += A(i, j) * A(i, j);
      if (off <= 1e-30 * total) break;
      for (Index pp = 0; pp < n - 1; ++pp) {
        for (Index qq = pp + 1; qq < n; ++qq) {
          const double apq = A(pp, qq);
          if (apq == 0.0) continue;
          const double theta = (A(qq, qq) - A(pp, pp)) / (2.0 * apq);
          const double t = (theta >= 0 ? 1.0 : -1.0) / (std::abs(theta) + std::sqrt(theta * theta + 1.0));
          const double c = 1.0 / std::sqrt(t * t + 1.0), s = t * c;
          for (Index k = 0; k < n; ++k) {
            const double akp = A(k, pp), akq = A(k, qq);
            A(k, pp) = c * akp - s * akq;
            A(k, qq) = s * akp + c * akq;
          }
          for (Index k = 0; k < n; ++k) {
            const double apk = A(pp, k), aqk = A(qq, k);
            A(pp, k) = c * apk - s * aqk;
            A(qq, k) = s * apk + c * aqk;
          }
          A(pp, qq) = 0.0;
          A(qq, pp) = 0.0;
        }
      }
    }
    min_eig = kInf;
    norm2 = 0.0;
    for (Index i = 0; i < n; ++i) {
      min_eig = std::min(min_eig, A(i, i));
      norm2 = std::max(norm2, std::abs(A(i, i)));
    }
  }

  // The iteration limit struck while the start face was being assembled: x, u become the optimum of the face
  // built so far (finite, like every published iterate).
  CoreStatus stop_in_setup() noexcept {
    active_rhs(nvec);
    face_solve(geff, nvec, x, u);
    return CoreStatus::kMaxIterations;
  }

  // ---- the dual active-set core on the factor in L (H or H + ρI) with linear term geff ----------------------
  // warm_src: constraints to start from (nullptr/0: cold). On kInfeasible, ymul/zmul hold the Farkas certificate.
  CoreStatus core(const ActiveConstraint* warm_src, int warm_n) noexcept {
    init_j();
    q = 0;
    set_aside = 0;
    for (Index k = 0; k < n + m; ++k) pos(k) = -1;

    // Equalities first; a dependent one must agree with the earlier ones (a = Nr ⇒ aᵀx = rᵀb on the face).
    for (Index k = 0; k < n + m; ++k) {
      if (!is_equality(k)) continue;
      compute_d(k, 1.0);
      if (dependent) {
        compute_r();
        double implied = 0.0, scale = std::abs(lo_of(k));
        for (int i = 0; i < q; ++i) {
          const double b = rhs(act_k(i), act_sigma(i));
          implied += r(i) * b;
          scale = std::max(scale, std::abs(r(i) * b));
        }
        const double mismatch = lo_of(k) - implied;
        if (std::abs(mismatch) > 1e-9 * (1.0 + scale)) {
          build_farkas(k, 1.0, mismatch > 0 ? 1.0 : -1.0);
          if (farkas_valid()) return CoreStatus::kInfeasible;
        }
        pos(k) = -2;  // dependent and consistent: satisfied on the face, never a candidate
        continue;
      }
      if (iterations >= iteration_limit) return stop_in_setup();
      add_active(k, 1.0, true);
      ++iterations;
    }
    // Warm-start constraints, added like equalities.
    for (int w = 0; w < warm_n; ++w) {
      const ActiveConstraint& ac = warm_src[w];
      const Index k = ac.index;
      if (k < 0 || k >= n + m || pos(k) != -1 || is_equality(k)) continue;
      double sigma = 0.0;
      if (ac.side == Side::kLower && present(lo_of(k))) sigma = 1.0;
      if (ac.side == Side::kUpper && present(hi_of(k))) sigma = -1.0;
      if (sigma == 0.0 || q >= n) continue;
      compute_d(k, sigma);
      if (dependent) continue;
      if (iterations >= iteration_limit) return stop_in_setup();
      add_active(k, sigma, false);
      ++iterations;
    }
    // Face optimum; drop inequalities with negative multipliers until dual feasible.
    for (;;) {
      active_rhs(nvec);
      face_solve(geff, nvec, x, u);
      int worst = -1;
      double umax = 0.0;
      for (int i = 0; i < q; ++i) umax = std::max(umax, std::abs(u(i)));
      double worst_u = -1e-14 * (1.0 + umax);
      for (int i = 0; i < q; ++i) {
        if (!act_eq(i) && u(i) < worst_u) worst_u = u(i), worst = i;
      }
      if (worst < 0) break;
      if (iterations >= iteration_limit) return CoreStatus::kMaxIterations;  // x, u: the current face's optimum
      drop_active(worst);
      ++iterations;
    }
    for (int i = 0; i < q; ++i) {
      if (!act_eq(i)) u(i) = std::max(u(i), 0.0);
    }

    // Goldfarb–Idnani iterations.
    for (;;) {
      double sigma = 1.0;
      const Index k = most_violated(sigma);
      if (k < 0) return CoreStatus::kOptimal;
      const double b = rhs(k, sigma);
      double u_plus = 0.0;
      for (;;) {
        if (iterations >= iteration_limit) return CoreStatus::kMaxIterations;
        ++iterations;
        compute_d(k, sigma);
        compute_r();
        if (dependent && implied_satisfied(b)) {
          // a = N r, so on the face aᵀx = Σ r_i b_i exactly: the violation measured at x is round-off in x at a
          // degenerate vertex (more active constraints than the face can carry), not a constraint to add. Any
          // multiplier already moved onto a (u_plus, from partial steps that left x unchanged) is handed back to
          // the active normals through a = N r, which keeps Hx + g = N u.
          fold_pending(u_plus);
          pos(k) = -3;
          ++set_aside;
          break;
        }
        double t1 = kInf;
        int l = -1;
        for (int i = 0; i < q; ++i) {
          if (!act_eq(i) && r(i) > 0.0) {
            const double ratio = u(i) / r(i);
            if (ratio < t1) t1 = ratio, l = i;
          }
        }
        double t2 = kInf;
        if (!dependent) {
          compute_z();
          const double slack = normal_dot(k, sigma, x) - b;
          t2 = std::max(0.0, -slack / d2_norm2);
        }
        if (t1 == kInf && t2 == kInf) {
          build_farkas(k, sigma, 1.0);
          if (farkas_valid()) return CoreStatus::kInfeasible;
          // a ∈ span N and aᵀx = b holds on the face up to round-off: a degenerate vertex, not a contradiction.
          // Set k aside until the active set loses a constraint.
          fold_pending(u_plus);
          pos(k) = -3;
          ++set_aside;
          break;
        }
        const double t = std::min(t1, t2);
        if (t2 < kInf) x.head(n) += t * zstep.head(n);
        for (int i = 0; i < q; ++i) u(i) -= t * r(i);
        u_plus += t;
        if (t2 <= t1) {
          add_active(k, sigma, false);
          u(q - 1) = u_plus;
          break;
        }
        u(l) = 0.0;
        drop_active(l);
      }
    }
  }

  // One step of iterative refinement on the active face (true H factored in L): (x, u) += face_solve(rs, −rp).
  void refine() noexcept {
    // rs = Hx + g − Σ u_i a_i ; rp_i = a_iᵀx − b_i.
    for (Index i = 0; i < n; ++i) hx(i) = p->H.row(i).dot(x.head(n)) + p->g(i);
    for (int i = 0; i < q; ++i) {
      const Index k = act_k(i);
      const double w = act_sigma(i) * u(i);
      if (k < m) {
        for (Index j = 0; j < n; ++j) hx(j) -= w * p->C(k, j);
      } else {
        hx(k - m) -= w;
      }
      nvec(i) = rhs(k, act_sigma(i)) - normal_dot(k, act_sigma(i), x);
    }
    face_solve(hx, nvec, dxs, dus);
    x.head(n) += dxs.head(n);
    for (int i = 0; i < q; ++i) u(i) += dus(i);
  }

  // Polish for semidefinite H: solve [H N; Nᵀ 0][dx; dv] = −[Hx + g − Nu; Nᵀx − b] by LU with complete pivoting
  // (unknowns beyond the numerical rank are set to zero), then x += dx, u −= dv.
  void polish() noexcept {
    const Index nk = n + q;
    auto KK = K.topLeftCorner(nk, nk);
    KK.setZero();
    KK.topLeftCorner(n, n) = p->H;
    for (int i = 0; i < q; ++i) {
      const Index k = act_k(i);
      const double sg = act_sigma(i);
      if (k < m) {
        for (Index j = 0; j < n; ++j) KK(j, n + i) = KK(n + i, j) = sg * p->C(k, j);
      } else {
        KK(k - m, n + i) = KK(n + i, k - m) = sg;
      }
    }
    for (Index i = 0; i < n; ++i) kb(i) = -(p->H.row(i).dot(x.head(n)) + p->g(i));
    for (int i = 0; i < q; ++i) {
      const Index k = act_k(i);
      const double w = act_sigma(i) * u(i);
      if (k < m) {
        for (Index j = 0; j < n; ++j) kb(j) += w * p->C(k, j);
      } else {
        kb(k - m) += w;
      }
      kb(n + i) = -(normal_dot(k, act_sigma(i), x) - rhs(k, act_sigma(i)));
    }
    for (Index i = 0; i < nk; ++i) pcol(i) = static_cast<int>(i);
    double kmax = 0.0;
    for (Index j = 0; j < nk; ++j)
      for (Index i = 0; i < nk; ++i) kmax = std::max(kmax, std::abs(KK(i, j)));
    Index rank = 0;
    for (Index s = 0; s < nk; ++s) {
      Index bi = s, bj = s;
      double bv = 0.0;
      for (Index j = s; j < nk; ++j)
        for (Index i = s; i < nk; ++i)
          if (std::abs(KK(i, j)) > bv) bv = std::abs(KK(i, j)), bi = i, bj = j;
      if (!(bv > kLuPivotTol * kmax)) break;
      if (bi != s) {
        KK.row(s).swap(KK.row(bi));
        std::swap(kb(s), kb(bi));
      }
      if (bj != s) {
        KK.col(s).swap(KK.col(bj));
        std::swap(pcol(s), pcol(bj));
      }
      for (Index i = s + 1; i < nk; ++i) {
        const double f = KK(i, s) / KK(s, s);
        if (f == 0.0) continue;
        KK(i, s) = 0.0;
        for (Index j = s + 1; j < nk; ++j) KK(i, j) -= f * KK(s, j);
        kb(i) -= f * kb(s);
      }
      ++rank;
    }
    for (Index i = nk - 1; i >= 0; --i) {
      if (i >= rank) {
        ksol(i) = 0.0;
        continue;
      }
      double s = kb(i);
      for (Index j = i + 1; j < rank; ++j) s -= KK(i, j) * ksol(j);
      ksol(i) = s / KK(i, i);
    }
    for (Index i = 0; i < nk; ++i) {
      const Index var = pcol(i);
      if (var < n) {
        x(var) += ksol(i);
      } else {
        u(var - n) -= ksol(i);
      }
    }
  }

  // ---- bookkeeping -----------------------------------------------------------------------------------------
  [[nodiscard]] double objective_at(const VecN& v) const noexcept {
    double f = 0.0;
    for (Index i = 0; i < n; ++i) f += v(i) * (0.5 * p->H.row(i).dot(v.head(n)) + p->g(i));
    return f;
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

  // Publish x, (y, z) and the certificate; kSolved only when the certificate meets the tolerance.
  // `known`: the certificate already computed by kkt_residuals() on these very (x, y, z), to avoid a second pass.
  void publish(const VecN& xx, const VecM& yy, const VecN& zz, const KktResiduals* known = nullptr) noexcept {
    Vector& xo = x_out.sized(n);
    RowVector& yo = y_out.sized(m);
    Vector& zo = z_out.sized(n);
    xo = xx.head(n);
    yo = yy.head(m);
    zo = zz.head(n);
    // No status ever carries a non-finite vector (a guard: the iterates stay finite for valid input, but an
    // overflow in a huge, badly scaled problem must not reach the caller as NaN). Such entries become 0 and the
    // certificate below judges what is left.
    if (!(xo.allFinite() && yo.allFinite() && zo.allFinite())) {
      xo = xo.unaryExpr([](double v) { return std::isfinite(v) ? v : 0.0; });
      yo = yo.unaryExpr([](double v) { return std::isfinite(v) ? v : 0.0; });
      zo = zo.unaryExpr([](double v) { return std::isfinite(v) ? v : 0.0; });
      known = nullptr;
    }
    result.kkt = known != nullptr ? *known : kkt_residuals(*p, xo, yo, zo, settings.infinity);
    result.objective = objective_at(xo);
  }

  // Finite zeros of consistent sizes for failure statuses that have no iterate.
  void publish_zero(Index nn, Index mm) noexcept {
    const Index n_out = std::clamp<Index>(nn, 0, max_n);
    const Index m_out = std::clamp<Index>(mm, 0, max_m);
    x_out.sized(n_out).setZero();
    z_out.sized(n_out).setZero();
    y_out.sized(m_out).setZero();
    dir_out.sized(n_out).setZero();
    result.objective = 0.0;
    active_out_count = 0;
  }

  // ---- input validation: writes the message and returns false on the first offending value ----------------
  bool validate(const ProblemView& pv) noexcept {
    auto& msg = result.message;
    const Index nn = pv.n(), mm = pv.m();
    if (nn == 0) return write_message(msg, "invalid-input: n = 0 (no variables)"), false;
    if (nn > max_n) return write_message(msg, "invalid-input: n = %td > max_n = %d", nn, max_n), false;
    if (mm > max_m) return write_message(msg, "invalid-input: m = %td > max_m = %d", mm, max_m), false;
    if (pv.H.rows() != nn || pv.H.cols() != nn) {
      return write_message(msg, "invalid-input: H is %tdx%td but n = %td", pv.H.rows(), pv.H.cols(), nn), false;
    }
    if (mm > 0 && pv.C.cols() != nn) {
      return write_message(msg, "invalid-input: C has %td columns but n = %td", pv.C.cols(), nn), false;
    }
    if (pv.lo.size() != mm)
      return write_message(msg, "invalid-input: lo has %td entries but m = %td", pv.lo.size(), mm), false;
    if (pv.hi.size() != mm)
      return write_message(msg, "invalid-input: hi has %td entries but m = %td", pv.hi.size(), mm), false;
    if (pv.xlo.size() != nn) {
      return write_message(msg, "invalid-input: xlo has %td entries but n = %td", pv.xlo.size(), nn), false;
    }
    if (pv.xhi.size() != nn) {
      return write_message(msg, "invalid-input: xhi has %td entries but n = %td", pv.xhi.size(), nn), false;
    }
    const double big = settings.max_magnitude;
    const auto entry_ok = [&](double v, const char* name, Index i, Index j, bool matrix) {
      if (std::isfinite(v) && std::abs(v) <= big) return true;
      if (!std::isfinite(v)) {
        if (matrix) {
          write_message(msg, "invalid-input: %s(%td,%td) = %g is not finite", name, i, j, v);
        } else {
          write_message(msg, "invalid-input: %s[%td] = %g is not finite", name, i, v);
        }
      } else if (matrix) {
        write_message(msg, "invalid-input: %s(%td,%td) = %g exceeds max_magnitude = %g", name, i, j, v, big);
      } else {
        write_message(msg, "invalid-input: %s[%td] = %g exceeds max_magnitude = %g", name, i, v, big);
      }
      return false;
    };
    // Fast scan first (|v| ≤ big is false for NaN and ±inf); the slow scan only runs to name the culprit.
    // One vectorised pass per matrix: the NaN-propagating max of |v| is ≤ big only when every entry is finite and
    // within max_magnitude.
    const double hmax = pv.H.cwiseAbs().template maxCoeff<Eigen::PropagateNaN>();
    const bool ok = hmax <= big && pv.g.cwiseAbs().template maxCoeff<Eigen::PropagateNaN>() <= big &&
                    (pv.C.size() == 0 || pv.C.cwiseAbs().template maxCoeff<Eigen::PropagateNaN>() <= big);
    if (!ok) {
      for (Index j = 0; j < nn; ++j)
        for (Index i = 0; i < nn; ++i)
          if (!entry_ok(pv.H(i, j), "H", i, j, true)) return false;
      for (Index i = 0; i < nn; ++i)
        if (!entry_ok(pv.g(i), "g", i, 0, false)) return false;
      for (Index j = 0; j < pv.C.cols(); ++j)
        for (Index i = 0; i < mm; ++i)
          if (!entry_ok(pv.C(i, j), "C", i, j, true)) return false;
    }
    const auto bound_ok = [&](double v, const char* name, Index i) {
      if (std::isnan(v)) return write_message(msg, "invalid-input: %s[%td] = nan", name, i), false;
      if (std::abs(v) < settings.infinity && std::abs(v) > big) {
        return write_message(msg, "invalid-input: %s[%td] = %g exceeds max_magnitude = %g", name, i, v, big), false;
      }
      return true;
    };
    for (Index i = 0; i < mm; ++i) {
      if (!bound_ok(pv.lo(i), "lo", i) || !bound_ok(pv.hi(i), "hi", i)) return false;
      const double lo = pv.lo(i), hi = pv.hi(i);
      if (present(lo) && present(hi) && lo > hi) {
        return write_message(msg, "invalid-input: lo[%td] = %g > hi[%td] = %g", i, lo, i, hi), false;
      }
    }
    for (Index j = 0; j < nn; ++j) {
      if (!bound_ok(pv.xlo(j), "xlo", j) || !bound_ok(pv.xhi(j), "xhi", j)) return false;
      const double lo = pv.xlo(j), hi = pv.xhi(j);
      if (present(lo) && present(hi) && lo > hi) {
        return write_message(msg, "invalid-input: xlo[%td] = %g > xhi[%td] = %g", j, lo, j, hi), false;
      }
    }
    const double sym_tol = settings.symmetry_tolerance * (1.0 + hmax);
    if ((pv.H - pv.H.transpose()).cwiseAbs().maxCoeff() <= sym_tol) return true;
    for (Index j = 0; j < nn; ++j)
      for (Index i = j + 1; i < nn; ++i) {
        if (std::abs(pv.H(i, j) - pv.H(j, i)) > sym_tol) {
          return write_message(msg, "invalid-input: H is not symmetric: H(%td,%td) = %g but H(%td,%td) = %g", i, j,
                               pv.H(i, j), j, i, pv.H(j, i)),
                 false;
        }
      }
    return true;
  }

  // ---- solve ------------------------------------------------------------------------------------------------
  // The fast path for problems of exactly MaxN × MaxM (fastpath.hpp). False: not taken, nothing published, the
  // general path below runs from scratch.
  bool solve_fast(const ProblemView& pv, bool warm_start) noexcept {
    if constexpr (kDynamic) {
      return false;
    } else {
      if (!settings.use_fast_path || pv.n() != MaxN || pv.m() != MaxM || pv.H.rows() != MaxN || pv.H.cols() != MaxN ||
          pv.C.cols() != MaxN || pv.lo.size() != MaxM || pv.hi.size() != MaxM || pv.xlo.size() != MaxN ||
          pv.xhi.size() != MaxN) {
        return false;
      }
      const bool warm_used = warm_start && have_warm;
      if (!fast.solve(pv, settings, warm_used ? warm.data() : nullptr, warm_used ? warm_count : 0, fast_answer)) {
        return false;
      }
      const auto& a = fast_answer;
      // Every field is written below (no Result{} first: clearing the 256-byte message costs more than the rest).
      n = MaxN;
      m = MaxM;
      Vector& xo = x_out.sized(n);
      RowVector& yo = y_out.sized(m);
      Vector& zo = z_out.sized(n);
      for (int i = 0; i < MaxN; ++i) xo(i) = a.x[i], zo(i) = a.z[i];
      for (int k = 0; k < MaxM; ++k) yo(k) = a.y[k];
      dir_out.sized(n).setZero();
      for (int i = 0; i < a.active_count; ++i) {
        active_out[static_cast<std::size_t>(i)] = a.active[i];
        warm[static_cast<std::size_t>(i)] = a.active[i];
      }
      active_out_count = a.active_count;
      warm_count = a.active_count;
      have_warm = true;
      result.status = Status::kSolved;
      result.objective = a.objective;
      result.kkt = a.kkt;
      result.iterations = a.iterations;
      result.outer_iterations = 0;
      result.active_count = a.active_count;
      result.warm_started = warm_used;
      result.min_eigenvalue = 0.0;
      result.fast_path = true;
      // A constant message: the figures are in the Result itself (no formatting on the real-time path).
      static constexpr char kMessage[] = "solved (fast path): kkt <= 0.01 * kkt_tolerance";
      std::memcpy(result.message.data(), kMessage, sizeof(kMessage));
      return true;
    }
  }

  const Result& solve(const ProblemView& pv, bool warm_start) noexcept {
    if (solve_fast(pv, warm_start)) return result;
    result = Result{};
    result.status = Status::kInvalidInput;
    p = &pv;
    if (!validate(pv)) {
      n = std::clamp<Index>(pv.n(), 0, max_n);
      m = std::clamp<Index>(pv.m(), 0, max_m);
      publish_zero(pv.n(), pv.m());
      result.kkt = kkt_residuals(pv, x_out.get(), y_out.get(), z_out.get(), settings.infinity);
      p = nullptr;
      return result;
    }
    n = pv.n();
    m = pv.m();
    iterations = 0;
    iteration_limit = settings.max_iterations > 0 ? settings.max_iterations : static_cast<int>(50 * (n + m) + 1000);
    for (Index i = 0; i < m; ++i) {
      double s = 0.0;
      for (Index j = 0; j < n; ++j) s += pv.C(i, j) * pv.C(i, j);
      inv_norm(i) = s > 0.0 ? 1.0 / std::sqrt(s) : 1.0;
    }
    const ActiveConstraint* warm_src = nullptr;
    int warm_n = 0;
    if (warm_start && have_warm) {
      warm_src = warm.data();
      warm_n = warm_count;
      result.warm_started = true;
    }
    dir_out.sized(n).setZero();

    const bool strict = cholesky(0.0);
    if (strict) {
      solve_strict(warm_src, warm_n);
    } else {
      solve_semidefinite(warm_src, warm_n);
    }
    if (warm_n > 0 && result.status != Status::kSolved && result.status != Status::kNonConvex &&
        result.status != Status::kPrimalInfeasible) {
      // A warm start must not answer worse than a cold one (solver.hpp): on badly conditioned problems the warm
      // face can end uncertified, or with a ray that passes the relative ray test while a cold start certifies an
      // optimum. Such a warm answer is replaced by a cold solve (the iteration count goes on: the limit is per
      // solve). A verified Farkas certificate is kept.
      result.outer_iterations = 0;
      dir_out.sized(n).setZero();
      if (strict) {
        solve_strict(nullptr, 0);
      } else {
        solve_semidefinite(nullptr, 0);
      }
    }
    result.iterations = iterations;
    result.active_count = active_out_count;
    p = nullptr;
    return result;
  }

  void finish_infeasible() noexcept {
    // x: the last iterate (finite); y, z: the Farkas certificate.
    publish(x, ymul, zmul);
    result.status = Status::kPrimalInfeasible;
    const FarkasCheck fc = check_farkas(*p, y_out.get(), z_out.get(), settings.infinity);
    write_message(result.message, "primal-infeasible: Farkas certificate residual %.2g, gap %.3g%s", fc.residual,
                  fc.gap, fc.valid ? "" : " (certificate not valid to tolerance)");
    q = 0;
    store_active_set();
    active_out_count = 0;
    have_warm = false;
  }

  void finish_max_iterations() noexcept {
    map_multipliers(u, ymul, zmul);
    publish(x, ymul, zmul);
    result.status = Status::kMaxIterations;
    write_message(result.message, "max-iterations: %d active-set iterations (limit %d), kkt = %.3g", iterations,
                  iteration_limit, result.kkt.max());
    store_active_set();
  }

  void finish_solved(const KktResiduals* known = nullptr) noexcept {
    map_multipliers(u, ymul, zmul);
    publish(x, ymul, zmul, known);
    const double kkt = result.kkt.max();
    if (kkt <= settings.kkt_tolerance) {
      result.status = Status::kSolved;
      write_message(result.message, "solved: kkt = %.3g, %d iterations, %d active", kkt, iterations, q);
    } else {
      result.status = Status::kSolvedInaccurate;
      write_message(result.message, "solved-inaccurate: kkt = %.3g > tolerance %.3g (%d iterations, %d active)", kkt,
                    settings.kkt_tolerance, iterations, q);
    }
    store_active_set();
  }

  void solve_strict(const ActiveConstraint* warm_src, int warm_n) noexcept {
    geff.head(n) = p->g;
    const CoreStatus cs = core(warm_src, warm_n);
    if (cs == CoreStatus::kInfeasible) return finish_infeasible();
    if (cs == CoreStatus::kMaxIterations) return finish_max_iterations();
    KktResiduals kkt = refined_certificate();
    if (kkt.max() > settings.kkt_tolerance && warm_n > 0) {
      // A warm start reaches the optimal face by another sequence of rotations than a cold one; on a badly
      // conditioned face the two factorisations differ by more than the tolerance. The answer must not be worse
      // than a cold start's, so an uncertified warm answer is retried cold and the better certificate kept.
      save(alt_snap);
      const CoreStatus cold = core(nullptr, 0);
      if (cold == CoreStatus::kInfeasible) return finish_infeasible();  // its Farkas certificate was verified
      KktResiduals k_cold{kInf, kInf, kInf, kInf};
      if (cold == CoreStatus::kOptimal) k_cold = refined_certificate();
      if (k_cold.max() < kkt.max()) {
        kkt = k_cold;
      } else {
        restore(alt_snap);
      }
    }
    finish_solved(&kkt);
  }

  // Certificate of the core's answer after up to two steps of iterative refinement (each kept only if it helps).
  KktResiduals refined_certificate() noexcept {
    map_multipliers(u, ymul, zmul);
    KktResiduals kkt = certify(x, ymul, zmul);
    for (int pass = 0; pass < 2 && kkt.max() > 0.01 * settings.kkt_tolerance; ++pass) {
      save(best_snap);
      refine();
      map_multipliers(u, ymul, zmul);
      const KktResiduals k2 = certify(x, ymul, zmul);
      if (!(k2.max() < kkt.max())) {
        restore(best_snap);
        break;
      }
      kkt = k2;
    }
    return kkt;
  }

  void solve_semidefinite(const ActiveConstraint* warm_src, int warm_n) noexcept {
    double min_eig = 0.0, norm2 = 0.0;
    eigen_extremes(min_eig, norm2);
    if (min_eig < -settings.nonconvex_tolerance * norm2) {
      result.status = Status::kNonConvex;
      result.min_eigenvalue = min_eig;
      write_message(result.message, "non-convex: min eigenvalue of H is %.6g (< -%g * ||H|| = %.6g)", min_eig,
                    settings.nonconvex_tolerance, -settings.nonconvex_tolerance * norm2);
      publish_zero(n, m);
      result.kkt = kkt_residuals(*p, x_out.get(), y_out.get(), z_out.get(), settings.infinity);
      return;
    }
    const double rho = kProxRel * std::max(norm2, 1.0);
    if (!cholesky(rho)) {
      // Cannot happen for a PSD H (pivots ≥ ρ); kept as a guard against round-off in huge matrices.
      result.status = Status::kSolvedInaccurate;
      write_message(result.message, "solved-inaccurate: Cholesky of H + rho*I failed (rho = %g)", rho);
      publish_zero(n, m);
      result.kkt = kkt_residuals(*p, x_out.get(), y_out.get(), z_out.get(), settings.infinity);
      return;
    }
    xk.head(n).setZero();
    double best_kkt = kInf;
    bool have_best = false;
    // best_snap holds the best certified candidate; the previous outer active set is kept separately in
    // the warm buffer (as the next outer start).
    VecN& x_prev = hx;  // scratch: the previous outer iterate
    const ActiveConstraint* src = warm_src;
    int src_n = warm_n;
    int prev_q = -1;
    for (int outer = 1; outer <= settings.max_outer_iterations; ++outer) {
      result.outer_iterations = outer;
      for (Index i = 0; i < n; ++i) geff(i) = p->g(i) - rho * xk(i);
      const CoreStatus cs = core(src, src_n);
      if (cs == CoreStatus::kInfeasible) return finish_infeasible();
      if (cs == CoreStatus::kMaxIterations) {
        if (have_best) restore(best_snap);
        return finish_max_iterations();
      }
      // Unbounded ray test on the prox step.
      for (Index i = 0; i < n; ++i) zstep(i) = x(i) - xk(i);
      {
        const RayCheck rc = check_unbounded_ray(*p, zstep.head(n), settings.infinity, settings.kkt_tolerance);
        if (rc.valid) {
          Vector& dir = dir_out.sized(n);
          dir = zstep.head(n) / zstep.head(n).template lpNorm<Eigen::Infinity>();
          map_multipliers(u, ymul, zmul);
          publish(x, ymul, zmul);
          result.status = Status::kUnbounded;
          write_message(result.message, "unbounded: ray d with g'd = %.3g (relative), H d = %.2g", rc.descent,
                        rc.curvature);
          store_active_set();
          return;
        }
      }
      // Certificate of the prox iterate itself with the true H.
      map_multipliers(u, ymul, zmul);
      const double k_prox = certify(x, ymul, zmul).max();
      const bool settled = (q == prev_q) && same_active_as_warm();
      store_active_set();  // next outer start (and warm start of the next solve)
      prev_q = q;
      x_prev.head(n) = x.head(n);
      if (k_prox < best_kkt) best_kkt = k_prox, save(best_snap), have_best = true;
      if (k_prox > settings.kkt_tolerance && (settled || outer % 10 == 0)) {
        // Polish on the current face with the true H (delta form around the prox iterate).
        polish();
        map_multipliers(u, ymul, zmul);
        const double k_pol = certify(x, ymul, zmul).max();
        if (k_pol < best_kkt) best_kkt = k_pol, save(best_snap), have_best = true;
      }
      if (best_kkt <= settings.kkt_tolerance) break;
      xk.head(n) = x_prev.head(n);
      src = warm.data();
      src_n = warm_count;
    }
    restore(best_snap);
    finish_solved();
  }

  // The warm buffer holds the previous outer active set; true when the current set equals it.
  [[nodiscard]] bool same_active_as_warm() const noexcept {
    if (!have_warm || warm_count != q) return false;
    for (int i = 0; i < q; ++i) {
      const ActiveConstraint& w = warm[static_cast<std::size_t>(i)];
      if (pos(w.index) < 0) return false;
      const int ps = pos(w.index);
      const Side side = act_eq(ps) ? Side::kEquality : (act_sigma(ps) > 0 ? Side::kLower : Side::kUpper);
      if (side != w.side) return false;
    }
    return true;
  }
};

// ---- Solver ----------------------------------------------------------------------------------------------------

template <int MaxN, int MaxM>
Solver<MaxN, MaxM>::Solver(int max_n, int max_m, const Settings& settings) {
  if (max_n < 1) throw std::invalid_argument("Solver: max_n = " + std::to_string(max_n) + " must be at least 1");
  if (max_m < 0) throw std::invalid_argument("Solver: max_m = " + std::to_string(max_m) + " must not be negative");
  if (MaxN != Eigen::Dynamic && max_n > MaxN) {
    throw std::invalid_argument("Solver: max_n = " + std::to_string(max_n) +
                                " exceeds the compile-time MaxN = " + std::to_string(MaxN));
  }
  if (MaxM != Eigen::Dynamic && max_m > MaxM) {
    throw std::invalid_argument("Solver: max_m = " + std::to_string(max_m) +
                                " exceeds the compile-time MaxM = " + std::to_string(MaxM));
  }
  const auto positive = [](double v, const char* name) {
    if (!(v > 0.0) || !std::isfinite(v)) {
      throw std::invalid_argument(std::string("Solver: settings.") + name + " = " + std::to_string(v) +
                                  " must be positive and finite");
    }
  };
  positive(settings.kkt_tolerance, "kkt_tolerance");
  positive(settings.infinity, "infinity");
  positive(settings.max_magnitude, "max_magnitude");
  positive(settings.nonconvex_tolerance, "nonconvex_tolerance");
  positive(settings.symmetry_tolerance, "symmetry_tolerance");
  if (settings.max_iterations < 0) {
    throw std::invalid_argument("Solver: settings.max_iterations = " + std::to_string(settings.max_iterations) +
                                " must be >= 0 (0 = automatic)");
  }
  if (settings.max_outer_iterations < 1) {
    throw std::invalid_argument(
        "Solver: settings.max_outer_iterations = " + std::to_string(settings.max_outer_iterations) + " must be >= 1");
  }
  ws_ = std::make_unique<Workspace>(max_n, max_m, settings);
}

template <int MaxN, int MaxM>
Solver<MaxN, MaxM>::~Solver() = default;
template <int MaxN, int MaxM>
Solver<MaxN, MaxM>::Solver(Solver&&) noexcept = default;
template <int MaxN, int MaxM>
Solver<MaxN, MaxM>& Solver<MaxN, MaxM>::operator=(Solver&&) noexcept = default;

template <int MaxN, int MaxM>
const Result& Solver<MaxN, MaxM>::solve(const ProblemView& p, bool warm_start) noexcept {
  return ws_->solve(p, warm_start);
}
template <int MaxN, int MaxM>
const Result& Solver<MaxN, MaxM>::result() const noexcept {
  return ws_->result;
}
template <int MaxN, int MaxM>
auto Solver<MaxN, MaxM>::x() const noexcept -> const Vector& {
  return ws_->x_out.get();
}
template <int MaxN, int MaxM>
auto Solver<MaxN, MaxM>::y() const noexcept -> const RowVector& {
  return ws_->y_out.get();
}
template <int MaxN, int MaxM>
auto Solver<MaxN, MaxM>::z() const noexcept -> const Vector& {
  return ws_->z_out.get();
}
template <int MaxN, int MaxM>
auto Solver<MaxN, MaxM>::direction() const noexcept -> const Vector& {
  return ws_->dir_out.get();
}
template <int MaxN, int MaxM>
std::span<const ActiveConstraint> Solver<MaxN, MaxM>::active_set() const noexcept {
  return {ws_->active_out.data(), static_cast<std::size_t>(ws_->active_out_count)};
}
template <int MaxN, int MaxM>
void Solver<MaxN, MaxM>::set_active_set(std::span<const ActiveConstraint> active) noexcept {
  Workspace& w = *ws_;
  const std::size_t count = std::min(active.size(), w.warm.size());
  for (std::size_t i = 0; i < count; ++i) w.warm[i] = active[i];
  w.warm_count = static_cast<int>(count);
  w.have_warm = true;
}
template <int MaxN, int MaxM>
void Solver<MaxN, MaxM>::reset() noexcept {
  ws_->warm_count = 0;
  ws_->have_warm = false;
}
template <int MaxN, int MaxM>
int Solver<MaxN, MaxM>::max_n() const noexcept {
  return ws_->max_n;
}
template <int MaxN, int MaxM>
int Solver<MaxN, MaxM>::max_m() const noexcept {
  return ws_->max_m;
}
template <int MaxN, int MaxM>
const Settings& Solver<MaxN, MaxM>::settings() const noexcept {
  return ws_->settings;
}

template class Solver<Eigen::Dynamic, Eigen::Dynamic>;
template class Solver<12, 20>;
template class Solver<9, 15>;

}  // namespace steepwalk::qp
