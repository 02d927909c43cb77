#include "projection.h"

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "clipper_grid.h"

namespace coons::csg::detail {
namespace {

using ClipperLib::cInt;
using ClipperLib::IntPoint;

// Directed edges between grid points whose sum is a set of closed chains (every point has
// as many edges in as out). Only the chains' winding numbers matter, so an edge and its
// reverse cancel and any decomposition into loops gives the same region.
class EdgeChains {
 public:
  std::uint32_t Node(const IntPoint& p) {
    auto [it, added] = ids_.try_emplace(Key{p.X, p.Y}, static_cast<std::uint32_t>(points_.size()));
    if (added) points_.push_back(p);
    return it->second;
  }

  void Add(std::uint32_t from, std::uint32_t to) {
    if (from == to) return;  // zero length: no effect on any winding number
    auto reverse = count_.find(EdgeKey(to, from));
    if (reverse != count_.end() && reverse->second > 0) {
      --reverse->second;
      return;
    }
    ++count_[EdgeKey(from, to)];
  }

  // The remaining edges as closed paths.
  ClipperLib::Paths Loops() const {
    std::vector<std::vector<std::uint32_t>> out(points_.size());
    for (const auto& [key, n] : count_)
      for (int i = 0; i < n; ++i) out[key >> 32].push_back(static_cast<std::uint32_t>(key));
    ClipperLib::Paths loops;
    for (std::uint32_t start = 0; start < out.size(); ++start) {
      while (!out[start].empty()) {
        ClipperLib::Path loop;
        std::uint32_t at = start;
        // With as many edges in as out at every point the walk can only end back at start;
        // an open mesh (the precondition broken) ends it early, the path closed as it is.
        do {
          loop.push_back(points_[at]);
          if (out[at].empty()) break;
          const std::uint32_t next = out[at].back();
          out[at].pop_back();
          at = next;
        } while (at != start);
        if (loop.size() >= 3) loops.push_back(std::move(loop));
      }
    }
    return loops;
  }

