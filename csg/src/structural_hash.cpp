#include "coons/csg/structural_hash.h"

#include <cstring>
#include <utility>
#include <vector>

#include "coons/kernel/overloaded.h"
#include "postorder.h"

namespace coons::csg {
namespace {

struct Hasher {
  std::uint64_t h = 0xcbf29ce484222325ull;
  void Bytes(const void* p, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 0x100000001b3ull;
  }
  void Num(double v) {
    if (v == 0.0) v = 0.0;  // +0 and -0 are the same parameter
    Bytes(&v, sizeof v);
  }
  void U64(std::uint64_t v) { Bytes(&v, sizeof v); }
  void Vec(const kernel::Vec3& v) {
    Num(v.x);
    Num(v.y);
    Num(v.z);
  }
  void Frag(const tessellate::Fragments& f) {
    Num(f.fn);
    Num(f.fa);
    Num(f.fs);
  }
};

}  // namespace

std::uint64_t StructuralHash(const NodePtr& node) {
  std::unordered_map<const Node*, std::uint64_t> memo;
  return StructuralHash(node, memo);
}

namespace {

// The hash of one node given its children's hashes.
std::uint64_t HashOne(const Node& node,
                      const std::unordered_map<const Node*, std::uint64_t>& memo) {
  Hasher h;
  h.U64(node.kind().index());
  std::visit(Overloaded{[&](const tessellate::CubeSpec& s) {
                          h.Vec(s.size);
                          h.U64(s.center);
                        },
                        [&](const tessellate::SphereSpec& s) {
                          h.Num(s.radius);
                          h.Frag(s.fragments);
                        },
                        [&](const tessellate::CylinderSpec& s) {
                          h.Num(s.height);
                          h.Num(s.r1);
                          h.Num(s.r2);
                          h.U64(s.center);
                          h.Frag(s.fragments);
                        },
                        [&](const tessellate::PolyhedronSpec& s) {
                          for (const auto& p : s.points) h.Vec(p);
                          for (const auto& f : s.faces) {
                            h.U64(f.size());
                            h.Bytes(f.data(), f.size() * sizeof f[0]);
                          }
                        },
                        [&](const tessellate::TorusSpec& s) {
                          h.Num(s.majorRadius);
                          h.Num(s.minorRadius);
                          h.Frag(s.fragments);
                        },
                        [&](const tessellate::PatchNetworkSpec& s) {
                          h.Num(s.tolerance.chordal);
                          h.U64(s.tolerance.relative);
                          h.Num(s.tolerance.angular);
                          if (!s.network) return;
                          for (const auto& p : s.network->Patches())
                            for (const auto& c : p.ControlPoints()) h.Vec(c);
                        },
                        [&](const MeshLeaf& m) {
                          if (!m.mesh) return;
                          for (const auto& p : m.mesh->positions) h.Vec(p);
                          h.Bytes(m.mesh->triangles.data(),
                                  m.mesh->triangles.size() * sizeof(kernel::Triangle));
                        },
                        [&](const TransformNode& t) {
                          for (int r = 0; r < 4; ++r)
                            for (int c = 0; c < 4; ++c) h.Num(t.transform.At(r, c));
                        },
                        [&](const BooleanNode& b) { h.U64(static_cast<std::uint64_t>(b.op)); },
                        [&](const ColorNode& c) {
                          h.Num(c.rgba.r);
                          h.Num(c.rgba.g);
                          h.Num(c.rgba.b);
                          h.Num(c.rgba.a);
                          h.U64(c.material ? *c.material + 1ull : 0ull);
                        },
                        [&](const ShapeLeaf& l) {
                          h.Bytes(l.name.data(), l.name.size());
                          if (!l.region) return;
                          for (const auto& o : l.region->outlines) {
                            h.U64(o.size());
                            for (const auto& p : o) {
                              h.Num(p.x);
                              h.Num(p.y);
                            }
                          }
                        },
                        [&](const OffsetNode& o) {
                          h.Num(o.amount);
                          h.U64(static_cast<std::uint64_t>(o.join));
                          h.Frag(o.fragments);
                        },
                        [&](const LinearExtrudeNode& e) {
                          const tessellate::LinearExtrudeSpec& s = e.spec;
                          h.Num(s.height);
                          h.U64(s.center);
                          h.Num(s.twist);
                          h.U64(static_cast<std::uint64_t>(s.slices));
                          h.U64(static_cast<std::uint64_t>(s.segments));
                          h.Num(s.scale.x);
                          h.Num(s.scale.y);
                          h.Vec(s.direction);
                          h.Frag(s.fragments);
                        },
                        [&](const RotateExtrudeNode& e) {
                          h.Num(e.spec.angle);
                          h.Num(e.spec.start);
                          h.Frag(e.spec.fragments);
                        },
                        [&](const HullNode&) {}, [&](const MinkowskiNode&) {},
                        [&](const ProjectionNode& p) { h.U64(p.cut); },
                        [&](const ResizeNode& r) {
                          h.Vec(r.size);
                          for (bool a : r.autoSize) h.U64(a);
                        }},
             node.kind());
  h.U64(node.children().size());
  for (const NodePtr& c : node.children()) h.U64(c ? memo.at(c.get()) : Hasher{}.h);
  return h.h;
}

}  // namespace

std::uint64_t StructuralHash(const NodePtr& node,
                             std::unordered_map<const Node*, std::uint64_t>& memo) {
  if (!node) return Hasher{}.h;
  // Children first, on an explicit stack: the depth of the tree costs no stack.
  detail::MemoizePostorder(node.get(), memo, HashOne);
  return memo.at(node.get());
}

namespace {

// Whether two nodes agree in kind, parameters and child count (not in their children).
bool SameNode(const Node& a, const Node& b) {
  if (a.kind().index() != b.kind().index()) return false;
  const bool same = SameParameters(a.kind(), b.kind());
  return same && a.children().size() == b.children().size();
}

}  // namespace

bool StructurallyEqual(const NodePtr& a, const NodePtr& b) {
  // Pairs still to compare, on an explicit stack (constant stack whatever the depth).
  std::vector<std::pair<const Node*, const Node*>> pending{{a.get(), b.get()}};
  while (!pending.empty()) {
    auto [x, y] = pending.back();
    pending.pop_back();
    if (x == y) continue;
    if (!x || !y || !SameNode(*x, *y)) return false;
    for (std::size_t i = 0; i < x->children().size(); ++i)
      pending.emplace_back(x->children()[i].get(), y->children()[i].get());
  }
  return true;
}

}  // namespace coons::csg
