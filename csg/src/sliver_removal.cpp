// Removal of slivers from exact meshes (RemoveSlivers in exact_mesh.h).
//
// Booleans of nearly coplanar operands leave triangles far thinner than a double resolves:
// needles whose ends are 1e-17 apart, and caps whose apex lies an ulp beside the opposite
// edge. They are exact and valid, but rounding the mesh to doubles collapses or inverts
// them. Removing them while the points are still exact, just before rounding, leaves the
// rounding nothing that thin. The surface moves by less than the tolerance, as a
// double-precision engine's epsilon would move it. (The engine does this only before
// rounding, not after every operation: removing them after every operation changes the
// exact solid later operations see, and in the tilted cube fuzz that made other seeds fail,
// at seed 1001 step 59 and seed 1005 step 21, while without any removal seed 1000 failed at
// step 42; once before rounding, all ten seeds pass.)
//
// Metric decisions (is this edge short, is this triangle flat) use the points' interval
// midpoints: a threshold thousands of ulps wide needs no exact answer. What must hold
// exactly is that the result is still an embedded 2-manifold: the link condition keeps it
// manifold, and an exact self-intersection test of the changed faces against their
// neighbours keeps it embedded (the whole removal is undone if that test fails).
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/box_intersection_d.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "coons/kernel/math.h"
#include "exact_mesh.h"

namespace coons::csg::exact {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using kernel::Vec3;

// Which edge of the triangle with corners p[0..2] makes it a sliver under `tol`: the index i
// of edge p[i] -> p[i+1] and whether it is a needle's (shortest, shorter than tol) or a cap's
// (longest, the opposite corner within tol of it); -1 if the triangle is no sliver.
struct Thin {
  int edge = -1;
  bool needle = false;
};
Thin ThinEdge(const Vec3 p[3], double tol) {
  double len2[3];
  for (int i = 0; i < 3; ++i) {
    const Vec3 d = p[(i + 1) % 3] - p[i];
    len2[i] = glm::dot(d, d);
  }
  const int shortest = static_cast<int>(std::min_element(len2, len2 + 3) - len2);
  if (len2[shortest] < tol * tol) return {shortest, true};
  const int longest = static_cast<int>(std::max_element(len2, len2 + 3) - len2);
  const double height =
      glm::length(glm::cross(p[1] - p[0], p[2] - p[0])) / std::sqrt(len2[longest]);
  if (height < tol) return {longest, false};
  return {};
}

// The three halfedges of a triangle, starting at `h`.
std::array<HalfedgeIndex, 3> Halfedges(const SM& m, HalfedgeIndex h) {
  return {h, m.next(h), m.next(m.next(h))};
}

class SliverRemover {
 public:
  SliverRemover(SM& mesh, double tol)
      : m_(mesh), tol_(tol), src_(Sources(mesh)), plane_(Planes(mesh)) {
    if (auto [marks, found] = m_.property_map<FaceIndex, std::uint8_t>(kFreshProperty); found)
      fresh_ = marks;
    approx_.resize(m_.number_of_vertices());
    for (VertexIndex v : m_.vertices()) approx_[v] = ApproxPoint(m_.point(v));
  }

  // A sliver's edge to act on: a needle's shortest edge (collapse) or a cap's longest edge
  // (flip).
  struct Sliver {
    enum Kind { kNone, kNeedle, kCap } kind = kNone;
    HalfedgeIndex edge;
  };
  Sliver Classify(FaceIndex f) const {
    const auto hs = Halfedges(m_, m_.halfedge(f));
    const Vec3 p[3] = {approx_[m_.source(hs[0])], approx_[m_.source(hs[1])],
                       approx_[m_.source(hs[2])]};
    const Thin t = ThinEdge(p, tol_);
    if (t.edge < 0) return {};
    return {t.needle ? Sliver::kNeedle : Sliver::kCap, hs[t.edge]};
  }

  // One sweep over the faces in index order; returns the number of collapses and flips.
  std::size_t Sweep() {
    std::size_t changes = 0;
    std::vector<FaceIndex> faces(m_.faces().begin(), m_.faces().end());
    for (FaceIndex f : faces) {
      if (m_.is_removed(f)) continue;
      const Sliver s = Classify(f);
      if (s.kind == Sliver::kNeedle && Collapse(s.edge))
        ++changes;
      else if (s.kind == Sliver::kCap && Flip(s.edge))
        ++changes;
    }
    return changes;
  }

