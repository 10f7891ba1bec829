#include "steepwalk/sim/terrain.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace steepwalk::sim {
namespace {

[[noreturn]] void fail(const std::string& what) { throw std::invalid_argument("steepwalk::sim::Terrain: " + what); }
std::string deg(double rad) { return std::to_string(rad * 180.0 / std::numbers::pi) + " deg"; }

}  // namespace

Terrain Terrain::flat(double height_m) { return plane(Vec3::UnitZ(), Vec3(0.0, 0.0, height_m)); }

Terrain Terrain::plane(const Vec3& normal_W, const Vec3& point_W) {
  if (!normal_W.allFinite() || !point_W.allFinite() || normal_W.norm() < 1e-12)
    fail("plane needs a finite non-zero normal and a finite point");
  Terrain t;
  t.kind_ = Kind::kPlane;
  t.normal_ = normal_W.normalized();
  t.offset_ = t.normal_.dot(point_W);
  t.angle_ = std::acos(std::clamp(t.normal_.z(), -1.0, 1.0));
  return t;
}

Terrain Terrain::inclined(double angle_rad) {
  if (!std::isfinite(angle_rad) || angle_rad < 0.0 || angle_rad > 89.0 * std::numbers::pi / 180.0)
    fail("inclined angle must be in [0, 89] deg, got " + deg(angle_rad));
  return plane(Vec3(0.0, -std::sin(angle_rad), std::cos(angle_rad)), Vec3::Zero());
}

Terrain Terrain::groove(double theta_rad, double length_m) {
  if (!std::isfinite(theta_rad) || theta_rad < 0.0 || theta_rad > 70.0 * std::numbers::pi / 180.0 + 1e-12)
    fail("groove angle must be in [0, 70] deg, got " + deg(theta_rad));
  if (!std::isfinite(length_m) || length_m < 5.0)
    fail("groove length must be >= 5 m, got " + std::to_string(length_m));
  Terrain t;
  t.kind_ = Kind::kGroove;
  t.angle_ = theta_rad;
  t.sin_angle_ = std::sin(theta_rad);
  t.cos_angle_ = std::cos(theta_rad);
  t.length_ = length_m;
  return t;
}

Terrain Terrain::box_step(double x_start_m, double length_m, double width_m, double height_m) {
  if (!std::isfinite(x_start_m)) fail("box_step x_start must be finite");
  if (!std::isfinite(length_m) || length_m <= 0.0) fail("box_step length must be > 0, got " + std::to_string(length_m));
  if (!std::isfinite(width_m) || width_m <= 0.0) fail("box_step width must be > 0, got " + std::to_string(width_m));
  if (!std::isfinite(height_m) || height_m <= 0.0) fail("box_step height must be > 0, got " + std::to_string(height_m));
  Terrain t;
  t.kind_ = Kind::kBoxStep;
  t.box_min_ = Vec3(x_start_m, -0.5 * width_m, -1.0);  // the box reaches into the ground: no slit at z = 0
  t.box_max_ = Vec3(x_start_m + length_m, 0.5 * width_m, height_m);
  return t;
}

Terrain Terrain::height_map(double x0_m, double y0_m, double spacing_m, int nx, int ny, std::vector<double> heights) {
  if (!std::isfinite(x0_m) || !std::isfinite(y0_m)) fail("height_map origin must be finite");
  if (!std::isfinite(spacing_m) || spacing_m <= 0.0)
    fail("height_map spacing must be > 0, got " + std::to_string(spacing_m));
  if (nx < 2 || ny < 2) fail("height_map needs nx, ny >= 2, got " + std::to_string(nx) + " x " + std::to_string(ny));
  if (heights.size() != static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny))
    fail("height_map needs nx*ny = " + std::to_string(nx * ny) + " heights, got " + std::to_string(heights.size()));
  for (std::size_t k = 0; k < heights.size(); ++k)
    if (!std::isfinite(heights[k])) fail("height_map height " + std::to_string(k) + " is not finite");
  Terrain t;
  t.kind_ = Kind::kHeightMap;
  t.x0_ = x0_m;
  t.y0_ = y0_m;
  t.spacing_ = spacing_m;
  t.nx_ = nx;
  t.ny_ = ny;
  t.heights_ = std::move(heights);
  return t;
}

