// square, circle and polygon in scenes: the regions OpenSCAD 2021.01 makes for them.
#include <gtest/gtest.h>

#include <cmath>

#include "coons/csg/evaluate.h"
#include "coons/io/scene_reader.h"
#include "io/scene_text.h"

namespace coons::io {
namespace {

using test::Shape;

TEST(ScadShapes, SquareAndItsTransforms) {
  auto r = Shape("translate([10, 0, 5]) square([2, 3], center = true);");
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  EXPECT_DOUBLE_EQ(kernel::Area(r->region), 6.0);
  EXPECT_EQ(kernel::Bounds(r->region).min, kernel::Vec3(9, -1.5, 0));
  EXPECT_EQ(kernel::Bounds(r->region).max, kernel::Vec3(11, 1.5, 0));
}

TEST(ScadShapes, CircleFragmentsAndDiameter) {
  auto r = Shape("circle(d = 20, $fn = 12);");
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  ASSERT_EQ(r->region.outlines.size(), 1u);
  EXPECT_EQ(r->region.outlines[0].size(), 12u);
  // A regular 12-gon of radius 10: 3 r^2.
  EXPECT_NEAR(kernel::Area(r->region), 300.0, 1e-9);
}

TEST(ScadShapes, ShapesInsideASolidUnionAreLeftOut) {
  auto scene = ParseScene("cube(1); square(5);", "s.scad");
  ASSERT_TRUE(scene.ok()) << scene.error().ToString();
  auto m = csg::Evaluate(scene->root);
  ASSERT_TRUE(m.ok()) << m.error().ToString();
  EXPECT_EQ(m->mesh.TriangleCount(), 12u);
  ASSERT_FALSE(m->warnings.empty());
}

TEST(ScadShapes, ATwoDimensionalSceneIsNotASolid) {
  auto scene = ParseScene("circle(3);", "s.scad");
  ASSERT_TRUE(scene.ok()) << scene.error().ToString();
  auto m = csg::Evaluate(scene->root);
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.error().ToString().find("s.scad:1:1: the model is 2D"), std::string::npos)
      << m.error().ToString();
}

}  // namespace
}  // namespace coons::io
