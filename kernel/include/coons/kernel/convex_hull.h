#pragma once
// Convex hulls of point sets in the plane and in space (OpenSCAD's hull()).

#include <span>
#include <vector>

#include "coons/kernel/math.h"
#include "coons/kernel/mesh.h"
#include "coons/kernel/region2.h"
#include "coons/kernel/result.h"

namespace coons::kernel {

/// The convex hull of `points` in the plane: its vertices counter-clockwise, collinear and
/// duplicate points left out. Fewer than 3 non-collinear points give an empty outline.
/// Precondition: finite coordinates.
Outline2 ConvexHull2(std::span<const Vec2> points);

/// The convex hull of `points` as a closed, outward triangle mesh with exact predicates:
/// coplanar and duplicate points are left out of its vertices. Points that are all coplanar
/// (or fewer than 4) give an empty mesh. Errors: kInvalidArgument for a non-finite point.
Result<Mesh> ConvexHull3(std::span<const Vec3> points);

/// ConvexHull3, then, while a hull triangle has area <= areaTolerance * (box diagonal)^2 (what
/// CheckMesh calls degenerate: exact hulls of rounded points have such slivers where corners
/// are nearly collinear), the corner at its widest angle is dropped and the hull of the
/// remaining corners taken again. The result is the hull of a subset of the points, within
/// about areaTolerance * diagonal of the exact hull. For hull() and minkowski() of
/// tessellated solids. Errors: those of ConvexHull3.
Result<Mesh> ConvexHull3WithoutSlivers(std::span<const Vec3> points, double areaTolerance = 1e-13);

}  // namespace coons::kernel
