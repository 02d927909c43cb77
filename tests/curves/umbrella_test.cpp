#include <gtest/gtest.h>

#include <algorithm>

#include "coons/curves/curves.h"
#include "curves/test_util.h"

namespace coons::curves {
namespace {

// The umbrella header compiles on its own and a whole pipeline runs through it: interpolate,
// elevate, check continuity, measure.
TEST(Umbrella, PipelineThroughEveryModule) {
  std::vector<Vec3> p{{0, 0, 0}, {1, 1, 0}, {2, 0, 1}, {3, 1, 1}, {4, 0, 0}};
  auto c = InterpolatePoints(p, 3, Parametrization::kCentripetal).value();
  auto e = ElevateDegree(c, 1).value();
  const auto joints = CheckKnots(e).value();
  EXPECT_FALSE(joints.empty());
  for (const auto& j : joints) EXPECT_TRUE(j.c2);
  // C2 from the points alone: at each interior knot (simple in the cubic, so of multiplicity
  // 2 in the quartic: C^(4-2) = C2) one-sided five-point estimates, exact on the quartic
  // pieces up to rounding, agree in the first and second derivative.
  const std::vector<double>& k = e.Knots();
  auto f = [&e](double u) { return e.Point(u).value(); };
  int interior = 0;
  for (std::size_t i = e.Degree() + 1; i + e.Degree() + 1 < k.size(); ++i) {
    if (k[i] == k[i - 1]) continue;
    ++interior;
    const double gapL = k[i] - *std::prev(std::lower_bound(k.begin(), k.end(), k[i]));
    const double gapR = *std::upper_bound(k.begin(), k.end(), k[i]) - k[i];
    const double h = std::min(gapL, gapR) / 5;
    const auto left = testing::OneSidedDerivatives(f, k[i], -1, h);
    const auto right = testing::OneSidedDerivatives(f, k[i], +1, h);
    const double m = std::max(left.maxNorm, right.maxNorm);
    EXPECT_LE(glm::length(left.d1 - right.d1), 2 * testing::D1RoundingBound(m, h)) << k[i];
    EXPECT_LE(glm::length(left.d2 - right.d2), 2 * testing::D2RoundingBound(m, h)) << k[i];
  }
  EXPECT_EQ(interior, 1);  // 5 points, cubic: one interior knot
  const double a = ArcLengthOf(c).value().length, b = ArcLengthOf(e).value().length;
  EXPECT_NEAR(a, b, 1e-12 * a);
  EXPECT_GT(a, 4.0);  // longer than the straight chord
  EXPECT_FALSE(InterpolatePoints(p, 3, Parametrization::kCentripetal).value().IsRational());
}

}  // namespace
}  // namespace coons::curves
