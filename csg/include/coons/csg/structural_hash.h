#pragma once
// Structural identity of CSG subtrees, for caching evaluated subtrees.

#include <cstdint>
#include <unordered_map>

#include "coons/csg/node.h"

namespace coons::csg {

/// A 64-bit hash of a subtree's structure: node kinds, every parameter (doubles bit for bit),
/// transforms, colours, mesh contents and children, in order. Source locations do not take
/// part, so the same subtree written twice hashes the same.
std::uint64_t StructuralHash(const NodePtr& node);
/// The same, remembering every subtree's hash in `memo` (keyed by node identity; the caller
/// keeps the nodes alive while it uses the memo), so hashing every node of a tree is linear.
std::uint64_t StructuralHash(const NodePtr& node,
                             std::unordered_map<const Node*, std::uint64_t>& memo);

/// True when the two subtrees have the same structure (as StructuralHash sees it). Shared
/// nodes compare in O(1).
bool StructurallyEqual(const NodePtr& a, const NodePtr& b);

}  // namespace coons::csg
