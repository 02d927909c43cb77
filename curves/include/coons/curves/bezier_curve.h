#pragma once
// BezierCurve: an immutable Bezier curve of any degree on [0, 1], optionally rational.

#include <array>
#include <utility>
#include <vector>

#include "coons/curves/bspline_curve.h"

namespace coons::curves {

/// Bernstein polynomial B_{i,n}(t) = C(n,i) t^i (1-t)^(n-i). Precondition: 0 <= i <= n.
double Bernstein(int i, int n, double t);

/// A Bezier curve C(t) = sum w_i P_i B_{i,n}(t) / sum w_i B_{i,n}(t), t in [0, 1].
class BezierCurve {
 public:
  /// Validates and builds a curve of degree controlPoints.size()-1. Errors (kInvalidArgument):
  /// fewer than 2 control points ("Bezier curve needs at least 2 control points (1)"), degree >
  /// kMaxDegree, non-finite points, weights of the wrong count, non-finite or <= 0.
  static Result<BezierCurve> Create(std::vector<Vec3> controlPoints,
                                    std::vector<double> weights = {});
  /// Planar curve embedded at z = 0. Errors as Create.
  static Result<BezierCurve> Create2D(const std::vector<Vec2>& controlPoints,
                                      std::vector<double> weights = {});

  int Degree() const { return static_cast<int>(points_.size()) - 1; }
  const std::vector<Vec3>& ControlPoints() const { return points_; }
  /// Weights; empty for a polynomial curve.
  const std::vector<double>& Weights() const { return weights_; }
  bool IsRational() const { return !weights_.empty(); }
  double Weight(int i) const { return weights_.empty() ? 1.0 : weights_[i]; }

  /// C(t) by de Casteljau (homogeneous for rational curves). Errors: t not finite, or outside
  /// [0, 1] with DomainPolicy::kError.
  Result<Vec3> Point(double t, DomainPolicy policy = DomainPolicy::kError) const;
  /// C(t) by the Bernstein form sum B_{i,n}(t) w_i P_i / sum B_{i,n}(t) w_i. Errors as Point.
  Result<Vec3> PointBernstein(double t, DomainPolicy policy = DomainPolicy::kError) const;
  /// C, C', ..., C^(order) at t (hodographs, quotient rule when rational). Errors as Point and
  /// order outside [0, kMaxDerivativeOrder].
  Result<std::vector<Vec3>> Derivatives(double t, int order,
                                        DomainPolicy policy = DomainPolicy::kError) const;
  /// Unchecked de Casteljau. Precondition: t finite (not clamped: extrapolates outside [0,1]).
  Vec3 PointAt(double t) const;

  /// The two halves [0, t] and [t, 1], each reparametrized to [0, 1]. Errors: t not in (0, 1).
  Result<std::pair<BezierCurve, BezierCurve>> Split(double t) const;
  /// The same curve with degree + 1 (exact).
  BezierCurve Elevated() const;
  /// The same curve as a clamped B-spline on [t0, t1] (knots t0^(n+1) t1^(n+1)).
  /// Errors: t0 >= t1.
  Result<BSplineCurve> ToBSpline(double t0 = 0.0, double t1 = 1.0) const;
  /// Box of the control points (contains the curve).
  kernel::AABB ControlBox() const;

 private:
  BezierCurve() = default;
  std::vector<Vec3> points_;
  std::vector<double> weights_;
};

}  // namespace coons::curves
