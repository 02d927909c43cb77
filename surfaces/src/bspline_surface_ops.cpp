#include "coons/surfaces/bspline_surface_ops.h"

#include <functional>
#include <string>

#include "coons/curves/bspline_ops.h"

namespace coons::surfaces {

namespace {

Error Prefixed(Direction d, const Error& e) {
  return Error(e.code(), std::string(d == Direction::kU ? "u: " : "v: ") + e.message());
}

// Applies a curve operation to every column of control points along u (index j fixed), and
// rebuilds the surface from the resulting columns, which share their knots and degree.
Result<BSplineSurface> MapColumnsU(
    const BSplineSurface& s,
    const std::function<Result<curves::BSplineCurve>(const curves::BSplineCurve&)>& op) {
  const std::vector<Vec4> h = HomogeneousControlPoints(s);
  const int nu = s.NumU(), nv = s.NumV();
  std::vector<Vec4> column(nu), out;
  int newNu = 0, newP = 0;
  std::vector<double> newKnots;
  for (int j = 0; j < nv; ++j) {
    for (int i = 0; i < nu; ++i) column[i] = h[i * nv + j];
    // rational = true keeps w in every column even where a column's weights are all 1.
    COONS_ASSIGN_OR_RETURN(curves::BSplineCurve c, curves::BSplineCurve::FromHomogeneous(
                                                       s.DegreeU(), s.KnotsU(), column, true));
    COONS_ASSIGN_OR_RETURN(curves::BSplineCurve r, op(c));
    if (j == 0) {
      newNu = r.NumControlPoints();
      newP = r.Degree();
      newKnots = r.Knots();
      out.resize(static_cast<size_t>(newNu) * nv);
    }
    const std::vector<Vec4> rh = r.HomogeneousControlPoints();
    for (int i = 0; i < newNu; ++i) out[i * nv + j] = rh[i];
  }
  return FromHomogeneous(newP, s.DegreeV(), std::move(newKnots), s.KnotsV(), newNu, nv, out,
                         s.IsRational());
}

Result<BSplineSurface> MapDirection(
    const BSplineSurface& s, Direction d,
    const std::function<Result<curves::BSplineCurve>(const curves::BSplineCurve&)>& op) {
  if (d == Direction::kU) {
    auto r = MapColumnsU(s, op);
    if (!r.ok()) return Prefixed(d, r.error());
    return r;
  }
  auto r = MapColumnsU(Transposed(s), op);
  if (!r.ok()) return Prefixed(d, r.error());
  return Transposed(r.value());
}

}  // namespace

std::vector<Vec4> HomogeneousControlPoints(const BSplineSurface& s) {
  const auto& p = s.ControlPoints();
  const auto& w = s.Weights();
  std::vector<Vec4> h(p.size());
  for (size_t i = 0; i < p.size(); ++i) {
    const double wi = w.empty() ? 1.0 : w[i];
    h[i] = Vec4(p[i] * wi, wi);
  }
  return h;
}

Result<BSplineSurface> FromHomogeneous(int degreeU, int degreeV, std::vector<double> knotsU,
                                       std::vector<double> knotsV, int numU, int numV,
                                       const std::vector<Vec4>& homogeneous, bool rational) {
  std::vector<Vec3> pts(homogeneous.size());
  std::vector<double> w;
  if (rational) w.resize(homogeneous.size());
  for (size_t i = 0; i < homogeneous.size(); ++i) {
    const Vec4& h = homogeneous[i];
    pts[i] = Vec3(h) / h.w;
    if (rational) w[i] = h.w;
  }
  return BSplineSurface::Create(degreeU, degreeV, std::move(knotsU), std::move(knotsV), numU, numV,
                                std::move(pts), std::move(w));
}

BSplineSurface Transposed(const BSplineSurface& s) {
  const int nu = s.NumU(), nv = s.NumV();
  std::vector<Vec3> pts(s.ControlPoints().size());
  std::vector<double> w(s.Weights().size());
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      pts[j * nu + i] = s.ControlPoints()[i * nv + j];
      if (!w.empty()) w[j * nu + i] = s.Weights()[i * nv + j];
    }
  return BSplineSurface::Create(s.DegreeV(), s.DegreeU(), s.KnotsV(), s.KnotsU(), nv, nu,
                                std::move(pts), std::move(w))
      .value();
}

Result<BSplineSurface> InsertKnot(const BSplineSurface& s, Direction d, double t, int times) {
  return MapDirection(
      s, d, [&](const curves::BSplineCurve& c) { return curves::InsertKnot(c, t, times); });
}

Result<BSplineSurface> RefineKnots(const BSplineSurface& s, Direction d,
                                   const std::vector<double>& knots) {
  return MapDirection(s, d,
                      [&](const curves::BSplineCurve& c) { return curves::RefineKnots(c, knots); });
}

Result<BSplineSurface> ElevateDegree(const BSplineSurface& s, Direction d, int times) {
  return MapDirection(
      s, d, [&](const curves::BSplineCurve& c) { return curves::ElevateDegree(c, times); });
}

Result<std::pair<BSplineSurface, BSplineSurface>> Split(const BSplineSurface& s, Direction d,
                                                        double t) {
  // Two passes of the curve split (one per half) keep MapDirection single-output.
  auto first =
      MapDirection(s, d, [&](const curves::BSplineCurve& c) -> Result<curves::BSplineCurve> {
        COONS_ASSIGN_OR_RETURN(auto parts, curves::Split(c, t));
        return parts.first;
      });
  if (!first.ok()) return first.error();
  auto second =
      MapDirection(s, d, [&](const curves::BSplineCurve& c) -> Result<curves::BSplineCurve> {
        COONS_ASSIGN_OR_RETURN(auto parts, curves::Split(c, t));
        return parts.second;
      });
  if (!second.ok()) return second.error();
  return std::make_pair(std::move(first).value(), std::move(second).value());
}

}  // namespace coons::surfaces
