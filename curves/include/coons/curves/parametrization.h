#pragma once
// Parameter values for curves through given points.

#include <span>
#include <vector>

#include "coons/kernel/math.h"
#include "coons/kernel/result.h"

namespace coons::curves {

/// How parameter values are assigned to interpolated points.
enum class Parametrization {
  kUniform,      ///< t_{k+1} - t_k = 1 (Catmull-Rom alpha = 0).
  kCentripetal,  ///< t_{k+1} - t_k = |P_{k+1} - P_k|^0.5 (alpha = 0.5).
  kChordLength,  ///< t_{k+1} - t_k = |P_{k+1} - P_k| (alpha = 1).
};

/// The exponent alpha of a parametrization (0, 0.5, 1).
double Alpha(Parametrization p);

/// Cumulative parameters t_0 = 0, t_{k+1} = t_k + |P_{k+1} - P_k|^alpha for k < N-1, and with
/// `closed` one more value for the closing chord P_{N-1} -> P_0 (N+1 values).
/// Errors: fewer than 2 points, a non-finite point, alpha outside [0, 1] or not finite, or two
/// consecutive points that coincide while alpha > 0 ("points 2 and 3 coincide (1, 0, 0)").
Result<std::vector<double>> ParametersFor(std::span<const kernel::Vec3> points, double alpha,
                                          bool closed = false);

}  // namespace coons::curves
