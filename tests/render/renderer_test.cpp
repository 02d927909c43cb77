#include "coons/render/renderer.h"

#include <gtest/gtest.h>

#include <cmath>

#include "coons/render/normals.h"
#include "coons/render/texture.h"
#include "test_scenes.h"

namespace coons::render {
namespace {

using kernel::Vec3;
using namespace coons::render::testing;

std::uint64_t Hash(const kernel::Image& img) {
  std::uint64_t h = 1469598103934665603ull;
  for (std::uint8_t b : img.pixels) h = (h ^ b) * 1099511628211ull;
  return h;
}

Scene QuadScene(double lightAngleDegrees) {
  Scene s;
  s.objects.push_back(Object(Quad(-1, -1, 1, 1, 0)));
  const double a = lightAngleDegrees * kernel::kPi / 180.0;
  s.lights = {DirectionalLight({-std::sin(a), 0.0, -std::cos(a)})};
  s.ambientLight = {0, 0, 0};
  s.camera = TopOrtho(0, 0, 4);
  return s;
}

TEST(Render, FlatLitQuadIsExactlyNDotL) {
  for (Shading shading : {Shading::kFlat, Shading::kGouraud, Shading::kPhong}) {
    RenderOptions o;
    o.width = o.height = 40;
    o.shading = shading;
    o.background = {0, 0, 0, 1};
    auto img = RenderLinear(QuadScene(60.0), o);
    ASSERT_TRUE(img.ok()) << img.error().ToString();
    // The quad spans pixels [10, 30) on both axes; N.L = cos 60 = 0.5, albedo 0.8.
    for (int y = 0; y < 40; ++y)
      for (int x = 0; x < 40; ++x) {
        const bool in = x >= 10 && x < 30 && y >= 10 && y < 30;
        const float* p = img->At(x, y);
        for (int c = 0; c < 3; ++c) {
          ASSERT_NEAR(p[c], in ? 0.4f : 0.0f, 1e-6f)
              << x << "," << y << " shading " << int(shading);
        }
        ASSERT_EQ(p[3], 1.0f);
      }
    EXPECT_EQ(ToLinear8(*img).At(20, 20, 0), 102);  // round(255 * 0.4)
  }
}

TEST(Render, CubeFaceOnHasExactPixelValuesAndRepeats) {
  Scene s;
  s.objects.push_back(Object(Cube()));
  s.lights = {DirectionalLight({0, -1, -1})};
  s.ambientLight = {0.1, 0.1, 0.1};
  s.camera.eye = {0.5, 0.5, 5};
  s.camera.center = {0.5, 0.5, 0.5};
  s.camera.up = {0, 1, 0};
  s.camera.fovYDegrees = 30;
  RenderOptions o;
  o.width = 64;
  o.height = 48;
  o.shading = Shading::kFlat;
  auto a = Render(s, o);
  ASSERT_TRUE(a.ok()) << a.error().ToString();
  const std::uint8_t expected = EncodeSrgb8(static_cast<float>(0.8 * 0.1 + 0.8 * std::sqrt(0.5)));
  // The top face (z = 1, distance 4) spans tan(half) = 0.5 / 4 of a half-height of
  // tan(15 deg): +-0.4665 of the half-height 24 px = +-11.2 px around the centre (32, 24).
  int inside = 0;
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 64; ++x) {
      const double dx = std::abs(x + 0.5 - 32), dy = std::abs(y + 0.5 - 24);
      const double half = 0.125 / std::tan(15 * kernel::kPi / 180) * 24;
      if (dx < half - 1 && dy < half - 1) {
        ++inside;
        for (int c = 0; c < 3; ++c) ASSERT_EQ(a->At(x, y, c), expected) << x << "," << y;
      } else if (dx > half + 1 || dy > half + 1) {
        for (int c = 0; c < 3; ++c) ASSERT_EQ(a->At(x, y, c), 255) << x << "," << y;
      }
    }
  EXPECT_GT(inside, 300);
  auto b = Render(s, o);
  ASSERT_TRUE(b.ok());
  EXPECT_EQ(a->pixels, b->pixels);
}

Scene BusyScene() {
  Scene s;
  Material red;
  red.baseColor = {0.8, 0.1, 0.1};
  red.specular = 0.5;
  s.objects.push_back(Object(Sphere({0, 0, 1}, 1, 48, 24), red));
  s.objects.push_back(Object(Cube({1.2, -0.5, 0}, 0.8)));
  s.objects.push_back(Object(Quad(-4, -4, 4, 4, 0)));
  Material glass;
  glass.baseColor = {0.2, 0.4, 0.9};
  glass.opacity = 0.4;
  glass.twoSided = true;
  s.objects.push_back(Object(Quad(-2, -3, 1, -1, 0.5), glass));
  s.lights = DefaultLights();
  Light spot;
  spot.type = LightType::kSpot;
  spot.position = {3, -3, 4};
  spot.direction = Vec3(-3, 3, -4);
  s.lights.push_back(spot);
  Light point;
  point.type = LightType::kPoint;
  point.position = {-2, 2, 3};
  point.intensity = 0.5;
  s.lights.push_back(point);
  s.camera.eye = {4, -6, 4};
  s.camera.center = {0, 0, 0.5};
  s.camera.up = {0, 0, 1};
  return s;
}

TEST(Render, ImageDoesNotDependOnThreadCount) {
  RenderOptions o;
  o.width = 160;
  o.height = 120;
  o.ssaa = 2;
  o.shadows = true;
  o.shadowMapSize = 512;
  o.filter = ResolveFilter::kTent;
  o.wireframe = true;
  for (Shading sh : {Shading::kGouraud, Shading::kPhong}) {
    o.shading = sh;
    std::uint64_t first = 0;
    for (int threads : {1, 2, 8, 8}) {
      o.threads = threads;
      auto img = Render(BusyScene(), o);
      ASSERT_TRUE(img.ok()) << img.error().ToString();
      if (first == 0) first = Hash(*img);
      EXPECT_EQ(Hash(*img), first) << "threads " << threads;
    }
  }
}

TEST(Render, ShadowedHalfPlane) {
  Scene s;
  s.objects.push_back(Object(Quad(-5, -5, 5, 5, 0)));
  // A downward-facing blocker over x < 0: culled from the camera above (not two-sided) but
  // it still casts its shadow.
  s.objects.push_back(Object(Quad(-20, -20, 0, 20, 2, /*down=*/true)));
  s.lights = {DirectionalLight({0, 0, -1})};
  s.ambientLight = {0.1, 0.1, 0.1};
  s.camera = TopOrtho(0, 0, 8);
  RenderOptions o;
  o.width = o.height = 64;
  o.shading = Shading::kPhong;
  for (bool shadows : {false, true}) {
    o.shadows = shadows;
    auto img = RenderLinear(s, o);
    ASSERT_TRUE(img.ok()) << img.error().ToString();
    for (int y = 4; y < 60; ++y) {
      for (int x = 4; x < 60; ++x) {
        if (std::abs(x - 32) < 3) continue;  // The PCF penumbra.
        const float expected = (shadows && x < 32) ? 0.08f : 0.88f;
        ASSERT_NEAR(img->At(x, y)[0], expected, 1e-5f) << x << "," << y << " shadows " << shadows;
      }
    }
  }
}

TEST(Render, SupersamplingAveragesCoverage) {
  Scene s;
  Material m;
  m.baseColor = {0, 0, 0};
  s.objects.push_back(Object(Quad(-5, -5, 0.5, 5, 0), m));
  s.lights = {};
  s.camera = TopOrtho(0, 0, 10);
  RenderOptions o;
  o.width = o.height = 10;
  o.background = {1, 1, 1, 1};
  for (int n : {1, 2, 4}) {
    o.ssaa = n;
    auto img = RenderLinear(s, o);
    ASSERT_TRUE(img.ok());
    // Pixel 5 spans x in [0, 1]: half covered.
    const float expected = n == 1 ? 1.0f : 0.5f;  // Without AA the centre (0.5) is on the edge,
                                                  // a right edge: not covered.
    EXPECT_NEAR(img->At(5, 5)[0], expected, 1e-6f) << n;
    EXPECT_NEAR(img->At(4, 5)[0], 0.0f, 1e-6f);
    EXPECT_NEAR(img->At(6, 5)[0], 1.0f, 1e-6f);
  }
  o.ssaa = 2;
  o.antiAliasing = AntiAliasing::kMultisample;
  auto img = RenderLinear(s, o);
  ASSERT_TRUE(img.ok());
  EXPECT_NEAR(img->At(5, 5)[0], 0.5f, 1e-6f);
}

TEST(Render, TransparentQuadBlendsOverBackground) {
  Scene s;
  Material m;
  m.baseColor = {1, 0, 0};
  m.diffuse = 0;
  m.opacity = 0.5;
  s.objects.push_back(Object(Quad(-1, -1, 1, 1, 0), m));
  s.ambientLight = {1, 1, 1};
  s.lights = {};
  s.camera = TopOrtho(0, 0, 4);
  RenderOptions o;
  o.width = o.height = 20;
  o.background = {1, 1, 1, 1};
  auto img = RenderLinear(s, o);
  ASSERT_TRUE(img.ok());
  EXPECT_NEAR(img->At(10, 10)[0], 1.0f, 1e-6f);
  EXPECT_NEAR(img->At(10, 10)[1], 0.5f, 1e-6f);
  EXPECT_NEAR(img->At(10, 10)[2], 0.5f, 1e-6f);
  EXPECT_NEAR(img->At(1, 1)[1], 1.0f, 1e-6f);
}

TEST(Render, PainterMatchesZBufferWithoutCyclicOverlap) {
  Scene s;
  s.objects.push_back(Object(Cube({0, 0, 0}, 1)));
  s.objects.push_back(Object(Cube({0.5, 0.4, 2}, 1)));
  s.objects.push_back(Object(Cube({-0.4, 0.6, 4}, 1)));
  s.objects.push_back(Object(Sphere({0.3, 0.3, 6}, 0.6, 24, 12)));
  s.lights = DefaultLights();
  s.camera.eye = {1, 2, 12};
  s.camera.center = {0.3, 0.4, 0};
  s.camera.up = {0, 1, 0};
  RenderOptions o;
  o.width = 120;
  o.height = 90;
  auto z = Render(s, o);
  o.visibility = Visibility::kPainter;
  auto p = Render(s, o);
  ASSERT_TRUE(z.ok() && p.ok());
  EXPECT_EQ(z->pixels, p->pixels);
  // And it is not trivially so: reversing the scene order still gives the same image.
  std::reverse(s.objects.begin(), s.objects.end());
  auto r = Render(s, o);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(z->pixels, r->pixels);
}

// Three sticks, each passing over the next: no back-to-front order of whole triangles
// exists, so painter's mode must split them (the kernel's BSP tree does).
TEST(Render, PainterHandlesCyclicOverlapThroughTheBspTree) {
  Scene s;
  const double r = 1.0;
  kernel::Vec3 P[3];
  for (int i = 0; i < 3; ++i) {
    const double a = kernel::kPi / 2 + 2 * kernel::kPi * i / 3;
    P[i] = {r * std::cos(a), r * std::sin(a), 0};
  }
  const kernel::Vec3 colors[3] = {{0.9, 0.1, 0.1}, {0.1, 0.8, 0.1}, {0.1, 0.2, 0.9}};
  for (int i = 0; i < 3; ++i) {
    const kernel::Vec3 a = P[i], b = P[(i + 1) % 3];
    const kernel::Vec3 d = glm::normalize(b - a), side(-d.y, d.x, 0);
    const kernel::Vec3 s0 = a - 0.6 * d, s1 = b + 0.6 * d;
    kernel::Mesh m;
    m.positions = {s0 - 0.15 * side, s1 - 0.15 * side + kernel::Vec3(0, 0, 1),
                   s1 + 0.15 * side + kernel::Vec3(0, 0, 1), s0 + 0.15 * side};
    m.triangles = {{0, 1, 2}, {0, 2, 3}};
    Material mat;
    mat.baseColor = colors[i];
    mat.twoSided = true;
    s.objects.push_back(Object(m, mat));
  }
  s.lights = {DirectionalLight({0, 0, -1})};
  s.camera = TopOrtho(0, 0, 4);
  RenderOptions o;
  o.width = o.height = 120;
  o.shading = Shading::kFlat;
  auto z = Render(s, o);
  o.visibility = Visibility::kPainter;
  auto p = Render(s, o);
  ASSERT_TRUE(z.ok() && p.ok());
  int differ = 0;
  for (std::size_t i = 0; i < z->pixels.size(); i += 4) {
    differ += z->pixels[i] != p->pixels[i] || z->pixels[i + 1] != p->pixels[i + 1] ||
              z->pixels[i + 2] != p->pixels[i + 2];
  }
  EXPECT_LE(differ, 3);  // At most a T-junction sample or two.
  // The overlap is cyclic: at triangle corner P[i + 1], stick i (near its high end) is on
  // top of stick i + 1 (near its low end).
  for (int i = 0; i < 3; ++i) {
    const kernel::Vec3 c = P[(i + 1) % 3];
    const int px = static_cast<int>((c.x + 2) * 30), py = static_cast<int>((2 - c.y) * 30);
    int best = 0;
    for (int ch = 1; ch < 3; ++ch)
      if (p->At(px, py, ch) > p->At(px, py, best)) best = ch;
    const int expected = i == 0 ? 0 : (i == 1 ? 1 : 2);
    EXPECT_EQ(best, expected) << "corner " << i;
  }
}

// Bump mapping perturbs the normal by the height map's gradient (P'u = Pu + Bu N): a checker
// height map leaves the normal alone inside its cells and tilts it at cell borders.
TEST(Render, BumpMapTiltsNormalsOnlyWhereHeightChanges) {
  Scene s = QuadScene(0);
  auto checker = Texture::Checker(64, 2, {0, 0, 0}, {1, 1, 1});
  ASSERT_TRUE(checker.ok());
  Material m;
  m.bumpMap = std::make_shared<const Texture>(std::move(checker).value());
  m.bumpScale = 0.05;
  m.uvMapping.surface = UvSurface::kPlanar;
  m.uvMapping.origin = {0.05, 0, 0};  // u = (x - 0.05) / 2: a cell border at x = 0.05, the
  m.uvMapping.uAxis = {2, 0, 0};      // centre of pixel column 20.
  m.uvMapping.vAxis = {0, 2, 0};
  s.objects[0].material = m;
  RenderOptions o;
  o.width = o.height = 40;
  o.shading = Shading::kPhong;
  auto img = RenderLinear(s, o);
  ASSERT_TRUE(img.ok()) << img.error().ToString();
  EXPECT_NEAR(img->At(15, 15)[0], 0.8f, 1e-5f);  // u = -0.225: inside a cell.
  EXPECT_NEAR(img->At(25, 25)[0], 0.8f, 1e-5f);
  const float border = img->At(20, 15)[0];
  EXPECT_LT(border, 0.75f);  // Tilted by the step at x = 0.
  EXPECT_GT(border, 0.0f);   // Still facing the light.
}

TEST(Render, SpotLightConeAndPointLight) {
  Scene s;
  s.objects.push_back(Object(Quad(-10, -10, 10, 10, 0)));
  Light spot;
  spot.type = LightType::kSpot;
  spot.position = {0, 0, 5};
  spot.direction = {0, 0, -1};
  spot.spotInnerDegrees = 10;
  spot.spotOuterDegrees = 15;
  s.lights = {spot};
  s.ambientLight = {0, 0, 0};
  s.camera = TopOrtho(0, 0, 20);
  RenderOptions o;
  o.width = o.height = 41;
  o.background = {0, 0, 1, 1};
  auto img = RenderLinear(s, o);
  ASSERT_TRUE(img.ok());
  // Centre pixel: straight below the light, N.L ~ 1, no attenuation.
  EXPECT_NEAR(img->At(20, 20)[0], 0.8f, 1e-3f);
  // tan 15 deg * 5 = 1.34 units = 2.7 px: at 6 px the spot is dark.
  EXPECT_EQ(img->At(26, 20)[0], 0.0f);
  s.lights[0].type = LightType::kPoint;
  s.lights[0].attenuation = {0, 0, 1};  // 1 / d^2.
  auto pt = RenderLinear(s, o);
  ASSERT_TRUE(pt.ok());
  EXPECT_NEAR(pt->At(20, 20)[0], 0.8f / 25.0f, 1e-4f);
  // Off centre at distance r: N.L = 5 / d, radiance 1 / d^2 with d^2 = 25 + r^2.
  const double r = (26 + 0.5 - 20.5) * 20.0 / 41.0;
  const double d2 = 25 + r * r;
  EXPECT_NEAR(pt->At(26, 20)[0], 0.8 * 5 / std::sqrt(d2) / d2, 1e-4);
}

TEST(Render, WireframeDrawsEdges) {
  Scene s = QuadScene(0);
  RenderOptions o;
  o.width = o.height = 40;
  o.background = {1, 1, 1, 1};
  auto plain = RenderLinear(s, o);
  o.wireframe = true;
  o.lineColor = {0, 0, 0};
  auto wire = RenderLinear(s, o);
  ASSERT_TRUE(plain.ok() && wire.ok());
  // The diagonal (0,0)-(2,2)... from (10,30) to (30,10) in pixels passes pixel (20,19/20).
  EXPECT_LT(wire->At(20, 19)[0] + wire->At(20, 20)[0], plain->At(20, 20)[0] * 2 - 0.5f);
  // Far from any edge nothing changes.
  EXPECT_EQ(wire->At(14, 14)[0], plain->At(14, 14)[0]);
  // The quad's border edge at x = 10.
  EXPECT_LT(wire->At(10, 20)[0], 0.6f);
}

TEST(Render, OptionErrorsNameTheValue) {
  RenderOptions o;
  o.ssaa = 5;
  auto r = Render(QuadScene(0), o);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code(), ErrorCode::kInvalidArgument);
  EXPECT_NE(r.error().message().find("ssaa (5)"), std::string::npos);
  o = {};
  o.width = 0;
  EXPECT_FALSE(Render(QuadScene(0), o).ok());
  Scene s = QuadScene(0);
  s.camera.center = s.camera.eye;
  auto c = Render(s, RenderOptions{});
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.error().message().find("same point"), std::string::npos);
  s = QuadScene(0);
  s.objects[0].mesh = nullptr;
  EXPECT_FALSE(Render(s, RenderOptions{}).ok());
  s = QuadScene(0);
  s.objects[0].material.opacity = 2;
  auto m = Render(s, RenderOptions{});
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.error().message().find("opacity (2"), std::string::npos);
}

