#include "evaluation_progress.h"

#include <algorithm>
#include <utility>

namespace coons::csg::detail {

EvaluationProgress::EvaluationProgress(const NodePtr& root, const ProgressCallback& callback,
                                       std::size_t steps)
    : reporter_(callback) {
  reporter_.state().steps = steps;
  if (!enabled() || !root) return;
  // Subtree weights, post-order with an explicit stack (trees may be deep); a node reached
  // twice counts twice, as evaluation visits it (a second visit is a cache hit).
  std::vector<std::pair<const Node*, bool>> stack{{root.get(), false}};
  while (!stack.empty()) {
    auto [node, expanded] = stack.back();
    stack.pop_back();
    if (subtree_.count(node)) continue;
    if (!expanded) {
      stack.push_back({node, true});
      for (const NodePtr& c : node->children())
        if (!subtree_.count(c.get())) stack.push_back({c.get(), false});
      continue;
    }
    double w = Own(*node);
    for (const NodePtr& c : node->children()) w += subtree_.at(c.get());
    subtree_.emplace(node, w);
  }
  tree_ = subtree_.at(root.get());
  total_ = tree_ + kFinish * std::max(tree_, 1.0);
}

double EvaluationProgress::Own(const Node& node) const {
  const std::size_t n = node.children().size();
  return n == 0 ? kLeaf : static_cast<double>(n - 1);
}

double EvaluationProgress::Subtree(const Node& node) const {
  auto it = subtree_.find(&node);
  return it == subtree_.end() ? Own(node) : it->second;
}

ProgressRange EvaluationProgress::Current(double width) {
  return ProgressRange(reporter_).Part(done_ / total_, std::min((done_ + width) / total_, 1.0));
}

void EvaluationProgress::NodeDone(const Node& node, bool cacheHit, std::size_t step,
                                  const std::vector<std::string>& path) {
  if (!enabled()) return;
  done_ = std::min(done_ + (cacheHit ? Subtree(node) : Own(node)), tree_);
  Progress& s = reporter_.state();
  s.step = step;
  s.nodePath = path;
  s.task = {};
  s.done = s.total = 0;
  s.phase = node.children().empty() ? phase::kLeaves : std::string_view();
  Current(0.0).At(0.0);
}

ProgressRange EvaluationProgress::NodeRange(const Node& node,
                                            const std::vector<std::string>& path) {
  if (!enabled()) return {};
  reporter_.state().nodePath = path;
  return Current(Own(node));
}

void EvaluationProgress::Phase(std::string_view name, const std::vector<std::string>& path) {
  if (!enabled()) return;
  reporter_.state().nodePath = path;
  Current(0.0).Phase(name);
}

ProgressRange EvaluationProgress::Finish() {
  if (!enabled()) return {};
  done_ = tree_;
  reporter_.state().nodePath = {};
  ProgressRange range = Current(total_ - tree_);
  range.Task("rounding", 0, 0);
  return range;
}

}  // namespace coons::csg::detail
