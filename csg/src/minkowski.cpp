#include "minkowski.h"

namespace coons::csg::detail {

Result<kernel::Mesh> MinkowskiSum(const std::vector<kernel::Mesh>&, const UniteMeshes&) {
  return MakeError(ErrorCode::kUnsupported, "minkowski is not supported yet");
}

}  // namespace coons::csg::detail
