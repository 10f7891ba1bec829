// Bretl & Lall's iterative projection of the static-equilibrium region (support_region.hpp).
#include <steepwalk/gait/support_region.hpp>

#include <steepwalk/gait/support_geometry.hpp>

#include <steepwalk/control/grf_optimizer.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace steepwalk::gait {
namespace {

constexpr int kGenerators = detail::kRegionGenerators;
constexpr int kLambda = detail::kRegionLambda;
constexpr int kStructural = detail::kRegionStructural;
constexpr int kRows = detail::kRegionRows;
constexpr int kCols = detail::kRegionCols;
constexpr int kRhs = kCols - 1;
constexpr double kPivotTolerance = 1e-10;
constexpr double kFeasibilityTolerance = 1e-9;  // phase-1 optimum (scaled units: forces / (m g))
constexpr int kMaxPivots = 500;

using Tableau = Eigen::Matrix<double, kRows + 1, kCols>;

// Dense two-phase simplex on a tableau [A | I | b; r | z] with Bland's rule (no cycling). Minimises cᵀx.
class Simplex {
 public:
  Simplex(const Eigen::Matrix<double, kRows, kStructural>& A, const Eigen::Matrix<double, kRows, 1>& b) noexcept {
    T_.setZero();
    for (int i = 0; i < kRows; ++i) {
      const double s = b[i] < 0.0 ? -1.0 : 1.0;  // rows with b ≥ 0 so that the artificials start feasible
      T_.row(i).head<kStructural>() = s * A.row(i);
      T_(i, kStructural + i) = 1.0;
      T_(i, kRhs) = s * b[i];
      basis_[static_cast<std::size_t>(i)] = kStructural + i;
    }
  }

  /// From the tableau and basis phase 1 left (a feasible basis of A x = b, x ≥ 0).
  Simplex(const Tableau& T, const std::array<int, kRows>& basis) noexcept : T_(T), basis_(basis) {}

  /// Phase 1: a feasible basis (minimise the sum of the artificials), then the artificials at zero driven out.
  LpStatus phase1() noexcept {
    T_.row(kRows).setZero();
    for (int i = 0; i < kRows; ++i) {
      T_.row(kRows).head<kStructural>() -= T_.row(i).head<kStructural>();
      T_(kRows, kRhs) -= T_(i, kRhs);
    }
    const LpStatus st = iterate(kStructural + kRows);
    if (st != LpStatus::kOptimal) return st;
    if (-T_(kRows, kRhs) > kFeasibilityTolerance) return LpStatus::kInfeasible;
    // Drive artificials (at zero) out of the basis; a row with no structural pivot is redundant and stays.
    for (int i = 0; i < kRows; ++i) {
      if (basis_[static_cast<std::size_t>(i)] < kStructural) continue;
      for (int j = 0; j < kStructural; ++j) {
        if (std::abs(T_(i, j)) > 1e-8) {
          pivot(i, j);
          break;
        }
      }
    }
    return LpStatus::kOptimal;
  }

  /// Phase 2 from phase 1's basis: minimise cᵀx; artificials may not re-enter.
  LpStatus phase2(const Eigen::Matrix<double, kStructural, 1>& c) noexcept {
    T_.row(kRows).setZero();
    T_.row(kRows).head<kStructural>() = c.transpose();
    for (int i = 0; i < kRows; ++i) {
      const int bj = basis_[static_cast<std::size_t>(i)];
      const double cb = bj < kStructural ? c[bj] : 0.0;
      if (cb != 0.0) T_.row(kRows) -= cb * T_.row(i);
    }
    return iterate(kStructural);
  }

  [[nodiscard]] const Tableau& tableau() const noexcept { return T_; }
  [[nodiscard]] const std::array<int, kRows>& basis() const noexcept { return basis_; }

  /// Value of structural variable j in the current basic solution.
  void solution(Eigen::Matrix<double, kStructural, 1>& x) const noexcept {
    x.setZero();
    for (int i = 0; i < kRows; ++i) {
      const int bj = basis_[static_cast<std::size_t>(i)];
      if (bj < kStructural) x[bj] = T_(i, kRhs);
    }
  }

