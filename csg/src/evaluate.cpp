#include "coons/csg/evaluate.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <unordered_map>
#include <unordered_set>

#include "axis_snap.h"
#include "coons/csg/structural_hash.h"
#include "coons/kernel/edge_collapse.h"
#include "coons/kernel/format.h"
#include "coons/kernel/large_stack.h"
#include "coons/kernel/mesh_checks.h"
#include "coons/kernel/mesh_measures.h"
#include "coons/kernel/overloaded.h"
#include "coons/kernel/weld.h"
#include "coons/tessellate/primitives.h"
#include "coplanarity.h"
#include "derived_solids.h"
#include "evaluation_progress.h"
#include "node_path.h"
#include "postorder.h"
#include "rounding_repair.h"

namespace coons::csg {
namespace detail {

// What the enclosing color() nodes give the leaves below them: a colour and an opaque
// material id (SourceInfo::material).
struct Paint {
  std::optional<kernel::Vec4> color;
  std::optional<std::uint32_t> material;
  bool operator==(const Paint&) const = default;
};

// A subtree's value: a plain mesh as long as no boolean has combined it with anything (so a
// lone open surface can still be exported), or an engine solid once one has.
struct Value {
  kernel::Mesh mesh;
  SolidPtr solid;
  // For a leaf: its mesh before the accumulated transform `leafXf`, which the engine applies
  // itself when the leaf becomes a solid, unless `mesh` (transformed in doubles) kept every
  // planar face planar. Rounding a rotation to doubles can bend a planar face by an ulp (four
  // rotated corners of a square are often not coplanar in doubles), and no later snapping
  // could make a bent face coincide with another operand's.
  std::shared_ptr<const kernel::Mesh> leaf;
  kernel::Transform leafXf;
  // For a leaf whose mesh the user gave (polyhedron, imported mesh): the leaf node, so that
  // its self-intersection test runs once per node, however many copies the tree holds.
  const Node* userMesh = nullptr;
  // Bounds the subtree's solid (the union of its operands' boxes once combined): whether a
  // self-intersecting user mesh can meet another operand.
  kernel::AABB box;
  bool IsSolid() const { return solid != nullptr; }
  bool Empty() const { return solid ? solid->TriangleCount() == 0 : mesh.Empty(); }
};

}  // namespace detail

struct EvalCache::Impl {
  struct Entry {
    NodePtr node;
    kernel::Transform xf;
    detail::Paint paint;
    std::string engine;
    detail::Value value;
  };
  struct SourceEntry {
    NodePtr leaf;
    detail::Paint paint;
    std::uint32_t id;
  };
  std::unordered_map<std::uint64_t, std::vector<Entry>> entries;
  std::unordered_map<std::uint64_t, std::vector<SourceEntry>> sourceIndex;
  std::vector<SourceInfo> sources;
  Stats stats;
};

EvalCache::EvalCache() : impl_(std::make_unique<Impl>()) {}
EvalCache::~EvalCache() = default;

EvalCache::Stats EvalCache::stats() const {
  Stats s = impl_->stats;
  s.entries = 0;
  for (const auto& [k, v] : impl_->entries) s.entries += v.size();
  return s;
}

void EvalCache::Clear() {
  impl_->entries.clear();
  impl_->stats = {};
}

namespace {

using detail::Paint;
using detail::Value;

std::uint64_t Mix(std::uint64_t h, const void* p, std::size_t n) {
  const auto* b = static_cast<const unsigned char*>(p);
  for (std::size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 0x100000001b3ull;
  return h;
}

std::uint64_t KeyOf(std::uint64_t nodeHash, const kernel::Transform& xf, const Paint& paint) {
  std::uint64_t h = Mix(0xcbf29ce484222325ull, &nodeHash, sizeof nodeHash);
  h = Mix(h, &xf.matrix(), sizeof(kernel::Mat4));
  if (paint.color) h = Mix(h, &*paint.color, sizeof(kernel::Vec4));
  if (paint.material) h = Mix(h, &*paint.material, sizeof(std::uint32_t));
  return h;
}

// Node appearances under `node`, as the evaluation visits them (a shared subtree once per
// appearance; a cache hit counts its whole subtree), saturating. Memoized in `memo`, so that
// a tree that shares subtrees costs one visit per distinct node, not one per appearance
// (exponential in depth), and deep trees cost no stack.
std::size_t CountSteps(const NodePtr& node, std::unordered_map<const Node*, std::size_t>& memo) {
  detail::MemoizePostorder(node.get(), memo, [](const Node& n, const auto& counted) {
    std::size_t count = 1;
    for (const NodePtr& c : n.children()) {
      if (!c) continue;
      const std::size_t sub = counted.at(c.get());
      count = sub > SIZE_MAX - count ? SIZE_MAX : count + sub;
    }
    return count;
  });
  return memo.at(node.get());
}

class Evaluator {
 public:
  Evaluator(BooleanEngine& engine, const EvaluateOptions& options, EvalCache::Impl& cache,
            const NodePtr& root)
      : engine_(engine),
        options_(options),
        cache_(cache),
        progress_(root, options.progress, CountSteps(root, steps_)) {}

  Result<Value> Eval(const NodePtr& node, const std::string& label, const kernel::Transform& xf,
                     const Paint& paint, std::vector<std::string>& path) {
    const std::uint64_t key = KeyOf(StructuralHash(node, hashes_), xf, paint);
    auto& bucket = cache_.entries[key];
    for (const auto& e : bucket) {
      if (e.xf == xf && e.paint == paint && e.engine == engine_.Name() &&
          StructurallyEqual(e.node, node)) {
        ++cache_.stats.hits;
        done_ += CountSteps(node, steps_) - 1;
        Step(*node, true, path);
        return e.value;
      }
    }
    ++cache_.stats.misses;
    path.push_back(label);
    Result<Value> r = EvalKind(node, xf, paint, path);
    path.pop_back();
    Step(*node, false, path);
    if (!r.ok()) return std::move(r).error().At(node->loc()).WithParent(label);
    cache_.entries[key].push_back({node, xf, paint, engine_.Name(), *r});
    return r;
  }

  std::vector<SourceInfo> Sources() const { return cache_.sources; }
  std::vector<Error> TakeWarnings() { return std::move(warnings_); }

  Result<kernel::Mesh> Finish(Value v) {
    const detail::ProgressRange finish = progress_.Finish();
    if (!v.IsSolid()) {
      finish.At(1.0);
      return std::move(v.mesh);
    }
    COONS_ASSIGN_OR_RETURN(
        BooleanEngine::Rounded r,
        engine_.ToMeshWithRounding(v.solid, detail::ForwardTo(finish.Part(0.0, 0.5), "rounding")));
    finish.Phase(phase::kChecks, 0.5);
    Result<kernel::Mesh> repaired =
        RepairRoundedResult(std::move(r.mesh), r.movedVertices, finish, repairs_, warnings_);
    finish.At(1.0);
    return repaired;
  }

  std::vector<std::string> TakeRepairs() { return std::move(repairs_); }

 private:
  void Step(const Node& node, bool cacheHit, const std::vector<std::string>& path) {
    ++done_;
    progress_.NodeDone(node, cacheHit, done_, path);
  }

  Result<Value> Leaf(const NodePtr& node, Result<kernel::Mesh> mesh, const kernel::Transform& xf,
                     const Paint& paint, const std::vector<std::string>& path) {
    if (!mesh.ok()) return std::move(mesh).error();
    // One source per structurally equal leaf and colour: every copy of a leaf (the same
    // NodePtr under several transforms, or the same primitive written twice) is the same
    // surface material, so coplanar faces of its copies can merge.
    const std::uint64_t skey = KeyOf(StructuralHash(node, hashes_), kernel::Transform(), paint);
    std::uint32_t id = UINT32_MAX;
    for (const auto& e : cache_.sourceIndex[skey])
      if (e.paint == paint && StructurallyEqual(e.leaf, node)) id = e.id;
    if (id == UINT32_MAX) {
      id = static_cast<std::uint32_t>(cache_.sources.size());
      cache_.sources.push_back(
          SourceInfo{node->Name(), node->loc(), paint.color, path, paint.material});
      cache_.sourceIndex[skey].push_back({node, paint, id});
    }
    auto leaf = std::make_shared<kernel::Mesh>(std::move(mesh).value());
    leaf->SetSourceId(id);
    Value v;
    v.mesh = xf.IsIdentity() ? *leaf : leaf->Transformed(xf);
    v.box = kernel::Bounds(v.mesh);
    // Finite parameters and transforms can still overflow together (scale(1e300) of a size
    // 1e10): no engine or writer can take an infinite coordinate.
    for (const kernel::Vec3& p : v.mesh.positions)
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
        return MakeError(
            ErrorCode::kInvalidArgument,
            "the transformed " + node->Name() + " has a coordinate beyond the range of doubles");
    v.leaf = std::move(leaf);
    v.leafXf = xf;
    if (std::holds_alternative<tessellate::PolyhedronSpec>(node->kind()) ||
        std::holds_alternative<MeshLeaf>(node->kind()))
      v.userMesh = node.get();
    return v;
  }

  Result<Value> EvalKind(const NodePtr& node, const kernel::Transform& xf, const Paint& paint,
                         std::vector<std::string>& path) {
    return std::visit(
        Overloaded{
            [&](const tessellate::CubeSpec& s) {
              return Leaf(node, tessellate::CubeMesh(s), xf, paint, path);
            },
            [&](const tessellate::SphereSpec& s) {
              return Leaf(node, tessellate::SphereMesh(s), xf, paint, path);
            },
            [&](const tessellate::CylinderSpec& s) {
              return Leaf(node, tessellate::CylinderMesh(s), xf, paint, path);
            },
            [&](const tessellate::PolyhedronSpec& s) {
              return Leaf(node, tessellate::PolyhedronMesh(s), xf, paint, path);
            },
            [&](const tessellate::TorusSpec& s) {
              return Leaf(node, tessellate::TorusMesh(s), xf, paint, path);
            },
            [&](const tessellate::PatchNetworkSpec& s) {
              return Leaf(node, tessellate::PatchNetworkMesh(s), xf, paint, path);
            },
            [&](const MeshLeaf& m) -> Result<Value> {
              if (!m.mesh) return MakeError(ErrorCode::kInvalidArgument, "mesh leaf has no mesh");
              return Leaf(node, *m.mesh, xf, paint, path);
            },
            [&](const TransformNode& t) -> Result<Value> {
              if (!t.transform.IsFinite())
                return MakeError(ErrorCode::kInvalidArgument,
                                 "transform matrix has a non-finite entry");
              kernel::Transform composed = xf * t.transform;
              if (!composed.IsFinite())
                return MakeError(ErrorCode::kInvalidArgument,
                                 "transform overflows the range of doubles combined with the "
                                 "transforms above it");
              if (std::abs(composed.LinearDeterminant()) < 1e-300 || !t.transform.Inverse()) {
                warnings_.push_back(
                    MakeError(ErrorCode::kGeometry,
                              "transform is singular (determinant 0): its children flatten to "
                              "zero volume and are dropped")
                        .At(node->loc()));
                return Value{};
              }
              return Combine(BooleanOp::kUnion, node, xf * t.transform, paint, path);
            },
            [&](const BooleanNode& b) { return Combine(b.op, node, xf, paint, path); },
            [&](const ColorNode& c) {
              // The outermost colour and material win (as OpenSCAD's outer color() does): an
              // inner node only fills in what no outer one set.
              Paint inner = paint;
              if (!inner.color) inner.color = c.rgba;
              if (!inner.material) inner.material = c.material;
              return Combine(BooleanOp::kUnion, node, xf, inner, path);
            },
            [&](const auto&) -> Result<Value> {
              if (!detail::IsDerivedSolid(*node))
                return MakeError(ErrorCode::kInternal,
                                 "the 2D " + node->Name() + " reached a 3D evaluation");
              detail::DerivedContext ctx = Derived(path);
              return Leaf(node, detail::DerivedSolidMesh(node, ctx), xf, paint, path);
            }},
        node->kind());
  }

  // What 2D evaluation needs: 3D children (projection's) evaluated here, under no transform.
  detail::ShapeContext Shapes(std::vector<std::string>& path) {
    detail::ShapeContext ctx;
    ctx.solidOf = [this, &path](const Node& parent) { return SolidOf(parent, path); };
    ctx.solidOfChild = [this, &path](const Node& parent, std::size_t i) {
      return SolidOfChild(parent, i, path);
    };
    ctx.warnings = &warnings_;
    ctx.dimensions = &dimensions_;
    return ctx;
  }

  detail::DerivedContext Derived(std::vector<std::string>& path) {
    detail::DerivedContext ctx;
    ctx.shapes = Shapes(path);
    ctx.unite = [this](std::vector<kernel::Mesh> meshes) { return Unite(std::move(meshes)); };
    ctx.maxTriangles = options_.maxTriangles ? options_.maxTriangles : UINT64_MAX;
    return ctx;
  }

  Result<kernel::Mesh> MeshOf(Value v) {
    if (!v.IsSolid()) return std::move(v.mesh);
    return engine_.ToMesh(v.solid);
  }

  // The union of `parent`'s 3D children under no transform, rounded to a mesh.
  Result<kernel::Mesh> SolidOf(const Node& parent, std::vector<std::string>& path) {
    std::vector<Value> values;
    const auto& children = parent.children();
    for (std::size_t i = 0; i < children.size(); ++i) {
      if (!children[i] || DimensionOf(children[i], dimensions_) != Dimension::k3) continue;
      COONS_ASSIGN_OR_RETURN(Value v, Eval(children[i], detail::ChildLabel(i, *children[i]),
                                           kernel::Transform(), Paint{}, path));
      if (!v.Empty()) values.push_back(std::move(v));
    }
    if (values.empty()) return kernel::Mesh{};
    if (values.size() == 1) return MeshOf(std::move(values[0]));
    std::vector<kernel::Mesh> meshes;
    for (Value& v : values) {
      COONS_ASSIGN_OR_RETURN(kernel::Mesh m, MeshOf(std::move(v)));
      meshes.push_back(std::move(m));
    }
    return Unite(std::move(meshes));
  }

  Result<kernel::Mesh> SolidOfChild(const Node& parent, std::size_t i,
                                    std::vector<std::string>& path) {
    const NodePtr& c = parent.children().at(i);
    COONS_ASSIGN_OR_RETURN(Value v,
                           Eval(c, detail::ChildLabel(i, *c), kernel::Transform(), Paint{}, path));
    return MeshOf(std::move(v));
  }

  // The union of closed meshes by the engine, rounded to doubles.
  Result<kernel::Mesh> Unite(std::vector<kernel::Mesh> meshes) {
    if (meshes.empty()) return kernel::Mesh{};
    if (meshes.size() == 1) return std::move(meshes[0]);
    std::vector<SolidPtr> solids;
    for (const kernel::Mesh& m : meshes) {
      COONS_ASSIGN_OR_RETURN(SolidPtr s, engine_.FromMesh(m));
      solids.push_back(std::move(s));
    }
    COONS_ASSIGN_OR_RETURN(SolidPtr u, engine_.Boolean(BooleanOp::kUnion, solids, {}));
    return engine_.ToMesh(u);
  }

 public:
  // The region of a 2D root.
  Result<kernel::Region2> EvalShapeRoot(const NodePtr& root) {
    std::vector<std::string> path;
    detail::ShapeContext ctx = Shapes(path);
    return detail::EvaluateShape(root, kernel::Transform(), ctx);
  }
  Dimension DimensionOfNode(const NodePtr& n) { return DimensionOf(n, dimensions_); }

 private:
  // `meetsOthers`: the operand's box overlaps another operand's, so the engine intersects it.
  Result<SolidPtr> ToSolid(Value& v, const NodePtr& child, std::size_t index, const char* opName,
                           bool meetsOthers) {
    if (v.IsSolid()) return v.solid;
    kernel::MeshCheckOptions checks;
    checks.selfIntersections = false;
    kernel::MeshReport report = kernel::CheckMesh(v.mesh, checks);
    auto fail = [&](const std::string& why) {
      return MakeError(ErrorCode::kGeometry, "operand " + std::to_string(index) + " (" +
                                                 child->Name() + ") of " + opName + " " + why)
          .At(child->loc())
          .WithParent(detail::ChildLabel(index, *child));
    };
    if (!report.Closed()) {
      return fail("is not closed: " + std::to_string(report.boundaryEdgeCount) +
                  " boundary edges, " + std::to_string(report.nonManifoldEdgeCount) +
                  " non-manifold edges");
    }
    if (report.degenerateCount > 0)
      return fail("has " + std::to_string(report.degenerateCount) +
                  " degenerate (zero-area) triangles");
    if (!report.Oriented())
      return fail("is not consistently oriented: " + std::to_string(report.misorientedEdgeCount) +
                  " edges");
    // Corefinement requires operands free of self-intersections, and the check of the result
    // only looks where rounding moved vertices: a user's mesh is tested once, here.
    if (v.userMesh && v.leaf) {
      auto [it, fresh] = selfIntersections_.try_emplace(v.userMesh, 0);
      if (fresh) kernel::FindSelfIntersections(*v.leaf, 1, &it->second);
      const std::size_t pairs = it->second;
      // Corefinement's precondition: a self-intersecting operand that meets another crashed
      // inside CGAL (two coincident tetrahedra in one polyhedron, unioned with a cube).
      if (pairs > 0 && meetsOthers)
        return fail("intersects itself (" + std::to_string(pairs) +
                    " triangle pairs): booleans need operands free of self-intersections");
      if (pairs > 0 && fresh) {
        warnings_.push_back(
            MakeError(ErrorCode::kGeometry,
                      "operand " + std::to_string(index) + " (" + child->Name() + ") of " + opName +
                          " intersects itself (" + std::to_string(pairs) +
                          " triangle pairs): booleans need operands free of self-intersections, "
                          "so the result may be invalid")
                .At(child->loc()));
      }
    }
    // The engine transforms a leaf itself (exactly) only where the double-precision copy
    // bent a planar face: coordinates that are doubles keep the engine's predicates cheap
    // (a 10-degree turn about z keeps a cube's faces planar; 120 degrees about the diagonal
    // does not).
    if (v.leaf && !v.leafXf.IsIdentity() && options_.exact.snapTolerance > 0.0) {
      // Faces a transform left an ulp off an axis go back onto it, exactly.
      SnapNearAxisFaces(v.mesh,
                        options_.exact.snapTolerance * kernel::Bounds(v.mesh).ToleranceScale());
    }
    const bool transformLeaf =
        v.leaf && !v.leafXf.IsIdentity() && !KeepsCoplanarNeighbours(*v.leaf, v.mesh);
    auto solid = engine_.FromMesh(transformLeaf ? *v.leaf : v.mesh);
    if (!solid.ok()) return fail(std::move(solid).error().message().substr(8));  // drop "operand "
    if (transformLeaf) return engine_.Transform(*solid, v.leafXf);
    return solid;
  }

  Result<Value> Combine(BooleanOp op, const NodePtr& node, const kernel::Transform& xf,
                        const Paint& paint, std::vector<std::string>& path) {
    const auto& children = node->children();
    std::vector<Value> values;
    std::vector<std::size_t> indices;
    for (std::size_t i = 0; i < children.size(); ++i) {
      const std::string label = detail::ChildLabel(i, *children[i]);
      if (DimensionOf(children[i], dimensions_) == Dimension::k2) {
        warnings_.push_back(detail::MixedDimensions(*children[i], Dimension::k2, *node));
        continue;
      }
      COONS_ASSIGN_OR_RETURN(Value v, Eval(children[i], label, xf, paint, path));
      values.push_back(std::move(v));
      indices.push_back(i);
    }
    if (values.empty()) return Value{};
    // A difference's empty first operand, or any empty operand of an intersection, empties
    // the result; empty operands of a union or subtrahends of a difference drop out.
    if (op == BooleanOp::kIntersection) {
      for (const Value& v : values)
        if (v.Empty()) return Value{};
    } else if (values[0].Empty() && op == BooleanOp::kDifference) {
      return Value{};
    }
    std::vector<std::size_t> keep;
    for (std::size_t i = 0; i < values.size(); ++i)
      if (!values[i].Empty()) keep.push_back(i);
    if (keep.empty()) return Value{};
    if (keep.size() == 1) return std::move(values[keep[0]]);
    progress_.Phase(phase::kChecks, path);
    std::vector<SolidPtr> solids;
    Value out;
    for (std::size_t k : keep) {
      bool meetsOthers = false;
      for (std::size_t j : keep) meetsOthers |= j != k && values[k].box.Overlaps(values[j].box);
      COONS_ASSIGN_OR_RETURN(SolidPtr s, ToSolid(values[k], children[indices[k]], indices[k],
                                                 ToString(op), meetsOthers));
      solids.push_back(std::move(s));
      out.box.Extend(values[k].box);
    }
    COONS_ASSIGN_OR_RETURN(
        SolidPtr result,
        engine_.Boolean(op, solids, detail::ForwardTo(progress_.NodeRange(*node, path))));
    out.solid = std::move(result);
    return out;
  }

  BooleanEngine& engine_;
  const EvaluateOptions& options_;
  std::size_t done_ = 0;
  EvalCache::Impl& cache_;
  std::unordered_map<const Node*, std::uint64_t> hashes_;
  std::vector<Error> warnings_;
  // Self-intersecting triangle pairs of each user mesh, tested once per node.
  std::unordered_map<const Node*, std::size_t> selfIntersections_;
  std::vector<std::string> repairs_;
  std::unordered_map<const Node*, Dimension> dimensions_;
  // CountSteps' memo: the whole tree's steps, then those of each cache hit's subtree.
  std::unordered_map<const Node*, std::size_t> steps_;
  detail::EvaluationProgress progress_;
};

// Trees up to this deep are evaluated on the caller's thread: a few hundred levels fit in
// any thread's stack, even with a Debug build's frames (several KB a level).
constexpr std::size_t kInlineEvaluationDepth = 200;

// Evaluate once the tree is known to be within the limits.
Result<Model> EvaluateTree(const NodePtr& root, BooleanEngine& engine,
                           const EvaluateOptions& options) {
  Model model;
  std::shared_ptr<EvalCache> cache = options.cache ? options.cache : std::make_shared<EvalCache>();
  Evaluator ev(engine, options, cache->impl(), root);
  if (ev.DimensionOfNode(root) == Dimension::k2)
    return MakeError(ErrorCode::kInvalidArgument,
                     "the model is 2D (its top-level object is a 2D " + root->Name() +
                         "): a solid needs 3D objects; extrude it, or export it as SVG or DXF")
        .At(root->loc());
  std::vector<std::string> path;
  COONS_ASSIGN_OR_RETURN(Value v, ev.Eval(root, root->Name(), kernel::Transform(), Paint{}, path));
  Result<kernel::Mesh> mesh = ev.Finish(std::move(v));
  if (!mesh.ok()) return std::move(mesh).error().At(root->loc()).WithParent(root->Name());
  model.mesh = std::move(mesh).value();
  model.sources = ev.Sources();
  model.warnings = ev.TakeWarnings();
  model.repairs = ev.TakeRepairs();
  return model;
}

}  // namespace

Result<Model> Evaluate(const NodePtr& root, BooleanEngine& engine, const EvaluateOptions& options) {
  if (!root) return Model{};
  // Before anything recurses (the evaluation, CountSteps) or allocates.
  COONS_RETURN_IF_ERROR(CheckTreeLimits(root, options.maxTriangles));
  if (TreeDepth(root) <= kInlineEvaluationDepth) return EvaluateTree(root, engine, options);
  // The evaluation recurses per level: a deep tree gets a stack sized for kMaxTreeDepth.
  std::optional<Result<Model>> model;
  COONS_RETURN_IF_ERROR(
      kernel::RunWithLargeStack([&] { model.emplace(EvaluateTree(root, engine, options)); }));
  return std::move(*model);
}

Result<ShapeModel> EvaluateShape(const NodePtr& root, const EvaluateOptions& options) {
  if (!root) return ShapeModel{};
  COONS_RETURN_IF_ERROR(CheckTreeLimits(root, options.maxTriangles));
  auto engine = options.engine == Engine::kBsp ? MakeBspEngine() : MakeExactEngine(options.exact);
  std::optional<Result<ShapeModel>> model;
  auto run = [&] {
    std::shared_ptr<EvalCache> cache =
        options.cache ? options.cache : std::make_shared<EvalCache>();
    Evaluator ev(*engine, options, cache->impl(), root);
    if (ev.DimensionOfNode(root) == Dimension::k3) {
      model.emplace(MakeError(ErrorCode::kInvalidArgument,
                              "the model is 3D (its top-level object is a 3D " + root->Name() +
                                  "): 2D output needs 2D objects, or a projection()")
                        .At(root->loc()));
      return;
    }
    Result<kernel::Region2> region = ev.EvalShapeRoot(root);
    if (!region.ok()) {
      model.emplace(std::move(region).error().At(root->loc()).WithParent(root->Name()));
      return;
    }
    ShapeModel m;
    m.region = std::move(region).value();
    m.warnings = ev.TakeWarnings();
    model.emplace(std::move(m));
  };
  if (TreeDepth(root) <= kInlineEvaluationDepth) {
    run();
  } else {
    COONS_RETURN_IF_ERROR(kernel::RunWithLargeStack(run));
  }
  return std::move(*model);
}

Result<Model> Evaluate(const NodePtr& root, const EvaluateOptions& options) {
  switch (options.engine) {
    case Engine::kExact: {
      auto engine = MakeExactEngine(options.exact);
      return Evaluate(root, *engine, options);
    }
    case Engine::kBsp: {
      auto engine = MakeBspEngine();
      return Evaluate(root, *engine, options);
    }
  }
  return MakeError(ErrorCode::kInvalidArgument, "unknown engine");
}

}  // namespace coons::csg