  const std::vector<FaceIndex>& touched() const { return touched_; }

 private:
  Vec3 NormalOf(const Vec3& a, const Vec3& b, const Vec3& c) const {
    return glm::cross(b - a, c - a);
  }

  // Plane ids of the faces around `v`: `v` lies exactly in each of those planes.
  std::vector<std::uint32_t> PlanesAt(VertexIndex v) const {
    std::vector<std::uint32_t> ids;
    for (FaceIndex f : CGAL::faces_around_target(m_.halfedge(v), m_))
      if (f != SM::null_face() && plane_[f] != kNoPlane) ids.push_back(plane_[f]);
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    return ids;
  }

  void Touch(FaceIndex f) {
    touched_.push_back(f);
    if (fresh_) (*fresh_)[f] = 1;
  }

  // Collapses the edge of `h`, removing one of its ends. The end whose planes the other
  // lies in goes first, so that the faces it leaves keep their plane ids.
  bool Collapse(HalfedgeIndex h) {
    const VertexIndex u = m_.source(h), v = m_.target(h);
    const std::vector<std::uint32_t> pu = PlanesAt(u), pv = PlanesAt(v);
    const bool uInV = std::includes(pv.begin(), pv.end(), pu.begin(), pu.end());
    const bool vInU = std::includes(pu.begin(), pu.end(), pv.begin(), pv.end());
    // Removing u keeps v: try the direction that loses no plane first.
    if (!uInV && vInU) return TryCollapse(m_.opposite(h), pu) || TryCollapse(h, pv);
    return TryCollapse(h, pv) || TryCollapse(m_.opposite(h), pu);
  }

  // Removes source(h), keeping target(h) (whose plane ids are `keptPlanes`).
  bool TryCollapse(HalfedgeIndex h, const std::vector<std::uint32_t>& keptPlanes) {
    const VertexIndex u = m_.source(h), v = m_.target(h);
    const auto e = m_.edge(h);
    if (!CGAL::Euler::does_satisfy_link_condition(e, m_)) return false;
    // The faces that stay, around u, must not turn over when u moves to v.
    std::vector<FaceIndex> moving;
    for (HalfedgeIndex g : CGAL::halfedges_around_target(m_.opposite(h), m_)) {
      // g runs into u; its face is (u, next, next-next) unless it has v.
      const FaceIndex f = m_.face(g);
      if (f == SM::null_face()) return false;
      const VertexIndex b = m_.target(m_.next(g)), c = m_.source(g);
      if (b == v || c == v) continue;
      const Vec3 before = NormalOf(approx_[u], approx_[b], approx_[c]);
      const Vec3 after = NormalOf(approx_[v], approx_[b], approx_[c]);
      if (!(glm::dot(before, after) > 0.0)) return false;
      moving.push_back(f);
    }
    CollapseRemoving(h);
    for (FaceIndex f : moving) {
      if (plane_[f] != kNoPlane &&
          !std::binary_search(keptPlanes.begin(), keptPlanes.end(), plane_[f]))
        plane_[f] = kNoPlane;
      Touch(f);
    }
    return true;
  }

  // Collapses the edge of `h` so that the surface loses source(h) and keeps target(h)'s
  // point. Euler::collapse_edge removes the source of the edge's own halfedge; when that is
  // target(h), the surviving vertex takes target(h)'s point instead, which is the same
  // surface. Returns the surviving vertex. Faces keep their indices.
  VertexIndex CollapseRemoving(HalfedgeIndex h) {
    const VertexIndex v = m_.target(h);
    const auto e = m_.edge(h);
    if (m_.halfedge(e) == h) return CGAL::Euler::collapse_edge(e, m_);
    const Point keep = m_.point(v);
    const Vec3 keepApprox = approx_[v];
    const VertexIndex w = CGAL::Euler::collapse_edge(e, m_);
    m_.point(w) = keep;
    approx_[w] = keepApprox;
    return w;
  }

