#pragma once
// A patch network as a CSG primitive: the network (shared, immutable) and the tolerances it is
// tessellated to when a tree is evaluated.

#include <memory>
#include <string>

#include "coons/kernel/mesh.h"
#include "coons/kernel/result.h"
#include "coons/surfaces/patch_network.h"
#include "coons/tessellate/primitives.h"
#include "coons/tessellate/surface_tessellation.h"

namespace coons::tessellate {

/// A spline solid (or surface): a closed network becomes a closed, outward-oriented mesh. Two
/// specs are equal when they share the same network object, tolerance and name.
struct PatchNetworkSpec {
  std::shared_ptr<const surfaces::PatchNetwork> network;
  SurfaceTolerance tolerance;
  std::string name;  ///< where it came from (a file, "teapot"), for messages
  bool operator==(const PatchNetworkSpec&) const = default;
};

/// Errors: kInvalidArgument for a missing network or a bad tolerance (as TessellateNetwork).
Status Validate(const PatchNetworkSpec& s);
/// The triangles the tolerance asks for, from the densities alone (refinement may add a few).
/// Precondition: Validate(s) is ok.
MeshSize EstimateMeshSize(const PatchNetworkSpec& s);
/// TessellateNetwork with MeshOrientation::kOutward. Errors as Validate and TessellateNetwork.
Result<kernel::Mesh> PatchNetworkMesh(const PatchNetworkSpec& s);

}  // namespace coons::tessellate
