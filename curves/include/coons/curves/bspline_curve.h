#pragma once
// BSplineCurve: an immutable, validated B-spline or NURBS curve of any degree in 3D.
//
// 2D curves are 3D curves in the plane z = 0 (the Create2D factories embed them so); every
// operation keeps z = 0 exactly for such input.
//
// Evaluation follows The NURBS Book: FindSpan, BasisFuns/DersBasisFuns, and for rational curves
// the homogeneous form with the quotient rule (A4.2). Batch evaluation (Points, PointsD1) builds
// a per-span polynomial once and reuses it for every parameter in that span.

#include <span>
#include <vector>

#include "coons/curves/knots.h"
#include "coons/kernel/aabb.h"
#include "coons/kernel/math.h"
#include "coons/kernel/result.h"

namespace coons::curves {

using kernel::Vec2;
using kernel::Vec3;
using kernel::Vec4;

/// What evaluation does with a parameter outside the curve's domain.
enum class DomainPolicy {
  kError,  ///< Return kInvalidArgument quoting the parameter and the domain (default).
  kClamp,  ///< Clamp the parameter into the domain (periodic curves wrap instead).
};

/// A closed parameter interval [t0, t1].
struct Interval {
  double t0 = 0.0;
  double t1 = 1.0;
  double Length() const { return t1 - t0; }
  bool Contains(double t) const { return t >= t0 && t <= t1; }
};

/// A B-spline curve; rational (NURBS) when it has weights. Immutable value type.
class BSplineCurve {
 public:
  /// Validates and builds a curve. `knots` must satisfy ValidateKnots(degree, knots,
  /// controlPoints.size()); every control point finite; `weights` empty (polynomial) or one
  /// finite, strictly positive weight per control point.
  /// Errors (kInvalidArgument) quote the offending value, e.g. "degree (3) >= number of
  /// control points (3)", "weight[2] (-1) is not > 0", "controlPoint[1] is (nan, 0, 0)".
  static Result<BSplineCurve> Create(int degree, std::vector<double> knots,
                                     std::vector<Vec3> controlPoints,
                                     std::vector<double> weights = {});
  /// Create for a planar curve: points embedded at z = 0.
  static Result<BSplineCurve> Create2D(int degree, std::vector<double> knots,
                                       const std::vector<Vec2>& controlPoints,
                                       std::vector<double> weights = {});
  /// Clamped uniform knots on [t0, t1] (see ClampedUniformKnots). Errors as Create, plus
  /// "t0 (1) >= t1 (0)".
  static Result<BSplineCurve> CreateClampedUniform(int degree, std::vector<Vec3> controlPoints,
                                                   std::vector<double> weights = {},
                                                   double t0 = 0.0, double t1 = 1.0);
  /// Unclamped uniform knots 0..n+p+1, domain [p, n+1]: the curve does not start at the first
  /// control point. Errors as Create.
  static Result<BSplineCurve> CreateUniform(int degree, std::vector<Vec3> controlPoints,
                                            std::vector<double> weights = {});
  /// Closed (periodic) curve through the cyclic control polygon `controlPoints` (do not repeat
  /// the first point): the first `degree` points (and weights) are appended again and uniform
  /// knots are used, so the curve is C^(degree-1) everywhere, seam included. Domain [0, N] for
  /// N = controlPoints.size(). Errors: "periodic curve needs more than degree (3) control points
  /// (3)", and those of Create.
  static Result<BSplineCurve> CreatePeriodic(int degree, std::vector<Vec3> controlPoints,
                                             std::vector<double> weights = {});

  int Degree() const { return degree_; }
  int NumControlPoints() const { return static_cast<int>(points_.size()); }
  const std::vector<double>& Knots() const { return knots_; }
  /// Cartesian control points (not multiplied by the weights).
  const std::vector<Vec3>& ControlPoints() const { return points_; }
  /// Weights; empty for a polynomial curve.
  const std::vector<double>& Weights() const { return weights_; }
  bool IsRational() const { return !weights_.empty(); }
  /// True for curves built by CreatePeriodic (evaluation with kClamp wraps the parameter).
  bool IsPeriodic() const { return periodic_; }
  /// Weight of control point i (1 for polynomial curves).
  double Weight(int i) const { return weights_.empty() ? 1.0 : weights_[i]; }
  /// [U[p], U[n+1]].
  Interval Domain() const { return {knots_[degree_], knots_[points_.size()]}; }
  /// Box of the control points: contains the curve (convex-hull property, weights > 0).
  kernel::AABB ControlBox() const;

  /// C(t). Errors: t NaN/inf ("parameter is nan"), or outside the domain with kError
  /// ("parameter 1.5 outside the domain [0, 1]").
  Result<Vec3> Point(double t, DomainPolicy policy = DomainPolicy::kError) const;
  /// C(t), C'(t), ..., C^(order)(t) (order+1 vectors). Errors as Point, plus order outside
  /// [0, 16]. At an interior knot the derivatives are the right limits (see DerivativesAt).
  Result<std::vector<Vec3>> Derivatives(double t, int order,
                                        DomainPolicy policy = DomainPolicy::kError) const;
  /// Batch C(t_i) into out[i]. Any parameter order is allowed; increasing order is fastest.
  /// Errors: out.size() != ts.size(), and those of Point for the first bad parameter (then
  /// `out` is left partly written).
  Status Points(std::span<const double> ts, std::span<Vec3> out,
                DomainPolicy policy = DomainPolicy::kError) const;
  /// Batch C(t_i) and C'(t_i). Errors as Points (both outputs must match ts in size).
  Status PointsD1(std::span<const double> ts, std::span<Vec3> points, std::span<Vec3> d1,
                  DomainPolicy policy = DomainPolicy::kError) const;

  /// Unchecked evaluation for library internals and hot loops. Precondition: t finite; t is
  /// clamped into the domain.
  Vec3 PointAt(double t) const;
  /// Unchecked derivatives 0..order into out[0..order]. `leftLimit` selects the span to the left
  /// of a knot (one-sided derivatives at joints). Preconditions: t finite, 0 <= order <= 16,
  /// out.size() > order.
  void DerivativesAt(double t, int order, std::span<Vec3> out, bool leftLimit = false) const;

  /// The parameter that evaluation at t uses under `policy`: t itself inside the domain, clamped
  /// (or wrapped, for periodic curves) with kClamp. Errors exactly as Point.
  Result<double> ResolveParameter(double t, DomainPolicy policy) const;

  /// Homogeneous control points (w*P, w); for polynomial curves w = 1.
  std::vector<Vec4> HomogeneousControlPoints() const;
  /// Builds from homogeneous control points, dropping the weights if all are 1 and `rational`
  /// is false. Errors as Create.
  static Result<BSplineCurve> FromHomogeneous(int degree, std::vector<double> knots,
                                              const std::vector<Vec4>& homogeneous, bool rational);
  /// The same curve with its parameter shifted by `offset` (knots + offset).
  BSplineCurve Shifted(double offset) const;
  /// The same geometry traversed backwards: parameter t maps to t0 + t1 - t.
  BSplineCurve Reversed() const;

 private:
  BSplineCurve() = default;

  int degree_ = 0;
  bool periodic_ = false;
  std::vector<double> knots_;
  std::vector<Vec3> points_;
  std::vector<double> weights_;
  std::vector<Vec4> homog_;  // (w*P, w), always filled; w = 1 for polynomial curves
};

/// Largest derivative order accepted by the checked evaluators.
inline constexpr int kMaxDerivativeOrder = 16;

}  // namespace coons::curves
