// PLY: binary and ASCII round trips, colours, byte orders, polygons, assimp's files, errors.
#include <gtest/gtest.h>

#include "coons/io/atomic_file.h"
#include "coons/kernel/mesh_checks.h"
#include "io/mesh_fuzz.h"
#include "mesh_format_test_util.h"

namespace coons::io {
namespace {

using test::Scratch;

TEST(PlyFormat, BinaryRoundTripIsBitExactWithColours) {
  const kernel::Mesh m = test::TwoSourceSphere();
  MeshWriteOptions w;
  for (std::size_t i = 0; i < m.positions.size(); ++i)
    w.vertexColors.push_back(kernel::Vec4((i % 256) / 255.0, 1, 0, 51 / 255.0));
  const std::string path = Scratch("sphere.ply");
  ASSERT_TRUE(WritePly(path, m, w).ok());
  auto back = ReadMeshFile(path);
  ASSERT_TRUE(back.ok()) << back.error().ToString();
  EXPECT_EQ(back->mesh.positions, m.positions);
  EXPECT_EQ(back->mesh.triangles, m.triangles);
  EXPECT_EQ(kernel::SignedVolume(back->mesh), kernel::SignedVolume(m));
  ASSERT_EQ(back->vertexColors.size(), m.positions.size());
  EXPECT_EQ(back->vertexColors[7], w.vertexColors[7]);  // k/255 survives a uchar exactly
}

TEST(PlyFormat, AsciiRoundTripIsExact) {
  const kernel::Mesh m = test::TwoSourceSphere();
  MeshWriteOptions ascii;
  ascii.ascii = true;
  const std::string path = Scratch("sphere_ascii.ply");
  ASSERT_TRUE(WritePly(path, m, ascii).ok());
  EXPECT_EQ(ReadFile(path)->rfind("ply\nformat ascii 1.0\n", 0), 0u);
  auto back = ReadMesh(path);
  ASSERT_TRUE(back.ok()) << back.error().ToString();
  EXPECT_EQ(back->positions, m.positions);
  EXPECT_EQ(back->triangles, m.triangles);
}

TEST(PlyFormat, BothByteOrdersAndSkippedProperties) {
  // Hand-built (mesh_fuzz.h): double x/y/z with a short per vertex, an edge element after.
  for (const auto& seed : coons::test::MeshFuzzSeeds()) {
    if (seed.name != "tri_le.ply" && seed.name != "tri_be.ply") continue;
    auto m = ParsePly(seed.bytes, seed.name);
    ASSERT_TRUE(m.ok()) << m.error().ToString();
    EXPECT_EQ(m->mesh.positions, (std::vector<kernel::Vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}));
    EXPECT_EQ(m->mesh.triangles, (std::vector<kernel::Triangle>{{0, 1, 2}}));
  }
}

TEST(PlyFormat, AsciiQuadWithColours) {
  for (const auto& seed : coons::test::MeshFuzzSeeds()) {
    if (seed.name != "square.ply") continue;
    auto m = ParsePly(seed.bytes, seed.name);
    ASSERT_TRUE(m.ok()) << m.error().ToString();
    EXPECT_EQ(m->mesh.TriangleCount(), 2u);
    EXPECT_DOUBLE_EQ(kernel::SurfaceArea(m->mesh), 1.0);
    ASSERT_EQ(m->vertexColors.size(), 4u);
    EXPECT_EQ(m->vertexColors[0], kernel::Vec4(1, 0, 0, 1));
    EXPECT_EQ(m->vertexColors[3].r, 9 / 255.0);
  }
}

TEST(PlyFormat, ReadsAssimpsExports) {
  for (const char* name : {"cube_ply.ply", "cube_plyb.ply"}) {
    auto m = ReadMesh(test::PeerFile(name));
    ASSERT_TRUE(m.ok()) << m.error().ToString();
    EXPECT_EQ(m->TriangleCount(), 12u) << name;  // six quads
    EXPECT_EQ(m->VertexCount(), 24u) << name;    // assimp unshares the corners
    EXPECT_DOUBLE_EQ(kernel::SignedVolume(*m), 1.0) << name;
  }
}

std::string Header(const std::string& body) {
  return "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
         "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n" +
         body;
}

TEST(PlyFormat, ErrorsAreLocated) {
  EXPECT_EQ(ParsePly("plx\n", "a.ply").error().ToString(),
            "a.ply: at byte 0: not a PLY file (it must start with \"ply\")");
  EXPECT_EQ(ParsePly(Header("0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n"), "a.ply").error().ToString(),
            "a.ply:13:7: face 0: vertex index 3 out of range (3 vertices)");
  EXPECT_EQ(ParsePly(Header("0 0 0\n1 0 0\n0 1 nan\n3 0 1 2\n"), "a.ply").error().ToString(),
            "a.ply:12:5: invalid number 'nan'");
  EXPECT_EQ(ParsePly(Header("0 0 0\n1 0 0\n0 1 0\n3 0 1\n"), "a.ply").error().ToString(),
            "a.ply:14:1: the file ends inside the data (truncated)");
  EXPECT_EQ(ParsePly("ply\nformat ascii 1.0\nelement vertex 99999999\nproperty float x\n"
                     "property float y\nproperty float z\nend_header\n0 0 0\n",
                     "a.ply")
                .error()
                .ToString(),
            "a.ply:3:1: element vertex declares 99999999 items, more than the file's 6 bytes of "
            "data can hold");
  const std::string binary =
      "ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty float x\n"
      "property float y\nproperty float z\nend_header\n";
  EXPECT_EQ(ParsePly(binary + std::string(11, '\0'), "a.ply").error().ToString(),
            "a.ply:3:1: element vertex declares 1 items, more than the file's 11 bytes of data "
            "can hold");
  EXPECT_EQ(ParsePly("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n", "a.ply")
                .error()
                .ToString(),
            "a.ply:4:1: the PLY header has no end_header (truncated)");
}

}  // namespace
}  // namespace coons::io
