#pragma once
// Curves through or near given points (The NURBS Book, chapter 9).

#include <span>

#include "coons/curves/bspline_curve.h"
#include "coons/curves/parametrization.h"

namespace coons::curves {

/// Global interpolation (A9.1): the clamped B-spline of `degree` through every point, with
/// parameters from `p` normalized to [0, 1] and knots by averaging (eq. 9.8).
/// Errors: fewer than degree+1 points ("interpolation of degree 3 needs at least 4 points (2)"),
/// degree outside [1, kMaxDegree], non-finite or coincident consecutive points (non-uniform),
/// a singular system.
Result<BSplineCurve> InterpolatePoints(std::span<const Vec3> points, int degree,
                                       Parametrization p = Parametrization::kChordLength);

/// Least-squares approximation (A9.7): a clamped B-spline with `numControlPoints` control points
/// that interpolates the first and last point and minimizes the sum of squared distances at the
/// others' parameters (from `p`); knots by eq. 9.69.
/// Errors: degree outside [1, kMaxDegree], numControlPoints <= degree or > points.size(),
/// fewer than 2 points, non-finite or coincident consecutive points, a singular system.
Result<BSplineCurve> ApproximatePoints(std::span<const Vec3> points, int degree,
                                       int numControlPoints,
                                       Parametrization p = Parametrization::kChordLength);

}  // namespace coons::curves
