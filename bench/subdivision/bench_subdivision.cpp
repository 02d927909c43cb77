// Subdivision benchmark: uniform Catmull-Clark and Loop refinement with Coons
// (SubdivisionSurface, OpenSubdiv Far in double precision) against CGAL's
// Subdivision_method_3 on Surface_mesh and OpenMesh's uniform subdividers (CatmullClarkT,
// LoopT), same input arrays, same session; then Coons' limit
// tessellation at chordal tolerances with its triangle count, time and measured deviation.
//
//   bench_subdivision [RUNS]   (default 5; each figure is the best of RUNS)
//
// Inputs: ../shared/data/meshes/spot_control_mesh.obj (Catmull-Clark) and
// spot_triangulated.obj (Loop), and the cube [-1, 1]^3.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/subdivision_method_3.h>

#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Tools/Subdivider/Uniform/CatmullClarkT.hh>
#include <OpenMesh/Tools/Subdivider/Uniform/LoopT.hh>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "coons/kernel/mesh_measures.h"
#include "coons/kernel/octree.h"
#include "coons/surfaces/subdivision_surface.h"

namespace {

using coons::kernel::Vec2;
using coons::kernel::Vec3;
using coons::surfaces::SubdivisionCage;
using coons::surfaces::SubdivisionScheme;
using coons::surfaces::SubdivisionSurface;

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using CgalMesh = CGAL::Surface_mesh<Kernel::Point_3>;

struct OmTraits : OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
};
using OmPoly = OpenMesh::PolyMesh_ArrayKernelT<OmTraits>;
using OmTri = OpenMesh::TriMesh_ArrayKernelT<OmTraits>;

bool ReadObj(const std::string& path, SubdivisionCage* cage) {
  std::ifstream in(path);
  if (!in) return false;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::string tag;
    s >> tag;
    if (tag == "v") {
      Vec3 p;
      s >> p.x >> p.y >> p.z;
      cage->positions.push_back(p);
    } else if (tag == "f") {
      std::vector<std::uint32_t> face;
      std::string corner;
      while (s >> corner) face.push_back(static_cast<std::uint32_t>(std::stol(corner) - 1));
      cage->AddFace(face);
    }
  }
  return true;
}

SubdivisionCage Cube() {
  SubdivisionCage c;
  for (int i = 0; i < 8; ++i) {
    c.positions.push_back(Vec3(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1));
  }
  c.AddFace({0, 2, 3, 1});
  c.AddFace({4, 5, 7, 6});
  c.AddFace({0, 1, 5, 4});
  c.AddFace({2, 6, 7, 3});
  c.AddFace({0, 4, 6, 2});
  c.AddFace({1, 3, 7, 5});
  return c;
}

