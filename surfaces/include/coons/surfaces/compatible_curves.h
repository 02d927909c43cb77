#pragma once
// Making B-spline curves compatible (The NURBS Book 10.3): the same degree, the same knot
// vector and the same parameter domain [0, 1], without changing their shapes. This is the first
// step of every tensor-product construction from curves (ruled surfaces, lofts, Coons patches).

#include <span>
#include <vector>

#include "coons/curves/bspline_curve.h"
#include "coons/surfaces/bspline_surface.h"

namespace coons::surfaces {

/// The curves, each clamped, reparametrized linearly onto [0, 1], degree-elevated to the
/// highest degree among them, and refined to the union of their knots (a knot value gets the
/// highest multiplicity it has in any curve). If any curve is rational, all results carry
/// weights. Curve i of the result traces curve i of the input (same points, same orientation).
/// Errors: no curves; a resulting degree above curves::kMaxDegree.
Result<std::vector<curves::BSplineCurve>> MakeCompatible(
    std::span<const curves::BSplineCurve> curves);

/// The same curve with its domain mapped linearly onto [t0, t1] (t0 < t1). Errors: t0 >= t1 or
/// not finite.
Result<curves::BSplineCurve> Reparametrized(const curves::BSplineCurve& c, double t0, double t1);

/// Makes two or more surfaces compatible in both directions (same degrees, same knots), for
/// sums of surfaces: each is degree-elevated and refined to the union of knots. Precondition:
/// equal domains. Errors: no surfaces; degrees above kMaxDegree.
Result<std::vector<BSplineSurface>> MakeCompatible(std::span<const BSplineSurface> surfaces);

}  // namespace coons::surfaces
