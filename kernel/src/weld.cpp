#include "coons/kernel/weld.h"

#include <cmath>
#include <cstring>
#include <unordered_map>

namespace coons::kernel {
namespace {

struct CellHash {
  std::size_t operator()(const std::array<std::int64_t, 3>& c) const {
    std::uint64_t h = 1469598103934665603ull;
    for (std::int64_t x : c) h = (h ^ static_cast<std::uint64_t>(x)) * 1099511628211ull;
    return static_cast<std::size_t>(h);
  }
};

// Hashes a position by its bits, with -0 taken as +0.
struct PositionHash {
  std::size_t operator()(const Vec3& p) const {
    std::uint64_t h = 1469598103934665603ull;
    for (int i = 0; i < 3; ++i) {
      const double c = p[i] == 0.0 ? 0.0 : p[i];
      std::uint64_t bits;
      std::memcpy(&bits, &c, sizeof bits);
      h = (h ^ bits) * 1099511628211ull;
    }
    return static_cast<std::size_t>(h);
  }
};

}  // namespace

std::vector<std::uint32_t> SamePositionRepresentatives(const Mesh& mesh) {
  std::unordered_map<Vec3, std::uint32_t, PositionHash> first;
  first.reserve(mesh.positions.size());
  std::vector<std::uint32_t> rep(mesh.positions.size());
  for (std::uint32_t i = 0; i < mesh.positions.size(); ++i)
    rep[i] = first.try_emplace(mesh.positions[i], i).first->second;
  return rep;
}

Result<Mesh> WeldVertices(const Mesh& mesh, const WeldOptions& options) {
  if (!(options.tolerance >= 0.0) || !std::isfinite(options.tolerance)) {
    return MakeError(ErrorCode::kInvalidArgument, "weld tolerance must be finite and >= 0 (got " +
                                                      std::to_string(options.tolerance) + ")");
  }
  if (!mesh.IndicesValid())
    return MakeError(ErrorCode::kInvalidArgument, "mesh has out-of-range triangle indices");

  const std::size_t n = mesh.positions.size();
  std::vector<std::uint32_t> rep(n);
  // Grid cells of size tolerance: a vertex's match can only be in its own or a neighbouring
  // cell. With zero tolerance the cell key is the exact position.
  const double cell = options.tolerance > 0.0 ? options.tolerance : 1.0;
  using Key = std::array<std::int64_t, 3>;
  std::unordered_map<Key, std::vector<std::uint32_t>, CellHash> grid;
  std::unordered_map<Key, std::uint32_t, CellHash> exact;
  std::vector<std::uint32_t> kept;  // representatives, in order
  const double tol2 = options.tolerance * options.tolerance;
  for (std::uint32_t i = 0; i < n; ++i) {
    const Vec3& p = mesh.positions[i];
    if (options.tolerance == 0.0) {
      Key k;
      std::memcpy(&k[0], &p.x, 8);
      std::memcpy(&k[1], &p.y, 8);
      std::memcpy(&k[2], &p.z, 8);
      auto [it, inserted] = exact.try_emplace(k, i);
      rep[i] = it->second;
      continue;
    }
    Key c{static_cast<std::int64_t>(std::floor(p.x / cell)),
          static_cast<std::int64_t>(std::floor(p.y / cell)),
          static_cast<std::int64_t>(std::floor(p.z / cell))};
    std::uint32_t found = UINT32_MAX;
    for (int dx = -1; dx <= 1 && found == UINT32_MAX; ++dx)
      for (int dy = -1; dy <= 1 && found == UINT32_MAX; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          auto it = grid.find({c[0] + dx, c[1] + dy, c[2] + dz});
          if (it == grid.end()) continue;
          for (std::uint32_t j : it->second) {
            Vec3 d = mesh.positions[j] - p;
            if (glm::dot(d, d) <= tol2 && (found == UINT32_MAX || j < found)) found = j;
          }
          if (found != UINT32_MAX) break;
        }
    if (found == UINT32_MAX) {
      grid[c].push_back(i);
      rep[i] = i;
    } else {
      rep[i] = found;
    }
  }

  Mesh out;
  std::vector<std::uint32_t> newIndex(n, UINT32_MAX);
  auto indexOf = [&](std::uint32_t v) {
    std::uint32_t r = rep[v];
    if (newIndex[r] == UINT32_MAX) {
      newIndex[r] = static_cast<std::uint32_t>(out.positions.size());
      out.positions.push_back(mesh.positions[r]);
    }
    return newIndex[r];
  };
  if (!options.dropUnreferenced) {
    for (std::uint32_t v = 0; v < n; ++v) indexOf(v);
  }
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const Triangle& tri = mesh.triangles[t];
    if (options.dropDegenerate &&
        (rep[tri[0]] == rep[tri[1]] || rep[tri[1]] == rep[tri[2]] || rep[tri[0]] == rep[tri[2]]))
      continue;
    out.triangles.push_back({indexOf(tri[0]), indexOf(tri[1]), indexOf(tri[2])});
    if (!mesh.sourceIds.empty()) out.sourceIds.push_back(mesh.sourceIds[t]);
  }
  return out;
}

}  // namespace coons::kernel
