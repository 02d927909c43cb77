#include "coons/csg/tree_limits.h"

#include <algorithm>
#include <sstream>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "coons/kernel/overloaded.h"
#include "coons/tessellate/primitives.h"
#include "node_path.h"
#include "postorder.h"

namespace coons::csg {
namespace {

// What the limits need to know of a subtree.
struct Extent {
  std::size_t height = 0;         // nodes on the longest path down to a leaf, this one included
  std::uint64_t triangles = 0;    // all leaves, saturated
  std::uint64_t largestLeaf = 0;  // the leaf with the most triangles
};

std::uint64_t SaturatingAdd(std::uint64_t a, std::uint64_t b) {
  return a > UINT64_MAX - b ? UINT64_MAX : a + b;
}

template <typename Spec>
std::uint64_t SpecTriangles(const Spec& s) {
  if (!tessellate::Validate(s).ok()) return 0;
  return tessellate::EstimateMeshSize(s).triangles;
}

std::uint64_t LeafTriangles(const Node& node) {
  return std::visit(Overloaded{[](const MeshLeaf& m) -> std::uint64_t {
                                 return m.mesh ? m.mesh->TriangleCount() : 0;
                               },
                               [](const TransformNode&) -> std::uint64_t { return 0; },
                               [](const BooleanNode&) -> std::uint64_t { return 0; },
                               [](const ColorNode&) -> std::uint64_t { return 0; },
                               [](const ShapeLeaf&) -> std::uint64_t { return 0; },
                               [](const auto& spec) -> std::uint64_t {
                                 if constexpr (requires { spec.children; }) {
                                   // Operations whose output size depends on evaluated children
                                   // (extrusions, hulls, ...) check their own bound when they run.
                                   return 0;
                                 } else {
                                   return SpecTriangles(spec);
                                 }
                               }},
                    node.kind());
}

// The extent of one node from its children's.
Extent ExtentOf(const Node& n, const std::unordered_map<const Node*, Extent>& memo) {
  Extent e;
  if (n.IsLeaf()) e.triangles = e.largestLeaf = LeafTriangles(n);
  for (const NodePtr& c : n.children()) {
    if (!c) continue;
    const Extent& ce = memo.at(c.get());
    e.height = std::max(e.height, ce.height);
    e.triangles = SaturatingAdd(e.triangles, ce.triangles);
    e.largestLeaf = std::max(e.largestLeaf, ce.largestLeaf);
  }
  ++e.height;
  return e;
}

// The extent of every distinct node below `root` (the tree may be deeper than the call stack
// allows; shared subtrees are measured once).
std::unordered_map<const Node*, Extent> Extents(const NodePtr& root) {
  std::unordered_map<const Node*, Extent> memo;
  detail::MemoizePostorder(root.get(), memo, ExtentOf);
  return memo;
}

std::string Num(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

std::string FragmentText(double r, const tessellate::Fragments& f) {
  if (f.fn > 0.0) return "$fn=" + Num(f.fn);
  return "r=" + Num(r) + ", $fa=" + Num(f.fa) + ", $fs=" + Num(f.fs);
}

// "sphere with 100000 fragments ($fn=100000)", naming what made the leaf big.
std::string DescribeLeaf(const Node& node) {
  using tessellate::FragmentCount;
  auto circle = [](const char* what, double r, const tessellate::Fragments& f) {
    return std::string(what) + " with " + std::to_string(FragmentCount(r, f)) + " fragments (" +
           FragmentText(r, f) + ")";
  };
  return std::visit(
      Overloaded{
          [&](const tessellate::SphereSpec& s) { return circle("sphere", s.radius, s.fragments); },
          [&](const tessellate::CylinderSpec& s) {
            return circle("cylinder", std::max(s.r1, s.r2), s.fragments);
          },
          [&](const tessellate::TorusSpec& s) {
            const double outer = s.majorRadius + s.minorRadius;
            return "torus with " + std::to_string(FragmentCount(outer, s.fragments)) + " x " +
                   std::to_string(FragmentCount(s.minorRadius, s.fragments)) + " fragments (" +
                   FragmentText(outer, s.fragments) + ")";
          },
          [&](const tessellate::PolyhedronSpec& s) {
            return "polyhedron with " + std::to_string(s.faces.size()) + " faces";
          },
          [&](const MeshLeaf& m) { return "mesh '" + m.name + "'"; },
          [&](const auto&) { return node.Name(); }},
      node.kind());
}

}  // namespace

std::size_t TreeDepth(const NodePtr& root) {
  if (!root) return 0;
  return Extents(root).at(root.get()).height - 1;
}

std::uint64_t EstimateTriangles(const NodePtr& root) {
  if (!root) return 0;
  return Extents(root).at(root.get()).triangles;
}

Status CheckTreeLimits(const NodePtr& root, std::uint64_t maxTriangles) {
  if (!root) return {};
  const std::unordered_map<const Node*, Extent> extents = Extents(root);
  const Extent& all = extents.at(root.get());
  if (all.height > kMaxTreeDepth + 1) {
    // Walk down the longest path to the first node past the limit. The node path is left
    // out: it would list ten thousand nodes.
    const Node* n = root.get();
    for (std::size_t depth = 0; depth <= kMaxTreeDepth; ++depth) {
      const std::size_t below = extents.at(n).height - 1;
      for (const NodePtr& c : n->children())
        if (c && extents.at(c.get()).height == below) {
          n = c.get();
          break;
        }
    }
    Error e =
        MakeError(ErrorCode::kInvalidArgument,
                  "CSG tree nesting deeper than " + std::to_string(kMaxTreeDepth) + " levels (a " +
                      n->Name() + " at depth " + std::to_string(kMaxTreeDepth + 1) + ")");
    return std::move(e).At(n->loc());
  }
  if (maxTriangles == 0) return {};
  const std::string over = ", over the limit of " + std::to_string(maxTriangles);
  if (all.largestLeaf > maxTriangles) {
    // Walk down to the largest leaf, recording the path as Evaluate labels it.
    std::vector<std::string> path{root->Name()};
    const Node* n = root.get();
    while (!n->IsLeaf()) {
      const auto& children = n->children();
      for (std::size_t i = 0; i < children.size(); ++i)
        if (children[i] && extents.at(children[i].get()).largestLeaf == all.largestLeaf) {
          n = children[i].get();
          path.push_back(detail::ChildLabel(i, *n));
          break;
        }
    }
    Error e = MakeError(ErrorCode::kLimitExceeded, DescribeLeaf(*n) + " would have " +
                                                       std::to_string(all.largestLeaf) +
                                                       " triangles" + over)
                  .At(n->loc());
    for (auto it = path.rbegin(); it != path.rend(); ++it) e = std::move(e).WithParent(*it);
    return e;
  }
  if (all.triangles > maxTriangles) {
    return MakeError(ErrorCode::kLimitExceeded,
                     "the tree's leaves would have " +
                         (all.triangles == UINT64_MAX ? std::string("more than 2^64")
                                                      : std::to_string(all.triangles)) +
                         " triangles in all" + over)
        .At(root->loc())
        .WithParent(root->Name());
  }
  return {};
}

}  // namespace coons::csg
