#pragma once
// Interpolating cubic splines: Hermite, Cardinal, Catmull-Rom (uniform, centripetal, chordal),
// Kochanek-Bartels and natural/clamped/periodic C2 splines.
//
// Every one of them is returned exactly as a cubic BSplineCurve in piecewise Bezier form
// (interior knots of multiplicity 3 at the interpolation parameters), so that the one
// evaluator, tessellator and continuity checker serve them all.

#include <span>
#include <vector>

#include "coons/curves/bspline_curve.h"
#include "coons/curves/parametrization.h"

namespace coons::curves {

/// Piecewise cubic Hermite through points[k] at params[k], k = 0..N-1. Segment k runs on
/// [params[k], params[k+1]] with C'(params[k]+) = startTangents[k] and C'(params[k+1]-) =
/// endTangents[k] (derivatives with respect to the curve parameter), k = 0..N-2.
/// Errors: N < 2, size mismatches (quoted), params not strictly increasing, non-finite values.
Result<BSplineCurve> HermiteSpline(std::span<const double> params, std::span<const Vec3> points,
                                   std::span<const Vec3> startTangents,
                                   std::span<const Vec3> endTangents);

/// Cardinal spline with tension t: tangent at P_k is (1-t)/2 (P_{k+1} - P_{k-1}), unit
/// parameter steps. Interpolates P_1..P_{N-2} on [0, N-3] (P_0 and P_{N-1} only shape the end
/// tangents). t = 0 is uniform Catmull-Rom. Errors: N < 4, tension not finite, non-finite points.
Result<BSplineCurve> CardinalSpline(std::span<const Vec3> points, double tension);

/// Catmull-Rom spline with knot exponent alpha (0 uniform, 0.5 centripetal, 1 chordal), as
/// Barry-Goldman define it; interpolates P_1..P_{N-2}; parameters start at 0 at P_1.
/// Errors: N < 4, alpha outside [0, 1], coincident consecutive points with alpha > 0.
Result<BSplineCurve> CatmullRomSpline(std::span<const Vec3> points, double alpha);
/// Same with alpha from a Parametrization.
Result<BSplineCurve> CatmullRomSpline(std::span<const Vec3> points, Parametrization p);

/// Tension, continuity and bias of one Kochanek-Bartels key (all 0 = Catmull-Rom).
struct KochanekBartelsKey {
  double tension = 0.0;
  double continuity = 0.0;
  double bias = 0.0;
};

/// Kochanek-Bartels spline, unit parameter steps, interpolating P_1..P_{N-2} on [0, N-3].
/// `keys` has one entry per point or a single entry used for all. Outgoing tangent at P_k:
/// (1-t)(1+b)(1-c)/2 (P_k-P_{k-1}) + (1-t)(1-b)(1+c)/2 (P_{k+1}-P_k); incoming:
/// (1-t)(1+b)(1+c)/2 (P_k-P_{k-1}) + (1-t)(1-b)(1-c)/2 (P_{k+1}-P_k).
/// Errors: N < 4, keys.size() not 1 or N, non-finite values.
Result<BSplineCurve> KochanekBartelsSpline(std::span<const Vec3> points,
                                           std::span<const KochanekBartelsKey> keys);

/// End conditions of a C2 cubic spline.
enum class CubicEnd {
  kNatural,   ///< Zero second derivative at both ends.
  kClamped,   ///< Given first derivatives at both ends.
  kPeriodic,  ///< Closed curve: the last point joins the first with C2 continuity.
};

/// Options of CubicSpline.
struct CubicSplineOptions {
  CubicEnd end = CubicEnd::kNatural;
  Parametrization parametrization = Parametrization::kUniform;
  Vec3 startTangent{0.0};  ///< C'(t_0) for kClamped.
  Vec3 endTangent{0.0};    ///< C'(t_end) for kClamped.
};

/// The C2 cubic spline through all points (moment method). Periodic splines add the closing
/// segment P_{N-1} -> P_0 (do not repeat P_0). Errors: N < 2 (N < 3 periodic), non-finite
/// values, coincident consecutive points with a non-uniform parametrization.
Result<BSplineCurve> CubicSpline(std::span<const Vec3> points,
                                 const CubicSplineOptions& options = {});

}  // namespace coons::curves
