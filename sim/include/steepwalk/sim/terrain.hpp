// steepwalk::sim terrain — the ground the simulated robot stands on: plane, inclined plane, V-groove, box step and
// height map. Each answers, for a point, the signed distance to its surface (positive in free space, negative
// inside the ground) and the outward unit normal, per surface "feature" (a groove has two walls; a box step has
// the ground and the box), so that the contact model keeps one friction anchor per (shape, feature) pair.
// Built once (validated, throws std::invalid_argument naming the value); query() is noexcept and allocation-free.
#pragma once

#include "steepwalk/sim/spatial.hpp"

#include <array>
#include <vector>

namespace steepwalk::sim {

inline constexpr int kMaxTerrainFeatures = 2;

/// One surface feature near a query point.
struct TerrainFeature {
  int feature = 0;              ///< 0 … kMaxTerrainFeatures−1, stable for a given surface
  double distance = 0.0;        ///< signed distance of the point from the surface, m (< 0: inside the ground)
  Vec3 normal_W = Vec3::UnitZ();  ///< outward unit normal of the surface at the nearest point
};

class Terrain {
 public:
  enum class Kind : int { kPlane = 0, kGroove = 1, kBoxStep = 2, kHeightMap = 3 };

  /// Horizontal ground z = height_m.
  static Terrain flat(double height_m = 0.0);
  /// The plane through point_W with outward unit normal normal_W (3; normalised here, must be non-zero).
  static Terrain plane(const Vec3& normal_W, const Vec3& point_W);
  /// A single slope through the origin rising towards +y: z = y·tan(angle), angle in [0°, 89°] (rad); its
  /// downhill direction is −y, its normal (0, −sin, cos). It is the groove's left wall extended to infinity.
  static Terrain inclined(double angle_rad);
  /// V-groove: walls z = |y|·tan θ on either side of the world x axis (the apex line), θ in [0°, 70°] (rad),
  /// for |x| ≤ length_m/2 (length ≥ 5 m); no ground beyond the ends. Feature 0: wall y > 0; 1: wall y < 0.
  static Terrain groove(double theta_rad, double length_m = 10.0);
  /// Flat ground z = 0 (feature 0) plus a box step (feature 1) x ∈ [x_start, x_start + length], |y| ≤ width/2,
  /// z ∈ [0, height]; all sizes in m, > 0.
  static Terrain box_step(double x_start_m, double length_m, double width_m, double height_m);
  /// Height field z = h(x, y), bilinear between samples heights[iy·nx + ix] at (x0 + ix·spacing, y0 + iy·spacing)
  /// (nx, ny ≥ 2, spacing > 0); clamped at the edges. The distance is the first-order (z − h)/√(1 + |∇h|²).
  static Terrain height_map(double x0_m, double y0_m, double spacing_m, int nx, int ny, std::vector<double> heights);

  [[nodiscard]] Kind kind() const noexcept { return kind_; }
  [[nodiscard]] double angle_rad() const noexcept { return angle_; }

  /// The features whose signed distance from p_W is below margin_m (≤ kMaxTerrainFeatures), written to out;
  /// returns their number.
  int query(const Vec3& p_W, double margin_m, std::array<TerrainFeature, kMaxTerrainFeatures>& out) const noexcept;

  /// Height of the top surface below/above (x, y) (for placing a robot): the largest surface z at (x, y).
  [[nodiscard]] double height(double x, double y) const noexcept;

 private:
  Terrain() = default;
  void height_map_eval(double x, double y, double& h, double& hx, double& hy) const noexcept;

  Kind kind_ = Kind::kPlane;
  Vec3 normal_ = Vec3::UnitZ();  // plane
  double offset_ = 0.0;          // plane: n·p = offset
  double angle_ = 0.0;           // groove/incline angle
  double sin_angle_ = 0.0;       // groove: sin and cos of angle_, made once (query() runs per sphere and substep)
  double cos_angle_ = 1.0;
  double length_ = 0.0;          // groove length; box length
  Vec3 box_min_ = Vec3::Zero();  // box step
  Vec3 box_max_ = Vec3::Zero();
  double x0_ = 0.0, y0_ = 0.0, spacing_ = 1.0;  // height map
  int nx_ = 0, ny_ = 0;
  std::vector<double> heights_;
};

}  // namespace steepwalk::sim
