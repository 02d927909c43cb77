#pragma once
// The interface every boolean engine implements, so that engines can replace each other and
// be cross-checked on the same inputs.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "coons/csg/boolean_op.h"
#include "coons/csg/progress.h"
#include "coons/kernel/mesh.h"
#include "coons/kernel/result.h"
#include "coons/kernel/transform.h"

namespace coons::csg {

/// A solid in an engine's own representation (exact for the exact engine). Immutable.
class Solid {
 public:
  virtual ~Solid() = default;
  /// Number of triangles (for progress and statistics).
  virtual std::size_t TriangleCount() const = 0;
};
using SolidPtr = std::shared_ptr<const Solid>;

/// A boolean engine. Engines are stateless apart from caches and may be shared across
/// threads only where they say so. An engine overrides the Boolean and ToMeshWithRounding that
/// take a ProgressCallback (and says `using BooleanEngine::Boolean;` to keep the shorter one).
class BooleanEngine {
 public:
  virtual ~BooleanEngine() = default;
  /// Short name: "exact", "bsp".
  virtual std::string Name() const = 0;

  /// Converts a closed, oriented mesh (with per-triangle source ids) into a solid.
  /// Errors: kGeometry if the mesh is not closed or not 2-manifold.
  virtual Result<SolidPtr> FromMesh(const kernel::Mesh& mesh) = 0;
  /// Applies `op` to the operands in order (difference: first minus the rest).
  /// Errors: kGeometry when the operation cannot be carried out on these operands.
  Result<SolidPtr> Boolean(BooleanOp op, const std::vector<SolidPtr>& operands) {
    return Boolean(op, operands, ProgressCallback());
  }
  /// Boolean that reports its progress to `progress` (may be empty): fractions of this one
  /// call, the task ("union", "subtrahend union", "difference", ...), the pairwise booleans
  /// done, and phases (coons::csg::phase). The result is the same with or without it.
  virtual Result<SolidPtr> Boolean(BooleanOp op, const std::vector<SolidPtr>& operands,
                                   const ProgressCallback& progress) = 0;
  /// Applies an affine transform (exactly, for the exact engine); orientation-reversing
  /// transforms keep the solid outward. Errors: kInvalidArgument for a singular transform.
  virtual Result<SolidPtr> Transform(const SolidPtr& solid, const kernel::Transform& xf) = 0;
  /// Rounds the solid to a double-precision mesh (the only rounding step of the pipeline).
  virtual Result<kernel::Mesh> ToMesh(const SolidPtr& solid) = 0;

  /// A solid rounded to doubles, with what the engine knows about what rounding moved.
  struct Rounded {
    kernel::Mesh mesh;
    /// When set, one entry per vertex of `mesh`: 1 where the double coordinates may differ
    /// from the solid's exact vertex, 0 where they are exact. Set only when the solid before
    /// rounding is free of self-intersections (given operands free of them), so that only
    /// triangles with a moved vertex can intersect others after rounding. Unset: unknown.
    std::optional<std::vector<std::uint8_t>> movedVertices;
  };
  /// ToMesh that also reports which vertices rounding moved (see Rounded), and its progress
  /// to `progress` (may be empty; phases such as sliver removal and rounding). The default
  /// reports neither (movedVertices unset). Errors: as ToMesh.
  virtual Result<Rounded> ToMeshWithRounding(const SolidPtr& solid,
                                             const ProgressCallback& progress) {
    (void)progress;
    COONS_ASSIGN_OR_RETURN(kernel::Mesh mesh, ToMesh(solid));
    return Rounded{std::move(mesh), std::nullopt};
  }
  Result<Rounded> ToMeshWithRounding(const SolidPtr& solid) {
    return ToMeshWithRounding(solid, ProgressCallback());
  }
};

/// Options of the exact engine.
struct ExactEngineOptions {
  /// Near-coplanar snapping, relative to the operands' size S (the larger of their largest
  /// absolute coordinate and their joint bounding-box diagonal). Before each boolean, every
  /// vertex of the second operand within snapTolerance * S of the plane of a nearby face of the
  /// first (a face of the second operand lying that close to the plane all along) is moved
  /// exactly onto it. Faces that transforms left a few ulps apart (a cube rotated 120 degrees
  /// about its diagonal) then coincide exactly, instead of leaving slivers thinner than a
  /// double resolves. Geometry moves by at most about 4 * snapTolerance * S. 0 disables.
  double snapTolerance = 1e-12;
};

/// The exact engine: CGAL corefinement on an exact kernel (Epeck); source ids are carried
/// onto every sub-triangle and cut face. Errors: none at construction.
/// Not thread-safe, process-wide: CGAL is compiled without thread support (faster exact
/// evaluation), so exact engines and the solids they made must be used, copied and destroyed
/// from one thread at a time, even distinct engines.
std::unique_ptr<BooleanEngine> MakeExactEngine(const ExactEngineOptions& options = {});

/// The BSP engine: the classic polygon-BSP split / clip-to / invert evaluator in double
/// precision, independent of CGAL, for cross-checking the exact engine. Its limits (a plane
/// thickness of 1e-9 of the operands' bounding-box diagonal, T-junctions farther than that
/// from their edge left unrepaired, slivers thinner than it dropped) are documented with the
/// method in csg/src/bsp_boolean.h; on generic inputs it agrees with the exact engine.
std::unique_ptr<BooleanEngine> MakeBspEngine();

}  // namespace coons::csg
