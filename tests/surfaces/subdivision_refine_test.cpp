// SubdivisionSurface::Refine (OpenSubdiv Far) against an independent implementation of the
// Catmull-Clark and Loop masks written here: smooth interior rules, boundary and crease rules
// (boundary and crease edges take the midpoint, a vertex on two sharp edges (6v + a + b) / 8, a
// vertex on three or more, or a sharp vertex, stays), integer sharpness decaying by one per
// level. Positions agree to 1e-12 at levels 1 and 2; the faces agree as oriented cycles.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <vector>

#include "coons/kernel/mesh_checks.h"
#include "coons/surfaces/subdivision_surface.h"

namespace coons::surfaces {
namespace {

using kernel::Vec3;

// ---- The reference: a plain polygon mesh and one round of each scheme.

struct RefMesh {
  std::vector<Vec3> p;
  std::vector<std::vector<int>> faces;
  std::map<std::pair<int, int>, double> edgeSharpness;  // key (min, max)
  std::map<int, double> vertexSharpness;
};

std::pair<int, int> Key(int a, int b) { return {std::min(a, b), std::max(a, b)}; }

struct RefEdge {
  int a, b;
  std::vector<int> faces;
  double sharpness = 0.0;
};

struct RefTopology {
  std::vector<RefEdge> edges;
  std::map<std::pair<int, int>, int> edgeOf;
  std::vector<std::vector<int>> vertexEdges;
  std::vector<std::vector<int>> vertexFaces;
};

RefTopology Topology(const RefMesh& m, bool sharpBoundary) {
  RefTopology t;
  t.vertexEdges.resize(m.p.size());
  t.vertexFaces.resize(m.p.size());
  for (int f = 0; f < static_cast<int>(m.faces.size()); ++f) {
    const auto& face = m.faces[f];
    for (std::size_t i = 0; i < face.size(); ++i) {
      const int a = face[i], b = face[(i + 1) % face.size()];
      t.vertexFaces[a].push_back(f);
      auto [it, added] = t.edgeOf.try_emplace(Key(a, b), static_cast<int>(t.edges.size()));
      if (added) {
        t.edges.push_back({Key(a, b).first, Key(a, b).second, {}, 0.0});
        t.vertexEdges[a].push_back(it->second);
        t.vertexEdges[b].push_back(it->second);
      }
      t.edges[it->second].faces.push_back(f);
    }
  }
  for (RefEdge& e : t.edges) {
    auto it = m.edgeSharpness.find(Key(e.a, e.b));
    if (it != m.edgeSharpness.end()) e.sharpness = it->second;
    if (sharpBoundary && e.faces.size() == 1) e.sharpness = kInfiniteSharpness;
  }
  return t;
}

Vec3 Centroid(const RefMesh& m, int f) {
  Vec3 c(0.0);
  for (int v : m.faces[f]) c += m.p[v];
  return c / static_cast<double>(m.faces[f].size());
}

double ChildSharpness(double s) { return s >= kInfiniteSharpness ? s : std::max(0.0, s - 1.0); }

struct RefOptions {
  bool loop = false;
  bool cornersOfOneFace = true;  // kEdgesAndCorners (else kEdgesOnly)
};

// The vertex rule: sharp vertex or three or more sharp edges: it stays; two: crease; else
// smooth (returned as nullopt-like flag).
enum class Rule { kSmooth, kCrease, kCorner };

Vec3 VertexPoint(const RefMesh& m, const RefTopology& t, int v, const RefOptions& o,
                 const std::vector<Vec3>& facePoints) {
  const auto& edges = t.vertexEdges[v];
  std::vector<int> sharpEnds;
  for (int e : edges) {
    if (t.edges[e].sharpness > 0.0) {
      sharpEnds.push_back(t.edges[e].a == v ? t.edges[e].b : t.edges[e].a);
    }
  }
  double vs = 0.0;
  if (auto it = m.vertexSharpness.find(v); it != m.vertexSharpness.end()) vs = it->second;
  if (o.cornersOfOneFace && t.vertexFaces[v].size() == 1) vs = kInfiniteSharpness;
  Rule rule = Rule::kSmooth;
  if (vs > 0.0 || sharpEnds.size() > 2) {
    rule = Rule::kCorner;
  } else if (sharpEnds.size() == 2) {
    rule = Rule::kCrease;
  }
  if (rule == Rule::kCorner) return m.p[v];
  if (rule == Rule::kCrease) return (6.0 * m.p[v] + m.p[sharpEnds[0]] + m.p[sharpEnds[1]]) / 8.0;
  const double n = static_cast<double>(edges.size());
  Vec3 ring(0.0);
  for (int e : edges) ring += m.p[t.edges[e].a == v ? t.edges[e].b : t.edges[e].a];
  if (o.loop) {
    const double c = 3.0 / 8.0 + std::cos(2.0 * std::numbers::pi / n) / 4.0;
    const double beta = (5.0 / 8.0 - c * c) / n;
    return (1.0 - n * beta) * m.p[v] + beta * ring;
  }
  Vec3 faces(0.0);
  for (int f : t.vertexFaces[v]) faces += facePoints[f];
  return (n - 2.0) / n * m.p[v] + ring / (n * n) + faces / (n * n);
}

// Integer sharpness only: an edge with sharpness >= 1 is sharp at this level (a transition
// from sharp to smooth takes the sharp rule fully), 0 smooth.
Vec3 EdgePoint(const RefMesh& m, const RefTopology& t, const RefEdge& e, const RefOptions& o,
               const std::vector<Vec3>& facePoints) {
  if (e.sharpness > 0.0 || e.faces.size() == 1) return 0.5 * (m.p[e.a] + m.p[e.b]);
  if (o.loop) {
    Vec3 opposite(0.0);
    for (int f : e.faces) {
      for (int w : m.faces[f]) {
        if (w != e.a && w != e.b) opposite += m.p[w];
      }
    }
    return 3.0 / 8.0 * (m.p[e.a] + m.p[e.b]) + opposite / 8.0;
  }
  (void)t;
  return (m.p[e.a] + m.p[e.b] + facePoints[e.faces[0]] + facePoints[e.faces[1]]) / 4.0;
}

RefMesh RefStep(const RefMesh& m, const RefOptions& o) {
  const RefTopology t = Topology(m, true);
  std::vector<Vec3> facePoints(m.faces.size());
  for (std::size_t f = 0; f < m.faces.size(); ++f) facePoints[f] = Centroid(m, static_cast<int>(f));
  RefMesh out;
  // Child vertices: vertices, then edges, then (Catmull-Clark) faces.
  for (int v = 0; v < static_cast<int>(m.p.size()); ++v) {
    out.p.push_back(VertexPoint(m, t, v, o, facePoints));
  }
  const int edgeBase = static_cast<int>(out.p.size());
  for (const RefEdge& e : t.edges) out.p.push_back(EdgePoint(m, t, e, o, facePoints));
  const int faceBase = static_cast<int>(out.p.size());
  if (!o.loop) out.p.insert(out.p.end(), facePoints.begin(), facePoints.end());
  auto edgeChild = [&](int a, int b) { return edgeBase + t.edgeOf.at(Key(a, b)); };
  for (int f = 0; f < static_cast<int>(m.faces.size()); ++f) {
    const auto& face = m.faces[f];
    const std::size_t n = face.size();
    if (o.loop) {
      const int a = face[0], b = face[1], c = face[2];
      const int ab = edgeChild(a, b), bc = edgeChild(b, c), ca = edgeChild(c, a);
      out.faces.push_back({a, ab, ca});
      out.faces.push_back({b, bc, ab});
      out.faces.push_back({c, ca, bc});
      out.faces.push_back({ab, bc, ca});
    } else {
      for (std::size_t i = 0; i < n; ++i) {
        const int v = face[i], next = face[(i + 1) % n], prev = face[(i + n - 1) % n];
        out.faces.push_back({v, edgeChild(v, next), faceBase + f, edgeChild(prev, v)});
      }
    }
  }
  // Sharpness of the children of sharp (non-boundary) edges and sharp vertices.
  for (const auto& [key, s] : m.edgeSharpness) {
    const double child = ChildSharpness(s);
    if (child <= 0.0) continue;
    const int mid = edgeChild(key.first, key.second);
    out.edgeSharpness[Key(key.first, mid)] = child;
    out.edgeSharpness[Key(mid, key.second)] = child;
  }
  for (const auto& [v, s] : m.vertexSharpness) {
    if (ChildSharpness(s) > 0.0) out.vertexSharpness[v] = ChildSharpness(s);
  }
  return out;
}

// ---- Cages.

SubdivisionCage ToCage(const RefMesh& m) {
  SubdivisionCage cage;
  cage.positions = m.p;
  for (const auto& f : m.faces) {
    std::vector<std::uint32_t> c(f.begin(), f.end());
    cage.AddFace(c);
  }
  for (const auto& [key, s] : m.edgeSharpness) {
    cage.sharpEdges.push_back(
        {static_cast<std::uint32_t>(key.first), static_cast<std::uint32_t>(key.second), s});
  }
  for (const auto& [v, s] : m.vertexSharpness) {
    cage.sharpVertices.push_back({static_cast<std::uint32_t>(v), s});
  }
  return cage;
}

RefMesh Cube() {
  RefMesh m;
  for (int i = 0; i < 8; ++i) m.p.push_back(Vec3(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1));
  m.faces = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  return m;
}

RefMesh Tetrahedron() {
  RefMesh m;
  m.p = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
  m.faces = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};
  return m;
}

RefMesh Octahedron() {
  RefMesh m;
  m.p = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  m.faces = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
             {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  return m;
}

// A bumpy open grid of n x n quads (triangles: each quad split), z varying so that every mask
// matters.
RefMesh Grid(int n, bool triangles) {
  RefMesh m;
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) {
      m.p.push_back(Vec3(i, j, 0.3 * std::sin(1.3 * i + 0.7 * j) + 0.1 * i * j));
    }
  }
  auto at = [n](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      if (triangles) {
        m.faces.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
        m.faces.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
      } else {
        m.faces.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
      }
    }
  }
  return m;
}

