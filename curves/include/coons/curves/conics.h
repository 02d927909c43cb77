#pragma once
// Exact conics as rational quadratic NURBS (The NURBS Book, chapter 7).

#include "coons/curves/bezier_curve.h"
#include "coons/curves/bspline_curve.h"

namespace coons::curves {

/// Circular arc of `radius` around `center` in the plane spanned by the orthonormalized
/// `xAxis` and `yAxis`, from angle `start` to `end` (radians, end > start, end - start <= 2 pi),
/// as a rational quadratic NURBS with ceil((end-start)/(pi/2)) Bezier pieces (A7.1). The
/// parameter runs over [0, 1] (not proportional to the angle).
/// Errors: radius <= 0 or not finite, axes degenerate or parallel, start >= end or a sweep
/// above 2 pi.
Result<BSplineCurve> CircularArc(const Vec3& center, const Vec3& xAxis, const Vec3& yAxis,
                                 double radius, double start, double end);

/// Full circle (four quarter arcs, nine control points) with the given unit normal.
/// Errors: radius <= 0, zero normal.
Result<BSplineCurve> Circle(const Vec3& center, const Vec3& normal, double radius);

/// Full ellipse with semi-axes along a (length |a|) and b (must be orthogonal to a).
/// Errors: zero or non-orthogonal axes (|a.b| > 1e-12 |a||b|).
Result<BSplineCurve> Ellipse(const Vec3& center, const Vec3& a, const Vec3& b);

/// Conic arc from p0 to p2 with tangent-intersection point p1 and middle weight w:
/// w < 1 ellipse, w = 1 parabola, w > 1 hyperbola. Errors: w <= 0, non-finite input.
Result<BezierCurve> ConicArc(const Vec3& p0, const Vec3& p1, const Vec3& p2, double w);

}  // namespace coons::curves
