#include "coons/io/scene_reader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "coons/csg/evaluate.h"
#include "coons/kernel/mesh_checks.h"
#include "coons/kernel/mesh_measures.h"
#include "coons/tessellate/primitives.h"
#include "io/demo_volume.h"

namespace coons::io {
namespace {

csg::NodePtr Parse(const std::string& text) {
  auto scene = ParseScene(text, "t.scad");
  EXPECT_TRUE(scene.ok()) << scene.error().ToString();
  return scene.ok() ? scene->root : nullptr;
}

Error ParseFails(const std::string& text) {
  auto scene = ParseScene(text, "part.scad");
  EXPECT_FALSE(scene.ok()) << "parsed: " << text;
  return scene.ok() ? MakeError(ErrorCode::kInternal, "") : scene.error();
}

TEST(SceneReader, FlatCsgGivesTheExpectedTree) {
  const std::string text = R"(group() {
  difference() {
    cube(size = [10, 10, 10], center = false);
    multmatrix([[1, 0, 0, 5], [0, 1, 0, 5], [0, 0, 1, 5], [0, 0, 0, 1]]) {
      sphere($fn = 0, $fa = 12, $fs = 2, r = 3);
    }
  }
  color([1, 0, 0, 1]) cylinder($fn = 8, h = 2, r1 = 1, r2 = 0.5, center = true);
}
)";
  csg::NodePtr root = Parse(text);
  ASSERT_TRUE(root);
  EXPECT_EQ(csg::DumpTree(root),
            "union()\n"
            "  union()\n"
            "    difference()\n"
            "      cube([10, 10, 10], center=false)\n"
            "      multmatrix([[1, 0, 0, 5], [0, 1, 0, 5], [0, 0, 1, 5], [0, 0, 0, 1]])\n"
            "        sphere(r=3, $fn=0, $fa=12, $fs=2)\n"
            "    color([1, 0, 0, 1])\n"
            "      cylinder(h=2, r1=1, r2=0.5, center=true, $fn=8, $fa=12, $fs=2)\n");
  const csg::NodePtr& sphere = root->children()[0]->children()[0]->children()[1]->children()[0];
  EXPECT_EQ(sphere->loc(), (FileLoc{"t.scad", 5, 7}));
}

TEST(SceneReader, OpenScadArgumentForms) {
  csg::NodePtr root = Parse(
      "cube(2); cube([1,2,3], true); sphere(d=4); cylinder(5, 1, 2);"
      "cylinder(h=1, d=6); rotate(90) cube(1); rotate(a=45, v=[0,0,1]) cube(1);"
      "scale(2) cube(1); translate([1,2]) cube(1); mirror([0,1,0]) cube(1);"
      "sphere(r = 2 * 3 - -1, $fn = 4 + 4); union($fn = 12) { sphere(1); }");
  ASSERT_TRUE(root);
  const auto& c = root->children();
  ASSERT_EQ(c.size(), 12u);
  EXPECT_EQ(std::get<tessellate::CubeSpec>(c[0]->kind()).size, kernel::Vec3(2.0));
  EXPECT_TRUE(std::get<tessellate::CubeSpec>(c[1]->kind()).center);
  EXPECT_EQ(std::get<tessellate::SphereSpec>(c[2]->kind()).radius, 2.0);
  const auto& cyl = std::get<tessellate::CylinderSpec>(c[3]->kind());
  EXPECT_EQ(cyl.height, 5.0);
  EXPECT_EQ(cyl.r1, 1.0);
  EXPECT_EQ(cyl.r2, 2.0);
  EXPECT_EQ(std::get<tessellate::CylinderSpec>(c[4]->kind()).r2, 3.0);
  const auto& rz = std::get<csg::TransformNode>(c[5]->kind()).transform;
  EXPECT_EQ(rz.ApplyPoint({1, 0, 0}), kernel::Vec3(0, 1, 0));
  EXPECT_EQ(std::get<csg::TransformNode>(c[8]->kind()).transform.ApplyPoint({0, 0, 0}),
            kernel::Vec3(1, 2, 0));
  const auto& s = std::get<tessellate::SphereSpec>(c[10]->kind());
  EXPECT_EQ(s.radius, 7.0);
  EXPECT_EQ(s.fragments.fn, 8.0);
  // $fn set on a parent call is inherited by its children.
  EXPECT_EQ(std::get<tessellate::SphereSpec>(c[11]->children()[0]->kind()).fragments.fn, 12.0);
}

