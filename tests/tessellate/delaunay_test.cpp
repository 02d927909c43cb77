// Delaunay triangulation: validity (orientation, Euler count, coverage), the empty-circle
// property checked exactly, degenerate sets, and CGAL's triangulation as a peer.
#include "coons/tessellate/delaunay.h"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>
#include <set>

#include "coons/kernel/predicates.h"

namespace coons::tessellate {
namespace {

using kernel::Sign;
using kernel::Vec2;

// Every edge of a valid triangulation of the hull: interior edges in two triangles (once
// each way), hull edges in one; every triangle counter-clockwise; every distinct point used;
// the local empty-circle test across every interior edge (which implies the global one).
void ExpectDelaunay(const std::vector<Vec2>& pts, const Triangulation2& t) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> opposite;
  std::set<std::uint32_t> used;
  for (const auto& tri : t.triangles) {
    ASSERT_EQ(kernel::Orient2d(pts[tri[0]], pts[tri[1]], pts[tri[2]]), Sign::kPositive);
    for (int i = 0; i < 3; ++i) {
      const auto key = std::make_pair(tri[(i + 1) % 3], tri[(i + 2) % 3]);
      ASSERT_TRUE(opposite.emplace(key, tri[i]).second) << "directed edge used twice";
      used.insert(tri[i]);
    }
  }
  std::size_t hullEdges = 0;
  for (const auto& [edge, apex] : opposite) {
    auto back = opposite.find({edge.second, edge.first});
    if (back == opposite.end()) {
      ++hullEdges;
      continue;
    }
    ASSERT_NE(kernel::InCircle(pts[edge.first], pts[edge.second], pts[apex], pts[back->second]),
              Sign::kPositive)
        << "edge " << edge.first << "-" << edge.second << " is not locally Delaunay";
  }
  EXPECT_EQ(hullEdges, t.hull.size());
  for (std::uint32_t i = 0; i < pts.size(); ++i)
    if (t.representative[i] == i) {
      EXPECT_TRUE(used.count(i)) << "point " << i << " is not a vertex";
    } else {
      EXPECT_EQ(pts[t.representative[i]], pts[i]);
    }
  // Euler on the disc with h hull vertices: 2n - 2 - h triangles.
  EXPECT_EQ(t.triangles.size(), 2 * used.size() - 2 - t.hull.size());
}

std::vector<Vec2> RandomPoints(std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Vec2> pts(n);
  for (Vec2& p : pts) p = {u(rng), u(rng)};
  return pts;
}

TEST(Delaunay, RandomPointsAreDelaunay) {
  const auto pts = RandomPoints(20000, 7);
  auto t = Delaunay(pts);
  ASSERT_TRUE(t.ok()) << t.error().ToString();
  ExpectDelaunay(pts, *t);
}

TEST(Delaunay, SameTrianglesAsCgalOnRandomPoints) {
  // Random doubles are in general position (no four cocircular), so the triangulation is
  // unique and both must produce it.
  const auto pts = RandomPoints(5000, 11);
  auto t = Delaunay(pts);
  ASSERT_TRUE(t.ok());
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using DT = CGAL::Delaunay_triangulation_2<K>;
  DT dt;
  std::map<std::pair<double, double>, std::uint32_t> index;
  for (std::uint32_t i = 0; i < pts.size(); ++i) {
    dt.insert(K::Point_2(pts[i].x, pts[i].y));
    index[{pts[i].x, pts[i].y}] = i;
  }
  auto canonical = [](std::array<std::uint32_t, 3> a) {
    std::rotate(a.begin(), std::min_element(a.begin(), a.end()), a.end());
    return a;
  };
  std::set<std::array<std::uint32_t, 3>> mine, theirs;
  for (const auto& tri : t->triangles) mine.insert(canonical(tri));
  for (auto f = dt.finite_faces_begin(); f != dt.finite_faces_end(); ++f) {
    std::array<std::uint32_t, 3> tri;
    for (int i = 0; i < 3; ++i) {
      const auto& p = f->vertex(i)->point();
      tri[i] = index.at({p.x(), p.y()});
    }
    theirs.insert(canonical(tri));
  }
  EXPECT_EQ(mine, theirs);
}

TEST(Delaunay, CocircularGridWithCollinearHull) {
  std::vector<Vec2> pts;
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 30; ++j) pts.push_back({i * 0.5, j * 0.25});
  auto t = Delaunay(pts);
  ASSERT_TRUE(t.ok());
  ExpectDelaunay(pts, *t);
  EXPECT_EQ(t->triangles.size(), 2u * 39 * 29);   // every grid cell in two triangles
  EXPECT_EQ(t->hull.size(), 2u * (40 + 30) - 4);  // every boundary point is on the hull
}

TEST(Delaunay, PointsOnACircleAndItsCentre) {
  // 64 cocircular points: any fan is Delaunay; with the centre, the triangulation is unique.
  std::vector<Vec2> pts;
  for (int i = 0; i < 64; ++i)
    pts.push_back({kernel::CosDegrees(i * 360.0 / 64), kernel::SinDegrees(i * 360.0 / 64)});
  auto ring = Delaunay(pts);
  ASSERT_TRUE(ring.ok());
  ExpectDelaunay(pts, *ring);
  EXPECT_EQ(ring->triangles.size(), 62u);
  pts.push_back({0, 0});
  auto wheel = Delaunay(pts);
  ASSERT_TRUE(wheel.ok());
  ExpectDelaunay(pts, *wheel);
  EXPECT_EQ(wheel->triangles.size(), 64u);
}

