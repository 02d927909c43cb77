// Real consumers of the OBJ (+MTL), STL and PLY files `coons export` writes, over every example
// scene (the writers given what the export command gives them: the sources' colours, --ascii):
//  - three.js's OBJLoader with MTLLoader, STLLoader (binary and ASCII) and PLYLoader (binary
//    little-endian and ASCII) in Node: triangle counts equal Coons' (the scene's and what
//    Coons' own readers read back), bounding boxes equal the float32 of the scene's (three.js
//    keeps float32 positions; text numbers are shortest round-trip doubles), and the OBJ's
//    materials have the scene's colours (MTL Kd is sRGB, three.js stores it linear);
//  - assimp (`assimp info`): the same triangle counts.
// The Node tools live in tests/consumers (`make node-deps`). The tests skip when node is
// absent, and fail when it is present without them.
#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "consumer_models.h"
#include "coons/io/mesh_readers.h"
#include "coons/io/mesh_writers.h"
#include "gltf_consumer_tools.h"

namespace coons::io {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;
using Colour = std::array<double, 4>;  // sRGB RGB and opacity

class MeshConsumers : public test::ExampleConsumerTest {
 protected:
  MeshConsumers() : ExampleConsumerTest("coons_mesh_consumers") {}
  void SetUp() override {
    ExampleConsumerTest::SetUp();
    if (IsSkipped() || HasFatalFailure()) return;
    // As `coons export` does: the sources' colours when any source has one.
    for (const auto& c : model_.scene.sourceColors) anyColour_ |= c.has_value();
    if (anyColour_) options_.sourceColors = model_.scene.sourceColors;
  }

  // three.js's count and box, Coons' reader's count and assimp's count for each file.
  void ExpectCountsAndBoxes(const std::vector<std::string>& files, const std::vector<Json>& seen) {
    const auto [lo, hi] = test::FloatBox(model_.mesh, false);
    const long triangles = static_cast<long>(model_.mesh.TriangleCount());
    for (std::size_t i = 0; i < files.size(); ++i) {
      SCOPED_TRACE(files[i]);
      const Json& three = seen[i];
      ASSERT_FALSE(three.contains("error")) << three.dump(1);
      EXPECT_EQ(three["triangles"].get<long>(), triangles);
      for (int k = 0; k < 3; ++k) {
        EXPECT_DOUBLE_EQ(three["min"][k].get<double>(), lo[k]) << k;
        EXPECT_DOUBLE_EQ(three["max"][k].get<double>(), hi[k]) << k;
      }
      auto back = ReadMeshFile(files[i]);
      ASSERT_TRUE(back.ok()) << back.error().ToString();
      EXPECT_EQ(static_cast<long>(back->mesh.TriangleCount()), triangles);
      EXPECT_EQ(test::AssimpFaces(files[i]), triangles) << "assimp info " << files[i];
    }
  }

  MeshWriteOptions options_;
  bool anyColour_ = false;
};

// Per colour, the triangles that have it: the source's colour, else the .mtl's "default"
// (0.8 grey). Derived from the scene, not from the writer.
std::map<Colour, long> ExpectedObjColours(const test::Exported& e) {
  std::map<Colour, long> out;
  for (std::size_t t = 0; t < e.mesh.TriangleCount(); ++t) {
    const std::uint32_t s = e.mesh.SourceId(t);
    Colour c{0.8, 0.8, 0.8, 1.0};
    if (s < e.scene.sourceColors.size() && e.scene.sourceColors[s]) {
      const kernel::Vec4& v = *e.scene.sourceColors[s];
      c = {v.r, v.g, v.b, v.a};
    }
    ++out[c];
  }
  return out;
}

// three.js's OBJ materials summed by colour (several sources may share one colour), each
// matched to an expected colour: its sRGB Kd in linear within `tolerance` (three.js's own
// sRGB curve has rounded constants) and its opacity (MTL d; three.js keeps 1 for d = 1).
std::map<Colour, long> SeenObjColours(const Json& materials, const std::map<Colour, long>& expected,
                                      double tolerance) {
  std::map<Colour, long> out;
  for (const Json& m : materials) {
    bool found = false;
    for (const auto& [c, n] : expected) {
      bool same = std::abs(c[3] - m["opacity"].get<double>()) <= 1e-12;
      for (int k = 0; k < 3; ++k)
        same = same &&
               std::abs(test::SrgbToLinearRef(c[k]) - m["color"][k].get<double>()) <= tolerance;
      if (!same) continue;
      EXPECT_EQ(m["transparent"].get<bool>(), c[3] < 1.0) << m.dump();
      out[c] += m["triangles"].get<long>();
      found = true;
      break;
    }
    EXPECT_TRUE(found) << "three.js material not in the scene: " << m.dump();
  }
  return out;
}

TEST_P(MeshConsumers, ObjWithMtlReachesThreeJsAndAssimpWithItsColours) {
  const std::string file = Path(".obj");
  ASSERT_TRUE(WriteObj(file, model_.mesh, options_).ok());
  const std::vector<Json> seen = test::Inspect("three", {file});
  ExpectCountsAndBoxes({file}, seen);
  const Json& three = seen[0];
  ASSERT_FALSE(three.contains("error"));
  if (!anyColour_) {
    EXPECT_TRUE(three["materialLibraries"].empty()) << three.dump(1);
    return;
  }
  ASSERT_EQ(three["materialLibraries"], Json::array({model_.name + ".mtl"}));
  const std::map<Colour, long> expected = ExpectedObjColours(model_);
  EXPECT_EQ(SeenObjColours(three["materials"], expected, 1e-6), expected);
}

TEST_P(MeshConsumers, StlBinaryAndAsciiReachThreeJsAndAssimp) {
  MeshWriteOptions ascii = options_;
  ascii.ascii = true;
  ASSERT_TRUE(WriteStl(Path("_binary.stl"), model_.mesh, options_).ok());
  ASSERT_TRUE(WriteStl(Path("_ascii.stl"), model_.mesh, ascii).ok());
  const std::vector<std::string> files = {Path("_binary.stl"), Path("_ascii.stl")};
  ExpectCountsAndBoxes(files, test::Inspect("three", files));
}

TEST_P(MeshConsumers, PlyBinaryAndAsciiReachThreeJsAndAssimp) {
  MeshWriteOptions ascii = options_;
  ascii.ascii = true;
  ASSERT_TRUE(WritePly(Path("_binary.ply"), model_.mesh, options_).ok());
  ASSERT_TRUE(WritePly(Path("_ascii.ply"), model_.mesh, ascii).ok());
  const std::vector<std::string> files = {Path("_binary.ply"), Path("_ascii.ply")};
  const std::vector<Json> seen = test::Inspect("three", files);
  ExpectCountsAndBoxes(files, seen);
  for (const Json& three : seen) EXPECT_FALSE(three.value("vertexColors", true)) << three.dump(1);
}

INSTANTIATE_TEST_SUITE_P(Examples, MeshConsumers, ::testing::ValuesIn(test::Examples()),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace coons::io
