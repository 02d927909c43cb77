#include "coons/kernel/transform.h"

#include <cmath>

namespace coons::kernel {

Transform Transform::Translate(const Vec3& t) {
  Mat4 m(1.0);
  m[3] = Vec4(t, 1.0);
  return Transform(m);
}

Transform Transform::Scale(const Vec3& s) {
  Mat4 m(1.0);
  m[0][0] = s.x;
  m[1][1] = s.y;
  m[2][2] = s.z;
  return Transform(m);
}

namespace {
// Rotation matrices built from degree-exact sin/cos so that rotate(90) is exact.
Mat4 RotX(double a) {
  double c = CosDegrees(a), s = SinDegrees(a);
  Mat4 m(1.0);
  m[1][1] = c;
  m[2][1] = -s;
  m[1][2] = s;
  m[2][2] = c;
  return m;
}
Mat4 RotY(double a) {
  double c = CosDegrees(a), s = SinDegrees(a);
  Mat4 m(1.0);
  m[0][0] = c;
  m[2][0] = s;
  m[0][2] = -s;
  m[2][2] = c;
  return m;
}
Mat4 RotZ(double a) {
  double c = CosDegrees(a), s = SinDegrees(a);
  Mat4 m(1.0);
  m[0][0] = c;
  m[1][0] = -s;
  m[0][1] = s;
  m[1][1] = c;
  return m;
}
}  // namespace

Transform Transform::RotateEuler(const Vec3& d) {
  return Transform(RotZ(d.z) * RotY(d.y) * RotX(d.x));
}

Transform Transform::RotateAxis(double degrees, const Vec3& axis) {
  double len = glm::length(axis);
  if (!(len > 0.0) || !std::isfinite(len)) return Transform();
  Vec3 u = axis / len;
  double c = CosDegrees(degrees), s = SinDegrees(degrees), t = 1.0 - c;
  Mat4 m(1.0);
  // Row r, column c stored at m[c][r].
  m[0][0] = t * u.x * u.x + c;
  m[1][0] = t * u.x * u.y - s * u.z;
  m[2][0] = t * u.x * u.z + s * u.y;
  m[0][1] = t * u.x * u.y + s * u.z;
  m[1][1] = t * u.y * u.y + c;
  m[2][1] = t * u.y * u.z - s * u.x;
  m[0][2] = t * u.x * u.z - s * u.y;
  m[1][2] = t * u.y * u.z + s * u.x;
  m[2][2] = t * u.z * u.z + c;
  return Transform(m);
}

Transform Transform::Mirror(const Vec3& normal) {
  double len2 = glm::dot(normal, normal);
  if (!(len2 > 0.0) || !std::isfinite(len2)) return Transform();
  Vec3 n = normal / std::sqrt(len2);
  Mat4 m(1.0);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m[c][r] = (r == c ? 1.0 : 0.0) - 2.0 * n[r] * n[c];
  return Transform(m);
}

Transform Transform::FromRows(const double rows[4][4]) {
  Mat4 m;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m[c][r] = rows[r][c];
  return Transform(m);
}

Vec3 Transform::ApplyPoint(const Vec3& p) const {
  Vec4 q = m_ * Vec4(p, 1.0);
  if (q.w != 1.0 && q.w != 0.0) return Vec3(q) / q.w;
  return Vec3(q);
}

Vec3 Transform::ApplyVector(const Vec3& v) const { return Mat3(m_) * v; }

Vec3 Transform::ApplyNormal(const Vec3& n) const { return NormalMatrix() * n; }

AABB Transform::ApplyBox(const AABB& b) const {
  AABB out;
  if (b.Empty()) return out;
  for (int i = 0; i < 8; ++i) {
    Vec3 p((i & 1) ? b.max.x : b.min.x, (i & 2) ? b.max.y : b.min.y, (i & 4) ? b.max.z : b.min.z);
    out.Extend(ApplyPoint(p));
  }
  return out;
}

std::optional<Transform> Transform::Inverse() const {
  double det = glm::determinant(m_);
  if (!std::isfinite(det) || std::abs(det) <= 1e-300) return std::nullopt;
  return Transform(glm::inverse(m_));
}

Mat3 Transform::NormalMatrix() const { return glm::transpose(glm::inverse(Mat3(m_))); }

double Transform::LinearDeterminant() const { return glm::determinant(Mat3(m_)); }

bool Transform::IsAffine() const {
  return m_[0][3] == 0.0 && m_[1][3] == 0.0 && m_[2][3] == 0.0 && m_[3][3] == 1.0;
}

bool Transform::IsFinite() const {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (!std::isfinite(m_[c][r])) return false;
  return true;
}

}  // namespace coons::kernel
