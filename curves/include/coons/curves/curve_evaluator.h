#pragma once
// CurveEvaluator: a caller-owned cache for evaluating one curve at many parameters one at a
// time (e.g. from a tessellator or a sweep), when the parameters are not known up front.

#include <array>

#include "coons/curves/bspline_curve.h"

namespace coons::curves {

/// Remembers the polynomial form of the last knot span it evaluated, so that parameters in the
/// same span cost one Horner evaluation; moving to another span rebuilds the cache (one
/// DersBasisFuns). Results equal BSplineCurve::Point/Derivatives to rounding (the per-span power
/// form is expanded at the span midpoint: ~1e-15 relative for cubics, ~1e-13 at degree 7). The
/// evaluator does not own the curve: the curve must outlive it. It is not thread-safe; give each
/// thread its own evaluator (results never depend on which one is used).
class CurveEvaluator {
 public:
  explicit CurveEvaluator(const BSplineCurve& curve);

  /// C(t). Errors as BSplineCurve::Point.
  Result<Vec3> Point(double t, DomainPolicy policy = DomainPolicy::kError);
  /// C(t) and C'(t) into point/d1. Errors as BSplineCurve::Point.
  Status PointD1(double t, Vec3& point, Vec3& d1, DomainPolicy policy = DomainPolicy::kError);
  /// Unchecked C(t). Precondition: t finite; t is clamped into the domain.
  Vec3 PointAt(double t);

 private:
  void Enter(double t);

  const BSplineCurve* curve_;  // not owned
  double a_ = 0, b_ = -1, mid_ = 0, hi_ = -1, invH_ = 1;
  int degree_ = 0;
  bool rational_ = false;
  std::array<std::array<double, kMaxDegree + 1>, 4> c_{};
};

}  // namespace coons::curves
