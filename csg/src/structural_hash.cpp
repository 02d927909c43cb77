#include "coons/csg/structural_hash.h"

#include <cstring>

#include "coons/kernel/overloaded.h"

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

std::uint64_t StructuralHash(const NodePtr& node,
                             std::unordered_map<const Node*, std::uint64_t>& memo) {
  if (node) {
    auto it = memo.find(node.get());
    if (it != memo.end()) return it->second;
  }
  Hasher h;
  if (!node) return h.h;
  h.U64(node->kind().index());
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
                        }},
             node->kind());
  h.U64(node->children().size());
  for (const NodePtr& c : node->children()) h.U64(StructuralHash(c, memo));
  memo[node.get()] = h.h;
  return h.h;
}

bool StructurallyEqual(const NodePtr& a, const NodePtr& b) {
  if (a == b) return true;
  if (!a || !b || a->kind().index() != b->kind().index()) return false;
  bool same = std::visit(
      Overloaded{[&](const MeshLeaf& m) {
                   const auto& o = std::get<MeshLeaf>(b->kind());
                   if (m.mesh == o.mesh) return true;
                   return m.mesh && o.mesh && m.mesh->positions == o.mesh->positions &&
                          m.mesh->triangles == o.mesh->triangles;
                 },
                 [&](const TransformNode& t) {
                   return t.transform == std::get<TransformNode>(b->kind()).transform;
                 },
                 [&](const BooleanNode& n) { return n.op == std::get<BooleanNode>(b->kind()).op; },
                 [&](const ColorNode& c) { return c.rgba == std::get<ColorNode>(b->kind()).rgba; },
                 [&](const auto& spec) {
                   using T = std::decay_t<decltype(spec)>;
                   return spec == std::get<T>(b->kind());
                 }},
      a->kind());
  if (!same || a->children().size() != b->children().size()) return false;
  for (std::size_t i = 0; i < a->children().size(); ++i)
    if (!StructurallyEqual(a->children()[i], b->children()[i])) return false;
  return true;
}

}  // namespace coons::csg
