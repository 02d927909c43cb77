#include "coons/curves/bspline_curve.h"

#include <gtest/gtest.h>

#include <cmath>

#include "coons/curves/bezier_curve.h"
#include "coons/curves/conics.h"
#include "test_util.h"

namespace coons::curves {
namespace {

using testing::Lcg;
using testing::RandomCurve;

// Reference: the Cox-de Boor recursion, evaluated directly (independent of A2.2).
double CoxDeBoor(int i, int p, double t, const std::vector<double>& U, bool lastSpan) {
  if (p == 0) {
    if (U[i] <= t && t < U[i + 1]) return 1.0;
    return (lastSpan && t == U[i + 1] && U[i] < U[i + 1]) ? 1.0 : 0.0;
  }
  double a = 0, b = 0;
  if (U[i + p] > U[i]) a = (t - U[i]) / (U[i + p] - U[i]) * CoxDeBoor(i, p - 1, t, U, lastSpan);
  if (U[i + p + 1] > U[i + 1])
    b = (U[i + p + 1] - t) / (U[i + p + 1] - U[i + 1]) * CoxDeBoor(i + 1, p - 1, t, U, lastSpan);
  return a + b;
}

TEST(BSplineCurve, CreateRejectsBadInput) {
  std::vector<Vec3> pts{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  auto r = BSplineCurve::Create(3, {0, 0, 0, 0, 1, 1, 1}, pts);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message(), "degree (3) >= number of control points (3)");
  EXPECT_EQ(r.error().code(), ErrorCode::kInvalidArgument);
  r = BSplineCurve::Create(2, {0, 0, 0, 1, 1, 1}, pts, {1, -1, 1});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message(), "weight[1] (-1) is not > 0");
  r = BSplineCurve::Create(2, {0, 0, 0, 1, 1, 1}, pts, {1, 0, 1});
  EXPECT_FALSE(r.ok());
  r = BSplineCurve::Create(2, {0, 0, 0, 1, 1, 1}, pts, {1, 1});
  EXPECT_FALSE(r.ok());
  pts[1].y = std::nan("");
  r = BSplineCurve::Create(2, {0, 0, 0, 1, 1, 1}, pts);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message(), "controlPoint[1] is (1, nan, 0)");
  EXPECT_FALSE(
      BSplineCurve::CreateClampedUniform(2, {{0, 0, 0}, {1, 1, 1}, {2, 0, 0}}, {}, 1, 0).ok());
  EXPECT_FALSE(BSplineCurve::CreateUniform(3, {{0, 0, 0}}).ok());
  EXPECT_FALSE(BSplineCurve::CreatePeriodic(3, {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}}).ok());
  EXPECT_FALSE(BSplineCurve::Create2D(1, {0, 0, 1}, {{0, 0}, {1, 1}}).ok());
}

TEST(BSplineCurve, PointMatchesCoxDeBoorOnRandomCurves) {
  Lcg g;
  for (int degree = 1; degree <= 7; ++degree) {
    for (bool rational : {false, true}) {
      const BSplineCurve c = RandomCurve(g, degree, degree + 6, rational);
      const auto& U = c.Knots();
      for (int k = 0; k <= 20; ++k) {
        const double t = k / 20.0;
        Vec4 acc(0.0);
        for (int i = 0; i < c.NumControlPoints(); ++i) {
          const double N = CoxDeBoor(i, degree, t, U, true);
          acc += N * Vec4(c.ControlPoints()[i] * c.Weight(i), c.Weight(i));
        }
        const Vec3 ref = Vec3(acc) / acc.w;
        const Vec3 p = c.Point(t).value();
        EXPECT_NEAR(glm::length(p - ref), 0.0, 1e-12) << degree << " " << t;
      }
    }
  }
}

TEST(BSplineCurve, DerivativesMatchFiniteDifferences) {
  Lcg g;
  for (int degree = 2; degree <= 5; ++degree) {
    const BSplineCurve c = RandomCurve(g, degree, 9, true);
    for (double t : {0.13, 0.5, 0.77}) {
      const auto d = c.Derivatives(t, 2).value();
      const double h = 1e-5;
      const Vec3 fd1 = (c.Point(t + h).value() - c.Point(t - h).value()) / (2 * h);
      const Vec3 fd2 =
          (c.Derivatives(t + h, 1).value()[1] - c.Derivatives(t - h, 1).value()[1]) / (2 * h);
      EXPECT_NEAR(glm::length(d[1] - fd1) / glm::length(d[1]), 0.0, 1e-6);
      EXPECT_NEAR(glm::length(d[2] - fd2) / (1 + glm::length(d[2])), 0.0, 1e-5);
    }
  }
}

