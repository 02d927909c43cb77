#include "coons/surfaces/bspline_surface_ops.h"

#include <gtest/gtest.h>

#include "coons/curves/hermite.h"
#include "coons/surfaces/bezier_surface.h"
#include "coons/surfaces/bicubic_matrix_form.h"
#include "surface_test_util.h"

namespace coons::surfaces {
namespace {

using kernel::Vec3;
using testing::Lcg;
using testing::RandomSurface;

// Max distance between a and b at random points of a's domain (b must cover it).
double MaxDeviation(const BSplineSurface& a, const BSplineSurface& b, Lcg& g, int n = 300) {
  double worst = 0;
  for (int k = 0; k < n; ++k) {
    const double u = a.DomainU().t0 + a.DomainU().Length() * g.Next();
    const double v = a.DomainV().t0 + a.DomainV().Length() * g.Next();
    worst = std::max(
        worst, glm::length(testing::ReferencePoint(a, u, v) - testing::ReferencePoint(b, u, v)));
  }
  return worst;
}

TEST(SurfaceOps, KnotInsertionLeavesTheSurfaceUnchanged) {
  Lcg g;
  for (bool rational : {false, true}) {
    const BSplineSurface s = RandomSurface(g, 3, 2, 7, 5, rational);
    auto u = InsertKnot(s, Direction::kU, 0.37, 2).value();
    EXPECT_EQ(u.NumU(), s.NumU() + 2);
    EXPECT_EQ(u.NumV(), s.NumV());
    EXPECT_EQ(curves::KnotMultiplicity(u.KnotsU(), 0.37), 2);
    EXPECT_LT(MaxDeviation(s, u, g), 1e-12);
    auto v = InsertKnot(s, Direction::kV, 0.61).value();
    EXPECT_EQ(v.NumV(), s.NumV() + 1);
    EXPECT_LT(MaxDeviation(s, v, g), 1e-12);
    auto r = RefineKnots(s, Direction::kV, {0.1, 0.2, 0.2, 0.9}).value();
    EXPECT_EQ(r.NumV(), s.NumV() + 4);
    EXPECT_LT(MaxDeviation(s, r, g), 1e-12);
  }
}

TEST(SurfaceOps, DegreeElevationLeavesTheSurfaceUnchanged) {
  Lcg g;
  for (bool rational : {false, true}) {
    const BSplineSurface s = RandomSurface(g, 2, 3, 6, 5, rational);
    auto u = ElevateDegree(s, Direction::kU, 2).value();
    EXPECT_EQ(u.DegreeU(), 4);
    EXPECT_EQ(u.DegreeV(), 3);
    EXPECT_LT(MaxDeviation(s, u, g), 1e-12);
    auto v = ElevateDegree(s, Direction::kV, 1).value();
    EXPECT_EQ(v.DegreeV(), 4);
    EXPECT_LT(MaxDeviation(s, v, g), 1e-12);
  }
}

TEST(SurfaceOps, SplitPartsReproduceTheirHalves) {
  Lcg g;
  for (bool rational : {false, true}) {
    const BSplineSurface s = RandomSurface(g, 3, 3, 8, 6, rational);
    for (Direction d : {Direction::kU, Direction::kV}) {
      auto [a, b] = Split(s, d, 0.43).value();
      const Interval da = d == Direction::kU ? a.DomainU() : a.DomainV();
      const Interval db = d == Direction::kU ? b.DomainU() : b.DomainV();
      EXPECT_EQ(da.t0, 0.0);
      EXPECT_EQ(da.t1, 0.43);
      EXPECT_EQ(db.t0, 0.43);
      EXPECT_EQ(db.t1, 1.0);
      EXPECT_LT(MaxDeviation(a, s, g), 1e-12);
      EXPECT_LT(MaxDeviation(b, s, g), 1e-12);
    }
  }
}

TEST(SurfaceOps, TransposeSwapsParameters) {
  Lcg g;
  const BSplineSurface s = RandomSurface(g, 2, 3, 5, 6, true);
  const BSplineSurface t = Transposed(s);
  for (int k = 0; k < 50; ++k) {
    const double u = g.Next(), v = g.Next();
    EXPECT_LT(glm::length(t.Point(v, u).value() - s.Point(u, v).value()), 1e-15);
  }
}

TEST(SurfaceOps, ErrorsNameTheDirectionAndValue) {
  Lcg g;
  const BSplineSurface s = RandomSurface(g, 3, 3, 6, 6, false);
  auto e = InsertKnot(s, Direction::kV, 1.5);
  ASSERT_FALSE(e.ok());
  EXPECT_EQ(e.error().message().rfind("v: ", 0), 0u) << e.error().message();
  EXPECT_NE(e.error().message().find("1.5"), std::string::npos) << e.error().message();
  EXPECT_FALSE(InsertKnot(s, Direction::kU, 0.5, 4).ok());
  EXPECT_FALSE(Split(s, Direction::kU, 0.0).ok());
  EXPECT_FALSE(Split(s, Direction::kU, std::nan("")).ok());
  EXPECT_FALSE(ElevateDegree(s, Direction::kU, -1).ok());
}

TEST(BicubicMatrixForm, EqualsDeCasteljauAndTheBezierSurface) {
  Lcg g;
  std::array<Vec3, 16> cp;
  for (auto& p : cp) p = Vec3(2 * g.Next() - 1, 2 * g.Next() - 1, 2 * g.Next() - 1);
  const auto b = BezierSurface::Create(3, 3, std::vector<Vec3>(cp.begin(), cp.end())).value();
  for (int k = 0; k < 200; ++k) {
    const double u = g.Next(), v = g.Next();
    // Independent reference: de Casteljau written out here, v then u.
    Vec3 rows[4];
    for (int i = 0; i < 4; ++i) {
      Vec3 c[4] = {cp[i * 4], cp[i * 4 + 1], cp[i * 4 + 2], cp[i * 4 + 3]};
      for (int r = 1; r < 4; ++r)
        for (int j = 0; j < 4 - r; ++j) c[j] = (1 - v) * c[j] + v * c[j + 1];
      rows[i] = c[0];
    }
    for (int r = 1; r < 4; ++r)
      for (int i = 0; i < 4 - r; ++i) rows[i] = (1 - u) * rows[i] + u * rows[i + 1];
    const Vec3 m = EvaluateBicubicBezier(cp, u, v);
    EXPECT_LT(glm::length(m - rows[0]), 1e-14);
    EXPECT_LT(glm::length(b.PointByDeCasteljau(u, v).value() - rows[0]), 1e-14);
    EXPECT_LT(glm::length(b.Point(u, v).value() - rows[0]), 1e-14);
  }
  // The uniform B-spline matrix on a 4x4 net equals the B-spline surface's middle span.
  curves::Matrix4 mb = curves::kUniformBSplineMatrix;
  GeometryMatrix G;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) G[i][j] = cp[i * 4 + j];
  const std::vector<double> knots = {0, 1, 2, 3, 4, 5, 6, 7};
  const auto s =
      BSplineSurface::Create(3, 3, knots, knots, 4, 4, std::vector<Vec3>(cp.begin(), cp.end()))
          .value();
  for (int k = 0; k < 50; ++k) {
    const double u = g.Next(), v = g.Next();
    EXPECT_LT(glm::length(EvaluateBicubicMatrixForm(mb, G, u, v) - s.Point(3 + u, 3 + v).value()),
              1e-13);
  }
}

}  // namespace
}  // namespace coons::surfaces
