// steepwalk::gait support region — the static-equilibrium region of the CoM over three stance feet with friction
// (paper Sec. 3.1 and its ref. [3]: Bretl & Lall, "Testing static equilibrium for legged robots", IEEE T-RO 2008).
//
// The set of horizontal CoM positions c = (c_x, c_y) for which contact forces f₁, f₂, f₃ exist with
//     Σ f_i = m·(−g_W)                        (force balance; the weight only, quasi-static),
//     Σ (p_i − c) × f_i = 0                   (moment balance about the CoM; c_z drops out because Σf ∥ z),
//     f_i inside the friction pyramid of contact i (eq. 8, the controller's μ' and tangents), f_min ≤ n_iᵀf_i ≤ f_max,
// is a convex polygon: the projection onto c of the polytope in (f, c) ∈ ℝ⁹⁺². Bretl & Lall's iterative projection
// computes it with a sequence of LPs max dᵀc: the maximisers are vertices of an inner polygon, the supporting lines
// bound an outer one, and each new LP is taken along the outward normal of the inner edge with the largest gap to
// the outer polygon, until the area gap is below a tolerance. The result is the inner polygon: a conservative
// approximation (every vertex has forces, and by convexity so has every point inside).
//
// The LP: each contact force is a non-negative combination of the pyramid's 4 edge generators
// g = n ± μ'(t₁ ± t₂) (nᵀg = 1, so Σλ is the normal force), which makes the pyramid rows implicit, and the
// moment-balance rows give c as a linear function of λ; the remaining standard-form LP (λ (12) and 6 bound slacks
// ≥ 0; 3 force rows, the vertical moment row and 6 bound rows) is solved by a small dense two-phase simplex with
// Bland's rule. Everything is fixed-size: compute() is noexcept and allocates nothing.
#pragma once

#include <steepwalk/control/config.hpp>

#include <Eigen/Core>

#include <array>

namespace steepwalk::gait {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;

inline constexpr int kMaxRegionVertices = 32;
/// Edges of a region polygon at most this long squared (m²) are skipped by its margins (repeated vertices).
inline constexpr double kMinRegionEdgeLength2 = 1e-18;

/// One stance contact of the region problem. All vectors in W.
struct RegionContact {
  Vec3 p_W = Vec3::Zero();        ///< contact point (foot sphere centre − r·n), m
  Vec3 normal_W = Vec3::UnitZ();  ///< unit surface normal
  double mu = 0.5;                ///< friction coefficient (> 0)
  double f_min_N = 0.0;           ///< bounds on the normal force, N (0 ≤ f_min ≤ f_max)
  double f_max_N = 1e3;
};

struct RegionSettings {
  control::FrictionPyramid pyramid = control::FrictionPyramid::kCircumscribed;  ///< as the controller's rows
  Vec3 walk_direction_W = Vec3::UnitX();  ///< fixes t₁ as in control::contact_tangents
  double area_tolerance_m2 = 1e-6;        ///< stop when outer − inner area falls below this
  int max_vertices = 24;                  ///< ≤ kMaxRegionVertices (≥ 3)
};

/// Outcome of LP max dᵀc.
enum class LpStatus : int { kOptimal = 0, kInfeasible = 1, kUnbounded = 2, kIterationLimit = 3 };

/// The region: a convex polygon, vertices counter-clockwise in the horizontal (x, y) plane of W.
struct SupportRegion {
  bool valid = false;  ///< ≥ 1 vertex found (the equilibrium problem is feasible)
  int num_vertices = 0;
  std::array<Vec2, kMaxRegionVertices> vertex{};  ///< m
  /// Contact forces (W, N) that hold the robot with its CoM above each vertex (a certificate per vertex).
  std::array<std::array<Vec3, 3>, kMaxRegionVertices> vertex_forces_W{};
  double inner_area_m2 = 0.0;  ///< area of the polygon
  double outer_area_m2 = 0.0;  ///< area of the outer approximation (supporting lines); ≥ inner
  int lp_solves = 0;
  LpStatus last_lp_status = LpStatus::kOptimal;