TEST(BSplineCurve, PolynomialDerivativesAboveDegreeVanish) {
  auto c =
      BSplineCurve::CreateClampedUniform(2, {{0, 0, 0}, {1, 2, 0}, {2, 0, 0}, {3, 1, 0}}).value();
  auto d = c.Derivatives(0.3, 4).value();
  EXPECT_EQ(glm::length(d[3]), 0.0);
  EXPECT_EQ(glm::length(d[4]), 0.0);
  EXPECT_FALSE(c.Derivatives(0.3, -1).ok());
  EXPECT_FALSE(c.Derivatives(0.3, 17).ok());
}

TEST(BSplineCurve, DomainPolicy) {
  auto c = BSplineCurve::CreateClampedUniform(1, {{0, 0, 0}, {1, 0, 0}}).value();
  auto r = c.Point(1.5);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message(), "parameter 1.5 outside the domain [0, 1]");
  EXPECT_EQ(c.Point(1.5, DomainPolicy::kClamp).value(), Vec3(1, 0, 0));
  EXPECT_EQ(c.Point(-2, DomainPolicy::kClamp).value(), Vec3(0, 0, 0));
  r = c.Point(std::nan(""), DomainPolicy::kClamp);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message(), "parameter is nan");
  EXPECT_FALSE(c.Point(INFINITY).ok());
}

TEST(BSplineCurve, ParabolaAsQuadraticBezier) {
  // Control points (-1,1), (0,-1), (1,1) give x = 2t-1, y = x^2 exactly.
  auto c = BSplineCurve::Create2D(2, {0, 0, 0, 1, 1, 1}, {{-1, 1}, {0, -1}, {1, 1}}).value();
  for (int k = 0; k <= 10; ++k) {
    const Vec3 p = c.Point(k / 10.0).value();
    EXPECT_NEAR(p.y, p.x * p.x, 1e-15);
    EXPECT_EQ(p.z, 0.0);
  }
  // Second derivative: y'' = d2(x^2)/dt^2 = 2 * (dx/dt)^2 = 8.
  EXPECT_NEAR(c.Derivatives(0.4, 2).value()[2].y, 8.0, 1e-13);
}

TEST(BSplineCurve, CircleIsExact) {
  auto c = Circle(Vec3(1, 2, 3), Vec3(0, 0, 1), 2.5).value();
  for (int k = 0; k <= 100; ++k) {
    const double t = k / 100.0;
    const auto d = c.Derivatives(t, 2).value();
    EXPECT_NEAR(glm::length(d[0] - Vec3(1, 2, 3)), 2.5, 1e-14);
    EXPECT_NEAR(d[0].z, 3.0, 1e-15);
    // Velocity is tangent: perpendicular to the radius.
    EXPECT_NEAR(glm::dot(d[1], d[0] - Vec3(1, 2, 3)), 0.0, 1e-12 * glm::length(d[1]));
    // Curvature |C' x C''| / |C'|^3 = 1/r.
    const double kappa = glm::length(glm::cross(d[1], d[2])) / std::pow(glm::length(d[1]), 3);
    EXPECT_NEAR(kappa, 1 / 2.5, 1e-12);
  }
  EXPECT_FALSE(Circle(Vec3(0), Vec3(0, 0, 1), -1).ok());
  EXPECT_FALSE(Circle(Vec3(0), Vec3(0, 0, 0), 1).ok());
}

TEST(BSplineCurve, ArcAndEllipseAreExact) {
  auto arc = CircularArc(Vec3(0), Vec3(1, 0, 0), Vec3(0, 1, 0), 3.0, 0.25, 2.0).value();
  EXPECT_NEAR(glm::length(arc.Point(0).value() - 3.0 * Vec3(std::cos(0.25), std::sin(0.25), 0)), 0,
              1e-14);
  EXPECT_NEAR(glm::length(arc.Point(1).value() - 3.0 * Vec3(std::cos(2.0), std::sin(2.0), 0)), 0,
              1e-14);
  for (int k = 0; k <= 50; ++k) EXPECT_NEAR(glm::length(arc.Point(k / 50.0).value()), 3.0, 1e-14);
  auto e = Ellipse(Vec3(0), Vec3(4, 0, 0), Vec3(0, 1, 0)).value();
  for (int k = 0; k <= 50; ++k) {
    const Vec3 p = e.Point(k / 50.0).value();
    EXPECT_NEAR(p.x * p.x / 16 + p.y * p.y, 1.0, 1e-14);
  }
  EXPECT_FALSE(CircularArc(Vec3(0), Vec3(1, 0, 0), Vec3(2, 0, 0), 1, 0, 1).ok());
  EXPECT_FALSE(CircularArc(Vec3(0), Vec3(1, 0, 0), Vec3(0, 1, 0), 1, 1, 0).ok());
  EXPECT_FALSE(CircularArc(Vec3(0), Vec3(1, 0, 0), Vec3(0, 1, 0), 1, 0, 7).ok());
  EXPECT_FALSE(Ellipse(Vec3(0), Vec3(1, 0, 0), Vec3(1, 1, 0)).ok());
}

