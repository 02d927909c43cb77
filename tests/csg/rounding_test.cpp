// Rounding the exact result to doubles: defects it creates are repaired or reported, never
// returned silently.
#include <gtest/gtest.h>

#include "coons/csg/boolean_engine.h"
#include "coons/csg/evaluate.h"
#include "coons/kernel/mesh_checks.h"
#include "coons/kernel/mesh_measures.h"
#include "coons/tessellate/primitives.h"

namespace coons::csg {
namespace {

TEST(Rounding, GenericResultsNeedNoRepairAndCarryNoWarning) {
  auto model = Evaluate(Difference({Cube({2, 2, 2}, true), Sphere(1.2, {24, 12, 2})}));
  ASSERT_TRUE(model.ok());
  EXPECT_TRUE(model->warnings.empty());
  EXPECT_TRUE(model->repairs.empty());
  EXPECT_TRUE(kernel::CheckMesh(model->mesh).Valid());
}

// Evaluates with the exact engine without near-coplanar snapping, so that what reaches the
// rounding step is the raw exact result.
Result<Model> EvaluateUnsnapped(const NodePtr& root) {
  EvaluateOptions options;
  options.exact.snapTolerance = 0.0;  // no axis snapping of leaves either
  return Evaluate(root, options);
}

// OpenSCAD's issue 13: 8.1 - 9 + 0.9 is 2.2e-16 in doubles, so the second cube's bottom lies a
// hair above the first's top.
NodePtr Issue13() {
  const double z = 8.1 - 9 + 0.9;
  EXPECT_NE(z, 0.0);
  return Union({Cube({10, 10, 5}), Translate({5, 5, z}, {Cube({5, 10, 10})})});
}

// OpenSCAD's issue 517: a cube minus itself rotated 120 degrees about its diagonal. The
// rotation is a permutation of the axes only up to the last bits of sin, cos and 1/sqrt(3).
NodePtr Issue517(const kernel::Vec3& shift = kernel::Vec3(0.0)) {
  NodePtr cube = Cube({10, 10, 10}, true);
  return Difference(
      {cube,
       Translate(shift, {Transformed(kernel::Transform::RotateAxis(120, {1, 1, 1}), {cube})})});
}

TEST(Rounding, SubDoubleStepsAreRepaired) {
  // Unsnapped, the exact union has a step thinner than doubles resolve at this scale, and
  // rounded it would have zero-area walls: the repair merges them away.
  auto model = EvaluateUnsnapped(Issue13());
  ASSERT_TRUE(model.ok()) << model.error().ToString();
  kernel::MeshReport r = kernel::CheckMesh(model->mesh);
  EXPECT_TRUE(r.Valid()) << r.Summary();
  EXPECT_FALSE(model->repairs.empty());  // the repair is said...
  EXPECT_TRUE(model->warnings.empty());  // ...and nothing is left to warn about
  EXPECT_NEAR(kernel::SignedVolume(model->mesh), 875.0, 1e-9);
}

TEST(Rounding, SnappingMakesSubDoubleStepsCoplanar) {
  // With snapping (the default), the second cube's bottom goes onto the first's top plane:
  // the faces merge, and rounding has nothing to repair.
  auto model = Evaluate(Issue13());
  ASSERT_TRUE(model.ok()) << model.error().ToString();
  EXPECT_TRUE(kernel::CheckMesh(model->mesh).Valid());
  EXPECT_TRUE(model->repairs.empty());
  EXPECT_TRUE(model->warnings.empty());
  EXPECT_DOUBLE_EQ(kernel::SignedVolume(model->mesh), 875.0);
  // The bottom went exactly onto z = 0: every vertex is at one of the three heights.
  ASSERT_FALSE(model->mesh.positions.empty());
  for (const kernel::Vec3& p : model->mesh.positions)
    EXPECT_TRUE(p.z == 0.0 || p.z == 5.0 || p.z == 10.0) << p.z;
}

TEST(Rounding, SliversThinnerThanTheToleranceCollapse) {
  // Unsnapped, issue 517's exact difference is a shell of slivers thinner than 1e-13: rounded,
  // it folds into zero-area triangles. Its edges are all either long or shorter than 1e-12 of
  // the model's size; collapsing the short ones leaves pairs of opposite triangles on the same
  // vertices, which go too: the repair gives the empty solid, and says so.
  auto model = EvaluateUnsnapped(Issue517());
  ASSERT_TRUE(model.ok()) << model.error().ToString();
  EXPECT_TRUE(model->mesh.Empty());
  EXPECT_FALSE(model->repairs.empty());
  EXPECT_TRUE(model->warnings.empty());
}

// The exact engine, except that its rounded meshes come back with two interpenetrating boxes
// appended: a defect no rounding repair can mend, for the reporting path.
class DefectiveEngine final : public BooleanEngine {
 public:
  std::string Name() const override { return "defective"; }
  Result<SolidPtr> FromMesh(const kernel::Mesh& m) override { return inner_->FromMesh(m); }
  Result<SolidPtr> Boolean(BooleanOp op, const std::vector<SolidPtr>& s,
                           const ProgressCallback& progress) override {
    return inner_->Boolean(op, s, progress);
  }
  Result<SolidPtr> Transform(const SolidPtr& s, const kernel::Transform& xf) override {
    return inner_->Transform(s, xf);
  }
  Result<kernel::Mesh> ToMesh(const SolidPtr& s) override {
    COONS_ASSIGN_OR_RETURN(kernel::Mesh m, inner_->ToMesh(s));
    m.Append(*tessellate::CubeMesh({{1, 1, 1}, false}));
    m.Append(tessellate::CubeMesh({{1, 1, 1}, false})
                 ->Transformed(kernel::Transform::Translate({0.5, 0.5, 0.5})));
    return m;
  }

