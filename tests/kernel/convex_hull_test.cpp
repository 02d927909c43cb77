#include "coons/kernel/convex_hull.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <tuple>

#include "coons/kernel/mesh_checks.h"
#include "coons/kernel/mesh_measures.h"
#include "coons/kernel/predicates.h"
#include "test_meshes.h"

namespace coons::kernel {
namespace {

using Key = std::tuple<double, double, double>;
Key KeyOf(const Vec3& p) { return {p.x, p.y, p.z}; }

// What every hull must satisfy, checked independently of the construction: a valid closed
// outward mesh of genus 0 whose vertices are input points and whose faces have every input
// point inside or on them (exact orient3d), and no vertex inside a facet or an edge (each
// vertex has incident faces in at least three distinct planes).
void ExpectHullOf(const Mesh& hull, const std::vector<Vec3>& points) {
  ASSERT_FALSE(hull.Empty());
  const MeshReport report = CheckMesh(hull);
  EXPECT_TRUE(report.Valid()) << report.Summary();
  EXPECT_EQ(EulerCharacteristic(hull), 2);
  std::set<Key> input;
  for (const Vec3& p : points) input.insert(KeyOf(p));
  for (const Vec3& v : hull.positions) EXPECT_TRUE(input.count(KeyOf(v)));
  for (const Triangle& t : hull.triangles) {
    const Vec3 &a = hull.positions[t[0]], &b = hull.positions[t[1]], &c = hull.positions[t[2]];
    for (const Vec3& p : points) ASSERT_NE(Orient3d(a, b, c, p), Sign::kPositive);
  }
  // A corner of a convex polytope has faces around it in three planes or more.
  std::vector<std::vector<std::uint32_t>> faces(hull.positions.size());
  for (std::uint32_t t = 0; t < hull.triangles.size(); ++t)
    for (std::uint32_t v : hull.triangles[t]) faces[v].push_back(t);
  for (std::size_t v = 0; v < faces.size(); ++v) {
    std::vector<std::uint32_t> planes;
    for (std::uint32_t t : faces[v]) {
      const Triangle& f = hull.triangles[t];
      bool same = false;
      for (std::uint32_t u : planes) {
        const Triangle& g = hull.triangles[u];
        same = same || (Orient3d(hull.positions[g[0]], hull.positions[g[1]], hull.positions[g[2]],
                                 hull.positions[f[0]]) == Sign::kZero &&
                        Orient3d(hull.positions[g[0]], hull.positions[g[1]], hull.positions[g[2]],
                                 hull.positions[f[1]]) == Sign::kZero &&
                        Orient3d(hull.positions[g[0]], hull.positions[g[1]], hull.positions[g[2]],
                                 hull.positions[f[2]]) == Sign::kZero);
      }
      if (!same) planes.push_back(t);
    }
    EXPECT_GE(planes.size(), 3u) << "vertex " << v << " is not a corner";
  }
}

TEST(ConvexHull3, RandomPointsInACube) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Vec3> points(3000);
  for (Vec3& p : points) p = Vec3(u(rng), u(rng), u(rng));
  const Result<Mesh> hull = ConvexHull3(points);
  ASSERT_TRUE(hull.ok());
  ExpectHullOf(*hull, points);
}

TEST(ConvexHull3, PointsOnASphereAreAllVertices) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> g;
  std::vector<Vec3> points(1500);
  for (Vec3& p : points) p = glm::normalize(Vec3(g(rng), g(rng), g(rng)));
  const Result<Mesh> hull = ConvexHull3(points);
  ASSERT_TRUE(hull.ok());
  ExpectHullOf(*hull, points);
  EXPECT_EQ(hull->VertexCount(), points.size());
  // A closed triangulated sphere with V vertices has 2V - 4 triangles.
  EXPECT_EQ(hull->TriangleCount(), 2 * points.size() - 4);
}

TEST(ConvexHull3, CubeCornersRepeatedWithFaceAndEdgePointsGiveTheCube) {
  std::vector<Vec3> points;
  for (int rep = 0; rep < 5; ++rep)
    for (int i = 0; i < 8; ++i) points.push_back(Vec3(i & 1, (i >> 1) & 1, (i >> 2) & 1));
  // The 5x5x5 grid: points inside faces, on edges and inside the cube.
  for (int i = 0; i <= 4; ++i)
    for (int j = 0; j <= 4; ++j)
      for (int k = 0; k <= 4; ++k) points.push_back(Vec3(i, j, k) * 0.25);
  std::shuffle(points.begin(), points.end(), std::mt19937_64(3));
  const Result<Mesh> hull = ConvexHull3(points);
  ASSERT_TRUE(hull.ok());
  ExpectHullOf(*hull, points);
  EXPECT_EQ(hull->VertexCount(), 8u);
  EXPECT_EQ(hull->TriangleCount(), 12u);
  EXPECT_DOUBLE_EQ(SignedVolume(*hull), 1.0);
}

TEST(ConvexHull3, LatticeOctahedronHasSixCornersOnSlantedFacets) {
  // |x| + |y| + |z| <= 4 on the integer lattice: 8 facets in planes like x + y + z = 4, each
  // holding 15 lattice points, with 5 lattice points on every edge.
  std::vector<Vec3> points;
  for (int x = -4; x <= 4; ++x)
    for (int y = -4; y <= 4; ++y)
      for (int z = -4; z <= 4; ++z)
        if (std::abs(x) + std::abs(y) + std::abs(z) <= 4) points.push_back(Vec3(x, y, z) + 0.5);
  const Result<Mesh> hull = ConvexHull3(points);
  ASSERT_TRUE(hull.ok());
  ExpectHullOf(*hull, points);
  EXPECT_EQ(hull->VertexCount(), 6u);
  EXPECT_EQ(hull->TriangleCount(), 8u);
  EXPECT_DOUBLE_EQ(SignedVolume(*hull), 4.0 * 4 * 4 * 4 / 3.0);  // (4/3) a^3
}

