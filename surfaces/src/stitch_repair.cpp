#include "coons/surfaces/stitch_repair.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace coons::surfaces {

namespace {

// One linear condition sum w_i x[idx_i] = 0 on the network's stacked control points.
struct Row {
  std::array<int, 4> idx{};
  std::array<double, 4> w{};
  int n = 0;
};

Row MakeRow(std::initializer_list<std::pair<int, double>> terms) {
  Row r;
  double norm = 0.0;
  for (auto [i, w] : terms) r.idx[r.n] = i, r.w[r.n] = w, norm += w * w, ++r.n;
  norm = std::sqrt(norm);
  for (int k = 0; k < r.n; ++k) r.w[k] /= norm;  // unit rows: residuals read as distances
  return r;
}

// Local indices of the control row at `depth` from `side`'s boundary, in edge-parameter order.
std::vector<int> RowIndices(const BSplineSurface& s, PatchSide side, int depth) {
  std::vector<int> out;
  const int nu = s.NumU(), nv = s.NumV();
  switch (side) {
    case PatchSide::kU0:
    case PatchSide::kU1: {
      const int i = side == PatchSide::kU0 ? depth : nu - 1 - depth;
      for (int j = 0; j < nv; ++j) out.push_back(i * nv + j);
      break;
    }
    case PatchSide::kV0:
    case PatchSide::kV1: {
      const int j = side == PatchSide::kV0 ? depth : nv - 1 - depth;
      for (int i = 0; i < nu; ++i) out.push_back(i * nv + j);
      break;
    }
  }
  return out;
}

// The inward cross derivative at the boundary is c (row1 - row0) in normalized parameters.
double CrossFactor(const BSplineSurface& s, PatchSide side) {
  const bool u = side == PatchSide::kU0 || side == PatchSide::kU1;
  const std::vector<double>& k = u ? s.KnotsU() : s.KnotsV();
  const int p = u ? s.DegreeU() : s.DegreeV(), n = u ? s.NumU() : s.NumV();
  const Interval d = u ? s.DomainU() : s.DomainV();
  const double step =
      side == PatchSide::kU0 || side == PatchSide::kV0 ? k[p + 1] - k[1] : k[n + p - 1] - k[n - 1];
  return p * (d.t1 - d.t0) / step;
}

bool Clamped(const std::vector<double>& k, int p, int n) {
  for (int i = 1; i <= p; ++i)
    if (k[i] != k[0] || k[n + p - i] != k[n + p]) return false;
  return true;
}

Status CheckPatch(const BSplineSurface& s, const EdgeRef& r) {
  if (s.IsRational())
    return Error(ErrorCode::kUnsupported, r.ToString() + ": rational patches are not repaired");
  if (!Clamped(s.KnotsU(), s.DegreeU(), s.NumU()) || !Clamped(s.KnotsV(), s.DegreeV(), s.NumV()))
    return Error(ErrorCode::kUnsupported,
                 r.ToString() + ": only patches with clamped knots are repaired");
  return {};
}

// The edge-alone total-least-squares ratio: minimizes sum |a_j + k b_j|^2 / (1 + k^2) over
// k > 0, the root of B k^2 + (A - C) k - B = 0. When the rows do not face each other (B >= 0,
// a fold) there is no interior minimum; the lengths are equalized instead.
struct RatioSums {
  double A = 0, B = 0, C = 0;  // sum |a|^2, sum a.b, sum |b|^2
  void Add(const Vec3& a, const Vec3& b) {
    A += glm::dot(a, a), B += glm::dot(a, b), C += glm::dot(b, b);
  }
};
double EdgeRatio(const RatioSums& s) {
  const double A = s.A, B = s.B, C = s.C;
  if (!(C > 0) || !(A > 0)) return 1.0;
  if (B < 0) {
    const double k = (-(A - C) - std::sqrt((A - C) * (A - C) + 4 * B * B)) / (2 * B);
    if (k > 0 && std::isfinite(k)) return k;
  }
  return std::sqrt(A / C);
}

// Corners of a patch, named by which end of each direction they are at.
struct Corner {
  bool uEnd = false, vEnd = false;
};

// The corner where `side`'s edge parameter is t (0 or 1).
Corner CornerOf(PatchSide side, bool tEnd) {
  switch (side) {
    case PatchSide::kU0:
      return {false, tEnd};
    case PatchSide::kU1:
      return {true, tEnd};
    case PatchSide::kV0:
      return {tEnd, false};
    case PatchSide::kV1:
      return {tEnd, true};
  }
  return {};
}
// The other side through corner c (not `side`), and its edge parameter there.
std::pair<PatchSide, bool> OtherSide(PatchSide side, Corner c) {
  const bool alongV = side == PatchSide::kU0 || side == PatchSide::kU1;
  if (alongV) return {c.vEnd ? PatchSide::kV1 : PatchSide::kV0, c.uEnd};
  return {c.uEnd ? PatchSide::kU1 : PatchSide::kU0, c.vEnd};
}

// Ratios of G1 along seam lines. At a vertex where four patches meet, the constant-ratio
// conditions of two edges that continue each other through the vertex both tie the same two
// corner vectors (e4 + k1 e2 = 0 and e2 + k3 e4 = 0), so unless their ratios agree (k3 = 1/k1 in
// the edges' own orders) only e2 = e4 = 0, a collapsed corner, meets both. So the edges that
// continue each other through four-patch vertices form chains, and each chain gets one ratio,
// the total-least-squares ratio of all its rows together. Elsewhere (a vertex of three or five
// patches, or on a border) chains end; at an odd vertex the conditions still conflict, and the
// projection then collapses the corner vectors there (the moves show it).
class SeamChains {
 public:
  explicit SeamChains(const PatchNetwork& net) : net_(net) {
    const auto& shared = net.SharedEdges();
    slot_.assign(4 * net.Patches().size(), -1);
    for (size_t e = 0; e < shared.size(); ++e) {
      slot_[Slot(shared[e].a)] = static_cast<int>(e);
      slot_[Slot(shared[e].b)] = static_cast<int>(e);
    }
    parent_.resize(shared.size());
    parity_.assign(shared.size(), false);
    for (size_t e = 0; e < shared.size(); ++e) parent_[e] = static_cast<int>(e);
    for (size_t e = 0; e < shared.size(); ++e)
      for (bool tEnd : {false, true}) Link(static_cast<int>(e), tEnd);
  }
  // The chain of edge e and whether e runs against the chain's orientation (its ratio is the
  // inverse of the chain's).
  std::pair<int, bool> Find(int e) {
    bool flip = false;
    while (parent_[e] != e) flip ^= parity_[e], e = parent_[e];
    return {e, flip};
  }

