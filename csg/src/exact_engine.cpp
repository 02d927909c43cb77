// The exact boolean engine: CGAL corefinement on Epeck surface meshes, with Nef polyhedra for
// what corefinement refuses (nef_fallback.cpp) and coplanar merging after every operation
// (coplanar_merge.cpp). Points stay exact from the leaves to ToMesh, the one rounding step.
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/manifoldness.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/box_intersection_d.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <unordered_map>

#include "coons/csg/boolean_engine.h"
#include "coons/kernel/aabb.h"
#include "coons/kernel/disjoint_sets.h"
#include "exact_mesh.h"
#include "progress_reporter.h"

namespace coons::csg {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using detail::ProgressRange;
using exact::FaceIndex;
using exact::Grown;
using exact::HalfedgeIndex;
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
  // A Nef solid also keeps its boundary as a surface mesh (touching parts apart, with
  // coincident vertices), which snapping and rounding work on; unset if converting failed.
  explicit ExactSolid(NefPtr nef) : nef_(std::move(nef)), box_(exact::NefBox(*nef_)) {
    if (Result<SM> m = exact::NefToMesh(*nef_); m.ok()) boundary_ = std::move(*m);
  }
  /// A Nef solid whose boundary is known already (a transformed copy's), or not wanted.
  ExactSolid(NefPtr nef, std::optional<SM> boundary)
      : nef_(std::move(nef)), boundary_(std::move(boundary)), box_(exact::NefBox(*nef_)) {}

  std::size_t TriangleCount() const override {
    return nef_ ? exact::NefFacetCount(*nef_) : mesh_.number_of_faces();
  }
  bool IsNef() const { return nef_ != nullptr; }
  const SM& mesh() const { return mesh_; }
  const NefPtr& nef() const { return nef_; }
  /// The surface: the mesh, or a Nef solid's boundary (nullptr if it could not be made).
  const SM* surface() const { return nef_ ? (boundary_ ? &*boundary_ : nullptr) : &mesh_; }
  const CGAL::Bbox_3& box() const { return box_; }
  bool Empty() const { return nef_ ? exact::NefEmpty(*nef_) : mesh_.number_of_faces() == 0; }
  exact::NefOperand AsNefOperand() const {
    return nef_ ? exact::NefOperand{nullptr, nef_} : exact::NefOperand{&mesh_, nullptr};
  }

 private:
  SM mesh_;
  NefPtr nef_;
  std::optional<SM> boundary_;
  CGAL::Bbox_3 box_;
};
using ExactPtr = std::shared_ptr<const ExactSolid>;

const ExactSolid& Cast(const SolidPtr& s) { return static_cast<const ExactSolid&>(*s); }

using FreshMap = SM::Property_map<FaceIndex, std::uint8_t>;

// `work` is a copy of `orig` in which some vertices may have moved: the faces around a moved
// vertex may have left their plane, so they lose their plane id.
void ForgetMovedPlanes(const SM& work, const SM& orig, SourceMap plane) {
  for (VertexIndex v : work.vertices()) {
    // Handle identity (CGAL::identical would compare the two points' addresses).
    if (work.point(v).identical(orig.point(v)) || work.halfedge(v) == SM::null_halfedge()) continue;
    for (FaceIndex f : CGAL::faces_around_target(work.halfedge(v), work))
      if (f != SM::null_face()) plane[f] = exact::kNoPlane;
  }
}

// Corefinement's own stages (intersection filtering, edge-face and coplanar-face intersections,
// face triangulation, output), reported as slices of one range. The slices' widths are guesses
// at their shares of the time; only the fraction depends on them.
class CorefinementProgress {
 public:
  enum Stage { kFiltering, kEdgeFace, kCoplanar, kTriangulating, kOutput };
  explicit CorefinementProgress(const ProgressRange& range) : range_(range) {}
  void Start(Stage stage, std::size_t steps) {
    range_.At(kBounds[stage]);
    counter_ = detail::StepCounter(range_.Part(kBounds[stage], kBounds[stage + 1]), steps);
  }
  void Step() { counter_.Step(); }
  void End(Stage stage) { range_.At(kBounds[stage + 1]); }

