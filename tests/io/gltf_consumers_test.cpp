// Real consumers of the glTF and 3MF files Coons writes, over every example scene:
//  - the Khronos glTF-Validator: 0 errors, 0 warnings, 0 infos (unused data is an info);
//  - three.js's GLTFLoader and 3MFLoader in Node: triangle counts, bounding boxes, node names
//    and per-material colours and triangle counts equal what the scene says;
//  - assimp (`assimp info`): the same triangle counts;
//  - Coons' own readers: the same triangles (bit-exact in float32 for GLB) and volume.
// The Node tools live in tests/consumers (package.json + lock; `make node-deps` installs
// them). The tests skip when node is absent, and fail when it is present without them.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "consumer_models.h"
#include "coons/csg/evaluate.h"
#include "coons/io/atomic_file.h"
#include "coons/io/gltf.h"
#include "coons/io/scene_export.h"
#include "coons/io/scene_reader.h"
#include "coons/io/threemf.h"
#include "coons/kernel/mesh_measures.h"
#include "gltf_consumer_tools.h"

namespace coons::io {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

using test::AssimpFaces;
using test::Evaluate;
using test::Examples;
using test::ExpectColoursMatch;
using test::Exported;
using test::Float32;
using test::FloatBox;
using test::Inspect;
using test::SrgbToLinearRef;

// What a consumer should see per material: the display colour (sRGB, alpha) of each
// triangle as the scene gives it, counted. Derived from the scene, not from the writer.
std::map<std::array<double, 4>, int> ExpectedColours(const Exported& e, bool quantize) {
  std::map<std::array<double, 4>, int> out;
  for (std::size_t t = 0; t < e.mesh.TriangleCount(); ++t) {
    const std::uint32_t s = e.mesh.SourceId(t);
    std::array<double, 4> c{0.8, 0.8, 0.8, 1.0};
    if (s < e.scene.sourceMaterials.size() && e.scene.sourceMaterials[s]) {
      const SceneMaterial& m = e.scene.materials[*e.scene.sourceMaterials[s]];
      c = {m.diffuse.r, m.diffuse.g, m.diffuse.b, m.opacity};
    } else if (s < e.scene.sourceColors.size() && e.scene.sourceColors[s]) {
      const kernel::Vec4& v = *e.scene.sourceColors[s];
      c = {v.r, v.g, v.b, v.a};
    }
    for (double& v : c) {
      v = std::clamp(v, 0.0, 1.0);
      if (quantize) v = std::round(v * 255.0) / 255.0;  // 3MF's #RRGGBBAA
    }
    ++out[c];
  }
  return out;
}

class Consumers : public test::ExampleConsumerTest {
 protected:
  Consumers() : ExampleConsumerTest("coons_consumers") {}
};

TEST_P(Consumers, GltfIsValidAndThreeJsAndAssimpSeeWhatTheSceneSays) {
  GltfOptions options;
  options.scene = model_.scene;
  GltfOptions embedded = options;
  embedded.embedBuffer = true;
  const std::vector<std::pair<std::string, GltfOptions>> files = {
      {Path(".glb"), options}, {Path(".gltf"), options}, {Path("_embedded.gltf"), embedded}};
  const auto [lo, hi] = FloatBox(model_.mesh, true);
  std::vector<std::string> paths;
  for (const auto& [file, opts] : files) {
    ASSERT_TRUE(WriteGltf(file, model_.mesh, opts).ok());
    paths.push_back(file);
  }
  test::ExpectValidGltf(paths);
  const std::vector<Json> seen = Inspect("three", paths);
  for (std::size_t i = 0; i < paths.size(); ++i) {
    SCOPED_TRACE(paths[i]);
    const Json& three = seen[i];
    ASSERT_FALSE(three.contains("error")) << three.dump(1);
    EXPECT_EQ(three["triangles"], model_.mesh.TriangleCount());
    for (int k = 0; k < 3; ++k) {
      EXPECT_DOUBLE_EQ(three["min"][k].get<double>(), lo[k]) << k;
      EXPECT_DOUBLE_EQ(three["max"][k].get<double>(), hi[k]) << k;
    }
    ExpectColoursMatch(three["materials"], ExpectedColours(model_, false), 1e-9, true);
    EXPECT_EQ(three["cameras"], model_.scene.camera ? 1 : 0);
    EXPECT_EQ(three["lights"], model_.scene.lights.size());
    EXPECT_EQ(AssimpFaces(paths[i]), static_cast<long>(model_.mesh.TriangleCount()))
        << "assimp info " << paths[i];
  }
  // Node names: each name Coons wrote reaches three.js unchanged.
  const Json& three = seen[0];
  std::string bytes = *ReadFile(Path(".glb"));
  std::uint32_t jsonLength = 0;
  std::memcpy(&jsonLength, bytes.data() + 12, 4);
  const Json doc = Json::parse(bytes.substr(20, jsonLength));
  for (const Json& node : doc["nodes"]) {
    const std::string name = node["name"];
    EXPECT_NE(std::find(three["names"].begin(), three["names"].end(), name), three["names"].end())
        << "three.js renamed node " << name;
  }
}

TEST_P(Consumers, ThreeMfReachesThreeJsAndAssimpWithItsColours) {
  ThreeMfOptions options;
  options.scene = model_.scene;
  const std::string file = Path(".3mf");
  ASSERT_TRUE(WriteThreeMf(file, model_.mesh, options).ok());
  const Json three = Inspect("three", {file})[0];
  ASSERT_FALSE(three.contains("error")) << three.dump(1);
  EXPECT_EQ(three["triangles"], model_.mesh.TriangleCount());
  const auto [lo, hi] = FloatBox(model_.mesh, false);
  for (int k = 0; k < 3; ++k) {  // six decimals, truncated (lib3mf 1.8)
    EXPECT_NEAR(three["min"][k].get<double>(), lo[k], 1.0e-6 + 1e-6 * std::abs(lo[k])) << k;
    EXPECT_NEAR(three["max"][k].get<double>(), hi[k], 1.0e-6 + 1e-6 * std::abs(hi[k])) << k;
  }
  // three.js converts #RRGGBB to linear with its own sRGB curve (float32 constants).
  ExpectColoursMatch(three["materials"], ExpectedColours(model_, true), 1e-6, false);
  EXPECT_EQ(AssimpFaces(file), static_cast<long>(model_.mesh.TriangleCount()));
}

TEST_P(Consumers, RoundTripsKeepTrianglesAndVolume) {
  GltfOptions gltf;
  gltf.scene = model_.scene;
  ASSERT_TRUE(WriteGltf(Path(".glb"), model_.mesh, gltf).ok());
  auto back = ReadGltf(Path(".glb"));
  ASSERT_TRUE(back.ok()) << back.error().ToString();
  ASSERT_EQ(back->mesh.TriangleCount(), model_.mesh.TriangleCount());
  // Same triangles, each corner the float32 of the original: compared as sets of corner
  // triples, since primitives group triangles by object and material.
  auto corners = [](const kernel::Mesh& m, bool toFloat) {
    std::vector<std::array<double, 9>> tris;
    for (const kernel::Triangle& t : m.triangles) {
      std::array<double, 9> c;
      for (int k = 0; k < 3; ++k)
        for (int d = 0; d < 3; ++d)
          c[3 * k + d] = toFloat ? Float32(m.positions[t[k]][d]) : m.positions[t[k]][d];
      tris.push_back(c);
    }
    std::sort(tris.begin(), tris.end());
    return tris;
  };
  EXPECT_TRUE(corners(back->mesh, false) == corners(model_.mesh, true));
  const double volume = kernel::SignedVolume(model_.mesh);
  EXPECT_NEAR(kernel::SignedVolume(back->mesh), volume, 1e-6 * std::abs(volume));
  ThreeMfOptions threeMf;
  threeMf.scene = model_.scene;
  ASSERT_TRUE(WriteThreeMf(Path(".3mf"), model_.mesh, threeMf).ok());
  auto back3 = ReadThreeMf(Path(".3mf"));
  ASSERT_TRUE(back3.ok()) << back3.error().ToString();
  EXPECT_EQ(back3->mesh.TriangleCount(), model_.mesh.TriangleCount());
  EXPECT_NEAR(kernel::SignedVolume(back3->mesh), volume, 1e-5 * std::abs(volume));
}

INSTANTIATE_TEST_SUITE_P(Examples, Consumers, ::testing::ValuesIn(Examples()),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace coons::io
