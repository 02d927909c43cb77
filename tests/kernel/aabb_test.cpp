// The axis-aligned box: extension, overlap and the scale tolerances are taken of.
#include "coons/kernel/aabb.h"

#include <gtest/gtest.h>

namespace coons::kernel {
namespace {

TEST(AABB, EmptyUntilExtended) {
  AABB box;
  EXPECT_TRUE(box.Empty());
  EXPECT_EQ(box.Diagonal(), 0.0);
  EXPECT_EQ(box.ToleranceScale(), 0.0);
  EXPECT_FALSE(box.Overlaps(box));
  box.Extend({1, 2, 3});
  EXPECT_FALSE(box.Empty());
  EXPECT_TRUE(box.Contains({1, 2, 3}));
  EXPECT_TRUE(box.Overlaps(box));
}

TEST(AABB, ToleranceScaleIsTheLargerOfDiagonalAndFarthestCoordinate) {
  // Near the origin the diagonal decides: a 3-4-0 box has diagonal 5, coordinates up to 4.
  AABB nearOrigin;
  nearOrigin.Extend({0, 0, 0});
  nearOrigin.Extend({3, 4, 0});
  EXPECT_DOUBLE_EQ(nearOrigin.ToleranceScale(), 5.0);
  // A small part far away: a unit cube at x = -1000 has diagonal sqrt 3, but doubles there
  // step by ulps of 1000, so its coordinates decide.
  AABB far;
  far.Extend({-1001, 0, 0});
  far.Extend({-1000, 1, 1});
  EXPECT_DOUBLE_EQ(far.ToleranceScale(), 1001.0);
}

}  // namespace
}  // namespace coons::kernel
