#pragma once
// projection(): the shadow or the z = 0 section of a solid (private to csg).

#include "coons/kernel/mesh.h"
#include "coons/kernel/region2.h"
#include "coons/kernel/result.h"

namespace coons::csg::detail {

/// The outline of the shadow of the closed mesh `solid` on z = 0 (cut false), or its section
/// by the plane z = 0 (cut true), sanitized. An empty mesh, or a section that misses the
/// solid, gives an empty region. Errors: those of Sanitize/Combine (region_booleans.h).
Result<kernel::Region2> Project(const kernel::Mesh& solid, bool cut);

}  // namespace coons::csg::detail
