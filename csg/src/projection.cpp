#include "projection.h"

namespace coons::csg::detail {

Result<kernel::Region2> Project(const kernel::Mesh&, bool) {
  return MakeError(ErrorCode::kUnsupported, "projection is not supported yet");
}

}  // namespace coons::csg::detail
