#include "coons/tessellate/region_triangulation.h"

#include <algorithm>
#include <cstdint>
#include <numeric>

#include "coons/kernel/predicates.h"

namespace coons::tessellate {
namespace {

using kernel::Orient2d;
using kernel::Sign;
using kernel::Vec2;

// Whether c lies on the closed segment ab, given that a, b, c are collinear.
bool WithinSegment(const Vec2& a, const Vec2& b, const Vec2& c) {
  return std::min(a.x, b.x) <= c.x && c.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= c.y &&
         c.y <= std::max(a.y, b.y);
}

// Whether the closed segments ab and cd meet (none of whose endpoints coincide).
bool SegmentsMeet(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const Sign o1 = Orient2d(a, b, c), o2 = Orient2d(a, b, d);
  const Sign o3 = Orient2d(c, d, a), o4 = Orient2d(c, d, b);
  if (o1 != o2 && o3 != o4 && o1 != Sign::kZero && o2 != Sign::kZero && o3 != Sign::kZero &&
      o4 != Sign::kZero)
    return true;
  return (o1 == Sign::kZero && WithinSegment(a, b, c)) ||
         (o2 == Sign::kZero && WithinSegment(a, b, d)) ||
         (o3 == Sign::kZero && WithinSegment(c, d, a)) ||
         (o4 == Sign::kZero && WithinSegment(c, d, b));
}

// Whether the direction from v towards p points strictly into the region at v, whose
// boundary arrives from `prev` and leaves to `next` with the region on its left.
bool InWedge(const Vec2& prev, const Vec2& v, const Vec2& next, const Vec2& p) {
  const bool left1 = Orient2d(prev, v, p) == Sign::kPositive;
  const bool left2 = Orient2d(v, next, p) == Sign::kPositive;
  return Orient2d(prev, v, next) == Sign::kPositive ? (left1 && left2) : (left1 || left2);
}

// Non-zero winding number test with points on the boundary counting as inside.
bool InsideOrOn(const std::vector<Vec2>& pts, const std::vector<std::uint32_t>& loop,
                const Vec2& p) {
  int winding = 0;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const Vec2& a = pts[loop[i]];
    const Vec2& b = pts[loop[(i + 1) % loop.size()]];
    const Sign o = Orient2d(a, b, p);
    if (o == Sign::kZero && WithinSegment(a, b, p)) return true;
    if (a.y <= p.y) {
      if (b.y > p.y && o == Sign::kPositive) ++winding;
    } else if (b.y <= p.y && o == Sign::kNegative) {
      --winding;
    }
  }
  return winding != 0;
}

struct Part {
  std::vector<std::uint32_t> outer;
  std::vector<std::vector<std::uint32_t>> holes;
};

// Whether the bridge m-v crosses no edge of `loop` or of the holes not yet bridged (edges
// with an endpoint at m or v are judged by the wedge tests instead).
bool BridgeClear(const std::vector<Vec2>& pts, const std::vector<std::uint32_t>& loop,
                 const std::vector<std::vector<std::uint32_t>>& holes, std::size_t fromHole,
                 const Vec2& m, const Vec2& v) {
  auto clearOf = [&](const std::vector<std::uint32_t>& ring) {
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const Vec2& a = pts[ring[i]];
      const Vec2& b = pts[ring[(i + 1) % ring.size()]];
      if (a == m || a == v || b == m || b == v) continue;
      if (SegmentsMeet(m, v, a, b)) return false;
    }
    return true;
  };
  if (!clearOf(loop)) return false;
  for (std::size_t h = fromHole; h < holes.size(); ++h)
    if (!clearOf(holes[h])) return false;
  return true;
}

