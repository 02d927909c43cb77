// BooleanEngine::ToMeshWithRounding: which vertices rounding the exact result moved, and the
// shortened self-intersection check after rounding that relies on it.
#include <gtest/gtest.h>

#include <set>

#include "coons/csg/boolean_engine.h"
#include "coons/csg/evaluate.h"
#include "coons/kernel/mesh_checks.h"
#include "coons/tessellate/primitives.h"

namespace coons::csg {
namespace {

using kernel::Mesh;
using kernel::Vec3;

Mesh Box(Vec3 lo, Vec3 hi) {
  tessellate::CubeSpec spec;
  spec.size = hi - lo;
  Mesh m = tessellate::CubeMesh(spec).value();
  for (Vec3& p : m.positions) p += lo;
  return m;
}

Result<BooleanEngine::Rounded> Combine(BooleanEngine& engine, BooleanOp op, const Mesh& a,
                                       const Mesh& b) {
  COONS_ASSIGN_OR_RETURN(SolidPtr sa, engine.FromMesh(a));
  COONS_ASSIGN_OR_RETURN(SolidPtr sb, engine.FromMesh(b));
  COONS_ASSIGN_OR_RETURN(SolidPtr r, engine.Boolean(op, {sa, sb}));
  return engine.ToMeshWithRounding(r);
}

TEST(RoundingReport, CutsAtDoublesMoveNothing) {
  // Every intersection point of these boxes has coordinates that are doubles.
  auto engine = MakeExactEngine();
  auto r = Combine(*engine, BooleanOp::kUnion, Box(Vec3(0), Vec3(2)),
                   Box(Vec3(1, 0.5, 0.5), Vec3(3, 1.5, 1.5)));
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  ASSERT_TRUE(r->movedVertices.has_value());
  ASSERT_EQ(r->movedVertices->size(), r->mesh.positions.size());
  for (std::uint8_t m : *r->movedVertices) EXPECT_EQ(m, 0);
}

TEST(RoundingReport, OnlyConstructedPointsMove) {
  // A box minus a tilted box: the cut points are rational, not doubles; the corners of the
  // inputs that survive are exact.
  auto engine = MakeExactEngine();
  const Mesh a = Box(Vec3(0), Vec3(1));
  Mesh b = Box(Vec3(0.3), Vec3(2));
  b = b.Transformed(kernel::Transform::RotateAxis(7, {1, 2, 3}));
  auto r = Combine(*engine, BooleanOp::kDifference, a, b);
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  ASSERT_TRUE(r->movedVertices.has_value());
  ASSERT_EQ(r->movedVertices->size(), r->mesh.positions.size());
  std::set<std::array<double, 3>> inputs;
  for (const Mesh* m : std::initializer_list<const Mesh*>{&a, &b})
    for (const Vec3& p : m->positions) inputs.insert({p.x, p.y, p.z});
  std::size_t moved = 0;
  for (std::size_t v = 0; v < r->mesh.positions.size(); ++v) {
    const Vec3& p = r->mesh.positions[v];
    const bool input = inputs.count({p.x, p.y, p.z}) > 0;
    // An input corner is exact; a vertex that is not one is a cut point, which rounding moved.
    EXPECT_EQ((*r->movedVertices)[v], input ? 0 : 1) << "vertex " << v;
    moved += (*r->movedVertices)[v];
  }
  EXPECT_GT(moved, 0u);
}

TEST(RoundingReport, BspEngineAndNefResultsReportNothing) {
  auto bsp = MakeBspEngine();
  auto r = Combine(*bsp, BooleanOp::kUnion, Box(Vec3(0), Vec3(2)), Box(Vec3(1), Vec3(3)));
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  EXPECT_FALSE(r->movedVertices.has_value());
  // Boxes touching along an edge: a Nef result whose split edge copies coincide.
  auto exact = MakeExactEngine();
  r = Combine(*exact, BooleanOp::kUnion, Box(Vec3(0), Vec3(1)), Box(Vec3(1, 1, 0), Vec3(2, 2, 1)));
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  EXPECT_FALSE(r->movedVertices.has_value());
}

TEST(RoundingReport, EvaluateResultsPassTheFullCheck) {
  // The check after rounding only looks at moved triangles; the complete check agrees.
  for (const NodePtr& root :
       {Difference({Cube({2, 2, 2}, true), Sphere(1.2, {24, 12, 2})}),
        Union({Sphere(1, {32, 16, 2}), Translate({0.7, 0.1, 0.2}, {Sphere(1, {32, 16, 2})})}),
        Intersection({Cube({2, 2, 2}, true),
                      Rotate({10, 20, 30}, {Cylinder(3, 0.9, 0.9, true, {40, 12, 2})})})}) {
    auto model = Evaluate(root);
    ASSERT_TRUE(model.ok()) << model.error().ToString();
    EXPECT_TRUE(model->warnings.empty());
    EXPECT_TRUE(model->repairs.empty());
    kernel::MeshReport full = kernel::CheckMesh(model->mesh);
    EXPECT_TRUE(full.Valid()) << full.Summary();
  }
}

}  // namespace
}  // namespace coons::csg
