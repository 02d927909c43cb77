#pragma once
// SubdivisionSurface: a Catmull-Clark or Loop subdivision surface over a validated cage, with
// uniform refinement, limit evaluation and watertight limit tessellation. Computed with
// OpenSubdiv (Far refinement, Bfr limit surfaces), in double precision. Limit points are exact
// on regular patches; around extraordinary vertices and sharp features Bfr refines adaptively
// and closes with Gregory patches (its default approximation levels), which interpolate the
// exact limit at the cage's corners.
//
// Limit parameterization of a face (Bfr's): a quad of Catmull-Clark and a triangle of Loop are
// one patch, (u, v) in [0, 1]^2 for the quad, u, v >= 0 with u + v <= 1 for the triangle, with
// corner 0 at (0, 0), corner 1 at (1, 0) and the last corner at (0, 1). Any other Catmull-Clark
// face (a triangle, a pentagon, ...) of N corners is split into N quad sub-faces, one per corner,
// laid out side by side in (u, v); FaceCornerUV and FaceEdgeUV give their coordinates.

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "coons/kernel/math.h"
#include "coons/kernel/mesh.h"
#include "coons/kernel/result.h"
#include "coons/surfaces/subdivision_cage.h"

namespace coons::surfaces {

/// What happens at the cage's boundary (edges in one face).
enum class BoundaryRule : std::uint8_t {
  kNone,             ///< Faces with a boundary vertex have no limit surface (they are left out).
  kEdgesOnly,        ///< Boundary edges are sharp creases; corners of one face stay smooth.
  kEdgesAndCorners,  ///< As kEdgesOnly, and a boundary vertex in one face is a sharp corner.
};

/// How a semi-sharp (finite) sharpness decays from level to level.
enum class CreaseRule : std::uint8_t {
  kUniform,  ///< Minus 1 per level.
  kChaikin,  ///< Chaikin's rule: each child edge averages its parent's sharpness with its
             ///< neighbours', then minus 1.
};

struct SubdivisionOptions {
  SubdivisionScheme scheme = SubdivisionScheme::kCatmullClark;
  BoundaryRule boundary = BoundaryRule::kEdgesAndCorners;
  CreaseRule creases = CreaseRule::kUniform;
};

/// The limit surface at one (face, u, v): the point, first and second partials in the face's
/// parameterization, and the unit normal du x dv (zero where du x dv vanishes).
struct LimitPoint {
  kernel::Vec3 position{0.0};
  kernel::Vec3 du{0.0};
  kernel::Vec3 dv{0.0};
  kernel::Vec3 duu{0.0};
  kernel::Vec3 duv{0.0};
  kernel::Vec3 dvv{0.0};
  kernel::Vec3 normal{0.0};
};

/// Uniform refinement is limited to this many levels and to kMaxRefinedFaces faces.
inline constexpr int kMaxRefinementLevel = 10;
inline constexpr std::size_t kMaxRefinedFaces = std::size_t{1} << 23;

struct LimitTessellationOptions {
  /// Segments per cage edge when `tolerance` is 0. In [1, maxRate].
  int rate = 4;
  /// When > 0, a chordal tolerance: each cage edge gets the smallest rate whose chords stay
  /// within 3/4 of it from the edge's limit curve (a triangle may deviate 4/3 of its edges'
  /// chord error), |P''| estimated at 33 samples along the edge (second differences and, on
  /// straight parameter lines, the second partials), from both faces; each face's inner rate
  /// is at least its largest edge rate and what lines across it need (a quad's lines at u, v =
  /// 1/4, 1/2, 3/4 and its diagonals, a triangle's medians; faces with sub-faces take their
  /// largest edge rate). An estimate, not a bound: the measured surface-to-mesh deviation on
  /// the cube and Spot is below the tolerance (docs/surfaces.md). Finite and >= 0.
  double tolerance = 0.0;
  /// Upper bound of every rate. In [1, kMaxTessellationRate].
  int maxRate = 64;
};

inline constexpr int kMaxTessellationRate = 1024;
/// A tessellation over this many vertices is refused (kLimitExceeded) before it is built.
inline constexpr std::size_t kMaxTessellationVertices = std::size_t{1} << 23;

/// Where a tessellation vertex was evaluated: a cage face and its (u, v).
struct LimitSite {
  std::uint32_t face = 0;
  kernel::Vec2 uv{0.0};
};

/// The segments of one cage edge in a limit tessellation.
struct EdgeRate {
  std::uint32_t a = 0;  ///< The smaller vertex index.
  std::uint32_t b = 0;
  int rate = 1;
};

/// A triangulated limit surface. Adjacent faces share the vertices of their common edge
/// (bit-identical, one vertex per point: no T-junctions, no welding), so a closed cage gives a
/// closed mesh, oriented like the cage.
struct LimitTessellation {
  kernel::Mesh mesh;
  std::vector<std::uint32_t> triangleFaces;  ///< The cage face of each triangle.
  /// The (u, v) of each triangle's corners in its cage face (a vertex on a shared edge has one
  /// (u, v) per face; `sites` holds the one it was evaluated at).
  std::vector<std::array<kernel::Vec2, 3>> triangleUVs;
  std::vector<LimitSite> sites;     ///< Per mesh vertex: where it was evaluated.
  std::vector<EdgeRate> edgeRates;  ///< Per cage edge (of faces with a limit surface).
};

/// An immutable subdivision surface. Copies share the underlying OpenSubdiv topology; every
/// method is const and safe to call from several threads.
class SubdivisionSurface {
 public:
  /// Validates `cage` for `options.scheme` (errors as ValidateCage) and builds its topology.
  static Result<SubdivisionSurface> Create(SubdivisionCage cage,
                                           const SubdivisionOptions& options = {});