  /// Signed distance of p from the boundary (m): > 0 inside, the smallest distance to an edge line. −∞ when
  /// fewer than 3 edges longer than 1e-9 m (geometry::margin, SW-GAIT-030).
  [[nodiscard]] double inside_margin(const Vec2& p) const noexcept;
  /// Area centroid (m); the vertex mean for a degenerate polygon.
  [[nodiscard]] Vec2 centroid() const noexcept;
};

namespace detail {
inline constexpr int kRegionGenerators = 4;                              // edges of one friction pyramid
inline constexpr int kRegionLambda = 3 * kRegionGenerators;              // 12
inline constexpr int kRegionStructural = kRegionLambda + 3 + 3;          // λ, f_max slacks, f_min slacks
inline constexpr int kRegionRows = 4 + 3 + 3;                            // force (3), vertical moment, f_max, f_min
inline constexpr int kRegionCols = kRegionStructural + kRegionRows + 1;  // + artificials + right-hand side
/// The standard-form LP of one region (its constraints; each direction d only changes the cost).
struct RegionLp {
  Eigen::Matrix<double, kRegionRows, kRegionStructural> A;
  Eigen::Matrix<double, kRegionRows, 1> b;
  Eigen::Matrix<double, 2, kRegionLambda> C;  // c − p̄ = C λ (scaled forces)
  std::array<std::array<Vec3, kRegionGenerators>, 3> g;
  Vec2 p_mean = Vec2::Zero();
  double weight = 0.0;  // m·9.81
  // Phase 1 of the simplex depends on A and b only: its final tableau and basis, kept after the region's first LP
  // so that every later LP of the region runs phase 2 alone from there (the same pivots as from scratch).
  bool phase1_done = false;
  int phase1_status = 0;  // LpStatus
  Eigen::Matrix<double, kRegionRows + 1, kRegionCols> phase1_tableau;
  std::array<int, kRegionRows> phase1_basis{};
};
}  // namespace detail

/// The iterative projection one LP at a time, so that a caller with a per-tick budget can spread the LPs of one
/// region over several ticks (the gait plans a step ahead: SW-GAIT-022). compute_support_region() runs it to the end;
/// both give the same region, bit for bit. Fixed-size, noexcept, allocation-free.
class RegionProjection {
 public:
  /// Starts the projection of the region of three contacts and robot mass mass_kg; solves no LP yet.
  void begin(const std::array<RegionContact, 3>& contacts, double mass_kg, const RegionSettings& settings) noexcept;
  /// Solves the next LP of the projection (the first call: phase 1 of the simplex, which every LP of the region
  /// shares; when none is left, completes the polygon without one). True while work remains; false once region() is
  /// final (also when nothing was begun).
  bool step() noexcept;
  [[nodiscard]] bool done() const noexcept { return stage_ == Stage::kDone; }
  /// The region; final once done() (valid when the equilibrium problem is feasible).
  [[nodiscard]] const SupportRegion& region() const noexcept { return region_; }

 private:
  enum class Stage : int { kIdle, kInitial, kRefine, kDone };
  [[nodiscard]] double gap_of_edge(int i) const noexcept;
  void finish() noexcept;

  Stage stage_ = Stage::kIdle;
  detail::RegionLp lp_{};
  SupportRegion region_{};
  RegionSettings settings_{};
  int max_vertices_ = 3;
  int n_ = 0;  // vertices so far, CCW, with the LP direction that found each
  std::array<Vec2, kMaxRegionVertices> dir_{};
  std::array<double, kMaxRegionVertices> support_{};  // dirᵀ vertex: the supporting line's offset
  std::array<bool, kMaxRegionVertices> exact_{};      // edge i (vertex i to i + 1) lies on the boundary
};

/// Computes the region for three contacts and robot mass mass_kg (g = 9.81 m/s² along −z). Returns region.valid.
bool compute_support_region(const std::array<RegionContact, 3>& contacts, double mass_kg,
                            const RegionSettings& settings, SupportRegion& region) noexcept;

/// One LP of the iterative projection, exposed for tests: maximise dᵀc (d: 2, need not be unit). On kOptimal
/// writes the maximiser c (2, m) and the forces (W, N).
LpStatus solve_region_lp(const std::array<RegionContact, 3>& contacts, double mass_kg, const RegionSettings& settings,
                         const Vec2& d, Vec2& c, std::array<Vec3, 3>& forces_W) noexcept;

}  // namespace steepwalk::gait
