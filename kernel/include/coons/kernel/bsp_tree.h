#pragma once
// A binary space partitioning tree of convex polygons (Thibault-Naylor; the split / clip-to /
// invert formulation of csg.js), the basis of the BSP boolean engine and of the painter's
// back-to-front order.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "coons/kernel/aabb.h"
#include "coons/kernel/math.h"
#include "coons/kernel/mesh.h"
#include "coons/kernel/result.h"

namespace coons::kernel {

/// The plane dot(normal, x) = offset, normal of unit length. Its front is where
/// Distance(x) > 0.
struct BspPlane {
  Vec3 normal{0.0, 0.0, 1.0};
  double offset = 0.0;
  double Distance(const Vec3& p) const { return glm::dot(normal, p) - offset; }
  BspPlane Flipped() const { return {-normal, -offset}; }
};

/// A convex planar polygon, counter-clockwise seen from the front of its plane (the outside
/// of the solid it bounds). Fragments keep the plane of the polygon they were cut from.
struct BspPolygon {
  std::vector<Vec3> vertices;
  BspPlane plane;
  std::uint32_t sourceId = 0;        ///< Mesh::sourceIds of the triangle it came from.
  std::uint32_t sourceTriangle = 0;  ///< Index of that triangle in its mesh.
};

/// Options of a BSP tree.
struct BspOptions {
  /// Plane thickness, relative to the bounding-box diagonal of the input(s): a point within
  /// planeEpsilon * diagonal of a plane counts as on it. Must be finite and in (0, 1e-3].
  double planeEpsilon = 1e-9;
  /// How a new node chooses its splitting plane: among this many candidate polygons, evenly
  /// spaced in the list reaching the node, the plane with the lowest score
  /// 8 * (polygons it cuts) + |front - back| (counted over at most 256 evenly spaced
  /// polygons of the list) wins; ties go to the earlier candidate. 1 takes the first
  /// polygon's plane, as csg.js does (the cheapest build). Larger values give fewer cuts and
  /// shallower trees for painter's-order use. Range 1..64.
  int splitCandidates = 1;
};

/// The polygons of a mesh's triangles, in triangle order, skipping triangles whose area is
/// zero (they have no plane). Precondition: mesh.IndicesValid().
std::vector<BspPolygon> MeshToPolygons(const Mesh& mesh);

/// A BSP tree. Nodes are stored in a vector (no pointers) and every operation is iterative,
/// so the depth of the tree (up to the number of polygons for a convex solid, whose faces
/// all lie behind each other) never threatens the stack. The splitting plane of a new node
/// is chosen by BspOptions::splitCandidates (default: the first polygon that reaches it);
/// either way the tree depends only on the input order.
class BspTree {
 public:
  /// An empty tree (no polygons; as a solid, the empty set).
  BspTree() : nodes_(1) {}

  /// The tree of a mesh's triangles, with plane epsilon planeEpsilon * bbox diagonal.
  /// Errors (kInvalidArgument): out-of-range indices; a non-finite coordinate (names the
  /// vertex and value); planeEpsilon not finite or outside (0, 1e-3]; splitCandidates
  /// outside 1..64.
  static Result<BspTree> Build(const Mesh& mesh, const BspOptions& options = {});

  /// The tree of `polygons` (convex, planar, their `plane` set) with the absolute plane
  /// thickness `epsilon` (> 0) and `splitCandidates` as in BspOptions.
  /// Errors (kInvalidArgument): epsilon not finite or <= 0; splitCandidates outside 1..64;
  /// a polygon with fewer than 3 vertices or a non-finite coordinate (names the polygon).
  static Result<BspTree> FromPolygons(std::vector<BspPolygon> polygons, double epsilon,
                                      int splitCandidates = 1);

  /// Absolute plane thickness.
  double Epsilon() const { return epsilon_; }

  /// All polygons, node by node in node order. Indices into this list name polygons in
  /// BackToFront.
  std::vector<BspPolygon> Polygons() const;
  std::size_t PolygonCount() const;
  std::size_t NodeCount() const { return nodes_.size(); }
  /// Number of nodes on the longest root-to-leaf path (0 for the empty tree).
  std::size_t Depth() const;

  /// Adds polygons, splitting them down the existing tree (csg.js `build`).
  void Insert(std::vector<BspPolygon> polygons);
  /// Turns the solid inside out: flips every polygon and plane and swaps front and back.
  void Invert();
  /// The parts of `polygons` outside this tree's solid (in front of it); parts on its
  /// boundary are kept when they face the same way as the boundary polygon, as in csg.js.
  /// A polygon of which no part is removed is returned whole (not cut by the planes it
  /// crosses); the others are returned as their surviving fragments. Output follows input
  /// order.
  std::vector<BspPolygon> Clip(std::vector<BspPolygon> polygons) const;
  /// Declares that this tree's solid lies inside `box` (true for a tree built from a closed,
  /// outward surface: its bounding box). Invert then turns the declaration into "the
  /// complement lies inside `box`". Clip uses it to skip the descent for polygons more than
  /// epsilon away from `box`: they are kept whole (outside the solid) or, for an inverted
  /// tree, dropped. A pure optimization when the declaration is true; an empty box clears it.
  void SetSolidBounds(const AABB& box);
  /// Removes from this tree every polygon part inside `other`'s solid (csg.js `clipTo`).
  /// Precondition: both trees were built with the same epsilon.
  void ClipTo(const BspTree& other);

  /// Indices into Polygons() in painter's order for an eye at `eye`: every polygon comes
  /// after all polygons that could lie behind it as seen from `eye` (a node's far side, then
  /// its own polygons, then its near side; an eye on a node plane, which sees that node's
  /// polygons edge-on, draws the front side first).
  /// Exact for any scene, since the tree has already split cyclic overlaps.
  std::vector<std::size_t> BackToFront(const Vec3& eye) const;
  /// The polygons triangulated as fans (convex), in BackToFront order, as a triangle soup
  /// with source ids: drawing its triangles in order is a correct painter's rendering.
  Mesh BackToFrontMesh(const Vec3& eye) const;

 private:
  struct Node {
    BspPlane plane;
    bool hasPlane = false;
    std::int32_t front = -1;
    std::int32_t back = -1;
    std::vector<BspPolygon> polygons;
  };
  std::vector<std::size_t> PolygonOffsets() const;

  BspPlane ChoosePlane(const std::vector<BspPolygon>& list) const;

  std::vector<Node> nodes_;  ///< nodes_[0] is the root; it has no plane iff the tree is empty.
  double epsilon_ = 1e-9;
  int splitCandidates_ = 1;
  AABB solidBounds_;                   ///< Empty: no declaration (see SetSolidBounds).
  bool boundsHoldComplement_ = false;  ///< Toggled by Invert.
};

/// Splits `polygon` by `plane` (thickness `epsilon`) into the four csg.js classes, appending
/// to the lists. A polygon within epsilon of the plane goes to coplanarFront when its normal
/// agrees with the plane's, else to coplanarBack. New vertices on a cut edge are computed
/// from the edge's endpoints in a fixed (lexicographic) order, so the two polygons sharing
/// the edge get bit-identical vertices.
void SplitPolygon(BspPolygon polygon, const BspPlane& plane, double epsilon,
                  std::vector<BspPolygon>& coplanarFront, std::vector<BspPolygon>& coplanarBack,
                  std::vector<BspPolygon>& front, std::vector<BspPolygon>& back);

}  // namespace coons::kernel
