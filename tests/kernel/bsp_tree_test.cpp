#include "coons/kernel/bsp_tree.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "coons/kernel/mesh_measures.h"
#include "kernel/test_meshes.h"

namespace coons::kernel {
namespace {

Mesh BoxMesh(const Vec3& lo, const Vec3& hi) { return test::Box(lo, hi); }

Mesh SphereMesh(double r, int slices, int stacks, const Vec3& c = Vec3(0)) {
  return test::PoleSphere(r, slices, stacks, c);
}

double PolygonArea(const BspPolygon& p) {
  Vec3 s(0.0);
  for (std::size_t i = 1; i + 1 < p.vertices.size(); ++i)
    s += glm::cross(p.vertices[i] - p.vertices[0], p.vertices[i + 1] - p.vertices[0]);
  return 0.5 * glm::dot(s, p.plane.normal);
}

double TotalArea(const std::vector<BspPolygon>& ps) {
  double a = 0.0;
  for (const auto& p : ps) a += PolygonArea(p);
  return a;
}

// Distance along the ray (o, d) to convex polygon p, or -1 if missed.
double RayPolygon(const Vec3& o, const Vec3& d, const BspPolygon& p) {
  const double denom = glm::dot(p.plane.normal, d);
  if (std::abs(denom) < 1e-12) return -1;
  const double t = (p.plane.offset - glm::dot(p.plane.normal, o)) / denom;
  if (t <= 0) return -1;
  const Vec3 x = o + t * d;
  const std::size_t n = p.vertices.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& a = p.vertices[i];
    const Vec3& b = p.vertices[(i + 1) % n];
    // Strictly inside: a ray through a shared edge is a tie, not an overlap.
    if (glm::dot(glm::cross(b - a, x - a), p.plane.normal) < 1e-9 * glm::length(b - a)) return -1;
  }
  return t;
}

TEST(BspTreeTest, RejectsBadInput) {
  Mesh box = BoxMesh(Vec3(0), Vec3(1));
  Mesh nan = box;
  nan.positions[6].z = std::nan("");
  auto r = BspTree::Build(nan);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code(), ErrorCode::kInvalidArgument);
  EXPECT_NE(r.error().message().find("vertex 6"), std::string::npos) << r.error().message();
  Mesh bad = box;
  bad.triangles[0][0] = 8;
  EXPECT_FALSE(BspTree::Build(bad).ok());
  for (double eps : {0.0, -1e-9, 1e-2, std::nan("")}) {
    BspOptions o;
    o.planeEpsilon = eps;
    auto e = BspTree::Build(box, o);
    ASSERT_FALSE(e.ok()) << eps;
    EXPECT_NE(e.error().message().find("planeEpsilon"), std::string::npos);
  }
  BspPolygon two;
  two.vertices = {Vec3(0), Vec3(1, 0, 0)};
  auto p = BspTree::FromPolygons({two}, 1e-9);
  ASSERT_FALSE(p.ok());
  EXPECT_NE(p.error().message().find("polygon 0 has 2 vertices"), std::string::npos);
  EXPECT_FALSE(BspTree::FromPolygons({}, 0.0).ok());
  // The empty mesh is the empty tree.
  auto empty = BspTree::Build(Mesh{});
  ASSERT_TRUE(empty.ok());
  EXPECT_EQ(empty->PolygonCount(), 0u);
  EXPECT_EQ(empty->Depth(), 0u);
  EXPECT_TRUE(empty->BackToFront(Vec3(1)).empty());
}