double BestSeconds(int runs, const std::function<void()>& f) {
  double best = INFINITY;
  for (int r = 0; r < runs; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    best = std::min(best,
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  return best;
}

CgalMesh ToCgal(const SubdivisionCage& cage) {
  CgalMesh m;
  std::vector<CgalMesh::Vertex_index> v;
  for (const Vec3& p : cage.positions) v.push_back(m.add_vertex(Kernel::Point_3(p.x, p.y, p.z)));
  std::size_t offset = 0;
  std::vector<CgalMesh::Vertex_index> face;
  for (std::uint32_t n : cage.faceSizes) {
    face.clear();
    for (std::uint32_t i = 0; i < n; ++i) face.push_back(v[cage.faceVertices[offset + i]]);
    m.add_face(face);
    offset += n;
  }
  return m;
}

template <typename OmMesh>
OmMesh ToOpenMesh(const SubdivisionCage& cage) {
  OmMesh m;
  std::vector<typename OmMesh::VertexHandle> v;
  for (const Vec3& p : cage.positions)
    v.push_back(m.add_vertex(typename OmMesh::Point(p.x, p.y, p.z)));
  std::size_t offset = 0;
  std::vector<typename OmMesh::VertexHandle> face;
  for (std::uint32_t n : cage.faceSizes) {
    face.clear();
    for (std::uint32_t i = 0; i < n; ++i) face.push_back(v[cage.faceVertices[offset + i]]);
    m.add_face(face);
    offset += n;
  }
  return m;
}

template <typename OmMesh, typename Subdivider>
std::size_t OpenMeshRefine(const SubdivisionCage& cage, int levels, std::vector<Vec3>* points) {
  OmMesh m = ToOpenMesh<OmMesh>(cage);
  Subdivider subdivider;
  subdivider.attach(m);
  subdivider(static_cast<std::size_t>(levels));
  subdivider.detach();
  points->clear();
  for (auto v : m.vertices()) {
    const auto& p = m.point(v);
    points->push_back(Vec3(p[0], p[1], p[2]));
  }
  return m.n_faces();
}

// Order-free summary of a point set: the mean and the mean squared norm.
struct Moments {
  Vec3 mean{0.0};
  double meanSquare = 0.0;
};
Moments Summarize(const std::vector<Vec3>& points) {
  Moments m;
  for (const Vec3& p : points) {
    m.mean += p;
    m.meanSquare += glm::dot(p, p);
  }
  m.mean /= static_cast<double>(points.size());
  m.meanSquare /= static_cast<double>(points.size());
  return m;
}

void RefinementRow(const char* name, const SubdivisionCage& cage, SubdivisionScheme scheme,
                   int levels, int runs) {
  std::size_t ours = 0, theirs = 0;
  std::vector<Vec3> ourPoints, theirPoints;
  // Create validates the cage and builds OpenSubdiv's topology, once per cage; Refine is what
  // each further level count costs.
  const double tCreate = BestSeconds(runs, [&] {
    auto s = SubdivisionSurface::Create(cage, {.scheme = scheme});
    ours = s->Cage().FaceCount();
  });
  auto surface = SubdivisionSurface::Create(cage, {.scheme = scheme});
  const double tRefine = BestSeconds(runs, [&] {
    auto r = surface->Refine(levels);
    ours = r->FaceCount();
    ourPoints = std::move(r->positions);
  });
  const double tCgal = BestSeconds(runs, [&] {
    CgalMesh m = ToCgal(cage);
    const auto np = CGAL::parameters::number_of_iterations(static_cast<unsigned>(levels));
    if (scheme == SubdivisionScheme::kLoop) {
      CGAL::Subdivision_method_3::Loop_subdivision(m, np);
    } else {
      CGAL::Subdivision_method_3::CatmullClark_subdivision(m, np);
    }
    theirs = m.number_of_faces();
    theirPoints.clear();
    for (auto v : m.vertices()) {
      const auto& p = m.point(v);
      theirPoints.push_back(Vec3(p.x(), p.y(), p.z()));
    }
  });
  std::size_t om = 0;
  std::vector<Vec3> omPoints;
  const double tOpenMesh = BestSeconds(runs, [&] {
    namespace U = OpenMesh::Subdivider::Uniform;
    om = scheme == SubdivisionScheme::kLoop
             ? OpenMeshRefine<OmTri, U::LoopT<OmTri>>(cage, levels, &omPoints)
             : OpenMeshRefine<OmPoly, U::CatmullClarkT<OmPoly>>(cage, levels, &omPoints);
  });
  const Moments a = Summarize(ourPoints), b = Summarize(theirPoints), c = Summarize(omPoints);
  auto diff = [](const Moments& x, const Moments& y) {
    return std::max(glm::distance(x.mean, y.mean), std::abs(x.meanSquare - y.meanSquare));
  };
  const double tCoons = tCreate + tRefine;
  std::printf(
      "| %s | %s | %d | %zu / %zu / %zu | %.3f | %.3f | %.3f | %.3f | %.2f | %.2f | %.2f | %.2f | "
      "%.1e / %.1e |\n",
      name, coons::surfaces::ToString(scheme), levels, ours, theirs, om, 1e3 * tCreate,
      1e3 * tRefine, 1e3 * tCgal, 1e3 * tOpenMesh, tCgal / tCoons, tCgal / tRefine,
      tOpenMesh / tCoons, tOpenMesh / tRefine, diff(a, b), diff(a, c));
}

// Surface to mesh over the triangles of quad faces (whose (u, v) is affine over each
// triangle): the largest distance from the limit at 28 points of each triangle's parameter
// triangle to the triangle.
double Deviation(const SubdivisionSurface& s, const coons::surfaces::LimitTessellation& t) {
  double worst = 0.0;
  for (std::size_t k = 0; k < t.mesh.TriangleCount(); ++k) {
    if (s.Cage().faceSizes[t.triangleFaces[k]] != 4) continue;
    const auto& tri = t.mesh.triangles[k];
    const auto& uv = t.triangleUVs[k];
    for (int i = 0; i <= 6; ++i) {
      for (int j = 0; i + j <= 6; ++j) {
        const double a = i / 6.0, b = j / 6.0, c = 1.0 - a - b;
        const Vec2 q = glm::clamp(a * uv[0] + b * uv[1] + c * uv[2], Vec2(0.0), Vec2(1.0));
        auto p = s.EvaluateLimit(t.triangleFaces[k], q.x, q.y);
        const Vec3 near = coons::kernel::ClosestPointOnTriangle(
            p->position, t.mesh.positions[tri[0]], t.mesh.positions[tri[1]],
            t.mesh.positions[tri[2]]);
        worst = std::max(worst, glm::distance(p->position, near));
      }
    }
  }
  return worst;
}

void TessellationRow(const char* name, const SubdivisionCage& cage, double tolerance, int runs) {
  auto s = SubdivisionSurface::Create(cage);
  std::size_t triangles = 0;
  const double seconds = BestSeconds(runs, [&] {
    auto t = s->TessellateLimit({.tolerance = tolerance, .maxRate = 256});
    triangles = t->mesh.TriangleCount();
  });
  auto t = s->TessellateLimit({.tolerance = tolerance, .maxRate = 256});
  auto [lo, hi] = std::minmax_element(t->edgeRates.begin(), t->edgeRates.end(),
                                      [](auto& x, auto& y) { return x.rate < y.rate; });
  const double deviation = Deviation(*s, *t);
  std::printf("| %s | %g | %zu | %d-%d | %.3f | %.3g | %.2f |\n", name, tolerance, triangles,
              lo->rate, hi->rate, 1e3 * seconds, deviation, deviation / tolerance);
}

}  // namespace

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  const std::string dir = std::string(COONS_SHARED_DIR) + "/data/meshes/";
  SubdivisionCage spot, spotTri;
  if (!ReadObj(dir + "spot_control_mesh.obj", &spot) ||
      !ReadObj(dir + "spot_triangulated.obj", &spotTri)) {
    std::fprintf(stderr, "bench_subdivision: Spot meshes not found in %s\n", dir.c_str());
    return 1;
  }
  const SubdivisionCage cube = Cube();
  std::printf("Uniform refinement, best of %d (ratios > 1: Coons faster)\n\n", runs);
  std::printf(
      "| cage | scheme | levels | faces Coons / CGAL / OpenMesh | Coons Create ms | Coons Refine "
      "ms | CGAL ms | OpenMesh ms | CGAL / (Create + Refine) | CGAL / Refine | OpenMesh / "
      "(Create + Refine) | OpenMesh / Refine | moments diff CGAL / OpenMesh |\n"
      "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (int levels : {2, 4})
    RefinementRow("spot_control_mesh", spot, SubdivisionScheme::kCatmullClark, levels, runs);
  RefinementRow("cube", cube, SubdivisionScheme::kCatmullClark, 7, runs);
  for (int levels : {1, 3})
    RefinementRow("spot_triangulated", spotTri, SubdivisionScheme::kLoop, levels, runs);

  std::printf("\nLimit tessellation to a chordal tolerance, best of %d\n\n", runs);
  std::printf(
      "| cage | tolerance | triangles | edge rates | ms | measured deviation | deviation / "
      "tolerance |\n|---|---:|---:|---|---:|---:|---:|\n");
  for (double tol : {1e-2, 1e-3, 1e-4}) TessellationRow("cube", cube, tol, runs);
  for (double tol : {1e-3, 1e-4}) TessellationRow("spot_control_mesh", spot, tol, runs);
  return 0;
}
