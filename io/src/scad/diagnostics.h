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

/// The sink every part of the evaluator reports into. Appending is linear in the total size;
/// after `maxWarnings` warnings further ones are counted, not stored (the count is reported).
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
  void Add(Diagnostic d) { items_.push_back(std::move(d)); }

  const std::vector<Diagnostic>& items() const { return items_; }
  std::vector<Diagnostic> Take() { return std::move(items_); }

 private:
  std::vector<Diagnostic> items_;
};

}  // namespace coons::io::scad