 private:
  size_t Slot(const EdgeRef& r) const {
    return 4 * static_cast<size_t>(r.patch) + static_cast<size_t>(r.side);
  }

  // From `patch`'s corner at the end `tEnd` of `side`, across the neighbouring edge, to the
  // neighbour's far edge at that vertex: {edge, the patch it was reached in}, or {-1, -1}.
  std::pair<int, int> Step(int patch, PatchSide side, bool tEnd) const {
    const Corner c = CornerOf(side, tEnd);
    auto [side1, t1] = OtherSide(side, c);
    const int f = slot_[4 * static_cast<size_t>(patch) + static_cast<size_t>(side1)];
    if (f < 0) return {-1, -1};
    const SharedEdge& F = net_.SharedEdges()[f];
    const bool inA = F.a.patch == patch && F.a.side == side1;
    const EdgeRef q = inA ? F.b : F.a;
    const bool tq = F.reversed ? !t1 : t1;
    auto [side2, t2] = OtherSide(q.side, CornerOf(q.side, tq));
    (void)t2;
    return {slot_[4 * static_cast<size_t>(q.patch) + static_cast<size_t>(side2)], q.patch};
  }

  void Link(int e, bool tEnd) {
    const SharedEdge& E = net_.SharedEdges()[e];
    auto [ga, qa] = Step(E.a.patch, E.a.side, tEnd);
    auto [gb, qb] = Step(E.b.patch, E.b.side, E.reversed ? !tEnd : tEnd);
    if (ga < 0 || ga != gb || ga == e) return;  // not a four-patch vertex
    // The patch reached from E's a side lies on the same side of the seam as E.a: when it is
    // G's b patch, G runs the other way.
    const SharedEdge& G = net_.SharedEdges()[ga];
    const bool flip = G.a.patch != qa || G.b.patch != qb;
    auto [re, pe] = Find(e);
    auto [rg, pg] = Find(ga);
    if (re == rg) return;  // a ring closed (a conflict of orientation is left to the edge)
    parent_[rg] = re;
    parity_[rg] = pe ^ pg ^ flip;
  }

