#include "coons/tessellate/voronoi.h"

#include <algorithm>
#include <cmath>

namespace coons::tessellate {
namespace {

using kernel::Outline2;
using kernel::Vec2;

// The part of convex `poly` on p's side of the bisector of p and q (Sutherland-Hodgman with
// one clipping line): points x with (x - m) . (q - p) <= 0, m the midpoint.
Outline2 ClipToBisector(const Outline2& poly, const Vec2& p, const Vec2& q) {
  const Vec2 n = q - p;
  const Vec2 m = 0.5 * (p + q);
  auto side = [&](const Vec2& x) { return glm::dot(x - m, n); };
  Outline2 out;
  out.reserve(poly.size() + 1);
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[(i + 1) % poly.size()];
    const double sa = side(a), sb = side(b);
    if (sa <= 0.0) out.push_back(a);
    if ((sa < 0.0 && sb > 0.0) || (sa > 0.0 && sb < 0.0)) out.push_back(a + (sa / (sa - sb)) * (b - a));
  }
  return out;
}

}  // namespace

Result<VoronoiDiagram> Voronoi(std::span<const kernel::Vec2> points, const kernel::AABB& box) {
  if (box.Empty() || !std::isfinite(box.min.x) || !std::isfinite(box.min.y) ||
      !std::isfinite(box.max.x) || !std::isfinite(box.max.y))
    return MakeError(ErrorCode::kInvalidArgument, "the Voronoi box must be finite and not empty");
  VoronoiDiagram out;
  COONS_ASSIGN_OR_RETURN(out.delaunay, Delaunay(points));
  const std::size_t n = points.size();
  // Neighbours of each representative: the triangles' edges, or consecutive points along the
  // line when there are no triangles.
  std::vector<std::vector<std::uint32_t>> neighbours(n);
  auto link = [&](std::uint32_t a, std::uint32_t b) {
    neighbours[a].push_back(b);
    neighbours[b].push_back(a);
  };
  for (const auto& t : out.delaunay.triangles)
    for (int i = 0; i < 3; ++i)
      if (t[i] < t[(i + 1) % 3]) link(t[i], t[(i + 1) % 3]);
  // Hull edges appear in one triangle only: the loop above links an edge from the triangle
  // that lists it with increasing indices, so link the hull's remaining ones explicitly.
  const auto& hull = out.delaunay.hull;
  if (out.delaunay.triangles.empty()) {
    for (std::size_t i = 0; i + 1 < hull.size(); ++i) link(hull[i], hull[i + 1]);
  } else {
    for (std::size_t i = 0; i < hull.size(); ++i) {
      const std::uint32_t a = hull[i], b = hull[(i + 1) % hull.size()];
      if (a > b) link(a, b);
    }
  }
  const Outline2 rect{{box.min.x, box.min.y}, {box.max.x, box.min.y}, {box.max.x, box.max.y},
                      {box.min.x, box.max.y}};
  out.cells.resize(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    if (out.delaunay.representative[i] != i) continue;
    std::vector<std::uint32_t>& nb = neighbours[i];
    std::sort(nb.begin(), nb.end());
    nb.erase(std::unique(nb.begin(), nb.end()), nb.end());
    Outline2 cell = rect;
    for (std::uint32_t j : nb) {
      cell = ClipToBisector(cell, points[i], points[j]);
      if (cell.size() < 3) break;
    }
    if (cell.size() >= 3) out.cells[i] = std::move(cell);
  }
  return out;
}

}  // namespace coons::tessellate