  const SubdivisionCage& Cage() const;
  const SubdivisionOptions& Options() const;

  /// The cage after `levels` rounds of uniform subdivision (0: the cage itself). Faces are quads
  /// (Catmull-Clark) or triangles (Loop); positions are the refined control points (not limit
  /// points), in OpenSubdiv's order: each round puts the points of the vertices first (vertex
  /// i's point is point i), then those of the faces (Catmull-Clark), then those of the edges;
  /// edge and vertex sharpness that remains at that level is carried as sharpEdges/sharpVertices
  /// (boundary edges are left out: they are sharp by the boundary rule). Errors: kInvalidArgument
  /// for `levels` outside [0, kMaxRefinementLevel]; kLimitExceeded when the result would have more
  /// than kMaxRefinedFaces faces.
  Result<SubdivisionCage> Refine(int levels) const;
  /// Refine(levels) triangulated with TriangulateCage (the kernel's triangle mesh). Errors as
  /// Refine.
  Result<kernel::Mesh> RefineToMesh(int levels) const;

  /// False for faces that the boundary rule kNone leaves without a surface. Precondition:
  /// face < Cage().FaceCount().
  bool HasLimitSurface(std::uint32_t face) const;
  /// The (u, v) of a face's corner and of a point on its edge `edge` (from corner `edge` to the
  /// next) at t in [0, 1]. Errors: kInvalidArgument for a face, corner or edge out of range.
  Result<kernel::Vec2> FaceCornerUV(std::uint32_t face, std::uint32_t corner) const;
  Result<kernel::Vec2> FaceEdgeUV(std::uint32_t face, std::uint32_t edge, double t) const;
  /// The limit surface at (u, v) of `face`. Errors: kInvalidArgument for a face out of range or
  /// (u, v) outside the face's domain (or not finite); kGeometry for a face without a limit
  /// surface ("face 3 has no limit surface (boundary rule none)").
  Result<LimitPoint> EvaluateLimit(std::uint32_t face, double u, double v) const;
  /// Tessellates the limit surface of every face that has one. Errors: kInvalidArgument for
  /// bad options; kLimitExceeded over kMaxTessellationVertices.
  Result<LimitTessellation> TessellateLimit(const LimitTessellationOptions& options = {}) const;

  struct Impl;  ///< OpenSubdiv state (private to surfaces/src).

 private:
  explicit SubdivisionSurface(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}
  std::shared_ptr<const Impl> impl_;
};

}  // namespace coons::surfaces
