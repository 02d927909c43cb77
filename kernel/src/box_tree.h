#pragma once
// A bounding-volume hierarchy over boxes for overlap queries (private to kernel): the broad
// phase of the self-intersection search. Boxes are held in single precision, rounded
// outwards, so the tree reports every pair of overlapping boxes and possibly a few pairs
// that are closer than a float's rounding step; exact tests decide the pairs anyway.
#include <cstdint>
#include <utility>
#include <vector>

#include "coons/kernel/aabb.h"

namespace coons::kernel::internal {

class BoxTree {
 public:
  /// Builds the hierarchy: the boxes in Morton order of their centres, split recursively where
  /// the codes' leading bits change.
  explicit BoxTree(const std::vector<AABB>& boxes);

  /// Replaces `hits` with the indices (into the constructor's boxes) of every box that may
  /// share a point with `query` (every one that does, closed boxes), in increasing order.
  void Query(const AABB& query, std::vector<std::uint32_t>& hits) const;

  /// Calls visit(i, j) once for every unordered pair of distinct boxes that may share a
  /// point (every pair that does), i and j indices into the constructor's boxes, in an order
  /// that depends on the boxes only. Descends the tree against itself, cheaper than a query
  /// per box.
  template <class Visit>
  void ForEachOverlappingPair(Visit&& visit) const;

  std::size_t Size() const { return order_.size(); }

 private:
  struct Box {
    float min[3], max[3];
  };
  struct Node {
    Box box;
    std::uint32_t begin = 0, end = 0;  // range of order_ below this node
    std::uint32_t right = 0;           // index of the right child; 0 for a leaf (left = +1)
  };
  static Box Outward(const AABB& b);
  static void Extend(Box& a, const Box& b);
  static bool Overlap(const Box& a, const Box& b) {
    return a.min[0] <= b.max[0] && b.min[0] <= a.max[0] && a.min[1] <= b.max[1] &&
           b.min[1] <= a.max[1] && a.min[2] <= b.max[2] && b.min[2] <= a.max[2];
  }
  void Build(const std::vector<std::pair<std::uint64_t, std::uint32_t>>& keyed, std::uint32_t begin,
             std::uint32_t end);

  std::vector<std::uint32_t> order_;  // box indices, grouped by leaf
  std::vector<Box> leafBoxes_;        // the boxes in order_'s order
  std::vector<Node> nodes_;
};

template <class Visit>
void BoxTree::ForEachOverlappingPair(Visit&& visit) const {
  if (nodes_.empty()) return;
  // Pairs of nodes whose boxes may overlap; (n, n) stands for the pairs within node n.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pending{{0, 0}};
  while (!pending.empty()) {
    const auto [a, b] = pending.back();
    pending.pop_back();
    const Node& na = nodes_[a];
    const Node& nb = nodes_[b];
    if (a == b) {
      if (na.right == 0) {
        for (std::uint32_t k = na.begin; k < na.end; ++k)
          for (std::uint32_t l = k + 1; l < na.end; ++l)
            if (Overlap(leafBoxes_[k], leafBoxes_[l])) visit(order_[k], order_[l]);
      } else {
        pending.emplace_back(a + 1, na.right);
        pending.emplace_back(na.right, na.right);
        pending.emplace_back(a + 1, a + 1);
      }
      continue;
    }
    if (!Overlap(na.box, nb.box)) continue;
    if (na.right == 0 && nb.right == 0) {
      for (std::uint32_t k = na.begin; k < na.end; ++k)
        for (std::uint32_t l = nb.begin; l < nb.end; ++l)
          if (Overlap(leafBoxes_[k], leafBoxes_[l])) visit(order_[k], order_[l]);
    } else if (nb.right == 0 || (na.right != 0 && na.end - na.begin >= nb.end - nb.begin)) {
      pending.emplace_back(na.right, b);
      pending.emplace_back(a + 1, b);
    } else {
      pending.emplace_back(a, nb.right);
      pending.emplace_back(a, b + 1);
    }
  }
}

}  // namespace coons::kernel::internal
