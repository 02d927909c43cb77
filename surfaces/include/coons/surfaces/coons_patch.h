#pragma once
// Bilinearly blended Coons patches from four boundary curves, built exactly as one
// BSplineSurface: the boundaries are made compatible in pairs, and the patch is the sum of the
// two ruled surfaces minus the bilinear surface of the corners (The NURBS Book 10.5), all three
// degree-elevated and refined to common knots first.
//
//   S(u, v) = (1-v) c0(u) + v c1(u) + (1-u) d0(v) + u d1(v)
//             - [(1-u)(1-v) P00 + u(1-v) P10 + (1-u)v P01 + uv P11]
//
// with P00 = c0(0) = d0(0), P10 = c0(1) = d1(0), P01 = c1(0) = d0(1), P11 = c1(1) = d1(1).
// Every curve type of curves/ converts to a BSplineCurve (BezierCurve::ToBSpline, the
// interpolating splines return one).

#include "coons/curves/bspline_curve.h"
#include "coons/surfaces/bspline_surface.h"

namespace coons::surfaces {

/// Options of CoonsPatch.
struct CoonsPatchOptions {
  /// Largest distance accepted between curve ends that must meet at a corner.
  double cornerTolerance = 1e-9;
};

/// The Coons patch with S(u, 0) = c0(u), S(u, 1) = c1(u), S(0, v) = d0(v), S(1, v) = d1(v) on
/// [0, 1]^2 (each curve's domain is mapped linearly onto [0, 1]). Exact: the result reproduces
/// each boundary curve and, for bilinear boundaries, the bilinear surface.
/// Errors: a rational curve (kUnsupported: the sum of rational surfaces is not one NURBS
/// with these weights: "Coons patch boundary d1 is rational"); corners that do not meet
/// ("Coons patch corner (1, 0): c0(1) = (1, 0, 0) but d1(0) = (1, 0.1, 0), gap 0.1"), and those
/// of MakeCompatible.
Result<BSplineSurface> CoonsPatch(const curves::BSplineCurve& c0, const curves::BSplineCurve& c1,
                                  const curves::BSplineCurve& d0, const curves::BSplineCurve& d1,
                                  const CoonsPatchOptions& options = {});

}  // namespace coons::surfaces
