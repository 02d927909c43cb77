#pragma once
// Affine and projective transforms as 4x4 double matrices.

#include <optional>

#include "coons/kernel/aabb.h"
#include "coons/kernel/math.h"

namespace coons::kernel {

/// A 4x4 transform in double precision acting on column vectors (p' = M p).
/// Immutable value type; composition with operator* applies the right operand first.
class Transform {
 public:
  /// The identity.
  Transform() = default;
  /// Wraps a matrix (GLM column-major: m[col][row]).
  explicit Transform(const Mat4& m) : m_(m) {}

  static Transform Translate(const Vec3& t);
  static Transform Scale(const Vec3& s);
  /// OpenSCAD rotate([ax, ay, az]): about X, then Y, then Z, angles in degrees.
  static Transform RotateEuler(const Vec3& degrees);
  /// Rotation by `degrees` about `axis` (any length > 0; a zero axis gives the identity,
  /// as OpenSCAD does).
  static Transform RotateAxis(double degrees, const Vec3& axis);
  /// Reflection through the plane through the origin with normal `normal`. A zero normal
  /// gives the identity (OpenSCAD's behaviour).
  static Transform Mirror(const Vec3& normal);
  /// A matrix given row by row, as OpenSCAD's multmatrix writes it. Missing rows of a
  /// 3x4 input are taken from the identity by the caller.
  static Transform FromRows(const double rows[4][4]);

  const Mat4& matrix() const { return m_; }
  /// Element at row r, column c.
  double At(int r, int c) const { return m_[c][r]; }

  Transform operator*(const Transform& o) const { return Transform(m_ * o.m_); }
  bool operator==(const Transform& o) const { return m_ == o.m_; }

  /// Applies to a point (w = 1), with the projective divide when the last row is not (0,0,0,1).
  Vec3 ApplyPoint(const Vec3& p) const;
  /// Applies the linear part to a direction (w = 0).
  Vec3 ApplyVector(const Vec3& v) const;
  /// Transforms a surface normal by the inverse transpose of the linear part (not normalized).
  Vec3 ApplyNormal(const Vec3& n) const;
  /// Box containing the image of `b` (the transformed eight corners).
  AABB ApplyBox(const AABB& b) const;

  /// The inverse, or nullopt if the matrix is singular (|det| <= 1e-300 or not finite).
  std::optional<Transform> Inverse() const;
  /// Inverse transpose of the upper-left 3x3 block, for normals. Precondition: invertible.
  Mat3 NormalMatrix() const;
  /// Determinant of the upper-left 3x3 block.
  double LinearDeterminant() const;
  /// True when the transform turns the orientation of space (det < 0); triangle winding
  /// must then be reversed to keep faces outward.
  bool ReversesOrientation() const { return LinearDeterminant() < 0.0; }
  /// True when the last row is (0, 0, 0, 1).
  bool IsAffine() const;
  bool IsIdentity() const { return m_ == Mat4(1.0); }
  /// True when every entry is finite.
  bool IsFinite() const;

 private:
  Mat4 m_{1.0};
};

}  // namespace coons::kernel
