// Spline patch networks as CSG leaves: a closed network of bicubic patches (a cube whose faces
// bulge outward) is tessellated into a valid solid, and the solid minus a cube is checked
// against the exact volume from the divergence theorem on the patches.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "coons/csg/evaluate.h"
#include "coons/csg/node.h"
#include "coons/kernel/mesh_checks.h"
#include "coons/surfaces/bezier_surface.h"
#include "coons/surfaces/patch_network.h"

namespace coons::csg {
namespace {

using kernel::Vec3;

double Coord(int n) { return -1.0 + 2.0 * n / 3.0; }

// The cube [-1, 1]^3 with each face a bicubic Bezier patch whose four inner control points are
// pushed out by `bulge`; Su x Sv points outward. Edge control points come from the same integer
// grid on both faces beside an edge, so the faces share their edges exactly. The solid has the
// three mirror symmetries x -> -x, y -> -y, z -> -z.
std::vector<surfaces::BezierSurface> BulgedCube(double bulge) {
  std::vector<surfaces::BezierSurface> faces;
  for (int k = 0; k < 3; ++k)
    for (double sign : {1.0, -1.0}) {
      // (a, b, k) right-handed for +k; swapped for -k, so that Su x Sv = sign * e_k.
      int a = (k + 1) % 3, b = (k + 2) % 3;
      if (sign < 0) std::swap(a, b);
      std::vector<Vec3> pts;
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
          Vec3 p(0.0);
          p[a] = Coord(i);
          p[b] = Coord(j);
          const bool inner = i > 0 && i < 3 && j > 0 && j < 3;
          p[k] = sign * (inner ? 1.0 + bulge : 1.0);
          pts.push_back(p);
        }
      auto f = surfaces::BezierSurface::Create(3, 3, pts);
      EXPECT_TRUE(f.ok());
      faces.push_back(*f);
    }
  return faces;
}

// Volume and area of a closed patch set by Gauss-Legendre quadrature: V = 1/3 sum of the
// integrals of S . (Su x Sv). For bicubic patches the volume integrand has degree 8 in each
// parameter, so 5 points are exact; the area uses the same rule (accurate, not exact).
void ExactVolumeAndArea(const std::vector<surfaces::BezierSurface>& patches, double& volume,
                        double& area) {
  const double x[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                       0.9061798459386640};
  const double w[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                       0.4786286704993665, 0.2369268850561891};
  volume = area = 0.0;
  for (const auto& p : patches)
    for (int i = 0; i < 5; ++i)
      for (int j = 0; j < 5; ++j) {
        const double u = 0.5 * (x[i] + 1.0), v = 0.5 * (x[j] + 1.0), wt = 0.25 * w[i] * w[j];
        auto d = p.PointD1(u, v);
        ASSERT_TRUE(d.ok());
        const Vec3 n = glm::cross(d->du, d->dv);
        volume += wt * glm::dot(d->point, n) / 3.0;
        area += wt * glm::length(n);
      }
}

std::shared_ptr<const surfaces::PatchNetwork> Network(
    const std::vector<surfaces::BezierSurface>& faces) {
  auto net = surfaces::PatchNetwork::FromBezier(faces);
  EXPECT_TRUE(net.ok()) << net.error().ToString();
  return std::make_shared<const surfaces::PatchNetwork>(std::move(net).value());
}

TEST(PatchSolid, BulgedCubeIsAClosedNetworkAndAValidSolid) {
  const auto faces = BulgedCube(0.4);
  const auto net = Network(faces);
  EXPECT_EQ(net->SharedEdges().size(), 12u);
  EXPECT_TRUE(net->IsClosed());
  EXPECT_TRUE(net->IsConsistentlyOriented());
  double exact = 0.0, area = 0.0;
  ExactVolumeAndArea(faces, exact, area);
  double previous = INFINITY;
  for (double eps : {1e-2, 1e-3}) {
    auto model = Evaluate(PatchSolid(net, {eps, false, 0.5}, "bulged cube"));
    ASSERT_TRUE(model.ok()) << model.error().ToString();
    const kernel::MeshReport r = kernel::CheckMesh(model->mesh);
    EXPECT_TRUE(r.Valid()) << r.Summary();
    const double err = std::abs(r.signedVolume - exact);
    EXPECT_LE(err, eps * area) << "eps " << eps;
    EXPECT_LT(err, previous);
    previous = err;
  }
}

TEST(PatchSolid, BulgedCubeMinusAnOctantCube) {
  const auto faces = BulgedCube(0.4);
  double exact = 0.0, area = 0.0;
  ExactVolumeAndArea(faces, exact, area);
  // The cube [0, 5]^3 takes exactly the positive octant of the solid, an eighth of it by the
  // mirror symmetries.
  const double eps = 1e-3;
  const NodePtr solid = PatchSolid(Network(faces), {eps, false, 0.5}, "bulged cube");
  auto model = Evaluate(Difference({solid, Cube(Vec3(5.0))}));
  ASSERT_TRUE(model.ok()) << model.error().ToString();
  const kernel::MeshReport r = kernel::CheckMesh(model->mesh);
  EXPECT_TRUE(r.Valid()) << r.Summary();
  // The cut faces are flat and exact; the remaining 7/8 of the spline surface is within eps.
  EXPECT_NEAR(r.signedVolume, 7.0 / 8.0 * exact, 7.0 / 8.0 * eps * area);
  EXPECT_NE(DumpTree(solid).find("patch_network(bulged cube, patches=6"), std::string::npos);
}

TEST(PatchSolid, AnOpenNetworkIsRefusedAsABooleanOperand) {
  auto faces = BulgedCube(0.4);
  faces.pop_back();  // a hole where the -z face was
  auto model = Evaluate(
      Difference({PatchSolid(Network(faces), {1e-2, false, 0.5}, "open box"), Cube(Vec3(5.0))}));
  ASSERT_FALSE(model.ok());
  EXPECT_NE(model.error().message().find("not closed"), std::string::npos)
      << model.error().ToString();
}

}  // namespace
}  // namespace coons::csg
