// Every scene in examples/ evaluates, with the exact engine, to a valid solid: closed,
// 2-manifold, oriented, free of self-intersections, with a positive volume.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "coons/csg/evaluate.h"
#include "coons/io/scene_reader.h"
#include "coons/kernel/mesh_checks.h"
#include "coons/kernel/mesh_measures.h"

namespace coons {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> ExampleScenes() {
  std::vector<fs::path> scenes;
  for (const auto& e : fs::directory_iterator(fs::path(COONS_SOURCE_DIR) / "examples"))
    if (e.path().extension() == ".scad") scenes.push_back(e.path());
  std::sort(scenes.begin(), scenes.end());
  return scenes;
}

TEST(Examples, AtLeastSixScenesBesidesTheDemo) { EXPECT_GE(ExampleScenes().size(), 7u); }

TEST(Examples, EveryExampleEvaluatesToAValidSolid) {
  for (const fs::path& path : ExampleScenes()) {
    SCOPED_TRACE(path.filename().string());
    auto scene = io::ReadScene(path.string());
    ASSERT_TRUE(scene.ok()) << scene.error().ToString();
    for (const Error& w : scene->warnings) ADD_FAILURE() << "warning: " << w.ToString();
    auto model = csg::Evaluate(scene->root);
    ASSERT_TRUE(model.ok()) << model.error().ToString();
    EXPECT_TRUE(model->warnings.empty());
    const kernel::MeshReport report = kernel::CheckMesh(model->mesh);
    EXPECT_TRUE(report.Valid()) << report.Summary();
    EXPECT_GT(kernel::SignedVolume(model->mesh), 0.0);
  }
}

}  // namespace
}  // namespace coons
