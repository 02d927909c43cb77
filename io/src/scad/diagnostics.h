#pragma once
// What an evaluation says as it goes: echo lines, warnings, errors and traces, in order
// (private to io). The CLI prints them two ways: `coons echo` as OpenSCAD writes its .echo
// files ("WARNING: ... in file a.scad, line 3"), the other subcommands on stderr in Coons'
// form ("a.scad:3:7: warning: ...", the source line and a caret).

#include <cstddef>
#include <string>
#include <vector>

#include "coons/kernel/error.h"

namespace coons::io::scad {

struct Diagnostic {
  enum class Kind { kEcho, kWarning, kDeprecated, kError, kTrace };
  Kind kind = Kind::kEcho;
  /// For kEcho the text after "ECHO: "; otherwise the message without its location.
  std::string message;
  /// Where it was raised (unknown for echo lines that OpenSCAD prints without a place).
  FileLoc loc;
};

/// The sink every part of the evaluator reports into. Appending is linear in the total size.
/// As OpenSCAD does, a warning, error or trace line equal (same kind, text, file and line) to
/// each of the five such lines before it is dropped (echo and deprecation lines in between do
/// not count): a warning repeated in a loop is printed five times, and the log stays small.
class Diagnostics {
 public:
  void Echo(std::string text) { Add({Diagnostic::Kind::kEcho, std::move(text), {}}); }
  void Warning(std::string message, FileLoc loc) {
    Add({Diagnostic::Kind::kWarning, std::move(message), std::move(loc)});
  }
  void Deprecated(std::string message, FileLoc loc) {
    Add({Diagnostic::Kind::kDeprecated, std::move(message), std::move(loc)});
  }
  void ErrorLine(std::string message, FileLoc loc) {
    Add({Diagnostic::Kind::kError, std::move(message), std::move(loc)});
  }
  void Trace(std::string message, FileLoc loc) {
    Add({Diagnostic::Kind::kTrace, std::move(message), std::move(loc)});
  }
  void Add(Diagnostic d) {
    if (Repeats(d)) {
      ++suppressed_;
      return;
    }
    items_.push_back(std::move(d));
  }

  const std::vector<Diagnostic>& items() const { return items_; }
  std::vector<Diagnostic> Take() { return std::move(items_); }
  /// How many lines were dropped as repeats.
  std::size_t suppressed() const { return suppressed_; }

 private:
  static constexpr std::size_t kMaxRepeats = 5;

  // Whether `d` is the sixth (or later) equal line in a row; records it otherwise.
  bool Repeats(const Diagnostic& d) {
    using Kind = Diagnostic::Kind;
    if (d.kind != Kind::kWarning && d.kind != Kind::kError && d.kind != Kind::kTrace) return false;
    const auto same = [&d](const Diagnostic& r) {
      return r.kind == d.kind && r.loc.line == d.loc.line && r.message == d.message &&
             r.loc.file == d.loc.file;
    };
    std::size_t run = 0;
    while (run < recent_.size() && same(recent_[recent_.size() - 1 - run])) ++run;
    if (run == kMaxRepeats) return true;
    if (recent_.size() == kMaxRepeats) recent_.erase(recent_.begin());
    recent_.push_back(d);
    return false;
  }

  std::vector<Diagnostic> items_;
  std::vector<Diagnostic> recent_;  ///< the last kMaxRepeats warning/error/trace lines
  std::size_t suppressed_ = 0;
};

}  // namespace coons::io::scad
