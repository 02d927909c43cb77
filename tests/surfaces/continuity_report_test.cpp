// The continuity report on synthetic edges whose answers are known by construction: halves of
// one patch (C1, or G1 with a known constant ratio), the same with one half transposed and
// reversed, planar pairs folded by a known angle, a known gap, a known varying ratio, and a fan
// whose edges meet at a pole.

#include "coons/surfaces/continuity_report.h"

#include <gtest/gtest.h>

#include <cmath>

namespace coons::surfaces {
namespace {

using kernel::Vec3;
constexpr double kPi = 3.14159265358979323846;

BSplineSurface Bicubic(const std::vector<Vec3>& p) {
  auto s = BezierSurface::Create(3, 3, p);
  EXPECT_TRUE(s.ok());
  return s->ToBSpline();
}

// A curved bicubic patch (not a surface of revolution, no symmetry to hide mistakes).
std::vector<Vec3> CurvedNet() {
  std::vector<Vec3> p;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      p.push_back({i + 0.1 * j * j, j + 0.05 * i * j, 0.3 * std::sin(i + 2.0 * j) + 0.1 * i * i});
  return p;
}

// Splits the net at u = s by de Casteljau on each column (written here, independent of the
// library): left is [0, s], right is [s, 1], each reparametrized to [0, 1].
void SplitU(const std::vector<Vec3>& p, double s, std::vector<Vec3>& left,
            std::vector<Vec3>& right) {
  left.assign(16, Vec3(0.0));
  right.assign(16, Vec3(0.0));
  for (int j = 0; j < 4; ++j) {
    Vec3 c[4];
    for (int i = 0; i < 4; ++i) c[i] = p[i * 4 + j];
    for (int level = 0; level < 4; ++level) {
      left[level * 4 + j] = c[0];
      right[(3 - level) * 4 + j] = c[3 - level];
      for (int i = 0; i + level < 3; ++i) c[i] = (1 - s) * c[i] + s * c[i + 1];
    }
  }
}

PatchNetwork Pair(const std::vector<Vec3>& a, const std::vector<Vec3>& b, double tol = 1e-12) {
  auto net = PatchNetwork::Create({Bicubic(a), Bicubic(b)}, {.matchTolerance = tol});
  EXPECT_TRUE(net.ok()) << net.error().ToString();
  EXPECT_EQ(net->SharedEdges().size(), 1u);
  return *net;
}

EdgeContinuity MeasureOne(const PatchNetwork& net, const ContinuityOptions& o = {}) {
  auto r = MeasureContinuity(net, o);
  EXPECT_TRUE(r.ok()) << r.error().ToString();
  EXPECT_EQ(r->edges.size(), 1u);
  return r->edges[0];
}

void ExpectNoNaN(const EdgeContinuity& e) {
  for (double v :
       {e.gap.value, e.gap.t, e.angleDegrees.value, e.angleDegrees.t, e.crossMismatch.value,
        e.crossMismatchRelative.value, e.ratioMin, e.ratioMax, e.bestRatio,
        e.scaledMismatchRelative.value, e.curvatureRelative.value, e.curvatureRelative.t})
    EXPECT_TRUE(std::isfinite(v));
}

TEST(Continuity, HalvesOfOnePatchAreC1AndG2) {
  std::vector<Vec3> l, r;
  SplitU(CurvedNet(), 0.5, l, r);
  EdgeContinuity e = MeasureOne(Pair(l, r));
  EXPECT_EQ(e.edge.a.side, PatchSide::kU1);
  EXPECT_EQ(e.level, Continuity::kC1);
  EXPECT_TRUE(e.g2);
  EXPECT_LT(e.gap.value, 1e-14);
  EXPECT_LT(e.angleDegrees.value, 1e-9);
  EXPECT_LT(e.crossMismatchRelative.value, 1e-12);
  EXPECT_NEAR(e.ratioMin, 1.0, 1e-12);
  EXPECT_NEAR(e.ratioMax, 1.0, 1e-12);
  EXPECT_LT(e.curvatureRelative.value, 1e-9);
  EXPECT_EQ(e.samples, 65);
  EXPECT_EQ(e.Verdict(), "C1 G2");
  ExpectNoNaN(e);
}

TEST(Continuity, AReparametrizedNeighbourIsStillC1) {
  // The right half with its parameters transposed and one reversed: P'(i, j) = P(j, 3 - i), so
  // the shared edge is its v0 side, running against the left half's u1 side.
  std::vector<Vec3> l, r, t(16);
  SplitU(CurvedNet(), 0.5, l, r);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) t[i * 4 + j] = r[j * 4 + (3 - i)];
  EdgeContinuity e = MeasureOne(Pair(l, t));
  EXPECT_EQ(e.edge.b.side, PatchSide::kV0);
  EXPECT_TRUE(e.edge.reversed);
  EXPECT_EQ(e.level, Continuity::kC1);
  EXPECT_TRUE(e.g2);
  EXPECT_LT(e.crossMismatchRelative.value, 1e-12);
  EXPECT_EQ(e.Verdict(), "C1 G2");
}

TEST(Continuity, ScaledTangentsAreG1NotC1) {
  // Split at u = 1/4: the left half's cross derivative is 1/4 S_u, the right's 3/4 S_u, so
  // d_a = -(1/3) d_b everywhere: G1 (and G2: one surface), C1 only after reparametrizing.
  std::vector<Vec3> l, r;
  SplitU(CurvedNet(), 0.25, l, r);
  EdgeContinuity e = MeasureOne(Pair(l, r));
  EXPECT_EQ(e.level, Continuity::kG1);
  EXPECT_TRUE(e.scaledC1);
  EXPECT_TRUE(e.g2);
  EXPECT_NEAR(e.bestRatio, 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(e.ratioMin, 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(e.ratioMax, 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(e.crossMismatchRelative.value, 2.0 / 3.0, 1e-12);  // |1/4 - 3/4| / (3/4)
  EXPECT_EQ(e.Verdict(), "G1 G2 (C1 with k = 0.333333)");
}

// Planar patch z = 0 over [0,1]^2 with uniform control points, and its neighbour beyond x = 1
// whose inner row j sits at distance c[j] / 3 from the boundary, folded up by `fold` radians.
PatchNetwork FoldedPair(double fold, const double c[4]) {
  std::vector<Vec3> a, b;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) a.push_back({i / 3.0, j / 3.0, 0.0});
  const Vec3 dir(std::cos(fold), 0.0, std::sin(fold));
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      const double reach = i == 0 ? 0.0 : i == 1 ? c[j] / 3.0 : i / 3.0;
      b.push_back(Vec3(1.0, j / 3.0, 0.0) + reach * dir);
    }
  return Pair(a, b);
}

TEST(Continuity, AFoldIsMeasuredAsItsAngleAndIsC0Only) {
  const double c[4] = {1, 1, 1, 1};
  EdgeContinuity e = MeasureOne(FoldedPair(10.0 * kPi / 180.0, c));
  EXPECT_EQ(e.level, Continuity::kC0);
  EXPECT_FALSE(e.g2);
  EXPECT_NEAR(e.angleDegrees.value, 10.0, 1e-9);
  EXPECT_LT(e.gap.value, 1e-15);
  // |d_a| = |d_b| = 1 at 10 degrees off straight: |d_a + d_b| = 2 sin(5 deg).
  EXPECT_NEAR(e.crossMismatch.value, 2 * std::sin(5.0 * kPi / 180.0), 1e-12);
  EXPECT_EQ(e.Verdict(), "C0");
}

TEST(Continuity, AVaryingRatioIsG1WithoutAConstantRatio) {
  // Coplanar, so G1 (and G2: both flat); |d_b|(t) = sum B_j(t) c_j, 1 at the ends and
  // (1 + 3*2 + 3*2 + 1) / 8 = 1.75 at t = 1/2 for c = (1, 2, 2, 1); |d_a| = 1.
  const double c[4] = {1, 2, 2, 1};
  EdgeContinuity e = MeasureOne(FoldedPair(0.0, c));
  EXPECT_EQ(e.level, Continuity::kG1);
  EXPECT_FALSE(e.scaledC1);
  EXPECT_TRUE(e.g2);
  EXPECT_LT(e.angleDegrees.value, 1e-12);
  EXPECT_NEAR(e.ratioMax, 1.0, 1e-12);
  EXPECT_NEAR(e.ratioMin, 1.0 / 1.75, 1e-3);  // sampled; 1/2 is a sample here
  EXPECT_NEAR(e.crossMismatch.value, 0.75, 1e-9);
  EXPECT_NEAR(e.crossMismatch.t, 0.5, 1e-6);
}

TEST(Continuity, AGapIsMeasuredWhereItIsLargest) {
  // b's boundary row lifted by h at its two middle points: the gap is h (B1 + B2)(t), largest
  // at t = 1/2 where it is 3h/4. Given as a shared edge (the rows do not match).
  const double h = 0.01;
  std::vector<Vec3> a, b;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      a.push_back({i / 3.0, j / 3.0, 0.0});
      b.push_back({1.0 + i / 3.0, j / 3.0, i == 0 && (j == 1 || j == 2) ? h : 0.0});
    }
  auto net = PatchNetwork::CreateWithEdges({Bicubic(a), Bicubic(b)},
                                           {{{0, PatchSide::kU1}, {1, PatchSide::kU0}}});
  ASSERT_TRUE(net.ok());
  EdgeContinuity e = MeasureOne(*net);
  EXPECT_EQ(e.level, Continuity::kNone);
  EXPECT_NEAR(e.gap.value, 0.75 * h, 1e-15);
  EXPECT_NEAR(e.gap.t, 0.5, 1e-6);
  EXPECT_EQ(e.Verdict(), "none");
}

// Two flat triangular patches whose u0 rows collapse to the origin, sharing their v0 edge (the
// x axis from the apex); the second is folded down by `fold` about that edge.
PatchNetwork Fan(double fold) {
  std::vector<Vec3> a, b;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      a.push_back(i / 3.0 * Vec3(1.0, j / 3.0, 0.0));
      b.push_back(i / 3.0 * Vec3(1.0, -j / 3.0 * std::cos(fold), -j / 3.0 * std::sin(fold)));
    }
  auto net = PatchNetwork::Create({Bicubic(a), Bicubic(b)});
  EXPECT_TRUE(net.ok());
  EXPECT_EQ(net->CollapsedEdges().size(), 2u);
  return *net;
}

