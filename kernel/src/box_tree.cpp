#include "box_tree.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

namespace coons::kernel::internal {
namespace {

constexpr std::uint32_t kLeafSize = 4;
// Each split on a code bit lengthens the common prefix of a range (at most 63 times), a split
// in the middle halves it (at most 32 times): no path is longer.
constexpr int kMaxDepth = 63 + 32;

// The low 21 bits of v spread to every third bit.
std::uint64_t SpreadBits(std::uint32_t v) {
  std::uint64_t x = v & 0x1fffff;
  x = (x | x << 32) & 0x1f00000000ffffULL;
  x = (x | x << 16) & 0x1f0000ff0000ffULL;
  x = (x | x << 8) & 0x100f00f00f00f00fULL;
  x = (x | x << 4) & 0x10c30c30c30c30c3ULL;
  x = (x | x << 2) & 0x1249249249249249ULL;
  return x;
}

// The neighbouring float below f (f not NaN), by its bits.
float NextDown(float f) {
  if (f == 0.0f) return -std::numeric_limits<float>::denorm_min();
  const auto bits = std::bit_cast<std::uint32_t>(f);
  return std::bit_cast<float>(f > 0.0f ? bits - 1 : bits + 1);
}

// The largest float <= x and the smallest float >= x.
float Down(double x) {
  const float f = static_cast<float>(x);
  return static_cast<double>(f) > x ? NextDown(f) : f;
}

float Up(double x) { return -Down(-x); }

}  // namespace

BoxTree::Box BoxTree::Outward(const AABB& b) {
  return {{Down(b.min.x), Down(b.min.y), Down(b.min.z)}, {Up(b.max.x), Up(b.max.y), Up(b.max.z)}};
}

void BoxTree::Extend(Box& a, const Box& b) {
  for (int k = 0; k < 3; ++k) {
    a.min[k] = std::min(a.min[k], b.min[k]);
    a.max[k] = std::max(a.max[k], b.max[k]);
  }
}

BoxTree::BoxTree(const std::vector<AABB>& boxes) {
  if (boxes.empty()) return;
  // Boxes in the Morton (Z-curve) order of their centres, quantized to 21 bits per axis in
  // the bounds of all centres: consecutive runs are compact, so halving the sequence
  // recursively gives a tree without a selection per level. Ties in the code are broken by
  // index: the order depends on the boxes only.
  AABB centres;
  for (const AABB& b : boxes) centres.Extend(b.min + b.max);
  const Vec3 size = centres.max - centres.min;
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed(boxes.size());
  for (std::uint32_t i = 0; i < keyed.size(); ++i) {
    const Vec3 c = boxes[i].min + boxes[i].max;
    std::uint64_t code = 0;
    for (int k = 0; k < 3; ++k) {
      const double t = size[k] > 0.0 ? (c[k] - centres.min[k]) / size[k] : 0.0;
      const double q = t >= 0.0 ? std::min(t, 1.0) : 0.0;  // NaN (from a NaN or infinite box) to 0
      code |= SpreadBits(static_cast<std::uint32_t>(q * 2097151.0)) << k;
    }
    keyed[i] = {code, i};
  }
  std::sort(keyed.begin(), keyed.end());
  order_.reserve(keyed.size());
  leafBoxes_.reserve(keyed.size());
  for (const auto& [code, i] : keyed) {
    order_.push_back(i);
    leafBoxes_.push_back(Outward(boxes[i]));
  }
  nodes_.reserve(2 * boxes.size());  // at most 2n - 1 nodes; reserving touches no memory
  Build(keyed, 0, static_cast<std::uint32_t>(order_.size()));
}

void BoxTree::Build(const std::vector<std::pair<std::uint64_t, std::uint32_t>>& keyed,
                    std::uint32_t begin, std::uint32_t end) {
  const std::uint32_t self = static_cast<std::uint32_t>(nodes_.size());
  nodes_.push_back({});
  nodes_[self].begin = begin;
  nodes_[self].end = end;
  if (end - begin <= kLeafSize) {
    Box box = leafBoxes_[begin];
    for (std::uint32_t k = begin + 1; k < end; ++k) Extend(box, leafBoxes_[k]);
    nodes_[self].box = box;
    return;
  }
  // Split where the highest bit in which the range's codes differ changes (a spatial split
  // of the Z-curve cell); in the middle when the codes are all equal.
  std::uint32_t mid = begin + (end - begin) / 2;
  const std::uint64_t first = keyed[begin].first, last = keyed[end - 1].first;
  if (first != last) {
    const int common = std::countl_zero(first ^ last);
    std::uint32_t lo = begin, hi = end - 1;  // keyed[lo] shares the prefix, keyed[hi] not
    while (hi - lo > 1) {
      const std::uint32_t m = lo + (hi - lo) / 2;
      (std::countl_zero(first ^ keyed[m].first) > common ? lo : hi) = m;
    }
    mid = hi;
  }
  Build(keyed, begin, mid);
  nodes_[self].right = static_cast<std::uint32_t>(nodes_.size());
  Build(keyed, mid, end);
  Box box = nodes_[self + 1].box;
  Extend(box, nodes_[nodes_[self].right].box);
  nodes_[self].box = box;
}

void BoxTree::Query(const AABB& query, std::vector<std::uint32_t>& hits) const {
  hits.clear();
  if (nodes_.empty()) return;
  const Box q = Outward(query);
  std::uint32_t stack[kMaxDepth + 2];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const std::uint32_t n = stack[--top];
    const Node& node = nodes_[n];
    if (!Overlap(node.box, q)) continue;
    if (node.right == 0) {
      for (std::uint32_t k = node.begin; k < node.end; ++k)
        if (Overlap(leafBoxes_[k], q)) hits.push_back(order_[k]);
      continue;
    }
    stack[top++] = node.right;
    stack[top++] = n + 1;
  }
  std::sort(hits.begin(), hits.end());
}

}  // namespace coons::kernel::internal