  const PatchNetwork& net_;
  std::vector<int> slot_, parent_;
  std::vector<bool> parity_;
};

struct System {
  std::vector<Row> rows;
  int size = 0;
  void Apply(const std::vector<double>& x, std::vector<double>& y) const {  // y = C x
    y.assign(rows.size(), 0.0);
    for (size_t r = 0; r < rows.size(); ++r)
      for (int k = 0; k < rows[r].n; ++k) y[r] += rows[r].w[k] * x[rows[r].idx[k]];
  }
  void ApplyT(const std::vector<double>& y, std::vector<double>& x) const {  // x = C^T y
    x.assign(size, 0.0);
    for (size_t r = 0; r < rows.size(); ++r)
      for (int k = 0; k < rows[r].n; ++k) x[rows[r].idx[k]] += rows[r].w[k] * y[r];
  }
};

// Projects x onto C x = 0: x -= C^T y with (C C^T) y = C x, by conjugate gradients (C C^T is
// positive semi-definite and the right side lies in its range, so CG converges there).
int Project(const System& sys, std::vector<double>& x, double tol, int maxIterations) {
  std::vector<double> b, y(sys.rows.size(), 0.0), r, p, ctp, q;
  sys.Apply(x, b);
  r = b, p = b;
  double rr = 0.0;
  for (double v : r) rr += v * v;
  // Relative to the right side too: a large gap cannot be met closer than its rounding.
  tol = std::max(tol, 1e-14 * std::sqrt(rr));
  int it = 0;
  for (; it < maxIterations && std::sqrt(rr) > tol; ++it) {
    sys.ApplyT(p, ctp);
    sys.Apply(ctp, q);
    double pq = 0.0;
    for (size_t i = 0; i < p.size(); ++i) pq += p[i] * q[i];
    if (!(pq > 0)) break;
    const double alpha = rr / pq;
    double rrNew = 0.0;
    for (size_t i = 0; i < p.size(); ++i) {
      y[i] += alpha * p[i];
      r[i] -= alpha * q[i];
      rrNew += r[i] * r[i];
    }
    for (size_t i = 0; i < p.size(); ++i) p[i] = r[i] + (rrNew / rr) * p[i];
    rr = rrNew;
  }
  std::vector<double> dx;
  sys.ApplyT(y, dx);
  for (size_t i = 0; i < x.size(); ++i) x[i] -= dx[i];
  return it;
}

// The edge's boundary and inner rows on both sides, in a's edge order (b's reversed if need be).
struct EdgeRows {
  std::vector<int> a0, a1, b0, b1;
};
EdgeRows RowsOf(const std::vector<BSplineSurface>& patches, const SharedEdge& e) {
  EdgeRows r{
      RowIndices(patches[e.a.patch], e.a.side, 0), RowIndices(patches[e.a.patch], e.a.side, 1),
      RowIndices(patches[e.b.patch], e.b.side, 0), RowIndices(patches[e.b.patch], e.b.side, 1)};
  if (e.reversed) std::reverse(r.b0.begin(), r.b0.end()), std::reverse(r.b1.begin(), r.b1.end());
  return r;
}

// The ratio k of each shared edge: 0 for C0 (unused), 1 for C1, the seam chain's for G1.
Result<std::vector<double>> Ratios(const PatchNetwork& network, Continuity target) {
  const auto& shared = network.SharedEdges();
  const auto& patches = network.Patches();
  std::vector<double> out(shared.size(), target == Continuity::kC0 ? 0.0 : 1.0);
  if (target != Continuity::kG1) return out;
  SeamChains chains(network);
  std::vector<RatioSums> sums(shared.size());
  for (size_t i = 0; i < shared.size(); ++i) {
    const SharedEdge& e = shared[i];
    const BSplineSurface& a = patches[e.a.patch];
    const BSplineSurface& b = patches[e.b.patch];
    COONS_RETURN_IF_ERROR(CheckPatch(a, e.a));
    COONS_RETURN_IF_ERROR(CheckPatch(b, e.b));
    const EdgeRows r = RowsOf(patches, e);
    const double ca = CrossFactor(a, e.a.side), cb = CrossFactor(b, e.b.side);
    auto [root, flip] = chains.Find(static_cast<int>(i));
    for (size_t j = 0; j < r.a0.size(); ++j) {
      const Vec3 da = ca * (a.ControlPoints()[r.a1[j]] - a.ControlPoints()[r.a0[j]]);
      const Vec3 db = cb * (b.ControlPoints()[r.b1[j]] - b.ControlPoints()[r.b0[j]]);
      flip ? sums[root].Add(db, da) : sums[root].Add(da, db);
    }
  }
  for (size_t i = 0; i < shared.size(); ++i) {
    auto [root, flip] = chains.Find(static_cast<int>(i));
    const double k = EdgeRatio(sums[root]);
    out[i] = flip ? 1.0 / k : k;
  }
  return out;
}

// The projection meets C0 to rounding (1e-25 apart, say), but shared rows must be bit-equal
// to be found again as shared: each group of tied points gets its mean, exactly.
void SnapTies(const std::vector<std::pair<int, int>>& ties, int size,
              std::vector<std::vector<double>>& coords) {
  std::vector<int> parent(size);
  for (int i = 0; i < size; ++i) parent[i] = i;
  auto find = [&](int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (auto [i, j] : ties) parent[find(i)] = find(j);
  std::vector<Vec3> sum(size, Vec3(0.0));
  std::vector<int> count(size, 0);
  std::vector<bool> equal(size, true);  // a group already bit-equal keeps its value
  for (int i = 0; i < size; ++i) {
    const int r = find(i);
    const Vec3 p(coords[0][i], coords[1][i], coords[2][i]);
    equal[r] = equal[r] && p == Vec3(coords[0][r], coords[1][r], coords[2][r]);
    sum[r] += p;
    ++count[r];
  }
  for (int i = 0; i < size; ++i) {
    const int r = find(i);
    if (count[r] < 2 || equal[r]) continue;
    const Vec3 m = sum[r] / static_cast<double>(count[r]);
    for (int c = 0; c < 3; ++c) coords[c][i] = m[c];
  }
}

// The conditions of every shared edge and collapsed edge on the stacked control points
// (patch p's point i is offset[p] + i), and the pairs of points they make one.
struct Conditions {
  System sys;
  std::vector<std::pair<int, int>> ties;
};

Result<Conditions> BuildConditions(const PatchNetwork& network, Continuity target,
                                   const std::vector<double>& ratios,
                                   const std::vector<int>& offset) {
  const std::vector<BSplineSurface>& patches = network.Patches();
  Conditions out;
  out.sys.size = offset.back();
  for (size_t i = 0; i < network.SharedEdges().size(); ++i) {
    const SharedEdge& e = network.SharedEdges()[i];
    const BSplineSurface& a = patches[e.a.patch];
    const BSplineSurface& b = patches[e.b.patch];
    COONS_RETURN_IF_ERROR(CheckPatch(a, e.a));
    COONS_RETURN_IF_ERROR(CheckPatch(b, e.b));
    const EdgeRows r = RowsOf(patches, e);
    const int oa = offset[e.a.patch], ob = offset[e.b.patch];
    for (size_t j = 0; j < r.a0.size(); ++j) {
      out.sys.rows.push_back(MakeRow({{oa + r.a0[j], 1.0}, {ob + r.b0[j], -1.0}}));
      out.ties.push_back({oa + r.a0[j], ob + r.b0[j]});
    }
    if (target == Continuity::kC0) continue;
    const double ca = CrossFactor(a, e.a.side), cb = CrossFactor(b, e.b.side), k = ratios[i];
    for (size_t j = 0; j < r.a0.size(); ++j)
      out.sys.rows.push_back(MakeRow({{oa + r.a1[j], ca},
                                      {oa + r.a0[j], -ca},
                                      {ob + r.b1[j], k * cb},
                                      {ob + r.b0[j], -k * cb}}));
  }
  for (const EdgeRef& c : network.CollapsedEdges()) {
    const std::vector<int> row = RowIndices(patches[c.patch], c.side, 0);
    const int o = offset[c.patch];
    for (size_t j = 1; j < row.size(); ++j) {
      out.sys.rows.push_back(MakeRow({{o + row[j], 1.0}, {o + row[0], -1.0}}));
      out.ties.push_back({o + row[j], o + row[0]});
    }
  }
  return out;
}

// The repaired patches from the solved coordinates, and what moved.
Status Collect(const std::vector<BSplineSurface>& patches, const std::vector<int>& offset,
               const std::vector<std::vector<double>>& coords, StitchResult& result) {
  for (size_t p = 0; p < patches.size(); ++p) {
    const BSplineSurface& s = patches[p];
    std::vector<Vec3> points = s.ControlPoints();
    for (size_t i = 0; i < points.size(); ++i) {
      const int g = offset[p] + static_cast<int>(i);
      const Vec3 to(coords[0][g], coords[1][g], coords[2][g]);
      const double d = glm::distance(points[i], to);
      if (d > 0) {
        result.moves.push_back({static_cast<int>(p), static_cast<int>(i), points[i], to, d});
        result.maxMove = std::max(result.maxMove, d);
        result.sumSquaredMoves += d * d;
      }
      points[i] = to;
    }
    COONS_ASSIGN_OR_RETURN(
        BSplineSurface repaired,
        BSplineSurface::Create(s.DegreeU(), s.DegreeV(), s.KnotsU(), s.KnotsV(), s.NumU(), s.NumV(),
                               std::move(points), s.Weights()));
    result.patches.push_back(std::move(repaired));
  }
  return {};
}

}  // namespace

Result<StitchResult> Stitch(const PatchNetwork& network, const StitchOptions& options) {
  if (options.target == Continuity::kNone)
    return Error(ErrorCode::kInvalidArgument, "stitch target must be C0, G1 or C1");
  if (options.maxIterations < 1 || options.maxIterations > 1000000)
    return Error(ErrorCode::kInvalidArgument, "stitch iterations must be in [1, 1000000] (got " +
                                                  std::to_string(options.maxIterations) + ")");
  const std::vector<BSplineSurface>& patches = network.Patches();
  std::vector<int> offset(patches.size() + 1, 0);
  for (size_t p = 0; p < patches.size(); ++p)
    offset[p + 1] = offset[p] + static_cast<int>(patches[p].ControlPoints().size());
  StitchResult result;
  COONS_ASSIGN_OR_RETURN(result.ratios, Ratios(network, options.target));
  COONS_ASSIGN_OR_RETURN(Conditions cond,
                         BuildConditions(network, options.target, result.ratios, offset));

  const double tol = 1e-15 * std::max(network.ControlDiagonal(), 1e-300);
  std::vector<std::vector<double>> coords(3, std::vector<double>(offset.back()));
  for (size_t p = 0; p < patches.size(); ++p)
    for (size_t i = 0; i < patches[p].ControlPoints().size(); ++i)
      for (int c = 0; c < 3; ++c) coords[c][offset[p] + i] = patches[p].ControlPoints()[i][c];
  for (int c = 0; c < 3; ++c)
    result.iterations =
        std::max(result.iterations, Project(cond.sys, coords[c], tol, options.maxIterations));
  SnapTies(cond.ties, cond.sys.size, coords);

  std::vector<double> residual[3];
  for (int c = 0; c < 3; ++c) cond.sys.Apply(coords[c], residual[c]);
  for (size_t r = 0; r < cond.sys.rows.size(); ++r)
    result.residual = std::max(result.residual,
                               glm::length(Vec3(residual[0][r], residual[1][r], residual[2][r])));
  COONS_RETURN_IF_ERROR(Collect(patches, offset, coords, result));
  return result;
}

}  // namespace coons::surfaces
