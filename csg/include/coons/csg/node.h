#pragma once
// The immutable CSG tree. Nodes are shared (std::shared_ptr<const Node>), so identical
// subtrees can be reused freely and trees can be edited by rebuilding only the changed path.

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <variant>
#include <vector>

#include "coons/csg/boolean_op.h"
#include "coons/kernel/error.h"
#include "coons/kernel/math.h"
#include "coons/kernel/mesh.h"
#include "coons/kernel/region2.h"
#include "coons/kernel/transform.h"
#include "coons/tessellate/extrusion.h"
#include "coons/tessellate/patch_network_spec.h"
#include "coons/tessellate/primitives.h"

namespace coons::csg {

class Node;
using NodePtr = std::shared_ptr<const Node>;

/// A closed mesh used as a leaf (an imported file, a polyhedron built elsewhere).
struct MeshLeaf {
  std::shared_ptr<const kernel::Mesh> mesh;
  std::string name;  ///< e.g. the file it came from, for messages
};

/// Applies a transform to its children (their union).
struct TransformNode {
  kernel::Transform transform;
  std::vector<NodePtr> children;
};

/// union / difference / intersection of any number of children. A difference subtracts every
/// later child from the first. An empty list gives an empty solid.
struct BooleanNode {
  BooleanOp op = BooleanOp::kUnion;
  std::vector<NodePtr> children;
};

/// Gives the leaves below it a colour (RGBA, 0..1) and optionally a material id; an outer
/// colour node wins over an inner one, for the colour and for the material separately.
struct ColorNode {
  kernel::Vec4 rgba{1.0};
  std::vector<NodePtr> children;
  /// An opaque id the caller gives meaning to (io's scenes index SceneSettings::materials
  /// with it); it reaches the leaves' SourceInfo::material. Unset for a plain color().
  std::optional<std::uint32_t> material;
};

/// A planar region as a leaf (square, circle, polygon, text, an imported DXF or SVG): 2D
/// geometry in the z = 0 plane. Transforms above it act on it as OpenSCAD applies them to 2D
/// objects (kernel::ToAffine2); booleans of 2D children are 2D booleans.
struct ShapeLeaf {
  std::shared_ptr<const kernel::Region2> region;
  std::string name;  ///< "square", "circle", "polygon", "text", "import", ...
};

/// How offset() joins the offset edges: round (offset(r)), mitred (offset(delta)) or cut
/// square (offset(delta, chamfer = true)).
enum class OffsetJoin { kRound, kMiter, kChamfer };

/// offset(r | delta, chamfer) of the union of its 2D children; a negative amount shrinks.
/// Round joins are flattened by the fragment rules for a circle of radius |amount|.
struct OffsetNode {
  double amount = 0.0;
  OffsetJoin join = OffsetJoin::kRound;
  tessellate::Fragments fragments;
  std::vector<NodePtr> children;
};

/// linear_extrude of the union of its 2D children: a 3D solid.
struct LinearExtrudeNode {
  tessellate::LinearExtrudeSpec spec;
  std::vector<NodePtr> children;
};

/// rotate_extrude of the union of its 2D children: a 3D solid.
struct RotateExtrudeNode {
  tessellate::RotateExtrudeSpec spec;
  std::vector<NodePtr> children;
};

/// The convex hull of its children (all 2D or all 3D).
struct HullNode {
  std::vector<NodePtr> children;
};

/// The Minkowski sum of its children (all 2D or all 3D).
struct MinkowskiNode {
  std::vector<NodePtr> children;
};

/// projection(cut) of the union of its 3D children onto z = 0: the outline of its shadow, or
/// with `cut` its section by the plane z = 0. A 2D result.
struct ProjectionNode {
  bool cut = false;
  std::vector<NodePtr> children;
};

/// resize(newsize, auto) of the union of its children: scaled about the origin so that the
/// bounding box has the new size on each axis with size > 0; an axis with size 0 keeps its
/// scale, or with `autoSize` takes the scale of the axis with the largest requested size
/// (OpenSCAD 2021.01's rule, see detail::ResizeScale).
struct ResizeNode {
  kernel::Vec3 size{0.0};
  std::array<bool, 3> autoSize{false, false, false};
  std::vector<NodePtr> children;
};

using NodeKind =
    std::variant<tessellate::CubeSpec, tessellate::SphereSpec, tessellate::CylinderSpec,
                 tessellate::PolyhedronSpec, tessellate::TorusSpec, MeshLeaf, TransformNode,
                 BooleanNode, ColorNode, tessellate::PatchNetworkSpec, ShapeLeaf, OffsetNode,
                 LinearExtrudeNode, RotateExtrudeNode, HullNode, MinkowskiNode, ProjectionNode,
                 ResizeNode>;

/// The children of the kinds that have them, for building trees; nullptr for leaf kinds.
std::vector<NodePtr>* MutableChildren(NodeKind& kind);

/// Whether two kinds are the same with the same parameters, children left out (meshes and
/// regions compared by content).
bool SameParameters(const NodeKind& a, const NodeKind& b);

/// A CSG node: what it is, and where in a source file it was written.
class Node {
 public:
  Node(NodeKind kind, FileLoc loc) : kind_(std::move(kind)), loc_(std::move(loc)) {}
  /// Releases the subtrees only this node owns without recursion, so that destroying a tree
  /// of any depth uses constant stack.
  ~Node();
  Node(const Node&) = default;
  Node& operator=(const Node&) = default;

