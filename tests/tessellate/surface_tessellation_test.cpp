// Adaptive tessellation of patch networks: the teapot family (watertight at every shared edge,
// open exactly at the data's free edges, within the tolerance by a dense measure) and closed
// analytic surfaces whose area and volume are known.

#include "coons/tessellate/surface_tessellation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <string>

#include "coons/io/bpt_format.h"
#include "coons/kernel/mesh_checks.h"
#include "coons/tessellate/mesh_deviation.h"

namespace coons::tessellate {
namespace {

using kernel::Vec2;
using kernel::Vec3;
using surfaces::EdgeRef;
using surfaces::PatchNetwork;
using surfaces::PatchSide;

std::optional<PatchNetwork> Teapot(const std::string& name) {
  const std::string path = std::string(COONS_SHARED_DIR) + "/data/teapot/" + name + ".bpt";
  if (!std::filesystem::exists(path)) return std::nullopt;
  auto patches = io::ReadBpt(path);
  EXPECT_TRUE(patches.ok()) << patches.error().ToString();
  auto net = PatchNetwork::FromBezier(*patches);
  EXPECT_TRUE(net.ok()) << net.error().ToString();
  return std::move(net).value();
}

// The patch side a mesh edge lies on, from its corner parameters (nullopt for an edge inside a
// patch).
std::optional<EdgeRef> SideOf(const surfaces::BSplineSurface& s, std::uint32_t patch, Vec2 a,
                              Vec2 b) {
  const auto du = s.DomainU(), dv = s.DomainV();
  if (a.x == du.t0 && b.x == du.t0) return EdgeRef{int(patch), PatchSide::kU0};
  if (a.x == du.t1 && b.x == du.t1) return EdgeRef{int(patch), PatchSide::kU1};
  if (a.y == dv.t0 && b.y == dv.t0) return EdgeRef{int(patch), PatchSide::kV0};
  if (a.y == dv.t1 && b.y == dv.t1) return EdgeRef{int(patch), PatchSide::kV1};
  return std::nullopt;
}

// The patch sides that carry the mesh's boundary edges.
std::set<std::pair<int, int>> OpenSides(const PatchNetwork& net, const SurfaceMesh& m) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> uses;
  for (const auto& t : m.mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      const auto a = t[k], b = t[(k + 1) % 3];
      ++uses[{std::min(a, b), std::max(a, b)}];
    }
  std::set<std::pair<int, int>> sides;
  for (std::size_t t = 0; t < m.mesh.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const auto a = m.mesh.triangles[t][k], b = m.mesh.triangles[t][(k + 1) % 3];
      if (uses[{std::min(a, b), std::max(a, b)}] != 1) continue;
      const auto side = SideOf(net.Patches()[m.patchIds[t]], m.patchIds[t], m.cornerUV[t][k],
                               m.cornerUV[t][(k + 1) % 3]);
      sides.insert(side ? std::pair{side->patch, int(side->side)} : std::pair{-1, -1});
    }
  return sides;
}

std::set<std::pair<int, int>> FreeSides(const PatchNetwork& net) {
  std::set<std::pair<int, int>> s;
  for (const EdgeRef& e : net.FreeEdges()) s.insert({e.patch, int(e.side)});
  return s;
}

double Deviation(const PatchNetwork& net, const SurfaceMesh& m) {
  auto d = MeasureDeviation(net.Patches(), m.mesh, m.patchIds, m.cornerUV);
  EXPECT_TRUE(d.ok());
  return d->maxDeviation;
}

TEST(SurfaceTessellation, Teapot28AtThreeTolerances) {
  auto net = Teapot("teapot28");
  if (!net) GTEST_SKIP() << "no ../shared data";
  for (double rel : {1e-2, 1e-3, 1e-4}) {
    SurfaceTessellationOptions o;
    o.tolerance.chordal = rel;
    auto m = TessellateNetwork(*net, o);
    ASSERT_TRUE(m.ok()) << m.error().ToString();
    const double dev = Deviation(*net, *m);
    kernel::MeshCheckOptions co;
    co.selfIntersections = false;
    const kernel::MeshReport r = kernel::CheckMesh(m->mesh, co);
    std::printf("teapot28 rel %g: eps %.4g, %zu triangles, deviation %.4g, rounds %d, %s\n", rel,
                m->chordal, m->mesh.TriangleCount(), dev, m->refinementRounds, r.Summary().c_str());
    EXPECT_LE(dev, m->chordal);
    EXPECT_EQ(r.nonManifoldEdgeCount, 0u);
    EXPECT_EQ(r.misorientedEdgeCount, 0u);
    EXPECT_EQ(r.degenerateCount, 0u);
    // Open exactly along the data's 24 free edges, closed along all 44 shared ones.
    EXPECT_EQ(OpenSides(*net, *m), FreeSides(*net));
    if (rel == 1e-3) {
      EXPECT_LE(m->mesh.TriangleCount(), 8360u);
    }
  }
}

TEST(SurfaceTessellation, Teapot32PolesAreFansAndTheMeshTurnsOutward) {
  auto net = Teapot("teapot32");
  if (!net) GTEST_SKIP() << "no ../shared data";
  ASSERT_EQ(net->CollapsedEdges().size(), 8u);
  SurfaceTessellationOptions o;
  auto m = TessellateNetwork(*net, o);
  ASSERT_TRUE(m.ok()) << m.error().ToString();
  kernel::MeshCheckOptions co;
  co.selfIntersections = false;
  const kernel::MeshReport r = kernel::CheckMesh(m->mesh, co);
  EXPECT_EQ(r.degenerateCount, 0u);  // fans at the two poles, no slivers
  EXPECT_EQ(r.nonManifoldEdgeCount, 0u);
  EXPECT_EQ(r.misorientedEdgeCount, 0u);
  EXPECT_EQ(OpenSides(*net, *m), FreeSides(*net));
  EXPECT_LE(Deviation(*net, *m), m->chordal);
  // Each pole is one vertex: the lid apex (0, 0, 3.15) and the bottom centre (0, 0, 0).
  int apex = 0, bottom = 0;
  for (const Vec3& p : m->mesh.positions) {
    apex += p == Vec3(0, 0, 3.15);
    bottom += p == Vec3(0, 0, 0);
  }
  EXPECT_EQ(apex, 1);
  EXPECT_EQ(bottom, 1);
  // Su x Sv points inward on teapot32: kOutward turns it, kParametric keeps it.
  EXPECT_GT(r.signedVolume, 0.0);
  o.orientation = MeshOrientation::kParametric;
  auto inward = TessellateNetwork(*net, o);
  ASSERT_TRUE(inward.ok());
  EXPECT_LT(kernel::CheckMesh(inward->mesh, co).signedVolume, 0.0);
}

// A NURBS sphere of radius r as one surface: the 9-point rational quadratic circle in u times a
// 5-point semicircle in v. Its u0 and u1 rows coincide (a seam shared with itself) and its v0
// and v1 columns collapse to the poles.
surfaces::BSplineSurface NurbsSphere(double r) {
  const double h = std::sqrt(0.5);
  const double cx[9] = {1, 1, 0, -1, -1, -1, 0, 1, 1}, cy[9] = {0, 1, 1, 1, 0, -1, -1, -1, 0};
  const double cw[9] = {1, h, 1, h, 1, h, 1, h, 1};
  const double sx[5] = {0, 1, 1, 1, 0}, sz[5] = {-1, -1, 0, 1, 1}, sw[5] = {1, h, 1, h, 1};
  std::vector<Vec3> pts;
  std::vector<double> w;
  for (int i = 0; i < 9; ++i)
    for (int j = 0; j < 5; ++j) {
      pts.push_back(r * Vec3(cx[i] * sx[j], cy[i] * sx[j], sz[j]));
      w.push_back(cw[i] * sw[j]);
    }
  auto s =
      surfaces::BSplineSurface::Create(2, 2, {0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1},
                                       {0, 0, 0, 0.5, 0.5, 1, 1, 1}, 9, 5, pts, w);
  EXPECT_TRUE(s.ok()) << s.error().ToString();
  return *s;
}

TEST(SurfaceTessellation, NurbsSphereIsAValidSolidWhoseVolumeConverges) {
  const double r = 2.0, exact = 4.0 / 3.0 * M_PI * r * r * r, area = 4.0 * M_PI * r * r;
  double previous = INFINITY;
  for (double eps : {1e-2, 3e-3, 1e-3}) {
    SurfaceTessellationOptions o;
    o.tolerance = {eps, false, 0.5};
    auto m = TessellatePatch(NurbsSphere(r), o);
    ASSERT_TRUE(m.ok()) << m.error().ToString();
    const kernel::MeshReport rep = kernel::CheckMesh(m->mesh);
    EXPECT_TRUE(rep.Valid()) << rep.Summary();
    EXPECT_EQ(rep.coincidentVertexCount, 0u);  // the seam and the poles share their vertices
    const surfaces::BSplineSurface sphere = NurbsSphere(r);
    auto dev = MeasureDeviation(std::span(&sphere, 1), m->mesh, m->patchIds, m->cornerUV);
    ASSERT_TRUE(dev.ok());
    EXPECT_LE(dev->maxDeviation, eps);
    // Every vertex lies on the sphere; the volume error is bounded by the tolerance times the
    // area (the mesh lies within eps of the surface).
    for (const Vec3& p : m->mesh.positions) EXPECT_NEAR(glm::length(p), r, 1e-12);
    const double err = std::abs(rep.signedVolume - exact);
    EXPECT_LE(err, eps * area) << "eps " << eps;
    EXPECT_LT(err, previous);
    previous = err;
  }
}

TEST(SurfaceTessellation, AFlatPatchNeedsFewTrianglesAndIsExact) {
  auto s = surfaces::BSplineSurface::CreateClampedUniform(
      1, 1, 2, 2, {Vec3(0, 0, 0), Vec3(0, 1, 0), Vec3(1, 0, 0), Vec3(1, 1, 0)});
  ASSERT_TRUE(s.ok());
  auto m = TessellatePatch(*s);
  ASSERT_TRUE(m.ok());
  EXPECT_LE(m->mesh.TriangleCount(), 4u);
  auto dev = MeasureDeviation(std::span(&*s, 1), m->mesh, m->patchIds, m->cornerUV);
  ASSERT_TRUE(dev.ok());
  EXPECT_LE(dev->maxDeviation, 1e-15);
  // The triangles tile the unit square: total area 1, all facing +z.
  double a = 0.0;
  for (std::size_t t = 0; t < m->mesh.TriangleCount(); ++t) {
    const auto& tri = m->mesh.triangles[t];
    const Vec3 n = glm::cross(m->mesh.positions[tri[1]] - m->mesh.positions[tri[0]],
                              m->mesh.positions[tri[2]] - m->mesh.positions[tri[0]]);
    a += 0.5 * n.z;
  }
  EXPECT_NEAR(a, 1.0, 1e-15);
}

TEST(SurfaceTessellation, ATwistedPatchIsRefinedToTheTolerance) {
  // z = u v: no curvature along either parameter line, so the line densities alone give the
  // coarsest grid; the triangle checks find the twist and refine until it is within eps.
  auto s = surfaces::BSplineSurface::CreateClampedUniform(
      1, 1, 2, 2, {Vec3(0, 0, 0), Vec3(0, 1, 0), Vec3(1, 0, 0), Vec3(1, 1, 1)});
  ASSERT_TRUE(s.ok());
  for (double eps : {1e-2, 1e-3}) {
    SurfaceTessellationOptions o;
    o.tolerance = {eps, false, kNoAngular};
    auto m = TessellatePatch(*s, o);
    ASSERT_TRUE(m.ok());
    EXPECT_GT(m->refinementRounds, 0);
    EXPECT_TRUE(m->converged);
    auto dev = MeasureDeviation(std::span(&*s, 1), m->mesh, m->patchIds, m->cornerUV);
    ASSERT_TRUE(dev.ok());
    EXPECT_LE(dev->maxDeviation, eps);
    // A uniform n x n grid of the hyperbolic paraboloid deviates by 1 / (4 n^2) at cell
    // centres, so no mesh within eps needs fewer than about 1 / (4 eps) cells.
    EXPECT_LE(m->mesh.TriangleCount(), 2.0 * 4.0 / (4.0 * eps) + 64);
  }
}

TEST(SurfaceTessellation, BadTolerancesAreRefused) {
  const surfaces::BSplineSurface sphere = NurbsSphere(1.0);
  SurfaceTessellationOptions o;
  o.tolerance.chordal = -1.0;
  auto bad = TessellatePatch(sphere, o);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().code(), ErrorCode::kInvalidArgument);
  EXPECT_NE(bad.error().message().find("chordal tolerance"), std::string::npos);
  o.tolerance.chordal = std::nan("");
  EXPECT_FALSE(TessellatePatch(sphere, o).ok());
  o.tolerance.chordal = 1e-3;
  o.tolerance.angular = 4.0;
  EXPECT_FALSE(TessellatePatch(sphere, o).ok());
  // A tolerance needing about 1e14 triangles is refused before anything is built.
  o.tolerance = {1e-14, true, 0.5};
  auto huge = TessellatePatch(sphere, o);
  ASSERT_FALSE(huge.ok());
  EXPECT_EQ(huge.error().code(), ErrorCode::kLimitExceeded);
}

