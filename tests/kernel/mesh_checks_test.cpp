#include "coons/kernel/mesh_checks.h"

#include <gtest/gtest.h>

#include "kernel/test_meshes.h"

namespace coons::kernel {
namespace {

TEST(MeshChecks, CubeIsValid) {
  MeshReport r = CheckMesh(test::Box());
  EXPECT_TRUE(r.Valid()) << r.Summary();
  EXPECT_EQ(r.Summary(), "valid");
  EXPECT_TRUE(r.selfIntersectionsChecked);
  EXPECT_TRUE(IsClosed(test::Box()));
  EXPECT_TRUE(IsOutward(test::Box()));
}

TEST(MeshChecks, TorusIsValid) {
  MeshReport r = CheckMesh(test::SquareTorus());
  EXPECT_TRUE(r.Valid()) << r.Summary();
}

TEST(MeshChecks, MissingTriangleLeavesThreeBoundaryEdges) {
  Mesh m = test::Box();
  m.triangles.pop_back();
  MeshReport r = CheckMesh(m);
  EXPECT_FALSE(r.Closed());
  EXPECT_EQ(r.boundaryEdgeCount, 3u);
  EXPECT_FALSE(IsClosed(m));
  EXPECT_TRUE(r.Oriented());
}

TEST(MeshChecks, FlippedTriangleIsMisoriented) {
  Mesh m = test::Box();
  std::swap(m.triangles[0][1], m.triangles[0][2]);
  MeshReport r = CheckMesh(m);
  EXPECT_TRUE(r.Closed());
  EXPECT_FALSE(r.Oriented());
  EXPECT_EQ(r.misorientedEdgeCount, 3u);
  EXPECT_FALSE(IsConsistentlyOriented(m));
}

TEST(MeshChecks, InsideOutCubeIsNotOutward) {
  Mesh m = test::Box();
  m.Flip();
  MeshReport r = CheckMesh(m);
  EXPECT_TRUE(r.Closed());
  EXPECT_TRUE(r.Oriented());
  EXPECT_FALSE(r.Outward());
  EXPECT_FALSE(IsOutward(m));
  EXPECT_NE(r.Summary().find("inward"), std::string::npos);
}

TEST(MeshChecks, ThreeTrianglesOnAnEdgeAreNonManifold) {
  Mesh m = test::Box();
  // A fin: an extra triangle on edge 0-2 of the bottom face.
  m.positions.emplace_back(-1.0, 0.5, -1.0);
  m.triangles.push_back({0, 2, 8});
  MeshReport r = CheckMesh(m);
  EXPECT_EQ(r.nonManifoldEdgeCount, 1u);
  EXPECT_EQ(r.nonManifoldEdges[0], (Edge{0, 2}));
  EXPECT_FALSE(IsEdgeManifold(m));
}

TEST(MeshChecks, TwoCubesSharingACornerArePinched) {
  Mesh m = test::Box();
  Mesh other = test::Box(Vec3(1.0), Vec3(2.0));
  m.Append(other);
  // Weld the touching corner: vertex 7 of the first is (1,1,1), vertex 0 of the second.
  for (Triangle& t : m.triangles)
    for (auto& v : t)
      if (v == 8) v = 7;
  MeshReport r = CheckMesh(m);
  EXPECT_TRUE(r.Closed());
  EXPECT_EQ(r.nonManifoldVertexCount, 1u);
  EXPECT_EQ(r.nonManifoldVertices[0], 7u);
  EXPECT_FALSE(IsVertexManifold(m));
  EXPECT_EQ(r.unreferencedVertexCount, 1u);
}

TEST(MeshChecks, DegenerateTriangles) {
  Mesh m = test::Box();
  m.positions.emplace_back(0.5, 0.0, 0.0);
  m.triangles.push_back({0, 1, 8});  // collinear
  m.triangles.push_back({3, 3, 4});  // repeated index
  MeshReport r = CheckMesh(m);
  EXPECT_EQ(r.degenerateCount, 2u);
  EXPECT_EQ(r.degenerateTriangles[0], 12u);
  EXPECT_EQ(r.degenerateTriangles[1], 13u);
}

TEST(MeshChecks, PartsTouchingAtCoincidentVerticesAreValid) {
  // Each cube keeps its own copies of the touching vertices, as booleans leave touching
  // parts: along an edge (2 positions shared, 4 vertices) and at a corner (1 position, 2).
  Mesh edge = test::Box();
  edge.Append(test::Box(Vec3(1, 1, 0), Vec3(2, 2, 1)));
  MeshReport r = CheckMesh(edge);
  EXPECT_EQ(r.selfIntersectionCount, 0u);
  EXPECT_EQ(r.coincidentVertexCount, 4u);
  EXPECT_TRUE(r.Valid()) << r.Summary();
  Mesh corner = test::Box();
  corner.Append(test::Box(Vec3(1.0), Vec3(2.0)));
  r = CheckMesh(corner);
  EXPECT_EQ(r.coincidentVertexCount, 2u);
  EXPECT_TRUE(r.Valid()) << r.Summary();
  EXPECT_EQ(CheckMesh(test::Box()).coincidentVertexCount, 0u);
}

TEST(MeshChecks, CoincidentVerticesDoNotHideOverlaps) {
  // Touching along a whole face is an overlap of coplanar triangles, not a contact.
  Mesh face = test::Box();
  face.Append(test::Box(Vec3(1, 0, 0), Vec3(2, 1, 1)));
  EXPECT_GT(CheckMesh(face).selfIntersectionCount, 0u);
  // An edge contact where the second cube also crosses into the first.
  Mesh crossing = test::Box();
  Mesh other = test::Box(Vec3(1, 1, 0), Vec3(2, 2, 1));
  other.positions[0] = Vec3(0.5, 0.5, 0.0);  // its corner (1,1,0) pulled into the first cube
  crossing.Append(other);
  EXPECT_GT(CheckMesh(crossing).selfIntersectionCount, 0u);
}

TEST(MeshChecks, InterpenetratingCubesSelfIntersect) {
  Mesh m = test::Box();
  m.Append(test::Box(Vec3(0.5), Vec3(1.5)));
  MeshReport r = CheckMesh(m);
  EXPECT_TRUE(r.Closed());
  EXPECT_GT(r.selfIntersectionCount, 0u);
  EXPECT_FALSE(r.Valid());
  // Every reported pair mixes the two cubes (0-11 and 12-23).
  for (auto [a, b] : r.selfIntersections) {
    EXPECT_LT(a, 12u);
    EXPECT_GE(b, 12u);
  }
}

TEST(MeshChecks, CandidateMaskRestrictsTheSelfIntersectionTest) {
  Mesh m = test::Box();
  m.Append(test::Box(Vec3(0.5), Vec3(1.5)));
  m.Append(test::Box(Vec3(0.25), Vec3(0.75)));  // triangles 24-35, inside the first cube
  std::size_t full = 0;
  auto all = FindSelfIntersections(m, 1000, &full);
  ASSERT_GT(full, 0u);
  // Marking one triangle finds exactly the full test's pairs that contain it.
  for (std::size_t t : {0u, 13u, 30u}) {
    std::vector<std::uint8_t> mask(m.triangles.size(), 0);
    mask[t] = 1;
    std::size_t count = 99;
    auto pairs = FindSelfIntersections(m, mask, 1000, &count);
    std::vector<std::pair<std::size_t, std::size_t>> expected;
    for (auto p : all)
      if (p.first == t || p.second == t) expected.push_back(p);
    EXPECT_EQ(pairs, expected) << "triangle " << t;
    EXPECT_EQ(count, expected.size());
  }
  // Marking every triangle of the second and third cubes finds every pair (each involves
  // one of them), each once; marking none finds none.
  std::vector<std::uint8_t> mask(m.triangles.size(), 0);
  for (std::size_t t = 12; t < m.triangles.size(); ++t) mask[t] = 1;
  std::size_t count = 0;
  EXPECT_EQ(FindSelfIntersections(m, mask, 1000, &count), all);
  EXPECT_EQ(count, full);
  std::fill(mask.begin(), mask.end(), 0);
  EXPECT_TRUE(FindSelfIntersections(m, mask, 1000, &count).empty());
  EXPECT_EQ(count, 0u);
  // Through CheckMesh; a mask of the wrong size is ignored.
  MeshCheckOptions o;
  o.selfIntersectionCandidates = mask;
  EXPECT_EQ(CheckMesh(m, o).selfIntersectionCount, 0u);
  o.selfIntersectionCandidates.resize(3, 1);
  EXPECT_EQ(CheckMesh(m, o).selfIntersectionCount, full);
}

TEST(MeshChecks, TouchingAlongSharedEdgesIsNotAnIntersection) {
  // Adjacent triangles share edges and vertices but do not intersect.
  std::size_t count = 99;
  FindSelfIntersections(test::SquareTorus(), 16, &count);
  EXPECT_EQ(count, 0u);
}

TEST(MeshChecks, FoldedCoplanarNeighboursIntersect) {
  // Two triangles sharing an edge, folded flat onto each other.
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.2, 0.5, 0}};
  m.triangles = {{0, 1, 2}, {1, 0, 3}};
  std::size_t count = 0;
  FindSelfIntersections(m, 16, &count);
  EXPECT_EQ(count, 1u);
  // Unfolded (the fourth point on the other side), they only share the edge.
  m.positions[3] = {0.5, -0.5, 0};
  FindSelfIntersections(m, 16, &count);
  EXPECT_EQ(count, 0u);
}

TEST(MeshChecks, TrianglesSharingOneVertexThatCross) {
  Mesh m;
  m.positions = {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}, {1, 1, -1}, {0.5, 0.5, 1}};
  m.triangles = {{0, 1, 2}, {0, 3, 4}};  // second pierces the first away from vertex 0
  std::size_t count = 0;
  FindSelfIntersections(m, 16, &count);
  EXPECT_EQ(count, 1u);
  m.positions[3] = {-1, -1, -1};
  m.positions[4] = {-1, -0.5, 1};  // now it only touches at vertex 0
  FindSelfIntersections(m, 16, &count);
  EXPECT_EQ(count, 0u);
}

}  // namespace
}  // namespace coons::kernel

namespace coons::kernel {
namespace {

TEST(MeshChecks, EmptyMeshIsTheValidEmptySolid) {
  MeshReport r = CheckMesh(Mesh{});
  EXPECT_TRUE(r.Valid()) << r.Summary();
  EXPECT_EQ(r.triangleCount, 0u);
}

}  // namespace
}  // namespace coons::kernel
