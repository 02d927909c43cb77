#include "coons/kernel/mesh_checks.h"

#include <algorithm>
#include <numeric>
#include <sstream>

#include "coons/kernel/disjoint_sets.h"
#include "coons/kernel/mesh_measures.h"
#include "coons/kernel/weld.h"
#include "self_intersections.h"

namespace coons::kernel {
namespace {

struct HalfEdge {
  std::uint32_t lo, hi;  // undirected key
  bool forward;          // true when the triangle traverses lo -> hi
};

// All half-edges sorted by undirected key, so each edge's incident triangles are adjacent:
// bucketed by their lower vertex (a counting sort, linear in the mesh), then sorted within
// each bucket, which holds about as many entries as the vertex has neighbours.
std::vector<HalfEdge> SortedHalfEdges(const Mesh& mesh) {
  const std::size_t nv = mesh.positions.size();
  std::vector<std::uint32_t> start(nv + 1, 0);
  auto each = [&](auto&& visit) {
    for (const Triangle& t : mesh.triangles)
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t a = t[k], b = t[(k + 1) % 3];
        if (a == b) continue;  // a degenerate triangle contributes no real edge here
        visit(HalfEdge{std::min(a, b), std::max(a, b), a < b});
      }
  };
  bool indicesValid = true;
  each([&](const HalfEdge& h) {
    if (h.hi < nv)
      ++start[h.lo + 1];
    else
      indicesValid = false;
  });
  std::vector<HalfEdge> hes;
  auto byKey = [](const HalfEdge& x, const HalfEdge& y) {
    return x.lo != y.lo ? x.lo < y.lo : x.hi < y.hi;
  };
  if (!indicesValid) {  // indices out of range: no buckets, sort them as they are
    each([&](const HalfEdge& h) { hes.push_back(h); });
    std::sort(hes.begin(), hes.end(), byKey);
    return hes;
  }
  for (std::size_t v = 0; v < nv; ++v) start[v + 1] += start[v];
  hes.resize(start[nv]);
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  each([&](const HalfEdge& h) { hes[fill[h.lo]++] = h; });
  for (std::size_t v = 0; v < nv; ++v)
    std::sort(hes.begin() + start[v], hes.begin() + start[v + 1], byKey);
  return hes;
}

template <typename T>
void Record(std::size_t& count, std::vector<T>& list, const T& item, std::size_t maxListed) {
  ++count;
  if (list.size() < maxListed) list.push_back(item);
}

void CheckEdges(const Mesh& mesh, MeshReport& r, std::size_t maxListed) {
  std::vector<HalfEdge> hes = SortedHalfEdges(mesh);
  for (std::size_t i = 0; i < hes.size();) {
    std::size_t j = i;
    int fwd = 0, bwd = 0;
    while (j < hes.size() && hes[j].lo == hes[i].lo && hes[j].hi == hes[i].hi) {
      (hes[j].forward ? fwd : bwd)++;
      ++j;
    }
    Edge e{hes[i].lo, hes[i].hi};
    int n = fwd + bwd;
    if (n == 1) Record(r.boundaryEdgeCount, r.boundaryEdges, e, maxListed);
    if (n >= 3) Record(r.nonManifoldEdgeCount, r.nonManifoldEdges, e, maxListed);
    // Consistent orientation: no directed edge is used twice.
    if (fwd > 1 || bwd > 1) Record(r.misorientedEdgeCount, r.misorientedEdges, e, maxListed);
    i = j;
  }
}

// A vertex is manifold when its incident triangles form one fan: connected through the
// edges that contain the vertex.
void CheckVertices(const Mesh& mesh, MeshReport& r, std::size_t maxListed) {
  const std::size_t nv = mesh.positions.size();
  std::vector<std::uint32_t> start(nv + 1, 0);
  for (const Triangle& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) ++start[t[k] + 1];
  std::partial_sum(start.begin(), start.end(), start.begin());
  std::vector<std::uint32_t> incident(start.back());
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  for (std::uint32_t ti = 0; ti < mesh.triangles.size(); ++ti)
    for (int k = 0; k < 3; ++k) incident[fill[mesh.triangles[ti][k]]++] = ti;

  std::vector<std::pair<std::uint32_t, std::uint32_t>> spokes;  // (other vertex, local tri)
  DisjointSets sets(0);
  for (std::uint32_t v = 0; v < nv; ++v) {
    const std::uint32_t b = start[v], e = start[v + 1];
    if (e == b) {
      ++r.unreferencedVertexCount;
      continue;
    }
    if (e - b == 1) continue;
    spokes.clear();
    for (std::uint32_t i = b; i < e; ++i) {
      const Triangle& t = mesh.triangles[incident[i]];
      for (int k = 0; k < 3; ++k)
        if (t[k] != v) spokes.push_back({t[k], i - b});
    }
    std::sort(spokes.begin(), spokes.end());
    sets.Reset(e - b);
    for (std::size_t s = 1; s < spokes.size(); ++s) {
      if (spokes[s].first == spokes[s - 1].first) sets.Join(spokes[s - 1].second, spokes[s].second);
    }
    std::size_t roots = 0;
    for (std::uint32_t i = 0; i < sets.size(); ++i) roots += sets.Find(i) == i;
    if (roots > 1) Record(r.nonManifoldVertexCount, r.nonManifoldVertices, v, maxListed);
  }
}

void CheckDegenerate(const Mesh& mesh, MeshReport& r, const MeshCheckOptions& o) {
  const double diag = Bounds(mesh).Diagonal();
  const double minArea2 = 2.0 * o.areaTolerance * diag * diag;  // |cross| = 2 * area
  for (std::size_t ti = 0; ti < mesh.triangles.size(); ++ti) {
    const Triangle& t = mesh.triangles[ti];
    bool bad = t[0] == t[1] || t[1] == t[2] || t[0] == t[2];
    if (!bad) {
      const Vec3& a = mesh.positions[t[0]];
      Vec3 c = glm::cross(mesh.positions[t[1]] - a, mesh.positions[t[2]] - a);
      bad = !(glm::length(c) > minArea2);
    }
    if (bad) Record(r.degenerateCount, r.degenerateTriangles, ti, o.maxListed);
  }
}

std::size_t CountCoincidentVertices(const std::vector<std::uint32_t>& rep) {
  std::vector<std::uint32_t> members(rep.size(), 0);
  for (std::uint32_t r : rep) ++members[r];
  std::size_t count = 0;
  for (std::uint32_t m : members)
    if (m > 1) count += m;
  return count;
}

}  // namespace

