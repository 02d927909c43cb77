#pragma once
// Local repairs of triangle meshes that keep the surface in place.

#include <cstddef>

#include "coons/kernel/mesh.h"

namespace coons::kernel {

/// Removes "cap" triangles: triangles with three distinct vertices of which one lies on the
/// segment between the other two (zero area), as rounding leaves them. Each cap is removed by
/// flipping its longest edge with the neighbouring triangle across it, which replaces the
/// pair by two triangles with the same outline. A flip is made only when the new edge does
/// not exist yet and both new triangles have positive area in the neighbour's orientation.
/// Area is measured with `areaTolerance` as in MeshCheckOptions. Preconditions: the mesh is
/// edge-manifold and consistently oriented. Returns the number of flips made.
std::size_t FlipCapTriangles(Mesh& mesh, double areaTolerance = 1e-14);

/// Removes flat tips that no edge flip can mend. A zero-area cap (a, b, c), with c on its
/// long edge a-b, whose neighbour across a-b is (b, a, d) with c and d already joined by an
/// edge, takes no flip (it would double that edge). Where a (or b) is then a vertex of exactly
/// three triangles, the cap, its neighbour and the triangle on c-d, and lies in the plane of
/// its link (within areaTolerance times the squared diagonal, times the diagonal, of volume),
/// the three triangles become the one triangle its link spans, with the neighbour's source
/// id. No vertex moves; the tip vertex stays in `positions`, unreferenced. Area is measured
/// as in MeshCheckOptions. Preconditions: the mesh is edge-manifold and consistently
/// oriented. Returns the number of tips removed.
std::size_t RemoveFlatCapTips(Mesh& mesh, double areaTolerance = 1e-14);

/// Flips the zero-area caps FlipCapTriangles refuses because the new edge c-d exists already,
/// and parts the two sheets that then share c-d. A cap (a, b, c) with neighbour (b, a, d)
/// becomes (a, d, c), (d, b, c) (both of positive area, facing as the neighbour did); the new
/// pair and the pair already on c-d are taken as separate sheets through the edge, and every
/// fan of triangles around c (or, if c is one fan, around d) but the first gets its own copy
/// of that vertex, after which a pinch left at the other end is parted the same way. The
/// parts then touch along c-d, with coincident vertices, as touching solids do. Where both
/// ends are one fan (the sheets are joined around both), the cap stays. Area is measured as
/// in MeshCheckOptions. Preconditions: the mesh is edge-manifold and consistently oriented.
/// Returns the number of caps flipped.
std::size_t FlipCapsApart(Mesh& mesh, double areaTolerance = 1e-14);

/// Collapses every edge no longer than `tolerance` (the vertices an edge joins, and chains of
/// such edges, become the lowest-numbered of them, which keeps its position), drops the
/// triangles that collapse, and removes pairs of triangles left on the same three vertices
/// with opposite orientations (a fin of zero volume). Unlike welding by position it never
/// joins vertices that no short edge connects, so parts that touch keep their own copies.
/// Vertices no triangle uses any more are dropped (the others keep their order). The result
/// may be non-manifold where a
/// collapse violates the link condition: callers check it. Source ids follow the triangles.
/// Precondition: mesh.IndicesValid(). Returns the number of triangles removed.
std::size_t CollapseShortEdges(Mesh& mesh, double tolerance);

/// Makes nearly axis-aligned planar faces exactly axis-aligned: every set of edge-adjacent
/// triangles whose normals lie within 1e-9 of a coordinate axis, and whose vertices differ
/// along that axis by at most `tolerance`, gets one common coordinate on that axis: the value
/// most of its vertices have (the smallest of those on a tie), replaced by the double with the
/// fewest significant decimal digits within arithmetic noise of it (64 ulps of the mesh's
/// largest coordinate, at most `tolerance`), so that 1.7500000000000002 becomes 1.75 again.
/// That choice depends on the coordinate alone, so copies of one face that picked up
/// different noise under different transforms agree afterwards. A box turned by a rotation that
/// is a permutation of the axes only up to the last bits (120 degrees about a diagonal,
/// computed in doubles) becomes exactly axis-aligned again, so that booleans with other such
/// boxes meet exact coincidences instead of slivers an ulp thick. Vertices move by at most
/// `tolerance`, along one axis per face (faces already exactly on one coordinate can move
/// by that noise onto the shorter decimal). Precondition: mesh.IndicesValid(). Returns the
/// number of vertex coordinates changed.
std::size_t SnapNearAxisFaces(Mesh& mesh, double tolerance);

}  // namespace coons::kernel
