// The exact boolean engine: CGAL corefinement on Epeck surface meshes, with Nef polyhedra for
// what corefinement refuses (nef_fallback.cpp) and coplanar merging after every operation
// (coplanar_merge.cpp). Points stay exact from the leaves to ToMesh, the one rounding step.
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <unordered_map>

#include "coons/csg/boolean_engine.h"
#include "exact_mesh.h"

namespace coons::csg {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using exact::FaceIndex;
using exact::K;
using exact::NefPtr;
using exact::SM;
using exact::SourceMap;
using exact::Sources;
using exact::VertexIndex;

// A solid as a surface mesh (the common case) or, when it is not a 2-manifold, as a Nef
// polyhedron.
class ExactSolid final : public Solid {
 public:
  explicit ExactSolid(SM mesh) : mesh_(std::move(mesh)) {
    for (VertexIndex v : mesh_.vertices()) box_ += mesh_.point(v).bbox();
  }
  explicit ExactSolid(NefPtr nef) : nef_(std::move(nef)), box_(exact::NefBox(*nef_)) {}

  std::size_t TriangleCount() const override {
    return nef_ ? exact::NefFacetCount(*nef_) : mesh_.number_of_faces();
  }
  bool IsNef() const { return nef_ != nullptr; }
  const SM& mesh() const { return mesh_; }
  const NefPtr& nef() const { return nef_; }
  const CGAL::Bbox_3& box() const { return box_; }
  bool Empty() const { return nef_ ? exact::NefEmpty(*nef_) : mesh_.number_of_faces() == 0; }
  exact::NefOperand AsNefOperand() const {
    return nef_ ? exact::NefOperand{nullptr, nef_} : exact::NefOperand{&mesh_, nullptr};
  }

 private:
  SM mesh_;
  NefPtr nef_;
  CGAL::Bbox_3 box_;
};
using ExactPtr = std::shared_ptr<const ExactSolid>;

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

ExactPtr EmptySolid() { return std::make_shared<const ExactSolid>(SM()); }

class ExactEngine final : public BooleanEngine {
 public:
  explicit ExactEngine(const ExactEngineOptions& options) : options_(options) {}
  std::string Name() const override { return "exact"; }

  Result<SolidPtr> FromMesh(const kernel::Mesh& mesh) override {
    SM sm;
    SourceMap src = Sources(sm);
    std::vector<VertexIndex> vs;
    vs.reserve(mesh.positions.size());
    for (const kernel::Vec3& p : mesh.positions)
      vs.push_back(sm.add_vertex(K::Point_3(p.x, p.y, p.z)));
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
      const kernel::Triangle& tri = mesh.triangles[t];
      FaceIndex f = sm.add_face(vs[tri[0]], vs[tri[1]], vs[tri[2]]);
      if (f == SM::null_face()) {
        return MakeError(ErrorCode::kGeometry, "operand is not a 2-manifold surface (triangle " +
                                                   std::to_string(t) +
                                                   " cannot be joined to its neighbours)");
      }
      src[f] = mesh.SourceId(t);
    }
    if (!CGAL::is_closed(sm)) return MakeError(ErrorCode::kGeometry, "operand is not closed");
    return SolidPtr(std::make_shared<const ExactSolid>(std::move(sm)));
  }

  Result<SolidPtr> Boolean(kernel::BooleanOp op, const std::vector<SolidPtr>& operands) override {
    using kernel::BooleanOp;
    if (operands.empty()) return SolidPtr(EmptySolid());
    std::vector<ExactPtr> solids;
    for (const SolidPtr& s : operands)
      solids.push_back(std::static_pointer_cast<const ExactSolid>(s));
    if (op == BooleanOp::kDifference) {
      // One pass: the first operand minus the union of all the others.
      if (solids.size() == 1) return SolidPtr(solids[0]);
      std::vector<ExactPtr> rest(solids.begin() + 1, solids.end());
      COONS_ASSIGN_OR_RETURN(ExactPtr cutter, Reduce(BooleanOp::kUnion, std::move(rest)));
      COONS_ASSIGN_OR_RETURN(ExactPtr result, Combine(BooleanOp::kDifference, solids[0], cutter));
      return SolidPtr(result);
    }
    COONS_ASSIGN_OR_RETURN(ExactPtr result, Reduce(op, std::move(solids)));
    return SolidPtr(result);
  }

