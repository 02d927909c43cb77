// 2D Delaunay triangulation: tessellate::Delaunay against CGAL's Delaunay_triangulation_2
// (Exact_predicates_inexact_constructions_kernel, range insertion with CGAL's spatial sort), on
// random points in a square and on a square grid, one thread, same run, best of --repeat.
// Prints a markdown table (CPU seconds and peer / Coons).
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <time.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "coons/tessellate/delaunay.h"

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using DT = CGAL::Delaunay_triangulation_2<K>;

double CpuSeconds() {
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

template <typename F>
double Best(int repeat, F&& f) {
  double best = 1e300;
  for (int r = 0; r < repeat; ++r) {
    const double t0 = CpuSeconds();
    f();
    best = std::min(best, CpuSeconds() - t0);
  }
  return best;
}

void Run(const char* name, const std::vector<coons::kernel::Vec2>& pts, int repeat) {
  std::size_t ours = 0, theirs = 0;
  const double tCoons = Best(repeat, [&] {
    auto t = coons::tessellate::Delaunay(pts);
    if (!t.ok()) std::abort();
    ours = t->triangles.size();
  });
  std::vector<K::Point_2> cgalPts;
  cgalPts.reserve(pts.size());
  for (const auto& p : pts) cgalPts.emplace_back(p.x, p.y);
  const double tCgal = Best(repeat, [&] {
    DT dt;
    dt.insert(cgalPts.begin(), cgalPts.end());
    theirs = dt.number_of_faces();
  });
  std::printf("| %s | %zu | %zu | %.3f | %.3f | %.2fx |\n", name, pts.size(), ours, tCoons, tCgal,
              tCgal / tCoons);
  if (ours != theirs) std::printf("  triangle counts differ: Coons %zu, CGAL %zu\n", ours, theirs);
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t n = 1000000;
  int side = 1000, repeat = 3;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--points")) n = std::strtoull(argv[i + 1], nullptr, 10);
    if (!std::strcmp(argv[i], "--grid")) side = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--repeat")) repeat = std::atoi(argv[i + 1]);
  }
  std::printf("| input | points | triangles | Coons CPU s | CGAL CPU s | CGAL / Coons |\n");
  std::printf("|---|---:|---:|---:|---:|---:|\n");
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<coons::kernel::Vec2> random(n);
  for (auto& p : random) p = {u(rng), u(rng)};
  Run("random in a square", random, repeat);
  std::vector<coons::kernel::Vec2> grid;
  grid.reserve(std::size_t(side) * side);
  for (int i = 0; i < side; ++i)
    for (int j = 0; j < side; ++j) grid.push_back({double(i), double(j)});
  Run("square grid", grid, repeat);
  return 0;
}