TEST(Normals, CreaseAngleKeepsHardEdges) {
  const NormalMesh sharp = ComputeCreaseNormals(Cube(), 30.0);
  EXPECT_EQ(sharp.positions.size(), 24u);
  for (const auto& n : sharp.normals) {
    EXPECT_NEAR(std::abs(n.x) + std::abs(n.y) + std::abs(n.z), 1.0, 1e-12);
  }
  const NormalMesh smooth = ComputeCreaseNormals(Cube(), 100.0);
  EXPECT_EQ(smooth.positions.size(), 8u);
  for (const auto& n : smooth.normals)
    EXPECT_GT(std::abs(n.x) * std::abs(n.y) * std::abs(n.z), 0.1);
}

TEST(Texture, MipLevelForKnownDerivatives) {
  auto t = Texture::Checker(256, 8, {0, 0, 0}, {1, 1, 1});
  ASSERT_TRUE(t.ok());
  EXPECT_EQ(t->LevelCount(), 9);
  EXPECT_DOUBLE_EQ(t->MipLevel({1.0 / 256, 0}, {0, 1.0 / 256}), 0.0);
  EXPECT_DOUBLE_EQ(t->MipLevel({4.0 / 256, 0}, {0, 1.0 / 256}), 2.0);
  EXPECT_DOUBLE_EQ(t->MipLevel({0.5 / 256, 0}, {0, 0.5 / 256}), 0.0);
  EXPECT_NEAR(t->MipLevel({3.0 / 256, 4.0 / 256}, {0, 1.0 / 256}), std::log2(5.0), 1e-12);
  EXPECT_DOUBLE_EQ(t->MipLevel({1000.0, 0}, {0, 0}), 8.0);
  // The coarsest level of a balanced checker is the mean.
  EXPECT_NEAR(t->Texel(8, 0, 0).x, 0.5, 1e-6);
  // Bilinear halfway between texel centres of two different cells.
  auto c = Texture::Checker(2, 2, {0, 0, 0}, {1, 1, 1});
  ASSERT_TRUE(c.ok());
  EXPECT_NEAR(c->Sample({0.5, 0.25}, 0.0).x, 0.5, 1e-6);
  EXPECT_NEAR(c->Sample({0.25, 0.25}, 0.0).x, 0.0, 1e-6);
  EXPECT_FALSE(Texture::Checker(4, 8, {}, {}).ok());
}

