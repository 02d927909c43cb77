#include "coons/kernel/mesh_repair.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <map>
#include <optional>

#include "coons/kernel/disjoint_sets.h"
#include "coons/kernel/mesh_measures.h"

namespace coons::kernel {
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

std::size_t CollapseShortEdges(Mesh& mesh, double tolerance) {
  DisjointSets sets(mesh.positions.size());
  for (const Triangle& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = t[k], b = t[(k + 1) % 3];
      if (glm::length(mesh.positions[a] - mesh.positions[b]) > tolerance) continue;
      const std::uint32_t ra = sets.Find(a), rb = sets.Find(b);
      sets.Join(std::min(ra, rb), std::max(ra, rb));  // the lowest index stays
    }
  const std::size_t before = mesh.triangles.size();
  std::vector<Triangle> kept;
  std::vector<std::uint32_t> keptSources;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    Triangle c = mesh.triangles[t];
    for (std::uint32_t& v : c) v = sets.Find(v);
    if (c[0] == c[1] || c[1] == c[2] || c[0] == c[2]) continue;
    kept.push_back(c);
    keptSources.push_back(mesh.SourceId(t));
  }
  // Opposite twins: the same vertex set, one the other's reverse. Sorted keys pair them.
  auto key = [](Triangle t) {
    std::sort(t.begin(), t.end());
    return t;
  };
  auto rotated = [](Triangle t) {  // canonical rotation (smallest index first) keeps winding
    const int m = t[0] < t[1] ? (t[0] < t[2] ? 0 : 2) : (t[1] < t[2] ? 1 : 2);
    return Triangle{t[m], t[(m + 1) % 3], t[(m + 2) % 3]};
  };
  std::map<Triangle, std::vector<std::size_t>> bySet;
  for (std::size_t t = 0; t < kept.size(); ++t) bySet[key(kept[t])].push_back(t);
  std::vector<char> drop(kept.size(), 0);
  for (auto& [set, list] : bySet) {
    if (list.size() < 2) continue;
    std::vector<std::size_t> forward, backward;
    const Triangle reference = rotated(kept[list[0]]);
    for (std::size_t t : list) (rotated(kept[t]) == reference ? forward : backward).push_back(t);
    const std::size_t pairs = std::min(forward.size(), backward.size());
    for (std::size_t i = 0; i < pairs; ++i) drop[forward[i]] = drop[backward[i]] = 1;
  }
  const bool hadSources = !mesh.sourceIds.empty();
  mesh.triangles.clear();
  std::vector<std::uint32_t> sources;
  for (std::size_t t = 0; t < kept.size(); ++t) {
    if (drop[t]) continue;
    mesh.triangles.push_back(kept[t]);
    sources.push_back(keptSources[t]);
  }
  mesh.sourceIds = hadSources ? std::move(sources) : std::vector<std::uint32_t>{};
  // Drop the vertices no triangle uses any more, keeping the others' order.
  std::vector<std::uint32_t> index(mesh.positions.size(), UINT32_MAX);
  for (const Triangle& t : mesh.triangles)
    for (std::uint32_t v : t) index[v] = 0;
  std::vector<Vec3> positions;
  for (std::uint32_t v = 0; v < index.size(); ++v) {
    if (index[v] == UINT32_MAX) continue;
    index[v] = static_cast<std::uint32_t>(positions.size());
    positions.push_back(mesh.positions[v]);
  }
  mesh.positions = std::move(positions);
  for (Triangle& t : mesh.triangles)
    for (std::uint32_t& v : t) v = index[v];
  return before - mesh.triangles.size();
}

