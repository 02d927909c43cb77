#include "coons/kernel/region2.h"

#include <algorithm>
#include <cmath>

#include "coons/kernel/compensated_sum.h"

namespace coons::kernel {

std::size_t Region2::VertexCount() const {
  std::size_t n = 0;
  for (const Outline2& o : outlines) n += o.size();
  return n;
}

double SignedArea(const Outline2& outline) {
  const std::size_t n = outline.size();
  if (n < 3) return 0.0;
  // Relative to the first vertex, so that far-from-origin outlines keep their digits.
  const Vec2 o = outline[0];
  CompensatedSum twice;
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const Vec2 a = outline[i] - o;
    const Vec2 b = outline[i + 1] - o;
    twice.Add(a.x * b.y);
    twice.Add(-a.y * b.x);
  }
  return 0.5 * twice.Value();
}

double Area(const Region2& region) {
  CompensatedSum sum;
  for (const Outline2& o : region.outlines) sum.Add(SignedArea(o));
  return sum.Value();
}

AABB Bounds(const Region2& region) {
  AABB box;
  for (const Outline2& o : region.outlines)
    for (const Vec2& p : o) box.Extend(Vec3(p, 0.0));
  return box;
}

bool IsFinite(const Region2& region) {
  for (const Outline2& o : region.outlines)
    for (const Vec2& p : o)
      if (!std::isfinite(p.x) || !std::isfinite(p.y)) return false;
  return true;
}

Affine2 ToAffine2(const Transform& xf) {
  Affine2 a;
  a.m[0][0] = xf.At(0, 0);
  a.m[1][0] = xf.At(0, 1);
  a.m[2][0] = xf.At(0, 3);
  a.m[0][1] = xf.At(1, 0);
  a.m[1][1] = xf.At(1, 1);
  a.m[2][1] = xf.At(1, 3);
  return a;
}

Region2 Transformed(const Region2& region, const Affine2& xf) {
  Region2 out;
  const double det = xf.Determinant();
  if (det == 0.0 || !std::isfinite(det)) return out;
  out.sanitized = region.sanitized;
  out.outlines.reserve(region.outlines.size());
  for (const Outline2& o : region.outlines) {
    Outline2 t;
    t.reserve(o.size());
    for (const Vec2& p : o) t.push_back(xf.Apply(p));
    if (det < 0.0) std::reverse(t.begin(), t.end());
    out.outlines.push_back(std::move(t));
  }
  return out;
}

Region2 Transformed(const Region2& region, const Transform& xf) {
  return Transformed(region, ToAffine2(xf));
}

}  // namespace coons::kernel
