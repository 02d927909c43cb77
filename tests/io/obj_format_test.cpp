// OBJ (+MTL): round trips, materials, index forms, polygons, and a file assimp wrote.
#include <gtest/gtest.h>

#include <fstream>

#include "coons/io/atomic_file.h"
#include "coons/kernel/mesh_checks.h"
#include "mesh_format_test_util.h"

namespace coons::io {
namespace {

using test::Scratch;

TEST(ObjFormat, RoundTripIsExactWithMaterials) {
  const kernel::Mesh m = test::TwoSourceSphere();
  MeshWriteOptions w;
  w.sourceColors = {kernel::Vec4(0.1, 0.2, 0.3, 1), kernel::Vec4(1, 0.5, 0.25, 0.5)};
  const std::string path = Scratch("sphere.obj");
  ASSERT_TRUE(WriteObj(path, m, w).ok());
  auto back = ReadMeshFile(path);
  ASSERT_TRUE(back.ok()) << back.error().ToString();
  EXPECT_EQ(back->mesh.positions, m.positions);  // shortest round-trip digits: exact
  EXPECT_EQ(back->mesh.triangles, m.triangles);
  EXPECT_EQ(kernel::SignedVolume(back->mesh), kernel::SignedVolume(m));
  // Materials in order of first use (the first triangle is in the lower half: source 0).
  ASSERT_EQ(back->materials.size(), 2u);
  ASSERT_EQ(back->mesh.sourceIds.size(), m.triangles.size());
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const MeshMaterial& mat = back->materials[back->mesh.sourceIds[t]];
    EXPECT_EQ(mat.name, "source_" + std::to_string(m.sourceIds[t]));
    EXPECT_EQ(mat.rgba, *w.sourceColors[m.sourceIds[t]]);
  }
}

TEST(ObjFormat, ShortestNumbersAreWritten) {
  kernel::Mesh m;
  m.positions = {{0.1, 1e-300, -2.5}, {1, 0, 0}, {0, 1, 123456789012345678.0}};
  m.triangles = {{0, 1, 2}};
  const std::string path = Scratch("short.obj");
  ASSERT_TRUE(WriteObj(path, m).ok());
  const std::string text = *ReadFile(path);
  EXPECT_NE(text.find("\nv 0.1 1e-300 -2.5\nv 1 0 0\nv 0 1 123456789012345680\nf 1 2 3\n"),
            std::string::npos)
      << text;
}

TEST(ObjFormat, MtlKeepsSpecularShininessAndAlpha) {
  const std::string dir = Scratch("");
  std::ofstream(dir + "lib.mtl") << "newmtl shiny\nKd 1 0 0\nKs 0.5 0.5 0.5\nNs 96\nd 0.25\n"
                                 << "newmtl glass\nKd 0 0 1\nTr 0.75\n";
  std::ofstream(dir + "two.obj") << "mtllib lib.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
                                 << "f 1 2 3\nusemtl glass\nf 1 2 4\nusemtl shiny\nf 1 3 4\n";
  auto f = ReadMeshFile(dir + "two.obj");
  ASSERT_TRUE(f.ok()) << f.error().ToString();
  ASSERT_EQ(f->materials.size(), 3u);  // "default" (first face), glass, shiny
  EXPECT_EQ(f->materials[0].name, "default");
  EXPECT_EQ(f->materials[1].name, "glass");
  EXPECT_EQ(f->materials[1].rgba, kernel::Vec4(0, 0, 1, 0.25));
  EXPECT_EQ(f->materials[2].rgba, kernel::Vec4(1, 0, 0, 0.25));
  EXPECT_EQ(*f->materials[2].specular, kernel::Vec3(0.5, 0.5, 0.5));
  EXPECT_EQ(*f->materials[2].shininess, 96);
  EXPECT_EQ(f->mesh.sourceIds, (std::vector<std::uint32_t>{0, 1, 2}));
  // Written back, the .mtl keeps them.
  MeshWriteOptions w;
  w.sourceMaterials = f->materials;
  ASSERT_TRUE(WriteObj(dir + "again.obj", f->mesh, w).ok());
  auto g = ReadMeshFile(dir + "again.obj");
  ASSERT_TRUE(g.ok());
  EXPECT_EQ(g->materials.size(), 3u);
  EXPECT_EQ(*g->materials[2].shininess, 96);
  EXPECT_EQ(g->materials[1].rgba, kernel::Vec4(0, 0, 1, 0.25));
}

TEST(ObjFormat, IndexFormsAndPolygons) {
  // A concave pentagon (0,0) (2,0) (2,2) (1,1) (0,2) with v/vt/vn, v//vn and negative
  // indices, CRLF line ends, comments, o/g/s records and a tab.
  const std::string obj =
      "# test\r\no thing\r\nv 0 0 0\r\nv 2 0 0\r\nv 2 2 0\r\nv 1 1 0\r\nv 0 2 0\r\n"
      "vt 0 0\nvn 0 0 1\ng a b\ns off\nf 1/1/1 2/1/1 -3//1\t-2 -1/1\n";
  auto m = ParseObj(obj, "p.obj");
  ASSERT_TRUE(m.ok()) << m.error().ToString();
  EXPECT_EQ(m->mesh.TriangleCount(), 3u);
  // Shoelace: the terms x_i*y_{i+1} - x_{i+1}*y_i are 0, 4, 0, 2, 0: area 6/2 = 3.
  EXPECT_DOUBLE_EQ(kernel::SurfaceArea(m->mesh), 3.0);
}

TEST(ObjFormat, ChunkedParsingMatchesOneChunk) {
  // Big enough for several 4 MiB chunks, with negative indices and materials crossing them.
  std::string obj = "mtllib none.mtl\n";
  const int n = 400000;
  for (int i = 0; i < n; ++i) {
    obj += "v " + std::to_string(i) + " " + std::to_string(i % 7) + ".125 0.5\n";
    if (i >= 2)
      obj += i % 2 ? "f -3 -2 -1\n"
                   : "f " + std::to_string(i - 1) + " " + std::to_string(i) + " " +
                         std::to_string(i + 1) + "\n";
    if (i % 100000 == 0) obj += "usemtl m" + std::to_string(i % 3) + "\n";
  }
  ASSERT_GT(obj.size(), 3u * (1 << 22));  // several chunks
  auto m = ParseObj(obj, "big.obj");
  ASSERT_TRUE(m.ok()) << m.error().ToString();
  ASSERT_EQ(m->mesh.TriangleCount(), static_cast<std::size_t>(n - 2));
  for (int i = 2; i < n; ++i) {
    const kernel::Triangle want{static_cast<std::uint32_t>(i - 2),
                                static_cast<std::uint32_t>(i - 1), static_cast<std::uint32_t>(i)};
    ASSERT_EQ(m->mesh.triangles[i - 2], want) << i;
  }
  // usemtl m0 after vertex 0 (before any face), m1 after 100000, m2 after 200000, m0 after
  // 300000; face i (triangle i-2) is written before the usemtl of its line.
  ASSERT_EQ(m->materials.size(), 3u);
  EXPECT_EQ(m->materials[0].name, "m0");
  EXPECT_EQ(m->mesh.sourceIds.front(), 0u);
  EXPECT_EQ(m->materials[m->mesh.sourceIds[100000 - 2]].name, "m0");
  EXPECT_EQ(m->materials[m->mesh.sourceIds[150000 - 2]].name, "m1");
  EXPECT_EQ(m->materials[m->mesh.sourceIds[250000 - 2]].name, "m2");
  EXPECT_EQ(m->materials[m->mesh.sourceIds.back()].name, "m0");
  EXPECT_EQ(m->mesh.positions[123456], kernel::Vec3(123456, 123456 % 7 + 0.125, 0.5));
}

TEST(ObjFormat, ReadsAssimpsExport) {
  auto f = ReadMeshFile(test::PeerFile("cube_obj.obj"));
  ASSERT_TRUE(f.ok()) << f.error().ToString();
  EXPECT_EQ(f->mesh.TriangleCount(), 12u);
  EXPECT_EQ(f->mesh.VertexCount(), 8u);
  EXPECT_DOUBLE_EQ(kernel::SignedVolume(f->mesh), 1.0);
  EXPECT_TRUE(kernel::CheckMesh(f->mesh).Valid());
  ASSERT_EQ(f->materials.size(), 1u);
  EXPECT_EQ(f->materials[0].name, "DefaultMaterial");
  EXPECT_EQ(f->materials[0].rgba, kernel::Vec4(0.600000024, 0.600000024, 0.600000024, 1));
}

TEST(ObjFormat, ErrorsAreLocated) {
  EXPECT_EQ(ParseObj("v 0 0 0\nv 1 x 0\n", "a.obj").error().ToString(),
            "a.obj:2:5: invalid vertex coordinate 'x'");
  EXPECT_EQ(ParseObj("v 0 0 0\nf 1 2 3\n", "a.obj").error().ToString(),
            "a.obj:2:5: face index 2 out of range (1 vertices)");
  EXPECT_EQ(ParseObj("v 0 0 0\nv 0 0 0\nv 0 0 0\nf 1 -4 3\n", "a.obj").error().ToString(),
            "a.obj:4:5: face index -4 out of range (3 vertices)");
  EXPECT_EQ(ParseObj("v 0 0\n", "a.obj").error().ToString(),
            "a.obj:1:1: vertex needs 3 coordinates");
  EXPECT_EQ(ParseObj("v 0 0 0\nf 1 1\n", "a.obj").error().ToString(),
            "a.obj:2:1: face needs 3 or more vertices");
  EXPECT_EQ(ParseObj("v 0 0 nan\n", "a.obj").error().ToString(),
            "a.obj:1:7: invalid vertex coordinate 'nan'");
  EXPECT_EQ(ParseObj("v 0 0 0\nf 1 0 1\n", "a.obj").error().ToString(),
            "a.obj:2:5: invalid face index '0'");
  MeshReadOptions two;
  two.maxTriangles = 2;
  auto limit = ParseObj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 3\nf 1 2 3\n", "a.obj", two);
  EXPECT_EQ(limit.error().code(), ErrorCode::kLimitExceeded);
  EXPECT_EQ(limit.error().loc()->line, 6);
}

}  // namespace
}  // namespace coons::io
