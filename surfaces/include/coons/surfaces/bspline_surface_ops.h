#pragma once
// Exact structural operations on B-spline/NURBS surfaces (The NURBS Book, 5.3 and 5.5): knot
// insertion, degree elevation and splitting in u or v. Each applies the curve algorithm of
// curves/bspline_ops.h to every row or column of homogeneous control points, so rational
// surfaces are handled exactly and the surface does not change (to rounding).

#include <utility>
#include <vector>

#include "coons/surfaces/bspline_surface.h"

namespace coons::surfaces {

/// A parameter direction of a tensor-product surface.
enum class Direction { kU, kV };

/// The same surface with u and v exchanged: T(v, u) = S(u, v).
BSplineSurface Transposed(const BSplineSurface& s);

/// Inserts the knot t `times` times in direction `d` (Boehm, A5.3). Errors as
/// curves::InsertKnot, prefixed "u: " or "v: " ("u: cannot insert knot 0.5 3 times: ...").
Result<BSplineSurface> InsertKnot(const BSplineSurface& s, Direction d, double t, int times = 1);

/// Inserts every value of `knots` once in direction `d`. Errors as curves::RefineKnots.
Result<BSplineSurface> RefineKnots(const BSplineSurface& s, Direction d,
                                   const std::vector<double>& knots);

/// Raises the degree in direction `d` by `times` (A5.10). Errors: times < 0, resulting degree
/// above curves::kMaxDegree.
Result<BSplineSurface> ElevateDegree(const BSplineSurface& s, Direction d, int times = 1);

/// Splits at t in direction `d` into the parts over [t0, t] and [t, t1] (same
/// parametrization as the original). Errors: t not finite or not strictly inside the domain.
Result<std::pair<BSplineSurface, BSplineSurface>> Split(const BSplineSurface& s, Direction d,
                                                        double t);

/// Rebuilds a surface from homogeneous control points (w P, w), row-major with u outer; drops
/// the weights when `rational` is false. Errors as BSplineSurface::Create.
Result<BSplineSurface> FromHomogeneous(int degreeU, int degreeV, std::vector<double> knotsU,
                                       std::vector<double> knotsV, int numU, int numV,
                                       const std::vector<Vec4>& homogeneous, bool rational);

/// Homogeneous control points (w P, w) of s, row-major with u outer (w = 1 when polynomial).
std::vector<Vec4> HomogeneousControlPoints(const BSplineSurface& s);

}  // namespace coons::surfaces
