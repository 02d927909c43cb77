#include "axis_snap.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <map>

#include "coons/kernel/disjoint_sets.h"

namespace coons::csg {

using kernel::DisjointSets;
using kernel::Mesh;
using kernel::Vec3;

namespace {

// The double with the fewest decimal places within `window` of `x` (x itself if none is
// nearer than `window`; 0 is the coarsest). Scene files give coordinates in decimal, so the
// noise that arithmetic in doubles adds to them (a box turned by a composition of rotations,
// 1.75 coming back as 1.7500000000000002, 0 as -2e-16) goes back to what was written. As the
// result depends on `x` and `window` alone, copies of one face that picked up different
// noise land on one value.
double ShortestDecimalNear(double x, double window) {
  if (!(window > 0.0) || !std::isfinite(x)) return x;
  char buf[512];
  const int maxPlaces = std::clamp(2 - static_cast<int>(std::floor(std::log10(window))), 0, 340);
  for (int places = 0; places <= maxPlaces; ++places) {
    auto [end, ec] = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::fixed, places);
    if (ec != std::errc()) break;
    double c = 0.0;
    if (std::from_chars(buf, end, c).ec != std::errc()) break;
    if (std::abs(c - x) <= window) return c + 0.0;  // + 0.0: -0 becomes 0
  }
  return x;
}

}  // namespace

std::size_t SnapNearAxisFaces(Mesh& mesh, double tolerance) {
  const std::size_t n = mesh.triangles.size();
  // Arithmetic noise is a few ulps of the largest coordinate the transform combined.
  double scale = 0.0;
  for (const Vec3& p : mesh.positions)
    scale = std::max({scale, std::abs(p.x), std::abs(p.y), std::abs(p.z)});
  const double noise = std::min(tolerance, 64.0 * std::numeric_limits<double>::epsilon() * scale);
  std::vector<Vec3> normal(n);
  for (std::size_t t = 0; t < n; ++t) normal[t] = mesh.FaceNormal(t);
  // The axis a triangle's normal is within 1e-9 of, or -1.
  auto axisOf = [&](std::size_t t) {
    for (int k = 0; k < 3; ++k)
      if (glm::length(glm::cross(normal[t], Vec3(k == 0, k == 1, k == 2))) <= 1e-9) return k;
    return -1;
  };
  std::vector<int> axis(n);
  for (std::size_t t = 0; t < n; ++t) axis[t] = axisOf(t);
  // Planar faces: edge-adjacent triangles on the same axis, facing the same way.
  DisjointSets sets(n);
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> firstOnEdge;
  for (std::uint32_t t = 0; t < n; ++t) {
    if (axis[t] < 0) continue;
    for (int k = 0; k < 3; ++k) {
      std::uint32_t a = mesh.triangles[t][k], b = mesh.triangles[t][(k + 1) % 3];
      if (a > b) std::swap(a, b);
      auto [it, inserted] = firstOnEdge.try_emplace({a, b}, t);
      if (inserted) continue;
      const std::uint32_t u = it->second;
      if (axis[u] == axis[t] && glm::dot(normal[u], normal[t]) > 0.0) sets.Join(t, u);
    }
  }
  std::map<std::uint32_t, std::vector<std::uint32_t>> faces;  // root -> vertices
  for (std::uint32_t t = 0; t < n; ++t)
    if (axis[t] >= 0)
      for (std::uint32_t v : mesh.triangles[t]) faces[sets.Find(t)].push_back(v);
  std::size_t changed = 0;
  for (auto& [root, verts] : faces) {
    const int k = axis[root];
    std::sort(verts.begin(), verts.end());
    verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
    std::vector<double> values;
    for (std::uint32_t v : verts) values.push_back(mesh.positions[v][k]);
    std::sort(values.begin(), values.end());
    if (values.back() - values.front() > tolerance) continue;
    double best = values.front();
    std::size_t bestCount = 0;
    for (std::size_t i = 0; i < values.size();) {
      std::size_t j = i;
      while (j < values.size() && values[j] == values[i]) ++j;
      if (j - i > bestCount) {
        bestCount = j - i;
        best = values[i];
      }
      i = j;
    }
    const double shortest = ShortestDecimalNear(best, noise);
    if (std::abs(shortest - values.front()) <= tolerance &&
        std::abs(shortest - values.back()) <= tolerance)
      best = shortest;
    for (std::uint32_t v : verts) {
      if (mesh.positions[v][k] == best) continue;
      mesh.positions[v][k] = best;
      ++changed;
    }
  }
  return changed;
}

}  // namespace coons::csg
