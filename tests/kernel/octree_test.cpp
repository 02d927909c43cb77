#include "coons/kernel/octree.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "coons/kernel/mesh_measures.h"
#include "kernel/test_meshes.h"

namespace coons::kernel {
namespace {

Mesh BoxMesh(const Vec3& lo, const Vec3& hi) { return test::Box(lo, hi); }

Mesh SphereMesh(double r, int slices, int stacks) { return test::PoleSphere(r, slices, stacks); }

TEST(OctreeTest, SphereMeshHelperIsOutward) {
  Mesh s = SphereMesh(1.0, 24, 12);
  EXPECT_GT(SignedVolume(s), 3.9);
  EXPECT_LT(SignedVolume(s), 4.0 / 3.0 * kPi);
}

TEST(OctreeTest, BuildRejectsBadInput) {
  auto empty = TriangleOctree::Build(Mesh{});
  ASSERT_FALSE(empty.ok());
  EXPECT_EQ(empty.error().code(), ErrorCode::kInvalidArgument);
  EXPECT_NE(empty.error().message().find("no triangles"), std::string::npos);

  Mesh nan = BoxMesh(Vec3(0), Vec3(1));
  nan.positions[5].y = std::nan("");
  auto r = TriangleOctree::Build(nan);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message().find("vertex 5"), std::string::npos) << r.error().message();

  Mesh inf = BoxMesh(Vec3(0), Vec3(1));
  inf.positions[2].z = INFINITY;
  EXPECT_FALSE(TriangleOctree::Build(inf).ok());

  Mesh bad = BoxMesh(Vec3(0), Vec3(1));
  bad.triangles[3][1] = 99;
  EXPECT_FALSE(TriangleOctree::Build(bad).ok());

  auto depth = TriangleOctree::Build(BoxMesh(Vec3(0), Vec3(1)), {.maxDepth = 21});
  ASSERT_FALSE(depth.ok());
  EXPECT_NE(depth.error().message().find("21"), std::string::npos);
  EXPECT_FALSE(TriangleOctree::Build(BoxMesh(Vec3(0), Vec3(1)), {.maxDepth = -1}).ok());
  EXPECT_FALSE(TriangleOctree::Build(BoxMesh(Vec3(0), Vec3(1)), {.maxTrianglesPerLeaf = 0}).ok());
}

TEST(OctreeTest, SubdividesAndKeepsEveryTriangle) {
  Mesh s = SphereMesh(1.0, 48, 24);
  auto tree = TriangleOctree::Build(s, {.maxDepth = 8, .maxTrianglesPerLeaf = 4});
  ASSERT_TRUE(tree.ok());
  EXPECT_GT(tree->Depth(), 2);
  EXPECT_GT(tree->LeafCount(), 64u);
  EXPECT_EQ(tree->TriangleCount(), s.TriangleCount());
  // A box around everything reports every triangle exactly once.
  AABB all = tree->Bounds();
  EXPECT_EQ(tree->TrianglesOverlapping(all).size(), s.TriangleCount());
  // A small box near the north pole reports exactly the triangles whose boxes overlap it.
  AABB small;
  small.Extend(Vec3(-0.05, -0.05, 0.95));
  small.Extend(Vec3(0.05, 0.05, 1.05));
  std::vector<std::size_t> expected;
  for (std::size_t t = 0; t < s.TriangleCount(); ++t) {
    AABB b;
    for (int k = 0; k < 3; ++k) b.Extend(s.positions[s.triangles[t][k]]);
    if (b.Overlaps(small)) expected.push_back(t);
  }
  EXPECT_EQ(tree->TrianglesOverlapping(small), expected);
  EXPECT_FALSE(expected.empty());
}

TEST(OctreeTest, ParityAndWindingAgreeOnSphere) {
  Mesh s = SphereMesh(1.0, 32, 16);
  auto tree = TriangleOctree::Build(s);
  ASSERT_TRUE(tree.ok());
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.3, 1.3);
  int inside = 0, outside = 0;
  for (int i = 0; i < 2000; ++i) {
    Vec3 p(u(rng), u(rng), u(rng));
    double r = glm::length(p);
    // Skip the shell between the inscribed polyhedron and the sphere, where the analytic
    // answer is not the mesh's.
    if (r > 0.97 && r < 1.01) continue;
    ParityResult pr = tree->InsideByParity(p);
    double w = tree->WindingNumber(p);
    bool expected = r < 0.97;
    EXPECT_EQ(pr.inside, expected) << p.x << " " << p.y << " " << p.z;
    EXPECT_NEAR(w, expected ? 1.0 : 0.0, 1e-9);
    EXPECT_EQ(pr.inside, tree->InsideByWinding(p));
    (expected ? inside : outside)++;
  }
  EXPECT_GT(inside, 300);
  EXPECT_GT(outside, 500);
}

