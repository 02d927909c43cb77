#include "coons/curves/piecewise_curve.h"

#include <algorithm>
#include <cmath>

#include "format.h"

namespace coons::curves {

using detail::FormatNumber;
using detail::Invalid;

Result<PiecewiseCurve> PiecewiseCurve::Create(std::vector<BSplineCurve> segments) {
  if (segments.empty()) return Invalid("piecewise curve needs at least 1 segment (0)");
  PiecewiseCurve c;
  double end = segments[0].Domain().t0;
  for (auto& s : segments) {
    c.segments_.push_back(s.Shifted(end - s.Domain().t0));
    end = c.segments_.back().Domain().t1;
  }
  return c;
}

Result<PiecewiseCurve> PiecewiseCurve::FromBezier(const std::vector<BezierCurve>& pieces) {
  std::vector<BSplineCurve> segs;
  for (size_t i = 0; i < pieces.size(); ++i) {
    COONS_ASSIGN_OR_RETURN(BSplineCurve b, pieces[i].ToBSpline(double(i), double(i + 1)));
    segs.push_back(std::move(b));
  }
  return Create(std::move(segs));
}

int PiecewiseCurve::SegmentAt(double t) const {
  // Binary search on the segment ends: the first segment whose end is > t.
  int lo = 0, hi = NumSegments() - 1;
  while (lo < hi) {
    const int mid = (lo + hi) / 2;
    if (t >= segments_[mid].Domain().t1)
      lo = mid + 1;
    else
      hi = mid;
  }
  return lo;
}

Result<Vec3> PiecewiseCurve::Point(double t, DomainPolicy policy) const {
  COONS_ASSIGN_OR_RETURN(auto d, Derivatives(t, 0, policy));
  return d[0];
}

Result<std::vector<Vec3>> PiecewiseCurve::Derivatives(double t, int order,
                                                      DomainPolicy policy) const {
  if (!std::isfinite(t)) return Invalid("parameter is " + FormatNumber(t));
  const Interval d = Domain();
  if (!d.Contains(t)) {
    if (policy == DomainPolicy::kError)
      return Invalid("parameter " + FormatNumber(t) + " outside the domain [" + FormatNumber(d.t0) +
                     ", " + FormatNumber(d.t1) + "]");
    t = std::clamp(t, d.t0, d.t1);
  }
  return segments_[SegmentAt(t)].Derivatives(t, order, DomainPolicy::kClamp);
}

namespace {
Status CheckCubic(const BezierCurve& prev) {
  if (prev.Degree() != 3 || prev.IsRational()) {
    return Invalid("previous segment must be a polynomial cubic (degree " +
                   std::to_string(prev.Degree()) + (prev.IsRational() ? ", rational)" : ")"));
  }
  return {};
}
}  // namespace

Result<BezierCurve> ContinueC1(const BezierCurve& prev, const Vec3& q2, const Vec3& q3) {
  COONS_RETURN_IF_ERROR(CheckCubic(prev));
  const auto& P = prev.ControlPoints();
  return BezierCurve::Create({P[3], 2.0 * P[3] - P[2], q2, q3});
}

Result<BezierCurve> ContinueC2(const BezierCurve& prev, const Vec3& q3) {
  COONS_RETURN_IF_ERROR(CheckCubic(prev));
  const auto& P = prev.ControlPoints();
  return BezierCurve::Create({P[3], 2.0 * P[3] - P[2], P[1] - 4.0 * P[2] + 4.0 * P[3], q3});
}

}  // namespace coons::curves
