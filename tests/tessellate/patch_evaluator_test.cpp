// The tessellator's pointwise evaluator against BSplineSurface::Derivatives, on a rational
// Bezier patch (the power-basis path) and a multi-span NURBS surface (the B-spline path).

#include "patch_evaluator.h"

#include <gtest/gtest.h>

#include <cmath>

namespace coons::tessellate::detail {
namespace {

using kernel::Vec3;

void ExpectNear(const Vec3& a, const Vec3& b, double tol) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

void Compare(const surfaces::BSplineSurface& s) {
  PatchEvaluator e(s);
  const auto du = s.DomainU(), dv = s.DomainV();
  for (int i = 0; i <= 6; ++i)
    for (int j = 0; j <= 6; ++j) {
      const double u = du.t0 + du.Length() * i / 6.0, v = dv.t0 + dv.Length() * j / 6.0;
      auto ref = s.Derivatives(u, v, 2);
      ASSERT_TRUE(ref.ok());
      const std::vector<Vec3>& r = *ref;  // [k * 3 + l]
      const SurfaceD2 d = e.D2(u, v);
      ExpectNear(d.p, r[0], 1e-12);
      ExpectNear(e.Point(u, v), r[0], 1e-12);
      ExpectNear(d.du, r[3], 1e-10);
      ExpectNear(d.dv, r[1], 1e-10);
      ExpectNear(d.duu, r[6], 1e-8);
      ExpectNear(d.duv, r[4], 1e-8);
      ExpectNear(d.dvv, r[2], 1e-8);
    }
}

TEST(PatchEvaluator, RationalBezierPatchMatchesDerivatives) {
  std::vector<Vec3> pts;
  std::vector<double> w;
  for (int i = 0; i <= 3; ++i)
    for (int j = 0; j <= 2; ++j) {
      pts.push_back(Vec3(i, j, std::sin(i + 2.0 * j)));
      w.push_back(1.0 + 0.3 * ((i + j) % 3));
    }
  auto s = surfaces::BSplineSurface::Create(3, 2, {0, 0, 0, 0, 2, 2, 2, 2}, {1, 1, 1, 3, 3, 3}, 4,
                                            3, pts, w);
  ASSERT_TRUE(s.ok()) << s.error().ToString();
  Compare(*s);
}

TEST(PatchEvaluator, MultiSpanNurbsMatchesDerivatives) {
  std::vector<Vec3> pts;
  std::vector<double> w;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 5; ++j) {
      pts.push_back(Vec3(i, j, std::cos(i * j * 0.7)));
      w.push_back(0.5 + 0.25 * ((i * 7 + j) % 5));
    }
  auto s = surfaces::BSplineSurface::Create(3, 2, {0, 0, 0, 0, 0.3, 0.6, 1, 1, 1, 1},
                                            {0, 0, 0, 0.5, 0.5, 1, 1, 1}, 6, 5, pts, w);
  ASSERT_TRUE(s.ok()) << s.error().ToString();
  Compare(*s);
}

}  // namespace
}  // namespace coons::tessellate::detail