TEST(Texture, WrapModes) {
  auto img = kernel::Image(2, 1, 1);
  img.pixels = {0, 255};
  for (WrapMode w : {WrapMode::kRepeat, WrapMode::kClamp, WrapMode::kMirror}) {
    auto t = Texture::FromImage(img, w, TextureFilter::kNearest);
    ASSERT_TRUE(t.ok());
    const double v = t->Texel(0, 2, 0).x;
    EXPECT_DOUBLE_EQ(v, w == WrapMode::kRepeat ? 0.0 : 1.0);
    EXPECT_DOUBLE_EQ(t->Texel(0, -1, 0).x, w == WrapMode::kRepeat ? 1.0 : 0.0);
  }
}

TEST(Camera, FrameBoxFitsTheBox) {
  Camera base;
  base.eye = {3, -5, 2};
  base.center = {0, 0, 0};
  kernel::AABB box;
  box.Extend(Vec3(-1, -2, -3));
  box.Extend(Vec3(4, 5, 6));
  const Camera c = FrameBox(box, base, 4.0 / 3.0, 0.05);
  const kernel::Mat4 vp = ProjectionMatrix(c, 4.0 / 3.0) * ViewMatrix(c);
  double maxAbs = 0.0;
  for (int i = 0; i < 8; ++i) {
    const Vec3 p((i & 1) ? 4 : -1, (i & 2) ? 5 : -2, (i & 4) ? 6 : -3);
    const kernel::Vec4 q = vp * kernel::Vec4(p, 1.0);
    EXPECT_GT(q.z / q.w, 0.0);
    EXPECT_LT(q.z / q.w, 1.0);
    maxAbs = std::max({maxAbs, std::abs(q.x / q.w), std::abs(q.y / q.w)});
  }
  EXPECT_NEAR(maxAbs, 0.9, 1e-9);  // One corner touches the margin.
}

TEST(Camera, OpenScadViewport) {
  const Camera c = FromOpenScadViewport({90, 0, 0}, {1, 2, 3}, 10);
  EXPECT_NEAR(c.eye.x, 1, 1e-12);
  EXPECT_NEAR(c.eye.y, 2 - 10, 1e-12);
  EXPECT_NEAR(c.eye.z, 3, 1e-12);
  EXPECT_NEAR(c.up.z, 1, 1e-12);
}

}  // namespace
}  // namespace coons::render