TEST(SurfaceTessellation, DegeneratePatchesGiveFiniteMeshes) {
  // A patch that is a single point, one that is a line (zero area everywhere), and a
  // triangle-like patch with one side collapsed: no crash, no hang, finite positions, and no
  // zero-area triangle where the patch has area.
  std::vector<std::vector<Vec3>> nets = {
      std::vector<Vec3>(16, Vec3(1, 2, 3)),
      {},
      {},
  };
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      nets[1].push_back(Vec3(i + j, 0, 0));
      nets[2].push_back(i == 0 ? Vec3(0, 0, 1)
                               : Vec3(i * std::cos(j * 0.5), i * std::sin(j * 0.5), 0));
    }
  for (std::size_t k = 0; k < nets.size(); ++k) {
    auto s = surfaces::BSplineSurface::CreateClampedUniform(3, 3, 4, 4, nets[k]);
    ASSERT_TRUE(s.ok());
    SurfaceTessellationOptions o;
    o.tolerance = {1e-3, false, 0.5};
    auto m = TessellatePatch(*s, o);
    if (!m.ok()) {
      EXPECT_NE(m.error().code(), ErrorCode::kInternal) << m.error().ToString();
      continue;
    }
    for (const Vec3& p : m->mesh.positions) EXPECT_TRUE(std::isfinite(p.x + p.y + p.z));
    EXPECT_TRUE(m->mesh.IndicesValid());
    if (k == 2) {
      kernel::MeshCheckOptions co;
      co.selfIntersections = false;
      EXPECT_EQ(kernel::CheckMesh(m->mesh, co).degenerateCount, 0u);
      auto dev = MeasureDeviation(std::span(&*s, 1), m->mesh, m->patchIds, m->cornerUV);
      ASSERT_TRUE(dev.ok());
      EXPECT_LE(dev->maxDeviation, 1e-3);
    }
  }
}

TEST(MeshDeviation, MismatchedArraysAreRefused) {
  const surfaces::BSplineSurface sphere = NurbsSphere(1.0);
  auto m = TessellatePatch(sphere);
  ASSERT_TRUE(m.ok());
  std::vector<std::uint32_t> ids = m->patchIds;
  ids.pop_back();
  EXPECT_FALSE(MeasureDeviation(std::span(&sphere, 1), m->mesh, ids, m->cornerUV).ok());
  ids = m->patchIds;
  ids[0] = 7;
  EXPECT_FALSE(MeasureDeviation(std::span(&sphere, 1), m->mesh, ids, m->cornerUV).ok());
  EXPECT_FALSE(MeasureDeviation(std::span(&sphere, 1), m->mesh, m->patchIds, m->cornerUV, 0).ok());
}

}  // namespace
}  // namespace coons::tessellate