// ---- Comparison.

// Every reference point has an OpenSubdiv point within `tol` (a bijection), and the faces are
// the same oriented cycles under that correspondence.
void ExpectSameMesh(const RefMesh& ref, const SubdivisionCage& got, double tol) {
  ASSERT_EQ(got.positions.size(), ref.p.size());
  ASSERT_EQ(got.FaceCount(), ref.faces.size());
  std::vector<int> map(ref.p.size(), -1);
  std::vector<bool> used(got.positions.size(), false);
  double worst = 0.0;
  for (std::size_t i = 0; i < ref.p.size(); ++i) {
    double best = INFINITY;
    for (std::size_t j = 0; j < got.positions.size(); ++j) {
      const double d = glm::distance(ref.p[i], got.positions[j]);
      if (d < best) {
        best = d;
        map[i] = static_cast<int>(j);
      }
    }
    worst = std::max(worst, best);
    ASSERT_FALSE(used[map[i]]) << "two reference points match OpenSubdiv point " << map[i];
    used[map[i]] = true;
  }
  EXPECT_LE(worst, tol);
  // Faces as rotated cycles starting at their smallest index.
  auto canonical = [](std::vector<int> f) {
    std::rotate(f.begin(), std::min_element(f.begin(), f.end()), f.end());
    return f;
  };
  std::vector<std::vector<int>> a, b;
  for (const auto& f : ref.faces) {
    std::vector<int> mapped;
    for (int v : f) mapped.push_back(map[v]);
    a.push_back(canonical(mapped));
  }
  const std::vector<std::size_t> offsets = got.FaceOffsets();
  for (std::size_t f = 0; f < got.FaceCount(); ++f) {
    b.push_back(canonical(std::vector<int>(got.faceVertices.begin() + offsets[f],
                                           got.faceVertices.begin() + offsets[f + 1])));
  }
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  EXPECT_EQ(a, b);
}

