#pragma once
// Exact coplanarity of neighbouring triangles, for deciding whether a transform computed in
// doubles kept a mesh's planar faces planar.

#include "coons/kernel/mesh.h"

namespace coons::csg {

/// Whether every pair of edge-adjacent triangles that is exactly coplanar in `reference` is
/// exactly coplanar in `moved` as well. `moved` must have the same triangles as `reference`
/// (same indices, other positions), e.g. reference.Transformed(xf). Tested with exact
/// predicates on the double coordinates. A rotation computed in doubles generally bends a
/// planar quad by an ulp (its four rotated corners are no longer coplanar); rotations about a
/// coordinate axis and translations by representable amounts usually keep it planar.
/// Precondition: both meshes IndicesValid() with equal triangle lists.
bool KeepsCoplanarNeighbours(const kernel::Mesh& reference, const kernel::Mesh& moved);

}  // namespace coons::csg
