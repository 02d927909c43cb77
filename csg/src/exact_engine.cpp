// The exact boolean engine: CGAL corefinement on Epeck surface meshes. CGAL stays in this
// translation unit (it takes about a minute to compile; keep it alone).
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <unordered_map>

#include "coons/csg/boolean_engine.h"

namespace coons::csg {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using K = CGAL::Epeck;
using SM = CGAL::Surface_mesh<K::Point_3>;
using FaceIndex = SM::Face_index;
using VertexIndex = SM::Vertex_index;
using SourceMap = SM::Property_map<FaceIndex, std::uint32_t>;

constexpr const char* kSourceProperty = "f:coons_source";

SourceMap Sources(const SM& mesh) {
  // Surface_mesh property maps are handles; looking one up needs a non-const mesh even when
  // the map already exists.
  return const_cast<SM&>(mesh).add_property_map<FaceIndex, std::uint32_t>(kSourceProperty, 0).first;
}

class ExactSolid final : public Solid {
 public:
  explicit ExactSolid(SM mesh) : mesh_(std::move(mesh)) {
    for (VertexIndex v : mesh_.vertices()) box_ += mesh_.point(v).bbox();
  }
  std::size_t TriangleCount() const override { return mesh_.number_of_faces(); }
  const SM& mesh() const { return mesh_; }
  const CGAL::Bbox_3& box() const { return box_; }
  bool Empty() const { return mesh_.number_of_faces() == 0; }

 private:
  SM mesh_;
  CGAL::Bbox_3 box_;
};

const ExactSolid& Cast(const SolidPtr& s) { return static_cast<const ExactSolid&>(*s); }

// Carries each face's source id onto the sub-faces corefinement cuts it into and onto the
// faces copied into the output mesh.
struct SourceVisitor : public PMP::Corefinement::Default_visitor<SM> {
  std::uint32_t pending = 0;
  void before_subface_creations(FaceIndex split, SM& tm) { pending = Sources(tm)[split]; }
  void after_subface_created(FaceIndex created, SM& tm) { Sources(tm)[created] = pending; }
  void after_face_copy(FaceIndex from, const SM& tmFrom, FaceIndex to, SM& tmTo) {
    Sources(tmTo)[to] = Sources(tmFrom)[from];
  }
};

bool BoxesOverlap(const CGAL::Bbox_3& a, const CGAL::Bbox_3& b) { return CGAL::do_overlap(a, b); }

// Appends `src` to `dst` (disjoint solids: no intersection work needed).
void AppendDisjoint(SM& dst, const SM& src) {
  SourceMap dstSrc = Sources(dst), srcSrc = Sources(src);
  std::unordered_map<VertexIndex, VertexIndex> vmap;
  for (VertexIndex v : src.vertices()) vmap[v] = dst.add_vertex(src.point(v));
  for (FaceIndex f : src.faces()) {
    std::vector<VertexIndex> loop;
    for (VertexIndex v : CGAL::vertices_around_face(src.halfedge(f), src)) loop.push_back(vmap[v]);
    FaceIndex nf = dst.add_face(loop);
    if (nf != SM::null_face()) dstSrc[nf] = srcSrc[f];
  }
}

class ExactEngine final : public BooleanEngine {
 public:
  std::string Name() const override { return "exact"; }

  Result<SolidPtr> FromMesh(const kernel::Mesh& mesh) override {
    SM sm;
    SourceMap src = Sources(sm);
    std::vector<VertexIndex> vs;
    vs.reserve(mesh.positions.size());
    for (const kernel::Vec3& p : mesh.positions) vs.push_back(sm.add_vertex(K::Point_3(p.x, p.y, p.z)));
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
      const kernel::Triangle& tri = mesh.triangles[t];
      FaceIndex f = sm.add_face(vs[tri[0]], vs[tri[1]], vs[tri[2]]);
      if (f == SM::null_face()) {
        return MakeError(ErrorCode::kGeometry,
                         "operand is not a 2-manifold surface (triangle " + std::to_string(t) +
                             " cannot be joined to its neighbours)");
      }
      src[f] = mesh.SourceId(t);
    }
    if (!CGAL::is_closed(sm)) return MakeError(ErrorCode::kGeometry, "operand is not closed");
    return SolidPtr(std::make_shared<ExactSolid>(std::move(sm)));
  }

  Result<SolidPtr> Boolean(kernel::BooleanOp op, const std::vector<SolidPtr>& operands) override {
    if (operands.empty()) return SolidPtr(std::make_shared<ExactSolid>(SM()));
    std::shared_ptr<const ExactSolid> acc =
        std::static_pointer_cast<const ExactSolid>(operands[0]);
    for (std::size_t i = 1; i < operands.size(); ++i) {
      auto next = std::static_pointer_cast<const ExactSolid>(operands[i]);
      COONS_ASSIGN_OR_RETURN(acc, Combine(op, acc, next, i));
    }
    return SolidPtr(acc);
  }

