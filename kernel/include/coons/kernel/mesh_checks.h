#pragma once
// Validity checks on triangle meshes. Each check names one defect and finds every instance.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "coons/kernel/mesh.h"

namespace coons::kernel {

/// An undirected edge as a sorted vertex pair.
struct Edge {
  std::uint32_t a = 0;
  std::uint32_t b = 0;
  bool operator==(const Edge&) const = default;
};

/// Options for CheckMesh.
struct MeshCheckOptions {
  /// A triangle whose area is <= areaTolerance * (bbox diagonal)^2 counts as degenerate.
  double areaTolerance = 1e-14;
  /// Run the (exact, O(n log n) for well-spread meshes) self-intersection test. Off skips it and
  /// leaves selfIntersections empty.
  bool selfIntersections = true;
  /// At most this many offending items are listed per defect (counts are always complete).
  std::size_t maxListed = 16;
  /// Restricts the self-intersection test to pairs with at least one marked triangle: when
  /// not empty, one entry per triangle (non-zero = marked); pairs of two unmarked triangles
  /// are taken not to intersect. For callers that know part of the mesh is free of
  /// self-intersections, e.g. the triangles whose vertices rounding an exact result left in
  /// place. A mask whose size is not the triangle count is ignored (every pair is tested).
  /// Other checks are unaffected.
  std::vector<std::uint8_t> selfIntersectionCandidates;
};

/// The findings of CheckMesh. Counts are exact; lists hold the first `maxListed` offenders.
struct MeshReport {
  /// Edges with exactly one incident triangle (the mesh has a hole or open boundary there).
  std::size_t boundaryEdgeCount = 0;
  std::vector<Edge> boundaryEdges;
  /// Edges with three or more incident triangles.
  std::size_t nonManifoldEdgeCount = 0;
  std::vector<Edge> nonManifoldEdges;
  /// Vertices whose incident triangles form more than one fan (pinched / bow-tie vertices).
  std::size_t nonManifoldVertexCount = 0;
  std::vector<std::uint32_t> nonManifoldVertices;
  /// Edges traversed twice in the same direction (neighbouring triangles disagree in winding).
  std::size_t misorientedEdgeCount = 0;
  std::vector<Edge> misorientedEdges;
  /// Triangles with a repeated index or (near) zero area.
  std::size_t degenerateCount = 0;
  std::vector<std::size_t> degenerateTriangles;
  /// Vertices at the same position as another vertex: where parts touch (at a common vertex
  /// or along a common edge, each part with its own copies, as a 2-manifold mesh holds
  /// them). Not a defect: the parts meet there without intersecting.
  std::size_t coincidentVertexCount = 0;
  /// Pairs of triangles that intersect other than in shared vertices/edges (vertices at the
  /// same position count as shared).
  std::size_t selfIntersectionCount = 0;
  std::vector<std::pair<std::size_t, std::size_t>> selfIntersections;
  bool selfIntersectionsChecked = false;
  /// Signed volume (divergence theorem); positive for an outward-oriented closed mesh.
  double signedVolume = 0.0;
  /// Number of triangles checked. An empty mesh is the valid empty solid.
  std::size_t triangleCount = 0;
  /// Vertices not used by any triangle (not a defect of the surface, reported for hygiene).
  std::size_t unreferencedVertexCount = 0;

  bool Closed() const { return boundaryEdgeCount == 0 && nonManifoldEdgeCount == 0; }
  bool EdgeManifold() const { return nonManifoldEdgeCount == 0; }
  bool VertexManifold() const { return nonManifoldVertexCount == 0; }
  bool Oriented() const { return misorientedEdgeCount == 0; }
  bool Outward() const { return signedVolume > 0.0 || triangleCount == 0; }
  /// Closed, 2-manifold, oriented, outward, without degenerate or self-intersecting triangles.
  bool Valid() const {
    return Closed() && VertexManifold() && Oriented() && Outward() && degenerateCount == 0 &&
           selfIntersectionCount == 0;
  }
  /// One line per defect found, e.g. "3 boundary edges (first: 4-7)"; "valid" if none.
  std::string Summary() const;
};

/// Runs every check on `mesh`. Precondition: mesh.IndicesValid().
MeshReport CheckMesh(const Mesh& mesh, const MeshCheckOptions& options = {});

/// Individual checks (each a subset of CheckMesh's work).
bool IsClosed(const Mesh& mesh);
bool IsEdgeManifold(const Mesh& mesh);
bool IsVertexManifold(const Mesh& mesh);
bool IsConsistentlyOriented(const Mesh& mesh);
/// Closed and with positive signed volume.
bool IsOutward(const Mesh& mesh);

/// Indices of the triangle pairs that intersect other than along shared vertices or edges,
/// computed with exact predicates (predicates.h, triangle_intersection.h). Vertices at the same
/// position count as shared, so parts touching at a common vertex or along a common edge do not
/// intersect there; coplanar overlaps and crossings still do. At most `maxPairs` are returned;
/// `countOut`, if given, receives the complete count. Precondition: mesh.IndicesValid().
std::vector<std::pair<std::size_t, std::size_t>> FindSelfIntersections(
    const Mesh& mesh, std::size_t maxPairs = 16, std::size_t* countOut = nullptr);

/// FindSelfIntersections restricted to the pairs in which at least one triangle is marked in
/// `candidates` (one entry per triangle, non-zero = marked); pairs of two unmarked triangles
/// are not tested. Costs O(n) plus the search around the marked triangles, so a small mask is
/// much cheaper than the full test. A mask whose size is not the triangle count is ignored
/// (every pair is tested). Precondition: mesh.IndicesValid().
std::vector<std::pair<std::size_t, std::size_t>> FindSelfIntersections(
    const Mesh& mesh, const std::vector<std::uint8_t>& candidates, std::size_t maxPairs = 16,
    std::size_t* countOut = nullptr);

}  // namespace coons::kernel
