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

TEST(Rounding, SubDoubleFeaturesAreReported) {
  // OpenSCAD's issue 13: 8.1 - 9 + 0.9 is 2.2e-16 in doubles, so the second cube's bottom
  // lies a hair above the first's: the exact union has faces thinner than any double can
  // tell apart, and the rounded mesh has slivers of zero area.
  const double z = 8.1 - 9 + 0.9;
  ASSERT_NE(z, 0.0);
  auto model = Evaluate(Union({Cube({10, 10, 5}), Translate({5, 5, z}, {Cube({5, 10, 10})})}));
  ASSERT_TRUE(model.ok()) << model.error().ToString();
  kernel::MeshReport r = kernel::CheckMesh(model->mesh);
  EXPECT_TRUE(r.Closed());
  EXPECT_TRUE(r.Oriented());
  ASSERT_FALSE(r.Valid());  // the defect is real...
  ASSERT_EQ(model->warnings.size(), 1u);  // ...and it is said
  EXPECT_NE(model->warnings[0].message().find("defects after rounding to double"), std::string::npos);
  EXPECT_NE(model->warnings[0].message().find("degenerate"), std::string::npos);
  // The volume is still the exact one to double precision.
  EXPECT_NEAR(kernel::SignedVolume(model->mesh), 500.0 + 5.0 * 10.0 * 10.0 - 5.0 * 5.0 * (5.0 - z),
              1e-9);
}

}  // namespace
}  // namespace coons::csg
