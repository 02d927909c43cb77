#pragma once
// PiecewiseCurve: consecutive curves (any B-spline/NURBS, hence any type that converts to one)
// joined end to start, and constructors that enforce C1/C2 when appending cubic Bezier pieces.

#include <vector>

#include "coons/curves/bezier_curve.h"
#include "coons/curves/bspline_curve.h"

namespace coons::curves {

/// An immutable sequence of curves. Segment i keeps its own parametrization shifted so that it
/// starts where segment i-1 ends (derivatives are unchanged by the shift). Joints are not
/// required to be continuous; CheckJoints (continuity.h) measures them.
class PiecewiseCurve {
 public:
  /// Errors: no segments ("piecewise curve needs at least 1 segment (0)").
  static Result<PiecewiseCurve> Create(std::vector<BSplineCurve> segments);
  /// Bezier pieces, piece i on [i, i+1]. Errors as Create.
  static Result<PiecewiseCurve> FromBezier(const std::vector<BezierCurve>& pieces);

  const std::vector<BSplineCurve>& Segments() const { return segments_; }
  int NumSegments() const { return static_cast<int>(segments_.size()); }
  Interval Domain() const { return {segments_.front().Domain().t0, segments_.back().Domain().t1}; }
  /// Index of the segment that owns t (a joint belongs to the segment on its right; the domain
  /// end to the last). Precondition: t finite.
  int SegmentAt(double t) const;
  /// C(t). Errors: t not finite, or outside the domain with kError.
  Result<Vec3> Point(double t, DomainPolicy policy = DomainPolicy::kError) const;
  /// C..C^(order) at t (right limits at joints). Errors as Point, order outside [0, 16].
  Result<std::vector<Vec3>> Derivatives(double t, int order,
                                        DomainPolicy policy = DomainPolicy::kError) const;

 private:
  PiecewiseCurve() = default;
  std::vector<BSplineCurve> segments_;
};

/// The cubic Bezier Q that continues `prev` with C1 (equal first derivatives at the joint with
/// unit parameter intervals): Q0 = P3, Q1 = 2 P3 - P2, then the free Q2, Q3.
/// Errors: prev not a polynomial cubic, non-finite q2/q3.
Result<BezierCurve> ContinueC1(const BezierCurve& prev, const Vec3& q2, const Vec3& q3);

/// The cubic Bezier that continues `prev` with C2: Q0 = P3, Q1 = 2 P3 - P2,
/// Q2 = P1 - 4 P2 + 4 P3 (from C''(1) = 6 (P3 - 2 P2 + P1) = 6 (Q2 - 2 Q1 + Q0)), then Q3.
/// Errors: prev not a polynomial cubic, non-finite q3.
Result<BezierCurve> ContinueC2(const BezierCurve& prev, const Vec3& q3);

}  // namespace coons::curves
