// Progress reports (coons/csg/progress.h): inside one long boolean, monotone, and without
// effect on the result.
#include "coons/csg/progress.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "coons/csg/boolean_engine.h"
#include "coons/csg/evaluate.h"
#include "coons/kernel/mesh_measures.h"
#include "coons/tessellate/primitives.h"
#include "menger_sponge.h"

namespace coons::csg {
namespace {

// A copy of a report (its views die with the callback).
struct Report {
  double fraction;
  std::string task;
  std::size_t done, total;
  std::string phase;
  std::size_t step, steps;
  std::vector<std::string> nodePath;
};

ProgressCallback Recorder(std::vector<Report>& out) {
  return [&out](const Progress& p) {
    out.push_back({p.fraction, std::string(p.task), p.done, p.total, std::string(p.phase), p.step,
                   p.steps, std::vector<std::string>(p.nodePath.begin(), p.nodePath.end())});
  };
}

void ExpectMonotoneToOne(const std::vector<Report>& reports) {
  ASSERT_FALSE(reports.empty());
  double last = 0.0;
  for (const Report& r : reports) {
    EXPECT_GE(r.fraction, last);
    EXPECT_LE(r.fraction, 1.0);
    last = r.fraction;
  }
  EXPECT_EQ(reports.back().fraction, 1.0);
}

void ExpectSameMesh(const kernel::Mesh& a, const kernel::Mesh& b) {
  ASSERT_EQ(a.positions.size(), b.positions.size());
  ASSERT_EQ(a.triangles.size(), b.triangles.size());
  for (std::size_t i = 0; i < a.positions.size(); ++i) ASSERT_EQ(a.positions[i], b.positions[i]);
  for (std::size_t t = 0; t < a.triangles.size(); ++t) {
    ASSERT_EQ(a.triangles[t], b.triangles[t]);
    ASSERT_EQ(a.SourceId(t), b.SourceId(t));
  }
}

TEST(Progress, OneBigBooleanReportsPhasesAndPairwiseSteps) {
  // Level 2: the cube minus 3 + 27 = 30 bars, one difference node, one engine call. The
  // engine unions the 30 bars pairwise (29 unions: each joins two solids into one), then
  // subtracts that union from the cube.
  const NodePtr sponge = test::MengerSponge(2);
  const std::size_t steps = 1 + 1 + 30 * 2;  // difference, cube, 30 translate + cube
  std::vector<Report> reports;
  EvaluateOptions opts;
  opts.progress = Recorder(reports);
  auto model = Evaluate(sponge, opts);
  ASSERT_TRUE(model.ok()) << model.error().ToString();
  EXPECT_NEAR(kernel::SignedVolume(model->mesh), std::pow(20.0 / 27.0, 2), 1e-12);
  ExpectMonotoneToOne(reports);

  // Reports made while the difference itself ran: every other node is done.
  std::vector<Report> inside;
  for (const Report& r : reports) {
    EXPECT_EQ(r.steps, steps);
    if (r.step == steps - 1 && !r.task.empty() && r.task != "rounding") inside.push_back(r);
  }
  ASSERT_GE(inside.size(), 30u);  // at least one per pairwise boolean
  std::set<std::string> phases;
  std::set<double> fractions;
  std::size_t lastUnion = 0;
  bool differenceDone = false;
  for (const Report& r : inside) {
    phases.insert(r.phase);
    fractions.insert(r.fraction);
    EXPECT_EQ(r.nodePath, std::vector<std::string>{"difference"});
    if (r.task == "subtrahend union") {
      EXPECT_EQ(r.total, 29u);
      EXPECT_FALSE(differenceDone);
      EXPECT_GE(r.done, lastUnion);  // counts never go back
      lastUnion = r.done;
    } else {
      ASSERT_EQ(r.task, "difference");
      EXPECT_EQ(r.total, 1u);
      EXPECT_EQ(lastUnion, 29u);  // the difference comes after all the unions
      differenceDone |= r.done == 1;
    }
  }
  EXPECT_TRUE(differenceDone);
  EXPECT_GE(fractions.size(), 30u);
  for (std::string_view p : {phase::kSnapping, phase::kCorefinement, phase::kCoplanarMerging})
    EXPECT_TRUE(phases.count(std::string(p))) << p;
  // The boolean is nearly all of the work, and so nearly all of the fraction.
  EXPECT_LT(inside.front().fraction, 0.1);
  EXPECT_GT(inside.back().fraction, 0.9);
  // Then the result is rounded and checked.
  bool rounding = false;
  for (const Report& r : reports) rounding |= r.task == "rounding" && r.phase == phase::kChecks;
  EXPECT_TRUE(rounding);
}

TEST(Progress, ResultsAreTheSameWithAndWithoutProgress) {
  const NodePtr sponge = test::MengerSponge(2);
  auto plain = Evaluate(sponge);
  std::vector<Report> reports;
  EvaluateOptions opts;
  opts.progress = Recorder(reports);
  auto reported = Evaluate(sponge, opts);
  ASSERT_TRUE(plain.ok() && reported.ok());
  ASSERT_FALSE(reports.empty());
  ExpectSameMesh(plain->mesh, reported->mesh);
  EXPECT_EQ(plain->repairs, reported->repairs);

  // The BSP engine too, on a union of overlapping spheres (a left fold of 3 operands).
  const NodePtr spheres = Union({Sphere(1, {16}), Translate({0.7, 0, 0}, {Sphere(1, {16})}),
                                 Translate({0, 0.7, 0.2}, {Sphere(1, {16})})});
  EvaluateOptions bsp;
  bsp.engine = Engine::kBsp;
  auto bspPlain = Evaluate(spheres, bsp);
  std::vector<Report> bspReports;
  bsp.progress = Recorder(bspReports);
  auto bspReported = Evaluate(spheres, bsp);
  ASSERT_TRUE(bspPlain.ok() && bspReported.ok());
  ExpectSameMesh(bspPlain->mesh, bspReported->mesh);
  ExpectMonotoneToOne(bspReports);
  bool counted = false;
  for (const Report& r : bspReports) counted |= r.task == "union" && r.done == 2 && r.total == 2;
  EXPECT_TRUE(counted);
}

TEST(Progress, TheEngineReportsOneCallToItsCaller) {
  // Eight cubes in a row, each overlapping the next (and only the next): 7 pairwise unions.
  auto engine = MakeExactEngine();
  std::vector<SolidPtr> cubes;
  for (int i = 0; i < 8; ++i) {
    kernel::Mesh m = *tessellate::CubeMesh({{1, 1, 1}, false});
    auto s =
        engine->FromMesh(m.Transformed(kernel::Transform::Translate({0.625 * i, 0.125 * i, 0})));
    ASSERT_TRUE(s.ok());
    cubes.push_back(*s);
  }
  std::vector<Report> reports;
  auto reported = engine->Boolean(BooleanOp::kUnion, cubes, Recorder(reports));
  auto plain = engine->Boolean(BooleanOp::kUnion, cubes);
  ASSERT_TRUE(reported.ok() && plain.ok());
  ExpectMonotoneToOne(reports);
  std::size_t lastDone = 0;
  for (const Report& r : reports) {
    EXPECT_EQ(r.task, "union");
    EXPECT_EQ(r.total, 7u);
    EXPECT_GE(r.done, lastDone);
    lastDone = r.done;
    EXPECT_EQ(r.steps, 0u);  // Evaluate's fields stay unset
    EXPECT_TRUE(r.nodePath.empty());
  }
  EXPECT_EQ(lastDone, 7u);
  auto a = engine->ToMesh(*reported), b = engine->ToMesh(*plain);
  ASSERT_TRUE(a.ok() && b.ok());
  ExpectSameMesh(*a, *b);
  // Volume of the union: 8 unit cubes, each overlapping the next in 0.375 x 0.875 x 1.
  EXPECT_NEAR(kernel::SignedVolume(*a), 8.0 - 7 * 0.375 * 0.875, 1e-12);
}

TEST(Progress, CacheHitsCountTheirWholeSubtree) {
  // The second evaluation with the same cache finds the whole tree: it still ends at 1.
  auto cache = std::make_shared<EvalCache>();
  EvaluateOptions opts;
  opts.cache = cache;
  const NodePtr tree = Difference({Cube({2, 2, 2}), Translate({1, 1, 1}, {Cube({2, 2, 2})})});
  ASSERT_TRUE(Evaluate(tree, opts).ok());
  std::vector<Report> reports;
  opts.progress = Recorder(reports);
  ASSERT_TRUE(Evaluate(tree, opts).ok());
  ExpectMonotoneToOne(reports);
  EXPECT_EQ(reports.back().step, 4u);  // the four nodes, all counted by the one hit
}

}  // namespace
}  // namespace coons::csg
