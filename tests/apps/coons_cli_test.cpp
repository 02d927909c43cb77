// End-to-end tests of the `coons` command-line tool: they run the real binary.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "coons/io/mesh_readers.h"
#include "coons/io/png.h"
#include "coons/kernel/mesh_checks.h"
#include "coons/kernel/mesh_measures.h"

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

TEST(CoonsCli, RenderDemoToPng) {
  const std::string png = (Scratch() / "demo.png").string();
  CliRun r = RunCli("render " + kDemo + " -o " + png + " --size 320x240");
  ASSERT_EQ(r.code, 0) << r.output;
  auto img = io::ReadPng(png);
  ASSERT_TRUE(img.ok()) << img.error().ToString();
  EXPECT_EQ(img->width, 320);
  EXPECT_EQ(img->height, 240);
  // Not a single colour: the model covers part of the background.
  std::size_t differing = 0;
  const int c = img->channels;
  for (std::size_t i = 0; i < img->pixels.size(); i += c)
    for (int k = 0; k < std::min(c, 3); ++k)
      if (img->pixels[i + k] != img->pixels[k]) {
        ++differing;
        break;
      }
  EXPECT_GT(differing, 320u * 240u / 20);
}

TEST(CoonsCli, InfoPrintsMeasures) {
  CliRun r = RunCli("info " + kDemo);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("closed:         yes"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("components:     2"), std::string::npos);
  EXPECT_NE(r.output.find("genus:          5"), std::string::npos);  // three crossing bores
  EXPECT_NE(r.output.find("valid:          yes"), std::string::npos);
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
  const std::string scene =
      WriteScene("vox.scad", "difference() { cube(10, center = true); sphere(6.5, $fn = 32); }\n");
  const std::string out = (Scratch() / "vox.obj").string();
  CliRun r = RunCli("voxelize " + scene + " --res 16 -o " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("full"), std::string::npos) << r.output;
  auto mesh = io::ReadMesh(out);
  ASSERT_TRUE(mesh.ok()) << mesh.error().ToString();
  kernel::MeshReport report = kernel::CheckMesh(*mesh);
  EXPECT_TRUE(report.Valid()) << report.Summary();
  EXPECT_GT(kernel::SignedVolume(*mesh), 0.0);
  EXPECT_LT(kernel::SignedVolume(*mesh), 1000.0);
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
  EXPECT_GT(volume(exact.output), 0.0);
  EXPECT_NEAR(volume(bsp.output), volume(exact.output), 1e-6 * volume(exact.output));
  EXPECT_EQ(RunCli("info --engine nosuch " + kDemo).code, 2);
}

TEST(CoonsCli, SnapToleranceOptionControlsNearCoplanarSnapping) {
  // OpenSCAD's issue 517, shifted: a cube minus a copy rotated 120 degrees about its
  // diagonal and moved 3 along x. Snapped, the remainder is a clean slab of 12 triangles;
  // unsnapped, slivers along the four nearly shared faces round to zero-area triangles,
  // which the rounding repair removes (removing a flat tip where no flip can), leaving more
  // triangles.
  const fs::path scene = Scratch() / "issue517_shifted.scad";
  std::ofstream(scene) << "difference() { cube(10, true); translate([3, 0, 0]) rotate(120, "
                          "[1, 1, 1]) cube(10, true); }\n";
  CliRun snapped = RunCli("info " + scene.string());
  ASSERT_EQ(snapped.code, 0) << snapped.output;
  EXPECT_NE(snapped.output.find("triangles:      12"), std::string::npos) << snapped.output;
  EXPECT_NE(snapped.output.find("valid:          yes"), std::string::npos) << snapped.output;
  EXPECT_EQ(snapped.output.find("[warning]"), std::string::npos) << snapped.output;
  CliRun raw = RunCli("info --snap-tolerance 0 " + scene.string());
  ASSERT_EQ(raw.code, 0) << raw.output;
  EXPECT_NE(raw.output.find("triangles:      16"), std::string::npos) << raw.output;
  EXPECT_NE(raw.output.find("volume:         300"), std::string::npos) << raw.output;
  EXPECT_NE(raw.output.find("valid:          yes"), std::string::npos) << raw.output;
  CliRun bad = RunCli("info --snap-tolerance -1 " + scene.string());
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.output.find("--snap-tolerance"), std::string::npos) << bad.output;
}

}  // namespace
}  // namespace coons
