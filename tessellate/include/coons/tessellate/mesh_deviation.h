#pragma once
// The measured distance between spline patches and a mesh of them.

#include <array>
#include <cstdint>
#include <span>

#include "coons/kernel/math.h"
#include "coons/kernel/mesh.h"
#include "coons/kernel/result.h"
#include "coons/surfaces/bspline_surface.h"

namespace coons::tessellate {

struct DeviationReport {
  /// The largest distance from a surface sample to the mesh near its triangle.
  double maxDeviation = 0.0;
  std::size_t triangle = 0;   ///< the triangle where it occurs
  kernel::Vec2 uv{0.0};       ///< its patch parameters there
  std::uint64_t samples = 0;  ///< surface points measured
};

/// For every triangle t of `mesh`, maps the barycentric lattice {(i, j, k) / order : i + j + k =
/// order} ((order+1)(order+2)/2 points, 28 for order 6) through the corner parameters
/// cornerUV[t] into patch patchIds[t], evaluates the surface there and measures the distance
/// to the mesh: to the closest point of the flat triangle t or of a triangle sharing an edge
/// with it (a sample may drift sideways across an edge inside the surface, onto the neighbour,
/// without leaving the mesh; at a free edge it has no neighbour and counts in full). Errors:
/// kInvalidArgument when the arrays do not have one entry per triangle, a patch id is out of range,
/// or order is outside [1, 64].
Result<DeviationReport> MeasureDeviation(std::span<const surfaces::BSplineSurface> patches,
                                         const kernel::Mesh& mesh,
                                         std::span<const std::uint32_t> patchIds,
                                         std::span<const std::array<kernel::Vec2, 3>> cornerUV,
                                         int order = 6);

}  // namespace coons::tessellate
