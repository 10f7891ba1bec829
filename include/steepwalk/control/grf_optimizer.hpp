// steepwalk::control — the ground-reaction-force QP of eq. 6–8 (with the regularisers of Sec. 5.3 and eq. 16).
//
// GrfOptimizer turns one centroidal scene (the stance contacts relative to the CoM, their normals, friction and
// normal-force bounds, and the desired wrench b of eq. 3–5) into the QP
//
//     minimise  (A f − b)ᵀ S_w (A f − b) + α fᵀ W f      ⇔   ½ fᵀ H f + gᵀ f,
//     H = 2(AᵀS_wA + αW),  g = −2AᵀS_w b,                          s.t. the rows of eq. 7–8 per stance foot,
//
// and solves it with the certified dense solver of steepwalk::qp (GrfSolver4 for 4 contacts, GrfSolver3 for 3,
// a DenseSolver sized 12 × 32 otherwise and for the optional torque-limit rows), warm-started from the previous
// solve. Variables: the stacked contact forces in W, contacts in the scene's order (the controller uses the leg
// order LF, RF, LH, RH of the stance legs). Rows per contact, in the layout of shared/qp/grf-groove-dev.qp:
//
//     (t₁ − μ'n)ᵀ f ≤ 0,  (t₂ − μ'n)ᵀ f ≤ 0,  (−t₂ − μ'n)ᵀ f ≤ 0,  (−t₁ − μ'n)ᵀ f ≤ 0,  f_min ≤ nᵀ f ≤ f_max
//
// (eq. 8 with its ≥ 0 rows negated), μ' = μ for the circumscribed pyramid and μ/√2 for the inscribed one; the
// diamond pyramid (FrictionPyramid::kDiamond) has the rows (±t₁ ± t₂ − μn)ᵀ f ≤ 0 instead (pyramid_rows()).
// Optional torque-limit rows (ControllerConfig::torque_limit_constraints): −τ_max ≤ −J_iᵀ f_i ≤ τ_max for every
// contact, appended after all friction rows. They are added lazily: the 5c-row problem is solved first on the
// fast fixed-size solver; only if its answer violates a torque limit is the 8c-row problem solved, warm-started
// from the first active set. Both answers are exact optima of the full problem (a constraint that is satisfied at
// the optimum of a relaxation leaves that optimum optimal), so the limit rows cost one torque evaluation per tick
// unless they bind. While they bind (a torque row active in the last answer, warm start on), the full problem is
// solved directly, warm-started from its own previous active set.
//
// Real time: everything is sized in the constructor; solve() is noexcept and allocates nothing.
#pragma once

#include <steepwalk/control/config.hpp>
#include <steepwalk/qp/solver.hpp>

#include <array>
#include <limits>
#include <memory>

