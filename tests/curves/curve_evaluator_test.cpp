#include "coons/curves/curve_evaluator.h"

#include <gtest/gtest.h>

#include <cmath>

#include "test_util.h"

namespace coons::curves {
namespace {

TEST(CurveEvaluator, MatchesCurveInAnyParameterOrder) {
  testing::Lcg g;
  for (int degree = 1; degree <= 7; ++degree) {
    for (bool rational : {false, true}) {
      const BSplineCurve c = testing::RandomCurve(g, degree, degree + 8, rational);
      CurveEvaluator ev(c);
      for (int k = 0; k < 300; ++k) {
        const double t = k < 2 ? double(k) : g.Next();  // ends, then random jumps between spans
        const auto d = c.Derivatives(t, 1).value();
        EXPECT_NEAR(glm::length(ev.Point(t).value() - d[0]), 0, 1e-13);
        Vec3 p, d1;
        ASSERT_TRUE(ev.PointD1(t, p, d1).ok());
        EXPECT_NEAR(glm::length(p - d[0]), 0, 1e-13);
        EXPECT_NEAR(glm::length(d1 - d[1]) / (1 + glm::length(d[1])), 0, 1e-11);
      }
    }
  }
}

TEST(CurveEvaluator, DomainHandlingMatchesTheCurve) {
  auto c = BSplineCurve::CreatePeriodic(3, {{1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}}).value();
  CurveEvaluator ev(c);
  auto r = ev.Point(4.5);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message(), "parameter 4.5 outside the domain [0, 4]");
  EXPECT_NEAR(glm::length(ev.Point(4.5, DomainPolicy::kClamp).value() - c.Point(0.5).value()), 0,
              1e-14);
  EXPECT_FALSE(ev.Point(NAN, DomainPolicy::kClamp).ok());
  Vec3 p, d;
  EXPECT_FALSE(ev.PointD1(-1, p, d).ok());
  EXPECT_NEAR(glm::length(ev.PointAt(9.0) - c.Point(4.0).value()), 0, 1e-14);  // clamps
}

}  // namespace
}  // namespace coons::curves
