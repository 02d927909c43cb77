#pragma once
// Private: one knot span of a curve as a polynomial, for batch and cached evaluation.

#include "coons/curves/bspline_curve.h"

namespace coons::curves::detail {

// One span [a, b) of a curve as a polynomial in the local parameter s = (t - mid) * invH,
// s in [-1/2, 1/2]: homogeneous coefficients c[j] of s^j (Taylor expansion at the span
// midpoint, which keeps the power form's rounding growth with the degree small).
struct SpanPoly {
  double a = 0, b = 0, mid = 0, invH = 1;
  int degree = 0;
  double c[4][kMaxDegree + 1];
};

inline void BuildSpanPoly(const BSplineCurve& curve, int span, SpanPoly& poly) {
  const auto& U = curve.Knots();
  const int p = curve.Degree();
  poly.degree = p;
  poly.a = U[span];
  poly.b = U[span + 1];
  const double h = poly.b - poly.a;
  poly.invH = 1.0 / h;
  poly.mid = 0.5 * (poly.a + poly.b);
  double ders[(kMaxDegree + 1) * (kMaxDegree + 1)];
  DersBasisFuns(span, poly.mid, p, p, U, ders);
  double scale = 1.0;  // h^j / j!
  for (int j = 0; j <= p; ++j) {
    Vec4 acc(0.0);
    for (int r = 0; r <= p; ++r) {
      const int i = span - p + r;
      const double w = curve.Weight(i);
      acc += ders[j * (p + 1) + r] * Vec4(curve.ControlPoints()[i] * w, w);
    }
    for (int d = 0; d < 4; ++d) poly.c[d][j] = acc[d] * scale;
    scale *= h / (j + 1);
  }
}

// Evaluates the polynomial span at s; `rational` divides by the homogeneous coordinate.
template <int P>
inline Vec3 EvalPoly(const SpanPoly& q, double s, bool rational) {
  const int p = P > 0 ? P : q.degree;
  double x = q.c[0][p], y = q.c[1][p], z = q.c[2][p];
  if (!rational) {
    for (int j = p - 1; j >= 0; --j) {
      x = x * s + q.c[0][j];
      y = y * s + q.c[1][j];
      z = z * s + q.c[2][j];
    }
    return {x, y, z};
  }
  double w = q.c[3][p];
  for (int j = p - 1; j >= 0; --j) {
    x = x * s + q.c[0][j];
    y = y * s + q.c[1][j];
    z = z * s + q.c[2][j];
    w = w * s + q.c[3][j];
  }
  const double iw = 1.0 / w;
  return {x * iw, y * iw, z * iw};
}

template <int P>
inline void EvalPolyD1(const SpanPoly& q, double s, bool rational, Vec3& pt, Vec3& d1) {
  const int p = P > 0 ? P : q.degree;
  Vec4 v(q.c[0][p], q.c[1][p], q.c[2][p], q.c[3][p]);
  Vec4 dv(0.0);
  for (int j = p - 1; j >= 0; --j) {
    dv = dv * s + v;
    v = v * s + Vec4(q.c[0][j], q.c[1][j], q.c[2][j], q.c[3][j]);
  }
  dv *= q.invH;
  if (!rational) {
    pt = Vec3(v);
    d1 = Vec3(dv);
    return;
  }
  const double iw = 1.0 / v.w;
  pt = Vec3(v) * iw;
  d1 = (Vec3(dv) - dv.w * pt) * iw;
}

}  // namespace coons::curves::detail
