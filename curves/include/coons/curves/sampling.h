#pragma once
// Adaptive sampling of a curve to a chordal and an angular tolerance.

#include <vector>

#include "coons/curves/bspline_curve.h"

namespace coons::curves {

/// Tolerances of SampleAdaptive.
struct SampleOptions {
  double chordalTolerance = 1e-3;  ///< Max distance of the curve from the polyline (absolute).
  double angularTolerance = 0.1;   ///< Max turn (rad) of the control polygon within one chord.
  int maxDepth = 24;               ///< Subdivision depth limit per Bezier piece.
};

/// A polyline approximation: increasing parameters and their curve points (both ends
/// included).
struct CurveSamples {
  std::vector<double> params;
  std::vector<Vec3> points;
};

/// Samples the curve so that each chord is within the tolerances: every Bezier piece is split
/// in halves until its control points lie within chordalTolerance of the chord (so the curve
/// does, by the convex-hull property) and its control legs turn by at most angularTolerance.
/// Errors: tolerances not > 0 or not finite, maxDepth outside [0, 60].
Result<CurveSamples> SampleAdaptive(const BSplineCurve& curve, const SampleOptions& options = {});

}  // namespace coons::curves
