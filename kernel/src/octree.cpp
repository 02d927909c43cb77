#include "coons/kernel/octree.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <queue>
#include <string>

#include "coons/kernel/compensated_sum.h"

namespace coons::kernel {
namespace {

// Solid angles of opposite sign cancel to 4 pi or 0, so they are summed with compensation
// (CompensatedSum): plain summation over many triangles loses digits we want for the 0.5
// threshold far from it.

// Generic directions: no two are related by a symmetry of a grid or of a typical CAD model,
// so a vertex or edge hit on one is very unlikely on the next.
constexpr std::array<std::array<double, 3>, 7> kRayDirections{{
    {0.5377017, 0.3164213, 0.7815391},
    {-0.4192863, 0.7638214, -0.4907342},
    {0.8012734, -0.5219371, 0.2925836},
    {-0.2391774, -0.6317482, 0.7373169},
    {0.6831029, 0.6094716, -0.4023377},
    {-0.8747123, 0.1813294, 0.4494512},
    {0.1271835, -0.9212687, -0.3675119},
}};

// Barycentric tolerance for "the ray hits an edge or a vertex".
constexpr double kBaryTolerance = 1e-9;

double BoxDistance2(const AABB& b, const Vec3& p) {
  Vec3 d = glm::max(glm::max(b.min - p, p - b.max), Vec3(0.0));
  return glm::dot(d, d);
}

// Slab test: does the ray origin + t dir, t >= 0, meet the closed box?
bool RayMeetsBox(const AABB& b, const Vec3& o, const Vec3& d) {
  double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    if (d[k] == 0.0) {
      if (o[k] < b.min[k] || o[k] > b.max[k]) return false;
      continue;
    }
    double inv = 1.0 / d[k];
    double ta = (b.min[k] - o[k]) * inv, tb = (b.max[k] - o[k]) * inv;
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

AABB TriangleBox(const Vec3& a, const Vec3& b, const Vec3& c) {
  AABB box;
  box.Extend(a);
  box.Extend(b);
  box.Extend(c);
  return box;
}

}  // namespace

Vec3 ClosestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;
  const Vec3 bp = p - b;
  const double d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0.0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    const double den = d1 - d3;
    return den > 0.0 ? a + (d1 / den) * ab : a;
  }
  const Vec3 cp = p - c;
  const double d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0.0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    const double den = d2 - d6;
    return den > 0.0 ? a + (d2 / den) * ac : a;
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    const double den = (d4 - d3) + (d5 - d6);
    return den > 0.0 ? b + ((d4 - d3) / den) * (c - b) : b;
  }
  const double sum = va + vb + vc;
  if (!(sum > 0.0)) {
    // Degenerate (collinear) triangle that slipped through the region tests: take the best
    // of the three edges.
    Vec3 best = a;
    double bestD = glm::dot(p - a, p - a);
    const Vec3* v[3] = {&a, &b, &c};
    for (int i = 0; i < 3; ++i) {
      const Vec3& s = *v[i];
      const Vec3& e = *v[(i + 1) % 3];
      Vec3 se = e - s;
      double l2 = glm::dot(se, se);
      double t = l2 > 0.0 ? std::clamp(glm::dot(p - s, se) / l2, 0.0, 1.0) : 0.0;
      Vec3 q = s + t * se;
      double d = glm::dot(p - q, p - q);
      if (d < bestD) {
        bestD = d;
        best = q;
      }
    }
    return best;
  }
  const double denom = 1.0 / sum;
  return a + ab * (vb * denom) + ac * (vc * denom);
}

double TriangleSolidAngle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 x = a - p, y = b - p, z = c - p;
  const double lx = glm::length(x), ly = glm::length(y), lz = glm::length(z);
  const double num = glm::dot(x, glm::cross(y, z));
  const double den = lx * ly * lz + glm::dot(x, y) * lz + glm::dot(x, z) * ly + glm::dot(y, z) * lx;
  if (num == 0.0 && den <= 0.0) return 0.0;  // p on the triangle's plane: no solid angle
  return 2.0 * std::atan2(num, den);
}

