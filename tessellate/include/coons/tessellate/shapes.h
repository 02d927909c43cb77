#pragma once
// OpenSCAD's 2D primitives as regions: square, circle, polygon.

#include <cstddef>
#include <vector>

#include "coons/kernel/math.h"
#include "coons/kernel/region2.h"
#include "coons/tessellate/fragments.h"

namespace coons::tessellate {

/// `n` points of a circle of radius `r` at angles 360 j / n degrees, counter-clockwise from
/// +x, with OpenSCAD's degree-exact trigonometry (so circle() and cylinder() vertices agree
/// with OpenSCAD's bit for bit).
kernel::Outline2 CirclePoints(double r, int n);

/// square(size, center): counter-clockwise from the corner at the origin (or at -size/2), as
/// OpenSCAD lists them. A size <= 0 on either axis (or not finite) gives an empty region.
/// Sanitized.
kernel::Region2 SquareRegion(const kernel::Vec2& size, bool center);

/// circle(r): FragmentCount(r) points (see CirclePoints). r <= 0 or not finite gives an
/// empty region. Sanitized.
kernel::Region2 CircleRegion(double r, const Fragments& fragments);

/// polygon(points, paths): each path an outline of `points` (indices the caller has checked),
/// or with no paths one outline through all points, as given (OpenSCAD reads it by the
/// even-odd rule; evaluation sanitizes it). Outlines with fewer than 3 points are dropped.
kernel::Region2 PolygonRegion(const std::vector<kernel::Vec2>& points,
                              const std::vector<std::vector<std::size_t>>& paths);

}  // namespace coons::tessellate
