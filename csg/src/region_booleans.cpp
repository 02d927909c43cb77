#include "coons/csg/region_booleans.h"

namespace coons::csg {

Result<kernel::Region2> Sanitize(const kernel::Region2&, FillRule) {
  return MakeError(ErrorCode::kUnsupported, "2D booleans are not supported yet");
}

Result<kernel::Region2> Combine(BooleanOp, const std::vector<kernel::Region2>&) {
  return MakeError(ErrorCode::kUnsupported, "2D booleans are not supported yet");
}

Result<kernel::Region2> Offset(const kernel::Region2&, double, OffsetJoin,
                               const tessellate::Fragments&) {
  return MakeError(ErrorCode::kUnsupported, "offset is not supported yet");
}

}  // namespace coons::csg
