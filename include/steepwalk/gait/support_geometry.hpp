// steepwalk::gait support geometry — the plane geometry of the support region and the CoM margins (paper Sec. 3.1,
// Fig. 10), written once on a scalar type T: the core compiles it on double, verification/ on CGAL's exact number
// types (SW-GAIT-030, SW-VER-010), so that every decision the walk takes from it can be rechecked exactly.
//
// What needs only a field (+, −, ×, /, comparisons: exact on CGAL's Exact_predicates_exact_constructions_kernel):
// the projection on the plane orthogonal to gravity, orientation, the largest edge of a triangle, strict
// point-in-polygon, the signed squared distance to the nearest edge. What needs a square root (double, or CGAL's
// ..._kernel_with_sqrt): the signed distance itself and the CoM target at d from the largest edge's midpoint; the
// root is a parameter (a callable), so the same text serves both.
//
// Polygons are convex, counter-clockwise (interior on the left of every edge), n ≥ 3 vertices. Edges whose squared
// length is at most `min_edge_length2` are skipped (repeated vertices of the iterative projection); a polygon with
// fewer than 3 edges left has no interior (margin −∞ in double; `has_interior` false).
//
// Header-only and allocation-free; every function is noexcept when T's operations are.
#pragma once

#include <array>
#include <cstddef>

