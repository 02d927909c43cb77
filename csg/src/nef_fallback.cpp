// The Nef-polyhedron side of the exact engine. Nef polyhedra handle every touching and
// non-manifold configuration, at a much higher cost, so the engine uses them only for the
// operations corefinement refuses and for results that are not 2-manifold, and goes back to
// surface meshes as soon as a result is a 2-manifold again.
#include <CGAL/Nef_polyhedron_3.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup_extension.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Unique_hash_map.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>

#include "coons/kernel/disjoint_sets.h"
#include "coons/kernel/math.h"
#include "exact_mesh.h"

namespace coons::csg::exact {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using Nef = CGAL::Nef_polyhedron_3<K>;
using FT = K::FT;

// A plane as exact coefficients scaled so that the first non-zero one is 1: equal keys for
// the same unoriented plane.
struct PlaneKey {
  FT a, b, c, d;
  bool operator<(const PlaneKey& o) const {
    if (a != o.a) return a < o.a;
    if (b != o.b) return b < o.b;
    if (c != o.c) return c < o.c;
    return d < o.d;
  }
};

PlaneKey KeyOf(const Point& p, const Point& q, const Point& r) {
  K::Plane_3 pl(p, q, r);
  FT a = pl.a(), b = pl.b(), c = pl.c(), d = pl.d();
  FT s = !CGAL::is_zero(a) ? a : !CGAL::is_zero(b) ? b : c;
  return {a / s, b / s, c / s, d / s};
}

struct SourceFace {
  Point p, q, r;
  std::uint32_t source;
};

using FaceIndexByPlane = std::map<PlaneKey, std::vector<SourceFace>>;

void IndexFaces(const SM& mesh, FaceIndexByPlane& index) {
  SourceMap src = Sources(mesh);
  for (FaceIndex f : mesh.faces()) {
    std::vector<Point> pts;
    for (VertexIndex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
      pts.push_back(mesh.point(v));
    if (pts.size() < 3 || CGAL::collinear(pts[0], pts[1], pts[2])) continue;
    index[KeyOf(pts[0], pts[1], pts[2])].push_back({pts[0], pts[1], pts[2], src[f]});
  }
}

// Splits the soup's non-manifold edges and vertices geometrically. Around an edge shared by
// four or more polygons, the polygons are sorted by angle about the edge and paired so that
// each pair bounds one wedge of solid (an outward polygon traversing the edge p->q has the
// solid just below it in angle, one traversing q->p just above). Then every vertex gets one
// copy per group of its polygons connected through manifold or paired edges. Orientation
// alone cannot pair such polygons: both pairings are consistently oriented.
void SplitNonManifold(std::vector<Point>& points, std::vector<std::vector<std::size_t>>& polygons) {
  using EdgeKey = std::pair<std::size_t, std::size_t>;
  std::map<EdgeKey, std::vector<std::size_t>> edgePolys;
  for (std::size_t f = 0; f < polygons.size(); ++f) {
    const auto& poly = polygons[f];
    for (std::size_t k = 0; k < poly.size(); ++k) {
      std::size_t a = poly[k], b = poly[(k + 1) % poly.size()];
      edgePolys[{std::min(a, b), std::max(a, b)}].push_back(f);
    }
  }
  // partner[(edge, polygon)] = the polygon it pairs with across that edge.
  std::map<std::pair<EdgeKey, std::size_t>, std::size_t> partner;
  bool any = false;
  for (const auto& [e, faces] : edgePolys) {
    if (faces.size() == 2) {
      partner[{e, faces[0]}] = faces[1];
      partner[{e, faces[1]}] = faces[0];
      continue;
    }
    if (faces.size() < 4 || faces.size() % 2) continue;
    any = true;
    const Point& p = points[e.first];
    const Point& q = points[e.second];
    const double dx = CGAL::to_double(q.x() - p.x()), dy = CGAL::to_double(q.y() - p.y()),
                 dz = CGAL::to_double(q.z() - p.z());
    const kernel::Vec3 d = glm::normalize(kernel::Vec3(dx, dy, dz));
    kernel::Vec3 u(0.0), v(0.0);
    struct Incident {
      double angle;
      bool forward;  // traverses p -> q
      std::size_t face;
    };
    std::vector<Incident> inc;
    for (std::size_t f : faces) {
      const auto& poly = polygons[f];
      std::size_t k = 0;
      while (poly[k] != e.first && poly[k] != e.second) ++k;
      bool forward = false;
      for (std::size_t j = 0; j < poly.size(); ++j)
        if (poly[j] == e.first && poly[(j + 1) % poly.size()] == e.second) forward = true;
      // A vertex of the polygon off the edge gives its direction around the edge.
      kernel::Vec3 w(0.0);
      for (std::size_t j = 0; j < poly.size(); ++j) {
        if (poly[j] == e.first || poly[j] == e.second) continue;
        const Point& r = points[poly[j]];
        w = kernel::Vec3(CGAL::to_double(r.x() - p.x()), CGAL::to_double(r.y() - p.y()),
                         CGAL::to_double(r.z() - p.z()));
        w -= glm::dot(w, d) * d;
        if (glm::length(w) > 0) break;
      }
      if (glm::length(u) == 0) {
        u = glm::normalize(w);
        v = glm::cross(d, u);
      }
      inc.push_back({std::atan2(glm::dot(w, v), glm::dot(w, u)), forward, f});
    }
    std::sort(inc.begin(), inc.end(),
              [](const Incident& a, const Incident& b) { return a.angle < b.angle; });
    // A backward face (solid above it) pairs with the next face counter-clockwise.
    for (std::size_t i = 0; i < inc.size(); ++i) {
      const Incident& a = inc[i];
      const Incident& b = inc[(i + 1) % inc.size()];
      if (!a.forward && b.forward) {
        partner[{e, a.face}] = b.face;
        partner[{e, b.face}] = a.face;
      }
    }
  }
  if (!any) return;
  // Vertex copies: group each vertex's polygons through the pairings of its edges.
  std::vector<std::vector<std::pair<std::size_t, std::size_t>>> uses(
      points.size());  // (poly, slot)
  for (std::size_t f = 0; f < polygons.size(); ++f)
    for (std::size_t k = 0; k < polygons[f].size(); ++k) uses[polygons[f][k]].push_back({f, k});
  const std::size_t originalCount = points.size();
  const std::vector<std::vector<std::size_t>> original = polygons;  // edges by original ids
  for (std::size_t vtx = 0; vtx < originalCount; ++vtx) {
    const auto& list = uses[vtx];
    if (list.size() < 2) continue;
    std::map<std::size_t, std::size_t> parent;
    for (const auto& [f, k] : list) parent[f] = f;
    std::function<std::size_t(std::size_t)> find = [&](std::size_t x) {
      while (parent[x] != x) x = parent[x] = parent[parent[x]];
      return x;
    };
    for (const auto& [f, k] : list) {
      const auto& poly = original[f];
      for (std::size_t other :
           {poly[(k + 1) % poly.size()], poly[(k + poly.size() - 1) % poly.size()]}) {
        EdgeKey key{std::min(vtx, other), std::max(vtx, other)};
        auto it = partner.find({key, f});
        if (it != partner.end() && parent.count(it->second)) parent[find(f)] = find(it->second);
      }
    }
    std::map<std::size_t, std::size_t> copyOf;  // group root -> vertex index
    for (const auto& [f, k] : list) {
      std::size_t root = find(f);
      auto [it, inserted] = copyOf.try_emplace(root, copyOf.empty() ? vtx : points.size());
      if (inserted && it->second != vtx) points.push_back(points[vtx]);
      polygons[f][k] = it->second;
    }
  }
}
}  // namespace

// The Nef polyhedron with, for the way back to meshes, the faces of the meshes it was built
// from, by plane (a Nef polyhedron carries no per-face data of its own).
struct NefSolid {
  Nef nef;
  std::shared_ptr<const FaceIndexByPlane> faces;
};

namespace {

std::shared_ptr<const FaceIndexByPlane> Merge(const std::shared_ptr<const FaceIndexByPlane>& a,
                                              const std::shared_ptr<const FaceIndexByPlane>& b) {
  auto out = std::make_shared<FaceIndexByPlane>(*a);
  for (const auto& [k, v] : *b) {
    auto& dst = (*out)[k];
    dst.insert(dst.end(), v.begin(), v.end());
  }
  return out;
}

Result<NefSolid> ToNef(const NefOperand& o) {
  if (o.nef) return *o.nef;
  if (!CGAL::is_closed(*o.mesh))
    return MakeError(ErrorCode::kGeometry, "Nef fallback needs closed operands");
  auto index = std::make_shared<FaceIndexByPlane>();
  IndexFaces(*o.mesh, *index);
  const SM& mesh = *o.mesh;
  // A Nef polyhedron built from a surface mesh takes every vertex to be a distinct point,
  // but parts that touch hold separate copies of the points where they meet (as touching
  // parts of a 2-manifold mesh must): build each part on its own and join them, which is the
  // same point set. A part that touches itself stays as it is.
  std::vector<Point> points;
  points.reserve(mesh.number_of_vertices());
  for (VertexIndex v : mesh.vertices()) points.push_back(mesh.point(v));
  std::sort(points.begin(), points.end(), [](const Point& a, const Point& b) {
    return CGAL::compare_xyz(a, b) == CGAL::SMALLER;
  });
  if (std::adjacent_find(points.begin(), points.end()) == points.end())
    return NefSolid{Nef(mesh), std::move(index)};
  kernel::DisjointSets parts(static_cast<std::uint32_t>(mesh.number_of_vertices()));
  for (auto e : mesh.edges())
    parts.Join(static_cast<std::uint32_t>(mesh.vertex(e, 0)),
               static_cast<std::uint32_t>(mesh.vertex(e, 1)));
  std::map<std::uint32_t, SM> byPart;
  std::map<std::uint32_t, std::map<std::uint32_t, VertexIndex>> copies;
  for (FaceIndex f : mesh.faces()) {
    const std::uint32_t root =
        parts.Find(static_cast<std::uint32_t>(mesh.target(mesh.halfedge(f))));
    SM& part = byPart[root];
    auto& copy = copies[root];
    std::vector<VertexIndex> loop;
    for (VertexIndex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) {
      auto [it, inserted] = copy.try_emplace(static_cast<std::uint32_t>(v));
      if (inserted) it->second = part.add_vertex(mesh.point(v));
      loop.push_back(it->second);
    }
    part.add_face(loop);
  }
  Nef joined;
  for (const auto& [root, part] : byPart) {
    if (!CGAL::is_closed(part))
      return MakeError(ErrorCode::kGeometry, "Nef fallback needs closed operands");
    joined = joined.join(Nef(part));
  }
  return NefSolid{std::move(joined), std::move(index)};
}

// Puts a facet's loops in an order that depends on their points alone: each loop starts at
// its smallest point (exact xyz order; of several rotations from that point, the smallest
// sequence), and the loops are sorted. The Nef structure hands out cycles from starts that
// follow heap addresses, and the constrained Delaunay triangulation of cocircular points
// depends on the order they are inserted in.
void CanonicalLoops(const std::vector<Point>& points,
                    std::vector<std::vector<std::uint32_t>>& loops) {
  auto less = [&](const std::vector<std::uint32_t>& a, const std::vector<std::uint32_t>& b) {
    return std::lexicographical_compare(
        a.begin(), a.end(), b.begin(), b.end(), [&](std::uint32_t x, std::uint32_t y) {
          return CGAL::compare_xyz(points[x], points[y]) == CGAL::SMALLER;
        });
  };
  for (auto& loop : loops) {
    std::size_t first = 0;
    for (std::size_t k = 1; k < loop.size(); ++k)
      if (CGAL::compare_xyz(points[loop[k]], points[loop[first]]) == CGAL::SMALLER) first = k;
    std::vector<std::uint32_t> best;
    for (std::size_t k = 0; k < loop.size(); ++k) {
      // Only rotations from the smallest point (a loop touching itself repeats it).
      if (k != first && CGAL::compare_xyz(points[loop[k]], points[loop[first]]) != CGAL::EQUAL)
        continue;
      std::vector<std::uint32_t> r(loop.begin() + k, loop.end());
      r.insert(r.end(), loop.begin(), loop.begin() + k);
      if (best.empty() || less(r, best)) best = std::move(r);
    }
    loop = std::move(best);
  }
  std::sort(loops.begin(), loops.end(), less);
}

// The boundary of the Nef solid as a triangle soup, outward: every facet between a marked
// (solid) and an unmarked volume, once. CGAL's convert_nef_polyhedron_to_polygon_soup is
// not used: it emits the outer shell of every bounded volume, so a pocket of empty space
// enclosed where parts touch comes out a second time, differently triangulated; and its
// triangulation of a facet keeps only the piece next to one boundary edge, so a facet that
// a touching hole cuts in two loses a piece.
void BoundarySoup(const Nef& nef, std::vector<Point>& points,
                  std::vector<std::vector<std::size_t>>& polygons) {
  CGAL::Unique_hash_map<Nef::Vertex_const_handle, std::uint32_t> index(UINT32_MAX);
  auto id = [&](Nef::Vertex_const_handle v) {
    if (index[v] == UINT32_MAX) {
      index[v] = static_cast<std::uint32_t>(points.size());
      points.push_back(v->point());
    }
    return index[v];
  };
  Nef::Halffacet_const_iterator f;
  CGAL_forall_halffacets(f, nef) {
    // The halffacet facing the empty side: its cycles run counter-clockwise seen from
    // outside the solid.
    if (f->incident_volume()->mark() || !f->twin()->incident_volume()->mark()) continue;
    std::vector<std::vector<std::uint32_t>> loops;
    Nef::Halffacet_cycle_const_iterator fc;
    CGAL_forall_facet_cycles_of(fc, f) {
      if (!fc.is_shalfedge()) continue;  // an isolated loop: polyhedral solids have none
      const Nef::SHalfedge_const_handle start(fc);
      Nef::SHalfedge_around_facet_const_circulator h(start), end(h);
      loops.emplace_back();
      CGAL_For_all(h, end) loops.back().push_back(id(h->source()->center_vertex()));
    }
    if (loops.empty()) continue;
    CanonicalLoops(points, loops);
    // The outward normal from the loops themselves (their vector areas), not from the
    // facet's plane, whose orientation convention is CGAL's: the outer loop encloses the
    // largest area, and holes run the other way.
    K::Vector_3 normal = CGAL::NULL_VECTOR;
    for (const auto& loop : loops) {
      K::Vector_3 area = CGAL::NULL_VECTOR;
      for (std::size_t k = 0; k < loop.size(); ++k)
        area = area + CGAL::cross_product(points[loop[k]] - CGAL::ORIGIN,
                                          points[loop[(k + 1) % loop.size()]] - CGAL::ORIGIN);
      if (area.squared_length() > normal.squared_length()) normal = area;
    }
    std::optional<std::vector<std::array<std::uint32_t, 3>>> tris =
        TriangulatePlanarLoops(points, loops, normal);
    if (!tris) {
      // Loops that cross cannot bound a Nef facet; keep the outer one as a polygon, which
      // the checks downstream will report if it is wrong.
      polygons.emplace_back(loops.front().begin(), loops.front().end());
      continue;
    }
    for (const auto& t : *tris) polygons.push_back({t[0], t[1], t[2]});
  }
}

// Nef result -> surface mesh with source ids; `manifoldOnly` refuses (returns nullopt) when
// the conversion had to duplicate elements.
Result<std::optional<SM>> Convert(const NefSolid& solid, bool manifoldOnly) {
  SM out;
  SourceMap outSrc = Sources(out);
  if (solid.nef.is_empty()) return std::optional<SM>(std::move(out));
  if (manifoldOnly && !solid.nef.is_simple()) return std::optional<SM>();
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> polygons;
  BoundarySoup(solid.nef, points, polygons);
  if (polygons.empty()) return std::optional<SM>(std::move(out));
  // Nef polyhedra keep their elements in an order that follows heap addresses: renumber the
  // soup by position before the steps below, whose choices depend on its order.
  CanonicalSoupOrder(points, polygons);
  // Parts that touch share points and edges in the soup (BoundarySoup emits each Nef vertex
  // once): duplicate them, so that each part becomes its own 2-manifold component.
  SplitNonManifold(points, polygons);
  PMP::duplicate_non_manifold_edges_in_polygon_soup(points, polygons);
  PMP::orient_polygon_soup(points, polygons);
  PMP::polygon_soup_to_polygon_mesh(points, polygons, out);
  if (!CGAL::is_closed(out))
    return MakeError(ErrorCode::kInternal, "Nef polyhedron converted to an open surface");
  PMP::orient_to_bound_a_volume(out);
  outSrc = Sources(out);
  for (FaceIndex f : out.faces()) {
    std::vector<Point> pts;
    for (VertexIndex v : CGAL::vertices_around_face(out.halfedge(f), out))
      pts.push_back(out.point(v));
    if (pts.size() < 3) continue;
    auto it = solid.faces->find(KeyOf(pts[0], pts[1], pts[2]));
    if (it == solid.faces->end()) continue;
    Point centroid = CGAL::centroid(pts[0], pts[1], pts[2]);
    outSrc[f] = it->second.front().source;
    for (const SourceFace& s : it->second) {
      if (K::Triangle_3(s.p, s.q, s.r).has_on(centroid)) {
        outSrc[f] = s.source;
        break;
      }
    }
  }
  CanonicalOrder(out);
  return std::optional<SM>(std::move(out));
}

}  // namespace

Result<NefResult> NefBoolean(BooleanOp op, const NefOperand& a, const NefOperand& b) {
  COONS_ASSIGN_OR_RETURN(NefSolid na, ToNef(a));
  COONS_ASSIGN_OR_RETURN(NefSolid nb, ToNef(b));
  NefSolid r;
  switch (op) {
    case BooleanOp::kUnion:
      r.nef = na.nef.join(nb.nef);
      break;
    case BooleanOp::kDifference:
      r.nef = na.nef.difference(nb.nef);
      break;
    case BooleanOp::kIntersection:
      r.nef = na.nef.intersection(nb.nef);
      break;
  }
  r.nef = r.nef.regularization();
  r.faces = Merge(na.faces, nb.faces);
  COONS_ASSIGN_OR_RETURN(std::optional<SM> mesh, Convert(r, /*manifoldOnly=*/true));
  NefResult out;
  if (mesh)
    out.mesh = std::move(*mesh);
  else
    out.nef = std::make_shared<const NefSolid>(std::move(r));
  return out;
}

NefPtr NefTransform(const NefSolid& solid, const K::Aff_transformation_3& xf) {
  NefSolid out = solid;
  out.nef.transform(xf);
  auto faces = std::make_shared<FaceIndexByPlane>();
  for (const auto& [k, v] : *solid.faces)
    for (const SourceFace& f : v) {
      Point p = xf.transform(f.p), q = xf.transform(f.q), r = xf.transform(f.r);
      (*faces)[KeyOf(p, q, r)].push_back({p, q, r, f.source});
    }
  out.faces = std::move(faces);
  return std::make_shared<const NefSolid>(std::move(out));
}

Result<SM> NefToMesh(const NefSolid& nef) {
  COONS_ASSIGN_OR_RETURN(std::optional<SM> mesh, Convert(nef, /*manifoldOnly=*/false));
  return std::move(*mesh);
}

Result<NefPtr> NefFromMesh(const SM& mesh) {
  COONS_ASSIGN_OR_RETURN(NefSolid nef, ToNef(NefOperand{&mesh, nullptr}));
  return NefPtr(std::make_shared<const NefSolid>(std::move(nef)));
}

CGAL::Bbox_3 NefBox(const NefSolid& solid) {
  CGAL::Bbox_3 box;
  for (auto v = solid.nef.vertices_begin(); v != solid.nef.vertices_end(); ++v)
    box += v->point().bbox();
  return box;
}

bool NefEmpty(const NefSolid& solid) { return solid.nef.is_empty(); }

std::size_t NefFacetCount(const NefSolid& solid) { return solid.nef.number_of_facets(); }

}  // namespace coons::csg::exact
