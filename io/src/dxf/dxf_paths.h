#pragma once
// The line segments of a DXF file and how OpenSCAD 2021.01 joins them into paths (private).

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "coons/kernel/math.h"
#include "coons/kernel/region2.h"

namespace coons::io::dxf {

/// OpenSCAD's Grid2d at GRID_COARSE (1/1024): a point snaps to its grid cell, or to an
/// occupied neighbouring cell (3 x 3, the nearest by Manhattan distance) when its own is empty.
class SegmentSet {
 public:
  /// Adds a segment; its endpoints are snapped first. Coordinates must be finite and small
  /// enough that x * 1024 fits an int64 (the reader checks |x| <= 1e15).
  void Add(kernel::Vec2 a, kernel::Vec2 b);
  std::size_t size() const { return lines_.size(); }
  /// The paths DxfData extracts (open paths from free endpoints, then closed loops), closed
  /// paths oriented by its fixup_path_direction, open paths closed, vertices in the reversed
  /// order its toPolygon2d gives; outlines with fewer than 3 vertices are left out.
  kernel::Region2 ToRegion() const;

 private:
  struct Key {
    std::int64_t x, y;
    bool operator==(const Key&) const = default;
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const {
      return std::hash<std::int64_t>()(k.x) * 1000003u ^ std::hash<std::int64_t>()(k.y);
    }
  };
  std::uint32_t Align(kernel::Vec2 p);  // the cell index, created if new

  std::unordered_map<Key, std::uint32_t, KeyHash> cellIndex_;
  std::vector<Key> cellKeys_;
  std::vector<std::vector<std::uint32_t>> cellLines_;  // line indices, per endpoint
  struct Line {
    std::uint32_t cell[2];
  };
  std::vector<Line> lines_;
};

}  // namespace coons::io::dxf
