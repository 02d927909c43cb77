#pragma once
// Delaunay triangulation of points in the plane, with exact predicates.

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "coons/kernel/math.h"
#include "coons/kernel/result.h"

namespace coons::tessellate {

/// A triangulation of a planar point set.
struct Triangulation2 {
  /// Counter-clockwise triangles, as indices into the input points. Of coincident input
  /// points one stands for all (see `representative`).
  std::vector<std::array<std::uint32_t, 3>> triangles;
  /// For each input point, the input point at the same position that the triangles use
  /// (itself, or a coincident point inserted before it).
  std::vector<std::uint32_t> representative;
  /// The convex hull's vertices, counter-clockwise, with points on hull edges included
  /// (every input point on the hull's boundary, duplicates as their representative).
  std::vector<std::uint32_t> hull;
};

/// The Delaunay triangulation of `points`: no point lies strictly inside the circumcircle of
/// any triangle (checked with the exact InCircle predicate). Cocircular points admit several
/// Delaunay triangulations; which one is returned depends only on the input (insertion
/// follows a spatial sort of the points, randomized with a fixed seed), never on timing.
/// Fewer than three distinct points, or all of them collinear, give no triangles (the hull
/// then lists the points along their line, from one end to the other).
///
/// Incremental insertion with Lawson flips over a triangulation closed by a vertex at
/// infinity, points inserted in a biased randomized order along a Hilbert curve, located by a
/// remembering stochastic walk from the last insertion. Errors: kInvalidArgument naming the
/// first non-finite point; kLimitExceeded for more than 2^31 points.
Result<Triangulation2> Delaunay(std::span<const kernel::Vec2> points);

}  // namespace coons::tessellate
