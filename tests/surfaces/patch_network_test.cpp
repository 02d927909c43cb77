// PatchNetwork's edge topology on small hand-built networks whose answers are known by
// construction.

#include "coons/surfaces/patch_network.h"

#include <gtest/gtest.h>

namespace coons::surfaces {
namespace {

using kernel::Vec3;

// A bilinear patch with corners P(0,0)=a, P(0,1)=b, P(1,0)=c, P(1,1)=d.
BSplineSurface Quad(Vec3 a, Vec3 b, Vec3 c, Vec3 d) {
  auto s = BSplineSurface::CreateClampedUniform(1, 1, 2, 2, {a, b, c, d});
  EXPECT_TRUE(s.ok());
  return *s;
}

TEST(PatchNetwork, FindsASharedEdgeInTheSameOrder) {
  // Patch 0's u1 row is (1,0,0)-(1,1,0); patch 1's u0 row is the same, same order.
  std::vector<BSplineSurface> p = {Quad({0, 0, 0}, {0, 1, 0}, {1, 0, 0}, {1, 1, 0}),
                                   Quad({1, 0, 0}, {1, 1, 0}, {2, 0, 0}, {2, 1, 0})};
  auto net = PatchNetwork::Create(p);
  ASSERT_TRUE(net.ok()) << net.error().ToString();
  ASSERT_EQ(net->SharedEdges().size(), 1u);
  const SharedEdge& e = net->SharedEdges()[0];
  EXPECT_EQ(e.a, (EdgeRef{0, PatchSide::kU1}));
  EXPECT_EQ(e.b, (EdgeRef{1, PatchSide::kU0}));
  EXPECT_FALSE(e.reversed);
  EXPECT_TRUE(e.consistentOrientation);  // both normals +z
  EXPECT_EQ(net->FreeEdges().size(), 6u);
  EXPECT_TRUE(net->CollapsedEdges().empty());
  EXPECT_FALSE(net->IsClosed());
}

TEST(PatchNetwork, ReversedAndFlippedNeighbours) {
  // Patch 1 lists its u0 row backwards: the same edge, reversed. Its normal is then -z, so the
  // orientation is inconsistent.
  std::vector<BSplineSurface> p = {Quad({0, 0, 0}, {0, 1, 0}, {1, 0, 0}, {1, 1, 0}),
                                   Quad({1, 1, 0}, {1, 0, 0}, {2, 1, 0}, {2, 0, 0})};
  auto net = PatchNetwork::Create(p);
  ASSERT_TRUE(net.ok());
  ASSERT_EQ(net->SharedEdges().size(), 1u);
  EXPECT_TRUE(net->SharedEdges()[0].reversed);
  EXPECT_FALSE(net->SharedEdges()[0].consistentOrientation);
  EXPECT_FALSE(net->IsConsistentlyOriented());
  // The reversed mapping: patch 0 at t on u1 is patch 1 at 1 - t on u0.
  const SharedEdge& e = net->SharedEdges()[0];
  for (double t : {0.0, 0.3, 1.0}) {
    kernel::Vec2 ua = EdgeUV(p[0], e.a.side, t),
                 ub = EdgeUV(p[1], e.b.side, OtherEdgeParameter(e, t));
    // 1 - t rounds, so the two evaluations agree to rounding, not bit for bit.
    EXPECT_LT(glm::distance(*p[0].Point(ua.x, ua.y), *p[1].Point(ub.x, ub.y)), 1e-15);
  }
}

TEST(PatchNetwork, ACubeOfSixQuadsIsClosedAndConsistent) {
  // Outward-facing faces of the unit cube; each face's Su x Sv points outward.
  auto q = [](Vec3 o, Vec3 du, Vec3 dv) { return Quad(o, o + dv, o + du, o + du + dv); };
  std::vector<BSplineSurface> p = {
      q({0, 0, 0}, {0, 1, 0}, {1, 0, 0}),  // z = 0, normal (0,1,0)x(1,0,0) = -z
      q({0, 0, 1}, {1, 0, 0}, {0, 1, 0}),  // z = 1, +z
      q({0, 0, 0}, {1, 0, 0}, {0, 0, 1}),  // y = 0, (1,0,0)x(0,0,1) = -y
      q({0, 1, 0}, {0, 0, 1}, {1, 0, 0}),  // y = 1, +y
      q({0, 0, 0}, {0, 0, 1}, {0, 1, 0}),  // x = 0, -x
      q({1, 0, 0}, {0, 1, 0}, {0, 0, 1}),  // x = 1, +x
  };
  auto net = PatchNetwork::Create(p);
  ASSERT_TRUE(net.ok()) << net.error().ToString();
  EXPECT_EQ(net->SharedEdges().size(), 12u);
  EXPECT_TRUE(net->IsClosed());
  EXPECT_TRUE(net->IsConsistentlyOriented());
  // Flip one face: its four edges become inconsistent.
  p[1] = q({0, 0, 1}, {0, 1, 0}, {1, 0, 0});
  auto flipped = PatchNetwork::Create(p);
  ASSERT_TRUE(flipped.ok());
  int bad = 0;
  for (const SharedEdge& e : flipped->SharedEdges()) bad += !e.consistentOrientation;
  EXPECT_EQ(bad, 4);
}

TEST(PatchNetwork, CollapsedEdgesAreNotMatched) {
  // A triangle-like patch whose u0 row is one point, next to its mirror image.
  std::vector<BSplineSurface> p = {Quad({0, 0, 0}, {0, 0, 0}, {1, 0, 0}, {1, 1, 0}),
                                   Quad({0, 0, 0}, {0, 0, 0}, {1, 1, 0}, {0, 1, 0})};
  auto net = PatchNetwork::Create(p);
  ASSERT_TRUE(net.ok()) << net.error().ToString();
  EXPECT_EQ(net->CollapsedEdges().size(), 2u);
  EXPECT_EQ(net->SharedEdges().size(), 1u);  // the diagonal (0,0,0)-(1,1,0)
}

TEST(PatchNetwork, ANearMissIsAnErrorWithTheGap) {
  std::vector<BSplineSurface> p = {Quad({0, 0, 0}, {0, 1, 0}, {1, 0, 0}, {1, 1, 0}),
                                   Quad({1, 0, 1e-9}, {1, 1, 0}, {2, 0, 0}, {2, 1, 0})};
  auto net = PatchNetwork::Create(p);
  ASSERT_FALSE(net.ok());
  EXPECT_EQ(net.error().code(), ErrorCode::kGeometry);
  EXPECT_EQ(net.error().message(),
            "patch 0 edge u1 and patch 1 edge u0 almost match: gap 1e-09, over the match "
            "tolerance 0");
  // With a tolerance the edge is shared and the gap reported.
  auto loose = PatchNetwork::Create(p, {.matchTolerance = 1e-8});
  ASSERT_TRUE(loose.ok());
  ASSERT_EQ(loose->SharedEdges().size(), 1u);
  EXPECT_EQ(loose->SharedEdges()[0].controlGap, 1e-9);
  // Without the near-miss check the two edges are simply free.
  auto open = PatchNetwork::Create(p, {.nearMissRelative = 0});
  ASSERT_TRUE(open.ok());
  EXPECT_TRUE(open->SharedEdges().empty());
}

TEST(PatchNetwork, AnEdgeOfThreePatchesIsNotManifold) {
  std::vector<BSplineSurface> p = {Quad({0, 0, 0}, {0, 1, 0}, {1, 0, 0}, {1, 1, 0}),
                                   Quad({1, 0, 0}, {1, 1, 0}, {2, 0, 0}, {2, 1, 0}),
                                   Quad({1, 0, 0}, {1, 1, 0}, {1, 0, 1}, {1, 1, 1})};
  auto net = PatchNetwork::Create(p);
  ASSERT_FALSE(net.ok());
  EXPECT_NE(net.error().message().find("the network is not 2-manifold"), std::string::npos)
      << net.error().message();
}

TEST(PatchNetwork, RowsWithDifferentKnotsDoNotMatch) {
  // Same end points and control row, but one patch's v knots are not uniform: a different curve.
  auto a = BSplineSurface::Create(
      1, 2, {0, 0, 1, 1}, {0, 0, 0, 0.5, 1, 1, 1}, 2, 4,
      {{0, 0, 0}, {0, 1, 0}, {0, 2, 0}, {0, 3, 0}, {1, 0, 0}, {1, 1, 0}, {1, 2, 0}, {1, 3, 0}});
  auto b = BSplineSurface::Create(
      1, 2, {0, 0, 1, 1}, {0, 0, 0, 0.25, 1, 1, 1}, 2, 4,
      {{1, 0, 0}, {1, 1, 0}, {1, 2, 0}, {1, 3, 0}, {2, 0, 0}, {2, 1, 0}, {2, 2, 0}, {2, 3, 0}});
  ASSERT_TRUE(a.ok() && b.ok());
  auto net = PatchNetwork::Create({*a, *b}, {.nearMissRelative = 0});
  ASSERT_TRUE(net.ok());
  EXPECT_TRUE(net->SharedEdges().empty());
}

TEST(PatchNetwork, GivenEdgesAreMeasuredAndChecked) {
  std::vector<BSplineSurface> p = {Quad({0, 0, 0}, {0, 1, 0}, {1, 0, 0}, {1, 1, 0}),
                                   Quad({1, 0, 0.5}, {1, 1, 0}, {2, 0, 0}, {2, 1, 0})};
  auto net = PatchNetwork::CreateWithEdges(p, {{{0, PatchSide::kU1}, {1, PatchSide::kU0}}});
  ASSERT_TRUE(net.ok()) << net.error().ToString();
  EXPECT_EQ(net->SharedEdges()[0].controlGap, 0.5);
  EXPECT_EQ(net->FreeEdges().size(), 6u);
  auto twice = PatchNetwork::CreateWithEdges(
      p, {{{0, PatchSide::kU1}, {1, PatchSide::kU0}}, {{0, PatchSide::kU1}, {1, PatchSide::kV0}}});
  ASSERT_FALSE(twice.ok());
  EXPECT_EQ(twice.error().message(), "shared edge 1: patch 0 edge u1 is listed twice");
  auto bad = PatchNetwork::CreateWithEdges(p, {{{0, PatchSide::kU1}, {7, PatchSide::kU0}}});
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().message(), "shared edge 0: patch index 7 outside [0, 1]");
}

TEST(PatchNetwork, AGridInOnePlaneHasTheGridsCounts) {
  // n x n unit quads in the plane x = 0 (every edge midpoint has the same x): 2 n (n - 1)
  // interior edges shared, 4 n on the border free.
  const int n = 60;
  std::vector<BSplineSurface> p;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      p.push_back(Quad({0, double(i), double(j)}, {0, double(i), j + 1.0}, {0, i + 1.0, double(j)},
                       {0, i + 1.0, j + 1.0}));
  auto net = PatchNetwork::Create(p);
  ASSERT_TRUE(net.ok()) << net.error().ToString();
  EXPECT_EQ(net->SharedEdges().size(), size_t(2 * n * (n - 1)));
  EXPECT_EQ(net->FreeEdges().size(), size_t(4 * n));
  EXPECT_TRUE(net->IsConsistentlyOriented());
}

TEST(PatchNetwork, EdgeControlPointsRunAlongTheEdgeParameter) {
  BSplineSurface s = Quad({0, 0, 0}, {0, 1, 0}, {1, 0, 0}, {1, 1, 0});
  EXPECT_EQ(EdgeControlPoints(s, PatchSide::kU0), (std::vector<Vec3>{{0, 0, 0}, {0, 1, 0}}));
  EXPECT_EQ(EdgeControlPoints(s, PatchSide::kV1), (std::vector<Vec3>{{0, 1, 0}, {1, 1, 0}}));
  EXPECT_EQ(EdgeUV(s, PatchSide::kV1, 0.25), kernel::Vec2(0.25, 1.0));
  EXPECT_EQ(EdgeUV(s, PatchSide::kU1, 0.75), kernel::Vec2(1.0, 0.75));
}

}  // namespace
}  // namespace coons::surfaces
