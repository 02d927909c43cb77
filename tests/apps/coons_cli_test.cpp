// End-to-end tests of the `coons` command-line tool: they run the real binary.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "coons/io/mesh_readers.h"
#include "coons/io/png.h"
#include "coons/kernel/mesh_checks.h"
#include "coons/kernel/mesh_measures.h"
#include "io/demo_volume.h"

namespace coons {
namespace {

namespace fs = std::filesystem;

struct CliRun {
  int code = -1;
  std::string output;  // stdout and stderr
};

CliRun RunCli(const std::string& args) {
  std::string cmd = std::string(COONS_CLI) + " " + args + " 2>&1";
  CliRun r;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.output.append(buf, n);
  int status = ::pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

fs::path Scratch() {
  fs::path d = fs::temp_directory_path() / ("coons_cli_test_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

const std::string kDemo = std::string(COONS_SOURCE_DIR) + "/examples/demo.scad";

std::string WriteScene(const std::string& name, const std::string& text) {
  fs::path p = Scratch() / name;
  std::ofstream(p) << text;
  return p.string();
}

TEST(CoonsCli, ExportDemoToObjAndStl) {
  const std::string obj = (Scratch() / "demo.obj").string();
  CliRun r = RunCli("export " + kDemo + " -o " + obj);
  ASSERT_EQ(r.code, 0) << r.output;
  auto mesh = io::ReadMesh(obj);
  ASSERT_TRUE(mesh.ok()) << mesh.error().ToString();
  kernel::MeshReport report = kernel::CheckMesh(*mesh);
  EXPECT_TRUE(report.Valid()) << report.Summary();
  EXPECT_TRUE(fs::exists(Scratch() / "demo.mtl"));  // the demo is coloured

  const std::string stl = (Scratch() / "demo.stl").string();
  ASSERT_EQ(RunCli("export " + kDemo + " -o " + stl).code, 0);
  auto fromStl = io::ReadMesh(stl);
  ASSERT_TRUE(fromStl.ok());
  EXPECT_TRUE(kernel::IsClosed(*fromStl));
  // Same solid: float32 STL keeps the volume to ~1e-6 relative.
  const double v = kernel::SignedVolume(*mesh);
  EXPECT_NEAR(kernel::SignedVolume(*fromStl), v, 1e-5 * v);
  EXPECT_EQ(fromStl->TriangleCount(), mesh->TriangleCount());
}

// sRGB encoding (IEC 61966-2-1), written out here rather than taken from the renderer.
double SrgbEncode(double v) {
  v = std::clamp(v, 0.0, 1.0);
  return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
}
double SrgbDecode(double e) {
  return e <= 0.04045 ? e / 12.92 : std::pow((e + 0.055) / 1.055, 2.4);
}

bool IsWhite(const kernel::Image& img, int x, int y) {
  for (int c = 0; c < img.channels; ++c)
    if (img.At(x, y, c) != 255) return false;
  return true;
}

TEST(CoonsCli, RenderDemoToPng) {
  const std::string png = (Scratch() / "demo.png").string();
  // --camera auto: the demo's own camera() is overridden by the framing this test checks.
  CliRun r = RunCli("render " + kDemo + " -o " + png + " --size 320x240 --camera auto");
  ASSERT_EQ(r.code, 0) << r.output;
  auto img = io::ReadPng(png);
  ASSERT_TRUE(img.ok()) << img.error().ToString();
  EXPECT_EQ(img->width, 320);
  EXPECT_EQ(img->height, 240);
  ASSERT_EQ(img->channels, 4);
  // Without --camera the model is framed with a margin of 6 % of the view on each side
  // (FramePoints(..., 0.06)): every vertex projects inside the central 88 %, so the outer
  // 6 % frame of the image is background, white and opaque, exactly. One pixel of slack
  // for the pixel whose centre sits on the margin line.
  const int mx = static_cast<int>(0.06 * 320) - 1, my = static_cast<int>(0.06 * 240) - 1;
  std::size_t notWhite = 0;
  for (int y = 0; y < 240; ++y)
    for (int x = 0; x < 320; ++x)
      if ((x < mx || x >= 320 - mx || y < my || y >= 240 - my) && !IsWhite(*img, x, y)) ++notWhite;
  EXPECT_EQ(notWhite, 0u);
  // The framing is tight: the camera distance is the least that fits every vertex, so some
  // vertex projects onto a margin line and the model reaches it (within 3 pixels).
  auto columnHasModel = [&](int x) {
    for (int y = 0; y < 240; ++y)
      if (!IsWhite(*img, x, y)) return true;
    return false;
  };
  auto rowHasModel = [&](int y) {
    for (int x = 0; x < 320; ++x)
      if (!IsWhite(*img, x, y)) return true;
    return false;
  };
  EXPECT_TRUE(columnHasModel(mx + 3) || columnHasModel(320 - mx - 4) || rowHasModel(my + 3) ||
              rowHasModel(240 - my - 4));
  // Both materials appear: the orange part ([0.85, 0.33, 0.18]: red well above blue) and the
  // steel-blue plate (#4682b4: blue well above red), whatever the lighting.
  std::size_t orange = 0, blue = 0;
  for (int y = 0; y < 240; ++y)
    for (int x = 0; x < 320; ++x) {
      const int red = img->At(x, y, 0), b = img->At(x, y, 2);
      if (red > b + 40) ++orange;
      if (b > red + 40) ++blue;
    }
  EXPECT_GT(orange, 320u * 240u / 50);
  EXPECT_GT(blue, 320u * 240u / 50);
}

// A sphere seen along -x through an orthographic camera, where every pixel can be
// predicted: the silhouette from the tessellation rule, the centre colour from the lighting
// rig of `coons render` and the material of uncoloured parts.
TEST(CoonsCli, RenderSphereHasPredictedSilhouetteAndShading) {
  const std::string scene = WriteScene("ball.scad", "sphere(r = 10, $fn = 64);\n");
  const std::string png = (Scratch() / "ball.png").string();
  const int n = 101;  // odd: pixel 50 is centred on the view axis
  const double fov = 30.0, dist = 50.0, r = 10.0;
  CliRun run = RunCli("render " + scene + " -o " + png + " --size 101x101 --ortho --fov 30" +
                      " --camera 50,0,0,0,0,0,0,0,1");
  ASSERT_EQ(run.code, 0) << run.output;
  auto img = io::ReadPng(png);
  ASSERT_TRUE(img.ok()) << img.error().ToString();
  ASSERT_EQ(img->width, n);
  ASSERT_EQ(img->height, n);
  ASSERT_EQ(img->channels, 4);

  // --camera with --ortho: the view height is 2 d tan(fov / 2), d the eye's distance to the
  // model's box centre (the origin: the tessellation is symmetric). Pixel (x, y) has its
  // centre at world (y, z) = ((x - 50) s, (50 - y) s) with s = height / 101.
  const double s = 2.0 * dist * std::tan(0.5 * fov * kernel::kPi / 180.0) / n;
  // OpenSCAD's sphere rule: $fn = 64 fragments, 32 rings at polar angles (i + 1/2) 180/32
  // degrees, vertices at azimuths 360 j / 64. The outermost points seen from +x: the
  // vertices at azimuth 90 degrees on the two rings next to the equator, and the top ring,
  // both at distance r cos(180/64 degrees) from the axis, so the silhouette's half-extents
  // along the centre row and column are r cos(pi/64) = 9.988 (37.65 pixels: no pixel
  // centre within a third of a pixel of the edge).
  const double halfExtent = r * std::cos(kernel::kPi / 64);
  const int half = static_cast<int>(halfExtent / s);
  ASSERT_EQ(half, 37);
  ASSERT_GT(halfExtent / s - half, 0.3);
  ASSERT_LT(halfExtent / s - half, 0.7);
  int rowCount = 0, columnCount = 0;
  for (int i = 0; i < n; ++i) {
    rowCount += !IsWhite(*img, i, 50);
    columnCount += !IsWhite(*img, 50, i);
  }
  EXPECT_EQ(rowCount, 2 * half + 1);
  EXPECT_EQ(columnCount, 2 * half + 1);
  EXPECT_FALSE(IsWhite(*img, 50 - half, 50));
  EXPECT_FALSE(IsWhite(*img, 50 + half, 50));
  EXPECT_TRUE(IsWhite(*img, 50 - half - 1, 50));
  EXPECT_TRUE(IsWhite(*img, 50 + half + 1, 50));
  // Every pixel centre outside the sphere's disc (radius r) is background, exactly white;
  // every one inside radius r cos(pi/32) is the sphere's (each face plane of the polytope is
  // at least r cos(pi/32) from the centre: a face spans pi/32 in latitude and 2 pi/64 in
  // longitude, so its vertices lie within pi/64 + pi/64 of its middle).
  int wrongOutside = 0, wrongInside = 0;
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const double rho = std::hypot((x - 50) * s, (50 - y) * s);
      if (rho > r && !IsWhite(*img, x, y)) ++wrongOutside;
      if (rho < r * std::cos(kernel::kPi / 32) && IsWhite(*img, x, y)) ++wrongInside;
    }
  EXPECT_EQ(wrongOutside, 0);
  EXPECT_EQ(wrongInside, 0);

  // The centre pixel sees the midpoint of the vertical edge at azimuth 0 between the rings
  // next to the equator. The mesh is symmetric under the half turn about x that swaps those
  // two vertices, so their interpolated (Phong) normal there is exactly +x, towards the eye.
  // In camera coordinates (right = +y, up = +z, back = +x) the render command's rig is: key
  // light towards (-0.45, 0.75, 0.5) with intensity 0.85, white; fill towards (0.7, -0.15,
  // 0.6), 0.3 x (0.85, 0.9, 1); ambient (0.18, 0.18, 0.2). Uncoloured parts are #f9d72c
  // with specular 0.25, shininess 40 (Blinn-Phong: H = normalize(L + V), V = +x).
  const double base[3] = {SrgbDecode(0xf9 / 255.0), SrgbDecode(0xd7 / 255.0),
                          SrgbDecode(0x2c / 255.0)};
  const double ambient[3] = {0.18, 0.18, 0.2};
  struct Rig {
    double l[3], radiance[3];
  };
  const Rig lights[2] = {{{-0.45, 0.75, 0.5}, {0.85, 0.85, 0.85}},
                         {{0.7, -0.15, 0.6}, {0.3 * 0.85, 0.3 * 0.9, 0.3 * 1.0}}};
  double expected[3];
  for (int c = 0; c < 3; ++c) expected[c] = ambient[c] * base[c];
  for (const Rig& light : lights) {
    const double len =
        std::sqrt(light.l[0] * light.l[0] + light.l[1] * light.l[1] + light.l[2] * light.l[2]);
    const double ndl = light.l[2] / len;  // N = (0, 0, 1) in camera coordinates
    const double hx = light.l[0] / len, hy = light.l[1] / len, hz = ndl + 1.0;
    const double ndh = hz / std::sqrt(hx * hx + hy * hy + hz * hz);
    for (int c = 0; c < 3; ++c)
      expected[c] += light.radiance[c] * (base[c] * ndl + 0.25 * std::pow(ndh, 40.0));
  }
  for (int c = 0; c < 3; ++c) {
    const int code = static_cast<int>(std::lround(255.0 * SrgbEncode(expected[c])));
    // One code of slack for float arithmetic in the renderer.
    EXPECT_NEAR(img->At(50, 50, c), code, 1) << "channel " << c;
  }
  EXPECT_EQ(img->At(50, 50, 3), 255);
}

TEST(CoonsCli, InfoPrintsMeasures) {
  CliRun r = RunCli("info " + kDemo);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("closed:         yes"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("components:     2"), std::string::npos);
  EXPECT_NE(r.output.find("genus:          5"), std::string::npos);  // three crossing bores
  EXPECT_NE(r.output.find("valid:          yes"), std::string::npos);
  // The plate (36 x 36 x 2 centred at z = -12) spans x, y in [-18, 18] and z down to -13;
  // the part's top is the cube's face z = 10 (inside the sphere of radius 13.5 off the bore:
  // e.g. (7, 0, 10) is 12.2 from the centre).
  EXPECT_NE(r.output.find("bbox:           [-18, -18, -13] .. [18, 18, 10]\n"), std::string::npos)
      << r.output;
}

TEST(CoonsCli, BadInputIsExitOneWithLocatedMessage) {
  const std::string scene = WriteScene("bad.scad", "cube(1);\nsphere(r = -2.5);\n");
  const std::string out = (Scratch() / "bad.stl").string();
  CliRun r = RunCli("export " + scene + " -o " + out);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.output.find("bad.scad:2:1: sphere radius must be finite and >= 0 (got -2.5)"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(out));
  const std::string syntax = WriteScene("syntax.scad", "cube(1;\n");
  CliRun s = RunCli("info " + syntax);
  EXPECT_EQ(s.code, 1);
  EXPECT_NE(s.output.find("syntax.scad:1:7:"), std::string::npos) << s.output;
}

TEST(CoonsCli, UsageErrorsAreExitTwo) {
  EXPECT_EQ(RunCli("").code, 2);
  EXPECT_EQ(RunCli("frobnicate").code, 2);
  EXPECT_EQ(RunCli("export " + kDemo).code, 2);  // missing -o
  EXPECT_EQ(RunCli("export /nonexistent.scad -o x.stl").code, 2);
}

TEST(CoonsCli, HelpForEverySubcommand) {
  CliRun top = RunCli("--help");
  EXPECT_EQ(top.code, 0);
  for (const char* sub : {"export", "render", "info", "voxelize"}) {
    EXPECT_NE(top.output.find(sub), std::string::npos) << sub;
    CliRun h = RunCli(std::string(sub) + " --help");
    EXPECT_EQ(h.code, 0) << sub;
    EXPECT_NE(h.output.find("Usage:"), std::string::npos) << sub;
  }
}

TEST(CoonsCli, UnknownOutputExtensionLeavesNothing) {
  const std::string out = (Scratch() / "x.fbx").string();
  CliRun r = RunCli("export " + kDemo + " -o " + out);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.output.find("unknown extension '.fbx'"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST(CoonsCli, VoxelizeWritesAValidBlockyMesh) {
  // A frame: the cube [0, 8]^3 with a square hole [2, 6]^2 through it along z. Its bounding
  // box is [0, 8]^3, so --res 8 gives unit voxels whose planes hold every face: no voxel is
  // partial; 8^3 - 4 * 4 * 8 = 384 are full and the 128 of the hole empty.
  const std::string scene =
      WriteScene("vox.scad", "difference() { cube(8); translate([2, 2, -1]) cube([4, 4, 10]); }\n");
  const std::string out = (Scratch() / "vox.obj").string();
  CliRun r = RunCli("voxelize " + scene + " --res 8 -o " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("grid:      8 x 8 x 8 voxels of size 1\n"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("voxels:    full 384, empty 128, partial 0\n"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("volume:    full 384, full+partial 384\n"), std::string::npos)
      << r.output;
  auto mesh = io::ReadMesh(out);
  ASSERT_TRUE(mesh.ok()) << mesh.error().ToString();
  kernel::MeshReport report = kernel::CheckMesh(*mesh);
  EXPECT_TRUE(report.Valid()) << report.Summary();
  // No edge or corner contacts: every vertex on a grid point, the volume exactly 384.
  EXPECT_EQ(kernel::SignedVolume(*mesh), 384.0);
  EXPECT_EQ(kernel::Genus(*mesh), 1);
  // Unit squares between solid and empty voxels, two triangles each: four outer walls of
  // 8 x 8, top and bottom of 64 - 16, four hole walls of 4 x 8: 256 + 96 + 128 = 480.
  EXPECT_EQ(mesh->TriangleCount(), 2u * 480);

  // A sphere of radius 5 ($fn = 32: 16 rings) at --res 10. Full voxels lie inside the
  // polyhedron, full + partial cover it. The polyhedron lies inside the ball of radius 5 and
  // contains the ball of radius 5 cos(pi/16) (a face spans pi/16 in latitude and 2 pi/32 in
  // longitude: its vertices lie within pi/32 + pi/32 of its middle), so
  //   full <= 4/3 pi 5^3   and   full + partial >= 4/3 pi (5 cos(pi/16))^3.
  const std::string ball = WriteScene("ball.scad", "sphere(r = 5, $fn = 32);\n");
  CliRun b = RunCli("voxelize " + ball + " --res 10 -o " + out);
  ASSERT_EQ(b.code, 0) << b.output;
  const std::size_t at = b.output.find("volume:    full ");
  ASSERT_NE(at, std::string::npos) << b.output;
  double full = 0, covering = 0;
  ASSERT_EQ(
      std::sscanf(b.output.c_str() + at, "volume:    full %lf, full+partial %lf", &full, &covering),
      2)
      << b.output;
  const double outer = 4.0 / 3.0 * kernel::kPi * 125.0;
  const double inner = outer * std::pow(std::cos(kernel::kPi / 16), 3);
  EXPECT_LE(full, outer);
  EXPECT_GE(covering, inner);
  // Voxel by voxel. The mesh's box is [-R, R]^3 with R = 5 cos(pi/32) (the rings next to the
  // equator and the polar rings are pi/32 off, and 32 fragments put vertices on both axes),
  // so the grid is 10^3 voxels of h = 2R/10 from -R. A voxel inside the ball of radius
  // 5 cos(pi/16) meets no face and has its centre inside: full. One outside the ball of
  // radius 5 is empty. Full ones have their centre inside radius 5.
  const double R = 5.0 * std::cos(kernel::kPi / 32), h = 2.0 * R / 10.0;
  const double rIn = 5.0 * std::cos(kernel::kPi / 16);
  std::size_t mustFull = 0, mustEmpty = 0, centresIn = 0;
  for (int k = 0; k < 10; ++k)
    for (int j = 0; j < 10; ++j)
      for (int i = 0; i < 10; ++i) {
        double nearest = 0.0, farthest = 0.0, centre = 0.0;
        for (int a : {i, j, k}) {
          const double lo = -R + a * h, hi = lo + h, c = lo + h / 2;
          const double n = lo > 0 ? lo : hi < 0 ? -hi : 0.0;
          const double f = std::max(std::abs(lo), std::abs(hi));
          nearest += n * n;
          farthest += f * f;
          centre += c * c;
        }
        mustFull += std::sqrt(farthest) < rIn;
        mustEmpty += std::sqrt(nearest) > 5.0;
        centresIn += std::sqrt(centre) < 5.0;
      }
  std::size_t nFull = 0, nEmpty = 0, nPartial = 0;
  const std::size_t counts = b.output.find("voxels:    full ");
  ASSERT_NE(counts, std::string::npos) << b.output;
  ASSERT_EQ(std::sscanf(b.output.c_str() + counts, "voxels:    full %zu, empty %zu, partial %zu",
                        &nFull, &nEmpty, &nPartial),
            3);
  EXPECT_EQ(nFull + nEmpty + nPartial, 1000u);
  EXPECT_GE(nFull, mustFull);
  EXPECT_GE(nEmpty, mustEmpty);
  EXPECT_LE(nFull, centresIn);
  EXPECT_NEAR(full, nFull * h * h * h, 1e-9 * full);
  EXPECT_NEAR(covering, (nFull + nPartial) * h * h * h, 1e-9 * covering);
  auto blocky = io::ReadMesh(out);
  ASSERT_TRUE(blocky.ok()) << blocky.error().ToString();
  EXPECT_TRUE(kernel::CheckMesh(*blocky).Valid());

  EXPECT_EQ(RunCli("voxelize " + scene + " --res 0 -o " + out).code, 2);
}

TEST(CoonsCli, BspEngineAgreesWithExactOnTheDemo) {
  CliRun exact = RunCli("info --no-self-intersections " + kDemo);
  CliRun bsp = RunCli("info --no-self-intersections --engine bsp " + kDemo);
  ASSERT_EQ(exact.code, 0) << exact.output;
  ASSERT_EQ(bsp.code, 0) << bsp.output;
  auto volume = [](const std::string& out) {
    std::size_t at = out.find("volume:");
    return at == std::string::npos ? -1.0 : std::stod(out.substr(at + 7));
  };
  const test::VolumeBounds bounds = test::DemoVolumeBounds();  // from the primitives
  EXPECT_GE(volume(exact.output), bounds.lo) << exact.output;
  EXPECT_LE(volume(exact.output), bounds.hi) << exact.output;
  EXPECT_NEAR(volume(bsp.output), volume(exact.output), 1e-6 * volume(exact.output));
  EXPECT_EQ(RunCli("info --engine nosuch " + kDemo).code, 2);
}

TEST(CoonsCli, SnapToleranceOptionControlsNearCoplanarSnapping) {
  // OpenSCAD's issue 517, shifted: a cube minus a copy rotated 120 degrees about its
  // diagonal and moved 3 along x. The rotation permutes the axes (x -> y -> z -> x), so it
  // maps the cube [-5, 5]^3 onto itself up to rounding; moved, it is [-2, 8] x [-5, 5]^2 and
  // the difference is the slab [-5, -2] x [-5, 5]^2: volume 3 * 10 * 10 = 300, area
  // 2 * 100 + 4 * 30 = 320, six rectangles of two triangles each = 12 triangles. The scene
  // language's rotate(120, [1, 1, 1]) is exact (OpenSCAD's axis-angle form with exact degree
  // trigonometry), so the matrix is written out as a rotation that is a few ulps off (the
  // permutation with 2^-53 = 1.1102230246251565e-16 where the zeros are, what a generic
  // axis-angle formula gives). Snapped, the result is exactly that slab. Unsnapped, the
  // rotated faces sit a few ulps off the four nearly shared faces; the exact difference keeps
  // ulp-thin slivers there, which rounding turns into near-flat sheets that the repair keeps
  // valid: still volume 300 to the printed precision, but more than the slab's 12 triangles.
  // (How many more depends on where rounding leaves the sliver vertices; it is not derived
  // here.)
  const fs::path scene = Scratch() / "issue517_shifted.scad";
  const std::string e = "1.1102230246251565e-16";
  std::ofstream(scene) << "difference() { cube(10, true); translate([3, 0, 0]) multmatrix([[" << e
                       << ", " << e << ", 1, 0], [1, " << e << ", " << e << ", 0], [" << e
                       << ", 1, " << e << ", 0], [0, 0, 0, 1]]) cube(10, true); }\n";
  CliRun snapped = RunCli("info " + scene.string());
  ASSERT_EQ(snapped.code, 0) << snapped.output;
  EXPECT_NE(snapped.output.find("triangles:      12\n"), std::string::npos) << snapped.output;
  EXPECT_NE(snapped.output.find("volume:         300\n"), std::string::npos) << snapped.output;
  EXPECT_NE(snapped.output.find("area:           320\n"), std::string::npos) << snapped.output;
  EXPECT_NE(snapped.output.find("bbox:           [-5, -5, -5] .. [-2, 5, 5]\n"), std::string::npos)
      << snapped.output;
  EXPECT_NE(snapped.output.find("valid:          yes"), std::string::npos) << snapped.output;
  EXPECT_EQ(snapped.output.find("[warning]"), std::string::npos) << snapped.output;
  CliRun raw = RunCli("info --snap-tolerance 0 " + scene.string());
  ASSERT_EQ(raw.code, 0) << raw.output;
  const std::size_t tri = raw.output.find("triangles:");
  ASSERT_NE(tri, std::string::npos) << raw.output;
  EXPECT_GT(std::stoul(raw.output.substr(tri + 10)), 12u) << raw.output;
  EXPECT_NE(raw.output.find("volume:         300\n"), std::string::npos) << raw.output;
  EXPECT_NE(raw.output.find("valid:          yes"), std::string::npos) << raw.output;
  CliRun bad = RunCli("info --snap-tolerance -1 " + scene.string());
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.output.find("--snap-tolerance"), std::string::npos) << bad.output;
}

}  // namespace
}  // namespace coons
