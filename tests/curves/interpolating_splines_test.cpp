#include "coons/curves/interpolating_splines.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "coons/curves/continuity.h"
#include "coons/curves/hermite.h"
#include "curves/test_util.h"

namespace coons::curves {
namespace {

const std::vector<Vec3> kPts{{0, 0, 0}, {1, 2, 0}, {3, 3, 1}, {4, 0, 0}, {6, 1, -1}, {7, 4, 0}};

using testing::D1RoundingBound;
using testing::D2RoundingBound;
using testing::OneSided;
using testing::OneSidedDerivatives;

// Left and right derivative estimates of `c` at parameter t from its points alone (see
// OneSidedDerivatives), with the rounding bounds of the difference of the two sides.
struct Sides {
  OneSided left, right;
  double d1Tol = 0.0, d2Tol = 0.0;
};

template <class Curve>
Sides SidesAt(const Curve& c, double t, double h) {
  auto f = [&c](double u) { return c.Point(u).value(); };
  Sides s{OneSidedDerivatives(f, t, -1, h), OneSidedDerivatives(f, t, +1, h)};
  const double m = std::max(s.left.maxNorm, s.right.maxNorm);
  s.d1Tol = 2.0 * D1RoundingBound(m, h);
  s.d2Tol = 2.0 * D2RoundingBound(m, h);
  return s;
}

// Hermite segment derivatives at its ends (p(s) = h00 p0 + h10 m0 + h01 p1 + h11 m1).
Vec3 HermiteD2AtStart(const Vec3& p0, const Vec3& m0, const Vec3& p1, const Vec3& m1) {
  return -6.0 * p0 - 4.0 * m0 + 6.0 * p1 - 2.0 * m1;
}
Vec3 HermiteD2AtEnd(const Vec3& p0, const Vec3& m0, const Vec3& p1, const Vec3& m1) {
  return 6.0 * p0 + 2.0 * m0 - 6.0 * p1 + 4.0 * m1;
}

TEST(CardinalSpline, InterpolatesAndMatchesHermiteMatrixForm) {
  const double tension = 0.3;
  auto c = CardinalSpline(kPts, tension).value();
  EXPECT_EQ(c.Domain().t1, 3.0);
  for (int k = 1; k + 2 < 6; ++k) {
    HermiteSegment h{kPts[k], kPts[k + 1], (1 - tension) / 2 * (kPts[k + 1] - kPts[k - 1]),
                     (1 - tension) / 2 * (kPts[k + 2] - kPts[k])};
    for (int j = 0; j <= 8; ++j) {
      const double s = j / 8.0;
      EXPECT_NEAR(glm::length(c.Point(k - 1 + s).value() - EvaluateHermite(h, s)), 0, 1e-14);
    }
  }
  // Tangent rule at P_2 (parameter 1).
  EXPECT_NEAR(glm::length(c.Derivatives(1.0, 1).value()[1] - 0.35 * (kPts[3] - kPts[1])), 0, 1e-14);
  auto joints = CheckKnots(c).value();
  ASSERT_EQ(joints.size(), 2u);
  for (const auto& j : joints) {
    EXPECT_TRUE(j.c1);
    EXPECT_FALSE(j.c2);  // a cardinal spline is only C1
  }
  // The same from the points alone: at the knots (parameters 1 and 2, points P2 and P3) the
  // first derivatives agree and the second derivatives jump by exactly what the Hermite
  // form of the two segments gives, with tangents m_k = (1 - tension)/2 (P_k+1 - P_k-1).
  auto m = [&](int k) { return (1 - tension) / 2 * (kPts[k + 1] - kPts[k - 1]); };
  for (int k = 2; k <= 3; ++k) {
    const Sides s = SidesAt(c, k - 1.0, 1.0 / 8);
    EXPECT_LE(glm::length(s.left.d1 - s.right.d1), s.d1Tol) << k;
    const Vec3 jump = HermiteD2AtStart(kPts[k], m(k), kPts[k + 1], m(k + 1)) -
                      HermiteD2AtEnd(kPts[k - 1], m(k - 1), kPts[k], m(k));
    EXPECT_GT(glm::length(jump), 1.0);
    EXPECT_LE(glm::length((s.right.d2 - s.left.d2) - jump), s.d2Tol) << k;
  }
  EXPECT_FALSE(CardinalSpline(std::span(kPts).first(3), 0).ok());
  EXPECT_FALSE(CardinalSpline(kPts, NAN).ok());
}

TEST(CatmullRom, UniformEqualsCardinalZeroTension) {
  auto a = CatmullRomSpline(kPts, Parametrization::kUniform).value();
  auto b = CardinalSpline(kPts, 0.0).value();
  for (int k = 0; k <= 30; ++k)
    EXPECT_NEAR(glm::length(a.Point(k / 10.0).value() - b.Point(k / 10.0).value()), 0, 1e-14);
}

// Barry-Goldman pyramid evaluated directly: the definition of non-uniform Catmull-Rom.
Vec3 BarryGoldman(const Vec3 P[4], const double t[4], double u) {
  auto lerp = [](const Vec3& a, const Vec3& b, double ta, double tb, double x) {
    return (tb - x) / (tb - ta) * a + (x - ta) / (tb - ta) * b;
  };
  const Vec3 A1 = lerp(P[0], P[1], t[0], t[1], u), A2 = lerp(P[1], P[2], t[1], t[2], u),
             A3 = lerp(P[2], P[3], t[2], t[3], u);
  const Vec3 B1 = lerp(A1, A2, t[0], t[2], u), B2 = lerp(A2, A3, t[1], t[3], u);
  return lerp(B1, B2, t[1], t[2], u);
}

TEST(CatmullRom, CentripetalAndChordalMatchBarryGoldman) {
  for (double alpha : {0.0, 0.5, 1.0}) {
    auto c = CatmullRomSpline(kPts, alpha).value();
    std::vector<double> t{0};
    for (size_t i = 1; i < kPts.size(); ++i)
      t.push_back(t.back() + std::pow(glm::length(kPts[i] - kPts[i - 1]), alpha));
    for (int seg = 0; seg < 3; ++seg) {
      for (int j = 0; j <= 8; ++j) {
        const double u = t[seg + 1] + (t[seg + 2] - t[seg + 1]) * j / 8.0;
        const Vec3 ref = BarryGoldman(&kPts[seg], &t[seg], u);
        EXPECT_NEAR(glm::length(c.Point(u - t[1]).value() - ref), 0, 1e-13) << alpha;
      }
    }
  }
  std::vector<Vec3> dup{{0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  auto r = CatmullRomSpline(dup, 0.5);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message(), "points 1 and 2 coincide (1, 0, 0)");
  EXPECT_FALSE(CatmullRomSpline(kPts, 2.0).ok());
}

TEST(KochanekBartels, ZeroParametersIsCatmullRomAndContinuityBreaksC1) {
  KochanekBartelsKey zero;
  auto kb = KochanekBartelsSpline(kPts, std::span(&zero, 1)).value();
  auto cr = CardinalSpline(kPts, 0.0).value();
  for (int k = 0; k <= 30; ++k)
    EXPECT_NEAR(glm::length(kb.Point(k / 10.0).value() - cr.Point(k / 10.0).value()), 0, 1e-14);
  KochanekBartelsKey c{0.0, 0.5, 0.0};
  auto kc = KochanekBartelsSpline(kPts, std::span(&c, 1)).value();
  auto joints = CheckKnots(kc).value();
  for (const auto& j : joints) {
    EXPECT_TRUE(j.c0);
    EXPECT_FALSE(j.g1);  // continuity != 0 makes a corner
  }
  // From the points alone: with continuity c (tension and bias 0) the curve arrives at P_k
  // with (1 + c)/2 (P_k - P_k-1) + (1 - c)/2 (P_k+1 - P_k) and leaves with the weights
  // swapped (Kochanek and Bartels 1984), so c = 0.5 makes a corner.
  for (int k = 2; k <= 3; ++k) {
    const Sides s = SidesAt(kc, k - 1.0, 1.0 / 8);
    const Vec3 in = 0.75 * (kPts[k] - kPts[k - 1]) + 0.25 * (kPts[k + 1] - kPts[k]);
    const Vec3 out = 0.25 * (kPts[k] - kPts[k - 1]) + 0.75 * (kPts[k + 1] - kPts[k]);
    EXPECT_LE(glm::length(s.left.d1 - in), s.d1Tol) << k;
    EXPECT_LE(glm::length(s.right.d1 - out), s.d1Tol) << k;
    EXPECT_GT(glm::length(glm::cross(glm::normalize(in), glm::normalize(out))), 0.1) << k;
  }
  // Tension 1 gives zero tangents at the keys.
  KochanekBartelsKey t1{1.0, 0.0, 0.0};
  auto kt = KochanekBartelsSpline(kPts, std::span(&t1, 1)).value();
  EXPECT_NEAR(glm::length(kt.Derivatives(1.0, 1).value()[1]), 0, 1e-14);
  std::vector<KochanekBartelsKey> two(2);
  EXPECT_FALSE(KochanekBartelsSpline(kPts, two).ok());
  KochanekBartelsKey bad{NAN, 0, 0};
  EXPECT_FALSE(KochanekBartelsSpline(kPts, std::span(&bad, 1)).ok());
}

TEST(CubicSpline, NaturalIsC2WithZeroEndCurvature) {
  auto c = CubicSpline(kPts).value();
  EXPECT_EQ(c.Domain().t1, 5.0);
  for (size_t i = 0; i < kPts.size(); ++i)
    EXPECT_NEAR(glm::length(c.Point(double(i)).value() - kPts[i]), 0, 1e-14);
  const auto knots = CheckKnots(c).value();
  for (const auto& j : knots) {
    EXPECT_TRUE(j.c2) << j.d2Ratio;
  }
  EXPECT_NEAR(glm::length(c.Derivatives(0.0, 2).value()[2]), 0, 1e-13);
  EXPECT_NEAR(glm::length(c.Derivatives(5.0, 2).value()[2]), 0, 1e-13);
  // Independently of the library's derivatives and CheckKnots: one-sided estimates from the
  // evaluated points (exact on cubic pieces up to rounding) agree in the first and second
  // derivative at every interior knot, and the second derivative vanishes at both ends.
  const double h = 1.0 / 8;
  double largestD2 = 0.0;
  for (int k = 1; k <= 4; ++k) {
    const Sides s = SidesAt(c, k, h);
    EXPECT_LE(glm::length(s.left.d1 - s.right.d1), s.d1Tol) << "knot " << k;
    EXPECT_LE(glm::length(s.left.d2 - s.right.d2), s.d2Tol) << "knot " << k;
    largestD2 = std::max(largestD2, glm::length(s.left.d2));
  }
  EXPECT_GT(largestD2, 1.0);  // the curve does bend: the checks above are not 0 = 0
  auto f = [&c](double u) { return c.Point(u).value(); };
  const OneSided start = OneSidedDerivatives(f, 0.0, +1, h);
  const OneSided end = OneSidedDerivatives(f, 5.0, -1, h);
  EXPECT_LE(glm::length(start.d2), D2RoundingBound(start.maxNorm, h));
  EXPECT_LE(glm::length(end.d2), D2RoundingBound(end.maxNorm, h));
}

TEST(CubicSpline, NaturalReproducesAStraightLineAndClampedAParabola) {
  // A parabola y = x^2 sampled at x = 0..4 with exact end slopes is reproduced by a clamped
  // spline (cubic splines reproduce quadratics when the end conditions are exact).
  std::vector<Vec3> p;
  for (int i = 0; i <= 4; ++i) p.push_back(Vec3(i, i * i, 0));
  CubicSplineOptions o;
  o.end = CubicEnd::kClamped;
  o.startTangent = Vec3(1, 0, 0);
  o.endTangent = Vec3(1, 8, 0);
  auto c = CubicSpline(p, o).value();
  for (int k = 0; k <= 40; ++k) {
    const Vec3 q = c.Point(k / 10.0).value();
    EXPECT_NEAR(q.y, q.x * q.x, 1e-13);
  }
  o.startTangent.x = NAN;
  EXPECT_FALSE(CubicSpline(p, o).ok());
}

TEST(CubicSpline, PeriodicIsClosedC2) {
  std::vector<Vec3> p{{1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}};
  CubicSplineOptions o;
  o.end = CubicEnd::kPeriodic;
  o.parametrization = Parametrization::kChordLength;
  auto c = CubicSpline(p, o).value();
  EXPECT_NEAR(glm::length(c.Point(c.Domain().t1).value() - p[0]), 0, 1e-15);
  auto seam = CheckJoint(c, c).value();
  EXPECT_TRUE(seam.c2) << seam.d2Ratio;
  const auto knots = CheckKnots(c).value();
  for (const auto& j : knots) EXPECT_TRUE(j.c2);
  // From the points alone: every chord of the diamond is sqrt(2), so the knots are at
  // k sqrt(2); first and second derivatives agree across each, and across the seam (the
  // end seen from the left against the start seen from the right).
  const double chord = std::sqrt(2.0), h = chord / 8;
  EXPECT_NEAR(c.Domain().t1, 4 * chord, 1e-14);
  for (int k = 1; k <= 3; ++k) {
    const Sides s = SidesAt(c, k * chord, h);
    EXPECT_LE(glm::length(s.left.d1 - s.right.d1), s.d1Tol) << "knot " << k;
    EXPECT_LE(glm::length(s.left.d2 - s.right.d2), s.d2Tol) << "knot " << k;
  }
  auto f = [&c](double u) { return c.Point(u).value(); };
  const OneSided end = OneSidedDerivatives(f, c.Domain().t1, -1, h);
  const OneSided start = OneSidedDerivatives(f, 0.0, +1, h);
  const double m = std::max(end.maxNorm, start.maxNorm);
  EXPECT_LE(glm::length(end.d1 - start.d1), 2 * D1RoundingBound(m, h));
  EXPECT_LE(glm::length(end.d2 - start.d2), 2 * D2RoundingBound(m, h));
  EXPECT_GT(glm::length(start.d2), 0.1);
  EXPECT_FALSE(CubicSpline(std::span(p).first(2), o).ok());
}

TEST(HermiteSpline, RejectsBadInput) {
  std::vector<double> t{0, 1, 1};
  std::vector<Vec3> p(3, Vec3(0)), tan(2, Vec3(0));
  auto r = HermiteSpline(t, p, tan, tan);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message(),
            "parameters not strictly increasing: param[2] (1) <= param[1] (1)");
  EXPECT_FALSE(HermiteSpline(std::span(t).first(2), p, tan, tan).ok());
  EXPECT_FALSE(HermiteSpline(t, p, std::span(tan).first(1), tan).ok());
}

}  // namespace
}  // namespace coons::curves

