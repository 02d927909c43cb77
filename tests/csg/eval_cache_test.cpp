#include <gtest/gtest.h>

#include "coons/csg/evaluate.h"
#include "coons/csg/structural_hash.h"
#include "coons/kernel/mesh_measures.h"

namespace coons::csg {
namespace {

// Counts the booleans an engine is asked to do.
class CountingEngine final : public BooleanEngine {
 public:
  std::string Name() const override { return inner_->Name(); }
  Result<SolidPtr> FromMesh(const kernel::Mesh& m) override { return inner_->FromMesh(m); }
  Result<SolidPtr> Boolean(BooleanOp op, const std::vector<SolidPtr>& s,
                           const ProgressCallback& progress) override {
    ++booleans;
    return inner_->Boolean(op, s, progress);
  }
  Result<SolidPtr> Transform(const SolidPtr& s, const kernel::Transform& xf) override {
    return inner_->Transform(s, xf);
  }
  Result<kernel::Mesh> ToMesh(const SolidPtr& s) override { return inner_->ToMesh(s); }
  int booleans = 0;

 private:
  std::unique_ptr<BooleanEngine> inner_ = MakeExactEngine();
};

NodePtr Part(double hole) {
  return Difference({Cube({4, 4, 4}, true), Cylinder(6, hole, hole, true, {16, 12, 2})});
}

TEST(StructuralHash, EqualStructureEqualHashWhateverTheLocation) {
  NodePtr a =
      Union({Sphere(1, {}, FileLoc{"a.scad", 1, 1}), Translate({1, 0, 0}, {Cube({1, 1, 1})})});
  NodePtr b =
      Union({Sphere(1, {}, FileLoc{"b.scad", 9, 9}), Translate({1, 0, 0}, {Cube({1, 1, 1})})});
  EXPECT_EQ(StructuralHash(a), StructuralHash(b));
  EXPECT_TRUE(StructurallyEqual(a, b));
  NodePtr c = Union({Sphere(1), Translate({1, 0, 1e-12}, {Cube({1, 1, 1})})});
  EXPECT_NE(StructuralHash(a), StructuralHash(c));
  EXPECT_FALSE(StructurallyEqual(a, c));
  EXPECT_NE(StructuralHash(Union({Cube({1, 1, 1})})),
            StructuralHash(Intersection({Cube({1, 1, 1})})));
}

TEST(EvalCache, IdenticalSubtreesInOneSceneAreEvaluatedOnce) {
  // The same part, written twice, under the same transform and inside a union twice.
  NodePtr scene =
      Union({Translate({10, 0, 0}, {Part(1.0)}), Translate({10, 0, 0}, {Part(1.0)}), Part(1.5)});
  CountingEngine engine;
  auto model = Evaluate(scene, engine);
  ASSERT_TRUE(model.ok());
  // Two distinct differences and the top union: the repeated part is a cache hit.
  EXPECT_EQ(engine.booleans, 3);
}

TEST(EvalCache, ReEvaluatingAnEditedSceneRecomputesOnlyWhatChanged) {
  auto cache = std::make_shared<EvalCache>();
  EvaluateOptions opts;
  opts.cache = cache;
  NodePtr left = Translate({-10, 0, 0}, {Part(1.0)});
  NodePtr right = Translate({10, 0, 0}, {Part(1.2)});
  CountingEngine engine;
  auto first = Evaluate(Union({left, right}), engine, opts);
  ASSERT_TRUE(first.ok());
  EXPECT_EQ(engine.booleans, 3);
  // Unchanged scene: nothing to do.
  engine.booleans = 0;
  auto again = Evaluate(Union({left, right}), engine, opts);
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(engine.booleans, 0);
  EXPECT_EQ(again->mesh.positions, first->mesh.positions);
  // Edit the right part: its difference and the top union are recomputed, the left is not.
  engine.booleans = 0;
  auto edited = Evaluate(Union({left, Translate({10, 0, 0}, {Part(1.4)})}), engine, opts);
  ASSERT_TRUE(edited.ok());
  EXPECT_EQ(engine.booleans, 2);
  EXPECT_GT(cache->stats().hits, 0u);
  const double v = kernel::SignedVolume(edited->mesh);
  EXPECT_LT(v, kernel::SignedVolume(first->mesh));
}

}  // namespace
}  // namespace coons::csg
