#include <gtest/gtest.h>

#include <cmath>

#include "coons/curves/curve_analysis.h"
#include "coons/curves/interpolating_splines.h"
#include "coons/curves/parametrization.h"
#include "coons/curves/piecewise_curve.h"

namespace coons::curves {
namespace {

using kernel::kPi;

// A helix (cos t, sin t, b t), t in [0, 2 pi], as a clamped C2 spline through dense samples.
BSplineCurve Helix(double b, int samples) {
  std::vector<Vec3> pts;
  for (int i = 0; i <= samples; ++i) {
    const double t = 2 * kPi * i / samples;
    pts.push_back(Vec3(std::cos(t), std::sin(t), b * t));
  }
  CubicSplineOptions o;
  o.end = CubicEnd::kClamped;
  const double h = 2 * kPi / samples;
  o.startTangent = Vec3(0, 1, b) * h;
  o.endTangent = Vec3(0, 1, b) * h;
  return CubicSpline(pts, o).value();
}

TEST(RotationMinimizingFrames, HelixNormalTurnsAgainstFrenetAtTheTorsionRate) {
  // Along a rotation-minimizing frame, the angle to the Frenet normal changes at the rate of
  // the torsion per unit arc length: tau = b / (1 + b^2), ds/dt = sqrt(1 + b^2).
  const double b = 0.4;
  const int samples = 200;
  const BSplineCurve c = Helix(b, samples);
  std::vector<double> ts;
  for (int i = 0; i <= 2000; ++i) ts.push_back(samples * i / 2000.0);
  const auto rmf = RotationMinimizingFrames(c, ts).value();
  auto angleToFrenet = [&](size_t i) {
    const Frame f = FrenetFrame(c, ts[i]).value();
    return std::atan2(glm::dot(glm::cross(f.normal, rmf[i].normal), f.tangent),
                      glm::dot(f.normal, rmf[i].normal));
  };
  const double a0 = angleToFrenet(0);
  const double a1 = angleToFrenet(1000);  // half a turn: t = pi
  const double tau = b / (1 + b * b), arc = std::sqrt(1 + b * b) * kPi;
  double d = a1 - a0;
  while (d > kPi) d -= 2 * kPi;
  while (d < -kPi) d += 2 * kPi;
  EXPECT_NEAR(std::abs(d), tau * arc, 2e-3);
  for (const auto& f : rmf) {
    EXPECT_NEAR(glm::dot(f.tangent, f.normal), 0, 1e-13);
    EXPECT_NEAR(glm::length(f.normal), 1, 1e-13);
    EXPECT_NEAR(glm::dot(glm::cross(f.tangent, f.normal), f.binormal), 1, 1e-13);
  }
}

TEST(Parametrization, ValuesAndErrors) {
  std::vector<Vec3> p{{0, 0, 0}, {4, 0, 0}, {4, 3, 0}};
  auto u = ParametersFor(p, 0.0).value();
  EXPECT_EQ(u, (std::vector<double>{0, 1, 2}));
  auto c = ParametersFor(p, 1.0).value();
  EXPECT_EQ(c, (std::vector<double>{0, 4, 7}));
  auto s = ParametersFor(p, 0.5, true).value();
  ASSERT_EQ(s.size(), 4u);
  EXPECT_NEAR(s[3] - s[2], std::sqrt(5.0), 1e-15);
  EXPECT_FALSE(ParametersFor(std::span(p).first(1), 0.5).ok());
  EXPECT_FALSE(ParametersFor(p, -0.5).ok());
  p[1].z = INFINITY;
  auto r = ParametersFor(p, 0.5);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message(), "point[1] is (4, 0, inf)");
  EXPECT_FALSE(PiecewiseCurve::FromBezier({}).ok());
  std::vector<Vec3> dup{{0, 0, 0}, {0, 0, 0}, {1, 0, 0}};
  CubicSplineOptions o;
  o.parametrization = Parametrization::kChordLength;
  EXPECT_FALSE(CubicSpline(dup, o).ok());
  EXPECT_TRUE(CubicSpline(dup).ok());  // uniform parameters tolerate repeated points
}

}  // namespace
}  // namespace coons::curves
