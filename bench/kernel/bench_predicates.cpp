// Orient3d on generic and on exactly coplanar points, and the self-intersection test of a
// 262140-triangle sphere, against CGAL in the same session. Prints one line per case with
// both times (best of five) and their ratio; exits 1 if an answer differs from CGAL's.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <random>
#include <vector>

#include "coons/kernel/mesh_checks.h"
#include "coons/kernel/predicates.h"
#include "coons/tessellate/primitives.h"

namespace {

using namespace coons;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;

double BestSeconds(const std::function<void()>& run) {
  double best = 1e300;
  for (int k = 0; k < 5; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    run();
    best = std::min(best,
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  return best;
}

void Report(const char* name, double ours, double cgal) {
  std::printf("%-44s coons %9.3f ms   CGAL %9.3f ms   CGAL/coons %.2f\n", name, ours * 1e3,
              cgal * 1e3, cgal / ours);
}

// Sets of four points: generic (uniform in a cube) or exactly coplanar (a + i u + j v on a
// lattice of large integers, so that differences and products do not fit in a double).
std::vector<kernel::Vec3> Points(bool coplanar, int sets) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<std::int64_t> big(-(std::int64_t{1} << 40), std::int64_t{1} << 40);
  std::uniform_int_distribution<std::int64_t> small(-(1 << 12), 1 << 12);
  std::vector<kernel::Vec3> p;
  for (int s = 0; s < sets; ++s) {
    if (!coplanar) {
      for (int k = 0; k < 4; ++k) p.emplace_back(u(rng), u(rng), u(rng));
      continue;
    }
    const kernel::Vec3 a(big(rng), big(rng), big(rng));
    const kernel::Vec3 e(small(rng), small(rng), small(rng)), f(small(rng), small(rng), small(rng));
    p.push_back(a);
    p.push_back(a + 3.0 * e);
    p.push_back(a + 5.0 * f);
    p.push_back(a + 7.0 * e - 2.0 * f);
  }
  return p;
}

bool Orientations(const char* name, bool coplanar, int sets) {
  const std::vector<kernel::Vec3> p = Points(coplanar, sets);
  std::vector<K::Point_3> q;
  for (const auto& v : p) q.emplace_back(v.x, v.y, v.z);
  std::vector<int> ours(sets), theirs(sets);
  const double tOurs = BestSeconds([&] {
    for (int s = 0; s < sets; ++s)
      ours[s] =
          static_cast<int>(kernel::Orient3d(p[4 * s], p[4 * s + 1], p[4 * s + 2], p[4 * s + 3]));
  });
  const double tCgal = BestSeconds([&] {
    for (int s = 0; s < sets; ++s)
      theirs[s] =
          static_cast<int>(CGAL::orientation(q[4 * s], q[4 * s + 1], q[4 * s + 2], q[4 * s + 3]));
  });
  Report(name, tOurs, tCgal);
  return ours == theirs;
}

bool SelfIntersections() {
  auto sphere = tessellate::SphereMesh({.radius = 10, .fragments = {.fn = 512}});
  if (!sphere.ok()) return false;
  const kernel::Mesh& m = *sphere;
  CGAL::Surface_mesh<K::Point_3> sm;
  std::vector<CGAL::Surface_mesh<K::Point_3>::Vertex_index> v;
  for (const auto& p : m.positions) v.push_back(sm.add_vertex(K::Point_3(p.x, p.y, p.z)));
  for (const auto& t : m.triangles) sm.add_face(v[t[0]], v[t[1]], v[t[2]]);
  std::size_t ours = 1;
  bool theirs = true;
  const double tOurs = BestSeconds([&] { kernel::FindSelfIntersections(m, 16, &ours); });
  const double tCgal =
      BestSeconds([&] { theirs = CGAL::Polygon_mesh_processing::does_self_intersect(sm); });
  char name[96];
  std::snprintf(name, sizeof name, "self-intersections, sphere of %zu triangles",
                m.triangles.size());
  Report(name, tOurs, tCgal);
  return (ours != 0) == theirs;
}

}  // namespace

int main() {
  bool agree = Orientations("Orient3d, 1M generic point sets", false, 1000000);
  agree = Orientations("Orient3d, 200k exactly coplanar sets", true, 200000) && agree;
  agree = SelfIntersections() && agree;
  if (!agree) std::printf("answers differ from CGAL's\n");
  return agree ? 0 : 1;
}
