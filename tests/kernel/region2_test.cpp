#include "coons/kernel/region2.h"

#include <gtest/gtest.h>

#include <limits>

namespace coons::kernel {
namespace {

Region2 UnitSquareWithHole() {
  Region2 r;
  r.sanitized = true;
  r.outlines.push_back({{0, 0}, {4, 0}, {4, 4}, {0, 4}});  // CCW, area 16
  r.outlines.push_back({{1, 1}, {1, 2}, {2, 2}, {2, 1}});  // CW hole, area -1
  return r;
}

TEST(Region2, AreaSumsSignedOutlines) {
  const Region2 r = UnitSquareWithHole();
  EXPECT_DOUBLE_EQ(SignedArea(r.outlines[0]), 16.0);
  EXPECT_DOUBLE_EQ(SignedArea(r.outlines[1]), -1.0);
  EXPECT_DOUBLE_EQ(Area(r), 15.0);
  EXPECT_EQ(r.VertexCount(), 8u);
  EXPECT_DOUBLE_EQ(SignedArea({{0, 0}, {1, 1}}), 0.0);
}

TEST(Region2, AreaKeepsDigitsFarFromTheOrigin) {
  // A unit square at 1e8: products of raw coordinates would lose the area's digits.
  Outline2 o{{1e8, 1e8}, {1e8 + 1, 1e8}, {1e8 + 1, 1e8 + 1}, {1e8, 1e8 + 1}};
  EXPECT_DOUBLE_EQ(SignedArea(o), 1.0);
}

TEST(Region2, BoundsAndFinite) {
  const Region2 r = UnitSquareWithHole();
  const AABB b = Bounds(r);
  EXPECT_EQ(b.min, Vec3(0, 0, 0));
  EXPECT_EQ(b.max, Vec3(4, 4, 0));
  EXPECT_TRUE(Bounds(Region2{}).Empty());
  EXPECT_TRUE(IsFinite(r));
  Region2 bad = r;
  bad.outlines[0][2].x = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(IsFinite(bad));
}

TEST(Region2, TransformUsesTheXyPartOfA3dTransform) {
  // translate([1, 2, 3]) rotate([0, 0, 90]) scale([2, 1, 5]): z parts are dropped.
  const Transform xf = Transform::Translate({1, 2, 3}) * Transform::RotateEuler({0, 0, 90}) *
                       Transform::Scale({2, 1, 5});
  const Region2 r = Transformed(UnitSquareWithHole(), xf);
  // (4, 0) -> scale (8, 0) -> rotate (0, 8) -> translate (1, 10).
  EXPECT_EQ(r.outlines[0][1], Vec2(1, 10));
  EXPECT_DOUBLE_EQ(Area(r), 30.0);  // area scales by |det| = 2
  EXPECT_TRUE(r.sanitized);
}

TEST(Region2, MirrorReversesOutlinesSoOrientationSurvives) {
  const Region2 r = Transformed(UnitSquareWithHole(), Transform::Mirror({1, 0, 0}));
  EXPECT_DOUBLE_EQ(SignedArea(r.outlines[0]), 16.0);
  EXPECT_DOUBLE_EQ(SignedArea(r.outlines[1]), -1.0);
  EXPECT_EQ(Bounds(r).min, Vec3(-4, 0, 0));
}

TEST(Region2, SingularTransformEmptiesTheRegion) {
  // scale([1, 0, 1]) flattens the region to a line: nothing is left, as in OpenSCAD.
  EXPECT_TRUE(Transformed(UnitSquareWithHole(), Transform::Scale({1, 0, 1})).Empty());
  // A 3D transform singular only in z keeps the 2D part.
  EXPECT_FALSE(Transformed(UnitSquareWithHole(), Transform::Scale({1, 1, 0})).Empty());
}

}  // namespace
}  // namespace coons::kernel
