#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "coons/curves/conics.h"
#include "coons/surfaces/bezier_surface.h"
#include "coons/surfaces/bspline_surface.h"

namespace coons::surfaces {
namespace {

using kernel::Vec3;

struct Lcg {
  uint32_t s = 12345;
  double Next() {
    s = 1664525u * s + 1013904223u;
    return s / 4294967296.0;
  }
};

BSplineSurface RandomSurface(Lcg& g, int p, int q, int nu, int nv, bool rational) {
  std::vector<Vec3> pts;
  std::vector<double> w;
  for (int i = 0; i < nu * nv; ++i) {
    pts.push_back(Vec3(2 * g.Next() - 1, 2 * g.Next() - 1, 2 * g.Next() - 1));
    if (rational) w.push_back(0.2 + 4.8 * g.Next());
  }
  std::vector<double> ku = curves::ClampedUniformKnots(p, nu),
                      kv = curves::ClampedUniformKnots(q, nv);
  // A repeated interior knot in u when there is room.
  if (nu - p >= 3 && p >= 2) ku[p + 2] = ku[p + 1];
  return BSplineSurface::Create(p, q, ku, kv, nu, nv, pts, w).value();
}

TEST(BSplineSurface, BilinearPatchIsBilinearInterpolation) {
  const Vec3 P00(0, 0, 0), P01(0, 1, 0.5), P10(2, 0, 1), P11(2, 3, -1);
  auto s = BSplineSurface::CreateClampedUniform(1, 1, 2, 2, {P00, P01, P10, P11}).value();
  for (double u : {0.0, 0.25, 0.6, 1.0}) {
    for (double v : {0.0, 0.3, 1.0}) {
      const Vec3 ref =
          (1 - u) * (1 - v) * P00 + (1 - u) * v * P01 + u * (1 - v) * P10 + u * v * P11;
      EXPECT_NEAR(glm::length(s.Point(u, v).value() - ref), 0, 1e-15);
      auto d = s.PointD1(u, v).value();
      EXPECT_NEAR(glm::length(d.du - ((1 - v) * (P10 - P00) + v * (P11 - P01))), 0, 1e-14);
      EXPECT_NEAR(glm::length(d.dv - ((1 - u) * (P01 - P00) + u * (P11 - P10))), 0, 1e-14);
      // The twist S_uv of a bilinear patch is constant.
      auto all = s.Derivatives(u, v, 2).value();
      EXPECT_NEAR(glm::length(all[1 * 3 + 1] - (P11 - P10 - P01 + P00)), 0, 1e-14);
      EXPECT_EQ(glm::length(all[2 * 3 + 0]), 0.0);
    }
  }
}

TEST(BSplineSurface, PlanarPatchHasConstantNormal) {
  std::vector<Vec3> pts;
  Lcg g;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 4; ++j) {
      const double x = i + 0.3 * g.Next(), y = j + 0.3 * g.Next();
      pts.push_back(Vec3(x, y, 2 * x - y + 1));  // plane z = 2x - y + 1
    }
  auto s = BSplineSurface::CreateClampedUniform(3, 2, 5, 4, pts).value();
  const Vec3 n = glm::normalize(Vec3(-2, 1, 1));
  for (double u : {0.1, 0.5, 0.9})
    for (double v : {0.2, 0.7}) {
      const Vec3 p = s.Point(u, v).value();
      EXPECT_NEAR(p.z, 2 * p.x - p.y + 1, 1e-13);
      EXPECT_NEAR(std::abs(glm::dot(s.Normal(u, v).value(), n)), 1.0, 1e-14);
    }
}

TEST(BSplineSurface, RationalCylinderIsExact) {
  auto circle = curves::Circle(Vec3(0), Vec3(0, 0, 1), 2.0).value();
  std::vector<Vec3> pts;
  std::vector<double> w;
  for (int i = 0; i < circle.NumControlPoints(); ++i)
    for (int j = 0; j < 2; ++j) {
      pts.push_back(circle.ControlPoints()[i] + Vec3(0, 0, 3.0 * j));
      w.push_back(circle.Weights()[i]);
    }
  auto s = BSplineSurface::Create(2, 1, circle.Knots(), {0, 0, 1, 1}, circle.NumControlPoints(), 2,
                                  pts, w)
               .value();
  for (int a = 0; a <= 20; ++a)
    for (double v : {0.0, 0.5, 1.0}) {
      const double u = a / 20.0;
      const Vec3 p = s.Point(u, v).value();
      EXPECT_NEAR(std::hypot(p.x, p.y), 2.0, 1e-14);
      EXPECT_NEAR(p.z, 3.0 * v, 1e-14);
      const Vec3 nrm = s.Normal(u, v).value();
      EXPECT_NEAR(std::abs(glm::dot(nrm, glm::normalize(Vec3(p.x, p.y, 0)))), 1.0, 1e-12);
      auto d = s.PointD1(u, v).value();
      EXPECT_NEAR(glm::length(d.dv - Vec3(0, 0, 3)), 0, 1e-13);
    }
}

TEST(BSplineSurface, DerivativesMatchFiniteDifferences) {
  Lcg g;
  auto s = RandomSurface(g, 3, 2, 7, 6, true);
  for (double u : {0.2, 0.55}) {
    for (double v : {0.3, 0.8}) {
      auto d = s.Derivatives(u, v, 2).value();
      const double h = 1e-5;
      const Vec3 fu = (s.Point(u + h, v).value() - s.Point(u - h, v).value()) / (2 * h);
      const Vec3 fv = (s.Point(u, v + h).value() - s.Point(u, v - h).value()) / (2 * h);
      const Vec3 fuv =
          (s.Derivatives(u, v + h, 1).value()[2] - s.Derivatives(u, v - h, 1).value()[2]) / (2 * h);
      EXPECT_NEAR(glm::length(d[3] - fu) / glm::length(fu), 0, 1e-7);  // [1][0]
      EXPECT_NEAR(glm::length(d[1] - fv) / glm::length(fv), 0, 1e-7);  // [0][1]
      EXPECT_NEAR(glm::length(d[4] - fuv) / (1 + glm::length(fuv)), 0, 1e-5);
    }
  }
}

TEST(BSplineSurface, GridMatchesPointwise) {
  Lcg g;
  for (int deg : {2, 3, 4}) {
    for (bool rational : {false, true}) {
      auto s = RandomSurface(g, deg, deg == 4 ? 3 : deg, 8, 9, rational);
      std::vector<double> us, vs;
      for (int i = 0; i <= 30; ++i) us.push_back(i / 30.0);
      for (int i = 0; i <= 25; ++i) vs.push_back(i / 25.0);
      std::vector<Vec3> grid(us.size() * vs.size());
      std::vector<SurfacePoint> grid1(grid.size());
      ASSERT_TRUE(s.EvaluateGrid(us, vs, grid).ok());
      ASSERT_TRUE(s.EvaluateGridD1(us, vs, grid1).ok());
      for (size_t a = 0; a < us.size(); ++a)
        for (size_t b = 0; b < vs.size(); ++b) {
          auto d = s.PointD1(us[a], vs[b]).value();
          EXPECT_NEAR(glm::length(grid[a * vs.size() + b] - d.point), 0, 1e-13);
          EXPECT_NEAR(glm::length(grid1[a * vs.size() + b].point - d.point), 0, 1e-13);
          EXPECT_NEAR(glm::length(grid1[a * vs.size() + b].du - d.du), 0, 1e-11);
          EXPECT_NEAR(glm::length(grid1[a * vs.size() + b].dv - d.dv), 0, 1e-11);
        }
      auto iso = s.IsoCurveU(0.37).value();
      EXPECT_NEAR(glm::length(iso.Point(0.61).value() - s.Point(0.37, 0.61).value()), 0, 1e-14);
    }
  }
}

TEST(BSplineSurface, RejectsBadInput) {
  std::vector<Vec3> pts(15, Vec3(0));
  auto r = BSplineSurface::CreateClampedUniform(3, 3, 4, 4, pts);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message(), "control point count (15) != numU (4) * numV (4)");
  r = BSplineSurface::CreateClampedUniform(3, 3, 3, 5, std::vector<Vec3>(15, Vec3(0)));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message(), "u: degree (3) >= number of control points (3)");
  std::vector<Vec3> ok(16, Vec3(0));
  std::vector<double> w(16, 1.0);
  w[5] = -2;
  r = BSplineSurface::CreateClampedUniform(3, 3, 4, 4, ok, w);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message(), "weight[1][1] (-2) is not > 0");
  ok[3].x = NAN;
  EXPECT_FALSE(BSplineSurface::CreateClampedUniform(3, 3, 4, 4, ok).ok());
  ok[3].x = 0;
  auto s = BSplineSurface::CreateClampedUniform(3, 3, 4, 4, ok).value();
  auto p = s.Point(0.5, 1.5);
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.error().message(), "v 1.5 outside the domain [0, 1]");
  EXPECT_TRUE(s.Point(0.5, 1.5, DomainPolicy::kClamp).ok());
  EXPECT_FALSE(s.Point(NAN, 0.5).ok());
  EXPECT_FALSE(s.Derivatives(0.5, 0.5, 9).ok());
  EXPECT_FALSE(s.Normal(0.5, 0.5).ok());  // degenerate: all points equal
  std::vector<double> us{0, 2}, vs{0, 1};
  std::vector<Vec3> out(4), small(3);
  EXPECT_FALSE(s.EvaluateGrid(us, vs, small).ok());
  EXPECT_FALSE(s.EvaluateGrid(us, vs, out).ok());
  std::vector<SurfacePoint> o1(4);
  EXPECT_FALSE(s.EvaluateGridD1(us, vs, o1).ok());
  EXPECT_FALSE(s.IsoCurveU(-1).ok());
}

