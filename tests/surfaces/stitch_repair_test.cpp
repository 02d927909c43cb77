// Stitch repair on small networks whose least-squares answers are worked out here by hand, and
// re-measured by the continuity report.

#include "coons/surfaces/stitch_repair.h"

#include <gtest/gtest.h>

#include <cmath>

namespace coons::surfaces {
namespace {

using kernel::Vec3;

BSplineSurface Bicubic(const std::vector<Vec3>& p) {
  auto s = BezierSurface::Create(3, 3, p);
  EXPECT_TRUE(s.ok());
  return s->ToBSpline();
}

// a: the flat patch [0,1]^2 (z = 0); b beyond x = 1 with its inner row at x = 1 + reach,
// lifted by `lift` in z, and its boundary row lifted by `gap` at the two middle points.
std::vector<BSplineSurface> Pair(double reach, double lift, double gap) {
  std::vector<Vec3> a, b;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      a.push_back({i / 3.0, j / 3.0, 0.0});
      Vec3 q(1.0 + i / 3.0, j / 3.0, 0.0);
      if (i == 1) q = {1.0 + reach, j / 3.0, lift};
      if (i == 0 && (j == 1 || j == 2)) q.z = gap;
      b.push_back(q);
    }
  return {Bicubic(a), Bicubic(b)};
}

PatchNetwork Given(std::vector<BSplineSurface> p) {
  auto net =
      PatchNetwork::CreateWithEdges(std::move(p), {{{0, PatchSide::kU1}, {1, PatchSide::kU0}}});
  EXPECT_TRUE(net.ok());
  return *net;
}

ContinuityReport Remeasure(const PatchNetwork& before, const StitchResult& r) {
  auto net = PatchNetwork::CreateWithEdges(r.patches, before.SharedEdges());
  EXPECT_TRUE(net.ok());
  auto report = MeasureContinuity(*net);
  EXPECT_TRUE(report.ok());
  return *report;
}

TEST(Stitch, C0MovesBothBoundaryRowsToTheirMidpoints) {
  const double h = 0.01;
  PatchNetwork net = Given(Pair(1.0 / 3.0, 0.0, h));
  auto r = Stitch(net, {.target = Continuity::kC0});
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  // Only the two lifted points and their partners move, each by h / 2.
  ASSERT_EQ(r->moves.size(), 4u);
  for (const PointMove& m : r->moves) EXPECT_NEAR(m.distance, h / 2, 1e-15);
  EXPECT_NEAR(r->sumSquaredMoves, 4 * (h / 2) * (h / 2), 1e-15);
  EXPECT_LT(r->residual, 1e-15);
  ContinuityReport rep = Remeasure(net, *r);
  EXPECT_LT(rep.edges[0].gap.value, 1e-15);
  EXPECT_GE(rep.edges[0].level, Continuity::kC0);
}

TEST(Stitch, C1IsTheProjectionOntoTheFourPointCondition) {
  // Row j: A1 - A0 + B1 - B0 = r, the condition's unit normal is (1, -1, 1, -1) / 2 on
  // (A1, A0, B1, B0) (orthogonal to C0's A0 - B0), so each of the four points moves |r| / 4,
  // the boundary rows together. Here a's inward step is (-1/3, 0, 0) and b's (0.5, 0, 0.2).
  PatchNetwork net = Given(Pair(0.5, 0.2, 0.0));
  auto r = Stitch(net, {.target = Continuity::kC1});
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  const double rj = glm::length(Vec3(-1.0 / 3.0 + 0.5, 0.0, 0.2));
  ASSERT_EQ(r->moves.size(), 16u);
  for (const PointMove& m : r->moves) EXPECT_NEAR(m.distance, rj / 4, 1e-14);
  EXPECT_LT(r->residual, 1e-14);
  ContinuityReport rep = Remeasure(net, *r);
  EXPECT_EQ(rep.edges[0].level, Continuity::kC1) << rep.edges[0].Verdict();
  EXPECT_LT(rep.edges[0].crossMismatchRelative.value, 1e-12);
}

TEST(Stitch, G1KeepsItsOwnRatioAndMovesLessThanC1) {
  // b's inward step is twice a's and lifted: G1 needs only the lift removed, at k ~ 1/2.
  PatchNetwork net = Given(Pair(2.0 / 3.0, 0.1, 0.0));
  auto g1 = Stitch(net, {.target = Continuity::kG1});
  auto c1 = Stitch(net, {.target = Continuity::kC1});
  ASSERT_TRUE(g1.ok() && c1.ok());
  ASSERT_EQ(g1->ratios.size(), 1u);
  EXPECT_NEAR(g1->ratios[0], 0.5, 0.05);
  EXPECT_LT(g1->sumSquaredMoves, 0.5 * c1->sumSquaredMoves);
  ContinuityReport rep = Remeasure(net, *g1);
  const EdgeContinuity& e = rep.edges[0];
  EXPECT_GE(e.level, Continuity::kG1) << e.Verdict();
  EXPECT_TRUE(e.scaledC1);
  EXPECT_LT(e.angleDegrees.value, 1e-9);
  EXPECT_NEAR(e.bestRatio, g1->ratios[0], 1e-9);
}

TEST(Stitch, AnExactNetworkDoesNotMove) {
  PatchNetwork net = Given(Pair(1.0 / 3.0, 0.0, 0.0));
  for (Continuity c : {Continuity::kC0, Continuity::kG1, Continuity::kC1}) {
    auto r = Stitch(net, {.target = c});
    ASSERT_TRUE(r.ok());
    EXPECT_LT(r->maxMove, 1e-15);
  }
}

TEST(Stitch, CollapsedEdgesStayCollapsedAndBadRequestsAreRefused) {
  // A flat fan of two triangles folded 20 degrees about their shared edge from the apex.
  std::vector<Vec3> a, b;
  const double f = 20.0 * 3.14159265358979323846 / 180.0;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      a.push_back(i / 3.0 * Vec3(1.0, j / 3.0, 0.0));
      b.push_back(i / 3.0 * Vec3(1.0, -j / 3.0 * std::cos(f), -j / 3.0 * std::sin(f)));
    }
  auto net = PatchNetwork::Create({Bicubic(a), Bicubic(b)});
  ASSERT_TRUE(net.ok());
  auto r = Stitch(*net, {.target = Continuity::kG1});
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  for (const BSplineSurface& p : r->patches)
    for (int j = 1; j < 4; ++j)
      EXPECT_LT(glm::distance(p.ControlPoints()[j], p.ControlPoints()[0]), 1e-15);
  ContinuityReport rep = Remeasure(*net, *r);
  EXPECT_LT(rep.edges[0].angleDegrees.value, 1e-9);
  EXPECT_FALSE(Stitch(*net, {.target = Continuity::kNone}).ok());
  auto rational = BSplineSurface::CreateClampedUniform(
      1, 1, 2, 2, {{0, 0, 0}, {0, 1, 0}, {1, 0, 0}, {1, 1, 0}}, {1, 2, 1, 1});
  auto plain = BSplineSurface::CreateClampedUniform(1, 1, 2, 2,
                                                    {{1, 0, 0}, {1, 1, 0}, {2, 0, 0}, {2, 1, 0}});
  auto mixed = PatchNetwork::CreateWithEdges({*rational, *plain},
                                             {{{0, PatchSide::kU1}, {1, PatchSide::kU0}}});
  ASSERT_TRUE(mixed.ok());
  auto refused = Stitch(*mixed);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().message(), "patch 0 edge u1: rational patches are not repaired");
}

}  // namespace
}  // namespace coons::surfaces
