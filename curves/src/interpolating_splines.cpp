#include "coons/curves/interpolating_splines.h"

#include <cmath>

#include "format.h"
#include "linalg.h"

namespace coons::curves {

using detail::Finite;
using detail::FormatNumber;
using detail::FormatPoint;
using detail::Invalid;

double Alpha(Parametrization p) {
  switch (p) {
    case Parametrization::kUniform:
      return 0.0;
    case Parametrization::kCentripetal:
      return 0.5;
    case Parametrization::kChordLength:
      return 1.0;
  }
  return 0.0;
}

Result<std::vector<double>> ParametersFor(std::span<const Vec3> points, double alpha, bool closed) {
  if (points.size() < 2)
    return Invalid("need at least 2 points (" + std::to_string(points.size()) + ")");
  if (!std::isfinite(alpha) || alpha < 0.0 || alpha > 1.0)
    return Invalid("alpha (" + FormatNumber(alpha) + ") outside [0, 1]");
  for (size_t i = 0; i < points.size(); ++i)
    if (!Finite(points[i]))
      return Invalid("point[" + std::to_string(i) + "] is " + FormatPoint(points[i]));
  const size_t n = points.size();
  std::vector<double> t(1, 0.0);
  const size_t chords = closed ? n : n - 1;
  for (size_t i = 0; i < chords; ++i) {
    const size_t j = (i + 1) % n;
    const double d = glm::length(points[j] - points[i]);
    if (alpha > 0.0 && d == 0.0) {
      return Invalid("points " + std::to_string(i) + " and " + std::to_string(j) + " coincide " +
                     FormatPoint(points[i]));
    }
    t.push_back(t.back() + (alpha == 0.0 ? 1.0 : std::pow(d, alpha)));
  }
  return t;
}

Result<BSplineCurve> HermiteSpline(std::span<const double> params, std::span<const Vec3> points,
                                   std::span<const Vec3> startTangents,
                                   std::span<const Vec3> endTangents) {
  const size_t n = points.size();
  if (n < 2) return Invalid("Hermite spline needs at least 2 points (" + std::to_string(n) + ")");
  if (params.size() != n)
    return Invalid("parameter count (" + std::to_string(params.size()) + ") != point count (" +
                   std::to_string(n) + ")");
  if (startTangents.size() != n - 1 || endTangents.size() != n - 1) {
    return Invalid("tangent counts (" + std::to_string(startTangents.size()) + ", " +
                   std::to_string(endTangents.size()) + ") != segment count (" +
                   std::to_string(n - 1) + ")");
  }
  for (size_t i = 0; i < n; ++i) {
    if (!std::isfinite(params[i]))
      return Invalid("param[" + std::to_string(i) + "] is " + FormatNumber(params[i]));
    if (i > 0 && !(params[i] > params[i - 1])) {
      return Invalid("parameters not strictly increasing: param[" + std::to_string(i) + "] (" +
                     FormatNumber(params[i]) + ") <= param[" + std::to_string(i - 1) + "] (" +
                     FormatNumber(params[i - 1]) + ")");
    }
  }
  for (size_t i = 0; i + 1 < n; ++i) {
    if (!Finite(startTangents[i]) || !Finite(endTangents[i]))
      return Invalid("tangent of segment " + std::to_string(i) + " is not finite");
  }
  std::vector<double> knots;
  std::vector<Vec3> cps;
  knots.insert(knots.end(), 4, params[0]);
  for (size_t k = 0; k + 1 < n; ++k) {
    const double h = params[k + 1] - params[k];
    if (k == 0) cps.push_back(points[0]);
    cps.push_back(points[k] + startTangents[k] * (h / 3.0));
    cps.push_back(points[k + 1] - endTangents[k] * (h / 3.0));
    cps.push_back(points[k + 1]);
    knots.insert(knots.end(), k + 2 < n ? 3 : 4, params[k + 1]);
  }
  return BSplineCurve::Create(3, std::move(knots), std::move(cps));
}

namespace {
Status CheckPoints(std::span<const Vec3> points, size_t minCount, const char* what) {
  if (points.size() < minCount) {
    return Invalid(std::string(what) + " needs at least " + std::to_string(minCount) + " points (" +
                   std::to_string(points.size()) + ")");
  }
  for (size_t i = 0; i < points.size(); ++i)
    if (!Finite(points[i]))
      return Invalid("point[" + std::to_string(i) + "] is " + FormatPoint(points[i]));
  return {};
}
}  // namespace

Result<BSplineCurve> CardinalSpline(std::span<const Vec3> points, double tension) {
  COONS_RETURN_IF_ERROR(CheckPoints(points, 4, "cardinal spline"));
  if (!std::isfinite(tension)) return Invalid("tension is " + FormatNumber(tension));
  const size_t n = points.size();
  std::vector<double> params;
  std::vector<Vec3> tangents;
  for (size_t k = 1; k + 1 < n; ++k) {
    params.push_back(static_cast<double>(k - 1));
    tangents.push_back((1.0 - tension) / 2.0 * (points[k + 1] - points[k - 1]));
  }
  std::span<const Vec3> mid(points.data() + 1, n - 2);
  return HermiteSpline(params, mid, std::span<const Vec3>(tangents).first(n - 3),
                       std::span<const Vec3>(tangents).subspan(1));
}

Result<BSplineCurve> CatmullRomSpline(std::span<const Vec3> points, double alpha) {
  COONS_RETURN_IF_ERROR(CheckPoints(points, 4, "Catmull-Rom spline"));
  COONS_ASSIGN_OR_RETURN(std::vector<double> t, ParametersFor(points, alpha));
  const size_t n = points.size();
  // Barry-Goldman's pyramid differentiated at t_k: the derivative at each interior point.
  std::vector<double> params;
  std::vector<Vec3> tangents;
  for (size_t k = 1; k + 1 < n; ++k) {
    const Vec3 m = (points[k] - points[k - 1]) / (t[k] - t[k - 1]) -
                   (points[k + 1] - points[k - 1]) / (t[k + 1] - t[k - 1]) +
                   (points[k + 1] - points[k]) / (t[k + 1] - t[k]);
    params.push_back(t[k] - t[1]);
    tangents.push_back(m);
  }
  std::span<const Vec3> mid(points.data() + 1, n - 2);
  return HermiteSpline(params, mid, std::span<const Vec3>(tangents).first(n - 3),
                       std::span<const Vec3>(tangents).subspan(1));
}

Result<BSplineCurve> CatmullRomSpline(std::span<const Vec3> points, Parametrization p) {
  return CatmullRomSpline(points, Alpha(p));
}

Result<BSplineCurve> KochanekBartelsSpline(std::span<const Vec3> points,
                                           std::span<const KochanekBartelsKey> keys) {
  COONS_RETURN_IF_ERROR(CheckPoints(points, 4, "Kochanek-Bartels spline"));
  const size_t n = points.size();
  if (keys.size() != 1 && keys.size() != n) {
    return Invalid("key count (" + std::to_string(keys.size()) +
                   ") is neither 1 nor the point count (" + std::to_string(n) + ")");
  }
  for (size_t i = 0; i < keys.size(); ++i) {
    if (!std::isfinite(keys[i].tension) || !std::isfinite(keys[i].continuity) ||
        !std::isfinite(keys[i].bias))
      return Invalid("key[" + std::to_string(i) + "] has a non-finite value");
  }
  auto key = [&](size_t k) { return keys.size() == 1 ? keys[0] : keys[k]; };
  std::vector<double> params;
  std::vector<Vec3> outT, inT;
  for (size_t k = 1; k + 1 < n; ++k) {
    const auto [t, c, b] = key(k);
    const Vec3 dl = points[k] - points[k - 1], dr = points[k + 1] - points[k];
    params.push_back(static_cast<double>(k - 1));
    outT.push_back((1 - t) * (1 + b) * (1 - c) / 2 * dl + (1 - t) * (1 - b) * (1 + c) / 2 * dr);
    inT.push_back((1 - t) * (1 + b) * (1 + c) / 2 * dl + (1 - t) * (1 - b) * (1 - c) / 2 * dr);
  }
  std::span<const Vec3> mid(points.data() + 1, n - 2);
  return HermiteSpline(params, mid, std::span<const Vec3>(outT).first(n - 3),
                       std::span<const Vec3>(inT).subspan(1));
}

Result<BSplineCurve> CubicSpline(std::span<const Vec3> points, const CubicSplineOptions& o) {
  const bool periodic = o.end == CubicEnd::kPeriodic;
  COONS_RETURN_IF_ERROR(CheckPoints(points, periodic ? 3 : 2, "cubic spline"));
  if (o.end == CubicEnd::kClamped && (!Finite(o.startTangent) || !Finite(o.endTangent)))
    return Invalid("clamped end tangents " + FormatPoint(o.startTangent) + ", " +
                   FormatPoint(o.endTangent) + " are not finite");
  COONS_ASSIGN_OR_RETURN(std::vector<double> t,
                         ParametersFor(points, Alpha(o.parametrization), periodic));
  const int n = static_cast<int>(points.size());
  const int segs = periodic ? n : n - 1;
  auto P = [&](int i) { return points[((i % n) + n) % n]; };
  std::vector<double> h(segs);
  for (int i = 0; i < segs; ++i) h[i] = t[i + 1] - t[i];
  // Unknowns: moments M_i = C''(t_i); periodic has n of them (cyclic), otherwise n.
  const int m = n;
  std::vector<double> a(static_cast<size_t>(m) * m, 0.0);
  std::vector<Vec3> rhs(m, Vec3(0.0));
  for (int i = 0; i < m; ++i) {
    if (!periodic && (i == 0 || i == m - 1)) {
      if (o.end == CubicEnd::kNatural) {
        a[i * m + i] = 1.0;
      } else if (i == 0) {
        a[0] = 2 * h[0];
        a[1] = h[0];
        rhs[0] = 6.0 * ((P(1) - P(0)) / h[0] - o.startTangent);
      } else {
        const double hl = h[m - 2];
        a[i * m + i - 1] = hl;
        a[i * m + i] = 2 * hl;
        rhs[i] = 6.0 * (o.endTangent - (P(m - 1) - P(m - 2)) / hl);
      }
      continue;
    }
    const int il = (i - 1 + m) % m, ir = (i + 1) % m;
    const double hl = h[(i - 1 + segs) % segs], hr = h[i % segs];
    a[i * m + il] += hl;
    a[i * m + i] += 2 * (hl + hr);
    a[i * m + ir] += hr;
    rhs[i] = 6.0 * ((P(i + 1) - P(i)) / hr - (P(i) - P(i - 1)) / hl);
  }
  if (!detail::SolveDense(std::move(a), rhs, m))
    return Error(ErrorCode::kInternal, "cubic spline system is singular");
  std::vector<Vec3> pts, st, et;
  for (int i = 0; i <= segs; ++i) pts.push_back(P(i));
  for (int i = 0; i < segs; ++i) {
    const Vec3 Mi = rhs[i], Mj = rhs[(i + 1) % m];
    const Vec3 slope = (P(i + 1) - P(i)) / h[i];
    st.push_back(slope - h[i] * (2.0 * Mi + Mj) / 6.0);
    et.push_back(slope + h[i] * (Mi + 2.0 * Mj) / 6.0);
  }
  return HermiteSpline(t, pts, st, et);
}

}  // namespace coons::curves
