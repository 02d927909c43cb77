// The kernel's own exact predicates and triangle tests (kernel has no CGAL) against CGAL's
// exact-predicates kernel, on random and deliberately degenerate configurations: lattice
// points (coplanar, collinear, touching at a point or along an edge, shared vertices and
// edges), their one-ulp perturbations, and generic doubles. Lives in the csg suite because
// that one links CGAL.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/intersections.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <tuple>
#include <vector>

#include "coons/kernel/mesh_checks.h"
#include "coons/kernel/predicates.h"
#include "coons/kernel/triangle_intersection.h"

namespace coons::kernel {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
K::Point_3 P(const Vec3& v) { return {v.x, v.y, v.z}; }
int S(Sign s) { return static_cast<int>(s); }

// Random points of a few kinds, chosen to make degenerate configurations frequent.
class PointSource {
 public:
  explicit PointSource(unsigned seed) : rng_(seed) {}
  // kind 0: a 4^3 lattice; 1: the lattice scaled by 2^-20 and moved to 1000 (exact);
  // 2: a lattice point moved by one ulp in one coordinate; 3: uniform doubles in [0, 1).
  Vec3 Next(int kind) {
    std::uniform_int_distribution<int> cell(0, 3);
    Vec3 p(cell(rng_), cell(rng_), cell(rng_));
    if (kind == 1) p = Vec3(1000.0) + p * 0x1p-20;
    if (kind == 2) {
      const int axis = cell(rng_) % 3;
      p[axis] = std::nextafter(p[axis], cell(rng_) < 2 ? -HUGE_VAL : HUGE_VAL);
    }
    if (kind == 3) {
      std::uniform_real_distribution<double> u(0.0, 1.0);
      p = Vec3(u(rng_), u(rng_), u(rng_));
    }
    return p;
  }
  int Kind() { return std::uniform_int_distribution<int>(0, 3)(rng_); }
  std::mt19937& rng() { return rng_; }

 private:
  std::mt19937 rng_;
};

bool Degenerate(const Vec3& a, const Vec3& b, const Vec3& c) {
  return CGAL::collinear(P(a), P(b), P(c));
}

TEST(ExactPredicatesCrossCheck, OrientationsAgreeWithCgal) {
  PointSource src(1);
  int zeros = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const int kind = src.Kind();
    const Vec3 a = src.Next(kind), b = src.Next(kind), c = src.Next(kind), d = src.Next(kind);
    const int expected = static_cast<int>(CGAL::orientation(P(a), P(b), P(c), P(d)));
    ASSERT_EQ(S(Orient3d(a, b, c, d)), expected) << "trial " << trial;
    zeros += expected == 0;
    const int expected2 = static_cast<int>(
        CGAL::orientation(K::Point_2(a.x, a.y), K::Point_2(b.x, b.y), K::Point_2(c.x, c.y)));
    ASSERT_EQ(S(Orient2d(Vec2(a), Vec2(b), Vec2(c))), expected2) << "trial " << trial;
    ASSERT_EQ(Collinear(a, b, c), Degenerate(a, b, c)) << "trial " << trial;
  }
  EXPECT_GT(zeros, 1000);  // the degenerate cases were really exercised
}

