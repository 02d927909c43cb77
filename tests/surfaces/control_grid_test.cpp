#include "coons/surfaces/control_grid.h"

#include <gtest/gtest.h>

#include <cmath>

namespace coons::surfaces {
namespace {

using kernel::Vec3;

std::string Message(const Status& s) { return s.ok() ? "" : s.error().message(); }

TEST(ControlGrid, ErrorsNameTheRuleAndTheValue) {
  ControlGrid g = {{Vec3(0), Vec3(1, 0, 0)}, {Vec3(0, 1, 0), Vec3(1, 1, 0), Vec3(2, 1, 0)}};
  EXPECT_EQ(Message(ValidateGrid(g)),
            "control grid is not rectangular: row 1 has 3 points, row 0 has 2");
  EXPECT_EQ(Message(ValidateGrid({{Vec3(0), Vec3(1)}})),
            "control grid has 1 row; needs at least 2");
  g[1].pop_back();
  g[1][0].y = std::nan("");
  EXPECT_NE(Message(ValidateGrid(g)).find("control grid point [1][0] is"), std::string::npos);
  g[1][0].y = 1;
  EXPECT_TRUE(ValidateGrid(g).ok());
  auto bs = BSplineFromGrid(3, 1, g);
  ASSERT_FALSE(bs.ok());
  EXPECT_EQ(bs.error().message(), "control grid has 2 rows; needs at least 4");
  // A valid grid: the bilinear patch through its corners.
  auto b = BezierFromGrid(g).value();
  EXPECT_LT(glm::length(b.Point(0.5, 0.5).value() - Vec3(0.5, 0.5, 0)), 1e-15);
  EXPECT_FALSE(BezierFromGrid(g, {{Vec3(1), Vec3(1)}}).ok());
  auto rational = BezierFromGrid(g, {{Vec3(1), Vec3(1)}, {Vec3(1), Vec3(-1)}});
  ASSERT_FALSE(rational.ok());
  EXPECT_NE(rational.error().message().find("weight[1][1] (-1) is not > 0"), std::string::npos)
      << rational.error().message();
}

TEST(ControlGrid, KnotVectorsThatDecreaseAreRejectedWithTheirValues) {
  std::vector<Vec3> pts(16, Vec3(0));
  auto s = BSplineSurface::Create(3, 3, {0, 0, 0, 0, 1, 1, 1, 1}, {0, 0, 0, 0.5, 0.2, 1, 1, 1}, 4,
                                  4, pts);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().message().rfind("v: knots not non-decreasing", 0), 0u) << s.error().message();
}

}  // namespace
}  // namespace coons::surfaces
