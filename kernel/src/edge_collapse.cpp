#include "coons/kernel/edge_collapse.h"

#include <algorithm>
#include <map>

#include "coons/kernel/disjoint_sets.h"

namespace coons::kernel {

std::size_t CollapseShortEdges(Mesh& mesh, double tolerance) {
  DisjointSets sets(mesh.positions.size());
  for (const Triangle& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = t[k], b = t[(k + 1) % 3];
      if (glm::length(mesh.positions[a] - mesh.positions[b]) > tolerance) continue;
      const std::uint32_t ra = sets.Find(a), rb = sets.Find(b);
      sets.Join(std::min(ra, rb), std::max(ra, rb));  // the lowest index stays
    }
  const std::size_t before = mesh.triangles.size();
  std::vector<Triangle> kept;
  std::vector<std::uint32_t> keptSources;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    Triangle c = mesh.triangles[t];
    for (std::uint32_t& v : c) v = sets.Find(v);
    if (c[0] == c[1] || c[1] == c[2] || c[0] == c[2]) continue;
    kept.push_back(c);
    keptSources.push_back(mesh.SourceId(t));
  }
  // Opposite twins: the same vertex set, one the other's reverse. Sorted keys pair them.
  auto key = [](Triangle t) {
    std::sort(t.begin(), t.end());
    return t;
  };
  auto rotated = [](Triangle t) {  // canonical rotation (smallest index first) keeps winding
    const int m = t[0] < t[1] ? (t[0] < t[2] ? 0 : 2) : (t[1] < t[2] ? 1 : 2);
    return Triangle{t[m], t[(m + 1) % 3], t[(m + 2) % 3]};
  };
  std::map<Triangle, std::vector<std::size_t>> bySet;
  for (std::size_t t = 0; t < kept.size(); ++t) bySet[key(kept[t])].push_back(t);
  std::vector<char> drop(kept.size(), 0);
  for (auto& [set, list] : bySet) {
    if (list.size() < 2) continue;
    std::vector<std::size_t> forward, backward;
    const Triangle reference = rotated(kept[list[0]]);
    for (std::size_t t : list) (rotated(kept[t]) == reference ? forward : backward).push_back(t);
    const std::size_t pairs = std::min(forward.size(), backward.size());
    for (std::size_t i = 0; i < pairs; ++i) drop[forward[i]] = drop[backward[i]] = 1;
  }
  const bool hadSources = !mesh.sourceIds.empty();
  mesh.triangles.clear();
  std::vector<std::uint32_t> sources;
  for (std::size_t t = 0; t < kept.size(); ++t) {
    if (drop[t]) continue;
    mesh.triangles.push_back(kept[t]);
    sources.push_back(keptSources[t]);
  }
  mesh.sourceIds = hadSources ? std::move(sources) : std::vector<std::uint32_t>{};
  // Drop the vertices no triangle uses any more, keeping the others' order.
  std::vector<std::uint32_t> index(mesh.positions.size(), UINT32_MAX);
  for (const Triangle& t : mesh.triangles)
    for (std::uint32_t v : t) index[v] = 0;
  std::vector<Vec3> positions;
  for (std::uint32_t v = 0; v < index.size(); ++v) {
    if (index[v] == UINT32_MAX) continue;
    index[v] = static_cast<std::uint32_t>(positions.size());
    positions.push_back(mesh.positions[v]);
  }
  mesh.positions = std::move(positions);
  for (Triangle& t : mesh.triangles)
    for (std::uint32_t& v : t) v = index[v];
  return before - mesh.triangles.size();
}

}  // namespace coons::kernel
