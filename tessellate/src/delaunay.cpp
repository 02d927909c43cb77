#include "coons/tessellate/delaunay.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "coons/kernel/huge_pages.h"
#include "coons/kernel/predicates.h"

namespace coons::tessellate {
namespace {

using kernel::Sign;
using kernel::Vec2;

constexpr std::uint32_t kInfinite = std::numeric_limits<std::uint32_t>::max() - 1;
constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

// A triangle of the triangulation closed by the vertex at infinity: v counter-clockwise,
// n[i] the triangle across the edge opposite v[i]. An infinite triangle (x, y, inf) covers
// the half-plane left of x -> y beyond the hull edge y -> x.
struct Tri {
  std::uint32_t v[3];
  std::uint32_t n[3];
};

inline int Next(int i) { return i == 2 ? 0 : i + 1; }
inline int Prev(int i) { return i == 0 ? 2 : i - 1; }

// xorshift64: a fixed, portable stream, so that the walk (and so the result on cocircular
// input) does not depend on the standard library.
struct Random {
  std::uint64_t s = 0x9e3779b97f4a7c15ull;
  std::uint64_t operator()() {
    s ^= s << 13;
    s ^= s >> 7;
    s ^= s << 17;
    return s;
  }
};

// Position along a Hilbert curve of order 16 of the cell (x, y), each in [0, 2^16).
std::uint64_t HilbertIndex(std::uint32_t x, std::uint32_t y) {
  std::uint64_t d = 0;
  for (std::uint32_t s = 1u << 15; s > 0; s >>= 1) {
    const std::uint32_t rx = (x & s) ? 1 : 0;
    const std::uint32_t ry = (y & s) ? 1 : 0;
    d += std::uint64_t{s} * s * ((3 * rx) ^ ry);
    if (ry == 0) {
      if (rx == 1) {
        x = s - 1 - (x & (s - 1)) + (x & ~(s - 1));
        y = s - 1 - (y & (s - 1)) + (y & ~(s - 1));
        x &= 0xffff;
        y &= 0xffff;
      }
      std::swap(x, y);
    }
  }
  return d;
}

// Sorts v[0, n) by the upper 32 bits, stably (four 8-bit LSD passes through `tmp`).
void RadixSortHigh32(std::uint64_t* v, std::uint64_t* tmp, std::size_t n) {
  for (int shift = 32; shift < 64; shift += 8) {
    std::size_t count[257] = {};
    for (std::size_t i = 0; i < n; ++i) ++count[((v[i] >> shift) & 0xff) + 1];
    for (int b = 0; b < 256; ++b) count[b + 1] += count[b];
    for (std::size_t i = 0; i < n; ++i) tmp[count[(v[i] >> shift) & 0xff]++] = v[i];
    std::swap(v, tmp);
  }
  // Four passes: the sorted data is back in the caller's `v`.
}

// Biased randomized insertion order (Amenta, Choi and Rote's BRIO): each point joins a round
// by a hash of its index (round k, counted from the last, with probability 7/8^(k+1)), the
// rounds go smallest first, and each round runs along a Hilbert curve: random enough that
// flips stay expected-constant, local enough that walks are short. Every pass is sequential
// over the points (a shuffle's random reads cost more than the rest together).
std::vector<std::uint32_t> InsertionOrder(std::span<const Vec2> points) {
  const std::size_t n = points.size();
  Vec2 lo(std::numeric_limits<double>::infinity()), hi(-lo);
  for (const Vec2& p : points) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  const Vec2 extent = glm::max(hi - lo, Vec2(1e-300));
  auto cell = [&](double v, double l, double e) {
    const double t = std::clamp((v - l) / e, 0.0, 1.0);
    return std::min<std::uint32_t>(static_cast<std::uint32_t>(t * 65536.0), 65535);
  };
  constexpr int kRounds = 8;
  auto roundOf = [](std::uint64_t i) {
    std::uint64_t h = (i + 1) * 0x9e3779b97f4a7c15ull;  // splitmix64's finalizer
    h = (h ^ (h >> 30)) * 0xbf58476d1ce4e5b9ull;
    h = (h ^ (h >> 27)) * 0x94d049bb133111ebull;
    h ^= h >> 31;
    const int level = h == 0 ? kRounds - 1 : __builtin_ctzll(h) / 3;
    return kRounds - 1 - std::min(level, kRounds - 1);  // 0: the first (smallest) round
  };
  std::size_t start[kRounds + 1] = {};
  std::vector<std::uint8_t> round(n);
  for (std::size_t i = 0; i < n; ++i) {
    round[i] = static_cast<std::uint8_t>(roundOf(i));
    ++start[round[i] + 1];
  }
  for (int r = 0; r < kRounds; ++r) start[r + 1] += start[r];
  // (Hilbert index << 32 | point), by round, then sorted by the index within each round (a
  // stable radix sort keeps index order among points in one cell).
  std::vector<std::uint64_t> keyed, scratch;
  kernel::ReserveLarge(keyed, n);
  kernel::ReserveLarge(scratch, n);
  keyed.resize(n);
  scratch.resize(n);
  std::size_t fill[kRounds];
  std::copy(start, start + kRounds, fill);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& p = points[i];
    keyed[fill[round[i]]++] =
        HilbertIndex(cell(p.x, lo.x, extent.x), cell(p.y, lo.y, extent.y)) << 32 | i;
  }
  for (int r = 0; r < kRounds; ++r)
    RadixSortHigh32(keyed.data() + start[r], scratch.data() + start[r], start[r + 1] - start[r]);
  std::vector<std::uint32_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = static_cast<std::uint32_t>(keyed[i]);
  return order;
}

class Builder {
 public:
  explicit Builder(std::span<const Vec2> points) : p_(points) {
    kernel::ReserveLarge(tris_, 2 * points.size() + 4);
  }

