#include "coons/kernel/bsp_tree.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "coons/kernel/format.h"
#include "coons/kernel/mesh_measures.h"

namespace coons::kernel {
namespace {

bool LexLess(const Vec3& a, const Vec3& b) {
  if (a.x != b.x) return a.x < b.x;
  if (a.y != b.y) return a.y < b.y;
  return a.z < b.z;
}

enum Side : int { kCoplanar = 0, kFront = 1, kBack = 2, kSpanning = 3 };

}  // namespace

std::vector<BspPolygon> MeshToPolygons(const Mesh& mesh) {
  std::vector<BspPolygon> out;
  out.reserve(mesh.triangles.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const Triangle& tri = mesh.triangles[t];
    const Vec3 &a = mesh.positions[tri[0]], &b = mesh.positions[tri[1]],
               &c = mesh.positions[tri[2]];
    const Vec3 n = glm::cross(b - a, c - a);
    const double len = glm::length(n);
    if (!(len > 0.0) || !std::isfinite(len)) continue;
    BspPolygon p;
    p.vertices = {a, b, c};
    p.plane.normal = n / len;
    // The offset from the centroid averages the rounding of the three vertices.
    p.plane.offset = glm::dot(p.plane.normal, (a + b + c) / 3.0);
    p.sourceId = mesh.SourceId(t);
    p.sourceTriangle = static_cast<std::uint32_t>(t);
    out.push_back(std::move(p));
  }
  return out;
}

void SplitPolygon(BspPolygon polygon, const BspPlane& plane, double epsilon,
                  std::vector<BspPolygon>& coplanarFront, std::vector<BspPolygon>& coplanarBack,
                  std::vector<BspPolygon>& front, std::vector<BspPolygon>& back) {
  const std::size_t n = polygon.vertices.size();
  int polygonType = 0;
  // Most polygons are small: classify without allocating (this runs O(n^2) times).
  constexpr std::size_t kSmall = 32;
  int smallTypes[kSmall];
  std::vector<int> largeTypes(n > kSmall ? n : 0);
  int* types = n > kSmall ? largeTypes.data() : smallTypes;
  for (std::size_t i = 0; i < n; ++i) {
    const double d = plane.Distance(polygon.vertices[i]);
    types[i] = d < -epsilon ? kBack : d > epsilon ? kFront : kCoplanar;
    polygonType |= types[i];
  }
  switch (polygonType) {
    case kCoplanar:
      (glm::dot(plane.normal, polygon.plane.normal) > 0.0 ? coplanarFront : coplanarBack)
          .push_back(std::move(polygon));
      return;
    case kFront:
      front.push_back(std::move(polygon));
      return;
    case kBack:
      back.push_back(std::move(polygon));
      return;
    default:
      break;
  }
  BspPolygon f, b;
  f.plane = b.plane = polygon.plane;
  f.sourceId = b.sourceId = polygon.sourceId;
  f.sourceTriangle = b.sourceTriangle = polygon.sourceTriangle;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    const int ti = types[i], tj = types[j];
    const Vec3& vi = polygon.vertices[i];
    if (ti != kBack) f.vertices.push_back(vi);
    if (ti != kFront) b.vertices.push_back(vi);
    if ((ti | tj) == kSpanning) {
      // Interpolate from the lexicographically smaller endpoint, so the neighbour that
      // traverses this edge the other way computes the very same point.
      const bool forward = LexLess(vi, polygon.vertices[j]);
      const Vec3& p = forward ? vi : polygon.vertices[j];
      const Vec3& q = forward ? polygon.vertices[j] : vi;
      const double dp = plane.Distance(p), dq = plane.Distance(q);
      const double t = dp / (dp - dq);
      const Vec3 v = p + t * (q - p);
      f.vertices.push_back(v);
      b.vertices.push_back(v);
    }
  }
  if (f.vertices.size() >= 3) front.push_back(std::move(f));
  if (b.vertices.size() >= 3) back.push_back(std::move(b));
}

