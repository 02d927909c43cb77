#pragma once
// Clipper's integer grid as OpenSCAD 2021.01 uses it (private to csg): regions to Clipper
// paths and back. See docs/geometry-2d.md for the grid's scale, rounding and range.

#include <cmath>
#include <polyclipping/clipper.hpp>
#include <string>
#include <string_view>

#include "coons/kernel/region2.h"
#include "coons/kernel/result.h"

namespace coons::csg::detail {

/// Grid points per unit (OpenSCAD's CLIPPER_SCALE, 2^16).
inline constexpr double kClipperScale = 65536.0;

/// The largest |coordinate| (in units) the grid holds: Clipper's hiRange / kClipperScale.
inline double ClipperRangeLimit() {
  // hiRange (2^62 - 1) rounds to the double 2^62; a coordinate strictly below
  // 2^62 / scale truncates to at most hiRange.
  return static_cast<double>(ClipperLib::hiRange) / kClipperScale;
}

/// One coordinate on the grid: truncated toward zero, as OpenSCAD's conversion does.
/// Precondition: finite and |v| < ClipperRangeLimit() (see ToClipperPaths).
inline ClipperLib::cInt ToGrid(double v) {
  return static_cast<ClipperLib::cInt>(v * kClipperScale);
}
inline double FromGrid(ClipperLib::cInt v) { return static_cast<double>(v) / kClipperScale; }

/// Whether both coordinates of `p` are finite and within the grid's range.
inline bool OnGrid(const kernel::Vec2& p) {
  const double limit = ClipperRangeLimit();
  return std::fabs(p.x) < limit && std::fabs(p.y) < limit;  // false for NaN too
}

/// The kInvalidArgument error for a point that is not OnGrid, naming `what` (e.g.
/// "outline 2 vertex 5") and the coordinate.
Error GridError(const kernel::Vec2& p, std::string_view what);

/// The outlines of `region` as grid paths, each outline's orientation kept.
/// Errors: CheckGridPoint's, naming the outline and vertex.
Result<ClipperLib::Paths> ToClipperPaths(const kernel::Region2& region);

/// The region of a Clipper result tree, as OpenSCAD's toPolygon2d reads it: every contour in
/// tree order, cleaned (ClipperLib::CleanPolygon, default distance), contours left with fewer
/// than 3 points dropped. Clipper gives outer contours counter-clockwise and holes clockwise,
/// so the region is sanitized.
kernel::Region2 FromPolyTree(const ClipperLib::PolyTree& tree);

/// Runs `run` (which calls Clipper), turning an exception from Clipper into an error naming
/// `operation`: kInvalidArgument for its range check (a point an operation made, e.g. a long
/// mitre, beyond the grid), kInternal for anything else.
template <typename F>
Status GuardClipper(std::string_view operation, F&& run) {
  try {
    run();
  } catch (const std::exception& e) {
    const std::string what = e.what();
    if (what.find("outside allowed range") != std::string::npos)
      return MakeError(
          ErrorCode::kInvalidArgument,
          std::string(operation) + ": a point beyond the 2D grid's range (" + what + ")");
    return MakeError(ErrorCode::kInternal, std::string(operation) + ": Clipper failed: " + what);
  } catch (...) {
    return MakeError(ErrorCode::kInternal, std::string(operation) + ": Clipper failed");
  }
  return {};
}

}  // namespace coons::csg::detail
