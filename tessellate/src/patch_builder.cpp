#include <algorithm>
#include <cmath>

#include "coons/kernel/octree.h"
#include "network_sides.h"
#include "network_tessellator.h"

// Building and checking each patch's triangles, and refining grids and edges where a check
// fails.
namespace coons::tessellate::detail {

using kernel::Vec2;
using kernel::Vec3;
using surfaces::EdgeRef;
using surfaces::PatchSide;

namespace {

void InsertSorted(std::vector<double>& lines, const std::vector<double>& add) {
  for (double x : add) {
    auto it = std::lower_bound(lines.begin(), lines.end(), x);
    const bool nearPrev = it != lines.begin() && x - *(it - 1) < 1e-12;
    const bool nearNext = it != lines.end() && *it - x < 1e-12;
    if (!nearPrev && !nearNext && lines.size() < kMaxLines) lines.insert(it, x);
  }
}

// The midpoint of the interval of `lines` containing x (x strictly inside [0, 1]).
double IntervalMid(const std::vector<double>& lines, double x) {
  auto it = std::upper_bound(lines.begin(), lines.end(), x);
  if (it == lines.begin()) it = lines.begin() + 1;
  if (it == lines.end()) it = lines.end() - 1;
  return 0.5 * (*(it - 1) + *it);
}

}  // namespace

bool Requests::Empty() const {
  auto none = [](const std::vector<std::vector<double>>& v) {
    return std::all_of(v.begin(), v.end(), [](const auto& x) { return x.empty(); });
  };
  return none(u) && none(v) && none(edge);
}

std::vector<RingPoint> NetworkTessellator::SidePoints(int p, PatchSide side) const {
  const SideRef ref = sides_[p * 4 + static_cast<int>(side)];
  const NetEdge& e = edges_[ref.edge];
  std::vector<RingPoint> pts(e.t.size());
  const std::size_t k = e.t.size();
  for (std::size_t i = 0; i < k; ++i) {
    const std::size_t src = ref.mirrored ? k - 1 - i : i;
    const double tau = ref.mirrored ? 1.0 - e.t[src] : e.t[src];
    pts[i] = {e.vertex[src], SideST(side, tau)};
  }
  pts.front().st = SideST(side, 0.0);
  pts.back().st = SideST(side, 1.0);
  return pts;
}

Vec3 NetworkTessellator::Position(const Piece& piece, std::uint32_t v) const {
  return (v & kLocalVertex) ? piece.inner[v & ~kLocalVertex] : positions_[v];
}

void NetworkTessellator::AddTriangle(int p, const std::array<RingPoint, 3>& c, Piece& piece,
                                     Requests& req, int ringSide) {
  piece.triangles.push_back({c[0].vertex, c[1].vertex, c[2].vertex});
  piece.st.push_back({c[0].st, c[1].st, c[2].st});
  const PatchEvaluator& ev = evals_[p];
  const Vec3 a = Position(piece, c[0].vertex), b = Position(piece, c[1].vertex),
             d = Position(piece, c[2].vertex);
  // Probes: the three edge midpoints and the centroid.
  double worst = kCheck * eps_;
  int failed = -1;
  Vec2 failedST{0.0};
  const Vec3 normal = glm::cross(b - a, d - a);
  const double area2 = glm::length(normal);
  for (int k = 0; k < 4; ++k) {
    const Vec2 st =
        k < 3 ? 0.5 * (c[k].st + c[(k + 1) % 3].st) : (c[0].st + c[1].st + c[2].st) / 3.0;
    const Vec3 sp = ev.Point(ev.U(st.x), ev.V(st.y));
    // A probe on an edge inside the patch may drift sideways across it, onto the neighbouring
    // triangle; only its distance off the plane counts there. Probes on the patch boundary
    // and the centroid count in full.
    const bool inside = k < 3 && st.x > 0.0 && st.x < 1.0 && st.y > 0.0 && st.y < 1.0;
    const double dist = inside && area2 > 0.0
                            ? std::abs(glm::dot(sp - a, normal)) / area2
                            : glm::length(sp - kernel::ClosestPointOnTriangle(sp, a, b, d));
    if (dist > worst) {
      worst = dist;
      failed = k;
      failedST = st;
    }
  }
  if (failed < 0) return;
  const auto& lu = lu_[p];
  const auto& lv = lv_[p];
  const double tiny = 1e-14;
  if (failed < 3) {
    const Vec2 e0 = c[failed].st, e1 = c[(failed + 1) % 3].st;
    const bool uDir = std::abs(e0.y - e1.y) < tiny, vDir = std::abs(e0.x - e1.x) < tiny;
    if (ringSide >= 0) {
      const PatchSide side = kSides[ringSide];
      const bool onSide = AlongU(side) ? (uDir && (e0.y == 0.0 || e0.y == 1.0))
                                       : (vDir && (e0.x == 0.0 || e0.x == 1.0));
      if (onSide) {
        const SideRef ref = sides_[p * 4 + ringSide];
        const double tau = AlongU(side) ? failedST.x : failedST.y;
        req.edge[ref.edge].push_back(ref.mirrored ? 1.0 - tau : tau);
        return;
      }
    }
    if (uDir) {
      req.u[p].push_back(IntervalMid(lu, failedST.x));
      return;
    }
    if (vDir) {
      req.v[p].push_back(IntervalMid(lv, failedST.y));
      return;
    }
  }
  // A diagonal or the centroid: split both directions around the probe.
  req.u[p].push_back(IntervalMid(lu, failedST.x));
  req.v[p].push_back(IntervalMid(lv, failedST.y));
  // A strip triangle standing on one long edge segment (a fan towards the grid) also splits
  // that segment: grid lines alone would only thin the strip.
  if (ringSide >= 0) {
    const PatchSide side = kSides[ringSide];
    auto onSide = [&](const Vec2& q) {
      return AlongU(side) ? (q.y == 0.0 || q.y == 1.0) : (q.x == 0.0 || q.x == 1.0);
    };
    if (onSide(c[0].st) && onSide(c[1].st) && c[0].vertex != c[1].vertex) {
      const SideRef ref = sides_[p * 4 + ringSide];
      const Vec2 mid = 0.5 * (c[0].st + c[1].st);
      const double tau = AlongU(side) ? mid.x : mid.y;
      req.edge[ref.edge].push_back(ref.mirrored ? 1.0 - tau : tau);
    }
  }
}

void NetworkTessellator::Zip(int p, PatchSide side, const std::vector<RingPoint>& outer,
                             const std::vector<RingPoint>& inner, bool collapsed, Piece& piece,
                             Requests& req) {
  const int ringSide = static_cast<int>(side);
  if (collapsed) {
    // A fan from the pole; its parameters sit below each inner segment's middle.
    for (std::size_t a = 0; a + 1 < inner.size(); ++a) {
      const Vec2 mid = 0.5 * (inner[a].st + inner[a + 1].st);
      const Vec2 st = AlongU(side) ? Vec2(mid.x, outer[0].st.y) : Vec2(outer[0].st.x, mid.y);
      AddTriangle(p, {RingPoint{outer[0].vertex, st}, inner[a + 1], inner[a]}, piece, req,
                  ringSide);
    }
    return;
  }
  // Position along the side in its traversal direction.
  const double sign = (side == PatchSide::kV1 || side == PatchSide::kU0) ? -1.0 : 1.0;
  auto along = [&](const RingPoint& q) { return sign * (AlongU(side) ? q.st.x : q.st.y); };
  std::size_t k = 0, a = 0;
  const std::size_t kn = outer.size() - 1, an = inner.size() - 1;
  while (k < kn || a < an) {
    bool advanceOuter;
    if (k == kn) {
      advanceOuter = false;
    } else if (a == an) {
      advanceOuter = true;
    } else {
      // Merge by the parameter along the side: edge samples and grid lines follow the same
      // density, so this pairs them nearly one to one. (The shorter 3D diagonal fails where an
      // edge is almost a point.)
      const double po = along(outer[k + 1]), pi = along(inner[a + 1]);
      advanceOuter = po <= pi;
    }
    if (advanceOuter) {
      AddTriangle(p, {outer[k], outer[k + 1], inner[a]}, piece, req, ringSide);
      ++k;
    } else {
      AddTriangle(p, {outer[k], inner[a + 1], inner[a]}, piece, req, ringSide);
      ++a;
    }
  }
}

void NetworkTessellator::BuildPatch(int p, Requests& req) {
  const PatchEvaluator& ev = evals_[p];
  const std::vector<double>& lu = lu_[p];
  const std::vector<double>& lv = lv_[p];
  const std::vector<double> iu(lu.begin() + 1, lu.end() - 1), iv(lv.begin() + 1, lv.end() - 1);
  const std::size_t nu = iu.size(), nv = iv.size();
  Piece piece;
  piece.inner.resize(nu * nv);
  for (std::size_t a = 0; a < nu; ++a)
    for (std::size_t b = 0; b < nv; ++b)
      piece.inner[a * nv + b] = ev.Point(ev.U(iu[a]), ev.V(iv[b]));
  auto grid = [&](std::size_t a, std::size_t b) {
    return RingPoint{static_cast<std::uint32_t>(a * nv + b) | kLocalVertex, Vec2(iu[a], iv[b])};
  };
  for (std::size_t a = 0; a + 1 < nu; ++a)
    for (std::size_t b = 0; b + 1 < nv; ++b) {
      const RingPoint g00 = grid(a, b), g10 = grid(a + 1, b), g01 = grid(a, b + 1),
                      g11 = grid(a + 1, b + 1);
      // The diagonal whose midpoint lies closer to the surface at the cell's centre.
      const Vec3 c = ev.Point(ev.U(0.5 * (iu[a] + iu[a + 1])), ev.V(0.5 * (iv[b] + iv[b + 1])));
      const Vec3 p00 = piece.inner[a * nv + b], p11 = piece.inner[(a + 1) * nv + b + 1];
      const Vec3 p10 = piece.inner[(a + 1) * nv + b], p01 = piece.inner[a * nv + b + 1];
      if (glm::length(c - 0.5 * (p00 + p11)) <= glm::length(c - 0.5 * (p10 + p01))) {
        AddTriangle(p, {g00, g10, g11}, piece, req, -1);
        AddTriangle(p, {g00, g11, g01}, piece, req, -1);
      } else {
        AddTriangle(p, {g00, g10, g01}, piece, req, -1);
        AddTriangle(p, {g10, g11, g01}, piece, req, -1);
      }
    }
  // The ring between the edge samples and the grid, one strip per side, counter-clockwise in
  // (s, t): v0 left to right, u1 upwards, v1 right to left, u0 downwards.
  for (PatchSide side : kSides) {
    std::vector<RingPoint> outer = SidePoints(p, side);
    std::vector<RingPoint> inner;
    switch (side) {
      case PatchSide::kV0:
        for (std::size_t a = 0; a < nu; ++a) inner.push_back(grid(a, 0));
        break;
      case PatchSide::kU1:
        for (std::size_t b = 0; b < nv; ++b) inner.push_back(grid(nu - 1, b));
        break;
      case PatchSide::kV1:
        for (std::size_t a = 0; a < nu; ++a) inner.push_back(grid(a, nv - 1));
        break;
      case PatchSide::kU0:
        for (std::size_t b = 0; b < nv; ++b) inner.push_back(grid(0, b));
        break;
    }
    if (side == PatchSide::kV1 || side == PatchSide::kU0) {
      std::reverse(outer.begin(), outer.end());
      std::reverse(inner.begin(), inner.end());
    }
    const NetEdge& e = edges_[sides_[p * 4 + static_cast<int>(side)].edge];
    Zip(p, side, outer, inner, e.collapsed, piece, req);
  }
  pieces_[p] = std::move(piece);
}

void NetworkTessellator::Apply(Requests& req, std::vector<char>& dirty) {
  std::fill(dirty.begin(), dirty.end(), 0);
  for (std::size_t p = 0; p < lu_.size(); ++p) {
    if (!req.u[p].empty() || !req.v[p].empty()) dirty[p] = 1;
    InsertSorted(lu_[p], req.u[p]);
    InsertSorted(lv_[p], req.v[p]);
    req.u[p].clear();
    req.v[p].clear();
  }
  for (std::size_t id = 0; id < edges_.size(); ++id) {
    std::vector<double>& add = req.edge[id];
    if (add.empty()) continue;
    NetEdge& e = edges_[id];
    const PatchEvaluator& ev = evals_[e.owner.patch];
    std::sort(add.begin(), add.end());
    for (double t : add) {
      auto it = std::lower_bound(e.t.begin(), e.t.end(), t);
      if (it == e.t.begin() || it == e.t.end()) continue;
      if (t - *(it - 1) < 1e-12 || *it - t < 1e-12 || e.t.size() >= kMaxLines) continue;
      const std::size_t at = static_cast<std::size_t>(it - e.t.begin());
      const Vec2 st = SideST(e.owner.side, t);
      e.t.insert(it, t);
      e.vertex.insert(e.vertex.begin() + at, NewVertex(ev.Point(ev.U(st.x), ev.V(st.y))));
    }
    add.clear();
    for (int p : e.patches) dirty[p] = 1;
  }
}

Status NetworkTessellator::Refine() {
  const std::size_t n = net_.Patches().size();
  pieces_.assign(n, {});
  Requests req;
  req.u.assign(n, {});
  req.v.assign(n, {});
  req.edge.assign(edges_.size(), {});
  std::vector<char> dirty(n, 1);
  for (rounds_ = 0;; ++rounds_) {
    for (std::size_t p = 0; p < n; ++p)
      if (dirty[p]) BuildPatch(static_cast<int>(p), req);
    if (req.Empty()) break;
    if (rounds_ == kMaxRounds) {
      converged_ = false;
      break;
    }
    Apply(req, dirty);
    // Refinement adds lines and edge samples; stop before the grids outgrow the limit.
    double estimate = 0.0;
    for (std::size_t p = 0; p < n; ++p)
      estimate += 2.0 * double(lu_[p].size()) * double(lv_[p].size());
    if (estimate > maxTriangles_) return TooMany("while refining");
  }
  return {};
}

}  // namespace coons::tessellate::detail
