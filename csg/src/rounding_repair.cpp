#include "rounding_repair.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <optional>

#include "coons/kernel/disjoint_sets.h"
#include "coons/kernel/edge_collapse.h"
#include "coons/kernel/format.h"
#include "coons/kernel/mesh_checks.h"
#include "coons/kernel/mesh_measures.h"
#include "coons/kernel/weld.h"

namespace coons::csg {

using kernel::DisjointSets;
using kernel::Mesh;
using kernel::Triangle;
using kernel::Vec3;

namespace {

double DoubleArea(const Mesh& m, const Triangle& t) {
  return glm::length(
      glm::cross(m.positions[t[1]] - m.positions[t[0]], m.positions[t[2]] - m.positions[t[0]]));
}

using DirectedEdges = std::map<std::pair<std::uint32_t, std::uint32_t>, std::size_t>;

// Each directed edge of the mesh -> the triangle that traverses it.
DirectedEdges DirectedEdgeMap(const Mesh& mesh) {
  DirectedEdges directed;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k)
      directed[{mesh.triangles[t][k], mesh.triangles[t][(k + 1) % 3]}] = t;
  return directed;
}

// A cap: a triangle of (near) zero area with its longest edge a->b and the vertex c that lies
// on that edge.
struct Cap {
  std::uint32_t a, b, c;
};

std::optional<Cap> CapOf(const Mesh& mesh, const Triangle& tri, double minDoubleArea) {
  if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2]) return std::nullopt;
  if (DoubleArea(mesh, tri) > minDoubleArea) return std::nullopt;
  int k = 0;
  double best = -1;
  for (int e = 0; e < 3; ++e) {
    const double len = glm::length(mesh.positions[tri[(e + 1) % 3]] - mesh.positions[tri[e]]);
    if (len > best) best = len, k = e;
  }
  return Cap{tri[k], tri[(k + 1) % 3], tri[(k + 2) % 3]};
}

// Twice the area below which a triangle counts as degenerate (as in MeshCheckOptions).
double MinDoubleArea(const Mesh& mesh, double areaTolerance) {
  const double diag = Bounds(mesh).Diagonal();
  return 2.0 * areaTolerance * diag * diag;
}

// The flip of the cap (a, b, c) with its neighbour (b, a, d): the pair outlines the quad
// a, d, b, c, split along c-d instead as (a, d, c) and (d, b, c). nullopt unless both have
// positive area and face as the neighbour did.
std::optional<std::array<Triangle, 2>> CapFlip(const Mesh& mesh, const Cap& cap, std::uint32_t d,
                                               double minDoubleArea) {
  const std::uint32_t a = cap.a, b = cap.b, c = cap.c;
  const std::array<Triangle, 2> flipped{Triangle{a, d, c}, Triangle{d, b, c}};
  const Vec3 n =
      glm::cross(mesh.positions[a] - mesh.positions[b], mesh.positions[d] - mesh.positions[b]);
  for (const Triangle& x : flipped) {
    const Vec3 xn = glm::cross(mesh.positions[x[1]] - mesh.positions[x[0]],
                               mesh.positions[x[2]] - mesh.positions[x[0]]);
    if (!(glm::dot(xn, n) > 0 && DoubleArea(mesh, x) > minDoubleArea)) return std::nullopt;
  }
  return flipped;
}

// Puts the flip in place of the cap t and its neighbour u. The cap has no area of its own:
// both new triangles cover the neighbour's surface and take its source.
void ApplyCapFlip(Mesh& mesh, std::size_t t, std::size_t u,
                  const std::array<Triangle, 2>& flipped) {
  mesh.triangles[t] = flipped[0];
  mesh.triangles[u] = flipped[1];
  if (!mesh.sourceIds.empty()) mesh.sourceIds[t] = mesh.sourceIds[u];
}

// A zero-area cap (a, b, c) whose flip is blocked: triangle t, its neighbour u = (b, a, d)
// across the long edge a-b, and c and d are joined by an edge already.
struct BlockedCap {
  std::size_t t, u;
  Cap cap;
  std::uint32_t d;
};

