#include "coons/kernel/mesh_repair.h"

#include <gtest/gtest.h>

#include <array>

#include "coons/kernel/mesh_checks.h"
#include "coons/kernel/mesh_measures.h"
#include "coons/kernel/transform.h"
#include "kernel/test_meshes.h"

namespace coons::kernel {
namespace {

// The unit cube whose bottom triangle (0,2,3) is split at the midpoint m of its diagonal 0-3
// into (0,2,m) and (m,2,3), with the zero-area cap (0,m,3) closing the gap against (0,3,1):
// what rounding leaves when a vertex lands on an edge. Flipping the cap's long edge 0-3 with
// (0,3,1) removes it.
TEST(MeshRepair, CapTriangleIsFlippedAway) {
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

TEST(MeshRepair, ValidMeshIsLeftAlone) {
  Mesh m = test::Box();
  EXPECT_EQ(FlipCapTriangles(m), 0u);
  EXPECT_EQ(m.triangles, test::Box().triangles);
}

// The unit cube whose bottom triangle (0,2,3) is fanned around a vertex e 1e-14 from corner 0:
// the needles (0,2,e) and (3,0,e) collapse with the edge 0-e, which gives the cube back.
TEST(MeshRepair, ShortEdgesCollapse) {
  Mesh m = test::Box();
  m.positions.push_back(m.positions[0] + Vec3(1e-14, 2e-14, 0.0));
  const std::uint32_t e = 8;
  m.triangles[0] = {0, 2, e};
  m.triangles.push_back({2, 3, e});
  m.triangles.push_back({3, 0, e});
  m.SetSourceId(7);
  ASSERT_GT(CheckMesh(m).degenerateCount, 0u);
  EXPECT_EQ(CollapseShortEdges(m, 1e-12), 2u);
  MeshReport after = CheckMesh(m);
  EXPECT_TRUE(after.Valid()) << after.Summary();
  EXPECT_EQ(m.positions.size(), 8u);  // e is gone, the corner kept its place
  EXPECT_EQ(m.positions[0], Vec3(0.0));
  EXPECT_EQ(m.sourceIds, std::vector<std::uint32_t>(12, 7));
  EXPECT_DOUBLE_EQ(SignedVolume(m), 1.0);
}

TEST(MeshRepair, CollapsedFinsGoAndTouchingPartsStay) {
  // A cube with a flap on its edge 4-5: a thin pocket out to two tips 1e-14 apart (8, 9),
  // closed along its rim. The tips collapse into one; the pocket's two rim triangles go, and
  // its two sides are left on the same three vertices with opposite orientations: a fin of
  // no volume, removed as a pair.
  Mesh fin = test::Box();
  fin.positions.push_back({0.5, -1.0, 1.0});
  fin.positions.push_back({0.5, -1.0, 1.0 + 1e-14});
  fin.triangles.push_back({4, 5, 8});
  fin.triangles.push_back({5, 9, 8});
  fin.triangles.push_back({5, 4, 9});
  fin.triangles.push_back({4, 8, 9});
  ASSERT_FALSE(CheckMesh(fin).EdgeManifold());
  EXPECT_EQ(CollapseShortEdges(fin, 1e-12), 4u);
  MeshReport r = CheckMesh(fin);
  EXPECT_TRUE(r.Valid()) << r.Summary();
  EXPECT_EQ(fin.triangles, test::Box().triangles);
  EXPECT_EQ(fin.positions.size(), 8u);
  // Two cubes touching along an edge, each with its own copies: no short edge joins them.
  Mesh touching = test::Box();
  touching.Append(test::Box(Vec3(1, 1, 0), Vec3(2, 2, 1)));
  EXPECT_EQ(CollapseShortEdges(touching, 1e-12), 0u);
  EXPECT_EQ(touching.positions.size(), 16u);
  EXPECT_TRUE(CheckMesh(touching).Valid());
}

TEST(MeshRepair, NearAxisFacesBecomeAxisAligned) {
  // A box turned 120 degrees about its diagonal in doubles: a permutation of the axes up to
  // the last bits. Afterwards every coordinate of every corner is exactly +-5 again.
  const Mesh box = test::Box(Vec3(-5.0), Vec3(5.0));
  Mesh turned = box.Transformed(Transform::RotateAxis(120, {1, 1, 1}));
  bool off = false;
  for (const Vec3& p : turned.positions)
    for (int k = 0; k < 3; ++k) off = off || std::abs(p[k]) != 5.0;
  ASSERT_TRUE(off);  // the turn did leave some coordinate an ulp off
  EXPECT_GT(SnapNearAxisFaces(turned, 1e-11), 0u);
  for (const Vec3& p : turned.positions)
    for (int k = 0; k < 3; ++k) EXPECT_EQ(std::abs(p[k]), 5.0) << p.x << " " << p.y << " " << p.z;
  EXPECT_TRUE(CheckMesh(turned).Valid());
  EXPECT_DOUBLE_EQ(SignedVolume(turned), 1000.0);
  // A generic turn, and an axis-aligned box, are left alone.
  Mesh generic = box.Transformed(Transform::RotateAxis(37, {1, 2, 3}));
  const Mesh before = generic;
  EXPECT_EQ(SnapNearAxisFaces(generic, 1e-11), 0u);
  EXPECT_EQ(generic.positions, before.positions);
  Mesh aligned = box;
  EXPECT_EQ(SnapNearAxisFaces(aligned, 1e-11), 0u);
}

TEST(MeshRepair, FlatCapTipsGo) {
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

TEST(MeshRepair, CapsWhoseFlipDoublesAnEdgeFlipAndPartTheSheets) {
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

TEST(MeshRepair, NearAxisFacesGoBackToTheDecimalsWritten) {
  // An off-centre box under two composed symmetry rotations in doubles: its faces come out
  // near 1.75, -0.25, 0 and so on, but a few ulps off (0 as 1e-16). Snapping must give back
  // exactly the decimal values, whichever vertex the noise hit, so that copies of one face
  // under different transforms agree.
  const Mesh box = test::Box(Vec3(0.25, -0.5, 0.0), Vec3(1.75, 1.0, 2.5));
  const Transform xf =
      Transform::RotateAxis(180, {1, 1, 0}) * Transform::RotateAxis(120, {1, 1, 1});
  Mesh turned = box.Transformed(xf);
  bool noisy = false;
  for (const Vec3& p : turned.positions)
    for (int k = 0; k < 3; ++k) noisy = noisy || std::abs(p[k] * 4 - std::round(p[k] * 4)) > 0;
  ASSERT_TRUE(noisy);  // some coordinate is off a multiple of 0.25
  EXPECT_GT(SnapNearAxisFaces(turned, 1e-11), 0u);
  for (const Vec3& p : turned.positions)
    for (int k = 0; k < 3; ++k) EXPECT_EQ(p[k] * 4, std::round(p[k] * 4)) << p[k];
  EXPECT_TRUE(CheckMesh(turned).Valid());
  EXPECT_DOUBLE_EQ(SignedVolume(turned), 1.5 * 1.5 * 2.5);
  // Decimals that doubles cannot hold stay as written: 0.1 and 0.3 are already the shortest.
  Mesh decimal = test::Box(Vec3(0.1, 0.3, -0.7), Vec3(1.1, 1.3, 0.3));
  const Mesh before = decimal;
  EXPECT_EQ(SnapNearAxisFaces(decimal, 1e-11), 0u);
  EXPECT_EQ(decimal.positions, before.positions);
  // Noise larger than the tolerance is not noise: a face 1e-10 off 2 stays where it is.
  Mesh offset = test::Box(Vec3(0.0), Vec3(2.0 + 1e-10, 1.0, 1.0));
  const Mesh offsetBefore = offset;
  EXPECT_EQ(SnapNearAxisFaces(offset, 1e-11), 0u);
  EXPECT_EQ(offset.positions, offsetBefore.positions);
}

}  // namespace
}  // namespace coons::kernel
