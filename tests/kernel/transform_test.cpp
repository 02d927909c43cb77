#include "coons/kernel/transform.h"

#include <gtest/gtest.h>

#include "coons/kernel/mesh.h"
#include "coons/kernel/mesh_measures.h"
#include "kernel/test_meshes.h"

namespace coons::kernel {
namespace {

TEST(Math, DegreeTrigIsExactAtSpecialAngles) {
  EXPECT_EQ(SinDegrees(30.0), 0.5);
  EXPECT_EQ(CosDegrees(60.0), 0.5);
  EXPECT_EQ(SinDegrees(90.0), 1.0);
  EXPECT_EQ(CosDegrees(90.0), 0.0);
  EXPECT_EQ(SinDegrees(180.0), 0.0);
  EXPECT_EQ(CosDegrees(180.0), -1.0);
  EXPECT_EQ(SinDegrees(-90.0), -1.0);
  EXPECT_EQ(CosDegrees(270.0), 0.0);
  EXPECT_EQ(SinDegrees(450.0), 1.0);
  EXPECT_EQ(SinDegrees(45.0), CosDegrees(45.0));
  EXPECT_NEAR(SinDegrees(10.0), std::sin(10.0 * kPi / 180.0), 1e-16);
  EXPECT_NEAR(CosDegrees(100.0), std::cos(100.0 * kPi / 180.0), 1e-16);
  EXPECT_TRUE(std::isnan(SinDegrees(INFINITY)));
}

TEST(Transform, TranslateScaleCompose) {
  Transform t = Transform::Translate({1, 2, 3}) * Transform::Scale({2, 2, 2});
  EXPECT_EQ(t.ApplyPoint({1, 1, 1}), Vec3(3, 4, 5));
  EXPECT_EQ(t.ApplyVector({1, 1, 1}), Vec3(2, 2, 2));
  auto inv = t.Inverse();
  ASSERT_TRUE(inv.has_value());
  EXPECT_EQ(inv->ApplyPoint({3, 4, 5}), Vec3(1, 1, 1));
}

TEST(Transform, RotateNinetyIsExact) {
  Transform r = Transform::RotateEuler({0, 0, 90});
  EXPECT_EQ(r.ApplyPoint({1, 0, 0}), Vec3(0, 1, 0));
  Transform rx = Transform::RotateEuler({90, 0, 0});
  EXPECT_EQ(rx.ApplyPoint({0, 1, 0}), Vec3(0, 0, 1));
  // OpenSCAD order: X, then Y, then Z.
  Transform xyz = Transform::RotateEuler({90, 90, 0});
  EXPECT_EQ(xyz.ApplyPoint({0, 1, 0}), Vec3(1, 0, 0));
  Transform axis = Transform::RotateAxis(90, {0, 0, 2});
  EXPECT_EQ(axis.ApplyPoint({1, 0, 0}), Vec3(0, 1, 0));
  EXPECT_FALSE(r.ReversesOrientation());
}

TEST(Transform, MirrorReversesOrientationAndKeepsMeshOutward) {
  Transform m = Transform::Mirror({1, 0, 0});
  EXPECT_TRUE(m.ReversesOrientation());
  EXPECT_EQ(m.ApplyPoint({2, 3, 4}), Vec3(-2, 3, 4));
  Mesh cube = test::Box().Transformed(m);
  EXPECT_DOUBLE_EQ(SignedVolume(cube), 1.0);  // winding flipped with the mirror
  EXPECT_TRUE(Transform::Mirror({0, 0, 0}).IsIdentity());
}

TEST(Transform, NormalMatrixUnderNonUniformScale) {
  Transform s = Transform::Scale({2, 1, 1});
  // The plane x + y = 1 has normal (1,1,0); after scaling x by 2 it is x/2 + y = 1.
  Vec3 n = s.ApplyNormal({1, 1, 0});
  EXPECT_NEAR(n.x / n.y, 0.5, 1e-15);
  EXPECT_DOUBLE_EQ(s.LinearDeterminant(), 2.0);
}

TEST(Transform, SingularHasNoInverse) {
  EXPECT_FALSE(Transform::Scale({1, 0, 1}).Inverse().has_value());
  Mat4 m(1.0);
  m[0][0] = NAN;
  EXPECT_FALSE(Transform(m).IsFinite());
  EXPECT_FALSE(Transform(m).Inverse().has_value());
}

TEST(Transform, FromRowsAndBoxes) {
  const double rows[4][4] = {{1, 0, 0, 5}, {0, 1, 0, 6}, {0, 0, 1, 7}, {0, 0, 0, 1}};
  Transform t = Transform::FromRows(rows);
  EXPECT_EQ(t.At(0, 3), 5.0);
  EXPECT_EQ(t.ApplyPoint({0, 0, 0}), Vec3(5, 6, 7));
  EXPECT_TRUE(t.IsAffine());
  AABB b;
  b.Extend(Vec3(0.0));
  b.Extend(Vec3(1.0));
  AABB r = Transform::RotateEuler({0, 0, 45}).ApplyBox(b);
  EXPECT_NEAR(r.max.x - r.min.x, std::sqrt(2.0), 1e-15);
}

TEST(AABB, EmptyAndOverlap) {
  AABB a;
  EXPECT_TRUE(a.Empty());
  EXPECT_EQ(a.Diagonal(), 0.0);
  a.Extend(Vec3(0.0));
  a.Extend(Vec3(1.0));
  AABB b;
  b.Extend(Vec3(1.0));
  b.Extend(Vec3(2.0));
  EXPECT_TRUE(a.Overlaps(b));  // touching counts
  AABB c;
  c.Extend(Vec3(1.5));
  EXPECT_FALSE(a.Overlaps(c));
  EXPECT_FALSE(a.Overlaps(AABB()));
}

}  // namespace
}  // namespace coons::kernel
