#include "coons/curves/bezier_curve.h"

#include <gtest/gtest.h>

#include <cmath>

#include "coons/curves/conics.h"
#include "coons/curves/hermite.h"
#include "coons/curves/interpolating_splines.h"
#include "test_util.h"

namespace coons::curves {
namespace {

TEST(Bezier, CreateRejectsBadInput) {
  auto r = BezierCurve::Create({{0, 0, 0}});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message(), "Bezier curve needs at least 2 control points (1)");
  EXPECT_FALSE(BezierCurve::Create({{0, 0, 0}, {1, 0, 0}}, {1, 0}).ok());
  EXPECT_FALSE(BezierCurve::Create({{0, 0, 0}, {INFINITY, 0, 0}}).ok());
  EXPECT_FALSE(BezierCurve::Create(std::vector<Vec3>(40, Vec3(0))).ok());
  EXPECT_FALSE(BezierCurve::Create2D({{0, 0}}).ok());
}

TEST(Bezier, DeCasteljauEqualsBernsteinAnyDegree) {
  testing::Lcg g;
  for (int n = 1; n <= 12; ++n) {
    std::vector<Vec3> p(n + 1);
    std::vector<double> w(n + 1);
    for (int i = 0; i <= n; ++i) {
      p[i] = Vec3(g.Range(-1, 1), g.Range(-1, 1), g.Range(-1, 1));
      w[i] = g.Range(0.2, 5);
    }
    for (auto weights : {std::vector<double>{}, w}) {
      auto c = BezierCurve::Create(p, weights).value();
      for (int k = 0; k <= 16; ++k) {
        const double t = k / 16.0;
        EXPECT_NEAR(glm::length(c.Point(t).value() - c.PointBernstein(t).value()), 0, 1e-13);
      }
    }
  }
}

TEST(Bezier, CubicMatchesBezierMatrixForm) {
  std::array<Vec3, 4> g{Vec3(0, 0, 0), Vec3(1, 3, 0), Vec3(4, 3, 1), Vec3(5, 0, 2)};
  auto c = BezierCurve::Create({g.begin(), g.end()}).value();
  for (int k = 0; k <= 20; ++k) {
    const double t = k / 20.0;
    EXPECT_NEAR(glm::length(c.Point(t).value() - EvaluateMatrixForm(kBezierMatrix, g, t)), 0,
                1e-14);
  }
}

TEST(Bezier, DerivativesOfRationalQuarterCircle) {
  // Quarter circle with w = (1, sqrt2/2, 1): C'(0) = 2 w1 (P1 - P0) = sqrt2 (0, 1).
  auto c = ConicArc({1, 0, 0}, {1, 1, 0}, {0, 1, 0}, std::sqrt(0.5)).value();
  auto d = c.Derivatives(0.0, 2).value();
  EXPECT_NEAR(glm::length(d[1] - Vec3(0, std::sqrt(2.0), 0)), 0, 1e-14);
  for (double t : {0.1, 0.5, 0.9}) {
    d = c.Derivatives(t, 2).value();
    EXPECT_NEAR(glm::length(d[0]), 1.0, 1e-15);
    const double kappa = glm::length(glm::cross(d[1], d[2])) / std::pow(glm::length(d[1]), 3);
    EXPECT_NEAR(kappa, 1.0, 1e-12);
  }
  EXPECT_FALSE(c.Derivatives(0.5, 20).ok());
  EXPECT_FALSE(c.Derivatives(1.5, 1).ok());
  EXPECT_FALSE(ConicArc({1, 0, 0}, {1, 1, 0}, {0, 1, 0}, 0).ok());
}

TEST(Bezier, SplitAndElevatePreserveTheCurve) {
  auto c = BezierCurve::Create({{0, 0, 0}, {1, 2, 0}, {2, -1, 1}, {3, 0, 0}, {4, 1, 1}},
                               {1, 2, 0.5, 3, 1})
               .value();
  auto [a, b] = c.Split(0.3).value();
  for (int k = 0; k <= 10; ++k) {
    const double s = k / 10.0;
    EXPECT_NEAR(glm::length(a.Point(s).value() - c.Point(0.3 * s).value()), 0, 1e-14);
    EXPECT_NEAR(glm::length(b.Point(s).value() - c.Point(0.3 + 0.7 * s).value()), 0, 1e-14);
  }
  auto e = c.Elevated();
  EXPECT_EQ(e.Degree(), 5);
  for (int k = 0; k <= 10; ++k)
    EXPECT_NEAR(glm::length(e.Point(k / 10.0).value() - c.Point(k / 10.0).value()), 0, 1e-14);
  EXPECT_FALSE(c.Split(0.0).ok());
  EXPECT_FALSE(c.Split(1.0).ok());
  auto bs = c.ToBSpline(2, 4).value();
  EXPECT_NEAR(glm::length(bs.Point(3).value() - c.Point(0.5).value()), 0, 1e-14);
  EXPECT_FALSE(c.ToBSpline(1, 1).ok());
  EXPECT_FALSE(c.Point(-0.1).ok());
  EXPECT_FALSE(c.PointBernstein(NAN).ok());
}

TEST(Hermite, MatrixFormMatchesBezierConversion) {
  HermiteSegment h{{0, 0, 0}, {4, 1, 0}, {3, 3, 0}, {1, -2, 2}};
  auto b = HermiteToBezier(h).value();
  for (int k = 0; k <= 20; ++k) {
    const double t = k / 20.0;
    EXPECT_NEAR(glm::length(b.Point(t).value() - EvaluateHermite(h, t)), 0, 1e-14);
  }
  auto d0 = b.Derivatives(0, 1).value(), d1 = b.Derivatives(1, 1).value();
  EXPECT_NEAR(glm::length(d0[1] - h.t0), 0, 1e-14);
  EXPECT_NEAR(glm::length(d1[1] - h.t1), 0, 1e-14);
  // The Hermite matrix row sums: M_H * [1 1 0 0]^T = [0 0 0 1] (a constant).
  EXPECT_EQ(kHermiteMatrix[0][0] + kHermiteMatrix[0][1], 0);
  h.t1.x = NAN;
  auto r = HermiteToBezier(h);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message(), "Hermite t1 is (nan, -2, 2)");
}

}  // namespace
}  // namespace coons::curves

