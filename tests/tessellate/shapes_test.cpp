#include "coons/tessellate/shapes.h"

#include <gtest/gtest.h>

#include <cmath>

namespace coons::tessellate {
namespace {

TEST(Shapes, SquareCornersAsOpenScadListsThem) {
  const kernel::Region2 r = SquareRegion({3, 2}, false);
  ASSERT_EQ(r.outlines.size(), 1u);
  const kernel::Outline2 expected{{0, 0}, {3, 0}, {3, 2}, {0, 2}};
  EXPECT_EQ(r.outlines[0], expected);
  EXPECT_TRUE(r.sanitized);
  const kernel::Region2 c = SquareRegion({3, 2}, true);
  EXPECT_EQ(c.outlines[0][0], kernel::Vec2(-1.5, -1));
  EXPECT_DOUBLE_EQ(kernel::Area(c), 6.0);
}

TEST(Shapes, DegenerateSquaresAreEmpty) {
  EXPECT_TRUE(SquareRegion({0, 2}, false).Empty());
  EXPECT_TRUE(SquareRegion({-1, 2}, false).Empty());
  EXPECT_TRUE(SquareRegion({NAN, 2}, false).Empty());
}

TEST(Shapes, CircleFollowsTheFragmentRule) {
  // r = 10 with $fa = 12, $fs = 2: ceil(max(min(360/12, 2 pi 10 / 2), 5)) = 30.
  const kernel::Region2 c = CircleRegion(10, Fragments{});
  ASSERT_EQ(c.outlines.size(), 1u);
  ASSERT_EQ(c.outlines[0].size(), 30u);
  // Degree-exact: the 8th point (96 deg) and the 15th (180 deg) as OpenSCAD computes them.
  EXPECT_EQ(c.outlines[0][15], kernel::Vec2(-10, 0));
  EXPECT_EQ(c.outlines[0][0], kernel::Vec2(10, 0));
  // Regular 30-gon area: (n/2) r^2 sin(2 pi / n).
  EXPECT_NEAR(kernel::Area(c), 15.0 * 100.0 * std::sin(2 * M_PI / 30), 1e-9);
  EXPECT_EQ(CircleRegion(1, Fragments{6, 12, 2}).outlines[0].size(), 6u);
  EXPECT_TRUE(CircleRegion(0, Fragments{}).Empty());
}

TEST(Shapes, PolygonPathsSelectOutlines) {
  const std::vector<kernel::Vec2> pts{{0, 0}, {10, 0}, {0, 10}, {1, 1}, {2, 1}, {1, 2}};
  const kernel::Region2 all = PolygonRegion(pts, {});
  ASSERT_EQ(all.outlines.size(), 1u);
  EXPECT_EQ(all.outlines[0].size(), 6u);
  EXPECT_FALSE(all.sanitized);
  const kernel::Region2 two = PolygonRegion(pts, {{0, 1, 2}, {3, 4, 5}, {0, 1}});
  ASSERT_EQ(two.outlines.size(), 2u);  // the two-point path is dropped
  EXPECT_EQ(two.outlines[1][2], kernel::Vec2(1, 2));
}

}  // namespace
}  // namespace coons::tessellate
