// The continuity report and stitch repair on the teapot family (../shared/data/teapot). The
// expectations are derived here, independently of the library: the kink angle from this file's
// own Bernstein evaluation of the patches (the angle between S_u x S_v normals, which are
// consistently oriented in all four files), the constant-ratio collinearity of the
// cross-boundary control points, and the teacup's crease ring from the data README's geometry.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "coons/io/bpt_format.h"
#include "coons/surfaces/continuity_report.h"
#include "coons/surfaces/stitch_repair.h"

namespace coons::io {
namespace {

using kernel::Vec3;
using surfaces::Continuity;
using surfaces::PatchNetwork;
using surfaces::PatchSide;
using surfaces::SharedEdge;

std::string TeapotPath(const std::string& file) {
  return std::string(COONS_SHARED_DIR) + "/data/teapot/" + file;
}

// Own evaluation of a bicubic Bezier patch: S_u x S_v at (u, v).
Vec3 BezierNormal(const std::vector<Vec3>& p, double u, double v) {
  auto b = [](double t, double out[4], double d[4]) {
    const double s = 1 - t;
    out[0] = s * s * s, out[1] = 3 * t * s * s, out[2] = 3 * t * t * s, out[3] = t * t * t;
    d[0] = -3 * s * s, d[1] = 3 * s * s - 6 * t * s, d[2] = 6 * t * s - 3 * t * t, d[3] = 3 * t * t;
  };
  double bu[4], du[4], bv[4], dv[4];
  b(u, bu, du);
  b(v, bv, dv);
  Vec3 su(0.0), sv(0.0);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      su += du[i] * bv[j] * p[i * 4 + j], sv += bu[i] * dv[j] * p[i * 4 + j];
  return glm::cross(su, sv);
}

Vec3 EdgeParamToUV(PatchSide side, double t) {
  switch (side) {
    case PatchSide::kU0:
      return {0, t, 0};
    case PatchSide::kU1:
      return {1, t, 0};
    case PatchSide::kV0:
      return {t, 0, 0};
    case PatchSide::kV1:
      return {t, 1, 0};
  }
  return {};
}

// The largest angle between the two sides' normals over 257 points of the edge, in degrees,
// skipping points where a normal vanishes (a pole).
double IndependentMaxAngle(const std::vector<surfaces::BezierSurface>& p, const SharedEdge& e) {
  double worst = 0.0;
  for (int k = 0; k <= 256; ++k) {
    const double t = k / 256.0, tb = e.reversed ? 1 - t : t;
    const Vec3 ua = EdgeParamToUV(e.a.side, t), ub = EdgeParamToUV(e.b.side, tb);
    const Vec3 na = BezierNormal(p[e.a.patch].ControlPoints(), ua.x, ua.y);
    const Vec3 nb = BezierNormal(p[e.b.patch].ControlPoints(), ub.x, ub.y);
    if (glm::length(na) < 1e-12 || glm::length(nb) < 1e-12) continue;
    worst = std::max(worst, std::atan2(glm::length(glm::cross(na, nb)), glm::dot(na, nb)) * 180 /
                                3.14159265358979323846);
  }
  return worst;
}

struct Loaded {
  std::vector<surfaces::BezierSurface> patches;
  std::optional<PatchNetwork> net;
  std::optional<surfaces::ContinuityReport> report;
};

Loaded Load(const std::string& file) {
  Loaded l;
  auto p = ReadBpt(TeapotPath(file));
  EXPECT_TRUE(p.ok()) << p.error().ToString();
  l.patches = *p;
  auto net = PatchNetwork::FromBezier(l.patches);
  EXPECT_TRUE(net.ok()) << net.error().ToString();
  l.net = *net;
  auto r = surfaces::MeasureContinuity(*net);
  EXPECT_TRUE(r.ok()) << r.error().ToString();
  l.report = *r;
  return l;
}

#define SKIP_WITHOUT(file) \
  if (!std::filesystem::exists(TeapotPath(file))) GTEST_SKIP() << TeapotPath(file) << " is absent"

// The report's angle is a refined maximum, so at least the sampled one and close to it.
void ExpectAnglesAgree(const Loaded& l) {
  for (const surfaces::EdgeContinuity& e : l.report->edges) {
    const double mine = IndependentMaxAngle(l.patches, e.edge);
    EXPECT_GE(e.angleDegrees.value, mine - 1e-9) << e.edge.a.ToString();
    EXPECT_LE(e.angleDegrees.value, mine * 1.01 + 1e-9) << e.edge.a.ToString();
  }
}

// Edges whose independent angle is over `degrees`, as "a/b" names.
std::set<std::string> KinkedOver(const Loaded& l, double degrees) {
  std::set<std::string> out;
  for (const SharedEdge& e : l.net->SharedEdges())
    if (IndependentMaxAngle(l.patches, e) > degrees)
      out.insert(e.a.ToString() + " / " + e.b.ToString());
  return out;
}
std::set<std::string> BelowG1(const Loaded& l) {
  std::set<std::string> out;
  for (const surfaces::EdgeContinuity& e : l.report->edges)
    if (e.level < Continuity::kG1) out.insert(e.edge.a.ToString() + " / " + e.edge.b.ToString());
  return out;
}

TEST(TeapotContinuity, Teapot32IsG1EverywhereWithCollinearConstantRatioRows) {
  SKIP_WITHOUT("teapot32.bpt");
  Loaded l = Load("teapot32.bpt");
  ExpectAnglesAgree(l);
  EXPECT_TRUE(KinkedOver(l, 1e-9).empty());
  for (const surfaces::EdgeContinuity& e : l.report->edges) {
    EXPECT_LT(e.angleDegrees.value, 1e-9) << e.edge.a.ToString();
    EXPECT_GE(e.level, Continuity::kG1) << e.edge.a.ToString();
    // The control points beside the edge: A1_j - A0_j = -k (B1_j - B0_j) for one k, checked
    // on the points, implies C1 after a linear reparametrization.
    auto rows = [&](const surfaces::EdgeRef& r, int depth) {
      std::vector<Vec3> out;
      const auto& p = l.patches[r.patch].ControlPoints();
      for (int m = 0; m < 4; ++m) {
        const int d = r.side == PatchSide::kU0 || r.side == PatchSide::kV0 ? depth : 3 - depth;
        const bool row = r.side == PatchSide::kU0 || r.side == PatchSide::kU1;
        out.push_back(row ? p[d * 4 + m] : p[m * 4 + d]);
      }
      return out;
    };
    std::vector<Vec3> a0 = rows(e.edge.a, 0), a1 = rows(e.edge.a, 1);
    std::vector<Vec3> b0 = rows(e.edge.b, 0), b1 = rows(e.edge.b, 1);
    if (e.edge.reversed) std::reverse(b0.begin(), b0.end()), std::reverse(b1.begin(), b1.end());
    std::optional<double> k;
    bool constant = true;
    for (int m = 0; m < 4; ++m) {
      const Vec3 da = a1[m] - a0[m], db = b1[m] - b0[m];
      if (glm::length(db) == 0 && glm::length(da) == 0) continue;  // the collapsed apex
      constant &= glm::length(glm::cross(da, db)) <= 1e-12 * glm::length(da) * glm::length(db);
      const double km = glm::length(da) / glm::length(db);
      if (!k) k = km;
      constant &= std::abs(km - *k) <= 1e-9 * *k;
    }
    ASSERT_TRUE(constant) << e.edge.a.ToString();
    EXPECT_TRUE(e.scaledC1 || e.level == Continuity::kC1) << e.Verdict();
    EXPECT_NEAR(e.bestRatio, *k, 1e-9);
  }
}

TEST(TeapotContinuity, Teapot28KinksOnlyByItsRounding) {
  // teapot28 is teapot32 / 3.525 rounded to 6 digits: the kinks are the rounding, the
  // largest on the spout-to-tip edges.
  SKIP_WITHOUT("teapot28.bpt");
  Loaded l = Load("teapot28.bpt");
  ExpectAnglesAgree(l);
  EXPECT_TRUE(KinkedOver(l, 0.0015).empty());
  const std::set<std::string> over = KinkedOver(l, 1e-3);
  EXPECT_EQ(over, (std::set<std::string>{"patch 16 edge u1 / patch 18 edge u0",
                                         "patch 17 edge u1 / patch 19 edge u0"}));
  EXPECT_EQ(BelowG1(l), over);
  for (const auto& e : l.report->edges) EXPECT_EQ(e.gap.value, 0.0);
}

TEST(TeapotContinuity, TeaspoonVerdictsFollowTheMeasuredKinks) {
  SKIP_WITHOUT("teaspoon.bpt");
  Loaded l = Load("teaspoon.bpt");
  ExpectAnglesAgree(l);
  // The teaspoon is not G1: some seams kink by up to a few hundredths of a degree; exactly
  // those are flagged, none is over 0.1 degree.
  EXPECT_TRUE(KinkedOver(l, 0.1).empty());
  EXPECT_FALSE(KinkedOver(l, 1e-3).empty());
  EXPECT_EQ(BelowG1(l), KinkedOver(l, 1e-3));
}

TEST(TeapotContinuity, TheTeacupCreaseRingIsExactlyTheWallToSaucerEdges) {
  SKIP_WITHOUT("teacup.bpt");
  Loaded l = Load("teacup.bpt");
  ExpectAnglesAgree(l);
  // The README: the cup's outer wall (patches 4-7) ends in the row y = 0.0454545 that is the
  // saucer top's (14-17) inner row. Find those edges from the control points.
  std::set<std::string> ring;
  for (const SharedEdge& e : l.net->SharedEdges()) {
    const bool wall = e.a.patch >= 4 && e.a.patch <= 7, saucer = e.b.patch >= 14 && e.b.patch <= 17;
    bool onRow = true;
    for (const Vec3& q : surfaces::EdgeControlPoints(l.net->Patches()[e.a.patch], e.a.side))
      onRow &= q.y == 0.0454545;
    if (wall && saucer && onRow) ring.insert(e.a.ToString() + " / " + e.b.ToString());
  }
  ASSERT_EQ(ring.size(), 4u);
  EXPECT_EQ(BelowG1(l), ring);
  EXPECT_EQ(KinkedOver(l, 1e-3), ring);
  for (const surfaces::EdgeContinuity& e : l.report->edges) {
    if (!ring.count(e.edge.a.ToString() + " / " + e.edge.b.ToString())) continue;
    EXPECT_EQ(e.level, Continuity::kC0);
    // A groove whose sides open at ~59 degrees: the normals turn by 180 - 59.
    EXPECT_NEAR(180.0 - e.angleDegrees.value, 59.0, 1.0) << e.angleDegrees.value;
  }
}

TEST(TeapotStitch, G1RepairLeavesExactDataAndFixesRounding) {
  SKIP_WITHOUT("teapot32.bpt");
  SKIP_WITHOUT("teapot28.bpt");
  // teapot32 already meets the constant-ratio conditions with one ratio per seam line, so
  // nothing moves; teapot28's kinks are its 6-digit rounding (half a unit in the 6th digit,
  // <= 5e-7 here), so the repair moves points by about that much.
  Loaded exact = Load("teapot32.bpt");
  auto r32 = surfaces::Stitch(*exact.net, {.target = Continuity::kG1});
  ASSERT_TRUE(r32.ok());
  EXPECT_EQ(r32->maxMove, 0.0);
  Loaded rounded = Load("teapot28.bpt");
  auto r28 = surfaces::Stitch(*rounded.net, {.target = Continuity::kG1});
  ASSERT_TRUE(r28.ok());
  EXPECT_GT(r28->maxMove, 0.0);
  EXPECT_LT(r28->maxMove, 2e-6);
}

// Moves every control point by a deterministic pseudo-random offset of up to `size`.
std::vector<surfaces::BSplineSurface> Perturbed(const std::vector<surfaces::BezierSurface>& in,
                                                double size) {
  std::uint64_t state = 12345;
  auto next = [&]() {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state >> 11) / static_cast<double>(1ull << 53) * 2 - 1;
  };
  std::vector<surfaces::BSplineSurface> out;
  for (const auto& p : in) {
    std::vector<Vec3> q = p.ControlPoints();
    for (Vec3& v : q) v += size * Vec3(next(), next(), next());
    out.push_back(surfaces::BezierSurface::Create(3, 3, q)->ToBSpline());
  }
  return out;
}

TEST(TeapotStitch, PerturbedTeapotsAreRepairedToTheRequestedContinuity) {
  for (const char* file : {"teapot32.bpt", "teapot28.bpt", "teacup.bpt"}) {
    SKIP_WITHOUT(file);
    Loaded l = Load(file);
    const double diag = l.net->ControlBox().Diagonal(), size = 1e-5 * diag;
    auto net = PatchNetwork::Create(Perturbed(l.patches, size), {.matchTolerance = 8 * size});
    ASSERT_TRUE(net.ok()) << net.error().ToString();
    ASSERT_EQ(net->SharedEdges().size(), l.net->SharedEdges().size()) << file;
    ASSERT_EQ(net->CollapsedEdges().size(), l.net->CollapsedEdges().size()) << file;
    for (Continuity target : {Continuity::kC0, Continuity::kG1, Continuity::kC1}) {
      auto r = surfaces::Stitch(*net, {.target = target});
      ASSERT_TRUE(r.ok()) << r.error().ToString();
      EXPECT_LT(r->residual, 1e-12 * diag) << file;
      // C1 rescales the cross rows to ratio 1, and the teacup's crease needs a large move.
      if (target == Continuity::kC0 ||
          (target == Continuity::kG1 && l.report->Count(Continuity::kC0) == 0)) {
        EXPECT_LT(r->maxMove, 10 * size) << file;
      }
      auto again = PatchNetwork::CreateWithEdges(r->patches, net->SharedEdges());
      ASSERT_TRUE(again.ok());
      auto rep = surfaces::MeasureContinuity(*again);
      ASSERT_TRUE(rep.ok());
      for (const surfaces::EdgeContinuity& e : rep->edges)
        EXPECT_GE(e.level, target) << file << " " << e.edge.a.ToString() << ": " << e.Verdict()
                                   << " angle " << e.angleDegrees.value;
      // Collapsed rows were constrained to stay one point.
      for (const surfaces::EdgeRef& c : net->CollapsedEdges()) {
        std::vector<Vec3> row = surfaces::EdgeControlPoints(r->patches[c.patch], c.side);
        for (const Vec3& q : row) EXPECT_LT(glm::distance(q, row[0]), 1e-12 * diag);
      }
    }
  }
}

}  // namespace
}  // namespace coons::io

