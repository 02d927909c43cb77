#pragma once
// Snapping of nearly axis-aligned faces back onto one coordinate, for operands that transforms
// computed in doubles left a few ulps off (csg::Evaluate runs it on transformed leaves).

#include <cstddef>

#include "coons/kernel/mesh.h"

namespace coons::csg {

/// Makes nearly axis-aligned planar faces exactly axis-aligned: every set of edge-adjacent
/// triangles whose normals lie within 1e-9 of a coordinate axis, and whose vertices differ
/// along that axis by at most `tolerance`, gets one common coordinate on that axis: the value
/// most of its vertices have (the smallest of those on a tie), replaced by the double with the
/// fewest significant decimal digits within arithmetic noise of it (64 ulps of the mesh's
/// largest coordinate, at most `tolerance`), so that 1.7500000000000002 becomes 1.75 again.
/// That choice depends on the coordinate alone, so copies of one face that picked up
/// different noise under different transforms agree afterwards. A box turned by a rotation that
/// is a permutation of the axes only up to the last bits (120 degrees about a diagonal,
/// computed in doubles) becomes exactly axis-aligned again, so that booleans with other such
/// boxes meet exact coincidences instead of slivers an ulp thick. Vertices move by at most
/// `tolerance`, along one axis per face (faces already exactly on one coordinate can move
/// by that noise onto the shorter decimal). Precondition: mesh.IndicesValid(). Returns the
/// number of vertex coordinates changed.
std::size_t SnapNearAxisFaces(kernel::Mesh& mesh, double tolerance);

}  // namespace coons::csg
