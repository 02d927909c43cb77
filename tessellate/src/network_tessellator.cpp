#include "network_tessellator.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "coons/curves/knots.h"
#include "coons/kernel/disjoint_sets.h"
#include "coons/kernel/format.h"
#include "coons/kernel/octree.h"
#include "sample_density.h"

namespace coons::tessellate::detail {

using kernel::Vec2;
using kernel::Vec3;
using surfaces::EdgeRef;
using surfaces::PatchSide;

namespace {

// Grids and edges aim at this fraction of the tolerance; a triangle passes its check (edge
// midpoints and centroid) within kCheck of it, leaving room for the denser measure.
constexpr double kAim = 0.85;
constexpr double kCheck = 0.97;
constexpr int kProbesPerSpan = 8;
constexpr int kMaxProbes = 1024;
constexpr int kMaxRounds = 24;
constexpr std::size_t kMaxLines = 1u << 16;

constexpr PatchSide kSides[4] = {PatchSide::kU0, PatchSide::kU1, PatchSide::kV0, PatchSide::kV1};

int SideIndex(const EdgeRef& e) { return e.patch * 4 + static_cast<int>(e.side); }

// Normalized (s, t) of side parameter tau.
Vec2 SideST(PatchSide side, double tau) {
  switch (side) {
    case PatchSide::kU0:
      return {0.0, tau};
    case PatchSide::kU1:
      return {1.0, tau};
    case PatchSide::kV0:
      return {tau, 0.0};
    case PatchSide::kV1:
      return {tau, 1.0};
  }
  return {0.0, 0.0};
}

// Corner numbering: 0 (0,0), 1 (1,0), 2 (0,1), 3 (1,1) in (s, t).
int CornerOf(PatchSide side, bool end) {
  switch (side) {
    case PatchSide::kU0:
      return end ? 2 : 0;
    case PatchSide::kU1:
      return end ? 3 : 1;
    case PatchSide::kV0:
      return end ? 1 : 0;
    case PatchSide::kV1:
      return end ? 3 : 2;
  }
  return 0;
}

bool AlongU(PatchSide side) { return side == PatchSide::kV0 || side == PatchSide::kV1; }

// Probe positions on [0, 1] with kProbesPerSpan per knot span of the direction.
std::vector<double> Probes(int degree, const std::vector<double>& knots, int num) {
  const std::vector<double> breaks = curves::InteriorBreakpoints(degree, knots, num);
  const double a = knots[degree], b = knots[num];
  std::vector<double> ends{0.0};
  for (double k : breaks) ends.push_back((k - a) / (b - a));
  ends.push_back(1.0);
  const int per = std::max(2, std::min(kProbesPerSpan, kMaxProbes / int(ends.size())));
  std::vector<double> x{0.0};
  for (std::size_t i = 0; i + 1 < ends.size(); ++i)
    for (int k = 1; k <= per; ++k) x.push_back(ends[i] + (ends[i + 1] - ends[i]) * k / per);
  x.back() = 1.0;
  return x;
}

// |a| with the component along unit-less direction d removed (the part that moves a point off
// the chord rather than along it).
double Perp(const Vec3& a, const Vec3& d) {
  const double dd = glm::dot(d, d);
  if (!(dd > 1e-300)) return glm::length(a);
  return glm::length(a - (glm::dot(a, d) / dd) * d);
}

// The angle between two directions (0 when either vanishes).
double Angle(const Vec3& a, const Vec3& b) {
  const double la = glm::length(a), lb = glm::length(b);
  if (!(la > 1e-300) || !(lb > 1e-300)) return 0.0;
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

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

// The interval density at x.
static double DensityAt(const std::vector<double>& xs, const std::vector<double>& rho, double x) {
  auto it = std::upper_bound(xs.begin(), xs.end(), x);
  std::size_t i = it == xs.begin() ? 0 : static_cast<std::size_t>(it - xs.begin()) - 1;
  return rho[std::min(i, rho.size() - 1)];
}

bool Requests::Empty() const {
  auto none = [](const std::vector<std::vector<double>>& v) {
    return std::all_of(v.begin(), v.end(), [](const auto& x) { return x.empty(); });
  };
  return none(u) && none(v) && none(edge);
}

NetworkTessellator::NetworkTessellator(const surfaces::PatchNetwork& network, double eps,
                                       double angular)
    : net_(network), eps_(eps), angular_(angular) {
  evals_.reserve(network.Patches().size());
  for (const auto& p : network.Patches()) evals_.emplace_back(p);
}

std::uint32_t NetworkTessellator::NewVertex(const Vec3& p) {
  positions_.push_back(p);
  return static_cast<std::uint32_t>(positions_.size() - 1);
}

Status NetworkTessellator::SetUpEdges() {
  const int n = static_cast<int>(net_.Patches().size());
  // Corners that are one point: ends of shared edges, both ends of a collapsed edge.
  kernel::DisjointSets corners(static_cast<std::size_t>(n) * 4);
  for (const auto& s : net_.SharedEdges()) {
    const int a0 = s.a.patch * 4 + CornerOf(s.a.side, false);
    const int a1 = s.a.patch * 4 + CornerOf(s.a.side, true);
    const int b0 = s.b.patch * 4 + CornerOf(s.b.side, s.reversed);
    const int b1 = s.b.patch * 4 + CornerOf(s.b.side, !s.reversed);
    corners.Join(a0, b0);
    corners.Join(a1, b1);
  }
  for (const auto& c : net_.CollapsedEdges())
    corners.Join(c.patch * 4 + CornerOf(c.side, false), c.patch * 4 + CornerOf(c.side, true));
  cornerVertex_.assign(static_cast<std::size_t>(n) * 4, UINT32_MAX);
  std::vector<std::uint32_t> rootVertex(static_cast<std::size_t>(n) * 4, UINT32_MAX);
  for (int k = 0; k < n * 4; ++k) {
    const std::size_t r = corners.Find(k);
    if (rootVertex[r] == UINT32_MAX) {
      const PatchEvaluator& e = evals_[k / 4];
      const int c = k % 4;
      rootVertex[r] = NewVertex(e.Point(e.U(c & 1 ? 1.0 : 0.0), e.V(c & 2 ? 1.0 : 0.0)));
    }
    cornerVertex_[k] = rootVertex[r];
  }
  sides_.assign(static_cast<std::size_t>(n) * 4, SideRef{});
  std::vector<char> assigned(static_cast<std::size_t>(n) * 4, 0);
  auto addEdge = [&](const EdgeRef& owner, bool collapsed) {
    NetEdge e;
    e.owner = owner;
    e.collapsed = collapsed;
    edges_.push_back(std::move(e));
    return static_cast<int>(edges_.size() - 1);
  };
  for (const auto& s : net_.SharedEdges()) {
    const int id = addEdge(s.a, false);
    sides_[SideIndex(s.a)] = {id, false};
    sides_[SideIndex(s.b)] = {id, s.reversed};
    assigned[SideIndex(s.a)] = assigned[SideIndex(s.b)] = 1;
    edges_[id].patches = {s.a.patch, s.b.patch};
  }
  for (const auto& c : net_.CollapsedEdges()) {
    const int id = addEdge(c, true);
    sides_[SideIndex(c)] = {id, false};
    assigned[SideIndex(c)] = 1;
    edges_[id].patches = {c.patch};
  }
  for (int k = 0; k < n * 4; ++k)
    if (!assigned[k]) {
      const EdgeRef ref{k / 4, kSides[k % 4]};
      const int id = addEdge(ref, false);
      sides_[k] = {id, false};
      edges_[id].patches = {ref.patch};
    }
  for (NetEdge& e : edges_)
    if (!SampleEdge(e)) return TooMany(e.owner.ToString());
  return {};
}

bool NetworkTessellator::SampleEdge(NetEdge& e) {
  const int p = e.owner.patch;
  const PatchSide side = e.owner.side;
  const std::uint32_t v0 = cornerVertex_[p * 4 + CornerOf(side, false)];
  const std::uint32_t v1 = cornerVertex_[p * 4 + CornerOf(side, true)];
  if (e.collapsed) {
    e.t = {0.0, 1.0};
    e.vertex = {v0, v0};
    return true;
  }
  const PatchEvaluator& ev = evals_[p];
  const auto& s = ev.Surface();
  const bool alongU = AlongU(side);
  const std::vector<double> x = alongU ? Probes(s.DegreeU(), s.KnotsU(), s.NumU())
                                       : Probes(s.DegreeV(), s.KnotsV(), s.NumV());
  const double len = alongU ? ev.LengthU() : ev.LengthV();
  std::vector<double> chord(x.size());
  std::vector<Vec3> tangent(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const Vec2 st = SideST(side, x[i]);
    const SurfaceD2 d = ev.D2(ev.U(st.x), ev.V(st.y));
    const Vec3 d1 = (alongU ? d.du : d.dv) * len;
    const Vec3 d2 = (alongU ? d.duu : d.dvv) * (len * len);
    chord[i] = std::sqrt(Perp(d2, d1) / (8.0 * kAim * eps_));
    tangent[i] = d1;
  }
  std::vector<double> rho = IntervalMax(chord);
  for (std::size_t i = 0; i < rho.size(); ++i) {
    const double dx = x[i + 1] - x[i];
    // The turn measured between the probes, not the peak rate: a near-cusp (a tiny, almost
    // collapsed edge) turns fast over a short stretch only.
    if (angular_ > 0.0)
      rho[i] = std::max(rho[i], Angle(tangent[i], tangent[i + 1]) / angular_ / dx);
    // The patches beside the edge need its samples as dense as their grid lines along it, so
    // that the strips joining the edge to the grids stay as fine as the grids.
    const double mid = 0.5 * (x[i] + x[i + 1]);
    for (int q : e.patches)
      for (int k = 0; k < 4; ++k) {
        const SideRef ref = sides_[q * 4 + k];
        if (&edges_[ref.edge] != &e) continue;
        const PatchDensity& pd = density_[q];
        const double tau = ref.mirrored ? 1.0 - mid : mid;
        rho[i] = std::max(rho[i], AlongU(kSides[k]) ? DensityAt(pd.xu, pd.ru, tau)
                                                    : DensityAt(pd.xv, pd.rv, tau));
      }
  }
  const int count = IntervalCount(x, rho, 1);
  if (double(count) > maxTriangles_) return false;
  e.t = Equidistribute(x, rho, count);
  e.vertex.assign(e.t.size(), 0);
  e.vertex.front() = v0;
  e.vertex.back() = v1;
  for (std::size_t k = 1; k + 1 < e.t.size(); ++k) {
    const Vec2 st = SideST(side, e.t[k]);
    e.vertex[k] = NewVertex(ev.Point(ev.U(st.x), ev.V(st.y)));
  }
  return true;
}

double NetworkTessellator::PlanPatch(int p, double budget) {
  const PatchEvaluator& ev = evals_[p];
  const auto& s = ev.Surface();
  const std::vector<double> xu = Probes(s.DegreeU(), s.KnotsU(), s.NumU());
  const std::vector<double> xv = Probes(s.DegreeV(), s.KnotsV(), s.NumV());
  const double lu = ev.LengthU(), lv = ev.LengthV();
  // Per probe line, the largest second-order term across the other direction; per interval,
  // the largest turn of the normal between neighbouring probes.
  const std::size_t nu = xu.size(), nv = xv.size();
  std::vector<double> ku(nu, 0.0), kv(nv, 0.0);
  std::vector<Vec3> normal(nu * nv);
  for (std::size_t i = 0; i < nu; ++i)
    for (std::size_t j = 0; j < nv; ++j) {
      const SurfaceD2 d = ev.D2(ev.U(xu[i]), ev.V(xv[j]));
      const Vec3 su = d.du * lu, sv = d.dv * lv;
      const Vec3 suu = d.duu * (lu * lu), svv = d.dvv * (lv * lv);
      // Inside a patch only the normal part of the second partials moves the surface off its
      // triangles; the tangential part slides along them. Where the normal is undefined (a
      // pole) the whole off-chord part counts.
      const Vec3 nn = glm::cross(su, sv);
      const double nl = glm::length(nn);
      normal[i * nv + j] = nn;
      if (nl > 1e-12 * glm::length(su) * glm::length(sv) && nl > 1e-300) {
        ku[i] = std::max(ku[i], std::abs(glm::dot(suu, nn)) / nl);
        kv[j] = std::max(kv[j], std::abs(glm::dot(svv, nn)) / nl);
      } else {
        ku[i] = std::max(ku[i], Perp(suu, su));
        kv[j] = std::max(kv[j], Perp(svv, sv));
      }
    }
  std::vector<double> wu(nu - 1, 0.0), wv(nv - 1, 0.0);
  if (angular_ > 0.0) {
    for (std::size_t i = 0; i + 1 < nu; ++i)
      for (std::size_t j = 0; j < nv; ++j)
        wu[i] = std::max(wu[i], Angle(normal[i * nv + j], normal[(i + 1) * nv + j]) / angular_ /
                                    (xu[i + 1] - xu[i]));
    for (std::size_t j = 0; j + 1 < nv; ++j)
      for (std::size_t i = 0; i < nu; ++i)
        wv[j] = std::max(wv[j], Angle(normal[i * nv + j], normal[i * nv + j + 1]) / angular_ /
                                    (xv[j + 1] - xv[j]));
  }
  const std::vector<double> kui = IntervalMax(ku), kvi = IntervalMax(kv);
  // Split the tolerance between the two directions where it gives the fewest cells.
  auto density = [&](const std::vector<double>& k, const std::vector<double>& w, double share) {
    std::vector<double> rho(k.size());
    for (std::size_t i = 0; i < k.size(); ++i)
      rho[i] = std::max(std::sqrt(k[i] / (8.0 * kAim * eps_ * share)), w[i]);
    return rho;
  };
  double best = -1.0, bestAlpha = 0.5;
  for (int a = 1; a <= 9; ++a) {
    const double alpha = a / 10.0;
    const double cells = double(IntervalCount(xu, density(kui, wu, alpha), 2)) *
                         IntervalCount(xv, density(kvi, wv, 1.0 - alpha), 2);
    if (best < 0.0 || cells < best) {
      best = cells;
      bestAlpha = alpha;
    }
  }
  const std::vector<double> ru = density(kui, wu, bestAlpha),
                            rv = density(kvi, wv, 1.0 - bestAlpha);
  const int cu = IntervalCount(xu, ru, 2), cv = IntervalCount(xv, rv, 2);
  const double triangles = 2.0 * (double(cu) + 1.0) * (double(cv) + 1.0);
  if (triangles > budget) return triangles;
  lu_[p] = Equidistribute(xu, ru, cu);
  lv_[p] = Equidistribute(xv, rv, cv);
  density_[p] = {xu, ru, xv, rv};
  return triangles;
}

Status NetworkTessellator::Plan(std::uint64_t maxTriangles) {
  const std::size_t n = net_.Patches().size();
  lu_.assign(n, {});
  lv_.assign(n, {});
  density_.assign(n, {});
  // Estimate first from the densities alone, so that a tiny tolerance is refused before the
  // edges allocate their samples.
  maxTriangles_ = double(maxTriangles);
  double estimate = 0.0;
  for (std::size_t p = 0; p < n; ++p) {
    estimate += PlanPatch(static_cast<int>(p), maxTriangles_ - estimate);
    if (estimate > maxTriangles_) return TooMany("patch " + std::to_string(p));
  }
  return SetUpEdges();
}

double NetworkTessellator::Estimate() {
  const std::size_t n = net_.Patches().size();
  lu_.assign(n, {});
  lv_.assign(n, {});
  density_.assign(n, {});
  double estimate = 0.0;
  for (std::size_t p = 0; p < n; ++p) estimate += PlanPatch(static_cast<int>(p), 0.0);
  return estimate;
}

Error NetworkTessellator::TooMany(const std::string& where) const {
  return MakeError(ErrorCode::kLimitExceeded,
                   "tessellating to the chordal tolerance " + kernel::FormatNumber(eps_) +
                       " would make more than " + std::to_string(std::uint64_t(maxTriangles_)) +
                       " triangles (" + where + ")");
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

SurfaceMesh NetworkTessellator::Assemble(MeshOrientation orientation) const {
  const std::size_t n = pieces_.size();
  // Patch orientation: flipped relative to the first patch of its part where a shared edge
  // says the two normals disagree.
  std::vector<char> flip(n, 0), seen(n, 0);
  std::vector<int> part(n, -1);
  std::vector<std::vector<std::pair<int, bool>>> adj(n);
  for (const auto& s : net_.SharedEdges()) {
    adj[s.a.patch].push_back({s.b.patch, !s.consistentOrientation});
    adj[s.b.patch].push_back({s.a.patch, !s.consistentOrientation});
  }
  int parts = 0;
  for (std::size_t root = 0; root < n; ++root) {
    if (seen[root]) continue;
    std::vector<int> stack{static_cast<int>(root)};
    seen[root] = 1;
    while (!stack.empty()) {
      const int p = stack.back();
      stack.pop_back();
      part[p] = parts;
      for (auto [q, differ] : adj[p])
        if (!seen[q]) {
          seen[q] = 1;
          flip[q] = static_cast<char>(flip[p] ^ (differ ? 1 : 0));
          stack.push_back(q);
        }
    }
    ++parts;
  }
  if (orientation == MeshOrientation::kParametric) std::fill(flip.begin(), flip.end(), 0);

  SurfaceMesh out;
  kernel::Mesh& mesh = out.mesh;
  mesh.positions = positions_;
  std::vector<std::uint32_t> offset(n);
  for (std::size_t p = 0; p < n; ++p) {
    offset[p] = static_cast<std::uint32_t>(mesh.positions.size());
    mesh.positions.insert(mesh.positions.end(), pieces_[p].inner.begin(), pieces_[p].inner.end());
  }
  std::vector<int> triPart;
  for (std::size_t p = 0; p < n; ++p) {
    const PatchEvaluator& ev = evals_[p];
    for (std::size_t t = 0; t < pieces_[p].triangles.size(); ++t) {
      kernel::Triangle tri = pieces_[p].triangles[t];
      for (auto& v : tri) v = (v & kLocalVertex) ? offset[p] + (v & ~kLocalVertex) : v;
      std::array<Vec2, 3> uv;
      for (int k = 0; k < 3; ++k) {
        const Vec2 st = pieces_[p].st[t][k];
        uv[k] = Vec2(ev.U(st.x), ev.V(st.y));
      }
      if (flip[p]) {
        std::swap(tri[1], tri[2]);
        std::swap(uv[1], uv[2]);
      }
      mesh.triangles.push_back(tri);
      out.patchIds.push_back(static_cast<std::uint32_t>(p));
      out.cornerUV.push_back(uv);
      triPart.push_back(part[p]);
    }
  }
  if (orientation == MeshOrientation::kOutward) {
    // Each part's signed volume about its own centre decides its side.
    std::vector<Vec3> centre(parts, Vec3(0.0));
    std::vector<double> count(parts, 0.0), volume(parts, 0.0);
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
      for (std::uint32_t v : mesh.triangles[t]) {
        centre[triPart[t]] += mesh.positions[v];
        count[triPart[t]] += 1.0;
      }
    for (int k = 0; k < parts; ++k)
      if (count[k] > 0) centre[k] /= count[k];
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
      const Vec3 c = centre[triPart[t]];
      const auto& tri = mesh.triangles[t];
      volume[triPart[t]] +=
          glm::dot(mesh.positions[tri[0]] - c,
                   glm::cross(mesh.positions[tri[1]] - c, mesh.positions[tri[2]] - c));
    }
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
      if (volume[triPart[t]] < 0.0) {
        std::swap(mesh.triangles[t][1], mesh.triangles[t][2]);
        std::swap(out.cornerUV[t][1], out.cornerUV[t][2]);
      }
  }
  out.refinementRounds = rounds_;
  out.converged = converged_;
  return out;
}

}  // namespace coons::tessellate::detail
