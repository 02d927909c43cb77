#pragma once
// The instance tree: what evaluating a scene produces, before geometry (private to io).
//
// One Instance per module instantiation that OpenSCAD keeps in its node tree: primitives,
// transforms (as multmatrix), booleans, color, render, group (user modules, for, if, echo and
// the implicit union), 2D shapes and extrusions. `coons dump` prints it in OpenSCAD's .csg
// format; ToCsg turns it into the immutable csg::Node tree. Instances are immutable and
// shared: the InstanceBuilder interns equal instances, so a tree of repeated subtrees is built
// once per distinct subtree.

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "coons/csg/node.h"
#include "coons/io/scene_settings.h"
#include "coons/kernel/error.h"
#include "coons/kernel/result.h"

namespace coons::io::scad {

using io::SceneSettings;

struct Instance;
using InstancePtr = std::shared_ptr<const Instance>;

/// How a `%` or `#` modifier marks an instance (`*` drops it, `!` makes it the root; both are
/// handled by the evaluator).
struct Modifiers {
  bool background = false;  ///< % : shown in previews, left out of the geometry
  bool highlight = false;   ///< # : part of the geometry, highlighted in previews
  bool operator==(const Modifiers&) const = default;
};

struct Instance {
  /// OpenSCAD's node name as the .csg dump prints it: "cube", "multmatrix", "group", ...
  std::string name;
  /// The dump's argument text, without parentheses, e.g.
  /// "size = [1, 1, 1], center = false"; numbers with 6 significant digits as OpenSCAD's
  /// ostream prints them.
  std::string dumpArgs;
  Modifiers modifiers;
  FileLoc loc;
  std::vector<InstancePtr> children;
  /// What the instance becomes in the CSG tree, filled by the module that made it: for a leaf
  /// its csg::NodeKind; for inner nodes the kind with empty children (ToCsg fills them);
  /// nullopt for instances that have no geometry (a group, whose children are unioned).
  std::optional<csg::NodeKind> geometry;
  /// Set for modules that are parsed and kept but whose geometry does not exist yet: the
  /// located kUnsupported error that converting it gives ("linear_extrude is not supported
  /// yet").
  std::optional<Error> unsupported;
};

/// Makes instances, interning equal ones (same name, arguments, modifiers and children by
/// identity; the first one's location is kept). One per evaluation.
class InstanceBuilder {
 public:
  InstancePtr Make(Instance instance);
  /// A "group" of `children` (user modules, for, if, the implicit union).
  InstancePtr Group(std::vector<InstancePtr> children, FileLoc loc);
  /// An "intersection" (intersection_for).
  InstancePtr Intersection(std::vector<InstancePtr> children, FileLoc loc);
  /// `instance` with modifiers added.
  InstancePtr WithModifiers(const InstancePtr& instance, Modifiers modifiers);

 private:
  struct Key;
  struct KeyHash;
  std::unordered_multimap<std::size_t, InstancePtr> interned_;
};

/// The CSG tree of `root` (modifiers applied: % subtrees left out). Shared instances become
/// shared nodes. Errors: the first unsupported instance's error, or a csg error located at
/// the instance.
Result<csg::NodePtr> ToCsg(const InstancePtr& root);

/// The .csg text OpenSCAD's `openscad -o x.csg` writes for the tree: one line per instance,
/// children in { } blocks indented by tabs, "group();" for empty ones. Linear in the output
/// size; constant stack whatever the depth.
std::string DumpCsg(const InstancePtr& root);

}  // namespace coons::io::scad
