#include "coons/kernel/predicates.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>

namespace coons::kernel {
namespace {

int S(Sign s) { return static_cast<int>(s); }
int SignOf(double v) { return (v > 0) - (v < 0); }

// The textbook evaluations, to show which cases defeat plain double arithmetic.
int NaiveOrient2d(const Vec2& a, const Vec2& b, const Vec2& c) {
  return SignOf((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
}
int NaiveOrient3d(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return SignOf(glm::dot(b - a, glm::cross(c - a, d - a)));
}

constexpr double kUlpHalf = 0x1p-53;  // the spacing of doubles in [0.5, 1)

// Points p = (0.5 + i u, 0.5 + j u) against the line through q = (12, 12), r = (24, 24),
// scaled by 2^scale (exactly). det[q - p, r - p] = (r - q)_x (p_y - p_x) = 12 s^2 (j - i) u,
// so the exact sign is sign(j - i). Returns the number of cases the naive formula got wrong.
int CheckUlpGrid2d(int scale) {
  const double s = std::ldexp(1.0, scale);
  int naiveWrong = 0;
  for (int i = 0; i < 64; ++i)
    for (int j = 0; j < 64; ++j) {
      const Vec2 p(s * (0.5 + i * kUlpHalf), s * (0.5 + j * kUlpHalf));
      const Vec2 q(12 * s, 12 * s), r(24 * s, 24 * s);
      const int expected = (j > i) - (j < i);
      EXPECT_EQ(S(Orient2d(p, q, r)), expected) << "i=" << i << " j=" << j << " scale=" << scale;
      EXPECT_EQ(S(Orient2d(q, r, p)), expected);   // cyclic shift keeps the sign
      EXPECT_EQ(S(Orient2d(q, p, r)), -expected);  // a swap negates it
      naiveWrong += NaiveOrient2d(p, q, r) != expected;
    }
  return naiveWrong;
}

TEST(Predicates, Orient2dNearlyCollinearUlpGrid) {
  // Kettner et al.'s classroom example: the naive sign is wrong on a large share of the grid.
  EXPECT_GT(CheckUlpGrid2d(0), 100);
}

TEST(Predicates, Orient2dUlpGridScaledToExtremes) {
  // Large coordinates (expansions), tiny ones whose products underflow and huge ones whose
  // products overflow (both outside the expansion range: big integers).
  EXPECT_GT(CheckUlpGrid2d(200), 100);
  EXPECT_EQ(CheckUlpGrid2d(-1000), 64 * 64 - 64);  // every product underflows to zero
  CheckUlpGrid2d(-1020);
  CheckUlpGrid2d(900);
  CheckUlpGrid2d(-250);
}

// p = (0.5 + i u, 0.5 + j u, 0.5 + k u) against the plane x = y through q = (12, 12, 0),
// r = (24, 24, 0), t = (0, 0, 1), scaled by 2^scale. det[r - q, t - q, p - q]
// = 12 s^3 (p_x - p_y) / s, so Orient3d(q, r, t, p) = sign(i - j), and Orient3d(p, q, r, t)
// (three transpositions away) = sign(j - i).
int CheckUlpGrid3d(int scale) {
  const double s = std::ldexp(1.0, scale);
  int naiveWrong = 0;
  for (int i = 0; i < 24; ++i)
    for (int j = 0; j < 24; ++j)
      for (int k = 0; k < 24; k += 5) {
        const Vec3 p(s * (0.5 + i * kUlpHalf), s * (0.5 + j * kUlpHalf), s * (0.5 + k * kUlpHalf));
        const Vec3 q(12 * s, 12 * s, 0), r(24 * s, 24 * s, 0), t(0, 0, s);
        const int expected = (i > j) - (i < j);
        EXPECT_EQ(S(Orient3d(q, r, t, p)), expected) << i << " " << j << " " << k;
        EXPECT_EQ(S(Orient3d(p, q, r, t)), -expected) << i << " " << j << " " << k;
        EXPECT_EQ(S(Orient3d(q, p, r, t)), expected);
        naiveWrong += NaiveOrient3d(p, q, r, t) != -expected;
      }
  return naiveWrong;
}

TEST(Predicates, Orient3dNearlyCoplanarUlpGrid) { EXPECT_GT(CheckUlpGrid3d(0), 50); }

TEST(Predicates, Orient3dUlpGridScaledToExtremes) {
  EXPECT_GT(CheckUlpGrid3d(250), 50);
  CheckUlpGrid3d(-280);
  CheckUlpGrid3d(-700);
  CheckUlpGrid3d(-1000);
  CheckUlpGrid3d(320);
  CheckUlpGrid3d(600);
}

TEST(Predicates, SmallestSubnormals) {
  const double t = 0x1p-1074;
  // det = t^2 and t^3: far below the smallest double, yet positive.
  EXPECT_EQ(S(Orient2d(Vec2(0, 0), Vec2(t, 0), Vec2(0, t))), 1);
  EXPECT_EQ(NaiveOrient2d(Vec2(0, 0), Vec2(t, 0), Vec2(0, t)), 0);
  EXPECT_EQ(S(Orient3d(Vec3(0), Vec3(t, 0, 0), Vec3(0, t, 0), Vec3(0, 0, t))), 1);
  EXPECT_EQ(S(Orient3d(Vec3(0), Vec3(0, t, 0), Vec3(t, 0, 0), Vec3(0, 0, t))), -1);
  // Mixed magnitudes: det = 2^1000 * 2^-1074 = 2^-74 (positive), and the four points
  // (0,0,0), (2^1000,0,0), (0,2^-1074,0), (0,0,2^1000) give 2^1000 * 2^-1074 * 2^1000.
  const double big = 0x1p1000;
  EXPECT_EQ(S(Orient2d(Vec2(0, 0), Vec2(big, 0), Vec2(big, t))), 1);
  EXPECT_EQ(S(Orient3d(Vec3(0), Vec3(big, 0, 0), Vec3(0, t, 0), Vec3(0, 0, big))), 1);
  EXPECT_EQ(S(Orient3d(Vec3(0), Vec3(big, 0, 0), Vec3(0, t, 0), Vec3(0, 0, -big))), -1);
}

TEST(Predicates, HugeCoordinatesWhoseDifferencesOverflow) {
  const double m = 0x1.fffffffffffffp1023;  // the largest double
  // b - a = 2m overflows in doubles. det[b - a, c - a] = 2m * m > 0.
  EXPECT_EQ(S(Orient2d(Vec2(-m, 0), Vec2(m, 0), Vec2(-m, m))), 1);
  EXPECT_EQ(S(Orient2d(Vec2(-m, -m), Vec2(0, 0), Vec2(m, m))), 0);  // the line y = x
  EXPECT_EQ(S(Orient3d(Vec3(-m, 0, 0), Vec3(m, 0, 0), Vec3(-m, m, 0), Vec3(-m, 0, m))), 1);
  EXPECT_EQ(S(Orient3d(Vec3(-m, -m, 0), Vec3(m, m, 0), Vec3(0, 0, m), Vec3(m, m, -m))), 0);
}

// Lattice points a, a + u, a + v, a + u + v (integers below 2^53: exact) are coplanar;
// moving the last by one ulp in z by d changes det[u, v, u + v + d e_z] to d (u x v)_z,
// whose sign is known in integers. Scaled by powers of two into every evaluation range.
TEST(Predicates, LatticeCoplanarAndOneUlpOff) {
  std::mt19937_64 rng(11);
  std::uniform_int_distribution<std::int64_t> far(-(std::int64_t{1} << 50), std::int64_t{1} << 50);
  std::uniform_int_distribution<std::int64_t> near(-(1 << 20), 1 << 20);
  const int scales[] = {0, -40, 200, -290, 280, -600, 700, -1020};
  int naiveWrong = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const Vec3 a(far(rng), far(rng), far(rng));
    const Vec3 u(near(rng), near(rng), near(rng)), v(near(rng), near(rng), near(rng));
    const std::int64_t cross = static_cast<std::int64_t>(u.x) * static_cast<std::int64_t>(v.y) -
                               static_cast<std::int64_t>(u.y) * static_cast<std::int64_t>(v.x);
    const int crossSign = (cross > 0) - (cross < 0);
    for (int scale : scales) {
      const double s = std::ldexp(1.0, scale);
      const Vec3 p = s * a, q = s * (a + u), r = s * (a + v), d = s * (a + u + v);
      ASSERT_EQ(S(Orient3d(p, q, r, d)), 0) << trial << " " << scale;
      const Vec3 up(d.x, d.y, std::nextafter(d.z, HUGE_VAL));
      const Vec3 down(d.x, d.y, std::nextafter(d.z, -HUGE_VAL));
      ASSERT_EQ(S(Orient3d(p, q, r, up)), crossSign) << trial << " " << scale;
      ASSERT_EQ(S(Orient3d(p, q, r, down)), -crossSign) << trial << " " << scale;
      if (scale == 0) naiveWrong += NaiveOrient3d(p, q, r, d) != 0;
      // In 2D: a, a + u, a + 2u are collinear; one ulp off in y by e gives u_x e.
      const Vec2 a2(p.x, p.y), b2 = Vec2(s * (a.x + u.x), s * (a.y + u.y)),
                               c2 = Vec2(s * (a.x + 2 * u.x), s * (a.y + 2 * u.y));
      ASSERT_EQ(S(Orient2d(a2, b2, c2)), 0);
      const int ux = (u.x > 0) - (u.x < 0);
      ASSERT_EQ(S(Orient2d(a2, b2, Vec2(c2.x, std::nextafter(c2.y, HUGE_VAL)))), ux);
      ASSERT_EQ(S(Orient2d(a2, b2, Vec2(c2.x, std::nextafter(c2.y, -HUGE_VAL)))), -ux);
    }
  }
  EXPECT_GT(naiveWrong, 0);  // the naive formula calls some exactly coplanar points not
}

TEST(Predicates, ProjectedOrientationAndCollinearity) {
  const Vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0), d(0, 0, 1);
  // (b - a) x (c - a) = (0, 0, 1); (b - a) x (d - a) = (0, -1, 0).
  EXPECT_EQ(S(OrientProjected(a, b, c, 2)), 1);
  EXPECT_EQ(S(OrientProjected(a, b, c, 0)), 0);
  EXPECT_EQ(S(OrientProjected(a, b, c, 1)), 0);
  EXPECT_EQ(S(OrientProjected(a, b, d, 1)), -1);
  EXPECT_FALSE(Collinear(a, b, c));
  EXPECT_TRUE(Collinear(a, a, c));
  EXPECT_TRUE(Collinear(Vec3(1e17, 3, -7), Vec3(1e17, 3, -7), Vec3(1e17, 3, -7)));
  // 0.1, 0.2, 0.3 (as doubles) on the line x = y = z: collinear; nudged by one ulp: not.
  const Vec3 p(0.1), q(0.2), r(0.3);
  EXPECT_TRUE(Collinear(p, q, r));
  EXPECT_FALSE(Collinear(p, q, Vec3(0.3, 0.3, std::nextafter(0.3, 1.0))));
}

TEST(Predicates, RandomInputsAreAntisymmetric) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> coord(-1.0, 1.0);
  for (int trial = 0; trial < 2000; ++trial) {
    Vec3 p[4];
    for (Vec3& x : p) x = Vec3(coord(rng), coord(rng), coord(rng));
    if (trial % 2) p[3] = p[0] + (p[1] - p[0]) * 0.5 + (p[2] - p[0]) * 0.25;  // nearly coplanar
    const int s = S(Orient3d(p[0], p[1], p[2], p[3]));
    EXPECT_EQ(S(Orient3d(p[1], p[0], p[2], p[3])), -s);
    EXPECT_EQ(S(Orient3d(p[1], p[2], p[0], p[3])), s);
    EXPECT_EQ(S(Orient3d(p[0], p[1], p[3], p[2])), -s);
    EXPECT_EQ(S(Orient3d(p[3], p[1], p[2], p[0])), -s);
    const Vec2 a(p[0]), b(p[1]), c(p[2]);
    const int t = S(Orient2d(a, b, c));
    EXPECT_EQ(S(Orient2d(b, c, a)), t);
    EXPECT_EQ(S(Orient2d(b, a, c)), -t);
  }
}

}  // namespace
}  // namespace coons::kernel
