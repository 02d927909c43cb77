#include "coons/kernel/mesh_measures.h"

#include <algorithm>

#include "coons/kernel/compensated_sum.h"
#include "coons/kernel/disjoint_sets.h"

namespace coons::kernel {

double SignedVolume(const Mesh& mesh) {
  if (mesh.triangles.empty()) return 0.0;
  const Vec3 o = Bounds(mesh).Center();
  CompensatedSum s;
  for (const Triangle& t : mesh.triangles) {
    Vec3 a = mesh.positions[t[0]] - o, b = mesh.positions[t[1]] - o, c = mesh.positions[t[2]] - o;
    s.Add(glm::dot(a, glm::cross(b, c)));
  }
  return s.Value() / 6.0;
}

double SurfaceArea(const Mesh& mesh) {
  CompensatedSum s;
  for (const Triangle& t : mesh.triangles) {
    const Vec3& a = mesh.positions[t[0]];
    s.Add(0.5 * glm::length(glm::cross(mesh.positions[t[1]] - a, mesh.positions[t[2]] - a)));
  }
  return s.Value();
}

AABB Bounds(const Mesh& mesh) {
  AABB box;
  for (const Triangle& t : mesh.triangles)
    for (std::uint32_t v : t) box.Extend(mesh.positions[v]);
  return box;
}

std::vector<std::uint32_t> ComponentLabels(const Mesh& mesh, std::size_t* count) {
  DisjointSets sets(mesh.positions.size());
  for (const Triangle& t : mesh.triangles)
    for (int k = 1; k < 3; ++k) sets.Join(t[0], t[k]);
  std::vector<std::uint32_t> label(mesh.positions.size(), UINT32_MAX);
  std::vector<std::uint32_t> result(mesh.triangles.size());
  std::uint32_t next = 0;
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    std::uint32_t root = sets.Find(mesh.triangles[i][0]);
    if (label[root] == UINT32_MAX) label[root] = next++;
    result[i] = label[root];
  }
  if (count) *count = next;
  return result;
}

std::size_t ConnectedComponents(const Mesh& mesh) {
  std::size_t n = 0;
  ComponentLabels(mesh, &n);
  return n;
}

std::vector<Mesh> SplitComponents(const Mesh& mesh) {
  std::size_t n = 0;
  std::vector<std::uint32_t> labels = ComponentLabels(mesh, &n);
  std::vector<Mesh> parts(n);
  std::vector<std::uint32_t> remap(mesh.positions.size(), UINT32_MAX);
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    Mesh& part = parts[labels[i]];
    Triangle out;
    for (int k = 0; k < 3; ++k) {
      std::uint32_t v = mesh.triangles[i][k];
      if (remap[v] == UINT32_MAX) {
        remap[v] = static_cast<std::uint32_t>(part.positions.size());
        part.positions.push_back(mesh.positions[v]);
      }
      out[k] = remap[v];
    }
    part.triangles.push_back(out);
    if (!mesh.sourceIds.empty()) part.sourceIds.push_back(mesh.sourceIds[i]);
  }
  return parts;
}

long EulerCharacteristic(const Mesh& mesh) {
  std::vector<char> used(mesh.positions.size(), 0);
  std::vector<std::uint64_t> edges;
  edges.reserve(mesh.triangles.size() * 3);
  for (const Triangle& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      used[t[k]] = 1;
      std::uint64_t a = t[k], b = t[(k + 1) % 3];
      if (a == b) continue;
      edges.push_back(std::min(a, b) << 32 | std::max(a, b));
    }
  }
  std::sort(edges.begin(), edges.end());
  long e = std::unique(edges.begin(), edges.end()) - edges.begin();
  long v = std::count(used.begin(), used.end(), 1);
  return v - e + static_cast<long>(mesh.triangles.size());
}

long Genus(const Mesh& mesh) {
  long c = static_cast<long>(ConnectedComponents(mesh));
  return (2 * c - EulerCharacteristic(mesh)) / 2;
}

MeshMeasures Measure(const Mesh& mesh) {
  MeshMeasures m;
  m.vertices = mesh.positions.size();
  m.triangles = mesh.triangles.size();
  m.volume = SignedVolume(mesh);
  m.area = SurfaceArea(mesh);
  m.bounds = Bounds(mesh);
  m.components = ConnectedComponents(mesh);
  m.euler = EulerCharacteristic(mesh);
  m.genus = (2 * static_cast<long>(m.components) - m.euler) / 2;
  return m;
}

}  // namespace coons::kernel
