#include "coons/kernel/convex_hull.h"

namespace coons::kernel {

Outline2 ConvexHull2(std::span<const Vec2>) { return {}; }

Result<Mesh> ConvexHull3(std::span<const Vec3>) {
  return MakeError(ErrorCode::kUnsupported, "hull is not supported yet");
}

}  // namespace coons::kernel
