// Exact self-intersection test. CGAL stays in this translation unit.
#include "self_intersections.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <cmath>

#include "coons/kernel/aabb.h"
#include "coons/kernel/mesh_checks.h"
#include "coons/kernel/weld.h"

namespace coons::kernel {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, std::size_t>;

// Do triangles t and u (of the same mesh) intersect anywhere other than in the vertices
// and edges they share? Shared vertices are recognized by index; callers pass indices in
// which vertices at the same position are one.
bool Intersect(const std::vector<Point>& p, const Triangle& t, const Triangle& u) {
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
  K::Triangle_3 T(p[t[0]], p[t[1]], p[t[2]]), U(p[u[0]], p[u[1]], p[u[2]]);
  if (shared == 0) return CGAL::do_intersect(T, U);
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
    if (CGAL::orientation(p[a], p[b], p[pt], p[qu]) != CGAL::COPLANAR) return false;
    return CGAL::coplanar_orientation(p[a], p[b], p[pt], p[qu]) == CGAL::POSITIVE;
  }
  // One shared vertex v: the triangles overlap beyond v exactly when the edge opposite v in
  // either triangle meets the other triangle (the intersection is convex and contains v, so
  // any further point leads to a vertex of it on one of those two edges).
  int vt = 0, vu = 0;
  for (int i = 0; i < 3; ++i) {
    if (ti[i] >= 0) vt = i;
    if (ui[i] >= 0) vu = i;
  }
  K::Segment_3 st(p[t[(vt + 1) % 3]], p[t[(vt + 2) % 3]]);
  K::Segment_3 su(p[u[(vu + 1) % 3]], p[u[(vu + 2) % 3]]);
  return CGAL::do_intersect(st, U) || CGAL::do_intersect(su, T);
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
  std::vector<Point> pts;
  pts.reserve(mesh.positions.size());
  for (const Vec3& v : mesh.positions) pts.emplace_back(v.x, v.y, v.z);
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
  std::vector<Box> boxes, marked;
  boxes.reserve(restricted ? 0 : mesh.triangles.size());
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    const Triangle& t = mesh.triangles[i];
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;
    if (restricted && !candidates[i]) {
      AABB box;
      for (std::uint32_t v : t) box.Extend(mesh.positions[v]);
      if (!box.Overlaps(reach)) continue;
    }
    if (CGAL::collinear(pts[t[0]], pts[t[1]], pts[t[2]])) continue;  // reported as degenerate
    auto bb = pts[t[0]].bbox() + pts[t[1]].bbox() + pts[t[2]].bbox();
    boxes.emplace_back(bb, i);
    if (restricted && candidates[i]) marked.push_back(boxes.back());
  }
  auto test = [&](std::size_t i, std::size_t j) {
    if (Intersect(pts, tris[i], tris[j])) all.emplace_back(std::min(i, j), std::max(i, j));
  };
  // The size below which the box sweep scans instead of recursing: CGAL's default of 10 is
  // several times slower on meshes of 10^4..10^5 triangles than the 2 sqrt(n) CGAL's own
  // corefinement uses.
  const std::ptrdiff_t cutoff = std::max<std::ptrdiff_t>(
      10, static_cast<std::ptrdiff_t>(2.0 * std::sqrt(static_cast<double>(boxes.size()))));
  if (restricted) {
    // Marked boxes against all boxes: a pair of two marked triangles comes up twice (once
    // from each side) and is tested once; a triangle meets its own box and is skipped.
    CGAL::box_intersection_d(
        marked.begin(), marked.end(), boxes.begin(), boxes.end(),
        [&](const Box& a, const Box& b) {
          const std::size_t i = a.info(), j = b.info();
          if (i == j || (candidates[j] && j < i)) return;
          test(i, j);
        },
        cutoff);
  } else {
    CGAL::box_self_intersection_d(
        boxes.begin(), boxes.end(), [&](const Box& a, const Box& b) { test(a.info(), b.info()); },
        cutoff);
  }
  // The box sweep's order depends on its internal partitioning; sort for a stable answer.
  std::sort(all.begin(), all.end());
  all.erase(std::unique(all.begin(), all.end()), all.end());
  if (countOut) *countOut = all.size();
  if (all.size() > maxPairs) all.resize(maxPairs);
  return all;
}

}  // namespace coons::kernel
