// STL, binary and ASCII: round trips, corner merging, files assimp wrote, errors.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>

#include "coons/io/atomic_file.h"
#include "coons/kernel/mesh_checks.h"
#include "mesh_format_test_util.h"

namespace coons::io {
namespace {

using test::Scratch;

TEST(StlFormat, BinaryRoundTripIsBitExactInFloat) {
  const kernel::Mesh m = test::TwoSourceSphere();
  const std::string path = Scratch("sphere.stl");
  ASSERT_TRUE(WriteStl(path, m).ok());
  EXPECT_EQ(std::filesystem::file_size(path), 84u + 50u * m.TriangleCount());
  auto back = ReadMesh(path);
  ASSERT_TRUE(back.ok()) << back.error().ToString();
  // Corners merged back into the sphere's vertices, in first-use order.
  EXPECT_EQ(back->VertexCount(), m.VertexCount());
  EXPECT_EQ(test::Corners(*back), test::Corners(test::ToFloat(m)));
  EXPECT_TRUE(kernel::CheckMesh(*back).Valid());
  EXPECT_EQ(kernel::SignedVolume(*back), kernel::SignedVolume(test::ToFloat(m)));
}

TEST(StlFormat, AsciiRoundTripKeepsFloats) {
  const kernel::Mesh m = test::TwoSourceSphere();
  MeshWriteOptions ascii;
  ascii.ascii = true;
  const std::string path = Scratch("sphere_ascii.stl");
  ASSERT_TRUE(WriteStl(path, m, ascii).ok());
  const std::string text = *ReadFile(path);
  EXPECT_EQ(text.rfind("solid coons\nfacet normal ", 0), 0u);
  EXPECT_NE(text.find("\nendsolid coons\n"), std::string::npos);
  auto back = ReadMesh(path);
  ASSERT_TRUE(back.ok()) << back.error().ToString();
  // Shortest float digits: read back as double, they round to the float values exactly.
  EXPECT_EQ(test::Corners(test::ToFloat(*back)), test::Corners(test::ToFloat(m)));
  EXPECT_NEAR(kernel::SignedVolume(*back), kernel::SignedVolume(m), 1e-6);
}

TEST(StlFormat, NegativeZeroIsTheSameVertex) {
  std::string b(84, '\0');
  const std::uint32_t n = 2;
  std::memcpy(&b[80], &n, 4);
  const float tris[2][12] = {{0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0},
                             {0, 0, 1, -0.0f, -0.0f, 0, 0, 1, 0, 1, 1, 0}};
  for (const auto& t : tris) {
    b.append(reinterpret_cast<const char*>(t), 48);
    b.append(2, '\0');
  }
  auto m = ParseStl(b, "z.stl");
  ASSERT_TRUE(m.ok());
  EXPECT_EQ(m->mesh.VertexCount(), 4u);
  EXPECT_EQ(m->mesh.triangles[1][0], 0u);
}

TEST(StlFormat, ReadsAssimpsExports) {
  for (const char* name : {"cube_stl.stl", "cube_stlb.stl"}) {
    auto m = ReadMesh(test::PeerFile(name));
    ASSERT_TRUE(m.ok()) << m.error().ToString();
    EXPECT_EQ(m->TriangleCount(), 12u) << name;
    EXPECT_EQ(m->VertexCount(), 8u) << name;
    EXPECT_DOUBLE_EQ(kernel::SignedVolume(*m), 1.0) << name;
    EXPECT_TRUE(kernel::CheckMesh(*m).Valid()) << name;
  }
}

TEST(StlFormat, ErrorsAreLocated) {
  std::string truncated(84, '\0');
  truncated[80] = 5;
  EXPECT_EQ(ParseStl(truncated, "a.stl").error().ToString(),
            "a.stl: at byte 80: binary STL declares 5 triangles but holds only 0");
  std::string nan(84 + 50, '\0');
  nan[80] = 1;
  const float q = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(&nan[84 + 12 + 4 * 4], &q, 4);
  EXPECT_EQ(ParseStl(nan, "a.stl").error().ToString(),
            "a.stl: at byte 112: binary STL triangle 0 has a non-finite coordinate");
  EXPECT_EQ(ParseStl("solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0\n", "a.stl")
                .error()
                .ToString(),
            "a.stl:5:1: vertex needs 3 coordinates");
  EXPECT_EQ(ParseStl("solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nendloop\n", "a.stl")
                .error()
                .ToString(),
            "a.stl:5:1: facet has 1 vertices, expected 3");
  EXPECT_EQ(ParseStl("solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n", "a.stl")
                .error()
                .ToString(),
            "a.stl:4:1: the file ends inside a facet (truncated)");
  MeshReadOptions one;
  one.maxTriangles = 1;
  std::string two(84 + 100, '\0');
  two[80] = 2;
  EXPECT_EQ(ParseStl(two, "a.stl", one).error().code(), ErrorCode::kLimitExceeded);
}

}  // namespace
}  // namespace coons::io