// Offers the blocked caps to `mend`, which returns whether it changed the mesh; one change per
// pass, with the edge map rebuilt (such caps are few; the bound keeps a pathological mesh
// from looping). Returns the number of changes.
template <typename Mend>
std::size_t MendBlockedCaps(Mesh& mesh, double minDoubleArea, Mend mend) {
  std::size_t changes = 0;
  for (int pass = 0; pass < 64; ++pass) {
    const DirectedEdges directed = DirectedEdgeMap(mesh);
    bool changed = false;
    for (std::size_t t = 0; t < mesh.triangles.size() && !changed; ++t) {
      const std::optional<Cap> cap = CapOf(mesh, mesh.triangles[t], minDoubleArea);
      if (!cap) continue;
      auto across = directed.find({cap->b, cap->a});
      if (across == directed.end()) continue;
      const std::size_t u = across->second;
      const Triangle& nt = mesh.triangles[u];
      const std::uint32_t d = nt[0] + nt[1] + nt[2] - cap->a - cap->b;
      if (d == cap->c || !(directed.count({cap->c, d}) || directed.count({d, cap->c}))) continue;
      changed = mend(BlockedCap{t, u, *cap, d}, directed);
    }
    if (!changed) break;
    ++changes;
  }
  return changes;
}

}  // namespace

std::size_t FlipCapTriangles(Mesh& mesh, double areaTolerance) {
  const double minDoubleArea = MinDoubleArea(mesh, areaTolerance);
  std::size_t flips = 0;
  // A flip can create another cap next to it; a few passes settle every case seen in
  // practice, and the bound keeps a pathological mesh from looping.
  for (int pass = 0; pass < 8; ++pass) {
    DirectedEdges directed = DirectedEdgeMap(mesh);
    std::size_t before = flips;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
      const std::optional<Cap> cap = CapOf(mesh, mesh.triangles[t], minDoubleArea);
      if (!cap) continue;
      const std::uint32_t a = cap->a, b = cap->b, c = cap->c;
      auto across = directed.find({b, a});
      if (across == directed.end()) continue;
      const std::size_t u = across->second;
      const Triangle& nt = mesh.triangles[u];
      std::uint32_t d = nt[0] + nt[1] + nt[2] - a - b;
      if (d == c || directed.count({c, d}) || directed.count({d, c})) continue;
      const std::optional<std::array<Triangle, 2>> flipped = CapFlip(mesh, *cap, d, minDoubleArea);
      if (!flipped) continue;
      ApplyCapFlip(mesh, t, u, *flipped);
      const Triangle &t1 = (*flipped)[0], &t2 = (*flipped)[1];
      // Keep the edge map current for the rest of this pass.
      for (const std::pair<std::uint32_t, std::uint32_t>& gone :
           std::initializer_list<std::pair<std::uint32_t, std::uint32_t>>{
               {a, b}, {b, c}, {c, a}, {b, a}, {a, d}, {d, b}})
        directed.erase(gone);
      for (int e = 0; e < 3; ++e) {
        directed[{t1[e], t1[(e + 1) % 3]}] = t;
        directed[{t2[e], t2[(e + 1) % 3]}] = u;
      }
      ++flips;
    }
    if (flips == before) break;
  }
  return flips;
}

std::size_t RemoveFlatCapTips(Mesh& mesh, double areaTolerance) {
  const double diag = Bounds(mesh).Diagonal();
  const double minDoubleArea = MinDoubleArea(mesh, areaTolerance);
  auto sameCycle = [](Triangle p, const Triangle& q) {
    for (int r = 0; r < 3; ++r, p = {p[1], p[2], p[0]})
      if (p == q) return true;
    return false;
  };
  // Removes the tip at x if it is one; true if it did.
  auto removeTip = [&](std::size_t t, std::size_t u, const Cap& cap, std::uint32_t d,
                       std::uint32_t x) {
    const auto [a, b, c] = cap;
    std::vector<std::size_t> fan;
    for (std::size_t w = 0; w < mesh.triangles.size() && fan.size() <= 3; ++w) {
      const Triangle& wt = mesh.triangles[w];
      if (wt[0] == x || wt[1] == x || wt[2] == x) fan.push_back(w);
    }
    if (fan.size() != 3) return false;
    const Triangle link = x == a ? Triangle{b, c, d} : Triangle{c, a, d};
    const Triangle third = x == a ? Triangle{a, c, d} : Triangle{b, d, c};
    std::size_t w = SIZE_MAX;
    for (std::size_t f : fan)
      if (f != t && f != u) w = f;
    if (w == SIZE_MAX || !sameCycle(mesh.triangles[w], third)) return false;
    if (DoubleArea(mesh, link) <= minDoubleArea) return false;
    const Vec3 px = mesh.positions[x], p0 = mesh.positions[link[0]];
    const double volume6 = std::abs(
        glm::dot(px - p0, glm::cross(mesh.positions[link[1]] - p0, mesh.positions[link[2]] - p0)));
    if (volume6 > minDoubleArea * diag) return false;  // the tip has volume: not flat
    const std::uint32_t src = mesh.SourceId(u);
    mesh.triangles[t] = link;
    if (!mesh.sourceIds.empty()) mesh.sourceIds[t] = src;
    // Drop the other two (higher index first, so that the lower one stays valid).
    for (std::size_t gone : {std::max(u, w), std::min(u, w)}) {
      mesh.triangles.erase(mesh.triangles.begin() + gone);
      if (!mesh.sourceIds.empty()) mesh.sourceIds.erase(mesh.sourceIds.begin() + gone);
    }
    return true;
  };
  // Where a (or b) of a blocked cap is a tip of three triangles (the cap, its neighbour and
  // the one on c-d), all in the neighbour's plane, the tip bounds nothing: its three
  // triangles become the one its link spans.
  return MendBlockedCaps(mesh, minDoubleArea, [&](const BlockedCap& k, const DirectedEdges&) {
    return removeTip(k.t, k.u, k.cap, k.d, k.cap.a) || removeTip(k.t, k.u, k.cap, k.d, k.cap.b);
  });
}

