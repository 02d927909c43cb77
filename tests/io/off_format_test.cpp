// OFF: round trip with face colours, polygons, errors.
#include <gtest/gtest.h>

#include "coons/io/atomic_file.h"
#include "coons/kernel/mesh_checks.h"
#include "mesh_format_test_util.h"

namespace coons::io {
namespace {

using test::Scratch;

TEST(OffFormat, RoundTripIsExactWithFaceColours) {
  const kernel::Mesh m = test::TwoSourceSphere();
  MeshWriteOptions w;
  w.sourceColors = {std::nullopt, kernel::Vec4(1, 0, 0, 1)};
  const std::string path = Scratch("sphere.off");
  ASSERT_TRUE(WriteOff(path, m, w).ok());
  const std::string text = *ReadFile(path);
  EXPECT_EQ(text.rfind("OFF\n" + std::to_string(m.VertexCount()) + " " +
                           std::to_string(m.TriangleCount()) + " 0\n",
                       0),
            0u);
  EXPECT_NE(text.find(" 1 0 0 1\n"), std::string::npos);  // a face colour
  auto back = ReadMesh(path);
  ASSERT_TRUE(back.ok()) << back.error().ToString();
  EXPECT_EQ(back->positions, m.positions);
  EXPECT_EQ(back->triangles, m.triangles);
  EXPECT_EQ(kernel::SignedVolume(*back), kernel::SignedVolume(m));
}

TEST(OffFormat, TetrahedronAndQuads) {
  auto o = ParseOff("OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n",
                    "t.off");
  ASSERT_TRUE(o.ok()) << o.error().ToString();
  EXPECT_NEAR(kernel::SignedVolume(o->mesh), 1.0 / 6.0, 1e-15);
  EXPECT_TRUE(kernel::CheckMesh(o->mesh).Valid());
  auto cube = ParseOff(
      "COFF # coloured\n8 6 12\n0 0 0 1 1 1 1\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
      "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4 1 0 0\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n",
      "c.off");
  ASSERT_TRUE(cube.ok()) << cube.error().ToString();
  EXPECT_EQ(cube->mesh.TriangleCount(), 12u);
  EXPECT_DOUBLE_EQ(kernel::SignedVolume(cube->mesh), 1.0);
}

TEST(OffFormat, ErrorsAreLocated) {
  EXPECT_EQ(ParseOff("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n", "a.off").error().ToString(),
            "a.off:6:7: vertex index 7 out of range (3 vertices)");
  EXPECT_EQ(ParseOff("OFF\n3 1 0\n0 0 0\n1 0 inf\n", "a.off").error().ToString(),
            "a.off:4:5: invalid coordinate of vertex 1");
  EXPECT_EQ(ParseOff("OFF\n3 1 0\n0 0 0\n1 0 0\n", "a.off").error().ToString(),
            "a.off:5:1: invalid coordinate of vertex 2 (unexpected end of file)");
  EXPECT_EQ(ParseOff("OFF\n2000000000 1 0\n", "a.off").error().ToString(),
            "a.off:2:1: OFF header declares 2000000000 vertices and 1 faces, more than the "
            "file's 19 bytes can hold");
}

}  // namespace
}  // namespace coons::io
