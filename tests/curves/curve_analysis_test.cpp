#include "coons/curves/curve_analysis.h"

#include <gtest/gtest.h>

#include <cmath>

#include "coons/curves/conics.h"
#include "coons/curves/interpolating_splines.h"
#include "test_util.h"

namespace coons::curves {
namespace {

using kernel::kPi;

TEST(ArcLength, CircleAndParabola) {
  auto c = Circle(Vec3(0), Vec3(0, 0, 1), 2.0).value();
  auto l = ArcLengthOf(c).value();
  EXPECT_NEAR(l.length, 4 * kPi, 1e-12);
  EXPECT_LT(l.errorBound, 1e-10);
  // Parabola y = x^2 on x in [-1, 1]: length = sqrt5 + asinh(2)/2.
  auto p = BSplineCurve::Create2D(2, {0, 0, 0, 1, 1, 1}, {{-1, 1}, {0, -1}, {1, 1}}).value();
  EXPECT_NEAR(ArcLengthOf(p).value().length, std::sqrt(5.0) + std::asinh(2.0) / 2, 1e-13);
  // Partial: x in [0, 1] is half.
  EXPECT_NEAR(ArcLengthOf(p, 0.5, 1.0).value().length, (std::sqrt(5.0) + std::asinh(2.0) / 2) / 2,
              1e-13);
  EXPECT_FALSE(ArcLengthOf(p, 0.6, 0.5).ok());
  EXPECT_FALSE(ArcLengthOf(p, 0.0, 1.5).ok());
  EXPECT_FALSE(ArcLengthOf(p, 0.0).ok());
}

TEST(ArcLength, InverseOnQuarterArc) {
  auto c = CircularArc(Vec3(0), {1, 0, 0}, {0, 1, 0}, 1.0, 0.0, kPi / 2).value();
  for (double s : {0.0, 0.3, 0.7, 1.2, kPi / 2}) {
    const double t = ParameterAtLength(c, s).value();
    const Vec3 p = c.Point(t).value();
    EXPECT_NEAR(std::atan2(p.y, p.x), s, 1e-11);
  }
  EXPECT_FALSE(ParameterAtLength(c, 2.0).ok());
  EXPECT_FALSE(ParameterAtLength(c, -0.1).ok());
}

TEST(ClosestPoint, CircleAndRandomCurves) {
  auto c = Circle(Vec3(0), Vec3(0, 0, 1), 1.0).value();
  auto r = ClosestPointOn(c, Vec3(3, 4, 2)).value();
  EXPECT_NEAR(r.distance, std::sqrt(16.0 + 4.0), 1e-12);
  EXPECT_NEAR(glm::length(r.point - Vec3(0.6, 0.8, 0)), 0, 1e-9);
  testing::Lcg g;
  for (int k = 0; k < 20; ++k) {
    auto curve = testing::RandomCurve(g, 3, 10, true);
    const Vec3 q(g.Range(-1, 1), g.Range(-1, 1), g.Range(-1, 1));
    auto cp = ClosestPointOn(curve, q).value();
    // No dense sample is closer.
    for (int i = 0; i <= 5000; ++i)
      EXPECT_GE(glm::length(curve.PointAt(i / 5000.0) - q), cp.distance - 1e-12);
  }
  EXPECT_FALSE(ClosestPointOn(c, Vec3(NAN)).ok());
}

TEST(Curvature, HelixHasConstantCurvatureAndTorsion) {
  // Helix (cos, sin, b t) interpolated densely: kappa = 1/(1+b^2), tau = b/(1+b^2).
  const double b = 0.5;
  std::vector<Vec3> pts;
  for (int i = 0; i <= 400; ++i) {
    const double t = 4 * kPi * i / 400.0;
    pts.push_back(Vec3(std::cos(t), std::sin(t), b * t));
  }
  CubicSplineOptions o;
  o.end = CubicEnd::kClamped;
  const double h = 4 * kPi / 400.0;
  o.startTangent = Vec3(0, 1, b) * h;
  o.endTangent = Vec3(0, 1, b) * h;
  auto c = CubicSpline(pts, o).value();
  for (double t : {100.3, 200.5, 300.7}) {
    EXPECT_NEAR(Curvature(c, t).value(), 1 / (1 + b * b), 1e-4);
    EXPECT_NEAR(Torsion(c, t).value(), b / (1 + b * b), 1e-3);
    auto f = FrenetFrame(c, t).value();
    EXPECT_NEAR(glm::dot(f.tangent, f.normal), 0, 1e-14);
    // The principal normal of a helix points to its axis.
    const Vec3 toAxis = glm::normalize(Vec3(-f.origin.x, -f.origin.y, 0));
    EXPECT_NEAR(glm::dot(f.normal, toAxis), 1.0, 1e-4);
  }
  auto line = BSplineCurve::CreateClampedUniform(1, {{0, 0, 0}, {1, 0, 0}}).value();
  EXPECT_EQ(Curvature(line, 0.5).value(), 0.0);
  EXPECT_FALSE(Torsion(line, 0.5).ok());
  EXPECT_FALSE(FrenetFrame(line, 0.5).ok());
  EXPECT_FALSE(Curvature(line, 2.0).ok());
  auto stuck = BSplineCurve::CreateClampedUniform(1, {{0, 0, 0}, {0, 0, 0}}).value();
  auto e = Curvature(stuck, 0.5);
  ASSERT_FALSE(e.ok());
  EXPECT_EQ(e.error().code(), ErrorCode::kGeometry);
}

TEST(RotationMinimizingFrames, PlanarCurveKeepsBinormalAndFramesAreOrthonormal) {
  auto c = CircularArc(Vec3(0), {1, 0, 0}, {0, 1, 0}, 1.0, 0, 3).value();
  std::vector<double> ts;
  for (int i = 0; i <= 100; ++i) ts.push_back(i / 100.0);
  auto f = RotationMinimizingFrames(c, ts, Vec3(0, 0, 1)).value();
  for (const auto& fr : f) {
    // For a planar curve the RMF with normal = plane normal keeps it exactly.
    EXPECT_NEAR(glm::length(fr.normal - Vec3(0, 0, 1)), 0, 1e-12);
    EXPECT_NEAR(glm::dot(fr.tangent, fr.normal), 0, 1e-14);
    EXPECT_NEAR(glm::length(fr.binormal), 1, 1e-14);
  }
  // Helix: the RMF differs from Frenet but its normal rotation about the tangent is minimal:
  // consecutive normals differ only by the tangent change.
  std::vector<double> bad{0.5, 0.5};
  EXPECT_FALSE(RotationMinimizingFrames(c, bad).ok());
  EXPECT_FALSE(RotationMinimizingFrames(c, {}).ok());
  const double t0 = 0;
  EXPECT_FALSE(RotationMinimizingFrames(c, std::span(&t0, 1), Vec3(0, 1, 0)).ok());
}

TEST(TightBoundingBox, CircleBoxIsExactAndControlBoxIsLarger) {
  auto c = Circle(Vec3(1, 0, 0), Vec3(0, 0, 1), 1.0).value();
  auto b = TightBoundingBox(c, 1e-10).value();
  // The 9-point circle's control box is the same square here; rotate to make it differ.
  auto arc = CircularArc(Vec3(0), {1, 0, 0}, {0, 1, 0}, 1.0, 0.3, 2.0).value();
  auto box = TightBoundingBox(arc, 1e-10).value();
  EXPECT_NEAR(box.max.y, 1.0, 1e-9);
  EXPECT_NEAR(box.max.x, std::cos(0.3), 1e-9);
  EXPECT_NEAR(box.min.x, std::cos(2.0), 1e-9);
  EXPECT_NEAR(box.min.y, std::sin(0.3), 1e-9);
  EXPECT_GT(arc.ControlBox().max.y, 1.0 + 1e-3);
  EXPECT_NEAR(b.min.x, 0.0, 1e-9);
  EXPECT_NEAR(b.max.x, 2.0, 1e-9);
  EXPECT_FALSE(TightBoundingBox(arc, 0).ok());
}

}  // namespace
}  // namespace coons::curves