MeshReport CheckMesh(const Mesh& mesh, const MeshCheckOptions& options) {
  MeshReport r;
  r.triangleCount = mesh.triangles.size();
  CheckEdges(mesh, r, options.maxListed);
  CheckVertices(mesh, r, options.maxListed);
  CheckDegenerate(mesh, r, options);
  // One pass finds the vertices at equal positions, for the count and for the search.
  const std::vector<std::uint32_t> rep = SamePositionRepresentatives(mesh);
  r.coincidentVertexCount = CountCoincidentVertices(rep);
  r.signedVolume = SignedVolume(mesh);
  if (options.selfIntersections) {
    r.selfIntersections = internal::FindSelfIntersections(
        mesh, rep, options.selfIntersectionCandidates, options.maxListed, &r.selfIntersectionCount);
    r.selfIntersectionsChecked = true;
  }
  return r;
}

bool IsClosed(const Mesh& mesh) {
  MeshReport r;
  CheckEdges(mesh, r, 0);
  return r.Closed();
}

bool IsEdgeManifold(const Mesh& mesh) {
  MeshReport r;
  CheckEdges(mesh, r, 0);
  return r.EdgeManifold();
}

bool IsVertexManifold(const Mesh& mesh) {
  MeshReport r;
  CheckVertices(mesh, r, 0);
  return r.VertexManifold();
}

bool IsConsistentlyOriented(const Mesh& mesh) {
  MeshReport r;
  CheckEdges(mesh, r, 0);
  return r.Oriented();
}

bool IsOutward(const Mesh& mesh) { return IsClosed(mesh) && SignedVolume(mesh) > 0.0; }

std::string MeshReport::Summary() const {
  std::ostringstream s;
  auto edges = [&](std::size_t n, const std::vector<Edge>& l, const char* what) {
    if (!n) return;
    s << n << " " << what << (l.empty() ? "" : " (first: ");
    if (!l.empty()) s << l[0].a << "-" << l[0].b << ")";
    s << "\n";
  };
  edges(boundaryEdgeCount, boundaryEdges, "boundary edges");
  edges(nonManifoldEdgeCount, nonManifoldEdges, "non-manifold edges");
  edges(misorientedEdgeCount, misorientedEdges, "inconsistently oriented edges");
  if (nonManifoldVertexCount)
    s << nonManifoldVertexCount << " non-manifold vertices (first: " << nonManifoldVertices[0]
      << ")\n";
  if (degenerateCount)
    s << degenerateCount << " degenerate triangles (first: " << degenerateTriangles[0] << ")\n";
  if (selfIntersectionCount)
    s << selfIntersectionCount
      << " self-intersecting triangle pairs (first: " << selfIntersections[0].first << ","
      << selfIntersections[0].second << ")\n";
  if (Closed() && Oriented() && !Outward())
    s << "inward-facing (signed volume " << signedVolume << " <= 0)\n";
  std::string out = s.str();
  return out.empty() ? "valid" : out.substr(0, out.size() - 1);
}

}  // namespace coons::kernel