TEST(BezierSurface, MatchesBSplineFormAndGrid) {
  Lcg g;
  for (bool rational : {false, true}) {
    std::vector<Vec3> pts;
    std::vector<double> w;
    for (int i = 0; i < 4 * 5; ++i) {
      pts.push_back(Vec3(2 * g.Next() - 1, 2 * g.Next() - 1, 2 * g.Next() - 1));
      if (rational) w.push_back(0.2 + 4.8 * g.Next());
    }
    auto b = BezierSurface::Create(3, 4, pts, w).value();
    auto bs = b.ToBSpline();
    std::vector<double> us{0, 0.1, 0.5, 0.77, 1}, vs{0, 0.33, 0.9, 1};
    std::vector<Vec3> grid(us.size() * vs.size());
    ASSERT_TRUE(b.EvaluateGrid(us, vs, grid).ok());
    for (size_t a = 0; a < us.size(); ++a)
      for (size_t c = 0; c < vs.size(); ++c) {
        const Vec3 p = b.Point(us[a], vs[c]).value();
        EXPECT_NEAR(glm::length(p - bs.Point(us[a], vs[c]).value()), 0, 1e-14);
        EXPECT_NEAR(glm::length(p - grid[a * vs.size() + c]), 0, 1e-14);
      }
    EXPECT_NEAR(glm::length(b.PointD1(0.3, 0.4).value().du - bs.PointD1(0.3, 0.4).value().du), 0,
                1e-13);
  }
  EXPECT_FALSE(BezierSurface::Create(3, 3, std::vector<Vec3>(15, Vec3(0))).ok());
  EXPECT_FALSE(BezierSurface::Create(0, 3, std::vector<Vec3>(4, Vec3(0))).ok());
  auto b = BezierSurface::Create(1, 1, std::vector<Vec3>(4, Vec3(0))).value();
  EXPECT_FALSE(b.Point(1.1, 0).ok());
  EXPECT_FALSE(b.Derivatives(0.5, NAN, 1).ok());
  std::vector<double> us{0, 1};
  std::vector<Vec3> out(3);
  EXPECT_FALSE(b.EvaluateGrid(us, us, out).ok());
}