  // Flips the edge of `h`, whose face is a cap (its apex within the tolerance of the edge).
  bool Flip(HalfedgeIndex h) {
    const HalfedgeIndex o = m_.opposite(h);
    const FaceIndex cap = m_.face(h), other = m_.face(o);
    if (cap == SM::null_face() || other == SM::null_face()) return false;
    const VertexIndex a = m_.source(h), b = m_.target(h);
    const VertexIndex c = m_.target(m_.next(h)), d = m_.target(m_.next(o));
    if (c == d || CGAL::halfedge(c, d, m_).second) return false;
    // The apex must lie between a and b, and the two new faces must face as `other` did.
    const Vec3 ab = approx_[b] - approx_[a];
    const double t = glm::dot(approx_[c] - approx_[a], ab);
    if (!(t > 0.0 && t < glm::dot(ab, ab))) return false;
    const Vec3 ref = NormalOf(approx_[b], approx_[a], approx_[d]);
    if (!(glm::dot(NormalOf(approx_[c], approx_[a], approx_[d]), ref) > 0.0) ||
        !(glm::dot(NormalOf(approx_[d], approx_[b], approx_[c]), ref) > 0.0))
      return false;
    // New faces keep `other`'s plane id if c lies in that plane too; the cap has no area, so
    // both take `other`'s source.
    const std::uint32_t p = plane_[other];
    bool cInPlane = false;
    if (p != kNoPlane)
      for (FaceIndex f : CGAL::faces_around_target(m_.halfedge(c), m_))
        if (f != SM::null_face() && plane_[f] == p) cInPlane = true;
    CGAL::Euler::flip_edge(h, m_);
    for (FaceIndex f : {cap, other}) {
      src_[f] = src_[other];
      plane_[f] = cInPlane ? p : kNoPlane;
      Touch(f);
    }
    return true;
  }

  SM& m_;
  double tol_;
  SourceMap src_, plane_;
  std::optional<SM::Property_map<FaceIndex, std::uint8_t>> fresh_;
  std::vector<Vec3> approx_;
  std::vector<FaceIndex> touched_;
};

// Whether any of `faces` intersects another face of `mesh` (other than along the edges and
// vertices they share), by exact predicates. Only faces whose boxes come within `tol` of
// theirs are tested.
bool SelfIntersectsNear(const SM& mesh, std::vector<FaceIndex> faces, double tol) {
  std::sort(faces.begin(), faces.end());
  faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
  faces.erase(
      std::remove_if(faces.begin(), faces.end(), [&](FaceIndex f) { return mesh.is_removed(f); }),
      faces.end());
  if (faces.empty()) return false;
  using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, FaceIndex>;
  auto boxOf = [&](FaceIndex f, double grow) {
    CGAL::Bbox_3 b;
    for (VertexIndex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
      b += mesh.point(v).bbox();
    return Box(Grown(b, grow), f);
  };
  std::vector<Box> changed, all;
  for (FaceIndex f : faces) changed.push_back(boxOf(f, tol));
  for (FaceIndex f : mesh.faces()) all.push_back(boxOf(f, 0.0));
  std::vector<FaceIndex> range = faces;
  CGAL::box_intersection_d(changed.begin(), changed.end(), all.begin(), all.end(),
                           [&](const Box&, const Box& y) { range.push_back(y.info()); });
  std::sort(range.begin(), range.end());
  range.erase(std::unique(range.begin(), range.end()), range.end());
  return PMP::does_self_intersect(range, mesh);
}

}  // namespace

bool HasSlivers(const SM& mesh, double tol) {
  if (tol <= 0.0) return false;
  for (FaceIndex f : mesh.faces()) {
    const auto hs = Halfedges(mesh, mesh.halfedge(f));
    const Vec3 p[3] = {ApproxPoint(mesh.point(mesh.source(hs[0]))),
                       ApproxPoint(mesh.point(mesh.source(hs[1]))),
                       ApproxPoint(mesh.point(mesh.source(hs[2])))};
    if (ThinEdge(p, tol).edge >= 0) return true;
  }
  return false;
}

std::size_t RemoveSlivers(SM& mesh, double tol) {
  if (!HasSlivers(mesh, tol)) return 0;
  if (mesh.has_garbage()) mesh.collect_garbage();
  SM original = mesh;
  std::size_t total = 0;
  std::vector<FaceIndex> touched;
  {
    SliverRemover remover(mesh, tol);
    // Each sweep can make new slivers next to the ones it removed (a flip next to a cap);
    // a few sweeps settle them.
    for (int sweep = 0; sweep < 8; ++sweep) {
      const std::size_t changes = remover.Sweep();
      total += changes;
      if (changes == 0) break;
    }
    touched = remover.touched();
  }
  if (total == 0) return 0;
  if (SelfIntersectsNear(mesh, touched, tol)) {
    mesh = std::move(original);
    return 0;
  }
  mesh.collect_garbage();
  return total;
}

}  // namespace coons::csg::exact
