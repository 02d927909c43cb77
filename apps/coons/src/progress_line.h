#pragma once
// The one place the CLI draws progress: one line on stderr, redrawn in place.

#include <chrono>
#include <cstddef>
#include <string>
#include <string_view>

namespace coons::app {

/// When to draw progress (the --progress option of every subcommand that reads a model).
enum class ProgressMode {
  kAuto,    ///< Only when stderr is a terminal, and only for work that runs past a delay.
  kAlways,  ///< Whatever stderr is (a pipe or file gets the \r-separated redraws), at once.
  kNever,   ///< Never.
};

/// One line of progress on stderr: "coons: LABEL  NN%  DETAIL", redrawn in place (carriage
/// return, then the text, then clear to end of line; spaces where the terminal is dumb or
/// stderr is no terminal), cut to a terminal's width so that it never wraps. Redraws at most
/// 10 times a second; in kAuto mode draws only on a terminal and only once the delay since
/// construction (0.5 s) has passed, so that quick work shows nothing. The environment
/// variable COONS_PROGRESS_DELAY_MS, if set to a number, replaces that delay (tests set 0).
/// Clear() erases the line (before other output to stderr, and at the end: the destructor
/// calls it). Not thread-safe: one thread at a time (callers serialise).
class ProgressLine {
 public:
  explicit ProgressLine(ProgressMode mode);
  ~ProgressLine();
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  /// Whether anything is ever drawn (checked first by callers that build text).
  bool enabled() const { return enabled_; }
  /// Whether a redraw is due now (enabled, past the delay, 100 ms since the last one): callers
  /// build the detail text only then.
  bool Due() const;
  /// Draws `label`, `fraction` (in [0, 1], shown as a percentage) and `detail`, if due.
  void Update(std::string_view label, double fraction, std::string_view detail = {});
  /// Erases the line if it is shown. The delay keeps running from construction.
  void Clear();

 private:
  using Clock = std::chrono::steady_clock;
  void Write(const std::string& text);

  bool enabled_ = false;
  bool ansi_ = false;       // a terminal that understands "clear to end of line"
  std::size_t width_ = 80;  // columns; 0: unlimited
  Clock::time_point start_;
  Clock::duration delay_{};
  Clock::time_point last_{};
  bool drawn_ = false;
  std::size_t shownLength_ = 0;
};

}  // namespace coons::app
