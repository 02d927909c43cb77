#pragma once
// Curve-plane and curve-curve intersection by Bezier subdivision (convex-hull pruning) and
// Newton refinement.

#include <vector>

#include "coons/curves/bspline_curve.h"

namespace coons::curves {

/// A curve-plane intersection.
struct PlaneHit {
  double t = 0.0;
  Vec3 point{0.0};
};

/// Every crossing of the curve with the plane through `origin` with normal `normal`, in
/// increasing t (duplicates at shared knots merged). Pieces are pruned when all control points
/// are strictly on one side (variation diminishing), isolated by subdivision until the distance
/// polygon has at most one sign change, then refined by safeguarded Newton (bisection fallback).
/// Tangential touches without a sign change are found only where the distance is zero (to
/// 1e-14 * size) at a subdivision end; a curve that merely grazes the plane is not reported.
/// Errors: zero or non-finite normal/origin; kGeometry when a curve piece lies in the plane
/// ("curve lies in the plane on [0.25, 0.5]").
Result<std::vector<PlaneHit>> IntersectPlane(const BSplineCurve& curve, const Vec3& origin,
                                             const Vec3& normal);

/// A curve-curve intersection: a(s) ~ b(t).
struct CurveHit {
  double s = 0.0;
  double t = 0.0;
  Vec3 point{0.0};
  double distance = 0.0;  ///< |a(s) - b(t)| after refinement.
};

/// Intersections of two curves: pairs of Bezier pieces whose boxes overlap are subdivided until
/// small, then refined by Gauss-Newton on |a(s) - b(t)|; a hit is kept if the distance is <=
/// relativeTolerance * size. Sorted by s. Errors: tolerance not > 0; kGeometry if the curves
/// overlap along a stretch (too many candidates, "curves overlap or are tangent along a
/// stretch").
Result<std::vector<CurveHit>> IntersectCurves(const BSplineCurve& a, const BSplineCurve& b,
                                              double relativeTolerance = 1e-9);

}  // namespace coons::curves
