// The exact (CGAL) and BSP engines evaluate the same generic scenes; their volumes agree.
#include <gtest/gtest.h>

#include "coons/csg/evaluate.h"
#include "coons/kernel/mesh_checks.h"
#include "coons/kernel/mesh_measures.h"

namespace coons::csg {
namespace {

struct Case {
  const char* name;
  NodePtr tree;
};

std::vector<Case> GenericCases() {
  NodePtr sphere = Sphere(1.0, {24, 12, 2});
  NodePtr cube = Rotate({12, 23, 34}, {Cube({1.5, 1.5, 1.5}, true)});
  return {
      {"sphere union shifted sphere", Union({sphere, Translate({0.5, 0.1, 0.05}, {sphere})})},
      {"sphere minus shifted sphere", Difference({sphere, Translate({0.5, 0.1, 0.05}, {sphere})})},
      {"rotated cube intersect sphere", Intersection({cube, sphere})},
      {"cube minus cylinder",
       Difference({cube, Rotate({5, 7, 0}, {Cylinder(4, 0.4, 0.4, true, {20, 12, 2})})})},
      {"three-way union", Union({cube, Translate({0.3, 0.2, 0.1}, {sphere}),
                                 Rotate({40, 0, 10}, {Cylinder(3, 0.3, 0.5, true, {16, 12, 2})})})},
  };
}

TEST(EngineCrossCheck, ExactAndBspVolumesAgreeOnGenericCases) {
  for (const Case& c : GenericCases()) {
    SCOPED_TRACE(c.name);
    EvaluateOptions exactOpts, bspOpts;
    bspOpts.engine = Engine::kBsp;
    auto exact = Evaluate(c.tree, exactOpts);
    auto bsp = Evaluate(c.tree, bspOpts);
    ASSERT_TRUE(exact.ok()) << exact.error().ToString();
    ASSERT_TRUE(bsp.ok()) << bsp.error().ToString();
    const double ve = kernel::SignedVolume(exact->mesh), vb = kernel::SignedVolume(bsp->mesh);
    EXPECT_GT(ve, 0.0);
    EXPECT_NEAR(vb, ve, 1e-9 * ve);
    EXPECT_NEAR(kernel::SurfaceArea(bsp->mesh), kernel::SurfaceArea(exact->mesh),
                1e-9 * kernel::SurfaceArea(exact->mesh));
    EXPECT_TRUE(kernel::CheckMesh(exact->mesh).Valid());
    EXPECT_TRUE(kernel::IsClosed(bsp->mesh));
  }
}

}  // namespace
}  // namespace coons::csg