// Splices each hole into the outer loop through a bridge to a vertex it sees.
Result<std::vector<std::uint32_t>> Bridge(const std::vector<Vec2>& pts, Part part) {
  auto maxX = [&](const std::vector<std::uint32_t>& ring) {
    return std::max_element(ring.begin(), ring.end(), [&](std::uint32_t a, std::uint32_t b) {
      return pts[a].x < pts[b].x || (pts[a].x == pts[b].x && pts[a].y > pts[b].y);
    });
  };
  // Rightmost holes first, so that bridges tend to be short and meet no later hole.
  std::sort(part.holes.begin(), part.holes.end(),
            [&](const auto& a, const auto& b) { return pts[*maxX(a)].x > pts[*maxX(b)].x; });
  std::vector<std::uint32_t> loop = std::move(part.outer);
  for (std::size_t h = 0; h < part.holes.size(); ++h) {
    const std::vector<std::uint32_t>& hole = part.holes[h];
    const std::size_t hn = hole.size();
    // Try each hole vertex from the rightmost on, each against loop vertices by distance.
    std::vector<std::size_t> holeOrder(hn);
    std::iota(holeOrder.begin(), holeOrder.end(), 0);
    const std::size_t mFirst = static_cast<std::size_t>(maxX(hole) - hole.begin());
    std::rotate(holeOrder.begin(), holeOrder.begin() + static_cast<std::ptrdiff_t>(mFirst),
                holeOrder.end());
    bool done = false;
    for (std::size_t mi : holeOrder) {
      const Vec2& m = pts[hole[mi]];
      const Vec2& mPrev = pts[hole[(mi + hn - 1) % hn]];
      const Vec2& mNext = pts[hole[(mi + 1) % hn]];
      std::vector<std::size_t> cand(loop.size());
      std::iota(cand.begin(), cand.end(), 0);
      auto dist = [&](std::size_t q) {
        const Vec2 d = pts[loop[q]] - m;
        return d.x * d.x + d.y * d.y;
      };
      std::sort(cand.begin(), cand.end(),
                [&](std::size_t a, std::size_t b) { return dist(a) < dist(b); });
      const std::size_t ln = loop.size();
      for (std::size_t q : cand) {
        const Vec2& v = pts[loop[q]];
        if (v == m) continue;
        if (!InWedge(pts[loop[(q + ln - 1) % ln]], v, pts[loop[(q + 1) % ln]], m)) continue;
        if (!InWedge(mPrev, m, mNext, v)) continue;
        if (!BridgeClear(pts, loop, part.holes, h, m, v)) continue;
        // loop[..q], hole[mi..], hole[mi], loop[q..]
        std::vector<std::uint32_t> spliced;
        spliced.reserve(ln + hn + 2);
        spliced.insert(spliced.end(), loop.begin(),
                       loop.begin() + static_cast<std::ptrdiff_t>(q) + 1);
        for (std::size_t k = 0; k <= hn; ++k) spliced.push_back(hole[(mi + k) % hn]);
        spliced.insert(spliced.end(), loop.begin() + static_cast<std::ptrdiff_t>(q), loop.end());
        loop = std::move(spliced);
        done = true;
        break;
      }
      if (done) break;
    }
    if (!done)
      return MakeError(ErrorCode::kGeometry,
                       "region triangulation: no bridge from a hole to its outline (the region "
                       "is not sanitized)");
  }
  return loop;
}

// Ear clipping of one weakly simple counter-clockwise loop.
Status ClipEars(const std::vector<Vec2>& pts, const std::vector<std::uint32_t>& loop,
                std::vector<kernel::Triangle>& out) {
  const std::size_t n = loop.size();
  std::vector<std::size_t> prev(n), next(n);
  for (std::size_t i = 0; i < n; ++i) {
    prev[i] = (i + n - 1) % n;
    next[i] = (i + 1) % n;
  }
  auto at = [&](std::size_t node) -> const Vec2& { return pts[loop[node]]; };
  std::size_t remaining = n;
  std::size_t cur = 0;
  auto unlink = [&](std::size_t node) {
    next[prev[node]] = next[node];
    prev[next[node]] = prev[node];
    --remaining;
  };
  auto isEar = [&](std::size_t node) {
    const Vec2 &a = at(prev[node]), &b = at(node), &c = at(next[node]);
    if (Orient2d(a, b, c) != Sign::kPositive) return false;
    const double minX = std::min({a.x, b.x, c.x}), maxX = std::max({a.x, b.x, c.x});
    const double minY = std::min({a.y, b.y, c.y}), maxY = std::max({a.y, b.y, c.y});
    for (std::size_t k = next[next[node]]; k != prev[node]; k = next[k]) {
      const Vec2& p = at(k);
      if (p.x < minX || p.x > maxX || p.y < minY || p.y > maxY) continue;
      if (p == a || p == b || p == c) continue;
      if (Orient2d(a, b, p) != Sign::kNegative && Orient2d(b, c, p) != Sign::kNegative &&
          Orient2d(c, a, p) != Sign::kNegative)
        return false;
    }
    return true;
  };
  std::size_t stall = 0;
  while (remaining >= 3) {
    const std::size_t p = prev[cur], q = next[cur];
    if (at(p) == at(cur)) {  // a repeated point: drop the copy
      unlink(cur);
      cur = q;
      stall = 0;
      continue;
    }
    if (at(p) == at(q)) {  // a spike (a used-up bridge): drop both sides of it
      unlink(cur);
      unlink(q);
      cur = next[p];
      stall = 0;
      continue;
    }
    if (isEar(cur)) {
      out.push_back({loop[p], loop[cur], loop[q]});
      unlink(cur);
      cur = q;
      stall = 0;
      continue;
    }
    cur = q;
    if (++stall > remaining) break;
  }
  if (remaining < 3) return {};
  // What is left must have no area (collinear leftovers of bridges).
  for (std::size_t k = next[cur]; k != cur; k = next[k])
    if (Orient2d(at(cur), at(next[cur]), at(k)) != Sign::kZero)
      return MakeError(ErrorCode::kGeometry, "region triangulation: no ear left in an outline of " +
                                                 std::to_string(remaining) +
                                                 " vertices (the region is not sanitized)");
  return {};
}

}  // namespace

