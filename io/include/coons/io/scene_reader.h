#pragma once
// Reading scene files: OpenSCAD's language, evaluated into an immutable CSG tree.
//
// The language is OpenSCAD's (development branch): values (numbers, booleans, strings,
// vectors, ranges, undef, function literals), all operators with OpenSCAD's precedence,
// variables with OpenSCAD's scoping (lexical, the last assignment of a name in a scope wins
// and takes the first one's place; $-variables dynamic), modules and functions (hoisted,
// recursive, tail calls eliminated), children(), if/else, for, intersection_for, let, echo,
// assert, list comprehensions, include<> and use<>, the modifiers % # ! *, OpenSCAD's built-in
// functions and modules, and the scene extensions camera(), light(), material() and
// background(). A .csg file is a .scad file.

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "coons/csg/node.h"
#include "coons/csg/tree_limits.h"
#include "coons/io/mesh_readers.h"
#include "coons/io/scene_settings.h"
#include "coons/kernel/error.h"
#include "coons/kernel/result.h"

namespace coons::io {

/// The deepest nesting a scene may have, counted apart for statements (a top-level
/// statement is level 1, a statement in its children or block level 2, ...) and for the
/// expressions of one statement (an argument is level 1, each parenthesis, bracket or unary
/// operator inside it one more). Deeper input gets a located kParse error
/// ("deep.csg:10001:1: nesting deeper than 10000 levels"), never a stack overflow. Equal to
/// csg::kMaxTreeDepth: a statement at level L is a node at depth L.
inline constexpr std::size_t kMaxNestingDepth = csg::kMaxTreeDepth;

/// Bounds of the evaluation. Each gives a located error (evaluation stops, as OpenSCAD's
/// does), never a crash, a hang or memory exhaustion.
struct SceneLimits {
  /// Deepest nesting of user function and module calls: "Recursion detected calling
  /// function 'f'". Tail calls do not nest.
  std::size_t maxRecursionDepth = 100000;
  /// Most iterations of one chain of tail calls (an endless tail recursion is reported as
  /// recursion).
  std::size_t maxTailCalls = 10000000;
  /// Most elements of one list built by a comprehension (2^25).
  std::size_t maxListElements = std::size_t{1} << 25;
  /// Most iterations of one C-style for: "For loop counter exceeded limit".
  std::size_t maxForIterations = 1000000;
  /// Most files read through include<> and use<>.
  std::size_t maxFiles = 1000;
};

/// Options of the scene reader.
struct SceneReadOptions {
  /// Limits of the meshes that import() reads.
  MeshReadOptions import;
  /// -D name=value assignments, applied after the file as OpenSCAD's -D does (the value is an
  /// expression; the last assignment of a name wins, without a warning).
  std::vector<std::string> defines;
  /// -I / --library-path folders, searched for include<> and use<> after the including
  /// file's folder and before OPENSCADPATH and OpenSCAD's default library folders.
  std::vector<std::string> libraryPaths;
  SceneLimits limits;
  /// How messages name the main file; empty: as given (`fileName` or `path`).
  std::string displayName;
  /// Build the CSG tree (Scene::root). Off for `coons dump` and `coons echo`, which need
  /// only the evaluated instance tree and the log (modules without geometry yet are then
  /// no error).
  bool buildCsg = true;
  /// $preview's value.
  bool preview = false;
  /// Whether an error's trace names the user modules it passes through with their arguments
  /// ("call of 'm(angle = 270)'"), as OpenSCAD's --trace-usermodule-parameters does.
  bool traceUserModuleParameters = true;
};

/// One line of the evaluation's log, in order: echo() output, warnings, deprecations, the
/// error that stopped the evaluation and its trace.
struct SceneDiagnostic {
  enum class Kind { kEcho, kWarning, kDeprecated, kError, kTrace };
  Kind kind = Kind::kEcho;
  /// For kEcho the text after "ECHO: "; otherwise the message without its location.
  std::string message;
  FileLoc loc;  ///< unknown (line 0) for echo lines
};

class SceneTree;  // the evaluated instance tree and the parsed sources (opaque)

/// A read scene.
struct Scene {
  /// The CSG tree (the implicit union of the top-level statements, or the `!` subtree);
  /// null when SceneReadOptions::buildCsg is off.
  csg::NodePtr root;
  /// The warnings (and deprecations) of the log, as located Errors.
  std::vector<Error> warnings;
  /// The whole log in order.
  std::vector<SceneDiagnostic> log;
  /// Camera, lights, materials (indexed by the leaves' csg::SourceInfo::material),
  /// background and $vp* the scene set.
  SceneSettings settings;
  std::shared_ptr<const SceneTree> tree;

  /// The evaluated tree as `openscad -o x.csg` writes it.
  std::string DumpCsg() const;
  /// The text of line `loc.line` of the file `loc.file` names (without the newline); empty
  /// when unknown.
  std::string SourceLine(const FileLoc& loc) const;
};

/// The outcome of reading a scene with the log kept also on failure (`coons echo` writes
/// the log so far when an assert fails).
struct SceneReport {
  std::optional<Scene> scene;  ///< set on success
  std::optional<Error> error;  ///< set on failure
  std::vector<SceneDiagnostic> log;
  std::shared_ptr<const SceneTree> tree;  ///< the sources, for SourceLine, when parsed
  std::string SourceLine(const FileLoc& loc) const;
};

/// Parses and evaluates scene text. `fileName` is used in locations and to resolve
/// include<>, use<> and import() relative to its folder.
/// Errors: kParse with file:line:col for syntax errors and nesting deeper than
/// kMaxNestingDepth; kInvalidArgument with file:line:col for a failed assert or an invalid
/// argument of a built-in (e.g. "sphere radius must be finite and >= 0 (got -2.5)");
/// kLimitExceeded for the SceneLimits; kUnsupported (buildCsg only) for modules whose
/// geometry Coons does not have yet; errors of import()ed meshes as ReadMesh gives them.
Result<Scene> ParseScene(const std::string& text, const std::string& fileName,
                         const SceneReadOptions& options = {});

/// Reads and parses a file (.scad or .csg). Errors: kIo if unreadable, else as ParseScene.
Result<Scene> ReadScene(const std::string& path, const SceneReadOptions& options = {});

/// As ParseScene / ReadScene, with the log kept on failure.
SceneReport EvaluateScene(const std::string& text, const std::string& fileName,
                          const SceneReadOptions& options = {});
SceneReport EvaluateSceneFile(const std::string& path, const SceneReadOptions& options = {});

/// A log line as OpenSCAD writes it to .echo files: "ECHO: ...", "WARNING: ... in file
/// a.scad, line 3", "ERROR: ...", "TRACE: ...", "DEPRECATED: ...".
std::string FormatOpenScadLine(const SceneDiagnostic& d);

}  // namespace coons::io
