// glTF 2.0 export and import: structure, crease splitting, materials, round trips, malformed
// input. Every glTF file these tests write is given to the Khronos glTF-Validator when the
// process ends (0 errors, warnings and infos); three.js and assimp over the example scenes are
// in gltf_consumers_test.cpp.
#include "coons/io/gltf.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>

#include "coons/io/atomic_file.h"
#include "coons/io/mesh_readers.h"
#include "coons/io/mesh_writers.h"
#include "coons/kernel/mesh_checks.h"
#include "coons/kernel/mesh_measures.h"
#include "coons/tessellate/primitives.h"
#include "gltf_consumer_tools.h"

namespace coons::io {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

fs::path TempDir() {
  return fs::temp_directory_path() / ("coons_gltf_test_" + std::to_string(::getpid()));
}

std::string TempPath(const std::string& name) {
  fs::create_directories(TempDir());
  return (TempDir() / name).string();
}

// Validates the .gltf and .glb files the tests of this process wrote, then removes them (ctest
// runs each test in its own process).
class ValidateWrittenFiles : public ::testing::Environment {
 public:
  void TearDown() override {
    if (!fs::exists(TempDir())) return;
    std::vector<std::string> files;
    for (const auto& e : fs::directory_iterator(TempDir()))
      if (e.path().extension() == ".gltf" || e.path().extension() == ".glb")
        files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
    if (!files.empty() && test::HaveNode()) {
      const std::string missing = test::MissingNodePackages();
      if (missing.empty()) {
        test::ExpectValidGltf(files);
      } else {
        ADD_FAILURE() << missing;
      }
    }
    std::error_code ec;
    fs::remove_all(TempDir(), ec);
  }
};

const auto* const kValidate = ::testing::AddGlobalTestEnvironment(new ValidateWrittenFiles);

kernel::Mesh Cube(double size = 2.0) {
  return *tessellate::CubeMesh(tessellate::CubeSpec{{size, size, size}, false});
}

kernel::Mesh Sphere(double segments = 24) {
  return *tessellate::SphereMesh(tessellate::SphereSpec{1.5, {segments, segments, 2}});
}

// The JSON chunk of a GLB, read with the layout of the glTF 2.0 spec (12-byte header, then
// chunk length and type).
Json GlbJson(const std::string& path) {
  auto bytes = ReadFile(path);
  EXPECT_TRUE(bytes.ok());
  std::uint32_t length = 0;
  std::memcpy(&length, bytes->data() + 12, 4);
  return Json::parse(bytes->substr(20, length));
}

double SrgbToLinearRef(double c) {
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

std::size_t TotalVertices(const Json& doc) {
  std::size_t n = 0;
  for (const Json& mesh : doc["meshes"])
    for (const Json& p : mesh["primitives"])
      n += doc["accessors"][p["attributes"]["POSITION"].get<int>()]["count"].get<std::size_t>();
  return n;
}

TEST(Gltf, GlbHasTheLayoutTheSpecRequires) {
  const std::string path = TempPath("cube.glb");
  ASSERT_TRUE(WriteGltf(path, Cube()).ok());
  auto bytes = ReadFile(path);
  ASSERT_TRUE(bytes.ok());
  ASSERT_GE(bytes->size(), 28u);
  EXPECT_EQ(bytes->substr(0, 4), "glTF");
  std::uint32_t version, total, jsonLength;
  std::memcpy(&version, bytes->data() + 4, 4);
  std::memcpy(&total, bytes->data() + 8, 4);
  std::memcpy(&jsonLength, bytes->data() + 12, 4);
  EXPECT_EQ(version, 2u);
  EXPECT_EQ(total, bytes->size());
  EXPECT_EQ(jsonLength % 4, 0u);
  EXPECT_EQ(bytes->substr(16, 4), std::string("JSON", 4));
  const std::size_t bin = 20 + jsonLength;
  EXPECT_EQ(bytes->substr(bin + 4, 4), std::string("BIN\0", 4));
  const Json doc = GlbJson(path);
  EXPECT_EQ(doc["asset"]["version"], "2.0");
  EXPECT_EQ(doc["asset"]["generator"].get<std::string>().rfind("Coons ", 0), 0u);
  EXPECT_FALSE(doc.contains("extensionsUsed"));  // core glTF unless lights ask for more
  for (const Json& view : doc["bufferViews"]) EXPECT_EQ(view["byteOffset"].get<int>() % 4, 0);
}

TEST(Gltf, PositionMinMaxAreTheBoxInYUp) {
  kernel::Mesh m = Cube();
  for (auto& p : m.positions) p += kernel::Vec3(1.0, 2.0, 3.0);  // box [1,3] x [2,4] x [3,5]
  const std::string path = TempPath("box.glb");
  ASSERT_TRUE(WriteGltf(path, m).ok());
  const Json doc = GlbJson(path);
  const Json& acc =
      doc["accessors"][doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"].get<int>()];
  // glTF (x, y, z) = Coons (x, z, -y).
  EXPECT_EQ(acc["min"], Json({1.0, 3.0, -4.0}));
  EXPECT_EQ(acc["max"], Json({3.0, 5.0, -2.0}));
}

TEST(Gltf, CreaseAngleSplitsTheCubesEdgesButSmoothsASphere) {
  GltfOptions sharp;  // 30 degrees: the cube's 90-degree edges stay sharp
  ASSERT_TRUE(WriteGltf(TempPath("sharp.glb"), Cube(), sharp).ok());
  EXPECT_EQ(TotalVertices(GlbJson(TempPath("sharp.glb"))), 24u);  // 4 per face
  GltfOptions smooth;
  smooth.creaseAngleDegrees = 180.0;
  ASSERT_TRUE(WriteGltf(TempPath("smooth.glb"), Cube(), smooth).ok());
  EXPECT_EQ(TotalVertices(GlbJson(TempPath("smooth.glb"))), 8u);
  // A 24-segment sphere's neighbouring faces meet at 15 degrees: no vertex is split at 30.
  const kernel::Mesh sphere = Sphere();
  ASSERT_TRUE(WriteGltf(TempPath("sphere.glb"), sphere, sharp).ok());
  EXPECT_EQ(TotalVertices(GlbJson(TempPath("sphere.glb"))), sphere.VertexCount());
  GltfOptions flat;
  flat.creaseAngleDegrees = 0.0;
  ASSERT_TRUE(WriteGltf(TempPath("flat.glb"), sphere, flat).ok());
  EXPECT_GT(TotalVertices(GlbJson(TempPath("flat.glb"))), 2 * sphere.VertexCount());
}

TEST(Gltf, IndicesAreUint16UpTo65535VerticesAndUint32Past) {
  ASSERT_TRUE(WriteGltf(TempPath("small.glb"), Cube()).ok());
  Json doc = GlbJson(TempPath("small.glb"));
  EXPECT_EQ(
      doc["accessors"][doc["meshes"][0]["primitives"][0]["indices"].get<int>()]["componentType"],
      5123);
  const kernel::Mesh big = Sphere(400);  // 400 x 200 = 80,000 vertices
  ASSERT_GT(big.VertexCount(), 65535u);
  ASSERT_TRUE(WriteGltf(TempPath("big.glb"), big).ok());
  doc = GlbJson(TempPath("big.glb"));
  EXPECT_EQ(
      doc["accessors"][doc["meshes"][0]["primitives"][0]["indices"].get<int>()]["componentType"],
      5125);
}

TEST(Gltf, ColoursBecomeLinearBaseColoursOnePrimitiveEach) {
  kernel::Mesh a = Cube();
  kernel::Mesh b = Cube();
  for (auto& p : b.positions) p.x += 5.0;
  b.SetSourceId(1);
  a.SetSourceId(0);
  a.Append(b);
  GltfOptions options;
  options.scene.sourceColors = {kernel::Vec4(1.0, 0.5, 0.0, 1.0), kernel::Vec4(0.2, 0.4, 0.6, 0.5)};
  ASSERT_TRUE(WriteGltf(TempPath("colours.glb"), a, options).ok());
  const Json doc = GlbJson(TempPath("colours.glb"));
  ASSERT_EQ(doc["meshes"].size(), 1u);  // one object (no names given)
  ASSERT_EQ(doc["meshes"][0]["primitives"].size(), 2u);
  ASSERT_EQ(doc["materials"].size(), 2u);
  const Json& m0 = doc["materials"][0];
  const Json& m1 = doc["materials"][1];
  EXPECT_DOUBLE_EQ(m0["pbrMetallicRoughness"]["baseColorFactor"][1].get<double>(),
                   SrgbToLinearRef(0.5));
  EXPECT_DOUBLE_EQ(m1["pbrMetallicRoughness"]["baseColorFactor"][0].get<double>(),
                   SrgbToLinearRef(0.2));
  EXPECT_DOUBLE_EQ(m1["pbrMetallicRoughness"]["baseColorFactor"][3].get<double>(), 0.5);
  EXPECT_FALSE(m0.contains("alphaMode"));
  EXPECT_EQ(m1["alphaMode"], "BLEND");
  EXPECT_EQ(m0["pbrMetallicRoughness"]["metallicFactor"], 0.0);  // glTF's default is 1
}

TEST(Gltf, SceneMaterialsMapShininessToRoughness) {
  kernel::Mesh m = Cube();
  m.SetSourceId(0);
  GltfOptions options;
  SceneMaterial gold;
  gold.name = "gold leaf";  // not a portable name: the space becomes '_'
  gold.diffuse = {1.0, 0.8, 0.0};
  gold.shininess = 14.0;  // Beckmann alpha = sqrt(2/16); roughness = alpha^(1/2) = (1/8)^(1/4)
  options.scene.materials = {gold};
  options.scene.sourceMaterials = {0u};
  options.scene.sourceColors = {kernel::Vec4(0, 0, 1, 1)};  // the material wins
  ASSERT_TRUE(WriteGltf(TempPath("gold.glb"), m, options).ok());
  const Json doc = GlbJson(TempPath("gold.glb"));
  const Json& mat = doc["materials"][0];
  EXPECT_EQ(mat["name"], "gold_leaf");
  EXPECT_NEAR(mat["pbrMetallicRoughness"]["roughnessFactor"].get<double>(), std::pow(0.125, 0.25),
              1e-15);
  EXPECT_DOUBLE_EQ(mat["pbrMetallicRoughness"]["baseColorFactor"][1].get<double>(),
                   SrgbToLinearRef(0.8));
}

TEST(Gltf, ObjectsAreNodesWithPortableUniqueNamesOrOneWhenFlattened) {
  kernel::Mesh a = Cube();
  kernel::Mesh b = Cube();
  kernel::Mesh c = Cube();
  for (auto& p : b.positions) p.x += 5.0;
  for (auto& p : c.positions) p.x += 10.0;
  a.SetSourceId(0);
  b.SetSourceId(1);
  c.SetSourceId(2);
  a.Append(b);
  a.Append(c);
  GltfOptions options;
  options.scene.sourceObjects = {0, 1, 2};
  options.scene.objectNames = {"wheel", "wheel", "a.b/c[0]"};
  ASSERT_TRUE(WriteGltf(TempPath("objects.glb"), a, options).ok());
  Json doc = GlbJson(TempPath("objects.glb"));
  ASSERT_EQ(doc["nodes"].size(), 3u);
  EXPECT_EQ(doc["nodes"][0]["name"], "wheel");
  EXPECT_EQ(doc["nodes"][1]["name"], "wheel_2");
  EXPECT_EQ(doc["nodes"][2]["name"], "a_b_c_0_");
  options.scene.flatten = true;
  ASSERT_TRUE(WriteGltf(TempPath("flat.glb"), a, options).ok());
  doc = GlbJson(TempPath("flat.glb"));
  ASSERT_EQ(doc["nodes"].size(), 1u);
  EXPECT_EQ(doc["scenes"][0]["nodes"], Json({0}));
}

TEST(Gltf, CameraAndLightsOnlyDeclareTheExtensionWhenThereAreLights) {
  GltfOptions options;
  options.scene.camera = SceneCamera{{0, -10, 0}, {0, 0, 0}, {0, 0, 1}, 45.0};
  ASSERT_TRUE(WriteGltf(TempPath("camera.glb"), Cube(), options).ok());
  Json doc = GlbJson(TempPath("camera.glb"));
  ASSERT_EQ(doc["cameras"].size(), 1u);
  EXPECT_NEAR(doc["cameras"][0]["perspective"]["yfov"].get<double>(), kernel::kPi / 4, 1e-15);
  EXPECT_FALSE(doc.contains("extensionsUsed"));
  // The camera at Coons (0, -10, 0) looking at the origin with Z up sits at glTF (0, 0, 10)
  // looking down -Z with Y up: glTF's default orientation, the identity rotation.
  const Json& camNode = doc["nodes"][1];
  EXPECT_EQ(camNode["translation"], Json({0.0, 0.0, 10.0}));
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(camNode["rotation"][k].get<double>(), 0.0, 1e-15);
  EXPECT_NEAR(camNode["rotation"][3].get<double>(), 1.0, 1e-15);
  SceneLight sun;
  sun.type = SceneLight::Type::kDirectional;
  SceneLight bulb;
  bulb.type = SceneLight::Type::kPoint;
  bulb.color = {1.0, 0.5, 0.0};
  options.scene.lights = {sun, bulb};
  ASSERT_TRUE(WriteGltf(TempPath("lights.glb"), Cube(), options).ok());
  doc = GlbJson(TempPath("lights.glb"));
  EXPECT_EQ(doc["extensionsUsed"], Json({"KHR_lights_punctual"}));
  EXPECT_FALSE(doc.contains("extensionsRequired"));
  const Json& lights = doc["extensions"]["KHR_lights_punctual"]["lights"];
  ASSERT_EQ(lights.size(), 2u);
  EXPECT_EQ(lights[0]["type"], "directional");
  EXPECT_EQ(lights[1]["type"], "point");
  EXPECT_DOUBLE_EQ(lights[1]["color"][1].get<double>(), SrgbToLinearRef(0.5));
}

TEST(Gltf, VertexColoursAreWrittenAsColor0) {
  const kernel::Mesh m = Cube();
  GltfOptions options;
  for (const kernel::Vec3& p : m.positions) options.vertexColors.push_back({p / 2.0, 1.0});
  ASSERT_TRUE(WriteGltf(TempPath("vc.glb"), m, options).ok());
  const Json doc = GlbJson(TempPath("vc.glb"));
  const Json& attrs = doc["meshes"][0]["primitives"][0]["attributes"];
  ASSERT_TRUE(attrs.contains("COLOR_0"));
  const Json& acc = doc["accessors"][attrs["COLOR_0"].get<int>()];
  EXPECT_EQ(acc["type"], "VEC4");
  EXPECT_EQ(acc["count"], doc["accessors"][attrs["POSITION"].get<int>()]["count"]);
  options.vertexColors.pop_back();
  EXPECT_EQ(WriteGltf(TempPath("vc2.glb"), m, options).error().code(), ErrorCode::kInvalidArgument);
}

TEST(Gltf, CameraAndLightNodesDoNotTakeAnObjectsName) {
  kernel::Mesh m = Cube();
  m.SetSourceId(0);
  GltfOptions options;
  options.scene.sourceObjects = {0};
  options.scene.objectNames = {"camera"};
  options.scene.camera = SceneCamera{};
  options.scene.lights = {SceneLight{}};
  ASSERT_TRUE(WriteGltf(TempPath("names.glb"), m, options).ok());
  const Json doc = GlbJson(TempPath("names.glb"));
  std::vector<std::string> names;
  for (const Json& n : doc["nodes"]) names.push_back(n["name"]);
  EXPECT_EQ(names, (std::vector<std::string>{"camera", "camera_2", "light_0"}));
}

TEST(Gltf, GlbRoundTripIsBitExactInFloat32) {
  kernel::Mesh m = Sphere();
  // Coordinates that float32 holds exactly (multiples of 2^-20 below 2) come back exactly.
  // (Not by casting to float and back: GCC 12.2's SLP vectorizer drops that rounding at -O2.)
  for (auto& p : m.positions)
    for (int k = 0; k < 3; ++k) p[k] = std::round(p[k] * 1048576.0) / 1048576.0;
  ASSERT_TRUE(WriteGltf(TempPath("round.glb"), m).ok());
  auto back = ReadGltf(TempPath("round.glb"));
  ASSERT_TRUE(back.ok()) << back.error().ToString();
  // Split vertices are merged again; triangles keep their order within one primitive.
  EXPECT_EQ(back->mesh.TriangleCount(), m.TriangleCount());
  ASSERT_EQ(back->mesh.VertexCount(), m.VertexCount());
  for (std::size_t t = 0; t < m.TriangleCount(); ++t)
    for (int k = 0; k < 3; ++k)
      ASSERT_EQ(back->mesh.positions[back->mesh.triangles[t][k]], m.positions[m.triangles[t][k]])
          << "triangle " << t;
  EXPECT_TRUE(kernel::CheckMesh(back->mesh).Valid());
  EXPECT_DOUBLE_EQ(kernel::SignedVolume(back->mesh), kernel::SignedVolume(m));
}

TEST(Gltf, GltfWithBinAndEmbeddedReadBackTheSame) {
  const kernel::Mesh m = Cube();
  ASSERT_TRUE(WriteGltf(TempPath("ext.gltf"), m).ok());
  EXPECT_TRUE(fs::exists(TempPath("ext.bin")));
  GltfOptions embed;
  embed.embedBuffer = true;
  ASSERT_TRUE(WriteGltf(TempPath("emb.gltf"), m, embed).ok());
  EXPECT_FALSE(fs::exists(TempPath("emb.bin")));
  auto ext = ReadGltf(TempPath("ext.gltf"));
  auto emb = ReadMesh(TempPath("emb.gltf"));  // through the dispatch
  ASSERT_TRUE(ext.ok()) << ext.error().ToString();
  ASSERT_TRUE(emb.ok()) << emb.error().ToString();
  EXPECT_EQ(ext->mesh.positions, emb->positions);
  EXPECT_EQ(ext->mesh.triangles, emb->triangles);
  EXPECT_DOUBLE_EQ(kernel::SignedVolume(ext->mesh), 8.0);
}

TEST(Gltf, ColoursReadBackAsSourceColours) {
  kernel::Mesh m = Cube();
  m.SetSourceId(0);
  GltfOptions options;
  options.scene.sourceColors = {kernel::Vec4(0.25, 0.5, 0.75, 1.0)};
  ASSERT_TRUE(WriteGltf(TempPath("c.glb"), m, options).ok());
  auto back = ReadGltf(TempPath("c.glb"));
  ASSERT_TRUE(back.ok());
  ASSERT_EQ(back->sourceColors.size(), 1u);
  ASSERT_TRUE(back->sourceColors[0].has_value());
  EXPECT_NEAR(back->sourceColors[0]->g, 0.5, 1e-12);
  EXPECT_NEAR(back->sourceColors[0]->b, 0.75, 1e-12);
}

// A hand-written glTF: one triangle, non-indexed, under a translated and mirrored node.
std::string TriangleGltf(const std::string& nodeExtra, const std::string& accessorExtra = "",
                         int count = 3) {
  // Three float vertices (0,0,0), (1,0,0), (0,1,0) as base64.
  const float v[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  std::string raw(reinterpret_cast<const char*>(v), sizeof v);
  static const char* kB64 = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string b64;
  for (std::size_t i = 0; i < raw.size(); i += 3) {
    const std::uint32_t n =
        (std::uint8_t(raw[i]) << 16) | (std::uint8_t(raw[i + 1]) << 8) | std::uint8_t(raw[i + 2]);
    for (int s = 18; s >= 0; s -= 6) b64 += kB64[(n >> s) & 63];
  }
  return R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],
    "nodes":[{"mesh":0)" +
         nodeExtra + R"(}],
    "meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],
    "buffers":[{"byteLength":36,"uri":"data:application/octet-stream;base64,)" +
         b64 + R"("}],
    "bufferViews":[{"buffer":0,"byteLength":36}],
    "accessors":[{"bufferView":0,"componentType":5126,"count":)" +
         std::to_string(count) + R"(,"type":"VEC3")" + accessorExtra + "}]}";
}

TEST(Gltf, NodeTransformsAreAppliedAndYUpTurnedToZUp) {
  auto r = ParseGltf(TriangleGltf(R"(,"translation":[10,20,30],"scale":[-1,1,1])"), "t.gltf", "");
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  ASSERT_EQ(r->mesh.TriangleCount(), 1u);
  // glTF (x, y, z) -> mirrored x, translated -> Coons (x, -z, y).
  const kernel::Mesh& m = r->mesh;
  EXPECT_EQ(m.positions[m.triangles[0][0]], kernel::Vec3(10, -30, 20));
  // The mirror reverses orientation, so the winding is reversed to stay outward: the second
  // corner is glTF's third, (0, 1, 0) -> (10, 21, 30) -> Coons (10, -30, 21).
  EXPECT_EQ(m.positions[m.triangles[0][1]], kernel::Vec3(10, -30, 21));
  EXPECT_EQ(m.positions[m.triangles[0][2]], kernel::Vec3(9, -30, 20));
}

void ExpectParseError(const std::string& text, const std::string& fragment,
                      ErrorCode code = ErrorCode::kParse) {
  auto r = ParseGltf(text, "bad.gltf", "");
  ASSERT_FALSE(r.ok()) << "accepted: " << text.substr(0, 200);
  EXPECT_EQ(r.error().code(), code) << r.error().ToString();
  EXPECT_NE(r.error().message().find(fragment), std::string::npos) << r.error().ToString();
  EXPECT_EQ(r.error().message().rfind("bad.gltf: ", 0), 0u) << r.error().ToString();
}

TEST(Gltf, MalformedJsonIsRejectedWithALocation) {
  ExpectParseError("{\"asset\": {\"version\": \"2.0\"}, ", "byte ");
  ExpectParseError("[]", "(root): must be an object");
  ExpectParseError(R"({"asset":{"version":"1.0"}})", "asset.version");
  ExpectParseError(TriangleGltf("", "", 4), "accessors[0]: 4 elements from byte 0 do not fit");
  // A count of 2^40 is checked against the buffer's real size before anything is reserved.
  ExpectParseError(TriangleGltf("", "", 0).replace(TriangleGltf("", "", 0).find("\"count\":0"), 9,
                                                   "\"count\":1099511627776"),
                   "1099511627776 elements");
  ExpectParseError(TriangleGltf(R"(,"rotation":[0,0,1])"), "nodes[0].rotation");
  ExpectParseError(TriangleGltf(R"(,"children":[0])"), "nodes[0]: is reached twice");
  ExpectParseError(TriangleGltf("", R"(,"sparse":{})"), "sparse", ErrorCode::kUnsupported);
  std::string vec3Indices = TriangleGltf("");
  vec3Indices.replace(vec3Indices.find("\"attributes\":{\"POSITION\":0}"), 27,
                      "\"attributes\":{\"POSITION\":0},\"indices\":0");
  ExpectParseError(vec3Indices, "accessors[0].type: must be \"SCALAR\"");
  std::string outside = TriangleGltf("");
  outside.replace(outside.find("data:application"), 0, "../x.bin#");
  ExpectParseError(outside, "buffers[0].uri", ErrorCode::kUnsupported);
}

TEST(Gltf, AnIndexPastTheVerticesIsRejectedWithItsPath) {
  ASSERT_TRUE(WriteGltf(TempPath("index.glb"), Cube()).ok());
  std::string bytes = *ReadFile(TempPath("index.glb"));
  const Json doc = GlbJson(TempPath("index.glb"));
  const Json& acc = doc["accessors"][doc["meshes"][0]["primitives"][0]["indices"].get<int>()];
  ASSERT_EQ(acc["componentType"], 5123);
  std::uint32_t jsonLength = 0;
  std::memcpy(&jsonLength, bytes.data() + 12, 4);
  const std::size_t at =
      20 + jsonLength + 8 +
      doc["bufferViews"][acc["bufferView"].get<int>()]["byteOffset"].get<std::size_t>();
  const std::uint16_t big = 60000;
  std::memcpy(bytes.data() + at, &big, 2);
  auto r = ParseGltf(bytes, "index.glb", "");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message().find(
                "meshes[0].primitives[0].indices: index 0 is 60000, past the 24 vertices"),
            std::string::npos)
      << r.error().ToString();
}

TEST(Gltf, MalformedGlbIsRejectedWithAByteOffset) {
  ASSERT_TRUE(WriteGltf(TempPath("good.glb"), Cube()).ok());
  const std::string good = *ReadFile(TempPath("good.glb"));
  for (std::size_t cut :
       {std::size_t{3}, std::size_t{12}, std::size_t{19}, good.size() / 2, good.size() - 1}) {
    auto r = ParseGltf(good.substr(0, cut), "cut.glb", "");
    ASSERT_FALSE(r.ok()) << "cut at " << cut;
    EXPECT_EQ(r.error().code(), ErrorCode::kParse) << r.error().ToString();
  }
  std::string wrongVersion = good;
  wrongVersion[4] = 1;
  auto r = ParseGltf(wrongVersion, "v1.glb", "");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message().find("byte 4: GLB version"), std::string::npos);
  std::string hugeChunk = good;
  const std::uint32_t huge = 0xFFFFFFF0u;
  std::memcpy(hugeChunk.data() + 12, &huge, 4);
  r = ParseGltf(hugeChunk, "huge.glb", "");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message().find("byte 12: JSON chunk"), std::string::npos);
}

TEST(Gltf, MaxTrianglesIsEnforced) {
  MeshReadOptions options;
  options.maxTriangles = 11;
  ASSERT_TRUE(WriteGltf(TempPath("twelve.glb"), Cube()).ok());
  auto r = ReadGltf(TempPath("twelve.glb"), options);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code(), ErrorCode::kLimitExceeded);
}

TEST(Gltf, FailedWritesLeaveBothOldFilesInPlace) {
  const std::string path = TempPath("keep.gltf");
  ASSERT_TRUE(WriteGltf(path, Cube()).ok());
  const std::string oldJson = *ReadFile(path);
  const std::string oldBin = *ReadFile(TempPath("keep.bin"));
  kernel::Mesh broken = Sphere();
  broken.triangles[3][1] = 1u << 30;  // out of range
  EXPECT_EQ(WriteGltf(path, broken).error().code(), ErrorCode::kInvalidArgument);
  kernel::Mesh far = Cube();
  far.positions[0].x = 1e300;  // no float32 holds it
  EXPECT_EQ(WriteGltf(path, far).error().code(), ErrorCode::kInvalidArgument);
  GltfOptions bad;
  bad.creaseAngleDegrees = 200.0;
  EXPECT_EQ(WriteGltf(path, Cube(), bad).error().code(), ErrorCode::kInvalidArgument);
  EXPECT_EQ(*ReadFile(path), oldJson);
  EXPECT_EQ(*ReadFile(TempPath("keep.bin")), oldBin);
  EXPECT_EQ(WriteGltf(TempPath("no/such/dir/x.glb"), Cube()).error().code(), ErrorCode::kIo);
  for (const auto& entry : fs::directory_iterator(fs::path(path).parent_path()))
    EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << entry.path();
}

}  // namespace
}  // namespace coons::io

