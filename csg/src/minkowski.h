#pragma once
// Minkowski sums of solids (private to csg).

#include <functional>
#include <vector>

#include "coons/kernel/mesh.h"
#include "coons/kernel/result.h"

namespace coons::csg::detail {

/// Unions closed meshes with the evaluation's boolean engine, rounded to one closed mesh.
using UniteMeshes = std::function<Result<kernel::Mesh>(std::vector<kernel::Mesh>)>;

/// The Minkowski sum of the closed meshes `operands` (in order; one operand is itself, none
/// is empty): convex parts summed by vertex sums and hulls, non-convex operands split into
/// convex parts first, the parts' sums joined by `unite`. Errors: those of `unite`; kGeometry
/// for an operand that is not closed.
Result<kernel::Mesh> MinkowskiSum(const std::vector<kernel::Mesh>& operands,
                                  const UniteMeshes& unite);

}  // namespace coons::csg::detail
