#pragma once
// Evaluation of 2D subtrees to regions (private to csg): what extrusions and offsets take,
// and what csg::EvaluateShape returns.

#include <functional>
#include <unordered_map>
#include <vector>

#include "coons/csg/node.h"
#include "coons/kernel/error.h"
#include "coons/kernel/mesh.h"
#include "coons/kernel/region2.h"
#include "coons/kernel/result.h"

namespace coons::csg::detail {

/// What evaluating a 2D subtree needs from the evaluation around it.
struct ShapeContext {
  /// The union of the 3D children of `parent` (a node of the tree) under no transform, as one
  /// closed mesh (projection's operand); 2D children are left out.
  std::function<Result<kernel::Mesh>(const Node& parent)> solidOf;
  /// Child `index` of `parent` alone, under no transform, as a closed mesh.
  std::function<Result<kernel::Mesh>(const Node& parent, std::size_t index)> solidOfChild;
  /// Receives warnings for the user (e.g. a 3D child of a 2D operation, left out).
  std::vector<Error>* warnings = nullptr;
  /// Memo of DimensionOf for the tree.
  std::unordered_map<const Node*, Dimension>* dimensions = nullptr;

  /// DimensionOf(node), through the memo when there is one.
  Dimension DimensionOfNode(const NodePtr& node) const {
    return dimensions ? DimensionOf(node, *dimensions) : DimensionOf(node);
  }
};

/// OpenSCAD's warning for `child`, of dimension `childDimension`, left out of `parent`, an
/// operation of the other dimension: "Mixing 2D and 3D objects is not supported: the 2D
/// square in 3D union is left out", located at the child.
Error MixedDimensions(const Node& child, Dimension childDimension, const Node& parent);

/// The region of the 2D subtree `node` under `xf` (its 2D part, kernel::ToAffine2), sanitized.
/// Errors carry the location and node path of the node that failed, relative to `node`.
Result<kernel::Region2> EvaluateShape(const NodePtr& node, const kernel::Transform& xf,
                                      ShapeContext& ctx);

/// The union of the 2D subtrees `children` under no transform, sanitized (an extrusion's or
/// an offset's operand). 3D children are left out with a warning.
Result<kernel::Region2> EvaluateShapes(const std::vector<NodePtr>& children, ShapeContext& ctx);

/// The scale resize(size, auto) applies to a model with bounding box `box` (OpenSCAD's
/// rule, see ResizeNode), about the origin; `dims` is 2 or 3. An axis to resize whose box
/// size is 0 keeps scale 1, with a warning in `warnings`.
kernel::Vec3 ResizeScale(const kernel::AABB& box, const ResizeNode& resize, int dims,
                         std::vector<Error>* warnings, const FileLoc& loc);

}  // namespace coons::csg::detail
