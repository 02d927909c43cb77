// The CLI on deep and huge inputs: a clear bad-input error (exit 1) naming the place, the
// rule and the size, no output file, never a crash, a hang or an exhausted memory.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "apps/process.h"
#include "coons/io/scene_reader.h"

namespace coons {
namespace {

namespace fs = std::filesystem;
using test::ProcessResult;

fs::path Dir() {
  fs::path d = fs::temp_directory_path() / ("coons_limits_test_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

std::string Write(const std::string& name, const std::string& bytes) {
  const fs::path p = Dir() / name;
  std::ofstream(p, std::ios::binary)
      .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return p.string();
}

ProcessResult RunCoons(std::vector<std::string> args) {
  args.insert(args.begin(), COONS_CLI);
  // A generous bound: the point is that none of these hangs or runs for minutes.
  return test::RunProcess(args, 300);
}

// Exit 1, the message on stderr, and no output file.
void ExpectBadInput(const ProcessResult& r, const std::string& message,
                    const std::string& output = "") {
  ASSERT_FALSE(r.timedOut);
  ASSERT_TRUE(r.exited) << "signal " << r.signal << "\n" << r.output;
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find(message), std::string::npos) << r.output;
  if (!output.empty()) {
    EXPECT_FALSE(fs::exists(output));
  }
}

std::string NestedUnions(std::size_t n) {
  std::string text;
  for (std::size_t i = 0; i < n; ++i) text += "union() {\n";
  text += "cube(1);\n";
  for (std::size_t i = 0; i < n; ++i) text += "}\n";
  return text;
}

TEST(CliLimits, HundredThousandNestedUnionsAreALocatedError) {
  // The input: it used to end in SIGSEGV (a stack overflow in the reader).
  const std::string in = Write("deep.csg", NestedUnions(100000));
  const std::string out = (Dir() / "deep.stl").string();
  const std::string expected = in + ":" + std::to_string(io::kMaxNestingDepth + 1) +
                               ":1: nesting deeper than " + std::to_string(io::kMaxNestingDepth) +
                               " levels";
  ExpectBadInput(RunCoons({"export", in, "-o", out}), expected, out);
  ExpectBadInput(RunCoons({"info", in}), expected);
}

TEST(CliLimits, NestingAtTheLimitExports) {
  const std::string in = Write("limit.csg", NestedUnions(io::kMaxNestingDepth - 1));
  const std::string out = (Dir() / "limit.stl").string();
  ProcessResult r = RunCoons({"export", in, "-o", out});
  ASSERT_TRUE(r.exited) << r.output;
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(fs::exists(out));
}

TEST(CliLimits, SphereWithHugeFnIsRefusedBeforeItIsBuilt) {
  // It used to run for 6 s to 3 GB and end in "internal error: std::bad_alloc" (exit 3).
  // 2 (n - 2) + 2 n ((n + 1) / 2 - 1) triangles for n = 100000: 9999999996.
  const std::string in = Write("big.scad", "sphere(r=1, $fn=100000);\n");
  const std::string out = (Dir() / "big.stl").string();
  ExpectBadInput(RunCoons({"export", in, "-o", out}),
                 in + ":1:1: sphere with 100000 fragments ($fn=100000) would have 9999999996 "
                      "triangles, over the limit of 20000000 (node: union/[0] sphere) (limit set "
                      "by --max-triangles)",
                 out);
  const std::string png = (Dir() / "big.png").string();
  ExpectBadInput(RunCoons({"render", in, "-o", png}), "over the limit of 20000000", png);
}

TEST(CliLimits, MaxTrianglesSetsTheLimit) {
  // $fn = 100: 2 * 98 + 2 * 100 * 49 = 9996 triangles.
  const std::string in = Write("fn100.scad", "sphere(r=1, $fn=100);\n");
  ExpectBadInput(RunCoons({"info", in, "--max-triangles", "9995", "--no-self-intersections"}),
                 "would have 9996 triangles, over the limit of 9995");
  ProcessResult ok = RunCoons({"info", in, "--max-triangles", "9996", "--no-self-intersections"});
  ASSERT_TRUE(ok.exited) << ok.output;
  EXPECT_EQ(ok.code, 0) << ok.output;
  EXPECT_NE(ok.output.find("triangles:      9996\n"), std::string::npos) << ok.output;
  // Three cubes of 12 triangles are 36 in all.
  const std::string three = Write(
      "three.scad", "cube(1);\ntranslate([2, 0, 0]) cube(1);\ntranslate([4, 0, 0]) cube(1);\n");
  ExpectBadInput(RunCoons({"info", three, "--max-triangles", "35"}),
                 three +
                     ":1:1: the tree's leaves would have 36 triangles in all, over the limit "
                     "of 35");
  // Not a number of triangles: a usage error.
  ProcessResult bad = RunCoons({"info", in, "--max-triangles", "-5"});
  ASSERT_TRUE(bad.exited);
  EXPECT_EQ(bad.code, 2) << bad.output;
}

TEST(CliLimits, MeshFilesOverTheLimitAreRefused) {
  // An OFF header declaring three billion faces (and holding none).
  const std::string off = Write("huge.off", "OFF\n4 3000000000 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n");
  ExpectBadInput(RunCoons({"info", off}),
                 off +
                     ":2:3: OFF header declares 3000000000 faces, over the limit of 20000000 "
                     "triangles");
  // A binary STL of 4 facets, and the limit at 3.
  std::string stl(80, ' ');
  const std::uint32_t n = 4;
  stl.append(reinterpret_cast<const char*>(&n), 4);
  for (int t = 0; t < 4; ++t) {
    const float f[12] = {0, 0, 0, 0, 0, 0, t == 1 ? 1.0f : 0.0f, 1, 0, 1, 0, t * 1.0f};
    stl.append(reinterpret_cast<const char*>(f), 48);
    stl.append(2, '\0');
  }
  const std::string path = Write("four.stl", stl);
  const std::string out = (Dir() / "four.obj").string();
  ExpectBadInput(RunCoons({"export", path, "-o", out, "--max-triangles", "3"}),
                 "binary STL declares 4 triangles, over the limit of 3", out);
  // A header that declares more facets than the file holds.
  std::string truncated(80, ' ');
  const std::uint32_t many = 0xffffffffu;
  truncated.append(reinterpret_cast<const char*>(&many), 4);
  ExpectBadInput(RunCoons({"info", Write("lies.stl", truncated)}),
                 "binary STL declares 4294967295 triangles but holds only 0");
}

TEST(CliLimits, ImportOfADeviceIsRefused) {
  const fs::path link = Dir() / "zero.stl";
  fs::remove(link);
  fs::create_symlink("/dev/zero", link);
  const std::string in = Write("zero.scad", "import(\"zero.stl\");\n");
  ExpectBadInput(RunCoons({"info", in}), "not a regular file");
}

TEST(CliLimits, OutputSizesOutOfRangeAreUsageErrors) {
  const std::string in = Write("cube.scad", "cube(1);\n");
  const std::string png = (Dir() / "huge.png").string();
  ProcessResult r = RunCoons({"render", in, "-o", png, "--size", "100000x100000"});
  ASSERT_TRUE(r.exited);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("size must be WxH with 1 <= W, H <= 16384"), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(png));
  ProcessResult v = RunCoons({"voxelize", in, "-o", (Dir() / "v.stl").string(), "--res", "100000"});
  ASSERT_TRUE(v.exited);
  EXPECT_EQ(v.code, 2) << v.output;
}

}  // namespace
}  // namespace coons
