// patch_network() in scenes: a BPT file becomes a patch-network leaf, tessellated under the
// scene's $tol / $ang, usable in booleans; bad files fail with the file's own location.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "coons/csg/evaluate.h"
#include "coons/io/scene_reader.h"
#include "coons/kernel/mesh_checks.h"

namespace coons::io {
namespace {

// The cube [-1, 1]^3 as six flat bilinear patches in BPT, the negative faces listed with
// inward normals (the tessellator makes the orientation consistent and outward).
std::string CubeBpt() {
  std::string s = "6\n";
  for (int k = 0; k < 3; ++k)
    for (int sign : {1, -1}) {
      s += "1 1\n";
      const int a = (k + 1) % 3, b = (k + 2) % 3;
      for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) {
          int p[3];
          p[k] = sign;
          p[a] = i ? 1 : -1;
          p[b] = j ? 1 : -1;
          s +=
              std::to_string(p[0]) + " " + std::to_string(p[1]) + " " + std::to_string(p[2]) + "\n";
        }
    }
  return s;
}

TEST(SurfaceModules, PatchNetworkFromABptFileIsASolid) {
  const auto dir = std::filesystem::temp_directory_path() / "coons_surface_modules_test";
  std::filesystem::create_directories(dir);
  {
    std::ofstream f(dir / "cube.bpt");
    f << CubeBpt();
  }
  auto scene = ParseScene("$tol = 0.01;\ndifference() { patch_network(\"cube.bpt\"); cube(5); }\n",
                          (dir / "s.scad").string());
  ASSERT_TRUE(scene.ok()) << scene.error().ToString();
  EXPECT_NE(scene->DumpCsg().find("patch_network(file = "), std::string::npos);
  auto model = csg::Evaluate(scene->root);
  ASSERT_TRUE(model.ok()) << model.error().ToString();
  const kernel::MeshReport r = kernel::CheckMesh(model->mesh);
  EXPECT_TRUE(r.Valid()) << r.Summary();
  EXPECT_NEAR(r.signedVolume, 7.0, 1e-12);  // 8 minus the positive octant

  {
    std::ofstream f(dir / "bad.bpt");
    f << "1\n1 1\n0 0 0\n1 0 0\n0 1 nope\n";
  }
  auto bad = ParseScene("patch_network(file = \"bad.bpt\");", (dir / "b.scad").string());
  if (bad.ok()) {
    auto m = csg::Evaluate(bad->root);
    ASSERT_FALSE(m.ok());
    EXPECT_EQ(m.error().code(), ErrorCode::kParse);
    ASSERT_TRUE(m.error().loc().has_value());
    EXPECT_EQ(m.error().loc()->line, 5);
  } else {
    EXPECT_EQ(bad.error().code(), ErrorCode::kParse);
  }
  auto noFile = ParseScene("patch_network(3);", (dir / "n.scad").string());
  EXPECT_FALSE(noFile.ok());
  std::filesystem::remove_all(dir);
}

TEST(SurfaceModules, Teapot28UnderTheScenesTolerance) {
  const std::string path = std::string(COONS_SHARED_DIR) + "/data/teapot/teapot28.bpt";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "no ../shared data";
  auto scene = ParseScene("patch_network(file = \"" + path + "\", tolerance = 0.005, angle = 30);",
                          "t.scad");
  ASSERT_TRUE(scene.ok()) << scene.error().ToString();
  auto model = csg::Evaluate(scene->root);
  ASSERT_TRUE(model.ok()) << model.error().ToString();
  kernel::MeshCheckOptions co;
  co.selfIntersections = false;
  const kernel::MeshReport r = kernel::CheckMesh(model->mesh, co);
  EXPECT_GT(r.triangleCount, 1000u);
  EXPECT_EQ(r.degenerateCount, 0u);
  EXPECT_EQ(r.nonManifoldEdgeCount, 0u);
}

}  // namespace
}  // namespace coons::io
