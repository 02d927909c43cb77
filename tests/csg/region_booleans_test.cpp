// Sanitize, Combine and Offset (Clipper's grid as OpenSCAD uses it) against analytic areas.
#include "coons/csg/region_booleans.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "coons/csg/evaluate.h"
#include "coons/tessellate/shapes.h"

namespace coons::csg {
namespace {

using kernel::Outline2;
using kernel::Region2;
using kernel::Vec2;

constexpr double kPi = std::numbers::pi;
// One grid step (OpenSCAD's 2^-16): truncation moves a vertex by less than this on each axis.
constexpr double kStep = 1.0 / 65536.0;

Region2 Square(double a, Vec2 at = {0, 0}) {
  Region2 r = tessellate::SquareRegion({a, a}, false);
  for (Vec2& p : r.outlines[0]) p += at;
  return r;
}

Region2 Centered(double a) { return tessellate::SquareRegion({a, a}, true); }

// Area of a regular n-gon inscribed in radius r.
double NGonArea(int n, double r) { return 0.5 * n * r * r * std::sin(2 * kPi / n); }

void ExpectSanitized(const Region2& r) {
  EXPECT_TRUE(r.sanitized);
  for (const Outline2& o : r.outlines) EXPECT_GE(o.size(), 3u);
}

TEST(RegionBooleans, SquareMinusCircle) {
  const int n = 24;
  Region2 circle = tessellate::CircleRegion(3, {.fn = n});
  auto r = Combine(BooleanOp::kDifference, {Centered(10), circle});
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  ExpectSanitized(*r);
  ASSERT_EQ(r->outlines.size(), 2u);
  EXPECT_GT(kernel::SignedArea(r->outlines[0]), 0.0);  // outer CCW
  EXPECT_LT(kernel::SignedArea(r->outlines[1]), 0.0);  // hole CW
  EXPECT_EQ(r->outlines[1].size(), std::size_t(n));
  // Truncation toward zero moves each circle vertex inward by at most a step per axis.
  EXPECT_NEAR(kernel::Area(*r), 100.0 - NGonArea(n, 3), 2 * kPi * 3 * 2 * kStep);
}

TEST(RegionBooleans, DifferenceSubtractsTheUnionOfTheLaterOperands) {
  // Two overlapping 4 x 4 squares inside a 10 x 10 one: 10^2 - (16 + 16 - 2 * 2).
  auto r = Combine(BooleanOp::kDifference, {Square(10), Square(4, {1, 1}), Square(4, {3, 3})});
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  EXPECT_DOUBLE_EQ(kernel::Area(*r), 100.0 - 28.0);
  EXPECT_EQ(r->outlines.size(), 2u);
}

TEST(RegionBooleans, IntersectionOfThree) {
  auto r = Combine(BooleanOp::kIntersection, {Square(10), Square(10, {4, 2}), Square(10, {-1, 5})});
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  // x in [4, 9], y in [5, 10].
  EXPECT_DOUBLE_EQ(kernel::Area(*r), 25.0);
  const kernel::AABB box = kernel::Bounds(*r);
  EXPECT_EQ(box.min, kernel::Vec3(4, 5, 0));
  EXPECT_EQ(box.max, kernel::Vec3(9, 10, 0));
  auto none = Combine(BooleanOp::kIntersection, {Square(1), Square(1, {5, 5})});
  ASSERT_TRUE(none.ok());
  EXPECT_TRUE(none->Empty());
}

TEST(RegionBooleans, TouchingSquaresMergeAlongAnEdgeAndStaySeparateAtACorner) {
  auto edge = Combine(BooleanOp::kUnion, {Square(5), Square(5, {5, 0})});
  ASSERT_TRUE(edge.ok());
  ASSERT_EQ(edge->outlines.size(), 1u);
  EXPECT_EQ(edge->outlines[0].size(), 4u);  // the shared edge's collinear vertices go
  EXPECT_DOUBLE_EQ(kernel::Area(*edge), 50.0);
  auto corner = Combine(BooleanOp::kUnion, {Square(5), Square(5, {5, 5})});
  ASSERT_TRUE(corner.ok());
  EXPECT_EQ(corner->outlines.size(), 2u);
  EXPECT_DOUBLE_EQ(kernel::Area(*corner), 50.0);
}

TEST(RegionBooleans, NestedHoles) {
  auto inner = Combine(BooleanOp::kDifference, {Centered(10), Centered(4)});
  ASSERT_TRUE(inner.ok());
  auto middle = Combine(BooleanOp::kDifference, {Centered(20), *inner});
  ASSERT_TRUE(middle.ok());
  auto r = Combine(BooleanOp::kDifference, {Centered(30), *middle});
  ASSERT_TRUE(r.ok());
  ExpectSanitized(*r);
  ASSERT_EQ(r->outlines.size(), 4u);
  EXPECT_DOUBLE_EQ(kernel::Area(*r), 900.0 - 400.0 + 100.0 - 16.0);
  int outer = 0, holes = 0;
  for (const Outline2& o : r->outlines) (kernel::SignedArea(o) > 0 ? outer : holes)++;
  EXPECT_EQ(outer, 2);
  EXPECT_EQ(holes, 2);
}

TEST(RegionBooleans, EvenOddReadsASelfOverlappingPolygon) {
  // Two 10 x 10 squares overlapping in 5 x 5, both counter-clockwise, in one polygon.
  Region2 twice = tessellate::PolygonRegion(
      {{0, 0}, {10, 0}, {10, 10}, {0, 10}, {5, 5}, {15, 5}, {15, 15}, {5, 15}},
      {{0, 1, 2, 3}, {4, 5, 6, 7}});
  ASSERT_FALSE(twice.sanitized);
  auto evenOdd = Sanitize(twice, FillRule::kEvenOdd);
  ASSERT_TRUE(evenOdd.ok());
  ExpectSanitized(*evenOdd);
  EXPECT_DOUBLE_EQ(kernel::Area(*evenOdd), 200.0 - 2 * 25.0);
  auto nonZero = Sanitize(twice, FillRule::kNonZero);
  ASSERT_TRUE(nonZero.ok());
  EXPECT_DOUBLE_EQ(kernel::Area(*nonZero), 200.0 - 25.0);
  // The same polygon as an operand of a union is read by the even-odd rule.
  auto u = Combine(BooleanOp::kUnion, {twice, Square(1, {20, 20})});
  ASSERT_TRUE(u.ok());
  EXPECT_DOUBLE_EQ(kernel::Area(*u), 151.0);
  // A clockwise square is a region too under even-odd, none under the positive rule.
  Region2 cw = Square(2);
  std::reverse(cw.outlines[0].begin(), cw.outlines[0].end());
  cw.sanitized = false;
  EXPECT_DOUBLE_EQ(kernel::Area(*Sanitize(cw, FillRule::kEvenOdd)), 4.0);
  EXPECT_TRUE(Sanitize(cw, FillRule::kPositive)->Empty());
}

TEST(RegionBooleans, PentagramHasAHoleUnderEvenOdd) {
  Region2 star = tessellate::PolygonRegion({{0, 10}, {6, -8}, {-9.5, 3}, {9.5, 3}, {-6, -8}}, {});
  auto r = Sanitize(star);
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r->outlines.size(), 2u);
  EXPECT_EQ(r->VertexCount(), 15u);
}

TEST(RegionBooleans, OffsetRoundOfASquare) {
  const double a = 10, radius = 2;
  for (double fn : {0.0, 8.0, 32.0}) {
    SCOPED_TRACE(fn);
    const tessellate::Fragments f{.fn = fn};
    auto r = Offset(Square(a), radius, OffsetJoin::kRound, f);
    ASSERT_TRUE(r.ok()) << r.error().ToString();
    ExpectSanitized(*r);
    ASSERT_EQ(r->outlines.size(), 1u);
    // The arcs are inscribed in the radius: at most the exact a^2 + 4ar + pi r^2, at least
    // what the circle's fragments flatten it to, less the grid's truncation.
    const int n = tessellate::FragmentCount(radius, f);
    const double area = kernel::Area(*r);
    const double slack = 4 * (a + 2 * radius) * kStep;
    EXPECT_LE(area, a * a + 4 * a * radius + kPi * radius * radius + slack);
    EXPECT_GE(area, a * a + 4 * a * radius + NGonArea(n, radius) - slack);
    const kernel::AABB box = kernel::Bounds(*r);
    EXPECT_NEAR(box.min.x, -radius, kStep);
    EXPECT_NEAR(box.max.y, a + radius, kStep);
  }
}

TEST(RegionBooleans, OffsetDeltaAndChamferOfASquare) {
  const double a = 10, d = 2;
  auto miter = Offset(Square(a), d, OffsetJoin::kMiter);
  ASSERT_TRUE(miter.ok());
  EXPECT_DOUBLE_EQ(kernel::Area(*miter), (a + 2 * d) * (a + 2 * d));
  EXPECT_EQ(miter->VertexCount(), 4u);
  auto shrunk = Offset(Square(a), -d, OffsetJoin::kMiter);
  ASSERT_TRUE(shrunk.ok());
  EXPECT_DOUBLE_EQ(kernel::Area(*shrunk), (a - 2 * d) * (a - 2 * d));
  // Clipper's square join cuts each corner at distance d from it, across the bisector: a
  // right isosceles triangle of height (sqrt 2 - 1) d comes off the mitred corner.
  auto chamfer = Offset(Square(a), d, OffsetJoin::kChamfer);
  ASSERT_TRUE(chamfer.ok());
  EXPECT_EQ(chamfer->VertexCount(), 8u);
  const double h = (std::numbers::sqrt2 - 1) * d;
  EXPECT_NEAR(kernel::Area(*chamfer), (a + 2 * d) * (a + 2 * d) - 4 * h * h,
              8 * (a + 2 * d) * kStep);
  auto gone = Offset(Square(a), -a, OffsetJoin::kRound);
  ASSERT_TRUE(gone.ok());
  EXPECT_TRUE(gone->Empty());
}

TEST(RegionBooleans, OffsetKeepsHoles) {
  auto frame = Combine(BooleanOp::kDifference, {Centered(20), Centered(10)});
  ASSERT_TRUE(frame.ok());
  auto r = Offset(*frame, 1, OffsetJoin::kMiter);
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r->outlines.size(), 2u);
  EXPECT_DOUBLE_EQ(kernel::Area(*r), 22.0 * 22.0 - 8.0 * 8.0);
}