 private:
  struct Key {
    cInt x, y;
    bool operator==(const Key&) const = default;
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const {
      return std::hash<cInt>()(k.x) * 0x9E3779B97F4A7C15ull ^ std::hash<cInt>()(k.y);
    }
  };
  static std::uint64_t EdgeKey(std::uint32_t a, std::uint32_t b) {
    return (static_cast<std::uint64_t>(a) << 32) | b;
  }
  std::unordered_map<Key, std::uint32_t, KeyHash> ids_;
  std::vector<IntPoint> points_;
  std::unordered_map<std::uint64_t, int> count_;
};

// Grid coordinates reach 2^62, so their differences and products need 128 bits.
__extension__ using Int128 = __int128;

// Twice the signed area of a grid triangle, exactly.
Int128 Cross(const IntPoint& a, const IntPoint& b, const IntPoint& c) {
  const Int128 ux = static_cast<Int128>(b.X) - a.X, uy = static_cast<Int128>(b.Y) - a.Y;
  const Int128 vx = static_cast<Int128>(c.X) - a.X, vy = static_cast<Int128>(c.Y) - a.Y;
  return ux * vy - uy * vx;
}

Result<kernel::Region2> UniteLoops(const ClipperLib::Paths& loops, const char* what) {
  ClipperLib::PolyTree tree;
  COONS_RETURN_IF_ERROR(GuardClipper(what, [&] {
    ClipperLib::Clipper clipper;
    clipper.StrictlySimple(true);
    clipper.AddPaths(loops, ClipperLib::ptSubject, true);
    clipper.Execute(ClipperLib::ctUnion, tree, ClipperLib::pftPositive, ClipperLib::pftPositive);
  }));
  return FromPolyTree(tree);
}

// The shadow: the boundary chains of the triangles facing up (on the grid). A point's winding
// number about them is the number of such triangles over it, which is positive exactly in the
// shadow of a closed solid, so one union of these few loops gives what OpenSCAD's union of
// every projected triangle gives.
Result<kernel::Region2> Shadow(const kernel::Mesh& solid) {
  std::vector<IntPoint> grid(solid.positions.size());
  for (std::size_t i = 0; i < solid.positions.size(); ++i) {
    const kernel::Vec2 p(solid.positions[i]);
    if (!OnGrid(p)) return GridError(p, "projection: vertex " + std::to_string(i));
    grid[i] = IntPoint(ToGrid(p.x), ToGrid(p.y));
  }
  EdgeChains chains;
  std::vector<std::uint32_t> node(grid.size(), UINT32_MAX);
  auto nodeOf = [&](std::uint32_t v) {
    if (node[v] == UINT32_MAX) node[v] = chains.Node(grid[v]);
    return node[v];
  };
  for (const kernel::Triangle& t : solid.triangles) {
    if (Cross(grid[t[0]], grid[t[1]], grid[t[2]]) <= 0) continue;
    const std::uint32_t a = nodeOf(t[0]), b = nodeOf(t[1]), c = nodeOf(t[2]);
    chains.Add(a, b);
    chains.Add(b, c);
    chains.Add(c, a);
  }
  return UniteLoops(chains.Loops(), "projection");
}

// Where edge (p, q) crosses z = 0, the same bits whichever way round it is given; an end on
// the plane is returned exactly.
kernel::Vec2 Crossing(const kernel::Vec3& p, const kernel::Vec3& q) {
  const bool swap = q.x < p.x || (q.x == p.x && (q.y < p.y || (q.y == p.y && q.z < p.z)));
  const kernel::Vec3& a = swap ? q : p;
  const kernel::Vec3& b = swap ? p : q;
  if (a.z == 0.0) return kernel::Vec2(a);
  if (b.z == 0.0) return kernel::Vec2(b);
  const double t = a.z / (a.z - b.z);
  return kernel::Vec2(a) + t * (kernel::Vec2(b) - kernel::Vec2(a));
}

// The section by a plane just above z = 0 (`onPlaneBelow`: vertices on the plane count as
// below it) or just below it, as chains: each triangle crossing the plane gives the segment
// from its edge going down to its edge going up, which runs counter-clockwise around the
// section of an outward-oriented solid.
Status AddSection(const kernel::Mesh& solid, bool onPlaneBelow, EdgeChains& chains) {
  auto below = [&](std::uint32_t v) {
    const double z = solid.positions[v].z;
    return z < 0.0 || (onPlaneBelow && z == 0.0);
  };
  for (const kernel::Triangle& t : solid.triangles) {
    const bool s[3] = {below(t[0]), below(t[1]), below(t[2])};
    if (s[0] == s[1] && s[1] == s[2]) continue;
    std::uint32_t from = 0, to = 0;
    for (int e = 0; e < 3; ++e) {
      const int f = (e + 1) % 3;
      if (s[e] == s[f]) continue;
      const kernel::Vec2 x = Crossing(solid.positions[t[e]], solid.positions[t[f]]);
      if (!OnGrid(x)) return GridError(x, "projection: section point");
      const std::uint32_t n = chains.Node(IntPoint(ToGrid(x.x), ToGrid(x.y)));
      (s[f] ? from : to) = n;
    }
    chains.Add(from, to);
  }
  return {};
}

// The section by z = 0 as a closed set (as OpenSCAD's intersection with the plane): the
// union of the sections just above and just below, so faces lying in the plane count.
Result<kernel::Region2> Section(const kernel::Mesh& solid) {
  for (std::size_t i = 0; i < solid.positions.size(); ++i)
    if (!std::isfinite(solid.positions[i].z))
      return MakeError(ErrorCode::kInvalidArgument,
                       "projection: vertex " + std::to_string(i) + " is not finite");
  ClipperLib::Paths loops;
  for (bool onPlaneBelow : {false, true}) {
    EdgeChains chains;
    COONS_RETURN_IF_ERROR(AddSection(solid, onPlaneBelow, chains));
    ClipperLib::Paths l = chains.Loops();
    loops.insert(loops.end(), l.begin(), l.end());
  }
  return UniteLoops(loops, "projection(cut = true)");
}

}  // namespace

Result<kernel::Region2> Project(const kernel::Mesh& solid, bool cut) {
  if (!solid.IndicesValid())
    return MakeError(ErrorCode::kInternal, "projection: the mesh has indices out of range");
  return cut ? Section(solid) : Shadow(solid);
}

}  // namespace coons::csg::detail