kernel::Region2 JoinTouchingOutlines(const kernel::Region2& region) {
  // Every vertex with its successor; reconnecting two occurrences of a point swaps their
  // successors, which joins two outlines into one or splits one into two.
  std::vector<Vec2> pts;
  std::vector<std::size_t> next, prev;
  for (const kernel::Outline2& o : region.outlines) {
    const std::size_t base = pts.size();
    for (std::size_t i = 0; i < o.size(); ++i) {
      pts.push_back(o[i]);
      next.push_back(base + (i + 1) % o.size());
      prev.push_back(base + (i + o.size() - 1) % o.size());
    }
  }
  std::vector<std::size_t> order(pts.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return pts[a].x < pts[b].x || (pts[a].x == pts[b].x && pts[a].y < pts[b].y);
  });
  bool changed = false;
  for (std::size_t s = 0; s < order.size();) {
    std::size_t e = s + 1;
    while (e < order.size() && pts[order[e]] == pts[order[s]]) ++e;
    // Each pair of occurrences whose wedges overlap is reconnected (a few rounds settle
    // points where more than two outlines meet).
    for (int round = 0; round < 4 && e - s > 1; ++round) {
      bool swapped = false;
      for (std::size_t a = s; a < e; ++a)
        for (std::size_t b = a + 1; b < e; ++b) {
          const std::size_t i = order[a], j = order[b];
          const Vec2 &p = pts[i], &pi = pts[prev[i]], &ni = pts[next[i]];
          const Vec2 &pj = pts[prev[j]], &nj = pts[next[j]];
          if (pi == p || ni == p || pj == p || nj == p) continue;
          const bool overlap = InWedge(pi, p, ni, pj) || InWedge(pi, p, ni, nj) ||
                               InWedge(pj, p, nj, pi) || InWedge(pj, p, nj, ni);
          if (!overlap) continue;
          std::swap(next[i], next[j]);
          prev[next[i]] = i;
          prev[next[j]] = j;
          swapped = changed = true;
        }
      if (!swapped) break;
    }
    s = e;
  }
  if (!changed) return region;
  kernel::Region2 out;
  out.sanitized = region.sanitized;
  std::vector<bool> used(pts.size(), false);
  for (std::size_t start = 0; start < pts.size(); ++start) {
    if (used[start]) continue;
    kernel::Outline2 o;
    for (std::size_t k = start; !used[k]; k = next[k]) {
      used[k] = true;
      o.push_back(pts[k]);
    }
    out.outlines.push_back(std::move(o));
  }
  return out;
}

Result<std::vector<kernel::Triangle>> TriangulateRegion(const kernel::Region2& region) {
  std::vector<Vec2> pts;
  std::vector<std::vector<std::uint32_t>> rings;
  std::vector<double> areas;
  for (const kernel::Outline2& o : region.outlines) {
    std::vector<std::uint32_t> ring(o.size());
    for (std::size_t i = 0; i < o.size(); ++i) {
      ring[i] = static_cast<std::uint32_t>(pts.size());
      pts.push_back(o[i]);
    }
    rings.push_back(std::move(ring));
    areas.push_back(kernel::SignedArea(o));
  }
  // Each hole goes to the smallest outer boundary around one of its vertices.
  std::vector<Part> parts;
  std::vector<std::size_t> partOf(rings.size(), SIZE_MAX);
  for (std::size_t i = 0; i < rings.size(); ++i)
    if (areas[i] > 0.0 && rings[i].size() >= 3) {
      partOf[i] = parts.size();
      parts.push_back(Part{rings[i], {}});
    }
  for (std::size_t h = 0; h < rings.size(); ++h) {
    if (!(areas[h] < 0.0) || rings[h].size() < 3) continue;
    std::size_t best = SIZE_MAX;
    for (std::size_t i = 0; i < rings.size(); ++i) {
      if (partOf[i] == SIZE_MAX) continue;
      if (best != SIZE_MAX && areas[i] >= areas[best]) continue;
      bool inside = true;
      for (std::uint32_t v : rings[h])
        if (!InsideOrOn(pts, rings[i], pts[v])) {
          inside = false;
          break;
        }
      if (inside) best = i;
    }
    if (best == SIZE_MAX)
      return MakeError(ErrorCode::kGeometry,
                       "region triangulation: outline " + std::to_string(h) +
                           " is a hole (clockwise) inside no outer boundary (the region is not "
                           "sanitized)");
    parts[partOf[best]].holes.push_back(rings[h]);
  }
  std::vector<kernel::Triangle> out;
  for (Part& part : parts) {
    COONS_ASSIGN_OR_RETURN(std::vector<std::uint32_t> loop, Bridge(pts, std::move(part)));
    COONS_RETURN_IF_ERROR(ClipEars(pts, loop, out));
  }
  return out;
}

}  // namespace coons::tessellate