namespace steepwalk::control {

inline constexpr int kMaxContacts = 4;
inline constexpr int kPyramidRows = 4;                    ///< friction rows per contact
inline constexpr int kRowsPerContact = kPyramidRows + 1;  ///< plus the normal-force row
inline constexpr int kTorqueRowsPerContact = 3;
inline constexpr int kMaxVariables = 3 * kMaxContacts;                                     // 12
inline constexpr int kMaxRows = (kRowsPerContact + kTorqueRowsPerContact) * kMaxContacts;  // 32

/// The fixed-size solvers of the GRF problems without torque rows (paper eq. 7–8): 4 feet in stance, 12 forces and
/// 20 rows; 3 feet, 9 forces and 15 rows.
using GrfSolver4 = qp::Solver<3 * 4, kRowsPerContact * 4>;
using GrfSolver3 = qp::Solver<3 * 3, kRowsPerContact * 3>;

/// One stance contact of a scene. All vectors in W.
struct GrfContact {
  Vec3 p_com_W = Vec3::Zero();            ///< contact point (sphere centre − r·n) minus the CoM, m
  Vec3 normal_W = Vec3::UnitZ();          ///< unit surface normal (pointing out of the ground)
  double mu = 0.5;                        ///< friction coefficient (> 0)
  double f_min_N = 0.0;                   ///< lower bound on nᵀf, N
  double f_max_N = 1e3;                   ///< upper bound on nᵀf, N
  Mat3 jacobian_W = Mat3::Identity();     ///< R_WB ∂p_contact/∂q_leg (3×3, m/rad): τ_leg = −Jᵀ f (eq. 9)
  Vec3 tau_max_Nm = Vec3::Constant(1e9);  ///< joint torque bound for the optional torque rows, N m (> 0)
  /// Torques the leg needs at zero foot force (its own gravity torques when the controller compensates them):
  /// the torque rows bound τ_leg = τ_offset − Jᵀ f, N m.
  Vec3 tau_offset_Nm = Vec3::Zero();
};

/// One QP instance: the contacts, the desired wrench b (eq. 5: [force (N); moment about the CoM (N m)], W) and
/// the walking direction that fixes t₁ (projected on each contact surface; t₂ = n × t₁).
struct GrfScene {
  int num_contacts = 0;  ///< 0..4
  std::array<GrfContact, kMaxContacts> contacts{};
  Vec6 b = Vec6::Zero();
  Vec3 walk_direction_W = Vec3::UnitX();
};

/// Outcome of GrfOptimizer::solve(). certified ⇔ qp_status == qp::Status::kSolved.
struct GrfResult {
  qp::Status qp_status = qp::Status::kInvalidInput;
  bool certified = false;
  int iterations = 0;             ///< active-set iterations of all stages
  double kkt_residual = 0.0;      ///< qp::KktResiduals::max() of the accepted stage
  bool torque_rows_used = false;  ///< the 8c-row stage ran (torque limits were binding)
  int num_variables = 0;
  int num_rows = 0;                                  ///< rows of the accepted stage
  std::array<Vec3, kMaxContacts> force_W{};          ///< per scene contact, N (zero where not solved)
  Vec6 wrench_achieved = Vec6::Zero();               ///< A f
  double wrench_residual = 0.0;                      ///< ‖A f − b‖₂ (N and N m mixed, as eq. 6's residual)
  std::array<double, kMaxContacts> cone_margin_N{};  ///< smallest slack of the contact's 5 rows, N (< 0: violated)
};

/// Tangent directions of a contact: t₁ = the walking direction projected on the plane of n, normalised (if the
/// walking direction is within 1e-6 of n, e_x is projected instead, then e_y); t₂ = n × t₁. n must be unit.
void contact_tangents(const Vec3& normal_W, const Vec3& walk_direction_W, Vec3& t1_W, Vec3& t2_W) noexcept;

/// The μ' of the pyramid rows: μ (circumscribed, diamond) or μ/√2 (inscribed).
[[nodiscard]] double pyramid_mu(double mu, FrictionPyramid pyramid) noexcept;

/// The four pyramid rows of one contact as row vectors r_k (rᵀf ≤ 0), in the order of the rows: square pyramids
/// (t₁ − μ'n), (t₂ − μ'n), (−t₂ − μ'n), (−t₁ − μ'n); diamond (t₁ + t₂ − μ'n), (t₁ − t₂ − μ'n), (−t₁ + t₂ − μ'n),
/// (−t₁ − t₂ − μ'n).
[[nodiscard]] std::array<Vec3, kPyramidRows> pyramid_rows(const Vec3& normal_W, const Vec3& t1_W, const Vec3& t2_W,
                                                          double mu_eff, FrictionPyramid pyramid) noexcept;

/// The four edges (generators) of the same pyramid, each scaled to nᵀg = 1: n + μ'(±t₁ ± t₂) for the square
/// pyramids, n ± μ't₁ and n ± μ't₂ for the diamond. Every force of the pyramid is a non-negative sum of them.
[[nodiscard]] std::array<Vec3, kPyramidRows> pyramid_edges(const Vec3& normal_W, const Vec3& t1_W, const Vec3& t2_W,
                                                           double mu_eff, FrictionPyramid pyramid) noexcept;

/// Slacks of a force against one contact's five rows (pyramid rows with μ', then f_min and f_max of the normal
/// row); the smallest is returned (N). ≥ 0 ⇔ inside the pyramid and the bounds. The pyramid slack is
/// μ' f_n − max(|f·t₁|, |f·t₂|) for the square pyramids and μ' f_n − |f·t₁| − |f·t₂| for the diamond.
[[nodiscard]] double contact_margin(const GrfContact& c, const Vec3& t1_W, const Vec3& t2_W, double mu_eff,
                                    const Vec3& f_W,
                                    FrictionPyramid pyramid = FrictionPyramid::kCircumscribed) noexcept;

/// A point of the contact set near f in the contact frame (t₁, t₂, n): the normal component clamped to
/// [f_min, f_max] (to f_max if the bounds cross), then for the square pyramids each tangential component clamped
/// to ±μ' f_n (the nearest point), for the diamond the tangential part scaled down until |f·t₁| + |f·t₂| ≤ μ' f_n.
/// The result satisfies the contact's rows whenever f_min ≤ f_max.
[[nodiscard]] Vec3 project_to_contact_set(const GrfContact& c, const Vec3& t1_W, const Vec3& t2_W, double mu_eff,
                                          const Vec3& f_W,
                                          FrictionPyramid pyramid = FrictionPyramid::kCircumscribed) noexcept;

/// What the GRF QP takes from the controller's configuration: S_w, α, the regulariser and its weights, the pyramid,
/// the torque-row option and the QP settings. Held by value (a few numbers), so a QP with its own settings (the
/// gait's feasibility check) needs no ControllerConfig of its own.
struct GrfSettings {
  Vec6 wrench_weights = Vec6::Ones();
  double alpha = 0.01;
  Regularization regularization = Regularization::kTorqueMin;
  Vec3 torque_weights = Vec3::Ones();
  double normal_alignment_kt1 = 1.0;
  double normal_alignment_kt2 = 1.0;
  FrictionPyramid friction_pyramid = FrictionPyramid::kCircumscribed;
  double walk_tangent_weight = 0.0;
  bool torque_limit_constraints = false;
  double qp_kkt_tolerance = 1e-9;
  int qp_max_iterations = 0;

