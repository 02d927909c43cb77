#pragma once
// Cubic Hermite segments and the classic 4x4 matrix forms, kept as the definitions that the
// Bezier/B-spline conversions are tested against.
//
// Matrix form: C(t) = [t^3 t^2 t 1] * M * G, where G stacks four geometry points as rows.

#include <array>

#include "coons/curves/bezier_curve.h"

namespace coons::curves {

using Matrix4 = std::array<std::array<double, 4>, 4>;

/// Hermite basis matrix M_H for G = [P0, P1, T0, T1].
inline constexpr Matrix4 kHermiteMatrix = {
    {{2, -2, 1, 1}, {-3, 3, -2, -1}, {0, 0, 1, 0}, {1, 0, 0, 0}}};
/// Cubic Bezier basis matrix M_B for G = [B0, B1, B2, B3].
inline constexpr Matrix4 kBezierMatrix = {
    {{-1, 3, -3, 1}, {3, -6, 3, 0}, {-3, 3, 0, 0}, {1, 0, 0, 0}}};

/// Uniform Catmull-Rom matrix for G = [P_{k-1}, P_k, P_{k+1}, P_{k+2}] (segment P_k -> P_{k+1}).
inline constexpr Matrix4 kCatmullRomMatrix = {
    {{-0.5, 1.5, -1.5, 0.5}, {1, -2.5, 2, -0.5}, {-0.5, 0, 0.5, 0}, {0, 1, 0, 0}}};
/// Uniform cubic B-spline matrix for G = [P_{k-1}, P_k, P_{k+1}, P_{k+2}].
inline constexpr Matrix4 kUniformBSplineMatrix = {{{-1.0 / 6, 3.0 / 6, -3.0 / 6, 1.0 / 6},
                                                   {3.0 / 6, -6.0 / 6, 3.0 / 6, 0},
                                                   {-3.0 / 6, 0, 3.0 / 6, 0},
                                                   {1.0 / 6, 4.0 / 6, 1.0 / 6, 0}}};

/// Cardinal matrix with tension t (s = (1-t)/2) for G = [P_{k-1}, P_k, P_{k+1}, P_{k+2}];
/// t = 0 gives kCatmullRomMatrix.
Matrix4 CardinalMatrix(double tension);

/// [t^3 t^2 t 1] * m * g. No preconditions (extrapolates outside [0, 1]).
Vec3 EvaluateMatrixForm(const Matrix4& m, const std::array<Vec3, 4>& g, double t);

/// A cubic Hermite segment on [0, 1]: C(0) = p0, C(1) = p1, C'(0) = t0, C'(1) = t1.
struct HermiteSegment {
  Vec3 p0{0.0}, p1{0.0}, t0{0.0}, t1{0.0};
};

/// The exact cubic Bezier of a Hermite segment: B = (P0, P0 + T0/3, P1 - T1/3, P1).
/// Errors: any non-finite input vector (quoted).
Result<BezierCurve> HermiteToBezier(const HermiteSegment& h);

/// Hermite segment value at t via the matrix form (the definition). Unchecked.
Vec3 EvaluateHermite(const HermiteSegment& h, double t);

}  // namespace coons::curves