TEST(BspTreeTest, SplitPolygonClassifiesAndCutsSharedEdgesIdentically) {
  // Two triangles of the unit square sharing the diagonal (0,0)-(1,1), cut by x = 0.3.
  BspPolygon t1, t2;
  t1.vertices = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0)};
  t2.vertices = {Vec3(0, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)};
  t1.plane = t2.plane = {Vec3(0, 0, 1), 0.0};
  t1.sourceId = 4;
  const BspPlane cut{Vec3(1, 0, 0), 0.3};
  std::vector<BspPolygon> cf, cb, f, b;
  SplitPolygon(t1, cut, 1e-9, cf, cb, f, b);
  SplitPolygon(t2, cut, 1e-9, cf, cb, f, b);
  ASSERT_EQ(f.size(), 2u);
  ASSERT_EQ(b.size(), 2u);
  EXPECT_TRUE(cf.empty() && cb.empty());
  EXPECT_NEAR(TotalArea(f), 0.7, 1e-15);
  EXPECT_NEAR(TotalArea(b), 0.3, 1e-15);
  EXPECT_EQ(f[0].sourceId, 4u);
  // The diagonal's cut point, computed by both triangles, is the same double triple.
  auto has = [](const BspPolygon& p, const Vec3& v) {
    return std::find(p.vertices.begin(), p.vertices.end(), v) != p.vertices.end();
  };
  Vec3 cutPoint(-1);
  for (const Vec3& v : f[0].vertices)
    if (std::abs(v.x - 0.3) < 1e-12 && std::abs(v.y - 0.3) < 1e-12) cutPoint = v;
  ASSERT_NE(cutPoint, Vec3(-1));
  EXPECT_TRUE(has(f[1], cutPoint));
  EXPECT_TRUE(has(b[0], cutPoint));
  EXPECT_TRUE(has(b[1], cutPoint));
  // Coplanar polygons go by orientation.
  cf.clear();
  cb.clear();
  SplitPolygon(t1, {Vec3(0, 0, 1), 1e-12}, 1e-9, cf, cb, f, b);
  SplitPolygon(t1, {Vec3(0, 0, -1), 0.0}, 1e-9, cf, cb, f, b);
  EXPECT_EQ(cf.size(), 1u);
  EXPECT_EQ(cb.size(), 1u);
}

TEST(BspTreeTest, ConvexSolidIsAChainAndClipsAnalytically) {
  auto tree = BspTree::Build(BoxMesh(Vec3(0), Vec3(1)));
  ASSERT_TRUE(tree.ok());
  // Every face of a convex solid lies behind every other face's plane: no cuts, and the
  // coplanar second triangle of each face joins its node: six nodes in a chain.
  EXPECT_EQ(tree->PolygonCount(), 12u);
  EXPECT_EQ(tree->NodeCount(), 6u);
  EXPECT_EQ(tree->Depth(), 6u);
  EXPECT_NEAR(TotalArea(tree->Polygons()), 6.0, 1e-15);
  // A big square through the cube at z = 0.5 keeps its area outside the unit square.
  BspPolygon sq;
  sq.vertices = {Vec3(-1, -1, 0.5), Vec3(2, -1, 0.5), Vec3(2, 2, 0.5), Vec3(-1, 2, 0.5)};
  sq.plane = {Vec3(0, 0, 1), 0.5};
  std::vector<BspPolygon> out = tree->Clip({sq});
  EXPECT_NEAR(TotalArea(out), 9.0 - 1.0, 1e-14);
  // A polygon entirely outside, though cut by the extensions of several face planes, comes
  // back whole.
  BspPolygon far;
  far.vertices = {Vec3(-1, -1, 3), Vec3(2, -1, 3), Vec3(2, 2, 3), Vec3(-1, 2, 3)};
  far.plane = {Vec3(0, 0, 1), 3.0};
  std::vector<BspPolygon> whole = tree->Clip({far});
  ASSERT_EQ(whole.size(), 1u);
  EXPECT_EQ(whole[0].vertices, far.vertices);
  // Declared bounds settle it without descending, with the same answer; inverted, the far
  // polygon is inside the complement and dropped.
  BspTree bounded = *tree;
  AABB unit;
  unit.Extend(Vec3(0));
  unit.Extend(Vec3(1));
  bounded.SetSolidBounds(unit);
  std::vector<BspPolygon> viaBounds = bounded.Clip({far});
  ASSERT_EQ(viaBounds.size(), 1u);
  EXPECT_EQ(viaBounds[0].vertices, far.vertices);
  EXPECT_NEAR(TotalArea(bounded.Clip({sq})), 8.0, 1e-14);  // overlapping: clipped as before
  bounded.Invert();
  EXPECT_TRUE(bounded.Clip({far}).empty());
  EXPECT_NEAR(TotalArea(bounded.Clip({sq})), 1.0, 1e-14);
  // Inverted, the tree keeps the inside instead.
  BspTree inv = *tree;
  inv.Invert();
  EXPECT_NEAR(TotalArea(inv.Clip({sq})), 1.0, 1e-14);
  EXPECT_NEAR(TotalArea(inv.Polygons()), 6.0, 1e-15);  // flipped, still counter-clockwise
}

