// Random vectors drawn in a defined order. The order in which a call's arguments are evaluated is unspecified:
// g++ evaluates Vec3(d(g), d(g), d(g)) right to left, clang++ left to right, so a seeded test that draws inside
// an argument list tests other cases under the other compiler. These draw z, then y, then x (then w): g++'s
// order, which the seeded tests were written and checked with.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace steepwalk::test {

/// (sx·d(g), sy·d(g), sz·d(g)) with the z component drawn first, then y, then x.
template <class Dist, class Gen>
Eigen::Vector3d draw_vec3(Dist& d, Gen& g, double sx = 1.0, double sy = 1.0, double sz = 1.0) {
  const double z = sz * d(g);
  const double y = sy * d(g);
  const double x = sx * d(g);
  return {x, y, z};
}

/// (sx·d(g), sy·d(g)) with y drawn first.
template <class Dist, class Gen>
Eigen::Vector2d draw_vec2(Dist& d, Gen& g, double sx = 1.0, double sy = 1.0) {
  const double y = sy * d(g);
  const double x = sx * d(g);
  return {x, y};
}

/// Quaternion (w, x, y, z) = (d(g), d(g), d(g), d(g)), not normalised: z drawn first, then y, x, w.
template <class Dist, class Gen>
Eigen::Quaterniond draw_quaternion(Dist& d, Gen& g) {
  const Eigen::Vector3d v = draw_vec3(d, g);
  const double w = d(g);
  return Eigen::Quaterniond(w, v.x(), v.y(), v.z());
}

}  // namespace steepwalk::test