Result<BspTree> BspTree::Build(const Mesh& mesh, const BspOptions& options) {
  if (!std::isfinite(options.planeEpsilon) || !(options.planeEpsilon > 0.0) ||
      options.planeEpsilon > 1e-3)
    return MakeError(
        ErrorCode::kInvalidArgument,
        "bsp: planeEpsilon (" + FormatNumber(options.planeEpsilon) + ") must be in (0, 1e-3]");
  if (!mesh.IndicesValid())
    return MakeError(ErrorCode::kInvalidArgument,
                     "bsp: mesh has out-of-range triangle indices or a sourceIds size that does "
                     "not match the triangle count");
  for (std::size_t i = 0; i < mesh.positions.size(); ++i)
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(mesh.positions[i][k]))
        return MakeError(ErrorCode::kInvalidArgument, "bsp: vertex " + std::to_string(i) +
                                                          " has a non-finite coordinate (" +
                                                          FormatNumber(mesh.positions[i][k]) + ")");
  const double eps = options.planeEpsilon * std::max(Bounds(mesh).Diagonal(), 1e-300);
  return FromPolygons(MeshToPolygons(mesh), eps, options.splitCandidates);
}

Result<BspTree> BspTree::FromPolygons(std::vector<BspPolygon> polygons, double epsilon,
                                      int splitCandidates) {
  if (splitCandidates < 1 || splitCandidates > 64)
    return MakeError(
        ErrorCode::kInvalidArgument,
        "bsp: splitCandidates (" + std::to_string(splitCandidates) + ") must be in 1..64");
  if (!std::isfinite(epsilon) || !(epsilon > 0.0))
    return MakeError(ErrorCode::kInvalidArgument,
                     "bsp: epsilon (" + FormatNumber(epsilon) + ") must be finite and > 0");
  for (std::size_t i = 0; i < polygons.size(); ++i) {
    const BspPolygon& p = polygons[i];
    if (p.vertices.size() < 3)
      return MakeError(ErrorCode::kInvalidArgument, "bsp: polygon " + std::to_string(i) + " has " +
                                                        std::to_string(p.vertices.size()) +
                                                        " vertices (needs >= 3)");
    bool finite = std::isfinite(p.plane.offset);
    for (int k = 0; k < 3; ++k) finite = finite && std::isfinite(p.plane.normal[k]);
    for (const Vec3& v : p.vertices)
      for (int k = 0; k < 3; ++k) finite = finite && std::isfinite(v[k]);
    if (!finite)
      return MakeError(ErrorCode::kInvalidArgument,
                       "bsp: polygon " + std::to_string(i) + " has a non-finite coordinate");
  }
  BspTree tree;
  tree.epsilon_ = epsilon;
  tree.splitCandidates_ = splitCandidates;
  tree.Insert(std::move(polygons));
  return tree;
}

void BspTree::Insert(std::vector<BspPolygon> polygons) {
  std::vector<std::pair<std::size_t, std::vector<BspPolygon>>> stack;
  stack.emplace_back(0, std::move(polygons));
  while (!stack.empty()) {
    auto [ni, list] = std::move(stack.back());
    stack.pop_back();
    if (list.empty()) continue;
    if (!nodes_[ni].hasPlane) {
      nodes_[ni].plane = ChoosePlane(list);
      nodes_[ni].hasPlane = true;
    }
    std::vector<BspPolygon> front, back;
    const BspPlane plane = nodes_[ni].plane;
    for (BspPolygon& p : list)
      SplitPolygon(std::move(p), plane, epsilon_, nodes_[ni].polygons, nodes_[ni].polygons, front,
                   back);
    if (!front.empty()) {
      if (nodes_[ni].front < 0) {
        nodes_[ni].front = static_cast<std::int32_t>(nodes_.size());
        nodes_.emplace_back();
      }
      stack.emplace_back(static_cast<std::size_t>(nodes_[ni].front), std::move(front));
    }
    if (!back.empty()) {
      if (nodes_[ni].back < 0) {
        nodes_[ni].back = static_cast<std::int32_t>(nodes_.size());
        nodes_.emplace_back();
      }
      stack.emplace_back(static_cast<std::size_t>(nodes_[ni].back), std::move(back));
    }
  }
}

