#include "coons/kernel/mesh_curvature.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace coons::kernel {

namespace {

// cot of the angle between u and v; 0 for a degenerate corner, which then adds nothing.
double Cot(const Vec3& u, const Vec3& v) {
  const double s = glm::length(glm::cross(u, v));
  return s > 0.0 ? glm::dot(u, v) / s : 0.0;
}

// Marks the vertices of edges used by exactly one triangle (directed edge without a twin).
std::vector<bool> BoundaryVertices(const Mesh& mesh) {
  std::unordered_map<std::uint64_t, int> count;
  count.reserve(mesh.triangles.size() * 3);
  auto key = [](std::uint32_t a, std::uint32_t b) {
    return (std::uint64_t{std::min(a, b)} << 32) | std::max(a, b);
  };
  for (const Triangle& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) ++count[key(t[k], t[(k + 1) % 3])];
  std::vector<bool> boundary(mesh.positions.size(), false);
  for (const Triangle& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      if (count[key(t[k], t[(k + 1) % 3])] == 1) boundary[t[k]] = boundary[t[(k + 1) % 3]] = true;
    }
  }
  return boundary;
}

}  // namespace

std::vector<double> MeanCurvature(const Mesh& mesh) {
  const std::size_t nv = mesh.positions.size();
  std::vector<Vec3> laplace(nv, Vec3(0.0)), normal(nv, Vec3(0.0));
  std::vector<double> area(nv, 0.0);
  for (const Triangle& t : mesh.triangles) {
    const Vec3 p[3] = {mesh.positions[t[0]], mesh.positions[t[1]], mesh.positions[t[2]]};
    const Vec3 n = glm::cross(p[1] - p[0], p[2] - p[0]);  // twice the area, outward
    const double a = 0.5 * glm::length(n);
    if (a == 0.0) continue;
    for (int k = 0; k < 3; ++k) {
      const int i = k, j = (k + 1) % 3, o = (k + 2) % 3;
      // Edge (i, j) is weighted by the cotangent of the angle opposite to it, at o.
      const double w = Cot(p[i] - p[o], p[j] - p[o]);
      laplace[t[i]] += w * (p[j] - p[i]);
      laplace[t[j]] += w * (p[i] - p[j]);
      area[t[k]] += a / 3.0;
      normal[t[k]] += n;
    }
  }
  const std::vector<bool> boundary = BoundaryVertices(mesh);
  std::vector<double> h(nv, 0.0);
  for (std::size_t v = 0; v < nv; ++v) {
    const double len = glm::length(normal[v]);
    if (boundary[v] || area[v] == 0.0 || len == 0.0) continue;
    // K = laplace / (2A); H = -K.n / 2.
    h[v] = -glm::dot(laplace[v], normal[v] / len) / (4.0 * area[v]);
  }
  return h;
}

}  // namespace coons::kernel
