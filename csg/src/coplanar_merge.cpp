// Coplanar face merging for the exact engine: corefinement leaves every planar face cut into
// many triangles; regions of one plane and one source become one polygon again and are
// retriangulated, in exact arithmetic so that nothing moves.

#include <array>
#include <optional>
#include <unordered_map>
#include <vector>

#include "coons/kernel/disjoint_sets.h"
#include "exact_mesh.h"

namespace coons::csg::exact {
namespace {

using Tri = std::array<VertexIndex, 3>;
// Per region (named by its root face), its boundary loops and its new triangles.
using RegionLoops = std::unordered_map<std::uint32_t, std::vector<std::vector<VertexIndex>>>;
using RegionTriangles = std::unordered_map<std::uint32_t, std::vector<Tri>>;

// The marks of the faces the mesh's last corefinement made (empty if it has none). They
// describe that corefinement only: they are read and dropped.
std::vector<char> TakeFreshMarks(SM& mesh) {
  std::vector<char> fresh;
  if (auto [marks, found] = mesh.property_map<FaceIndex, std::uint8_t>(kFreshProperty); found) {
    fresh.resize(mesh.number_of_faces());
    for (FaceIndex f : mesh.faces()) fresh[f] = marks[f];
    mesh.remove_property_map(marks);
  }
  return fresh;
}

// 1. Regions: faces joined across edges where they are coplanar, not folded, same source.
// Returns each face's region root.
std::vector<std::uint32_t> CoplanarRegions(const SM& mesh, const SourceMap& src,
                                           const SourceMap& plane) {
  kernel::DisjointSets regions(mesh.number_of_faces());
  auto pt = [&](HalfedgeIndex h) -> const Point& { return mesh.point(mesh.target(h)); };
  for (auto e : mesh.edges()) {
    HalfedgeIndex h = mesh.halfedge(e), o = mesh.opposite(h);
    FaceIndex f = mesh.face(h), g = mesh.face(o);
    if (f == SM::null_face() || g == SM::null_face() || src[f] != src[g]) continue;
    const std::uint32_t rf = regions.Find(static_cast<std::uint32_t>(f)),
                        rg = regions.Find(static_cast<std::uint32_t>(g));
    if (rf == rg) continue;
    // Pieces of one input face: coplanar and not folded by construction. Their points are
    // mostly constructed ones, on which the exact tests below cannot be decided by the
    // interval filter.
    if (plane[f] != kNoPlane && plane[f] == plane[g]) {
      regions.Join(rf, rg);
      continue;
    }
    const Point& a = mesh.point(mesh.source(h));
    const Point& b = pt(h);
    const Point& c = pt(mesh.next(h));
    const Point& d = pt(mesh.next(o));
    if (!CGAL::coplanar(a, b, c, d)) continue;
    if (CGAL::coplanar_orientation(a, b, c, d) != CGAL::NEGATIVE) continue;  // folded
    regions.Join(rf, rg);
  }
  return regions.Roots();
}

// 2. Vertices that can go: inside one region, or where exactly two regions meet along a
//    straight line.
std::vector<char> RemovableVertices(const SM& mesh, const std::vector<std::uint32_t>& group) {
  std::vector<char> removable(mesh.number_of_vertices(), 0);
  for (VertexIndex v : mesh.vertices()) {
    std::vector<std::uint32_t> groups;
    std::vector<VertexIndex> seams;  // far ends of edges between different regions
    bool border = false;
    for (HalfedgeIndex h : CGAL::halfedges_around_target(mesh.halfedge(v), mesh)) {
      FaceIndex f = mesh.face(h), g = mesh.face(mesh.opposite(h));
      if (f == SM::null_face() || g == SM::null_face()) {
        border = true;
        break;
      }
      std::uint32_t gf = group[f], gg = group[g];
      if (std::find(groups.begin(), groups.end(), gf) == groups.end()) groups.push_back(gf);
      if (gf != gg) seams.push_back(mesh.source(h));
    }
    if (border) continue;
    if (groups.size() == 1) {
      removable[v] = 1;
    } else if (groups.size() == 2 && seams.size() == 2 &&
               CGAL::collinear(mesh.point(seams[0]), mesh.point(v), mesh.point(seams[1]))) {
      removable[v] = 1;
    }
  }
  return removable;
}

// 3. Which regions change: every region of two or more faces, and any region that loses a
//    vertex.
//    A region of unchanged faces of one plane id was merged when its mesh was made: it
//    needs no new triangulation unless it loses a vertex.
std::vector<char> RegionsToRedo(const SM& mesh, const std::vector<std::uint32_t>& group,
                                const SourceMap& plane, const std::vector<char>& fresh,
                                const std::vector<char>& removable) {
  const std::size_t nf = mesh.number_of_faces();
  std::vector<std::uint32_t> groupSize(nf, 0);
  for (std::uint32_t f = 0; f < nf; ++f) ++groupSize[group[f]];
  std::vector<char> redo(nf, 0);
  std::vector<std::uint32_t> regionPlane(nf, kNoPlane);
  std::vector<char> settled(nf, 1);
  for (std::uint32_t f = 0; f < nf; ++f) {
    const std::uint32_t g = group[f], p = plane[FaceIndex(f)];
    if (fresh.empty() || fresh[f] || p == kNoPlane) settled[g] = 0;
    if (regionPlane[g] == kNoPlane) regionPlane[g] = p;
    if (regionPlane[g] != p) settled[g] = 0;
  }
  for (std::uint32_t f = 0; f < nf; ++f) {
    if (groupSize[group[f]] > 1 && !settled[group[f]]) redo[group[f]] = 1;
  }
  for (VertexIndex v : mesh.vertices())
    if (removable[v])
      for (FaceIndex f : CGAL::faces_around_target(mesh.halfedge(v), mesh)) redo[group[f]] = 1;
  return redo;
}

// 4. Boundary loops of each region to redo, without the removable vertices.
RegionLoops BoundaryLoops(const SM& mesh, const std::vector<std::uint32_t>& group,
                          const std::vector<char>& redo, const std::vector<char>& removable) {
  auto groupOf = [&](FaceIndex f) { return f == SM::null_face() ? UINT32_MAX : group[f]; };
  RegionLoops loops;
  std::vector<char> used(mesh.number_of_halfedges(), 0);
  for (FaceIndex f : mesh.faces()) {
    const std::uint32_t gf = group[f];
    if (!redo[gf]) continue;
    for (HalfedgeIndex h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh)) {
      if (used[h] || groupOf(mesh.face(mesh.opposite(h))) == gf) continue;
      std::vector<VertexIndex> loop;
      HalfedgeIndex cur = h;
      std::size_t steps = 0;
      do {
        used[cur] = 1;
        if (!removable[mesh.target(cur)]) loop.push_back(mesh.target(cur));
        // Next boundary halfedge of the region: turn around the target inside the region.
        HalfedgeIndex next = mesh.next(cur);
        while (groupOf(mesh.face(mesh.opposite(next))) == gf) next = mesh.next(mesh.opposite(next));
        cur = next;
      } while (cur != h && ++steps <= mesh.number_of_halfedges());
      if (loop.size() >= 3) loops[gf].push_back(std::move(loop));
    }
  }
  return loops;
}

// 5. Retriangulate; a region whose triangulation fails is left out (it stays as it was).
RegionTriangles Retriangulate(const SM& mesh, const RegionLoops& loops) {
  auto pt = [&](HalfedgeIndex h) -> const Point& { return mesh.point(mesh.target(h)); };
  RegionTriangles triangles;
  for (auto& [g, regionLoops] : loops) {
    FaceIndex rep(g);
    HalfedgeIndex h = mesh.halfedge(rep);
    const K::Vector_3 n = CGAL::normal(mesh.point(mesh.source(h)), pt(h), pt(mesh.next(h)));
    std::vector<Point> points;
    std::vector<VertexIndex> vertexOf;
    std::vector<std::vector<std::uint32_t>> indexLoops;
    for (const auto& loop : regionLoops) {
      indexLoops.emplace_back();
      for (VertexIndex v : loop) {
        indexLoops.back().push_back(static_cast<std::uint32_t>(points.size()));
        points.push_back(mesh.point(v));
        vertexOf.push_back(v);
      }
    }
    std::optional<std::vector<std::array<std::uint32_t, 3>>> tris =
        TriangulatePlanarLoops(points, indexLoops, n);
    if (!tris) continue;
    std::vector<Tri> out;
    out.reserve(tris->size());
    for (const auto& t : *tris) out.push_back({vertexOf[t[0]], vertexOf[t[1]], vertexOf[t[2]]});
    triangles[g] = std::move(out);
  }
  return triangles;
}

// 6. Rebuild. A vertex is kept when a kept or new triangle uses it. nullopt where the new
// faces would break the surface (the input is then kept as it is).
std::optional<SM> Rebuild(const SM& mesh, const std::vector<std::uint32_t>& group,
                          const RegionTriangles& triangles, const SourceMap& src,
                          const SourceMap& plane) {
  SM out;
  SourceMap outSrc = Sources(out);
  SourceMap outPlane = Planes(out);
  std::vector<VertexIndex> remap(mesh.number_of_vertices(), SM::null_vertex());
  auto vert = [&](VertexIndex v) {
    if (remap[v] == SM::null_vertex()) remap[v] = out.add_vertex(mesh.point(v));
    return remap[v];
  };
  for (FaceIndex f : mesh.faces()) {
    const std::uint32_t gf = group[f];
    if (triangles.count(gf)) continue;
    std::vector<VertexIndex> loop;
    for (VertexIndex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
      loop.push_back(vert(v));
    FaceIndex nfce = out.add_face(loop);
    if (nfce == SM::null_face()) return std::nullopt;
    outSrc[nfce] = src[f];
    outPlane[nfce] = plane[f];
  }
  for (const auto& [g, tris] : triangles) {
    for (const Tri& t : tris) {
      FaceIndex nfce = out.add_face(vert(t[0]), vert(t[1]), vert(t[2]));
      if (nfce == SM::null_face()) return std::nullopt;
      outSrc[nfce] = src[FaceIndex(g)];
      // A retriangulated region is one planar piece: its triangles share its first face's id.
      outPlane[nfce] = plane[FaceIndex(g)];
    }
  }
  if (!CGAL::is_closed(out) && CGAL::is_closed(mesh)) return std::nullopt;
  return out;
}

}  // namespace

void MergeCoplanarFaces(SM& mesh) {
  if (mesh.has_garbage()) mesh.collect_garbage();
  const SourceMap src = Sources(mesh);
  const SourceMap plane = Planes(mesh);
  const std::vector<char> fresh = TakeFreshMarks(mesh);
  const std::vector<std::uint32_t> group = CoplanarRegions(mesh, src, plane);
  const std::vector<char> removable = RemovableVertices(mesh, group);
  const std::vector<char> redo = RegionsToRedo(mesh, group, plane, fresh, removable);
  const RegionTriangles triangles =
      Retriangulate(mesh, BoundaryLoops(mesh, group, redo, removable));
  if (triangles.empty()) return;
  if (std::optional<SM> out = Rebuild(mesh, group, triangles, src, plane)) mesh = std::move(*out);
}

}  // namespace coons::csg::exact
