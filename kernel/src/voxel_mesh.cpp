// VoxelsToMesh: the boundary of the solid voxels as a closed 2-manifold mesh.
#include <algorithm>
#include <cmath>
#include <string>
#include <unordered_map>

#include "coons/kernel/disjoint_sets.h"
#include "coons/kernel/format.h"
#include "coons/kernel/voxelize.h"

namespace coons::kernel {
namespace {

// The grid's corner points (dims + 1 along each axis), numbered x fastest.
struct Lattice {
  std::uint64_t sx, sy;
  Vec3 origin;
  double h;  // cell size
  std::uint64_t Id(int x, int y, int z) const {
    return static_cast<std::uint64_t>(x) + sx * (static_cast<std::uint64_t>(y) + sy * z);
  }
  std::array<int, 3> Point(std::uint64_t id) const {
    const std::uint64_t x = id % sx, y = (id / sx) % sy, z = id / (sx * sy);
    return std::array<int, 3>{static_cast<int>(x), static_cast<int>(y), static_cast<int>(z)};
  }
  Vec3 Position(const std::array<int, 3>& p) const { return origin + h * Vec3(p[0], p[1], p[2]); }
};

struct Face {
  std::array<int, 3> voxel;
  int axis;                             // normal axis
  int sign;                             // +1 or -1
  std::array<std::uint64_t, 4> corner;  // lattice point ids, counter-clockwise from outside
};

struct EdgeUse {
  std::uint64_t lo, hi;  // lattice ids of the edge's ends, sorted
  std::uint32_t face;
  int local;  // local edge: corner local -> corner local + 1
};

// Which face corners are one vertex: corner q of face f is slot 4 * f + q, and glued slots
// share a set.
struct Gluing {
  std::vector<EdgeUse> uses;
  std::vector<std::pair<const EdgeUse*, const EdgeUse*>> glued;  // into `uses`
  std::vector<std::size_t> ambiguousFirst;  // index into `glued` of the first of two pairs
  DisjointSets sets{0};
};

// The slot of face f's corner at lattice point `latticeId`.
std::uint32_t Slot(const std::vector<Face>& faces, std::uint32_t f, std::uint64_t latticeId) {
  for (std::uint32_t q = 0; q < 4; ++q)
    if (faces[f].corner[q] == latticeId) return 4 * f + q;
  return 4 * f;  // unreachable: the edge's ends are corners of the face
}

// 1. One face per solid/non-solid voxel pair, in voxel order then direction order.
std::vector<Face> BoundaryFaces(const VoxelGrid& grid, bool includePartial,
                                const Lattice& lattice) {
  const auto& dims = grid.Dims();
  auto solid = [&](int i, int j, int k) {
    VoxelState s = grid.At(i, j, k);
    return s == VoxelState::kFull || (includePartial && s == VoxelState::kPartial);
  };
  std::vector<Face> faces;
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i) {
        if (!solid(i, j, k)) continue;
        const std::array<int, 3> v{i, j, k};
        for (int axis = 0; axis < 3; ++axis)
          for (int sign = -1; sign <= 1; sign += 2) {
            std::array<int, 3> n = v;
            n[axis] += sign;
            if (solid(n[0], n[1], n[2])) continue;
            Face f{v, axis, sign, {}};
            const int b = (axis + 1) % 3, c = (axis + 2) % 3;
            // (b, c, axis) is right-handed, so (0,0) (1,0) (1,1) (0,1) in (b, c) is
            // counter-clockwise seen from +axis; reversed for the -axis face.
            static constexpr int kOffs[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
            for (int q = 0; q < 4; ++q) {
              const int src = sign > 0 ? q : (4 - q) % 4;
              std::array<int, 3> p = v;
              if (sign > 0) p[axis] += 1;
              p[b] += kOffs[src][0];
              p[c] += kOffs[src][1];
              f.corner[q] = lattice.Id(p[0], p[1], p[2]);
            }
            faces.push_back(f);
          }
      }
  return faces;
}

// 2. Glue faces along grid edges. An edge with two boundary faces glues them; an edge with
// four (two solid voxels diagonal across it) glues each solid voxel's two faces, so that
// diagonal voxels do not share the edge.
Status GlueFaces(const std::vector<Face>& faces, Gluing& g) {
  std::vector<EdgeUse>& uses = g.uses;
  uses.reserve(faces.size() * 4);
  for (std::uint32_t f = 0; f < faces.size(); ++f)
    for (int e = 0; e < 4; ++e) {
      std::uint64_t a = faces[f].corner[e], b = faces[f].corner[(e + 1) % 4];
      uses.push_back({std::min(a, b), std::max(a, b), f, e});
    }
  std::sort(uses.begin(), uses.end(), [](const EdgeUse& x, const EdgeUse& y) {
    if (x.lo != y.lo) return x.lo < y.lo;
    if (x.hi != y.hi) return x.hi < y.hi;
    return x.face < y.face;
  });
  g.sets = DisjointSets(faces.size() * 4);
  for (std::size_t i = 0; i < uses.size();) {
    std::size_t j = i;
    while (j < uses.size() && uses[j].lo == uses[i].lo && uses[j].hi == uses[i].hi) ++j;
    const std::size_t n = j - i;
    if (n == 2) {
      g.glued.push_back({&uses[i], &uses[i + 1]});
    } else if (n == 4) {
      g.ambiguousFirst.push_back(g.glued.size());
      // Pair the uses of the same voxel (each diagonal voxel has exactly two faces here).
      const EdgeUse* first = &uses[i];
      for (std::size_t m = i + 1; m < j; ++m)
        if (faces[uses[m].face].voxel == faces[first->face].voxel) {
          g.glued.push_back({first, &uses[m]});
          std::vector<const EdgeUse*> rest;
          for (std::size_t r = i + 1; r < j; ++r)
            if (r != m) rest.push_back(&uses[r]);
          g.glued.push_back({rest[0], rest[1]});
          break;
        }
    } else {
      return MakeError(ErrorCode::kInternal, "voxel mesh: a grid edge has " + std::to_string(n) +
                                                 " boundary faces (expected 2 or 4)");
    }
    i = j;
  }
  for (const auto& [u, w] : g.glued) {
    g.sets.Join(Slot(faces, w->face, u->lo), Slot(faces, u->face, u->lo));
    g.sets.Join(Slot(faces, w->face, u->hi), Slot(faces, u->face, u->hi));
  }
  return {};
}

// 3. One vertex per class of glued face corners. A lattice point with several classes
// (sheets meeting only there) gets one copy per sheet, each moved `splitOffset` cells
// towards its own voxels. Returns the vertex of each slot; appends the positions.
std::vector<std::uint32_t> PlaceVertices(const std::vector<Face>& faces, const Lattice& lattice,
                                         DisjointSets& sets, double splitOffset,
                                         std::vector<Vec3>& positions) {
  std::vector<std::uint32_t> vertexOfRoot(sets.size(), UINT32_MAX);
  std::vector<std::uint32_t> vertexOfSlot(sets.size());
  std::vector<std::uint64_t> vertexLattice;
  std::vector<Vec3> pull;  // sum over the class's faces of (voxel centre - corner)
  for (std::uint32_t s = 0; s < sets.size(); ++s) {
    const std::uint32_t r = sets.Find(s);
    if (vertexOfRoot[r] == UINT32_MAX) {
      vertexOfRoot[r] = static_cast<std::uint32_t>(vertexLattice.size());
      vertexLattice.push_back(faces[s / 4].corner[s % 4]);
      pull.emplace_back(0.0);
    }
    const std::uint32_t vid = vertexOfRoot[r];
    vertexOfSlot[s] = vid;
    const auto p = lattice.Point(faces[s / 4].corner[s % 4]);
    const auto& vx = faces[s / 4].voxel;
    pull[vid] += Vec3(vx[0] + 0.5 - p[0], vx[1] + 0.5 - p[1], vx[2] + 0.5 - p[2]);
  }
  std::unordered_map<std::uint64_t, int> copies;
  for (std::uint64_t l : vertexLattice) ++copies[l];
  positions.resize(vertexLattice.size());
  for (std::size_t v = 0; v < vertexLattice.size(); ++v) {
    Vec3 p = lattice.Position(lattice.Point(vertexLattice[v]));
    const double len = glm::length(pull[v]);
    if (copies[vertexLattice[v]] > 1 && len > 0.0) p += (splitOffset * lattice.h / len) * pull[v];
    positions[v] = p;
  }
  return vertexOfSlot;
}

// 4. At a diagonal edge whose two sheets ended up with the same pair of end vertices, the
// mesh would have two distinct edges on one vertex pair; give each sheet a midpoint, moved
// `splitOffset` cells towards its voxel. Returns, per face and local edge, the midpoint
// vertex (UINT32_MAX: none); appends the positions.
std::vector<std::array<std::uint32_t, 4>> SplitSharedDiagonals(
    const std::vector<Face>& faces, const Lattice& lattice, const Gluing& g,
    const std::vector<std::uint32_t>& vertexOfSlot, double splitOffset,
    std::vector<Vec3>& positions) {
  std::vector<std::array<std::uint32_t, 4>> midpoint(faces.size());
  for (auto& m : midpoint) m.fill(UINT32_MAX);
  auto ends = [&](const EdgeUse* u) {
    std::uint32_t a = vertexOfSlot[Slot(faces, u->face, u->lo)],
                  b = vertexOfSlot[Slot(faces, u->face, u->hi)];
    return std::make_pair(std::min(a, b), std::max(a, b));
  };
  const double h = lattice.h;
  for (std::size_t first : g.ambiguousFirst) {
    if (ends(g.glued[first].first) != ends(g.glued[first + 1].first)) continue;
    for (std::size_t pi = first; pi < first + 2; ++pi) {
      const EdgeUse* u = g.glued[pi].first;
      const EdgeUse* w = g.glued[pi].second;
      const auto a = lattice.Point(u->lo), b = lattice.Point(u->hi);
      Vec3 mid = 0.5 * (lattice.Position(a) + lattice.Position(b));
      const auto& vx = faces[u->face].voxel;
      Vec3 toVoxel = lattice.origin + h * Vec3(vx[0] + 0.5, vx[1] + 0.5, vx[2] + 0.5) - mid;
      mid += (splitOffset * h / glm::length(toVoxel)) * toVoxel;
      const auto vid = static_cast<std::uint32_t>(positions.size());
      positions.push_back(mid);
      midpoint[u->face][u->local] = vid;
      midpoint[w->face][w->local] = vid;
    }
  }
  return midpoint;
}

// 5. Triangulate: two triangles per plain face; a fan around the face centre when a
// midpoint was inserted, which avoids the zero-area triangle a corner fan would make.
void TriangulateFaces(const std::vector<Face>& faces, const Lattice& lattice,
                      const std::vector<std::uint32_t>& vertexOfSlot,
                      const std::vector<std::array<std::uint32_t, 4>>& midpoint, Mesh& mesh) {
  for (std::uint32_t f = 0; f < faces.size(); ++f) {
    std::vector<std::uint32_t> poly;
    for (int q = 0; q < 4; ++q) {
      poly.push_back(vertexOfSlot[4 * f + q]);
      if (midpoint[f][q] != UINT32_MAX) poly.push_back(midpoint[f][q]);
    }
    if (poly.size() == 4) {
      mesh.triangles.push_back({poly[0], poly[1], poly[2]});
      mesh.triangles.push_back({poly[0], poly[2], poly[3]});
      continue;
    }
    Vec3 centre(0.0);
    for (int q = 0; q < 4; ++q) centre += lattice.Position(lattice.Point(faces[f].corner[q]));
    centre *= 0.25;
    const auto c = static_cast<std::uint32_t>(mesh.positions.size());
    mesh.positions.push_back(centre);
    for (std::size_t q = 0; q < poly.size(); ++q)
      mesh.triangles.push_back({c, poly[q], poly[(q + 1) % poly.size()]});
  }
}

}  // namespace

Result<Mesh> VoxelsToMesh(const VoxelGrid& grid, const VoxelMeshOptions& options) {
  if (!std::isfinite(options.splitOffset) || options.splitOffset < 0.0 || options.splitOffset > 0.1)
    return MakeError(
        ErrorCode::kInvalidArgument,
        "voxel mesh: splitOffset (" + FormatNumber(options.splitOffset) + ") must be in [0, 0.1]");
  const auto& dims = grid.Dims();
  const Lattice lattice{static_cast<std::uint64_t>(dims[0]) + 1,
                        static_cast<std::uint64_t>(dims[1]) + 1, grid.Origin(), grid.CellSize()};
  const std::vector<Face> faces = BoundaryFaces(grid, options.includePartial, lattice);
  Mesh mesh;
  if (faces.empty()) return mesh;
  Gluing g;
  COONS_RETURN_IF_ERROR(GlueFaces(faces, g));
  const std::vector<std::uint32_t> vertexOfSlot =
      PlaceVertices(faces, lattice, g.sets, options.splitOffset, mesh.positions);
  const std::vector<std::array<std::uint32_t, 4>> midpoint =
      SplitSharedDiagonals(faces, lattice, g, vertexOfSlot, options.splitOffset, mesh.positions);
  TriangulateFaces(faces, lattice, vertexOfSlot, midpoint, mesh);
  return mesh;
}

}  // namespace coons::kernel
