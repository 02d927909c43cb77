#include "coons/surfaces/loft.h"

#include <cmath>
#include <string>

#include "coons/kernel/format.h"
#include "coons/surfaces/bspline_surface_ops.h"
#include "coons/surfaces/compatible_curves.h"
#include "dense_lu.h"

namespace coons::surfaces {

namespace {

using kernel::FormatNumber;
Error Invalid(std::string m) { return Error(ErrorCode::kInvalidArgument, std::move(m)); }

// Averaged normalized chord lengths between consecutive sections (eq. 10.8).
Result<std::vector<double>> AutoParameters(const std::vector<curves::BSplineCurve>& c) {
  const int K = static_cast<int>(c.size()), n = c[0].NumControlPoints();
  std::vector<double> v(K, 0.0);
  int used = 0;
  for (int i = 0; i < n; ++i) {
    std::vector<double> d(K, 0.0);
    for (int k = 1; k < K; ++k)
      d[k] = d[k - 1] + glm::length(c[k].ControlPoints()[i] - c[k - 1].ControlPoints()[i]);
    if (!(d[K - 1] > 0)) continue;
    ++used;
    for (int k = 1; k < K; ++k) v[k] += d[k] / d[K - 1];
  }
  if (used == 0) return Invalid("loft sections coincide: no chord between them");
  for (int k = 1; k < K; ++k) v[k] /= used;
  v[K - 1] = 1.0;
  for (int k = 1; k < K; ++k)
    if (!(v[k] > v[k - 1]))
      return Invalid("loft sections " + std::to_string(k - 1) + " and " + std::to_string(k) +
                     " coincide");
  return v;
}

}  // namespace

Result<BSplineSurface> Loft(std::span<const curves::BSplineCurve> sections,
                            const LoftOptions& options) {
  const int K = static_cast<int>(sections.size());
  if (K < 2) return Invalid("loft needs at least 2 sections (" + std::to_string(K) + ")");
  // The interpolation system is dense: K^2 doubles.
  if (K > kMaxLoftSections)
    return Error(ErrorCode::kLimitExceeded, "loft of " + std::to_string(K) +
                                                " sections exceeds the limit of " +
                                                std::to_string(kMaxLoftSections));
  if (options.degree < 1 || options.degree > curves::kMaxDegree)
    return Invalid("loft degree (" + std::to_string(options.degree) + ") outside [1, " +
                   std::to_string(curves::kMaxDegree) + "]");
  const int q = std::min(options.degree, K - 1);
  COONS_ASSIGN_OR_RETURN(std::vector<curves::BSplineCurve> c, MakeCompatible(sections));
  std::vector<double> v = options.parameters;
  if (v.empty()) {
    COONS_ASSIGN_OR_RETURN(v, AutoParameters(c));
  } else {
    if (static_cast<int>(v.size()) != K)
      return Invalid("loft parameter count (" + std::to_string(v.size()) + ") != section count (" +
                     std::to_string(K) + ")");
    for (int k = 0; k < K; ++k) {
      if (!std::isfinite(v[k]))
        return Invalid("loft parameter[" + std::to_string(k) + "] is " + FormatNumber(v[k]));
      if (k > 0 && !(v[k] > v[k - 1]))
        return Invalid("loft parameters not increasing: parameter[" + std::to_string(k) + "] (" +
                       FormatNumber(v[k]) + ") <= parameter[" + std::to_string(k - 1) + "] (" +
                       FormatNumber(v[k - 1]) + ")");
    }
  }
  // Knots by averaging (eq. 9.8), clamped on [v_0, v_last].
  std::vector<double> knots(K + q + 1);
  for (int i = 0; i <= q; ++i) knots[i] = v[0], knots[K + i] = v[K - 1];
  for (int j = 1; j < K - q; ++j) {
    double s = 0;
    for (int i = j; i < j + q; ++i) s += v[i];
    knots[j + q] = s / q;
  }
  std::vector<double> a(static_cast<size_t>(K) * K, 0.0);
  double N[curves::kMaxDegree + 1];
  for (int k = 0; k < K; ++k) {
    const int span = curves::FindSpan(q, knots, K, v[k]);
    curves::BasisFuns(span, v[k], q, knots, N);
    for (int r = 0; r <= q; ++r) a[k * K + span - q + r] = N[r];
  }
  detail::DenseLu lu;
  if (!lu.Factor(std::move(a), K))
    return Error(ErrorCode::kGeometry, "loft interpolation system is singular");
  const int n = c[0].NumControlPoints();
  const bool rational = c[0].IsRational();
  std::vector<std::vector<Vec4>> sec(K);
  for (int k = 0; k < K; ++k) sec[k] = c[k].HomogeneousControlPoints();
  std::vector<Vec4> net(static_cast<size_t>(n) * K), rhs(K);
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < K; ++k) rhs[k] = sec[k][i];
    const std::vector<Vec4> x = lu.Solve(rhs);
    for (int k = 0; k < K; ++k) net[i * K + k] = x[k];
  }
  return FromHomogeneous(c[0].Degree(), q, c[0].Knots(), std::move(knots), n, K, net, rational);
}

Result<BSplineSurface> RuledSurface(const curves::BSplineCurve& c0,
                                    const curves::BSplineCurve& c1) {
  const curves::BSplineCurve pair[2] = {c0, c1};
  LoftOptions o;
  o.degree = 1;
  o.parameters = {0.0, 1.0};
  return Loft(pair, o);
}

Result<BSplineSurface> Extrude(const curves::BSplineCurve& c, const Vec3& d) {
  if (!std::isfinite(d.x) || !std::isfinite(d.y) || !std::isfinite(d.z) || glm::length(d) == 0)
    return Invalid("extrusion vector " + kernel::FormatPoint(d) + " is not finite and non-zero");
  std::vector<Vec4> h = c.HomogeneousControlPoints();
  for (auto& p : h) p = Vec4(Vec3(p) + p.w * d, p.w);
  COONS_ASSIGN_OR_RETURN(curves::BSplineCurve moved, curves::BSplineCurve::FromHomogeneous(
                                                         c.Degree(), c.Knots(), h, c.IsRational()));
  return RuledSurface(c, moved);
}

}  // namespace coons::surfaces
