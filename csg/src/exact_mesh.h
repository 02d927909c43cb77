#pragma once
// The exact engine's mesh type, shared by its translation units (private to csg). Including
// this pulls in CGAL: keep it to the few .cpp files of the exact engine.

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "coons/csg/boolean_op.h"
#include "coons/kernel/math.h"
#include "coons/kernel/result.h"

namespace coons::csg::exact {

using K = CGAL::Epeck;
using Point = K::Point_3;
using SM = CGAL::Surface_mesh<Point>;
using FaceIndex = SM::Face_index;
using VertexIndex = SM::Vertex_index;
using HalfedgeIndex = SM::Halfedge_index;
using SourceMap = SM::Property_map<FaceIndex, std::uint32_t>;

inline constexpr const char* kSourceProperty = "f:coons_source";

/// The per-face source-id map of `mesh`, created (filled with 0) if absent. Surface_mesh
/// property maps are handles, so a const mesh's map is still writable through it.
inline SourceMap Sources(const SM& mesh) {
  return const_cast<SM&>(mesh).add_property_map<FaceIndex, std::uint32_t>(kSourceProperty, 0).first;
}

inline constexpr const char* kPlaneProperty = "f:coons_plane";
inline constexpr const char* kFreshProperty = "f:coons_fresh";
/// A plane id no face shares: the face's plane is known only from its points.
inline constexpr std::uint32_t kNoPlane = UINT32_MAX;

/// The per-face plane-id map of `mesh`, created if absent (each face then gets its own id,
/// its index; faces added later get kNoPlane unless their creator sets one). Invariant: faces
/// with the same id (other than kNoPlane) lie in one plane, face the same way and do not
/// overlap; they are pieces of one input face. MergeCoplanarFaces joins such neighbours
/// without exact coplanarity tests on their (constructed) points.
inline SourceMap Planes(const SM& mesh) {
  auto [map, created] =
      const_cast<SM&>(mesh).add_property_map<FaceIndex, std::uint32_t>(kPlaneProperty, kNoPlane);
  if (created)
    for (FaceIndex f : mesh.faces()) map[f] = static_cast<std::uint32_t>(f);
  return map;
}

/// The midpoint of `p`'s interval approximation: within an ulp or so of the exact point,
/// never forcing an exact evaluation. For metric decisions with thresholds far wider.
inline kernel::Vec3 ApproxPoint(const Point& p) {
  const auto& a = p.approx();
  return {CGAL::to_double(a.x()), CGAL::to_double(a.y()), CGAL::to_double(a.z())};
}

/// `box` grown by `tol` on every side.
inline CGAL::Bbox_3 Grown(const CGAL::Bbox_3& box, double tol) {
  return CGAL::Bbox_3(box.xmin() - tol, box.ymin() - tol, box.zmin() - tol, box.xmax() + tol,
                      box.ymax() + tol, box.zmax() + tol);
}

/// A solid held as a Nef polyhedron: the representation for results that are not 2-manifold
/// (parts touching along an edge or at a vertex), which surface meshes and corefinement cannot
/// carry. Defined in nef_fallback.cpp, so that only that file compiles Nef polyhedra.
struct NefSolid;
using NefPtr = std::shared_ptr<const NefSolid>;

/// An operand of a Nef boolean: exactly one of the two is set.
struct NefOperand {
  const SM* mesh = nullptr;
  NefPtr nef;
};

/// The result of a Nef boolean: a surface mesh when the result is a 2-manifold (the engine
/// returns to surface meshes), else the Nef polyhedron.
struct NefResult {
  std::optional<SM> mesh;
  NefPtr nef;
};

/// Boolean through Nef polyhedra, for the configurations corefinement refuses (operands
/// touching along edges or at vertices, non-manifold results) and for operands already held
/// as Nef polyhedra. Source ids follow the faces: every output face takes the id of the input
/// face whose plane contains it (and whose triangle contains its centroid).
/// Errors: kGeometry if a mesh operand is not closed.
Result<NefResult> NefBoolean(BooleanOp op, const NefOperand& a, const NefOperand& b);

/// Applies an affine transform exactly. Precondition: `xf` is affine and invertible.
NefPtr NefTransform(const NefSolid& nef, const K::Aff_transformation_3& xf);

/// Converts a Nef solid to a closed 2-manifold surface mesh: non-manifold edges and vertices
/// are duplicated, so the parts that touch become separate components. Source ids as in
/// NefBoolean. Errors: kInternal if the conversion does not give a closed surface.
Result<SM> NefToMesh(const NefSolid& nef);

/// The Nef solid a closed surface mesh bounds (parts that touch, with coincident vertices,
/// are joined), with the mesh's source ids. Errors: kGeometry if `mesh` is not closed.
Result<NefPtr> NefFromMesh(const SM& mesh);

/// Bounding box and emptiness of a Nef solid.
CGAL::Bbox_3 NefBox(const NefSolid& nef);
bool NefEmpty(const NefSolid& nef);
/// Number of facets (for statistics).
std::size_t NefFacetCount(const NefSolid& nef);

/// Triangulates the planar polygon with holes bounded by `loops` (cycles of indices into
/// `points`, all in one plane whose normal is `normal`), by exact constrained Delaunay
/// triangulation; a point is inside at odd nesting depth across the loops, so holes, nested
/// islands and holes touching the outer boundary all come out right. Returns triangles of
/// indices, counter-clockwise about `normal`, covering the polygon; nullopt if loops cross
/// (which would need new vertices). Loops may repeat a point (touching at a vertex).
std::optional<std::vector<std::array<std::uint32_t, 3>>> TriangulatePlanarLoops(
    const std::vector<Point>& points, const std::vector<std::vector<std::uint32_t>>& loops,
    const K::Vector_3& normal);

/// Merges edge-adjacent coplanar triangles of the same source id into planar regions and
/// retriangulates each region (constrained Delaunay, in exact arithmetic), removing the
/// region-interior vertices and the vertices where two regions meet along a straight line.
/// The surface and its topology are unchanged; only the triangulation gets coarser.
/// Faces with the same plane id (Planes) join without tests. When `mesh` has the per-face
/// kFreshProperty map (1 = a face the last corefinement cut or created), a region of faces
/// that all share one plane id and none of which is fresh is taken as already merged and is
/// kept unless it loses a vertex; the map is removed afterwards.
void MergeCoplanarFaces(SM& mesh);

/// Moves every vertex of `moving` that lies within `tolerance` of the plane of a face of
/// `fixed` which a face of `moving` (containing that vertex, with all three of its vertices
/// within `tolerance` of the plane) overlaps, exactly onto that plane; a vertex near up to
/// three independent planes goes to their common line or point. A vertex whose move would
/// make a triangle of `moving` degenerate stays. Precondition: both meshes are triangle
/// meshes. Returns the number of vertices moved (each by at most about 4 * tolerance);
/// 0 if `tolerance` <= 0.
std::size_t SnapNearCoplanar(SM& moving, const SM& fixed, double tolerance);

/// Removes slivers, triangles thinner than `tolerance` that booleans of nearly coplanar
/// operands leave: a needle (an edge shorter than `tolerance`) loses that edge by a collapse
/// into one of its ends, and a cap (its apex within `tolerance` of the opposite edge, between
/// its ends) loses that edge by a flip. Both move the surface by less than `tolerance` and
/// keep it a closed 2-manifold (link condition; faces around a moved vertex must not turn
/// over). Faces moved off their plane lose their plane id; changed faces are marked fresh
/// when the kFreshProperty map is present. If the changed faces would intersect others
/// (exact test), the mesh is left as it was. Precondition: a closed triangle mesh free of
/// self-intersections. Returns the number of collapses and flips kept; 0 if `tolerance` <= 0.
std::size_t RemoveSlivers(SM& mesh, double tolerance);

/// Whether `mesh` has a face RemoveSlivers would act on (a needle or a cap under
/// `tolerance`), without changing it. Precondition: a triangle mesh.
bool HasSlivers(const SM& mesh, double tolerance);

/// The canonical order of `points`: exact lexicographic (x, y, z); coincident points are
/// ordered by the sorted positions `neighbours(i)` returns for them, then by index. Returns
/// the indices of `points` in that order. Used so that results do not depend on the order in
/// which CGAL numbered them, which follows heap addresses (canonical_order.cpp).
std::vector<std::uint32_t> CanonicalVertexOrder(
    const std::vector<Point>& points,
    const std::function<std::vector<Point>(std::uint32_t)>& neighbours);

/// Renumbers a polygon soup canonically: the points in CanonicalVertexOrder (neighbours taken
/// from the polygons' edges), each polygon rotated to start at its smallest index
/// (orientation kept), the polygons sorted.
void CanonicalSoupOrder(std::vector<Point>& points,
                        std::vector<std::vector<std::size_t>>& polygons);

/// Rebuilds `mesh` with its vertices in CanonicalVertexOrder and its faces sorted by their
/// (rotated) vertex sequences, carrying the source, plane and fresh face maps. The surface,
/// its points and its properties are unchanged; only the numbering (and so every later
/// order-dependent choice) becomes a function of the geometry. Precondition: `mesh` is a
/// valid surface mesh; if re-adding its faces fails, it is left as it was.
void CanonicalOrder(SM& mesh);

}  // namespace coons::csg::exact
