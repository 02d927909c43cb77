// minkowski() of 2D children: areas of sums of convex and non-convex regions (mixed areas),
// holes, translations, and the grid's limits.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "coons/csg/evaluate.h"
#include "coons/tessellate/shapes.h"

namespace coons::csg {
namespace {

using kernel::Region2;
using kernel::Vec2;

NodePtr Leaf(Region2 r) { return Shape(std::move(r), "polygon"); }
NodePtr Square(double w, double h, Vec2 at = {0, 0}) {
  return Translate({at.x, at.y, 0}, {Shape(tessellate::SquareRegion({w, h}, false), "square")});
}
NodePtr Minkowski(std::vector<NodePtr> children) {
  return MakeNode(MinkowskiNode{std::move(children)});
}

Result<Region2> Eval(const NodePtr& n) {
  auto r = EvaluateShape(n);
  if (!r.ok()) return std::move(r).error();
  return r->region;
}

TEST(RegionMinkowski, RectanglesAddTheirSizesAndPositions) {
  auto r = Eval(Minkowski({Square(3, 2, {1, 1}), Square(1, 4, {-2, 5})}));
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  EXPECT_TRUE(r->sanitized);
  ASSERT_EQ(r->outlines.size(), 1u);
  EXPECT_EQ(r->outlines[0].size(), 4u);
  EXPECT_DOUBLE_EQ(kernel::Area(*r), 4.0 * 6.0);
  EXPECT_EQ(kernel::Bounds(*r).min, kernel::Vec3(-1, 6, 0));
  EXPECT_EQ(kernel::Bounds(*r).max, kernel::Vec3(3, 12, 0));
}

TEST(RegionMinkowski, ATranslationAroundTheSumMovesItOnce) {
  auto r = Eval(Translate({5, 0, 0}, {Minkowski({Square(1, 1), Square(1, 1)})}));
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  EXPECT_EQ(kernel::Bounds(*r).min, kernel::Vec3(5, 0, 0));
  EXPECT_EQ(kernel::Bounds(*r).max, kernel::Vec3(7, 2, 0));
}

TEST(RegionMinkowski, SquarePlusPolygonalCircle) {
  // Convex P + Q: A(P) + A(Q) + 2 V(P, Q); for an axis-aligned a x a square and a 16-gon of
  // radius r with vertices on the axes the mixed term is a times the 16-gon's widths, 2r each.
  const double a = 10, r = 2;
  const int n = 16;
  auto s = Eval(Minkowski({Square(a, a), Leaf(tessellate::CircleRegion(r, {.fn = n}))}));
  ASSERT_TRUE(s.ok()) << s.error().ToString();
  ASSERT_EQ(s->outlines.size(), 1u);
  EXPECT_EQ(s->outlines[0].size(), std::size_t(n + 4));
  const double ngon = 0.5 * n * r * r * std::sin(2 * std::numbers::pi / n);
  // Each 16-gon vertex is truncated onto the grid: less than a step per axis.
  EXPECT_NEAR(kernel::Area(*s), a * a + 4 * a * r + ngon, 4 * (a + 2 * r) / 65536.0);
}

TEST(RegionMinkowski, NonConvexAndHoledOperands) {
  // An L (10 x 10 less 7 x 7 at the corner) plus a 1 x 1 square: the L grows by one in x
  // and y, to an L of 11 x 11 less 7 x 7.
  Region2 ell = tessellate::PolygonRegion({{0, 0}, {10, 0}, {10, 3}, {3, 3}, {3, 10}, {0, 10}}, {});
  auto l = Eval(Minkowski({Leaf(ell), Square(1, 1)}));
  ASSERT_TRUE(l.ok()) << l.error().ToString();
  ASSERT_EQ(l->outlines.size(), 1u);
  EXPECT_DOUBLE_EQ(kernel::Area(*l), 121.0 - 49.0);
  // A 20-wide frame with a 12-wide hole plus a centred 2 x 2 square: 22 outside, 10 inside.
  NodePtr frame = Difference({Square(20, 20, {-10, -10}), Square(12, 12, {-6, -6})});
  auto f = Eval(Minkowski({frame, Square(2, 2, {-1, -1})}));
  ASSERT_TRUE(f.ok()) << f.error().ToString();
  ASSERT_EQ(f->outlines.size(), 2u);
  EXPECT_DOUBLE_EQ(kernel::Area(*f), 22.0 * 22.0 - 10.0 * 10.0);
  // A hole narrower than the other operand closes.
  auto closed = Eval(Minkowski({frame, Square(14, 14, {-7, -7})}));
  ASSERT_TRUE(closed.ok());
  EXPECT_EQ(closed->outlines.size(), 1u);
  EXPECT_DOUBLE_EQ(kernel::Area(*closed), 34.0 * 34.0);
}

TEST(RegionMinkowski, NonConvexPairsAgreeWithTheUnionOverAConvexSplit) {
  // A+(B1 u B2) = (A+B1) u (A+B2): with B an L of two rectangles, the left side sums two
  // non-convex operands (swept quadrilaterals), the right side convex ones (swept edges).
  std::vector<Vec2> gear;
  for (int i = 0; i < 60; ++i) {
    const double a = i * std::numbers::pi / 30, r = i % 2 ? 9 : 10;
    gear.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  Region2 ell = tessellate::PolygonRegion({{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 2}, {0, 2}}, {});
  auto whole = Eval(Minkowski({Leaf(tessellate::PolygonRegion(gear, {})), Leaf(ell)}));
  ASSERT_TRUE(whole.ok()) << whole.error().ToString();
  auto split = Eval(Union({Minkowski({Leaf(tessellate::PolygonRegion(gear, {})), Square(3, 1)}),
                           Minkowski({Leaf(tessellate::PolygonRegion(gear, {})), Square(1, 2)})}));
  ASSERT_TRUE(split.ok()) << split.error().ToString();
  EXPECT_EQ(whole->outlines.size(), split->outlines.size());
  EXPECT_NEAR(kernel::Area(*whole), kernel::Area(*split), 1e-6);
  EXPECT_EQ(kernel::Bounds(*whole).min, kernel::Bounds(*split).min);
  EXPECT_EQ(kernel::Bounds(*whole).max, kernel::Bounds(*split).max);
}

TEST(RegionMinkowski, ThreeOperandsAndDegenerateCounts) {
  auto three = Eval(Minkowski({Square(1, 1), Square(2, 1), Square(1, 3)}));
  ASSERT_TRUE(three.ok());
  EXPECT_DOUBLE_EQ(kernel::Area(*three), 4.0 * 5.0);
  auto one = Eval(Minkowski({Square(2, 3)}));
  ASSERT_TRUE(one.ok());
  EXPECT_DOUBLE_EQ(kernel::Area(*one), 6.0);
  auto none = Eval(Minkowski({}));
  ASSERT_TRUE(none.ok());
  EXPECT_TRUE(none->Empty());
  auto withEmpty = Eval(Minkowski({Square(2, 3), Leaf(Region2{})}));
  ASSERT_TRUE(withEmpty.ok());
  EXPECT_TRUE(withEmpty->Empty());
}

TEST(RegionMinkowski, SumsBeyondTheGridAreInvalidArguments) {
  auto r = Eval(Minkowski({Square(1, 1, {4e13, 0}), Square(1, 1, {4e13, 0})}));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code(), ErrorCode::kInvalidArgument);
  EXPECT_NE(r.error().message().find("beyond the 2D grid's range"), std::string::npos)
      << r.error().message();
}

}  // namespace
}  // namespace coons::csg