 private:
  static constexpr double kBounds[] = {0.0, 0.2, 0.45, 0.6, 0.9, 1.0};
  ProgressRange range_;
  detail::StepCounter counter_;
};

// Carries each face's source and plane ids onto the sub-faces corefinement cuts it into and
// onto the faces copied into the output mesh, and marks the faces it cuts or creates as
// fresh (for MergeCoplanarFaces). Constructing it prepares the two working copies: the
// second operand's plane ids move past the first's, so that ids stay unique to one input
// face, and a face with a vertex that is no longer the solid's own point (something moved
// it before corefinement) loses its plane id, since it may have left its plane.
class ProvenanceVisitor : public PMP::Corefinement::Default_visitor<SM> {
 public:
  // `progress` (may be null) receives corefinement's stages.
  ProvenanceVisitor(SM& a, const SM& origA, SM& b, const SM& origB, SM& out,
                    CorefinementProgress* progress)
      : a_(&a), b_(&b), maps_{Of(a), Of(b), Of(out)}, progress_(progress) {
    Distrust(a, origA, maps_[0]);
    Distrust(b, origB, maps_[1]);
    std::uint64_t next = 0;
    for (FaceIndex f : a.faces())
      if (maps_[0].plane[f] != exact::kNoPlane)
        next = std::max<std::uint64_t>(next, maps_[0].plane[f] + 1ull);
    std::uint64_t maxB = 0;
    for (FaceIndex f : b.faces())
      if (maps_[1].plane[f] != exact::kNoPlane)
        maxB = std::max<std::uint64_t>(maxB, maps_[1].plane[f]);
    if (next + maxB >= exact::kNoPlane) {
      // Ids would overflow (deep trees of shared subtrees): start b's faces afresh. They
      // lose only the shortcut, never a merge.
      for (FaceIndex f : b.faces()) maps_[1].plane[f] = exact::kNoPlane;
      return;
    }
    for (FaceIndex f : b.faces())
      if (maps_[1].plane[f] != exact::kNoPlane)
        maps_[1].plane[f] += static_cast<std::uint32_t>(next);
  }

  void before_subface_creations(FaceIndex split, SM& tm) {
    Maps& m = MapsOf(tm);
    pendingSource_ = m.source[split];
    pendingPlane_ = m.plane[split];
    m.fresh[split] = 1;
  }
  void after_subface_created(FaceIndex created, SM& tm) {
    Maps& m = MapsOf(tm);
    m.source[created] = pendingSource_;
    m.plane[created] = pendingPlane_;
    m.fresh[created] = 1;
  }
  void after_face_copy(FaceIndex from, const SM& tmFrom, FaceIndex to, SM& tmTo) {
    Maps &f = MapsOf(tmFrom), &t = MapsOf(tmTo);
    t.source[to] = f.source[from];
    t.plane[to] = f.plane[from];
    t.fresh[to] = f.fresh[from];
  }

  // Progress tracking (CGAL calls these on a const visitor).
  using Stage = CorefinementProgress::Stage;
  void start_filtering_intersections() const { Start(Stage::kFiltering, 0); }
  void end_filtering_intersections() const { End(Stage::kFiltering); }
  void start_handling_edge_face_intersections(std::size_t n) const { Start(Stage::kEdgeFace, n); }
  void edge_face_intersections_step() const { Step(); }
  void end_handling_edge_face_intersections() const { End(Stage::kEdgeFace); }
  void start_handling_intersection_of_coplanar_faces(std::size_t n) const {
    Start(Stage::kCoplanar, n);
  }
  void intersection_of_coplanar_faces_step() const { Step(); }
  void end_handling_intersection_of_coplanar_faces() const { End(Stage::kCoplanar); }
  void start_triangulating_faces(std::size_t n) const { Start(Stage::kTriangulating, n); }
  void triangulating_faces_step() const { Step(); }
  void end_triangulating_faces() const { End(Stage::kTriangulating); }
  void start_building_output() const { Start(Stage::kOutput, 0); }
  void end_building_output() const { End(Stage::kOutput); }

