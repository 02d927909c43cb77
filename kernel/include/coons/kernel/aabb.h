#pragma once
// Axis-aligned bounding box in double precision.

#include <algorithm>
#include <cmath>
#include <limits>

#include "coons/kernel/math.h"

namespace coons::kernel {

/// An axis-aligned box. A default-constructed box is empty (min > max) and absorbs any point.
struct AABB {
  Vec3 min{std::numeric_limits<double>::infinity()};
  Vec3 max{-std::numeric_limits<double>::infinity()};

  /// True if no point has been added.
  bool Empty() const { return min.x > max.x || min.y > max.y || min.z > max.z; }
  /// Grows the box to contain `p`.
  void Extend(const Vec3& p) {
    min = glm::min(min, p);
    max = glm::max(max, p);
  }
  /// Grows the box to contain `b`.
  void Extend(const AABB& b) {
    if (!b.Empty()) {
      Extend(b.min);
      Extend(b.max);
    }
  }
  /// max - min; zero for an empty box.
  Vec3 Size() const { return Empty() ? Vec3(0.0) : max - min; }
  Vec3 Center() const { return Empty() ? Vec3(0.0) : 0.5 * (min + max); }
  /// Length of the diagonal; zero for an empty box.
  double Diagonal() const { return glm::length(Size()); }
  /// The size a relative tolerance is taken of: the larger of the diagonal and the largest
  /// absolute coordinate (a small part far from the origin has coordinates whose rounding
  /// steps exceed its own size). Zero for an empty box.
  double ToleranceScale() const {
    if (Empty()) return 0.0;
    double far = 0.0;
    for (int i = 0; i < 3; ++i) far = std::max({far, std::abs(min[i]), std::abs(max[i])});
    return std::max(far, Diagonal());
  }
  /// True if the boxes share at least one point (closed intervals).
  bool Overlaps(const AABB& o) const {
    return !Empty() && !o.Empty() && min.x <= o.max.x && o.min.x <= max.x && min.y <= o.max.y &&
           o.min.y <= max.y && min.z <= o.max.z && o.min.z <= max.z;
  }
  bool Contains(const Vec3& p) const {
    return p.x >= min.x && p.x <= max.x && p.y >= min.y && p.y <= max.y && p.z >= min.z &&
           p.z <= max.z;
  }
};

}  // namespace coons::kernel
