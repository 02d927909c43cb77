// Coplanar face merging after each exact boolean: the merged triangulations of chains of
// operations on boxes, whose planar faces corefinement cuts again and again, have known
// triangle counts and exact volumes.
#include <gtest/gtest.h>

#include <cmath>

#include "coons/csg/evaluate.h"
#include "coons/kernel/mesh_checks.h"
#include "coons/kernel/mesh_measures.h"
#include "csg/menger_sponge.h"

namespace coons::csg {
namespace {

using kernel::Vec3;

void ExpectValid(const kernel::Mesh& m) {
  kernel::MeshReport r = kernel::CheckMesh(m);
  EXPECT_TRUE(r.Valid()) << r.Summary();
}

TEST(CoplanarMerge, MengerSpongesComeOutWithMergedFaces) {
  // Every face of the sponge is a square ring or a square: level 1 has 96 triangles after
  // merging (manifold-3d, which does not merge, gives the same), level 2 1296.
  const int expected[] = {0, 96, 1296};
  for (int level : {1, 2}) {
    auto model = Evaluate(test::MengerSponge(level));
    ASSERT_TRUE(model.ok()) << model.error().ToString();
    EXPECT_EQ(model->mesh.TriangleCount(), static_cast<std::size_t>(expected[level]));
    EXPECT_NEAR(kernel::SignedVolume(model->mesh), std::pow(20.0 / 27.0, level), 1e-12);
    ExpectValid(model->mesh);
  }
}

TEST(CoplanarMerge, RowOfCubesBecomesOneBox) {
  // Eight overlapping unit cubes in a row, united pairwise level by level: every union
  // cuts the faces merged by the one before; the result is one box of 12 triangles.
  std::vector<NodePtr> cubes;
  for (int i = 0; i < 8; ++i) cubes.push_back(Translate({0.5 * i, 0, 0}, {Cube(Vec3(1.0))}));
  auto model = Evaluate(Union(std::move(cubes)));
  ASSERT_TRUE(model.ok()) << model.error().ToString();
  EXPECT_EQ(model->mesh.TriangleCount(), 12u);
  EXPECT_NEAR(kernel::SignedVolume(model->mesh), 4.5, 1e-12);
  ExpectValid(model->mesh);
}

TEST(CoplanarMerge, ChainOfDifferencesKeepsMergedFacesExact) {
  // A plate with a grid of square holes cut one subtree at a time, then united with a
  // second plate on top: the holes' walls and the plates' faces stay merged.
  std::vector<NodePtr> holes;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      holes.push_back(Translate({1.0 + 2 * i, 1.0 + 2 * j, -1}, {Cube(Vec3(1, 1, 3))}));
  NodePtr plate = Difference({Cube(Vec3(7, 7, 1)), Union(std::move(holes))});
  NodePtr top = Translate({0, 0, 1}, {Cube(Vec3(7, 7, 1))});
  auto model = Evaluate(Union({plate, top}));
  ASSERT_TRUE(model.ok()) << model.error().ToString();
  EXPECT_NEAR(kernel::SignedVolume(model->mesh), 2 * 49.0 - 9.0, 1e-12);
  ExpectValid(model->mesh);
  kernel::MeshMeasures mm = kernel::Measure(model->mesh);
  EXPECT_EQ(mm.components, 1u);
  // Nine blind holes: no handle, one component of genus 0. Faces: the top (2 triangles),
  // the plate's four sides (8), and the bottom with nine square holes, each hole a box of
  // four walls and a ceiling (8 + 2 triangles); the bottom ring with 9 holes of 4 vertices
  // is triangulated with 4 + 36 + 2 * 9 - 2 = 56 triangles.
  EXPECT_EQ(mm.genus, 0);
  EXPECT_EQ(model->mesh.TriangleCount(), 2u + 8u + 9u * 10u + 56u);
}

}  // namespace
}  // namespace coons::csg