TEST(ExactPredicatesCrossCheck, TriangleAndSegmentTestsAgreeWithCgal) {
  PointSource src(2);
  int tested = 0, meeting = 0, coplanar = 0;
  for (int trial = 0; trial < 40000; ++trial) {
    const int kind = src.Kind();
    Vec3 t[3], u[3];
    for (Vec3& v : t) v = src.Next(kind);
    for (Vec3& v : u) v = src.Next(kind);
    if (trial % 5 == 0) u[0] = t[std::uniform_int_distribution<int>(0, 2)(src.rng())];  // touch
    if (trial % 4 == 1)  // both in one plane, z = const (exactly coplanar)
      for (Vec3* w : {&t[0], &t[1], &t[2], &u[0], &u[1], &u[2]}) w->z = t[0].z;
    if (Degenerate(t[0], t[1], t[2]) || Degenerate(u[0], u[1], u[2])) continue;
    ++tested;
    const K::Triangle_3 T(P(t[0]), P(t[1]), P(t[2])), U(P(u[0]), P(u[1]), P(u[2]));
    const bool expected = CGAL::do_intersect(T, U);
    ASSERT_EQ(TrianglesIntersect(t[0], t[1], t[2], u[0], u[1], u[2]), expected)
        << "trial " << trial;
    meeting += expected;
    coplanar += CGAL::orientation(P(t[0]), P(t[1]), P(t[2]), P(u[0])) == CGAL::COPLANAR &&
                CGAL::orientation(P(t[0]), P(t[1]), P(t[2]), P(u[1])) == CGAL::COPLANAR &&
                CGAL::orientation(P(t[0]), P(t[1]), P(t[2]), P(u[2])) == CGAL::COPLANAR;
    for (int e = 0; e < 3; ++e) {
      const Vec3 &p = u[e], &q = u[(e + 1) % 3];
      ASSERT_EQ(SegmentIntersectsTriangle(p, q, t[0], t[1], t[2]),
                CGAL::do_intersect(K::Segment_3(P(p), P(q)), T))
          << "trial " << trial << " edge " << e;
    }
  }
  EXPECT_GT(tested, 20000);
  EXPECT_GT(meeting, 3000);
  EXPECT_GT(coplanar, 500);
}

// The shared-vertex and shared-edge tests against their definitions in CGAL terms (as the
// kernel's self-intersection test used them before it had its own predicates).
TEST(ExactPredicatesCrossCheck, SharedVertexAndEdgeTestsAgreeWithCgal) {
  PointSource src(3);
  int edgeTrue = 0, vertexTrue = 0;
  for (int trial = 0; trial < 40000; ++trial) {
    const int kind = src.Kind();
    const Vec3 v = src.Next(kind), a = src.Next(kind), b = src.Next(kind), p = src.Next(kind),
               q = src.Next(kind);
    if (Degenerate(v, a, b) || Degenerate(v, p, q)) continue;
    if (p == v || p == a || p == b || q == v || q == a || q == b) continue;
    const K::Triangle_3 T(P(v), P(a), P(b)), U(P(v), P(p), P(q));
    const bool vertexExpected = CGAL::do_intersect(K::Segment_3(P(a), P(b)), U) ||
                                CGAL::do_intersect(K::Segment_3(P(p), P(q)), T);
    ASSERT_EQ(TrianglesMeetBeyondVertex(v, a, b, p, q), vertexExpected) << "trial " << trial;
    vertexTrue += vertexExpected;
    // Triangles (v, a, b) and (v, a, p) share the edge va.
    if (Degenerate(v, a, p)) continue;
    const bool edgeExpected = CGAL::orientation(P(v), P(a), P(b), P(p)) == CGAL::COPLANAR &&
                              CGAL::coplanar_orientation(P(v), P(a), P(b), P(p)) == CGAL::POSITIVE;
    ASSERT_EQ(TrianglesMeetBeyondEdge(v, a, b, p), edgeExpected) << "trial " << trial;
    edgeTrue += edgeExpected;
  }
  EXPECT_GT(vertexTrue, 1000);
  EXPECT_GT(edgeTrue, 300);
}

