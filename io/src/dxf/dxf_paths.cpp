#include "dxf_paths.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <set>

namespace coons::io::dxf {
namespace {

constexpr double kGrid = 0.0009765625;  // OpenSCAD's GRID_COARSE

}  // namespace

std::uint32_t SegmentSet::Align(kernel::Vec2 p) {
  Key k{static_cast<std::int64_t>(std::round(p.x / kGrid)),
        static_cast<std::int64_t>(std::round(p.y / kGrid))};
  if (!cellIndex_.count(k)) {
    int best = 10;
    Key snapped = k;
    for (std::int64_t jx = k.x - 1; jx <= k.x + 1; ++jx)
      for (std::int64_t jy = k.y - 1; jy <= k.y + 1; ++jy) {
        if (!cellIndex_.count(Key{jx, jy})) continue;
        const int d = static_cast<int>(std::llabs(k.x - jx) + std::llabs(k.y - jy));
        if (d < best) {
          best = d;
          snapped = Key{jx, jy};
        }
      }
    k = snapped;
  }
  auto [it, inserted] = cellIndex_.try_emplace(k, static_cast<std::uint32_t>(cellKeys_.size()));
  if (inserted) {
    cellKeys_.push_back(k);
    cellLines_.emplace_back();
  }
  return it->second;
}

void SegmentSet::Add(kernel::Vec2 a, kernel::Vec2 b) {
  const std::uint32_t ca = Align(a);
  const std::uint32_t cb = Align(b);
  const auto index = static_cast<std::uint32_t>(lines_.size());
  cellLines_[ca].push_back(index);
  cellLines_[cb].push_back(index);
  lines_.push_back(Line{{ca, cb}});
}

kernel::Region2 SegmentSet::ToRegion() const {
  const std::size_t n = lines_.size();
  std::vector<char> disabled(n, 0);
  std::vector<std::size_t> enabledIn(cellLines_.size()), cursor(cellLines_.size(), 0);
  for (std::size_t c = 0; c < cellLines_.size(); ++c) enabledIn[c] = cellLines_[c].size();
  auto occurrences = [&](std::size_t l, std::uint32_t c) {
    return static_cast<std::size_t>(lines_[l].cell[0] == c) + (lines_[l].cell[1] == c);
  };
  // An endpoint is free when no other enabled line touches its cell.
  auto freeEnd = [&](std::size_t l, int j) {
    const std::uint32_t c = lines_[l].cell[j];
    return enabledIn[c] == occurrences(l, c);
  };
  // The first enabled line in a cell (OpenSCAD scans the cell's list in order).
  auto firstEnabled = [&](std::uint32_t c) -> std::int64_t {
    const auto& v = cellLines_[c];
    while (cursor[c] < v.size() && disabled[v[cursor[c]]]) ++cursor[c];
    return cursor[c] < v.size() ? static_cast<std::int64_t>(v[cursor[c]]) : -1;
  };
  std::set<std::size_t> candidates;  // lines that may have a free endpoint
  for (std::size_t l = 0; l < n; ++l)
    if (freeEnd(l, 0) || freeEnd(l, 1)) candidates.insert(l);
  std::size_t enabledCount = n;
  auto disable = [&](std::size_t l) {
    disabled[l] = 1;
    --enabledCount;
    for (int j = 0; j < 2; ++j) {
      const std::uint32_t c = lines_[l].cell[j];
      if (j == 1 && c == lines_[l].cell[0]) break;
      enabledIn[c] -= occurrences(l, c);
      if (enabledIn[c] > 2) continue;
      for (std::size_t i = cursor[c]; i < cellLines_[c].size(); ++i)
        if (!disabled[cellLines_[c][i]]) candidates.insert(cellLines_[c][i]);
    }
  };

  struct Path {
    std::vector<std::uint32_t> cells;
    bool closed = false;
  };
  std::vector<Path> paths;
  auto walk = [&](std::size_t line, int point, bool closed) {
    Path path;
    path.closed = closed;
    path.cells.push_back(lines_[line].cell[point]);
    while (true) {
      const std::uint32_t ref = lines_[line].cell[!point];
      path.cells.push_back(ref);
      disable(line);
      const std::int64_t k = firstEnabled(ref);
      if (k < 0) break;
      line = static_cast<std::size_t>(k);
      point = lines_[line].cell[0] == ref ? 0 : 1;
    }
    paths.push_back(std::move(path));
  };
  // Open paths: from the lowest-numbered enabled line with a free endpoint, endpoint 0 first.
  while (enabledCount > 0 && !candidates.empty()) {
    const std::size_t l = *candidates.begin();
    candidates.erase(candidates.begin());
    if (disabled[l]) continue;
    if (freeEnd(l, 0)) {
      walk(l, 0, false);
    } else if (freeEnd(l, 1)) {
      walk(l, 1, false);
    }
  }
  // Closed paths: from the lowest-numbered enabled line.
  for (std::size_t l = 0; l < n && enabledCount > 0; ++l)
    if (!disabled[l]) walk(l, 0, true);

  auto pos = [&](std::uint32_t c) {
    return kernel::Vec2(static_cast<double>(cellKeys_[c].x) * kGrid,
                        static_cast<double>(cellKeys_[c].y) * kGrid);
  };
  // fixup_path_direction: it stops at the first open path (open paths come first).
  for (Path& p : paths) {
    if (!p.closed) break;
    const std::size_t size = p.cells.size();
    std::size_t b = 0;
    for (std::size_t j = 1; j < size; ++j)
      if (pos(p.cells[j]).x < pos(p.cells[b]).x) b = j;
    const std::size_t a = b == 0 ? size - 2 : b - 1;
    const std::size_t c = b == size - 1 ? 1 : b + 1;
    const kernel::Vec2 va = pos(p.cells[a]) - pos(p.cells[b]);
    const kernel::Vec2 vc = pos(p.cells[c]) - pos(p.cells[b]);
    if (std::atan2(va.x, va.y) < std::atan2(vc.x, vc.y))
      std::reverse(p.cells.begin(), p.cells.end());
  }
  kernel::Region2 region;
  for (const Path& p : paths) {
    kernel::Outline2 outline;
    const std::size_t size = p.cells.size();
    const std::size_t end = p.closed ? size : size + 1;
    for (std::size_t j = 1; j < end; ++j) outline.push_back(pos(p.cells[size - j]));
    if (outline.size() >= 3) region.outlines.push_back(std::move(outline));
  }
  return region;
}

}  // namespace coons::io::dxf