// Reads a .bpt file: a patch count, then per patch "nu nv" and (nu+1)(nv+1) points.
std::vector<BezierSurface> ReadBpt(const std::string& path) {
  std::ifstream in(path);
  int count = 0;
  in >> count;
  std::vector<BezierSurface> out;
  for (int k = 0; k < count; ++k) {
    int du = 0, dv = 0;
    in >> du >> dv;
    std::vector<Vec3> pts((du + 1) * (dv + 1));
    for (auto& p : pts) in >> p.x >> p.y >> p.z;
    out.push_back(BezierSurface::Create(du, dv, pts).value());
  }
  return out;
}

TEST(BezierSurface, TeapotPatchesStayInsideTheirControlBoxes) {
  const std::string dir = std::string(COONS_SHARED_DIR) + "/data/teapot";
  if (!std::filesystem::exists(dir + "/teapot32.bpt")) GTEST_SKIP() << "no " << dir;
  for (const char* name : {"teapot28.bpt", "teapot32.bpt", "teacup.bpt", "teaspoon.bpt"}) {
    const std::string path = dir + "/" + name;
    if (!std::filesystem::exists(path)) continue;
    auto patches = ReadBpt(path);
    ASSERT_FALSE(patches.empty()) << path;
    for (const auto& patch : patches) {
      auto box = patch.ControlBox();
      const double eps = 1e-12 * (1 + box.Diagonal());
      std::vector<double> t;
      for (int i = 0; i <= 16; ++i) t.push_back(i / 16.0);
      std::vector<Vec3> grid(t.size() * t.size());
      ASSERT_TRUE(patch.EvaluateGrid(t, t, grid).ok());
      for (const auto& p : grid) {
        EXPECT_TRUE(p.x >= box.min.x - eps && p.x <= box.max.x + eps && p.y >= box.min.y - eps &&
                    p.y <= box.max.y + eps && p.z >= box.min.z - eps && p.z <= box.max.z + eps);
      }
      // Corners interpolate the corner control points.
      const auto& P = patch.ControlPoints();
      EXPECT_NEAR(glm::length(grid.front() - P.front()), 0, 1e-12);
      EXPECT_NEAR(glm::length(grid.back() - P.back()), 0, 1e-12);
    }
  }
}

}  // namespace
}  // namespace coons::surfaces