TEST(OctreeTest, ParityRecastsOnEdgesAndVertices) {
  // Points on the axes of a cube centred at the origin: the first direction is generic, but
  // points aligned with the cube's diagonal edges are hit exactly on vertices and edges by
  // some rays; whatever happens, the answer must be right.
  Mesh box = BoxMesh(Vec3(-1), Vec3(1));
  auto tree = TriangleOctree::Build(box);
  ASSERT_TRUE(tree.ok());
  EXPECT_TRUE(tree->InsideByParity(Vec3(0)).inside);
  EXPECT_TRUE(tree->InsideByParity(Vec3(0.5, 0.5, 0.5)).inside);
  EXPECT_FALSE(tree->InsideByParity(Vec3(2, 2, 2)).inside);
  EXPECT_FALSE(tree->InsideByParity(Vec3(-3, 0, 0)).inside);
  // A ray origin that lies exactly on the plane of the face diagonal of the first direction:
  // choose a point whose first ray hits the vertex (1,1,1) exactly.
  const Vec3 d0 = glm::normalize(Vec3(0.5377017, 0.3164213, 0.7815391));
  const Vec3 p = Vec3(1, 1, 1) - 0.5 * d0;  // inside, first ray passes through a vertex
  ParityResult pr = tree->InsideByParity(p);
  EXPECT_TRUE(pr.inside);
  EXPECT_GE(pr.raysCast, 2);
  const Vec3 q = Vec3(1, 1, 1) + (-2.0) * d0;
  ParityResult qr = tree->InsideByParity(q);  // the line through q along d0 hits the vertex
  EXPECT_TRUE(qr.inside);
  EXPECT_GE(qr.raysCast, 2);
  // A point exactly on a face falls back or answers consistently; no crash, and the winding
  // number is 1/2 there.
  EXPECT_NEAR(tree->WindingNumber(Vec3(1, 0.2, 0.3)), 0.5, 1e-12);
}

TEST(OctreeTest, WindingNumberCountsNestedShells) {
  Mesh m = BoxMesh(Vec3(-2), Vec3(2));
  m.Append(BoxMesh(Vec3(-1), Vec3(1)));
  auto tree = TriangleOctree::Build(m);
  ASSERT_TRUE(tree.ok());
  EXPECT_NEAR(tree->WindingNumber(Vec3(0.1, 0.2, 0.3)), 2.0, 1e-12);
  EXPECT_NEAR(tree->WindingNumber(Vec3(1.5, 0.2, 0.3)), 1.0, 1e-12);
  EXPECT_NEAR(tree->WindingNumber(Vec3(3, 0.2, 0.3)), 0.0, 1e-12);
  // Parity of two nested shells: the core is crossed twice, so it is "outside".
  EXPECT_FALSE(tree->InsideByParity(Vec3(0.1, 0.2, 0.3)).inside);
  EXPECT_TRUE(tree->InsideByParity(Vec3(1.5, 0.2, 0.3)).inside);
}

TEST(OctreeTest, WindingNumberOfOpenMeshIsFractional) {
  Mesh box = BoxMesh(Vec3(-1), Vec3(1));
  box.triangles.resize(10);  // drop the +x face (last two triangles)
  auto tree = TriangleOctree::Build(box);
  ASSERT_TRUE(tree.ok());
  // From the centre each face subtends 4 pi / 6.
  EXPECT_NEAR(tree->WindingNumber(Vec3(0)), 5.0 / 6.0, 1e-12);
}

