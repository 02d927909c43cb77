#include "patch_evaluator.h"

#include <algorithm>

#include "coons/curves/knots.h"

namespace coons::tessellate::detail {

using kernel::Vec3;
using kernel::Vec4;

namespace {
constexpr int kMaxBasis = curves::kMaxDegree + 1;
}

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
}

Vec3 PatchEvaluator::Point(double u, double v) const {
  u = std::clamp(u, u0_, u1_);
  v = std::clamp(v, v0_, v1_);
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
  Vec4 a00(0.0), a10(0.0), a01(0.0), a20(0.0), a11(0.0), a02(0.0);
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
