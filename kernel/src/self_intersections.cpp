// Exact self-intersection test: a bounding-volume hierarchy finds the pairs of triangles
// whose boxes meet, exact predicates decide them.
#include "self_intersections.h"

#include <algorithm>

#include "box_tree.h"
#include "coons/kernel/aabb.h"
#include "coons/kernel/mesh_checks.h"
#include "coons/kernel/predicates.h"
#include "coons/kernel/triangle_intersection.h"
#include "coons/kernel/weld.h"

namespace coons::kernel {
namespace {

// Do triangles t and u (of the same mesh) intersect anywhere other than in the vertices
// and edges they share? Shared vertices are recognized by index; callers pass indices in
// which vertices at the same position are one.
bool Intersect(const std::vector<Vec3>& p, const Triangle& t, const Triangle& u) {
  int shared = 0;
  int ti[3], ui[3];  // for each vertex of t: index in u or -1
  for (int i = 0; i < 3; ++i) {
    ti[i] = -1;
    ui[i] = -1;
  }
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (t[i] == u[j]) {
        ti[i] = j;
        ui[j] = i;
      }
  for (int i = 0; i < 3; ++i) shared += ti[i] >= 0;
  if (shared == 0) return TrianglesIntersect(p[t[0]], p[t[1]], p[t[2]], p[u[0]], p[u[1]], p[u[2]]);
  if (shared == 3) return true;  // the same triangle twice
  if (shared == 2) {
    // They meet only on the shared edge unless coplanar and folded onto each other.
    int a = -1, b = -1, pt = -1, qu = -1;
    for (int i = 0; i < 3; ++i) {
      if (ti[i] >= 0)
        (a < 0 ? a : b) = static_cast<int>(t[i]);
      else
        pt = static_cast<int>(t[i]);
      if (ui[i] < 0) qu = static_cast<int>(u[i]);
    }
    return TrianglesMeetBeyondEdge(p[a], p[b], p[pt], p[qu]);
  }
  int vt = 0, vu = 0;  // the shared vertex in t and in u
  for (int i = 0; i < 3; ++i) {
    if (ti[i] >= 0) vt = i;
    if (ui[i] >= 0) vu = i;
  }
  return TrianglesMeetBeyondVertex(p[t[vt]], p[t[(vt + 1) % 3]], p[t[(vt + 2) % 3]],
                                   p[u[(vu + 1) % 3]], p[u[(vu + 2) % 3]]);
}

}  // namespace

std::vector<std::pair<std::size_t, std::size_t>> FindSelfIntersections(const Mesh& mesh,
                                                                       std::size_t maxPairs,
                                                                       std::size_t* countOut) {
  return FindSelfIntersections(mesh, {}, maxPairs, countOut);
}

std::vector<std::pair<std::size_t, std::size_t>> FindSelfIntersections(
    const Mesh& mesh, const std::vector<std::uint8_t>& candidates, std::size_t maxPairs,
    std::size_t* countOut) {
  return internal::FindSelfIntersections(mesh, SamePositionRepresentatives(mesh), candidates,
                                         maxPairs, countOut);
}

std::vector<std::pair<std::size_t, std::size_t>> internal::FindSelfIntersections(
    const Mesh& mesh, const std::vector<std::uint32_t>& canon,
    const std::vector<std::uint8_t>& candidates, std::size_t maxPairs, std::size_t* countOut) {
  const bool restricted = candidates.size() == mesh.triangles.size();
  std::vector<std::pair<std::size_t, std::size_t>> all;
  if (restricted &&
      std::none_of(candidates.begin(), candidates.end(), [](std::uint8_t c) { return c != 0; })) {
    if (countOut) *countOut = 0;
    return all;
  }
  const std::vector<Vec3>& pts = mesh.positions;
  // Vertices at the same position count as one: parts that touch at a common vertex or
  // along a common edge, each with its own copy of the vertices (as booleans leave touching
  // parts, and as a 2-manifold mesh must hold them), meet there without intersecting.
  std::vector<Triangle> tris = mesh.triangles;
  for (Triangle& t : tris)
    for (std::uint32_t& v : t) v = canon[v];

  // Only triangles whose boxes meet the box around the marked ones can meet a marked one.
  AABB reach;
  if (restricted) {
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i)
      if (candidates[i])
        for (std::uint32_t v : mesh.triangles[i]) reach.Extend(mesh.positions[v]);
  }
  std::vector<AABB> boxes;
  std::vector<std::uint32_t> triangleOf;  // box index -> triangle index, increasing
  boxes.reserve(mesh.triangles.size());   // no regrowth: fresh memory is costly
  triangleOf.reserve(mesh.triangles.size());
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    const Triangle& t = mesh.triangles[i];
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;
    AABB box;
    for (std::uint32_t v : t) box.Extend(pts[v]);
    if (restricted && !candidates[i] && !box.Overlaps(reach)) continue;
    if (Collinear(pts[t[0]], pts[t[1]], pts[t[2]])) continue;  // reported as degenerate
    boxes.push_back(box);
    triangleOf.push_back(static_cast<std::uint32_t>(i));
  }
  const internal::BoxTree tree(boxes);
  auto test = [&](std::size_t i, std::size_t j) {
    if (Intersect(pts, tris[i], tris[j])) all.emplace_back(std::min(i, j), std::max(i, j));
  };
  if (!restricted) {
    tree.ForEachOverlappingPair(
        [&](std::uint32_t h, std::uint32_t k) { test(triangleOf[h], triangleOf[k]); });
  } else {
    // Marked boxes against all boxes: a marked triangle with each unmarked partner, and a
    // pair of two marked triangles once, from the side of its lower index.
    std::vector<std::uint32_t> hits;
    for (std::uint32_t k = 0; k < tree.Size(); ++k) {
      const std::size_t i = triangleOf[k];
      if (!candidates[i]) continue;
      tree.Query(boxes[k], hits);
      for (std::uint32_t h : hits) {
        const std::size_t j = triangleOf[h];
        if (h != k && !(candidates[j] && h < k)) test(i, j);
      }
    }
  }
  // The traversal order follows the tree; sort for the documented order.
  std::sort(all.begin(), all.end());
  all.erase(std::unique(all.begin(), all.end()), all.end());
  if (countOut) *countOut = all.size();
  if (all.size() > maxPairs) all.resize(maxPairs);
  return all;
}

}  // namespace coons::kernel
