// The exact engine on touching, coplanar and nearly coplanar input: every case asserts the
// topology and the measures of the result.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "coons/csg/evaluate.h"
#include "coons/kernel/mesh_checks.h"
#include "coons/kernel/mesh_measures.h"
#include "coons/tessellate/primitives.h"
#include "csg/cube_fuzz.h"

namespace coons::csg {
namespace {

using kernel::Mesh;
using kernel::Vec3;

Mesh Eval(const NodePtr& tree) {
  auto m = Evaluate(tree);
  EXPECT_TRUE(m.ok()) << m.error().ToString();
  return m.ok() ? m->mesh : Mesh{};
}

kernel::MeshReport Check(const Mesh& m) { return kernel::CheckMesh(m); }

TEST(Degenerate, SolidMinusItselfIsEmpty) {
  NodePtr cube = Cube({1, 1, 1});
  EXPECT_TRUE(Eval(Difference({cube, cube})).Empty());
  NodePtr sphere = Sphere(1.0, {24, 12, 2});
  EXPECT_TRUE(Eval(Difference({sphere, sphere})).Empty());
  EXPECT_TRUE(
      Eval(Difference({Rotate({10, 20, 30}, {sphere}), Rotate({10, 20, 30}, {sphere})})).Empty());
}

TEST(Degenerate, SolidMinusPerturbedCopy) {
  // The cube with its (1,1,1) corner pushed out by 1e-9 contains the cube.
  Mesh cube = *tessellate::CubeMesh({{1, 1, 1}, false});
  Mesh bumped = cube;
  for (Vec3& p : bumped.positions)
    if (p == Vec3(1.0)) p += Vec3(1e-9);
  NodePtr a = FromMesh(std::make_shared<const Mesh>(cube), "cube");
  NodePtr b = FromMesh(std::make_shared<const Mesh>(bumped), "bumped");
  EXPECT_TRUE(Eval(Difference({a, b})).Empty());
  Mesh sliver = Eval(Difference({b, a}));
  const double expected = kernel::SignedVolume(bumped) - 1.0;  // the bump alone
  EXPECT_GT(expected, 0.0);
  EXPECT_NEAR(kernel::SignedVolume(sliver), expected, 1e-3 * expected);
  EXPECT_TRUE(Check(sliver).Closed());
  EXPECT_TRUE(Check(sliver).Oriented());
}

TEST(Degenerate, CubesTouchingFaceToFaceUniteIntoOneBox) {
  NodePtr cube = Cube({1, 1, 1});
  Mesh m = Eval(Union({cube, Translate({1, 0, 0}, {cube})}));
  EXPECT_EQ(kernel::ConnectedComponents(m), 1u);
  EXPECT_NEAR(kernel::SignedVolume(m), 2.0, 1e-12);
  EXPECT_NEAR(kernel::SurfaceArea(m), 10.0, 1e-12);
  EXPECT_EQ(m.VertexCount(), 8u);  // the seam vertices on straight lines are gone
  EXPECT_EQ(m.TriangleCount(), 12u);
  EXPECT_TRUE(Check(m).Valid()) << Check(m).Summary();
}

TEST(Degenerate, CubesTouchingAlongAnEdgeStayTwoComponents) {
  NodePtr cube = Cube({1, 1, 1});
  Mesh m = Eval(Union({cube, Translate({1, 1, 0}, {cube})}));
  EXPECT_EQ(kernel::ConnectedComponents(m), 2u);
  EXPECT_NEAR(kernel::SignedVolume(m), 2.0, 1e-12);
  kernel::MeshReport r = Check(m);
  // The shared edge is duplicated: the result is 2-manifold, two closed parts that touch
  // (two positions held twice), which is a contact, not an intersection: fully valid.
  EXPECT_TRUE(r.Valid()) << r.Summary();
  EXPECT_TRUE(r.EdgeManifold());
  EXPECT_EQ(r.coincidentVertexCount, 4u);
  EXPECT_EQ(kernel::Genus(m), 0);
}

TEST(Degenerate, CubesTouchingAtACornerStayTwoComponents) {
  NodePtr cube = Cube({1, 1, 1});
  Mesh m = Eval(Union({cube, Translate({1, 1, 1}, {cube})}));
  EXPECT_EQ(kernel::ConnectedComponents(m), 2u);
  EXPECT_NEAR(kernel::SignedVolume(m), 2.0, 1e-12);
  kernel::MeshReport r = Check(m);
  EXPECT_TRUE(r.Valid()) << r.Summary();
  EXPECT_EQ(r.coincidentVertexCount, 2u);
}

TEST(Degenerate, CylinderMinusScaledRotatedCopyWithCoplanarCaps) {
  NodePtr cyl = Cylinder(2, 1, 1, false, {8, 12, 2});
  Mesh m = Eval(Difference({cyl, Rotate({0, 0, 185}, {Scale({0.8, 0.8, 1}, {cyl})})}));
  EXPECT_EQ(kernel::Genus(m), 1);
  EXPECT_EQ(m.VertexCount(), 32u);
  EXPECT_EQ(m.TriangleCount(), 64u);
  const double octagon = 2.0 * std::sqrt(2.0);  // area of the unit-circumradius octagon
  EXPECT_NEAR(kernel::SignedVolume(m), 2.0 * octagon * (1.0 - 0.64), 1e-12);
  EXPECT_TRUE(Check(m).Valid()) << Check(m).Summary();
}

TEST(Degenerate, NearlyCoplanarTetrahedraObeyInclusionExclusion) {
  std::vector<Vec3> pts = {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}, {0, 0, 2}};
  std::vector<std::vector<std::uint32_t>> faces = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};
  NodePtr t = Polyhedron(pts, faces);
  NodePtr r = Rotate({0.001, -0.0847, 0.0559}, {t});
  NodePtr s = Translate({1e-7, 0, 0}, {t});
  const double vt = 8.0 / 6.0;
  Mesh u = Eval(Union({t, r, s}));
  Mesh i = Eval(Intersection({t, r, s}));
  Mesh d = Eval(Difference({t, r}));
  Mesh tr = Eval(Intersection({t, r}));
  for (const Mesh* m : {&u, &i, &d, &tr}) {
    kernel::MeshReport rep = Check(*m);
    EXPECT_TRUE(rep.Closed() && rep.Oriented() && rep.EdgeManifold()) << rep.Summary();
  }
  EXPECT_NEAR(kernel::SignedVolume(d) + kernel::SignedVolume(tr), vt, 1e-9 * vt);
  EXPECT_GT(kernel::SignedVolume(u), vt);
  EXPECT_LT(kernel::SignedVolume(i), vt);
  EXPECT_LT(kernel::SignedVolume(u), vt * 1.01);
}