namespace {

// The double with the fewest decimal places within `window` of `x` (x itself if none is
// nearer than `window`; 0 is the coarsest). Scene files give coordinates in decimal, so the
// noise that arithmetic in doubles adds to them (a box turned by a composition of rotations,
// 1.75 coming back as 1.7500000000000002, 0 as -2e-16) goes back to what was written. As the
// result depends on `x` and `window` alone, copies of one face that picked up different
// noise land on one value.
double ShortestDecimalNear(double x, double window) {
  if (!(window > 0.0) || !std::isfinite(x)) return x;
  char buf[512];
  const int maxPlaces = std::clamp(2 - static_cast<int>(std::floor(std::log10(window))), 0, 340);
  for (int places = 0; places <= maxPlaces; ++places) {
    auto [end, ec] = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::fixed, places);
    if (ec != std::errc()) break;
    double c = 0.0;
    if (std::from_chars(buf, end, c).ec != std::errc()) break;
    if (std::abs(c - x) <= window) return c + 0.0;  // + 0.0: -0 becomes 0
  }
  return x;
}

}  // namespace

std::size_t SnapNearAxisFaces(Mesh& mesh, double tolerance) {
  const std::size_t n = mesh.triangles.size();
  // Arithmetic noise is a few ulps of the largest coordinate the transform combined.
  double scale = 0.0;
  for (const Vec3& p : mesh.positions)
    scale = std::max({scale, std::abs(p.x), std::abs(p.y), std::abs(p.z)});
  const double noise = std::min(tolerance, 64.0 * std::numeric_limits<double>::epsilon() * scale);
  std::vector<Vec3> normal(n);
  for (std::size_t t = 0; t < n; ++t) normal[t] = mesh.FaceNormal(t);
  // The axis a triangle's normal is within 1e-9 of, or -1.
  auto axisOf = [&](std::size_t t) {
    for (int k = 0; k < 3; ++k)
      if (glm::length(glm::cross(normal[t], Vec3(k == 0, k == 1, k == 2))) <= 1e-9) return k;
    return -1;
  };
  std::vector<int> axis(n);
  for (std::size_t t = 0; t < n; ++t) axis[t] = axisOf(t);
  // Planar faces: edge-adjacent triangles on the same axis, facing the same way.
  DisjointSets sets(n);
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> firstOnEdge;
  for (std::uint32_t t = 0; t < n; ++t) {
    if (axis[t] < 0) continue;
    for (int k = 0; k < 3; ++k) {
      std::uint32_t a = mesh.triangles[t][k], b = mesh.triangles[t][(k + 1) % 3];
      if (a > b) std::swap(a, b);
      auto [it, inserted] = firstOnEdge.try_emplace({a, b}, t);
      if (inserted) continue;
      const std::uint32_t u = it->second;
      if (axis[u] == axis[t] && glm::dot(normal[u], normal[t]) > 0.0) sets.Join(t, u);
    }
  }
  std::map<std::uint32_t, std::vector<std::uint32_t>> faces;  // root -> vertices
  for (std::uint32_t t = 0; t < n; ++t)
    if (axis[t] >= 0)
      for (std::uint32_t v : mesh.triangles[t]) faces[sets.Find(t)].push_back(v);
  std::size_t changed = 0;
  for (auto& [root, verts] : faces) {
    const int k = axis[root];
    std::sort(verts.begin(), verts.end());
    verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
    std::vector<double> values;
    for (std::uint32_t v : verts) values.push_back(mesh.positions[v][k]);
    std::sort(values.begin(), values.end());
    if (values.back() - values.front() > tolerance) continue;
    double best = values.front();
    std::size_t bestCount = 0;
    for (std::size_t i = 0; i < values.size();) {
      std::size_t j = i;
      while (j < values.size() && values[j] == values[i]) ++j;
      if (j - i > bestCount) {
        bestCount = j - i;
        best = values[i];
      }
      i = j;
    }
    const double shortest = ShortestDecimalNear(best, noise);
    if (std::abs(shortest - values.front()) <= tolerance &&
        std::abs(shortest - values.back()) <= tolerance)
      best = shortest;
    for (std::uint32_t v : verts) {
      if (mesh.positions[v][k] == best) continue;
      mesh.positions[v][k] = best;
      ++changed;
    }
  }
  return changed;
}

}  // namespace coons::kernel
