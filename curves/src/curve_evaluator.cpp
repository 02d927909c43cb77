#include "coons/curves/curve_evaluator.h"

#include <algorithm>
#include <cmath>

#include "format.h"
#include "span_poly.h"

namespace coons::curves {

CurveEvaluator::CurveEvaluator(const BSplineCurve& curve)
    : curve_(&curve), degree_(curve.Degree()), rational_(curve.IsRational()) {}

void CurveEvaluator::Enter(double t) {
  const int span = FindSpan(degree_, curve_->Knots(), curve_->NumControlPoints(), t);
  detail::SpanPoly q;
  detail::BuildSpanPoly(*curve_, span, q);
  a_ = q.a;
  b_ = q.b;
  mid_ = q.mid;
  invH_ = q.invH;
  // The last span also owns its closed right end.
  hi_ = q.b == curve_->Domain().t1 ? std::nextafter(q.b, q.b + 1.0) : q.b;
  for (int d = 0; d < 4; ++d)
    for (int j = 0; j <= degree_; ++j) c_[d][j] = q.c[d][j];
}

Vec3 CurveEvaluator::PointAt(double t) {
  if (!(t >= a_ && t < hi_)) {
    const Interval d = curve_->Domain();
    t = std::clamp(t, d.t0, d.t1);
    if (!(t >= a_ && t < hi_)) Enter(t);
  }
  const double s = (t - mid_) * invH_;
  const int p = degree_;
  double x = c_[0][p], y = c_[1][p], z = c_[2][p], w = c_[3][p];
  for (int j = p - 1; j >= 0; --j) {
    x = x * s + c_[0][j];
    y = y * s + c_[1][j];
    z = z * s + c_[2][j];
    w = w * s + c_[3][j];
  }
  if (!rational_) return {x, y, z};
  const double iw = 1.0 / w;
  return {x * iw, y * iw, z * iw};
}

Result<Vec3> CurveEvaluator::Point(double t, DomainPolicy policy) {
  COONS_ASSIGN_OR_RETURN(double u, curve_->ResolveParameter(t, policy));
  return PointAt(u);
}

Status CurveEvaluator::PointD1(double t, Vec3& point, Vec3& d1, DomainPolicy policy) {
  COONS_ASSIGN_OR_RETURN(double u, curve_->ResolveParameter(t, policy));
  if (!(u >= a_ && u < hi_)) Enter(u);
  const double s = (u - mid_) * invH_;
  const int p = degree_;
  Vec4 v(c_[0][p], c_[1][p], c_[2][p], c_[3][p]), dv(0.0);
  for (int j = p - 1; j >= 0; --j) {
    dv = dv * s + v;
    v = v * s + Vec4(c_[0][j], c_[1][j], c_[2][j], c_[3][j]);
  }
  dv *= invH_;
  const double iw = 1.0 / v.w;
  point = Vec3(v) * iw;
  d1 = (Vec3(dv) - dv.w * point) * iw;
  return {};
}

}  // namespace coons::curves
