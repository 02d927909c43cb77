// Coons patches, ruled surfaces, lofts, extrusions and surfaces of revolution.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "coons/curves/bezier_curve.h"
#include "coons/curves/bspline_ops.h"
#include "coons/curves/conics.h"
#include "coons/curves/interpolating_splines.h"
#include "coons/surfaces/coons_patch.h"
#include "coons/surfaces/loft.h"
#include "coons/surfaces/revolution.h"
#include "coons/surfaces/surface_analysis.h"
#include "surface_test_util.h"

namespace coons::surfaces {
namespace {

using curves::BSplineCurve;
using kernel::Vec3;
using testing::Lcg;
constexpr double kPi = std::numbers::pi;

BSplineCurve Line(const Vec3& a, const Vec3& b) {
  return BSplineCurve::Create(1, {0, 0, 1, 1}, {a, b}).value();
}

// c evaluated at the fraction f of its domain.
Vec3 At(const BSplineCurve& c, double f) {
  return c.PointAt(c.Domain().t0 + f * c.Domain().Length());
}

TEST(CoonsPatch, ReproducesItsBoundariesAndTheCoonsFormula) {
  const Vec3 P00(0, 0, 0), P10(3, 0, 0.5), P01(0, 2, -0.3), P11(3, 2.5, 1);
  // Four different curve families: a cubic Bezier, a quadratic B-spline with an interior knot,
  // a line and a natural cubic spline on [0, 2].
  const BSplineCurve c0 =
      curves::BezierCurve::Create({P00, Vec3(1, -0.5, 1), Vec3(2, 0.5, -1), P10})
          .value()
          .ToBSpline()
          .value();
  const BSplineCurve c1 =
      BSplineCurve::Create(2, {0, 0, 0, 0.4, 1, 1, 1}, {P01, Vec3(1, 3, 0), Vec3(2, 2, 1.5), P11})
          .value();
  const BSplineCurve d0 = Line(P00, P01);
  const std::vector<Vec3> mid = {P10, Vec3(3.4, 1.2, 0.2), P11};
  const BSplineCurve d1 = curves::CubicSpline(mid).value();
  ASSERT_EQ(d1.Domain().t1, 2.0);
  const BSplineSurface s = CoonsPatch(c0, c1, d0, d1).value();
  EXPECT_EQ(s.DomainU().t0, 0.0);
  EXPECT_EQ(s.DomainU().t1, 1.0);
  Lcg g;
  for (int k = 0; k < 200; ++k) {
    const double t = g.Next();
    EXPECT_LT(glm::length(s.Point(t, 0).value() - At(c0, t)), 1e-13);
    EXPECT_LT(glm::length(s.Point(t, 1).value() - At(c1, t)), 1e-13);
    EXPECT_LT(glm::length(s.Point(0, t).value() - At(d0, t)), 1e-13);
    EXPECT_LT(glm::length(s.Point(1, t).value() - At(d1, t)), 1e-13);
    const double u = g.Next(), v = g.Next();
    const Vec3 ref =
        (1 - v) * At(c0, u) + v * At(c1, u) + (1 - u) * At(d0, v) + u * At(d1, v) -
        ((1 - u) * (1 - v) * P00 + u * (1 - v) * P10 + (1 - u) * v * P01 + u * v * P11);
    EXPECT_LT(glm::length(s.Point(u, v).value() - ref), 1e-13);
  }
}

TEST(CoonsPatch, StraightBoundariesGiveTheBilinearSurface) {
  const Vec3 P00(0, 0, 0), P10(2, 0, 1), P01(0, 1, 0.5), P11(2, 3, -1);
  // Boundaries of different degrees (a line elevated to a cubic on one side).
  const BSplineCurve c0 = curves::ElevateDegree(Line(P00, P10), 2).value();
  const BSplineSurface s = CoonsPatch(c0, Line(P01, P11), Line(P00, P01), Line(P10, P11)).value();
  Lcg g;
  for (int k = 0; k < 100; ++k) {
    const double u = g.Next(), v = g.Next();
    const Vec3 ref = (1 - u) * (1 - v) * P00 + u * (1 - v) * P10 + (1 - u) * v * P01 + u * v * P11;
    EXPECT_LT(glm::length(s.Point(u, v).value() - ref), 1e-14);
  }
}

TEST(CoonsPatch, ReportsOpenCornersAndRationalBoundaries) {
  const Vec3 P00(0, 0, 0), P10(1, 0, 0), P01(0, 1, 0), P11(1, 1, 0);
  auto e = CoonsPatch(Line(P00, P10), Line(P01, P11), Line(P00, P01), Line(Vec3(1, 0.1, 0), P11));
  ASSERT_FALSE(e.ok());
  EXPECT_NE(e.error().message().find("corner (1, 0)"), std::string::npos) << e.error().message();
  EXPECT_NE(e.error().message().find("gap 0.1"), std::string::npos) << e.error().message();
  auto arc = curves::CircularArc(Vec3(0.5, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), 0.5, 0, kPi)
                 .value()
                 .Reversed();
  auto r = CoonsPatch(arc, Line(P01, P11), Line(P00, P01), Line(P10, P11));
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message().find("c0 is rational"), std::string::npos);
}

TEST(Loft, ThroughLinesOfABilinearSurfaceIsThatSurface) {
  const Vec3 A0(0, 0, 0), A1(0, 2, 1), B0(3, 0, 1), B1(4, 2, -2);
  std::vector<BSplineCurve> lines;
  const std::vector<double> vs = {0.0, 0.3, 0.55, 1.0};
  for (double v : vs) lines.push_back(Line(A0 + v * (A1 - A0), B0 + v * (B1 - B0)));
  LoftOptions o;
  o.parameters = vs;
  const BSplineSurface s = Loft(lines, o).value();
  EXPECT_EQ(s.DegreeV(), 3);
  Lcg g;
  for (int k = 0; k < 100; ++k) {
    const double u = g.Next(), v = g.Next();
    const Vec3 ref = (1 - u) * (A0 + v * (A1 - A0)) + u * (B0 + v * (B1 - B0));
    EXPECT_LT(glm::length(s.Point(u, v).value() - ref), 1e-13);
  }
  // Two lines: the ruled surface, degree 1 across.
  const BSplineSurface r = RuledSurface(lines[0], lines[3]).value();
  EXPECT_EQ(r.DegreeV(), 1);
  EXPECT_LT(glm::length(r.Point(0.25, 0.5).value() -
                        (0.75 * (A0 + 0.5 * (A1 - A0)) + 0.25 * (B0 + 0.5 * (B1 - B0)))),
            1e-14);
}

TEST(Loft, InterpolatesEverySectionWithAutomaticParameters) {
  Lcg g;
  std::vector<BSplineCurve> sections;
  for (int k = 0; k < 5; ++k) {
    std::vector<Vec3> pts;
    for (int i = 0; i < 4 + k % 2; ++i) pts.push_back(Vec3(i, k + 0.3 * g.Next(), g.Next()));
    std::vector<double> w;
    if (k == 2)
      for (size_t i = 0; i < pts.size(); ++i) w.push_back(0.5 + g.Next());
    sections.push_back(BSplineCurve::CreateClampedUniform(k % 2 ? 2 : 3, pts, w).value());
  }
  const BSplineSurface s = Loft(sections).value();
  EXPECT_TRUE(s.IsRational());
  // The section parameters are where the surface's v knots averaging put them; find each by
  // the closest point of a section point (the loft must contain every section exactly).
  for (const auto& c : sections)
    for (int i = 0; i <= 10; ++i) {
      const Vec3 p = At(c, i / 10.0);
      EXPECT_LT(ClosestPointOn(s, p).value().distance, 1e-10);
    }
}

TEST(Loft, ErrorsNameTheRule) {
  const BSplineCurve l = Line(Vec3(0), Vec3(1, 0, 0));
  const BSplineCurve one[1] = {l};
  EXPECT_NE(Loft(one).error().message().find("at least 2 sections (1)"), std::string::npos);
  const BSplineCurve two[2] = {l, l};
  EXPECT_NE(Loft(two).error().message().find("coincide"), std::string::npos);
  LoftOptions o;
  o.parameters = {0, 0};
  EXPECT_NE(Loft(two, o).error().message().find("not increasing"), std::string::npos);
  o.parameters = {0};
  EXPECT_NE(Loft(two, o).error().message().find("count (1)"), std::string::npos);
  EXPECT_FALSE(Extrude(l, Vec3(0)).ok());
  const std::vector<BSplineCurve> many(kMaxLoftSections + 1, l);
  auto big = Loft(many);
  ASSERT_FALSE(big.ok());
  EXPECT_EQ(big.error().code(), ErrorCode::kLimitExceeded);
  EXPECT_NE(big.error().message().find("2049 sections exceeds the limit of 2048"),
            std::string::npos);
}

TEST(Extrude, IsTheCurvePlusVTimesTheVector) {
  const BSplineCurve c = curves::Circle(Vec3(1, 2, 0), Vec3(0, 0, 1), 0.5).value();
  const Vec3 d(0.1, 0, 2);
  const BSplineSurface s = Extrude(c, d).value();
  Lcg g;
  for (int k = 0; k < 100; ++k) {
    const double u = g.Next(), v = g.Next();
    EXPECT_LT(glm::length(s.Point(u, v).value() - (c.PointAt(u) + v * d)), 1e-14);
  }
}

TEST(Revolution, CircleGivesTheTorusWithItsRadiiAndCurvatures) {
  const double R = 3, r = 1;
  const BSplineCurve circle = curves::Circle(Vec3(R, 0, 0), Vec3(0, 1, 0), r).value();
  const BSplineSurface torus = Revolve(circle, Vec3(0), Vec3(0, 0, 1), 0, 2 * kPi).value();
  Lcg g;
  for (int k = 0; k < 300; ++k) {
    const double u = g.Next(), v = g.Next();
    const Vec3 p = torus.Point(u, v).value();
    EXPECT_NEAR(std::pow(std::hypot(p.x, p.y) - R, 2) + p.z * p.z, r * r, 1e-13);
    // Curvatures from the angle phi of the tube (phi = 0 outside): 1/r along the meridian and
    // cos(phi) / (R + r cos(phi)) along the parallel; K = cos(phi) / (r (R + r cos(phi))).
    const double cosPhi = (std::hypot(p.x, p.y) - R) / r;
    const SurfaceCurvature c = Curvature(torus, u, v).value();
    const double kMeridian = 1 / r, kParallel = cosPhi / (R + r * cosPhi);
    const double hi = std::max(std::abs(c.k1), std::abs(c.k2)),
                 lo = std::min(std::abs(c.k1), std::abs(c.k2));
    EXPECT_NEAR(hi, kMeridian, 1e-10);
    EXPECT_NEAR(lo, std::abs(kParallel), 1e-10);
    EXPECT_NEAR(c.gaussian, kMeridian * kParallel, 1e-10);
    // The meridian direction (of the larger |k|) has no component along the parallel.
    const Vec3 dirMeridian = std::abs(c.k1) > std::abs(c.k2) ? c.dir1 : c.dir2;
    const Vec3 parallel = glm::normalize(Vec3(-p.y, p.x, 0));
    if (std::abs(std::abs(kParallel) - kMeridian) > 1e-3) {
      EXPECT_NEAR(glm::dot(dirMeridian, parallel), 0, 1e-9);
    }
    EXPECT_NEAR(glm::dot(c.dir1, c.dir2), 0, 1e-12);
  }
}

TEST(Revolution, PartialAngleRangeOfALineIsAConePiece) {
  const BSplineCurve l = Line(Vec3(1, 0, 0), Vec3(2, 0, 1));
  const double a0 = 0.3, a1 = 2.0;
  const BSplineSurface s = Revolve(l, Vec3(0), Vec3(0, 0, 1), a0, a1).value();
  Lcg g;
  for (int k = 0; k < 200; ++k) {
    const double u = g.Next(), v = g.Next();
    const Vec3 p = s.Point(u, v).value();
    EXPECT_NEAR(std::hypot(p.x, p.y), 1 + p.z, 1e-14);  // radius grows with height
    const double ang = std::atan2(p.y, p.x);
    EXPECT_GE(ang, a0 - 1e-14);
    EXPECT_LE(ang, a1 + 1e-14);
  }
  const Vec3 start = s.Point(0, 0.5).value();
  EXPECT_LT(glm::length(start - Vec3(1.5 * std::cos(a0), 1.5 * std::sin(a0), 0.5)), 1e-14);
  const Vec3 end = s.Point(1, 1).value();
  EXPECT_LT(glm::length(end - Vec3(2 * std::cos(a1), 2 * std::sin(a1), 1)), 1e-14);
  EXPECT_FALSE(Revolve(l, Vec3(0), Vec3(0), 0, 1).ok());
  EXPECT_NE(Revolve(l, Vec3(0), Vec3(0, 0, 1), 0, 7).error().message().find("exceeds 2 pi"),
            std::string::npos);
  EXPECT_FALSE(Revolve(l, Vec3(0), Vec3(0, 0, 1), 1, 1).ok());
}

}  // namespace
}  // namespace coons::surfaces
