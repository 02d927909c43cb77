// hull(), minkowski(), resize() and render() in scenes: against OpenSCAD 2021.01's figures
// (tests/data/openscad_hull_minkowski.tsv, written by openscad_hull_minkowski.py) and against
// values derived here.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "coons/csg/evaluate.h"
#include "coons/io/scene_reader.h"
#include "coons/kernel/mesh_checks.h"
#include "coons/kernel/mesh_measures.h"

namespace coons::io {
namespace {

Result<kernel::Mesh> Solid(const std::string& text) {
  auto scene = ParseScene(text, "s.scad");
  if (!scene.ok()) return std::move(scene).error();
  auto model = csg::Evaluate(scene->root);
  if (!model.ok()) return std::move(model).error();
  return std::move(model->mesh);
}

void ExpectValid(const kernel::Mesh& m) {
  kernel::MeshCheckOptions o;
  o.selfIntersections = m.TriangleCount() < 20000;
  const kernel::MeshReport r = kernel::CheckMesh(m, o);
  EXPECT_TRUE(r.Valid()) << r.Summary();
}

struct OpenScadCase {
  std::string name, scene;
  double volume = 0;
  kernel::Vec3 lo, hi;
};

std::vector<OpenScadCase> ReadCases() {
  std::ifstream in(std::string(COONS_SOURCE_DIR) + "/tests/data/openscad_hull_minkowski.tsv");
  std::vector<OpenScadCase> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> f;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, '\t')) f.push_back(cell);
    if (f.size() != 9) continue;
    OpenScadCase c{f[0], f[1], std::stod(f[2]), {}, {}};
    for (int i = 0; i < 3; ++i) c.lo[i] = std::stod(f[3 + i]), c.hi[i] = std::stod(f[6 + i]);
    out.push_back(c);
  }
  return out;
}

TEST(ScadHullMinkowski, VolumesAndBoundsAsOpenScad) {
  const std::vector<OpenScadCase> cases = ReadCases();
  ASSERT_GE(cases.size(), 14u);
  for (const OpenScadCase& c : cases) {
    SCOPED_TRACE(c.name + ": " + c.scene);
    auto m = Solid(c.scene);
    ASSERT_TRUE(m.ok()) << m.error().ToString();
    ExpectValid(*m);
    // OpenSCAD's STL has 6 significant digits.
    EXPECT_NEAR(kernel::SignedVolume(*m), c.volume, 2e-5 * c.volume);
    const kernel::AABB box = kernel::Bounds(*m);
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(box.min[i], c.lo[i], 1e-5 * std::max(1.0, std::fabs(c.lo[i])));
      EXPECT_NEAR(box.max[i], c.hi[i], 1e-5 * std::max(1.0, std::fabs(c.hi[i])));
    }
  }
}

// The polyhedral sphere's figures, computed from its mesh: widths along the axes and areas of
// its projections along them (half the sum of |n . u| area over its faces, Cauchy).
struct ConvexFigures {
  double volume = 0;
  kernel::Vec3 width{0}, projectedArea{0};
};

ConvexFigures FiguresOf(const kernel::Mesh& m) {
  ConvexFigures f;
  f.volume = kernel::SignedVolume(m);
  const kernel::AABB box = kernel::Bounds(m);
  f.width = box.max - box.min;
  for (const kernel::Triangle& t : m.triangles) {
    const kernel::Vec3 n = 0.5 * glm::cross(m.positions[t[1]] - m.positions[t[0]],
                                            m.positions[t[2]] - m.positions[t[0]]);
    f.projectedArea += 0.5 * glm::abs(n);
  }
  return f;
}

TEST(ScadHullMinkowski, CubePlusSphereFollowsSteinersFormula) {
  // A cube of side s is the sum of three orthogonal segments, and adding a segment of length s
  // along u to a convex body P adds s times P's projected area along u. Summing the three:
  // V(cube + P) = V(P) + s (A_x + A_y + A_z) + s^2 (w_x + w_y + w_z) + s^3.
  auto sphere = Solid("sphere(1.5, $fn = 18);");
  ASSERT_TRUE(sphere.ok());
  const ConvexFigures p = FiguresOf(*sphere);
  const double s = 4.0;
  const double expected = p.volume +
                          s * (p.projectedArea.x + p.projectedArea.y + p.projectedArea.z) +
                          s * s * (p.width.x + p.width.y + p.width.z) + s * s * s;
  auto m = Solid("minkowski() { cube(4); sphere(1.5, $fn = 18); }");
  ASSERT_TRUE(m.ok()) << m.error().ToString();
  ExpectValid(*m);
  EXPECT_NEAR(kernel::SignedVolume(*m), expected, 1e-9 * expected);
  // Below the smooth sphere's bound s^3 + 6 s^2 r + 3 pi s r^2 + 4/3 pi r^3.
  const double r = 1.5;
  EXPECT_LT(kernel::SignedVolume(*m), s * s * s + 6 * s * s * r + 3 * kernel::kPi * s * r * r +
                                          4.0 / 3 * kernel::kPi * r * r * r);
}

