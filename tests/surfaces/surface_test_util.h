#pragma once
// Shared helpers of the surfaces tests: the spec's LCG and random surfaces.

#include <cstdint>
#include <vector>

#include "coons/curves/knots.h"
#include "coons/surfaces/bspline_surface.h"

namespace coons::surfaces::testing {

struct Lcg {
  uint32_t s = 12345;
  double Next() {
    s = 1664525u * s + 1013904223u;
    return s / 4294967296.0;
  }
};

/// A random surface in [-1, 1]^3 with clamped uniform knots, a double interior knot in u when
/// there is room, and weights in [0.2, 5] when rational.
inline BSplineSurface RandomSurface(Lcg& g, int p, int q, int nu, int nv, bool rational) {
  std::vector<kernel::Vec3> pts;
  std::vector<double> w;
  for (int i = 0; i < nu * nv; ++i) {
    pts.push_back(kernel::Vec3(2 * g.Next() - 1, 2 * g.Next() - 1, 2 * g.Next() - 1));
    if (rational) w.push_back(0.2 + 4.8 * g.Next());
  }
  std::vector<double> ku = curves::ClampedUniformKnots(p, nu),
                      kv = curves::ClampedUniformKnots(q, nv);
  if (nu - p >= 3 && p >= 2) ku[p + 2] = ku[p + 1];
  return BSplineSurface::Create(p, q, ku, kv, nu, nv, pts, w).value();
}

/// Evaluation through the basis-function path (Derivatives of order 0), independent of the
/// span table that Point uses.
inline kernel::Vec3 ReferencePoint(const BSplineSurface& s, double u, double v) {
  return s.Derivatives(u, v, 0).value()[0];
}

}  // namespace coons::surfaces::testing
