// ValidateCage and SubdivisionSurface::Create on bad cages: each error names its rule and the
// face, edge or vertex.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "coons/kernel/mesh_checks.h"
#include "coons/surfaces/subdivision_surface.h"

namespace coons::surfaces {
namespace {

using kernel::Vec3;

SubdivisionCage Cube() {
  SubdivisionCage c;
  for (int i = 0; i < 8; ++i)
    c.positions.push_back(Vec3(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1));
  c.AddFace({0, 2, 3, 1});
  c.AddFace({4, 5, 7, 6});
  c.AddFace({0, 1, 5, 4});
  c.AddFace({2, 6, 7, 3});
  c.AddFace({0, 4, 6, 2});
  c.AddFace({1, 3, 7, 5});
  return c;
}

// Expects `cage` to fail with `code` and a message containing `text`.
void ExpectError(const SubdivisionCage& cage, ErrorCode code, const std::string& text,
                 SubdivisionScheme scheme = SubdivisionScheme::kCatmullClark) {
  Status s = ValidateCage(cage, scheme);
  ASSERT_FALSE(s.ok()) << "expected: " << text;
  EXPECT_EQ(s.error().code(), code) << s.error().message();
  EXPECT_NE(s.error().message().find(text), std::string::npos) << s.error().message();
  // Create reports the same.
  auto surface = SubdivisionSurface::Create(cage, {.scheme = scheme});
  ASSERT_FALSE(surface.ok());
  EXPECT_EQ(surface.error().message(), s.error().message());
}

TEST(SubdivisionCage, TheCubeIsValidForCatmullClarkNotForLoop) {
  EXPECT_TRUE(ValidateCage(Cube(), SubdivisionScheme::kCatmullClark).ok());
  ExpectError(Cube(), ErrorCode::kInvalidArgument,
              "face 0 has 4 corners: the Loop scheme takes triangles only",
              SubdivisionScheme::kLoop);
}

TEST(SubdivisionCage, EmptyAndInconsistentCounts) {
  ExpectError(SubdivisionCage{}, ErrorCode::kInvalidArgument, "the cage has no faces");
  SubdivisionCage c = Cube();
  c.faceVertices.pop_back();
  ExpectError(c, ErrorCode::kInvalidArgument,
              "the face sizes add up to 24 corners but faceVertices holds 23");
}

TEST(SubdivisionCage, NotFinitePositions) {
  SubdivisionCage c = Cube();
  c.positions[5].y = std::nan("");
  ExpectError(c, ErrorCode::kInvalidArgument, "vertex 5: position (1, nan, 1) is not finite");
  c.positions[5].y = INFINITY;
  ExpectError(c, ErrorCode::kInvalidArgument, "vertex 5: position (1, inf, 1) is not finite");
}

TEST(SubdivisionCage, BadFaces) {
  SubdivisionCage c = Cube();
  c.AddFace({0, 1});
  ExpectError(c, ErrorCode::kInvalidArgument, "face 6 has 2 corners: a face needs 3");
  c = Cube();
  c.faceVertices[9] = 12;  // face 2 corner 1
  ExpectError(c, ErrorCode::kInvalidArgument,
              "face 2 corner 1: vertex 12 is out of range (8 vertices)");
  c = Cube();
  c.faceVertices[17] = 7;  // face 4 = {0, 4, 6, 2} becomes {0, 7, 7, 2}
  c.faceVertices[18] = 7;
  ExpectError(c, ErrorCode::kInvalidArgument, "face 4 repeats vertex 7 (corners 1 and 2)");
}

TEST(SubdivisionCage, AnEdgeInThreeFacesIsNotManifold) {
  // A fin: a third quad on the cube's edge (0, 1).
  SubdivisionCage c = Cube();
  c.positions.push_back({-1, -2, -2});
  c.positions.push_back({1, -2, -2});
  c.AddFace({0, 8, 9, 1});
  ExpectError(c, ErrorCode::kGeometry,
              "edge (0, 1) is in 3 faces (0, 2, 6): the cage is not 2-manifold");
}

TEST(SubdivisionCage, InconsistentOrientation) {
  SubdivisionCage c = Cube();
  std::swap(c.faceVertices[5], c.faceVertices[7]);  // face 1 reversed: {4, 6, 7, 5}
  ExpectError(c, ErrorCode::kGeometry,
              "edge (4, 5) runs the same way (5 -> 4) in faces 1 and 2: the faces are not "
              "consistently oriented");
}

TEST(SubdivisionCage, APinchedVertexIsNotManifold) {
  // Two cubes sharing vertex 7 only.
  SubdivisionCage c = Cube();
  const SubdivisionCage d = Cube();
  for (int i = 0; i < 8; ++i) c.positions.push_back(d.positions[i] + Vec3(2, 2, 2));
  auto map = [](std::uint32_t v) { return v == 0 ? 7u : v + 8u; };  // its vertex 0 is our 7
  for (std::size_t k = 0; k < d.faceVertices.size(); k += 4) {
    c.AddFace({map(d.faceVertices[k]), map(d.faceVertices[k + 1]), map(d.faceVertices[k + 2]),
               map(d.faceVertices[k + 3])});
  }
  ExpectError(c, ErrorCode::kGeometry,
              "vertex 7: its faces form 2 fans (a pinched vertex): the cage is not 2-manifold");
}

TEST(SubdivisionCage, BadSharpness) {
  SubdivisionCage c = Cube();
  c.sharpEdges.push_back({0, 2, 1.0});
  c.sharpEdges.push_back({0, 7, 1.0});
  ExpectError(c, ErrorCode::kInvalidArgument, "sharp edge 1 (0, 7): not an edge of the cage");
  c.sharpEdges[1] = {2, 0, 3.0};
  ExpectError(c, ErrorCode::kInvalidArgument,
              "sharp edge 1 (0, 2): the edge is already sharp edge 0");
  c.sharpEdges[1] = {2, 3, -1.0};
  ExpectError(c, ErrorCode::kInvalidArgument, "sharp edge 1 (2, 3): sharpness -1 is negative");
  c.sharpEdges[1] = {2, 3, std::nan("")};
  ExpectError(c, ErrorCode::kInvalidArgument, "sharp edge 1 (2, 3): sharpness nan is not finite");
  c.sharpEdges.pop_back();
  c.sharpVertices.push_back({8, 1.0});
  ExpectError(c, ErrorCode::kInvalidArgument,
              "sharp vertex 0 (vertex 8): out of range (8 vertices)");
  c.sharpVertices[0] = {3, INFINITY};
  ExpectError(c, ErrorCode::kInvalidArgument,
              "sharp vertex 0 (vertex 3): sharpness inf is not finite");
  c.sharpVertices = {{3, 1.0}, {3, 2.0}};
  ExpectError(c, ErrorCode::kInvalidArgument,
              "sharp vertex 1 (vertex 3): the vertex is already sharp vertex 0");
}

TEST(SubdivisionCage, OverOpenSubdivsLimits) {
  // One polygon of 70000 corners.
  SubdivisionCage big;
  std::vector<std::uint32_t> ring;
  for (std::uint32_t i = 0; i < 70000; ++i) {
    big.positions.push_back({std::cos(i * 1e-4), std::sin(i * 1e-4), 0.0});
    ring.push_back(i);
  }
  big.AddFace(ring);
  ExpectError(big, ErrorCode::kLimitExceeded, "face 0 has 70000 corners, over the limit 65535");
  // A fan of 65535 triangles around vertex 0.
  SubdivisionCage fan;
  fan.positions.push_back({0, 0, 0});
  for (std::uint32_t i = 0; i <= 65535; ++i) fan.positions.push_back({1.0, i * 1e-3, 0.0});
  for (std::uint32_t i = 1; i <= 65535; ++i) fan.AddFace({0, i, i + 1});
  ExpectError(fan, ErrorCode::kLimitExceeded, "vertex 0 is in over 65534 faces");
}

TEST(SubdivisionCage, UnusedVerticesAreAllowed) {
  SubdivisionCage c = Cube();
  c.positions.push_back({5, 5, 5});
  EXPECT_TRUE(ValidateCage(c, SubdivisionScheme::kCatmullClark).ok());
}

TEST(SubdivisionCage, BadOptionsAreRefused) {
  auto s = SubdivisionSurface::Create(Cube(), {.scheme = static_cast<SubdivisionScheme>(7)});
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().message(), "unknown subdivision scheme 7");
}

TEST(SubdivisionCage, TriangulateKeepsOrientation) {
  const kernel::Mesh mesh = TriangulateCage(Cube());
  EXPECT_EQ(mesh.TriangleCount(), 12u);
  EXPECT_TRUE(kernel::IsClosed(mesh));
  EXPECT_TRUE(kernel::IsOutward(mesh));
}

}  // namespace
}  // namespace coons::surfaces
