#pragma once
// Evaluation of a CSG tree to a mesh.

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "coons/csg/boolean_engine.h"
#include "coons/csg/node.h"
#include "coons/csg/progress.h"
#include "coons/csg/tree_limits.h"
#include "coons/kernel/error.h"
#include "coons/kernel/mesh.h"
#include "coons/kernel/region2.h"
#include "coons/kernel/result.h"

namespace coons::csg {

/// Which boolean engine evaluates the tree.
enum class Engine { kExact, kBsp };

/// Evaluated subtrees, kept across evaluations so that re-evaluating an edited scene only
/// recomputes what changed. Keys are structural (StructuralHash plus the accumulated transform
/// colour and material, confirmed by StructurallyEqual), so identical subtrees within one scene are
/// evaluated once too. Entries belong to the engine that made them. Not thread-safe: one
/// evaluation at a time per cache.
class EvalCache {
 public:
  EvalCache();
  ~EvalCache();
  struct Stats {
    std::size_t hits = 0;
    std::size_t misses = 0;
    std::size_t entries = 0;
  };
  Stats stats() const;
  /// Drops every entry (source ids already handed out stay valid for their models).
  void Clear();

  struct Impl;
  Impl& impl() { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

struct EvaluateOptions {
  Engine engine = Engine::kExact;
  /// Options of the exact engine (near-coplanar snapping); used when `engine` is kExact and
  /// no engine is passed in. `exact.snapTolerance` also bounds how far Evaluate moves the
  /// vertices of transformed leaves' faces that lie within 1e-9 of an axis-aligned plane onto
  /// it, whatever the engine; 0 disables that too.
  ExactEngineOptions exact;
  /// Bound on the triangles the tree's leaves tessellate to, each and in all, checked before
  /// anything is built (see CheckTreeLimits); 0 disables it.
  std::uint64_t maxTriangles = kDefaultMaxTriangles;
  /// Optional cache to reuse across evaluations; without one, each evaluation uses its own
  /// (which still evaluates identical subtrees once).
  std::shared_ptr<EvalCache> cache;
  /// Optional. Receives the evaluation's progress (see Progress): after each node (step of
  /// steps), and inside long operations the engine's tasks and phases (a boolean's pairwise
  /// operations, corefinement, coplanar merging, ...) and the final rounding (task
  /// "rounding"), with one overall fraction that never decreases and reaches 1 at the end.
  /// The model is the same with or without it.
  ProgressCallback progress;
};

/// Where each output triangle came from, indexed by the triangle's source id: one entry per
/// leaf node, colour and material (a leaf node shared by several parents is one source).
struct SourceInfo {
  std::string kind;                   ///< "cube", "sphere", ..., "mesh"
  FileLoc loc;                        ///< where the leaf was written
  std::optional<kernel::Vec4> color;  ///< from the outermost enclosing colour node
  std::vector<std::string> nodePath;  ///< from the root, e.g. {"difference", "[1] sphere"}
  /// From the outermost enclosing colour node that has one (ColorNode::material).
  std::optional<std::uint32_t> material;
};

/// An evaluated model: a closed, outward mesh whose source ids index `sources`.
struct Model {
  kernel::Mesh mesh;
  std::vector<SourceInfo> sources;
  /// Things a user should hear about that did not stop evaluation, e.g. a subtree under a
  /// singular transform (scale 0), which flattens to nothing and is dropped, as in OpenSCAD.
  std::vector<Error> warnings;
  /// Repairs applied to the rounded result (e.g. "3 triangles collapsed by rounding to double
  /// were removed"). A result that still has defects after repair carries a warning. Operands
  /// are taken to be free of self-intersections (corefinement's precondition; not tested):
  /// when the engine reports which vertices rounding moved (exact engine, results without
  /// non-manifold parts), only triangles with such a vertex are searched for intersections.
  std::vector<std::string> repairs;
};

/// Evaluates the tree. Leaves are tessellated with their transforms applied, booleans run
/// exactly (with the exact engine) and the result is rounded once at the end. With the exact
/// engine, at most one thread at a time may evaluate (see MakeExactEngine). A tree deeper than
/// 200 levels is evaluated on a helper thread with a stack sized for kMaxTreeDepth
/// (kernel::RunWithLargeStack) while the caller waits; the progress callback then runs there.
/// Errors: kInvalidArgument for invalid primitive parameters or a tree nested deeper than
/// kMaxTreeDepth; kLimitExceeded for leaves over options.maxTriangles (both checked first, by
/// CheckTreeLimits); kGeometry for an operand that is not closed, or a boolean the engine
/// cannot carry out. Every error carries the source location and (except for the depth) the
/// node path of the offending node.
Result<Model> Evaluate(const NodePtr& root, const EvaluateOptions& options = {});

/// An evaluated 2D model (the root is 2D: see DimensionOf).
struct ShapeModel {
  kernel::Region2 region;  ///< sanitized
  std::vector<Error> warnings;
};

/// Evaluates a 2D tree to its region (for SVG and DXF export): shapes, 2D transforms and
/// booleans, offsets, 2D hulls, projections of 3D subtrees (evaluated with `options`).
/// Errors: kInvalidArgument for a 3D root; those of Evaluate and of the 2D operations.
Result<ShapeModel> EvaluateShape(const NodePtr& root, const EvaluateOptions& options = {});

/// Evaluates with a caller-supplied engine (e.g. to cross-check engines).
Result<Model> Evaluate(const NodePtr& root, BooleanEngine& engine,
                       const EvaluateOptions& options = {});

}  // namespace coons::csg