Result<TriangleOctree> TriangleOctree::Build(const Mesh& mesh, const OctreeOptions& options) {
  if (mesh.triangles.empty())
    return MakeError(ErrorCode::kInvalidArgument, "octree: mesh has no triangles");
  if (options.maxDepth < 0 || options.maxDepth > 20)
    return MakeError(ErrorCode::kInvalidArgument, "octree: maxDepth must be in 0..20 (got " +
                                                      std::to_string(options.maxDepth) + ")");
  if (options.maxTrianglesPerLeaf == 0)
    return MakeError(ErrorCode::kInvalidArgument,
                     "octree: maxTrianglesPerLeaf must be >= 1 (got 0)");
  if (!mesh.IndicesValid())
    return MakeError(ErrorCode::kInvalidArgument,
                     "octree: mesh has out-of-range triangle indices or a sourceIds size "
                     "that does not match the triangle count");
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const Vec3& v = mesh.positions[i];
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(v[k]))
        return MakeError(ErrorCode::kInvalidArgument, "octree: vertex " + std::to_string(i) +
                                                          " has a non-finite coordinate (" +
                                                          std::to_string(v[k]) + ")");
  }

  TriangleOctree tree;
  tree.positions_ = mesh.positions;
  tree.triangles_ = mesh.triangles;
  std::vector<AABB> triBoxes(mesh.triangles.size());
  AABB root;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const Triangle& tri = mesh.triangles[t];
    triBoxes[t] =
        TriangleBox(mesh.positions[tri[0]], mesh.positions[tri[1]], mesh.positions[tri[2]]);
    root.Extend(triBoxes[t]);
  }
  // Enlarge so that no triangle sits exactly on the root's faces (box tests are closed, so
  // this only matters for rays starting on the boundary, but it keeps the root non-flat).
  const double pad = 1e-9 * std::max(root.Diagonal(), 1e-300) + 1e-300;
  root.min -= Vec3(pad);
  root.max += Vec3(pad);

  struct Work {
    std::size_t node;
    int depth;
    std::vector<std::uint32_t> tris;
  };
  tree.nodes_.push_back(Node{root});
  std::vector<Work> stack;
  {
    std::vector<std::uint32_t> all(mesh.triangles.size());
    for (std::uint32_t i = 0; i < all.size(); ++i) all[i] = i;
    stack.push_back({0, 0, std::move(all)});
  }
  while (!stack.empty()) {
    Work w = std::move(stack.back());
    stack.pop_back();
    tree.depth_ = std::max(tree.depth_, w.depth);
    const AABB box = tree.nodes_[w.node].box;
    bool split = w.depth < options.maxDepth && w.tris.size() > options.maxTrianglesPerLeaf;
    std::array<std::vector<std::uint32_t>, 8> childTris;
    std::array<AABB, 8> childBoxes;
    if (split) {
      const Vec3 mid = box.Center();
      std::size_t most = 0;
      for (int c = 0; c < 8; ++c) {
        AABB cb;
        for (int k = 0; k < 3; ++k) {
          cb.min[k] = (c >> k) & 1 ? mid[k] : box.min[k];
          cb.max[k] = (c >> k) & 1 ? box.max[k] : mid[k];
        }
        childBoxes[c] = cb;
        for (std::uint32_t t : w.tris)
          if (cb.Overlaps(triBoxes[t])) childTris[c].push_back(t);
        most = std::max(most, childTris[c].size());
      }
      // No child is smaller than the parent: splitting cannot separate these triangles
      // (e.g. a fan around one vertex), so stop rather than replicate them.
      if (most == w.tris.size()) split = false;
    }
    if (!split) {
      Node& n = tree.nodes_[w.node];
      n.begin = static_cast<std::uint32_t>(tree.leafTriangles_.size());
      tree.leafTriangles_.insert(tree.leafTriangles_.end(), w.tris.begin(), w.tris.end());
      n.end = static_cast<std::uint32_t>(tree.leafTriangles_.size());
      continue;
    }
    const std::size_t first = tree.nodes_.size();
    tree.nodes_[w.node].firstChild = static_cast<std::int32_t>(first);
    for (int c = 0; c < 8; ++c) tree.nodes_.push_back(Node{childBoxes[c]});
    // Pushed in reverse so that children are processed in order (leaf ranges then follow
    // node order, which keeps the layout independent of anything but the input).
    for (int c = 7; c >= 0; --c) stack.push_back({first + c, w.depth + 1, std::move(childTris[c])});
  }
  tree.BuildPatches();
  return tree;
}

