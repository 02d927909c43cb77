#include "coons/curves/continuity.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "coons/curves/conics.h"
#include "curves/test_util.h"

namespace coons::curves {
namespace {

BezierCurve B(std::vector<Vec3> p) { return BezierCurve::Create(std::move(p)).value(); }

TEST(Continuity, EnforcedC1AndC2AreMeasuredAsSuch) {
  const auto a = B({{0, 0, 0}, {1, 2, 0}, {3, 2, 1}, {4, 0, 0}});
  const auto c1 = ContinueC1(a, {6, 1, 0}, {7, 3, 2}).value();
  const auto c2 = ContinueC2(a, {8, 1, 1}).value();
  auto pc = PiecewiseCurve::FromBezier({a, c1}).value();
  auto j = CheckJoints(pc).value();
  ASSERT_EQ(j.size(), 1u);
  EXPECT_TRUE(j[0].c0 && j[0].c1 && j[0].g1);
  EXPECT_FALSE(j[0].c2);
  EXPECT_LT(j[0].d1Difference, 1e-14);
  pc = PiecewiseCurve::FromBezier({a, c2}).value();
  j = CheckJoints(pc).value();
  EXPECT_TRUE(j[0].c2 && j[0].g2);
  EXPECT_LT(j[0].d2Ratio, 1e-14);
  EXPECT_EQ(j[0].parametricOrder(), 2);
  // Independently of CheckJoints: one-sided five-point estimates from the evaluated points
  // (exact on cubics up to rounding) at the end of a and the start of each continuation.
  auto at = [](const BezierCurve& c) { return [&c](double u) { return c.Point(u).value(); }; };
  const double h = 1.0 / 8;
  const auto end = testing::OneSidedDerivatives(at(a), 1.0, -1, h);
  const auto s1 = testing::OneSidedDerivatives(at(c1), 0.0, +1, h);
  const auto s2 = testing::OneSidedDerivatives(at(c2), 0.0, +1, h);
  const double m = std::max({end.maxNorm, s1.maxNorm, s2.maxNorm});
  EXPECT_LE(glm::length(end.d1 - s1.d1), 2 * testing::D1RoundingBound(m, h));
  EXPECT_GT(glm::length(end.d2 - s1.d2), 1.0);  // C1 only: Q2 was free
  EXPECT_LE(glm::length(end.d1 - s2.d1), 2 * testing::D1RoundingBound(m, h));
  EXPECT_LE(glm::length(end.d2 - s2.d2), 2 * testing::D2RoundingBound(m, h));
  // Q2 from the formula: P1 - 4 P2 + 4 P3.
  EXPECT_EQ(c2.ControlPoints()[2], Vec3(1, 2, 0) - 4.0 * Vec3(3, 2, 1) + 4.0 * Vec3(4, 0, 0));
  auto quad = B({{0, 0, 0}, {1, 1, 0}, {2, 0, 0}});
  EXPECT_FALSE(ContinueC1(quad, Vec3(0), Vec3(0)).ok());
  EXPECT_FALSE(ContinueC2(B({{0, 0, 0}, {1, 1, 0}, {2, 0, 0}, {3, 3, 3}}), Vec3(NAN)).ok());
}

TEST(Continuity, G1WithoutC1WhenTangentIsScaledByTwo) {
  const auto a = B({{0, 0, 0}, {1, 1, 0}, {2, 1, 0}, {3, 0, 0}});
  // Q1 - Q0 = 2 (P3 - P2): same direction, twice the speed.
  const auto b = B({{3, 0, 0}, {5, -2, 0}, {6, 0, 0}, {7, 1, 0}});
  auto j = CheckJoint(a.ToBSpline().value(), b.ToBSpline().value()).value();
  EXPECT_TRUE(j.c0);
  EXPECT_TRUE(j.g1);
  EXPECT_FALSE(j.c1);
  EXPECT_NEAR(j.d1Ratio, 0.5, 1e-14);  // |3 (1,-1) - 6 (1,-1)| / |6 (1,-1)|
  EXPECT_NEAR(j.tangentAngle, 0.0, 1e-15);
  EXPECT_EQ(j.geometricOrder(), 1);
  EXPECT_EQ(j.parametricOrder(), 0);
}

TEST(Continuity, GapCornerAndCurvatureAreMeasured) {
  const auto a = B({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}});
  const auto gap = B({{3, 1e-3, 0}, {4, 0, 0}, {5, 0, 0}, {6, 0, 0}});
  auto j = CheckJoint(a.ToBSpline().value(), gap.ToBSpline().value()).value();
  EXPECT_FALSE(j.c0);
  EXPECT_NEAR(j.gap, 1e-3, 1e-15);
  EXPECT_EQ(j.parametricOrder(), -1);
  const auto corner = B({{3, 0, 0}, {3, 1, 0}, {3, 2, 0}, {3, 3, 0}});
  j = CheckJoint(a.ToBSpline().value(), corner.ToBSpline().value()).value();
  EXPECT_TRUE(j.c0);
  EXPECT_FALSE(j.g1);
  EXPECT_NEAR(j.tangentAngle, kernel::kPi / 2, 1e-14);
}

TEST(Continuity, G2BetweenCircleArcsWithDifferentSpeeds) {
  // Two arcs of the same circle: G2 but, since their parametrizations differ, not C1.
  auto a = CircularArc(Vec3(0), {1, 0, 0}, {0, 1, 0}, 2.0, 0.0, 1.0).value();
  auto b = CircularArc(Vec3(0), {1, 0, 0}, {0, 1, 0}, 2.0, 1.0, 3.0).value();
  auto j = CheckJoint(a, b).value();
  EXPECT_TRUE(j.g2);
  EXPECT_FALSE(j.c1);
  EXPECT_NEAR(j.curvatureLeft, 0.5, 1e-12);
  EXPECT_NEAR(j.curvatureRight, 0.5, 1e-12);
  EXPECT_TRUE(j.osculatingPlaneMatches);
  // A circle of another radius is G1 (same tangent direction) but not G2.
  auto c = CircularArc(Vec3(0, 0, 0) + (2.0 - 3.0) * Vec3(std::cos(1.0), std::sin(1.0), 0),
                       {1, 0, 0}, {0, 1, 0}, 3.0, 1.0, 2.0)
               .value();
  j = CheckJoint(a, c).value();
  EXPECT_TRUE(j.g1);
  EXPECT_FALSE(j.g2);
  EXPECT_NEAR(j.curvatureRelative, (0.5 - 1.0 / 3) / 0.5, 1e-10);
  // The same arc tilted out of plane: curvature equal, osculating plane differs.
  const Vec3 t(-std::sin(1.0), std::cos(1.0), 0);
  const Vec3 r(std::cos(1.0), std::sin(1.0), 0);
  const Vec3 tilted = glm::normalize(r + Vec3(0, 0, 0.3));
  const Vec3 p = 2.0 * r;
  auto d = CircularArc(p - 2.0 * tilted, tilted, t, 2.0, 0.0, 1.0).value();
  j = CheckJoint(a, d).value();
  EXPECT_TRUE(j.c0);
  EXPECT_TRUE(j.g1);
  EXPECT_FALSE(j.osculatingPlaneMatches);
  EXPECT_FALSE(j.g2);
}

TEST(Continuity, RejectsBadTolerancesAndPiecewiseErrors) {
  auto a = B({{0, 0, 0}, {1, 0, 0}}).ToBSpline().value();
  ContinuityTolerances tol;
  tol.angle = -1;
  auto r = CheckJoint(a, a, tol);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message(), "tolerance angle (-1) is not >= 0");
  EXPECT_FALSE(CheckKnots(a, tol).ok());
  EXPECT_FALSE(PiecewiseCurve::Create({}).ok());
  auto pc =
      PiecewiseCurve::FromBezier({B({{0, 0, 0}, {1, 0, 0}}), B({{1, 0, 0}, {1, 1, 0}})}).value();
  EXPECT_FALSE(CheckJoints(pc, false, tol).ok());
  EXPECT_EQ(pc.Point(1.5).value(), Vec3(1, 0.5, 0));
  EXPECT_EQ(pc.SegmentAt(1.0), 1);
  EXPECT_FALSE(pc.Point(2.5).ok());
  EXPECT_EQ(pc.Point(2.5, DomainPolicy::kClamp).value(), Vec3(1, 1, 0));
  EXPECT_FALSE(pc.Derivatives(NAN, 1).ok());
  auto closed = CheckJoints(pc, true).value();
  ASSERT_EQ(closed.size(), 2u);
  EXPECT_FALSE(closed[1].c0);
}

}  // namespace
}  // namespace coons::curves
