#pragma once
// Exact structural operations on B-spline/NURBS curves (The NURBS Book, chapter 5): knot
// insertion and refinement (Boehm, A5.1), knot removal within tolerance (A5.8), degree
// elevation (A5.9), clamping, decomposition into Bezier segments and splitting.
// All of them work on homogeneous control points, so rational curves are handled exactly.

#include <utility>
#include <vector>

#include "coons/curves/bezier_curve.h"
#include "coons/curves/bspline_curve.h"

namespace coons::curves {

/// Inserts the knot u `times` times (Boehm / A5.1). The curve is unchanged.
/// Errors: u not finite or not strictly inside the domain, times < 0, or the multiplicity
/// would exceed the degree ("cannot insert knot 0.5 2 times: multiplicity 2 + 2 > degree 3").
Result<BSplineCurve> InsertKnot(const BSplineCurve& curve, double u, int times = 1);

/// Inserts every value of `newKnots` (any order, repeats allowed) once. Errors as InsertKnot for
/// the first offending value.
Result<BSplineCurve> RefineKnots(const BSplineCurve& curve, const std::vector<double>& newKnots);

/// Outcome of RemoveKnot.
struct KnotRemoval {
  BSplineCurve curve;         ///< The curve with `removed` fewer copies of the knot.
  int removed = 0;            ///< How many copies could be removed within the tolerance (0..times).
  double maxDeviation = 0.0;  ///< Bound on the geometric change measured on the control points.
};

/// Removes the interior knot u up to `times` times while the curve moves by at most
/// `tolerance` (A5.8; the test is done on homogeneous control points, with the book's
/// conversion from a distance to a homogeneous tolerance). Errors: u not an interior knot,
/// times < 1, tolerance < 0 or not finite.
Result<KnotRemoval> RemoveKnot(const BSplineCurve& curve, double u, int times, double tolerance);

/// The same curve with degree raised by `times` (A5.9). Unclamped curves are clamped first.
/// Errors: times < 0, resulting degree > kMaxDegree.
Result<BSplineCurve> ElevateDegree(const BSplineCurve& curve, int times = 1);

/// The same curve with a clamped knot vector (end knots of multiplicity degree+1) on the same
/// domain. Clamped input is returned as is.
BSplineCurve Clamped(const BSplineCurve& curve);

/// One Bezier piece of a decomposition, on [t0, t1] of the original parameter.
struct BezierPiece {
  BezierCurve curve;
  double t0 = 0.0, t1 = 1.0;
};

/// The Bezier segments of the curve, one per non-empty knot span, in order.
/// C(t) = piece.curve((t - t0) / (t1 - t0)). Never fails for a valid curve.
std::vector<BezierPiece> DecomposeToBezier(const BSplineCurve& curve);

/// Splits at t into [t0, t] and [t, t1] (both clamped, same parametrization as the original).
/// Errors: t not strictly inside the domain.
Result<std::pair<BSplineCurve, BSplineCurve>> Split(const BSplineCurve& curve, double t);

}  // namespace coons::curves
