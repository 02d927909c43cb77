#pragma once
// Booleans and offsets of planar regions (OpenSCAD's 2D union, difference, intersection and
// offset), on Clipper's integer grid as OpenSCAD computes them.

#include <vector>

#include "coons/csg/boolean_op.h"
#include "coons/csg/node.h"
#include "coons/kernel/region2.h"
#include "coons/kernel/result.h"
#include "coons/tessellate/fragments.h"

namespace coons::csg {

/// Which points outlines as given enclose: odd winding number (OpenSCAD's polygon()), non-zero
/// winding number, or positive winding number (a sanitized region's own rule).
enum class FillRule { kEvenOdd, kNonZero, kPositive };

/// The region `region`'s outlines enclose under `rule`, sanitized (see kernel::Region2).
/// Errors: kInvalidArgument for a non-finite coordinate or one beyond the grid's range.
Result<kernel::Region2> Sanitize(const kernel::Region2& region, FillRule rule = FillRule::kEvenOdd);

/// op of the operands in order (a difference subtracts every later operand from the first),
/// each read as given by its `sanitized` flag (sanitized: positive winding, as given:
/// even-odd). The result is sanitized; no operands give an empty region. Errors: those of
/// Sanitize.
Result<kernel::Region2> Combine(BooleanOp op, const std::vector<kernel::Region2>& operands);

/// offset(r = amount) (kRound, arcs flattened by the fragment rules for radius |amount|),
/// offset(delta = amount) (kMiter) or offset(delta = amount, chamfer = true) (kChamfer) of a
/// region; a negative amount shrinks it. The result is sanitized. Errors: those of Sanitize.
Result<kernel::Region2> Offset(const kernel::Region2& region, double amount, OffsetJoin join,
                               const tessellate::Fragments& fragments = {});

}  // namespace coons::csg
