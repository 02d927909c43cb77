#pragma once
// Surfaces of revolution as exact NURBS (The NURBS Book A8.1): every control point of the
// profile is swept along a rational quadratic circular arc about the axis.

#include "coons/curves/bspline_curve.h"
#include "coons/surfaces/bspline_surface.h"

namespace coons::surfaces {

/// The surface swept by `profile` rotating about the line through `axisPoint` along
/// `axisDirection` (right-handed), from `startAngle` to `endAngle` (radians, measured from the
/// profile's own position). u runs along the arc on [0, 1] (rational quadratic, one Bezier
/// piece per quarter turn or less, so u is not proportional to the angle), v along the profile
/// (its own domain and knots). Any profile: rational, touching or crossing the axis (control
/// points on the axis give collapsed rows).
/// Errors: a zero or non-finite axis, non-finite angles, startAngle >= endAngle, a sweep above
/// 2 pi ("revolution angle range 7 exceeds 2 pi").
Result<BSplineSurface> Revolve(const curves::BSplineCurve& profile, const Vec3& axisPoint,
                               const Vec3& axisDirection, double startAngle, double endAngle);

}  // namespace coons::surfaces