 private:
  struct Maps {
    SourceMap source, plane;
    FreshMap fresh;
  };
  static Maps Of(SM& m) {
    auto [fresh, created] = m.add_property_map<FaceIndex, std::uint8_t>(exact::kFreshProperty, 0);
    if (!created)
      for (FaceIndex f : m.faces()) fresh[f] = 0;
    return {Sources(m), exact::Planes(m), fresh};
  }
  static void Distrust(const SM& work, const SM& orig, Maps& m) {
    ForgetMovedPlanes(work, orig, m.plane);
  }
  Maps& MapsOf(const SM& tm) { return &tm == a_ ? maps_[0] : &tm == b_ ? maps_[1] : maps_[2]; }
  void Start(Stage stage, std::size_t steps) const {
    if (progress_) progress_->Start(stage, steps);
  }
  void Step() const {
    if (progress_) progress_->Step();
  }
  void End(Stage stage) const {
    if (progress_) progress_->End(stage);
  }

  const SM* a_;
  const SM* b_;
  Maps maps_[3];
  CorefinementProgress* progress_;
  std::uint32_t pendingSource_ = 0;
  std::uint32_t pendingPlane_ = exact::kNoPlane;
};

// Appends the faces of `src` for which `keep` holds (all if it is empty) to `dst`: parts
// disjoint from dst, so no intersection work is needed.
void AppendDisjoint(SM& dst, const SM& src, const std::function<bool(FaceIndex)>& keep = {}) {
  SourceMap dstSrc = Sources(dst), srcSrc = Sources(src);
  // The appended faces get plane ids past dst's, or none (kNoPlane) where src has none.
  SourceMap dstPlane = exact::Planes(dst), srcPlane = exact::Planes(src);
  std::uint64_t offset = 0;
  for (FaceIndex f : dst.faces())
    if (dstPlane[f] != exact::kNoPlane)
      offset = std::max<std::uint64_t>(offset, dstPlane[f] + 1ull);
  auto planeOf = [&](FaceIndex f) {
    const std::uint64_t id =
        srcPlane[f] == exact::kNoPlane ? exact::kNoPlane : srcPlane[f] + offset;
    return id >= exact::kNoPlane ? exact::kNoPlane : static_cast<std::uint32_t>(id);
  };
  std::unordered_map<VertexIndex, VertexIndex> vmap;
  auto vertex = [&](VertexIndex v) {
    auto [it, inserted] = vmap.try_emplace(v);
    if (inserted) it->second = dst.add_vertex(src.point(v));
    return it->second;
  };
  for (FaceIndex f : src.faces()) {
    if (keep && !keep(f)) continue;
    std::vector<VertexIndex> loop;
    for (VertexIndex v : CGAL::vertices_around_face(src.halfedge(f), src))
      loop.push_back(vertex(v));
    FaceIndex nf = dst.add_face(loop);
    if (nf != SM::null_face()) {
      dstSrc[nf] = srcSrc[f];
      dstPlane[nf] = planeOf(f);
    }
  }
}

// The connected components of a mesh (per face index) and their boxes.
struct Components {
  std::vector<std::uint32_t> of;
  std::vector<CGAL::Bbox_3> box;
};

Components FindComponents(const SM& m) {
  std::size_t n = 0;
  for (FaceIndex f : m.faces()) n = std::max<std::size_t>(n, static_cast<std::size_t>(f) + 1);
  kernel::DisjointSets sets(n);
  for (FaceIndex f : m.faces()) {
    for (HalfedgeIndex h : CGAL::halfedges_around_face(m.halfedge(f), m)) {
      FaceIndex g = m.face(m.opposite(h));
      if (g != SM::null_face())
        sets.Join(static_cast<std::uint32_t>(f), static_cast<std::uint32_t>(g));
    }
  }
  Components c;
  c.of.assign(n, UINT32_MAX);
  std::vector<std::uint32_t> idOfRoot(n, UINT32_MAX);
  for (FaceIndex f : m.faces()) {
    const std::uint32_t r = sets.Find(static_cast<std::uint32_t>(f));
    if (idOfRoot[r] == UINT32_MAX) {
      idOfRoot[r] = static_cast<std::uint32_t>(c.box.size());
      c.box.emplace_back();
    }
    c.of[f] = idOfRoot[r];
    for (VertexIndex v : CGAL::vertices_around_face(m.halfedge(f), m))
      c.box[idOfRoot[r]] += m.point(v).bbox();
  }
  return c;
}

