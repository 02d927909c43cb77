#include "coons/curves/bspline_curve.h"

#include <algorithm>
#include <cmath>

#include "format.h"
#include "span_poly.h"

namespace coons::curves {

using detail::BuildSpanPoly;
using detail::EvalPoly;
using detail::EvalPolyD1;
using detail::SpanPoly;

using detail::Finite;
using detail::FormatNumber;
using detail::FormatPoint;
using detail::Invalid;

namespace {

Status ValidatePointsAndWeights(const std::vector<Vec3>& points, const std::vector<double>& w) {
  for (size_t i = 0; i < points.size(); ++i) {
    if (!Finite(points[i]))
      return Invalid("controlPoint[" + std::to_string(i) + "] is " + FormatPoint(points[i]));
  }
  if (!w.empty()) {
    if (w.size() != points.size()) {
      return Invalid("weight count (" + std::to_string(w.size()) +
                     ") != number of control points (" + std::to_string(points.size()) + ")");
    }
    for (size_t i = 0; i < w.size(); ++i) {
      if (!std::isfinite(w[i]))
        return Invalid("weight[" + std::to_string(i) + "] is " + FormatNumber(w[i]));
      if (!(w[i] > 0.0))
        return Invalid("weight[" + std::to_string(i) + "] (" + FormatNumber(w[i]) + ") is not > 0");
    }
  }
  return {};
}

double Binomial(int n, int k) {
  double r = 1.0;
  for (int i = 1; i <= k; ++i) r = r * (n - k + i) / i;
  return r;
}

}  // namespace

Result<BSplineCurve> BSplineCurve::Create(int degree, std::vector<double> knots,
                                          std::vector<Vec3> controlPoints,
                                          std::vector<double> weights) {
  COONS_RETURN_IF_ERROR(ValidateKnots(degree, knots, static_cast<int>(controlPoints.size())));
  COONS_RETURN_IF_ERROR(ValidatePointsAndWeights(controlPoints, weights));
  BSplineCurve c;
  c.degree_ = degree;
  c.knots_ = std::move(knots);
  c.points_ = std::move(controlPoints);
  c.weights_ = std::move(weights);
  c.homog_.resize(c.points_.size());
  for (size_t i = 0; i < c.points_.size(); ++i) {
    const double w = c.Weight(static_cast<int>(i));
    c.homog_[i] = Vec4(c.points_[i] * w, w);
  }
  return c;
}

Result<BSplineCurve> BSplineCurve::Create2D(int degree, std::vector<double> knots,
                                            const std::vector<Vec2>& controlPoints,
                                            std::vector<double> weights) {
  std::vector<Vec3> p(controlPoints.size());
  for (size_t i = 0; i < p.size(); ++i) p[i] = Vec3(controlPoints[i], 0.0);
  return Create(degree, std::move(knots), std::move(p), std::move(weights));
}

Result<BSplineCurve> BSplineCurve::CreateClampedUniform(int degree, std::vector<Vec3> controlPoints,
                                                        std::vector<double> weights, double t0,
                                                        double t1) {
  if (!(t0 < t1) || !std::isfinite(t0) || !std::isfinite(t1))
    return Invalid("t0 (" + FormatNumber(t0) + ") >= t1 (" + FormatNumber(t1) + ") or not finite");
  if (degree < 1 || degree > kMaxDegree || static_cast<int>(controlPoints.size()) <= degree) {
    return Create(degree, {}, std::move(controlPoints), std::move(weights));  // reports the rule
  }
  auto knots = ClampedUniformKnots(degree, static_cast<int>(controlPoints.size()), t0, t1);
  return Create(degree, std::move(knots), std::move(controlPoints), std::move(weights));
}

Result<BSplineCurve> BSplineCurve::CreateUniform(int degree, std::vector<Vec3> controlPoints,
                                                 std::vector<double> weights) {
  if (degree < 1 || degree > kMaxDegree || static_cast<int>(controlPoints.size()) <= degree) {
    return Create(degree, {}, std::move(controlPoints), std::move(weights));
  }
  auto knots = UniformKnots(degree, static_cast<int>(controlPoints.size()));
  return Create(degree, std::move(knots), std::move(controlPoints), std::move(weights));
}

Result<BSplineCurve> BSplineCurve::CreatePeriodic(int degree, std::vector<Vec3> controlPoints,
                                                  std::vector<double> weights) {
  const int n = static_cast<int>(controlPoints.size());
  if (degree < 1 || degree > kMaxDegree) {
    return Invalid("degree (" + std::to_string(degree) + ") outside [1, " +
                   std::to_string(kMaxDegree) + "]");
  }
  if (n <= degree) {
    return Invalid("periodic curve needs more than degree (" + std::to_string(degree) +
                   ") control points (" + std::to_string(n) + ")");
  }
  COONS_RETURN_IF_ERROR(ValidatePointsAndWeights(controlPoints, weights));
  for (int i = 0; i < degree; ++i) controlPoints.push_back(controlPoints[i]);
  if (!weights.empty())
    for (int i = 0; i < degree; ++i) weights.push_back(weights[i]);
  std::vector<double> knots(n + 2 * degree + 1);
  for (size_t i = 0; i < knots.size(); ++i) knots[i] = static_cast<double>(i) - degree;
  COONS_ASSIGN_OR_RETURN(BSplineCurve c, Create(degree, std::move(knots), std::move(controlPoints),
                                                std::move(weights)));
  c.periodic_ = true;
  return c;
}

kernel::AABB BSplineCurve::ControlBox() const {
  kernel::AABB box;
  for (const auto& p : points_) box.Extend(p);
  return box;
}

Result<double> BSplineCurve::ResolveParameter(double t, DomainPolicy policy) const {
  if (!std::isfinite(t)) return Invalid("parameter is " + FormatNumber(t));
  const Interval d = Domain();
  if (d.Contains(t)) return t;
  if (policy == DomainPolicy::kError) {
    return Invalid("parameter " + FormatNumber(t) + " outside the domain [" + FormatNumber(d.t0) +
                   ", " + FormatNumber(d.t1) + "]");
  }
  if (periodic_) {
    double r = std::fmod(t - d.t0, d.Length());
    if (r < 0) r += d.Length();
    return d.t0 + r;
  }
  return std::clamp(t, d.t0, d.t1);
}

Vec3 BSplineCurve::PointAt(double t) const {
  const Interval d = Domain();
  t = std::clamp(t, d.t0, d.t1);
  const int n = NumControlPoints();
  const int span = FindSpan(degree_, knots_, n, t);
  double N[kMaxDegree + 1];
  BasisFuns(span, t, degree_, knots_, N);
  Vec4 acc(0.0);
  for (int r = 0; r <= degree_; ++r) acc += N[r] * homog_[span - degree_ + r];
  return Vec3(acc) / acc.w;
}

void BSplineCurve::DerivativesAt(double t, int order, std::span<Vec3> out, bool leftLimit) const {
  const Interval d = Domain();
  t = std::clamp(t, d.t0, d.t1);
  const int n = NumControlPoints();
  const int span =
      leftLimit ? FindSpanLeft(degree_, knots_, n, t) : FindSpan(degree_, knots_, n, t);
  const int p = degree_;
  // Stack workspace: order <= kMaxDerivativeOrder and p <= kMaxDegree are preconditions.
  double ders[(kMaxDerivativeOrder + 1) * (kMaxDegree + 1)];
  DersBasisFuns(span, t, p, order, knots_, std::span<double>(ders, (order + 1) * (p + 1)));
  Vec4 A[kMaxDerivativeOrder + 1];
  for (int k = 0; k <= order; ++k) A[k] = Vec4(0.0);
  for (int k = 0; k <= order; ++k)
    for (int r = 0; r <= p; ++r) A[k] += ders[k * (p + 1) + r] * homog_[span - p + r];
  // Quotient rule for the rational case (A4.2); with w = 1 it reduces to A.
  for (int k = 0; k <= order; ++k) {
    Vec3 v(A[k]);
    for (int i = 1; i <= k; ++i) v -= Binomial(k, i) * A[i].w * out[k - i];
    out[k] = v / A[0].w;
  }
}

Result<Vec3> BSplineCurve::Point(double t, DomainPolicy policy) const {
  COONS_ASSIGN_OR_RETURN(double u, ResolveParameter(t, policy));
  return PointAt(u);
}

Result<std::vector<Vec3>> BSplineCurve::Derivatives(double t, int order,
                                                    DomainPolicy policy) const {
  if (order < 0 || order > kMaxDerivativeOrder) {
    return Invalid("derivative order (" + std::to_string(order) + ") outside [0, " +
                   std::to_string(kMaxDerivativeOrder) + "]");
  }
  COONS_ASSIGN_OR_RETURN(double u, ResolveParameter(t, policy));
  std::vector<Vec3> out(order + 1);
  DerivativesAt(u, order, out);
  return out;
}

namespace {

template <int P, bool kD1>
Status BatchImpl(const BSplineCurve& c, std::span<const double> ts, Vec3* out, Vec3* d1,
                 DomainPolicy policy,
                 Result<double> (BSplineCurve::*check)(double, DomainPolicy) const) {
  SpanPoly q;
  const bool rational = c.IsRational();
  const int n = c.NumControlPoints();
  const double domainEnd = c.Domain().t1;
  size_t i = 0;
  while (i < ts.size()) {
    COONS_ASSIGN_OR_RETURN(double t, (c.*check)(ts[i], policy));
    const int span = FindSpan(c.Degree(), c.Knots(), n, t);
    BuildSpanPoly(c, span, q);
    // The last span also owns its closed right end.
    const double hi = q.b == domainEnd ? std::nextafter(q.b, q.b + 1.0) : q.b;
    const double a = q.a, mid = q.mid, invH = q.invH;
    if constexpr (kD1) {
      EvalPolyD1<P>(q, (t - mid) * invH, rational, out[i], d1[i]);
    } else {
      out[i] = EvalPoly<P>(q, (t - mid) * invH, rational);
    }
    for (++i; i < ts.size(); ++i) {
      const double u = ts[i];
      if (!(u >= a && u < hi)) break;
      if constexpr (kD1) {
        EvalPolyD1<P>(q, (u - mid) * invH, rational, out[i], d1[i]);
      } else {
        out[i] = EvalPoly<P>(q, (u - mid) * invH, rational);
      }
    }
  }
  return {};
}

}  // namespace

Status BSplineCurve::Points(std::span<const double> ts, std::span<Vec3> out,
                            DomainPolicy policy) const {
  if (out.size() != ts.size()) {
    return Invalid("output size (" + std::to_string(out.size()) + ") != parameter count (" +
                   std::to_string(ts.size()) + ")");
  }
  switch (degree_) {
    case 1:
      return BatchImpl<1, false>(*this, ts, out.data(), nullptr, policy,
                                 &BSplineCurve::ResolveParameter);
    case 2:
      return BatchImpl<2, false>(*this, ts, out.data(), nullptr, policy,
                                 &BSplineCurve::ResolveParameter);
    case 3:
      return BatchImpl<3, false>(*this, ts, out.data(), nullptr, policy,
                                 &BSplineCurve::ResolveParameter);
    default:
      return BatchImpl<0, false>(*this, ts, out.data(), nullptr, policy,
                                 &BSplineCurve::ResolveParameter);
  }
}

Status BSplineCurve::PointsD1(std::span<const double> ts, std::span<Vec3> points,
                              std::span<Vec3> d1, DomainPolicy policy) const {
  if (points.size() != ts.size() || d1.size() != ts.size()) {
    return Invalid("output sizes (" + std::to_string(points.size()) + ", " +
                   std::to_string(d1.size()) + ") != parameter count (" +
                   std::to_string(ts.size()) + ")");
  }
  switch (degree_) {
    case 3:
      return BatchImpl<3, true>(*this, ts, points.data(), d1.data(), policy,
                                &BSplineCurve::ResolveParameter);
    default:
      return BatchImpl<0, true>(*this, ts, points.data(), d1.data(), policy,
                                &BSplineCurve::ResolveParameter);
  }
}

std::vector<Vec4> BSplineCurve::HomogeneousControlPoints() const { return homog_; }

Result<BSplineCurve> BSplineCurve::FromHomogeneous(int degree, std::vector<double> knots,
                                                   const std::vector<Vec4>& homogeneous,
                                                   bool rational) {
  std::vector<Vec3> pts(homogeneous.size());
  std::vector<double> w;
  if (rational) w.resize(homogeneous.size());
  for (size_t i = 0; i < homogeneous.size(); ++i) {
    const double wi = homogeneous[i].w;
    if (!(wi > 0.0) || !std::isfinite(wi))
      return Invalid("weight[" + std::to_string(i) + "] (" + FormatNumber(wi) + ") is not > 0");
    pts[i] = Vec3(homogeneous[i]) / wi;
    if (rational) w[i] = wi;
  }
  return Create(degree, std::move(knots), std::move(pts), std::move(w));
}

BSplineCurve BSplineCurve::Shifted(double offset) const {
  BSplineCurve c = *this;
  for (double& k : c.knots_) k += offset;
  return c;
}

BSplineCurve BSplineCurve::Reversed() const {
  BSplineCurve c = *this;
  const double s = knots_[degree_] + knots_[points_.size()];
  const size_t m = knots_.size();
  for (size_t i = 0; i < m; ++i) c.knots_[i] = s - knots_[m - 1 - i];
  std::reverse(c.points_.begin(), c.points_.end());
  std::reverse(c.weights_.begin(), c.weights_.end());
  std::reverse(c.homog_.begin(), c.homog_.end());
  return c;
}

}  // namespace coons::curves