TEST(ConvexHull3, SphereVerticesGiveTheSphereVolume) {
  // A UV sphere is convex, so the hull of its vertices encloses the same volume (its planar
  // quads may be split along the other diagonal).
  const Mesh sphere = test::PoleSphere(2.0, 24, 12, Vec3(1, -2, 3));
  const Result<Mesh> hull = ConvexHull3(sphere.positions);
  ASSERT_TRUE(hull.ok());
  ExpectHullOf(*hull, sphere.positions);
  EXPECT_NEAR(SignedVolume(*hull), SignedVolume(sphere), 1e-12 * SignedVolume(sphere));
  EXPECT_EQ(hull->VertexCount(), sphere.VertexCount());
}

TEST(ConvexHull3, DegenerateSetsGiveAnEmptyMesh) {
  std::vector<Vec3> coplanar, collinear, repeated;
  std::mt19937_64 rng(5);
  std::uniform_int_distribution<int> u(-50, 50);
  for (int i = 0; i < 200; ++i) {
    const double x = u(rng), y = u(rng);
    coplanar.push_back(Vec3(x, y, 3 * x - 2 * y + 1));  // a slanted plane, exactly
    collinear.push_back(Vec3(x, 2 * x + 1, -x));
    repeated.push_back(Vec3(1, 2, 3));
  }
  for (const auto* set : {&coplanar, &collinear, &repeated}) {
    const Result<Mesh> hull = ConvexHull3(*set);
    ASSERT_TRUE(hull.ok());
    EXPECT_TRUE(hull->Empty());
  }
  EXPECT_TRUE(ConvexHull3(std::vector<Vec3>{}).value().Empty());
  EXPECT_TRUE(
      ConvexHull3(std::vector<Vec3>{Vec3(0), Vec3(1, 0, 0), Vec3(0, 1, 0)}).value().Empty());
}

TEST(ConvexHull3, NearlyCoplanarPointsFarFromTheOrigin) {
  // Points of a plane through a far origin, rounded to doubles (so just off the plane), and two
  // apexes: the exact predicates must still give a valid hull containing every point.
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Vec3 origin(1e6, -3e6, 2e6), e1 = glm::normalize(Vec3(1, 2, 3)),
                                     e2 = glm::normalize(glm::cross(e1, Vec3(0, 0, 1)));
  std::vector<Vec3> points;
  for (int i = 0; i < 2000; ++i) points.push_back(origin + u(rng) * e1 + u(rng) * e2);
  const Vec3 n = glm::cross(e1, e2);
  points.push_back(origin + n);
  points.push_back(origin - 1e-3 * n);
  const Result<Mesh> hull = ConvexHull3(points);
  ASSERT_TRUE(hull.ok());
  ExpectHullOf(*hull, points);
}

TEST(ConvexHull3, ANonFinitePointIsAnError) {
  const std::vector<Vec3> points = {Vec3(0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, NAN)};
  const Result<Mesh> hull = ConvexHull3(points);
  ASSERT_FALSE(hull.ok());
  EXPECT_EQ(hull.error().code(), ErrorCode::kInvalidArgument);
  EXPECT_NE(hull.error().message().find("point 3"), std::string::npos);
}

TEST(ConvexHull2, SquareWithCollinearDuplicateAndInnerPoints) {
  std::vector<Vec2> points = {{0, 0}, {2, 0}, {1, 0}, {2, 2}, {0, 2}, {2, 1},
                              {1, 1}, {0, 0}, {2, 2}, {0, 1}, {1, 2}, {0.5, 0.5}};
  const Outline2 hull = ConvexHull2(points);
  ASSERT_EQ(hull.size(), 4u);
  EXPECT_DOUBLE_EQ(SignedArea(hull), 4.0);
  for (const Vec2& v : hull) EXPECT_TRUE((v.x == 0 || v.x == 2) && (v.y == 0 || v.y == 2));
}

TEST(ConvexHull2, RandomPointsAreInsideAndVerticesAreStrictCorners) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Vec2> points(5000);
  for (Vec2& p : points) p = Vec2(u(rng), u(rng));
  const Outline2 hull = ConvexHull2(points);
  ASSERT_GE(hull.size(), 3u);
  const std::size_t n = hull.size();
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_EQ(Orient2d(hull[(i + n - 1) % n], hull[i], hull[(i + 1) % n]), Sign::kPositive);
    for (const Vec2& p : points)
      ASSERT_NE(Orient2d(hull[i], hull[(i + 1) % n], p), Sign::kNegative);
  }
}

TEST(ConvexHull2, CollinearOrTooFewPointsGiveNothing) {
  EXPECT_TRUE(ConvexHull2(std::vector<Vec2>{{0, 0}, {1, 1}, {2, 2}, {3, 3}}).empty());
  EXPECT_TRUE(ConvexHull2(std::vector<Vec2>{{0, 0}, {1, 1}, {0, 0}}).empty());
  EXPECT_TRUE(ConvexHull2(std::vector<Vec2>{}).empty());
}

}  // namespace
}  // namespace coons::kernel
