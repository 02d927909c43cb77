#pragma once
// The progress of one Evaluate (coons/csg/progress.h): the tree's work as weights, so that
// the fraction grows with the work done rather than with the nodes visited. Private to csg.

#include <cstddef>
#include <string>
#include <unordered_map>
#include <vector>

#include "coons/csg/node.h"
#include "coons/csg/progress.h"
#include "progress_reporter.h"

namespace coons::csg::detail {

/// Weights: a pairwise boolean weighs 1 (an operation of k operands k - 1), a leaf kLeaf,
/// rounding the result kFinish times the tree's weight (at least kFinish). Rough shares of
/// the time on boolean-heavy scenes (on the Menger sponge of level 3 the fraction stays within
/// about 10 points of the share of the time elapsed); only the fraction depends on them.
class EvaluationProgress {
 public:
  static constexpr double kLeaf = 0.02;
  static constexpr double kFinish = 0.05;

  /// `steps`: the nodes of the tree as written (Progress::steps). Computes nothing when
  /// `callback` is empty.
  EvaluationProgress(const NodePtr& root, const ProgressCallback& callback, std::size_t steps);

  bool enabled() const { return reporter_.enabled(); }
  /// `node` is evaluated, the `step`th node: its own work, or, for a cache hit, its subtree's.
  void NodeDone(const Node& node, bool cacheHit, std::size_t step,
                const std::vector<std::string>& path);
  /// The share of the fraction of `node`'s own work (its boolean), at `path`.
  ProgressRange NodeRange(const Node& node, const std::vector<std::string>& path);
  /// Phase `name` of the node at `path`, at the current fraction.
  void Phase(std::string_view name, const std::vector<std::string>& path);
  /// The slice of the fraction for rounding the result (task "rounding"); the tree is done.
  ProgressRange Finish();

 private:
  double Own(const Node& node) const;
  double Subtree(const Node& node) const;
  ProgressRange Current(double width);

  ProgressReporter reporter_;
  std::unordered_map<const Node*, double> subtree_;
  double tree_ = 0.0;
  double total_ = 1.0;
  double done_ = 0.0;
};

}  // namespace coons::csg::detail
