// steepwalk::sim spatial algebra — the small, fixed-size 6-vector toolkit the multibody algorithms use
// (Featherstone, "Rigid Body Dynamics Algorithms" (RBDA), 2008, ch. 2). Everything lives on the stack; nothing
// allocates.
//
// Conventions (RBDA's): a motion vector (twist, spatial acceleration) is m = [ω; v], a force vector (wrench,
// momentum) is f = [n; f], angular part first, both in the coordinates of one frame and referred to its origin.
// A Transform is the Plücker transform X from frame A to frame B, stored as (E, r): E = rotation of B's
// coordinates relative to A's (x_B = E x_A for free vectors) and r = B's origin in A coordinates, so
// X = [E 0; −E r× E] (RBDA eq. 2.24).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace steepwalk::sim {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

/// The cross-product matrix: skew(a) b = a × b.
[[nodiscard]] inline Mat3 skew(const Vec3& a) noexcept {
  Mat3 s;
  s << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return s;
}

/// v ×m (RBDA eq. 2.31): the spatial cross product of a velocity v with a motion vector m.
[[nodiscard]] inline Vec6 cross_motion(const Vec6& v, const Vec6& m) noexcept {
  const Vec3 w = v.head<3>();
  const Vec3 vl = v.tail<3>();
  Vec6 out;
  out.head<3>() = w.cross(m.head<3>());
  out.tail<3>() = w.cross(m.tail<3>()) + vl.cross(m.head<3>());
  return out;
}

/// v ×* f (RBDA eq. 2.32): the spatial cross product of a velocity v with a force vector f.
[[nodiscard]] inline Vec6 cross_force(const Vec6& v, const Vec6& f) noexcept {
  const Vec3 w = v.head<3>();
  const Vec3 vl = v.tail<3>();
  Vec6 out;
  out.head<3>() = w.cross(f.head<3>()) + vl.cross(f.tail<3>());
  out.tail<3>() = w.cross(f.tail<3>());
  return out;
}

/// Plücker transform from frame A to frame B (see the header comment).
struct Transform {
  Mat3 E = Mat3::Identity();  ///< B-from-A rotation of coordinates (3×3)
  Vec3 r = Vec3::Zero();      ///< B's origin in A coordinates (3, m)

  /// X m: a motion vector in A coordinates expressed in B.
  [[nodiscard]] Vec6 apply_motion(const Vec6& m) const noexcept {
    Vec6 out;
    out.head<3>() = E * m.head<3>();
    out.tail<3>() = E * (m.tail<3>() - r.cross(m.head<3>()));
    return out;
  }
  /// Xᵀ f: a force vector in B coordinates expressed in A (the child-to-parent force transform).
  [[nodiscard]] Vec6 apply_transpose_force(const Vec6& f) const noexcept {
    Vec6 out;
    const Vec3 f_A = E.transpose() * f.tail<3>();
    out.head<3>() = E.transpose() * f.head<3>() + r.cross(f_A);
    out.tail<3>() = f_A;
    return out;
  }
  /// Xᵀ F: each column of a 6×k block of force vectors (B) expressed in A.
  template <int Cols>
  [[nodiscard]] Eigen::Matrix<double, 6, Cols> apply_transpose_force(
      const Eigen::Matrix<double, 6, Cols>& F) const noexcept {
    Eigen::Matrix<double, 6, Cols> out;
    for (int c = 0; c < Cols; ++c) out.col(c) = apply_transpose_force(Vec6(F.col(c)));
    return out;
  }
  /// Xᵀ I X: a 6×6 (articulated or rigid) inertia in B coordinates expressed in A. Block form: with
  /// I' = blkdiag(Eᵀ) I blkdiag(E) = [A B; Bᵀ C] and X = blkdiag(E)·[1 0; −r× 1], the result is
  /// [A + r×Bᵀ − (B + r×C) r×, B + r×C; Bᵀ − C r×, C].
  [[nodiscard]] Mat6 transform_inertia_to_parent(const Mat6& I) const noexcept {
    // Every product is a fixed-size lazy (coefficient-wise, fully unrolled) product on named 3×3 temporaries:
    // nested products of blocks otherwise go through Eigen's general small-matrix product kernel, which costs
    // several times more here (this is the inner loop of the simulator's ABA). The products with r× are taken
    // column by column as cross products: (r× M).col(j) = r × M.col(j) and M r× = −(r× Mᵀ)ᵀ. (No named copy of
    // Eᵀ: g++ 12 -O1 reports a false -Wmaybe-uninitialized on it.)
    const Mat3 IA = I.topLeftCorner<3, 3>();
    const Mat3 IB = I.topRightCorner<3, 3>();
    const Mat3 IC = I.bottomRightCorner<3, 3>();
    const Mat3 A = E.transpose().lazyProduct(Mat3(IA.lazyProduct(E)));
    const Mat3 B = E.transpose().lazyProduct(Mat3(IB.lazyProduct(E)));
    const Mat3 C = E.transpose().lazyProduct(Mat3(IC.lazyProduct(E)));
    Mat3 B2 = B;  // B + r× C
    for (int j = 0; j < 3; ++j) B2.col(j) += r.cross(C.col(j));
    Mat3 top_left = A;  // A + r× Bᵀ − B2 r× = A + r× Bᵀ + (r× B2ᵀ)ᵀ
    for (int j = 0; j < 3; ++j) {
      top_left.col(j) += r.cross(Vec3(B.row(j).transpose()));
      top_left.row(j) += r.cross(Vec3(B2.row(j).transpose())).transpose();
    }
    Mat6 out;
    out.topLeftCorner<3, 3>() = top_left;
    out.topRightCorner<3, 3>() = B2;
    out.bottomLeftCorner<3, 3>() = B2.transpose();
    out.bottomRightCorner<3, 3>() = C;
    return out;
  }
  /// The 6×6 matrix X (for tests and the CRBA's rarely used paths).
  [[nodiscard]] Mat6 matrix() const noexcept {
    Mat6 X = Mat6::Zero();
    X.topLeftCorner<3, 3>() = E;
    X.bottomRightCorner<3, 3>() = E;
    X.bottomLeftCorner<3, 3>() = -E * skew(r);
    return X;
  }
};

/// Rigid-body spatial inertia about the body-frame origin in body coordinates (RBDA eq. 2.63):
/// I = [Ī  m c×; −m c×  m 1] with Ī = I_c − m c× c× (the rotational inertia about the origin).
[[nodiscard]] inline Mat6 spatial_inertia(double mass, const Vec3& com, const Mat3& inertia_com) noexcept {
  const Mat3 cx = skew(com);
  Mat6 I;
  I.topLeftCorner<3, 3>() = inertia_com - mass * cx * cx;
  I.topRightCorner<3, 3>() = mass * cx;
  I.bottomLeftCorner<3, 3>() = -mass * cx;
  I.bottomRightCorner<3, 3>() = mass * Mat3::Identity();
  return I;
}

/// A force vector in a body frame of world pose (R_WA, p_WA) re-expressed in world coordinates about the world
/// origin (the dual of the motion transform).
[[nodiscard]] inline Vec6 force_to_world(const Mat3& R_WA, const Vec3& p_WA, const Vec6& f_A) noexcept {
  Vec6 out;
  const Vec3 f_W = R_WA * f_A.tail<3>();
  out.head<3>() = R_WA * f_A.head<3>() + p_WA.cross(f_W);
  out.tail<3>() = f_W;
  return out;
}

}  // namespace steepwalk::sim
