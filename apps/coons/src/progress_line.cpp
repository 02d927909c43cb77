#include "progress_line.h"

#include <sys/ioctl.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace coons::app {
namespace {

constexpr auto kInterval = std::chrono::milliseconds(100);
constexpr auto kDelay = std::chrono::milliseconds(500);

// The delay of kAuto mode: COONS_PROGRESS_DELAY_MS if it is a number of milliseconds.
std::chrono::steady_clock::duration AutoDelay() {
  const char* env = std::getenv("COONS_PROGRESS_DELAY_MS");
  if (!env || !*env) return kDelay;
  char* end = nullptr;
  const long ms = std::strtol(env, &end, 10);
  if (*end != '\0' || ms < 0) return kDelay;
  return std::chrono::milliseconds(ms);
}

}  // namespace

ProgressLine::ProgressLine(ProgressMode mode) : start_(Clock::now()) {
  const bool terminal = ::isatty(STDERR_FILENO) != 0;
  enabled_ = mode == ProgressMode::kAlways || (mode == ProgressMode::kAuto && terminal);
  if (!enabled_) return;
  delay_ = mode == ProgressMode::kAuto ? AutoDelay() : Clock::duration::zero();
  const char* term = std::getenv("TERM");
  ansi_ = terminal && !(term && std::strcmp(term, "dumb") == 0);
  winsize ws{};
  if (!terminal)
    width_ = 0;  // nothing wraps in a file
  else if (::ioctl(STDERR_FILENO, TIOCGWINSZ, &ws) == 0 && ws.ws_col > 0)
    width_ = ws.ws_col;
}

ProgressLine::~ProgressLine() { Clear(); }

bool ProgressLine::Due() const {
  if (!enabled_) return false;
  const Clock::time_point now = Clock::now();
  return now - start_ >= delay_ && (!drawn_ || now - last_ >= kInterval);
}

void ProgressLine::Update(std::string_view label, double fraction, std::string_view detail) {
  if (!Due()) return;
  last_ = Clock::now();
  if (!(fraction >= 0.0)) fraction = 0.0;  // NaN too
  if (fraction > 1.0) fraction = 1.0;
  char percent[8];
  std::snprintf(percent, sizeof percent, "%3d%%", static_cast<int>(fraction * 100.0));
  std::string text = "coons: ";
  text.append(label).append(" ").append(percent);
  if (!detail.empty()) text.append("  ").append(detail);
  // The last column stays free: writing into it makes some terminals wrap.
  if (width_ > 1 && text.size() > width_ - 1) text.resize(width_ - 1);
  Write(text);
}

void ProgressLine::Clear() {
  if (!drawn_) return;
  const std::string out = ansi_ ? "\r\x1b[K" : "\r" + std::string(shownLength_, ' ') + "\r";
  std::fwrite(out.data(), 1, out.size(), stderr);
  std::fflush(stderr);
  drawn_ = false;
  shownLength_ = 0;
}

void ProgressLine::Write(const std::string& text) {
  std::string out = "\r" + text;
  if (ansi_) {
    out += "\x1b[K";
  } else if (text.size() < shownLength_) {
    out.append(shownLength_ - text.size(), ' ');
  }
  std::fwrite(out.data(), 1, out.size(), stderr);
  std::fflush(stderr);
  drawn_ = true;
  shownLength_ = text.size();
}

}  // namespace coons::app
