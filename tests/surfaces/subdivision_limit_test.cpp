// The limit surface (OpenSubdiv Bfr): analytic limit points of a Catmull-Clark cube, the convex
// hull property, watertight tessellations whose vertices lie on the limit surface, tolerance-
// driven rates with their measured deviation, and errors.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <thread>

#include "coons/kernel/mesh_checks.h"
#include "coons/kernel/mesh_measures.h"
#include "coons/kernel/octree.h"
#include "coons/surfaces/subdivision_surface.h"

namespace coons::surfaces {
namespace {

using kernel::Vec2;
using kernel::Vec3;

// The cube [-1, 1]^3, faces counter-clockwise seen from outside; face 1 is z = +1.
SubdivisionCage Cube() {
  SubdivisionCage c;
  for (int i = 0; i < 8; ++i)
    c.positions.push_back(Vec3(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1));
  c.AddFace({0, 2, 3, 1});
  c.AddFace({4, 5, 7, 6});
  c.AddFace({0, 1, 5, 4});
  c.AddFace({2, 6, 7, 3});
  c.AddFace({0, 4, 6, 2});
  c.AddFace({1, 3, 7, 5});
  return c;
}

SubdivisionCage Octahedron() {
  SubdivisionCage c;
  c.positions = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (auto f : std::vector<std::array<std::uint32_t, 3>>{{0, 2, 4},
                                                          {2, 1, 4},
                                                          {1, 3, 4},
                                                          {3, 0, 4},
                                                          {2, 0, 5},
                                                          {1, 2, 5},
                                                          {3, 1, 5},
                                                          {0, 3, 5}}) {
    c.AddFace(f);
  }
  return c;
}

// A pentagonal prism (two pentagons, five quads): faces with sub-faces.
SubdivisionCage Prism() {
  SubdivisionCage c;
  for (int k = 0; k < 5; ++k) {
    const double a = 2.0 * std::numbers::pi * k / 5.0;
    c.positions.push_back(Vec3(std::cos(a), std::sin(a), -0.5));
  }
  for (int k = 0; k < 5; ++k) c.positions.push_back(c.positions[k] + Vec3(0.0, 0.0, 1.0));
  c.AddFace({4, 3, 2, 1, 0});
  c.AddFace({5, 6, 7, 8, 9});
  for (std::uint32_t k = 0; k < 5; ++k) c.AddFace({k, (k + 1) % 5, 5 + (k + 1) % 5, 5 + k});
  return c;
}

SubdivisionSurface Make(SubdivisionCage cage, SubdivisionOptions options = {}) {
  auto s = SubdivisionSurface::Create(std::move(cage), options);
  EXPECT_TRUE(s.ok()) << s.error().ToString();
  return std::move(s).value();
}

TEST(SubdivisionLimit, CatmullClarkCubeFaceCentreAndCorner) {
  const SubdivisionSurface s = Make(Cube());
  // The face centre: after one round it is a regular vertex with the limit mask
  // (16 v + 4 sum(edge neighbours) + sum(diagonal neighbours)) / 36; v = (0, 0, 1), the edge
  // points are (+-3/4, 0, 3/4) and (0, +-3/4, 3/4), the corner points (+-5/9, +-5/9, 5/9):
  // z = (16 + 4 * 3 + 4 * 5/9) / 36 = 68/81.
  auto centre = s.EvaluateLimit(1, 0.5, 0.5);
  ASSERT_TRUE(centre.ok()) << centre.error().ToString();
  EXPECT_NEAR(centre->position.x, 0.0, 1e-14);
  EXPECT_NEAR(centre->position.y, 0.0, 1e-14);
  EXPECT_NEAR(centre->position.z, 68.0 / 81.0, 1e-12);
  EXPECT_NEAR(centre->normal.z, 1.0, 1e-12);
  EXPECT_NEAR(glm::dot(centre->du, Vec3(0, 0, 1)), 0.0, 1e-12);
  // A corner of valence 3: (n^2 v + 4 sum(neighbours) + sum(diagonals)) / (n (n + 5)) on the
  // cube itself: (9 (1,1,1) + 4 (1,1,1) - (1,1,1)) / 24 = (1/2, 1/2, 1/2). Face 1's corner 2 is
  // vertex 7 = (1, 1, 1).
  auto uv = s.FaceCornerUV(1, 2);
  ASSERT_TRUE(uv.ok());
  EXPECT_EQ(*uv, Vec2(1.0, 1.0));
  auto corner = s.EvaluateLimit(1, uv->x, uv->y);
  ASSERT_TRUE(corner.ok());
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(corner->position[k], 0.5, 1e-12);
  // The normal there points along the diagonal.
  EXPECT_NEAR(glm::dot(corner->normal, glm::normalize(Vec3(1, 1, 1))), 1.0, 1e-9);
}

TEST(SubdivisionLimit, CubeLimitLiesInTheHullOfTheRefinedCage) {
  const SubdivisionSurface s = Make(Cube());
  auto refined = s.Refine(2);
  ASSERT_TRUE(refined.ok());
  // Directions: the axes, the diagonals, and each refined face's normal. The limit point's
  // support value in each must not pass the refined points' (the hull's) support value.
  std::vector<Vec3> directions;
  for (int i = -1; i <= 1; ++i) {
    for (int j = -1; j <= 1; ++j) {
      for (int k = -1; k <= 1; ++k) {
        if (i || j || k) directions.push_back(glm::normalize(Vec3(i, j, k)));
      }
    }
  }
  const kernel::Mesh mesh = TriangulateCage(*refined);
  for (std::size_t t = 0; t < mesh.TriangleCount(); ++t) directions.push_back(mesh.FaceNormal(t));
  std::vector<double> support;
  for (const Vec3& d : directions) {
    double m = -INFINITY;
    for (const Vec3& p : refined->positions) m = std::max(m, glm::dot(p, d));
    support.push_back(m);
  }
  int checked = 0;
  for (std::uint32_t f = 0; f < 6; ++f) {
    for (int i = 0; i <= 8; ++i) {
      for (int j = 0; j <= 8; ++j) {
        auto p = s.EvaluateLimit(f, i / 8.0, j / 8.0);
        ASSERT_TRUE(p.ok());
        for (std::size_t k = 0; k < directions.size(); ++k) {
          ASSERT_LE(glm::dot(p->position, directions[k]), support[k] + 1e-12);
        }
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 6 * 81);
}

// The tessellation is closed and oriented like the cage, every vertex is the limit at its site,
// every triangle corner's (u, v) in its own face evaluates to the same point (to rounding),
// and the faces' per-edge evaluations agree.
void ExpectWatertightOnTheLimit(const SubdivisionSurface& s, const LimitTessellation& t) {
  const kernel::Mesh& mesh = t.mesh;
  ASSERT_EQ(t.sites.size(), mesh.VertexCount());
  ASSERT_EQ(t.triangleFaces.size(), mesh.TriangleCount());
  ASSERT_EQ(t.triangleUVs.size(), mesh.TriangleCount());
  const kernel::MeshReport report = kernel::CheckMesh(mesh);
  EXPECT_EQ(report.boundaryEdgeCount, 0u);
  EXPECT_EQ(report.nonManifoldEdgeCount, 0u);
  EXPECT_EQ(report.misorientedEdgeCount, 0u);
  EXPECT_EQ(report.degenerateCount, 0u);
  EXPECT_EQ(report.coincidentVertexCount, 0u);  // one vertex per point: nothing to weld
  EXPECT_EQ(report.selfIntersectionCount, 0u);
  EXPECT_TRUE(kernel::IsOutward(mesh));
  for (std::size_t v = 0; v < mesh.VertexCount(); ++v) {
    auto p = s.EvaluateLimit(t.sites[v].face, t.sites[v].uv.x, t.sites[v].uv.y);
    ASSERT_TRUE(p.ok());
    ASSERT_EQ(p->position, mesh.positions[v]) << "vertex " << v;
  }
  double worst = 0.0;
  for (std::size_t k = 0; k < mesh.TriangleCount(); ++k) {
    for (int c = 0; c < 3; ++c) {
      auto p = s.EvaluateLimit(t.triangleFaces[k], t.triangleUVs[k][c].x, t.triangleUVs[k][c].y);
      ASSERT_TRUE(p.ok());
      worst = std::max(worst, glm::distance(p->position, mesh.positions[mesh.triangles[k][c]]));
    }
  }
  EXPECT_LE(worst, 1e-12);
}

TEST(SubdivisionLimit, CubeTessellationAtAFixedRateIsWatertight) {
  const SubdivisionSurface s = Make(Cube());
  auto t = s.TessellateLimit({.rate = 4});
  ASSERT_TRUE(t.ok()) << t.error().ToString();
  // 8 corners, 12 edges x 3 points, 6 faces x 3 x 3 interior points; 6 x 4 x 4 x 2 triangles.
  EXPECT_EQ(t->mesh.VertexCount(), 8u + 12u * 3u + 6u * 9u);
  EXPECT_EQ(t->mesh.TriangleCount(), 6u * 32u);
  ASSERT_EQ(t->edgeRates.size(), 12u);
  for (const EdgeRate& e : t->edgeRates) EXPECT_EQ(e.rate, 4);
  ExpectWatertightOnTheLimit(s, *t);
  // The volume is below the cube's 8 and above the inscribed octahedron's.
  const double volume = kernel::SignedVolume(t->mesh);
  EXPECT_GT(volume, 4.0 / 3.0);
  EXPECT_LT(volume, 8.0);
}

TEST(SubdivisionLimit, NeighbouringFacesAgreeAlongTheirEdge) {
  const SubdivisionSurface s = Make(Prism());
  const SubdivisionCage& c = s.Cage();
  const std::vector<std::size_t> off = c.FaceOffsets();
  // For every pair of faces on an edge, the point at t on one is the point at 1 - t on the
  // other.
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::pair<std::uint32_t, std::uint32_t>> seen;
  int pairs = 0;
  for (std::uint32_t f = 0; f < c.FaceCount(); ++f) {
    for (std::uint32_t i = 0; i < c.faceSizes[f]; ++i) {
      const std::uint32_t a = c.faceVertices[off[f] + i];
      const std::uint32_t b = c.faceVertices[off[f] + (i + 1) % c.faceSizes[f]];
      auto it = seen.find({b, a});
      if (it == seen.end()) {
        seen[{a, b}] = {f, i};
        continue;
      }
      ++pairs;
      for (double t : {0.0, 0.2, 0.5, 0.7, 1.0}) {
        auto uv0 = s.FaceEdgeUV(f, i, t);
        auto uv1 = s.FaceEdgeUV(it->second.first, it->second.second, 1.0 - t);
        ASSERT_TRUE(uv0.ok() && uv1.ok());
        auto p0 = s.EvaluateLimit(f, uv0->x, uv0->y);
        auto p1 = s.EvaluateLimit(it->second.first, uv1->x, uv1->y);
        ASSERT_TRUE(p0.ok() && p1.ok());
        EXPECT_LE(glm::distance(p0->position, p1->position), 1e-12);
      }
    }
  }
  EXPECT_EQ(pairs, 15);
}

TEST(SubdivisionLimit, FacesWithSubFacesTessellateWatertight) {
  const SubdivisionSurface s = Make(Prism());
  auto t = s.TessellateLimit({.rate = 3});
  ASSERT_TRUE(t.ok()) << t.error().ToString();
  ExpectWatertightOnTheLimit(s, *t);
}

TEST(SubdivisionLimit, LoopOctahedronTessellationIsWatertight) {
  const SubdivisionSurface s = Make(Octahedron(), {.scheme = SubdivisionScheme::kLoop});
  auto t = s.TessellateLimit({.rate = 5});
  ASSERT_TRUE(t.ok()) << t.error().ToString();
  EXPECT_EQ(t->mesh.TriangleCount(), 8u * 25u);
  ExpectWatertightOnTheLimit(s, *t);
}

// Surface to mesh: the largest distance from the limit at 28 (u, v) samples of each triangle's
// parameter triangle to that triangle (the distance to the whole mesh is at most this).
double MeasuredDeviation(const SubdivisionSurface& s, const LimitTessellation& t) {
  double worst = 0.0;
  for (std::size_t k = 0; k < t.mesh.TriangleCount(); ++k) {
    const auto& tri = t.mesh.triangles[k];
    const auto& uv = t.triangleUVs[k];
    for (int i = 0; i <= 6; ++i) {
      for (int j = 0; i + j <= 6; ++j) {
        const double a = i / 6.0, b = j / 6.0, c = 1.0 - a - b;
        // Clamped: the combination may round just outside [0, 1]^2.
        const Vec2 q = glm::clamp(a * uv[0] + b * uv[1] + c * uv[2], Vec2(0.0), Vec2(1.0));
        auto p = s.EvaluateLimit(t.triangleFaces[k], q.x, q.y);
        if (!p.ok()) return INFINITY;
        const Vec3 near =
            kernel::ClosestPointOnTriangle(p->position, t.mesh.positions[tri[0]],
                                           t.mesh.positions[tri[1]], t.mesh.positions[tri[2]]);
        worst = std::max(worst, glm::distance(p->position, near));
      }
    }
  }
  return worst;
}

TEST(SubdivisionLimit, ToleranceRatesMeetTheirTolerance) {
  const SubdivisionSurface s = Make(Cube());
  std::size_t previous = 0;
  for (double tol : {1e-2, 1e-3}) {
    SCOPED_TRACE("tolerance " + std::to_string(tol));
    auto t = s.TessellateLimit({.tolerance = tol, .maxRate = 256});
    ASSERT_TRUE(t.ok()) << t.error().ToString();
    ExpectWatertightOnTheLimit(s, *t);
    const double deviation = MeasuredDeviation(s, *t);
    EXPECT_LE(deviation, tol);
    EXPECT_GT(t->mesh.TriangleCount(), previous);
    previous = t->mesh.TriangleCount();
  }
}

TEST(SubdivisionLimit, ASharpCubeStaysACube) {
  // Every edge infinitely sharp: the limit is the cube's surface itself.
  SubdivisionCage c = Cube();
  for (auto [a, b] : std::vector<std::pair<std::uint32_t, std::uint32_t>>{{0, 1},
                                                                          {2, 3},
                                                                          {4, 5},
                                                                          {6, 7},
                                                                          {0, 2},
                                                                          {1, 3},
                                                                          {4, 6},
                                                                          {5, 7},
                                                                          {0, 4},
                                                                          {1, 5},
                                                                          {2, 6},
                                                                          {3, 7}}) {
    c.sharpEdges.push_back({a, b, kInfiniteSharpness});
  }
  const SubdivisionSurface s = Make(c);
  auto t = s.TessellateLimit({.rate = 4});
  ASSERT_TRUE(t.ok());
  EXPECT_TRUE(kernel::IsClosed(t->mesh));
  for (const Vec3& p : t->mesh.positions) {
    const double m = std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)});
    EXPECT_NEAR(m, 1.0, 1e-12) << p.x << " " << p.y << " " << p.z;
  }
  EXPECT_NEAR(kernel::SignedVolume(t->mesh), 8.0, 1e-9);
}

TEST(SubdivisionLimit, CreasesCornersAndUnusedVerticesTessellateWatertight) {
  SubdivisionCage c = Cube();
  c.positions.push_back({7, 7, 7});  // in no face
  c.sharpEdges = {{0, 1, kInfiniteSharpness}, {1, 3, 1.5}, {3, 2, kInfiniteSharpness}};
  c.sharpVertices = {{6, kInfiniteSharpness}};
  const SubdivisionSurface s = Make(c);
  auto t = s.TessellateLimit({.tolerance = 1e-3});
  ASSERT_TRUE(t.ok()) << t.error().ToString();
  ExpectWatertightOnTheLimit(s, *t);
  // The sharp corner is interpolated; the unused vertex takes no part.
  auto corner = s.EvaluateLimit(1, 0.0, 1.0);  // face 1's corner 3 is vertex 6
  ASSERT_TRUE(corner.ok());
  EXPECT_LE(glm::distance(corner->position, c.positions[6]), 1e-12);
  for (const Vec3& p : t->mesh.positions) EXPECT_LT(glm::length(p), 2.0);
}

TEST(SubdivisionLimit, LoopToleranceRatesMeetTheirTolerance) {
  const SubdivisionSurface s = Make(Octahedron(), {.scheme = SubdivisionScheme::kLoop});
  auto t = s.TessellateLimit({.tolerance = 1e-3});
  ASSERT_TRUE(t.ok()) << t.error().ToString();
  ExpectWatertightOnTheLimit(s, *t);
  // Triangle faces: (u, v) is affine over each triangle too.
  EXPECT_LE(MeasuredDeviation(s, *t), 1e-3);
}

TEST(SubdivisionLimit, ConcurrentCallsAgree) {
  const SubdivisionSurface s = Make(Prism());
  auto serial = s.TessellateLimit({.rate = 5});
  ASSERT_TRUE(serial.ok());
  std::vector<LimitTessellation> results(2);
  std::vector<std::thread> threads;
  for (int k = 0; k < 2; ++k) {
    threads.emplace_back([&, k] {
      const SubdivisionSurface copy = s;  // copies share the OpenSubdiv state
      results[k] = *copy.TessellateLimit({.rate = 5});
    });
  }
  for (std::thread& th : threads) th.join();
  for (const LimitTessellation& r : results) {
    EXPECT_EQ(r.mesh.positions, serial->mesh.positions);
    EXPECT_EQ(r.mesh.triangles, serial->mesh.triangles);
  }
}

TEST(SubdivisionLimit, BoundaryRuleNoneLeavesBoundaryFacesOut) {
  // A 3 x 3 grid of quads: only the middle face keeps a limit surface.
  SubdivisionCage c;
  for (int j = 0; j <= 3; ++j) {
    for (int i = 0; i <= 3; ++i) c.positions.push_back(Vec3(i, j, 0.1 * i * j));
  }
  for (std::uint32_t j = 0; j < 3; ++j) {
    for (std::uint32_t i = 0; i < 3; ++i)
      c.AddFace({j * 4 + i, j * 4 + i + 1, j * 4 + i + 5, j * 4 + i + 4});
  }
  const SubdivisionSurface none = Make(c, {.boundary = BoundaryRule::kNone});
  for (std::uint32_t f = 0; f < 9; ++f) EXPECT_EQ(none.HasLimitSurface(f), f == 4) << f;
  auto p = none.EvaluateLimit(0, 0.5, 0.5);
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.error().code(), ErrorCode::kGeometry);
  EXPECT_EQ(p.error().message(), "face 0 has no limit surface (boundary rule none)");
  auto t = none.TessellateLimit({.rate = 2});
  ASSERT_TRUE(t.ok());
  EXPECT_EQ(t->mesh.TriangleCount(), 8u);
  EXPECT_EQ(t->edgeRates.size(), 4u);
  // With boundary edges the grid's limit reaches the cage's corners.
  const SubdivisionSurface corners = Make(c, {.boundary = BoundaryRule::kEdgesAndCorners});
  auto at = corners.EvaluateLimit(0, 0.0, 0.0);
  ASSERT_TRUE(at.ok());
  EXPECT_LE(glm::distance(at->position, c.positions[0]), 1e-12);
  auto open = corners.TessellateLimit({.rate = 2});
  ASSERT_TRUE(open.ok());
  EXPECT_EQ(kernel::CheckMesh(open->mesh).boundaryEdgeCount, 12u * 2u);
}

