#include "coons/tessellate/polygon_triangulation.h"

#include <cmath>

namespace coons::tessellate {
namespace {

using kernel::Vec2;
using kernel::Vec3;

double Cross(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

// Is p inside or on triangle abc (counter-clockwise)?
bool InTriangle(const Vec2& p, const Vec2& a, const Vec2& b, const Vec2& c) {
  return Cross(a, b, p) >= 0 && Cross(b, c, p) >= 0 && Cross(c, a, p) >= 0;
}

}  // namespace

std::vector<kernel::Triangle> TriangulatePolygon(const std::vector<Vec3>& points,
                                                 const std::vector<std::uint32_t>& loopIn) {
  std::vector<std::uint32_t> loop;
  loop.reserve(loopIn.size());
  for (std::uint32_t v : loopIn) {
    if (!loop.empty() && (loop.back() == v || points[loop.back()] == points[v])) continue;
    loop.push_back(v);
  }
  while (loop.size() > 1 &&
         (loop.front() == loop.back() || points[loop.front()] == points[loop.back()]))
    loop.pop_back();
  std::vector<kernel::Triangle> out;
  const std::size_t n = loop.size();
  if (n < 3) return out;
  if (n == 3) {
    out.push_back({loop[0], loop[1], loop[2]});
    return out;
  }
  // Newell normal: robust for non-planar and concave loops.
  Vec3 normal(0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& a = points[loop[i]];
    const Vec3& b = points[loop[(i + 1) % n]];
    normal += Vec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
  }
  // Project by dropping the dominant axis, oriented so that the loop is counter-clockwise.
  int axis = 2;
  if (std::abs(normal.x) >= std::abs(normal.y) && std::abs(normal.x) >= std::abs(normal.z))
    axis = 0;
  else if (std::abs(normal.y) >= std::abs(normal.z))
    axis = 1;
  const int u = (axis + 1) % 3, w = (axis + 2) % 3;
  const bool flip = normal[axis] < 0;
  std::vector<Vec2> p2(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& p = points[loop[i]];
    p2[i] = flip ? Vec2(p[w], p[u]) : Vec2(p[u], p[w]);
  }
  std::vector<std::size_t> idx(n);
  for (std::size_t i = 0; i < n; ++i) idx[i] = i;
  auto emit = [&](std::size_t a, std::size_t b, std::size_t c) {
    out.push_back({loop[a], loop[b], loop[c]});
  };
  while (idx.size() > 3) {
    const std::size_t m = idx.size();
    bool clipped = false;
    for (std::size_t i = 0; i < m && !clipped; ++i) {
      std::size_t a = idx[(i + m - 1) % m], b = idx[i], c = idx[(i + 1) % m];
      if (Cross(p2[a], p2[b], p2[c]) <= 0) continue;  // reflex or collinear
      bool empty = true;
      for (std::size_t j = 0; j < m && empty; ++j) {
        std::size_t q = idx[j];
        if (q == a || q == b || q == c) continue;
        if (p2[q] == p2[a] || p2[q] == p2[b] || p2[q] == p2[c]) continue;
        if (InTriangle(p2[q], p2[a], p2[b], p2[c])) empty = false;
      }
      if (!empty) continue;
      emit(a, b, c);
      idx.erase(idx.begin() + static_cast<long>(i));
      clipped = true;
    }
    if (!clipped) {
      // Degenerate or self-intersecting in projection. A collinear vertex is cut off as a
      // zero-area triangle rather than dropped: dropping it would leave a T-junction against
      // the neighbouring face. Otherwise fan what is left.
      bool removed = false;
      for (std::size_t i = 0; i < m && !removed; ++i) {
        std::size_t a = idx[(i + m - 1) % m], b = idx[i], c = idx[(i + 1) % m];
        if (Cross(p2[a], p2[b], p2[c]) == 0) {
          emit(a, b, c);
          idx.erase(idx.begin() + static_cast<long>(i));
          removed = true;
        }
      }
      if (removed) continue;
      for (std::size_t i = 1; i + 1 < idx.size(); ++i) emit(idx[0], idx[i], idx[i + 1]);
      return out;
    }
  }
  emit(idx[0], idx[1], idx[2]);
  return out;
}

}  // namespace coons::tessellate
