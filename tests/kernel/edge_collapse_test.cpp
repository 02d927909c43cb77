#include "coons/kernel/edge_collapse.h"

#include <gtest/gtest.h>

#include "coons/kernel/mesh_checks.h"
#include "coons/kernel/mesh_measures.h"
#include "kernel/test_meshes.h"

namespace coons::kernel {
namespace {

// The unit cube whose bottom triangle (0,2,3) is fanned around a vertex e 1e-14 from corner 0:
// the needles (0,2,e) and (3,0,e) collapse with the edge 0-e, which gives the cube back.
TEST(EdgeCollapse, ShortEdgesCollapse) {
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

TEST(EdgeCollapse, CollapsedFinsGoAndTouchingPartsStay) {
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

}  // namespace
}  // namespace coons::kernel
