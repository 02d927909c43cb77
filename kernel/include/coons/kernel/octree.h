#pragma once
// An octree over the triangles of a mesh: point-in-solid (ray parity and generalized winding
// number) and nearest-triangle queries.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "coons/kernel/aabb.h"
#include "coons/kernel/math.h"
#include "coons/kernel/mesh.h"
#include "coons/kernel/result.h"

namespace coons::kernel {

/// How a TriangleOctree subdivides.
struct OctreeOptions {
  /// Deepest level (the root is level 0). Range 0..20.
  int maxDepth = 10;
  /// A node holding at most this many triangles is not split further. Must be >= 1.
  std::size_t maxTrianglesPerLeaf = 8;
};

/// The triangle closest to a query point.
struct NearestTriangle {
  std::size_t triangle = 0;  ///< Index into the mesh's triangles.
  Vec3 point{0.0};           ///< Closest point on that triangle.
  double distance = 0.0;     ///< |query - point|.
};

/// The outcome of a ray-parity point-in-solid test.
struct ParityResult {
  bool inside = false;
  /// Number of ray directions that were tried (1 when the first ray was clean).
  int raysCast = 0;
  /// True when every direction hit an edge, a vertex or the plane of a triangle ambiguously
  /// and the answer was taken from the winding number instead (e.g. a point on the surface).
  bool fellBackToWinding = false;
};

/// An octree of axis-aligned boxes over a mesh's triangles. Each triangle is stored in every
/// leaf whose box its bounding box overlaps. The tree keeps its own copy of the mesh's
/// positions and triangles, so it stays valid after the mesh is gone. Every query is const,
/// deterministic and safe to call from several threads at once.
class TriangleOctree {
 public:
  /// Builds the tree over `mesh`.
  /// Errors (kInvalidArgument): the mesh has no triangles; an index is out of range; a
  /// coordinate is not finite (the message names the vertex and value); maxDepth outside
  /// 0..20; maxTrianglesPerLeaf == 0.
  static Result<TriangleOctree> Build(const Mesh& mesh, const OctreeOptions& options = {});

  /// Point-in-solid by the even-odd rule: a ray from `p` crosses the surface an odd number of
  /// times iff `p` is inside. Rule for robustness: a ray is rejected when it passes within a
  /// relative tolerance (1e-9 in barycentric terms) of an edge or vertex of a triangle, runs
  /// in the plane of a triangle it would hit, or `p` lies on a triangle it hits; the next of
  /// seven fixed, generic directions is then cast. If all seven are rejected the answer is
  /// WindingNumber(p) >= 0.5 (reported in the result). Meaningful for closed meshes; for a
  /// point on the surface either answer may be returned.
  ParityResult InsideByParity(const Vec3& p) const;

  /// Generalized winding number at `p`: the sum over triangles of their signed solid angle
  /// seen from `p` (Van Oosterom-Strackee formula), divided by 4 pi. Exactly 1 inside and 0
  /// outside a closed outward mesh up to rounding, k inside k nested copies; fractional near
  /// holes of an open mesh. Triangles degenerate to a point contribute 0; p on a triangle
  /// contributes 0 for it.
  /// Accelerated without approximation: every triangle is owned by one octree node (the leaf
  /// holding its centroid); for a node whose owned triangles' bounding box B does not contain
  /// p, those triangles are replaced by the fan from B's centre over the patch's boundary
  /// edges, which has the same solid angle (patch minus fan is a closed surface inside B, of
  /// winding number 0 at p). A closed mesh seen from outside its box costs O(1); elsewhere
  /// the cost is about the boundary length of the patches. Summed with compensation in a
  /// fixed order; agrees with WindingNumberDirect to rounding.
  double WindingNumber(const Vec3& p) const;

  /// The same sum, triangle by triangle in index order (O(n)); the reference for
  /// WindingNumber.
  double WindingNumberDirect(const Vec3& p) const;

  /// WindingNumber(p) >= 0.5.
  bool InsideByWinding(const Vec3& p) const { return WindingNumber(p) >= 0.5; }

  /// The triangle nearest to `p` (ties go to the smaller triangle index), found by a
  /// best-first descent of the tree.
  NearestTriangle Nearest(const Vec3& p) const;

  /// Indices of the triangles whose bounding box overlaps `box`, sorted and unique.
  std::vector<std::size_t> TrianglesOverlapping(const AABB& box) const;

  /// Box of the root (the mesh bounds, slightly enlarged).
  const AABB& Bounds() const { return nodes_.front().box; }
  std::size_t NodeCount() const { return nodes_.size(); }
  std::size_t LeafCount() const;
  /// Deepest level reached.
  int Depth() const { return depth_; }
  std::size_t TriangleCount() const { return triangles_.size(); }

 private:
  struct Node {
    AABB box;
    std::int32_t firstChild = -1;  ///< Eight consecutive children, or -1 for a leaf.
    std::uint32_t begin = 0;       ///< Leaf triangles: leafTriangles_[begin, end).
    std::uint32_t end = 0;
  };
  enum class RayHit { kMiss, kHit, kAmbiguous };

  TriangleOctree() = default;
  RayHit IntersectRay(std::size_t t, const Vec3& origin, const Vec3& dir) const;
  // Leaves whose box the ray from origin along dir meets; their triangles, sorted unique.
  std::vector<std::size_t> RayCandidates(const Vec3& origin, const Vec3& dir) const;

  std::vector<Vec3> positions_;
  std::vector<Triangle> triangles_;
  std::vector<Node> nodes_;
  std::vector<std::uint32_t> leafTriangles_;
  int depth_ = 0;

  // Winding-number acceleration, one entry per node (see WindingNumber).
  struct BoundaryEdge {
    std::uint32_t lo, hi;  // vertex indices, lo < hi
    std::int32_t count;    // net number of times lo -> hi is a boundary edge (negative: hi -> lo)
  };
  struct Patch {
    AABB box;                       // of the owned triangles in the subtree (empty if none)
    std::size_t triangleCount = 0;  // owned triangles in the subtree
    std::vector<BoundaryEdge> boundary;
    std::uint32_t ownBegin = 0, ownEnd = 0;  // leaves: ownedTriangles_[ownBegin, ownEnd)
  };
  void BuildPatches();
  std::vector<Patch> patches_;
  std::vector<std::uint32_t> ownedTriangles_;
};

/// Closest point to `p` on the triangle (a, b, c) (Ericson's region test; works for
/// degenerate triangles too).
Vec3 ClosestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

/// Signed solid angle of triangle (a, b, c) seen from p, in steradians, in [-2 pi, 2 pi];
/// positive when p lies behind the triangle (on the side its counter-clockwise normal points
/// away from), so that an outward closed mesh sums to 4 pi at interior points.
double TriangleSolidAngle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

}  // namespace coons::kernel