TEST(RegionBooleans, CoordinatesOnTheGridAreTruncatedTowardZero) {
  Region2 r = Square(1, {0.3 * kStep, -0.7 * kStep});
  r.sanitized = false;
  auto s = Sanitize(r);
  ASSERT_TRUE(s.ok());
  const kernel::AABB box = kernel::Bounds(*s);
  EXPECT_EQ(box.min.x, 0.0);
  EXPECT_EQ(box.min.y, 0.0);  // -0.7 steps truncates to 0
  EXPECT_EQ(box.max.y, 1.0 - kStep);
}

TEST(RegionBooleans, BadCoordinatesAreLocatedErrors) {
  Region2 nan = Square(1);
  nan.outlines[0][2].y = std::numeric_limits<double>::quiet_NaN();
  auto a = Sanitize(nan);
  ASSERT_FALSE(a.ok());
  EXPECT_EQ(a.error().code(), ErrorCode::kInvalidArgument);
  EXPECT_NE(a.error().message().find("outline 0 vertex 2: y = nan is not finite"),
            std::string::npos)
      << a.error().message();
  Region2 far = Square(1, {0, 1e14});
  auto b = Combine(BooleanOp::kUnion, {Square(1), far});
  ASSERT_FALSE(b.ok());
  EXPECT_EQ(b.error().code(), ErrorCode::kInvalidArgument);
  EXPECT_NE(b.error().ToString().find("beyond the 2D grid's range"), std::string::npos)
      << b.error().ToString();
  EXPECT_NE(b.error().ToString().find("operand 1"), std::string::npos) << b.error().ToString();
  auto c = Offset(Square(1), 1e14, OffsetJoin::kRound);
  ASSERT_FALSE(c.ok());
  EXPECT_EQ(c.error().code(), ErrorCode::kInvalidArgument);
  auto d = Offset(Square(1), std::numeric_limits<double>::infinity(), OffsetJoin::kMiter);
  ASSERT_FALSE(d.ok());
  EXPECT_EQ(d.error().code(), ErrorCode::kInvalidArgument);
  // A needle's mitre reaches a million times the offset, past the grid.
  Region2 needle{{{{0, 0}, {1000, 0}, {0, 0.004}}}, true};
  auto f = Offset(needle, 1.5e8, OffsetJoin::kMiter);
  ASSERT_FALSE(f.ok());
  EXPECT_EQ(f.error().code(), ErrorCode::kInvalidArgument) << f.error().ToString();
  EXPECT_NE(f.error().message().find("beyond the 2D grid's range"), std::string::npos)
      << f.error().message();
  // The largest coordinates the grid holds still work.
  auto e = Sanitize(Square(1, {7e13, -7e13}));
  ASSERT_TRUE(e.ok()) << e.error().ToString();
  EXPECT_EQ(e->outlines.size(), 1u);
}