void CheckLevels(const RefMesh& cage, SubdivisionOptions options) {
  const RefOptions ro{options.scheme == SubdivisionScheme::kLoop,
                      options.boundary == BoundaryRule::kEdgesAndCorners};
  auto surface = SubdivisionSurface::Create(ToCage(cage), options);
  ASSERT_TRUE(surface.ok()) << surface.error().ToString();
  RefMesh ref = cage;
  for (int level = 1; level <= 2; ++level) {
    SCOPED_TRACE("level " + std::to_string(level));
    ref = RefStep(ref, ro);
    auto refined = surface->Refine(level);
    ASSERT_TRUE(refined.ok()) << refined.error().ToString();
    ExpectSameMesh(ref, *refined, 1e-12);
  }
}

TEST(SubdivisionRefine, CatmullClarkCubeMatchesTheMasks) { CheckLevels(Cube(), {}); }

TEST(SubdivisionRefine, CatmullClarkTetrahedronMatchesTheMasks) {
  // Triangles are irregular for Catmull-Clark: each becomes three quads around its centroid.
  CheckLevels(Tetrahedron(), {});
}

TEST(SubdivisionRefine, CatmullClarkMixedFacesMatchTheMasks) {
  // A pentagonal prism: two pentagons and five quads.
  RefMesh m;
  for (int k = 0; k < 5; ++k) {
    const double a = 2.0 * std::numbers::pi * k / 5.0;
    m.p.push_back(Vec3(std::cos(a), std::sin(a), -0.5));
  }
  for (int k = 0; k < 5; ++k) m.p.push_back(m.p[k] + Vec3(0.1 * k, 0.0, 1.2));
  m.faces = {{4, 3, 2, 1, 0}, {5, 6, 7, 8, 9}};
  for (int k = 0; k < 5; ++k) m.faces.push_back({k, (k + 1) % 5, 5 + (k + 1) % 5, 5 + k});
  CheckLevels(m, {});
}

