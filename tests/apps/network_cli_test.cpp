// `coons info` on patch networks (.bpt) and `coons stitch`, run as the real binary.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "apps/process.h"

namespace coons {
namespace {

namespace fs = std::filesystem;

struct CliRun {
  int code = -1;
  std::string output;
};

CliRun Coons(std::vector<std::string> args) {
  std::vector<std::string> argv{COONS_CLI};
  argv.insert(argv.end(), args.begin(), args.end());
  test::ProcessResult p = test::RunProcess(argv, 120.0);
  EXPECT_TRUE(p.exited) << test::Describe(p) << "\n" << p.output;
  return {p.code, p.output};
}

fs::path Scratch() {
  fs::path d = fs::temp_directory_path() / ("coons_network_cli_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

std::string Write(const std::string& name, const std::string& text) {
  const fs::path p = Scratch() / name;
  std::ofstream(p) << text;
  return p.string();
}

std::string Teapot(const std::string& file) {
  return std::string(COONS_SHARED_DIR) + "/data/teapot/" + file;
}

bool Has(const std::string& s, const std::string& what) {
  return s.find(what) != std::string::npos;
}

// Two bilinear patches whose shared row misses by `gap` at one point.
std::string TwoQuads(const std::string& gap) {
  return "2\n1 1\n0 0 0\n0 1 0\n1 0 0\n1 1 0\n1 1\n1 0 " + gap + "\n1 1 0\n2 0 0\n2 1 0\n";
}

TEST(NetworkCli, InfoPrintsTopologyAndContinuity) {
  if (!fs::exists(Teapot("teapot28.bpt"))) GTEST_SKIP() << "no teapot data";
  CliRun r = Coons({"info", Teapot("teapot28.bpt")});
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(Has(r.output, "patches:        28\n")) << r.output;
  EXPECT_TRUE(
      Has(r.output, "shared edges:   44 (44 same order, 0 reversed; 44 consistently oriented)"));
  EXPECT_TRUE(Has(r.output, "free edges:     24: 0 u0, 1 u0,"));
  EXPECT_TRUE(Has(r.output, "collapsed:      0\n"));
  // The two spout-to-tip edges kink by 0.0012 degrees (rounding in the data): C0 only.
  const size_t line = r.output.find("\n  16 u1 / 18 u0 ");
  ASSERT_NE(line, std::string::npos) << r.output;
  EXPECT_EQ(r.output.substr(line, 30).find(" G1 "), std::string::npos);
  EXPECT_NE(r.output.substr(line, 30).find(" C0 "), std::string::npos) << r.output.substr(line, 30);
  EXPECT_TRUE(Has(r.output, ", C0 2, none 0;")) << r.output;
  CliRun cup = Coons({"info", Teapot("teacup.bpt"), "--angle-tolerance", "0.01"});
  ASSERT_EQ(cup.code, 0) << cup.output;
  EXPECT_TRUE(Has(cup.output, ", C0 4, none 0;")) << cup.output;  // the crease ring
}

TEST(NetworkCli, StitchRepairsAndWritesANetworkThatReMeasures) {
  if (!fs::exists(Teapot("teapot28.bpt"))) GTEST_SKIP() << "no teapot data";
  const std::string out = (Scratch() / "t28_g1.bpt").string();
  CliRun r = Coons({"stitch", Teapot("teapot28.bpt"), "-o", out, "--continuity", "G1"});
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(Has(r.output, "moved:          ")) << r.output;
  EXPECT_TRUE(Has(r.output, "  patch 0 point 8 (i 2, j 0): moved ")) << r.output;
  EXPECT_TRUE(Has(r.output, "after repair:   ")) << r.output;
  CliRun again = Coons({"info", out});
  ASSERT_EQ(again.code, 0) << again.output;
  EXPECT_TRUE(Has(again.output, "shared edges:   44 ")) << again.output;
  EXPECT_TRUE(Has(again.output, ", C0 0, none 0;")) << again.output;
}

TEST(NetworkCli, StitchClosesANearMissThatInfoReports) {
  const std::string in = Write("near.bpt", TwoQuads("1e-9"));
  CliRun info = Coons({"info", in});
  EXPECT_EQ(info.code, 1) << info.output;
  EXPECT_TRUE(
      Has(info.output, "near.bpt: patch 0 edge u1 and patch 1 edge u0 almost match: gap 1e-09"))
      << info.output;
  const std::string out = (Scratch() / "near_c1.bpt").string();
  CliRun r = Coons({"stitch", in, "-o", out, "--continuity", "C1"});
  ASSERT_EQ(r.code, 0) << r.output;
  CliRun after = Coons({"info", out});
  ASSERT_EQ(after.code, 0) << after.output;
  EXPECT_TRUE(Has(after.output, "shared edges:   1 ")) << after.output;
  EXPECT_TRUE(Has(after.output, "summary:        C1 1,")) << after.output;
}

// Six flat bicubic faces of the unit cube, each S_u x S_v outward.
std::string Cube() {
  const double f[6][9] = {{0, 0, 0, 0, 1, 0, 1, 0, 0}, {0, 0, 1, 1, 0, 0, 0, 1, 0},
                          {0, 0, 0, 1, 0, 0, 0, 0, 1}, {0, 1, 0, 0, 0, 1, 1, 0, 0},
                          {0, 0, 0, 0, 0, 1, 0, 1, 0}, {1, 0, 0, 0, 1, 0, 0, 0, 1}};
  std::string s = "6\n";
  for (const auto& q : f) {
    s += "3 3\n";
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j)
        for (int k = 0; k < 3; ++k)
          s +=
              std::to_string(q[k] + q[3 + k] * i / 3.0 + q[6 + k] * j / 3.0) + (k < 2 ? " " : "\n");
  }
  return s;
}

TEST(NetworkCli, ACubeCannotBeMadeG1AndSaysWhy) {
  // Every corner of a cube joins three patches: the constant-ratio conditions there force the
  // corner vectors to be collinear, so the projection collapses the rows and the repair fails.
  const std::string in = Write("cube.bpt", Cube());
  CliRun info = Coons({"info", in});
  ASSERT_EQ(info.code, 0) << info.output;
  EXPECT_TRUE(Has(info.output, "closed:         yes")) << info.output;
  EXPECT_TRUE(
      Has(info.output,
          "summary:        C1 0, G1 0 (of which C1 with a constant ratio k != 1: 0), C0 12,"))
      << info.output;
  CliRun r = Coons({"stitch", in, "-o", (Scratch() / "cube_g1.bpt").string()});
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_TRUE(Has(r.output, "patch 0 edge u0 / patch 2 edge v0 is C0 after the repair, not G1"))
      << r.output;
  EXPECT_TRUE(Has(r.output, "collapsed the cross-boundary rows")) << r.output;
}

TEST(NetworkCli, BadInputAndUsage) {
  const std::string nan = Write("nan.bpt", "1\n1 1\n0 0 0\n1 0 nan\n0 1 0\n1 1 1\n");
  CliRun r = Coons({"info", nan});
  EXPECT_EQ(r.code, 1);
  EXPECT_TRUE(Has(r.output, "nan.bpt:4:5: patch 0 point 1: coordinate is nan")) << r.output;
  const std::string shortPatch = Write("short.bpt", "1\n3 3\n0 0 0\n");
  r = Coons({"stitch", shortPatch, "-o", (Scratch() / "x.bpt").string()});
  EXPECT_EQ(r.code, 1);
  EXPECT_TRUE(Has(r.output, "point 1 of patch 0 (degrees 3 3: 16 points")) << r.output;
  EXPECT_FALSE(fs::exists(Scratch() / "x.bpt"));
  const std::string ok = Write("ok.bpt", TwoQuads("0"));
  EXPECT_EQ(Coons({"stitch", ok, "-o", "x.bpt", "--continuity", "C2"}).code, 2);
  EXPECT_EQ(Coons({"stitch", ok}).code, 2);  // -o is required
  r = Coons({"stitch", ok, "-o", "/nonexistent-dir/x.bpt"});
  EXPECT_EQ(r.code, 1) << r.output;
}

// A scene's patch networks get the same report after the mesh's measures: a lathed torus
// (one exact NURBS patch whose two seams are C1).
TEST(NetworkCli, InfoOnASceneReportsEachNetwork) {
  const std::string scene = Write(
      "networks.scad",
      "k = sqrt(0.5);\n"
      "lathe(nurbs([[3, 0], [3, 1], [2, 1], [1, 1], [1, 0], [1, -1], [2, -1], [3, -1], [3, 0]],\n"
      "            [1, k, 1, k, 1, k, 1, k, 1], 2, [0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4]));\n");
  CliRun r = Coons({"info", scene});
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(Has(r.output, "closed:         yes\n")) << r.output;
  EXPECT_TRUE(Has(r.output, "patch network 1 of 1\n")) << r.output;
  EXPECT_TRUE(Has(r.output, "network:        lathe (" + scene + ":2:1)\n")) << r.output;
  EXPECT_TRUE(Has(r.output, "shared edges:   2 (2 same order")) << r.output;
  EXPECT_TRUE(Has(r.output, "summary:        C1 2, G1 0")) << r.output;
  // A mesh-only scene prints no network section.
  CliRun cube = Coons({"info", Write("cube.scad", "cube(1);\n")});
  ASSERT_EQ(cube.code, 0) << cube.output;
  EXPECT_FALSE(Has(cube.output, "patch network")) << cube.output;
  // A scene whose network misses its required continuity is bad input.
  CliRun kink = Coons(
      {"info",
       Write("kink.scad",
             "patch_network(patches = [[[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 0]]],\n"
             "  [[[1, 0, 0], [1, 1, 0]], [[1, 0, 1], [1, 1, 1]]]], continuity = \"G1\");\n")});
  EXPECT_EQ(kink.code, 1) << kink.output;
  EXPECT_TRUE(Has(kink.output,
                  "kink.scad:1:1: patch_network: continuity G1 does not hold at "
                  "patch 0 edge u1 / patch 1 edge u0: kink 90 degrees"))
      << kink.output;
}

TEST(NetworkCli, HelpIsComplete) {
  CliRun s = Coons({"stitch", "--help"});
  EXPECT_EQ(s.code, 0);
  for (const char* w :
       {"--continuity", "--tolerance", "-o,--output", "C0", "G1", "C1", "atomically", "Exit codes"})
    EXPECT_TRUE(Has(s.output, w)) << w << "\n" << s.output;
  CliRun i = Coons({"info", "--help"});
  for (const char* w :
       {"--match-tolerance", "--samples", "--gap-tolerance", "--angle-tolerance",
        "--cross-tolerance", "--curvature-tolerance", ".bpt", "each of its patch networks"})
    EXPECT_TRUE(Has(i.output, w)) << w << "\n" << i.output;
  EXPECT_TRUE(Has(Coons({"--help"}).output, "stitch"));
}

}  // namespace
}  // namespace coons
