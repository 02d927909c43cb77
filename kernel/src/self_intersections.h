#pragma once
// The self-intersection search with the classes of coincident vertices given, for CheckMesh,
// which computes them once for its coincident-vertex count as well (private to kernel).
#include <cstdint>
#include <utility>
#include <vector>

#include "coons/kernel/mesh.h"

namespace coons::kernel::internal {

/// FindSelfIntersections (mesh_checks.h) with `representatives` the result of
/// SamePositionRepresentatives(mesh).
std::vector<std::pair<std::size_t, std::size_t>> FindSelfIntersections(
    const Mesh& mesh, const std::vector<std::uint32_t>& representatives,
    const std::vector<std::uint8_t>& candidates, std::size_t maxPairs, std::size_t* countOut);

}  // namespace coons::kernel::internal
