#include "coons/kernel/mesh_measures.h"

#include <gtest/gtest.h>

#include <cmath>

#include "kernel/test_meshes.h"

namespace coons::kernel {
namespace {

TEST(MeshMeasures, UnitCubeVolumeAndArea) {
  Mesh cube = test::Box();
  EXPECT_DOUBLE_EQ(SignedVolume(cube), 1.0);
  EXPECT_DOUBLE_EQ(SurfaceArea(cube), 6.0);
  AABB b = Bounds(cube);
  EXPECT_EQ(b.min, Vec3(0.0));
  EXPECT_EQ(b.max, Vec3(1.0));
}

TEST(MeshMeasures, VolumeIsTranslationInvariantFarFromOrigin) {
  Mesh cube = test::Box(Vec3(1e7), Vec3(1e7 + 2.0, 1e7 + 3.0, 1e7 + 4.0));
  EXPECT_NEAR(SignedVolume(cube), 24.0, 1e-8);
  EXPECT_NEAR(SurfaceArea(cube), 2 * (6.0 + 8.0 + 12.0), 1e-6);
}

TEST(MeshMeasures, FlippedCubeHasNegativeVolume) {
  Mesh cube = test::Box();
  cube.Flip();
  EXPECT_DOUBLE_EQ(SignedVolume(cube), -1.0);
}

TEST(MeshMeasures, TetraVolume) { EXPECT_NEAR(SignedVolume(test::Tetra()), 1.0 / 6.0, 1e-15); }

TEST(MeshMeasures, EulerAndGenusOfSphereLikeAndTorus) {
  Mesh cube = test::Box();
  EXPECT_EQ(EulerCharacteristic(cube), 2);
  EXPECT_EQ(Genus(cube), 0);
  Mesh torus = test::SquareTorus();
  EXPECT_EQ(EulerCharacteristic(torus), 0);
  EXPECT_EQ(Genus(torus), 1);
  EXPECT_NEAR(SignedVolume(torus), 8.0, 1e-12);
}

TEST(MeshMeasures, ComponentsOfTwoDisjointCubes) {
  Mesh two = test::Box();
  two.Append(test::Box(Vec3(3.0), Vec3(4.0)));
  EXPECT_EQ(ConnectedComponents(two), 2u);
  EXPECT_EQ(EulerCharacteristic(two), 4);
  EXPECT_EQ(Genus(two), 0);
  std::vector<Mesh> parts = SplitComponents(two);
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_EQ(parts[1].VertexCount(), 8u);
  EXPECT_NEAR(SignedVolume(parts[1]), 1.0, 1e-15);
  MeshMeasures m = Measure(two);
  EXPECT_EQ(m.components, 2u);
  EXPECT_NEAR(m.volume, 2.0, 1e-15);
  EXPECT_NEAR(m.area, 12.0, 1e-15);
}

TEST(MeshMeasures, EmptyMesh) {
  Mesh empty;
  EXPECT_EQ(SignedVolume(empty), 0.0);
  EXPECT_EQ(SurfaceArea(empty), 0.0);
  EXPECT_TRUE(Bounds(empty).Empty());
  EXPECT_EQ(ConnectedComponents(empty), 0u);
}

}  // namespace
}  // namespace coons::kernel
