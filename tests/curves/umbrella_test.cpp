#include <gtest/gtest.h>

#include "coons/curves/curves.h"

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
  const double a = ArcLengthOf(c).value().length, b = ArcLengthOf(e).value().length;
  EXPECT_NEAR(a, b, 1e-12 * a);
  EXPECT_GT(a, 4.0);  // longer than the straight chord
  EXPECT_FALSE(InterpolatePoints(p, 3, Parametrization::kCentripetal).value().IsRational());
}

}  // namespace
}  // namespace coons::curves