void Terrain::height_map_eval(double x, double y, double& h, double& hx, double& hy) const noexcept {
  const double gx = std::clamp((x - x0_) / spacing_, 0.0, static_cast<double>(nx_ - 1));
  const double gy = std::clamp((y - y0_) / spacing_, 0.0, static_cast<double>(ny_ - 1));
  const int ix = std::min(static_cast<int>(gx), nx_ - 2);
  const int iy = std::min(static_cast<int>(gy), ny_ - 2);
  const double fx = gx - ix;
  const double fy = gy - iy;
  const auto at = [&](int i, int j) { return heights_[static_cast<std::size_t>(j * nx_ + i)]; };
  const double h00 = at(ix, iy), h10 = at(ix + 1, iy), h01 = at(ix, iy + 1), h11 = at(ix + 1, iy + 1);
  h = (1 - fx) * (1 - fy) * h00 + fx * (1 - fy) * h10 + (1 - fx) * fy * h01 + fx * fy * h11;
  hx = ((1 - fy) * (h10 - h00) + fy * (h11 - h01)) / spacing_;
  hy = ((1 - fx) * (h01 - h00) + fx * (h11 - h10)) / spacing_;
}

int Terrain::query(const Vec3& p, double margin, std::array<TerrainFeature, kMaxTerrainFeatures>& out) const noexcept {
  int n = 0;
  switch (kind_) {
    case Kind::kPlane: {
      const double d = normal_.dot(p) - offset_;
      if (d < margin) out[n++] = {0, d, normal_};
      break;
    }
    case Kind::kGroove: {
      if (std::abs(p.x()) > 0.5 * length_) break;
      const double s = sin_angle_;
      const double c = cos_angle_;
      if (angle_ == 0.0) {
        if (p.z() < margin) out[n++] = {0, p.z(), Vec3::UnitZ()};
        break;
      }
      // Wall k is the half-plane of its side of the apex line; a point is tested against a wall when its
      // projection onto the wall's plane lies on that wall's side (so each wall acts as its own half-space).
      const Vec3 n0(0.0, -s, c);  // wall y > 0
      const Vec3 n1(0.0, s, c);   // wall y < 0
      const double d0 = n0.dot(p);
      const double d1 = n1.dot(p);
      if (d0 < margin && (p - d0 * n0).y() >= 0.0) out[n++] = {0, d0, n0};
      if (d1 < margin && (p - d1 * n1).y() <= 0.0) out[n++] = {1, d1, n1};
      break;
    }
    case Kind::kBoxStep: {
      if (p.z() < margin) out[n++] = {0, p.z(), Vec3::UnitZ()};
      const Vec3 lo = p - box_min_;
      const Vec3 hi = box_max_ - p;
      const Vec3 inside = lo.cwiseMin(hi);  // > 0 on every axis when inside the box
      if (inside.minCoeff() > 0.0) {
        // Inside: the nearest face gives the normal (the bottom face is under the ground, skip it).
        double depth = 1e300;
        Vec3 nrm = Vec3::Zero();
        for (int a = 0; a < 3; ++a) {
          if (hi[a] < depth) {
            depth = hi[a];
            nrm = Vec3::Unit(a);
          }
          if (a < 2 && lo[a] < depth) {
            depth = lo[a];
            nrm = -Vec3::Unit(a);
          }
        }
        out[n++] = {1, -depth, nrm};
      } else {
        const Vec3 closest = p.cwiseMax(box_min_).cwiseMin(box_max_);
        const Vec3 delta = p - closest;
        const double d = delta.norm();
        if (d < margin && d > 0.0) out[n++] = {1, d, delta / d};
      }
      break;
    }
    case Kind::kHeightMap: {
      double h = 0.0, hx = 0.0, hy = 0.0;
      height_map_eval(p.x(), p.y(), h, hx, hy);
      const double norm = std::sqrt(1.0 + hx * hx + hy * hy);
      const double d = (p.z() - h) / norm;
      if (d < margin) out[n++] = {0, d, Vec3(-hx, -hy, 1.0) / norm};
      break;
    }
  }
  return n;
}

double Terrain::height(double x, double y) const noexcept {
  switch (kind_) {
    case Kind::kPlane:
      if (std::abs(normal_.z()) < 1e-12) return 0.0;
      return (offset_ - normal_.x() * x - normal_.y() * y) / normal_.z();
    case Kind::kGroove:
      return std::abs(y) * std::tan(angle_);
    case Kind::kBoxStep:
      if (x >= box_min_.x() && x <= box_max_.x() && y >= box_min_.y() && y <= box_max_.y()) return box_max_.z();
      return 0.0;
    case Kind::kHeightMap: {
      double h = 0.0, hx = 0.0, hy = 0.0;
      height_map_eval(x, y, h, hx, hy);
      return h;
    }
  }
  return 0.0;
}

}  // namespace steepwalk::sim