  // Makes the first triangle (a, b, c, not collinear) and its three infinite neighbours.
  void Start(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    if (Orient(a, b, c) == Sign::kNegative) std::swap(b, c);
    tris_.push_back({{a, b, c}, {1, 2, 3}});
    // Across the edge opposite v[i] of the first triangle lies (v[i+2], v[i+1], inf).
    tris_.push_back({{c, b, kInfinite}, {3, 2, 0}});
    tris_.push_back({{a, c, kInfinite}, {1, 3, 0}});
    tris_.push_back({{b, a, kInfinite}, {2, 1, 0}});
    last_ = 0;
  }

  // Inserts point q; returns the vertex it coincides with, or q itself.
  std::uint32_t Insert(std::uint32_t q) {
    const Location at = Locate(q);
    if (at.vertex != kNone) return at.vertex;
    if (at.edge < 0) {
      SplitTriangle(at.tri, q);
    } else {
      SplitEdge(at.tri, at.edge, q);
    }
    Legalize(q);
    return q;
  }

  // The triangles and hull with vertex v (a position in insertion order) as input point
  // order[v].
  Triangulation2 Finish(std::vector<std::uint32_t> representative,
                        const std::vector<std::uint32_t>& order) {
    Triangulation2 out;
    out.representative = std::move(representative);
    kernel::ReserveLarge(out.triangles, tris_.size() / 2 + 2);
    std::vector<std::uint32_t> hullNext(p_.size(), kNone);
    std::uint32_t hullStart = kNone;
    for (const Tri& t : tris_) {
      int k = -1;
      for (int i = 0; i < 3; ++i)
        if (t.v[i] == kInfinite) k = i;
      if (k < 0) {
        out.triangles.push_back({order[t.v[0]], order[t.v[1]], order[t.v[2]]});
        continue;
      }
      // (x, y, inf): the hull runs y -> x counter-clockwise.
      const std::uint32_t x = t.v[Next(k)], y = t.v[Prev(k)];
      hullNext[y] = x;
      hullStart = y;
    }
    for (std::uint32_t v = hullStart; v != kNone;) {
      out.hull.push_back(order[v]);
      v = hullNext[v];
      if (v == hullStart) break;
    }
    return out;
  }

