// The exact engine's sliver removal (csg/src/sliver_removal.cpp) on exact meshes with
// triangles thinner than any double resolves: a cap whose apex lies 1e-20 beside its long
// edge, and needles along an edge 1e-20 long.
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "exact_mesh.h"

namespace coons::csg::exact {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;

const K::FT kTiny = K::FT(1) / K::FT(1e20);

// The lowest height of a face of `m` (twice its area over its longest edge), in doubles.
double MinHeight(const SM& m) {
  double lowest = INFINITY;
  for (FaceIndex f : m.faces()) {
    std::vector<K::Point_3> p;
    for (VertexIndex v : CGAL::vertices_around_face(m.halfedge(f), m)) p.push_back(m.point(v));
    const double area2 =
        std::sqrt(CGAL::to_double(CGAL::cross_product(p[1] - p[0], p[2] - p[0]).squared_length()));
    double longest = 0;
    for (int i = 0; i < 3; ++i)
      longest = std::max(longest,
                         std::sqrt(CGAL::to_double(CGAL::squared_distance(p[i], p[(i + 1) % 3]))));
    lowest = std::min(lowest, area2 / longest);
  }
  return lowest;
}

TEST(SliverRemoval, CapFlipsAwayAndTheVolumeStays) {
  // Tetrahedron (a, b, d, e), its top (a, b, d) in z = 0; its side (b, a, e) is split at
  // c = (1, -1e-20, 0), just outside the edge a-b, and the cap (b, a, c) closes the gap in the
  // top's plane.
  SM m;
  const VertexIndex a = m.add_vertex(Point(0, 0, 0)), b = m.add_vertex(Point(2, 0, 0)),
                    d = m.add_vertex(Point(1, 2, 0)), e = m.add_vertex(Point(1, 0.7, -1)),
                    c = m.add_vertex(Point(K::FT(1), -kTiny, K::FT(0)));
  SourceMap src = Sources(m);
  const FaceIndex top = m.add_face(a, b, d), cap = m.add_face(b, a, c);
  for (FaceIndex f : {m.add_face(b, c, e), m.add_face(c, a, e), m.add_face(d, b, e),
                      m.add_face(a, d, e), top, cap})
    ASSERT_NE(f, SM::null_face());
  src[top] = 5;
  src[cap] = 9;
  Planes(m);
  ASSERT_TRUE(CGAL::is_closed(m));
  ASSERT_FALSE(PMP::does_self_intersect(m));
  ASSERT_LT(MinHeight(m), 1e-19);
  const K::FT volume = PMP::volume(m);

  EXPECT_EQ(RemoveSlivers(m, 1e-12), 1u);
  EXPECT_TRUE(CGAL::is_closed(m));
  EXPECT_EQ(m.number_of_faces(), 6u);
  EXPECT_FALSE(PMP::does_self_intersect(m));
  EXPECT_GT(MinHeight(m), 0.1);
  EXPECT_TRUE(PMP::volume(m) == volume);  // the flip stays in the top's plane
  // The cap had no area: both faces that replace it and the top take the top's source.
  std::size_t fives = 0;
  for (FaceIndex f : m.faces()) fives += Sources(m)[f] == 5;
  EXPECT_EQ(fives, 2u);
}

TEST(SliverRemoval, NeedleCollapses) {
  // The same tetrahedron with its apex doubled: e1 and e2 = e1 + (0, 1e-20, 0), joined by
  // two needles (e2, b, e1) and (a, e2, e1).
  SM m;
  const VertexIndex a = m.add_vertex(Point(0, 0, 0)), b = m.add_vertex(Point(2, 0, 0)),
                    d = m.add_vertex(Point(1, 2, 0)), e1 = m.add_vertex(Point(1, 0.7, -1)),
                    e2 = m.add_vertex(Point(K::FT(1), K::FT(0.7) + kTiny, K::FT(-1)));
  for (FaceIndex f : {m.add_face(a, b, d), m.add_face(b, a, e1), m.add_face(d, b, e2),
                      m.add_face(a, d, e2), m.add_face(e2, b, e1), m.add_face(a, e2, e1)})
    ASSERT_NE(f, SM::null_face());
  ASSERT_TRUE(CGAL::is_closed(m));
  ASSERT_FALSE(PMP::does_self_intersect(m));
  ASSERT_LT(MinHeight(m), 1e-19);

  EXPECT_EQ(RemoveSlivers(m, 1e-12), 1u);
  EXPECT_TRUE(CGAL::is_closed(m));
  EXPECT_EQ(m.number_of_faces(), 4u);
  EXPECT_EQ(m.number_of_vertices(), 4u);
  EXPECT_FALSE(PMP::does_self_intersect(m));
  EXPECT_NEAR(CGAL::to_double(PMP::volume(m)), 2.0 / 3.0, 1e-15);
}

TEST(SliverRemoval, HealthyMeshesAndZeroToleranceAreLeftAlone) {
  SM m;
  const VertexIndex a = m.add_vertex(Point(0, 0, 0)), b = m.add_vertex(Point(2, 0, 0)),
                    d = m.add_vertex(Point(1, 2, 0)), e = m.add_vertex(Point(1, 0.7, -1)),
                    c = m.add_vertex(Point(K::FT(1), -kTiny, K::FT(0)));
  for (FaceIndex f : {m.add_face(a, b, d), m.add_face(b, a, c), m.add_face(b, c, e),
                      m.add_face(c, a, e), m.add_face(d, b, e), m.add_face(a, d, e)})
    ASSERT_NE(f, SM::null_face());
  EXPECT_EQ(RemoveSlivers(m, 0.0), 0u);
  EXPECT_EQ(RemoveSlivers(m, 1e-21), 0u);  // thinner than the cap: nothing to do
  EXPECT_EQ(m.number_of_faces(), 6u);
}

}  // namespace
}  // namespace coons::csg::exact
