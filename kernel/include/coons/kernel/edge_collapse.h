#pragma once
// Collapse of short edges, a local simplification that keeps parts that only touch apart.

#include <cstddef>

#include "coons/kernel/mesh.h"

namespace coons::kernel {

/// Collapses every edge no longer than `tolerance` (the vertices an edge joins, and chains of
/// such edges, become the lowest-numbered of them, which keeps its position), drops the
/// triangles that collapse, and removes pairs of triangles left on the same three vertices
/// with opposite orientations (a fin of zero volume). Unlike welding by position it never
/// joins vertices that no short edge connects, so parts that touch keep their own copies.
/// Vertices no triangle uses any more are dropped (the others keep their order). The result
/// may be non-manifold where a collapse violates the link condition: callers check it. Source
/// ids follow the triangles.
/// Precondition: mesh.IndicesValid(). Returns the number of triangles removed.
std::size_t CollapseShortEdges(Mesh& mesh, double tolerance);

}  // namespace coons::kernel