TEST(Degenerate, GridOfCoplanarCubesMergesIntoOneBox) {
  NodePtr cube = Cube({1, 1, 1});
  std::vector<NodePtr> cells;
  for (int x = 0; x < 3; ++x)
    for (int y = 0; y < 3; ++y)
      for (int z = 0; z < 3; ++z) cells.push_back(Translate({x, y, z}, {cube}));
  Mesh m = Eval(Union(cells));
  EXPECT_NEAR(kernel::SignedVolume(m), 27.0, 1e-12);
  EXPECT_EQ(m.VertexCount(), 8u);
  EXPECT_EQ(m.TriangleCount(), 12u);
  EXPECT_TRUE(Check(m).Valid()) << Check(m).Summary();
}

TEST(Degenerate, RandomCubeFuzzShort) {
  // The long version (100 operations, several seeds) is bench/fuzz/bench_csg_fuzz.
  std::string failure = test::FuzzCubes(12, 20261213);
  EXPECT_EQ(failure, "");
}

TEST(Degenerate, NearCoplanarCubeFuzzShort) {
  // Cubes under the symmetry rotations, composed in doubles: faces that coincide up to the
  // last bits at every step (without snapping, these fail at steps 2, 7 and 10).
  // bench_csg_fuzz ... coplanar is the long run (10 seeds x 100 steps pass).
  EXPECT_EQ(test::FuzzCubes(40, 1000, 20000, test::FuzzMode::kNearCoplanar), "");
  EXPECT_EQ(test::FuzzCubes(40, 1001, 20000, test::FuzzMode::kNearCoplanar), "");
  // Step 91 of this seed needs a Nef polyhedron with a pocket of empty space enclosed where
  // parts touch, and a facet of it that is not a quadrilateral, converted to a mesh: CGAL's
  // own conversion emitted the pocket's faces twice, triangulated differently.
  EXPECT_EQ(test::FuzzCubes(92, 1009, 20000, test::FuzzMode::kNearCoplanar), "");
}