// FindSelfIntersections against a brute-force reference over all pairs with CGAL predicates,
// with the documented semantics: vertices at one position count as one, degenerate triangles
// are skipped, pairs sorted, and the candidate mask restricting to pairs with a marked one.
std::vector<std::pair<std::size_t, std::size_t>> ReferencePairs(
    const Mesh& m, const std::vector<std::uint8_t>& mask) {
  std::map<std::tuple<double, double, double>, std::uint32_t> first;
  std::vector<std::uint32_t> canon(m.positions.size());
  for (std::uint32_t i = 0; i < m.positions.size(); ++i) {
    const Vec3& p = m.positions[i];
    canon[i] = first.try_emplace({p.x, p.y, p.z}, i).first->second;
  }
  auto usable = [&](const Triangle& t) {
    return t[0] != t[1] && t[1] != t[2] && t[0] != t[2] &&
           !Degenerate(m.positions[t[0]], m.positions[t[1]], m.positions[t[2]]);
  };
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (std::size_t i = 0; i < m.triangles.size(); ++i)
    for (std::size_t j = i + 1; j < m.triangles.size(); ++j) {
      if (!mask.empty() && !mask[i] && !mask[j]) continue;
      if (!usable(m.triangles[i]) || !usable(m.triangles[j])) continue;
      Triangle t = m.triangles[i], u = m.triangles[j];
      for (auto& v : t) v = canon[v];
      for (auto& v : u) v = canon[v];
      auto pt = [&](std::uint32_t v) { return P(m.positions[v]); };
      int shared = 0;
      for (auto a : t)
        for (auto b : u) shared += a == b;
      const K::Triangle_3 T(pt(t[0]), pt(t[1]), pt(t[2])), U(pt(u[0]), pt(u[1]), pt(u[2]));
      bool hit = false;
      if (shared == 0) {
        hit = CGAL::do_intersect(T, U);
      } else if (shared >= 3) {
        hit = true;
      } else if (shared == 2) {
        std::vector<std::uint32_t> common, rest;
        for (auto a : t) (std::count(u.begin(), u.end(), a) ? common : rest).push_back(a);
        for (auto b : u)
          if (!std::count(t.begin(), t.end(), b)) rest.push_back(b);
        hit = CGAL::orientation(pt(common[0]), pt(common[1]), pt(rest[0]), pt(rest[1])) ==
                  CGAL::COPLANAR &&
              CGAL::coplanar_orientation(pt(common[0]), pt(common[1]), pt(rest[0]), pt(rest[1])) ==
                  CGAL::POSITIVE;
      } else {
        std::vector<std::uint32_t> ft, fu;
        for (auto a : t)
          if (!std::count(u.begin(), u.end(), a)) ft.push_back(a);
        for (auto b : u)
          if (!std::count(t.begin(), t.end(), b)) fu.push_back(b);
        hit = CGAL::do_intersect(K::Segment_3(pt(ft[0]), pt(ft[1])), U) ||
              CGAL::do_intersect(K::Segment_3(pt(fu[0]), pt(fu[1])), T);
      }
      if (hit) pairs.emplace_back(i, j);
    }
  return pairs;
}

TEST(ExactPredicatesCrossCheck, FindSelfIntersectionsAgreesWithBruteForceCgal) {
  std::mt19937 rng(4);
  std::size_t found = 0;
  for (int trial = 0; trial < 40; ++trial) {
    // Triangles on a lattice, partly with duplicated vertices at the same positions.
    Mesh m;
    const int side = 3 + trial % 3;
    std::uniform_int_distribution<int> cell(0, side - 1), coin(0, 3);
    std::map<std::tuple<int, int, int>, std::uint32_t> index;
    auto vertex = [&]() -> std::uint32_t {
      const std::tuple<int, int, int> key{cell(rng), cell(rng), cell(rng)};
      const Vec3 p(std::get<0>(key), std::get<1>(key), std::get<2>(key));
      auto it = index.find(key);
      if (it != index.end() && coin(rng) != 0) return it->second;
      m.positions.push_back(trial % 2 ? Vec3(1000.0) + p * 0x1p-20 : p);
      const std::uint32_t id = static_cast<std::uint32_t>(m.positions.size() - 1);
      index.try_emplace(key, id);
      return id;
    };
    for (int k = 0; k < 80; ++k) m.triangles.push_back({vertex(), vertex(), vertex()});
    std::size_t count = 0;
    const auto pairs = FindSelfIntersections(m, 1u << 30, &count);
    const auto expected = ReferencePairs(m, {});
    ASSERT_EQ(pairs, expected) << "trial " << trial;
    ASSERT_EQ(count, expected.size());
    found += count;
    std::vector<std::uint8_t> mask(m.triangles.size());
    for (auto& x : mask) x = coin(rng) == 0;
    const auto restricted = FindSelfIntersections(m, mask, 1u << 30, &count);
    ASSERT_EQ(restricted, ReferencePairs(m, mask)) << "trial " << trial << " (masked)";
    // maxPairs truncates the sorted list but the count stays complete.
    const auto first = FindSelfIntersections(m, 3, &count);
    ASSERT_EQ(count, expected.size());
    ASSERT_EQ(first, std::vector(expected.begin(),
                                 expected.begin() + std::min<std::size_t>(3, expected.size())));
  }
  EXPECT_GT(found, 1000u);
}

}  // namespace
}  // namespace coons::kernel
