// Tessellation of spline patch networks: Coons' TessellateNetwork against OpenCASCADE's
// BRepMesh_IncrementalMesh on the same patches as B-spline faces sewn into a shell, at the same
// linear and angular deflection, in one process on one thread. For each case and tolerance
// both are timed (one warm-up, then the median of --runs runs; OCCT's shape is cleaned of its
// triangulation before each run, sewing is not timed), their triangles counted, and both meshes
// measured with the same dense measure (tessellate::MeasureDeviation, 28 samples per triangle,
// against the exact patches through the triangles' (u, v)). OCCT's per-face nodes are merged
// where they coincide exactly so that its samples see their neighbours across faces as ours do.
//
// Cases: the teapot family from ../shared/data/teapot and teapot28 with every patch split 6 x 6
// (1,008 patches).
//
// Usage: bench_tessellate [--runs N] [--only SUBSTRING]

#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_Sewing.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <BRepTools.hxx>
#include <Geom_BSplineSurface.hxx>
#include <TColStd_Array1OfInteger.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColStd_Array2OfReal.hxx>
#include <TColgp_Array2OfPnt.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Face.hxx>
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "coons/io/bpt_format.h"
#include "coons/kernel/mesh_checks.h"
#include "coons/surfaces/patch_network.h"
#include "coons/tessellate/mesh_deviation.h"
#include "coons/tessellate/surface_tessellation.h"

