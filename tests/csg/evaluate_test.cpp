#include "coons/csg/evaluate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "coons/csg/structural_hash.h"
#include "coons/kernel/mesh_checks.h"
#include "coons/kernel/mesh_measures.h"
#include "coons/tessellate/primitives.h"

namespace coons::csg {
namespace {

using kernel::Mesh;
using kernel::Vec3;

void ExpectValid(const Mesh& m) {
  kernel::MeshReport r = kernel::CheckMesh(m);
  EXPECT_TRUE(r.Valid()) << r.Summary();
}

double MeshVolume(const NodePtr& leaf) {
  auto m = std::visit(
      [](const auto& s) -> Result<Mesh> {
        using T = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<T, tessellate::SphereSpec>)
          return tessellate::SphereMesh(s);
        else if constexpr (std::is_same_v<T, tessellate::CubeSpec>)
          return tessellate::CubeMesh(s);
        else if constexpr (std::is_same_v<T, tessellate::CylinderSpec>)
          return tessellate::CylinderMesh(s);
        else
          return MakeError(ErrorCode::kInternal, "not a primitive");
      },
      leaf->kind());
  return kernel::SignedVolume(*m);
}

TEST(Evaluate, CubeMinusSphereAtCornerHasExactVolume) {
  // The sphere polyhedron is symmetric about the three planes through its centre ($fn a
  // multiple of 4, rings symmetric about the equator), so the corner cube holds exactly one
  // eighth of it.
  NodePtr sphere = Sphere(6.0, {32, 12, 2});
  NodePtr tree = Difference({Cube({10, 10, 10}), Translate({10, 10, 10}, {sphere})});
  auto model = Evaluate(tree);
  ASSERT_TRUE(model.ok()) << model.error().ToString();
  const double expected = 1000.0 - MeshVolume(sphere) / 8.0;
  EXPECT_NEAR(kernel::SignedVolume(model->mesh), expected, 1e-9 * expected);
  EXPECT_EQ(kernel::Genus(model->mesh), 0);
  EXPECT_EQ(kernel::ConnectedComponents(model->mesh), 1u);
  ExpectValid(model->mesh);
}

TEST(Evaluate, CutFacesTakeTheSourceIdOfTheSurfaceTheyLieOn) {
  NodePtr tree =
      Difference({Color({1, 0, 0, 1}, {Cube({10, 10, 10})}),
                  Color({0, 0, 1, 1}, {Translate({10, 10, 10}, {Sphere(6.0, {32, 12, 2})})})});
  auto model = Evaluate(tree);
  ASSERT_TRUE(model.ok());
  ASSERT_EQ(model->sources.size(), 2u);
  EXPECT_EQ(model->sources[0].kind, "cube");
  EXPECT_EQ(*model->sources[1].color, kernel::Vec4(0, 0, 1, 1));
  const Mesh& m = model->mesh;
  ASSERT_EQ(m.sourceIds.size(), m.TriangleCount());
  for (std::size_t t = 0; t < m.TriangleCount(); ++t) {
    Vec3 c = (m.positions[m.triangles[t][0]] + m.positions[m.triangles[t][1]] +
              m.positions[m.triangles[t][2]]) /
             3.0;
    // Triangles on the cube's faces lie on a coordinate plane 0 or 10; the rest are cut
    // from the sphere, at distance <= 6 from its centre.
    bool onSphere = glm::length(c - Vec3(10.0)) < 6.0 - 1e-9 && std::abs(c.x - 10) > 1e-9 &&
                    std::abs(c.y - 10) > 1e-9 && std::abs(c.z - 10) > 1e-9;
    EXPECT_EQ(m.sourceIds[t], onSphere ? 1u : 0u) << "triangle " << t;
  }
}

TEST(Evaluate, MaterialIdsReachTheSourcesAndTheOutermostColourAndMaterialWin) {
  // Three disjoint cubes: one under a material, one under a material inside a plain colour
  // (the colour is the outer one and wins; the material still reaches the leaf), one under
  // two materials (the outer one wins).
  NodePtr tree = Union(
      {Material({0.2, 0.4, 0.6, 1}, 7, {Cube({1, 1, 1})}),
       Color({1, 0, 0, 1}, {Material({0, 1, 0, 1}, 3, {Translate({3, 0, 0}, {Cube({1, 1, 1})})})}),
       Material({0, 0, 1, 1}, 5,
                {Material({1, 1, 1, 1}, 6, {Translate({6, 0, 0}, {Cube({1, 1, 1})})})})});
  EXPECT_EQ(tree->children()[0]->Name(), "material");
  auto model = Evaluate(tree);
  ASSERT_TRUE(model.ok()) << model.error().ToString();
  ASSERT_EQ(model->sources.size(), 3u);
  const Mesh& m = model->mesh;
  for (std::size_t t = 0; t < m.TriangleCount(); ++t) {
    const double x = m.positions[m.triangles[t][0]].x;
    const SourceInfo& s = model->sources.at(m.sourceIds[t]);
    if (x < 2) {
      EXPECT_EQ(s.material, std::optional<std::uint32_t>(7));
      EXPECT_EQ(*s.color, kernel::Vec4(0.2, 0.4, 0.6, 1));
    } else if (x < 5) {
      EXPECT_EQ(s.material, std::optional<std::uint32_t>(3));
      EXPECT_EQ(*s.color, kernel::Vec4(1, 0, 0, 1));
    } else {
      EXPECT_EQ(s.material, std::optional<std::uint32_t>(5));
      EXPECT_EQ(*s.color, kernel::Vec4(0, 0, 1, 1));
    }
  }
  // A plain colour gives no material, and the same cube under another material id is
  // another source (and another cache entry).
  auto plain = Evaluate(Color({1, 0, 0, 1}, {Cube({1, 1, 1})}));
  ASSERT_TRUE(plain.ok());
  EXPECT_FALSE(plain->sources.at(0).material.has_value());
  EXPECT_FALSE(StructurallyEqual(Material({1, 0, 0, 1}, 1, {Cube({1, 1, 1})}),
                                 Material({1, 0, 0, 1}, 2, {Cube({1, 1, 1})})));
}

TEST(Evaluate, UnionOfDisjointCubesHasTwoComponents) {
  auto model = Evaluate(Union({Cube({1, 1, 1}), Translate({3, 0, 0}, {Cube({1, 1, 1})})}));
  ASSERT_TRUE(model.ok());
  EXPECT_EQ(kernel::ConnectedComponents(model->mesh), 2u);
  EXPECT_NEAR(kernel::SignedVolume(model->mesh), 2.0, 1e-12);
  EXPECT_EQ(kernel::Genus(model->mesh), 0);
  ExpectValid(model->mesh);
}

TEST(Evaluate, OverlappingUnionAndIntersection) {
  NodePtr a = Cube({2, 2, 2});
  NodePtr b = Translate({1, 1, 1}, {Cube({2, 2, 2})});
  auto u = Evaluate(Union({a, b}));
  auto i = Evaluate(Intersection({a, b}));
  auto d = Evaluate(Difference({a, b}));
  ASSERT_TRUE(u.ok() && i.ok() && d.ok());
  EXPECT_NEAR(kernel::SignedVolume(u->mesh), 15.0, 1e-12);
  EXPECT_NEAR(kernel::SignedVolume(i->mesh), 1.0, 1e-12);
  EXPECT_NEAR(kernel::SignedVolume(d->mesh), 7.0, 1e-12);
  for (const auto* m : {&u->mesh, &i->mesh, &d->mesh}) {
    ExpectValid(*m);
    EXPECT_EQ(kernel::Genus(*m), 0);
  }
}

// Exact inside tests for convex polyhedra: inside every face plane.
bool InsideConvex(const Mesh& m, const Vec3& p) {
  for (std::size_t t = 0; t < m.TriangleCount(); ++t) {
    const Vec3& a = m.positions[m.triangles[t][0]];
    if (glm::dot(p - a, m.FaceNormal(t)) > 0) return false;
  }
  return true;
}

TEST(Evaluate, RotatedCubeMinusCylinderAgreesWithMonteCarlo) {
  NodePtr cyl = Rotate({30, 20, 0}, {Cylinder(14, 2.5, 2.5, true, {24, 12, 2})});
  NodePtr cube = Rotate({10, 0, 35}, {Cube({8, 8, 8}, true)});
  auto model = Evaluate(Difference({cube, cyl}));
  ASSERT_TRUE(model.ok());
  ExpectValid(model->mesh);
  EXPECT_EQ(kernel::Genus(model->mesh), 1);  // the cylinder drills through
  Mesh cubeMesh = tessellate::CubeMesh({{8, 8, 8}, true})
                      ->Transformed(kernel::Transform::RotateEuler({10, 0, 35}));
  Mesh cylMesh = tessellate::CylinderMesh({14, 2.5, 2.5, true, {24, 12, 2}})
                     ->Transformed(kernel::Transform::RotateEuler({30, 20, 0}));
  // Sample uniformly inside the cube (in its own frame) and count points outside the
  // cylinder: the estimate's relative error is then well under 1e-3.
  const kernel::Transform cubeXf = kernel::Transform::RotateEuler({10, 0, 35});
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> u(-4.0, 4.0);
  const int n = 1000000;
  int hits = 0;
  for (int k = 0; k < n; ++k) {
    Vec3 p = cubeXf.ApplyPoint(Vec3(u(rng), u(rng), u(rng)));
    EXPECT_TRUE(k % 1000 || InsideConvex(cubeMesh, p + 1e-9 * -p));
    hits += !InsideConvex(cylMesh, p);
  }
  const double box = 512.0, frac = double(hits) / n;
  const double estimate = box * frac, sigma = box * std::sqrt(frac * (1 - frac) / n);
  const double volume = kernel::SignedVolume(model->mesh);
  EXPECT_NEAR(volume, estimate, 4 * sigma);
  EXPECT_LT(sigma / estimate, 1e-3);
}

TEST(Evaluate, NonClosedOperandIsAnErrorWithItsNodePath) {
  // A cube polyhedron missing its top face.
  std::vector<Vec3> pts = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                           {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  std::vector<std::vector<std::uint32_t>> faces = {
      {0, 1, 2, 3}, {4, 5, 1, 0}, {5, 6, 2, 1}, {6, 7, 3, 2}, {7, 4, 0, 3}};
  NodePtr open = Polyhedron(pts, faces, FileLoc{"part.scad", 3, 5});
  NodePtr tree =
      Difference({Cube({2, 2, 2}), Translate({0.5, 0.5, 0.5}, {open})}, FileLoc{"part.scad", 1, 1});
  auto model = Evaluate(tree);
  ASSERT_FALSE(model.ok());
  const Error& e = model.error();
  EXPECT_EQ(e.code(), ErrorCode::kGeometry);
  EXPECT_NE(e.message().find("is not closed: 4 boundary edges"), std::string::npos) << e.message();
  ASSERT_EQ(e.nodePath().size(), 2u);
  EXPECT_EQ(e.nodePath()[0], "difference");
  EXPECT_EQ(e.nodePath()[1], "[1] multmatrix");
  EXPECT_EQ(e.loc()->line, 0);  // the transform node was built without a location
  // A lone open surface is not an operand and evaluates as it is.
  auto alone = Evaluate(open);
  ASSERT_TRUE(alone.ok());
  EXPECT_EQ(alone->mesh.TriangleCount(), 10u);
}

TEST(Evaluate, InvalidPrimitiveIsReportedAtItsLocation) {
  NodePtr tree = Union({Cube({1, 1, 1}), Sphere(-2.5, {}, FileLoc{"part.scad", 14, 9})});
  auto model = Evaluate(tree);
  ASSERT_FALSE(model.ok());
  EXPECT_EQ(
      model.error().ToString(),
      "part.scad:14:9: sphere radius must be finite and >= 0 (got -2.5) (node: union/[1] sphere)");
}

TEST(Evaluate, EmptyOperandsFollowSetAlgebra) {
  NodePtr cube = Cube({1, 1, 1});
  NodePtr empty = Sphere(0.0);
  EXPECT_TRUE(Evaluate(Intersection({cube, empty}))->mesh.Empty());
  EXPECT_TRUE(Evaluate(Difference({empty, cube}))->mesh.Empty());
  EXPECT_NEAR(kernel::SignedVolume(Evaluate(Difference({cube, empty}))->mesh), 1.0, 1e-15);
  EXPECT_TRUE(Evaluate(Union({}))->mesh.Empty());
}

TEST(Evaluate, MirrorKeepsSolidsOutward) {
  auto model = Evaluate(Mirror({1, 0, 0}, {Difference({Cube({2, 2, 2}), Cube({1, 1, 3})})}));
  ASSERT_TRUE(model.ok());
  EXPECT_NEAR(kernel::SignedVolume(model->mesh), 6.0, 1e-12);
  ExpectValid(model->mesh);
  EXPECT_LE(kernel::Bounds(model->mesh).max.x, 0.0);
}

TEST(Evaluate, ProgressIsReportedForEveryNode) {
  std::size_t last = 0, total = 0;
  EvaluateOptions opts;
  opts.progress = [&](const Progress& p) {
    EXPECT_GE(p.step, last);
    last = p.step;
    total = p.steps;
  };
  NodePtr tree = Union({Cube({1, 1, 1}), Translate({0.5, 0, 0}, {Cube({1, 1, 1})})});
  ASSERT_TRUE(Evaluate(tree, opts).ok());
  EXPECT_EQ(total, CountNodes(tree));
  EXPECT_EQ(last, total);
}

}  // namespace
}  // namespace coons::csg
