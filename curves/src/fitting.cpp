#include "coons/curves/fitting.h"

#include <cmath>

#include "format.h"
#include "linalg.h"

namespace coons::curves {

using detail::Invalid;

namespace {
Result<std::vector<double>> NormalizedParams(std::span<const Vec3> points, Parametrization p) {
  COONS_ASSIGN_OR_RETURN(std::vector<double> t, ParametersFor(points, Alpha(p)));
  const double total = t.back();
  for (double& v : t) v /= total;
  t.back() = 1.0;
  return t;
}
}  // namespace

Result<BSplineCurve> InterpolatePoints(std::span<const Vec3> points, int degree,
                                       Parametrization p) {
  if (degree < 1 || degree > kMaxDegree)
    return Invalid("degree (" + std::to_string(degree) + ") outside [1, " +
                   std::to_string(kMaxDegree) + "]");
  const int n = static_cast<int>(points.size());
  if (n < degree + 1) {
    return Invalid("interpolation of degree " + std::to_string(degree) + " needs at least " +
                   std::to_string(degree + 1) + " points (" + std::to_string(n) + ")");
  }
  COONS_ASSIGN_OR_RETURN(std::vector<double> t, NormalizedParams(points, p));
  std::vector<double> U(n + degree + 1, 0.0);
  for (int i = n; i < n + degree + 1; ++i) U[i] = 1.0;
  for (int j = 1; j < n - degree; ++j) {
    double s = 0;
    for (int i = j; i < j + degree; ++i) s += t[i];
    U[j + degree] = s / degree;
  }
  std::vector<double> A(static_cast<size_t>(n) * n, 0.0);
  for (int r = 0; r < n; ++r) {
    const int span = FindSpan(degree, U, n, t[r]);
    double N[kMaxDegree + 1];
    BasisFuns(span, t[r], degree, U, N);
    for (int j = 0; j <= degree; ++j) A[r * n + span - degree + j] = N[j];
  }
  std::vector<Vec3> x(points.begin(), points.end());
  if (!detail::SolveDense(std::move(A), x, n))
    return Error(ErrorCode::kGeometry, "interpolation system is singular");
  return BSplineCurve::Create(degree, std::move(U), std::move(x));
}

Result<BSplineCurve> ApproximatePoints(std::span<const Vec3> points, int degree,
                                       int numControlPoints, Parametrization p) {
  if (degree < 1 || degree > kMaxDegree)
    return Invalid("degree (" + std::to_string(degree) + ") outside [1, " +
                   std::to_string(kMaxDegree) + "]");
  const int m = static_cast<int>(points.size()) - 1;
  const int nc = numControlPoints;
  if (nc <= degree) {
    return Invalid("degree (" + std::to_string(degree) + ") >= number of control points (" +
                   std::to_string(nc) + ")");
  }
  if (nc > m + 1) {
    return Invalid("number of control points (" + std::to_string(nc) + ") > number of points (" +
                   std::to_string(m + 1) + ")");
  }
  COONS_ASSIGN_OR_RETURN(std::vector<double> t, NormalizedParams(points, p));
  const int n = nc - 1;
  std::vector<double> U(nc + degree + 1, 0.0);
  for (int i = nc; i < nc + degree + 1; ++i) U[i] = 1.0;
  const double d = static_cast<double>(m + 1) / (n - degree + 1);
  for (int j = 1; j <= n - degree; ++j) {
    const int i = static_cast<int>(j * d);
    const double alpha = j * d - i;
    U[degree + j] = (1 - alpha) * t[i - 1] + alpha * t[i];
  }
  if (n == 1 || nc == m + 1) {
    if (nc == m + 1) return InterpolatePoints(points, degree, p);
  }
  // Unknowns P_1..P_{n-1}; P_0 and P_n are the end points.
  const int k = n - 1;
  std::vector<double> NtN(static_cast<size_t>(std::max(k, 1)) * std::max(k, 1), 0.0);
  std::vector<Vec3> R(std::max(k, 1), Vec3(0.0));
  for (int r = 1; r < m; ++r) {
    const int span = FindSpan(degree, U, nc, t[r]);
    double N[kMaxDegree + 1];
    BasisFuns(span, t[r], degree, U, N);
    double row[kMaxDegree + 1];
    Vec3 rk = points[r];
    for (int j = 0; j <= degree; ++j) {
      const int idx = span - degree + j;
      if (idx == 0) rk -= N[j] * points[0];
      if (idx == n) rk -= N[j] * points[m];
      row[j] = N[j];
    }
    for (int a = 0; a <= degree; ++a) {
      const int ia = span - degree + a;
      if (ia < 1 || ia > n - 1) continue;
      R[ia - 1] += row[a] * rk;
      for (int b = 0; b <= degree; ++b) {
        const int ib = span - degree + b;
        if (ib < 1 || ib > n - 1) continue;
        NtN[(ia - 1) * k + ib - 1] += row[a] * row[b];
      }
    }
  }
  std::vector<Vec3> ctrl(nc);
  ctrl[0] = points[0];
  ctrl[n] = points[m];
  if (k > 0) {
    if (!detail::SolveDense(std::move(NtN), R, k))
      return Error(ErrorCode::kGeometry,
                   "least-squares system is singular (too few points per span)");
    for (int i = 0; i < k; ++i) ctrl[i + 1] = R[i];
  }
  return BSplineCurve::Create(degree, std::move(U), std::move(ctrl));
}

}  // namespace coons::curves