namespace coons::io {
namespace {

// Bounded mutation fuzzing: flipped, overwritten, inserted and removed bytes of a valid GLB and
// of a valid .gltf text must give a result or an error, never a crash or an allocation the
// input does not pay for (the sanitizer pass runs this too).
std::string Mutate(std::string s, std::mt19937& rng) {
  const int edits = 1 + static_cast<int>(rng() % 4);
  for (int e = 0; e < edits && !s.empty(); ++e) {
    const std::size_t at = rng() % s.size();
    switch (rng() % 5) {
      case 0:
        s[at] = static_cast<char>(s[at] ^ (1 << (rng() % 8)));
        break;
      case 1:
        s[at] = static_cast<char>(rng());
        break;
      case 2:
        s.insert(at, 1, static_cast<char>(rng()));
        break;
      case 3:
        s.erase(at, 1 + rng() % 8);
        break;
      default: {  // a large little-endian number, as a count or length would be
        const std::uint32_t big = 0xFFFFFF00u | (rng() & 0xFF);
        if (at + 4 <= s.size()) std::memcpy(s.data() + at, &big, 4);
      }
    }
  }
  return s;
}

TEST(GltfFuzz, MutatedFilesNeverCrash) {
  GltfOptions options;
  options.scene.sourceColors = {kernel::Vec4(1, 0, 0, 1)};
  kernel::Mesh m = Cube();
  m.SetSourceId(0);
  ASSERT_TRUE(WriteGltf(TempPath("seed.glb"), m, options).ok());
  options.embedBuffer = true;
  ASSERT_TRUE(WriteGltf(TempPath("seed.gltf"), m, options).ok());
  std::mt19937 rng(20261222);
  int accepted = 0;
  for (const std::string& seedName : {std::string("seed.glb"), std::string("seed.gltf")}) {
    const std::string seed = *ReadFile(TempPath(seedName));
    for (int i = 0; i < 1500; ++i) {
      auto r = ParseGltf(Mutate(seed, rng), "fuzz", "");
      if (r.ok()) {
        ++accepted;
        EXPECT_TRUE(r->mesh.IndicesValid());
      } else {
        EXPECT_TRUE(r.error().code() == ErrorCode::kParse ||
                    r.error().code() == ErrorCode::kUnsupported ||
                    r.error().code() == ErrorCode::kLimitExceeded)
            << r.error().ToString();
      }
    }
  }
  EXPECT_GT(accepted, 0);  // some mutations (e.g. in padding or names) keep the file valid
}

}  // namespace
}  // namespace coons::io