TEST(OctreeTest, AcceleratedWindingNumberMatchesDirectSum) {
  // Closed, nested, and open inputs: the fan replacement is exact for any patch.
  Mesh closed = SphereMesh(1.0, 48, 24);
  closed.Append(BoxMesh(Vec3(1.5, -0.5, -0.5), Vec3(2.5, 0.5, 0.5)));
  Mesh open = SphereMesh(1.0, 40, 20);
  open.triangles.erase(open.triangles.begin() + 100, open.triangles.begin() + 180);
  Mesh nested = BoxMesh(Vec3(-2), Vec3(2));
  nested.Append(SphereMesh(1.0, 24, 12));
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-3, 3);
  for (const Mesh* m : {&closed, &open, &nested}) {
    auto tree = TriangleOctree::Build(*m, {.maxDepth = 6, .maxTrianglesPerLeaf = 6});
    ASSERT_TRUE(tree.ok());
    for (int i = 0; i < 400; ++i) {
      Vec3 p(u(rng), u(rng), u(rng));
      if (i % 4 == 0) p = glm::normalize(p) * 1.001;  // just outside the sphere
      if (i % 4 == 1) p = glm::normalize(p) * 0.999;  // just inside
      // Reference: the plain sum over triangles, written out here.
      double ref = 0.0;
      for (const Triangle& t : m->triangles)
        ref += TriangleSolidAngle(p, m->positions[t[0]], m->positions[t[1]], m->positions[t[2]]);
      ref /= 4 * kPi;
      EXPECT_NEAR(tree->WindingNumber(p), ref, 1e-10);
      EXPECT_NEAR(tree->WindingNumberDirect(p), ref, 1e-10);
    }
  }
  // Far outside a closed mesh the root's boundary is empty: exactly zero.
  auto tree = TriangleOctree::Build(closed);
  ASSERT_TRUE(tree.ok());
  EXPECT_EQ(tree->WindingNumber(Vec3(10, 10, 10)), 0.0);
}

TEST(OctreeTest, NearestMatchesBruteForce) {
  Mesh s = SphereMesh(1.0, 32, 16);
  s.Append(BoxMesh(Vec3(2, -0.5, -0.5), Vec3(3, 0.5, 0.5)));
  auto tree = TriangleOctree::Build(s, {.maxDepth = 6, .maxTrianglesPerLeaf = 3});
  ASSERT_TRUE(tree.ok());
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-3, 4);
  for (int i = 0; i < 300; ++i) {
    Vec3 p(u(rng), u(rng) * 0.7, u(rng) * 0.7);
    NearestTriangle n = tree->Nearest(p);
    auto dist = [&](std::size_t t) {
      const Triangle& tri = s.triangles[t];
      return glm::length(p - ClosestPointOnTriangle(p, s.positions[tri[0]], s.positions[tri[1]],
                                                    s.positions[tri[2]]));
    };
    double best = INFINITY;
    for (std::size_t t = 0; t < s.TriangleCount(); ++t) best = std::min(best, dist(t));
    EXPECT_NEAR(n.distance, best, 1e-14);
    EXPECT_NEAR(glm::length(n.point - p), n.distance, 1e-14);
    // Near-ties (a point closest to a vertex shared by several triangles) may go to any of
    // them, but the one reported must be at the minimum distance.
    ASSERT_LT(n.triangle, s.TriangleCount());
    EXPECT_NEAR(dist(n.triangle), best, 1e-14);
  }
}

TEST(OctreeTest, ClosestPointRegions) {
  const Vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  EXPECT_EQ(ClosestPointOnTriangle(Vec3(-1, -1, 0), a, b, c), a);
  EXPECT_EQ(ClosestPointOnTriangle(Vec3(2, -1, 0), a, b, c), b);
  EXPECT_EQ(ClosestPointOnTriangle(Vec3(-0.5, 3, 0), a, b, c), c);
  EXPECT_EQ(ClosestPointOnTriangle(Vec3(0.5, -2, 0), a, b, c), Vec3(0.5, 0, 0));
  EXPECT_EQ(ClosestPointOnTriangle(Vec3(0.25, 0.25, 5), a, b, c), Vec3(0.25, 0.25, 0));
  Vec3 h = ClosestPointOnTriangle(Vec3(1, 1, 0), a, b, c);
  EXPECT_NEAR(h.x, 0.5, 1e-15);
  EXPECT_NEAR(h.y, 0.5, 1e-15);
}

TEST(OctreeTest, SolidAngleOfOctant) {
  // The triangle (e1, e2, e3) seen from the origin subtends one octant: 4 pi / 8.
  EXPECT_NEAR(TriangleSolidAngle(Vec3(0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)), kPi / 2,
              1e-14);
  EXPECT_NEAR(TriangleSolidAngle(Vec3(0), Vec3(1, 0, 0), Vec3(0, 0, 1), Vec3(0, 1, 0)), -kPi / 2,
              1e-14);
}

}  // namespace
}  // namespace coons::kernel