TEST(Continuity, APoleUsesTheLimitNormal) {
  for (double degrees : {0.0, 30.0}) {
    EdgeContinuity e = MeasureOne(Fan(degrees * kPi / 180.0));
    EXPECT_EQ(e.edge.a.side, PatchSide::kV0);
    EXPECT_GT(e.limitNormalSamples, 0);  // t = 0, the apex
    EXPECT_NEAR(e.angleDegrees.value, degrees, 1e-9);
    ExpectNoNaN(e);
    // Unfolded, the two are mirror images in the shared edge's line: d_a = -d_b, C1.
    EXPECT_EQ(e.level, degrees == 0 ? Continuity::kC1 : Continuity::kC0) << e.Verdict();
  }
}

TEST(Continuity, DifferentCurvaturesAreC1NotG2ByTheirRelativeDifference) {
  // z = c1 (x - 1)^2 on x in [0, 1] and z = c2 (x - 1)^2 on [1, 2], extruded along y: tangent
  // at x = 1 with equal unit-speed cross derivatives (C1), normal curvatures 2 c1 and 2 c2 there.
  // In the cubic Bernstein basis (1 - u)^2 = B0 + B1 / 3 and u^2 = B2 / 3 + B3.
  const double c1 = 0.2, c2 = 0.5, za[4] = {1, 1.0 / 3, 0, 0}, zb[4] = {0, 0, 1.0 / 3, 1};
  std::vector<Vec3> a, b;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      a.push_back({i / 3.0, j / 3.0, c1 * za[i]});
      b.push_back({1 + i / 3.0, j / 3.0, c2 * zb[i]});
    }
  EdgeContinuity e = MeasureOne(Pair(a, b));
  EXPECT_EQ(e.level, Continuity::kC1);
  EXPECT_FALSE(e.g2);
  EXPECT_NEAR(e.curvatureRelative.value, (c2 - c1) / c2, 1e-12);
  EXPECT_EQ(e.Verdict(), "C1");
}

