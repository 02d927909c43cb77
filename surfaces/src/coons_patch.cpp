#include "coons/surfaces/coons_patch.h"

#include <string>

#include "coons/kernel/format.h"
#include "coons/surfaces/bspline_surface_ops.h"
#include "coons/surfaces/compatible_curves.h"
#include "coons/surfaces/loft.h"

namespace coons::surfaces {

namespace {

using kernel::FormatNumber;
using kernel::FormatPoint;

Status CheckCorner(const char* corner, const char* a, const Vec3& pa, const char* b, const Vec3& pb,
                   double tol) {
  const double gap = glm::length(pa - pb);
  if (gap <= tol) return {};
  return Error(ErrorCode::kInvalidArgument, std::string("Coons patch corner ") + corner + ": " + a +
                                                " = " + FormatPoint(pa) + " but " + b + " = " +
                                                FormatPoint(pb) + ", gap " + FormatNumber(gap));
}

}  // namespace

Result<BSplineSurface> CoonsPatch(const curves::BSplineCurve& c0, const curves::BSplineCurve& c1,
                                  const curves::BSplineCurve& d0, const curves::BSplineCurve& d1,
                                  const CoonsPatchOptions& options) {
  const curves::BSplineCurve* all[4] = {&c0, &c1, &d0, &d1};
  const char* names[4] = {"c0", "c1", "d0", "d1"};
  for (int i = 0; i < 4; ++i)
    if (all[i]->IsRational())
      return Error(ErrorCode::kUnsupported,
                   std::string("Coons patch boundary ") + names[i] +
                       " is rational (the exact construction needs polynomial curves)");
  auto start = [](const curves::BSplineCurve& c) { return c.PointAt(c.Domain().t0); };
  auto end = [](const curves::BSplineCurve& c) { return c.PointAt(c.Domain().t1); };
  const double tol = options.cornerTolerance;
  COONS_RETURN_IF_ERROR(CheckCorner("(0, 0)", "c0(0)", start(c0), "d0(0)", start(d0), tol));
  COONS_RETURN_IF_ERROR(CheckCorner("(1, 0)", "c0(1)", end(c0), "d1(0)", start(d1), tol));
  COONS_RETURN_IF_ERROR(CheckCorner("(0, 1)", "c1(0)", start(c1), "d0(1)", end(d0), tol));
  COONS_RETURN_IF_ERROR(CheckCorner("(1, 1)", "c1(1)", end(c1), "d1(1)", end(d1), tol));
  // Ruled in v between c0 and c1 (u along them); ruled in u between d0 and d1 (transposed).
  COONS_ASSIGN_OR_RETURN(BSplineSurface rv, RuledSurface(c0, c1));
  COONS_ASSIGN_OR_RETURN(BSplineSurface ruv, RuledSurface(d0, d1));
  const BSplineSurface ru = Transposed(ruv);
  const std::vector<Vec3> corners = {start(c0), start(c1), end(c0), end(c1)};
  COONS_ASSIGN_OR_RETURN(BSplineSurface bl,
                         BSplineSurface::Create(1, 1, {0, 0, 1, 1}, {0, 0, 1, 1}, 2, 2, corners));
  const BSplineSurface three[3] = {rv, ru, bl};
  COONS_ASSIGN_OR_RETURN(std::vector<BSplineSurface> c, MakeCompatible(three));
  std::vector<Vec3> pts(c[0].ControlPoints().size());
  for (size_t i = 0; i < pts.size(); ++i)
    pts[i] = c[0].ControlPoints()[i] + c[1].ControlPoints()[i] - c[2].ControlPoints()[i];
  return BSplineSurface::Create(c[0].DegreeU(), c[0].DegreeV(), c[0].KnotsU(), c[0].KnotsV(),
                                c[0].NumU(), c[0].NumV(), std::move(pts));
}

}  // namespace coons::surfaces
