#include "clipper_grid.h"

#include <cmath>
#include <sstream>

namespace coons::csg::detail {

Error GridError(const kernel::Vec2& p, std::string_view what) {
  const int axis = std::fabs(p.x) < ClipperRangeLimit() ? 1 : 0;
  const double v = p[axis];
  std::ostringstream msg;
  msg.precision(17);
  msg << what << ": " << (axis == 0 ? "x" : "y") << " = " << v;
  if (std::isfinite(v))
    msg << " is beyond the 2D grid's range (|x|, |y| < " << ClipperRangeLimit() << ")";
  else
    msg << " is not finite";
  return MakeError(ErrorCode::kInvalidArgument, msg.str());
}

Result<ClipperLib::Paths> ToClipperPaths(const kernel::Region2& region) {
  ClipperLib::Paths paths;
  paths.reserve(region.outlines.size());
  for (std::size_t i = 0; i < region.outlines.size(); ++i) {
    const kernel::Outline2& outline = region.outlines[i];
    ClipperLib::Path path;
    path.reserve(outline.size());
    for (std::size_t j = 0; j < outline.size(); ++j) {
      if (!OnGrid(outline[j]))
        return GridError(outline[j],
                         "outline " + std::to_string(i) + " vertex " + std::to_string(j));
      path.emplace_back(ToGrid(outline[j].x), ToGrid(outline[j].y));
    }
    paths.push_back(std::move(path));
  }
  return paths;
}

kernel::Region2 FromPolyTree(const ClipperLib::PolyTree& tree) {
  kernel::Region2 out;
  out.sanitized = true;
  for (const ClipperLib::PolyNode* node = tree.GetFirst(); node; node = node->GetNext()) {
    ClipperLib::Path cleaned;
    ClipperLib::CleanPolygon(node->Contour, cleaned);
    if (cleaned.size() < 3) continue;
    kernel::Outline2 outline;
    outline.reserve(cleaned.size());
    for (const ClipperLib::IntPoint& p : cleaned)
      outline.emplace_back(FromGrid(p.X), FromGrid(p.Y));
    out.outlines.push_back(std::move(outline));
  }
  return out;
}

}  // namespace coons::csg::detail