  Result<SolidPtr> Transform(const SolidPtr& solid, const kernel::Transform& xf) override {
    if (!xf.IsAffine() || !xf.IsFinite() || xf.LinearDeterminant() == 0.0)
      return MakeError(ErrorCode::kInvalidArgument, "transform is singular or not affine");
    K::Aff_transformation_3 a(xf.At(0, 0), xf.At(0, 1), xf.At(0, 2), xf.At(0, 3), xf.At(1, 0),
                              xf.At(1, 1), xf.At(1, 2), xf.At(1, 3), xf.At(2, 0), xf.At(2, 1),
                              xf.At(2, 2), xf.At(2, 3), 1.0);
    const ExactSolid& s = Cast(solid);
    if (s.IsNef())
      return SolidPtr(std::make_shared<const ExactSolid>(exact::NefTransform(*s.nef(), a)));
    SM out = s.mesh();
    for (VertexIndex v : out.vertices()) out.point(v) = a.transform(out.point(v));
    if (xf.ReversesOrientation()) PMP::reverse_face_orientations(out);
    return SolidPtr(std::make_shared<const ExactSolid>(std::move(out)));
  }

  Result<kernel::Mesh> ToMesh(const SolidPtr& solid) override {
    COONS_ASSIGN_OR_RETURN(Rounded r, ToMeshWithRounding(solid));
    return std::move(r.mesh);
  }

  Result<Rounded> ToMeshWithRounding(const SolidPtr& solid) override {
    const ExactSolid& s = Cast(solid);
    SM converted;
    if (s.IsNef()) {
      COONS_ASSIGN_OR_RETURN(converted, exact::NefToMesh(*s.nef()));
    }
    const SM& sm = s.IsNef() ? converted : s.mesh();
    SourceMap src = Sources(sm);
    kernel::Mesh out;
    // A coordinate is certainly exact when its interval approximation is a single double;
    // otherwise it counts as moved (it may still be exact: the test never forces an exact
    // evaluation).
    std::vector<std::uint8_t> moved;
    moved.reserve(sm.number_of_vertices());
    auto exactDouble = [](const auto& interval) { return interval.inf() == interval.sup(); };
    // Vertices are numbered in order of first use, so isolated vertices (corefinement can
    // leave some) do not reach the output.
    std::unordered_map<VertexIndex, std::uint32_t> index;
    index.reserve(sm.number_of_vertices());
    auto vertex = [&](VertexIndex v) {
      auto [it, inserted] = index.try_emplace(v, static_cast<std::uint32_t>(out.positions.size()));
      if (inserted) {
        const K::Point_3& p = sm.point(v);
        out.positions.emplace_back(CGAL::to_double(p.x()), CGAL::to_double(p.y()),
                                   CGAL::to_double(p.z()));
        const auto& a = p.approx();
        moved.push_back(!(exactDouble(a.x()) && exactDouble(a.y()) && exactDouble(a.z())));
      }
      return it->second;
    };
    for (FaceIndex f : sm.faces()) {
      std::vector<std::uint32_t> loop;
      for (VertexIndex v : CGAL::vertices_around_face(sm.halfedge(f), sm))
        loop.push_back(vertex(v));
      for (std::size_t k = 1; k + 1 < loop.size(); ++k) {
        out.triangles.push_back({loop[0], loop[k], loop[k + 1]});
        out.sourceIds.push_back(src[f]);
      }
    }
    Rounded r{std::move(out), std::nullopt};
    // A corefinement result is free of self-intersections when its operands are. A
    // converted Nef solid is not: the copies of a split non-manifold edge coincide.
    if (!s.IsNef()) r.movedVertices = std::move(moved);
    return r;
  }