TEST(BspTreeTest, DeepTreesDoNotOverflowTheStack) {
  Mesh s = SphereMesh(1.0, 64, 32);  // 4032 triangles, a chain of almost that depth
  auto tree = BspTree::Build(s);
  ASSERT_TRUE(tree.ok());
  EXPECT_GT(tree->Depth(), 2000u);
  EXPECT_NEAR(TotalArea(tree->Polygons()), SurfaceArea(s), 1e-9);
  EXPECT_EQ(tree->BackToFront(Vec3(5, 0, 0)).size(), tree->PolygonCount());
}

// A scene of separate solids; for several eyes, the order must be a permutation in which,
// along every sampled ray, nearer hits come later.
Mesh PainterScene() {
  Mesh scene = BoxMesh(Vec3(0), Vec3(1));
  scene.SetSourceId(1);
  Mesh b2 = BoxMesh(Vec3(1.5, 0.2, -0.3), Vec3(2.5, 1.1, 0.9));
  b2.SetSourceId(2);
  Mesh s3 = SphereMesh(0.6, 16, 8, Vec3(0.7, 2.0, 0.4));
  s3.SetSourceId(3);
  Mesh b4 = BoxMesh(Vec3(-0.5, -0.4, 1.6), Vec3(2.2, 2.4, 1.9));  // a slab over the others
  b4.SetSourceId(4);
  scene.Append(b2);
  scene.Append(s3);
  scene.Append(b4);
  return scene;
}

// Torus around z (major R, minor r), a non-convex shape whose faces occlude each other.
Mesh TorusMesh(double R, double r, int nu, int nv) { return test::TorusGrid(R, r, nu, nv); }

// For several eyes, the order must be a permutation in which, along every sampled ray,
// nearer hits come later; the painter's mesh keeps area and source ids.
void ExpectPainterOrder(const Mesh& scene, const BspTree& treeRef, std::uint32_t sources,
                        const std::vector<Vec3>& eyes) {
  const BspTree* tree = &treeRef;
  const std::vector<BspPolygon> polys = tree->Polygons();
  EXPECT_NEAR(TotalArea(polys), SurfaceArea(scene), 1e-9);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (const Vec3& eye : eyes) {
    std::vector<std::size_t> order = tree->BackToFront(eye);
    ASSERT_EQ(order.size(), polys.size());
    std::vector<std::size_t> rank(polys.size());
    std::vector<bool> seen(polys.size(), false);
    for (std::size_t k = 0; k < order.size(); ++k) {
      ASSERT_LT(order[k], polys.size());
      ASSERT_FALSE(seen[order[k]]);
      seen[order[k]] = true;
      rank[order[k]] = k;
    }
    // Rays through random interior points of every polygon.
    int checkedPairs = 0;
    for (const BspPolygon& target : polys) {
      // A polygon seen edge-on (the eye in its plane: (-3, 1, 0.5) is in the plane y = 1)
      // covers no area on screen: no ray through its interior.
      if (std::abs(target.plane.Distance(eye)) < 1e-9) continue;
      for (int s = 0; s < 3; ++s) {
        double w0 = u(rng) + 0.05, w1 = u(rng) + 0.05, w2 = u(rng) + 0.05;
        std::size_t n = target.vertices.size();
        Vec3 x =
            (w0 * target.vertices[0] + w1 * target.vertices[n / 2] + w2 * target.vertices[n - 1]) /
            (w0 + w1 + w2);
        Vec3 d = glm::normalize(x - eye);
        std::vector<std::pair<double, std::size_t>> hits;
        for (std::size_t i = 0; i < polys.size(); ++i) {
          double t = RayPolygon(eye, d, polys[i]);
          if (t > 0) hits.emplace_back(t, i);
        }
        std::sort(hits.begin(), hits.end());
        for (std::size_t h = 1; h < hits.size(); ++h) {
          if (hits[h].first - hits[h - 1].first < 1e-9) continue;  // shared edge: a tie
          // hits[h-1] is nearer: it must be drawn later.
          EXPECT_GT(rank[hits[h - 1].second], rank[hits[h].second])
              << "eye " << eye.x << " " << eye.y << " " << eye.z << " polys " << hits[h - 1].second
              << " (t " << hits[h - 1].first << ", src " << polys[hits[h - 1].second].sourceId
              << ") and " << hits[h].second << " (t " << hits[h].first << ", src "
              << polys[hits[h].second].sourceId << ")";
          ++checkedPairs;
        }
      }
    }
    EXPECT_GT(checkedPairs, 500);
    // The triangulated painter's mesh keeps the order, the area and the source ids.
    Mesh m = tree->BackToFrontMesh(eye);
    EXPECT_NEAR(SurfaceArea(m), SurfaceArea(scene), 1e-9);
    ASSERT_EQ(m.sourceIds.size(), m.triangles.size());
    for (std::uint32_t id = 1; id <= sources; ++id) {
      double want = 0, got = 0;
      for (std::size_t t = 0; t < scene.TriangleCount(); ++t)
        if (scene.SourceId(t) == std::uint32_t(id)) {
          const auto& tr = scene.triangles[t];
          want += 0.5 * glm::length(glm::cross(scene.positions[tr[1]] - scene.positions[tr[0]],
                                               scene.positions[tr[2]] - scene.positions[tr[0]]));
        }
      for (std::size_t t = 0; t < m.TriangleCount(); ++t)
        if (m.sourceIds[t] == std::uint32_t(id)) {
          const auto& tr = m.triangles[t];
          got += 0.5 * glm::length(glm::cross(m.positions[tr[1]] - m.positions[tr[0]],
                                              m.positions[tr[2]] - m.positions[tr[0]]));
        }
      EXPECT_NEAR(got, want, 1e-9) << "source " << id;
    }
  }
}

