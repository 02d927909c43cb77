#include "patch_evaluator.h"

#include <algorithm>

#include "coons/curves/knots.h"

namespace coons::tessellate::detail {

using kernel::Vec3;
using kernel::Vec4;

namespace {
constexpr int kMaxBasis = curves::kMaxDegree + 1;

// Bernstein-to-power matrix of degree n: B_i(t) = sum_k m[i][k] t^k, m[i][k] = C(n, i) C(n - i,
// k - i) (-1)^(k - i) for k >= i.
std::vector<double> BernsteinToPower(int n) {
  std::vector<double> binom((n + 1) * (n + 1), 0.0);
  for (int a = 0; a <= n; ++a) {
    binom[a * (n + 1)] = 1.0;
    for (int b = 1; b <= a; ++b)
      binom[a * (n + 1) + b] =
          binom[(a - 1) * (n + 1) + b - 1] + (b <= a - 1 ? binom[(a - 1) * (n + 1) + b] : 0.0);
  }
  std::vector<double> m((n + 1) * (n + 1), 0.0);
  for (int i = 0; i <= n; ++i)
    for (int k = i; k <= n; ++k)
      m[i * (n + 1) + k] =
          binom[n * (n + 1) + i] * binom[(n - i) * (n + 1) + (k - i)] * ((k - i) % 2 ? -1.0 : 1.0);
  return m;
}

// f, f', f'' of sum c[k] t^k (k = 0..n) by Horner's rule.
inline void Horner2(const Vec4* c, int n, double t, Vec4& f, Vec4& f1, Vec4& f2) {
  f = c[n];
  f1 = Vec4(0.0);
  f2 = Vec4(0.0);
  for (int k = n - 1; k >= 0; --k) {
    f2 = f2 * t + 2.0 * f1;
    f1 = f1 * t + f;
    f = f * t + c[k];
  }
}
}  // namespace

PatchEvaluator::PatchEvaluator(const surfaces::BSplineSurface& surface)
    : s_(surface),
      u0_(surface.DomainU().t0),
      u1_(surface.DomainU().t1),
      v0_(surface.DomainV().t0),
      v1_(surface.DomainV().t1),
      p_(surface.DegreeU()),
      q_(surface.DegreeV()),
      nu_(surface.NumU()),
      nv_(surface.NumV()),
      rational_(surface.IsRational()) {
  const auto& pts = surface.ControlPoints();
  const auto& w = surface.Weights();
  hw_.resize(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const double wi = rational_ ? w[i] : 1.0;
    hw_[i] = Vec4(pts[i] * wi, wi);
  }
  // A single span: the B-spline basis is the Bernstein basis of the normalized parameter.
  if (nu_ == p_ + 1 && nv_ == q_ + 1) {
    const std::vector<double> mu = BernsteinToPower(p_), mv = BernsteinToPower(q_);
    std::vector<Vec4> tmp((p_ + 1) * (q_ + 1), Vec4(0.0));
    for (int a = 0; a <= p_; ++a)  // power in u, Bernstein in v
      for (int i = 0; i <= p_; ++i)
        for (int j = 0; j <= q_; ++j)
          tmp[a * (q_ + 1) + j] += mu[i * (p_ + 1) + a] * hw_[i * nv_ + j];
    power_.assign((p_ + 1) * (q_ + 1), Vec4(0.0));
    for (int a = 0; a <= p_; ++a)
      for (int b = 0; b <= q_; ++b)
        for (int j = 0; j <= q_; ++j)
          power_[a * (q_ + 1) + b] += mv[j * (q_ + 1) + b] * tmp[a * (q_ + 1) + j];
  }
}

void PatchEvaluator::HomogeneousD2(double u, double v, Vec4 out[6]) const {
  // out: A, A_s, A_t, A_ss, A_st, A_tt in the normalized parameters.
  const double s = (u - u0_) / (u1_ - u0_), t = (v - v0_) / (v1_ - v0_);
  std::array<Vec4, kMaxBasis> r0, r1, r2;
  for (int a = 0; a <= p_; ++a) Horner2(&power_[a * (q_ + 1)], q_, t, r0[a], r1[a], r2[a]);
  Vec4 f, fs, fss, g, gs, gss_unused, h, hs_unused, hss_unused;
  Horner2(r0.data(), p_, s, f, fs, fss);
  Horner2(r1.data(), p_, s, g, gs, gss_unused);
  Horner2(r2.data(), p_, s, h, hs_unused, hss_unused);
  out[0] = f;
  out[1] = fs;
  out[2] = g;
  out[3] = fss;
  out[4] = gs;
  out[5] = h;
}

Vec3 PatchEvaluator::Point(double u, double v) const {
  u = std::clamp(u, u0_, u1_);
  v = std::clamp(v, v0_, v1_);
  if (!power_.empty()) {
    const double s = (u - u0_) / (u1_ - u0_), t = (v - v0_) / (v1_ - v0_);
    Vec4 acc(0.0);
    for (int a = p_; a >= 0; --a) {
      const Vec4* c = &power_[a * (q_ + 1)];
      Vec4 r = c[q_];
      for (int b = q_ - 1; b >= 0; --b) r = r * t + c[b];
      acc = acc * s + r;
    }
    return rational_ ? Vec3(acc) / acc.w : Vec3(acc);
  }
  const auto& ku = s_.KnotsU();
  const auto& kv = s_.KnotsV();
  const int su = curves::FindSpan(p_, ku, nu_, u);
  const int sv = curves::FindSpan(q_, kv, nv_, v);
  std::array<double, kMaxBasis> bu, bv;
  curves::BasisFuns(su, u, p_, ku, bu);
  curves::BasisFuns(sv, v, q_, kv, bv);
  Vec4 acc(0.0);
  for (int a = 0; a <= p_; ++a) {
    const Vec4* row = &hw_[static_cast<std::size_t>(su - p_ + a) * nv_ + (sv - q_)];
    Vec4 r(0.0);
    for (int b = 0; b <= q_; ++b) r += bv[b] * row[b];
    acc += bu[a] * r;
  }
  return rational_ ? Vec3(acc) / acc.w : Vec3(acc);
}

SurfaceD2 PatchEvaluator::D2(double u, double v) const {
  u = std::clamp(u, u0_, u1_);
  v = std::clamp(v, v0_, v1_);
  Vec4 a00(0.0), a10(0.0), a01(0.0), a20(0.0), a11(0.0), a02(0.0);
  if (!power_.empty()) {
    Vec4 h[6];
    HomogeneousD2(u, v, h);
    const double iu = 1.0 / (u1_ - u0_), iv = 1.0 / (v1_ - v0_);
    a00 = h[0];
    a10 = h[1] * iu;
    a01 = h[2] * iv;
    a20 = h[3] * (iu * iu);
    a11 = h[4] * (iu * iv);
    a02 = h[5] * (iv * iv);
    return FromHomogeneous(a00, a10, a01, a20, a11, a02);
  }
  const auto& ku = s_.KnotsU();
  const auto& kv = s_.KnotsV();
  const int su = curves::FindSpan(p_, ku, nu_, u);
  const int sv = curves::FindSpan(q_, kv, nv_, v);
  std::array<double, 3 * kMaxBasis> du, dv;
  const int ou = std::min(2, p_), ov = std::min(2, q_);
  std::fill(du.begin(), du.end(), 0.0);
  std::fill(dv.begin(), dv.end(), 0.0);
  curves::DersBasisFuns(su, u, p_, ou, ku, du);
  curves::DersBasisFuns(sv, v, q_, ov, kv, dv);
  const int nbu = p_ + 1, nbv = q_ + 1;
  // A[k][l] = d^k/du^k d^l/dv^l of the homogeneous point, k + l <= 2.
  for (int a = 0; a <= p_; ++a) {
    const Vec4* row = &hw_[static_cast<std::size_t>(su - p_ + a) * nv_ + (sv - q_)];
    Vec4 r0(0.0), r1(0.0), r2(0.0);
    for (int b = 0; b <= q_; ++b) {
      r0 += dv[b] * row[b];
      r1 += dv[nbv + b] * row[b];
      r2 += dv[2 * nbv + b] * row[b];
    }
    const double n0 = du[a], n1 = du[nbu + a], n2 = du[2 * nbu + a];
    a00 += n0 * r0;
    a01 += n0 * r1;
    a02 += n0 * r2;
    a10 += n1 * r0;
    a11 += n1 * r1;
    a20 += n2 * r0;
  }
  return FromHomogeneous(a00, a10, a01, a20, a11, a02);
}

SurfaceD2 PatchEvaluator::FromHomogeneous(const Vec4& a00, const Vec4& a10, const Vec4& a01,
                                          const Vec4& a20, const Vec4& a11, const Vec4& a02) const {
  SurfaceD2 d;
  if (!rational_) {
    d.p = Vec3(a00);
    d.du = Vec3(a10);
    d.dv = Vec3(a01);
    d.duu = Vec3(a20);
    d.duv = Vec3(a11);
    d.dvv = Vec3(a02);
    return d;
  }
  // Quotient rule for S = A / w (The NURBS Book, A4.4, to second order).
  const double w = a00.w;
  d.p = Vec3(a00) / w;
  d.du = (Vec3(a10) - a10.w * d.p) / w;
  d.dv = (Vec3(a01) - a01.w * d.p) / w;
  d.duu = (Vec3(a20) - 2.0 * a10.w * d.du - a20.w * d.p) / w;
  d.dvv = (Vec3(a02) - 2.0 * a01.w * d.dv - a02.w * d.p) / w;
  d.duv = (Vec3(a11) - a10.w * d.dv - a01.w * d.du - a11.w * d.p) / w;
  return d;
}

}  // namespace coons::tessellate::detail
