// The continuity-check shadings: zebra stripes against the reflection law on planes and a
// sphere, and the mean-curvature map against 1/r.

#include <gtest/gtest.h>

#include <cmath>

#include "coons/render/renderer.h"
#include "test_scenes.h"

namespace coons::render {
namespace {

using kernel::Vec3;
using namespace coons::render::testing;

constexpr int kSize = 64;

// Orthographic, looking along +y at the origin with z up, `height` world units tall.
Camera SideOrtho(double height) {
  Camera c;
  c.projection = Projection::kOrthographic;
  c.eye = {0, -10, 0};
  c.center = {0, 0, 0};
  c.up = {0, 0, 1};
  c.orthoHeight = height;
  c.nearPlane = 1;
  c.farPlane = 20;
  return c;
}

LinearImage RenderScene(kernel::Mesh mesh, const Camera& cam, const RenderOptions& base) {
  Scene s;
  s.objects.push_back(Object(std::move(mesh)));
  s.camera = cam;
  RenderOptions o = base;
  o.width = o.height = kSize;
  o.background = {0.5, 0.5, 0.5, 1};
  auto img = RenderLinear(s, o);
  EXPECT_TRUE(img.ok()) << img.error().ToString();
  return img.ok() ? *img : LinearImage(kSize, kSize);
}

// The quad [-1, 1]^2 tilted by `degrees` about the x axis (normal (0, -sin a, cos a)).
kernel::Mesh TiltedQuad(double degrees) {
  kernel::Mesh m = Quad(-1, -1, 1, 1, 0);
  const double a = degrees * kernel::kPi / 180.0;
  for (Vec3& p : m.positions) p = {p.x, p.y * std::cos(a), p.y * std::sin(a)};
  return m;
}

float Grey(const LinearImage& img, int x, int y) { return img.At(x, y)[0]; }

TEST(Zebra, PlanesShowTheStripeOfTheirReflectionAngle) {
  // Seen from +z with up +y, a plane whose normal leans by a toward -y, n = (0, -sin a, cos a),
  // reflects the view direction to r = (0, -sin 2a, cos 2a), at theta = 90 + 2a from the up
  // axis: band floor(theta / 180 * stripes), white when even.
  struct Case {
    double tilt;
    int stripes;
    float expect;
  };
  for (const Case c : {Case{0, 16, 1.0f},       // 90 deg: band 8
                       Case{0, 3, 0.0f},        // 90 deg: band 1
                       Case{10, 16, 0.0f},      // 110 deg: band 9
                       Case{15, 16, 1.0f},      // 120 deg: band 10
                       Case{30, 16, 0.0f},      // 150 deg: band 13
                       Case{-20, 16, 1.0f}}) {  // 50 deg: band 4
    RenderOptions o;
    o.shading = Shading::kZebra;
    o.zebra.stripes = c.stripes;
    const LinearImage img = RenderScene(TiltedQuad(c.tilt), TopOrtho(0, 0, 4), o);
    for (int y = 20; y < 44; ++y)
      for (int x = 20; x < 44; ++x)
        ASSERT_EQ(Grey(img, x, y), c.expect) << "tilt " << c.tilt << " at " << x << "," << y;
    EXPECT_EQ(Grey(img, 2, 2), 0.5f);  // background
  }
  // An explicit axis along the view: theta = 0 on a facing plane, band 0, white.
  RenderOptions o;
  o.shading = Shading::kZebra;
  o.zebra.stripes = 3;
  o.zebra.axis = {0, 0, 5};
  EXPECT_EQ(Grey(RenderScene(TiltedQuad(0), TopOrtho(0, 0, 4), o), 32, 32), 1.0f);
}

TEST(Zebra, SphereStripesFollowTheReflectionLaw) {
  // Unit sphere seen from -y, up z. On the centre column at height z the normal is
  // (0, -sqrt(1 - z^2), z); the reflected view ray makes cos theta = 2 z sqrt(1 - z^2) with up.
  const int stripes = 8;
  RenderOptions o;
  o.shading = Shading::kZebra;
  o.zebra.stripes = stripes;
  o.cullBackFaces = true;
  const double height = 2.5;
  const LinearImage img = RenderScene(Sphere({0, 0, 0}, 1.0, 192, 96), SideOrtho(height), o);
  int checked = 0, white = 0;
  for (int y = 0; y < kSize; ++y) {
    const double z = (kSize / 2.0 - (y + 0.5)) * height / kSize;
    if (std::abs(z) > 0.95) continue;
    const double theta = std::acos(2 * z * std::sqrt(1 - z * z));
    const double band = theta / kernel::kPi * stripes;
    const double frac = band - std::floor(band);
    if (frac < 0.2 || frac > 0.8) continue;  // near a stripe edge the mesh normal decides
    const float expect = static_cast<int>(band) % 2 == 0 ? 1.0f : 0.0f;
    // Pixel column 31 has its centre at x = -0.5 * height / kSize, close to the centre line.
    EXPECT_EQ(Grey(img, 32, y), expect) << "row " << y << " z " << z << " band " << band;
    ++checked;
    white += expect == 1.0f;
  }
  EXPECT_GT(checked, 20);
  EXPECT_GT(white, 5);
  EXPECT_LT(white, checked - 5);
}

TEST(Curvature, SphereShowsOneOverItsRadius) {
  // Radius 2: H = 0.5. With range 1 the colour is halfway from white to red; the centre pixel
  // faces the viewer, so the view-angle shade is 1.
  RenderOptions o;
  o.shading = Shading::kCurvature;
  o.curvature.range = 1.0;
  const LinearImage img = RenderScene(Sphere({0, 0, 0}, 2.0, 128, 64), SideOrtho(5), o);
  const float* p = img.At(32, 32);
  EXPECT_NEAR(p[0], 0.95f, 0.01f);
  EXPECT_NEAR(p[1], 0.55f, 0.01f);
  EXPECT_NEAR(p[2], 0.55f, 0.01f);
  // Automatic range: every vertex has H ~ 0.5, so the map saturates to red.
  o.curvature.range = 0.0;
  const LinearImage autoImg = RenderScene(Sphere({0, 0, 0}, 2.0, 128, 64), SideOrtho(5), o);
  EXPECT_NEAR(autoImg.At(32, 32)[0], 0.9f, 0.02f);
  EXPECT_NEAR(autoImg.At(32, 32)[1], 0.1f, 0.02f);
  // A plane is flat: white, whatever the range.
  o.curvature.range = 1.0;
  const LinearImage plane = RenderScene(Quad(-1, -1, 1, 1, 0), TopOrtho(0, 0, 4), o);
  EXPECT_NEAR(plane.At(32, 32)[0], 1.0f, 1e-6f);
  EXPECT_NEAR(plane.At(32, 32)[2], 1.0f, 1e-6f);
}

TEST(SurfaceAnalysis, BadOptionsAreRejected) {
  Scene s;
  s.objects.push_back(Object(Quad(-1, -1, 1, 1, 0)));
  s.camera = TopOrtho(0, 0, 4);
  RenderOptions o;
  o.shading = Shading::kZebra;
  o.zebra.stripes = 0;
  auto img = RenderLinear(s, o);
  ASSERT_FALSE(img.ok());
  EXPECT_EQ(img.error().message(), "zebra stripes (0) must be in [1, 1000]");
  o.zebra.stripes = 4;
  o.curvature.range = -1;
  img = RenderLinear(s, o);
  ASSERT_FALSE(img.ok());
  EXPECT_EQ(img.error().message(), "curvature range (-1) must be finite and >= 0");
}

}  // namespace
}  // namespace coons::render
