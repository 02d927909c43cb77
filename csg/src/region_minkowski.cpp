#include "region_minkowski.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "clipper_grid.h"

namespace coons::csg::detail {
namespace {

using ClipperLib::cInt;
using ClipperLib::IntPoint;
using ClipperLib::Path;
using ClipperLib::Paths;

// Bounds the memory of one step (about 100 bytes a quadrilateral).
constexpr std::size_t kMaxQuads = 20'000'000;

// Largest |coordinate| of any point, in grid units.
cInt Reach(const Paths& paths) {
  cInt reach = 0;
  for (const Path& path : paths)
    for (const IntPoint& p : path)
      reach = std::max({reach, p.X < 0 ? -p.X : p.X, p.Y < 0 ? -p.Y : p.Y});
  return reach;
}

// The quadrilaterals that outline `a` sweeps when translated along the closed outline `b`:
// one per pair of consecutive vertices of b and consecutive vertices of a, each turned
// counter-clockwise. Unlike ClipperLib::MinkowskiSum they are not united here, so that all
// of them meet in one union (rounded intersection points of a partial union could open cracks).
void AddSweptQuads(const Path& a, const Path& b, Paths& out) {
  if (a.empty() || b.empty()) return;
  const std::size_t na = a.size(), nb = b.size();
  auto at = [&](std::size_t i, std::size_t j) {
    return IntPoint(b[i % nb].X + a[j % na].X, b[i % nb].Y + a[j % na].Y);
  };
  for (std::size_t i = 0; i < nb; ++i) {
    for (std::size_t j = 0; j < na; ++j) {
      Path quad{at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)};
      if (!ClipperLib::Orientation(quad)) ClipperLib::ReversePath(quad);
      out.push_back(std::move(quad));
    }
  }
}

// Copies of `a` translated to the first vertex of every outer (counter-clockwise) outline of
// `b`: the swept quads cover only the neighbourhood of the boundary; these fill the rest. Any
// point of b's component would do, since a copy placed anywhere in it lies inside the sum.
void AddInsides(const Paths& a, const Paths& b, Paths& out) {
  for (const Path& outline : b) {
    if (outline.empty() || !ClipperLib::Orientation(outline)) continue;
    const IntPoint shift = outline.front();
    for (const Path& path : a) {
      Path moved = path;
      for (IntPoint& p : moved) {
        p.X += shift.X;
        p.Y += shift.Y;
      }
      out.push_back(std::move(moved));
    }
  }
}

__extension__ using Int128 = __int128;

Int128 Cross(const IntPoint& o, const IntPoint& a, const IntPoint& b) {
  return (static_cast<Int128>(a.X) - o.X) * (static_cast<Int128>(b.Y) - o.Y) -
         (static_cast<Int128>(a.Y) - o.Y) * (static_cast<Int128>(b.X) - o.X);
}

// The convex hull of `points`, counter-clockwise, collinear points left out (monotone chain,
// exact on the grid).
Path ConvexHull(Path points) {
  std::sort(points.begin(), points.end(), [](const IntPoint& a, const IntPoint& b) {
    return a.X < b.X || (a.X == b.X && a.Y < b.Y);
  });
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() < 3) return points;
  Path hull(2 * points.size());
  std::size_t k = 0;
  for (const IntPoint& p : points) {
    while (k >= 2 && Cross(hull[k - 2], hull[k - 1], p) <= 0) --k;
    hull[k++] = p;
  }
  for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && Cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);
  return hull;
}

// Whether `paths` is one convex outline, counter-clockwise: its vertices, collinear ones left
// out, are its hull's in the same cyclic order.
bool IsConvex(const Paths& paths) {
  if (paths.size() != 1 || paths[0].size() < 3) return false;
  const Path& p = paths[0];
  Path corners;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const IntPoint& prev = p[(i + p.size() - 1) % p.size()];
    const IntPoint& next = p[(i + 1) % p.size()];
    if (Cross(prev, p[i], next) != 0) corners.push_back(p[i]);
  }
  const Path hull = ConvexHull(p);
  if (corners.size() != hull.size() || hull.size() < 3) return false;
  const auto start = std::find(corners.begin(), corners.end(), hull[0]);
  if (start == corners.end()) return false;
  std::rotate(corners.begin(), start, corners.end());
  return corners == hull;
}

