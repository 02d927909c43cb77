#pragma once
// The edge topology of a validated subdivision cage, shared by validation, refinement and limit
// tessellation (private to surfaces/src).

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "coons/kernel/result.h"
#include "coons/surfaces/subdivision_cage.h"

namespace coons::surfaces::detail {

struct CageTopology {
  /// FaceCount() + 1 offsets into faceVertices.
  std::vector<std::size_t> faceOffsets;
  /// Undirected edges as (smaller, larger) vertex pairs, in order of first use by the faces.
  std::vector<std::array<std::uint32_t, 2>> edges;
  /// The two faces of each edge (-1 for none: a boundary edge has one).
  std::vector<std::array<std::int32_t, 2>> edgeFaces;
  /// Per face corner (indexed like faceVertices): the edge from this corner to the next.
  std::vector<std::uint32_t> cornerEdges;
};

/// Builds the topology and checks every rule of ValidateCage (same errors).
Result<CageTopology> BuildCageTopology(const SubdivisionCage& cage, SubdivisionScheme scheme);

}  // namespace coons::surfaces::detail