TEST(SubdivisionLimit, BadArgumentsAreRefused) {
  const SubdivisionSurface s = Make(Cube());
  auto face = s.EvaluateLimit(6, 0.5, 0.5);
  ASSERT_FALSE(face.ok());
  EXPECT_EQ(face.error().message(), "face 6 is out of range (6 faces)");
  auto out = s.EvaluateLimit(2, 1.5, 0.5);
  ASSERT_FALSE(out.ok());
  EXPECT_EQ(out.error().message(), "face 2 at (1.5, 0.5): (u, v) is outside the face's domain");
  EXPECT_FALSE(s.EvaluateLimit(2, std::nan(""), 0.5).ok());
  const SubdivisionSurface loop = Make(Octahedron(), {.scheme = SubdivisionScheme::kLoop});
  EXPECT_TRUE(loop.EvaluateLimit(0, 0.5, 0.5).ok());
  EXPECT_FALSE(loop.EvaluateLimit(0, 0.6, 0.5).ok());  // u + v > 1
  EXPECT_FALSE(s.FaceCornerUV(0, 4).ok());
  EXPECT_FALSE(s.FaceEdgeUV(0, 0, 1.5).ok());
  for (LimitTessellationOptions o :
       {LimitTessellationOptions{.rate = 0}, LimitTessellationOptions{.rate = 65},
        LimitTessellationOptions{.tolerance = -1.0}, LimitTessellationOptions{.tolerance = NAN},
        LimitTessellationOptions{.maxRate = 0}}) {
    auto t = s.TessellateLimit(o);
    ASSERT_FALSE(t.ok());
    EXPECT_EQ(t.error().code(), ErrorCode::kInvalidArgument);
  }
  // 6 faces at rate 1024 is about 6.3 million vertices: allowed by the limit, so ask for more
  // faces. A 3 x 3 grid's 9 faces at 1024 are under it too; refine the cube instead.
  auto big = SubdivisionSurface::Create(*s.Refine(2));
  ASSERT_TRUE(big.ok());
  auto huge = big->TessellateLimit({.rate = 1024, .maxRate = 1024});
  ASSERT_FALSE(huge.ok());
  EXPECT_EQ(huge.error().code(), ErrorCode::kLimitExceeded);
}

}  // namespace
}  // namespace coons::surfaces
