#pragma once
// The BSP boolean engine (`--engine bsp`): an independent, floating-point CSG evaluator in the
// classic split / clip-to / invert formulation (Naylor; csg.js), used to cross-check the exact
// engine and as a fast alternative.
//
// Method. Each operand becomes a BspTree of its triangles. Union: A.ClipTo(B); B.ClipTo(A);
// B.Invert(); B.ClipTo(A); B.Invert(); the result is A's polygons plus B's (csg.js inserts B
// into A's tree instead, which only cuts B's polygons further). Difference and intersection
// are the same with inversions (A - B = ~(~A u B), A n B = ~(~A u ~B)). Clipping returns a
// polygon uncut when no part of it is removed, so cuts by far-away planes do not fragment
// the output. The surviving polygons are then
// cleaned: vertices closer than the plane epsilon are welded, every welded vertex lying on
// another polygon's edge (within epsilon) is inserted into that edge (T-junction removal), each
// convex polygon is triangulated (best-shaped ears first; a polygon with such inserted,
// collinear vertices is fanned around an added centroid vertex so that no zero-area triangle
// appears), and triangles that collapse are dropped.
//
// Known limits (inherent to the method, documented rather than hidden):
//  - Floating point with a plane thickness epsilon = planeEpsilon * bbox diagonal (default
//    1e-9). Geometry closer than epsilon to a plane is treated as on it: features thinner
//    than epsilon are lost or merged, and the result is only as exact as double rounding of
//    the split points (on the generic test cases, volumes match the analytic values and the
//    inclusion-exclusion identities to better than 1e-13 relative).
//  - T-junctions: removed when fixTJunctions is on, by inserting existing vertices into
//    edges they lie on. A T-junction whose vertex is farther than epsilon from the edge
//    (possible after long chains of cuts accumulate rounding) is not repaired, and the mesh
//    then has boundary edges there although it is geometrically closed.
//  - Slivers: cutting creates thin polygons; triangles thinner than epsilon (twice their area
//    <= epsilon * longest edge) are dropped, which can leave a crack of width below epsilon.
//    Thin triangles above that are kept (no retriangulation for quality), and a centroid fan
//    adds one vertex per polygon that needed a T-junction fix.
//  - Coplanar faces of the two operands are resolved by csg.js's orientation rule (a face
//    coplanar with a node goes to the front when their normals agree). Boxes sharing face
//    planes, touching faces, identical operands and flush faces give the exact result (tested);
//    coplanar faces that differ by less than epsilon are merged, by more than epsilon but
//    little more, they produce slivers (above).
//  - The operands must be closed and consistently oriented (outward) for the result to be
//    meaningful; this is not checked (the engine works on polygon soups), but the result of
//    a non-closed operand is undefined.
//  - Splitting planes are chosen in input order by default (BspOptions::splitCandidates); the
//    tree of a convex operand is a chain whatever the choice, so the cost is up to quadratic
//    in the triangle count.
//  - Source ids travel with the polygons; no other attributes are interpolated.

#include "coons/csg/boolean_op.h"
#include "coons/kernel/bsp_tree.h"
#include "coons/kernel/mesh.h"
#include "coons/kernel/result.h"

namespace coons::csg {

/// Options of BspBoolean: those of the operands' trees, and two of the boolean's own.
struct BspBooleanOptions : kernel::BspOptions {
  /// Insert the vertices that lie on a polygon's edge into that edge before triangulating
  /// (removes T-junctions), so that the output is closed where possible.
  bool fixTJunctions = true;
  /// Declare each operand's bounding box as its solid's bounds (BspTree::SetSolidBounds), so
  /// that polygons far from the other operand are not pushed through its tree. Exact for
  /// closed operands (the method's precondition); off reproduces the plain csg.js clipping.
  bool useBounds = true;
};

/// Computes `a op b` with the BSP method (see the file comment for the method and its
/// limits). Either operand may be empty (the empty set). Returns a welded triangle mesh,
/// outward CCW, with per-triangle source ids taken from the operands' triangles (0 where an
/// operand carries none).
/// Errors (kInvalidArgument): out-of-range indices or a sourceIds size mismatch (names the
/// operand); a non-finite coordinate (names operand, vertex and value); planeEpsilon not
/// finite or outside (0, 1e-3]; splitCandidates outside 1..64.
Result<kernel::Mesh> BspBoolean(const kernel::Mesh& a, const kernel::Mesh& b, BooleanOp op,
                                const BspBooleanOptions& options = {});

/// Turns BSP polygons into a clean triangle mesh: welds vertices within `epsilon`, inserts
/// vertices lying on edges into them when `fixTJunctions`, triangulates and drops collapsed
/// triangles and unused vertices. Polygons must be convex and planar up to epsilon.
/// Precondition: epsilon > 0.
kernel::Mesh PolygonsToMesh(const std::vector<kernel::BspPolygon>& polygons, double epsilon,
                            bool fixTJunctions = true);

}  // namespace coons::csg
