// Rounding the exact result to doubles: defects it creates are repaired or reported, never
// returned silently.
#include <gtest/gtest.h>

#include "coons/csg/evaluate.h"
#include "coons/kernel/mesh_checks.h"
#include "coons/kernel/mesh_measures.h"

namespace coons::csg {
namespace {

TEST(Rounding, GenericResultsNeedNoRepairAndCarryNoWarning) {
  auto model = Evaluate(Difference({Cube({2, 2, 2}, true), Sphere(1.2, {24, 12, 2})}));
  ASSERT_TRUE(model.ok());
  EXPECT_TRUE(model->warnings.empty());
  EXPECT_TRUE(model->repairs.empty());
  EXPECT_TRUE(kernel::CheckMesh(model->mesh).Valid());
}

TEST(Rounding, SubDoubleStepsAreRepaired) {
  // OpenSCAD's issue 13: 8.1 - 9 + 0.9 is 2.2e-16 in doubles, so the second cube's bottom
  // lies a hair above the first's: the exact union has a step thinner than doubles resolve at
  // this scale, and rounded it would have zero-area walls.
  const double z = 8.1 - 9 + 0.9;
  ASSERT_NE(z, 0.0);
  auto model = Evaluate(Union({Cube({10, 10, 5}), Translate({5, 5, z}, {Cube({5, 10, 10})})}));
  ASSERT_TRUE(model.ok()) << model.error().ToString();
  kernel::MeshReport r = kernel::CheckMesh(model->mesh);
  EXPECT_TRUE(r.Valid()) << r.Summary();
  EXPECT_FALSE(model->repairs.empty());  // the repair is said...
  EXPECT_TRUE(model->warnings.empty());  // ...and nothing is left to warn about
  EXPECT_NEAR(kernel::SignedVolume(model->mesh), 875.0, 1e-9);
}

TEST(Rounding, DefectsLeftAfterRepairAreReported) {
  // OpenSCAD's issue 517: a cube minus itself rotated 120 degrees about its diagonal. The
  // rotation is a permutation of the axes only up to the last bits of sin, cos and 1/sqrt(3),
  // so the exact difference is a set of slivers thinner than 1e-13.
  NodePtr cube = Cube({10, 10, 10}, true);
  auto model = Evaluate(
      Difference({cube, Transformed(kernel::Transform::RotateAxis(120, {1, 1, 1}), {cube})}));
  ASSERT_TRUE(model.ok()) << model.error().ToString();
  EXPECT_LT(std::abs(kernel::SignedVolume(model->mesh)), 1e-9);
  // The slivers cannot be repaired by merging vertices or flipping edges: the result keeps
  // them, and says so.
  ASSERT_FALSE(kernel::CheckMesh(model->mesh).Valid());
  ASSERT_EQ(model->warnings.size(), 1u);
  EXPECT_NE(model->warnings[0].message().find("defects after rounding to double"),
            std::string::npos);
}

}  // namespace
}  // namespace coons::csg
