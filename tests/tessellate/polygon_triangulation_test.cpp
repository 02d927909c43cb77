#include "coons/tessellate/polygon_triangulation.h"

#include <gtest/gtest.h>

#include <cmath>

namespace coons::tessellate {
namespace {

using kernel::Vec3;

double SignedAreaZ(const std::vector<Vec3>& p, const std::vector<kernel::Triangle>& tris) {
  double a = 0;
  for (const auto& t : tris) a += 0.5 * glm::cross(p[t[1]] - p[t[0]], p[t[2]] - p[t[0]]).z;
  return a;
}

TEST(PolygonTriangulation, ConvexSquareKeepsWinding) {
  std::vector<Vec3> p = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  auto tris = TriangulatePolygon(p, {0, 1, 2, 3});
  ASSERT_EQ(tris.size(), 2u);
  EXPECT_DOUBLE_EQ(SignedAreaZ(p, tris), 1.0);
  auto rev = TriangulatePolygon(p, {3, 2, 1, 0});
  EXPECT_DOUBLE_EQ(SignedAreaZ(p, rev), -1.0);
}

TEST(PolygonTriangulation, ConcaveCombHasExactArea) {
  // A comb: 4 teeth of width 1 and height 2 on a base of height 1.
  std::vector<Vec3> p;
  p.emplace_back(0, 0, 0);
  p.emplace_back(7, 0, 0);
  for (int t = 3; t >= 0; --t) {
    p.emplace_back(2 * t + 1, 3, 0);
    p.emplace_back(2 * t, 3, 0);
    if (t > 0) {
      p.emplace_back(2 * t, 1, 0);
      p.emplace_back(2 * t - 1, 1, 0);
    }
  }
  std::vector<std::uint32_t> loop;
  for (std::uint32_t i = 0; i < p.size(); ++i) loop.push_back(i);
  auto tris = TriangulatePolygon(p, loop);
  EXPECT_EQ(tris.size(), p.size() - 2);
  EXPECT_DOUBLE_EQ(SignedAreaZ(p, tris), 7.0 + 4 * 2.0);
  for (const auto& t : tris) EXPECT_GT(glm::cross(p[t[1]] - p[t[0]], p[t[2]] - p[t[0]]).z, 0.0);
}

TEST(PolygonTriangulation, CollinearVertexIsKept) {
  // A triangle with a midpoint on one edge: the midpoint must stay a vertex (no T-junction).
  std::vector<Vec3> p = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {1, 1, 0}};
  auto tris = TriangulatePolygon(p, {0, 1, 2, 3});
  ASSERT_EQ(tris.size(), 2u);
  bool usesMid = false;
  for (const auto& t : tris)
    for (auto v : t) usesMid |= v == 1;
  EXPECT_TRUE(usesMid);
  EXPECT_DOUBLE_EQ(SignedAreaZ(p, tris), 1.0);
}

TEST(PolygonTriangulation, VerticalPolygonAndDuplicates) {
  std::vector<Vec3> p = {{0, 0, 0}, {0, 1, 0}, {0, 1, 1}, {0, 0, 1}};
  auto tris = TriangulatePolygon(p, {0, 1, 1, 2, 3, 0});
  EXPECT_EQ(tris.size(), 2u);
  EXPECT_TRUE(TriangulatePolygon(p, {0, 1}).empty());
  EXPECT_TRUE(TriangulatePolygon(p, {0, 0, 0}).empty());
}

}  // namespace
}  // namespace coons::tessellate
