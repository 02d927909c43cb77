// Tier-2 tests: renders compared with golden images under tests/render/golden/, per channel
// within 3/255, at most 0.1 % of pixels over, with a 1-pixel position slack. On failure an
// error mask (red = bad pixel) and the actual image are written under the build directory.
// Regenerate the goldens with COONS_UPDATE_GOLDEN=1 after checking the images by eye.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "coons/io/png.h"
#include "coons/render/renderer.h"
#include "test_scenes.h"

namespace coons::render {
namespace {

using kernel::Vec3;
using namespace coons::render::testing;

struct Comparison {
  int bad = 0;
  kernel::Image mask;
};

Comparison Compare(const kernel::Image& golden, const kernel::Image& actual) {
  Comparison r;
  r.mask = kernel::Image(actual.width, actual.height, 3);
  for (int y = 0; y < actual.height; ++y) {
    for (int x = 0; x < actual.width; ++x) {
      bool match = false;
      for (int dy = -1; dy <= 1 && !match; ++dy) {
        for (int dx = -1; dx <= 1 && !match; ++dx) {
          const int gx = x + dx, gy = y + dy;
          if (gx < 0 || gy < 0 || gx >= golden.width || gy >= golden.height) continue;
          bool ok = true;
          for (int c = 0; c < 3; ++c) {
            ok = ok && std::abs(int(golden.At(gx, gy, c)) - int(actual.At(x, y, c))) <= 3;
          }
          match = ok;
        }
      }
      if (!match) ++r.bad;
      r.mask.At(x, y, 0) = match ? actual.At(x, y, 0) / 3 : 255;
      r.mask.At(x, y, 1) = match ? actual.At(x, y, 1) / 3 : 0;
      r.mask.At(x, y, 2) = match ? actual.At(x, y, 2) / 3 : 0;
    }
  }
  return r;
}

void CheckGolden(const std::string& name, const Scene& scene, const RenderOptions& options) {
  auto img = Render(scene, options);
  ASSERT_TRUE(img.ok()) << img.error().ToString();
  const std::filesystem::path outDir = std::filesystem::path(COONS_BINARY_DIR) / "render_golden";
  std::filesystem::create_directories(outDir);
  ASSERT_TRUE(io::WritePng((outDir / (name + ".png")).string(), *img).ok());
  const std::filesystem::path golden =
      std::filesystem::path(COONS_SOURCE_DIR) / "tests/render/golden" / (name + ".png");
  const char* update = std::getenv("COONS_UPDATE_GOLDEN");
  if (update && std::string(update) == "1") {
    ASSERT_TRUE(io::WritePng(golden.string(), *img).ok());
    GTEST_SKIP() << "golden image written: " << golden;
  }
  auto g = io::ReadPng(golden.string());
  ASSERT_TRUE(g.ok()) << g.error().ToString();
  ASSERT_EQ(g->width, img->width);
  ASSERT_EQ(g->height, img->height);
  const Comparison c = Compare(*g, *img);
  const int allowed = img->width * img->height / 1000;
  if (c.bad > allowed) {
    const auto maskPath = outDir / (name + "_mask.png");
    (void)io::WritePng(maskPath.string(), c.mask);
    FAIL() << name << ": " << c.bad << " pixels differ (allowed " << allowed << "); mask "
           << maskPath;
  }
}

Scene StillLife() {
  Scene s;
  Material red;
  red.baseColor = {0.7, 0.08, 0.05};
  red.specular = 0.6;
  red.shininess = 64;
  s.objects.push_back(Object(Sphere({0, 0, 1}, 1, 64, 32), red));
  Material blue;
  blue.baseColor = {0.1, 0.25, 0.7};
  s.objects.push_back(Object(Cube({1.3, -0.6, 0}, 0.9), blue));
  Material floor;
  floor.baseColor = {0.75, 0.75, 0.7};
  auto checker = Texture::Checker(256, 8, {0.9, 0.9, 0.9}, {0.25, 0.25, 0.3});
  floor.texture = std::make_shared<const Texture>(std::move(checker).value());
  floor.uvMapping.surface = UvSurface::kPlanar;
  floor.uvMapping.uAxis = {4, 0, 0};
  floor.uvMapping.vAxis = {0, 4, 0};
  s.objects.push_back(Object(Quad(-5, -5, 5, 5, 0), floor));
  Material glass;
  glass.baseColor = {0.3, 0.8, 0.4};
  glass.opacity = 0.45;
  glass.twoSided = true;
  s.objects.push_back(Object(Quad(-2.5, -2.2, -0.5, -1.5, 0.01), glass));
  s.lights = DefaultLights();
  s.camera.eye = {5, -7, 4.5};
  s.camera.center = {0, 0, 0.6};
  s.camera.up = {0, 0, 1};
  s.camera.fovYDegrees = 35;
  return s;
}

TEST(Golden, StillLifePhongShadowsSsaa) {
  RenderOptions o;
  o.width = 320;
  o.height = 240;
  o.ssaa = 2;
  o.shadows = true;
  o.shadowMapSize = 1024;
  CheckGolden("still_life_phong", StillLife(), o);
}

TEST(Golden, StillLifeGouraudWireframe) {
  RenderOptions o;
  o.width = 320;
  o.height = 240;
  o.shading = Shading::kGouraud;
  o.wireframe = true;
  CheckGolden("still_life_gouraud_wire", StillLife(), o);
}

TEST(Golden, FlatFeatureEdgesGaussian) {
  RenderOptions o;
  o.width = 320;
  o.height = 240;
  o.shading = Shading::kFlat;
  o.ssaa = 3;
  o.filter = ResolveFilter::kGaussian;
  o.featureEdges = true;
  o.background = {0.2, 0.22, 0.25, 1.0};
  Scene s = StillLife();
  s.objects.pop_back();
  CheckGolden("still_life_flat_edges", s, o);
}

}  // namespace
}  // namespace coons::render
