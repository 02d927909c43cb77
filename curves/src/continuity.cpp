#include "coons/curves/continuity.h"

#include <algorithm>
#include <cmath>

#include "format.h"

namespace coons::curves {

using detail::FormatNumber;
using detail::Invalid;

namespace {

Status CheckTolerances(const ContinuityTolerances& t) {
  const double v[4] = {t.pointRelative, t.derivativeRelative, t.angle, t.curvatureRelative};
  const char* names[4] = {"pointRelative", "derivativeRelative", "angle", "curvatureRelative"};
  for (int i = 0; i < 4; ++i)
    if (!std::isfinite(v[i]) || v[i] < 0)
      return Invalid(std::string("tolerance ") + names[i] + " (" + FormatNumber(v[i]) +
                     ") is not >= 0");
  return {};
}

double Angle(const Vec3& a, const Vec3& b) {
  // atan2 of |a x b| and a.b is accurate for tiny angles, unlike acos.
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

JointReport Measure(const Vec3 l[3], const Vec3 r[3], double size,
                    const ContinuityTolerances& tol) {
  JointReport j;
  j.size = size;
  j.gap = glm::length(l[0] - r[0]);
  j.c0 = j.gap <= tol.pointRelative * size;
  j.d1Left = l[1];
  j.d1Right = r[1];
  j.d2Left = l[2];
  j.d2Right = r[2];
  auto ratio = [](const Vec3& a, const Vec3& b, double& diff) {
    diff = glm::length(a - b);
    const double m = std::max(glm::length(a), glm::length(b));
    return m > 0 ? diff / m : 0.0;
  };
  j.d1Ratio = ratio(l[1], r[1], j.d1Difference);
  j.d2Ratio = ratio(l[2], r[2], j.d2Difference);
  j.c1 = j.c0 && j.d1Ratio <= tol.derivativeRelative;
  j.c2 = j.c1 && j.d2Ratio <= tol.derivativeRelative;
  const double n1l = glm::length(l[1]), n1r = glm::length(r[1]);
  j.tangentAngle = (n1l > 0 && n1r > 0) ? Angle(l[1], r[1]) : kernel::kPi;
  j.g1 = j.c0 && (j.c1 || j.tangentAngle <= tol.angle);
  const Vec3 bl = glm::cross(l[1], l[2]), br = glm::cross(r[1], r[2]);
  j.curvatureLeft = n1l > 0 ? glm::length(bl) / (n1l * n1l * n1l) : 0.0;
  j.curvatureRight = n1r > 0 ? glm::length(br) / (n1r * n1r * n1r) : 0.0;
  const double km = std::max(j.curvatureLeft, j.curvatureRight);
  // Curvatures below 1e-12/size are straight for all purposes.
  const double kFlat = 1e-12 / std::max(size, 1e-300);
  j.curvatureRelative = km > kFlat ? std::abs(j.curvatureLeft - j.curvatureRight) / km : 0.0;
  if (j.curvatureLeft > kFlat && j.curvatureRight > kFlat) {
    j.osculatingAngle = Angle(bl, br);
    j.osculatingPlaneMatches = j.osculatingAngle <= tol.angle;
  }
  j.g2 =
      j.g1 && (j.c2 || (j.curvatureRelative <= tol.curvatureRelative && j.osculatingPlaneMatches));
  return j;
}

double Size(const BSplineCurve& a, const BSplineCurve& b) {
  kernel::AABB box = a.ControlBox();
  box.Extend(b.ControlBox());
  return box.Diagonal();
}

}  // namespace

Result<JointReport> CheckJoint(const BSplineCurve& a, const BSplineCurve& b,
                               const ContinuityTolerances& tol) {
  COONS_RETURN_IF_ERROR(CheckTolerances(tol));
  Vec3 l[3], r[3];
  a.DerivativesAt(a.Domain().t1, 2, l, /*leftLimit=*/true);
  b.DerivativesAt(b.Domain().t0, 2, r);
  JointReport j = Measure(l, r, Size(a, b), tol);
  j.parameterLeft = a.Domain().t1;
  j.parameterRight = b.Domain().t0;
  return j;
}

Result<std::vector<JointReport>> CheckJoints(const PiecewiseCurve& curve, bool closed,
                                             const ContinuityTolerances& tol) {
  std::vector<JointReport> out;
  const auto& s = curve.Segments();
  for (size_t i = 0; i + 1 < s.size(); ++i) {
    COONS_ASSIGN_OR_RETURN(JointReport j, CheckJoint(s[i], s[i + 1], tol));
    out.push_back(j);
  }
  if (closed) {
    COONS_ASSIGN_OR_RETURN(JointReport j, CheckJoint(s.back(), s.front(), tol));
    out.push_back(j);
  }
  return out;
}

Result<std::vector<JointReport>> CheckKnots(const BSplineCurve& curve,
                                            const ContinuityTolerances& tol) {
  COONS_RETURN_IF_ERROR(CheckTolerances(tol));
  std::vector<JointReport> out;
  const double size = curve.ControlBox().Diagonal();
  for (double u : InteriorBreakpoints(curve.Degree(), curve.Knots(), curve.NumControlPoints())) {
    Vec3 l[3], r[3];
    curve.DerivativesAt(u, 2, l, true);
    curve.DerivativesAt(u, 2, r, false);
    JointReport j = Measure(l, r, size, tol);
    j.parameterLeft = j.parameterRight = u;
    out.push_back(j);
  }
  return out;
}

}  // namespace coons::curves
