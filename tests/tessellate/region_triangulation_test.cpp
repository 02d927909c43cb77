#include "coons/tessellate/region_triangulation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

#include "coons/tessellate/shapes.h"

namespace coons::tessellate {
namespace {

using kernel::Outline2;
using kernel::Region2;
using kernel::Vec2;

// Checks a triangulation independently: every triangle counter-clockwise with positive area,
// the areas summing to the region's, each outline edge used once in its direction, and
// every other edge used once in each direction (so the triangles tile the region).
void ExpectTiles(const Region2& r) {
  auto tris = TriangulateRegion(r);
  ASSERT_TRUE(tris.ok()) << tris.error().ToString();
  std::vector<Vec2> pts;
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> boundary;
  for (const Outline2& o : r.outlines) {
    const auto base = static_cast<std::uint32_t>(pts.size());
    for (std::size_t i = 0; i < o.size(); ++i) {
      boundary[{base + static_cast<std::uint32_t>(i),
                base + static_cast<std::uint32_t>((i + 1) % o.size())}] = 1;
      pts.push_back(o[i]);
    }
  }
  double area = 0.0;
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
  for (const kernel::Triangle& t : *tris) {
    const Vec2 a = pts[t[0]], b = pts[t[1]], c = pts[t[2]];
    const double ta = 0.5 * ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
    EXPECT_GT(ta, 0.0);
    area += ta;
    for (int k = 0; k < 3; ++k) ++edges[{t[k], t[(k + 1) % 3]}];
  }
  EXPECT_NEAR(area, kernel::Area(r), 1e-9 * std::fabs(kernel::Area(r)));
  for (const auto& [e, n] : edges) {
    EXPECT_EQ(n, 1) << e.first << "-" << e.second;
    if (!boundary.count(e))
      EXPECT_EQ(edges.count({e.second, e.first}), 1u) << "edge " << e.first << "-" << e.second;
  }
  for (const auto& [e, n] : boundary) EXPECT_EQ(edges.count(e), 1u) << e.first << "-" << e.second;
}

Region2 Shifted(Region2 r, double x, double y) {
  for (Outline2& o : r.outlines)
    for (Vec2& p : o) p += Vec2(x, y);
  return r;
}
void AddHole(Region2& r, Region2 h) {
  for (Outline2 o : h.outlines) {
    std::reverse(o.begin(), o.end());
    r.outlines.push_back(o);
  }
}

TEST(RegionTriangulation, ConvexConcaveAndCollinear) {
  ExpectTiles(SquareRegion({2, 3}, false));
  ExpectTiles(CircleRegion(5, Fragments{64, 12, 2}));
  // A comb: many reflex vertices.
  Outline2 comb{{0, 0}, {10, 0}, {10, 5}};
  for (int i = 9; i >= 0; --i) {
    comb.push_back({i + 0.75, 5});
    comb.push_back({i + 0.5, 1});
    comb.push_back({i + 0.25, 5});
  }
  comb.push_back({0, 5});
  ExpectTiles(Region2{{comb}, true});
  // Collinear vertices along every side.
  Outline2 sq;
  for (int i = 0; i < 4; ++i) sq.push_back({i, 0});
  for (int i = 0; i < 4; ++i) sq.push_back({4, i});
  for (int i = 4; i > 0; --i) sq.push_back({i, 4});
  for (int i = 4; i > 0; --i) sq.push_back({0, i});
  ExpectTiles(Region2{{sq}, true});
}

TEST(RegionTriangulation, HolesIslandsAndSeveralParts) {
  Region2 r = SquareRegion({20, 20}, true);
  AddHole(r, CircleRegion(3, Fragments{12, 12, 2}));
  AddHole(r, Shifted(SquareRegion({2, 2}, true), 6, 6));
  AddHole(r, Shifted(SquareRegion({2, 2}, true), 6, -6));
  AddHole(r, Shifted(SquareRegion({2, 2}, true), -6, 6));
  // Holes one beside the other on the same line, so that bridges must pass between them.
  for (int i = 0; i < 5; ++i) AddHole(r, Shifted(SquareRegion({1, 1}, false), -9 + 1.5 * i, -8));
  // An island inside the circle hole, with its own hole.
  Region2 island = CircleRegion(2, Fragments{10, 12, 2});
  AddHole(island, CircleRegion(1, Fragments{5, 12, 2}));
  for (const Outline2& o : island.outlines) r.outlines.push_back(o);
  // A separate part.
  r.outlines.push_back(Shifted(SquareRegion({3, 3}, false), 30, 0).outlines[0]);
  ExpectTiles(r);
}

TEST(RegionTriangulation, RandomStarsWithHoles) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> radius(3.0, 10.0);
  for (int trial = 0; trial < 20; ++trial) {
    Outline2 star;
    const int n = 8 + trial * 5;
    for (int i = 0; i < n; ++i) {
      const double a = 2 * kernel::kPi * i / n;
      const double rr = radius(rng);
      star.push_back({rr * std::cos(a), rr * std::sin(a)});
    }
    Region2 r{{star}, true};
    AddHole(r, CircleRegion(1.5, Fragments{double(6 + trial), 12, 2}));
    ExpectTiles(r);
  }
}

// The outer boundary with a vertex at (5, 0), a triangular hole touching it there, and a
// second square touching the first at its corner (10, 10) from outside.
Region2 TouchingRegion() {
  Region2 r{{{{0, 0}, {5, 0}, {10, 0}, {10, 10}, {0, 10}}}, true};
  AddHole(r, Region2{{{{5, 0}, {7, 4}, {3, 4}}}, true});
  r.outlines.push_back({{10, 10}, {12, 10}, {12, 12}, {10, 12}});
  return r;
}

TEST(RegionTriangulation, TouchingOutlinesAreJoinedWhereTheyShareAWedge) {
  const Region2 joined = JoinTouchingOutlines(TouchingRegion());
  // The hole joins its outline; the square touching from outside stays apart.
  ASSERT_EQ(joined.outlines.size(), 2u);
  EXPECT_EQ(joined.outlines[0].size() + joined.outlines[1].size(), 12u);
  EXPECT_NEAR(kernel::Area(joined), 100 - 8 + 4, 1e-12);
  ExpectTiles(joined);
  // Untouched regions come back as they are.
  const Region2 plain = SquareRegion({1, 1}, false);
  EXPECT_EQ(JoinTouchingOutlines(plain), plain);
}

TEST(RegionTriangulation, AHoleOutsideEveryOutlineFails) {
  Region2 r{{}, true};
  AddHole(r, SquareRegion({1, 1}, false));
  auto t = TriangulateRegion(r);
  ASSERT_FALSE(t.ok());
  EXPECT_EQ(t.error().code(), ErrorCode::kGeometry);
}

}  // namespace
}  // namespace coons::tessellate