 private:
  LpStatus iterate(int entering_limit) noexcept {
    for (int it = 0; it < kMaxPivots; ++it) {
      int e = -1;
      for (int j = 0; j < entering_limit; ++j) {
        if (T_(kRows, j) < -kPivotTolerance) {
          e = j;  // Bland: the first improving column
          break;
        }
      }
      if (e < 0) return LpStatus::kOptimal;
      int leave = -1;
      double best = std::numeric_limits<double>::infinity();
      for (int i = 0; i < kRows; ++i) {
        const double a = T_(i, e);
        if (a <= kPivotTolerance) continue;
        const double ratio = T_(i, kRhs) / a;
        const bool tie = leave >= 0 && std::abs(ratio - best) <= 1e-12;
        if ((!tie && ratio < best) ||
            (tie && basis_[static_cast<std::size_t>(i)] < basis_[static_cast<std::size_t>(leave)])) {
          best = std::min(best, ratio);
          leave = i;
        }
      }
      if (leave < 0) return LpStatus::kUnbounded;
      pivot(leave, e);
    }
    return LpStatus::kIterationLimit;
  }

  void pivot(int r, int c) noexcept {
    T_.row(r) /= T_(r, c);
    for (int i = 0; i <= kRows; ++i) {
      if (i == r) continue;
      const double f = T_(i, c);
      if (f != 0.0) T_.row(i) -= f * T_.row(r);
    }
    basis_[static_cast<std::size_t>(r)] = c;
  }

