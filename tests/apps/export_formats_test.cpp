// `coons export` to glTF and 3MF with its flags (--flatten, --crease-angle, --units, --embed):
// the real binary on examples/demo.scad.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "coons/io/atomic_file.h"
#include "coons/io/gltf.h"
#include "coons/io/threemf.h"
#include "coons/kernel/mesh_measures.h"
#include "process.h"

namespace coons {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

const std::string kDemo = std::string(COONS_SOURCE_DIR) + "/examples/demo.scad";

fs::path Scratch() {
  fs::path d = fs::temp_directory_path() / ("coons_export_test_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

test::ProcessResult Export(const std::vector<std::string>& args) {
  std::vector<std::string> argv = {COONS_CLI, "export", kDemo, "--progress", "never"};
  argv.insert(argv.end(), args.begin(), args.end());
  return test::RunProcess(argv, 120.0);
}

Json GlbJson(const std::string& path) {
  const std::string bytes = *io::ReadFile(path);
  std::uint32_t length = 0;
  std::memcpy(&length, bytes.data() + 12, 4);
  return Json::parse(bytes.substr(20, length));
}

std::size_t Vertices(const Json& doc) {
  std::size_t n = 0;
  for (const Json& mesh : doc["meshes"])
    for (const Json& p : mesh["primitives"])
      n += doc["accessors"][p["attributes"]["POSITION"].get<int>()]["count"].get<std::size_t>();
  return n;
}

TEST(ExportFormats, DemoGlbHasItsObjectsCameraAndLights) {
  const std::string out = (Scratch() / "demo.glb").string();
  auto r = Export({"-o", out});
  ASSERT_EQ(r.code, 0) << r.output;
  const Json doc = GlbJson(out);
  // The demo has two top-level statements: the copper part and the steel-blue plate (a cube
  // written on line 30), its camera and two lights.
  std::vector<std::string> names;
  for (const Json& n : doc["nodes"]) names.push_back(n["name"]);
  EXPECT_EQ(names, (std::vector<std::string>{"copper", "cube_30", "camera", "light_0", "light_1"}));
  EXPECT_EQ(doc["meshes"].size(), 2u);
  EXPECT_EQ(doc["extensions"]["KHR_lights_punctual"]["lights"].size(), 2u);
  auto back = io::ReadGltf(out);
  ASSERT_TRUE(back.ok()) << back.error().ToString();
  EXPECT_EQ(back->mesh.TriangleCount(), 2804u);  // `coons info examples/demo.scad`
}

TEST(ExportFormats, FlattenWritesOneNodeAndCreaseAngleSplitsVertices) {
  const std::string flat = (Scratch() / "flat.glb").string();
  ASSERT_EQ(Export({"-o", flat, "--flatten"}).code, 0);
  const Json doc = GlbJson(flat);
  EXPECT_EQ(doc["meshes"].size(), 1u);
  const std::string sharp = (Scratch() / "sharp.glb").string();
  const std::string smooth = (Scratch() / "smooth.glb").string();
  ASSERT_EQ(Export({"-o", sharp, "--crease-angle", "0"}).code, 0);
  ASSERT_EQ(Export({"-o", smooth, "--crease-angle", "180"}).code, 0);
  // Flat shading gives each face its own corners; smoothing everything shares one vertex per
  // point and object/material.
  EXPECT_GT(Vertices(GlbJson(sharp)), 2 * Vertices(GlbJson(smooth)));
  // The default 30 degrees keeps the part's and the plate's edges sharp.
  EXPECT_GT(Vertices(GlbJson(flat)), Vertices(GlbJson(smooth)));
}

TEST(ExportFormats, EmbeddedGltfIsOneFile) {
  const fs::path dir = Scratch() / "embed";
  fs::create_directories(dir);
  ASSERT_EQ(Export({"-o", (dir / "demo.gltf").string(), "--embed"}).code, 0);
  EXPECT_FALSE(fs::exists(dir / "demo.bin"));
  ASSERT_EQ(Export({"-o", (dir / "ext.gltf").string()}).code, 0);
  EXPECT_TRUE(fs::exists(dir / "ext.bin"));
}

// (The unit itself is checked with lib3mf's reader in tests/io/threemf_test.cpp.)
TEST(ExportFormats, ThreeMfInInchesRoundTripsWithColours) {
  const std::string out = (Scratch() / "demo.3mf").string();
  auto r = Export({"-o", out, "--units", "inch"});
  ASSERT_EQ(r.code, 0) << r.output;
  auto back = io::ReadThreeMf(out);
  ASSERT_TRUE(back.ok()) << back.error().ToString();
  EXPECT_EQ(back->mesh.TriangleCount(), 2804u);
  std::size_t coloured = 0;
  for (const auto& c : back->sourceColors) coloured += c.has_value();
  EXPECT_EQ(coloured, 2u);  // copper and steelblue
}

TEST(ExportFormats, BadFlagValuesAreUsageErrors) {
  const std::string out = (Scratch() / "bad.glb").string();
  EXPECT_EQ(Export({"-o", out, "--crease-angle", "200"}).code, 2);
  EXPECT_EQ(Export({"-o", (Scratch() / "bad.3mf").string(), "--units", "furlong"}).code, 2);
  EXPECT_FALSE(fs::exists(out));
}

TEST(ExportFormats, HelpNamesTheFormatsAndFlags) {
  auto r = test::RunProcess({COONS_CLI, "export", "--help"}, 30.0);
  ASSERT_EQ(r.code, 0);
  for (const char* s :
       {".gltf", ".glb", ".3mf", "--flatten", "--crease-angle", "--units", "--embed"})
    EXPECT_NE(r.output.find(s), std::string::npos) << s;
}

}  // namespace
}  // namespace coons
