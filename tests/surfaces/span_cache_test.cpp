// Point / PointD1 go through the per-span power-basis table; these tests hold them to the
// basis-function path (Derivatives) and to de Casteljau.
#include <gtest/gtest.h>

#include <thread>

#include "coons/surfaces/bezier_surface.h"
#include "surface_test_util.h"

namespace coons::surfaces {
namespace {

using kernel::Vec3;
using testing::Lcg;
using testing::RandomSurface;

TEST(SpanCache, PointAndPointD1MatchTheBasisFunctionPath) {
  Lcg g;
  struct Case {
    int p, q, nu, nv;
    bool rational;
  };
  for (const Case c : {Case{3, 3, 20, 20, false}, Case{3, 3, 7, 6, true}, Case{2, 5, 6, 8, false},
                       Case{1, 1, 3, 4, true}, Case{7, 2, 9, 3, false}, Case{9, 3, 11, 5, false}}) {
    const BSplineSurface s = RandomSurface(g, c.p, c.q, c.nu, c.nv, c.rational);
    for (int k = 0; k < 200; ++k) {
      // Include the domain ends and interior knots exactly.
      const double u = k % 10 == 0 ? s.KnotsU()[c.p + 2] : (k % 17 == 0 ? 1.0 : g.Next());
      const double v = k % 13 == 0 ? 0.0 : g.Next();
      const auto d = s.Derivatives(u, v, 1).value();
      const Vec3 p = s.Point(u, v).value();
      EXPECT_LT(glm::length(p - d[0]), 1e-13) << c.p << " " << c.q << " at " << u << ", " << v;
      const SurfacePoint sp = s.PointD1(u, v).value();
      const double scale = 1 + glm::length(d[2]) + glm::length(d[1]);
      EXPECT_LT(glm::length(sp.point - d[0]), 1e-13);
      EXPECT_LT(glm::length(sp.du - d[2]), 1e-11 * scale);
      EXPECT_LT(glm::length(sp.dv - d[1]), 1e-11 * scale);
    }
  }
}

TEST(SpanCache, NonUniformKnotsAndClampPolicy) {
  std::vector<Vec3> pts;
  Lcg g;
  for (int i = 0; i < 6 * 5; ++i) pts.push_back(Vec3(g.Next(), g.Next(), g.Next()));
  const std::vector<double> ku = {-2, -2, -2, -2, -1.9, 0.5, 3, 3, 3, 3};
  const std::vector<double> kv = {0, 0, 0, 0.01, 0.02, 7, 7, 7};
  const auto s = BSplineSurface::Create(3, 2, ku, kv, 6, 5, pts).value();
  for (int k = 0; k < 300; ++k) {
    const double u = -2 + 5 * g.Next(), v = 7 * g.Next() * g.Next();
    EXPECT_LT(glm::length(s.Point(u, v).value() - testing::ReferencePoint(s, u, v)), 1e-13);
  }
  // Outside the domain: kError names the parameter, kClamp evaluates at the end.
  auto bad = s.Point(3.5, 1);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message().find("u 3.5 outside the domain [-2, 3]"), std::string::npos);
  EXPECT_LT(
      glm::length(s.Point(3.5, 9, DomainPolicy::kClamp).value() - testing::ReferencePoint(s, 3, 7)),
      1e-13);
  EXPECT_FALSE(s.Point(std::nan(""), 1).ok());
  EXPECT_FALSE(s.PointD1(0, std::nan("")).ok());
}

TEST(SpanCache, BezierPointMatchesDeCasteljau) {
  Lcg g;
  for (int p : {1, 2, 3, 5, 8})
    for (bool rational : {false, true}) {
      std::vector<Vec3> pts;
      std::vector<double> w;
      for (int i = 0; i < (p + 1) * 4; ++i) {
        pts.push_back(Vec3(g.Next(), g.Next(), g.Next()));
        if (rational) w.push_back(0.5 + g.Next());
      }
      const auto b = BezierSurface::Create(p, 3, pts, w).value();
      const auto bs = b.ToBSpline();
      for (int k = 0; k < 100; ++k) {
        const double u = g.Next(), v = g.Next();
        const Vec3 ref = b.PointByDeCasteljau(u, v).value();
        EXPECT_LT(glm::length(b.Point(u, v).value() - ref), 1e-13) << p;
        const auto d = bs.Derivatives(u, v, 1).value();
        const auto sp = b.PointD1(u, v).value();
        EXPECT_LT(glm::length(sp.du - d[2]), 1e-11 * (1 + glm::length(d[2])));
        EXPECT_LT(glm::length(sp.dv - d[1]), 1e-11 * (1 + glm::length(d[1])));
      }
    }
}

TEST(BezierSurface, GridD1MatchesTheBasisFunctionPath) {
  Lcg g;
  std::vector<Vec3> pts;
  for (int i = 0; i < 12; ++i) pts.push_back(Vec3(g.Next(), g.Next(), g.Next()));
  const auto b = BezierSurface::Create(2, 3, pts).value();
  const std::vector<double> us = {0, 0.2, 0.7, 1}, vs = {0.1, 0.5, 1};
  std::vector<SurfacePoint> out(12);
  ASSERT_TRUE(b.EvaluateGridD1(us, vs, out).ok());
  const auto bs = b.ToBSpline();
  for (size_t a = 0; a < us.size(); ++a)
    for (size_t c = 0; c < vs.size(); ++c) {
      const auto d = bs.Derivatives(us[a], vs[c], 1).value();
      EXPECT_LT(glm::length(out[a * 3 + c].du - d[2]), 1e-13);
      EXPECT_LT(glm::length(out[a * 3 + c].dv - d[1]), 1e-13);
    }
  EXPECT_FALSE(b.EvaluateGridD1(us, vs, std::span<SurfacePoint>(out).first(5)).ok());
}

TEST(SpanCache, ConcurrentFirstCallsAgree) {
  Lcg g;
  const BSplineSurface s = RandomSurface(g, 3, 3, 12, 12, true);
  std::vector<Vec3> a(4), ref(4);
  for (int t = 0; t < 4; ++t) ref[t] = testing::ReferencePoint(s, 0.1 * (t + 1), 0.3);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] { a[t] = s.Point(0.1 * (t + 1), 0.3).value(); });
  for (auto& th : threads) th.join();
  for (int t = 0; t < 4; ++t) EXPECT_LT(glm::length(a[t] - ref[t]), 1e-13);
  // Copies share the table and give the same values.
  const BSplineSurface copy = s;
  EXPECT_EQ(copy.Point(0.2, 0.3).value(), s.Point(0.2, 0.3).value());
}

}  // namespace
}  // namespace coons::surfaces
