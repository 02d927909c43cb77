#include "network_tessellator.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "coons/curves/knots.h"
#include "coons/kernel/disjoint_sets.h"
#include "coons/kernel/format.h"
#include "network_sides.h"
#include "sample_density.h"

// Set-up and planning: corners, edges and their samples, and each patch's grid lines from the
// densities.
namespace coons::tessellate::detail {

using kernel::Vec2;
using kernel::Vec3;
using surfaces::EdgeRef;
using surfaces::PatchSide;

namespace {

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

// The interval density at x.
double DensityAt(const std::vector<double>& xs, const std::vector<double>& rho, double x) {
  auto it = std::upper_bound(xs.begin(), xs.end(), x);
  std::size_t i = it == xs.begin() ? 0 : static_cast<std::size_t>(it - xs.begin()) - 1;
  return rho[std::min(i, rho.size() - 1)];
}

}  // namespace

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

}  // namespace coons::tessellate::detail