TEST(RegionBooleans, TransformsAndMirrorsKeepOrientation) {
  // An L of area 51 with a 2 x 2 square hole cut from its corner block, mirrored in x,
  // rotated and scaled by (2, 0.5): area 51 - 4 (scale's determinant 1), still CCW outside.
  NodePtr ell =
      Shape(tessellate::PolygonRegion({{0, 0}, {10, 0}, {10, 3}, {3, 3}, {3, 10}, {0, 10}}, {}),
            "polygon");
  NodePtr holed = Difference({ell, Shape(Square(2, {0.5, 0.5}), "square")});
  for (const NodePtr& n :
       {Mirror({1, 0, 0}, {holed}), Mirror({1, 1, 0}, {holed}),
        Rotate({0, 0, 30}, {Scale({2, 0.5, 1}, {Mirror({0, 1, 0}, {holed})})})}) {
    auto r = EvaluateShape(n);
    ASSERT_TRUE(r.ok()) << r.error().ToString();
    ASSERT_EQ(r->region.outlines.size(), 2u);
    EXPECT_GT(kernel::SignedArea(r->region.outlines[0]), 0.0);
    EXPECT_LT(kernel::SignedArea(r->region.outlines[1]), 0.0);
    // The transform reaches the leaves before the grid: a rotated vertex is truncated by less
    // than a step per axis.
    EXPECT_NEAR(kernel::Area(r->region), 47.0, 2 * 80 * kStep);
  }
  auto m = EvaluateShape(Mirror({1, 0, 0}, {holed}));
  ASSERT_TRUE(m.ok());
  EXPECT_EQ(kernel::Bounds(m->region).min, kernel::Vec3(-10, 0, 0));
  EXPECT_EQ(kernel::Bounds(m->region).max, kernel::Vec3(0, 10, 0));
}

TEST(RegionBooleans, NoOperandsAndOneOperand) {
  auto none = Combine(BooleanOp::kUnion, {});
  ASSERT_TRUE(none.ok());
  EXPECT_TRUE(none->Empty());
  const Region2 sq = Square(3);
  auto one = Combine(BooleanOp::kDifference, {sq});
  ASSERT_TRUE(one.ok());
  EXPECT_EQ(*one, sq);
}

}  // namespace
}  // namespace coons::csg