TEST(Delaunay, DuplicatesStandForOnePoint) {
  auto pts = RandomPoints(500, 3);
  const std::size_t n = pts.size();
  for (std::size_t i = 0; i < n; i += 5) pts.push_back(pts[i]);
  pts.push_back(pts[0]);
  auto t = Delaunay(pts);
  ASSERT_TRUE(t.ok());
  ExpectDelaunay(pts, *t);
  std::size_t distinct = 0;
  for (std::uint32_t i = 0; i < pts.size(); ++i) distinct += t->representative[i] == i;
  EXPECT_EQ(distinct, n);
}

TEST(Delaunay, DegenerateLatticeSets) {
  // Points drawn from a 7 x 7 lattice: duplicates, collinear runs and cocircular quadruples
  // everywhere, in many orders.
  for (unsigned seed = 0; seed < 40; ++seed) {
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> u(0, 6);
    std::vector<Vec2> pts(5 + seed * 7);
    for (Vec2& p : pts) p = {u(rng) * 0.1, u(rng) * 0.3};
    auto t = Delaunay(pts);
    ASSERT_TRUE(t.ok());
    SCOPED_TRACE(seed);
    if (!t->triangles.empty()) ExpectDelaunay(pts, *t);
  }
}

TEST(Delaunay, CollinearAndTinyInputs) {
  auto empty = Delaunay(std::vector<Vec2>{});
  ASSERT_TRUE(empty.ok());
  EXPECT_TRUE(empty->triangles.empty());
  const std::vector<Vec2> line{{2, 2}, {0, 0}, {3, 3}, {1, 1}, {0, 0}};
  auto t = Delaunay(line);
  ASSERT_TRUE(t.ok());
  EXPECT_TRUE(t->triangles.empty());
  const std::vector<std::uint32_t> hull{1, 3, 0, 2};  // along the line, the duplicate left out
  EXPECT_EQ(t->hull, hull);
  EXPECT_EQ(t->representative[4], 1u);
  auto tri = Delaunay(std::vector<Vec2>{{0, 0}, {1, 0}, {0, 1}, {1, 0}});
  ASSERT_TRUE(tri.ok());
  EXPECT_EQ(tri->triangles.size(), 1u);
}

TEST(Delaunay, PointsOnHullEdgesAndOutsideCollinear) {
  // Points inserted on the hull's edges and beyond its corners along the edge lines.
  std::vector<Vec2> pts{{0, 0}, {4, 0}, {0, 4}, {2, 0}, {6, 0}, {-2, 0}, {0, 2}, {0, 8}, {2, 2}};
  auto t = Delaunay(pts);
  ASSERT_TRUE(t.ok());
  ExpectDelaunay(pts, *t);
}

TEST(Delaunay, FarFromTheOriginAndTinyCoordinates) {
  // The exact fallbacks: expansions do not reach 1e250 or 1e-250; big integers do.
  for (double scale : {1e250, 1e-250, 1.0}) {
    std::vector<Vec2> pts;
    for (int i = 0; i < 12; ++i)
      for (int j = 0; j < 12; ++j) pts.push_back(scale * Vec2(i, j));
    auto t = Delaunay(pts);
    ASSERT_TRUE(t.ok());
    ExpectDelaunay(pts, *t);
    EXPECT_EQ(t->triangles.size(), 2u * 11 * 11) << scale;
  }
}

TEST(Delaunay, NonFinitePointIsNamed) {
  auto t = Delaunay(std::vector<Vec2>{{0, 0}, {1, 0}, {0, NAN}});
  ASSERT_FALSE(t.ok());
  EXPECT_EQ(t.error().code(), ErrorCode::kInvalidArgument);
  EXPECT_EQ(t.error().message(), "Delaunay point 2 is not finite");
}

TEST(InCircle, SignsOfTheLiftedDeterminant) {
  const Vec2 a{0, 0}, b{1, 0}, c{0, 1};
  EXPECT_EQ(kernel::InCircle(a, b, c, {0.5, 0.5}), Sign::kPositive);
  EXPECT_EQ(kernel::InCircle(a, b, c, {1, 1}), Sign::kZero);
  EXPECT_EQ(kernel::InCircle(a, b, c, {2, 2}), Sign::kNegative);
  EXPECT_EQ(kernel::InCircle(a, c, b, {0.5, 0.5}), Sign::kNegative);  // clockwise flips it
  // One ulp outside/inside the unit circle through (1,0), (0,1), (-1,0): exact signs where
  // the floating-point filter cannot decide.
  const Vec2 p{1, 0}, q{0, 1}, r{-1, 0};
  EXPECT_EQ(kernel::InCircle(p, q, r, {0, -1}), Sign::kZero);
  EXPECT_EQ(kernel::InCircle(p, q, r, {0, std::nextafter(-1.0, 0.0)}), Sign::kPositive);
  EXPECT_EQ(kernel::InCircle(p, q, r, {0, std::nextafter(-1.0, -2.0)}), Sign::kNegative);
  const double big = 1e280;
  EXPECT_EQ(kernel::InCircle(big * p, big * q, big * r, {0, -big}), Sign::kZero);
  EXPECT_EQ(kernel::InCircle(big * p, big * q, big * r, {0, std::nextafter(-big, 0.0)}),
            Sign::kPositive);
}

}  // namespace
}  // namespace coons::tessellate
