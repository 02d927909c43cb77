#pragma once
// Progress of long CSG work (an evaluation, one boolean of many operands): how far it is and
// what runs now, as a small value passed to a callback. The library never prints; callers draw
// (apps/coons draws one line on a terminal).

#include <cstddef>
#include <functional>
#include <span>
#include <string>
#include <string_view>

namespace coons::csg {

/// Names of the phases the exact engine and Evaluate report (Progress::phase).
namespace phase {
inline constexpr std::string_view kSnapping = "snapping";          ///< near-coplanar snapping
inline constexpr std::string_view kCorefinement = "corefinement";  ///< CGAL corefinement
inline constexpr std::string_view kNefFallback = "Nef fallback";   ///< Nef polyhedra boolean
inline constexpr std::string_view kCoplanarMerging = "coplanar merging";
inline constexpr std::string_view kSliverRemoval = "sliver removal";
inline constexpr std::string_view kRounding = "rounding";  ///< exact points to doubles
inline constexpr std::string_view kRoundingRepair = "rounding repair";
inline constexpr std::string_view kChecks = "checks";  ///< validity checks of operands, result
inline constexpr std::string_view kLeaves = "leaves";  ///< tessellating primitives
}  // namespace phase

/// One progress report. Only valid during the callback (the views point into the reporter).
struct Progress {
  /// Fraction of the whole job done, in [0, 1]; never decreases across the reports of one job
  /// (one Evaluate, or one engine call when the engine reports to the caller directly). An
  /// estimate: each pairwise boolean of a reduction weighs by the size of its operands, each
  /// level of a reduction alike.
  double fraction = 0.0;
  /// The long operation running: "union", "intersection", "difference", "subtrahend union"
  /// (the union of a difference's subtrahends), "rounding" (Evaluate's last step) or empty.
  std::string_view task;
  /// Items of `task` done and in all: pairwise booleans of a reduction. 0 of 0: not counted.
  std::size_t done = 0;
  std::size_t total = 0;
  /// What the current item does: one of the names in coons::csg::phase, or empty.
  std::string_view phase;
  /// Evaluate only: nodes of the tree evaluated and in all (leaves and operations, counted
  /// as the tree is written: a subtree reached twice counts twice).
  std::size_t step = 0;
  std::size_t steps = 0;
  /// Evaluate only: the path from the root to the node being evaluated, e.g.
  /// {"union", "[1] difference"}; empty between nodes.
  std::span<const std::string> nodePath;
};

/// Receives progress reports. Called on the evaluating thread, at coarse granularity (phase
/// changes, pairwise booleans, about a thousandth of the job): cheap enough to call a clock,
/// too frequent to redraw every time (throttle in the caller). Must not throw. Results never
/// depend on whether a callback is set.
using ProgressCallback = std::function<void(const Progress&)>;

}  // namespace coons::csg
