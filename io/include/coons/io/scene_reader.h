#pragma once
// Reading scene files into an immutable CSG tree.
//
// The language accepted today is OpenSCAD's flat subset (what `openscad -o x.csg` writes):
// calls of built-in modules with literal arguments (numbers, booleans, strings, vectors,
// undef, inf, nan, and constant arithmetic on them), nested with { } blocks, the modifiers
// `* % # !`, and $fn/$fa/$fs as arguments (inherited by the children of a call that sets
// them). Modules: cube, sphere, cylinder, polyhedron, translate, rotate, scale, mirror,
// multmatrix, union, difference, intersection, group, render, color, import (OBJ/STL/OFF,
// relative to the scene file), and the Coons extension torus(r1, r2).

#include <cstddef>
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
/// operator inside it one more). The parser recurses once per level; deeper input gets a
/// located kParse error ("deep.csg:10001:1: nesting deeper than 10000 levels"), never a stack
/// overflow. Equal to csg::kMaxTreeDepth: a statement at level L is a node at depth L, so
/// every tree the reader builds can be evaluated.
inline constexpr std::size_t kMaxNestingDepth = csg::kMaxTreeDepth;

/// Bounds of the scene reader.
struct SceneReadOptions {
  /// Limits of the meshes that import() reads.
  MeshReadOptions import;
};

/// A parsed scene: the tree (the implicit union of the top-level statements, or the `!`
/// subtree) and the warnings a reader of OpenSCAD files would expect (e.g. an unknown
/// argument name, which OpenSCAD ignores).
struct Scene {
  csg::NodePtr root;
  std::vector<Error> warnings;
  /// Camera, lights, materials (indexed by the leaves' csg::SourceInfo::material) and
  /// background the scene sets.
  SceneSettings settings;
};

/// Parses scene text. `fileName` is used in locations.
/// Errors: kParse with file:line:col for syntax errors (e.g. a missing parenthesis) and
/// unknown modules; kInvalidArgument with file:line:col for an argument of the wrong type or
/// an invalid value (e.g. "sphere radius must be finite and >= 0 (got -2.5)");
/// kUnsupported for OpenSCAD modules Coons does not implement yet; kParse for nesting deeper
/// than kMaxNestingDepth; errors of import()ed meshes as ReadMesh gives them.
Result<Scene> ParseScene(const std::string& text, const std::string& fileName,
                         const SceneReadOptions& options = {});

/// Reads and parses a file (.scad or .csg). Errors: kIo if unreadable, else as ParseScene.
Result<Scene> ReadScene(const std::string& path, const SceneReadOptions& options = {});

}  // namespace coons::io
