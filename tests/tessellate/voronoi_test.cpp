// Voronoi cells clipped to a box: the box tiled exactly, each sample point in the cell of its
// nearest site (found by brute force), lattice cells as unit squares.
#include "coons/tessellate/voronoi.h"

#include <gtest/gtest.h>

#include <random>

#include "coons/kernel/predicates.h"

namespace coons::tessellate {
namespace {

using kernel::Vec2;

kernel::AABB Box(double x0, double y0, double x1, double y1) {
  kernel::AABB b;
  b.Extend({x0, y0, 0});
  b.Extend({x1, y1, 0});
  return b;
}

bool InConvex(const kernel::Outline2& poly, const Vec2& p, double slack) {
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2 a = poly[i], b = poly[(i + 1) % poly.size()];
    const Vec2 e = b - a;
    if (e.x * (p.y - a.y) - e.y * (p.x - a.x) < -slack * glm::length(e)) return false;
  }
  return true;
}

TEST(Voronoi, LatticeCellsAreUnitSquares) {
  std::vector<Vec2> pts;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) pts.push_back({double(i), double(j)});
  auto v = Voronoi(pts, Box(-0.5, -0.5, 4.5, 4.5));
  ASSERT_TRUE(v.ok()) << v.error().ToString();
  for (std::size_t i = 0; i < pts.size(); ++i) {
    ASSERT_GE(v->cells[i].size(), 4u);
    EXPECT_NEAR(kernel::SignedArea(v->cells[i]), 1.0, 1e-12) << i;
    EXPECT_TRUE(InConvex(v->cells[i], pts[i], 0.0));
  }
}

TEST(Voronoi, CellsTileTheBoxAndHoldTheirNearestPoints) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 10.0);
  std::vector<Vec2> pts(400);
  for (Vec2& p : pts) p = {u(rng), u(rng)};
  pts.push_back(pts[7]);  // a duplicate shares the first one's cell
  auto v = Voronoi(pts, Box(-1, -2, 11, 12));
  ASSERT_TRUE(v.ok());
  double area = 0;
  for (const auto& c : v->cells) area += kernel::SignedArea(c);
  EXPECT_NEAR(area, 12.0 * 14.0, 1e-9);
  EXPECT_TRUE(v->cells.back().empty());
  std::uniform_real_distribution<double> bx(-1, 11), by(-2, 12);
  for (int s = 0; s < 2000; ++s) {
    const Vec2 q{bx(rng), by(rng)};
    std::size_t best = 0;
    for (std::size_t i = 1; i + 1 < pts.size(); ++i)
      if (glm::distance(q, pts[i]) < glm::distance(q, pts[best])) best = i;
    EXPECT_TRUE(InConvex(v->cells[best], q, 1e-9)) << s;
  }
}

TEST(Voronoi, CollinearSitesMakeStrips) {
  const std::vector<Vec2> pts{{0, 0}, {2, 0}, {1, 0}, {5, 0}};
  auto v = Voronoi(pts, Box(-1, -1, 6, 1));
  ASSERT_TRUE(v.ok());
  EXPECT_NEAR(kernel::SignedArea(v->cells[0]), 1.5 * 2, 1e-12);   // x in [-1, 0.5]
  EXPECT_NEAR(kernel::SignedArea(v->cells[2]), 1.0 * 2, 1e-12);   // [0.5, 1.5]
  EXPECT_NEAR(kernel::SignedArea(v->cells[1]), 2.0 * 2, 1e-12);   // [1.5, 3.5]
  EXPECT_NEAR(kernel::SignedArea(v->cells[3]), 2.5 * 2, 1e-12);   // [3.5, 6]
}

TEST(Voronoi, BadBoxIsAnError) {
  auto v = Voronoi(std::vector<Vec2>{{0, 0}}, kernel::AABB{});
  ASSERT_FALSE(v.ok());
  EXPECT_EQ(v.error().code(), ErrorCode::kInvalidArgument);
}

}  // namespace
}  // namespace coons::tessellate