ExactPtr EmptySolid() { return std::make_shared<const ExactSolid>(SM()); }

class ExactEngine final : public BooleanEngine {
 public:
  explicit ExactEngine(const ExactEngineOptions& options) : options_(options) {}
  std::string Name() const override { return "exact"; }
  using BooleanEngine::Boolean;
  using BooleanEngine::ToMeshWithRounding;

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
    exact::Planes(sm);  // every input face its own plane id
    if (!CGAL::is_closed(sm)) return MakeError(ErrorCode::kGeometry, "operand is not closed");
    return SolidPtr(std::make_shared<const ExactSolid>(std::move(sm)));
  }

  Result<SolidPtr> Boolean(BooleanOp op, const std::vector<SolidPtr>& operands,
                           const ProgressCallback& progress) override {
    if (operands.empty()) return SolidPtr(EmptySolid());
    detail::ProgressReporter reporter(progress);
    const ProgressRange range(reporter);
    std::vector<ExactPtr> solids;
    for (const SolidPtr& s : operands)
      solids.push_back(std::static_pointer_cast<const ExactSolid>(s));
    ExactPtr result = solids[0];
    if (op == BooleanOp::kDifference && solids.size() > 1) {
      // One pass: the first operand minus the union of all the others. The final difference
      // weighs as much as one level of the union's reduction.
      std::vector<ExactPtr> rest(solids.begin() + 1, solids.end());
      const double levels = ReductionLevels(rest.size());
      const double split = rest.size() > 1 ? levels / (levels + 1.0) : 0.0;
      ExactPtr cutter = rest[0];
      if (rest.size() > 1) {
        COONS_ASSIGN_OR_RETURN(cutter, Reduce(BooleanOp::kUnion, std::move(rest),
                                              "subtrahend union", range.Part(0, split)));
      }
      range.Task("difference", 0, 1, split);
      COONS_ASSIGN_OR_RETURN(
          result, Combine(BooleanOp::kDifference, solids[0], cutter, range.Part(split, 1.0)));
      range.Task("difference", 1, 1, 1.0);
    } else if (op != BooleanOp::kDifference) {
      COONS_ASSIGN_OR_RETURN(result, Reduce(op, std::move(solids), ToString(op), range));
    }
    range.At(1.0);
    return SolidPtr(result);
  }

  Result<SolidPtr> Transform(const SolidPtr& solid, const kernel::Transform& xf) override {
    if (!xf.IsAffine() || !xf.IsFinite() || xf.LinearDeterminant() == 0.0)
      return MakeError(ErrorCode::kInvalidArgument, "transform is singular or not affine");
    K::Aff_transformation_3 a(xf.At(0, 0), xf.At(0, 1), xf.At(0, 2), xf.At(0, 3), xf.At(1, 0),
                              xf.At(1, 1), xf.At(1, 2), xf.At(1, 3), xf.At(2, 0), xf.At(2, 1),
                              xf.At(2, 2), xf.At(2, 3), 1.0);
    const ExactSolid& s = Cast(solid);
    auto transformed = [&](const SM& mesh) {
      SM out = mesh;
      for (VertexIndex v : out.vertices()) out.point(v) = a.transform(out.point(v));
      if (xf.ReversesOrientation()) PMP::reverse_face_orientations(out);
      return out;
    };
    if (s.IsNef()) {
      std::optional<SM> boundary;
      if (const SM* surface = s.surface()) boundary = transformed(*surface);
      return SolidPtr(std::make_shared<const ExactSolid>(exact::NefTransform(*s.nef(), a),
                                                         std::move(boundary)));
    }
    return SolidPtr(std::make_shared<const ExactSolid>(transformed(s.mesh())));
  }

  Result<kernel::Mesh> ToMesh(const SolidPtr& solid) override {
    COONS_ASSIGN_OR_RETURN(Rounded r, ToMeshWithRounding(solid));
    return std::move(r.mesh);
  }

  Result<Rounded> ToMeshWithRounding(const SolidPtr& solid,
                                     const ProgressCallback& progress) override {
    detail::ProgressReporter reporter(progress);
    const ProgressRange range(reporter);
    const ExactSolid& s = Cast(solid);
    SM converted;
    const SM* surface = s.surface();
    if (!surface) {
      range.Phase(phase::kNefFallback);
      COONS_ASSIGN_OR_RETURN(converted, exact::NefToMesh(*s.nef()));
      surface = &converted;
    }
    // Slivers go before rounding, on a copy (the solid is immutable), if there are any.
    range.Phase(phase::kSliverRemoval, 0.1);
    const double tol = SnapTolerance(s.box(), s.box());
    if (exact::HasSlivers(*surface, tol)) {
      SM thinned = *surface;
      exact::RemoveSlivers(thinned, tol);
      converted = std::move(thinned);
      surface = &converted;
    }
    range.Phase(phase::kRounding, 0.5);
    const SM& sm = *surface;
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
    range.At(1.0);
    return r;
  }

 private:
  // Balanced reduction: operands are combined pairwise, level by level, so that the meshes
  // that meet stay of similar size (a left fold would corefine a growing result with every
  // small operand in turn). The pairing depends only on the operand order.
  // Progress: task `task`, one item per pairwise boolean; each level of the reduction weighs
  // alike (a level combines all the geometry once), each pair in it by its triangles.
  Result<ExactPtr> Reduce(BooleanOp op, std::vector<ExactPtr> level, std::string_view task,
                          const ProgressRange& progress) {
    const std::size_t total = level.size() - 1;
    const double levels = ReductionLevels(level.size());
    std::size_t done = 0;
    progress.Task(task, 0, total);
    for (int l = 0; level.size() > 1; ++l) {
      const ProgressRange levelRange = progress.Part(l / levels, (l + 1) / levels);
      std::vector<double> weight(level.size() / 2 + 1, 0.0);  // prefix sums of pair sizes
      if (progress.enabled()) {
        for (std::size_t i = 0; i + 1 < level.size(); i += 2)
          weight[i / 2 + 1] = weight[i / 2] + static_cast<double>(level[i]->TriangleCount() +
                                                                  level[i + 1]->TriangleCount());
      }
      const double sum = std::max(weight.back(), 1.0);
      std::vector<ExactPtr> next;
      for (std::size_t i = 0; i + 1 < level.size(); i += 2) {
        const ProgressRange pair = levelRange.Part(weight[i / 2] / sum, weight[i / 2 + 1] / sum);
        COONS_ASSIGN_OR_RETURN(ExactPtr c, Combine(op, level[i], level[i + 1], pair));
        next.push_back(std::move(c));
        pair.Task(task, ++done, total, 1.0);
      }
      if (level.size() % 2) next.push_back(level.back());
      level = std::move(next);
    }
    return level[0];
  }

  // Levels of Reduce on `n` operands (at least 1, so that it can divide).
  static double ReductionLevels(std::size_t n) {
    int levels = 0;
    for (; n > 1; n = (n + 1) / 2) ++levels;
    return std::max(levels, 1);
  }

  // Components of one operand whose boxes meet no component of the other are disjoint from
  // the other solid (its inside included: a shell inside another lies in that one's box), so
  // they need no intersection work; corefinement would classify each with a ray shot through
  // an exact AABB tree of the other. Combines the components that do overlap and adds the
  // others as the operation keeps them (union: both sides', difference: the first's,
  // intersection: none). nullopt when every component overlaps, or when the overlapping
  // parts needed the Nef fallback (then the whole operation goes the usual way). Boxes grow
  // by the snap tolerance `tol` of the whole operands, which the parts' operation also uses,
  // so that snapping sees every face it would have seen.
  std::optional<ExactPtr> CombineOverlappingParts(BooleanOp op, const ExactPtr& a,
                                                  const ExactPtr& b, double tol,
                                                  const ProgressRange& progress) {
    const Components ca = FindComponents(a->mesh()), cb = FindComponents(b->mesh());
    if (ca.box.size() + cb.box.size() <= 2) return std::nullopt;
    using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, std::uint32_t>;
    std::vector<Box> ba, bb;
    for (std::uint32_t i = 0; i < ca.box.size(); ++i) ba.emplace_back(Grown(ca.box[i], tol), i);
    for (std::uint32_t i = 0; i < cb.box.size(); ++i) bb.emplace_back(Grown(cb.box[i], tol), i);
    std::vector<char> hitA(ca.box.size(), 0), hitB(cb.box.size(), 0);
    CGAL::box_intersection_d(
        ba.begin(), ba.end(), bb.begin(), bb.end(),
        [&](const Box& x, const Box& y) { hitA[x.info()] = hitB[y.info()] = 1; });
    const auto all = [](const std::vector<char>& v) {
      return std::all_of(v.begin(), v.end(), [](char c) { return c != 0; });
    };
    if (all(hitA) && all(hitB)) return std::nullopt;
    auto part = [](const ExactSolid& s, const Components& c, const std::vector<char>& hit,
                   char want) {
      SM m;
      AppendDisjoint(m, s.mesh(), [&](FaceIndex f) { return hit[c.of[f]] == want; });
      return m;
    };
    Result<ExactPtr> core =
        Combine(op, std::make_shared<const ExactSolid>(part(*a, ca, hitA, 1)),
                std::make_shared<const ExactSolid>(part(*b, cb, hitB, 1)), progress, tol);
    if (!core.ok() || (*core)->IsNef()) return std::nullopt;
    SM out = (*core)->mesh();
    if (op != BooleanOp::kIntersection)
      AppendDisjoint(out, a->mesh(), [&](FaceIndex f) { return hitA[ca.of[f]] == 0; });
    if (op == BooleanOp::kUnion)
      AppendDisjoint(out, b->mesh(), [&](FaceIndex f) { return hitB[cb.of[f]] == 0; });
    return std::make_shared<const ExactSolid>(std::move(out));
  }

  Result<ExactPtr> ViaNef(BooleanOp op, const exact::NefOperand& a, const exact::NefOperand& b,
                          const ProgressRange& progress) {
    progress.Phase(phase::kNefFallback, kCorefinementStart);
    COONS_ASSIGN_OR_RETURN(exact::NefResult r, exact::NefBoolean(op, a, b));
    if (r.nef) return std::make_shared<const ExactSolid>(std::move(r.nef));
    progress.Phase(phase::kCoplanarMerging, kMergingStart);
    exact::MergeCoplanarFaces(*r.mesh);
    return std::make_shared<const ExactSolid>(std::move(*r.mesh));
  }

  // Where the phases of one Combine start, as fractions of its progress range.
  static constexpr double kCorefinementStart = 0.05;
  static constexpr double kMergingStart = 0.85;

  // `snapTolerance`: set only by CombineOverlappingParts for its inner call, with the outer
  // operands' tolerance; their snapping is done already.
  Result<ExactPtr> Combine(BooleanOp op, ExactPtr a, ExactPtr b, const ProgressRange& progress,
                           std::optional<double> snapTolerance = std::nullopt) {
    // Empty operands and disjoint boxes need no intersection work.
    if (b->Empty()) return op == BooleanOp::kIntersection ? EmptySolid() : a;
    if (a->Empty()) return op == BooleanOp::kUnion ? b : a;
    const double tol = snapTolerance ? *snapTolerance : SnapTolerance(a->box(), b->box());
    // Boxes further apart than the tolerance: nothing to intersect (nearer ones may be faces
    // an ulp apart, which snapping makes touch).
    const bool apart = !CGAL::do_overlap(Grown(a->box(), tol), Grown(b->box(), tol));
    if (apart && op == BooleanOp::kDifference) return a;
    if (apart && op == BooleanOp::kIntersection) return EmptySolid();
    // Snap once, at the outermost call, and even for operands that are apart: planes an ulp
    // apart that never met would stay apart, and a later operand bridging them could
    // coincide with neither.
    // Nef solids snap through their boundary meshes; a moved Nef operand is rebuilt from its
    // snapped boundary.
    if (!snapTolerance && a->surface() && b->surface()) {
      progress.Phase(phase::kSnapping);
      SM mb = *b->surface();
      if (exact::SnapNearCoplanar(mb, *a->surface(), tol) > 0) {
        if (b->IsNef()) {
          // Below, b only enters a Nef boolean: its own boundary is not needed.
          if (Result<NefPtr> nef = exact::NefFromMesh(mb); nef.ok())
            b = std::make_shared<const ExactSolid>(std::move(*nef), std::nullopt);
        } else {
          ForgetMovedPlanes(mb, b->mesh(), exact::Planes(mb));
          b = std::make_shared<const ExactSolid>(std::move(mb));
        }
      }
    }
    if (apart && !a->IsNef() && !b->IsNef()) {
      SM merged = a->mesh();
      AppendDisjoint(merged, b->mesh());
      return std::make_shared<const ExactSolid>(std::move(merged));
    }
    // A non-manifold operand stays in the Nef world: corefinement needs 2-manifold input.
    if (a->IsNef() || b->IsNef()) return ViaNef(op, a->AsNefOperand(), b->AsNefOperand(), progress);
    progress.Phase(phase::kCorefinement, kCorefinementStart);
    if (std::optional<ExactPtr> r = CombineOverlappingParts(op, a, b, tol, progress))
      return std::move(*r);
    // Corefinement refines both inputs in place; the solids are immutable, so work on copies.
    SM ma = a->mesh(), mb = b->mesh(), out;
    const exact::NefOperand nefB = b->AsNefOperand();
    Sources(out);
    CorefinementProgress stages(progress.Part(kCorefinementStart, kMergingStart));
    ProvenanceVisitor visitor(ma, a->mesh(), mb, b->mesh(), out,
                              progress.enabled() ? &stages : nullptr);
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
    // would not be 2-manifold): do this one operation with Nef polyhedra. It accepts results
    // with non-manifold vertices, though: parts that touch at a vertex share it, one fan of
    // its faces detached from the halfedge structure. Those go through Nef polyhedra too,
    // which hold them as they are. (Duplicating the vertex instead ended, a few operations
    // later, in a crash inside CGAL's own Nef-to-soup conversion, which is no longer used.)
    if (ok) {
      std::vector<HalfedgeIndex> pinched;
      PMP::non_manifold_vertices(out, std::back_inserter(pinched));
      ok = pinched.empty();
    }
    if (!ok) return ViaNef(op, a->AsNefOperand(), nefB, progress);
    progress.Phase(phase::kCoplanarMerging, kMergingStart);
    exact::CanonicalOrder(out);
    exact::MergeCoplanarFaces(out);
    return std::make_shared<const ExactSolid>(std::move(out));
  }

  double SnapTolerance(const CGAL::Bbox_3& a, const CGAL::Bbox_3& b) const {
    const CGAL::Bbox_3 box = a + b;
    kernel::AABB bounds;
    bounds.Extend({box.xmin(), box.ymin(), box.zmin()});
    bounds.Extend({box.xmax(), box.ymax(), box.zmax()});
    return options_.snapTolerance * bounds.ToleranceScale();
  }

  ExactEngineOptions options_;
};

}  // namespace

std::unique_ptr<BooleanEngine> MakeExactEngine(const ExactEngineOptions& options) {
  return std::make_unique<ExactEngine>(options);
}

}  // namespace coons::csg