TEST(Continuity, HugeAndTinyCoordinatesGiveNoNaN) {
  // Squared lengths, cross products and the fundamental forms overflow or underflow at these
  // scales; those quantities are then skipped, never NaN.
  for (double scale : {1e-160, 1e-100, 1e100, 1e150, 1e200, 1e300}) {
    std::vector<Vec3> l, r;
    SplitU(CurvedNet(), 0.5, l, r);
    for (Vec3& q : l) q *= scale;
    for (Vec3& q : r) q *= scale;
    EdgeContinuity e = MeasureOne(Pair(l, r, 0.0));  // the split rows are bit-equal
    ExpectNoNaN(e);
    if (scale == 1e100) {
      EXPECT_EQ(e.level, Continuity::kC1) << scale;
    }
  }
}

TEST(Continuity, RejectsBadOptions) {
  std::vector<Vec3> l, r;
  SplitU(CurvedNet(), 0.5, l, r);
  PatchNetwork net = Pair(l, r);
  EXPECT_FALSE(MeasureContinuity(net, {.samplesPerSpan = 0}).ok());
  auto nan = MeasureContinuity(net, {.angleDegrees = std::nan("")});
  ASSERT_FALSE(nan.ok());
  EXPECT_EQ(nan.error().message(), "angle tolerance must be finite and >= 0 (got nan)");
}

}  // namespace
}  // namespace coons::surfaces