  Tableau T_;
  std::array<int, kRows> basis_{};
};

double cross2(const Vec2& a, const Vec2& b) noexcept { return a.x() * b.y() - a.y() * b.x(); }

using LpData = detail::RegionLp;

void build_lp(const std::array<RegionContact, 3>& contacts, double mass_kg, const RegionSettings& s,
              LpData& lp) noexcept {
  lp.phase1_done = false;
  lp.weight = mass_kg * 9.81;
  Vec3 mean = Vec3::Zero();
  for (const RegionContact& k : contacts) mean += k.p_W / 3.0;
  lp.p_mean = mean.head<2>();
  lp.A.setZero();
  lp.b.setZero();
  lp.b[2] = 1.0;  // Σ f = m g ẑ, forces scaled by 1/(m g)
  for (int i = 0; i < 3; ++i) {
    const RegionContact& k = contacts[static_cast<std::size_t>(i)];
    Vec3 t1, t2;
    control::contact_tangents(k.normal_W, s.walk_direction_W, t1, t2);
    const double mu = control::pyramid_mu(k.mu, s.pyramid);
    const Vec3 r = k.p_W - mean;  // moments about the contacts' mean keep the numbers small
    const std::array<Vec3, kGenerators> edges = control::pyramid_edges(k.normal_W, t1, t2, mu, s.pyramid);
    for (int j = 0; j < kGenerators; ++j) {
      const Vec3& g = edges[static_cast<std::size_t>(j)];  // pyramid edge, nᵀg = 1 (the controller's own pyramid)
      lp.g[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] = g;
      const int col = kGenerators * i + j;
      const Vec3 m = r.cross(g);
      lp.A.block<3, 1>(0, col) = g;
      lp.A(3, col) = m.z();
      lp.A(4 + i, col) = 1.0;
      lp.A(7 + i, col) = 1.0;
      // Σ r × f = (c − p̄) × (m g ẑ) = m g ((c − p̄)_y, −(c − p̄)_x, 0).
      lp.C(0, col) = -m.y();
      lp.C(1, col) = m.x();
    }
    lp.A(4 + i, kLambda + i) = 1.0;       // Σλ + s = f_max
    lp.A(7 + i, kLambda + 3 + i) = -1.0;  // Σλ − s = f_min
    lp.b[4 + i] = k.f_max_N / lp.weight;
    lp.b[7 + i] = k.f_min_N / lp.weight;
  }
}

// Phase 1 of the region's LPs, kept in lp (it does not depend on the direction).
void prepare_lp(LpData& lp) noexcept {
  if (lp.phase1_done) return;
  Simplex first(lp.A, lp.b);
  lp.phase1_status = static_cast<int>(first.phase1());
  lp.phase1_tableau = first.tableau();
  lp.phase1_basis = first.basis();
  lp.phase1_done = true;
}

// max dᵀc over the region's LP: phase 2 from the kept phase 1 (run first if it was not).
LpStatus solve_lp(LpData& lp, const Vec2& d, Vec2& c, std::array<Vec3, 3>& forces_W) noexcept {
  Eigen::Matrix<double, kStructural, 1> cost = Eigen::Matrix<double, kStructural, 1>::Zero();
  cost.head<kLambda>() = -(d.transpose() * lp.C).transpose();  // maximise dᵀc
  prepare_lp(lp);
  if (lp.phase1_status != static_cast<int>(LpStatus::kOptimal)) return static_cast<LpStatus>(lp.phase1_status);
  Simplex simplex(lp.phase1_tableau, lp.phase1_basis);
  const LpStatus st = simplex.phase2(cost);
  if (st != LpStatus::kOptimal) return st;
  Eigen::Matrix<double, kStructural, 1> x;
  simplex.solution(x);
  c = lp.p_mean + lp.C * x.head<kLambda>();
  for (int i = 0; i < 3; ++i) {
    Vec3 f = Vec3::Zero();
    for (int j = 0; j < kGenerators; ++j)
      f += x[kGenerators * i + j] * lp.g[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
    forces_W[static_cast<std::size_t>(i)] = lp.weight * f;
  }
  return LpStatus::kOptimal;
}

double polygon_area(const std::array<Vec2, kMaxRegionVertices>& v, int n) noexcept {
  double a = 0.0;
  for (int i = 0; i < n; ++i) a += cross2(v[static_cast<std::size_t>(i)], v[static_cast<std::size_t>((i + 1) % n)]);
  return 0.5 * a;
}

}  // namespace

double SupportRegion::inside_margin(const Vec2& p) const noexcept {
  // SW-GAIT-030: the margin of support_geometry.hpp, the text verification/ compiles on CGAL's exact numbers.
  std::array<geometry::Point2<double>, kMaxRegionVertices> v{};
  const int n = std::clamp(num_vertices, 0, kMaxRegionVertices);
  for (int i = 0; i < n; ++i)
    v[static_cast<std::size_t>(i)] = {vertex[static_cast<std::size_t>(i)].x(), vertex[static_cast<std::size_t>(i)].y()};
  return geometry::margin(
      v.data(), n, geometry::Point2<double>{p.x(), p.y()}, kMinRegionEdgeLength2, [](double x) { return std::sqrt(x); },
      -std::numeric_limits<double>::infinity());
}

Vec2 SupportRegion::centroid() const noexcept {
  Vec2 mean = Vec2::Zero();
  if (num_vertices == 0) return mean;
  for (int i = 0; i < num_vertices; ++i) mean += vertex[static_cast<std::size_t>(i)] / num_vertices;
  double a = 0.0;
  Vec2 c = Vec2::Zero();
  for (int i = 0; i < num_vertices; ++i) {
    const Vec2 p = vertex[static_cast<std::size_t>(i)] - mean;
    const Vec2 q = vertex[static_cast<std::size_t>((i + 1) % num_vertices)] - mean;
    const double w = cross2(p, q);
    a += w;
    c += w * (p + q);
  }
  if (std::abs(a) < 1e-12) return mean;
  return mean + c / (3.0 * a);
}

LpStatus solve_region_lp(const std::array<RegionContact, 3>& contacts, double mass_kg, const RegionSettings& settings,
                         const Vec2& d, Vec2& c, std::array<Vec3, 3>& forces_W) noexcept {
  LpData lp;
  build_lp(contacts, mass_kg, settings, lp);
  return solve_lp(lp, d, c, forces_W);
}

void RegionProjection::begin(const std::array<RegionContact, 3>& contacts, double mass_kg,
                             const RegionSettings& settings) noexcept {
  region_ = SupportRegion{};
  settings_ = settings;
  build_lp(contacts, mass_kg, settings, lp_);
  max_vertices_ = std::clamp(settings.max_vertices, 3, kMaxRegionVertices);
  n_ = 0;
  stage_ = Stage::kInitial;
}

double RegionProjection::gap_of_edge(int i) const noexcept {
  const std::size_t a = static_cast<std::size_t>(i);
  const std::size_t b = static_cast<std::size_t>((i + 1) % n_);
  const Vec2 e = region_.vertex[b] - region_.vertex[a];
  if (exact_[a] || e.norm() < 1e-7) return 0.0;
  // Corner of the outer polygon: the supporting lines at a and b meet at X.
  const double det = cross2(dir_[a], dir_[b]);
  if (det < 1e-12) return std::numeric_limits<double>::infinity();  // ≥ 180° between them: unknown, refine
  const Vec2 X((support_[a] * dir_[b].y() - support_[b] * dir_[a].y()) / det,
               (dir_[a].x() * support_[b] - dir_[b].x() * support_[a]) / det);
  return std::max(0.0, 0.5 * cross2(X - region_.vertex[a], e));  // X lies right of the CCW edge
}

bool RegionProjection::step() noexcept {
  if (stage_ == Stage::kInitial && !lp_.phase1_done) {
    prepare_lp(lp_);  // a step of its own: phase 1 costs about as much as a whole LP's phase 2
    return true;
  }
  if (stage_ == Stage::kInitial) {
    // Three LPs 120° apart give the first (inner) triangle.
    const double angle = 2.0 * std::numbers::pi * n_ / 3.0;
    const Vec2 d(std::cos(angle), std::sin(angle));
    Vec2 c;
    std::array<Vec3, 3> f;
    const LpStatus st = solve_lp(lp_, d, c, f);
    ++region_.lp_solves;
    region_.last_lp_status = st;
    if (st != LpStatus::kOptimal) {  // infeasible: no region (valid stays false)
      stage_ = Stage::kDone;
      return false;
    }
    const std::size_t k = static_cast<std::size_t>(n_);
    region_.vertex[k] = c;
    region_.vertex_forces_W[k] = f;
    dir_[k] = d;
    support_[k] = d.dot(c);
    exact_[k] = false;
    if (++n_ == 3) stage_ = Stage::kRefine;
    return true;
  }
  if (stage_ != Stage::kRefine) return false;
  // Refinement: one LP along the outward normal of the edge with the largest gap to the outer polygon.
  if (n_ >= max_vertices_) {
    finish();
    return false;
  }
  double total_gap = 0.0;
  double worst = -1.0;
  int worst_edge = -1;
  for (int i = 0; i < n_; ++i) {
    const double g = gap_of_edge(i);
    total_gap += g;
    if (g > worst) {
      worst = g;
      worst_edge = i;
    }
  }
  if (total_gap <= settings_.area_tolerance_m2 || worst <= 0.0) {
    finish();
    return false;
  }
  const std::size_t a = static_cast<std::size_t>(worst_edge);
  const std::size_t b = static_cast<std::size_t>((worst_edge + 1) % n_);
  const Vec2 e = region_.vertex[b] - region_.vertex[a];
  const Vec2 d = Vec2(e.y(), -e.x()).normalized();  // outward normal of a CCW edge
  Vec2 c;
  std::array<Vec3, 3> f;
  const LpStatus st = solve_lp(lp_, d, c, f);
  ++region_.lp_solves;
  region_.last_lp_status = st;
  if (st != LpStatus::kOptimal) {
    finish();
    return false;
  }
  if (d.dot(c) <= d.dot(region_.vertex[a]) + 1e-7) {
    exact_[a] = true;  // the edge lies on the boundary
    return true;
  }
  // Insert the new vertex after a.
  for (int i = n_; i > worst_edge + 1; --i) {
    const std::size_t u = static_cast<std::size_t>(i);
    region_.vertex[u] = region_.vertex[u - 1];
    region_.vertex_forces_W[u] = region_.vertex_forces_W[u - 1];
    dir_[u] = dir_[u - 1];
    support_[u] = support_[u - 1];
    exact_[u] = exact_[u - 1];
  }
  const std::size_t k = static_cast<std::size_t>(worst_edge + 1);
  region_.vertex[k] = c;
  region_.vertex_forces_W[k] = f;
  dir_[k] = d;
  support_[k] = d.dot(c);
  exact_[k] = false;
  exact_[a] = false;
  ++n_;
  return true;
}

void RegionProjection::finish() noexcept {
  int n = n_;
  double gap = 0.0;
  for (int i = 0; i < n; ++i) {
    const double g = gap_of_edge(i);
    gap += std::isfinite(g) ? g : 0.0;
  }
  // Drop repeated and collinear vertices (an LP along an exact edge's normal may return a point inside the edge),
  // so that every edge of the result is a true edge of the polygon.
  for (int i = 0; n > 3 && i < n;) {
    const Vec2& prev = region_.vertex[static_cast<std::size_t>((i + n - 1) % n)];
    const Vec2& cur = region_.vertex[static_cast<std::size_t>(i)];
    const Vec2& next = region_.vertex[static_cast<std::size_t>((i + 1) % n)];
    const Vec2 chord = next - prev;
    const double len = chord.norm();
    const bool redundant =
        (cur - prev).norm() < 1e-7 || (len > 1e-9 && std::abs(cross2(chord, cur - prev)) / len < 1e-6);
    if (!redundant) {
      ++i;
      continue;
    }
    for (int k = i; k + 1 < n; ++k) {
      region_.vertex[static_cast<std::size_t>(k)] = region_.vertex[static_cast<std::size_t>(k + 1)];
      region_.vertex_forces_W[static_cast<std::size_t>(k)] = region_.vertex_forces_W[static_cast<std::size_t>(k + 1)];
    }
    --n;
  }
  region_.num_vertices = n;
  region_.valid = true;
  region_.inner_area_m2 = polygon_area(region_.vertex, n);
  region_.outer_area_m2 = region_.inner_area_m2 + gap;
  stage_ = Stage::kDone;
}

bool compute_support_region(const std::array<RegionContact, 3>& contacts, double mass_kg,
                            const RegionSettings& settings, SupportRegion& region) noexcept {
  RegionProjection projection;
  projection.begin(contacts, mass_kg, settings);
  while (projection.step()) {
  }
  region = projection.region();
  return region.valid;
}

}  // namespace steepwalk::gait
