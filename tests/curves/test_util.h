#pragma once
// Helpers shared by the curves tests: a seeded LCG and random curves.

#include <cstdint>
#include <vector>

#include "coons/curves/bspline_curve.h"

namespace coons::curves::testing {

/// The project's 32-bit LCG (seed 12345): u in [0, 1).
struct Lcg {
  uint32_t s = 12345;
  double Next() {
    s = 1664525u * s + 1013904223u;
    return s / 4294967296.0;
  }
  double Range(double a, double b) { return a + (b - a) * Next(); }
};

/// A random clamped curve of `degree` with `n` points, repeated interior knots and optional
/// random weights in [0.2, 5].
inline BSplineCurve RandomCurve(Lcg& g, int degree, int n, bool rational) {
  std::vector<Vec3> pts(n);
  for (auto& p : pts) p = Vec3(g.Range(-1, 1), g.Range(-1, 1), g.Range(-1, 1));
  std::vector<double> w;
  if (rational)
    for (int i = 0; i < n; ++i) w.push_back(g.Range(0.2, 5));
  std::vector<double> knots(degree + 1, 0.0);
  const int interior = n - degree - 1;
  std::vector<double> inner;
  double u = 0;
  while (static_cast<int>(inner.size()) < interior) {
    u += g.Range(0.05, 1.0);
    int mult = 1 + static_cast<int>(g.Next() * std::min(degree, 3));
    mult = std::min(mult, interior - static_cast<int>(inner.size()));
    for (int m = 0; m < mult; ++m) inner.push_back(u);
  }
  const double total = u + g.Range(0.05, 1.0);
  for (double v : inner) knots.push_back(v / total);
  knots.insert(knots.end(), degree + 1, 1.0);
  return BSplineCurve::Create(degree, knots, pts, w).value();
}

}  // namespace coons::curves::testing