  /// The GRF settings of a (validated) controller configuration.
  [[nodiscard]] static GrfSettings from(const ControllerConfig& c) noexcept;
};

class GrfOptimizer {
 public:
  using HMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxVariables, kMaxVariables>;
  using CMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxRows, kMaxVariables>;
  using VVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxVariables, 1>;
  using RVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxRows, 1>;
  using AMatrix = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxVariables>;

  /// Sizes every buffer and the three solvers for settings.
  explicit GrfOptimizer(const GrfSettings& settings);
  /// GrfOptimizer(GrfSettings::from(config)); config must be valid (ControllerConfig::validate()).
  explicit GrfOptimizer(const ControllerConfig& config) : GrfOptimizer(GrfSettings::from(config)) {}
  ~GrfOptimizer();
  GrfOptimizer(GrfOptimizer&&) noexcept;
  GrfOptimizer& operator=(GrfOptimizer&&) noexcept;
  GrfOptimizer(const GrfOptimizer&) = delete;
  GrfOptimizer& operator=(const GrfOptimizer&) = delete;

  /// Build and solve. With warm_start, each solver starts from its previous active set. Never throws, allocates
  /// nothing. num_contacts outside 1..4 gives qp_status kInvalidInput and zero forces.
  const GrfResult& solve(const GrfScene& scene, bool warm_start = true) noexcept;

  /// Build the 5c-row problem of scene into the workspace without solving (also done by solve()).
  void build(const GrfScene& scene) noexcept;
  /// The last built problem (5c rows; the torque rows, when used, are in the full view).
  [[nodiscard]] qp::ProblemView problem() const noexcept;
  [[nodiscard]] qp::ProblemView problem_with_torque_rows() const noexcept;
  [[nodiscard]] const AMatrix& centroidal_map() const noexcept { return A_; }  ///< A of eq. 5 (6 × 3c)
  [[nodiscard]] const HMatrix& regularizer() const noexcept { return W_; }     ///< W of eq. 6 (3c × 3c)
  [[nodiscard]] const GrfResult& result() const noexcept { return result_; }
  /// Tangents of contact i of the last built scene.
  [[nodiscard]] const Vec3& t1(int i) const noexcept { return t1_[static_cast<std::size_t>(i)]; }
  [[nodiscard]] const Vec3& t2(int i) const noexcept { return t2_[static_cast<std::size_t>(i)]; }
  [[nodiscard]] double mu_effective(int i) const noexcept { return mu_eff_[static_cast<std::size_t>(i)]; }
  [[nodiscard]] const GrfSettings& settings() const noexcept { return settings_; }
  /// Forget all warm starts.
  void reset() noexcept;

 private:
  // Sizes the buffers for c contacts and zeroes everything outside the per-contact blocks, when c changed.
  void set_layout(int c) noexcept;

  GrfSettings settings_;
  std::unique_ptr<GrfSolver4> solver4_;
  std::unique_ptr<GrfSolver3> solver3_;
  std::unique_ptr<qp::DenseSolver> dense_;  // c ∈ {1, 2} and the torque-row stage
  int n_ = 0;
  int m_ = 0;       // 5c
  int m_full_ = 0;  // 8c
  AMatrix A_;
  HMatrix W_;
  HMatrix H_;
  VVector g_;
  CMatrix C_;  // full 8c rows; the 5c-row view is its top block
  RVector lo_, hi_;
  VVector xlo_, xhi_;
  VVector x_;
  std::array<Vec3, kMaxContacts> t1_{}, t2_{};
  std::array<double, kMaxContacts> mu_eff_{};
  // Per contact slot: the tangents, μ' and pyramid rows (eq. 8) of the last (normal, walk direction, μ) seen there,
  // recomputed only when one of them changes bit for bit (on the groove walls they never do). NaN keys: empty.
  struct ContactRows {
    Vec3 normal_W = Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
    Vec3 walk_W = Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
    double mu = std::numeric_limits<double>::quiet_NaN();
    std::array<Vec3, kPyramidRows> rows{};
  };
  std::array<ContactRows, kMaxContacts> contact_rows_{};
  bool torque_rows_active_ = false;  // a torque row was active in the last certified full-problem answer
  bool layout_valid_ = false;        // n_, m_, m_full_ describe the zero pattern of A_, W_, C_
  GrfResult result_;
};

}  // namespace steepwalk::control
