#pragma once
// minkowski() of 2D children (private to csg), on Clipper's grid as OpenSCAD 2021.01 does.

#include <vector>

#include "coons/kernel/region2.h"
#include "coons/kernel/result.h"

namespace coons::csg::detail {

/// The Minkowski sum of `operands` in order, sanitized: for each further operand B, the union
/// (non-zero rule) of the quadrilaterals swept by every outline of the sum so far along every
/// outline of B (OpenSCAD's construction), plus copies of each operand placed at a point of
/// every outer outline of the other (which fill the insides the swept outlines leave out).
/// When either side is one convex outline, each edge of the other is swept along it as one
/// convex piece instead (the same union, from far fewer, less overlapping pieces). No operands give
/// an empty region, one gives itself. Errors: kInvalidArgument for coordinates (or sums of them)
/// beyond the grid's range or not finite (clipper_grid.h), naming the operand.
Result<kernel::Region2> MinkowskiOfRegions(const std::vector<kernel::Region2>& operands);

}  // namespace coons::csg::detail
