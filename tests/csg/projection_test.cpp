// projection(): shadows and sections of solids, against analytic areas and against an
// independent computation in the test (the convex hull of a convex solid's vertices is its
// shadow; the hull of the edge crossings is its section).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "coons/csg/evaluate.h"
#include "coons/kernel/mesh.h"
#include "coons/tessellate/fragments.h"

namespace coons::csg {
namespace {

using kernel::Vec2;

NodePtr Project(bool cut, std::vector<NodePtr> children) {
  return MakeNode(ProjectionNode{cut, std::move(children)});
}

Result<kernel::Region2> Eval(const NodePtr& n) {
  auto r = EvaluateShape(n);
  if (!r.ok()) return std::move(r).error();
  return r->region;
}

// Area of the convex hull of `p` (monotone chain), written here independently of the kernel.
double HullArea(std::vector<Vec2> p) {
  std::sort(p.begin(), p.end(),
            [](Vec2 a, Vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  auto cross = [](Vec2 o, Vec2 a, Vec2 b) {
    return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
  };
  std::vector<Vec2> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  double area = 0;
  for (std::size_t i = 0; i < h.size(); ++i) {
    const Vec2 a = h[i], b = h[(i + 1) % h.size()];
    area += a.x * b.y - a.y * b.x;
  }
  return area / 2;
}

constexpr double kStep = 1.0 / 65536.0;

// Where the mesh's edges cross z = 0.
std::vector<Vec2> Crossings(const kernel::Mesh& m) {
  std::vector<Vec2> out;
  for (const kernel::Triangle& t : m.triangles)
    for (int e = 0; e < 3; ++e) {
      const kernel::Vec3 a = m.positions[t[e]], b = m.positions[t[(e + 1) % 3]];
      if ((a.z < 0) == (b.z < 0)) continue;
      const double s = a.z / (a.z - b.z);
      out.emplace_back(a.x + s * (b.x - a.x), a.y + s * (b.y - a.y));
    }
  return out;
}

// The hole a cylinder of radius r (OpenSCAD's default fragments) leaves.
double HoleArea(double r) {
  const int n = tessellate::FragmentCount(r, {});
  return 0.5 * n * r * r * std::sin(2 * std::numbers::pi / n);
}

TEST(Projection, ShadowOfARotatedCube) {
  auto r = Eval(Project(false, {Rotate({0, 0, 30}, {Cube({10, 10, 10}, true)})}));
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  EXPECT_TRUE(r->sanitized);
  ASSERT_EQ(r->outlines.size(), 1u);
  EXPECT_EQ(r->outlines[0].size(), 4u);
  EXPECT_NEAR(kernel::Area(*r), 100.0, 40 * kStep);
}

TEST(Projection, ShadowOfAConvexSolidIsTheHullOfItsVertices) {
  const NodePtr solid = Rotate({25, 40, 10}, {Sphere(10, {.fn = 40})});
  auto mesh = Evaluate(solid);
  ASSERT_TRUE(mesh.ok());
  std::vector<Vec2> points;
  for (const kernel::Vec3& p : mesh->mesh.positions) points.emplace_back(p.x, p.y);
  auto r = Eval(Project(false, {solid}));
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  ASSERT_EQ(r->outlines.size(), 1u);
  EXPECT_NEAR(kernel::Area(*r), HullArea(points), 2 * std::numbers::pi * 10 * 2 * kStep);
}

TEST(Projection, ShadowKeepsHolesAndSeparateParts) {
  // A 20-cube with a vertical hole of radius 5, and a separate cube beside it.
  NodePtr drilled = Difference({Cube({20, 20, 20}, true), Cylinder(30, 5, 5, true)});
  auto r = Eval(Project(false, {drilled, Translate({30, 0, 0}, {Cube({2, 2, 2})})}));
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  ASSERT_EQ(r->outlines.size(), 3u);
  // The hole is the cylinder's regular polygon of radius 5.
  EXPECT_NEAR(kernel::Area(*r), 400.0 - HoleArea(5) + 4.0, 1e-3);
  // Tipped over, the hole is covered: the shadow is the cube's square.
  auto side = Eval(Project(false, {Rotate({90, 0, 0}, {drilled})}));
  ASSERT_TRUE(side.ok());
  ASSERT_EQ(side->outlines.size(), 1u);
  EXPECT_NEAR(kernel::Area(*side), 400.0, 1e-3);
}

TEST(Projection, ShadowOfOverhangs) {
  // A T: a 2 x 2 post under a 10 x 2 bar; the bar's shadow covers the post's.
  NodePtr t = Union({Cube({2, 2, 10}), Translate({-4, 0, 10}, {Cube({10, 2, 1})})});
  auto r = Eval(Project(false, {t}));
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  ASSERT_EQ(r->outlines.size(), 1u);
  EXPECT_DOUBLE_EQ(kernel::Area(*r), 20.0);
}

TEST(Projection, OverlappingChildrenAreUnited) {
  // Two 10 x 10 x 10 cubes overlapping in 5 x 5 x 10, and a 2D child, which is left out.
  std::vector<NodePtr> children = {
      Cube({10, 10, 10}, true), Translate({5, 5, 0}, {Cube({10, 10, 10}, true)}),
      Shape(kernel::Region2{{{{50, 50}, {60, 50}, {60, 60}}}, true}, "polygon")};
  for (bool cut : {false, true}) {
    SCOPED_TRACE(cut);
    auto r = Eval(Project(cut, children));
    ASSERT_TRUE(r.ok()) << r.error().ToString();
    ASSERT_EQ(r->outlines.size(), 1u);
    EXPECT_EQ(r->outlines[0].size(), 8u);
    EXPECT_DOUBLE_EQ(kernel::Area(*r), 175.0);
  }
}

TEST(Projection, SectionOfACubeThroughAndOnThePlane) {
  for (double z : {-5.0, 0.0, -10.0}) {  // through the middle, bottom on z = 0, top on z = 0
    SCOPED_TRACE(z);
    auto r = Eval(Project(true, {Translate({0, 0, z}, {Cube({10, 6, 10})})}));
    ASSERT_TRUE(r.ok()) << r.error().ToString();
    ASSERT_EQ(r->outlines.size(), 1u);
    EXPECT_DOUBLE_EQ(kernel::Area(*r), 60.0);
  }
  auto miss = Eval(Project(true, {Translate({0, 0, 5}, {Cube({2, 2, 2})})}));
  ASSERT_TRUE(miss.ok());
  EXPECT_TRUE(miss->Empty());
  auto empty = Eval(Project(false, {}));
  ASSERT_TRUE(empty.ok());
  EXPECT_TRUE(empty->Empty());
}

TEST(Projection, SectionOfAConvexSolidIsTheHullOfItsEdgeCrossings) {
  const NodePtr solid = Translate({1, 2, 3}, {Rotate({25, 40, 10}, {Sphere(10, {.fn = 36})})});
  auto mesh = Evaluate(solid);
  ASSERT_TRUE(mesh.ok());
  const std::vector<Vec2> crossings = Crossings(mesh->mesh);
  auto r = Eval(Project(true, {solid}));
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  ASSERT_EQ(r->outlines.size(), 1u);
  EXPECT_NEAR(kernel::Area(*r), HullArea(crossings), 2 * std::numbers::pi * 10 * 2 * kStep);
}

TEST(Projection, SectionOfADrilledCubeHasAHole) {
  NodePtr drilled = Difference({Cube({20, 20, 20}, true), Cylinder(30, 5, 5, true)});
  auto r = Eval(Project(true, {drilled}));
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  ASSERT_EQ(r->outlines.size(), 2u);
  EXPECT_NEAR(kernel::Area(*r), 400.0 - HoleArea(5), 1e-3);
}

TEST(Projection, AnOpenMeshDoesNotCrash) {
  // A cube without its top and one side: not a solid, but projection must still answer.
  auto cube = Evaluate(Cube({4, 4, 4}, true));
  ASSERT_TRUE(cube.ok());
  auto open = std::make_shared<kernel::Mesh>(cube->mesh);
  open->triangles.resize(open->triangles.size() - 4);
  open->sourceIds.clear();
  for (bool cut : {false, true}) {
    auto r = Eval(Project(cut, {FromMesh(open, "import")}));
    if (r.ok()) EXPECT_TRUE(r->sanitized || r->Empty());
  }
}

TEST(Projection, LargeMeshes) {
  // About 100k triangles: a sphere of 320 fragments (160 rings), shadow and section.
  const NodePtr solid = Rotate({10, 20, 0}, {Sphere(10, {.fn = 320})});
  auto mesh = Evaluate(solid);
  ASSERT_TRUE(mesh.ok());
  ASSERT_GE(mesh->mesh.TriangleCount(), 100000u);
  std::vector<Vec2> points;
  for (const kernel::Vec3& p : mesh->mesh.positions) points.emplace_back(p.x, p.y);
  auto shadow = Eval(Project(false, {solid}));
  ASSERT_TRUE(shadow.ok()) << shadow.error().ToString();
  EXPECT_NEAR(kernel::Area(*shadow), HullArea(points), 2 * std::numbers::pi * 10 * 2 * kStep);
  auto cut = Eval(Project(true, {solid}));
  ASSERT_TRUE(cut.ok()) << cut.error().ToString();
  EXPECT_NEAR(kernel::Area(*cut), HullArea(Crossings(mesh->mesh)),
              2 * std::numbers::pi * 10 * 2 * kStep);
}

}  // namespace
}  // namespace coons::csg
