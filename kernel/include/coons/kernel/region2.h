#pragma once
// A planar region: the 2D geometry of OpenSCAD's square, circle, polygon, text, offset and 2D
// booleans, and the profile that extrusions sweep.

#include <cstddef>
#include <vector>

#include "coons/kernel/aabb.h"
#include "coons/kernel/math.h"
#include "coons/kernel/transform.h"

namespace coons::kernel {

/// A closed outline: its vertices in order, the closing edge from the last back to the first
/// implicit (the first vertex is not repeated).
using Outline2 = std::vector<Vec2>;

/// A region of the plane bounded by outlines.
///
/// Two states, as OpenSCAD's Polygon2d has:
/// - as given (`sanitized` false): outlines in any orientation, possibly overlapping or
///   self-intersecting (a polygon() as written). The region is the set of points with odd
///   winding number (even-odd rule), OpenSCAD's reading of polygon(points, paths).
/// - sanitized (`sanitized` true, what every 2D boolean, offset and transform of a sanitized
///   region gives): outlines are simple and pairwise disjoint except at isolated vertices,
///   outer boundaries counter-clockwise and holes clockwise, so the region is the set of
///   points with positive winding number and SignedArea sums to its area.
struct Region2 {
  std::vector<Outline2> outlines;
  bool sanitized = false;

  bool Empty() const { return outlines.empty(); }
  std::size_t VertexCount() const;
  bool operator==(const Region2&) const = default;
};

/// Signed area of one outline by the shoelace formula (compensated summation):
/// positive for counter-clockwise. Outlines with fewer than 3 vertices give 0.
double SignedArea(const Outline2& outline);

/// The region's area: the sum of its outlines' signed areas. Meaningful for sanitized regions
/// (for a region as given it is the signed sum, not the even-odd area).
double Area(const Region2& region);

/// Bounding box in the z = 0 plane (z of min and max is 0); empty for an empty region.
AABB Bounds(const Region2& region);

/// True if every coordinate is finite.
bool IsFinite(const Region2& region);

/// The 2D affine part of a 3D transform, as OpenSCAD applies multmatrix to 2D children: the
/// upper-left 2x2 block and the x, y translation (z rows and columns dropped).
struct Affine2 {
  Mat3 m{1.0};  ///< column-major, last row (0, 0, 1)
  Vec2 Apply(const Vec2& p) const { return Vec2(m * Vec3(p, 1.0)); }
  double Determinant() const { return m[0][0] * m[1][1] - m[1][0] * m[0][1]; }
};
Affine2 ToAffine2(const Transform& xf);

/// The region under `xf`. A transform that mirrors (negative determinant) reverses every
/// outline, so a sanitized region stays sanitized (CCW outer boundaries). A singular transform
/// (determinant 0) gives an empty region.
Region2 Transformed(const Region2& region, const Affine2& xf);
Region2 Transformed(const Region2& region, const Transform& xf);

}  // namespace coons::kernel
