#pragma once
// A memoized postorder walk of a CSG tree on an explicit stack (private to csg): trees
// deeper than any call stack allows cost no stack, and shared subtrees are visited once.

#include <unordered_map>
#include <utility>
#include <vector>

#include "coons/csg/node.h"

namespace coons::csg::detail {

/// Sets memo[n] = compute(*n, memo) for every distinct node reachable from `root` that `memo`
/// does not hold yet, children before their parents, so that `compute` can read the entries
/// of the node's (non-null) children.
template <typename T, typename Compute>
void MemoizePostorder(const Node* root, std::unordered_map<const Node*, T>& memo, Compute compute) {
  if (!root) return;
  std::vector<std::pair<const Node*, bool>> pending{{root, false}};
  while (!pending.empty()) {
    auto [n, childrenDone] = pending.back();
    if (memo.count(n)) {
      pending.pop_back();
      continue;
    }
    if (childrenDone) {
      pending.pop_back();
      T value = compute(*n, memo);
      memo.emplace(n, std::move(value));
      continue;
    }
    pending.back().second = true;
    for (const NodePtr& c : n->children())
      if (c && !memo.count(c.get())) pending.emplace_back(c.get(), false);
  }
}

}  // namespace coons::csg::detail
