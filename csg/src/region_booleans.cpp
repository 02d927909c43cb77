#include "coons/csg/region_booleans.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "clipper_grid.h"
#include "coons/kernel/math.h"

namespace coons::csg {
namespace {

using detail::GuardClipper;

ClipperLib::PolyFillType ToFillType(FillRule rule) {
  switch (rule) {
    case FillRule::kEvenOdd:
      return ClipperLib::pftEvenOdd;
    case FillRule::kNonZero:
      return ClipperLib::pftNonZero;
    case FillRule::kPositive:
      return ClipperLib::pftPositive;
  }
  return ClipperLib::pftEvenOdd;
}

// OpenSCAD's sanitize: the union of the outlines under `rule`, as a tree.
Status SanitizeTree(const ClipperLib::Paths& paths, FillRule rule, ClipperLib::PolyTree& out) {
  return GuardClipper("sanitizing a 2D region", [&] {
    ClipperLib::Clipper clipper;
    clipper.AddPaths(paths, ClipperLib::ptSubject, true);
    clipper.Execute(ClipperLib::ctUnion, out, ToFillType(rule), ToFillType(rule));
  });
}

// An operand as Clipper paths with positive winding: a sanitized region as it is, a region as
// given sanitized by the even-odd rule first (OpenSCAD's ClipperUtils::apply).
Result<ClipperLib::Paths> OperandPaths(const kernel::Region2& region, std::size_t index) {
  Result<ClipperLib::Paths> paths = detail::ToClipperPaths(region);
  if (!paths.ok()) return std::move(paths).error().WithParent("operand " + std::to_string(index));
  if (region.sanitized) return paths;
  ClipperLib::PolyTree tree;
  COONS_RETURN_IF_ERROR(SanitizeTree(paths.value(), FillRule::kEvenOdd, tree));
  ClipperLib::Paths out;
  ClipperLib::PolyTreeToPaths(tree, out);
  return out;
}

// Intersection as OpenSCAD applies it: a chain of binary intersections.
Status IntersectAll(std::vector<ClipperLib::Paths> operands, ClipperLib::PolyTree& out) {
  return GuardClipper("intersecting 2D regions", [&] {
    ClipperLib::Clipper clipper;
    ClipperLib::Paths acc = std::move(operands[0]);
    for (std::size_t i = 1; i < operands.size(); ++i) {
      clipper.Clear();
      clipper.AddPaths(acc, ClipperLib::ptSubject, true);
      clipper.AddPaths(operands[i], ClipperLib::ptClip, true);
      clipper.Execute(ClipperLib::ctIntersection, out, ClipperLib::pftNonZero,
                      ClipperLib::pftNonZero);
      if (i + 1 < operands.size()) ClipperLib::PolyTreeToPaths(out, acc);
    }
  });
}

// Union and difference in one call: the first operand is the subject, every later one a clip
// (so a difference subtracts the union of the later operands).
Status CombineOnce(ClipperLib::ClipType type, const std::vector<ClipperLib::Paths>& operands,
                   ClipperLib::PolyTree& out) {
  return GuardClipper(
      type == ClipperLib::ctUnion ? "uniting 2D regions" : "subtracting 2D regions", [&] {
        ClipperLib::Clipper clipper;
        for (std::size_t i = 0; i < operands.size(); ++i)
          clipper.AddPaths(operands[i], i == 0 ? ClipperLib::ptSubject : ClipperLib::ptClip, true);
        clipper.Execute(type, out, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
      });
}

}  // namespace

Result<kernel::Region2> Sanitize(const kernel::Region2& region, FillRule rule) {
  COONS_ASSIGN_OR_RETURN(ClipperLib::Paths paths, detail::ToClipperPaths(region));
  ClipperLib::PolyTree tree;
  COONS_RETURN_IF_ERROR(SanitizeTree(paths, rule, tree));
  return detail::FromPolyTree(tree);
}

Result<kernel::Region2> Combine(BooleanOp op, const std::vector<kernel::Region2>& operands) {
  if (operands.empty()) return kernel::Region2{.outlines = {}, .sanitized = true};
  // One operand is copied, as OpenSCAD does (no pass through the grid when sanitized).
  if (operands.size() == 1) {
    if (operands[0].sanitized) return operands[0];
    return Sanitize(operands[0], FillRule::kEvenOdd);
  }
  std::vector<ClipperLib::Paths> paths;
  paths.reserve(operands.size());
  for (std::size_t i = 0; i < operands.size(); ++i) {
    COONS_ASSIGN_OR_RETURN(ClipperLib::Paths p, OperandPaths(operands[i], i));
    paths.push_back(std::move(p));
  }
  ClipperLib::PolyTree tree;
  switch (op) {
    case BooleanOp::kUnion:
      COONS_RETURN_IF_ERROR(CombineOnce(ClipperLib::ctUnion, paths, tree));
      break;
    case BooleanOp::kDifference:
      COONS_RETURN_IF_ERROR(CombineOnce(ClipperLib::ctDifference, paths, tree));
      break;
    case BooleanOp::kIntersection:
      COONS_RETURN_IF_ERROR(IntersectAll(std::move(paths), tree));
      break;
  }
  return detail::FromPolyTree(tree);
}

Result<kernel::Region2> Offset(const kernel::Region2& region, double amount, OffsetJoin join,
                               const tessellate::Fragments& fragments) {
  const double r = std::fabs(amount);
  if (!std::isfinite(amount))
    return MakeError(ErrorCode::kInvalidArgument,
                     "offset amount " + std::to_string(amount) + " is not finite");
  COONS_ASSIGN_OR_RETURN(ClipperLib::Paths paths, detail::ToClipperPaths(region));
  // The grown outlines must stay on the grid too.
  if (!region.Empty()) {
    const kernel::AABB box = kernel::Bounds(region);
    const double reach = std::max({std::fabs(box.min.x), std::fabs(box.min.y), std::fabs(box.max.x),
                                   std::fabs(box.max.y)}) +
                         r;
    if (!(reach < detail::ClipperRangeLimit()))
      return MakeError(ErrorCode::kInvalidArgument,
                       "offset by " + std::to_string(amount) +
                           " reaches beyond the 2D grid's range (|x|, |y| < " +
                           std::to_string(detail::ClipperRangeLimit()) + ")");
  }
  // A region as given has its outlines turned counter-clockwise, as OpenSCAD's fromPolygon2d
  // does for an unsanitized polygon.
  if (!region.sanitized)
    for (ClipperLib::Path& p : paths)
      if (!ClipperLib::Orientation(p)) ClipperLib::ReversePath(p);
  // OpenSCAD's offset node: the arc tolerance that gives the circle's fragment count for
  // radius |amount|, and a miter limit high enough never to square off a mitred corner.
  const int n = tessellate::FragmentCount(r, fragments);
  const double arcTolerance = r * (1.0 - kernel::CosDegrees(180.0 / n));
  constexpr double kMiterLimit = 1000000.0;
  ClipperLib::JoinType type = ClipperLib::jtRound;
  if (join == OffsetJoin::kMiter) type = ClipperLib::jtMiter;
  if (join == OffsetJoin::kChamfer) type = ClipperLib::jtSquare;
  ClipperLib::PolyTree tree;
  COONS_RETURN_IF_ERROR(GuardClipper("offsetting a 2D region", [&] {
    ClipperLib::ClipperOffset offset(kMiterLimit, arcTolerance * detail::kClipperScale);
    offset.AddPaths(paths, type, ClipperLib::etClosedPolygon);
    offset.Execute(tree, amount * detail::kClipperScale);
  }));
  return detail::FromPolyTree(tree);
}

}  // namespace coons::csg
