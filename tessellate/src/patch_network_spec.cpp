#include "coons/tessellate/patch_network_spec.h"

#include <cmath>

#include "coons/kernel/format.h"
#include "network_tessellator.h"

namespace coons::tessellate {

Status Validate(const PatchNetworkSpec& s) {
  if (!s.network)
    return MakeError(ErrorCode::kInvalidArgument, "patch network '" + s.name + "' is missing");
  if (!std::isfinite(s.tolerance.chordal) || !(s.tolerance.chordal > 0.0))
    return MakeError(ErrorCode::kInvalidArgument,
                     "patch network '" + s.name + "': chordal tolerance must be finite and > 0 " +
                         "(got " + kernel::FormatNumber(s.tolerance.chordal) + ")");
  if (!std::isfinite(s.tolerance.angular) || s.tolerance.angular < 0.0 ||
      s.tolerance.angular > M_PI)
    return MakeError(ErrorCode::kInvalidArgument,
                     "patch network '" + s.name +
                         "': angular tolerance must be in (0, pi] radians, or 0 for none (got " +
                         kernel::FormatNumber(s.tolerance.angular) + ")");
  return {};
}

MeshSize EstimateMeshSize(const PatchNetworkSpec& s) {
  const double triangles = EstimateTriangles(*s.network, s.tolerance);
  MeshSize m;
  m.triangles = triangles >= 1.8e19 ? UINT64_MAX : static_cast<std::uint64_t>(triangles);
  m.vertices = m.triangles / 2 + 2;
  return m;
}

Result<kernel::Mesh> PatchNetworkMesh(const PatchNetworkSpec& s) {
  COONS_RETURN_IF_ERROR(Validate(s));
  SurfaceTessellationOptions o;
  o.tolerance = s.tolerance;
  o.orientation = MeshOrientation::kOutward;
  COONS_ASSIGN_OR_RETURN(SurfaceMesh m, TessellateNetwork(*s.network, o));
  return std::move(m.mesh);
}

}  // namespace coons::tessellate
