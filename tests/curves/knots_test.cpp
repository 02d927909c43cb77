#include "coons/curves/knots.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace coons::curves {
namespace {

TEST(Knots, ValidateAcceptsClamped) {
  EXPECT_TRUE(ValidateKnots(3, ClampedUniformKnots(3, 6), 6).ok());
  EXPECT_TRUE(ValidateKnots(2, UniformKnots(2, 5), 5).ok());
}

TEST(Knots, ValidateRejectsDegreeTooHigh) {
  auto s = ValidateKnots(3, std::vector<double>(7, 0.0), 3);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().message(), "degree (3) >= number of control points (3)");
  EXPECT_FALSE(ValidateKnots(0, {}, 3).ok());
}

TEST(Knots, ValidateRejectsWrongCountDecreasingNanAndMultiplicity) {
  std::vector<double> u{0, 0, 0, 0, 1, 1, 1};
  auto s = ValidateKnots(3, u, 4);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message().find("wrong knot count: 7 knots, expected 8"), std::string::npos);
  std::vector<double> dec{0, 0, 0, 0, 0.5, 0.2, 1, 1, 1, 1};
  s = ValidateKnots(3, dec, 6);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message().find("knot[5] (0.2) < knot[4] (0.5)"), std::string::npos);
  std::vector<double> nan{0, 0, 0, 0, std::nan(""), 1, 1, 1, 1};
  EXPECT_FALSE(ValidateKnots(3, nan, 5).ok());
  std::vector<double> mult{0, 0, 0, 0, 0.5, 0.5, 0.5, 0.5, 1, 1, 1, 1};
  s = ValidateKnots(3, mult, 8);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message().find("multiplicity 4 > 3"), std::string::npos);
  std::vector<double> empty(8, 1.0);
  EXPECT_FALSE(ValidateKnots(3, empty, 4).ok());
}

TEST(Knots, FindSpanMatchesNurbsBookExample) {
  // NURBS Book Ex. 2.3: U = {0,0,0,1,2,3,4,4,5,5,5}, p = 2, u = 5/2 -> span 4.
  std::vector<double> U{0, 0, 0, 1, 2, 3, 4, 4, 5, 5, 5};
  EXPECT_EQ(FindSpan(2, U, 8, 2.5), 4);
  EXPECT_EQ(FindSpan(2, U, 8, 0.0), 2);
  EXPECT_EQ(FindSpan(2, U, 8, 5.0), 7);
  EXPECT_EQ(FindSpan(2, U, 8, 4.0), 7);
  EXPECT_EQ(FindSpanLeft(2, U, 8, 4.0), 5);
  EXPECT_EQ(FindSpanLeft(2, U, 8, 2.0), 3);
  EXPECT_EQ(FindSpan(2, U, 8, 2.0), 4);
}

TEST(Knots, BasisFunsMatchNurbsBookExample) {
  // Ex. 2.3: N_{2,2}(5/2) = 1/8, N_{3,2} = 6/8, N_{4,2} = 1/8.
  std::vector<double> U{0, 0, 0, 1, 2, 3, 4, 4, 5, 5, 5};
  double N[3];
  BasisFuns(4, 2.5, 2, U, N);
  EXPECT_DOUBLE_EQ(N[0], 1.0 / 8);
  EXPECT_DOUBLE_EQ(N[1], 6.0 / 8);
  EXPECT_DOUBLE_EQ(N[2], 1.0 / 8);
  double D[9];
  DersBasisFuns(4, 2.5, 2, 2, U, D);
  // N'_{2,2} = -(3-u) = -0.5, N'_{3,2} = 0 at 2.5... derivative of 6/8 part: -2u+5 = 0; N'_{4,2} =
  // u-2 = .5
  EXPECT_NEAR(D[3], -0.5, 1e-15);
  EXPECT_NEAR(D[4], 0.0, 1e-15);
  EXPECT_NEAR(D[5], 0.5, 1e-15);
  EXPECT_NEAR(D[6], 1.0, 1e-15);
  EXPECT_NEAR(D[7], -2.0, 1e-15);
  EXPECT_NEAR(D[8], 1.0, 1e-15);
}

TEST(Knots, PartitionOfUnityAndDerivativeSumZero) {
  std::vector<double> U{0, 0, 0, 0, 0.1, 0.4, 0.4, 0.7, 1, 1, 1, 1};
  for (double t = 0; t <= 1.0; t += 0.0625) {
    const int s = FindSpan(3, U, 8, t);
    double D[16];
    DersBasisFuns(s, t, 3, 3, U, D);
    double s0 = 0, s1 = 0;
    for (int j = 0; j < 4; ++j) s0 += D[j], s1 += D[4 + j];
    EXPECT_NEAR(s0, 1.0, 1e-14);
    EXPECT_NEAR(s1, 0.0, 1e-12);
  }
}

TEST(Knots, BreakpointsAndMultiplicity) {
  std::vector<double> U{0, 0, 0, 0, 0.1, 0.4, 0.4, 0.7, 1, 1, 1, 1};
  EXPECT_EQ(KnotMultiplicity(U, 0.4), 2);
  auto b = InteriorBreakpoints(3, U, 8);
  ASSERT_EQ(b.size(), 3u);
  EXPECT_EQ(b[1], 0.4);
}

}  // namespace
}  // namespace coons::curves
