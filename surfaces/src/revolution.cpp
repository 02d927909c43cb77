#include "coons/surfaces/revolution.h"

#include <cmath>
#include <numbers>
#include <string>

#include "coons/curves/conics.h"
#include "coons/kernel/format.h"
#include "coons/surfaces/bspline_surface_ops.h"

namespace coons::surfaces {

namespace {

using kernel::FormatNumber;
Error Invalid(std::string m) { return Error(ErrorCode::kInvalidArgument, std::move(m)); }

}  // namespace

Result<BSplineSurface> Revolve(const curves::BSplineCurve& profile, const Vec3& axisPoint,
                               const Vec3& axisDirection, double startAngle, double endAngle) {
  const double len = glm::length(axisDirection);
  if (!std::isfinite(len) || !(len > 0) || !std::isfinite(axisPoint.x) ||
      !std::isfinite(axisPoint.y) || !std::isfinite(axisPoint.z))
    return Invalid("revolution axis " + kernel::FormatPoint(axisPoint) + " + t " +
                   kernel::FormatPoint(axisDirection) + " is not a finite line");
  if (!std::isfinite(startAngle) || !std::isfinite(endAngle) || !(startAngle < endAngle))
    return Invalid("revolution angles need start < end (" + FormatNumber(startAngle) + ", " +
                   FormatNumber(endAngle) + ")");
  if (endAngle - startAngle > 2 * std::numbers::pi * (1 + 1e-15))
    return Invalid("revolution angle range " + FormatNumber(endAngle - startAngle) +
                   " exceeds 2 pi");
  // The unit arc in the plane: control points (a_k, b_k) with weights w_k, so that the arc of
  // radius r in the frame (X, Y) has control points O + r (a_k X + b_k Y).
  COONS_ASSIGN_OR_RETURN(
      curves::BSplineCurve arc,
      curves::CircularArc(Vec3(0.0), Vec3(1, 0, 0), Vec3(0, 1, 0), 1.0, startAngle,
                          std::min(endAngle, startAngle + 2 * std::numbers::pi)));
  const Vec3 axis = axisDirection / len;
  const int nu = arc.NumControlPoints(), nv = profile.NumControlPoints();
  std::vector<Vec3> pts(static_cast<size_t>(nu) * nv);
  std::vector<double> w(pts.size());
  for (int j = 0; j < nv; ++j) {
    const Vec3& p = profile.ControlPoints()[j];
    const Vec3 o = axisPoint + glm::dot(p - axisPoint, axis) * axis;
    const Vec3 x = p - o;                // radius vector at angle 0
    const Vec3 y = glm::cross(axis, x);  // the same length, a quarter turn ahead
    for (int i = 0; i < nu; ++i) {
      const Vec3& a = arc.ControlPoints()[i];
      pts[i * nv + j] = o + a.x * x + a.y * y;
      w[i * nv + j] = arc.Weight(i) * profile.Weight(j);
    }
  }
  return BSplineSurface::Create(2, profile.Degree(), arc.Knots(), profile.Knots(), nu, nv,
                                std::move(pts), std::move(w));
}

}  // namespace coons::surfaces
