#pragma once
// BSplineSurface: an immutable tensor-product B-spline or NURBS surface of any degrees.
//
// Control points are stored row-major with u as the outer index: P(i, j) = controlPoints[i *
// numV + j], i along u, j along v. Evaluation uses the curves library's FindSpan/BasisFuns/
// DersBasisFuns; rational surfaces use homogeneous coordinates and the NURBS Book's A4.4.

#include <memory>
#include <span>
#include <vector>

#include "coons/curves/bspline_curve.h"
#include "coons/curves/knots.h"
#include "coons/kernel/aabb.h"

namespace coons::surfaces {

using curves::DomainPolicy;
using curves::Interval;
using kernel::Vec3;
using kernel::Vec4;

namespace detail {
struct SpanCache;  // per-span power form for pointwise evaluation (src/span_cache.h)
struct SpanTable;
}  // namespace detail

/// Point and first partial derivatives of a surface.
struct SurfacePoint {
  Vec3 point{0.0};
  Vec3 du{0.0};  ///< dS/du
  Vec3 dv{0.0};  ///< dS/dv
};

/// A tensor-product B-spline surface; rational when it has weights.
class BSplineSurface {
 public:
  /// Validates and builds a surface. knotsU must be valid for (degreeU, numU) and knotsV for
  /// (degreeV, numV) (see curves::ValidateKnots; messages are prefixed "u: " or "v: ");
  /// controlPoints.size() == numU * numV, all finite; weights empty or numU * numV values, each
  /// finite and > 0. Errors (kInvalidArgument) quote the values, e.g. "control point count (15)
  /// != numU (4) * numV (4)".
  static Result<BSplineSurface> Create(int degreeU, int degreeV, std::vector<double> knotsU,
                                       std::vector<double> knotsV, int numU, int numV,
                                       std::vector<Vec3> controlPoints,
                                       std::vector<double> weights = {});
  /// Clamped uniform knots on [0, 1] in both directions. Errors as Create.
  static Result<BSplineSurface> CreateClampedUniform(int degreeU, int degreeV, int numU, int numV,
                                                     std::vector<Vec3> controlPoints,
                                                     std::vector<double> weights = {});

  int DegreeU() const { return degreeU_; }
  int DegreeV() const { return degreeV_; }
  int NumU() const { return numU_; }
  int NumV() const { return numV_; }
  const std::vector<double>& KnotsU() const { return knotsU_; }
  const std::vector<double>& KnotsV() const { return knotsV_; }
  const std::vector<Vec3>& ControlPoints() const { return points_; }
  /// Empty for a polynomial surface.
  const std::vector<double>& Weights() const { return weights_; }
  bool IsRational() const { return !weights_.empty(); }
  Interval DomainU() const { return {knotsU_[degreeU_], knotsU_[numU_]}; }
  Interval DomainV() const { return {knotsV_[degreeV_], knotsV_[numV_]}; }
  /// Box of the control points (contains the surface).
  kernel::AABB ControlBox() const;

  /// S(u, v). For degrees <= 7 and at most 2^20 table coefficients ((p+1)(q+1) per span), the
  /// first pointwise call builds a power-basis table of every span (shared by copies, built
  /// once, safe to call concurrently); later calls cost a span lookup and one Horner evaluation
  /// without allocation (agrees with the basis-function path to ~1e-15 relative). Other
  /// surfaces use FindSpan/BasisFuns on every call.
  /// Errors: a parameter not finite, or outside its domain with kError ("u 1.5 outside
  /// the domain [0, 1]").
  Result<Vec3> Point(double u, double v, DomainPolicy policy = DomainPolicy::kError) const;
  /// Partial derivatives d^(k+l) S / du^k dv^l for k + l <= order, returned as a
  /// (order+1) x (order+1) row-major array indexed [k * (order+1) + l] (entries with k + l >
  /// order are zero). Errors as Point, and order outside [0, 8].
  Result<std::vector<Vec3>> Derivatives(double u, double v, int order,
                                        DomainPolicy policy = DomainPolicy::kError) const;
  /// S, S_u, S_v, through the same span table as Point (else Derivatives). Errors as Point.
  Result<SurfacePoint> PointD1(double u, double v,
                               DomainPolicy policy = DomainPolicy::kError) const;
  /// Unit normal S_u x S_v / |S_u x S_v|. Errors as Point; kGeometry where S_u x S_v = 0.
  Result<Vec3> Normal(double u, double v, DomainPolicy policy = DomainPolicy::kError) const;

  /// Grid evaluation: out[a * vs.size() + b] = S(us[a], vs[b]). Spans and v-basis functions are
  /// computed once per parameter; each u row contracts the control net to an isocurve once.
  /// Errors: out.size() != us.size() * vs.size(), and the first bad parameter (as Point).
  Status EvaluateGrid(std::span<const double> us, std::span<const double> vs, std::span<Vec3> out,
                      DomainPolicy policy = DomainPolicy::kError) const;
  /// Grid of points and first partials (same layout). Errors as EvaluateGrid.
  Status EvaluateGridD1(std::span<const double> us, std::span<const double> vs,
                        std::span<SurfacePoint> out,
                        DomainPolicy policy = DomainPolicy::kError) const;

  /// The isoparametric curve at fixed u (a B-spline in v). Errors as Point for u.
  Result<curves::BSplineCurve> IsoCurveU(double u) const;

 private:
  BSplineSurface() = default;
  Result<double> Check(double t, const Interval& d, const char* name, DomainPolicy policy) const;
  void DersAt(double u, double v, int order, std::span<Vec3> out) const;
  const detail::SpanTable* Table() const;
  bool InDomain(double u, double v) const;
  Result<Vec3> PointSlow(double u, double v, DomainPolicy policy) const;

  int degreeU_ = 0, degreeV_ = 0, numU_ = 0, numV_ = 0;
  std::vector<double> knotsU_, knotsV_;
  std::vector<Vec3> points_;
  std::vector<double> weights_;
  std::vector<Vec4> homog_;
  std::shared_ptr<detail::SpanCache> cache_;
};

}  // namespace coons::surfaces
