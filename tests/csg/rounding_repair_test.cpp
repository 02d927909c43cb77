#include "rounding_repair.h"

#include <gtest/gtest.h>

#include <array>

#include "coons/kernel/mesh_checks.h"
#include "coons/kernel/mesh_measures.h"
#include "kernel/test_meshes.h"

namespace coons::csg {
namespace {

using kernel::CheckMesh;
using kernel::Mesh;
using kernel::MeshReport;
using kernel::Triangle;
using kernel::Vec3;

// The unit cube whose bottom triangle (0,2,3) is split at the midpoint m of its diagonal 0-3
// into (0,2,m) and (m,2,3), with the zero-area cap (0,m,3) closing the gap against (0,3,1):
// what rounding leaves when a vertex lands on an edge. Flipping the cap's long edge 0-3 with
// (0,3,1) removes it.
TEST(RoundingRepair, CapTriangleIsFlippedAway) {
  Mesh m = test::Box();
  m.positions.push_back(0.5 * (m.positions[0] + m.positions[3]));
  const std::uint32_t mid = 8;
  m.triangles[0] = {0, 2, mid};
  m.triangles.push_back({mid, 2, 3});
  m.triangles.push_back({0, mid, 3});  // the cap: collinear, covers nothing
  MeshReport before = CheckMesh(m);
  ASSERT_TRUE(before.Closed());
  ASSERT_EQ(before.degenerateCount, 1u);
  EXPECT_EQ(FlipCapTriangles(m), 1u);
  MeshReport after = CheckMesh(m);
  EXPECT_TRUE(after.Valid()) << after.Summary();
  EXPECT_DOUBLE_EQ(SignedVolume(m), 1.0);
  EXPECT_DOUBLE_EQ(SurfaceArea(m), 6.0);
}

TEST(RoundingRepair, ValidMeshIsLeftAlone) {
  Mesh m = test::Box();
  EXPECT_EQ(FlipCapTriangles(m), 0u);
  EXPECT_EQ(m.triangles, test::Box().triangles);
}

TEST(RoundingRepair, FlatCapTipsGo) {
  // A tetrahedron whose bottom face (B, C, D) is held as three triangles around a tip A on
  // the line B-C beyond C: the zero-area cap (A, B, C), its neighbour (B, A, D) and
  // (A, C, D), folded back onto it. Flipping the cap's long edge A-B would double the edge
  // C-D; the tip bounds nothing, and the three triangles become (B, C, D) again.
  Mesh m;
  m.positions = {{0, 0, 0}, {0, 2, 0}, {2, 0, 0}, {0, 0, 2}, {0, 3, 0}};  // B, C, D, apex, A
  m.triangles = {{4, 0, 1}, {0, 4, 2}, {4, 1, 2}, {0, 2, 3}, {0, 3, 1}, {1, 3, 2}};
  m.sourceIds = {7, 8, 9, 1, 2, 3};
  MeshReport before = CheckMesh(m);
  ASSERT_TRUE(before.Closed() && before.Oriented());
  ASSERT_EQ(before.degenerateCount, 1u);
  Mesh flipped = m;
  EXPECT_EQ(FlipCapTriangles(flipped), 0u);  // the flip is refused
  EXPECT_EQ(RemoveFlatCapTips(m), 1u);
  EXPECT_EQ(m.TriangleCount(), 4u);
  EXPECT_TRUE(CheckMesh(m).Valid()) << CheckMesh(m).Summary();
  EXPECT_DOUBLE_EQ(SignedVolume(m), 8.0 / 6.0);
  EXPECT_EQ(m.sourceIds[0], 8u);  // the bottom takes the neighbour's source
}

// Appends the tetrahedron on four of `m`'s vertices, each face turned away from the vertex
// opposite it.
void AddTetrahedron(Mesh& m, std::array<std::uint32_t, 4> v) {
  for (int skip = 0; skip < 4; ++skip) {
    Triangle t;
    int k = 0;
    for (int i = 0; i < 4; ++i)
      if (i != skip) t[k++] = v[i];
    const Vec3 n =
        glm::cross(m.positions[t[1]] - m.positions[t[0]], m.positions[t[2]] - m.positions[t[0]]);
    if (glm::dot(n, m.positions[v[skip]] - m.positions[t[0]]) > 0) std::swap(t[1], t[2]);
    m.triangles.push_back(t);
  }
}

TEST(RoundingRepair, CapsWhoseFlipDoublesAnEdgeFlipAndPartTheSheets) {
  // Tetrahedron P (a, b, d, e) with its top (a, b, d) in z = 0 and its side (b, a, e) split
  // at c, the midpoint of a-b, closed by the zero-area cap (b, a, c). Tetrahedron Q stands on
  // the segment c-d above P's top and shares P's vertices c and d. Flipping the cap's edge
  // a-b would give P the edge c-d that Q has: FlipCapTriangles refuses. FlipCapsApart flips
  // it and gives Q its own copies of c and d: two solids touching along c-d.
  Mesh m;
  m.positions = {{0, 0, 0}, {2, 0, 0},   {1, 2, 0},  {1, 0.7, -1},  // a b d e
                 {1, 0, 0}, {0.5, 1, 1}, {1.5, 1, 1}};              // c f g
  const std::uint32_t a = 0, b = 1, d = 2, e = 3, c = 4, f = 5, g = 6;
  m.triangles = {{a, b, d}, {b, a, c}, {b, c, e}, {c, a, e}};
  Mesh p;  // P's other two faces, oriented as a tetrahedron's
  p.positions = m.positions;
  AddTetrahedron(p, {a, b, d, e});
  for (const Triangle& t : p.triangles) {
    const bool top = t[0] != e && t[1] != e && t[2] != e;
    const bool side =
        (t[0] == a || t[1] == a || t[2] == a) && (t[0] == b || t[1] == b || t[2] == b);
    if (!top && !side) m.triangles.push_back(t);
  }
  AddTetrahedron(m, {c, d, f, g});
  m.sourceIds.assign(m.triangles.size(), 0);
  const MeshReport before = CheckMesh(m);
  ASSERT_TRUE(before.Closed() && before.Oriented()) << before.Summary();
  ASSERT_EQ(before.degenerateCount, 1u);
  Mesh plain = m;
  EXPECT_EQ(FlipCapTriangles(plain), 0u);
  EXPECT_EQ(RemoveFlatCapTips(plain), 0u);
  EXPECT_EQ(FlipCapsApart(m), 1u);
  const MeshReport after = CheckMesh(m);
  EXPECT_TRUE(after.Valid()) << after.Summary();
  EXPECT_EQ(m.TriangleCount(), 10u);
  EXPECT_EQ(m.positions.size(), 9u);  // c and d copied
  EXPECT_EQ(ConnectedComponents(m), 2u);
  EXPECT_NEAR(SignedVolume(m), 2.0 / 3.0 + 1.0 / 3.0, 1e-15);
}

}  // namespace
}  // namespace coons::csg
