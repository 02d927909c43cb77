// Convex hull of 1M points, in a ball and on a sphere: Coons' ConvexHull3 against qhull
// (libqhull_r, triangulated output "Qt") and CGAL's convex_hull_3 (Epick, Surface_mesh), the
// same points in the same session. Prints one row per input with the best of --reps runs and
// the ratios peer time / Coons time (> 1: Coons is faster). Times are process CPU seconds.
//
//   build/bench/hull/bench_hull [--points N] [--reps R] [--peers no]

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "coons/kernel/convex_hull.h"

namespace {

using coons::kernel::Vec3;

// Process CPU time (user + system): the three are single-threaded, and on a shared machine
// wall time measures the neighbours.
double CpuSeconds() {
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double Seconds(const std::function<std::size_t()>& run, int reps, std::size_t& faces) {
  double best = 1e300;
  for (int r = 0; r < reps; ++r) {
    const double t0 = CpuSeconds();
    faces = run();
    best = std::min(best, CpuSeconds() - t0);
  }
  return best;
}

std::size_t CoonsHull(const std::vector<Vec3>& p) {
  auto m = coons::kernel::ConvexHull3(p);
  return m.ok() ? m->TriangleCount() : 0;
}

std::size_t QhullHull(const std::vector<Vec3>& p) {
  std::vector<coordT> coords(3 * p.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    coords[3 * i] = p[i].x, coords[3 * i + 1] = p[i].y, coords[3 * i + 2] = p[i].z;
  qhT qhStorage;
  qhT* qh = &qhStorage;
  qh_zero(qh, stderr);
  char options[] = "qhull Qt";
  std::size_t faces = 0;
  if (qh_new_qhull(qh, 3, static_cast<int>(p.size()), coords.data(), False, options, nullptr,
                   stderr) == 0) {
    facetT* facet;
    FORALLfacets { ++faces; }
  }
  qh_freeqhull(qh, !qh_ALL);
  int curlong, totlong;
  qh_memfreeshort(qh, &curlong, &totlong);
  return faces;
}

std::size_t CgalHull(const std::vector<Vec3>& p) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  std::vector<K::Point_3> pts;
  pts.reserve(p.size());
  for (const Vec3& v : p) pts.emplace_back(v.x, v.y, v.z);
  CGAL::Surface_mesh<K::Point_3> mesh;
  CGAL::convex_hull_3(pts.begin(), pts.end(), mesh);
  return mesh.number_of_faces();
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t n = 1000000;
  int reps = 3;
  bool peers = true;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--points")) n = std::strtoull(argv[i + 1], nullptr, 10);
    if (!std::strcmp(argv[i], "--reps")) reps = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--peers")) peers = std::strcmp(argv[i + 1], "no") != 0;
  }
  std::mt19937_64 rng(2026);
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec3> sphere(n), ball(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 d = glm::normalize(Vec3(g(rng), g(rng), g(rng)));
    sphere[i] = d;
    ball[i] = d * std::cbrt(u(rng));
  }
  std::printf(
      "| input | hull triangles | Coons (CPU s) | qhull Qt (CPU s) | CGAL (CPU s) | qhull / Coons "
      "| CGAL / Coons |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|\n");
  for (const auto& [name, pts] :
       {std::pair<const char*, const std::vector<Vec3>*>{"ball", &ball}, {"sphere", &sphere}}) {
    std::size_t fc = 0, fq = 0, fg = 0;
    const double tc = Seconds([&] { return CoonsHull(*pts); }, reps, fc);
    const double tq = peers ? Seconds([&] { return QhullHull(*pts); }, reps, fq) : 0.0;
    const double tg = peers ? Seconds([&] { return CgalHull(*pts); }, reps, fg) : 0.0;
    std::printf(
        "| %zu points %s | %zu (qhull %zu, CGAL %zu) | %.3f | %.3f | %.3f | %.2f | %.2f |\n", n,
        name, fc, fq, fg, tc, tq, tg, tq / tc, tg / tc);
    std::fflush(stdout);
  }
  return 0;
}