void TriangleOctree::BuildPatches() {
  // Each triangle is owned by the leaf that holds its centroid: descend by comparing with
  // the split points (children halve their parent at its centre).
  std::vector<std::vector<std::uint32_t>> owned(nodes_.size());
  for (std::uint32_t t = 0; t < triangles_.size(); ++t) {
    const Triangle& tri = triangles_[t];
    const Vec3 c = (positions_[tri[0]] + positions_[tri[1]] + positions_[tri[2]]) / 3.0;
    std::size_t ni = 0;
    while (nodes_[ni].firstChild >= 0) {
      const Vec3 mid = nodes_[ni].box.Center();
      int child = 0;
      for (int k = 0; k < 3; ++k)
        if (c[k] >= mid[k]) child |= 1 << k;
      ni = static_cast<std::size_t>(nodes_[ni].firstChild) + child;
    }
    owned[ni].push_back(t);
  }
  patches_.assign(nodes_.size(), Patch{});
  ownedTriangles_.clear();
  for (std::size_t ni = 0; ni < nodes_.size(); ++ni) {
    if (nodes_[ni].firstChild >= 0) continue;
    patches_[ni].ownBegin = static_cast<std::uint32_t>(ownedTriangles_.size());
    ownedTriangles_.insert(ownedTriangles_.end(), owned[ni].begin(), owned[ni].end());
    patches_[ni].ownEnd = static_cast<std::uint32_t>(ownedTriangles_.size());
  }
  // Bottom-up (children always have larger indices than their parent): a node's boundary
  // is the sum of its children's, with opposite edges cancelling.
  auto normalize = [](std::vector<BoundaryEdge>& edges) {
    std::sort(edges.begin(), edges.end(), [](const BoundaryEdge& a, const BoundaryEdge& b) {
      return a.lo != b.lo ? a.lo < b.lo : a.hi < b.hi;
    });
    std::size_t w = 0;
    for (std::size_t i = 0; i < edges.size();) {
      BoundaryEdge e = edges[i];
      std::size_t j = i + 1;
      for (; j < edges.size() && edges[j].lo == e.lo && edges[j].hi == e.hi; ++j)
        e.count += edges[j].count;
      if (e.count != 0) edges[w++] = e;
      i = j;
    }
    edges.resize(w);
  };
  for (std::size_t ni = nodes_.size(); ni-- > 0;) {
    Patch& patch = patches_[ni];
    std::vector<BoundaryEdge> edges;
    if (nodes_[ni].firstChild < 0) {
      for (std::uint32_t i = patch.ownBegin; i < patch.ownEnd; ++i) {
        const Triangle& tri = triangles_[ownedTriangles_[i]];
        for (int k = 0; k < 3; ++k) {
          const std::uint32_t a = tri[k], b = tri[(k + 1) % 3];
          patch.box.Extend(positions_[a]);
          if (a == b) continue;
          edges.push_back({std::min(a, b), std::max(a, b), a < b ? 1 : -1});
        }
      }
      patch.triangleCount = patch.ownEnd - patch.ownBegin;
    } else {
      for (int c = 0; c < 8; ++c) {
        const Patch& child = patches_[static_cast<std::size_t>(nodes_[ni].firstChild) + c];
        patch.box.Extend(child.box);
        patch.triangleCount += child.triangleCount;
        edges.insert(edges.end(), child.boundary.begin(), child.boundary.end());
      }
    }
    normalize(edges);
    patch.boundary = std::move(edges);
  }
}

