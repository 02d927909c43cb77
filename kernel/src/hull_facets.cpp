#include "hull_facets.h"

#include <cstdint>

#include "coons/kernel/disjoint_sets.h"
#include "coons/kernel/predicates.h"

namespace coons::kernel::internal {

namespace {

constexpr std::uint32_t kNone = UINT32_MAX;

// The vertex of triangle u that is not on its edge shared with t.
std::uint32_t Opposite(const Triangle& u, std::uint32_t a, std::uint32_t b) {
  for (std::uint32_t v : u)
    if (v != a && v != b) return v;
  return u[0];
}

// The boundary loop of a facet's triangles (counter-clockwise from outside) as its corners,
// or false when the boundary is not one simple loop (then the triangles are kept as they
// are). nextOf is scratch indexed by point, kNone on entry and on return.
bool FacetCorners(std::span<const Vec3> points, const std::vector<Triangle>& triangles,
                  const std::vector<Triangle>& adjacency, const std::vector<std::uint32_t>& group,
                  DisjointSets& sets, std::vector<std::uint32_t>& nextOf,
                  std::vector<std::uint32_t>& corners) {
  const std::uint32_t root = sets.Find(group[0]);
  std::vector<std::uint32_t> starts;
  bool simple = true;
  for (std::uint32_t t : group)
    for (int e = 0; e < 3; ++e) {
      if (sets.Find(adjacency[t][e]) == root) continue;
      const std::uint32_t a = triangles[t][e], b = triangles[t][(e + 1) % 3];
      if (nextOf[a] != kNone) simple = false;  // a vertex twice on the boundary
      nextOf[a] = b;
      starts.push_back(a);
    }
  std::vector<std::uint32_t> loop;
  if (simple && !starts.empty()) {
    std::uint32_t v = starts[0];
    do {
      loop.push_back(v);
      v = nextOf[v];
    } while (v != kNone && v != starts[0] && loop.size() <= starts.size());
    simple = v == starts[0] && loop.size() == starts.size();
  }
  for (std::uint32_t a : starts) nextOf[a] = kNone;
  if (!simple) return false;
  // A loop vertex between two collinear neighbours lies inside a hull edge. The neighbours of
  // the original loop decide: in a convex polygon they share the vertex's edge line exactly
  // when the vertex is not a corner, so both facets along an edge drop the same vertices.
  corners.clear();
  const std::size_t n = loop.size();
  for (std::size_t i = 0; i < n; ++i)
    if (!Collinear(points[loop[(i + n - 1) % n]], points[loop[i]], points[loop[(i + 1) % n]]))
      corners.push_back(loop[i]);
  return corners.size() >= 3;
}

}  // namespace

Mesh MergeHullFacets(std::span<const Vec3> points, const std::vector<Triangle>& triangles,
                     const std::vector<Triangle>& adjacency) {
  const std::uint32_t count = static_cast<std::uint32_t>(triangles.size());
  DisjointSets sets(count);
  bool anyCoplanar = false;
  for (std::uint32_t t = 0; t < count; ++t) {
    const Triangle& v = triangles[t];
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t u = adjacency[t][e];
      if (u <= t) continue;
      const std::uint32_t o = Opposite(triangles[u], v[e], v[(e + 1) % 3]);
      if (Orient3d(points[v[0]], points[v[1]], points[v[2]], points[o]) == Sign::kZero) {
        sets.Join(t, u);
        anyCoplanar = true;
      }
    }
  }
  std::vector<Triangle> out;
  out.reserve(count);
  if (!anyCoplanar) {
    out = triangles;
  } else {
    std::vector<std::vector<std::uint32_t>> groups(count);
    for (std::uint32_t t = 0; t < count; ++t) groups[sets.Find(t)].push_back(t);
    std::vector<std::uint32_t> nextOf(points.size(), kNone), corners;
    for (const std::vector<std::uint32_t>& g : groups) {
      if (g.empty()) continue;
      if (g.size() > 1 && FacetCorners(points, triangles, adjacency, g, sets, nextOf, corners)) {
        for (std::size_t i = 1; i + 1 < corners.size(); ++i)
          out.push_back({corners[0], corners[i], corners[i + 1]});
      } else {
        for (std::uint32_t t : g) out.push_back(triangles[t]);
      }
    }
  }
  Mesh mesh;
  std::vector<std::uint32_t> remap(points.size(), kNone);
  mesh.triangles.reserve(out.size());
  for (Triangle t : out) {
    for (std::uint32_t& v : t) {
      if (remap[v] == kNone) {
        remap[v] = static_cast<std::uint32_t>(mesh.positions.size());
        mesh.positions.push_back(points[v]);
      }
      v = remap[v];
    }
    mesh.triangles.push_back(t);
  }
  return mesh;
}

}  // namespace coons::kernel::internal
