#include "progress_reporter.h"

#include <algorithm>

namespace coons::csg::detail {

// A thousandth of the job: a smooth bar without a callback per step of a hot loop.
constexpr double kMinStep = 1e-3;

void ProgressReporter::Report(double fraction) {
  if (!callback_) return;
  state_.fraction = std::max(state_.fraction, std::clamp(fraction, 0.0, 1.0));
  const bool news = !reported_ || state_.task != lastTask_ || state_.done != lastDone_ ||
                    state_.phase != lastPhase_ || state_.fraction >= lastFraction_ + kMinStep ||
                    (state_.fraction == 1.0 && lastFraction_ < 1.0);
  if (!news) return;
  reported_ = true;
  lastFraction_ = state_.fraction;
  lastTask_ = state_.task;
  lastDone_ = state_.done;
  lastPhase_ = state_.phase;
  callback_(state_);
}

ProgressRange ProgressRange::Part(double a, double b) const {
  return ProgressRange(reporter_, Map(a), Map(b));
}

void ProgressRange::At(double at) const {
  if (reporter_) reporter_->Report(Map(at));
}

void ProgressRange::Phase(std::string_view name, double at) const {
  if (!reporter_) return;
  reporter_->state().phase = name;
  reporter_->Report(Map(at));
}

void ProgressRange::Task(std::string_view name, std::size_t done, std::size_t total,
                         double at) const {
  if (!reporter_) return;
  Progress& s = reporter_->state();
  s.task = name;
  s.done = done;
  s.total = total;
  reporter_->Report(Map(at));
}

void ProgressRange::Forward(const Progress& p) const {
  if (!reporter_) return;
  Progress& s = reporter_->state();
  s.task = p.task;
  s.done = p.done;
  s.total = p.total;
  s.phase = p.phase;
  reporter_->Report(Map(p.fraction));
}

ProgressCallback ForwardTo(const ProgressRange& range, std::string_view task) {
  if (!range.enabled()) return {};
  return [range, task](const Progress& p) {
    if (task.empty()) return range.Forward(p);
    Progress q = p;
    q.task = task;
    range.Forward(q);
  };
}

}  // namespace coons::csg::detail
