#pragma once
// Bounds on the volume of examples/demo.scad derived from its primitives, for the tests that
// evaluate the demo (tests/io, tests/apps).

#include <algorithm>
#include <cmath>

#include "coons/kernel/math.h"

namespace coons::test {

// Volume of the demo's smooth part: the cube [-10, 10]^3 meet the ball of radius R, minus the
// three axis cylinders of radius r. Along each line parallel to y the solid is the interval
// |y| < min(10, sqrt(R^2 - x^2 - z^2)) minus |y| < sqrt(r^2 - x^2) (the z cylinder) and
// |y| < sqrt(r^2 - z^2) (the x cylinder), or nothing inside the y cylinder (x^2 + z^2 < r^2):
// the y extent is exact and the midpoint rule on an n x n grid integrates over x and z.
inline double DemoPartVolume(double R, double r, int n) {
  const double h = 20.0 / n;
  double total = 0.0;
  for (int i = 0; i < n; ++i) {
    const double x = -10.0 + (i + 0.5) * h;
    for (int k = 0; k < n; ++k) {
      const double z = -10.0 + (k + 0.5) * h;
      const double q = R * R - x * x - z * z;
      if (x * x + z * z < r * r || q <= 0.0) continue;
      const double a = std::min(10.0, std::sqrt(q));
      double b = 0.0;
      if (std::abs(x) < r) b = std::sqrt(r * r - x * x);
      if (std::abs(z) < r) b = std::max(b, std::sqrt(r * r - z * z));
      if (a > b) total += 2.0 * (a - b);
    }
  }
  return total * h * h;
}

struct VolumeBounds {
  double lo = 0.0, hi = 0.0;
};

// The demo is the plate 36 x 36 x 2 = 2592 plus the drilled part, which uses polygons
// inscribed in the smooth primitives: the $fn = 48 cylinders lie between radius 6 cos(pi/48)
// and 6; the $fn = 64 sphere (32 rings) between 13.5 cos(pi/32) (a face spans pi/32 in
// latitude and 2 pi/64 in longitude, so its vertices lie within pi/64 + pi/64 of its middle)
// and 13.5. The part grows with the sphere and shrinks with the cylinders, so its volume lies
// between the smooth volumes with the small sphere and big cylinders and vice versa. The
// quadrature margin is twice the change from halving the grid.
inline VolumeBounds DemoVolumeBounds() {
  const double rSphere = 13.5, rCyl = 6.0, plate = 36.0 * 36.0 * 2.0;
  const double sLo = rSphere * std::cos(kernel::kPi / 32), cLo = rCyl * std::cos(kernel::kPi / 48);
  const double lo = DemoPartVolume(sLo, rCyl, 1000), hi = DemoPartVolume(rSphere, cLo, 1000);
  const double margin = 2.0 * std::max(std::abs(lo - DemoPartVolume(sLo, rCyl, 500)),
                                       std::abs(hi - DemoPartVolume(rSphere, cLo, 500)));
  return {plate + lo - margin, plate + hi + margin};
}

}  // namespace coons::test
