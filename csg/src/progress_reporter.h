#pragma once
// Reporting one job's progress (coons/csg/progress.h) from nested parts of the work: the
// job's reporter keeps the fraction monotone and the reports coarse, and each part of the work
// reports into its own slice of the fraction without knowing where the slice lies. Private to
// csg.

#include <cstddef>
#include <string_view>

#include "coons/csg/progress.h"

namespace coons::csg::detail {

/// The reports of one job to one callback (which may be empty: then nothing is reported and
/// nothing is computed for it). Fractions never decrease. A report that changes neither the
/// task, its count nor the phase, and moves the fraction by less than a thousandth, is dropped.
class ProgressReporter {
 public:
  /// `callback` must outlive the reporter.
  explicit ProgressReporter(const ProgressCallback& callback) : callback_(callback) {}
  ProgressReporter(const ProgressReporter&) = delete;
  ProgressReporter& operator=(const ProgressReporter&) = delete;

  bool enabled() const { return static_cast<bool>(callback_); }
  /// The next report's fields; Report sets `fraction`.
  Progress& state() { return state_; }
  void Report(double fraction);

 private:
  const ProgressCallback& callback_;
  Progress state_;
  bool reported_ = false;
  double lastFraction_ = 0.0;
  std::string_view lastTask_, lastPhase_;
  std::size_t lastDone_ = 0;
};

/// A slice [lo, hi] of a job's fraction: the work of one part of the job. A default-made
/// range (or one of a disabled reporter) reports nothing. Cheap to copy.
class ProgressRange {
 public:
  ProgressRange() = default;
  explicit ProgressRange(ProgressReporter& reporter)
      : reporter_(reporter.enabled() ? &reporter : nullptr) {}

  bool enabled() const { return reporter_ != nullptr; }
  /// The slice [a, b] of this range, a and b as fractions of it (0 <= a <= b <= 1).
  ProgressRange Part(double a, double b) const;
  /// `at` (a fraction of this range) reached.
  void At(double at) const;
  /// Phase `name` starts at `at`.
  void Phase(std::string_view name, double at = 0.0) const;
  /// Task `name` has `done` of `total` items done at `at`.
  void Task(std::string_view name, std::size_t done, std::size_t total, double at = 0.0) const;
  /// A report of a sub-job (an engine call) that ran with its own fractions, mapped into this
  /// range: its task, count and phase, and its fraction as a fraction of this range.
  void Forward(const Progress& p) const;

 private:
  ProgressRange(ProgressReporter* r, double lo, double hi) : reporter_(r), lo_(lo), hi_(hi) {}
  double Map(double at) const { return lo_ + (hi_ - lo_) * at; }

  ProgressReporter* reporter_ = nullptr;
  double lo_ = 0.0;
  double hi_ = 1.0;
};

/// A callback that forwards a sub-job's reports (an engine call's) into `range`, its task
/// replaced by `task` when that is not empty. Empty when `range` is disabled, so that the
/// sub-job computes nothing for progress.
ProgressCallback ForwardTo(const ProgressRange& range, std::string_view task = {});

/// Reports a counted loop of `total` steps into `range` every 1/`reports` of it, at the
/// cost of an increment and a comparison per step.
class StepCounter {
 public:
  StepCounter() = default;
  StepCounter(const ProgressRange& range, std::size_t total, std::size_t reports = 32)
      : range_(range), total_(total), every_(total / reports + 1), next_(every_) {}
  void Step() {
    if (++done_ < next_) return;
    next_ += every_;
    if (range_.enabled() && total_ > 0) range_.At(static_cast<double>(done_) / total_);
  }

 private:
  ProgressRange range_;
  std::size_t total_ = 0;
  std::size_t every_ = 1;
  std::size_t next_ = 1;
  std::size_t done_ = 0;
};

}  // namespace coons::csg::detail
