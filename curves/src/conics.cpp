#include "coons/curves/conics.h"

#include <cmath>

#include "format.h"

namespace coons::curves {

using detail::Finite;
using detail::FormatNumber;
using detail::FormatPoint;
using detail::Invalid;

Result<BSplineCurve> CircularArc(const Vec3& center, const Vec3& xAxis, const Vec3& yAxis,
                                 double radius, double start, double end) {
  if (!std::isfinite(radius) || !(radius > 0))
    return Invalid("radius (" + FormatNumber(radius) + ") is not > 0");
  if (!Finite(center) || !Finite(xAxis) || !Finite(yAxis))
    return Invalid("arc frame is not finite");
  if (!std::isfinite(start) || !std::isfinite(end) || !(end > start))
    return Invalid("arc end angle (" + FormatNumber(end) + ") is not > start angle (" +
                   FormatNumber(start) + ")");
  const double sweep = end - start;
  if (sweep > 2 * kernel::kPi * (1 + 1e-15))
    return Invalid("arc sweep (" + FormatNumber(sweep) + ") exceeds 2 pi");
  if (glm::length(xAxis) == 0) return Invalid("arc x axis is zero");
  const Vec3 X = glm::normalize(xAxis);
  const Vec3 yPerp = yAxis - glm::dot(yAxis, X) * X;
  if (glm::length(yPerp) <= 1e-12 * glm::length(yAxis) || glm::length(yAxis) == 0)
    return Invalid("arc y axis " + FormatPoint(yAxis) + " is zero or parallel to the x axis " +
                   FormatPoint(xAxis));
  const Vec3 Y = glm::normalize(yPerp);
  const int narcs = std::max(1, static_cast<int>(std::ceil(sweep / (kernel::kPi / 2) - 1e-12)));
  const double dtheta = sweep / narcs;
  const double w1 = std::cos(dtheta / 2);
  auto at = [&](double a) { return center + radius * (std::cos(a) * X + std::sin(a) * Y); };
  auto tangent = [&](double a) { return -std::sin(a) * X + std::cos(a) * Y; };
  std::vector<Vec3> pts{at(start)};
  std::vector<double> w{1.0};
  double angle = start;
  for (int i = 0; i < narcs; ++i) {
    const double a2 = angle + dtheta;
    const Vec3 p0 = at(angle), p2 = at(a2);
    // The middle point is where the end tangents meet: at distance r / cos(dtheta/2) on the
    // bisector.
    const Vec3 p1 = p0 + tangent(angle) * (radius * std::tan(dtheta / 2));
    pts.push_back(p1);
    w.push_back(w1);
    pts.push_back(i + 1 == narcs ? at(end) : p2);
    w.push_back(1.0);
    angle = a2;
  }
  std::vector<double> knots{0, 0, 0};
  for (int i = 1; i < narcs; ++i) knots.insert(knots.end(), 2, static_cast<double>(i) / narcs);
  knots.insert(knots.end(), 3, 1.0);
  return BSplineCurve::Create(2, std::move(knots), std::move(pts), std::move(w));
}

Result<BSplineCurve> Circle(const Vec3& center, const Vec3& normal, double radius) {
  if (!Finite(normal) || glm::length(normal) == 0)
    return Invalid("circle normal " + FormatPoint(normal) + " is zero");
  const Vec3 n = glm::normalize(normal);
  const Vec3 helper = std::abs(n.x) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
  const Vec3 xx = glm::normalize(helper - glm::dot(helper, n) * n);
  return CircularArc(center, xx, glm::cross(n, xx), radius, 0.0, 2 * kernel::kPi);
}

Result<BSplineCurve> Ellipse(const Vec3& center, const Vec3& a, const Vec3& b) {
  const double la = glm::length(a), lb = glm::length(b);
  if (!(la > 0) || !(lb > 0) || !Finite(a) || !Finite(b))
    return Invalid("ellipse axis is zero or not finite");
  if (std::abs(glm::dot(a, b)) > 1e-12 * la * lb)
    return Invalid("ellipse axes " + FormatPoint(a) + " and " + FormatPoint(b) +
                   " are not orthogonal");
  COONS_ASSIGN_OR_RETURN(BSplineCurve unit, CircularArc(Vec3(0.0), Vec3(1, 0, 0), Vec3(0, 1, 0),
                                                        1.0, 0.0, 2 * kernel::kPi));
  // An affine image of a NURBS circle is the NURBS of the image: map the control points.
  std::vector<Vec3> pts;
  for (const auto& p : unit.ControlPoints()) pts.push_back(center + p.x * a + p.y * b);
  return BSplineCurve::Create(2, unit.Knots(), std::move(pts), unit.Weights());
}

Result<BezierCurve> ConicArc(const Vec3& p0, const Vec3& p1, const Vec3& p2, double w) {
  if (!std::isfinite(w) || !(w > 0))
    return Invalid("conic weight (" + FormatNumber(w) + ") is not > 0");
  return BezierCurve::Create({p0, p1, p2}, {1.0, w, 1.0});
}

}  // namespace coons::curves
