#include "coons/csg/node.h"

#include <sstream>

#include "coons/kernel/overloaded.h"
#include "postorder.h"

namespace coons::csg {
namespace {

const std::vector<NodePtr> kNoChildren;

// Moves the children of `kind` (if it has any) to the end of `out`.
void TakeChildren(NodeKind& kind, std::vector<NodePtr>& out) {
  std::vector<NodePtr>* children = MutableChildren(kind);
  if (!children || children->empty()) return;
  for (NodePtr& c : *children) out.push_back(std::move(c));
  children->clear();
}

}  // namespace

std::vector<NodePtr>* MutableChildren(NodeKind& kind) {
  return std::visit(
      [](auto& k) -> std::vector<NodePtr>* {
        if constexpr (requires { k.children; }) {
          return &k.children;
        } else {
          return nullptr;
        }
      },
      kind);
}

Node::~Node() {
  // A shared_ptr chain would otherwise destroy each level inside the one above: one stack
  // frame per level, which overflows on deep trees. A child whose last reference is ours
  // gives up its own children here first, so it dies as a leaf.
  std::vector<NodePtr> dying;
  TakeChildren(kind_, dying);
  while (!dying.empty()) {
    NodePtr n = std::move(dying.back());
    dying.pop_back();
    if (n.use_count() == 1) TakeChildren(n->kind_, dying);
  }
}

std::string Node::Name() const {
  return std::visit(
      Overloaded{
          [](const tessellate::CubeSpec&) -> std::string { return "cube"; },
          [](const tessellate::SphereSpec&) -> std::string { return "sphere"; },
          [](const tessellate::CylinderSpec&) -> std::string { return "cylinder"; },
          [](const tessellate::PolyhedronSpec&) -> std::string { return "polyhedron"; },
          [](const tessellate::TorusSpec&) -> std::string { return "torus"; },
          [](const MeshLeaf&) -> std::string { return "mesh"; },
          [](const tessellate::PatchNetworkSpec&) -> std::string { return "patch_network"; },
          [](const TransformNode&) -> std::string { return "multmatrix"; },
          [](const BooleanNode& b) -> std::string { return ToString(b.op); },
          [](const ColorNode& c) -> std::string { return c.material ? "material" : "color"; },
          [](const ShapeLeaf& s) -> std::string { return s.name; },
          [](const OffsetNode&) -> std::string { return "offset"; },
          [](const LinearExtrudeNode&) -> std::string { return "linear_extrude"; },
          [](const RotateExtrudeNode&) -> std::string { return "rotate_extrude"; },
          [](const HullNode&) -> std::string { return "hull"; },
          [](const MinkowskiNode&) -> std::string { return "minkowski"; },
          [](const ProjectionNode&) -> std::string { return "projection"; },
          [](const ResizeNode&) -> std::string { return "resize"; }},
      kind_);
}

const std::vector<NodePtr>& Node::children() const {
  const std::vector<NodePtr>* c = MutableChildren(kind_);
  return c ? *c : kNoChildren;
}

bool Node::IsLeaf() const { return MutableChildren(kind_) == nullptr; }

NodePtr MakeNode(NodeKind kind, FileLoc loc) {
  return std::make_shared<const Node>(std::move(kind), std::move(loc));
}

NodePtr Cube(const kernel::Vec3& size, bool center, FileLoc loc) {
  return MakeNode(tessellate::CubeSpec{size, center}, std::move(loc));
}

NodePtr Sphere(double radius, tessellate::Fragments fragments, FileLoc loc) {
  return MakeNode(tessellate::SphereSpec{radius, fragments}, std::move(loc));
}

NodePtr Cylinder(double height, double r1, double r2, bool center, tessellate::Fragments fragments,
                 FileLoc loc) {
  return MakeNode(tessellate::CylinderSpec{height, r1, r2, center, fragments}, std::move(loc));
}

NodePtr Polyhedron(std::vector<kernel::Vec3> points, std::vector<std::vector<std::uint32_t>> faces,
                   FileLoc loc) {
  return MakeNode(tessellate::PolyhedronSpec{std::move(points), std::move(faces)}, std::move(loc));
}

NodePtr Torus(double majorRadius, double minorRadius, tessellate::Fragments fragments,
              FileLoc loc) {
  return MakeNode(tessellate::TorusSpec{majorRadius, minorRadius, fragments}, std::move(loc));
}

NodePtr FromMesh(std::shared_ptr<const kernel::Mesh> mesh, std::string name, FileLoc loc) {
  return MakeNode(MeshLeaf{std::move(mesh), std::move(name)}, std::move(loc));
}

NodePtr PatchSolid(std::shared_ptr<const surfaces::PatchNetwork> network,
                   tessellate::SurfaceTolerance tolerance, std::string name, FileLoc loc) {
  return MakeNode(tessellate::PatchNetworkSpec{std::move(network), tolerance, std::move(name)},
                  std::move(loc));
}

NodePtr Shape(kernel::Region2 region, std::string name, FileLoc loc) {
  return MakeNode(
      ShapeLeaf{std::make_shared<const kernel::Region2>(std::move(region)), std::move(name)},
      std::move(loc));
}

NodePtr Transformed(const kernel::Transform& xf, std::vector<NodePtr> children, FileLoc loc) {
  return MakeNode(TransformNode{xf, std::move(children)}, std::move(loc));
}

NodePtr Translate(const kernel::Vec3& t, std::vector<NodePtr> children, FileLoc loc) {
  return Transformed(kernel::Transform::Translate(t), std::move(children), std::move(loc));
}

NodePtr Rotate(const kernel::Vec3& degrees, std::vector<NodePtr> children, FileLoc loc) {
  return Transformed(kernel::Transform::RotateEuler(degrees), std::move(children), std::move(loc));
}

NodePtr Scale(const kernel::Vec3& s, std::vector<NodePtr> children, FileLoc loc) {
  return Transformed(kernel::Transform::Scale(s), std::move(children), std::move(loc));
}

NodePtr Mirror(const kernel::Vec3& normal, std::vector<NodePtr> children, FileLoc loc) {
  return Transformed(kernel::Transform::Mirror(normal), std::move(children), std::move(loc));
}

NodePtr Union(std::vector<NodePtr> children, FileLoc loc) {
  return MakeNode(BooleanNode{BooleanOp::kUnion, std::move(children)}, std::move(loc));
}

NodePtr Difference(std::vector<NodePtr> children, FileLoc loc) {
  return MakeNode(BooleanNode{BooleanOp::kDifference, std::move(children)}, std::move(loc));
}

NodePtr Intersection(std::vector<NodePtr> children, FileLoc loc) {
  return MakeNode(BooleanNode{BooleanOp::kIntersection, std::move(children)}, std::move(loc));
}

NodePtr Color(const kernel::Vec4& rgba, std::vector<NodePtr> children, FileLoc loc) {
  return MakeNode(ColorNode{rgba, std::move(children)}, std::move(loc));
}

NodePtr Material(const kernel::Vec4& rgba, std::uint32_t material, std::vector<NodePtr> children,
                 FileLoc loc) {
  return MakeNode(ColorNode{rgba, std::move(children), material}, std::move(loc));
}

bool SameParameters(const NodeKind& a, const NodeKind& b) {
  if (a.index() != b.index()) return false;
  return std::visit(
      [&](const auto& x) -> bool {
        using T = std::decay_t<decltype(x)>;
        const T& y = std::get<T>(b);
        if constexpr (std::is_same_v<T, MeshLeaf>) {
          if (x.mesh == y.mesh) return true;
          return x.mesh && y.mesh && x.mesh->positions == y.mesh->positions &&
                 x.mesh->triangles == y.mesh->triangles;
        } else if constexpr (std::is_same_v<T, ShapeLeaf>) {
          if (x.name != y.name) return false;
          if (x.region == y.region) return true;
          return x.region && y.region && *x.region == *y.region;
        } else if constexpr (std::is_same_v<T, TransformNode>) {
          return x.transform == y.transform;
        } else if constexpr (std::is_same_v<T, BooleanNode>) {
          return x.op == y.op;
        } else if constexpr (std::is_same_v<T, ColorNode>) {
          return x.rgba == y.rgba && x.material == y.material;
        } else if constexpr (std::is_same_v<T, OffsetNode>) {
          return x.amount == y.amount && x.join == y.join && x.fragments == y.fragments;
        } else if constexpr (std::is_same_v<T, LinearExtrudeNode> ||
                             std::is_same_v<T, RotateExtrudeNode>) {
          return x.spec == y.spec;
        } else if constexpr (std::is_same_v<T, HullNode> || std::is_same_v<T, MinkowskiNode>) {
          return true;
        } else if constexpr (std::is_same_v<T, ProjectionNode>) {
          return x.cut == y.cut;
        } else if constexpr (std::is_same_v<T, ResizeNode>) {
          return x.size == y.size && x.autoSize == y.autoSize;
        } else {
          return x == y;
        }
      },
      a);
}

Dimension DimensionOf(const NodePtr& root, std::unordered_map<const Node*, Dimension>& memo) {
  if (!root) return Dimension::kNone;
  detail::MemoizePostorder(root.get(), memo, [](const Node& n, const auto& known) {
    return std::visit(Overloaded{[](const ShapeLeaf&) { return Dimension::k2; },
                                 [](const OffsetNode&) { return Dimension::k2; },
                                 [](const ProjectionNode&) { return Dimension::k2; },
                                 [](const LinearExtrudeNode&) { return Dimension::k3; },
                                 [](const RotateExtrudeNode&) { return Dimension::k3; },
                                 [&](const auto& k) {
                                   if constexpr (requires { k.children; }) {
                                     for (const NodePtr& c : k.children)
                                       if (c && known.at(c.get()) != Dimension::kNone)
                                         return known.at(c.get());
                                     return Dimension::kNone;
                                   } else {
                                     return Dimension::k3;
                                   }
                                 }},
                      n.kind());
  });
  return memo.at(root.get());
}

Dimension DimensionOf(const NodePtr& root) {
  std::unordered_map<const Node*, Dimension> memo;
  return DimensionOf(root, memo);
}

std::size_t CountNodes(const NodePtr& root) {
  std::size_t n = 0;
  std::vector<const Node*> pending;
  if (root) pending.push_back(root.get());
  while (!pending.empty()) {
    const Node* node = pending.back();
    pending.pop_back();
    ++n;
    for (const NodePtr& c : node->children()) pending.push_back(c.get());
  }
  return n;
}

namespace {
void DumpOne(const NodePtr& node, std::size_t depth, std::ostringstream& out) {
  out << std::string(2 * depth, ' ') << node->Name();
  std::visit(
      Overloaded{
          [&](const tessellate::CubeSpec& s) {
            out << "([" << s.size.x << ", " << s.size.y << ", " << s.size.z
                << "], center=" << (s.center ? "true" : "false") << ")";
          },
          [&](const tessellate::SphereSpec& s) {
            out << "(r=" << s.radius << ", $fn=" << s.fragments.fn << ", $fa=" << s.fragments.fa
                << ", $fs=" << s.fragments.fs << ")";
          },
          [&](const tessellate::CylinderSpec& s) {
            out << "(h=" << s.height << ", r1=" << s.r1 << ", r2=" << s.r2
                << ", center=" << (s.center ? "true" : "false") << ", $fn=" << s.fragments.fn
                << ", $fa=" << s.fragments.fa << ", $fs=" << s.fragments.fs << ")";
          },
          [&](const tessellate::PolyhedronSpec& s) {
            out << "(points=" << s.points.size() << ", faces=" << s.faces.size() << ")";
          },
          [&](const tessellate::TorusSpec& s) {
            out << "(r1=" << s.majorRadius << ", r2=" << s.minorRadius << ", $fn=" << s.fragments.fn
                << ", $fa=" << s.fragments.fa << ", $fs=" << s.fragments.fs << ")";
          },
          [&](const MeshLeaf& m) {
            out << "(" << m.name << ", triangles=" << (m.mesh ? m.mesh->TriangleCount() : 0) << ")";
          },
          [&](const tessellate::PatchNetworkSpec& s) {
            out << "(" << s.name << ", patches=" << (s.network ? s.network->Patches().size() : 0)
                << ", $tol=" << s.tolerance.chordal << (s.tolerance.relative ? " (relative)" : "")
                << ", $ang=" << s.tolerance.angular << ")";
          },
          [&](const TransformNode& t) {
            out << "([";
            for (int r = 0; r < 4; ++r) {
              out << (r ? ", [" : "[");
              for (int c = 0; c < 4; ++c) out << (c ? ", " : "") << t.transform.At(r, c);
              out << "]";
            }
            out << "])";
          },
          [&](const BooleanNode&) { out << "()"; },
          [&](const ColorNode& c) {
            out << "([" << c.rgba.r << ", " << c.rgba.g << ", " << c.rgba.b << ", " << c.rgba.a
                << "]";
            if (c.material) out << ", material=" << *c.material;
            out << ")";
          },
          [&](const ShapeLeaf& l) {
            out << "(outlines=" << (l.region ? l.region->outlines.size() : 0)
                << ", vertices=" << (l.region ? l.region->VertexCount() : 0) << ")";
          },
          [&](const OffsetNode& o) {
            out << "(" << (o.join == OffsetJoin::kRound ? "r" : "delta") << "=" << o.amount
                << ", chamfer=" << (o.join == OffsetJoin::kChamfer ? "true" : "false")
                << ", $fn=" << o.fragments.fn << ", $fa=" << o.fragments.fa
                << ", $fs=" << o.fragments.fs << ")";
          },
          [&](const LinearExtrudeNode& e) {
            const tessellate::LinearExtrudeSpec& s = e.spec;
            out << "(height=" << s.height << ", center=" << (s.center ? "true" : "false")
                << ", twist=" << s.twist << ", slices=" << s.slices << ", segments=" << s.segments
                << ", scale=[" << s.scale.x << ", " << s.scale.y << "], v=[" << s.direction.x
                << ", " << s.direction.y << ", " << s.direction.z << "], $fn=" << s.fragments.fn
                << ", $fa=" << s.fragments.fa << ", $fs=" << s.fragments.fs << ")";
          },
          [&](const RotateExtrudeNode& e) {
            const tessellate::RotateExtrudeSpec& s = e.spec;
            out << "(angle=" << s.angle << ", start=" << s.start << ", $fn=" << s.fragments.fn
                << ", $fa=" << s.fragments.fa << ", $fs=" << s.fragments.fs << ")";
          },
          [&](const HullNode&) { out << "()"; }, [&](const MinkowskiNode&) { out << "()"; },
          [&](const ProjectionNode& p) { out << "(cut=" << (p.cut ? "true" : "false") << ")"; },
          [&](const ResizeNode& r) {
            out << "(newsize=[" << r.size.x << ", " << r.size.y << ", " << r.size.z << "], auto=["
                << r.autoSize[0] << ", " << r.autoSize[1] << ", " << r.autoSize[2] << "])";
          }},
      node->kind());
  out << "\n";
}
}  // namespace

std::string DumpTree(const NodePtr& root) {
  std::ostringstream out;
  // Preorder with an explicit stack (children pushed last-first), so depth costs no stack.
  std::vector<std::pair<const NodePtr*, std::size_t>> pending;
  if (root) pending.emplace_back(&root, 0);
  while (!pending.empty()) {
    auto [node, depth] = pending.back();
    pending.pop_back();
    DumpOne(*node, depth, out);
    const auto& children = (*node)->children();
    for (auto it = children.rbegin(); it != children.rend(); ++it)
      pending.emplace_back(&*it, depth + 1);
  }
  return out.str();
}

}  // namespace coons::csg