namespace {

using coons::kernel::Vec2;
using coons::kernel::Vec3;
namespace surf = coons::surfaces;
namespace tess = coons::tessellate;

int runs = 5;
std::string only;

// This thread's CPU time in ms: the machine is shared, and wall time would count the other
// jobs' turns on the cores.
double CpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

double MedianMs(const std::function<void()>& body) {
  body();
  std::vector<double> t;
  for (int r = 0; r < runs; ++r) {
    const double t0 = CpuMs();
    body();
    t.push_back(CpuMs() - t0);
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

// A cubic Bezier (4 points) split into n equal segments by cutting the remainder again and
// again: each inner split point is the last point of one segment and the first of the next, so
// neighbouring pieces share it bit for bit, and a boundary row shared by two patches splits
// into the same points on both.
std::vector<std::array<Vec3, 4>> Segments(std::array<Vec3, 4> q, int n) {
  std::vector<std::array<Vec3, 4>> out;
  for (int k = 0; k < n - 1; ++k) {
    const double t = 1.0 / (n - k);
    const Vec3 a1 = q[0] + t * (q[1] - q[0]), b1 = q[1] + t * (q[2] - q[1]),
               c1 = q[2] + t * (q[3] - q[2]);
    const Vec3 a2 = a1 + t * (b1 - a1), b2 = b1 + t * (c1 - b1);
    const Vec3 a3 = a2 + t * (b2 - a2);
    out.push_back({q[0], a1, a2, a3});
    q = {a3, b2, c1, q[3]};
  }
  out.push_back(q);
  return out;
}

// Every bicubic patch split into n x n.
std::vector<surf::BezierSurface> Subdivide(const std::vector<surf::BezierSurface>& in, int n) {
  std::vector<surf::BezierSurface> out;
  for (const auto& p : in) {
    const auto& cp = p.ControlPoints();
    // Columns (along u) first, then rows (along v).
    std::array<std::vector<std::array<Vec3, 4>>, 4> cols;
    for (int j = 0; j < 4; ++j)
      cols[j] = Segments({cp[0 * 4 + j], cp[1 * 4 + j], cp[2 * 4 + j], cp[3 * 4 + j]}, n);
    for (int a = 0; a < n; ++a) {
      std::array<std::vector<std::array<Vec3, 4>>, 4> rows;
      for (int i = 0; i < 4; ++i)
        rows[i] = Segments({cols[0][a][i], cols[1][a][i], cols[2][a][i], cols[3][a][i]}, n);
      for (int b = 0; b < n; ++b) {
        std::vector<Vec3> pts(16);
        for (int i = 0; i < 4; ++i)
          for (int j = 0; j < 4; ++j) pts[i * 4 + j] = rows[i][b][j];
        out.push_back(*surf::BezierSurface::Create(3, 3, pts));
      }
    }
  }
  return out;
}

Handle(Geom_BSplineSurface) ToOcct(const surf::BSplineSurface& s) {
  TColgp_Array2OfPnt poles(1, s.NumU(), 1, s.NumV());
  TColStd_Array2OfReal weights(1, s.NumU(), 1, s.NumV());
  for (int i = 0; i < s.NumU(); ++i)
    for (int j = 0; j < s.NumV(); ++j) {
      const Vec3 p = s.ControlPoints()[i * s.NumV() + j];
      poles.SetValue(i + 1, j + 1, gp_Pnt(p.x, p.y, p.z));
      weights.SetValue(i + 1, j + 1, s.IsRational() ? s.Weights()[i * s.NumV() + j] : 1.0);
    }
  auto knots = [](const std::vector<double>& k, std::vector<double>& values,
                  std::vector<int>& mults) {
    for (double x : k) {
      if (!values.empty() && values.back() == x) {
        ++mults.back();
      } else {
        values.push_back(x);
        mults.push_back(1);
      }
    }
  };
  std::vector<double> ku, kv;
  std::vector<int> mu, mv;
  knots(s.KnotsU(), ku, mu);
  knots(s.KnotsV(), kv, mv);
  TColStd_Array1OfReal aku(1, int(ku.size())), akv(1, int(kv.size()));
  TColStd_Array1OfInteger amu(1, int(mu.size())), amv(1, int(mv.size()));
  for (std::size_t i = 0; i < ku.size(); ++i)
    aku.SetValue(int(i) + 1, ku[i]), amu.SetValue(int(i) + 1, mu[i]);
  for (std::size_t i = 0; i < kv.size(); ++i)
    akv.SetValue(int(i) + 1, kv[i]), amv.SetValue(int(i) + 1, mv[i]);
  if (s.IsRational())
    return new Geom_BSplineSurface(poles, weights, aku, akv, amu, amv, s.DegreeU(), s.DegreeV());
  return new Geom_BSplineSurface(poles, aku, akv, amu, amv, s.DegreeU(), s.DegreeV());
}

struct Occt {
  TopoDS_Shape shape;
  std::map<const void*, std::uint32_t> patchOf;  // sewn face's TShape -> patch
};

Occt BuildShell(const surf::PatchNetwork& net) {
  Occt o;
  BRepBuilderAPI_Sewing sewing(1e-7);
  std::vector<TopoDS_Face> faces;
  for (std::size_t i = 0; i < net.Patches().size(); ++i) {
    faces.push_back(BRepBuilderAPI_MakeFace(ToOcct(net.Patches()[i]), 1e-7).Face());
    sewing.Add(faces.back());
  }
  sewing.Perform();
  o.shape = sewing.SewedShape();
  for (std::size_t i = 0; i < faces.size(); ++i)
    o.patchOf[sewing.Modified(faces[i]).TShape().get()] = static_cast<std::uint32_t>(i);
  return o;
}

// The triangulation of one face, read back from BRepTools' text output (Debian's OCCT 7.6
// lacks NCollection_AliasedArray.hxx, which Poly_Triangulation.hxx includes, so the
// triangulation cannot be read through its class). Nodes, (u, v) and 1-based triangles.
struct FaceMesh {
  std::vector<Vec3> nodes;
  std::vector<Vec2> uv;
  std::vector<std::array<int, 3>> triangles;
};

bool ReadFaceMesh(const TopoDS_Face& face, FaceMesh& out) {
  std::ostringstream text;
  BRepTools::Write(face, text, Standard_True, Standard_False, TopTools_FormatVersion_VERSION_2);
  const std::string all = text.str();
  // The face record "Fa / tolerance surface location / 2 triangulation-index" names its own
  // triangulation; the others listed belong to its neighbours (their edges' polygons).
  const std::size_t fa = all.find("\nFa\n");
  if (fa == std::string::npos) return false;
  std::istringstream rec(all.substr(fa + 4));
  std::string line;
  std::getline(rec, line);
  int tag = 0, which = 0;
  if (!(rec >> tag >> which) || tag != 2 || which < 1) return false;
  const std::size_t at = all.find("\nTriangulations ");
  if (at == std::string::npos) return false;
  std::istringstream in(all.substr(at + 16));
  int count = 0;
  if (!(in >> count) || which > count) return false;
  for (int k = 1; k <= which; ++k) {
    int nodes = 0, triangles = 0, hasUV = 0;
    double deflection = 0.0;
    if (!(in >> nodes >> triangles >> hasUV >> deflection) || hasUV != 1) return false;
    out.nodes.assign(nodes, Vec3(0.0));
    out.uv.assign(nodes, Vec2(0.0));
    out.triangles.assign(triangles, {0, 0, 0});
    for (auto& p : out.nodes) in >> p.x >> p.y >> p.z;
    for (auto& q : out.uv) in >> q.x >> q.y;
    for (auto& t : out.triangles) in >> t[0] >> t[1] >> t[2];
  }
  return bool(in);
}

// OCCT's triangulation as one mesh with (patch, u, v) per corner; nodes merged where exactly
// equal.
tess::SurfaceMesh Extract(const Occt& o, bool* mapped) {
  tess::SurfaceMesh m;
  std::map<std::array<double, 3>, std::uint32_t> index;
  *mapped = true;
  for (TopExp_Explorer ex(o.shape, TopAbs_FACE); ex.More(); ex.Next()) {
    const TopoDS_Face face = TopoDS::Face(ex.Current());
    FaceMesh fm;
    if (!ReadFaceMesh(face, fm)) {
      *mapped = false;
      continue;
    }
    const auto it = o.patchOf.find(face.TShape().get());
    if (it == o.patchOf.end()) *mapped = false;
    const std::uint32_t patch = it == o.patchOf.end() ? 0 : it->second;
    std::vector<std::uint32_t> ids(fm.nodes.size());
    for (std::size_t i = 0; i < fm.nodes.size(); ++i) {
      const Vec3 p = fm.nodes[i];
      const std::array<double, 3> k{p.x, p.y, p.z};
      auto [pos, added] = index.try_emplace(k, static_cast<std::uint32_t>(m.mesh.positions.size()));
      if (added) m.mesh.positions.push_back(p);
      ids[i] = pos->second;
    }
    const bool reversed = face.Orientation() == TopAbs_REVERSED;
    for (auto t : fm.triangles) {
      if (reversed) std::swap(t[1], t[2]);
      m.mesh.triangles.push_back({ids[t[0] - 1], ids[t[1] - 1], ids[t[2] - 1]});
      m.patchIds.push_back(patch);
      m.cornerUV.push_back({fm.uv[t[0] - 1], fm.uv[t[1] - 1], fm.uv[t[2] - 1]});
    }
  }
  return m;
}

struct Case {
  std::string name;
  surf::PatchNetwork net;
};

void Row(const Case& c, double rel, double angular) {
  const std::string label = c.name + " " + std::to_string(rel);
  if (!only.empty() && label.find(only) == std::string::npos) return;
  tess::SurfaceTessellationOptions opt;
  opt.tolerance.chordal = rel;
  opt.tolerance.angular = angular;
  const double eps = tess::AbsoluteChordal(c.net, opt.tolerance);
  tess::SurfaceMesh ours;
  const double oursMs = MedianMs([&] { ours = *tess::TessellateNetwork(c.net, opt); });
  const double oursDev =
      tess::MeasureDeviation(c.net.Patches(), ours.mesh, ours.patchIds, ours.cornerUV)
          ->maxDeviation;
  coons::kernel::MeshCheckOptions co;
  co.selfIntersections = false;
  const auto oursReport = coons::kernel::CheckMesh(ours.mesh, co);

  Occt o = BuildShell(c.net);
  const double occtMs = MedianMs([&] {
    BRepTools::Clean(o.shape);
    BRepMesh_IncrementalMesh mesher(o.shape, eps, Standard_False, angular, Standard_False);
  });
  bool mapped = false;
  const tess::SurfaceMesh theirs = Extract(o, &mapped);
  const double occtDev = mapped ? tess::MeasureDeviation(c.net.Patches(), theirs.mesh,
                                                         theirs.patchIds, theirs.cornerUV)
                                      ->maxDeviation
                                : -1.0;
  const auto occtReport = coons::kernel::CheckMesh(theirs.mesh, co);
  std::printf("| %s | %g (%.3g) | %zu | %zu | %.3g | %.3g | %.2f | %.2f | %.1fx | %zu / %zu |\n",
              c.name.c_str(), rel, eps, ours.mesh.TriangleCount(), theirs.mesh.TriangleCount(),
              oursDev, occtDev, oursMs, occtMs, occtMs / oursMs, oursReport.boundaryEdgeCount,
              occtReport.boundaryEdgeCount);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--runs") && i + 1 < argc) {
      runs = std::max(1, std::atoi(argv[++i]));
    } else if (!std::strcmp(argv[i], "--only") && i + 1 < argc) {
      only = argv[++i];
    } else {
      std::fprintf(stderr, "usage: bench_tessellate [--runs N] [--only SUBSTRING]\n");
      return 2;
    }
  }
  std::vector<Case> cases;
  for (const char* name : {"teapot28", "teapot32", "teacup", "teaspoon"}) {
    auto patches =
        coons::io::ReadBpt(std::string(COONS_SHARED_DIR) + "/data/teapot/" + name + ".bpt");
    if (!patches.ok()) {
      std::fprintf(stderr, "%s\n", patches.error().ToString().c_str());
      return 1;
    }
    auto net = surf::PatchNetwork::FromBezier(*patches);
    if (!net.ok()) {
      std::fprintf(stderr, "%s: %s\n", name, net.error().ToString().c_str());
      return 1;
    }
    cases.push_back({name, std::move(net).value()});
    if (std::string(name) == "teapot28") {
      auto fine = surf::PatchNetwork::FromBezier(Subdivide(*patches, 6));
      if (!fine.ok()) {
        std::fprintf(stderr, "teapot28x36: %s\n", fine.error().ToString().c_str());
        return 1;
      }
      cases.push_back({"teapot28 split 6x6 (1008 patches)", std::move(fine).value()});
    }
  }
  const double angular = 0.5;
  std::printf("angular deflection %g rad, %d runs, median ms\n\n", angular, runs);
  std::printf(
      "| case | tolerance (abs) | Coons triangles | OCCT triangles | Coons deviation | OCCT "
      "deviation | Coons ms | OCCT ms | speed-up | open edges Coons / OCCT |\n");
  std::printf("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (const Case& c : cases) {
    const bool main = c.name == "teapot28";
    for (double rel : main ? std::vector<double>{1e-2, 1e-3, 1e-4} : std::vector<double>{1e-3})
      Row(c, rel, angular);
  }
  return 0;
}
