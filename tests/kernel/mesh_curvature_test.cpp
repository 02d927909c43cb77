// Discrete mean curvature against the analytic mean curvature of spheres, tori, cylinders and
// planes.

#include "coons/kernel/mesh_curvature.h"

#include <gtest/gtest.h>

#include <cmath>

#include "test_meshes.h"

namespace coons::kernel {
namespace {

// The torus of TorusGrid at tube angle v: H = (R + 2 r cos v) / (2 r (R + r cos v)).
double TorusH(double R, double r, const Vec3& p) {
  const double rho = std::hypot(p.x, p.y);
  const double cv = (rho - R) / r;
  return (R + 2 * r * cv) / (2 * r * (R + r * cv));
}

double MaxTorusError(int nu, int nv) {
  const double R = 3, r = 1;
  const Mesh m = test::TorusGrid(R, r, nu, nv);
  const std::vector<double> h = MeanCurvature(m);
  double err = 0;
  for (size_t v = 0; v < m.positions.size(); ++v)
    err = std::max(err, std::abs(h[v] - TorusH(R, r, m.positions[v])));
  return err;
}

TEST(MeanCurvature, TorusConvergesToTheAnalyticValueQuadratically) {
  // H ranges over [-0.25, 0.625] on this torus, convex outside, saddle-shaped inside.
  const double coarse = MaxTorusError(48, 24), fine = MaxTorusError(96, 48);
  EXPECT_LT(fine, 0.01);
  EXPECT_GT(coarse / fine, 3.0) << coarse << " " << fine;  // O(h^2): ~4x per halving
}

TEST(MeanCurvature, SphereIsOneOverRadiusAndFlipsWithOrientation) {
  Mesh m = test::PoleSphere(2.0, 96, 48);
  std::vector<double> h = MeanCurvature(m);
  for (size_t v = 1; v + 1 < m.positions.size(); ++v) {
    if (std::abs(m.positions[v].z) > 1.8) continue;  // the pole fans are irregular
    EXPECT_NEAR(h[v], 0.5, 0.005) << v;
  }
  m.Flip();
  h = MeanCurvature(m);
  EXPECT_NEAR(h[m.positions.size() / 2], -0.5, 0.005);
}

TEST(MeanCurvature, PlaneIsZeroAndBoundaryVerticesAreZero) {
  // A 4x4 grid of the plane z = x + y (tilted, so that rounding would show).
  Mesh m;
  for (int i = 0; i <= 4; ++i)
    for (int j = 0; j <= 4; ++j) m.positions.push_back({i * 0.7, j * 1.3, i * 0.7 + j * 1.3});
  auto id = [](int i, int j) { return static_cast<std::uint32_t>(i * 5 + j); };
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  const std::vector<double> h = MeanCurvature(m);
  for (size_t v = 0; v < h.size(); ++v) EXPECT_NEAR(h[v], 0.0, 1e-12) << v;
  // A boundary vertex of a curved patch is 0 too (its one-ring is incomplete).
  Mesh bent = m;
  for (Vec3& p : bent.positions) p.z = p.x * p.x;
  EXPECT_EQ(MeanCurvature(bent)[id(0, 2)], 0.0);
  EXPECT_NE(MeanCurvature(bent)[id(2, 2)], 0.0);
}

TEST(MeanCurvature, CylinderIsOneOverTwiceTheRadius) {
  // An open tube of radius 1.5 along z: interior rings only.
  const int n = 64, rows = 8;
  Mesh m;
  for (int k = 0; k <= rows; ++k)
    for (int j = 0; j < n; ++j) {
      const double a = 2 * kPi * j / n;
      m.positions.push_back({1.5 * std::cos(a), 1.5 * std::sin(a), 0.2 * k});
    }
  auto id = [&](int k, int j) { return static_cast<std::uint32_t>(k * n + (j % n)); };
  for (int k = 0; k < rows; ++k)
    for (int j = 0; j < n; ++j) {
      m.triangles.push_back({id(k, j), id(k, j + 1), id(k + 1, j + 1)});
      m.triangles.push_back({id(k, j), id(k + 1, j + 1), id(k + 1, j)});
    }
  const std::vector<double> h = MeanCurvature(m);
  for (int k = 1; k < rows; ++k)
    for (int j = 0; j < n; ++j) EXPECT_NEAR(h[id(k, j)], 1.0 / 3.0, 0.002) << k << " " << j;
  for (int j = 0; j < n; ++j) EXPECT_EQ(h[id(0, j)], 0.0);
}

}  // namespace
}  // namespace coons::kernel
