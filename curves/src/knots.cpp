#include "coons/curves/knots.h"

#include <algorithm>
#include <cmath>

#include "format.h"

namespace coons::curves {

using detail::FormatNumber;
using detail::Invalid;

Status ValidateKnots(int degree, std::span<const double> knots, int numControlPoints) {
  if (degree < 1 || degree > kMaxDegree) {
    return Invalid("degree (" + std::to_string(degree) + ") outside [1, " +
                   std::to_string(kMaxDegree) + "]");
  }
  if (numControlPoints <= degree) {
    return Invalid("degree (" + std::to_string(degree) + ") >= number of control points (" +
                   std::to_string(numControlPoints) + ")");
  }
  const size_t expected = static_cast<size_t>(numControlPoints + degree + 1);
  if (knots.size() != expected) {
    return Invalid("wrong knot count: " + std::to_string(knots.size()) + " knots, expected " +
                   std::to_string(expected) + " (control points " +
                   std::to_string(numControlPoints) + " + degree " + std::to_string(degree) +
                   " + 1)");
  }
  for (size_t i = 0; i < knots.size(); ++i) {
    if (!std::isfinite(knots[i]))
      return Invalid("knot[" + std::to_string(i) + "] is " + FormatNumber(knots[i]));
    if (i > 0 && knots[i] < knots[i - 1]) {
      return Invalid("knots not non-decreasing: knot[" + std::to_string(i) + "] (" +
                     FormatNumber(knots[i]) + ") < knot[" + std::to_string(i - 1) + "] (" +
                     FormatNumber(knots[i - 1]) + ")");
    }
  }
  const double a = knots[degree], b = knots[numControlPoints];
  if (!(a < b)) {
    return Invalid("empty domain: knot[" + std::to_string(degree) + "] (" + FormatNumber(a) +
                   ") >= knot[" + std::to_string(numControlPoints) + "] (" + FormatNumber(b) + ")");
  }
  for (size_t i = 0; i < knots.size();) {
    size_t j = i;
    while (j < knots.size() && knots[j] == knots[i]) ++j;
    const int mult = static_cast<int>(j - i);
    const bool atEnd = i == 0 || j == knots.size();
    const int limit = atEnd ? degree + 1 : degree;
    if (mult > limit) {
      return Invalid("knot " + FormatNumber(knots[i]) + " has multiplicity " +
                     std::to_string(mult) + " > " + std::to_string(limit) +
                     (atEnd ? " (end knot)" : " (interior knot)"));
    }
    i = j;
  }
  return {};
}

int FindSpan(int degree, std::span<const double> knots, int numControlPoints, double t) {
  const int n = numControlPoints - 1;
  if (t >= knots[n + 1]) {
    int k = n;
    while (k > degree && knots[k] == knots[k + 1]) --k;
    return k;
  }
  if (t <= knots[degree]) {
    int k = degree;
    while (k < n && knots[k] == knots[k + 1]) ++k;
    return k;
  }
  // upper_bound gives the first knot > t; the span starts just before it.
  const auto it = std::upper_bound(knots.begin() + degree, knots.begin() + n + 1, t);
  return static_cast<int>(it - knots.begin()) - 1;
}

int FindSpanLeft(int degree, std::span<const double> knots, int numControlPoints, double t) {
  const int n = numControlPoints - 1;
  if (t <= knots[degree]) return FindSpan(degree, knots, numControlPoints, t);
  if (t > knots[n + 1]) return FindSpan(degree, knots, numControlPoints, t);
  // lower_bound gives the first knot >= t; the span ends at it.
  const auto it = std::lower_bound(knots.begin() + degree + 1, knots.begin() + n + 2, t);
  return static_cast<int>(it - knots.begin()) - 1;
}

void BasisFuns(int span, double t, int degree, std::span<const double> knots,
               std::span<double> out) {
  double left[kMaxDegree + 1], right[kMaxDegree + 1];
  out[0] = 1.0;
  for (int j = 1; j <= degree; ++j) {
    left[j] = t - knots[span + 1 - j];
    right[j] = knots[span + j] - t;
    double saved = 0.0;
    for (int r = 0; r < j; ++r) {
      const double temp = out[r] / (right[r + 1] + left[j - r]);
      out[r] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    out[j] = saved;
  }
}

void DersBasisFuns(int span, double t, int degree, int n, std::span<const double> knots,
                   std::span<double> ders) {
  const int p = degree;
  constexpr int kDim = kMaxDegree + 1;
  double ndu[kDim][kDim], a[2][kDim], left[kDim], right[kDim];
  ndu[0][0] = 1.0;
  for (int j = 1; j <= p; ++j) {
    left[j] = t - knots[span + 1 - j];
    right[j] = knots[span + j] - t;
    double saved = 0.0;
    for (int r = 0; r < j; ++r) {
      ndu[j][r] = right[r + 1] + left[j - r];
      const double temp = ndu[r][j - 1] / ndu[j][r];
      ndu[r][j] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    ndu[j][j] = saved;
  }
  const int w = p + 1;
  for (int j = 0; j <= p; ++j) ders[j] = ndu[j][p];
  const int nn = std::min(n, p);
  for (int r = 0; r <= p; ++r) {
    int s1 = 0, s2 = 1;
    a[0][0] = 1.0;
    for (int k = 1; k <= nn; ++k) {
      double d = 0.0;
      const int rk = r - k, pk = p - k;
      if (r >= k) {
        a[s2][0] = a[s1][0] / ndu[pk + 1][rk];
        d = a[s2][0] * ndu[rk][pk];
      }
      const int j1 = rk >= -1 ? 1 : -rk;
      const int j2 = (r - 1 <= pk) ? k - 1 : p - r;
      for (int j = j1; j <= j2; ++j) {
        a[s2][j] = (a[s1][j] - a[s1][j - 1]) / ndu[pk + 1][rk + j];
        d += a[s2][j] * ndu[rk + j][pk];
      }
      if (r <= pk) {
        a[s2][k] = -a[s1][k - 1] / ndu[pk + 1][r];
        d += a[s2][k] * ndu[r][pk];
      }
      ders[k * w + r] = d;
      std::swap(s1, s2);
    }
  }
  double factor = p;
  for (int k = 1; k <= nn; ++k) {
    for (int j = 0; j <= p; ++j) ders[k * w + j] *= factor;
    factor *= (p - k);
  }
  for (int k = nn + 1; k <= n; ++k)
    for (int j = 0; j <= p; ++j) ders[k * w + j] = 0.0;
}

std::vector<double> ClampedUniformKnots(int degree, int numControlPoints, double t0, double t1) {
  std::vector<double> u;
  const int spans = numControlPoints - degree;
  u.reserve(numControlPoints + degree + 1);
  for (int i = 0; i <= degree; ++i) u.push_back(t0);
  for (int k = 1; k < spans; ++k) u.push_back(t0 + (t1 - t0) * k / spans);
  for (int i = 0; i <= degree; ++i) u.push_back(t1);
  return u;
}

std::vector<double> UniformKnots(int degree, int numControlPoints) {
  std::vector<double> u(numControlPoints + degree + 1);
  for (size_t i = 0; i < u.size(); ++i) u[i] = static_cast<double>(i);
  return u;
}

int KnotMultiplicity(std::span<const double> knots, double u) {
  return static_cast<int>(std::count(knots.begin(), knots.end(), u));
}

std::vector<double> InteriorBreakpoints(int degree, std::span<const double> knots,
                                        int numControlPoints) {
  std::vector<double> out;
  const double a = knots[degree], b = knots[numControlPoints];
  for (int i = degree + 1; i < numControlPoints; ++i) {
    if (knots[i] > a && knots[i] < b && (out.empty() || out.back() != knots[i]))
      out.push_back(knots[i]);
  }
  return out;
}

}  // namespace coons::curves