TEST(ScadHullMinkowski, TwoBoxesSumToABox) {
  auto m = Solid(
      "minkowski() { translate([1, 2, 3]) cube([1, 2, 3]); cube([4, 5, 6], center = true); }");
  ASSERT_TRUE(m.ok()) << m.error().ToString();
  ExpectValid(*m);
  EXPECT_EQ(m->VertexCount(), 8u);
  EXPECT_DOUBLE_EQ(kernel::SignedVolume(*m), 5.0 * 7.0 * 9.0);
  EXPECT_EQ(kernel::Bounds(*m).min, kernel::Vec3(-1, -0.5, 0));
  EXPECT_EQ(kernel::Bounds(*m).max, kernel::Vec3(4, 6.5, 9));
}

TEST(ScadHullMinkowski, LShapePlusCubeIsTheUnionOfTheGrownBoxes) {
  // L = A u B with boxes A, B; L + C = (A + C) u (B + C), a union of two boxes computed by the
  // boolean engine alone.
  auto m = Solid(
      "minkowski() { union() { cube([3, 1, 1]); cube([1, 3, 1]); } cube(0.5, center = true); }");
  ASSERT_TRUE(m.ok()) << m.error().ToString();
  ExpectValid(*m);
  auto boxes = Solid(
      "union() { translate([-0.25, -0.25, -0.25]) cube([3.5, 1.5, 1.5]);"
      " translate([-0.25, -0.25, -0.25]) cube([1.5, 3.5, 1.5]); }");
  ASSERT_TRUE(boxes.ok());
  EXPECT_NEAR(kernel::SignedVolume(*m), kernel::SignedVolume(*boxes), 1e-12);
  EXPECT_NEAR(kernel::SignedVolume(*m), 3.5 * 1.5 * 1.5 * 2 - 1.5 * 1.5 * 1.5, 1e-12);
  EXPECT_EQ(kernel::Bounds(*m).min, kernel::Bounds(*boxes).min);
  EXPECT_EQ(kernel::Bounds(*m).max, kernel::Bounds(*boxes).max);
  // Difference both ways is empty.
  auto diff = Solid(
      "difference() { minkowski() { union() { cube([3, 1, 1]); cube([1, 3, 1]); }"
      " cube(0.5, center = true); } union() { translate([-0.25, -0.25, -0.25]) cube([3.5, 1.5, "
      "1.5]);"
      " translate([-0.25, -0.25, -0.25]) cube([1.5, 3.5, 1.5]); } }");
  ASSERT_TRUE(diff.ok());
  EXPECT_NEAR(kernel::SignedVolume(*diff), 0.0, 1e-12);
}

TEST(ScadHullMinkowski, HullOfPointsOnlyGivesItsCorners) {
  auto m = Solid(
      "hull() { for (x = [0, 1, 2], y = [0, 1, 2], z = [0, 1, 2]) translate([x, y, z]) cube(1); }");
  ASSERT_TRUE(m.ok()) << m.error().ToString();
  ExpectValid(*m);
  EXPECT_EQ(m->VertexCount(), 8u);
  EXPECT_EQ(m->TriangleCount(), 12u);
  EXPECT_DOUBLE_EQ(kernel::SignedVolume(*m), 27.0);
}

TEST(ScadHullMinkowski, EmptyAndSingleChildren) {
  auto one = Solid("minkowski() { cube(2); }");
  ASSERT_TRUE(one.ok());
  EXPECT_DOUBLE_EQ(kernel::SignedVolume(*one), 8.0);
  auto none = Solid("hull() { }");
  ASSERT_TRUE(none.ok());
  EXPECT_TRUE(none->Empty());
}

TEST(ScadHullMinkowski, TwoNonConvexOperandsAreALocatedError) {
  auto m = Solid(
      "minkowski() {\n difference() { cube(4); cube(2); }\n difference() { cube(4); cube(2); } }");
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.error().ToString().find("non-convex"), std::string::npos) << m.error().ToString();
  EXPECT_NE(m.error().ToString().find("s.scad:1:1"), std::string::npos) << m.error().ToString();
}

TEST(ScadHullMinkowski, ASolidTouchingItselfIsALocatedErrorNotACrash) {
  // Two cubes sharing an edge (OpenSCAD's misc/minkowski-cubes-touch-edge.scad).
  auto m = Solid(
      "minkowski() {\n union() { cube(); translate([1, 1, 0]) cube(); }\n sphere(0.1, $fn = 8); }");
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.error().code(), ErrorCode::kUnsupported);
  EXPECT_NE(m.error().ToString().find("s.scad:1:1"), std::string::npos) << m.error().ToString();
}

}  // namespace
}  // namespace coons::io
