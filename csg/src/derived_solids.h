#pragma once
// The 3D nodes whose mesh is computed from their evaluated children (private to csg):
// extrusions of 2D children; hull, minkowski and resize of 3D children.

#include <cstdint>
#include <functional>
#include <vector>

#include "coons/csg/node.h"
#include "coons/kernel/mesh.h"
#include "coons/kernel/result.h"
#include "minkowski.h"
#include "shape_evaluation.h"

namespace coons::csg::detail {

/// What these nodes need from the evaluation around them.
struct DerivedContext {
  ShapeContext shapes;  ///< its solidOf evaluates 3D children
  UniteMeshes unite;    ///< unions closed meshes with the engine
  std::uint64_t maxTriangles = UINT64_MAX;
};

/// Whether `node` is 3D and of one of these kinds (so Evaluate treats it as a leaf whose
/// mesh DerivedSolidMesh makes).
bool IsDerivedSolid(const Node& node);

/// The node's closed mesh under no transform. Errors: those of its children's evaluation and
/// of the operation, located at the node.
Result<kernel::Mesh> DerivedSolidMesh(const NodePtr& node, DerivedContext& ctx);

}  // namespace coons::csg::detail
