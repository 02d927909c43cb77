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
                m->chordal, m->mesh.TriangleCount(), dev, m->refinementRounds,
                r.Summary().c_str());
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

}  // namespace
}  // namespace coons::tessellate