namespace coons::curves {
namespace {

const std::vector<Vec3> kG{{0, 0, 0}, {1, 2, 0}, {3, 3, 1}, {4, 0, 0}, {6, 1, -1}};

TEST(MatrixForms, CatmullRomAndCardinalSplinesMatchTheirMatrices) {
  for (double tension : {0.0, 0.5, -0.3}) {
    auto c = CardinalSpline(kG, tension).value();
    const Matrix4 m = tension == 0.0 ? kCatmullRomMatrix : CardinalMatrix(tension);
    for (int seg = 0; seg < 2; ++seg) {
      const std::array<Vec3, 4> g{kG[seg], kG[seg + 1], kG[seg + 2], kG[seg + 3]};
      for (int j = 0; j <= 10; ++j) {
        const double s = j / 10.0;
        EXPECT_NEAR(glm::length(c.Point(seg + s).value() - EvaluateMatrixForm(m, g, s)), 0, 1e-14);
      }
    }
  }
  // CardinalMatrix(0) is the Catmull-Rom matrix.
  const Matrix4 m0 = CardinalMatrix(0.0);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) EXPECT_DOUBLE_EQ(m0[i][j], kCatmullRomMatrix[i][j]);
}

TEST(MatrixForms, UniformCubicBSplineMatchesItsMatrix) {
  auto c = BSplineCurve::CreateUniform(3, kG).value();
  for (int seg = 0; seg < 2; ++seg) {
    const std::array<Vec3, 4> g{kG[seg], kG[seg + 1], kG[seg + 2], kG[seg + 3]};
    for (int j = 0; j <= 10; ++j) {
      const double s = j / 10.0;
      EXPECT_NEAR(glm::length(c.Point(3 + seg + s).value() -
                              EvaluateMatrixForm(kUniformBSplineMatrix, g, s)),
                  0, 1e-14);
    }
  }
}

}  // namespace
}  // namespace coons::curves