TEST(BSplineCurve, BatchMatchesPointwise) {
  Lcg g;
  for (int degree = 1; degree <= 7; ++degree) {
    for (bool rational : {false, true}) {
      const BSplineCurve c = RandomCurve(g, degree, 12, rational);
      std::vector<double> ts;
      for (int i = 0; i <= 500; ++i) ts.push_back(i / 500.0);
      ts.push_back(0.3);  // out of order: restarts the span search
      std::vector<Vec3> out(ts.size()), pts(ts.size()), d1(ts.size());
      ASSERT_TRUE(c.Points(ts, out).ok());
      ASSERT_TRUE(c.PointsD1(ts, pts, d1).ok());
      for (size_t i = 0; i < ts.size(); ++i) {
        const auto d = c.Derivatives(ts[i], 1).value();
        EXPECT_NEAR(glm::length(out[i] - d[0]), 0.0, 1e-12) << degree;
        EXPECT_NEAR(glm::length(pts[i] - d[0]), 0.0, 1e-12);
        EXPECT_NEAR(glm::length(d1[i] - d[1]) / (1 + glm::length(d[1])), 0.0, 1e-10);
      }
    }
  }
}

TEST(BSplineCurve, BatchRejectsBadInput) {
  auto c = BSplineCurve::CreateClampedUniform(1, {{0, 0, 0}, {1, 0, 0}}).value();
  std::vector<double> ts{0.0, 0.5, 2.0};
  std::vector<Vec3> out(3), small(2);
  auto s = c.Points(ts, small);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().message(), "output size (2) != parameter count (3)");
  s = c.Points(ts, out);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().message(), "parameter 2 outside the domain [0, 1]");
  ASSERT_TRUE(c.Points(ts, out, DomainPolicy::kClamp).ok());
  EXPECT_EQ(out[2], Vec3(1, 0, 0));
  ts[1] = std::nan("");
  EXPECT_FALSE(c.Points(ts, out, DomainPolicy::kClamp).ok());
  EXPECT_FALSE(c.PointsD1(ts, out, small).ok());
}

TEST(BSplineCurve, PeriodicIsClosedAndSmooth) {
  std::vector<Vec3> pts{{1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}, {0.5, -0.5, 1}};
  auto c = BSplineCurve::CreatePeriodic(3, pts).value();
  EXPECT_TRUE(c.IsPeriodic());
  EXPECT_EQ(c.Domain().t0, 0.0);
  EXPECT_EQ(c.Domain().t1, 5.0);
  const auto a = c.Derivatives(0.0, 2).value();
  const auto b = c.Derivatives(5.0, 2).value();
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(glm::length(a[k] - b[k]), 0.0, 1e-13);
  // kClamp wraps periodic parameters.
  EXPECT_NEAR(glm::length(c.Point(6.25, DomainPolicy::kClamp).value() - c.Point(1.25).value()), 0,
              1e-14);
}

TEST(BSplineCurve, UnclampedUniformStartsAtAverage) {
  // Uniform cubic B-spline starts at (P0 + 4 P1 + P2) / 6.
  std::vector<Vec3> pts{{0, 0, 0}, {1, 2, 0}, {3, 3, 0}, {4, 0, 1}};
  auto c = BSplineCurve::CreateUniform(3, pts).value();
  EXPECT_NEAR(glm::length(c.Point(3).value() - (pts[0] + 4.0 * pts[1] + pts[2]) / 6.0), 0, 1e-15);
}

TEST(BSplineCurve, ReversedAndShifted) {
  Lcg g;
  const BSplineCurve c = RandomCurve(g, 3, 8, true);
  const BSplineCurve r = c.Reversed();
  const BSplineCurve s = c.Shifted(2.0);
  for (double t : {0.0, 0.3, 0.8, 1.0}) {
    EXPECT_NEAR(glm::length(r.Point(1.0 - t).value() - c.Point(t).value()), 0, 1e-14);
    EXPECT_NEAR(glm::length(s.Point(t + 2.0).value() - c.Point(t).value()), 0, 1e-14);
  }
}

}  // namespace
}  // namespace coons::curves
