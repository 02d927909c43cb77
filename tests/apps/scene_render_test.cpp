// `coons render` uses what the scene says (camera(), $vp*, light(), material(),
// background()) and lets the command line override it: pixels that prove each one.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "apps/process.h"
#include "coons/io/png.h"

namespace coons {
namespace {

namespace fs = std::filesystem;

fs::path Scratch() {
  fs::path d = fs::temp_directory_path() / ("coons_scene_render_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

// Renders `scene` (written to a file) at 80 x 60 with `options`; fails the test on error.
kernel::Image Render(const std::string& name, const std::string& scene,
                     std::vector<std::string> options = {}) {
  const fs::path in = Scratch() / (name + ".scad"), out = Scratch() / (name + ".png");
  std::ofstream(in) << scene;
  std::vector<std::string> argv = {COONS_CLI, "render", in.string(),  "-o",   out.string(),
                                   "--size",  "80x60",  "--progress", "never"};
  argv.insert(argv.end(), options.begin(), options.end());
  const test::ProcessResult r = test::RunProcess(argv, 120);
  EXPECT_TRUE(r.exited && r.code == 0) << test::Describe(r) << "\n" << r.output;
  auto img = io::ReadPng(out.string());
  EXPECT_TRUE(img.ok()) << (img.ok() ? "" : img.error().ToString());
  return img.ok() ? *img : kernel::Image{};
}

std::vector<int> Pixel(const kernel::Image& img, int x, int y) {
  std::vector<int> p;
  for (int c = 0; c < img.channels; ++c) p.push_back(img.At(x, y, c));
  return p;
}

// Pixels of the left and right halves that differ from the corner pixel (the background).
std::pair<int, int> CoveredHalves(const kernel::Image& img) {
  const std::vector<int> bg = Pixel(img, 0, 0);
  int left = 0, right = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      if (Pixel(img, x, y) != bg) (x < img.width / 2 ? left : right)++;
  return {left, right};
}

// Mean of the red channel over a 5 x 5 block centred at (x, y).
double MeanRed(const kernel::Image& img, int x, int y) {
  double sum = 0;
  for (int dy = -2; dy <= 2; ++dy)
    for (int dx = -2; dx <= 2; ++dx) sum += img.At(x + dx, y + dy, 0);
  return sum / 25.0;
}

TEST(SceneRender, BackgroundFillsTheCornersAndTheCommandLineOverridesIt) {
  const std::string scene = "background(\"#336699\");\ncube(10, center = true);\n";
  const kernel::Image img = Render("bg", scene);
  ASSERT_EQ(img.channels, 4);
  EXPECT_EQ(Pixel(img, 0, 0), (std::vector<int>{0x33, 0x66, 0x99, 255}));
  EXPECT_EQ(Pixel(img, 79, 59), (std::vector<int>{0x33, 0x66, 0x99, 255}));
  const kernel::Image red = Render("bg_cli", scene, {"--background", "#ff0000"});
  EXPECT_EQ(Pixel(red, 0, 0), (std::vector<int>{255, 0, 0, 255}));
}

// A cube to the right of the origin (x in [5, 11]) seen from -y looking at the origin is in
// the right half of the image; seen from +y, in the left half. Framing (no camera) would
// centre it.
const char kOffsetCube[] = "translate([8, 0, 0]) cube(6, center = true);\n";

TEST(SceneRender, CameraSetsTheViewAndTheCommandLineOverridesIt) {
  const std::string front =
      std::string("camera(eye = [0, -50, 0], center = [0, 0, 0], fov = 40);\n") + kOffsetCube;
  auto [l1, r1] = CoveredHalves(Render("cam_front", front));
  EXPECT_EQ(l1, 0);
  EXPECT_GT(r1, 40);
  auto [l2, r2] = CoveredHalves(
      Render("cam_back", std::string("camera(eye = [0, 50, 0], fov = 40);\n") + kOffsetCube));
  EXPECT_GT(l2, 40);
  EXPECT_EQ(r2, 0);
  // --camera replaces the scene's camera; --camera auto frames the model (both halves).
  auto [l3, r3] = CoveredHalves(Render("cam_cli", front, {"--camera", "0,50,0,0,0,0,0,0,1"}));
  EXPECT_GT(l3, 40);
  EXPECT_EQ(r3, 0);
  auto [l4, r4] = CoveredHalves(Render("cam_auto", front, {"--camera", "auto"}));
  EXPECT_GT(l4, 40);
  EXPECT_GT(r4, 40);
}

TEST(SceneRender, OpenScadViewportVariablesSetTheView) {
  // $vpr = [90, 0, 0] turns OpenSCAD's default view (down -z) to look along +y from -y;
  // turning it a further 180 degrees about z looks along -y from +y.
  auto [l1, r1] = CoveredHalves(Render(
      "vp_front", std::string("$vpr = [90, 0, 0]; $vpt = [0, 0, 0]; $vpd = 50;\n") + kOffsetCube));
  EXPECT_EQ(l1, 0);
  EXPECT_GT(r1, 40);
  auto [l2, r2] = CoveredHalves(Render(
      "vp_back", std::string("$vpr = [90, 0, 180]; $vpt = [0, 0, 0]; $vpd = 50;\n") + kOffsetCube));
  EXPECT_GT(l2, 40);
  EXPECT_EQ(r2, 0);
}

TEST(SceneRender, LightFromOneSideMakesThatSideBrighter) {
  // A white ball seen from -y; a light travelling along -x comes from +x (the image's right).
  const std::string ball =
      "camera(eye = [0, -60, 0], fov = 30);\n"
      "color(\"white\") sphere(r = 10, $fn = 48);\n";
  const kernel::Image fromRight =
      Render("light_right", "light(direction = [-1, 0, 0], shadows = false);\n" + ball);
  const kernel::Image fromLeft =
      Render("light_left", "light(direction = [1, 0, 0], shadows = false);\n" + ball);
  // Points on the ball's equator 7 units left and right of its centre (the image is 80 px
  // wide for 2 * 60 * tan(15 deg) * 4 / 3 = 42.9 units: 7 units is 13 px).
  const double rr = MeanRed(fromRight, 53, 30), rl = MeanRed(fromRight, 27, 30);
  const double lr = MeanRed(fromLeft, 53, 30), ll = MeanRed(fromLeft, 27, 30);
  EXPECT_GT(rr, rl + 100) << rr << " " << rl;
  EXPECT_GT(ll, lr + 100) << ll << " " << lr;
  // --lights default: the default rig's key light comes from the viewer's upper left.
  const kernel::Image rig =
      Render("light_rig", "light(direction = [-1, 0, 0]);\n" + ball, {"--lights", "default"});
  EXPECT_GT(MeanRed(rig, 27, 30), MeanRed(rig, 53, 30));
}

TEST(SceneRender, MaterialDiffuseColourReachesThePixels) {
  // The face y = -5 seen head on, lit head on by a white light of intensity 1: the pixel is
  // diffuse + ambient (0.18, 0.18, 0.2) * diffuse, no specular: linear (0, 0, 1.2), which
  // clamps to pure blue.
  const std::string view =
      "camera(eye = [0, -50, 0], fov = 30);\n"
      "light(direction = [0, 1, 0], shadows = false);\n";
  const kernel::Image blue = Render(
      "mat_blue",
      view + "material(\"blue\", diffuse = [0, 0, 1], specular = 0) cube(10, center = true);\n");
  EXPECT_EQ(Pixel(blue, 40, 30), (std::vector<int>{0, 0, 255, 255}));
  // An outer color() wins over the material's diffuse colour, as over an inner color().
  const kernel::Image red = Render(
      "mat_red",
      view +
          "color(\"red\") material(diffuse = \"blue\", specular = 0) cube(10, center = true);\n");
  EXPECT_EQ(Pixel(red, 40, 30), (std::vector<int>{255, 0, 0, 255}));
}

TEST(SceneRender, MaterialTextureIsProjectedOntoTheModel) {
  // An 8 x 8 texture, red in its left half (u < 0.5) and blue in its right. Projected along
  // z over the model's 10-unit extent, u = x / 10 (repeating): the cube's front face
  // (x in [-5, 5]) is blue left of the centre (u in [-0.5, 0), read as [0.5, 1)) and red
  // right of it. 2.5 units either side of the centre is 5.6 pixels (60 px for
  // 2 * 50 * tan(15 deg) = 26.8 units).
  kernel::Image tex(8, 8, 3);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) tex.At(x, y, x < 4 ? 0 : 2) = 255;
  ASSERT_TRUE(io::WritePng((Scratch() / "halves.png").string(), tex).ok());
  const kernel::Image img = Render("texture",
                                   "camera(eye = [0, -50, 0], fov = 30);\n"
                                   "light(direction = [0, 1, 0], shadows = false);\n"
                                   "material(diffuse = \"white\", specular = 0, texture = "
                                   "\"halves.png\") cube(10, center = true);\n");
  EXPECT_GT(img.At(34, 30, 2), img.At(34, 30, 0) + 150);
  EXPECT_GT(img.At(46, 30, 0), img.At(46, 30, 2) + 150);
  // A texture that is not a PNG is an error at the material() call.
  std::ofstream(Scratch() / "bad.png") << "not a png";
  const fs::path in = Scratch() / "bad_texture.scad";
  std::ofstream(in) << "material(texture = \"bad.png\") cube(1);\n";
  const test::ProcessResult r = test::RunProcess(
      {COONS_CLI, "render", in.string(), "-o", (Scratch() / "bad.png.png").string()}, 60);
  EXPECT_TRUE(r.exited && r.code == 1) << test::Describe(r);
  EXPECT_NE(r.output.find("bad_texture.scad:1:1: material \"\": cannot use texture"),
            std::string::npos)
      << r.output;
}

}  // namespace
}  // namespace coons