TEST(SceneReader, ModifiersDropOrSelectSubtrees) {
  csg::NodePtr root = Parse("cube(1); *sphere(1); %cylinder(1); #translate([2,0,0]) cube(1);");
  ASSERT_TRUE(root);
  EXPECT_EQ(root->children().size(), 2u);
  csg::NodePtr only = Parse("cube(1); !translate([5,0,0]) sphere(1); cube(2);");
  ASSERT_TRUE(only);
  EXPECT_EQ(only->Name(), "multmatrix");
}

TEST(SceneReader, InfNanAndColours) {
  csg::NodePtr root = Parse("color(\"red\", 0.5) cube(1); color(\"#00ff0080\") cube(1);");
  ASSERT_TRUE(root);
  EXPECT_EQ(std::get<csg::ColorNode>(root->children()[0]->kind()).rgba, kernel::Vec4(1, 0, 0, 0.5));
  kernel::Vec4 g = std::get<csg::ColorNode>(root->children()[1]->kind()).rgba;
  EXPECT_EQ(g.g, 1.0);
  EXPECT_NEAR(g.a, 128.0 / 255.0, 1e-15);
  // inf and nan are values (1/0, 0/0: OpenSCAD has no literals for them); primitives reject
  // them with the call's location.
  EXPECT_EQ(ParseFails("cube([1/0, 1, 1]);").ToString(),
            "part.scad:1:1: cube size x must be finite and >= 0 (got inf)");
  EXPECT_EQ(ParseFails("sphere(r = 0/0);").ToString(),
            "part.scad:1:1: sphere radius must be finite and >= 0 (got nan)");
  // A transform OpenSCAD cannot convert is a warning, as in OpenSCAD.
  auto inf = ParseScene("translate([-1/0, 0, 0]) cube(1);", "part.scad");
  ASSERT_TRUE(inf.ok()) << inf.error().ToString();
  ASSERT_EQ(inf->warnings.size(), 1u);
  EXPECT_EQ(inf->warnings[0].ToString(),
            "part.scad:1:1: Unable to convert translate([-inf, 0, 0]) parameter to a vec3 or "
            "vec2 of numbers");
}

TEST(SceneReader, MalformedInputGivesFileLineColumn) {
  EXPECT_EQ(ParseFails("cube(1;\n").ToString(),
            "part.scad:1:7: syntax error: expected ',' or ')' in arguments, found ';'");
  EXPECT_EQ(ParseFails("union() {\n  cube(1);\n").ToString(),
            "part.scad:3:1: syntax error: expected '}', found end of file");
  EXPECT_EQ(ParseFails("sphere(r = -2.5);").ToString(),
            "part.scad:1:1: sphere radius must be finite and >= 0 (got -2.5)");
  EXPECT_EQ(ParseFails("cube(1) @").ToString(), "part.scad:1:9: unexpected character '@'");
  EXPECT_EQ(ParseFails("cube(\"abc);").ToString(), "part.scad:1:6: unterminated string");
  EXPECT_EQ(ParseFails("/* open").ToString(), "part.scad:1:1: unterminated /* comment");
  EXPECT_EQ(ParseFails("roof() cube(1);").code(), ErrorCode::kUnsupported);
  EXPECT_EQ(ParseFails("assert(1 > 2, \"too small\");").ToString(),
            "part.scad:1:1: Assertion '(1 > 2)' failed: \"too small\"");
}

TEST(SceneReader, OpenScadWarningsLetEvaluationGoOn) {
  // What OpenSCAD warns about and goes on from: unknown modules, variables and functions,
  // undefined operations, wrong arguments.
  auto scene = ParseScene("\n  frobnicate(1);\nx = y + 1;\ncube(1 + \"a\");\nz = nofun(2);",
                          "w.scad");
  ASSERT_TRUE(scene.ok()) << scene.error().ToString();
  std::vector<std::string> got;
  for (const Error& w : scene->warnings) got.push_back(w.ToString());
  ASSERT_GE(got.size(), 5u);
  EXPECT_EQ(got[0], "w.scad:3:5: Ignoring unknown variable \"y\"");
  EXPECT_EQ(got[1], "w.scad:3:5: undefined operation (undefined + number)");
  EXPECT_EQ(got[2], "w.scad:5:5: Ignoring unknown function 'nofun'");
  EXPECT_EQ(got[3], "w.scad:2:3: Ignoring unknown module 'frobnicate'");
  EXPECT_EQ(got[4], "w.scad:4:6: undefined operation (number + string)");
}

