#include "coons/tessellate/extrusion.h"

namespace coons::tessellate {

Status Validate(const LinearExtrudeSpec&) { return {}; }
Status Validate(const RotateExtrudeSpec&) { return {}; }

Result<kernel::Mesh> LinearExtrudeMesh(const kernel::Region2&, const LinearExtrudeSpec&,
                                       std::uint64_t) {
  return MakeError(ErrorCode::kUnsupported, "linear_extrude is not supported yet");
}

Result<kernel::Mesh> RotateExtrudeMesh(const kernel::Region2&, const RotateExtrudeSpec&,
                                       std::uint64_t) {
  return MakeError(ErrorCode::kUnsupported, "rotate_extrude is not supported yet");
}

}  // namespace coons::tessellate
