#include "coons/kernel/voxelize.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "coons/kernel/format.h"
#include "coons/kernel/mesh_measures.h"

namespace coons::kernel {
namespace {

// Cells shrink by this many cell sizes before the overlap test, so that a face lying in a
// grid plane (which only touches the closed cells on both sides) is not counted as crossing.
constexpr double kShrink = 1e-9;

}  // namespace

const char* ToString(VoxelState state) {
  switch (state) {
    case VoxelState::kEmpty:
      return "empty";
    case VoxelState::kPartial:
      return "partial";
    case VoxelState::kFull:
      return "full";
  }
  return "?";
}

bool TriangleOverlapsBox(const Vec3& a, const Vec3& b, const Vec3& c, const AABB& box) {
  if (box.Empty()) return false;
  const Vec3 ctr = box.Center();
  const Vec3 h = 0.5 * (box.max - box.min);
  const Vec3 v[3] = {a - ctr, b - ctr, c - ctr};
  for (int k = 0; k < 3; ++k) {
    double lo = std::min({v[0][k], v[1][k], v[2][k]});
    double hi = std::max({v[0][k], v[1][k], v[2][k]});
    if (lo > h[k] || hi < -h[k]) return false;
  }
  const Vec3 e[3] = {v[1] - v[0], v[2] - v[1], v[0] - v[2]};
  const Vec3 n = glm::cross(e[0], e[1]);
  {
    double d = glm::dot(n, v[0]);
    double r = h.x * std::abs(n.x) + h.y * std::abs(n.y) + h.z * std::abs(n.z);
    if (std::abs(d) > r) return false;
  }
  for (int i = 0; i < 3; ++i) {
    for (int k = 0; k < 3; ++k) {
      Vec3 u(0.0);
      u[k] = 1.0;
      const Vec3 axis = glm::cross(u, e[i]);
      double p0 = glm::dot(axis, v[0]), p1 = glm::dot(axis, v[1]), p2 = glm::dot(axis, v[2]);
      double r = h.x * std::abs(axis.x) + h.y * std::abs(axis.y) + h.z * std::abs(axis.z);
      if (std::min({p0, p1, p2}) > r || std::max({p0, p1, p2}) < -r) return false;
    }
  }
  return true;
}

Result<VoxelGrid> VoxelGrid::FromStates(const Vec3& origin, double cellSize,
                                        const std::array<int, 3>& dims,
                                        std::vector<VoxelState> states) {
  for (int k = 0; k < 3; ++k) {
    if (dims[k] < 1 || dims[k] > kMaxVoxelResolution)
      return MakeError(ErrorCode::kInvalidArgument,
                       "voxel grid: dim " + std::to_string(k) + " (" + std::to_string(dims[k]) +
                           ") must be in 1.." + std::to_string(kMaxVoxelResolution));
    if (!std::isfinite(origin[k]))
      return MakeError(ErrorCode::kInvalidArgument, "voxel grid: origin coordinate " +
                                                        std::to_string(k) + " is not finite (" +
                                                        FormatNumber(origin[k]) + ")");
  }
  if (!std::isfinite(cellSize) || !(cellSize > 0.0))
    return MakeError(
        ErrorCode::kInvalidArgument,
        "voxel grid: cell size must be finite and > 0 (got " + FormatNumber(cellSize) + ")");
  const std::size_t n = static_cast<std::size_t>(dims[0]) * dims[1] * dims[2];
  if (states.size() != n)
    return MakeError(ErrorCode::kInvalidArgument,
                     "voxel grid: " + std::to_string(states.size()) + " states for " +
                         std::to_string(dims[0]) + "x" + std::to_string(dims[1]) + "x" +
                         std::to_string(dims[2]) + " = " + std::to_string(n) + " voxels");
  for (VoxelState s : states)
    if (s != VoxelState::kEmpty && s != VoxelState::kPartial && s != VoxelState::kFull)
      return MakeError(ErrorCode::kInvalidArgument, "voxel grid: invalid voxel state value " +
                                                        std::to_string(static_cast<int>(s)));
  VoxelGrid g;
  g.origin_ = origin;
  g.cellSize_ = cellSize;
  g.dims_ = dims;
  g.states_ = std::move(states);
  g.BuildOctree();
  return g;
}

VoxelState VoxelGrid::At(int i, int j, int k) const {
  if (i < 0 || j < 0 || k < 0 || i >= dims_[0] || j >= dims_[1] || k >= dims_[2])
    return VoxelState::kEmpty;
  return states_[static_cast<std::size_t>(i) +
                 static_cast<std::size_t>(dims_[0]) * (j + static_cast<std::size_t>(dims_[1]) * k)];
}

AABB VoxelGrid::CellBox(int i, int j, int k) const {
  AABB b;
  b.min = origin_ + cellSize_ * Vec3(i, j, k);
  b.max = origin_ + cellSize_ * Vec3(i + 1, j + 1, k + 1);
  return b;
}

AABB VoxelGrid::Box() const {
  AABB b;
  b.min = origin_;
  b.max = origin_ + cellSize_ * Vec3(dims_[0], dims_[1], dims_[2]);
  return b;
}

double VoxelGrid::Volume(bool includePartial) const {
  const double v = cellSize_ * cellSize_ * cellSize_;
  return v * static_cast<double>(counts_.full + (includePartial ? counts_.partial : 0));
}

void VoxelGrid::BuildOctree() {
  counts_ = {};
  for (VoxelState s : states_) {
    if (s == VoxelState::kFull)
      ++counts_.full;
    else if (s == VoxelState::kPartial)
      ++counts_.partial;
    else
      ++counts_.empty;
  }
  levels_ = 0;
  while ((1 << levels_) < std::max({dims_[0], dims_[1], dims_[2]})) ++levels_;
  nodes_.assign(1, VoxelOctreeNode{});  // the root's slot; filled in below

  // Post-order: a node's value is computed from its children's before any of them is
  // stored, so uniform regions collapse without leaving orphans, and the eight children of a
  // mixed node are stored consecutively.
  auto build = [&](auto&& self, std::array<int, 3> o, int size) -> VoxelOctreeNode {
    VoxelOctreeNode node;
    node.origin = o;
    node.size = size;
    if (o[0] >= dims_[0] || o[1] >= dims_[1] || o[2] >= dims_[2]) return node;  // empty
    if (size == 1) {
      node.state = At(o[0], o[1], o[2]);
      return node;
    }
    const int half = size / 2;
    std::array<VoxelOctreeNode, 8> kids;
    bool uniform = true;
    for (int c = 0; c < 8; ++c) {
      kids[c] = self(
          self, {o[0] + (c & 1) * half, o[1] + ((c >> 1) & 1) * half, o[2] + ((c >> 2) & 1) * half},
          half);
      uniform = uniform && kids[c].Leaf() && kids[c].state != VoxelState::kPartial &&
                kids[c].state == kids[0].state;
    }
    if (uniform) {
      node.state = kids[0].state;
      return node;
    }
    node.firstChild = static_cast<std::int32_t>(nodes_.size());
    nodes_.insert(nodes_.end(), kids.begin(), kids.end());
    return node;
  };
  nodes_[0] = build(build, {0, 0, 0}, 1 << levels_);

  cellCounts_ = {};
  for (const VoxelOctreeNode& n : nodes_) {
    if (!n.Leaf()) continue;
    if (n.origin[0] >= dims_[0] || n.origin[1] >= dims_[1] || n.origin[2] >= dims_[2]) continue;
    if (n.state == VoxelState::kFull)
      ++cellCounts_.full;
    else if (n.state == VoxelState::kPartial)
      ++cellCounts_.partial;
    else
      ++cellCounts_.empty;
  }
}

namespace {

// Point-in-solid needs a closed oriented 2-cycle: every edge used as often in one direction
// as in the other. This admits solids that touch along an edge (four triangles on it),
// which a manifold check would reject. Errors (kGeometry): the count of unmatched edges and
// the first of them.
Status CheckClosedCycle(const Mesh& mesh) {
  struct Use {
    std::uint32_t lo, hi;
    int dir;
  };
  std::vector<Use> uses;
  uses.reserve(mesh.triangles.size() * 3);
  for (const Triangle& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = t[k], b = t[(k + 1) % 3];
      if (a != b) uses.push_back({std::min(a, b), std::max(a, b), a < b ? 1 : -1});
    }
  std::sort(uses.begin(), uses.end(),
            [](const Use& x, const Use& y) { return x.lo != y.lo ? x.lo < y.lo : x.hi < y.hi; });
  std::size_t unmatched = 0;
  std::pair<std::uint32_t, std::uint32_t> first{0, 0};
  for (std::size_t i = 0; i < uses.size();) {
    std::size_t j = i;
    int net = 0;
    for (; j < uses.size() && uses[j].lo == uses[i].lo && uses[j].hi == uses[i].hi; ++j)
      net += uses[j].dir;
    if (net != 0 && unmatched++ == 0) first = {uses[i].lo, uses[i].hi};
    i = j;
  }
  if (unmatched > 0)
    return MakeError(ErrorCode::kGeometry,
                     "voxelize: mesh is not closed: " + std::to_string(unmatched) +
                         " edges are not matched by an edge in the opposite direction (first: " +
                         std::to_string(first.first) + "-" + std::to_string(first.second) + ")");
  return {};
}

// Cells per axis for a box of extent `ext` with cells of size h, at most `resolution`.
std::array<int, 3> GridDims(const Vec3& ext, double h, int resolution) {
  std::array<int, 3> dims{};
  for (int k = 0; k < 3; ++k) {
    // The 1e-12 keeps an extent that is an exact multiple of h (up to rounding) from getting
    // an extra, empty layer.
    double cells = std::ceil(ext[k] / h * (1.0 - 1e-12));
    dims[k] = std::clamp(static_cast<int>(cells), 1, resolution);
  }
  return dims;
}

}  // namespace

Result<VoxelGrid> Voxelize(const Mesh& mesh, const VoxelizeOptions& options) {
  if (options.resolution < 1 || options.resolution > kMaxVoxelResolution)
    return MakeError(ErrorCode::kInvalidArgument,
                     "voxelize: resolution (" + std::to_string(options.resolution) +
                         ") must be in 1.." + std::to_string(kMaxVoxelResolution));
  if (mesh.triangles.empty())
    return MakeError(ErrorCode::kInvalidArgument, "voxelize: mesh has no triangles");
  // Builds the octree, which validates indices and coordinates.
  COONS_ASSIGN_OR_RETURN(TriangleOctree tree, TriangleOctree::Build(mesh, options.octree));
  if (options.requireClosed) COONS_RETURN_IF_ERROR(CheckClosedCycle(mesh));
  const AABB bounds = Bounds(mesh);
  const Vec3 ext = bounds.Size();
  const double longest = std::max({ext.x, ext.y, ext.z});
  if (!(longest > 0.0))
    return MakeError(ErrorCode::kInvalidArgument,
                     "voxelize: mesh bounding box has zero extent (all vertices at one point)");
  const double h = longest / options.resolution;
  const std::array<int, 3> dims = GridDims(ext, h, options.resolution);
  const std::size_t total = static_cast<std::size_t>(dims[0]) * dims[1] * dims[2];
  std::vector<VoxelState> states(total, VoxelState::kEmpty);
  auto index = [&](int i, int j, int k) {
    return static_cast<std::size_t>(i) +
           static_cast<std::size_t>(dims[0]) * (j + static_cast<std::size_t>(dims[1]) * k);
  };
  const Vec3 origin = bounds.min;
  auto inside = [&](const Vec3& p) {
    return options.insideTest == VoxelizeOptions::InsideTest::kParity
               ? tree.InsideByParity(p).inside
               : tree.InsideByWinding(p);
  };
  int levels = 0;
  while ((1 << levels) < std::max({dims[0], dims[1], dims[2]})) ++levels;

  // Cells are tested in coordinates relative to the grid corner: differences of nearby
  // doubles are exact, so a face lying in a grid plane stays exactly in it even far from the
  // origin, where the 1e-9 cell shrink would otherwise drown in rounding.
  std::vector<Vec3> local(mesh.positions.size());
  for (std::size_t i = 0; i < local.size(); ++i) local[i] = mesh.positions[i] - origin;
  std::vector<std::uint32_t> all(mesh.triangles.size());
  for (std::uint32_t i = 0; i < all.size(); ++i) all[i] = i;
  auto classify = [&](auto&& self, std::array<int, 3> o, int size,
                      const std::vector<std::uint32_t>& candidates) -> void {
    if (o[0] >= dims[0] || o[1] >= dims[1] || o[2] >= dims[2]) return;
    AABB box;  // local coordinates
    box.min = h * Vec3(o[0], o[1], o[2]);
    box.max = h * Vec3(o[0] + size, o[1] + size, o[2] + size);
    AABB shrunk = box;
    shrunk.min += Vec3(kShrink * h);
    shrunk.max -= Vec3(kShrink * h);
    std::vector<std::uint32_t> hits;
    for (std::uint32_t t : candidates) {
      const Triangle& tri = mesh.triangles[t];
      if (TriangleOverlapsBox(local[tri[0]], local[tri[1]], local[tri[2]], shrunk))
        hits.push_back(t);
    }
    const int hi[3] = {std::min(o[0] + size, dims[0]), std::min(o[1] + size, dims[1]),
                       std::min(o[2] + size, dims[2])};
    if (hits.empty()) {
      const VoxelState s = inside(origin + box.Center()) ? VoxelState::kFull : VoxelState::kEmpty;
      if (s == VoxelState::kEmpty) return;  // already empty
      for (int k = o[2]; k < hi[2]; ++k)
        for (int j = o[1]; j < hi[1]; ++j)
          for (int i = o[0]; i < hi[0]; ++i) states[index(i, j, k)] = s;
      return;
    }
    if (size == 1) {
      states[index(o[0], o[1], o[2])] = VoxelState::kPartial;
      return;
    }
    const int half = size / 2;
    for (int c = 0; c < 8; ++c)
      self(self,
           {o[0] + (c & 1) * half, o[1] + ((c >> 1) & 1) * half, o[2] + ((c >> 2) & 1) * half},
           half, hits);
  };
  classify(classify, {0, 0, 0}, 1 << levels, all);
  return VoxelGrid::FromStates(origin, h, dims, std::move(states));
}

}  // namespace coons::kernel