namespace {

// The fans of triangles around vertex x: triangles with corner x, joined across the edges at
// x. Where an edge x-y has several triangles on a side, `pairs` says which two are joined
// across it (else the edge joins nothing). Returns the fans, each in ascending order, sorted
// by their first triangle.
std::vector<std::vector<std::size_t>> FansAround(
    const Mesh& mesh, std::uint32_t x,
    const std::vector<std::pair<std::size_t, std::size_t>>& pairs) {
  std::vector<std::size_t> faces;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const Triangle& tri = mesh.triangles[t];
    if (tri[0] == x || tri[1] == x || tri[2] == x) faces.push_back(t);
  }
  // Directed edges at x -> the triangles traversing them.
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::size_t>> at;
  for (std::size_t i = 0; i < faces.size(); ++i) {
    const Triangle& tri = mesh.triangles[faces[i]];
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = tri[k], b = tri[(k + 1) % 3];
      if (a == x || b == x) at[{a, b}].push_back(i);
    }
  }
  auto paired = [&](std::size_t f, std::size_t g) {
    for (const auto& [p, q] : pairs)
      if ((p == f && q == g) || (p == g && q == f)) return true;
    return false;
  };
  DisjointSets sets(faces.size());
  for (const auto& [edge, list] : at) {
    auto twin = at.find({edge.second, edge.first});
    if (twin == at.end()) continue;
    if (list.size() == 1 && twin->second.size() == 1) {
      sets.Join(static_cast<std::uint32_t>(list[0]), static_cast<std::uint32_t>(twin->second[0]));
      continue;
    }
    for (std::size_t i : list)
      for (std::size_t j : twin->second)
        if (paired(faces[i], faces[j]))
          sets.Join(static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j));
  }
  std::map<std::uint32_t, std::vector<std::size_t>> byRoot;
  for (std::size_t i = 0; i < faces.size(); ++i)
    byRoot[sets.Find(static_cast<std::uint32_t>(i))].push_back(faces[i]);
  std::vector<std::vector<std::size_t>> fans;
  for (auto& [root, fan] : byRoot) fans.push_back(std::move(fan));
  std::sort(fans.begin(), fans.end());
  return fans;
}

// Gives every fan of x but the first its own copy of x. Returns whether x was split.
bool SplitFans(Mesh& mesh, std::uint32_t x,
               const std::vector<std::pair<std::size_t, std::size_t>>& pairs) {
  const std::vector<std::vector<std::size_t>> fans = FansAround(mesh, x, pairs);
  for (std::size_t i = 1; i < fans.size(); ++i) {
    const std::uint32_t copy = static_cast<std::uint32_t>(mesh.positions.size());
    mesh.positions.push_back(mesh.positions[x]);
    for (std::size_t t : fans[i])
      for (std::uint32_t& v : mesh.triangles[t])
        if (v == x) v = copy;
  }
  return fans.size() > 1;
}

}  // namespace