TEST(SceneReader, ArgumentsOpenScadCannotConvertAreWarnings) {
  auto scene = ParseScene("cube(size = \"big\");\npolyhedron(points=[[0,0,0]], faces=[[0,1,2]]);",
                          "part.scad");
  ASSERT_TRUE(scene.ok()) << scene.error().ToString();
  ASSERT_EQ(scene->warnings.size(), 3u);
  EXPECT_EQ(scene->warnings[0].ToString(),
            "part.scad:1:1: Unable to convert cube(size=\"big\", ...) parameter to a number or a "
            "vec3 of numbers");
  EXPECT_EQ(scene->warnings[1].ToString(),
            "part.scad:2:1: Point index 1 is out of bounds (from faces[0][1])");
}

TEST(SceneReader, UnknownArgumentsAreWarnings) {
  auto scene = ParseScene("cube(size = 1, colour = 3);", "w.scad");
  ASSERT_TRUE(scene.ok());
  ASSERT_EQ(scene->warnings.size(), 1u);
  EXPECT_EQ(scene->warnings[0].ToString(), "w.scad:1:1: variable \"colour\" not specified as parameter");
}

TEST(SceneReader, DemoSceneEvaluatesToAValidSolid) {
  auto scene = ReadScene(std::string(COONS_SOURCE_DIR) + "/examples/demo.scad");
  ASSERT_TRUE(scene.ok()) << scene.error().ToString();
  auto model = csg::Evaluate(scene->root);
  ASSERT_TRUE(model.ok()) << model.error().ToString();
  // Closed, 2-manifold, oriented outward, no degenerate triangles, no self-intersections.
  const kernel::MeshReport report = kernel::CheckMesh(model->mesh);
  EXPECT_TRUE(report.selfIntersectionsChecked);
  EXPECT_TRUE(report.Closed()) << report.Summary();
  EXPECT_TRUE(report.VertexManifold()) << report.Summary();
  EXPECT_TRUE(report.Oriented()) << report.Summary();
  EXPECT_TRUE(report.Outward()) << report.Summary();
  EXPECT_EQ(report.degenerateCount, 0u) << report.Summary();
  EXPECT_EQ(report.selfIntersectionCount, 0u) << report.Summary();
  EXPECT_TRUE(report.Valid()) << report.Summary();
  // The drilled part and the plate (z in [-13, -11], below the part's z >= -10).
  EXPECT_EQ(kernel::ConnectedComponents(model->mesh), 2u);
  // Three perpendicular bores through a solid block: genus 5 (two components of genus 0 and 5).
  EXPECT_EQ(kernel::Genus(model->mesh), 5);
  // Volume: between the bounds derived from the primitives (see demo_volume.h).
  const test::VolumeBounds bounds = test::DemoVolumeBounds();
  ASSERT_LT(bounds.hi - bounds.lo, 0.02 * bounds.hi);  // tight: the polygons are fine
  const double volume = kernel::SignedVolume(model->mesh);
  EXPECT_GE(volume, bounds.lo);
  EXPECT_LE(volume, bounds.hi);
  // cube, sphere, the three (identical) cylinders as one source, and the plate.
  EXPECT_EQ(model->sources.size(), 4u);
}

}  // namespace
}  // namespace coons::io

namespace coons::io {
namespace {

TEST(SceneReader, ImportAndTorus) {
  auto dir = std::filesystem::temp_directory_path() / "coons_scene_import_test";
  std::filesystem::create_directories(dir);
  {
    std::ofstream off(dir / "tet.off");
    off << "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
  }
  const std::string scene = (dir / "s.scad").string();
  {
    std::ofstream s(scene);
    s << "difference() { cube(3, center = true); import(\"tet.off\"); }\n"
         "translate([10, 0, 0]) torus(r1 = 3, r2 = 1, $fn = 16);\n";
  }
  auto parsed = ReadScene(scene);
  ASSERT_TRUE(parsed.ok()) << parsed.error().ToString();
  auto model = csg::Evaluate(parsed->root);
  ASSERT_TRUE(model.ok()) << model.error().ToString();
  EXPECT_EQ(kernel::Genus(model->mesh), 1);
  // The tetrahedron lies inside the cube: a cavity, so the cube is two shells; plus the torus.
  EXPECT_EQ(kernel::ConnectedComponents(model->mesh), 3u);
  auto torus = tessellate::TorusMesh(tessellate::TorusSpec{3, 1, {16, 12, 2}});
  EXPECT_NEAR(kernel::SignedVolume(model->mesh), 27.0 - 1.0 / 6.0 + kernel::SignedVolume(*torus),
              1e-9);
  auto missing = ParseScene("import(\"nope.stl\");", (dir / "m.scad").string());
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().code(), ErrorCode::kIo);
  EXPECT_EQ(missing.error().loc()->column, 8);
}

}  // namespace
}  // namespace coons::io