// For a convex `b`: each edge of every outline of `a` swept along b, the hull of b placed at
// both ends of the edge. The union of these convex pieces is what the quadrilaterals of
// AddSweptQuads cover, from one piece per edge of a instead of |b| overlapping ones.
void AddSweptEdges(const Paths& a, const Path& b, Paths& out) {
  Path ends(2 * b.size());
  for (const Path& outline : a) {
    for (std::size_t i = 0; i < outline.size(); ++i) {
      const IntPoint& p = outline[i];
      const IntPoint& q = outline[(i + 1) % outline.size()];
      for (std::size_t j = 0; j < b.size(); ++j) {
        ends[2 * j] = IntPoint(p.X + b[j].X, p.Y + b[j].Y);
        ends[2 * j + 1] = IntPoint(q.X + b[j].X, q.Y + b[j].Y);
      }
      out.push_back(ConvexHull(ends));
    }
  }
}

// A region's outlines on the grid, counter-clockwise where it is given unsanitized (as
// OpenSCAD's fromPolygon2d reads a polygon as given).
Result<Paths> OperandPaths(const kernel::Region2& region, std::size_t index) {
  Result<Paths> paths = ToClipperPaths(region);
  if (!paths.ok()) return std::move(paths).error().WithParent("operand " + std::to_string(index));
  if (!region.sanitized)
    for (Path& p : paths.value())
      if (!ClipperLib::Orientation(p)) ClipperLib::ReversePath(p);
  return paths;
}

}  // namespace

Result<kernel::Region2> MinkowskiOfRegions(const std::vector<kernel::Region2>& operands) {
  if (operands.empty()) return kernel::Region2{.outlines = {}, .sanitized = true};
  if (operands.size() == 1) return operands[0];
  COONS_ASSIGN_OR_RETURN(Paths sum, OperandPaths(operands[0], 0));
  const double limit = ClipperRangeLimit() * kClipperScale;
  ClipperLib::PolyTree tree;
  for (std::size_t k = 1; k < operands.size(); ++k) {
    COONS_ASSIGN_OR_RETURN(Paths next, OperandPaths(operands[k], k));
    if (!(static_cast<double>(Reach(sum)) + static_cast<double>(Reach(next)) < limit))
      return MakeError(ErrorCode::kInvalidArgument,
                       "minkowski operand " + std::to_string(k) +
                           ": the sum reaches beyond the 2D grid's range (|x|, |y| < " +
                           std::to_string(ClipperRangeLimit()) + ")");
    std::size_t countA = 0, countB = 0;
    for (const Path& p : sum) countA += p.size();
    for (const Path& p : next) countB += p.size();
    if (countB != 0 && countA > kMaxQuads / countB)
      return MakeError(ErrorCode::kLimitExceeded,
                       "minkowski operand " + std::to_string(k) + ": " + std::to_string(countA) +
                           " x " + std::to_string(countB) + " vertices sweep more than " +
                           std::to_string(kMaxQuads) + " quadrilaterals");
    Paths terms;
    if (IsConvex(next)) {
      AddSweptEdges(sum, next[0], terms);
    } else if (IsConvex(sum)) {
      AddSweptEdges(next, sum[0], terms);
    } else {
      terms.reserve(countA * countB);
      for (const Path& b : next)
        for (const Path& a : sum) AddSweptQuads(a, b, terms);
    }
    AddInsides(sum, next, terms);
    AddInsides(next, sum, terms);
    const bool last = k + 1 == operands.size();
    COONS_RETURN_IF_ERROR(GuardClipper("2D minkowski", [&] {
      ClipperLib::Clipper clipper;
      clipper.AddPaths(terms, ClipperLib::ptSubject, true);
      if (last)
        clipper.Execute(ClipperLib::ctUnion, tree, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
      else
        clipper.Execute(ClipperLib::ctUnion, sum, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
    }));
  }
  return FromPolyTree(tree);
}

}  // namespace coons::csg::detail
