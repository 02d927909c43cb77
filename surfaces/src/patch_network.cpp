#include "coons/surfaces/patch_network.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <optional>

#include "coons/kernel/format.h"

namespace coons::surfaces {

namespace {

using kernel::FormatNumber;
using kernel::Vec3;

Error Invalid(std::string m) { return Error(ErrorCode::kInvalidArgument, std::move(m)); }
Error GeometryError(std::string m) { return Error(ErrorCode::kGeometry, std::move(m)); }

constexpr PatchSide kSides[4] = {PatchSide::kU0, PatchSide::kU1, PatchSide::kV0, PatchSide::kV1};

// +1 where the side runs with its boundary loop P(0,0) -> P(0,m) -> P(n,m) -> P(n,0), -1 where
// against it.
int LoopDirection(PatchSide side) {
  return side == PatchSide::kU0 || side == PatchSide::kV1 ? 1 : -1;
}

// What matching compares of one edge, in the order of its edge parameter.
struct EdgeData {
  EdgeRef ref;
  std::vector<Vec3> points;
  std::vector<double> weights;  // empty for a polynomial patch
  std::vector<double> knots;    // the free direction's knots, normalized to [0, 1]
  Vec3 key{0.0};                // midpoint of the end points: the same in both orders
};

bool AlongU(PatchSide side) { return side == PatchSide::kV0 || side == PatchSide::kV1; }

EdgeData MakeEdgeData(const BSplineSurface& s, EdgeRef ref) {
  EdgeData e;
  e.ref = ref;
  const bool alongU = AlongU(ref.side);
  const int n = alongU ? s.NumU() : s.NumV();
  const int fixed = (ref.side == PatchSide::kU0 || ref.side == PatchSide::kV0)
                        ? 0
                        : (alongU ? s.NumV() - 1 : s.NumU() - 1);
  for (int k = 0; k < n; ++k) {
    const int idx = alongU ? k * s.NumV() + fixed : fixed * s.NumV() + k;
    e.points.push_back(s.ControlPoints()[idx]);
    if (s.IsRational()) e.weights.push_back(s.Weights()[idx]);
  }
  const std::vector<double>& kn = alongU ? s.KnotsU() : s.KnotsV();
  const double k0 = kn.front(), k1 = kn.back();
  for (double k : kn) e.knots.push_back(k1 > k0 ? (k - k0) / (k1 - k0) : 0.0);
  e.key = 0.5 * (e.points.front() + e.points.back());
  return e;
}

// |size| scaled by its largest component first, so boxes past 1e154 do not overflow.
double SafeDiagonal(const kernel::AABB& box) {
  const Vec3 size = box.Size();
  const double m = std::max({std::abs(size.x), std::abs(size.y), std::abs(size.z)});
  if (!(m > 0) || !std::isfinite(m)) return std::isfinite(m) ? 0.0 : m;
  return m * glm::length(size / m);
}

bool IsCollapsed(const EdgeData& e, double tol) {
  for (const Vec3& p : e.points)
    if (glm::distance(p, e.points.front()) > tol) return false;
  return true;
}

// The largest distance between corresponding control points of a and b (b reversed when
// asked), or nullopt when the rows cannot be the same edge: different counts, knots or weights.
std::optional<double> RowGap(const EdgeData& a, const EdgeData& b, bool reversed) {
  const size_t n = a.points.size();
  if (b.points.size() != n || a.weights.size() != b.weights.size() ||
      a.knots.size() != b.knots.size())
    return std::nullopt;
  for (size_t k = 0; k < a.knots.size(); ++k) {
    const double kb = reversed ? 1.0 - b.knots[b.knots.size() - 1 - k] : b.knots[k];
    if (std::abs(a.knots[k] - kb) > 1e-12) return std::nullopt;
  }
  for (size_t k = 0; k < a.weights.size(); ++k) {
    const double wb = reversed ? b.weights[n - 1 - k] : b.weights[k];
    if (std::abs(a.weights[k] - wb) > 1e-12 * std::max(a.weights[k], wb)) return std::nullopt;
  }
  double gap = 0.0;
  for (size_t k = 0; k < n; ++k)
    gap = std::max(gap, glm::distance(a.points[k], b.points[reversed ? n - 1 - k : k]));
  return gap;
}

struct Candidate {
  int a = 0, b = 0;  // indices into the edge list
  bool reversed = false;
  double gap = 0.0;
};

// Pairs of edges whose rows lie within `tol` of each other. Two such rows have end-point
// midpoints within tol, so the midpoints are hashed into a grid of cells at least tol wide and
// only keys in neighbouring cells are compared: linear in the edges unless very many keys
// crowd into one cell (closer than 1e-9 of the network's size, or than tol).
std::vector<Candidate> NearPairs(const std::vector<EdgeData>& edges, double tol) {
  kernel::AABB box;
  for (const EdgeData& e : edges) box.Extend(e.key);
  const double cell = std::max({tol, 1e-9 * SafeDiagonal(box), 1e-300});
  using CellKey = std::array<std::int64_t, 3>;
  auto cellOf = [&](const Vec3& p) {
    CellKey c;
    for (int k = 0; k < 3; ++k)
      c[k] = static_cast<std::int64_t>(std::floor((p[k] - box.min[k]) / cell));
    return c;
  };
  std::map<CellKey, std::vector<int>> grid;
  for (int i = 0; i < static_cast<int>(edges.size()); ++i) grid[cellOf(edges[i].key)].push_back(i);
  std::vector<Candidate> out;
  for (int i = 0; i < static_cast<int>(edges.size()); ++i) {
    const EdgeData& a = edges[i];
    const CellKey c = cellOf(a.key);
    for (std::int64_t dx = -1; dx <= 1; ++dx)
      for (std::int64_t dy = -1; dy <= 1; ++dy)
        for (std::int64_t dz = -1; dz <= 1; ++dz) {
          auto it = grid.find({c[0] + dx, c[1] + dy, c[2] + dz});
          if (it == grid.end()) continue;
          for (int j : it->second) {
            if (j <= i) continue;
            const EdgeData& b = edges[j];
            if (glm::distance(a.key, b.key) > tol) continue;
            std::optional<double> best;
            bool reversed = false;
            for (bool rev : {false, true}) {
              std::optional<double> g = RowGap(a, b, rev);
              if (g && *g <= tol && (!best || *g < *best)) best = g, reversed = rev;
            }
            if (best) out.push_back({i, j, reversed, *best});
          }
        }
  }
  std::sort(out.begin(), out.end(), [](const Candidate& l, const Candidate& r) {
    return std::pair(l.a, l.b) < std::pair(r.a, r.b);
  });
  return out;
}

Status CheckPatches(const std::vector<BSplineSurface>& patches) {
  if (patches.empty()) return Invalid("a patch network needs at least one patch");
  return {};
}

SharedEdge MakeShared(EdgeRef a, EdgeRef b, bool reversed, double gap) {
  SharedEdge e{a, b, reversed, true, gap};
  e.consistentOrientation = LoopDirection(a.side) * LoopDirection(b.side) * (reversed ? -1 : 1) < 0;
  return e;
}

}  // namespace

const char* ToString(PatchSide side) {
  switch (side) {
    case PatchSide::kU0:
      return "u0";
    case PatchSide::kU1:
      return "u1";
    case PatchSide::kV0:
      return "v0";
    case PatchSide::kV1:
      return "v1";
  }
  return "?";
}

std::string EdgeRef::ToString() const {
  return "patch " + std::to_string(patch) + " edge " + surfaces::ToString(side);
}

std::vector<Vec3> EdgeControlPoints(const BSplineSurface& patch, PatchSide side) {
  return MakeEdgeData(patch, {0, side}).points;
}

kernel::Vec2 EdgeUV(const BSplineSurface& patch, PatchSide side, double t) {
  const Interval du = patch.DomainU(), dv = patch.DomainV();
  auto lerp = [t](const Interval& d) { return d.t0 + t * (d.t1 - d.t0); };
  switch (side) {
    case PatchSide::kU0:
      return {du.t0, lerp(dv)};
    case PatchSide::kU1:
      return {du.t1, lerp(dv)};
    case PatchSide::kV0:
      return {lerp(du), dv.t0};
    case PatchSide::kV1:
      return {lerp(du), dv.t1};
  }
  return {du.t0, dv.t0};
}

Result<PatchNetwork> PatchNetwork::Create(std::vector<BSplineSurface> patches,
                                          const NetworkOptions& options) {
  COONS_RETURN_IF_ERROR(CheckPatches(patches));
  if (!std::isfinite(options.matchTolerance) || options.matchTolerance < 0)
    return Invalid("match tolerance must be finite and >= 0 (got " +
                   FormatNumber(options.matchTolerance) + ")");
  if (!std::isfinite(options.nearMissRelative) || options.nearMissRelative < 0)
    return Invalid("near-miss tolerance must be finite and >= 0 (got " +
                   FormatNumber(options.nearMissRelative) + ")");
  PatchNetwork net;
  net.patches_ = std::move(patches);
  const double tol = options.matchTolerance;

  std::vector<EdgeData> edges;
  for (int p = 0; p < static_cast<int>(net.patches_.size()); ++p) {
    for (PatchSide side : kSides) {
      EdgeData e = MakeEdgeData(net.patches_[p], {p, side});
      if (IsCollapsed(e, tol))
        net.collapsed_.push_back(e.ref);
      else
        edges.push_back(std::move(e));
    }
  }

  std::vector<int> matchOf(edges.size(), -1);
  for (const Candidate& c : NearPairs(edges, tol)) {
    for (int self : {c.a, c.b}) {
      const int other = self == c.a ? c.b : c.a;
      if (matchOf[self] >= 0)
        return GeometryError(edges[self].ref.ToString() + " matches " +
                             edges[matchOf[self]].ref.ToString() + " and " +
                             edges[other].ref.ToString() + ": the network is not 2-manifold");
      matchOf[self] = other;
    }
    net.shared_.push_back(MakeShared(edges[c.a].ref, edges[c.b].ref, c.reversed, c.gap));
  }

  std::vector<EdgeData> freeEdges;
  for (size_t i = 0; i < edges.size(); ++i) {
    if (matchOf[i] >= 0) continue;
    net.free_.push_back(edges[i].ref);
    freeEdges.push_back(edges[i]);
  }
  const double nearTol = options.nearMissRelative * net.ControlDiagonal();
  if (nearTol > tol && freeEdges.size() > 1) {
    std::vector<Candidate> near = NearPairs(freeEdges, nearTol);
    if (!near.empty()) {
      const Candidate& c = near.front();
      return GeometryError(freeEdges[c.a].ref.ToString() + " and " + freeEdges[c.b].ref.ToString() +
                           " almost match: gap " + FormatNumber(c.gap) +
                           ", over the match tolerance " + FormatNumber(tol));
    }
  }
  return net;
}

Result<PatchNetwork> PatchNetwork::FromBezier(std::span<const BezierSurface> patches,
                                              const NetworkOptions& options) {
  std::vector<BSplineSurface> b;
  b.reserve(patches.size());
  for (const BezierSurface& p : patches) b.push_back(p.ToBSpline());
  return Create(std::move(b), options);
}

Result<PatchNetwork> PatchNetwork::CreateWithEdges(std::vector<BSplineSurface> patches,
                                                   std::vector<SharedEdge> shared) {
  COONS_RETURN_IF_ERROR(CheckPatches(patches));
  PatchNetwork net;
  net.patches_ = std::move(patches);
  const int n = static_cast<int>(net.patches_.size());
  std::vector<bool> used(4 * static_cast<size_t>(n), false);
  for (size_t k = 0; k < shared.size(); ++k) {
    SharedEdge& s = shared[k];
    for (const EdgeRef& r : {s.a, s.b}) {
      if (r.patch < 0 || r.patch >= n)
        return Invalid("shared edge " + std::to_string(k) + ": patch index " +
                       std::to_string(r.patch) + " outside [0, " + std::to_string(n - 1) + "]");
      const size_t slot = 4 * static_cast<size_t>(r.patch) + static_cast<size_t>(r.side);
      if (used[slot])
        return Invalid("shared edge " + std::to_string(k) + ": " + r.ToString() +
                       " is listed twice");
      used[slot] = true;
    }
    const EdgeData a = MakeEdgeData(net.patches_[s.a.patch], s.a);
    const EdgeData b = MakeEdgeData(net.patches_[s.b.patch], s.b);
    if (a.points.size() != b.points.size())
      return Invalid("shared edge " + std::to_string(k) + ": " + s.a.ToString() + " has " +
                     std::to_string(a.points.size()) + " control points, " + s.b.ToString() +
                     " has " + std::to_string(b.points.size()));
    double gap = 0.0;
    const size_t m = a.points.size();
    for (size_t i = 0; i < m; ++i)
      gap = std::max(gap, glm::distance(a.points[i], b.points[s.reversed ? m - 1 - i : i]));
    s = MakeShared(s.a, s.b, s.reversed, gap);
  }
  net.shared_ = std::move(shared);
  for (int p = 0; p < n; ++p) {
    for (PatchSide side : kSides) {
      if (used[4 * static_cast<size_t>(p) + static_cast<size_t>(side)]) continue;
      EdgeData e = MakeEdgeData(net.patches_[p], {p, side});
      (IsCollapsed(e, 0.0) ? net.collapsed_ : net.free_).push_back(e.ref);
    }
  }
  return net;
}

bool PatchNetwork::IsConsistentlyOriented() const {
  return std::all_of(shared_.begin(), shared_.end(),
                     [](const SharedEdge& e) { return e.consistentOrientation; });
}

double PatchNetwork::ControlDiagonal() const { return SafeDiagonal(ControlBox()); }

kernel::AABB PatchNetwork::ControlBox() const {
  kernel::AABB box;
  for (const BSplineSurface& p : patches_) box.Extend(p.ControlBox());
  return box;
}

}  // namespace coons::surfaces
