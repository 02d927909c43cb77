#pragma once
// Adaptive, watertight tessellation of spline patch networks to a chordal and an angular
// tolerance.
//
// Every network edge (shared, free or collapsed) is sampled once, adaptively on the edge curve,
// and both patches beside a shared edge are built from those same vertices: adjacent patches
// meet exactly (the same vertex indices, so bit-identical positions), without welding or
// T-junctions. A collapsed edge (a pole) is one vertex, and the triangles beside it are a fan.
// Inside, each patch gets a tensor grid whose u and v lines are placed by equidistributing a
// density derived from the second partials (chordal) and the isocurve turning rate (angular),
// joined to the edge samples by a ring of strips. Every triangle is then checked against the
// surface at its edge midpoints and centroid, and grids or edges are refined where a check
// fails, so that the measured deviation (MeasureDeviation) stays within the tolerance.

#include <array>
#include <cstdint>
#include <vector>

#include "coons/kernel/math.h"
#include "coons/kernel/mesh.h"
#include "coons/kernel/result.h"
#include "coons/surfaces/bspline_surface.h"
#include "coons/surfaces/patch_network.h"

namespace coons::tessellate {

/// How far a tessellation may stray from the surface.
struct SurfaceTolerance {
  /// Largest distance from the surface to its triangles. Must be finite and > 0.
  double chordal = 1e-3;
  /// `chordal` is a fraction of the diagonal of the network's control box (else absolute).
  bool relative = true;
  /// Largest turn, in radians, of the surface normal (or of an edge's tangent) across one
  /// triangle edge, as OpenCASCADE's angular deflection. In (0, pi]; kNoAngular disables it.
  double angular = 0.5;
  bool operator==(const SurfaceTolerance&) const = default;
};

inline constexpr double kNoAngular = 0.0;

/// The triangles' winding.
enum class MeshOrientation : std::uint8_t {
  /// Counter-clockwise around Su x Sv of each patch, as parametrized.
  kParametric,
  /// Made consistent across every shared edge, then each connected part turned so that its
  /// signed volume about its own centre is positive (outward for closed and nearly closed
  /// networks, e.g. teapot32, whose Su x Sv points inward).
  kOutward,
};

struct SurfaceTessellationOptions {
  SurfaceTolerance tolerance;
  MeshOrientation orientation = MeshOrientation::kOutward;
  /// Refusal threshold: a tolerance that would need more triangles than this fails with
  /// kLimitExceeded before anything is built.
  std::uint64_t maxTriangles = 20'000'000;
};

/// A tessellated network: the mesh, and for each triangle its patch and the patch parameters
/// (u, v) of its three corners (in the triangle's winding order).
struct SurfaceMesh {
  kernel::Mesh mesh;  ///< sourceIds left empty
  std::vector<std::uint32_t> patchIds;
  std::vector<std::array<kernel::Vec2, 3>> cornerUV;
  double chordal = 0.0;  ///< the absolute chordal tolerance that was used
  /// Refinement rounds after the first build (0 when every triangle passed at once).
  int refinementRounds = 0;
  /// Every triangle passed its check (edge midpoints and centroid within the tolerance);
  /// false only when refinement stopped at its round limit with triangles still failing.
  bool converged = true;
};

/// Tessellates a network. Errors: kInvalidArgument for a bad tolerance ("chordal tolerance
/// must be finite and > 0 (got -1)"); kLimitExceeded when the tolerance needs more than
/// options.maxTriangles triangles.
Result<SurfaceMesh> TessellateNetwork(const surfaces::PatchNetwork& network,
                                      const SurfaceTessellationOptions& options = {});

/// One patch (its own closed or collapsed edges are found as in PatchNetwork::Create). Errors
/// as TessellateNetwork.
Result<SurfaceMesh> TessellatePatch(const surfaces::BSplineSurface& patch,
                                    const SurfaceTessellationOptions& options = {});

/// The triangles `tolerance` asks for on `network`, from the line densities alone (before any
/// refinement), without building anything. Precondition: a valid tolerance.
double EstimateTriangles(const surfaces::PatchNetwork& network, const SurfaceTolerance& tolerance);

/// The absolute chordal tolerance `tolerance` means for `network`.
double AbsoluteChordal(const surfaces::PatchNetwork& network, const SurfaceTolerance& tolerance);

}  // namespace coons::tessellate
