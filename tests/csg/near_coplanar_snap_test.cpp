// Near-coplanar snapping in the exact engine: a cube against copies of itself under the
// rotations of its symmetry group, computed in doubles (so that they permute the axes only up
// to the last bits), must give the results an exact rotation would give.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "coons/csg/boolean_engine.h"
#include "coons/csg/evaluate.h"
#include "coons/kernel/mesh_checks.h"
#include "coons/kernel/mesh_measures.h"
#include "coons/tessellate/primitives.h"

namespace coons::csg {
namespace {

using kernel::Transform;
using kernel::Vec3;

struct Rotation {
  std::string name;
  Transform xf;
};

// The cube's rotations whose matrices doubles cannot hold exactly: thirds of a turn about
// the four body diagonals, half turns about the six edge axes, and two compositions.
std::vector<Rotation> InexactSymmetries() {
  std::vector<Rotation> out;
  for (const Vec3& d : {Vec3(1, 1, 1), Vec3(-1, 1, 1), Vec3(1, -1, 1), Vec3(1, 1, -1)})
    for (double deg : {120.0, 240.0})
      out.push_back({std::to_string(int(deg)) + " about diagonal " + std::to_string(int(d.x)) +
                         "," + std::to_string(int(d.y)) + "," + std::to_string(int(d.z)),
                     Transform::RotateAxis(deg, d)});
  for (const Vec3& e : {Vec3(1, 1, 0), Vec3(1, -1, 0), Vec3(1, 0, 1), Vec3(1, 0, -1), Vec3(0, 1, 1),
                        Vec3(0, 1, -1)})
    out.push_back({"180 about edge axis " + std::to_string(int(e.x)) + "," +
                       std::to_string(int(e.y)) + "," + std::to_string(int(e.z)),
                   Transform::RotateAxis(180, e)});
  out.push_back({"120 about 1,1,1 after 180 about 1,1,0",
                 Transform::RotateAxis(120, {1, 1, 1}) * Transform::RotateAxis(180, {1, 1, 0})});
  out.push_back({"240 about -1,1,1 after 180 about 0,1,-1",
                 Transform::RotateAxis(240, {-1, 1, 1}) * Transform::RotateAxis(180, {0, 1, -1})});
  return out;
}

kernel::Mesh Eval(const NodePtr& root) {
  auto model = Evaluate(root);
  EXPECT_TRUE(model.ok()) << model.error().ToString();
  if (!model.ok()) return {};
  EXPECT_TRUE(model->warnings.empty()) << model->warnings[0].ToString();
  return model->mesh;
}

TEST(NearCoplanarSnap, RotatedSymmetryCopiesMatchTheCubeExactly) {
  NodePtr cube = Cube({10, 10, 10}, true);
  for (const Rotation& r : InexactSymmetries()) {
    SCOPED_TRACE(r.name);
    NodePtr rotated = Transformed(r.xf, {cube});
    EXPECT_TRUE(Eval(Difference({cube, rotated})).Empty());
    kernel::Mesh both = Eval(Intersection({cube, rotated}));
    EXPECT_DOUBLE_EQ(kernel::SignedVolume(both), 1000.0);
    EXPECT_EQ(both.positions.size(), 8u);
  }
}

TEST(NearCoplanarSnap, ShiftedSymmetryCopiesGiveExactBooleans) {
  // The copy moved by (2.5, 1, 0) overlaps the cube in a 7.5 x 9 x 10 box, and shares its
  // top and bottom planes (up to the rotation's rounding) with the cube's.
  NodePtr cube = Cube({10, 10, 10}, true);
  for (const Rotation& r : InexactSymmetries()) {
    SCOPED_TRACE(r.name);
    NodePtr moved = Translate({2.5, 1, 0}, {Transformed(r.xf, {cube})});
    struct Expect {
      NodePtr root;
      double volume;
    };
    for (const Expect& e : {Expect{Difference({cube, moved}), 1000.0 - 675.0},
                            Expect{Union({cube, moved}), 2000.0 - 675.0},
                            Expect{Intersection({cube, moved}), 675.0}}) {
      kernel::Mesh m = Eval(e.root);
      kernel::MeshReport report = kernel::CheckMesh(m);
      EXPECT_TRUE(report.Valid()) << report.Summary();
      EXPECT_NEAR(kernel::SignedVolume(m), e.volume, 1e-9);
      EXPECT_EQ(kernel::ConnectedComponents(m), 1u);
      // All three are prisms over the shared top and bottom planes: every vertex lies on one
      // of them exactly, where an exact rotation would put it.
      for (const Vec3& p : m.positions) EXPECT_TRUE(std::abs(p.z) == 5.0) << p.z;
    }
    // The difference is an L-shaped prism: 12 vertices; its two L faces take 4 triangles
    // each and its six rectangles 2 each.
    kernel::Mesh l = Eval(Difference({cube, moved}));
    EXPECT_EQ(l.positions.size(), 12u);
    EXPECT_EQ(l.TriangleCount(), 20u);
  }
}

TEST(NearCoplanarSnap, DisabledSnappingLeavesTheSlivers) {
  // The same difference without snapping, straight from the engine (before Evaluate's
  // rounding repair): what the snapping prevents.
  ExactEngineOptions options;
  options.snapTolerance = 0.0;
  auto engine = MakeExactEngine(options);
  auto solid = [&](const Transform& xf) {
    auto s = engine->FromMesh(*tessellate::CubeMesh({{10, 10, 10}, true}));
    EXPECT_TRUE(s.ok());
    return *engine->Transform(*s, xf);
  };
  auto diff = engine->Boolean(BooleanOp::kDifference,
                              {solid(Transform()), solid(Transform::RotateAxis(240, {1, 1, -1}))});
  ASSERT_TRUE(diff.ok()) << diff.error().ToString();
  auto mesh = engine->ToMesh(*diff);
  ASSERT_TRUE(mesh.ok());
  EXPECT_FALSE(mesh->Empty());
  EXPECT_LT(std::abs(kernel::SignedVolume(*mesh)), 1e-9);
  EXPECT_FALSE(kernel::CheckMesh(*mesh).Valid());
}

TEST(NearCoplanarSnap, DeliberateSmallOffsetsAreKept) {
  // A gap of 1e-8 in a model of size 10 is a thousand times the snapping tolerance: the
  // step stays.
  NodePtr cube = Cube({10, 10, 10}, true);
  kernel::Mesh m = Eval(Difference({cube, Translate({0, 0, 1e-8}, {cube})}));
  kernel::MeshReport report = kernel::CheckMesh(m);
  EXPECT_TRUE(report.Valid()) << report.Summary();
  EXPECT_NEAR(kernel::SignedVolume(m), 100.0 * 1e-8, 1e-12);
}

}  // namespace
}  // namespace coons::csg