namespace coons::io {
namespace {

// Mutated teacup files: every reader, network, report and repair result is a value or an error,
// and no reported number is NaN.
TEST(TeapotFuzz, MutatedFilesGiveAValueOrAnError) {
  SKIP_WITHOUT("teacup.bpt");
  std::ifstream in(TeapotPath("teacup.bpt"));
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string original = ss.str();
  std::uint64_t state = 99;
  auto next = [&](std::uint64_t n) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return (state >> 33) % n;
  };
  const char* extremes[] = {
      "1e308", "-1e308",   "1e-320", "0", "1e154", "nan", "inf", "-0", "99999999999999999999",
      "3",     "0.0454545"};
  int parsed = 0;
  for (int round = 0; round < 150; ++round) {
    std::string text = original;
    for (int m = 0; m < 3; ++m) {
      const size_t at = next(text.size());
      const size_t end = text.find_first_of(" \n", at);
      const size_t start = text.find_last_of(" \n", at);
      if (end == std::string::npos || start == std::string::npos || start >= end) continue;
      switch (next(8)) {
        default:  // a number replaced by an extreme
          text.replace(start + 1, end - start - 1, extremes[next(std::size(extremes))]);
          break;
        case 0:  // a token deleted
          text.erase(start + 1, end - start - 1);
          break;
        case 1:  // a line duplicated
          text.insert(text.find('\n', at) + 1, text.substr(start + 1, text.find('\n', at) - start));
      }
    }
    auto patches = ParseBpt(text, "fuzz.bpt");
    if (!patches.ok()) continue;
    ++parsed;
    auto net = PatchNetwork::FromBezier(*patches, {.matchTolerance = 1e-6});
    if (!net.ok()) continue;
    auto report = surfaces::MeasureContinuity(*net);
    if (report.ok()) {
      for (const auto& e : report->edges)
        for (double v : {e.gap.value, e.angleDegrees.value, e.crossMismatch.value,
                         e.crossMismatchRelative.value, e.ratioMin, e.ratioMax, e.bestRatio,
                         e.scaledMismatchRelative.value, e.curvatureRelative.value})
          EXPECT_FALSE(std::isnan(v)) << "round " << round << " " << e.edge.a.ToString();
    }
    auto stitched = surfaces::Stitch(*net);
    if (stitched.ok()) {
      EXPECT_FALSE(std::isnan(stitched->residual)) << "round " << round;
    }
  }
  EXPECT_GT(parsed, 30);
}

}  // namespace
}  // namespace coons::io