std::size_t FlipCapsApart(Mesh& mesh, double areaTolerance) {
  const double minDoubleArea = MinDoubleArea(mesh, areaTolerance);
  return MendBlockedCaps(mesh, minDoubleArea,
                         [&](const BlockedCap& k, const DirectedEdges& directed) {
                           const std::uint32_t c = k.cap.c, d = k.d;
                           auto cd = directed.find({c, d}), dc = directed.find({d, c});
                           if (cd == directed.end() || dc == directed.end()) return false;
                           const std::optional<std::array<Triangle, 2>> flipped =
                               CapFlip(mesh, k.cap, d, minDoubleArea);
                           if (!flipped) return false;
                           const Triangle oldT = mesh.triangles[k.t], oldU = mesh.triangles[k.u];
                           const std::uint32_t oldSource = mesh.SourceId(k.t);
                           ApplyCapFlip(mesh, k.t, k.u, *flipped);
                           // The flipped pair and the pair already on c-d are two sheets through
                           // that edge: separate them at c, or failing that at d, then part a pinch
                           // left at the other end.
                           const std::vector<std::pair<std::size_t, std::size_t>> pairs{
                               {k.t, k.u}, {cd->second, dc->second}};
                           if (SplitFans(mesh, c, pairs)) {
                             SplitFans(mesh, d, {});
                           } else if (SplitFans(mesh, d, pairs)) {
                             SplitFans(mesh, c, {});
                           } else {
                             // A tunnel closing up: both ends are one fan, nothing to part (and
                             // nothing split).
                             mesh.triangles[k.t] = oldT;
                             mesh.triangles[k.u] = oldU;
                             if (!mesh.sourceIds.empty()) mesh.sourceIds[k.t] = oldSource;
                             return false;
                           }
                           return true;
                         });
}

namespace {

// The repair of one rounded result; collects what it did in `repairs` and what it could not
// mend in `warnings`.
class RoundedResultRepair {
 public:
  RoundedResultRepair(std::vector<std::string>& repairs, std::vector<Error>& warnings)
      : repairs_(repairs), warnings_(warnings) {}

  // Rounding the exact result to doubles can make distinct vertices coincide (features
  // thinner than a double's resolution), which leaves zero-area triangles and folded or
  // touching faces. Merge the vertices that became equal and drop the triangles that
  // collapse; what cannot be repaired this way is reported, never returned silently.
  // `moved` (per vertex, when the engine knows) says which vertices rounding may have moved:
  // only triangles with such a vertex can have come to intersect others, so the first check
  // tests only those (operands are taken to be free of self-intersections, as corefinement
  // requires; ToSolid does not test them either).
  Result<kernel::Mesh> RepairRounding(kernel::Mesh mesh,
                                      const std::optional<std::vector<std::uint8_t>>& moved,
                                      const detail::ProgressRange& progress) {
    const kernel::MeshCheckOptions first = MovedTrianglesOnly(mesh, moved);
    kernel::MeshReport before = kernel::CheckMesh(mesh, first);
    if (before.Valid()) return mesh;
    progress.Phase(phase::kRoundingRepair, 0.75);
    // The repairs below compare complete defect counts.
    if (!first.selfIntersectionCandidates.empty()) before = kernel::CheckMesh(mesh);
    kernel::Mesh best = mesh;
    kernel::MeshReport bestReport = before;
    COONS_RETURN_IF_ERROR(MergeRoundedVertices(mesh, best, bestReport));
    MendZeroAreaCaps(best, bestReport);
    if (!bestReport.Valid()) {
      std::string summary = bestReport.Summary();
      for (char& c : summary)
        if (c == '\n') c = ';';
      warnings_.push_back(MakeError(ErrorCode::kGeometry,
                                    "the result has defects after rounding to double: " + summary));
    }
    return best;
  }

  // Check options that test only the triangles with a vertex rounding may have moved (all
  // triangles when `moved` is unknown).
  static kernel::MeshCheckOptions MovedTrianglesOnly(
      const kernel::Mesh& mesh, const std::optional<std::vector<std::uint8_t>>& moved) {
    kernel::MeshCheckOptions first;
    if (moved && moved->size() == mesh.positions.size()) {
      first.selfIntersectionCandidates.assign(mesh.triangles.size(), 0);
      for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        const kernel::Triangle& tri = mesh.triangles[t];
        first.selfIntersectionCandidates[t] =
            (*moved)[tri[0]] | (*moved)[tri[1]] | (*moved)[tri[2]];
      }
    }
    return first;
  }

  static std::size_t Defects(const kernel::MeshReport& r) {
    return r.boundaryEdgeCount + r.nonManifoldEdgeCount + r.nonManifoldVertexCount +
           r.misorientedEdgeCount + r.degenerateCount + r.selfIntersectionCount;
  }

