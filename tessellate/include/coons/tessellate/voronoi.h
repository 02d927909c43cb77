#pragma once
// The Voronoi diagram of planar points, as the dual of their Delaunay triangulation, with
// every cell clipped to a box.

#include <span>
#include <vector>

#include "coons/kernel/aabb.h"
#include "coons/kernel/math.h"
#include "coons/kernel/region2.h"
#include "coons/kernel/result.h"
#include "coons/tessellate/delaunay.h"

namespace coons::tessellate {

struct VoronoiDiagram {
  /// One cell per input point: the points of `box` (in x, y) at least as close to that point
  /// as to any other, a convex polygon counter-clockwise. Coincident points share one cell,
  /// given to their representative; the others' cells are empty, as is the cell of a point
  /// whose region misses the box.
  std::vector<kernel::Outline2> cells;
  /// The triangulation the cells are dual to.
  Triangulation2 delaunay;
};

/// The Voronoi diagram of `points` clipped to the box's x, y extent: each cell is the box cut by
/// the bisectors with the point's Delaunay neighbours (the neighbours along the line for
/// collinear points), so cells of hull points, unbounded in the plane, end at the box. Cell
/// vertices are constructed in doubles (the topology comes from the exact triangulation).
/// Errors: those of Delaunay; kInvalidArgument for an empty or non-finite box.
Result<VoronoiDiagram> Voronoi(std::span<const kernel::Vec2> points, const kernel::AABB& box);

}  // namespace coons::tessellate