TEST(Degenerate, TiltedNearCoplanarCubeFuzzShort) {
  // The same cubes under one more, generic, rotation: no face is near an axis, so only the
  // engine's near-coplanar snapping handles the noise. The accumulated solid soon has parts
  // touching along edges and is held as a Nef polyhedron; these seeds failed at steps 7, 11
  // and 12 before Nef operands were snapped too (through their boundary meshes).
  EXPECT_EQ(test::FuzzCubes(20, 1006, 20000, test::FuzzMode::kNearCoplanarTilted), "");
  EXPECT_EQ(test::FuzzCubes(20, 1009, 20000, test::FuzzMode::kNearCoplanarTilted), "");
  EXPECT_EQ(test::FuzzCubes(20, 1000, 20000, test::FuzzMode::kNearCoplanarTilted), "");
}

}  // namespace
}  // namespace coons::csg

namespace coons::csg {
namespace {

TEST(Degenerate, PlatesTouchingAlongAnEdgeBesideAFaceContact) {
  // OpenSCAD's highlight-modifier2 base: a floor plate and two walls that meet the floor
  // face to face and each other only along a vertical edge. The edge is split geometrically
  // (each wall keeps its own copy), so the result is a closed 2-manifold.
  Mesh m = Eval(Union({Translate({-30, -10, -10}, {Cube({70, 50, 2})}),
                       Translate({40, -10, -10}, {Cube({2, 50, 30})}),
                       Translate({-30, 40, -10}, {Cube({70, 2, 30})})}));
  EXPECT_NEAR(kernel::SignedVolume(m), 70 * 50 * 2 + 2 * 50 * 30 + 70 * 2 * 30, 1e-9);
  kernel::MeshReport r = Check(m);
  EXPECT_TRUE(r.Valid()) << r.Summary();
  EXPECT_TRUE(r.EdgeManifold());
  EXPECT_GT(r.coincidentVertexCount, 0u);  // the split edge
  EXPECT_EQ(kernel::ConnectedComponents(m), 1u);
}

TEST(Degenerate, CubesEnclosingAPocketThroughEdgeContacts) {
  // The six face neighbours of a cell in a 3x3x3 grid: each touches four of the others along
  // an edge, and together they close off the middle cell, a pocket of empty space that meets
  // the outside only along edges (a bounded empty volume of the Nef polyhedron, whose
  // boundary CGAL's own Nef-to-soup conversion emits a second time). Expected: six unit
  // cubes, each its own closed component touching the others along edges.
  std::vector<NodePtr> cubes;
  for (int axis = 0; axis < 3; ++axis)
    for (int side : {-1, 1}) {
      Vec3 at(0.0);
      at[axis] = side;
      cubes.push_back(Translate(at, {Cube({1, 1, 1}, true)}));
    }
  Mesh m = Eval(Union(cubes));
  kernel::MeshReport r = Check(m);
  EXPECT_TRUE(r.Valid()) << r.Summary();
  EXPECT_DOUBLE_EQ(kernel::SignedVolume(m), 6.0);
  EXPECT_EQ(m.TriangleCount(), 72u);
  EXPECT_EQ(m.positions.size(), 48u);
  EXPECT_EQ(kernel::ConnectedComponents(m), 6u);
}

}  // namespace
}  // namespace coons::csg
