#include "coons/surfaces/compatible_curves.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "coons/curves/bspline_ops.h"
#include "coons/kernel/format.h"
#include "coons/surfaces/bspline_surface_ops.h"

namespace coons::surfaces {

namespace {

Error Invalid(std::string m) { return Error(ErrorCode::kInvalidArgument, std::move(m)); }

// Knot value -> the highest multiplicity it has among the knot vectors.
void MergeKnots(const std::vector<double>& knots, std::map<double, int>& merged) {
  std::map<double, int> own;
  for (double k : knots) ++own[k];
  for (const auto& [k, m] : own) merged[k] = std::max(merged[k], m);
}

// The knots that `knots` lacks to reach the merged multiplicities.
std::vector<double> Missing(const std::vector<double>& knots, const std::map<double, int>& merged) {
  std::vector<double> add;
  for (const auto& [k, m] : merged) {
    const int have = curves::KnotMultiplicity(knots, k);
    for (int i = have; i < m; ++i) add.push_back(k);
  }
  return add;
}

}  // namespace

Result<curves::BSplineCurve> Reparametrized(const curves::BSplineCurve& c, double t0, double t1) {
  if (!std::isfinite(t0) || !std::isfinite(t1) || !(t0 < t1))
    return Invalid("reparametrization needs t0 < t1 (" + kernel::FormatNumber(t0) + ", " +
                   kernel::FormatNumber(t1) + ")");
  const curves::Interval d = c.Domain();
  const std::vector<double>& old = c.Knots();
  std::vector<double> knots(old.size());
  const double scale = (t1 - t0) / d.Length();
  // The domain ends map exactly onto t0 and t1 (the affine map alone may round past them).
  for (size_t i = 0; i < old.size(); ++i)
    knots[i] = old[i] == d.t0                   ? t0
               : old[i] == d.t1                 ? t1
               : old[i] > d.t0 && old[i] < d.t1 ? std::clamp(t0 + (old[i] - d.t0) * scale, t0, t1)
                                                : t0 + (old[i] - d.t0) * scale;
  return curves::BSplineCurve::FromHomogeneous(c.Degree(), std::move(knots),
                                               c.HomogeneousControlPoints(), c.IsRational());
}

Result<std::vector<curves::BSplineCurve>> MakeCompatible(
    std::span<const curves::BSplineCurve> input) {
  if (input.empty()) return Invalid("making curves compatible needs at least 1 curve (0)");
  bool rational = false;
  int degree = 1;
  for (const auto& c : input) {
    rational = rational || c.IsRational();
    degree = std::max(degree, c.Degree());
  }
  std::vector<curves::BSplineCurve> out;
  std::map<double, int> merged;
  for (const auto& c : input) {
    COONS_ASSIGN_OR_RETURN(curves::BSplineCurve r, Reparametrized(curves::Clamped(c), 0.0, 1.0));
    if (r.Degree() < degree) {
      COONS_ASSIGN_OR_RETURN(r, curves::ElevateDegree(r, degree - r.Degree()));
    }
    if (rational && !r.IsRational()) {
      COONS_ASSIGN_OR_RETURN(r, curves::BSplineCurve::FromHomogeneous(
                                    r.Degree(), r.Knots(), r.HomogeneousControlPoints(), true));
    }
    MergeKnots(r.Knots(), merged);
    out.push_back(std::move(r));
  }
  for (auto& c : out) {
    const std::vector<double> add = Missing(c.Knots(), merged);
    if (!add.empty()) {
      COONS_ASSIGN_OR_RETURN(c, curves::RefineKnots(c, add));
    }
  }
  return out;
}

Result<std::vector<BSplineSurface>> MakeCompatible(std::span<const BSplineSurface> input) {
  if (input.empty()) return Invalid("making surfaces compatible needs at least 1 surface (0)");
  int p = 1, q = 1;
  for (const auto& s : input) p = std::max(p, s.DegreeU()), q = std::max(q, s.DegreeV());
  std::vector<BSplineSurface> out;
  std::map<double, int> mu, mv;
  for (const auto& s : input) {
    BSplineSurface r = s;
    if (r.DegreeU() < p) {
      COONS_ASSIGN_OR_RETURN(r, ElevateDegree(r, Direction::kU, p - r.DegreeU()));
    }
    if (r.DegreeV() < q) {
      COONS_ASSIGN_OR_RETURN(r, ElevateDegree(r, Direction::kV, q - r.DegreeV()));
    }
    MergeKnots(r.KnotsU(), mu);
    MergeKnots(r.KnotsV(), mv);
    out.push_back(std::move(r));
  }
  for (auto& s : out) {
    if (auto add = Missing(s.KnotsU(), mu); !add.empty()) {
      COONS_ASSIGN_OR_RETURN(s, RefineKnots(s, Direction::kU, add));
    }
    if (auto add = Missing(s.KnotsV(), mv); !add.empty()) {
      COONS_ASSIGN_OR_RETURN(s, RefineKnots(s, Direction::kV, add));
    }
  }
  return out;
}

}  // namespace coons::surfaces
