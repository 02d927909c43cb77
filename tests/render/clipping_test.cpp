#include "coons/render/clipping.h"

#include <gtest/gtest.h>

namespace coons::render {
namespace {

ClipVertex V(double x, double y, double z, double w, double attr = 0.0) {
  ClipVertex v;
  v.position = {x, y, z, w};
  v.attributes[0] = attr;
  return v;
}

TEST(Clipping, InsideTriangleIsUnchanged) {
  const std::vector<ClipVertex> tri = {V(0, 0, 0.5, 1), V(0.5, 0, 0.5, 1), V(0, 0.5, 0.5, 1)};
  const auto out = ClipPolygonToFrustum(tri, 1);
  ASSERT_EQ(out.size(), 3u);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(out[i].position, tri[i].position);
}

TEST(Clipping, OutsideTriangleIsEmpty) {
  const std::vector<ClipVertex> tri = {V(2, 0, 0.5, 1), V(3, 0, 0.5, 1), V(2, 0.5, 0.5, 1)};
  EXPECT_TRUE(ClipPolygonToFrustum(tri, 0).empty());
  EXPECT_NE(OutCode(tri[0].position) & OutCode(tri[1].position) & OutCode(tri[2].position), 0u);
}

TEST(Clipping, TriangleCrossingNearPlaneBecomesQuadWithInterpolatedAttributes) {
  // Near plane is z = w. Vertex 0 lies in front of it (z > w): both edges from it are cut
  // halfway (z - w goes from 1 to -1... ), giving a quad.
  const std::vector<ClipVertex> tri = {V(0, 0, 2, 1, 10.0), V(0.5, 0, 0, 1, 0.0),
                                       V(0, 0.5, 0, 1, 0.0)};
  const auto out = ClipPolygonToFrustum(tri, 1);
  ASSERT_EQ(out.size(), 4u);
  for (const auto& v : out) EXPECT_GE(PlaneDistance(ClipPlane::kNear, v.position), -1e-12);
  // Cut points: t = 0.5 along 0->1 and 2->0, z = 1, attr = 5.
  int cuts = 0;
  for (const auto& v : out) {
    if (std::abs(v.position.z - 1.0) < 1e-12) {
      ++cuts;
      EXPECT_NEAR(v.attributes[0], 5.0, 1e-12);
    }
  }
  EXPECT_EQ(cuts, 2);
  // Vertex 0 is outside: the first output is the cut on edge 0->1, at x = 0.25.
  EXPECT_NEAR(out[0].position.x, 0.25, 1e-12);
}

TEST(Clipping, TriangleCrossingSeveralPlanes) {
  // A big triangle covering the whole view square in x, y: clipped to the square's part
  // inside the triangle. The triangle (-3,-3), (3,-3), (0, 3) at w = 1 contains the square
  // [-1,1]^2 except two corners cut by its slanted edges.
  const std::vector<ClipVertex> tri = {V(-3, -3, 0.5, 1), V(3, -3, 0.5, 1), V(0, 3, 0.5, 1)};
  const auto out = ClipPolygonToFrustum(tri, 0);
  // Slanted edge from (3,-3) to (0,3): x = 3 - (y + 3) / 2. At y = 1, x = 1: passes through
  // the corner (1, 1) exactly; likewise (-1, 1). So the result is the full square.
  ASSERT_GE(out.size(), 4u);
  double area = 0.0;
  for (std::size_t i = 0; i < out.size(); ++i) {
    const auto& a = out[i].position;
    const auto& b = out[(i + 1) % out.size()].position;
    area += a.x * b.y - b.x * a.y;
    EXPECT_LE(std::abs(a.x), 1.0 + 1e-12);
    EXPECT_LE(std::abs(a.y), 1.0 + 1e-12);
  }
  EXPECT_NEAR(0.5 * area, 4.0, 1e-9);
}

TEST(Clipping, CornersCutByTwoPlanes) {
  // A triangle sticking out over the right and top planes: (0,0), (2,0), (0,2).
  const std::vector<ClipVertex> tri = {V(0, 0, 0.5, 1), V(2, 0, 0.5, 1), V(0, 2, 0.5, 1)};
  const auto out = ClipPolygonToFrustum(tri, 0);
  // Inside [-1,1]^2 and x + y <= 2: the unit square [0,1]^2 (its corner (1,1) is on the edge).
  ASSERT_GE(out.size(), 4u);
  double area = 0.0;
  for (std::size_t i = 0; i < out.size(); ++i) {
    const auto& a = out[i].position;
    const auto& b = out[(i + 1) % out.size()].position;
    area += a.x * b.y - b.x * a.y;
  }
  EXPECT_NEAR(0.5 * area, 1.0, 1e-12);
  // (0,0), (1.5,0), (0,1.5): cut by x = 1 and y = 1 into a pentagon.
  const std::vector<ClipVertex> big = {V(0, 0, 0.5, 1), V(1.5, 0, 0.5, 1), V(0, 1.5, 0.5, 1)};
  const auto pent = ClipPolygonToFrustum(big, 0);
  EXPECT_EQ(pent.size(), 5u);
  double a2 = 0.0;
  for (std::size_t i = 0; i < pent.size(); ++i) {
    const auto& a = pent[i].position;
    const auto& b = pent[(i + 1) % pent.size()].position;
    a2 += a.x * b.y - b.x * a.y;
  }
  EXPECT_NEAR(0.5 * a2, 1.0 - 0.125, 1e-12);  // Unit square minus the corner triangle.
}

TEST(Clipping, SharedEdgeIsCutAtTheSamePoint) {
  const ClipVertex a = V(-0.5, 0, 0.5, 1), b = V(3, 0.2, 0.5, 1);
  const auto p = ClipPolygonToFrustum({a, b, V(0, 0.5, 0.5, 1)}, 0);
  const auto q = ClipPolygonToFrustum({b, a, V(0, -0.5, 0.5, 1)}, 0);
  int shared = 0;
  for (const auto& u : p)
    for (const auto& v : q)
      if (u.position == v.position && std::abs(u.position.x - 1.0) < 1e-12) ++shared;
  EXPECT_EQ(shared, 1);
}

TEST(Clipping, LiangBarsky) {
  double t0, t1;
  ASSERT_TRUE(ClipSegmentLiangBarsky({-1, 0.5}, {3, 0.5}, 0, 0, 2, 1, t0, t1));
  EXPECT_DOUBLE_EQ(t0, 0.25);
  EXPECT_DOUBLE_EQ(t1, 0.75);
  EXPECT_FALSE(ClipSegmentLiangBarsky({-1, 2}, {3, 2}, 0, 0, 2, 1, t0, t1));
  ASSERT_TRUE(ClipSegmentLiangBarsky({0.5, 0.5}, {1, 1}, 0, 0, 2, 2, t0, t1));
  EXPECT_EQ(t0, 0.0);
  EXPECT_EQ(t1, 1.0);
}

}  // namespace
}  // namespace coons::render