  const NodeKind& kind() const { return kind_; }
  const FileLoc& loc() const { return loc_; }
  /// The OpenSCAD-style name: "cube", "sphere", "cylinder", "polyhedron", "torus", "mesh",
  /// "multmatrix", "union", "difference", "intersection", "color" ("material" for a colour
  /// node with a material id), "patch_network"; a ShapeLeaf's own name ("square", ...),
  /// "offset", "linear_extrude", "rotate_extrude", "hull", "minkowski", "projection",
  /// "resize".
  std::string Name() const;
  /// Children of an inner node; empty for leaves.
  const std::vector<NodePtr>& children() const;
  bool IsLeaf() const;

 private:
  // Mutable only for the destructor, which detaches the children of sole-owned children
  // (nothing else can see a node whose last reference is being released).
  mutable NodeKind kind_;
  FileLoc loc_;
};

/// Builders (the C++ modeling API). Each returns a new immutable node.
NodePtr MakeNode(NodeKind kind, FileLoc loc = {});
NodePtr Cube(const kernel::Vec3& size, bool center = false, FileLoc loc = {});
NodePtr Sphere(double radius, tessellate::Fragments fragments = {}, FileLoc loc = {});
NodePtr Cylinder(double height, double r1, double r2, bool center = false,
                 tessellate::Fragments fragments = {}, FileLoc loc = {});
NodePtr Polyhedron(std::vector<kernel::Vec3> points, std::vector<std::vector<std::uint32_t>> faces,
                   FileLoc loc = {});
NodePtr Torus(double majorRadius, double minorRadius, tessellate::Fragments fragments = {},
              FileLoc loc = {});
NodePtr FromMesh(std::shared_ptr<const kernel::Mesh> mesh, std::string name, FileLoc loc = {});
/// A spline patch network, tessellated to `tolerance` (outward) when the tree is evaluated; a
/// closed network is a solid like any primitive.
NodePtr PatchSolid(std::shared_ptr<const surfaces::PatchNetwork> network,
                   tessellate::SurfaceTolerance tolerance = {}, std::string name = "",
                   FileLoc loc = {});
NodePtr Transformed(const kernel::Transform& xf, std::vector<NodePtr> children, FileLoc loc = {});
NodePtr Translate(const kernel::Vec3& t, std::vector<NodePtr> children, FileLoc loc = {});
NodePtr Rotate(const kernel::Vec3& degrees, std::vector<NodePtr> children, FileLoc loc = {});
NodePtr Scale(const kernel::Vec3& s, std::vector<NodePtr> children, FileLoc loc = {});
NodePtr Mirror(const kernel::Vec3& normal, std::vector<NodePtr> children, FileLoc loc = {});
NodePtr Union(std::vector<NodePtr> children, FileLoc loc = {});
NodePtr Difference(std::vector<NodePtr> children, FileLoc loc = {});
NodePtr Intersection(std::vector<NodePtr> children, FileLoc loc = {});
NodePtr Color(const kernel::Vec4& rgba, std::vector<NodePtr> children, FileLoc loc = {});
/// A colour node that also gives its leaves the material id `material`.
NodePtr Material(const kernel::Vec4& rgba, std::uint32_t material, std::vector<NodePtr> children,
                 FileLoc loc = {});

/// A 2D region as a leaf (see ShapeLeaf).
NodePtr Shape(kernel::Region2 region, std::string name, FileLoc loc = {});

/// What a subtree is: nothing (no leaves), 2D (regions) or 3D (solids). A leaf kind fixes
/// it (extrusions are 3D, offset and projection 2D); other inner nodes take the dimension
/// of their first child that has one, as OpenSCAD does (children of the other dimension
/// are left out of them with a warning when the tree is evaluated). Memoized, constant stack.
enum class Dimension { kNone, k2, k3 };
Dimension DimensionOf(const NodePtr& root);
/// The same with a caller's memo, for many queries on one tree.
Dimension DimensionOf(const NodePtr& root, std::unordered_map<const Node*, Dimension>& memo);

/// Number of nodes in the tree (shared subtrees counted each time they appear). Uses
/// constant stack whatever the depth.
std::size_t CountNodes(const NodePtr& root);
/// A readable dump of the tree, one node per line, indented by depth (for tests and
/// debugging). Uses constant stack whatever the depth.
std::string DumpTree(const NodePtr& root);

}  // namespace coons::csg
