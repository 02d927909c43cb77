#include "sample_density.h"

#include <algorithm>
#include <cmath>

namespace coons::tessellate::detail {

namespace {
// Cumulative integral of the piecewise-constant density.
std::vector<double> Cumulative(const std::vector<double>& x, const std::vector<double>& rho) {
  std::vector<double> f(x.size(), 0.0);
  for (std::size_t i = 0; i + 1 < x.size(); ++i) f[i + 1] = f[i] + rho[i] * (x[i + 1] - x[i]);
  return f;
}
}  // namespace

int IntervalCount(const std::vector<double>& x, const std::vector<double>& rho, int minIntervals) {
  const double total = Cumulative(x, rho).back();
  // A density exactly at an integer (a straight edge needing 1) is not rounded up by noise.
  const double c = std::ceil(total * (1.0 - 1e-9));
  return std::max(minIntervals, c > 1e9 ? 1'000'000'000 : static_cast<int>(c));
}

std::vector<double> Equidistribute(const std::vector<double>& x, const std::vector<double>& rho,
                                   int count) {
  const std::vector<double> f = Cumulative(x, rho);
  const double total = f.back();
  std::vector<double> s(static_cast<std::size_t>(count) + 1);
  s[0] = 0.0;
  s[count] = 1.0;
  if (!(total > 0.0)) {
    for (int k = 1; k < count; ++k) s[k] = double(k) / count;
    return s;
  }
  std::size_t i = 0;
  for (int k = 1; k < count; ++k) {
    const double target = total * k / count;
    while (i + 2 < f.size() && f[i + 1] < target) ++i;
    const double df = f[i + 1] - f[i];
    const double w = df > 0.0 ? (target - f[i]) / df : 0.5;
    s[k] = x[i] + std::clamp(w, 0.0, 1.0) * (x[i + 1] - x[i]);
  }
  // Keep the positions strictly increasing where the density vanishes locally.
  for (int k = 1; k <= count; ++k)
    if (!(s[k] > s[k - 1])) s[k] = std::min(1.0, s[k - 1] + 1e-12);
  s[count] = 1.0;
  return s;
}

std::vector<double> IntervalMax(const std::vector<double>& v) {
  std::vector<double> out(v.size() > 0 ? v.size() - 1 : 0);
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = std::max(v[i], v[i + 1]);
  return out;
}

}  // namespace coons::tessellate::detail
