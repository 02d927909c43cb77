#pragma once
// Triangulation of simple (possibly concave, possibly slightly non-planar) 3D polygons.

#include <vector>

#include "coons/kernel/math.h"
#include "coons/kernel/mesh.h"

namespace coons::tessellate {

/// Triangulates the polygon `loop` (indices into `points`, in order, either winding) by ear
/// clipping in the plane of its Newell normal. Triangles keep the loop's winding. Consecutive
/// duplicate indices and repeated coincident points are skipped. A loop that is not simple in
/// projection (self-intersecting) still yields loop.size()-2 triangles covering it: when no
/// ear is found the remaining polygon is fanned. Loops with fewer than 3 distinct vertices
/// give no triangles.
std::vector<kernel::Triangle> TriangulatePolygon(const std::vector<kernel::Vec3>& points,
                                                 const std::vector<std::uint32_t>& loop);

}  // namespace coons::tessellate
