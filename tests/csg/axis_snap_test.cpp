#include "axis_snap.h"

#include <gtest/gtest.h>

#include <cmath>

#include "coons/kernel/mesh_checks.h"
#include "coons/kernel/mesh_measures.h"
#include "coons/kernel/transform.h"
#include "kernel/test_meshes.h"

namespace coons::csg {
namespace {

using kernel::CheckMesh;
using kernel::Mesh;
using kernel::Transform;
using kernel::Vec3;

TEST(AxisSnap, NearAxisFacesBecomeAxisAligned) {
  // A box turned 120 degrees about its diagonal in doubles: a permutation of the axes up to
  // the last bits. Afterwards every coordinate of every corner is exactly +-5 again.
  const Mesh box = test::Box(Vec3(-5.0), Vec3(5.0));
  Mesh turned = box.Transformed(Transform::RotateAxis(120, {1, 1, 1}));
  bool off = false;
  for (const Vec3& p : turned.positions)
    for (int k = 0; k < 3; ++k) off = off || std::abs(p[k]) != 5.0;
  ASSERT_TRUE(off);  // the turn did leave some coordinate an ulp off
  EXPECT_GT(SnapNearAxisFaces(turned, 1e-11), 0u);
  for (const Vec3& p : turned.positions)
    for (int k = 0; k < 3; ++k) EXPECT_EQ(std::abs(p[k]), 5.0) << p.x << " " << p.y << " " << p.z;
  EXPECT_TRUE(CheckMesh(turned).Valid());
  EXPECT_DOUBLE_EQ(SignedVolume(turned), 1000.0);
  // A generic turn, and an axis-aligned box, are left alone.
  Mesh generic = box.Transformed(Transform::RotateAxis(37, {1, 2, 3}));
  const Mesh before = generic;
  EXPECT_EQ(SnapNearAxisFaces(generic, 1e-11), 0u);
  EXPECT_EQ(generic.positions, before.positions);
  Mesh aligned = box;
  EXPECT_EQ(SnapNearAxisFaces(aligned, 1e-11), 0u);
}

TEST(AxisSnap, NearAxisFacesGoBackToTheDecimalsWritten) {
  // An off-centre box under two composed symmetry rotations in doubles: its faces come out
  // near 1.75, -0.25, 0 and so on, but a few ulps off (0 as 1e-16). Snapping must give back
  // exactly the decimal values, whichever vertex the noise hit, so that copies of one face
  // under different transforms agree.
  const Mesh box = test::Box(Vec3(0.25, -0.5, 0.0), Vec3(1.75, 1.0, 2.5));
  const Transform xf =
      Transform::RotateAxis(180, {1, 1, 0}) * Transform::RotateAxis(120, {1, 1, 1});
  Mesh turned = box.Transformed(xf);
  bool noisy = false;
  for (const Vec3& p : turned.positions)
    for (int k = 0; k < 3; ++k) noisy = noisy || std::abs(p[k] * 4 - std::round(p[k] * 4)) > 0;
  ASSERT_TRUE(noisy);  // some coordinate is off a multiple of 0.25
  EXPECT_GT(SnapNearAxisFaces(turned, 1e-11), 0u);
  for (const Vec3& p : turned.positions)
    for (int k = 0; k < 3; ++k) EXPECT_EQ(p[k] * 4, std::round(p[k] * 4)) << p[k];
  EXPECT_TRUE(CheckMesh(turned).Valid());
  EXPECT_DOUBLE_EQ(SignedVolume(turned), 1.5 * 1.5 * 2.5);
  // Decimals that doubles cannot hold stay as written: 0.1 and 0.3 are already the shortest.
  Mesh decimal = test::Box(Vec3(0.1, 0.3, -0.7), Vec3(1.1, 1.3, 0.3));
  const Mesh before = decimal;
  EXPECT_EQ(SnapNearAxisFaces(decimal, 1e-11), 0u);
  EXPECT_EQ(decimal.positions, before.positions);
  // Noise larger than the tolerance is not noise: a face 1e-10 off 2 stays where it is.
  Mesh offset = test::Box(Vec3(0.0), Vec3(2.0 + 1e-10, 1.0, 1.0));
  const Mesh offsetBefore = offset;
  EXPECT_EQ(SnapNearAxisFaces(offset, 1e-11), 0u);
  EXPECT_EQ(offset.positions, offsetBefore.positions);
}

}  // namespace
}  // namespace coons::csg
