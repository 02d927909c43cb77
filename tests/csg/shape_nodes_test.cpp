// The 2D node kinds in CSG trees: dimensions, names, structural identity, and how the 3D
// evaluation treats 2D subtrees.
#include <gtest/gtest.h>

#include "coons/csg/evaluate.h"
#include "coons/csg/structural_hash.h"
#include "coons/kernel/mesh_measures.h"
#include "coons/tessellate/shapes.h"

namespace coons::csg {
namespace {

NodePtr Square(double a) { return Shape(tessellate::SquareRegion({a, a}, false), "square"); }

TEST(ShapeNodes, DimensionFollowsTheFirstChildThatHasOne) {
  EXPECT_EQ(DimensionOf(Square(1)), Dimension::k2);
  EXPECT_EQ(DimensionOf(Cube({1, 1, 1})), Dimension::k3);
  EXPECT_EQ(DimensionOf(Union({})), Dimension::kNone);
  EXPECT_EQ(DimensionOf(Union({Union({}), Translate({1, 0, 0}, {Square(1)}), Cube({1, 1, 1})})),
            Dimension::k2);
  EXPECT_EQ(DimensionOf(MakeNode(LinearExtrudeNode{{}, {Square(1)}})), Dimension::k3);
  EXPECT_EQ(DimensionOf(MakeNode(ProjectionNode{false, {Cube({1, 1, 1})}})), Dimension::k2);
  EXPECT_EQ(DimensionOf(MakeNode(HullNode{{Square(1)}})), Dimension::k2);
  EXPECT_EQ(DimensionOf(MakeNode(HullNode{{Cube({1, 1, 1})}})), Dimension::k3);
}

TEST(ShapeNodes, NamesChildrenAndDump) {
  const NodePtr off = MakeNode(OffsetNode{2.0, OffsetJoin::kChamfer, {}, {Square(1)}});
  EXPECT_EQ(off->Name(), "offset");
  EXPECT_FALSE(off->IsLeaf());
  EXPECT_EQ(off->children().size(), 1u);
  EXPECT_TRUE(Square(1)->IsLeaf());
  EXPECT_EQ(Square(1)->Name(), "square");
  EXPECT_EQ(DumpTree(off),
            "offset(delta=2, chamfer=true, $fn=0, $fa=12, $fs=2)\n"
            "  square(outlines=1, vertices=4)\n");
  EXPECT_EQ(CountNodes(off), 2u);
}

TEST(ShapeNodes, StructuralIdentityComparesRegionsAndParameters) {
  EXPECT_TRUE(StructurallyEqual(Square(2), Square(2)));
  EXPECT_FALSE(StructurallyEqual(Square(2), Square(3)));
  EXPECT_EQ(StructuralHash(Square(2)), StructuralHash(Square(2)));
  EXPECT_NE(StructuralHash(Square(2)), StructuralHash(Square(3)));
  const auto ext = [](double h) {
    tessellate::LinearExtrudeSpec s;
    s.height = h;
    return MakeNode(LinearExtrudeNode{s, {Square(1)}});
  };
  EXPECT_TRUE(StructurallyEqual(ext(2), ext(2)));
  EXPECT_FALSE(StructurallyEqual(ext(2), ext(3)));
  EXPECT_FALSE(SameParameters(MakeNode(ProjectionNode{true, {}})->kind(),
                              MakeNode(ProjectionNode{false, {}})->kind()));
}

TEST(ShapeNodes, ATwoDimensionalRootIsNotASolid) {
  auto r = Evaluate(Translate({1, 0, 0}, {Square(2)}));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code(), ErrorCode::kInvalidArgument);
  EXPECT_NE(r.error().message().find("the model is 2D"), std::string::npos) << r.error().message();
}

TEST(ShapeNodes, TwoDimensionalChildrenOfASolidUnionAreLeftOutWithAWarning) {
  auto r = Evaluate(Union({Cube({1, 2, 3}), Square(5)}));
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  EXPECT_NEAR(kernel::SignedVolume(r->mesh), 6.0, 1e-12);
  ASSERT_EQ(r->warnings.size(), 1u);
  EXPECT_NE(r->warnings[0].message().find("Mixing 2D and 3D objects is not supported"),
            std::string::npos);
}

TEST(ShapeNodes, EvaluateShapeAppliesThe2dPartOfTransforms) {
  auto r = EvaluateShape(Translate({1, 2, 3}, {Scale({2, 3, 4}, {Square(1)})}));
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  EXPECT_DOUBLE_EQ(kernel::Area(r->region), 6.0);
  EXPECT_EQ(kernel::Bounds(r->region).min, kernel::Vec3(1, 2, 0));
  EXPECT_EQ(kernel::Bounds(r->region).max, kernel::Vec3(3, 5, 0));
  auto solid = EvaluateShape(Cube({1, 1, 1}));
  ASSERT_FALSE(solid.ok());
  EXPECT_NE(solid.error().message().find("the model is 3D"), std::string::npos);
}

TEST(ShapeNodes, ResizeOfA2dChildScalesItsBox) {
  ResizeNode rs;
  rs.size = {8, 0, 0};
  rs.autoSize = {false, true, false};
  rs.children = {Square(2)};
  auto r = EvaluateShape(MakeNode(rs));
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  // x: 2 -> 8 (scale 4); y follows x by auto.
  EXPECT_EQ(kernel::Bounds(r->region).max, kernel::Vec3(8, 8, 0));
}

}  // namespace
}  // namespace coons::csg