 private:
  struct Location {
    std::uint32_t tri = kNone;
    int edge = -1;                 // index of the vertex opposite the edge q lies on
    std::uint32_t vertex = kNone;  // the vertex q coincides with
  };

  Sign Orient(std::uint32_t a, std::uint32_t b, std::uint32_t c) const {
    return kernel::Orient2d(p_[a], p_[b], p_[c]);
  }

  // Where q lies on the line of a -> b (known collinear): -1 before a, 0 at a, 1 strictly
  // between, 2 at b, 3 beyond b. Exact: comparisons of doubles along the dominant axis.
  int AlongSegment(std::uint32_t a, std::uint32_t b, std::uint32_t q) const {
    const Vec2 &pa = p_[a], &pb = p_[b], &pq = p_[q];
    const int axis = std::fabs(pb.x - pa.x) >= std::fabs(pb.y - pa.y) ? 0 : 1;
    const double s = pa[axis], e = pb[axis], t = pq[axis];
    if (t == s) return 0;
    if (t == e) return 2;
    const bool up = e > s;
    if (up ? t < s : t > s) return -1;
    if (up ? t > e : t < e) return 3;
    return 1;
  }

  // A remembering stochastic walk (Devillers, Pion and Teillaud) from the last insertion.
  Location Locate(std::uint32_t q) {
    std::uint32_t t = last_;
    for (;;) {
      const Tri& tri = tris_[t];
      int inf = -1;
      for (int i = 0; i < 3; ++i)
        if (tri.v[i] == kInfinite) inf = i;
      if (inf >= 0) {
        const std::uint32_t x = tri.v[Next(inf)], y = tri.v[Prev(inf)];
        const Sign o = Orient(x, y, q);
        if (o == Sign::kNegative) {
          t = tri.n[inf];
          continue;
        }
        if (o == Sign::kPositive) return {t, -1, kNone};
        switch (AlongSegment(x, y, q)) {
          case 0:
            return {t, -1, x};
          case 2:
            return {t, -1, y};
          case 1:
            return {t, inf, kNone};
          case 3:
            t = tri.n[Next(inf)];  // across (y, inf)
            continue;
          default:
            t = tri.n[Prev(inf)];  // across (inf, x)
            continue;
        }
      }
      const int first = static_cast<int>(rng_() % 3);
      bool moved = false;
      int zeros = 0, zeroEdge = -1, zeroMask = 0;
      for (int j = 0; j < 3 && !moved; ++j) {
        const int e = (first + j) % 3;
        const Sign o = Orient(tri.v[Next(e)], tri.v[Prev(e)], q);
        if (o == Sign::kNegative) {
          t = tri.n[e];
          moved = true;
        } else if (o == Sign::kZero) {
          ++zeros;
          zeroEdge = e;
          zeroMask |= 1 << e;
        }
      }
      if (moved) continue;
      if (zeros == 0) return {t, -1, kNone};
      if (zeros == 1) return {t, zeroEdge, kNone};
      // On two edge lines: q is their shared vertex, the one opposite the third edge.
      const int k = zeroMask == 3 ? 2 : (zeroMask == 5 ? 1 : 0);
      return {t, -1, tri.v[k]};
    }
  }

  void Relink(std::uint32_t t, std::uint32_t from, std::uint32_t to) {
    if (t == kNone) return;
    for (std::uint32_t& n : tris_[t].n)
      if (n == from) {
        n = to;
        return;
      }
  }

