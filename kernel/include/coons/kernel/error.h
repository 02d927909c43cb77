#pragma once
// Error values returned across the Coons API boundary.

#include <optional>
#include <string>
#include <vector>

namespace coons {

/// Broad category of a failure; `apps/` maps these to exit codes.
enum class ErrorCode {
  kInvalidArgument,  ///< A value violates a documented precondition (bad input).
  kParse,            ///< A scene or mesh file is malformed (bad input).
  kIo,               ///< A file could not be read or written.
  kGeometry,         ///< Input geometry violates a rule, e.g. an operand is not closed.
  kUnsupported,      ///< A valid request that Coons does not implement.
  kLimitExceeded,    ///< The input is over a size limit (bad input).
  kInternal,         ///< A bug or an unexpected failure inside Coons.
};

/// Human-readable name of an error code, e.g. "invalid argument".
const char* ToString(ErrorCode code);

/// A position in a source file. Line and column are 1-based; 0 means unknown.
struct FileLoc {
  std::string file;
  int line = 0;
  int column = 0;

  /// "file:line:col", omitting the parts that are unknown.
  std::string ToString() const;
  bool operator==(const FileLoc&) const = default;
};

/// An error: a code, a message, and optionally where it happened, both in a source file
/// and as the path of CSG nodes from the root to the offending node.
class Error {
 public:
  Error(ErrorCode code, std::string message) : code_(code), message_(std::move(message)) {}

  ErrorCode code() const { return code_; }
  const std::string& message() const { return message_; }
  const std::optional<FileLoc>& loc() const { return loc_; }
  /// Node path from the root, outermost first, e.g. {"difference", "[1] sphere"}.
  const std::vector<std::string>& nodePath() const { return nodePath_; }

  /// Returns a copy located at `loc` (keeps an existing location: the innermost wins).
  Error At(const FileLoc& loc) const&;
  Error At(const FileLoc& loc) &&;
  /// Returns a copy whose node path has `component` prepended (callers add their own
  /// node as the error travels up the tree).
  Error WithParent(std::string component) &&;

  /// "file:line:col: message (node: a/b/c)"; the parts that are unknown are left out.
  std::string ToString() const;

 private:
  ErrorCode code_;
  std::string message_;
  std::optional<FileLoc> loc_;
  std::vector<std::string> nodePath_;
};

}  // namespace coons
