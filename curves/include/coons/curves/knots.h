#pragma once
// Knot vectors and B-spline basis functions (The NURBS Book, algorithms A2.1-A2.3).
//
// Conventions used throughout coons::curves: a B-spline of degree p with n+1 control points has
// a knot vector U of n+p+2 non-decreasing entries; its domain is [U[p], U[n+1]]. "Span k" is
// the half-open interval [U[k], U[k+1]) with p <= k <= n.

#include <span>
#include <vector>

#include "coons/kernel/result.h"

namespace coons::curves {

/// Largest degree accepted by the factories (the basis workspace is sized for it).
inline constexpr int kMaxDegree = 32;

/// Checks a knot vector for `degree` and `numControlPoints`:
/// degree in [1, kMaxDegree], numControlPoints > degree, size == numControlPoints+degree+1,
/// every knot finite, non-decreasing, interior multiplicity <= degree, end multiplicity <=
/// degree+1, and a non-empty domain U[p] < U[n+1].
/// Errors (kInvalidArgument) quote the values, e.g. "knots not non-decreasing: knot[4] (0.2) <
/// knot[3] (0.5)".
Status ValidateKnots(int degree, std::span<const double> knots, int numControlPoints);

/// The span index k in [degree, n] with U[k] <= t < U[k+1] (A2.1). t at or beyond the domain end
/// gives the last non-empty span; t before the start gives the first. Precondition: a valid
/// knot vector (ValidateKnots) and t not NaN.
int FindSpan(int degree, std::span<const double> knots, int numControlPoints, double t);

/// Like FindSpan but for the left limit: the span k with U[k] < t <= U[k+1]; used to evaluate
/// one-sided derivatives at a knot. Same preconditions.
int FindSpanLeft(int degree, std::span<const double> knots, int numControlPoints, double t);

/// The degree+1 non-zero basis functions N_{span-p..span, p}(t) into `out` (A2.2).
/// Precondition: valid span (from FindSpan), out.size() >= degree+1.
void BasisFuns(int span, double t, int degree, std::span<const double> knots,
               std::span<double> out);

/// Basis functions and their derivatives up to order `n` (A2.3): ders[k*(degree+1)+j] is the k-th
/// derivative of N_{span-p+j, p} at t. Orders above `degree` are zero.
/// Precondition: out.size() >= (n+1)*(degree+1), n >= 0.
void DersBasisFuns(int span, double t, int degree, int n, std::span<const double> knots,
                   std::span<double> ders);

/// Clamped (open) uniform knot vector on [t0, t1]: multiplicity degree+1 at both ends and
/// numControlPoints-degree equal spans. Precondition: numControlPoints > degree >= 1, t0 < t1.
std::vector<double> ClampedUniformKnots(int degree, int numControlPoints, double t0 = 0.0,
                                        double t1 = 1.0);

/// Unclamped uniform knot vector 0, 1, ..., numControlPoints+degree (domain [degree,
/// numControlPoints]). Precondition: numControlPoints > degree >= 1.
std::vector<double> UniformKnots(int degree, int numControlPoints);

/// Multiplicity of the value `u` in `knots` (exact comparison).
int KnotMultiplicity(std::span<const double> knots, double u);

/// Distinct knot values strictly inside (U[p], U[n+1]).
std::vector<double> InteriorBreakpoints(int degree, std::span<const double> knots,
                                        int numControlPoints);

}  // namespace coons::curves
