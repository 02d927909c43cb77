#pragma once
// BezierSurface: an immutable tensor-product Bezier patch of any degrees on [0, 1]^2,
// optionally rational, e.g. the bicubic patches of the Utah teapot.

#include <span>
#include <vector>

#include "coons/surfaces/bspline_surface.h"

namespace coons::surfaces {

/// A Bezier patch with (degreeU+1) x (degreeV+1) control points, row-major with u outer:
/// P(i, j) = controlPoints[i * (degreeV+1) + j].
class BezierSurface {
 public:
  /// Errors: degrees outside [1, curves::kMaxDegree], controlPoints.size() !=
  /// (degreeU+1)*(degreeV+1) (quoted), non-finite points, weights of the wrong count, not
  /// finite or <= 0.
  static Result<BezierSurface> Create(int degreeU, int degreeV, std::vector<Vec3> controlPoints,
                                      std::vector<double> weights = {});

  int DegreeU() const { return degreeU_; }
  int DegreeV() const { return degreeV_; }
  const std::vector<Vec3>& ControlPoints() const { return points_; }
  const std::vector<double>& Weights() const { return weights_; }
  bool IsRational() const { return !weights_.empty(); }
  kernel::AABB ControlBox() const;

  /// S(u, v). Degrees <= 7 use a power-basis table built on the first call (built once, shared
  /// by copies, safe to call concurrently; agrees with de Casteljau to ~1e-15 relative); higher
  /// degrees use de Casteljau. Errors: a parameter not finite, or outside [0, 1] with kError.
  Result<Vec3> Point(double u, double v, DomainPolicy policy = DomainPolicy::kError) const;
  /// S(u, v) by de Casteljau along v then u (homogeneous), the reference definition. Errors as
  /// Point.
  Result<Vec3> PointByDeCasteljau(double u, double v,
                                  DomainPolicy policy = DomainPolicy::kError) const;
  /// Partial derivatives up to `order`, layout as BSplineSurface::Derivatives. Errors as Point
  /// and order outside [0, 8].
  Result<std::vector<Vec3>> Derivatives(double u, double v, int order,
                                        DomainPolicy policy = DomainPolicy::kError) const;
  /// S, S_u, S_v (the span table for degrees <= 7, as Point). Errors as Point.
  Result<SurfacePoint> PointD1(double u, double v,
                               DomainPolicy policy = DomainPolicy::kError) const;
  /// Grid evaluation, out[a * vs.size() + b] = S(us[a], vs[b]), with Bernstein values computed
  /// once per parameter. Errors: out size mismatch and the first bad parameter.
  Status EvaluateGrid(std::span<const double> us, std::span<const double> vs, std::span<Vec3> out,
                      DomainPolicy policy = DomainPolicy::kError) const;
  /// Grid of points and first partials, same layout (through the B-spline form's
  /// EvaluateGridD1). Errors as EvaluateGrid.
  Status EvaluateGridD1(std::span<const double> us, std::span<const double> vs,
                        std::span<SurfacePoint> out,
                        DomainPolicy policy = DomainPolicy::kError) const;
  /// The same patch as a B-spline surface (knots 0^(p+1) 1^(p+1) in each direction).
  BSplineSurface ToBSpline() const;

 private:
  BezierSurface() = default;
  const detail::SpanTable* Table() const;
  int degreeU_ = 0, degreeV_ = 0;
  std::vector<Vec3> points_;
  std::vector<double> weights_;
  std::shared_ptr<detail::SpanCache> cache_;
};

}  // namespace coons::surfaces
