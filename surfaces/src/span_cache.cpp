#include "span_cache.h"

#include <algorithm>
#include <cmath>

namespace coons::surfaces::detail {

namespace {

SpanAxis BuildAxis(int p, std::span<const double> knots, int num) {
  SpanAxis a;
  for (int i = p; i <= num; ++i)
    if (a.breaks.empty() || knots[i] > a.breaks.back()) a.breaks.push_back(knots[i]);
  const int n = static_cast<int>(a.breaks.size()) - 1;
  for (int i = 0; i < n; ++i) {
    a.mid.push_back(0.5 * (a.breaks[i] + a.breaks[i + 1]));
    a.invHalf.push_back(2.0 / (a.breaks[i + 1] - a.breaks[i]));
  }
  const double t0 = a.breaks.front(), len = a.breaks.back() - t0;
  a.uniform = true;
  for (int i = 1; i < n; ++i)
    if (std::abs(a.breaks[i] - (t0 + len * i / n)) > 1e-9 * len) a.uniform = false;
  a.n = n;
  for (int i = 0; i < n; ++i)
    a.packed.push_back({a.breaks[i], a.breaks[i + 1], a.mid[i], a.invHalf[i]});
  a.t0 = t0;
  a.invStep = n / len;
  return a;
}

// Derivatives up to the degree at the span centre, scaled by h^k / k!.
void ScaledDers(int p, std::span<const double> knots, int num, double mid, double invHalf,
                std::vector<double>& ders, int& span) {
  span = curves::FindSpan(p, knots, num, mid);
  ders.resize((p + 1) * (p + 1));
  curves::DersBasisFuns(span, mid, p, p, knots, ders);
  double f = 1.0;
  for (int k = 1; k <= p; ++k) {
    f *= 1.0 / (invHalf * k);
    for (int r = 0; r <= p; ++r) ders[k * (p + 1) + r] *= f;
  }
}

}  // namespace

std::unique_ptr<SpanTable> BuildSpanTable(int p, int q, std::span<const double> knotsU,
                                          std::span<const double> knotsV, int numU, int numV,
                                          std::span<const Vec4> homog, bool rational) {
  if (p > kMaxCachedDegree || q > kMaxCachedDegree) return nullptr;
  auto t = std::make_unique<SpanTable>();
  t->p = p;
  t->q = q;
  t->rational = rational;
  t->bicubicPolynomial = p == 3 && q == 3 && !rational;
  t->u = BuildAxis(p, knotsU, numU);
  t->v = BuildAxis(q, knotsV, numV);
  const size_t per = static_cast<size_t>(p + 1) * (q + 1);
  const size_t spans = static_cast<size_t>(t->u.Spans()) * t->v.Spans();
  if (spans * per > kMaxCachedCoefficients) return nullptr;
  t->coef.assign(spans * per * 4, 0.0);
  std::vector<double> Nu, Nv;
  std::vector<Vec4> temp((p + 1) * (q + 1));
  for (int a = 0; a < t->u.Spans(); ++a) {
    int su = 0;
    ScaledDers(p, knotsU, numU, t->u.mid[a], t->u.invHalf[a], Nu, su);
    for (int b = 0; b < t->v.Spans(); ++b) {
      int sv = 0;
      ScaledDers(q, knotsV, numV, t->v.mid[b], t->v.invHalf[b], Nv, sv);
      // temp[k][s] = sum_r Nu^(k)[r] H[su-p+r][sv-q+s]
      for (int k = 0; k <= p; ++k)
        for (int s = 0; s <= q; ++s) {
          Vec4 acc(0.0);
          for (int r = 0; r <= p; ++r)
            acc += Nu[k * (p + 1) + r] * homog[(su - p + r) * numV + sv - q + s];
          temp[k * (q + 1) + s] = acc;
        }
      double* c = &t->coef[(static_cast<size_t>(a) * t->v.Spans() + b) * per * 4];
      for (int k = 0; k <= p; ++k)
        for (int l = 0; l <= q; ++l) {
          Vec4 acc(0.0);
          for (int s = 0; s <= q; ++s) acc += Nv[l * (q + 1) + s] * temp[k * (q + 1) + s];
          double* o = c + (k * (q + 1) + l) * 4;
          o[0] = acc.x, o[1] = acc.y, o[2] = acc.z, o[3] = acc.w;
        }
    }
  }
  if (t->bicubicPolynomial) {
    t->bicubic.resize(spans * 48);
    for (size_t sp = 0; sp < spans; ++sp)
      for (int m = 0; m < 3; ++m)
        for (int l = 0; l < 4; ++l)
          for (int k = 0; k < 4; ++k)
            t->bicubic[sp * 48 + m * 16 + l * 4 + k] = t->coef[(sp * 16 + k * 4 + l) * 4 + m];
    // Every evaluation of a bicubic polynomial table reads `bicubic` only.
    std::vector<double>().swap(t->coef);
  }
  return t;
}

Vec3 TablePoint(const SpanTable& t, double u, double v) {
  if (t.bicubicPolynomial) return TablePointBicubic(t, u, v);
  const Local l = Locate(t, u, v);
  double h[4];
  const bool bicubic = t.p == 3 && t.q == 3;
  if (!t.rational) {
    if (bicubic)
      PowerD0<3, 3, 3>(l.c, l.s, l.r, h);
    else
      HornerD0<0, 0, 3>(l.c, t.p, t.q, l.s, l.r, h);
    return Vec3(h[0], h[1], h[2]);
  }
  if (bicubic)
    PowerD0<3, 3, 4>(l.c, l.s, l.r, h);
  else
    HornerD0<0, 0, 4>(l.c, t.p, t.q, l.s, l.r, h);
  return Vec3(h[0], h[1], h[2]) / h[3];
}

SurfacePoint TablePointD1(const SpanTable& t, double u, double v) {
  if (t.bicubicPolynomial) return TablePointD1Bicubic(t, u, v);
  const Local l = Locate(t, u, v);
  double h[4], hs[4], hr[4];
  const bool bicubic = t.p == 3 && t.q == 3;
  SurfacePoint o;
  if (!t.rational) {
    if (bicubic)
      HornerD1<3, 3, 3>(l.c, 3, 3, l.s, l.r, h, hs, hr);
    else
      HornerD1<0, 0, 3>(l.c, t.p, t.q, l.s, l.r, h, hs, hr);
    o.point = Vec3(h[0], h[1], h[2]);
    o.du = Vec3(hs[0], hs[1], hs[2]) * l.iu;
    o.dv = Vec3(hr[0], hr[1], hr[2]) * l.iv;
    return o;
  }
  if (bicubic)
    HornerD1<3, 3, 4>(l.c, 3, 3, l.s, l.r, h, hs, hr);
  else
    HornerD1<0, 0, 4>(l.c, t.p, t.q, l.s, l.r, h, hs, hr);
  const double iw = 1.0 / h[3];
  o.point = Vec3(h[0], h[1], h[2]) * iw;
  // Quotient rule: (A' - w' S) / w.
  o.du = (Vec3(hs[0], hs[1], hs[2]) - hs[3] * o.point) * (iw * l.iu);
  o.dv = (Vec3(hr[0], hr[1], hr[2]) - hr[3] * o.point) * (iw * l.iv);
  return o;
}

}  // namespace coons::surfaces::detail
