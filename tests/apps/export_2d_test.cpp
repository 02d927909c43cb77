// `coons export` of 2D scenes to SVG and DXF (the real binary): the files OpenSCAD 2021.01
// writes for the same scene (`openscad -o sq.svg|sq.dxf` on `square([10, 5]);`, copied
// below), read back by the importers, and the errors for a 3D model to .svg and a 2D model
// to .stl.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "coons/io/atomic_file.h"
#include "coons/io/dxf.h"
#include "coons/io/svg.h"
#include "process.h"

namespace coons {
namespace {

namespace fs = std::filesystem;

fs::path Scratch() {
  fs::path d = fs::temp_directory_path() / ("coons_export2d_test_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

std::string Scene(const fs::path& dir, const std::string& name, const std::string& text) {
  std::ofstream(dir / name) << text;
  return (dir / name).string();
}

test::ProcessResult Export(const std::string& in, const std::string& out) {
  return test::RunProcess({COONS_CLI, "export", in, "-o", out, "--progress", "never"}, 120.0);
}

constexpr const char* kOpenScadSvg =
    "<?xml version=\"1.0\" standalone=\"no\"?>\n"
    "<!DOCTYPE svg PUBLIC \"-//W3C//DTD SVG 1.1//EN\" "
    "\"http://www.w3.org/Graphics/SVG/1.1/DTD/svg11.dtd\">\n"
    "<svg width=\"10mm\" height=\"5mm\" viewBox=\"0 -5 10 5\" xmlns=\"http://www.w3.org/2000/svg\" "
    "version=\"1.1\">\n"
    "<title>OpenSCAD Model</title>\n"
    "<path d=\"\n"
    "M 0,-0 L 10,-0 L 10,-5 L 0,-5 z\n"
    "\" stroke=\"black\" fill=\"lightgray\" stroke-width=\"0.5\"/>\n"
    "</svg>\n";

constexpr const char* kOpenScadDxf =
    "  0\nSECTION\n  2\nBLOCKS\n  0\nENDSEC\n  0\nSECTION\n  2\nENTITIES\n"
    "  0\nLINE\n  8\n0\n 10\n0\n 20\n0\n 11\n10\n 21\n0\n"
    "  0\nLINE\n  8\n0\n 10\n10\n 20\n0\n 11\n10\n 21\n5\n"
    "  0\nLINE\n  8\n0\n 10\n10\n 20\n5\n 11\n0\n 21\n5\n"
    "  0\nLINE\n  8\n0\n 10\n0\n 20\n5\n 11\n0\n 21\n0\n"
    "  0\nENDSEC\n  0\nSECTION\n  2\nOBJECTS\n  0\nDICTIONARY\n  0\nENDSEC\n  0\nEOF\n";

TEST(Export2d, SquareAsOpenScadWritesIt) {
  const fs::path dir = Scratch();
  const std::string scene = Scene(dir, "sq.scad", "square([10, 5]);\n");
  auto svg = Export(scene, (dir / "sq.svg").string());
  ASSERT_EQ(svg.code, 0) << svg.output;
  EXPECT_EQ(*io::ReadFile((dir / "sq.svg").string()), kOpenScadSvg);
  auto dxf = Export(scene, (dir / "sq.dxf").string());
  ASSERT_EQ(dxf.code, 0) << dxf.output;
  EXPECT_EQ(*io::ReadFile((dir / "sq.dxf").string()), kOpenScadDxf);
  fs::remove_all(dir);
}

TEST(Export2d, CircleReadsBack) {
  const fs::path dir = Scratch();
  const std::string scene = Scene(dir, "c.scad", "circle(r = 4, $fn = 12);\n");
  ASSERT_EQ(Export(scene, (dir / "c.dxf").string()).code, 0);
  ASSERT_EQ(Export(scene, (dir / "c.svg").string()).code, 0);
  // the 12-gon of radius 4: area 3 r^2
  auto dxf = io::ReadDxf((dir / "c.dxf").string());
  ASSERT_TRUE(dxf.ok()) << dxf.error().ToString();
  ASSERT_EQ(dxf.value().region.outlines.size(), 1u);
  // the DXF reader snaps vertices to 1/1024: at most perimeter (25) x 1/2048 x sqrt(2) off
  EXPECT_NEAR(std::fabs(kernel::SignedArea(dxf.value().region.outlines[0])), 48.0, 0.02);
  io::SvgReadOptions centered;
  centered.center = true;
  auto svg = io::ReadSvg((dir / "c.svg").string(), centered);
  ASSERT_TRUE(svg.ok()) << svg.error().ToString();
  ASSERT_EQ(svg.value().shapes.size(), 1u);
  EXPECT_NEAR(std::fabs(kernel::SignedArea(svg.value().shapes[0].outlines.at(0))), 48.0, 1e-9);
  fs::remove_all(dir);
}

TEST(Export2d, WrongDimensionIsBadInput) {
  const fs::path dir = Scratch();
  auto cube = Export(Scene(dir, "cube.scad", "cube(2);\n"), (dir / "cube.svg").string());
  EXPECT_EQ(cube.code, 1) << cube.output;
  EXPECT_NE(cube.output.find("the model is 3D"), std::string::npos) << cube.output;
  EXPECT_FALSE(fs::exists(dir / "cube.svg"));
  auto square = Export(Scene(dir, "sq.scad", "square(2);\n"), (dir / "sq.stl").string());
  EXPECT_EQ(square.code, 1) << square.output;
  EXPECT_NE(square.output.find("the model is 2D"), std::string::npos) << square.output;
  auto mesh = Export(Scene(dir, "m.obj", "v 0 0 0\n"), (dir / "m.svg").string());
  EXPECT_EQ(mesh.code, 1) << mesh.output;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace coons
