#pragma once
// The seed's matrix form of a bicubic patch: P(u, v) = U M G M^T V^T with U = [u^3 u^2 u 1],
// V = [v^3 v^2 v 1], G the 4 x 4 geometry matrix (G[i][j] = P_ij, i along u) and M a cubic
// basis matrix (curves/hermite.h: kBezierMatrix, kUniformBSplineMatrix, kCatmullRomMatrix...).
// Kept as the definition that BezierSurface's evaluators are tested against.

#include <array>

#include "coons/curves/hermite.h"
#include "coons/kernel/math.h"

namespace coons::surfaces {

/// 4 x 4 geometry matrix, G[i][j] with i along u and j along v.
using GeometryMatrix = std::array<std::array<kernel::Vec3, 4>, 4>;

/// U M G M^T V^T. No preconditions (extrapolates outside [0, 1]^2).
kernel::Vec3 EvaluateBicubicMatrixForm(const curves::Matrix4& m, const GeometryMatrix& g, double u,
                                       double v);

/// The same with M = kBezierMatrix and G the 16 control points of a bicubic Bezier patch in
/// BezierSurface order (row-major, u outer).
kernel::Vec3 EvaluateBicubicBezier(const std::array<kernel::Vec3, 16>& controlPoints, double u,
                                   double v);

}  // namespace coons::surfaces
