#pragma once
// Helpers shared by the curves tests: a seeded LCG and random curves.

#include <algorithm>
#include <cstdint>
#include <limits>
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

/// Derivatives of a curve at t estimated from one side only, from its points alone: the five
/// samples f(t), f(t + side h), ..., f(t + 4 side h) (side -1: from the left, +1: from the
/// right). The one-sided five-point formulas
///   f'  = -side (25 f0 - 48 f1 + 36 f2 - 16 f3 + 3 f4) / (12 h)
///   f'' =       (35 f0 - 104 f1 + 114 f2 - 56 f3 + 11 f4) / (12 h^2)
/// are exact for polynomials of degree <= 4, so on a polynomial piece of degree <= 4 the only
/// error is rounding: with each sample off by at most e, at most (128/12) e / h for f' and
/// (320/12) e / h^2 for f''. Checks of continuity at knots built on these do not trust the
/// library's own derivatives or continuity checks.
struct OneSided {
  Vec3 d1{0.0};
  Vec3 d2{0.0};
  double maxNorm = 0.0;  ///< Largest |f| among the samples (to bound their rounding).
};

template <class F>
OneSided OneSidedDerivatives(const F& f, double t, int side, double h) {
  Vec3 s[5];
  OneSided r;
  for (int k = 0; k < 5; ++k) {
    s[k] = f(t + side * k * h);
    r.maxNorm = std::max(r.maxNorm, glm::length(s[k]));
  }
  r.d1 = -static_cast<double>(side) *
         (25.0 * s[0] - 48.0 * s[1] + 36.0 * s[2] - 16.0 * s[3] + 3.0 * s[4]) / (12.0 * h);
  r.d2 = (35.0 * s[0] - 104.0 * s[1] + 114.0 * s[2] - 56.0 * s[3] + 11.0 * s[4]) / (12.0 * h * h);
  return r;
}

/// Rounding bounds of OneSidedDerivatives when each sample is within 16 ulps of |f|max (a
/// generous bound for evaluating a cubic or quartic piece in double precision).
inline double D1RoundingBound(double maxNorm, double h) {
  return 128.0 / 12.0 * 16.0 * std::numeric_limits<double>::epsilon() * maxNorm / h;
}
inline double D2RoundingBound(double maxNorm, double h) {
  return 320.0 / 12.0 * 16.0 * std::numeric_limits<double>::epsilon() * maxNorm / (h * h);
}

}  // namespace coons::curves::testing