TEST(SubdivisionRefine, LoopOctahedronAndTetrahedronMatchTheMasks) {
  CheckLevels(Octahedron(), {.scheme = SubdivisionScheme::kLoop});
  CheckLevels(Tetrahedron(), {.scheme = SubdivisionScheme::kLoop});
}

TEST(SubdivisionRefine, CatmullClarkBoundaryAndCreasesMatchTheMasks) {
  RefMesh m = Grid(4, false);
  auto at = [](int i, int j) { return j * 5 + i; };
  // An infinitely sharp crease across the grid on j = 2, a sharpness-1 crease on i = 1 (sharp
  // at level 1, smooth at level 2) and a sharp interior vertex.
  for (int i = 0; i < 4; ++i) m.edgeSharpness[Key(at(i, 2), at(i + 1, 2))] = kInfiniteSharpness;
  for (int j = 0; j < 2; ++j) m.edgeSharpness[Key(at(1, j), at(1, j + 1))] = 1.0;
  m.vertexSharpness[at(3, 3)] = kInfiniteSharpness;
  CheckLevels(m, {.boundary = BoundaryRule::kEdgesAndCorners});
  CheckLevels(m, {.boundary = BoundaryRule::kEdgesOnly});
}

TEST(SubdivisionRefine, LoopBoundaryAndCreasesMatchTheMasks) {
  RefMesh m = Grid(3, true);
  auto at = [](int i, int j) { return j * 4 + i; };
  for (int i = 0; i < 3; ++i) m.edgeSharpness[Key(at(i, 1), at(i + 1, 1))] = kInfiniteSharpness;
  m.edgeSharpness[Key(at(1, 1), at(2, 2))] = 2.0;  // a diagonal, sharp for both levels
  m.vertexSharpness[at(2, 2)] = 1.0;
  CheckLevels(m, {.scheme = SubdivisionScheme::kLoop, .boundary = BoundaryRule::kEdgesAndCorners});
  CheckLevels(m, {.scheme = SubdivisionScheme::kLoop, .boundary = BoundaryRule::kEdgesOnly});
}

