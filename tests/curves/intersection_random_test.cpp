// Intersections on random planar curves, checked against dense polylines.

#include <gtest/gtest.h>

#include <cmath>

#include "coons/curves/intersection.h"
#include "test_util.h"

namespace coons::curves {
namespace {

using testing::Lcg;

BSplineCurve RandomPlanar(Lcg& g, int degree, int n) {
  std::vector<Vec2> pts(n);
  for (auto& p : pts) p = Vec2(g.Range(-1, 1), g.Range(-1, 1));
  return BSplineCurve::Create2D(degree, ClampedUniformKnots(degree, n), pts).value();
}

// Proper crossings of two dense polylines (segments that straddle each other).
int PolylineCrossings(const BSplineCurve& a, const BSplineCurve& b, int samples) {
  std::vector<Vec3> pa, pb;
  for (int i = 0; i <= samples; ++i) {
    pa.push_back(a.PointAt(double(i) / samples));
    pb.push_back(b.PointAt(double(i) / samples));
  }
  auto cross = [](const Vec3& o, const Vec3& p, const Vec3& q) {
    return (p.x - o.x) * (q.y - o.y) - (p.y - o.y) * (q.x - o.x);
  };
  int count = 0;
  for (int i = 0; i < samples; ++i)
    for (int j = 0; j < samples; ++j) {
      const double d1 = cross(pa[i], pa[i + 1], pb[j]), d2 = cross(pa[i], pa[i + 1], pb[j + 1]);
      const double d3 = cross(pb[j], pb[j + 1], pa[i]), d4 = cross(pb[j], pb[j + 1], pa[i + 1]);
      if (d1 * d2 < 0 && d3 * d4 < 0) ++count;
    }
  return count;
}

TEST(Intersection, RandomPlanarCurvePairsMatchPolylineCrossings) {
  Lcg g;
  int total = 0;
  for (int k = 0; k < 12; ++k) {
    const BSplineCurve a = RandomPlanar(g, 3, 6), b = RandomPlanar(g, 2, 5);
    const auto hits = IntersectCurves(a, b).value();
    for (const auto& h : hits) {
      EXPECT_LT(glm::length(a.PointAt(h.s) - b.PointAt(h.t)), 1e-9);
    }
    EXPECT_EQ(static_cast<int>(hits.size()), PolylineCrossings(a, b, 600)) << "pair " << k;
    total += static_cast<int>(hits.size());
  }
  EXPECT_GT(total, 5);  // the test exercises real crossings
}

TEST(Intersection, RandomCurvesAgainstPlanesMatchSignChanges) {
  Lcg g;
  for (int k = 0; k < 20; ++k) {
    const BSplineCurve c = testing::RandomCurve(g, 1 + k % 5, 9, k % 2 == 1);
    const Vec3 n = glm::normalize(Vec3(g.Range(-1, 1), g.Range(-1, 1), g.Range(-1, 1)));
    const Vec3 o(g.Range(-0.3, 0.3), g.Range(-0.3, 0.3), g.Range(-0.3, 0.3));
    const auto hits = IntersectPlane(c, o, n).value();
    int changes = 0;
    double prev = glm::dot(n, c.PointAt(0) - o);
    for (int i = 1; i <= 20000; ++i) {
      const double d = glm::dot(n, c.PointAt(i / 20000.0) - o);
      if ((d < 0) != (prev < 0)) ++changes;
      prev = d;
    }
    EXPECT_EQ(static_cast<int>(hits.size()), changes) << k;
    for (const auto& h : hits) EXPECT_NEAR(glm::dot(n, h.point - o), 0, 1e-13);
  }
}

TEST(BSplineCurve, FromHomogeneousRejectsBadWeights) {
  std::vector<Vec4> h{{0, 0, 0, 1}, {1, 1, 0, 0}, {2, 0, 0, 1}};
  auto r = BSplineCurve::FromHomogeneous(2, {0, 0, 0, 1, 1, 1}, h, true);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message(), "weight[1] (0) is not > 0");
  h[1].w = 2;
  auto c = BSplineCurve::FromHomogeneous(2, {0, 0, 0, 1, 1, 1}, h, true).value();
  EXPECT_EQ(c.ControlPoints()[1], Vec3(0.5, 0.5, 0));
  EXPECT_EQ(c.Weight(1), 2.0);
}

}  // namespace
}  // namespace coons::curves
