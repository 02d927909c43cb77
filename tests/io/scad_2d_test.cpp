// 2D scenes against OpenSCAD 2021.01: contours, vertices, area and bounds of booleans,
// offsets, minkowski sums and projections, as tests/data/openscad_2d_figures.py recorded
// them from OpenSCAD's SVG export (6 significant digits).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "coons/csg/evaluate.h"
#include "coons/io/scene_reader.h"
#include "io/scene_text.h"

namespace coons::io {
namespace {

using test::Shape;

struct Figures {
  std::string name, scene;
  std::size_t contours = 0, vertices = 0;
  double area = 0.0, box[4] = {0, 0, 0, 0};
};

// The same module the script puts before every scene.
constexpr const char* kPrelude =
    "module rotate_extrude_free_torus() { for (i = [0:11]) rotate([0, 0, i * 30]) "
    "translate([8, 0, 0]) rotate([90, 0, 0]) cylinder(r = 2, h = 5, center = true); }\n";

std::vector<Figures> ReadFigures() {
  std::ifstream in(std::string(COONS_SOURCE_DIR) + "/tests/data/openscad_2d_figures.tsv");
  std::vector<Figures> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream row(line);
    Figures f;
    std::string field;
    std::getline(row, f.name, '\t');
    std::getline(row, f.scene, '\t');
    row >> f.contours >> f.vertices >> f.area >> f.box[0] >> f.box[1] >> f.box[2] >> f.box[3];
    out.push_back(std::move(f));
  }
  return out;
}

TEST(Scad2d, ScenesAgreeWithOpenScad) {
  const std::vector<Figures> all = ReadFigures();
  ASSERT_GE(all.size(), 40u);
  for (const Figures& f : all) {
    SCOPED_TRACE(f.name + ": " + f.scene);
    auto scene = ParseScene(std::string(kPrelude) + f.scene, "s.scad");
    if (!scene.ok()) {
      ADD_FAILURE() << scene.error().ToString();
      continue;
    }
    auto shape = csg::EvaluateShape(scene->root);
    if (!shape.ok()) {
      ADD_FAILURE() << shape.error().ToString();
      continue;
    }
    const kernel::Region2& r = shape->region;
    EXPECT_TRUE(r.sanitized);
    EXPECT_EQ(r.outlines.size(), f.contours);
    // OpenSCAD's section (CGAL's) keeps a vertex wherever the plane crosses an edge of its
    // triangulated faces, collinear ones too; Coons' goes through Clipper, which drops them.
    if (f.scene.find("cut = true") == std::string::npos) {
      EXPECT_EQ(r.VertexCount(), f.vertices);
    } else {
      EXPECT_LE(r.VertexCount(), f.vertices);
    }
    // SVG's 6 significant digits: relative 1e-6 on each coordinate.
    EXPECT_NEAR(kernel::Area(r), f.area, 2e-5 * std::max(1.0, f.area));
    if (f.contours == 0) continue;
    const kernel::AABB box = kernel::Bounds(r);
    const double got[4] = {box.min.x, box.min.y, box.max.x, box.max.y};
    for (int i = 0; i < 4; ++i)
      EXPECT_NEAR(got[i], f.box[i], 1e-5 * std::max(1.0, std::fabs(f.box[i])));
  }
}

TEST(Scad2d, CoordinatesBeyondTheGridAreLocatedErrors) {
  auto far = Shape("union() {\n  square(1);\n  polygon([[0, 0], [1e15, 0], [0, 1]]);\n}");
  ASSERT_FALSE(far.ok());
  EXPECT_EQ(far.error().code(), ErrorCode::kInvalidArgument);
  EXPECT_NE(far.error().ToString().find("s.scad:3:3:"), std::string::npos)
      << far.error().ToString();
  EXPECT_NE(far.error().message().find(
                "outline 0 vertex 1: x = 1000000000000000 is beyond the 2D grid's range"),
            std::string::npos)
      << far.error().message();
  auto offset = Shape("offset(delta = 1e14) square(1);");
  ASSERT_FALSE(offset.ok());
  EXPECT_EQ(offset.error().code(), ErrorCode::kInvalidArgument);
  EXPECT_NE(offset.error().ToString().find("s.scad:1:1:"), std::string::npos)
      << offset.error().ToString();
}

TEST(Scad2d, OffsetAndProjectionBuildTheirNodes) {
  auto r = Shape("offset(delta = 1) offset(r = -1) square(10);");
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  // Rounding in by 1 and growing back mitred gives the square back.
  EXPECT_NEAR(kernel::Area(r->region), 100.0, 1e-3);
  auto empty = Shape("projection() cube(0);");
  ASSERT_TRUE(empty.ok()) << empty.error().ToString();
  EXPECT_TRUE(empty->region.Empty());
  auto mixed = Shape("projection(cut = true) { cube(4, center = true); square(100); }");
  ASSERT_TRUE(mixed.ok()) << mixed.error().ToString();
  EXPECT_DOUBLE_EQ(kernel::Area(mixed->region), 16.0);
}

}  // namespace
}  // namespace coons::io