BspPlane BspTree::ChoosePlane(const std::vector<BspPolygon>& list) const {
  const std::size_t n = list.size();
  const std::size_t k = std::min<std::size_t>(static_cast<std::size_t>(splitCandidates_), n);
  if (k <= 1) return list.front().plane;
  const std::size_t samples = std::min<std::size_t>(n, 256);
  BspPlane best = list.front().plane;
  double bestScore = std::numeric_limits<double>::infinity();
  for (std::size_t c = 0; c < k; ++c) {
    const BspPlane& plane = list[c * n / k].plane;
    long cuts = 0, front = 0, back = 0;
    for (std::size_t si = 0; si < samples; ++si) {
      const BspPolygon& p = list[si * n / samples];
      bool f = false, b = false;
      for (const Vec3& v : p.vertices) {
        const double d = plane.Distance(v);
        f = f || d > epsilon_;
        b = b || d < -epsilon_;
      }
      cuts += f && b;
      front += f && !b;
      back += b && !f;
    }
    const double score = 8.0 * static_cast<double>(cuts) + std::abs(double(front - back));
    if (score < bestScore) {
      bestScore = score;
      best = plane;
    }
  }
  return best;
}

void BspTree::SetSolidBounds(const AABB& box) {
  solidBounds_ = box;
  boundsHoldComplement_ = false;
}

void BspTree::Invert() {
  boundsHoldComplement_ = !boundsHoldComplement_;
  for (Node& n : nodes_) {
    for (BspPolygon& p : n.polygons) {
      std::reverse(p.vertices.begin(), p.vertices.end());
      p.plane = p.plane.Flipped();
    }
    n.plane = n.plane.Flipped();
    std::swap(n.front, n.back);
  }
}

std::vector<BspPolygon> BspTree::Clip(std::vector<BspPolygon> polygons) const {
  if (!nodes_[0].hasPlane) return polygons;
  // Fragments remember the input polygon they came from. A polygon none of whose fragments
  // is dropped is returned whole: the planes of a tree extend beyond the solid, and keeping
  // the cuts they make in polygons that are entirely outside would only fragment the result.
  struct Item {
    BspPolygon polygon;
    std::size_t origin;
  };
  const std::size_t n = polygons.size();
  std::vector<std::vector<BspPolygon>> survivors(n);
  std::vector<bool> lost(n, false);
  std::vector<bool> decided(n, false);  // settled by the bounds declaration
  std::vector<std::pair<std::size_t, std::vector<Item>>> stack;
  {
    std::vector<Item> items;
    items.reserve(n);
    AABB grown = solidBounds_;
    if (!grown.Empty()) {
      grown.min -= Vec3(2.0 * epsilon_);
      grown.max += Vec3(2.0 * epsilon_);
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (!grown.Empty()) {
        AABB pb;
        for (const Vec3& v : polygons[i].vertices) pb.Extend(v);
        if (!pb.Overlaps(grown)) {
          decided[i] = true;
          lost[i] = boundsHoldComplement_;
          continue;
        }
      }
      items.push_back({polygons[i], i});
    }
    stack.emplace_back(0, std::move(items));
  }
  std::vector<BspPolygon> f, b;
  while (!stack.empty()) {
    auto [ni, list] = std::move(stack.back());
    stack.pop_back();
    const Node& node = nodes_[ni];
    std::vector<Item> front, back;
    for (Item& it : list) {
      f.clear();
      b.clear();
      SplitPolygon(std::move(it.polygon), node.plane, epsilon_, f, b, f, b);
      for (BspPolygon& p : f) front.push_back({std::move(p), it.origin});
      for (BspPolygon& p : b) back.push_back({std::move(p), it.origin});
    }
    if (node.front >= 0) {
      if (!front.empty())
        stack.emplace_back(static_cast<std::size_t>(node.front), std::move(front));
    } else {
      for (Item& it : front) survivors[it.origin].push_back(std::move(it.polygon));
    }
    // Behind a leaf is inside the solid: those parts are dropped.
    if (node.back >= 0) {
      if (!back.empty()) stack.emplace_back(static_cast<std::size_t>(node.back), std::move(back));
    } else {
      for (const Item& it : back) lost[it.origin] = true;
    }
  }
  std::vector<BspPolygon> out;
  for (std::size_t i = 0; i < n; ++i) {
    if (decided[i]) {
      if (!lost[i]) out.push_back(std::move(polygons[i]));
      continue;
    }
    if (survivors[i].empty()) continue;
    if (!lost[i]) {
      out.push_back(std::move(polygons[i]));
    } else {
      for (BspPolygon& p : survivors[i]) out.push_back(std::move(p));
    }
  }
  return out;
}

