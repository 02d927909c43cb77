#include "coons/tessellate/shapes.h"

#include <cmath>

namespace coons::tessellate {

kernel::Outline2 CirclePoints(double r, int n) {
  kernel::Outline2 out;
  out.reserve(static_cast<std::size_t>(n > 0 ? n : 0));
  for (int j = 0; j < n; ++j) {
    const double phi = 360.0 * j / n;
    out.emplace_back(r * kernel::CosDegrees(phi), r * kernel::SinDegrees(phi));
  }
  return out;
}

kernel::Region2 SquareRegion(const kernel::Vec2& size, bool center) {
  kernel::Region2 r;
  r.sanitized = true;
  if (!(size.x > 0.0 && size.y > 0.0 && std::isfinite(size.x) && std::isfinite(size.y))) return r;
  const kernel::Vec2 lo = center ? -0.5 * size : kernel::Vec2(0.0);
  const kernel::Vec2 hi = center ? 0.5 * size : size;
  r.outlines.push_back({{lo.x, lo.y}, {hi.x, lo.y}, {hi.x, hi.y}, {lo.x, hi.y}});
  return r;
}

kernel::Region2 CircleRegion(double r, const Fragments& fragments) {
  kernel::Region2 out;
  out.sanitized = true;
  if (!(r > 0.0 && std::isfinite(r))) return out;
  out.outlines.push_back(CirclePoints(r, FragmentCount(r, fragments)));
  return out;
}

kernel::Region2 PolygonRegion(const std::vector<kernel::Vec2>& points,
                              const std::vector<std::vector<std::size_t>>& paths) {
  kernel::Region2 out;
  if (paths.empty()) {
    if (points.size() >= 3) out.outlines.push_back(points);
    return out;
  }
  for (const auto& path : paths) {
    if (path.size() < 3) continue;
    kernel::Outline2 o;
    o.reserve(path.size());
    for (std::size_t i : path) o.push_back(points[i]);
    out.outlines.push_back(std::move(o));
  }
  return out;
}

}  // namespace coons::tessellate
