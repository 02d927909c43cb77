#pragma once
// Local repairs of triangle meshes that keep the surface in place.

#include <cstddef>

#include "coons/kernel/mesh.h"

namespace coons::kernel {

/// Removes "cap" triangles: triangles with three distinct vertices of which one lies on the
/// segment between the other two (zero area), as rounding leaves them. Each cap is removed by
/// flipping its longest edge with the neighbouring triangle across it, which replaces the
/// pair by two triangles with the same outline. A flip is made only when the new edge does
/// not exist yet and both new triangles have positive area in the neighbour's orientation.
/// Area is measured with `areaTolerance` as in MeshCheckOptions. Preconditions: the mesh is
/// edge-manifold and consistently oriented. Returns the number of flips made.
std::size_t FlipCapTriangles(Mesh& mesh, double areaTolerance = 1e-14);

}  // namespace coons::kernel
