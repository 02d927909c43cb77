#include "coons/kernel/weld.h"

#include <gtest/gtest.h>

#include "coons/kernel/mesh_checks.h"
#include "kernel/test_meshes.h"

namespace coons::kernel {
namespace {

// The cube as a triangle soup: every triangle with its own three vertices.
Mesh Soup(const Mesh& m, double jitter) {
  Mesh s;
  std::uint32_t k = 0;
  for (const Triangle& t : m.triangles) {
    for (int i = 0; i < 3; ++i) s.positions.push_back(m.positions[t[i]] + Vec3(jitter * (i - 1.0)));
    s.triangles.push_back({k, k + 1, k + 2});
    s.sourceIds.push_back(k / 3);
    k += 3;
  }
  return s;
}

TEST(Weld, ExactDuplicatesMergeToAClosedCube) {
  Mesh soup = Soup(test::Box(), 0.0);
  EXPECT_FALSE(IsClosed(soup));
  auto welded = WeldVertices(soup);
  ASSERT_TRUE(welded.ok());
  EXPECT_EQ(welded->VertexCount(), 8u);
  EXPECT_EQ(welded->TriangleCount(), 12u);
  EXPECT_TRUE(CheckMesh(*welded).Valid());
  EXPECT_EQ(welded->sourceIds[5], 5u);  // ids follow their triangles
}

TEST(Weld, ToleranceMergesNearbyButNotDistantVertices) {
  Mesh soup = Soup(test::Box(), 1e-7);
  auto exact = WeldVertices(soup);
  ASSERT_TRUE(exact.ok());
  EXPECT_GT(exact->VertexCount(), 8u);
  WeldOptions opts;
  opts.tolerance = 1e-5;
  auto loose = WeldVertices(soup, opts);
  ASSERT_TRUE(loose.ok());
  EXPECT_EQ(loose->VertexCount(), 8u);
  EXPECT_TRUE(IsClosed(*loose));
}

TEST(Weld, CollapsedTrianglesAreDropped) {
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {1e-9, 0, 0}, {0, 1, 0}};
  m.triangles = {{0, 1, 3}, {0, 2, 3}};
  WeldOptions opts;
  opts.tolerance = 1e-6;
  auto w = WeldVertices(m, opts);
  ASSERT_TRUE(w.ok());
  EXPECT_EQ(w->TriangleCount(), 1u);
  EXPECT_EQ(w->VertexCount(), 3u);
}

TEST(Weld, RejectsBadTolerance) {
  WeldOptions opts;
  opts.tolerance = -1.0;
  auto w = WeldVertices(test::Box(), opts);
  ASSERT_FALSE(w.ok());
  EXPECT_EQ(w.error().code(), ErrorCode::kInvalidArgument);
  EXPECT_NE(w.error().message().find("got -1"), std::string::npos);
  opts.tolerance = NAN;
  EXPECT_FALSE(WeldVertices(test::Box(), opts).ok());
}

TEST(Weld, RejectsOutOfRangeIndices) {
  Mesh m = test::Box();
  m.triangles.push_back({0, 1, 99});
  EXPECT_FALSE(WeldVertices(m).ok());
}

}  // namespace
}  // namespace coons::kernel