void BspTree::ClipTo(const BspTree& other) {
  for (Node& n : nodes_) n.polygons = other.Clip(std::move(n.polygons));
}

std::vector<std::size_t> BspTree::PolygonOffsets() const {
  std::vector<std::size_t> offsets(nodes_.size() + 1, 0);
  for (std::size_t i = 0; i < nodes_.size(); ++i)
    offsets[i + 1] = offsets[i] + nodes_[i].polygons.size();
  return offsets;
}

std::vector<BspPolygon> BspTree::Polygons() const {
  std::vector<BspPolygon> out;
  out.reserve(PolygonCount());
  for (const Node& n : nodes_) out.insert(out.end(), n.polygons.begin(), n.polygons.end());
  return out;
}

std::size_t BspTree::PolygonCount() const {
  std::size_t c = 0;
  for (const Node& n : nodes_) c += n.polygons.size();
  return c;
}

std::size_t BspTree::Depth() const {
  if (!nodes_[0].hasPlane) return 0;
  std::size_t depth = 0;
  std::vector<std::pair<std::int32_t, std::size_t>> stack{{0, 1}};
  while (!stack.empty()) {
    auto [ni, d] = stack.back();
    stack.pop_back();
    depth = std::max(depth, d);
    const Node& n = nodes_[static_cast<std::size_t>(ni)];
    if (n.front >= 0) stack.emplace_back(n.front, d + 1);
    if (n.back >= 0) stack.emplace_back(n.back, d + 1);
  }
  return depth;
}

std::vector<std::size_t> BspTree::BackToFront(const Vec3& eye) const {
  std::vector<std::size_t> order;
  if (!nodes_[0].hasPlane) return order;
  const std::vector<std::size_t> offsets = PolygonOffsets();
  order.reserve(offsets.back());
  // Entries: (node, emit). emit == false expands the node; emit == true outputs its polygons.
  std::vector<std::pair<std::int32_t, bool>> stack{{0, false}};
  while (!stack.empty()) {
    auto [ni, emit] = stack.back();
    stack.pop_back();
    if (ni < 0) continue;
    const Node& n = nodes_[static_cast<std::size_t>(ni)];
    if (emit) {
      for (std::size_t k = 0; k < n.polygons.size(); ++k) order.push_back(offsets[ni] + k);
      continue;
    }
    // The side away from the eye is drawn first; pushed last so it is popped first.
    const bool eyeInFront = n.plane.Distance(eye) > 0.0;
    const std::int32_t nearSide = eyeInFront ? n.front : n.back;
    const std::int32_t farSide = eyeInFront ? n.back : n.front;
    stack.emplace_back(nearSide, false);
    stack.emplace_back(ni, true);
    stack.emplace_back(farSide, false);
  }
  return order;
}

Mesh BspTree::BackToFrontMesh(const Vec3& eye) const {
  Mesh mesh;
  const std::vector<BspPolygon> all = Polygons();
  for (std::size_t idx : BackToFront(eye)) {
    const BspPolygon& p = all[idx];
    const auto base = static_cast<std::uint32_t>(mesh.positions.size());
    mesh.positions.insert(mesh.positions.end(), p.vertices.begin(), p.vertices.end());
    for (std::uint32_t k = 1; k + 1 < p.vertices.size(); ++k) {
      mesh.triangles.push_back({base, base + k, base + k + 1});
      mesh.sourceIds.push_back(p.sourceId);
    }
  }
  return mesh;
}

}  // namespace coons::kernel
