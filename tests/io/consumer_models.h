#pragma once
// The example scenes the consumer tests export, evaluated as `coons export` does, and what a
// consumer should see of them (float32 boxes, sRGB colours in linear).

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "coons/csg/evaluate.h"
#include "coons/io/scene_export.h"
#include "coons/io/scene_reader.h"
#include "coons/kernel/mesh.h"
#include "gltf_consumer_tools.h"

namespace coons::test {

inline double SrgbToLinearRef(double c) {
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

// The float32 a double rounds to, as a double (a call, so that no optimizer folds the round
// trip).
[[gnu::noinline]] inline double Float32(double v) {
  volatile float f = static_cast<float>(v);
  return f;
}

struct Exported {
  std::string name;
  kernel::Mesh mesh;
  io::SceneExport scene;
};

inline Exported Evaluate(const std::filesystem::path& scad) {
  Exported e;
  e.name = scad.stem().string();
  auto scene = io::ReadScene(scad.string());
  EXPECT_TRUE(scene.ok()) << scene.error().ToString();
  if (!scene.ok()) return e;
  auto model = csg::Evaluate(scene->root);
  EXPECT_TRUE(model.ok()) << model.error().ToString();
  if (!model.ok()) return e;
  e.mesh = model->mesh;
  for (const csg::SourceInfo& s : model->sources) {
    e.scene.sourceColors.push_back(s.color);
    e.scene.sourceMaterials.push_back(s.material);
  }
  io::SceneObjects objects = io::FindSceneObjects(scene->root, model->sources, scene->settings);
  e.scene.sourceObjects = objects.sourceObjects;
  e.scene.objectNames = objects.names;
  e.scene.materials = scene->settings.materials;
  e.scene.camera = scene->settings.camera;
  e.scene.lights = scene->settings.lights;
  return e;
}

// The mesh's box in float32, in glTF's frame (x, z, -y) or as is.
inline std::pair<kernel::Vec3, kernel::Vec3> FloatBox(const kernel::Mesh& m, bool yUp) {
  kernel::Vec3 lo(INFINITY), hi(-INFINITY);
  for (const kernel::Vec3& p : m.positions) {
    const kernel::Vec3 q = yUp ? kernel::Vec3(p.x, p.z, -p.y) : p;
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], Float32(q[k]));
      hi[k] = std::max(hi[k], Float32(q[k]));
    }
  }
  return {lo, hi};
}

// three.js's materials, as (sRGB colour, opacity) -> triangles, matched to the expected
// colours within `tolerance` (three.js stores linear colours).
inline void ExpectColoursMatch(const nlohmann::json& materials,
                               std::map<std::array<double, 4>, int> expected, double tolerance,
                               bool checkTransparent) {
  for (const nlohmann::json& m : materials) {
    const double r = m["color"][0], g = m["color"][1], b = m["color"][2];
    const double opacity = m["opacity"];
    bool found = false;
    for (auto it = expected.begin(); it != expected.end(); ++it) {
      const auto& c = it->first;
      if (std::abs(SrgbToLinearRef(c[0]) - r) <= tolerance &&
          std::abs(SrgbToLinearRef(c[1]) - g) <= tolerance &&
          std::abs(SrgbToLinearRef(c[2]) - b) <= tolerance && std::abs(c[3] - opacity) <= 1e-9) {
        EXPECT_EQ(m["triangles"].get<int>(), it->second) << m.dump();
        if (checkTransparent) {
          EXPECT_EQ(m["transparent"].get<bool>(), c[3] < 1.0) << m.dump();
        }
        expected.erase(it);
        found = true;
        break;
      }
    }
    EXPECT_TRUE(found) << "three.js material not in the scene: " << m.dump();
  }
  for (const auto& [c, n] : expected)
    ADD_FAILURE() << "scene colour " << c[0] << " " << c[1] << " " << c[2] << " " << c[3] << " ("
                  << n << " triangles) not seen by three.js";
}

/// The stems of examples/*.scad, sorted.
inline std::vector<std::string> Examples() {
  std::vector<std::string> names;
  for (const auto& e :
       std::filesystem::directory_iterator(std::filesystem::path(COONS_SOURCE_DIR) / "examples"))
    if (e.path().extension() == ".scad") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

/// One example scene per test, evaluated into model_, with a scratch folder dir_ named
/// `<prefix>_<pid>_<example>` that TearDown removes. Skips without node; fails when node is
/// there but the npm packages are not.
class ExampleConsumerTest : public ::testing::TestWithParam<std::string> {
 protected:
  explicit ExampleConsumerTest(std::string prefix) : prefix_(std::move(prefix)) {}
  void SetUp() override {
    if (!HaveNode()) GTEST_SKIP() << "node is not installed: the consumer tests skip";
    const std::string missing = MissingNodePackages();
    ASSERT_TRUE(missing.empty()) << missing;
    dir_ = std::filesystem::temp_directory_path() /
           (prefix_ + "_" + std::to_string(::getpid()) + "_" + GetParam());
    std::filesystem::create_directories(dir_);
    model_ =
        Evaluate(std::filesystem::path(COONS_SOURCE_DIR) / "examples" / (GetParam() + ".scad"));
    ASSERT_GT(model_.mesh.TriangleCount(), 0u);
  }
  void TearDown() override {
    std::error_code ec;
    if (!dir_.empty()) std::filesystem::remove_all(dir_, ec);
  }
  std::string Path(const std::string& suffix) const {
    return (dir_ / (model_.name + suffix)).string();
  }

  std::string prefix_;
  std::filesystem::path dir_;
  Exported model_;
};

}  // namespace coons::test
