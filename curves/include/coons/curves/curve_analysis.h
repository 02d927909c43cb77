#pragma once
// Differential geometry and metric queries on B-spline/NURBS curves: arc length (adaptive
// Gauss-Legendre with an error bound) and its inverse, closest point, curvature, torsion,
// Frenet and rotation-minimizing frames, tight bounding boxes.

#include <span>
#include <vector>

#include "coons/curves/bspline_curve.h"

namespace coons::curves {

/// An arc length and a bound on its absolute error.
struct ArcLength {
  double length = 0.0;
  double errorBound = 0.0;
};

/// Length of C over [t0, t1] by adaptive 10-point Gauss-Legendre on each knot span; intervals
/// are halved until two levels agree to `relativeTolerance` * (length so far + size).
/// errorBound sums |coarse - fine| over the accepted intervals (a conservative estimate).
/// Errors: t0/t1 not finite or outside the domain, t0 > t1, tolerance not > 0.
Result<ArcLength> ArcLengthOf(const BSplineCurve& curve, double t0, double t1,
                              double relativeTolerance = 1e-13);
/// Length over the whole domain. Errors: tolerance not > 0.
Result<ArcLength> ArcLengthOf(const BSplineCurve& curve, double relativeTolerance = 1e-13);

/// The parameter t with length(t0, t) = s (Newton on the arc-length function, safeguarded by
/// bisection), to |length(t) - s| <= tolerance * total length. Errors: s < 0 or > total length
/// (quoted), tolerance not > 0.
Result<double> ParameterAtLength(const BSplineCurve& curve, double s,
                                 double relativeTolerance = 1e-12);

/// A point on a curve nearest to a query point.
struct ClosestPoint {
  double t = 0.0;
  Vec3 point{0.0};
  double distance = 0.0;
};

/// Closest point, global: branch and bound over the Bezier pieces (a piece whose control box is
/// farther than the best distance found cannot contain the answer), best-first, with Newton on
/// C'(t).(C(t) - q) = 0 inside every piece visited; the domain ends are candidates too.
/// Errors: q not finite.
Result<ClosestPoint> ClosestPointOn(const BSplineCurve& curve, const Vec3& q);

/// Curvature |C' x C''| / |C'|^3 at t. Errors: t bad (as Point), C'(t) = 0 (kGeometry,
/// "curve is singular at t = 0.5: zero first derivative").
Result<double> Curvature(const BSplineCurve& curve, double t);
/// Torsion (C' x C'').C''' / |C' x C''|^2. Errors: as Curvature, and zero curvature
/// (kGeometry, "torsion undefined at t = 0.5: zero curvature").
Result<double> Torsion(const BSplineCurve& curve, double t);

/// An orthonormal frame at a curve point.
struct Frame {
  Vec3 origin{0.0};
  Vec3 tangent{0.0};
  Vec3 normal{0.0};
  Vec3 binormal{0.0};
};

/// Frenet frame (T, N, B) at t. Errors: as Torsion (N is undefined where the curvature vanishes).
Result<Frame> FrenetFrame(const BSplineCurve& curve, double t);

/// Rotation-minimizing frames at increasing parameters `ts` by the double-reflection method
/// (Wang, Juttler, Zheng, Liu 2008). `initialNormal` is projected perpendicular to the first
/// tangent; a zero vector picks any perpendicular. Errors: ts empty, not finite, outside the
/// domain or not increasing; a zero tangent at a sample; initialNormal parallel to the tangent.
Result<std::vector<Frame>> RotationMinimizingFrames(const BSplineCurve& curve,
                                                    std::span<const double> ts,
                                                    const Vec3& initialNormal = Vec3(0.0));

/// A box containing the curve and at most `relativeTolerance` * size larger than the tightest
/// one on each side: the control box (convex hull property) refined by subdividing the
/// Bezier pieces whose control boxes stick out. Errors: tolerance not > 0.
Result<kernel::AABB> TightBoundingBox(const BSplineCurve& curve, double relativeTolerance = 1e-9);

}  // namespace coons::curves
