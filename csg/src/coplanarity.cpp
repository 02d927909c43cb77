// Exact coplanarity tests on double coordinates.
#include "coplanarity.h"

#include <cstdint>
#include <unordered_map>

#include "coons/kernel/predicates.h"

namespace coons::csg {

using kernel::Mesh;
using kernel::Orient3d;
using kernel::Sign;
using kernel::Triangle;
using kernel::Vec3;

namespace {

bool Coplanar(const Mesh& m, std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
  return Orient3d(m.positions[a], m.positions[b], m.positions[c], m.positions[d]) == Sign::kZero;
}

}  // namespace

bool KeepsCoplanarNeighbours(const Mesh& reference, const Mesh& moved) {
  // The first triangle seen on each undirected edge, and the corner opposite that edge.
  std::unordered_map<std::uint64_t, std::pair<std::size_t, std::uint32_t>> firstOnEdge;
  firstOnEdge.reserve(reference.triangles.size() * 2);
  for (std::size_t t = 0; t < reference.triangles.size(); ++t) {
    const Triangle& tri = reference.triangles[t];
    for (int k = 0; k < 3; ++k) {
      std::uint32_t a = tri[k], b = tri[(k + 1) % 3];
      const std::uint32_t opposite = tri[(k + 2) % 3];
      if (a > b) std::swap(a, b);
      const std::uint64_t key = (static_cast<std::uint64_t>(a) << 32) | b;
      auto [it, inserted] = firstOnEdge.try_emplace(key, t, opposite);
      if (inserted) continue;
      const std::uint32_t other = it->second.second;
      if (other == opposite) continue;
      if (Coplanar(reference, a, b, opposite, other) && !Coplanar(moved, a, b, opposite, other))
        return false;
    }
  }
  return true;
}

}  // namespace coons::csg
