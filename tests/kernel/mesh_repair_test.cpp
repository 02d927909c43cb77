#include "coons/kernel/mesh_repair.h"

#include <gtest/gtest.h>

#include "coons/kernel/mesh_checks.h"
#include "coons/kernel/mesh_measures.h"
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

}  // namespace
}  // namespace coons::kernel
