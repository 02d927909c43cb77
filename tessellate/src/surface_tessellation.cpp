#include "coons/tessellate/surface_tessellation.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "coons/curves/knots.h"
#include "coons/kernel/format.h"
#include "network_tessellator.h"

namespace coons::tessellate {

using surfaces::PatchNetwork;

double AbsoluteChordal(const PatchNetwork& network, const SurfaceTolerance& tolerance) {
  if (!tolerance.relative) return tolerance.chordal;
  const kernel::AABB box = network.ControlBox();
  return tolerance.chordal * glm::length(box.max - box.min);
}

double EstimateTriangles(const PatchNetwork& network, const SurfaceTolerance& tolerance) {
  const double eps = AbsoluteChordal(network, tolerance);
  if (!(eps > 0.0) || !std::isfinite(eps)) return 0.0;
  detail::NetworkTessellator t(network, eps, tolerance.angular);
  return t.Estimate();
}

Result<SurfaceMesh> TessellateNetwork(const PatchNetwork& network,
                                      const SurfaceTessellationOptions& options) {
  const SurfaceTolerance& tol = options.tolerance;
  if (!std::isfinite(tol.chordal) || !(tol.chordal > 0.0))
    return MakeError(ErrorCode::kInvalidArgument, "chordal tolerance must be finite and > 0 (got " +
                                                      kernel::FormatNumber(tol.chordal) + ")");
  if (!std::isfinite(tol.angular) || tol.angular < 0.0 || tol.angular > M_PI)
    return MakeError(ErrorCode::kInvalidArgument,
                     "angular tolerance must be in (0, pi] radians, or 0 for none (got " +
                         kernel::FormatNumber(tol.angular) + ")");
  const double eps = AbsoluteChordal(network, tol);
  if (!(eps > 0.0) || !std::isfinite(eps))
    return MakeError(ErrorCode::kInvalidArgument,
                     "chordal tolerance " + kernel::FormatNumber(tol.chordal) +
                         " of a network with a zero-size control box is zero");
  detail::NetworkTessellator t(network, eps, tol.angular);
  if (Status s = t.Plan(options.maxTriangles); !s.ok()) return std::move(s).error();
  if (Status s = t.Refine(); !s.ok()) return std::move(s).error();
  SurfaceMesh out = t.Assemble(options.orientation);
  out.chordal = eps;
  return out;
}

Result<SurfaceMesh> TessellatePatch(const surfaces::BSplineSurface& patch,
                                    const SurfaceTessellationOptions& options) {
  surfaces::NetworkOptions netOptions;
  netOptions.nearMissRelative = 0.0;
  auto network = PatchNetwork::Create({patch}, netOptions);
  if (!network.ok()) return std::move(network).error();
  return TessellateNetwork(network.value(), options);
}

}  // namespace coons::tessellate
