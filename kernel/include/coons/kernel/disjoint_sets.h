#pragma once
// Disjoint sets (union-find) over the indices 0..n-1.

#include <cstddef>
#include <cstdint>
#include <numeric>
#include <vector>

namespace coons::kernel {

/// Union-find with path halving. Which element becomes a set's root is defined (see Join), so
/// callers that use roots as representatives get the same answer on every run.
class DisjointSets {
 public:
  /// `n` singleton sets {0}, ..., {n-1}.
  explicit DisjointSets(std::size_t n) : parent_(n) {
    std::iota(parent_.begin(), parent_.end(), 0u);
  }

  std::size_t size() const { return parent_.size(); }

  /// Back to `n` singleton sets, reusing the storage (for a loop of small problems).
  void Reset(std::size_t n) {
    parent_.resize(n);
    std::iota(parent_.begin(), parent_.end(), 0u);
  }

  /// The root of `x`'s set. Precondition: x < size().
  std::uint32_t Find(std::uint32_t x) {
    while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
    return x;
  }

  /// Joins the sets of `a` and `b`; the root of `a`'s set stays the root.
  /// Precondition: a, b < size().
  void Join(std::uint32_t a, std::uint32_t b) {
    const std::uint32_t ra = Find(a), rb = Find(b);
    if (ra != rb) parent_[rb] = ra;
  }

  /// Every element's root, indexed by element.
  std::vector<std::uint32_t> Roots() {
    std::vector<std::uint32_t> roots(parent_.size());
    for (std::uint32_t i = 0; i < roots.size(); ++i) roots[i] = Find(i);
    return roots;
  }

 private:
  std::vector<std::uint32_t> parent_;
};

}  // namespace coons::kernel