TEST(BspTreeTest, BackToFrontIsAPainterOrder) {
  const Mesh scene = PainterScene();
  auto tree = BspTree::Build(scene);
  ASSERT_TRUE(tree.ok());
  ExpectPainterOrder(
      scene, *tree, 4,
      {Vec3(6, -4, 5), Vec3(-3, 1, 0.5), Vec3(1, 1, 10), Vec3(1.2, 0.5, 1.3), Vec3(0.7, 2.0, -5)});
}

TEST(BspTreeTest, ChosenSplitPlanesCutLessAndKeepThePainterOrder) {
  Mesh torus = TorusMesh(2.0, 0.6, 24, 12);
  torus.SetSourceId(1);
  Mesh scene = torus;
  Mesh s = SphereMesh(0.5, 12, 6, Vec3(0, 0, 0.2));  // in the hole
  s.SetSourceId(2);
  scene.Append(s);
  auto first = BspTree::Build(scene);
  BspOptions o;
  o.splitCandidates = 16;
  auto chosen = BspTree::Build(scene, o);
  ASSERT_TRUE(first.ok() && chosen.ok());
  EXPECT_LT(chosen->PolygonCount(), first->PolygonCount());
  EXPECT_LT(chosen->Depth(), first->Depth());
  for (const BspTree* t : {&*first, &*chosen})
    ExpectPainterOrder(scene, *t, 2, {Vec3(5, -4, 3), Vec3(0.1, 0.2, 4), Vec3(-6, 0.5, -0.2)});
  for (int bad : {0, 65}) {
    o.splitCandidates = bad;
    auto e = BspTree::Build(scene, o);
    ASSERT_FALSE(e.ok());
    EXPECT_NE(e.error().message().find("(" + std::to_string(bad) + ")"), std::string::npos);
  }
}

TEST(BspTreeTest, BuildIsDeterministic) {
  Mesh s = SphereMesh(1.0, 24, 12);
  s.Append(BoxMesh(Vec3(-0.5), Vec3(1.5)));
  auto a = BspTree::Build(s);
  auto b = BspTree::Build(s);
  ASSERT_TRUE(a.ok() && b.ok());
  std::vector<BspPolygon> pa = a->Polygons(), pb = b->Polygons();
  ASSERT_EQ(pa.size(), pb.size());
  for (std::size_t i = 0; i < pa.size(); ++i) {
    EXPECT_EQ(pa[i].vertices, pb[i].vertices);
    EXPECT_EQ(pa[i].sourceTriangle, pb[i].sourceTriangle);
  }
  EXPECT_EQ(a->BackToFront(Vec3(3, 2, 1)), b->BackToFront(Vec3(3, 2, 1)));
}

}  // namespace
}  // namespace coons::kernel
