#include <gtest/gtest.h>

#include <cmath>

#include "coons/curves/conics.h"
#include "coons/curves/fitting.h"
#include "coons/curves/intersection.h"
#include "coons/curves/sampling.h"
#include "test_util.h"

namespace coons::curves {
namespace {

using kernel::kPi;

std::vector<Vec3> Sine(int n) {
  std::vector<Vec3> p;
  for (int i = 0; i < n; ++i) {
    const double x = 2 * kPi * i / (n - 1);
    p.push_back(Vec3(x, std::sin(x), 0));
  }
  return p;
}

TEST(Fitting, InterpolationPassesThroughPointsForEveryParametrization) {
  const auto pts = Sine(12);
  for (auto par :
       {Parametrization::kUniform, Parametrization::kChordLength, Parametrization::kCentripetal}) {
    for (int degree : {1, 2, 3, 5}) {
      auto c = InterpolatePoints(pts, degree, par).value();
      ASSERT_EQ(c.NumControlPoints(), 12);
      // Recompute the parameters and check interpolation.
      auto t = ParametersFor(pts, Alpha(par)).value();
      for (size_t i = 0; i < pts.size(); ++i)
        EXPECT_NEAR(glm::length(c.Point(std::min(1.0, t[i] / t.back())).value() - pts[i]), 0,
                    1e-12);
    }
  }
  // A cubic reproduces a cubic polynomial curve exactly (uniform params, x linear in t).
  std::vector<Vec3> cubic;
  for (int i = 0; i <= 6; ++i) {
    const double x = i / 6.0;
    cubic.push_back(Vec3(x, x * x * x - x, 0));
  }
  auto c = InterpolatePoints(cubic, 3, Parametrization::kUniform).value();
  for (int k = 0; k <= 20; ++k) {
    const Vec3 q = c.Point(k / 20.0).value();
    EXPECT_NEAR(q.x, k / 20.0, 1e-13);
    EXPECT_NEAR(q.y, q.x * q.x * q.x - q.x, 1e-13);
  }
  auto r = InterpolatePoints(std::span(pts).first(2), 3);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message(), "interpolation of degree 3 needs at least 4 points (2)");
  EXPECT_FALSE(InterpolatePoints(pts, 0).ok());
}

TEST(Fitting, LeastSquaresApproximatesAndInterpolatesEnds) {
  const auto pts = Sine(200);
  auto c = ApproximatePoints(pts, 3, 12).value();
  EXPECT_EQ(c.NumControlPoints(), 12);
  EXPECT_NEAR(glm::length(c.Point(0).value() - pts.front()), 0, 1e-14);
  EXPECT_NEAR(glm::length(c.Point(1).value() - pts.back()), 0, 1e-14);
  auto t = ParametersFor(pts, 1.0).value();
  double maxErr = 0;
  for (size_t i = 0; i < pts.size(); ++i)
    maxErr =
        std::max(maxErr, glm::length(c.Point(std::min(1.0, t[i] / t.back())).value() - pts[i]));
  EXPECT_LT(maxErr, 1e-2);
  EXPECT_FALSE(ApproximatePoints(pts, 3, 3).ok());
  EXPECT_FALSE(ApproximatePoints(std::span(pts).first(5), 3, 6).ok());
  EXPECT_FALSE(ApproximatePoints(pts, 0, 6).ok());
}

TEST(Intersection, CirclePlaneHitsAndLineCircle) {
  auto c = Circle(Vec3(0), Vec3(0, 0, 1), 1.0).value();
  auto hits = IntersectPlane(c, Vec3(0.5, 0, 0), Vec3(1, 0, 0)).value();
  ASSERT_EQ(hits.size(), 2u);
  for (const auto& h : hits) {
    EXPECT_NEAR(h.point.x, 0.5, 1e-14);
    EXPECT_NEAR(std::abs(h.point.y), std::sqrt(0.75), 1e-14);
  }
  EXPECT_TRUE(IntersectPlane(c, Vec3(2, 0, 0), Vec3(1, 0, 0)).value().empty());
  auto inPlane = IntersectPlane(c, Vec3(0), Vec3(0, 0, 1));
  ASSERT_FALSE(inPlane.ok());
  EXPECT_EQ(inPlane.error().code(), ErrorCode::kGeometry);
  EXPECT_FALSE(IntersectPlane(c, Vec3(0), Vec3(0)).ok());

  auto line = BSplineCurve::CreateClampedUniform(1, {{-2, 0.3, 0}, {2, 0.3, 0}}).value();
  auto cc = IntersectCurves(c, line).value();
  ASSERT_EQ(cc.size(), 2u);
  for (const auto& h : cc) {
    EXPECT_NEAR(h.point.y, 0.3, 1e-10);
    EXPECT_NEAR(std::abs(h.point.x), std::sqrt(1 - 0.09), 1e-10);
    EXPECT_LT(h.distance, 1e-9);
  }
  auto far = BSplineCurve::CreateClampedUniform(1, {{-2, 3, 0}, {2, 3, 0}}).value();
  EXPECT_TRUE(IntersectCurves(c, far).value().empty());
  EXPECT_FALSE(IntersectCurves(c, far, 0).ok());
}

TEST(Sampling, ChordalToleranceIsMet) {
  auto c = Circle(Vec3(0), Vec3(0, 0, 1), 1.0).value();
  SampleOptions o;
  o.chordalTolerance = 1e-4;
  o.angularTolerance = 1.0;
  auto s = SampleAdaptive(c, o).value();
  ASSERT_GE(s.points.size(), 3u);
  // Sagitta of each chord: 1 - cos(theta/2) <= tolerance.
  for (size_t i = 1; i < s.points.size(); ++i) {
    const Vec3 mid = 0.5 * (s.points[i] + s.points[i - 1]);
    EXPECT_LE(1.0 - glm::length(mid), 1e-4 + 1e-15);
    EXPECT_NEAR(glm::length(s.points[i]), 1.0, 1e-14);
    EXPECT_GT(s.params[i], s.params[i - 1]);
  }
  // A tighter angular tolerance needs more points.
  o.angularTolerance = 0.01;
  EXPECT_GT(SampleAdaptive(c, o).value().points.size(), s.points.size());
  o.chordalTolerance = 0;
  EXPECT_FALSE(SampleAdaptive(c, o).ok());
  o.chordalTolerance = 1e-3;
  o.maxDepth = 99;
  EXPECT_FALSE(SampleAdaptive(c, o).ok());
}

}  // namespace
}  // namespace coons::curves