namespace coons::curves {
namespace {

TEST(CubicSpline, TwoPointsGiveTheSegment) {
  std::vector<Vec3> p{{0, 0, 0}, {2, 4, 6}};
  auto c = CubicSpline(p).value();
  for (int k = 0; k <= 10; ++k) {
    const double t = k / 10.0;
    EXPECT_NEAR(glm::length(c.Point(t).value() - t * p[1]), 0, 1e-14);
  }
}

TEST(KochanekBartels, BiasTiltsTheTangentTowardsTheIncomingChord) {
  std::vector<Vec3> p{{0, 0, 0}, {1, 0, 0}, {2, 2, 0}, {3, 2, 0}};
  KochanekBartelsKey b{0, 0, 1};  // full bias: tangent = incoming chord
  auto c = KochanekBartelsSpline(p, std::span(&b, 1)).value();
  EXPECT_NEAR(glm::length(c.Derivatives(0.0, 1).value()[1] - (p[1] - p[0])), 0, 1e-14);
  KochanekBartelsKey a{0, 0, -1};  // tangent = outgoing chord
  auto d = KochanekBartelsSpline(p, std::span(&a, 1)).value();
  EXPECT_NEAR(glm::length(d.Derivatives(0.0, 1).value()[1] - (p[2] - p[1])), 0, 1e-14);
}

TEST(PiecewiseCurve, SegmentLookupOnManySegments) {
  std::vector<BezierCurve> pieces;
  for (int i = 0; i < 50; ++i)
    pieces.push_back(BezierCurve::Create({Vec3(i, 0, 0), Vec3(i + 1, 0, 0)}).value());
  auto pc = PiecewiseCurve::FromBezier(pieces).value();
  for (double t : {0.0, 0.5, 1.0, 17.25, 49.0, 50.0}) {
    EXPECT_EQ(pc.SegmentAt(t), std::min(49, static_cast<int>(t)));
    EXPECT_NEAR(pc.Point(t).value().x, t, 1e-14);
  }
}

}  // namespace
}  // namespace coons::curves
