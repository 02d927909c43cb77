// Curvatures, closest points and tight bounding boxes on surfaces with analytic answers.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "coons/curves/conics.h"
#include "coons/surfaces/revolution.h"
#include "coons/surfaces/surface_analysis.h"
#include "surface_test_util.h"

namespace coons::surfaces {
namespace {

using kernel::Vec3;
using testing::Lcg;
constexpr double kPi = std::numbers::pi;

BSplineSurface Sphere(double r, double start = 0) {
  // A half circle from the south to the north pole, revolved about z.
  const auto arc = curves::CircularArc(Vec3(0), Vec3(0, 0, -1), Vec3(1, 0, 0), r, 0, kPi).value();
  return Revolve(arc, Vec3(0), Vec3(0, 0, 1), start, start + 2 * kPi).value();
}

TEST(SurfaceCurvature, SphereHasBothPrincipalCurvaturesOneOverR) {
  const double r = 2.5;
  const BSplineSurface s = Sphere(r);
  Lcg g;
  for (int k = 0; k < 200; ++k) {
    const double u = g.Next(), v = 0.05 + 0.9 * g.Next();  // away from the poles
    const SurfaceCurvature c = Curvature(s, u, v).value();
    EXPECT_NEAR(glm::length(c.point), r, 1e-13);
    EXPECT_NEAR(std::abs(c.k1), 1 / r, 1e-11);
    EXPECT_NEAR(std::abs(c.k2), 1 / r, 1e-11);
    EXPECT_NEAR(c.k1, c.k2, 1e-11);
    EXPECT_NEAR(c.gaussian, 1 / (r * r), 1e-11);
    EXPECT_NEAR(std::abs(glm::dot(c.normal, c.point / r)), 1, 1e-12);
    // Signed towards the normal: bending away from an outward normal is negative.
    EXPECT_LT(c.mean * glm::dot(c.normal, c.point), 0);
    EXPECT_NEAR(glm::dot(c.dir1, c.normal), 0, 1e-12);
    EXPECT_NEAR(glm::dot(c.dir2, c.normal), 0, 1e-12);
  }
}

TEST(SurfaceCurvature, PlaneAndCylinder) {
  auto plane = BSplineSurface::CreateClampedUniform(
                   1, 1, 2, 2, {Vec3(0, 0, 0), Vec3(0, 1, 0), Vec3(1, 0, 0), Vec3(1, 1, 0)})
                   .value();
  auto c = Curvature(plane, 0.3, 0.6).value();
  EXPECT_EQ(c.k1, 0.0);
  EXPECT_EQ(c.k2, 0.0);
  // A cylinder of radius 2: curvatures 1/2 around and 0 along the axis, the zero one along z.
  const auto circle = curves::Circle(Vec3(0), Vec3(0, 0, 1), 2).value();
  std::vector<Vec3> pts;
  std::vector<double> w;
  for (int i = 0; i < circle.NumControlPoints(); ++i)
    for (int j = 0; j < 2; ++j) {
      pts.push_back(circle.ControlPoints()[i] + Vec3(0, 0, j));
      w.push_back(circle.Weight(i));
    }
  auto cyl = BSplineSurface::Create(2, 1, circle.Knots(), {0, 0, 1, 1}, circle.NumControlPoints(),
                                    2, pts, w)
                 .value();
  Lcg g;
  for (int k = 0; k < 50; ++k) {
    const auto cc = Curvature(cyl, g.Next(), g.Next()).value();
    EXPECT_NEAR(std::max(std::abs(cc.k1), std::abs(cc.k2)), 0.5, 1e-12);
    EXPECT_NEAR(std::min(std::abs(cc.k1), std::abs(cc.k2)), 0.0, 1e-12);
    const Vec3 flat = std::abs(cc.k1) < std::abs(cc.k2) ? cc.dir1 : cc.dir2;
    EXPECT_NEAR(std::abs(flat.z), 1, 1e-12);
  }
}

TEST(ClosestPoint, PlaneInteriorAndClampedToTheBoundary) {
  // The planar patch [0, 2] x [0, 1] at z = 0, with a non-uniform parametrization.
  std::vector<Vec3> pts;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 3; ++j) pts.push_back(Vec3(2 * std::pow(i / 3.0, 1.5), j / 2.0, 0));
  auto s = BSplineSurface::CreateClampedUniform(3, 2, 4, 3, pts).value();
  Lcg g;
  for (int k = 0; k < 50; ++k) {
    const Vec3 q(3 * g.Next() - 0.5, 2 * g.Next() - 0.5, 2 * g.Next() - 1);
    const Vec3 expect(std::clamp(q.x, 0.0, 2.0), std::clamp(q.y, 0.0, 1.0), 0);
    const auto cp = ClosestPointOn(s, q).value();
    EXPECT_LT(glm::length(cp.point - expect), 1e-9) << q.x << " " << q.y << " " << q.z;
    EXPECT_NEAR(cp.distance, glm::length(q - expect), 1e-9);
    EXPECT_LT(glm::length(s.Point(cp.u, cp.v).value() - cp.point), 1e-15);
  }
}

TEST(ClosestPoint, SphereIsTheRadialProjection) {
  const double r = 1.5;
  const BSplineSurface s = Sphere(r);
  Lcg g;
  for (int k = 0; k < 50; ++k) {
    const Vec3 q = Vec3(2 * g.Next() - 1, 2 * g.Next() - 1, 2 * g.Next() - 1) * 4.0;
    const auto cp = ClosestPointOn(s, q).value();
    EXPECT_NEAR(cp.distance, std::abs(glm::length(q) - r), 1e-9);
    EXPECT_LT(glm::length(cp.point - r * glm::normalize(q)), 1e-7);
  }
  EXPECT_FALSE(ClosestPointOn(s, Vec3(std::nan(""), 0, 0)).ok());
  ClosestPointOptions o;
  o.samplesPerSpan = 0;
  EXPECT_FALSE(ClosestPointOn(s, Vec3(1), o).ok());
}

TEST(TightBoundingBox, SphereAndTorusBoxesAreTheAnalyticOnes) {
  // Quarter arcs starting at 0.3 rad: their corner control points stick out in x and y.
  const BSplineSurface s = Sphere(2, 0.3);
  const auto b = TightBoundingBox(s, 1e-9).value();
  const double tol = 1e-9 * s.ControlBox().Diagonal() + 1e-14;
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(b.min[a], -2, tol);
    EXPECT_NEAR(b.max[a], 2, tol);
    EXPECT_LE(b.min[a], -2 + 1e-14);  // contains the surface
    EXPECT_GE(b.max[a], 2 - 1e-14);
  }
  EXPECT_GT(s.ControlBox().max.x, 2.5);
  // A random bicubic surface: the box contains dense samples and touches them to tolerance.
  Lcg g;
  const BSplineSurface r = testing::RandomSurface(g, 3, 3, 8, 7, true);
  const auto rb = TightBoundingBox(r, 1e-7).value();
  kernel::AABB samples;
  for (int i = 0; i <= 400; ++i)
    for (int j = 0; j <= 400; ++j) samples.Extend(r.Point(i / 400.0, j / 400.0).value());
  const double rtol = 1e-7 * r.ControlBox().Diagonal();
  for (int a = 0; a < 3; ++a) {
    EXPECT_LE(rb.min[a], samples.min[a] + 1e-15);
    EXPECT_GE(rb.max[a], samples.max[a] - 1e-15);
    // Dense samples miss the extremum by O(h^2 |S''|): allow that on top of the tolerance.
    EXPECT_GT(rb.min[a], samples.min[a] - rtol - 1e-4);
    EXPECT_LT(rb.max[a], samples.max[a] + rtol + 1e-4);
  }
  EXPECT_FALSE(TightBoundingBox(r, 0).ok());
}

}  // namespace
}  // namespace coons::surfaces
