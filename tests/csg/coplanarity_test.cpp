#include "coplanarity.h"

#include <gtest/gtest.h>

#include "coons/kernel/transform.h"
#include "kernel/test_meshes.h"

namespace coons::csg {
namespace {

using kernel::Mesh;
using kernel::Transform;
using kernel::Vec3;

TEST(Coplanarity, AxisTurnsKeepACubesFacesPlanar) {
  const Mesh box = test::Box(Vec3(-0.6), Vec3(0.6));
  EXPECT_TRUE(KeepsCoplanarNeighbours(box, box));
  EXPECT_TRUE(KeepsCoplanarNeighbours(box, box.Transformed(Transform::RotateEuler({0, 0, 10}))));
  EXPECT_TRUE(KeepsCoplanarNeighbours(box, box.Transformed(Transform::Translate({3, -1, 2}))));
}

TEST(Coplanarity, GenericTurnBendsAFaceByAnUlp) {
  // Turned 37 degrees about (1, 2, 3) in doubles, some face's four corners are no longer
  // exactly coplanar (so is every turn of 1, 8, ..., 85 degrees about that axis).
  const Mesh box = test::Box(Vec3(-0.5, -1.5, -2.5), Vec3(1.5, 0.5, 0.25));
  EXPECT_FALSE(KeepsCoplanarNeighbours(box, box.Transformed(Transform::RotateAxis(37, {1, 2, 3}))));
}

TEST(Coplanarity, TrianglesWithNoCoplanarNeighbourAreNeverBent) {
  // A tetrahedron has no coplanar neighbours, so any transform keeps what there is to keep.
  const Mesh tetra = test::Tetra();
  EXPECT_TRUE(
      KeepsCoplanarNeighbours(tetra, tetra.Transformed(Transform::RotateAxis(37, {1, 2, 3}))));
}

}  // namespace
}  // namespace coons::csg
