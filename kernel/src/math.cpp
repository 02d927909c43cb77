#include "coons/kernel/math.h"

#include <cmath>

namespace coons::kernel {
namespace {
constexpr double kSqrt1_2 = 0.70710678118654752440;
constexpr double kSqrt3_4 = 0.86602540378443864676;
double Radians(double d) { return d * kPi / 180.0; }
}  // namespace

// The reduction to [0, 90] and the exact table values follow OpenSCAD, so that vertex
// positions of circles and rotations agree with it to the last bit.
double SinDegrees(double x) {
  if (!std::isfinite(x)) return std::nan("");
  if (!(x >= 0.0 && x < 360.0)) {
    x = std::fmod(x, 360.0);
    if (x < 0.0) x += 360.0;
  }
  bool oppose = x >= 180.0;
  if (oppose) x -= 180.0;
  if (x > 90.0) x = 180.0 - x;
  if (x < 45.0) {
    x = (x == 30.0) ? 0.5 : std::sin(Radians(x));
  } else if (x == 45.0) {
    x = kSqrt1_2;
  } else if (x == 60.0) {
    x = kSqrt3_4;
  } else {
    x = std::cos(Radians(90.0 - x));
  }
  return oppose ? -x : x;
}

double CosDegrees(double x) {
  if (!std::isfinite(x)) return std::nan("");
  if (!(x >= 0.0 && x < 360.0)) {
    x = std::fmod(x, 360.0);
    if (x < 0.0) x += 360.0;
  }
  bool oppose = x >= 180.0;
  if (oppose) x -= 180.0;
  if (x > 90.0) {
    x = 180.0 - x;
    oppose = !oppose;
  }
  if (x > 45.0) {
    x = (x == 60.0) ? 0.5 : std::sin(Radians(90.0 - x));
  } else if (x == 45.0) {
    x = kSqrt1_2;
  } else if (x == 30.0) {
    x = kSqrt3_4;
  } else {
    x = std::cos(Radians(x));
  }
  return oppose ? -x : x;
}

}  // namespace coons::kernel
