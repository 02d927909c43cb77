#pragma once
// sin() and cos() in degrees without fmod (private to io).
//
// kernel::SinDegrees and kernel::CosDegrees reduce an angle outside [0, 360) with
// std::fmod(x, 360), which glibc computes bit by bit (about a hundred instructions; 6% of a
// comprehension of sin() and cos() of integers). FmodDegrees gives the same exact remainder
// for |x| < 2^52 with one division, one product and one subtraction, and the reduced angle
// then goes through the kernel's own functions, which take it as it is: the results are those
// of the kernel, bit for bit.

#include <cmath>
#include <cstdint>
#include <limits>

#include "coons/kernel/math.h"

namespace coons::io::scad {

/// std::fmod(x, 360.0), exactly, for finite |x| < 2^52. n = trunc(x / 360) is the true
/// quotient or, when x / 360 rounds to the next whole number away from zero, one more; n * 360
/// is exact (below 2^53); x - n * 360 is exact because the true difference (the remainder,
/// or the remainder less 360 when n is one too far, then tiny) is a multiple of ulp(x) and
/// smaller than 360, so representable; so is the correction by 360 back to the remainder.
inline double FmodDegrees(double x) {
  // A conversion truncates like std::trunc, which is a library call without SSE4.1.
  const double n = static_cast<double>(static_cast<std::int64_t>(x / 360.0));
  double r = x - n * 360.0;
  if (x > 0 ? r < 0 : r > 0) r += x > 0 ? 360.0 : -360.0;  // n was one too far
  if (r == 0) return std::copysign(0.0, x);                // fmod keeps the sign of x
  return r;
}

/// The reduced angle the kernel's degree functions compute first (fmod, then + 360 when
/// negative), or NaN when it is not in [0, 360) and the kernel must reduce it itself
/// (huge or non-finite x, or a tiny negative x whose + 360 rounds to 360).
inline double ReducedDegrees(double x) {
  if (x >= 0.0 && x < 360.0) return x;
  if (!(std::fabs(x) < 0x1p52)) return std::numeric_limits<double>::quiet_NaN();
  double r = FmodDegrees(x);
  if (r < 0.0) r += 360.0;
  return r >= 0.0 && r < 360.0 ? r : std::numeric_limits<double>::quiet_NaN();
}

/// kernel::SinDegrees(x) and kernel::CosDegrees(x), bit for bit.
inline double SinDegreesFast(double x) {
  const double r = ReducedDegrees(x);
  return kernel::SinDegrees(std::isnan(r) ? x : r);
}
inline double CosDegreesFast(double x) {
  const double r = ReducedDegrees(x);
  return kernel::CosDegrees(std::isnan(r) ? x : r);
}

}  // namespace coons::io::scad
