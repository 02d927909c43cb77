#pragma once
// Triangulation of planar regions with holes (extrusion caps, filled 2D output).

#include <vector>

#include "coons/kernel/mesh.h"
#include "coons/kernel/region2.h"
#include "coons/kernel/result.h"

namespace coons::tessellate {

/// Triangulates a sanitized region (kernel::Region2: simple outlines, counter-clockwise outer
/// boundaries, clockwise holes, touching at most at isolated vertices) using only its
/// vertices. Triangles index the region's vertices numbered outline after outline (outline 0
/// vertex 0 is 0, outline 1 starts at outlines[0].size(), ...) and are counter-clockwise.
/// Every triangle has positive area and together they cover the region exactly, so each
/// outline edge is the edge of exactly one triangle. Method: each hole is bridged to a vertex
/// of its outline that it sees (exact orientation predicates), then the single loop is cut
/// into ears. Outlines with zero area (and fewer than 3 vertices) are left out. Errors:
/// kGeometry when the region is not sanitized as required (no ear or bridge is found).
/// Precondition: where outlines touch, each occurrence of the shared point has its own wedge
/// of the region (as JoinTouchingOutlines leaves them).
Result<std::vector<kernel::Triangle>> TriangulateRegion(const kernel::Region2& region);

/// The same region with its outlines reconnected where they touch so that every occurrence of
/// a shared point bounds its own wedge of the region: a hole touching its outer boundary at a
/// vertex becomes part of that boundary (one outline passing the point twice), and an outline
/// that touches itself around a hole is split there. Outlines that touch from outside (two
/// squares corner to corner) are kept. Extrusions build walls and caps from the result, so
/// that each wedge gets its own vertex and the solid stays 2-manifold.
kernel::Region2 JoinTouchingOutlines(const kernel::Region2& region);

}  // namespace coons::tessellate
