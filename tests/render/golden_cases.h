#pragma once
// The scenes and options of the golden-image tests, shared by golden_test.cpp (which compares
// renders with tests/render/golden/*.png) and update_golden.cpp (the `coons_update_golden`
// tool that rewrites those files). One list, so the tool cannot drift from the test.

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "coons/render/renderer.h"
#include "test_scenes.h"

namespace coons::render::testing {

struct GoldenCase {
  std::string name;  ///< tests/render/golden/<name>.png
  Scene scene;
  RenderOptions options;
};

/// Where the golden images live in the source tree.
inline std::filesystem::path GoldenDir() {
  return std::filesystem::path(COONS_SOURCE_DIR) / "tests/render/golden";
}

inline Scene StillLife() {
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

/// The comparison rule: a pixel matches when some golden pixel within one pixel of it has
/// every colour channel within 3/255; `mask` shows the actual image dimmed, bad pixels red.
struct GoldenComparison {
  int bad = 0;
  kernel::Image mask;
};

inline GoldenComparison CompareWithGolden(const kernel::Image& golden,
                                          const kernel::Image& actual) {
  GoldenComparison r;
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

/// Every golden image: its name, scene and options.
inline std::vector<GoldenCase> GoldenCases() {
  std::vector<GoldenCase> cases;
  {
    RenderOptions o;
    o.width = 320;
    o.height = 240;
    o.ssaa = 2;
    o.shadows = true;
    o.shadowMapSize = 1024;
    cases.push_back({"still_life_phong", StillLife(), o});
  }
  {
    RenderOptions o;
    o.width = 320;
    o.height = 240;
    o.shading = Shading::kGouraud;
    o.wireframe = true;
    cases.push_back({"still_life_gouraud_wire", StillLife(), o});
  }
  {
    RenderOptions o;
    o.width = 320;
    o.height = 240;
    o.shading = Shading::kFlat;
    o.ssaa = 3;
    o.filter = ResolveFilter::kGaussian;
    o.featureEdges = true;
    o.background = {0.2, 0.22, 0.25, 1.0};
    Scene s = StillLife();
    s.objects.pop_back();  // without the glass
    cases.push_back({"still_life_flat_edges", s, o});
  }
  return cases;
}

/// The case called `name`; throws std::out_of_range if there is none.
inline GoldenCase GoldenCaseNamed(const std::string& name) {
  for (GoldenCase& c : GoldenCases())
    if (c.name == name) return c;
  throw std::out_of_range("no golden case " + name);
}

}  // namespace coons::render::testing
