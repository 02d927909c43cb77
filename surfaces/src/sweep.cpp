#include "coons/surfaces/sweep.h"

#include <cmath>
#include <functional>
#include <string>

#include "coons/curves/curve_analysis.h"
#include "coons/kernel/format.h"
#include "coons/surfaces/compatible_curves.h"
#include "coons/surfaces/loft.h"

namespace coons::surfaces {

namespace {

using kernel::FormatNumber;
Error Invalid(std::string m) { return Error(ErrorCode::kInvalidArgument, std::move(m)); }

constexpr int kMaxSections = kMaxLoftSections;
constexpr int kErrorSamplesU = 16;

// A rigid motion x -> o + R x (R's columns the images of the local axes).
struct Motion {
  Vec3 o{0.0}, ex{1, 0, 0}, ey{0, 1, 0}, ez{0, 0, 1};
  Vec3 Apply(const Vec3& p) const { return o + p.x * ex + p.y * ey + p.z * ez; }
};

Result<curves::BSplineCurve> Moved(const curves::BSplineCurve& c, const Motion& m) {
  std::vector<Vec4> h = c.HomogeneousControlPoints();
  for (auto& p : h) p = Vec4(m.Apply(Vec3(p) / p.w) * p.w, p.w);
  return curves::BSplineCurve::FromHomogeneous(c.Degree(), c.Knots(), h, c.IsRational());
}

// Lofts the profile under motions[0, 2, 4, ...] at params[0, 2, ...] and measures the error at
// the odd (midpoint) motions.
Result<ApproximateSurface> LoftMotions(const curves::BSplineCurve& profile,
                                       const std::vector<Motion>& motions,
                                       const std::vector<double>& params) {
  COONS_ASSIGN_OR_RETURN(curves::BSplineCurve unit, Reparametrized(profile, 0.0, 1.0));
  std::vector<curves::BSplineCurve> sections;
  LoftOptions o;
  for (size_t k = 0; k < motions.size(); k += 2) {
    COONS_ASSIGN_OR_RETURN(curves::BSplineCurve s, Moved(unit, motions[k]));
    sections.push_back(std::move(s));
    o.parameters.push_back(params[k]);
  }
  COONS_ASSIGN_OR_RETURN(BSplineSurface surface, Loft(sections, o));
  double err = 0.0;
  for (size_t k = 1; k < motions.size(); k += 2) {
    for (int i = 0; i <= kErrorSamplesU; ++i) {
      const double u = static_cast<double>(i) / kErrorSamplesU;
      const Vec3 exact = motions[k].Apply(unit.PointAt(u));
      COONS_ASSIGN_OR_RETURN(Vec3 p, surface.Point(u, params[k], DomainPolicy::kClamp));
      err = std::max(err, glm::length(p - exact));
    }
  }
  return ApproximateSurface{std::move(surface), err};
}

Status CheckSections(int sections) {
  if (sections < 2 || sections > kMaxSections)
    return Invalid("sweep sections (" + std::to_string(sections) + ") outside [2, " +
                   std::to_string(kMaxSections) + "]");
  return {};
}

}  // namespace

Result<ApproximateSurface> Sweep(const curves::BSplineCurve& profile,
                                 const curves::BSplineCurve& path, const SweepOptions& options) {
  COONS_RETURN_IF_ERROR(CheckSections(options.sections));
  // Frames at the sections and at the midpoints between them (2 sections - 1 samples), from one
  // run of the double reflection, so that the error check uses the same frame field.
  const curves::Interval d = path.Domain();
  const int n = 2 * options.sections - 1;
  std::vector<double> ts(n);
  for (int k = 0; k < n; ++k) ts[k] = d.t0 + d.Length() * k / (n - 1);
  ts[n - 1] = d.t1;
  COONS_ASSIGN_OR_RETURN(std::vector<curves::Frame> frames,
                         curves::RotationMinimizingFrames(path, ts, options.initialNormal));
  std::vector<Motion> motions(n);
  for (int k = 0; k < n; ++k)
    motions[k] = {frames[k].origin, frames[k].normal, frames[k].binormal, frames[k].tangent};
  return LoftMotions(profile, motions, ts);
}

Result<ApproximateSurface> TwistedExtrude(const curves::BSplineCurve& c, const Vec3& axisPoint,
                                          const Vec3& direction, double twist, int sections) {
  const double len = glm::length(direction);
  if (!std::isfinite(len) || !(len > 0))
    return Invalid("twisted extrusion direction " + kernel::FormatPoint(direction) +
                   " is not finite and non-zero");
  if (!std::isfinite(twist)) return Invalid("twist is " + FormatNumber(twist));
  COONS_RETURN_IF_ERROR(CheckSections(sections));
  const Vec3 a = direction / len;
  // Any orthonormal (e1, e2) perpendicular to the axis; x = axisPoint + (x.e1) e1 + ...
  const Vec3 helper = std::abs(a.x) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
  const Vec3 e1 = glm::normalize(glm::cross(a, helper)), e2 = glm::cross(a, e1);
  const int n = 2 * sections - 1;
  std::vector<Motion> motions(n);
  std::vector<double> vs(n);
  for (int k = 0; k < n; ++k) {
    const double v = static_cast<double>(k) / (n - 1), ang = v * twist;
    const double co = std::cos(ang), si = std::sin(ang);
    // Rotation about a: e1 -> co e1 + si e2, e2 -> -si e1 + co e2, a fixed; as a map of world
    // coordinates relative to axisPoint.
    auto rot = [&](const Vec3& x) {
      const double x1 = glm::dot(x, e1), x2 = glm::dot(x, e2), x3 = glm::dot(x, a);
      return (co * x1 - si * x2) * e1 + (si * x1 + co * x2) * e2 + x3 * a;
    };
    Motion m;
    m.ex = rot(Vec3(1, 0, 0));
    m.ey = rot(Vec3(0, 1, 0));
    m.ez = rot(Vec3(0, 0, 1));
    m.o = axisPoint - rot(axisPoint) + v * direction;
    motions[k] = m;
    vs[k] = v;
  }
  return LoftMotions(c, motions, vs);
}

}  // namespace coons::surfaces