std::size_t TriangleOctree::LeafCount() const {
  return static_cast<std::size_t>(
      std::count_if(nodes_.begin(), nodes_.end(), [](const Node& n) { return n.firstChild < 0; }));
}

std::vector<std::size_t> TriangleOctree::RayCandidates(const Vec3& origin, const Vec3& dir) const {
  std::vector<std::size_t> out;
  std::vector<std::size_t> stack{0};
  while (!stack.empty()) {
    const Node& n = nodes_[stack.back()];
    stack.pop_back();
    if (!RayMeetsBox(n.box, origin, dir)) continue;
    if (n.firstChild < 0) {
      for (std::uint32_t i = n.begin; i < n.end; ++i) out.push_back(leafTriangles_[i]);
    } else {
      for (int c = 0; c < 8; ++c) stack.push_back(static_cast<std::size_t>(n.firstChild) + c);
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<std::size_t> TriangleOctree::TrianglesOverlapping(const AABB& box) const {
  std::vector<std::size_t> out;
  std::vector<std::size_t> stack{0};
  while (!stack.empty()) {
    const Node& n = nodes_[stack.back()];
    stack.pop_back();
    if (!n.box.Overlaps(box)) continue;
    if (n.firstChild < 0) {
      for (std::uint32_t i = n.begin; i < n.end; ++i) {
        const Triangle& t = triangles_[leafTriangles_[i]];
        if (TriangleBox(positions_[t[0]], positions_[t[1]], positions_[t[2]]).Overlaps(box))
          out.push_back(leafTriangles_[i]);
      }
    } else {
      for (int c = 0; c < 8; ++c) stack.push_back(static_cast<std::size_t>(n.firstChild) + c);
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

TriangleOctree::RayHit TriangleOctree::IntersectRay(std::size_t t, const Vec3& o,
                                                    const Vec3& d) const {
  const Triangle& tri = triangles_[t];
  const Vec3 &a = positions_[tri[0]], &b = positions_[tri[1]], &c = positions_[tri[2]];
  const Vec3 e1 = b - a, e2 = c - a;
  const double l1 = glm::length(e1), l2 = glm::length(e2);
  if (l1 == 0.0 || l2 == 0.0) return RayHit::kMiss;  // degenerate: no area to cross
  const Vec3 pvec = glm::cross(d, e2);
  const double det = glm::dot(e1, pvec);
  const double scale = std::max(l1, l2);
  const Vec3 s = o - a;
  if (std::abs(det) <= 1e-12 * l1 * l2) {
    // The ray runs (nearly) in the triangle's plane. If it starts in that plane it may slide
    // along the triangle: count that as ambiguous; otherwise it cannot cross it.
    Vec3 n = glm::cross(e1, e2);
    double nl = glm::length(n);
    if (nl == 0.0) return RayHit::kMiss;
    return std::abs(glm::dot(n / nl, s)) <= 1e-9 * scale ? RayHit::kAmbiguous : RayHit::kMiss;
  }
  const double inv = 1.0 / det;
  const double u = glm::dot(s, pvec) * inv;
  const Vec3 q = glm::cross(s, e1);
  const double v = glm::dot(d, q) * inv;
  const double w = 1.0 - u - v;
  if (u < -kBaryTolerance || v < -kBaryTolerance || w < -kBaryTolerance) return RayHit::kMiss;
  const double tHit = glm::dot(e2, q) * inv;
  if (tHit < -1e-9 * scale) return RayHit::kMiss;
  if (tHit <= 1e-9 * scale) return RayHit::kAmbiguous;  // the origin is on the triangle
  if (u < kBaryTolerance || v < kBaryTolerance || w < kBaryTolerance) return RayHit::kAmbiguous;
  return RayHit::kHit;
}

ParityResult TriangleOctree::InsideByParity(const Vec3& p) const {
  ParityResult r;
  for (const auto& dv : kRayDirections) {
    const Vec3 dir = glm::normalize(Vec3(dv[0], dv[1], dv[2]));
    ++r.raysCast;
    bool clean = true;
    std::size_t crossings = 0;
    for (std::size_t t : RayCandidates(p, dir)) {
      RayHit h = IntersectRay(t, p, dir);
      if (h == RayHit::kAmbiguous) {
        clean = false;
        break;
      }
      if (h == RayHit::kHit) ++crossings;
    }
    if (clean) {
      r.inside = (crossings % 2) == 1;
      return r;
    }
  }
  r.fellBackToWinding = true;
  r.inside = InsideByWinding(p);
  return r;
}

double TriangleOctree::WindingNumberDirect(const Vec3& p) const {
  CompensatedSum s;
  for (const Triangle& t : triangles_)
    s.Add(TriangleSolidAngle(p, positions_[t[0]], positions_[t[1]], positions_[t[2]]));
  return s.Value() / (4.0 * kPi);
}

double TriangleOctree::WindingNumber(const Vec3& p) const {
  CompensatedSum s;
  // A patch box is only trusted when p is clearly outside it: the fan argument needs p
  // outside the convex hull of the patch and the fan.
  const double margin = 1e-9 * std::max(nodes_[0].box.Diagonal(), 1e-300);
  std::vector<std::size_t> stack{0};
  while (!stack.empty()) {
    const std::size_t ni = stack.back();
    stack.pop_back();
    const Patch& patch = patches_[ni];
    if (patch.triangleCount == 0) continue;
    const bool outside = BoxDistance2(patch.box, p) > margin * margin;
    if (outside && patch.boundary.size() < patch.triangleCount) {
      const Vec3 c = patch.box.Center();
      for (const BoundaryEdge& e : patch.boundary)
        s.Add(e.count * TriangleSolidAngle(p, c, positions_[e.lo], positions_[e.hi]));
      continue;
    }
    if (nodes_[ni].firstChild < 0) {
      for (std::uint32_t i = patch.ownBegin; i < patch.ownEnd; ++i) {
        const Triangle& t = triangles_[ownedTriangles_[i]];
        s.Add(TriangleSolidAngle(p, positions_[t[0]], positions_[t[1]], positions_[t[2]]));
      }
      continue;
    }
    for (int c = 7; c >= 0; --c)
      stack.push_back(static_cast<std::size_t>(nodes_[ni].firstChild) + c);
  }
  return s.Value() / (4.0 * kPi);
}

NearestTriangle TriangleOctree::Nearest(const Vec3& p) const {
  NearestTriangle best;
  double bestD2 = std::numeric_limits<double>::infinity();
  bool found = false;
  using Entry = std::pair<double, std::size_t>;  // (box distance^2, node); ties by node index
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  queue.push({BoxDistance2(nodes_[0].box, p), 0});
  while (!queue.empty()) {
    auto [d2, ni] = queue.top();
    queue.pop();
    // `>` and not `>=`: a node at exactly the best distance may hold a tie with a smaller
    // triangle index, which must win regardless of visiting order.
    if (found && d2 > bestD2) break;
    const Node& n = nodes_[ni];
    if (n.firstChild >= 0) {
      for (int c = 0; c < 8; ++c) {
        std::size_t ci = static_cast<std::size_t>(n.firstChild) + c;
        double cd = BoxDistance2(nodes_[ci].box, p);
        if (!found || cd <= bestD2) queue.push({cd, ci});
      }
      continue;
    }
    for (std::uint32_t i = n.begin; i < n.end; ++i) {
      const std::size_t t = leafTriangles_[i];
      const Triangle& tri = triangles_[t];
      Vec3 q =
          ClosestPointOnTriangle(p, positions_[tri[0]], positions_[tri[1]], positions_[tri[2]]);
      double dd = glm::dot(p - q, p - q);
      if (!found || dd < bestD2 || (dd == bestD2 && t < best.triangle)) {
        found = true;
        bestD2 = dd;
        best.triangle = t;
        best.point = q;
      }
    }
  }
  best.distance = std::sqrt(bestD2);
  return best;
}

}  // namespace coons::kernel