  // Whether a repair candidate is a closed, oriented 2-manifold with fewer defects than the
  // best so far (a candidate must not trade a defect for non-manifoldness).
  static bool Better(const kernel::MeshReport& r, const kernel::MeshReport& bestReport) {
    return r.Closed() && r.Oriented() && r.EdgeManifold() && r.VertexManifold() &&
           Defects(r) < Defects(bestReport);
  }

  // First merge only vertices that rounding made equal; then also those closer than 1e-12 of
  // the model's size, which collapses the walls of steps thinner than doubles resolve at
  // that scale. Between the two, edges shorter than that tolerance collapse: that joins only
  // vertices an edge connects, so parts that touch (each with its own copies of the
  // touching vertices, which welding by position would join into a pinch) stay apart. The
  // best candidate replaces `best`. Errors: those of WeldVertices.
  Status MergeRoundedVertices(const kernel::Mesh& mesh, kernel::Mesh& best,
                              kernel::MeshReport& bestReport) {
    const double tolerance = 1e-12 * kernel::Bounds(mesh).Diagonal();
    std::string how;
    for (int attempt = 0; attempt < 3; ++attempt) {
      kernel::Mesh candidate;
      std::string what;
      if (attempt == 1) {
        candidate = mesh;
        kernel::CollapseShortEdges(candidate, tolerance);
        what = "edges shorter than " + kernel::FormatNumber(tolerance) + " collapsed";
      } else {
        kernel::WeldOptions weld;
        weld.tolerance = attempt == 0 ? 0.0 : tolerance;
        COONS_ASSIGN_OR_RETURN(candidate, kernel::WeldVertices(mesh, weld));
        what = "vertices within " + kernel::FormatNumber(weld.tolerance) + " merged";
      }
      kernel::MeshReport r = kernel::CheckMesh(candidate);
      if (Better(r, bestReport)) {
        how = std::to_string(mesh.TriangleCount() - candidate.TriangleCount()) +
              " triangles collapsed by rounding to double were removed (" + what + ")";
        best = std::move(candidate);
        bestReport = r;
        if (r.Valid()) break;
      }
    }
    if (!how.empty()) repairs_.push_back(how);
    return {};
  }

  // Zero-area caps (a vertex rounded onto the opposite edge) go by edge flips; a cap whose
  // flip would double an edge may be the flat tip of three triangles, or its flip may part
  // two sheets. Each step is kept only if it is Better.
  void MendZeroAreaCaps(kernel::Mesh& best, kernel::MeshReport& bestReport) {
    auto keepIfBetter = [&](kernel::Mesh candidate, std::size_t changes, const char* what) {
      if (changes == 0) return;
      kernel::MeshReport r = kernel::CheckMesh(candidate);
      if (!Better(r, bestReport)) return;
      repairs_.push_back(std::to_string(changes) + what);
      best = std::move(candidate);
      bestReport = r;
    };
    if (bestReport.degenerateCount > 0) {
      kernel::Mesh flipped = best;
      const std::size_t flips = FlipCapTriangles(flipped);
      keepIfBetter(std::move(flipped), flips, " zero-area triangles flipped away");
    }
    if (bestReport.degenerateCount > 0) {
      kernel::Mesh tipped = best;
      const std::size_t tips = RemoveFlatCapTips(tipped);
      if (tips > 0) FlipCapTriangles(tipped);
      keepIfBetter(std::move(tipped), tips, " flat tips of zero-area triangles removed");
    }
    if (bestReport.degenerateCount > 0) {
      kernel::Mesh parted = best;
      const std::size_t caps = FlipCapsApart(parted);
      if (caps > 0) FlipCapTriangles(parted);
      keepIfBetter(std::move(parted), caps,
                   " zero-area triangles flipped away, parting the sheets that then touch");
    }
  }

 private:
  std::vector<std::string>& repairs_;
  std::vector<Error>& warnings_;
};

}  // namespace

Result<kernel::Mesh> RepairRoundedResult(kernel::Mesh mesh,
                                         const std::optional<std::vector<std::uint8_t>>& moved,
                                         const detail::ProgressRange& progress,
                                         std::vector<std::string>& repairs,
                                         std::vector<Error>& warnings) {
  return RoundedResultRepair(repairs, warnings).RepairRounding(std::move(mesh), moved, progress);
}

}  // namespace coons::csg
