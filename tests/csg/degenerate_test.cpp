// The exact engine on touching, coplanar and nearly coplanar input: every case asserts the
// topology and the measures of the result.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "coons/csg/evaluate.h"
#include "coons/kernel/mesh_checks.h"
#include "coons/kernel/mesh_measures.h"
#include "coons/tessellate/primitives.h"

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
  EXPECT_TRUE(Eval(Difference({Rotate({10, 20, 30}, {sphere}), Rotate({10, 20, 30}, {sphere})})).Empty());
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
  // The shared edge is duplicated: the result is 2-manifold, two closed parts that touch.
  EXPECT_TRUE(r.Closed());
  EXPECT_TRUE(r.EdgeManifold());
  EXPECT_TRUE(r.VertexManifold());
  EXPECT_TRUE(r.Oriented());
  EXPECT_EQ(kernel::Genus(m), 0);
}

TEST(Degenerate, CubesTouchingAtACornerStayTwoComponents) {
  NodePtr cube = Cube({1, 1, 1});
  Mesh m = Eval(Union({cube, Translate({1, 1, 1}, {cube})}));
  EXPECT_EQ(kernel::ConnectedComponents(m), 2u);
  EXPECT_NEAR(kernel::SignedVolume(m), 2.0, 1e-12);
  kernel::MeshReport r = Check(m);
  EXPECT_TRUE(r.Closed());
  EXPECT_TRUE(r.VertexManifold());
  EXPECT_TRUE(r.Oriented());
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

// Random unions and differences of transformed cubes, each step checked: a valid closed
// manifold whose volume matches a Monte-Carlo estimate of the same set expression (each cube
// is convex, so membership of a sample point is exact).
struct RandomCube {
  kernel::Transform xf;
  Mesh mesh;
  bool subtract;
};

bool InsideConvex(const Mesh& m, const Vec3& p) {
  for (std::size_t t = 0; t < m.TriangleCount(); ++t)
    if (glm::dot(p - m.positions[m.triangles[t][0]], m.FaceNormal(t)) > 0) return false;
  return true;
}

void Fuzz(int steps, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto component = [&]() {
    double m = 0.1 * std::pow(100.0, unit(rng));  // |c| in [0.1, 10], log-uniform
    return unit(rng) < 0.5 ? -m : m;
  };
  auto engine = MakeExactEngine();
  std::vector<RandomCube> cubes;
  SolidPtr acc;
  for (int k = 0; k < steps; ++k) {
    RandomCube c;
    Vec3 size(std::abs(component()), std::abs(component()), std::abs(component()));
    size = glm::clamp(size, Vec3(0.5), Vec3(4.0));
    Vec3 angles(360 * unit(rng), 360 * unit(rng), 360 * unit(rng));
    Vec3 offset(component() * 0.2, component() * 0.2, component() * 0.2);
    c.xf = kernel::Transform::Translate(offset) * kernel::Transform::RotateEuler(angles);
    c.mesh = tessellate::CubeMesh({size, true})->Transformed(c.xf);
    c.subtract = k > 0 && unit(rng) < 0.4;
    c.mesh.SetSourceId(static_cast<std::uint32_t>(k));
    auto solid = engine->FromMesh(c.mesh);
    ASSERT_TRUE(solid.ok()) << solid.error().ToString();
    if (!acc) {
      acc = *solid;
    } else {
      auto next = engine->Boolean(c.subtract ? kernel::BooleanOp::kDifference : kernel::BooleanOp::kUnion,
                                  {acc, *solid});
      ASSERT_TRUE(next.ok()) << "step " << k << ": " << next.error().ToString();
      acc = *next;
    }
    cubes.push_back(std::move(c));
    auto mesh = engine->ToMesh(acc);
    ASSERT_TRUE(mesh.ok());
    kernel::MeshReport r = kernel::CheckMesh(*mesh);
    ASSERT_TRUE(r.Valid()) << "step " << k << ": " << r.Summary();
    // Monte-Carlo volume of the same expression inside the result's bounding box.
    kernel::AABB box = kernel::Bounds(*mesh);
    if (box.Empty()) continue;
    const int n = 20000;
    int hits = 0;
    std::uniform_real_distribution<double> ux(box.min.x, box.max.x), uy(box.min.y, box.max.y),
        uz(box.min.z, box.max.z);
    for (int s = 0; s < n; ++s) {
      Vec3 p(ux(rng), uy(rng), uz(rng));
      bool in = false;
      for (const RandomCube& q : cubes) {
        if (q.subtract) in = in && !InsideConvex(q.mesh, p);
        else in = in || InsideConvex(q.mesh, p);
      }
      hits += in;
    }
    const double boxVolume = box.Size().x * box.Size().y * box.Size().z;
    const double frac = double(hits) / n;
    const double sigma = boxVolume * std::sqrt(std::max(frac * (1 - frac), 1.0 / n) / n);
    EXPECT_NEAR(kernel::SignedVolume(*mesh), boxVolume * frac, 5 * sigma) << "step " << k;
  }
}

TEST(Degenerate, RandomCubeFuzzShort) { Fuzz(12, 20261213); }

}  // namespace
}  // namespace coons::csg