TEST(SubdivisionRefine, LevelZeroIsTheCageAndTwoSinglesMakeADouble) {
  RefMesh m = Grid(3, false);
  m.edgeSharpness[Key(5, 6)] = 2.0;
  m.edgeSharpness[Key(6, 7)] = kInfiniteSharpness;
  auto s = SubdivisionSurface::Create(ToCage(m));
  ASSERT_TRUE(s.ok()) << s.error().ToString();
  auto zero = s->Refine(0);
  ASSERT_TRUE(zero.ok());
  EXPECT_EQ(zero->positions, s->Cage().positions);
  EXPECT_EQ(zero->faceVertices, s->Cage().faceVertices);
  // Refine(1) carries the remaining sharpness, so refining it again is Refine(2).
  auto one = s->Refine(1);
  ASSERT_TRUE(one.ok());
  EXPECT_EQ(one->sharpEdges.size(), 4u);  // two children each of the two sharp edges
  auto again = SubdivisionSurface::Create(*one);
  ASSERT_TRUE(again.ok()) << again.error().ToString();
  auto twice = again->Refine(1);
  auto two = s->Refine(2);
  ASSERT_TRUE(twice.ok() && two.ok());
  // The second cage numbers its edges its own way, so the points come in another order.
  RefMesh asMesh;
  asMesh.p = two->positions;
  const std::vector<std::size_t> offsets = two->FaceOffsets();
  for (std::size_t f = 0; f < two->FaceCount(); ++f) {
    asMesh.faces.emplace_back(two->faceVertices.begin() + offsets[f],
                              two->faceVertices.begin() + offsets[f + 1]);
  }
  ExpectSameMesh(asMesh, *twice, 1e-12);
}

TEST(SubdivisionRefine, VertexPointsComeFirstThenFacesThenEdges) {
  const RefMesh cube = Cube();
  auto s = SubdivisionSurface::Create(ToCage(cube));
  ASSERT_TRUE(s.ok());
  auto one = s->Refine(1);
  ASSERT_TRUE(one.ok());
  ASSERT_EQ(one->VertexCount(), 8u + 6u + 12u);
  // A cube corner's point is 5/9 of it (the smooth mask with n = 3), a face's point its centre,
  // an edge's point 3/4 of its midpoint.
  for (int v = 0; v < 8; ++v) {
    EXPECT_LE(glm::distance(one->positions[v], 5.0 / 9.0 * cube.p[v]), 1e-15) << v;
  }
  for (int f = 0; f < 6; ++f) {
    EXPECT_LE(glm::distance(one->positions[8 + f], Centroid(cube, f)), 1e-15) << f;
  }
  for (std::size_t e = 14; e < 26; ++e) {
    const Vec3& p = one->positions[e];
    EXPECT_NEAR(glm::length(p), 0.75 * std::sqrt(2.0), 1e-15) << e;
  }
}

TEST(SubdivisionRefine, RefinedMeshesAreClosedAndOutward) {
  for (auto [cage, scheme] : {std::pair{Cube(), SubdivisionScheme::kCatmullClark},
                              std::pair{Octahedron(), SubdivisionScheme::kLoop}}) {
    auto s = SubdivisionSurface::Create(ToCage(cage), {.scheme = scheme});
    ASSERT_TRUE(s.ok());
    auto mesh = s->RefineToMesh(3);
    ASSERT_TRUE(mesh.ok()) << mesh.error().ToString();
    EXPECT_EQ(mesh->TriangleCount(),
              cage.faces.size() * 64 * (scheme == SubdivisionScheme::kLoop ? 1 : 2));
    EXPECT_TRUE(kernel::IsClosed(*mesh));
    EXPECT_TRUE(kernel::IsConsistentlyOriented(*mesh));
    EXPECT_TRUE(kernel::IsOutward(*mesh));
  }
}

TEST(SubdivisionRefine, LevelsOutOfRangeAndTooManyFacesAreRefused) {
  auto s = SubdivisionSurface::Create(ToCage(Cube()));
  ASSERT_TRUE(s.ok());
  auto negative = s->Refine(-1);
  ASSERT_FALSE(negative.ok());
  EXPECT_EQ(negative.error().code(), ErrorCode::kInvalidArgument);
  EXPECT_NE(negative.error().message().find("refinement level -1"), std::string::npos);
  EXPECT_FALSE(s->Refine(kMaxRefinementLevel + 1).ok());
  // 64 * 4^10 faces is over kMaxRefinedFaces.
  auto grid = SubdivisionSurface::Create(ToCage(Grid(8, false)));
  ASSERT_TRUE(grid.ok());
  auto huge = grid->Refine(10);
  ASSERT_FALSE(huge.ok());
  EXPECT_EQ(huge.error().code(), ErrorCode::kLimitExceeded);
}

}  // namespace
}  // namespace coons::surfaces
