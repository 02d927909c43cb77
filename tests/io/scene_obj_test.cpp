// OBJ export of a scene: objects as `o` groups, colours and scene materials in the .mtl, read
// back by our reader (independent of the writer's grouping) with the same triangles.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "coons/io/mesh_readers.h"
#include "coons/io/scene_export.h"
#include "coons/kernel/mesh_measures.h"
#include "coons/tessellate/primitives.h"

namespace coons::io {
namespace {

std::string Slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::size_t Count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// Three cubes: sources 0 and 1 in object 0, source 2 in object 1.
kernel::Mesh ThreeCubes() {
  kernel::Mesh all;
  for (int i = 0; i < 3; ++i) {
    kernel::Mesh c = tessellate::CubeMesh({{1, 1, 1}, false}).value();
    c = c.Transformed(kernel::Transform::Translate({2.0 * i, 0, 0}));
    c.SetSourceId(static_cast<std::uint32_t>(i));
    all.Append(c);
  }
  return all;
}

TEST(SceneObj, ObjectsAndMaterialsAsBlenderGroupsThem) {
  const auto dir = std::filesystem::temp_directory_path() / "coons_scene_obj_test";
  std::filesystem::create_directories(dir);
  const kernel::Mesh mesh = ThreeCubes();
  SceneExport scene;
  scene.sourceColors = {kernel::Vec4(1, 0, 0, 1), std::nullopt, kernel::Vec4(0, 0, 1, 0.5)};
  SceneMaterial brass;
  brass.name = "brass metal";
  brass.diffuse = {0.8, 0.6, 0.2};
  brass.specular = {0.9, 0.8, 0.5};
  brass.shininess = 80;
  scene.materials = {brass};
  scene.sourceMaterials = {std::nullopt, 0u, std::nullopt};
  scene.sourceObjects = {0, 0, 1};
  scene.objectNames = {"left pair", "right"};
  const auto obj = dir / "scene.obj";
  ASSERT_TRUE(WriteSceneObj(obj.string(), mesh, scene).ok());
  const std::string text = Slurp(obj);
  EXPECT_EQ(Count(text, "\no "), 2u);
  EXPECT_NE(text.find("o left_pair\n"), std::string::npos);
  EXPECT_NE(text.find("o right\n"), std::string::npos);
  EXPECT_EQ(Count(text, "usemtl "), 3u);
  EXPECT_EQ(Count(text, "\nv "), mesh.VertexCount());
  EXPECT_EQ(Count(text, "\nf "), mesh.TriangleCount());
  const std::string mtl = Slurp(dir / "scene.mtl");
  EXPECT_NE(mtl.find("newmtl color_ff0000\nKd 1 0 0\nNs 32\nd 1\n"), std::string::npos) << mtl;
  EXPECT_NE(mtl.find("newmtl brass_metal\nKd 0.8 0.6 0.2\nKs 0.9 0.8 0.5\nNs 80\nd 1\n"),
            std::string::npos)
      << mtl;
  EXPECT_NE(mtl.find("d 0.5\n"), std::string::npos);

  auto back = ReadMeshFile(obj.string());
  ASSERT_TRUE(back.ok()) << back.error().ToString();
  EXPECT_EQ(back->mesh.TriangleCount(), mesh.TriangleCount());
  EXPECT_DOUBLE_EQ(kernel::SignedVolume(back->mesh), 3.0);
  ASSERT_EQ(back->materials.size(), 3u);
  bool sawBlue = false;
  for (const MeshMaterial& m : back->materials)
    if (m.name == "color_0000ff80") {
      sawBlue = true;
      EXPECT_DOUBLE_EQ(m.rgba.a, 0.5);
    }
  EXPECT_TRUE(sawBlue);
  // The blue cube's 12 triangles carry the blue material.
  std::size_t blue = 0;
  for (std::size_t t = 0; t < back->mesh.TriangleCount(); ++t)
    blue += back->materials[back->mesh.SourceId(t)].name == "color_0000ff80";
  EXPECT_EQ(blue, 12u);
  std::filesystem::remove_all(dir);
}

TEST(SceneObj, FlattenedAndUncolouredIsOneObjectWithoutMtl) {
  const auto dir = std::filesystem::temp_directory_path() / "coons_scene_obj_flat";
  std::filesystem::create_directories(dir);
  SceneExport scene;
  scene.sourceObjects = {0, 0, 1};
  scene.objectNames = {"a", "b"};
  scene.flatten = true;
  const auto obj = dir / "flat.obj";
  ASSERT_TRUE(WriteSceneObj(obj.string(), ThreeCubes(), scene).ok());
  const std::string text = Slurp(obj);
  EXPECT_EQ(Count(text, "\no "), 1u);
  EXPECT_NE(text.find("o model\n"), std::string::npos);
  EXPECT_EQ(text.find("mtllib"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir / "flat.mtl"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace coons::io