namespace steepwalk::gait::geometry {

template <class T>
struct Point2 {
  T x{};
  T y{};
};

template <class T>
struct Point3 {
  T x{};
  T y{};
  T z{};
};

/// Projection on the plane orthogonal to gravity (g along −z of W): the horizontal coordinates. Exact in any field.
template <class T>
[[nodiscard]] Point2<T> project(const Point3<T>& p) {
  return {p.x, p.y};
}

/// (b − a) × (p − a): > 0 when p is left of the directed line a → b (twice the signed area of a, b, p).
template <class T>
[[nodiscard]] T cross(const Point2<T>& a, const Point2<T>& b, const Point2<T>& p) {
  const T ex = b.x - a.x, ey = b.y - a.y;
  const T wx = p.x - a.x, wy = p.y - a.y;
  return ex * wy - ey * wx;
}

template <class T>
[[nodiscard]] T squared_length(const Point2<T>& a, const Point2<T>& b) {
  const T ex = b.x - a.x, ey = b.y - a.y;
  return ex * ex + ey * ey;
}

/// −1, 0, +1.
template <class T>
[[nodiscard]] int sign(const T& v) {
  const T zero(0);
  return v > zero ? 1 : (v < zero ? -1 : 0);
}

/// Index i of the largest edge (v_i, v_{i+1 mod 3}) of a triangle, by squared length; a tie keeps the lower index.
template <class T>
[[nodiscard]] int largest_edge(const std::array<Point2<T>, 3>& v) {
  int best = 0;
  T best_len2 = squared_length(v[0], v[1]);
  for (int i = 1; i < 3; ++i) {
    const T len2 = squared_length(v[static_cast<std::size_t>(i)], v[static_cast<std::size_t>((i + 1) % 3)]);
    if (len2 > best_len2) {
      best_len2 = len2;
      best = i;
    }
  }
  return best;
}

/// The triangle's vertices in counter-clockwise order (a clockwise one has its last two swapped); a degenerate one
/// (collinear) is returned as given.
template <class T>
[[nodiscard]] std::array<Point2<T>, 3> counter_clockwise(const std::array<Point2<T>, 3>& v) {
  if (cross(v[0], v[1], v[2]) < T(0)) return {v[0], v[2], v[1]};
  return v;
}

/// Number of edges of the polygon longer than the threshold.
template <class T>
[[nodiscard]] int proper_edges(const Point2<T>* v, int n, const T& min_edge_length2) {
  int edges = 0;
  for (int i = 0; i < n; ++i)
    if (squared_length(v[i], v[(i + 1) % n]) > min_edge_length2) ++edges;
  return edges;
}

template <class T>
[[nodiscard]] bool has_interior(const Point2<T>* v, int n, const T& min_edge_length2) {
  return proper_edges(v, n, min_edge_length2) >= 3;
}

/// Calls f(c, ℓ²) for every proper edge a → b in order (ℓ² = squared_length(a, b) > min_edge_length2, c =
/// cross(a, b, p)); stops at the first edge for which f returns false and returns false, else true.
template <class T, class F>
bool for_each_proper_edge(const Point2<T>* v, int n, const Point2<T>& p, const T& min_edge_length2, F&& f) {
  for (int i = 0; i < n; ++i) {
    const Point2<T>& a = v[i];
    const Point2<T>& b = v[(i + 1) % n];
    const T len2 = squared_length(a, b);
    if (len2 <= min_edge_length2) continue;
    if (!f(cross(a, b, p), len2)) return false;
  }
  return true;
}

/// p strictly inside the convex CCW polygon: strictly left of every proper edge (false without an interior).
template <class T>
[[nodiscard]] bool strictly_inside(const Point2<T>* v, int n, const Point2<T>& p, const T& min_edge_length2) {
  return has_interior(v, n, min_edge_length2) &&
         for_each_proper_edge(v, n, p, min_edge_length2, [](const T& c, const T&) { return c > T(0); });
}

/// sgn(m)·m² of the signed distance m of p from the nearest edge line (> 0 inside), as min over the proper edges of
/// sgn(c_i)·c_i² / ℓ_i² (c_i = cross, ℓ_i the edge length): the same order as the margins, without a root.
/// Precondition: has_interior().
template <class T>
[[nodiscard]] T signed_squared_margin(const Point2<T>* v, int n, const Point2<T>& p, const T& min_edge_length2) {
  bool first = true;
  T best(0);
  for_each_proper_edge(v, n, p, min_edge_length2, [&](const T& c, const T& len2) {
    const T s = (c < T(0) ? -(c * c) : c * c) / len2;
    if (first || s < best) best = s;
    first = false;
    return true;
  });
  return best;
}

/// p at distance at least d (≥ 0) inside the polygon from every proper edge line: exact in a field.
template <class T>
[[nodiscard]] bool margin_at_least(const Point2<T>* v, int n, const Point2<T>& p, const T& d,
                                   const T& min_edge_length2) {
  return has_interior(v, n, min_edge_length2) &&
         for_each_proper_edge(v, n, p, min_edge_length2,
                              [&](const T& c, const T& len2) { return !(c < T(0) || c * c < d * d * len2); });
}

/// Signed distance of p from the nearest proper edge line (> 0 inside): min_i c_i / √(ℓ_i²). `root` is the square
/// root of T (std::sqrt for double). `no_interior` is returned when the polygon has none.
template <class T, class Root>
[[nodiscard]] T margin(const Point2<T>* v, int n, const Point2<T>& p, const T& min_edge_length2, Root root,
                       const T& no_interior) {
  int edges = 0;
  T best(0);
  for_each_proper_edge(v, n, p, min_edge_length2, [&](const T& c, const T& len2) {
    const T m = c / root(len2);
    if (edges == 0 || m < best) best = m;
    ++edges;
    return true;
  });
  return edges >= 3 ? best : no_interior;
}

/// The CoM target of Fig. 10 / Sec. 3.1: at distance d from the midpoint of the triangle's largest edge, along that
/// edge's normal towards the opposite vertex (the feet in any order). A degenerate largest edge (length 0: all three
/// points equal) gives its midpoint.
template <class T, class Root>
[[nodiscard]] Point2<T> com_target(const std::array<Point2<T>, 3>& v, const T& d, Root root) {
  const int i = largest_edge(v);
  const Point2<T>& a = v[static_cast<std::size_t>(i)];
  const Point2<T>& b = v[static_cast<std::size_t>((i + 1) % 3)];
  const Point2<T>& opposite = v[static_cast<std::size_t>((i + 2) % 3)];
  const T len2 = squared_length(a, b);
  const T half(0.5);
  Point2<T> mid{half * (a.x + b.x), half * (a.y + b.y)};
  if (!(len2 > T(0))) return mid;
  const T len = root(len2);
  const T ex = (b.x - a.x) / len, ey = (b.y - a.y) / len;
  // Left normal (−e_y, e_x); the opposite vertex on the right flips it.
  const T s = cross(a, b, opposite) < T(0) ? T(-1) : T(1);
  mid.x = mid.x + d * (s * -ey);
  mid.y = mid.y + d * (s * ex);
  return mid;
}

}  // namespace steepwalk::gait::geometry