  void SplitTriangle(std::uint32_t t, std::uint32_t q) {
    const Tri old = tris_[t];
    const std::uint32_t a = old.v[0], b = old.v[1], c = old.v[2];
    const auto t1 = static_cast<std::uint32_t>(tris_.size());
    const std::uint32_t t2 = t1 + 1;
    tris_[t] = {{a, b, q}, {t1, t2, old.n[2]}};
    tris_.push_back({{b, c, q}, {t2, t, old.n[0]}});
    tris_.push_back({{c, a, q}, {t, t1, old.n[1]}});
    Relink(old.n[0], t, t1);
    Relink(old.n[1], t, t2);
    pending_ = {{t, 2}, {t1, 2}, {t2, 2}};
    last_ = t;
  }

  void SplitEdge(std::uint32_t t, int e, std::uint32_t q) {
    const Tri ot = tris_[t];
    const std::uint32_t c = ot.v[e], a = ot.v[Next(e)], b = ot.v[Prev(e)];
    const std::uint32_t u = ot.n[e];
    const Tri ou = tris_[u];
    int f = 0;
    while (ou.n[f] != t) ++f;
    const std::uint32_t d = ou.v[f];  // u = (b, a, d) up to rotation
    auto across = [](const Tri& tri, std::uint32_t opposite) {
      for (int i = 0; i < 3; ++i)
        if (tri.v[i] == opposite) return tri.n[i];
      return kNone;
    };
    const std::uint32_t tCA = across(ot, b), tBC = across(ot, a);
    const std::uint32_t uAD = across(ou, b), uDB = across(ou, a);
    const auto t2 = static_cast<std::uint32_t>(tris_.size());
    const std::uint32_t u2 = t2 + 1;
    tris_[t] = {{c, a, q}, {u, t2, tCA}};
    tris_.push_back({{b, c, q}, {t, u2, tBC}});
    tris_[u] = {{a, d, q}, {u2, t, uAD}};
    tris_.push_back({{d, b, q}, {t2, u, uDB}});
    Relink(tBC, t, t2);
    Relink(uDB, u, u2);
    pending_ = {{t, 2}, {t2, 2}, {u, 2}, {u2, 2}};
    last_ = t;
  }

  // Whether q (a vertex of the triangle across) lies in the circumcircle of tri: for an
  // infinite triangle (x, y, inf), whether it lies beyond the hull edge.
  bool InConflict(const Tri& tri, std::uint32_t q) const {
    for (int i = 0; i < 3; ++i) {
      if (tri.v[i] != kInfinite) continue;
      const std::uint32_t x = tri.v[Next(i)], y = tri.v[Prev(i)];
      const Sign o = Orient(x, y, q);
      return o == Sign::kPositive || (o == Sign::kZero && AlongSegment(x, y, q) == 1);
    }
    return kernel::InCircle(p_[tri.v[0]], p_[tri.v[1]], p_[tri.v[2]], p_[q]) == Sign::kPositive;
  }

  // Lawson's flips of the edges opposite q until every edge around q is locally Delaunay.
  void Legalize(std::uint32_t q) {
    while (!pending_.empty()) {
      const auto [t, i] = pending_.back();
      pending_.pop_back();
      const std::uint32_t u = tris_[t].n[i];
      if (!InConflict(tris_[u], q)) continue;
      const Tri ot = tris_[t], ou = tris_[u];
      const std::uint32_t a = ot.v[Next(i)], b = ot.v[Prev(i)];
      int j = 0;
      while (ou.n[j] != t) ++j;
      const std::uint32_t d = ou.v[j];
      // ot = (q, a, b), ou = (b, a, d) up to rotation; the flip makes (q, a, d), (q, d, b).
      const std::uint32_t x1 = ot.n[Next(i)], x2 = ot.n[Prev(i)];  // across (b, q), (q, a)
      std::uint32_t y1 = kNone, y2 = kNone;                        // across (a, d), (d, b)
      for (int k = 0; k < 3; ++k) {
        if (ou.v[k] == b) y1 = ou.n[k];
        if (ou.v[k] == a) y2 = ou.n[k];
      }
      tris_[t] = {{q, a, d}, {y1, u, x2}};
      tris_[u] = {{q, d, b}, {y2, x1, t}};
      Relink(y1, u, t);
      Relink(x1, t, u);
      pending_.push_back({t, 0});
      pending_.push_back({u, 0});
    }
  }