 private:
  std::unique_ptr<BooleanEngine> inner_ = MakeExactEngine();
};

TEST(Rounding, DefectsLeftAfterRepairAreReported) {
  DefectiveEngine engine;
  auto model = Evaluate(Union({Cube({2, 2, 2}), Translate({10, 0, 0}, {Cube({2, 2, 2})})}), engine);
  ASSERT_TRUE(model.ok()) << model.error().ToString();
  kernel::MeshReport r = kernel::CheckMesh(model->mesh);
  EXPECT_FALSE(r.Valid());
  EXPECT_GT(r.selfIntersectionCount, 0u);
  ASSERT_EQ(model->warnings.size(), 1u);
  EXPECT_NE(model->warnings[0].message().find("defects after rounding to double"),
            std::string::npos);
  EXPECT_NE(model->warnings[0].message().find("self-intersecting"), std::string::npos);
}

TEST(Rounding, SelfIntersectingUserMeshesAreReported) {
  // Two interpenetrating boxes given as one mesh, unioned with a distant cube: the boolean
  // leaves the mesh as it is, and rounding moves none of its vertices, so only the operand
  // test can tell. It warns once, however many copies of the leaf the tree holds.
  kernel::Mesh twin = *tessellate::CubeMesh({{1, 1, 1}, false});
  twin.Append(tessellate::CubeMesh({{1, 1, 1}, false})
                  ->Transformed(kernel::Transform::Translate({0.5, 0.5, 0.5})));
  NodePtr leaf = FromMesh(std::make_shared<const kernel::Mesh>(twin), "twin");
  auto model = Evaluate(
      Union({leaf, Translate({10, 0, 0}, {Cube({1, 1, 1})}), Translate({20, 0, 0}, {leaf})}));
  ASSERT_TRUE(model.ok()) << model.error().ToString();
  ASSERT_EQ(model->warnings.size(), 1u);
  EXPECT_NE(model->warnings[0].message().find("intersects itself"), std::string::npos)
      << model->warnings[0].ToString();
  // A valid user mesh passes without a word.
  NodePtr box = FromMesh(
      std::make_shared<const kernel::Mesh>(*tessellate::CubeMesh({{1, 1, 1}, false})), "box");
  auto clean = Evaluate(Union({box, Translate({10, 0, 0}, {Cube({1, 1, 1})})}));
  ASSERT_TRUE(clean.ok());
  EXPECT_TRUE(clean->warnings.empty());
}

TEST(Rounding, NearPermutationRotationSnapsToAnEmptyDifference) {
  // Snapped, the rotated cube's faces land exactly on the cube's: the difference is empty,
  // as it would be with an exact rotation.
  auto model = Evaluate(Issue517());
  ASSERT_TRUE(model.ok()) << model.error().ToString();
  EXPECT_TRUE(model->mesh.Empty());
  EXPECT_TRUE(model->warnings.empty());
}

TEST(Rounding, NearPermutationRotationLeavesAValidRemainder) {
  // Shifted by 3 along x, the rotated cube leaves the slab x in [-5, -2]: four of its faces
  // nearly coincide with the cube's, and would otherwise leave slivers along them.
  auto model = Evaluate(Issue517({3, 0, 0}));
  ASSERT_TRUE(model.ok()) << model.error().ToString();
  kernel::MeshReport r = kernel::CheckMesh(model->mesh);
  EXPECT_TRUE(r.Valid()) << r.Summary();
  EXPECT_TRUE(model->warnings.empty());
  EXPECT_NEAR(kernel::SignedVolume(model->mesh), 300.0, 1e-9);
  EXPECT_NEAR(kernel::SurfaceArea(model->mesh), 2 * 100.0 + 4 * 30.0, 1e-9);
  EXPECT_EQ(model->mesh.positions.size(), 8u);
  EXPECT_EQ(model->mesh.TriangleCount(), 12u);
}

TEST(Rounding, NearCoplanarCuttersOfDifferentShapes) {
  // Two rotated cutters that each nearly share four faces with the cube and with each other,
  // one longer than the cube and one half as thick: together they remove all of it.
  NodePtr cube = Cube({10, 10, 10}, true);
  NodePtr longer =
      Transformed(kernel::Transform::RotateAxis(240, {1, 1, 1}), {Cube({10, 10, 12}, true)});
  NodePtr slab =
      Transformed(kernel::Transform::RotateAxis(120, {1, 1, 1}), {Cube({5, 10, 10}, true)});
  auto empty = Evaluate(Difference({cube, longer, slab}));
  ASSERT_TRUE(empty.ok()) << empty.error().ToString();
  EXPECT_TRUE(empty->mesh.Empty());
  // The long cutter minus the slab: two boxes 3.5 x 10 x 10, apart.
  auto two = Evaluate(Difference({longer, slab}));
  ASSERT_TRUE(two.ok()) << two.error().ToString();
  kernel::MeshReport r = kernel::CheckMesh(two->mesh);
  EXPECT_TRUE(r.Valid()) << r.Summary();
  EXPECT_NEAR(kernel::SignedVolume(two->mesh), 700.0, 1e-9);
  EXPECT_EQ(kernel::ConnectedComponents(two->mesh), 2u);
  EXPECT_EQ(two->mesh.TriangleCount(), 24u);
}

}  // namespace
}  // namespace coons::csg
