#include "coons/curves/bezier_curve.h"

#include <algorithm>
#include <cmath>

#include "format.h"

namespace coons::curves {

using detail::Finite;
using detail::FormatNumber;
using detail::Invalid;

double Bernstein(int i, int n, double t) {
  double c = 1.0;
  for (int k = 1; k <= i; ++k) c = c * (n - i + k) / k;
  return c * std::pow(t, i) * std::pow(1.0 - t, n - i);
}

Result<BezierCurve> BezierCurve::Create(std::vector<Vec3> controlPoints,
                                        std::vector<double> weights) {
  if (controlPoints.size() < 2) {
    return Invalid("Bezier curve needs at least 2 control points (" +
                   std::to_string(controlPoints.size()) + ")");
  }
  if (static_cast<int>(controlPoints.size()) - 1 > kMaxDegree) {
    return Invalid("Bezier degree (" + std::to_string(controlPoints.size() - 1) + ") > " +
                   std::to_string(kMaxDegree));
  }
  // Reuse the B-spline checks for points and weights (same rules, same messages).
  std::vector<double> knots(2 * controlPoints.size(), 0.0);
  std::fill(knots.begin() + controlPoints.size(), knots.end(), 1.0);
  COONS_ASSIGN_OR_RETURN(BSplineCurve check,
                         BSplineCurve::Create(static_cast<int>(controlPoints.size()) - 1,
                                              std::move(knots), controlPoints, weights));
  (void)check;
  BezierCurve c;
  c.points_ = std::move(controlPoints);
  c.weights_ = std::move(weights);
  return c;
}

Result<BezierCurve> BezierCurve::Create2D(const std::vector<Vec2>& controlPoints,
                                          std::vector<double> weights) {
  std::vector<Vec3> p(controlPoints.size());
  for (size_t i = 0; i < p.size(); ++i) p[i] = Vec3(controlPoints[i], 0.0);
  return Create(std::move(p), std::move(weights));
}

namespace {
Result<double> CheckUnit(double t, DomainPolicy policy) {
  if (!std::isfinite(t)) return Invalid("parameter is " + FormatNumber(t));
  if (t >= 0.0 && t <= 1.0) return t;
  if (policy == DomainPolicy::kError)
    return Invalid("parameter " + FormatNumber(t) + " outside the domain [0, 1]");
  return std::clamp(t, 0.0, 1.0);
}
}  // namespace

Vec3 BezierCurve::PointAt(double t) const {
  const int n = Degree();
  Vec4 q[kMaxDegree + 1];
  for (int i = 0; i <= n; ++i) q[i] = Vec4(points_[i] * Weight(i), Weight(i));
  for (int k = 1; k <= n; ++k)
    for (int i = 0; i <= n - k; ++i) q[i] = (1.0 - t) * q[i] + t * q[i + 1];
  return Vec3(q[0]) / q[0].w;
}

Result<Vec3> BezierCurve::Point(double t, DomainPolicy policy) const {
  COONS_ASSIGN_OR_RETURN(double u, CheckUnit(t, policy));
  return PointAt(u);
}

Result<Vec3> BezierCurve::PointBernstein(double t, DomainPolicy policy) const {
  COONS_ASSIGN_OR_RETURN(double u, CheckUnit(t, policy));
  const int n = Degree();
  Vec3 num(0.0);
  double den = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double b = Bernstein(i, n, u) * Weight(i);
    num += b * points_[i];
    den += b;
  }
  return num / den;
}

