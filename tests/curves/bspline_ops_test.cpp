#include "coons/curves/bspline_ops.h"

#include <gtest/gtest.h>

#include <cmath>

#include "coons/curves/conics.h"
#include "test_util.h"

namespace coons::curves {
namespace {

using testing::Lcg;
using testing::RandomCurve;

double MaxDeviation(const BSplineCurve& a, const BSplineCurve& b) {
  double m = 0;
  const Interval d = a.Domain();
  for (int k = 0; k <= 200; ++k) {
    const double t = d.t0 + d.Length() * k / 200.0;
    m = std::max(m, glm::length(a.Point(t).value() - b.Point(t, DomainPolicy::kClamp).value()));
  }
  return m;
}

TEST(BSplineOps, InsertKnotKeepsCurveAndMatchesNurbsBookCount) {
  Lcg g;
  for (int p = 1; p <= 7; ++p) {
    const BSplineCurve c = RandomCurve(g, p, p + 5, true);
    for (int times = 1; times <= p; ++times) {
      const double u = 0.37;
      auto r = InsertKnot(c, u, times);
      ASSERT_TRUE(r.ok()) << r.error().message();
      EXPECT_EQ(r->NumControlPoints(), c.NumControlPoints() + times);
      EXPECT_EQ(KnotMultiplicity(r->Knots(), u), times);
      EXPECT_LT(MaxDeviation(c, *r), 1e-13);
    }
  }
}

TEST(BSplineOps, InsertKnotRejectsBadInput) {
  auto c =
      BSplineCurve::CreateClampedUniform(3, {{0, 0, 0}, {1, 1, 0}, {2, 0, 0}, {3, 1, 0}, {4, 0, 0}})
          .value();
  auto r = InsertKnot(c, 0.5, 3);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message(), "cannot insert knot 0.5 3 times: multiplicity 1 + 3 > degree 3");
  EXPECT_FALSE(InsertKnot(c, 0.0, 1).ok());
  EXPECT_FALSE(InsertKnot(c, NAN, 1).ok());
  EXPECT_FALSE(InsertKnot(c, 0.3, -1).ok());
  EXPECT_FALSE(RefineKnots(c, {0.2, 1.5}).ok());
}

TEST(BSplineOps, RefineThenRemoveRoundTrips) {
  Lcg g;
  const BSplineCurve c = RandomCurve(g, 3, 8, true);
  auto r = RefineKnots(c, {0.11, 0.52, 0.52, 0.8}).value();
  EXPECT_EQ(r.NumControlPoints(), c.NumControlPoints() + 4);
  EXPECT_LT(MaxDeviation(c, r), 1e-13);
  auto rem = RemoveKnot(r, 0.52, 2, 1e-9).value();
  EXPECT_EQ(rem.removed, 2);
  EXPECT_EQ(rem.curve.NumControlPoints(), r.NumControlPoints() - 2);
  EXPECT_LT(MaxDeviation(c, rem.curve), 1e-12);
  // A genuine knot of a generic curve cannot be removed within a tiny tolerance.
  const double u = InteriorBreakpoints(3, c.Knots(), c.NumControlPoints())[0];
  auto keep = RemoveKnot(c, u, 1, 1e-9).value();
  EXPECT_EQ(keep.removed, 0);
  EXPECT_FALSE(RemoveKnot(c, 0.123456, 1, 1e-9).ok());
  EXPECT_FALSE(RemoveKnot(c, u, 0, 1e-9).ok());
  EXPECT_FALSE(RemoveKnot(c, u, 1, -1).ok());
}

TEST(BSplineOps, ElevateDegreeKeepsCurve) {
  Lcg g;
  for (int p = 1; p <= 6; ++p) {
    for (bool rational : {false, true}) {
      const BSplineCurve c = RandomCurve(g, p, p + 6, rational);
      for (int t = 1; t <= 2; ++t) {
        auto e = ElevateDegree(c, t);
        ASSERT_TRUE(e.ok()) << e.error().message();
        EXPECT_EQ(e->Degree(), p + t);
        // Each distinct interior knot gains t copies; the end knots too.
        const int distinct =
            static_cast<int>(InteriorBreakpoints(p, c.Knots(), c.NumControlPoints()).size());
        EXPECT_EQ(e->NumControlPoints(), c.NumControlPoints() + t * (distinct + 1));
        EXPECT_LT(MaxDeviation(c, *e), 1e-13) << p << " " << t;
      }
    }
  }
  auto c = RandomCurve(g, 3, 6, false);
  EXPECT_FALSE(ElevateDegree(c, -1).ok());
  EXPECT_FALSE(ElevateDegree(c, 40).ok());
}

TEST(BSplineOps, DecomposeAndSplit) {
  Lcg g;
  const BSplineCurve c = RandomCurve(g, 4, 11, true);
  auto pieces = DecomposeToBezier(c);
  const int spans =
      static_cast<int>(InteriorBreakpoints(4, c.Knots(), c.NumControlPoints()).size()) + 1;
  ASSERT_EQ(static_cast<int>(pieces.size()), spans);
  for (const auto& piece : pieces) {
    for (int k = 0; k <= 8; ++k) {
      const double s = k / 8.0;
      const double t = piece.t0 + (piece.t1 - piece.t0) * s;
      EXPECT_NEAR(
          glm::length(piece.curve.Point(s).value() - c.Point(t, DomainPolicy::kClamp).value()), 0,
          1e-13);
    }
  }
  auto [a, b] = Split(c, 0.42).value();
  EXPECT_EQ(a.Domain().t1, 0.42);
  EXPECT_EQ(b.Domain().t0, 0.42);
  for (int k = 0; k <= 20; ++k) {
    const double ta = 0.42 * k / 20.0, tb = 0.42 + 0.58 * k / 20.0;
    EXPECT_NEAR(glm::length(a.Point(ta, DomainPolicy::kClamp).value() - c.Point(ta).value()), 0,
                1e-13);
    EXPECT_NEAR(glm::length(b.Point(tb, DomainPolicy::kClamp).value() -
                            c.Point(tb, DomainPolicy::kClamp).value()),
                0, 1e-13);
  }
  EXPECT_FALSE(Split(c, 0.0).ok());
  EXPECT_FALSE(Split(c, NAN).ok());
}

TEST(BSplineOps, ClampAndDecomposePeriodic) {
  std::vector<Vec3> pts{{1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}, {0.5, -0.5, 1}};
  auto c = BSplineCurve::CreatePeriodic(3, pts, {1, 2, 1, 3, 1}).value();
  auto k = Clamped(c);
  EXPECT_EQ(k.Domain().t0, c.Domain().t0);
  EXPECT_EQ(k.Domain().t1, c.Domain().t1);
  EXPECT_EQ(k.Knots().front(), k.Knots()[3]);
  EXPECT_LT(MaxDeviation(c, k), 1e-13);
  auto pieces = DecomposeToBezier(c);
  EXPECT_EQ(pieces.size(), 5u);
  auto e = ElevateDegree(c, 1).value();
  EXPECT_LT(MaxDeviation(c, e), 1e-13);
}

TEST(BSplineOps, CircleSurvivesEveryOperation) {
  auto c = Circle(Vec3(0), Vec3(0, 0, 1), 1.0).value();
  auto e = ElevateDegree(c, 2).value();
  auto r = InsertKnot(e, 0.3, 2).value();
  for (int k = 0; k <= 100; ++k) EXPECT_NEAR(glm::length(r.Point(k / 100.0).value()), 1.0, 1e-14);
}

}  // namespace
}  // namespace coons::curves
