#pragma once
// Merging points that are exactly equal, for readers whose formats repeat vertices per
// primitive or object (glTF, 3MF).

#include <bit>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "coons/kernel/math.h"

namespace coons::io::detail {

class PointWelder {
 public:
  /// The index of `p` in `positions`, appending it the first time (-0 and +0 are one point).
  std::uint32_t Add(kernel::Vec3 p, std::vector<kernel::Vec3>& positions) {
    p += kernel::Vec3(0.0);  // -0 + 0 = +0
    auto [it, inserted] = index_.emplace(p, static_cast<std::uint32_t>(positions.size()));
    if (inserted) positions.push_back(p);
    return it->second;
  }

 private:
  struct Hash {
    std::size_t operator()(const kernel::Vec3& v) const {
      std::uint64_t h = 0;
      for (double d : {v.x, v.y, v.z})
        h = (h ^ std::bit_cast<std::uint64_t>(d)) * 0x9E3779B97F4A7C15ull;
      return static_cast<std::size_t>(h ^ (h >> 29));
    }
  };
  std::unordered_map<kernel::Vec3, std::uint32_t, Hash> index_;
};

}  // namespace coons::io::detail