Result<std::vector<Vec3>> BezierCurve::Derivatives(double t, int order, DomainPolicy policy) const {
  if (order < 0 || order > kMaxDerivativeOrder) {
    return Invalid("derivative order (" + std::to_string(order) + ") outside [0, " +
                   std::to_string(kMaxDerivativeOrder) + "]");
  }
  COONS_ASSIGN_OR_RETURN(double u, CheckUnit(t, policy));
  const int n = Degree();
  // Homogeneous derivatives via successive hodographs: the k-th hodograph has control points
  // n!/(n-k)! * Delta^k Q_i.
  std::vector<Vec4> q(n + 1);
  for (int i = 0; i <= n; ++i) q[i] = Vec4(points_[i] * Weight(i), Weight(i));
  std::vector<Vec4> A(order + 1, Vec4(0.0));
  double factor = 1.0;
  for (int k = 0; k <= order && k <= n; ++k) {
    const int m = n - k;
    std::vector<Vec4> r(q.begin(), q.begin() + m + 1);
    for (int s = 1; s <= m; ++s)
      for (int i = 0; i <= m - s; ++i) r[i] = (1.0 - u) * r[i] + u * r[i + 1];
    A[k] = factor * r[0];
    for (int i = 0; i < m; ++i) q[i] = q[i + 1] - q[i];
    factor *= m;
  }
  std::vector<Vec3> out(order + 1);
  for (int k = 0; k <= order; ++k) {
    Vec3 v(A[k]);
    double binom = 1.0;
    for (int i = 1; i <= k; ++i) {
      binom = binom * (k - i + 1) / i;
      v -= binom * A[i].w * out[k - i];
    }
    out[k] = v / A[0].w;
  }
  return out;
}

Result<std::pair<BezierCurve, BezierCurve>> BezierCurve::Split(double t) const {
  if (!(t > 0.0 && t < 1.0))
    return Invalid("split parameter " + FormatNumber(t) + " not in (0, 1)");
  const int n = Degree();
  std::vector<Vec4> q(n + 1), left(n + 1), right(n + 1);
  for (int i = 0; i <= n; ++i) q[i] = Vec4(points_[i] * Weight(i), Weight(i));
  for (int k = 0; k <= n; ++k) {
    left[k] = q[0];
    right[n - k] = q[n - k];
    for (int i = 0; i < n - k; ++i) q[i] = (1.0 - t) * q[i] + t * q[i + 1];
  }
  auto make = [&](const std::vector<Vec4>& h) {
    BezierCurve c;
    c.points_.resize(n + 1);
    for (int i = 0; i <= n; ++i) c.points_[i] = Vec3(h[i]) / h[i].w;
    if (IsRational()) {
      c.weights_.resize(n + 1);
      for (int i = 0; i <= n; ++i) c.weights_[i] = h[i].w;
    }
    return c;
  };
  return std::make_pair(make(left), make(right));
}

BezierCurve BezierCurve::Elevated() const {
  const int n = Degree();
  std::vector<Vec4> q(n + 1), r(n + 2);
  for (int i = 0; i <= n; ++i) q[i] = Vec4(points_[i] * Weight(i), Weight(i));
  r[0] = q[0];
  r[n + 1] = q[n];
  for (int i = 1; i <= n; ++i) {
    const double a = static_cast<double>(i) / (n + 1);
    r[i] = a * q[i - 1] + (1.0 - a) * q[i];
  }
  BezierCurve c;
  c.points_.resize(n + 2);
  for (int i = 0; i <= n + 1; ++i) c.points_[i] = Vec3(r[i]) / r[i].w;
  if (IsRational()) {
    c.weights_.resize(n + 2);
    for (int i = 0; i <= n + 1; ++i) c.weights_[i] = r[i].w;
  }
  return c;
}

Result<BSplineCurve> BezierCurve::ToBSpline(double t0, double t1) const {
  if (!(t0 < t1)) return Invalid("t0 (" + FormatNumber(t0) + ") >= t1 (" + FormatNumber(t1) + ")");
  const int n = Degree();
  std::vector<double> knots(2 * (n + 1), t0);
  std::fill(knots.begin() + n + 1, knots.end(), t1);
  return BSplineCurve::Create(n, std::move(knots), points_, weights_);
}

kernel::AABB BezierCurve::ControlBox() const {
  kernel::AABB b;
  for (const auto& p : points_) b.Extend(p);
  return b;
}

}  // namespace coons::curves