  std::span<const Vec2> p_;
  std::vector<Tri> tris_;
  std::vector<std::pair<std::uint32_t, int>> pending_;
  std::uint32_t last_ = 0;
  Random rng_;
};

// The points along their common line from one end to the other, duplicates left out.
std::vector<std::uint32_t> CollinearHull(std::span<const Vec2> points,
                                         const std::vector<std::uint32_t>& representative) {
  std::vector<std::uint32_t> ids;
  for (std::uint32_t i = 0; i < points.size(); ++i)
    if (representative[i] == i) ids.push_back(i);
  if (ids.size() < 2) return ids;
  const Vec2 o = points[ids[0]];
  const Vec2 dir = points[ids[1]] - o;
  std::sort(ids.begin(), ids.end(), [&](std::uint32_t a, std::uint32_t b) {
    const Vec2 pa = points[a], pb = points[b];
    const int axis = std::fabs(dir.x) >= std::fabs(dir.y) ? 0 : 1;
    return pa[axis] < pb[axis];
  });
  return ids;
}

}  // namespace

Result<Triangulation2> Delaunay(std::span<const kernel::Vec2> points) {
  if (points.size() > (std::size_t{1} << 31))
    return MakeError(ErrorCode::kLimitExceeded, "Delaunay takes at most 2^31 points (got " +
                                                    std::to_string(points.size()) + ")");
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!std::isfinite(points[i].x) || !std::isfinite(points[i].y))
      return MakeError(ErrorCode::kInvalidArgument,
                       "Delaunay point " + std::to_string(i) + " is not finite");
  const std::vector<std::uint32_t> order = InsertionOrder(points);
  std::vector<std::uint32_t> representative(points.size());
  for (std::uint32_t i = 0; i < points.size(); ++i) representative[i] = i;
  // The first triangle: the first point, the next distinct one, the next off their line.
  std::size_t second = 1, third = 0;
  while (second < order.size() && points[order[second]] == points[order[0]]) ++second;
  for (std::size_t k = second + 1; k < order.size() && third == 0; ++k)
    if (kernel::Orient2d(points[order[0]], points[order[second]], points[order[k]]) !=
        kernel::Sign::kZero)
      third = k;
  if (second >= order.size() || third == 0) {
    // Fewer than three distinct points, or all on one line: coincidences by sorting.
    std::vector<std::uint32_t> byPos(points.size());
    for (std::uint32_t i = 0; i < points.size(); ++i) byPos[i] = i;
    std::stable_sort(byPos.begin(), byPos.end(), [&](std::uint32_t a, std::uint32_t b) {
      return points[a].x < points[b].x || (points[a].x == points[b].x && points[a].y < points[b].y);
    });
    for (std::size_t k = 1; k < byPos.size(); ++k)
      if (points[byPos[k]] == points[byPos[k - 1]])
        representative[byPos[k]] = representative[byPos[k - 1]];
    Triangulation2 out;
    out.hull = CollinearHull(points, representative);
    out.representative = std::move(representative);
    return out;
  }
  // The points copied in insertion order: consecutive insertions touch neighbouring memory,
  // as their triangles (made in the same order) do.
  std::vector<Vec2> sorted;
  kernel::ReserveLarge(sorted, points.size());
  for (std::size_t k = 0; k < order.size(); ++k) sorted.push_back(points[order[k]]);
  Builder builder(sorted);
  builder.Start(0, static_cast<std::uint32_t>(second), static_cast<std::uint32_t>(third));
  for (std::size_t k = 1; k < order.size(); ++k) {
    if (k == second || k == third) continue;
    const std::uint32_t at = builder.Insert(static_cast<std::uint32_t>(k));
    representative[order[k]] = order[at];
  }
  return builder.Finish(std::move(representative), order);
}

}  // namespace coons::tessellate