 private:
  // Balanced reduction: operands are combined pairwise, level by level, so that the meshes
  // that meet stay of similar size (a left fold would corefine a growing result with every
  // small operand in turn). The pairing depends only on the operand order.
  Result<ExactPtr> Reduce(kernel::BooleanOp op, std::vector<ExactPtr> level) {
    while (level.size() > 1) {
      std::vector<ExactPtr> next;
      for (std::size_t i = 0; i + 1 < level.size(); i += 2) {
        COONS_ASSIGN_OR_RETURN(ExactPtr c, Combine(op, level[i], level[i + 1]));
        next.push_back(std::move(c));
      }
      if (level.size() % 2) next.push_back(level.back());
      level = std::move(next);
    }
    return level[0];
  }

  Result<ExactPtr> ViaNef(kernel::BooleanOp op, const exact::NefOperand& a,
                          const exact::NefOperand& b) {
    COONS_ASSIGN_OR_RETURN(exact::NefResult r, exact::NefBoolean(op, a, b));
    if (r.nef) return std::make_shared<const ExactSolid>(std::move(r.nef));
    exact::MergeCoplanarFaces(*r.mesh);
    return std::make_shared<const ExactSolid>(std::move(*r.mesh));
  }

  Result<ExactPtr> Combine(kernel::BooleanOp op, ExactPtr a, ExactPtr b) {
    using kernel::BooleanOp;
    // Empty operands and disjoint boxes need no intersection work.
    if (b->Empty()) return op == BooleanOp::kIntersection ? EmptySolid() : a;
    if (a->Empty()) return op == BooleanOp::kUnion ? b : a;
    if (!CGAL::do_overlap(a->box(), b->box())) {
      if (op == BooleanOp::kDifference) return a;
      if (op == BooleanOp::kIntersection) return EmptySolid();
      if (!a->IsNef() && !b->IsNef()) {
        SM merged = a->mesh();
        AppendDisjoint(merged, b->mesh());
        return std::make_shared<const ExactSolid>(std::move(merged));
      }
    }
    // A non-manifold operand stays in the Nef world: corefinement needs 2-manifold input.
    if (a->IsNef() || b->IsNef()) return ViaNef(op, a->AsNefOperand(), b->AsNefOperand());
    // Corefinement refines both inputs in place; the solids are immutable, so work on copies.
    SM ma = a->mesh(), mb = b->mesh(), out;
    std::optional<SM> snapped;
    if (exact::SnapNearCoplanar(mb, ma, SnapTolerance(a->box(), b->box())) > 0) snapped = mb;
    const exact::NefOperand nefB =
        snapped ? exact::NefOperand{&*snapped, nullptr} : b->AsNefOperand();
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
        ok =
            PMP::corefine_and_compute_intersection(ma, mb, out, CGAL::parameters::visitor(visitor));
        break;
    }
    // Corefinement refuses touching configurations (shared edges or vertices, results that
    // would not be 2-manifold): do this one operation with Nef polyhedra.
    if (!ok) return ViaNef(op, a->AsNefOperand(), nefB);
    exact::MergeCoplanarFaces(out);
    return std::make_shared<const ExactSolid>(std::move(out));
  }

  double SnapTolerance(const CGAL::Bbox_3& a, const CGAL::Bbox_3& b) const {
    const CGAL::Bbox_3 box = a + b;
    double size = 0.0, diag2 = 0.0;
    for (int i = 0; i < 3; ++i) {
      size = std::max({size, std::abs(box.min(i)), std::abs(box.max(i))});
      diag2 += (box.max(i) - box.min(i)) * (box.max(i) - box.min(i));
    }
    return options_.snapTolerance * std::max(size, std::sqrt(diag2));
  }

  ExactEngineOptions options_;
};

}  // namespace

std::unique_ptr<BooleanEngine> MakeExactEngine(const ExactEngineOptions& options) {
  return std::make_unique<ExactEngine>(options);
}

}  // namespace coons::csg
