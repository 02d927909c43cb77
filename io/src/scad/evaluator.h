#pragma once
// The evaluator of the OpenSCAD scene language (private to io): a Program to an instance
// tree, the scene settings and the diagnostics log.
//
// Scopes follow OpenSCAD: lexical for variables (a scope's assignments are evaluated in
// order, the last assignment of a name having taken the first one's place at parse time),
// dynamic for $-variables (looked up along the chain of active calls), module and function
// definitions visible in their whole scope. Tail calls of user functions run in a loop.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "ast.h"
#include "builtins.h"
#include "coons/kernel/result.h"
#include "diagnostics.h"
#include "instance.h"

namespace coons::io::scad {

/// Documented bounds of an evaluation; each gives a located error, never a crash.
struct EvalLimits {
  /// Deepest nesting of user function and module calls ("Recursion detected calling
  /// function 'f'").
  std::size_t maxRecursionDepth = 100000;
  /// Most iterations of one chain of tail calls (an endless tail recursion is reported as
  /// recursion, as OpenSCAD does).
  std::size_t maxTailCalls = 10000000;
  /// Most elements of one list (comprehension, range expansion).
  std::size_t maxListElements = std::size_t{1} << 25;
  /// Most iterations of one C-style for ("For loop counter exceeded limit").
  std::size_t maxForIterations = 1000000;
  /// Stack bytes the evaluation may use before a recursion is reported (the evaluator runs
  /// on kernel::RunWithLargeStack's 512 MiB stack). AddressSanitizer builds stop at 48 MiB:
  /// their frames are several times larger, and ASan cannot unwind an exception thrown from
  /// more than 64 MiB deep without false reports (google/sanitizers#189).
#if defined(__SANITIZE_ADDRESS__)
  std::size_t maxStackBytes = std::size_t{48} << 20;
#else
  std::size_t maxStackBytes = std::size_t{400} << 20;
#endif
};

struct EvalOptions {
  EvalLimits limits;
  bool preview = false;                   ///< $preview
  bool traceUserModuleParameters = true;  ///< "call of 'm(a = 1)'" trace lines
  double time = 0.0;                      ///< $t
  std::uint64_t randomSeed = 0;
};

struct EvalOutput {
  /// The tree's top-level instances (or the single `!` instance) and whether a `!` chose it.
  std::vector<InstancePtr> top;
  bool rootModifier = false;
  SceneSettings settings;
};

/// Evaluates `program`. Echo lines, warnings, and (on failure) the ERROR line and its TRACE
/// lines go to `diag` in order. Errors: the first evaluation error (a failed assert, a limit,
/// a built-in's error), located, after which evaluation stops as OpenSCAD's does.
Result<EvalOutput> Evaluate(const Program& program, const EvalOptions& options, Diagnostics& diag,
                            InstanceBuilder& builder);

}  // namespace coons::io::scad
