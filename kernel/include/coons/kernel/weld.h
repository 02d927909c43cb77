#pragma once
// Vertex welding with an explicit tolerance.

#include <cstdint>
#include <vector>

#include "coons/kernel/mesh.h"
#include "coons/kernel/result.h"

namespace coons::kernel {

struct WeldOptions {
  /// Vertices closer than this (Euclidean distance) are merged. 0 merges exact duplicates only.
  double tolerance = 0.0;
  /// Drop triangles that collapse (two equal indices) after welding.
  bool dropDegenerate = true;
  /// Drop vertices no triangle uses.
  bool dropUnreferenced = true;
};

/// Merges vertices within `options.tolerance` of each other. Clusters are formed greedily in
/// vertex order (each vertex joins the first earlier representative within tolerance), so
/// the result is deterministic. Source ids follow their triangles.
/// Errors: kInvalidArgument if the tolerance is negative or not finite.
Result<Mesh> WeldVertices(const Mesh& mesh, const WeldOptions& options = {});

/// For every vertex, the lowest index of a vertex at exactly the same position (+0 and -0
/// count as one coordinate): the classes of coincident vertices, e.g. the copies that parts
/// touching at a vertex or along an edge each keep. No error conditions.
std::vector<std::uint32_t> SamePositionRepresentatives(const Mesh& mesh);

}  // namespace coons::kernel