  Result<SolidPtr> Transform(const SolidPtr& solid, const kernel::Transform& xf) override {
    if (!xf.IsAffine() || !xf.IsFinite() || xf.LinearDeterminant() == 0.0)
      return MakeError(ErrorCode::kInvalidArgument, "transform is singular or not affine");
    const auto& m = xf;
    K::Aff_transformation_3 a(m.At(0, 0), m.At(0, 1), m.At(0, 2), m.At(0, 3), m.At(1, 0),
                              m.At(1, 1), m.At(1, 2), m.At(1, 3), m.At(2, 0), m.At(2, 1),
                              m.At(2, 2), m.At(2, 3), 1.0);
    SM out = Cast(solid).mesh();
    for (VertexIndex v : out.vertices()) out.point(v) = a.transform(out.point(v));
    if (xf.ReversesOrientation()) PMP::reverse_face_orientations(out);
    return SolidPtr(std::make_shared<ExactSolid>(std::move(out)));
  }

  Result<kernel::Mesh> ToMesh(const SolidPtr& solid) override {
    const SM& sm = Cast(solid).mesh();
    SourceMap src = Sources(sm);
    kernel::Mesh out;
    std::unordered_map<VertexIndex, std::uint32_t> index;
    index.reserve(sm.number_of_vertices());
    for (VertexIndex v : sm.vertices()) {
      const K::Point_3& p = sm.point(v);
      index[v] = static_cast<std::uint32_t>(out.positions.size());
      out.positions.emplace_back(CGAL::to_double(p.x()), CGAL::to_double(p.y()),
                                 CGAL::to_double(p.z()));
    }
    for (FaceIndex f : sm.faces()) {
      std::vector<std::uint32_t> loop;
      for (VertexIndex v : CGAL::vertices_around_face(sm.halfedge(f), sm)) loop.push_back(index[v]);
      for (std::size_t k = 1; k + 1 < loop.size(); ++k) {
        out.triangles.push_back({loop[0], loop[k], loop[k + 1]});
        out.sourceIds.push_back(src[f]);
      }
    }
    return out;
  }

 private:
  Result<std::shared_ptr<const ExactSolid>> Combine(kernel::BooleanOp op,
                                                    std::shared_ptr<const ExactSolid> a,
                                                    std::shared_ptr<const ExactSolid> b,
                                                    std::size_t operandIndex) {
    using kernel::BooleanOp;
    // Empty operands and disjoint boxes need no intersection work.
    if (b->Empty()) {
      if (op == BooleanOp::kIntersection) return std::make_shared<const ExactSolid>(SM());
      return a;
    }
    if (a->Empty()) {
      if (op == BooleanOp::kUnion) return b;
      return a;
    }
    if (!BoxesOverlap(a->box(), b->box())) {
      if (op == BooleanOp::kDifference) return a;
      if (op == BooleanOp::kIntersection) return std::make_shared<const ExactSolid>(SM());
      SM merged = a->mesh();
      AppendDisjoint(merged, b->mesh());
      return std::make_shared<const ExactSolid>(std::move(merged));
    }
    // Corefinement refines both inputs in place; the solids are immutable, so work on copies.
    SM ma = a->mesh(), mb = b->mesh(), out;
    Sources(out);
    SourceVisitor visitor;
    bool ok = false;
    switch (op) {
      case BooleanOp::kUnion:
        ok = PMP::corefine_and_compute_union(ma, mb, out, CGAL::parameters::visitor(visitor));
        break;
      case BooleanOp::kDifference:
        ok = PMP::corefine_and_compute_difference(ma, mb, out, CGAL::parameters::visitor(visitor));
        break;
      case BooleanOp::kIntersection:
        ok = PMP::corefine_and_compute_intersection(ma, mb, out,
                                                     CGAL::parameters::visitor(visitor));
        break;
    }
    if (!ok) {
      return MakeError(ErrorCode::kGeometry,
                       std::string("exact ") + kernel::ToString(op) + " with operand " +
                           std::to_string(operandIndex) +
                           " failed: the result would not be 2-manifold (the operands touch "
                           "along an edge or at a vertex)");
    }
    return std::make_shared<const ExactSolid>(std::move(out));
  }
};

}  // namespace

std::unique_ptr<BooleanEngine> MakeExactEngine() { return std::make_unique<ExactEngine>(); }

}  // namespace coons::csg
