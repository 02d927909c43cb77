// Curves as scene values and the modules that take them (lathe, sweep, tube, coons_patch,
// teapot) and patch_network's continuity requirement. Expected values are analytic (volumes
// of cylinders and spheres, points of a bilinear patch, de Casteljau by hand) or the curves/
// library's own constructions called directly; the teapot's counts come from
// ../shared/data/README.md.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "coons/csg/evaluate.h"
#include "coons/curves/bezier_curve.h"
#include "coons/curves/interpolating_splines.h"
#include "coons/io/scene_reader.h"
#include "coons/kernel/mesh_checks.h"
#include "coons/kernel/mesh_measures.h"
#include "io/scene_text.h"
#include "scad/builtins.h"
#include "scad/curve_values.h"

namespace coons::io {
namespace {

using test::Failure;
using test::Render;

using curves::BSplineCurve;
using kernel::Vec3;
using scad::Value;

// The value a built-in function returns for `args` (positional), or its error.
Result<Value> Call(std::string_view name, std::vector<Value> args) {
  scad::Diagnostics diag;
  std::uint64_t state = 1;
  std::vector<scad::Argument> arguments;
  for (Value& v : args) arguments.push_back({"", std::move(v), {}});
  scad::FunctionCall call{name, FileLoc{"t.scad", 3, 5}, std::move(arguments), diag, state};
  for (const scad::BuiltinFunction& f : scad::BuiltinFunctions())
    if (f.name == name) return f.handler(call);
  return Error(ErrorCode::kInternal, "no function " + std::string(name));
}

Value N(double d) { return Value::Number(d); }
Value Points(const std::vector<Vec3>& ps) {
  Value::Vector items;
  for (const Vec3& p : ps) items.push_back(Value::Vec({N(p.x), N(p.y), N(p.z)}));
  return Value::Vec(std::move(items));
}
Value Numbers(const std::vector<double>& xs) {
  Value::Vector items;
  for (double x : xs) items.push_back(N(x));
  return Value::Vec(std::move(items));
}

// The curve the scene value stands for.
BSplineCurve FromScene(std::string_view function, std::vector<Value> args) {
  auto v = Call(function, std::move(args));
  EXPECT_TRUE(v.ok()) << function << ": " << v.error().ToString();
  auto c = scad::CurveFromValue(v.ok() ? *v : Value(), "test");
  EXPECT_TRUE(c.ok()) << function << ": " << c.error().ToString();
  return std::move(c).value();
}

// Same geometry at 101 parameters across both domains (mapped onto each other).
void ExpectSameCurve(const BSplineCurve& a, const BSplineCurve& b, const char* what) {
  for (int i = 0; i <= 100; ++i) {
    const double s = i / 100.0;
    const double ta = a.Domain().t0 + s * (a.Domain().t1 - a.Domain().t0);
    const double tb = b.Domain().t0 + s * (b.Domain().t1 - b.Domain().t0);
    const Vec3 pa = *a.Point(ta), pb = *b.Point(tb);
    EXPECT_LT(glm::length(pa - pb), 1e-12) << what << " at s = " << s;
  }
}

const std::vector<Vec3> kPoints = {{0, 0, 0}, {1, 2, 0}, {3, 2, 1}, {4, 0, 1}, {6, 1, 0}};

TEST(ScadCurves, CurveValuesAreTheCurvesOfTheLibrary) {
  // Bezier: the quadratic's midpoint is (P0 + 2 P1 + P2) / 4 (de Casteljau by hand).
  const BSplineCurve quad = FromScene("bezier", {Points({{0, 0, 0}, {1, 2, 0}, {2, 0, 4}})});
  EXPECT_LT(glm::length(*quad.Point(0.5) - Vec3(1, 1, 1)), 1e-15);
  ExpectSameCurve(FromScene("bezier", {Points(kPoints)}),
                  *curves::BezierCurve::Create(kPoints)->ToBSpline(), "bezier");
  ExpectSameCurve(FromScene("bspline", {Points(kPoints), N(2)}),
                  *BSplineCurve::CreateClampedUniform(2, kPoints), "bspline");
  const std::vector<double> knots = {0, 0, 0, 0, 0.2, 1, 1, 1, 1};
  ExpectSameCurve(FromScene("bspline", {Points(kPoints), N(3), Numbers(knots)}),
                  *BSplineCurve::Create(3, knots, kPoints), "bspline with knots");
  const std::vector<double> w = {1, 2, 0.5, 1, 3};
  ExpectSameCurve(FromScene("nurbs", {Points(kPoints), Numbers(w), N(3), Numbers(knots)}),
                  *BSplineCurve::Create(3, knots, kPoints, w), "nurbs");
  ExpectSameCurve(FromScene("cardinal", {Points(kPoints), N(0.3)}),
                  *curves::CardinalSpline(kPoints, 0.3), "cardinal");
  ExpectSameCurve(FromScene("catmull_rom", {Points(kPoints)}),
                  *curves::CatmullRomSpline(kPoints, 0.0), "catmull_rom");
  // Hermite: through each point at unit steps with the given derivative.
  const std::vector<Vec3> tangents = {{1, 0, 0}, {0, 1, 0}, {1, 1, 1}, {0, 0, 2}, {-1, 0, 0}};
  const BSplineCurve h = FromScene("hermite", {Points(kPoints), Points(tangents)});
  for (std::size_t k = 0; k < kPoints.size(); ++k) {
    auto d = h.Derivatives(static_cast<double>(k), 1);
    ASSERT_TRUE(d.ok()) << d.error().ToString();
    EXPECT_LT(glm::length((*d)[0] - kPoints[k]), 1e-12) << k;
    EXPECT_LT(glm::length((*d)[1] - tangents[k]), 1e-12) << k;
  }
  // A quarter circle as a rational quadratic: every point at radius 1.
  const BSplineCurve arc =
      FromScene("nurbs", {Points({{1, 0, 0}, {1, 1, 0}, {0, 1, 0}}),
                          Numbers({1, std::sqrt(0.5), 1}), N(2), Numbers({0, 0, 0, 1, 1, 1})});
  for (int i = 0; i <= 64; ++i) EXPECT_NEAR(glm::length(*arc.Point(i / 64.0)), 1.0, 1e-15) << i;
}

TEST(ScadCurves, CurveValuesEchoTheirKindAndFilledInKnots) {
  auto b = Call("bezier", {Points({{0, 0, 0}, {1, 2, 0}})});
  ASSERT_TRUE(b.ok());
  EXPECT_EQ(b->ToEchoString(), "[\"curve\", \"bezier\", [[0, 0, 0], [1, 2, 0]]]");
  auto s = Call("bspline", {Points({{0, 0, 0}, {1, 1, 0}, {2, 0, 0}, {3, 1, 0}}), N(2)});
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->ToEchoString(),
            "[\"curve\", \"bspline\", [[0, 0, 0], [1, 1, 0], [2, 0, 0], [3, 1, 0]], 2, "
            "[0, 0, 0, 0.5, 1, 1, 1]]");
  EXPECT_TRUE(scad::IsCurveValue(*s));
  // A plain vector of points is a polyline wherever a curve is taken.
  auto poly = scad::CurveFromValue(Points({{0, 0, 0}, {2, 0, 0}, {2, 2, 0}}), "path");
  ASSERT_TRUE(poly.ok());
  EXPECT_EQ(poly->Degree(), 1);
  EXPECT_LT(glm::length(*poly->Point(0.75) - Vec3(2, 1, 0)), 1e-15);
}

// Bad curves stop the scene at the call (line 2) with the rule and the value.
TEST(ScadCurves, BadCurvesGiveLocatedErrors) {
  struct Case {
    std::string source;
    std::string message;
  };
  const Case cases[] = {
      {"c = bezier([[0, 0]]);", "bezier needs at least 2 points, got 1"},
      {"c = bspline([[0, 0], [1, 0], [2, 1], [3, 0]], 2, [0, 0, 0, 0.7, 0.5, 1, 1]);",
       "knots not non-decreasing"},
      {"c = bspline([[0, 0], [1, 0], [2, 1]], 3);", "degree (3) >= number of control points (3)"},
      {"c = bspline([[0, 0], [1, 0]], 1.5);", "bspline degree must be an integer"},
      {"c = bezier([[0, 0], [0/0, 1]]);", "bezier points[1] must be a point of 2 or 3 finite"},
      {"c = nurbs([[0, 0], [1, 0], [2, 1]], [1, 1], 2);", "one weight per point: 2 weights for 3"},
      {"c = nurbs([[0, 0], [1, 0], [2, 1]], [1, -1, 1], 2);", "weight"},
      {"c = nurbs([[0, 0], [1, 0], [2, 1]]);", "nurbs needs weights"},
      {"c = hermite([[0, 0], [1, 0]], [[1, 0]]);", "one tangent per point: 1 tangents for 2"},
      {"c = cardinal([[0, 0], [1, 0], [2, 1]]);", "cardinal"},
      {"c = catmull_rom([[0, 0], [1, 0], [2, 1], [3, 3]], 2);", "alpha"},
  };
  for (const Case& c : cases) {
    const Error e = Failure("x = 1;\n" + c.source + "\ncube(1);");
    EXPECT_NE(e.message().find(c.message), std::string::npos) << c.source << "\n" << e.ToString();
    ASSERT_TRUE(e.loc().has_value()) << c.source;
    EXPECT_EQ(e.loc()->line, 2) << c.source;
  }
  // Bad sweeps and tubes: the rule, the value, the argument.
  const Case sweeps[] = {
      {"tube([[0, 0, 0], [0, 0, 0]], r = 1);", "tube: zero tangent at t = 0"},
      {"tube([[0, 0, 0], [0, 0, 1]], r = -1);", "tube r must be a finite number > 0 (got -1)"},
      {"sweep(bezier([[0, 0], [1, 0]]), [[0, 0, 0], [0, 0, 1]], sections = 1);",
       "sweep sections must be an integer in [2, 2048] (got 1)"},
      {"sweep([for (i = [0 : 300000]) [i, 0]], [[0, 0, 0], [0, 0, 1]]);",
       "sweep: 300001 profile control points at 16 sections are past the limit"},
      {"coons_patch(nurbs([[0, 0], [1, 0]], [1, 2], 1), [[0, 1], [1, 1]], [[0, 0], [0, 1]], "
       "[[1, 0], [1, 1]]);",
       "boundary c0 is rational"},
  };
  for (const Case& c : sweeps) {
    const Error e = Failure("x = 1;\n" + c.source);
    EXPECT_NE(e.message().find(c.message), std::string::npos) << c.source << "\n" << e.ToString();
    ASSERT_TRUE(e.loc().has_value()) << c.source;
    EXPECT_EQ(e.loc()->line, 2) << c.source;
  }
  // A module given something that is no curve names its argument.
  const Error e = Failure("x = 1;\ntube(path = 3, r = 1);");
  EXPECT_NE(e.message().find("tube path must be a curve"), std::string::npos) << e.ToString();
  EXPECT_EQ(e.loc()->line, 2);
  EXPECT_EQ(e.loc()->column, 6);  // the argument "path = 3"
}

// Every triangle is within the chordal tolerance of the surface, so the volume differs from
// the exact one by at most tol * area.
void ExpectVolume(const std::string& source, double volume, double area, double tol) {
  auto mesh = Render(source);
  ASSERT_TRUE(mesh.ok()) << source << ": " << mesh.error().ToString();
  const kernel::MeshReport r = kernel::CheckMesh(*mesh);
  EXPECT_TRUE(r.Valid()) << source << ": " << r.Summary();
  EXPECT_NEAR(r.signedVolume, volume, tol * area) << source;
}

TEST(ScadCurves, SweepAndTubeOfACircleAlongALineAreCylinders) {
  const double r = 1.5, h = 4.0, tol = 1e-3;
  const double volume = M_PI * r * r * h, area = 2 * M_PI * r * h + 2 * M_PI * r * r;
  const std::string t = ", tolerance = " + std::to_string(tol) + ");";
  ExpectVolume("tube([[0, 0, 0], [0, 0, 4]], r = 1.5" + t, volume, area, tol);
  ExpectVolume("tube([[1, 2, 3], [1, 6, 3]], d = 3" + t, volume, area, tol);
  // The same circle as a nurbs() profile (nine points, the exact rational circle).
  const std::string circle =
      "k = sqrt(0.5); c = nurbs([[1.5, 0], [1.5, 1.5], [0, 1.5], [-1.5, 1.5], [-1.5, 0], "
      "[-1.5, -1.5], [0, -1.5], [1.5, -1.5], [1.5, 0]], [1, k, 1, k, 1, k, 1, k, 1], 2, "
      "[0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4]);\n";
  ExpectVolume(circle + "sweep(c, [[0, 0, 0], [4, 0, 0]]" + t, volume, area, tol);
  // An open profile (a segment) sweeps to an open strip of area width * length.
  auto strip = Render("sweep(bezier([[1, 0], [2, 0]]), [[0, 0, 0], [0, 0, 5]]);");
  ASSERT_TRUE(strip.ok()) << strip.error().ToString();
  EXPECT_NEAR(kernel::SurfaceArea(*strip), 5.0, 1e-12);
}

TEST(ScadCurves, TubeAlongACurvedPathIsAValidSolid) {
  // A quarter torus of tube radius 0.25 on a circle of radius 2, closed by flat caps: the
  // rotation-minimizing frames of a planar path keep the circle perpendicular, so the volume
  // is Pappus's (pi r^2)(2 pi R / 4).
  const std::string path =
      "nurbs([[2, 0, 0], [2, 2, 0], [0, 2, 0]], [1, sqrt(0.5), 1], 2, [0, 0, 0, 1, 1, 1])";
  const double r = 0.25, R = 2.0, tol = 1e-4;
  ExpectVolume("tube(" + path + ", r = 0.25, tolerance = 1e-4);", M_PI * r * r * M_PI * R / 2,
               2 * M_PI * r * M_PI * R / 2 + 2 * M_PI * r * r, tol);
}

TEST(ScadCurves, TubeAlongACircleIsAClosedRing) {
  // Along a whole planar circle the frames come back to themselves: the tube's ends are one
  // shared edge and it is the torus of volume 2 pi^2 R r^2 with no caps.
  const double R = 3.0, r = 0.5, tol = 1e-3;
  ExpectVolume(
      "k = sqrt(0.5);\ntube(nurbs([[3, 0], [3, 3], [0, 3], [-3, 3], [-3, 0], [-3, -3], [0, -3], "
      "[3, -3], [3, 0]], [1, k, 1, k, 1, k, 1, k, 1], 2, [0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4]), "
      "r = 0.5, tolerance = 1e-3);",
      2 * M_PI * M_PI * R * r * r, 4 * M_PI * M_PI * R * r, tol);
}

TEST(ScadCurves, LatheOfASemicircleIsASphere) {
  const double r = 2.0, tol = 1e-3;
  const std::string semi =
      "k = sqrt(0.5); semi = nurbs([[0, -2], [2, -2], [2, 0], [2, 2], [0, 2]], "
      "[1, k, 1, k, 1], 2, [0, 0, 0, 0.5, 0.5, 1, 1, 1]);\n";
  auto mesh = Render(semi + "lathe(semi, tolerance = 1e-3);");
  ASSERT_TRUE(mesh.ok()) << mesh.error().ToString();
  const kernel::MeshReport rep = kernel::CheckMesh(*mesh);
  EXPECT_TRUE(rep.Valid()) << rep.Summary();
  EXPECT_NEAR(rep.signedVolume, 4.0 / 3.0 * M_PI * r * r * r, tol * 4 * M_PI * r * r);
  // The surface is the exact sphere: every vertex (a surface point) is at radius 2.
  for (const Vec3& v : mesh->positions) ASSERT_NEAR(glm::length(v), r, 1e-12);
  // A half turn of the same profile is an open hemisphere shell (area 2 pi r^2).
  auto half = Render(semi + "lathe(curve = semi, angle = 180, tolerance = 1e-4);");
  ASSERT_TRUE(half.ok()) << half.error().ToString();
  EXPECT_NEAR(kernel::SurfaceArea(*half), 2 * M_PI * r * r, 1e-4 * 2 * M_PI * r * r * 2);
  // A profile on the -r side is refused, naming the control point.
  const Error e = Failure("x = 1;\nlathe(bezier([[1, 0], [-1, 1], [1, 2]]));");
  EXPECT_NE(e.message().find("control point 1"), std::string::npos) << e.ToString();
  EXPECT_EQ(e.loc()->line, 2);
}

TEST(ScadCurves, CoonsPatchOfFourLinesIsTheBilinearPatch) {
  // Corners (0,0,0), (1,0,0), (0,1,0), (1,1,1): the bilinear patch is z = x y.
  auto mesh = Render(
      "coons_patch(c0 = [[0, 0, 0], [1, 0, 0]], c1 = [[0, 1, 0], [1, 1, 1]], "
      "d0 = [[0, 0, 0], [0, 1, 0]], d1 = [[1, 0, 0], [1, 1, 1]], tolerance = 1e-4);");
  ASSERT_TRUE(mesh.ok()) << mesh.error().ToString();
  EXPECT_GT(mesh->positions.size(), 16u);
  for (const Vec3& v : mesh->positions) {
    EXPECT_NEAR(v.z, v.x * v.y, 1e-12);
    EXPECT_GE(v.x, -1e-15);
    EXPECT_LE(v.y, 1 + 1e-15);
  }
  // Curved boundaries that do not meet at a corner are refused with the gap.
  const Error e = Failure(
      "x = 1;\ncoons_patch(bezier([[0, 0], [1, 1], [2, 0]]), [[0, 2], [2, 2]], "
      "[[0, 0], [0, 2]], [[2, 0.5], [2, 2]]);");
  EXPECT_NE(e.message().find("corner"), std::string::npos) << e.ToString();
  EXPECT_EQ(e.loc()->line, 2);
}

// Two bilinear patches: the second continues the first across x = 1 at `second`.
std::string TwoPatches(const std::string& second, const std::string& args) {
  return "x = 1;\npatch_network(patches = [[[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 0]]], "
         "[[[1, 0, 0], [1, 1, 0]], " +
         second + "]]" + args + ");";
}

TEST(ScadCurves, ContinuityRequirementNamesTheEdgeAndTheMeasuredKink) {
  const std::string kinked = "[[1, 0, 1], [1, 1, 1]]";  // folds up by 90 degrees
  const Error e = Failure(TwoPatches(kinked, ", continuity = \"G1\""));
  EXPECT_NE(e.message().find("continuity G1 does not hold at patch 0 edge u1 / patch 1 edge u0"),
            std::string::npos)
      << e.ToString();
  EXPECT_NE(e.message().find("kink 90 degrees"), std::string::npos) << e.ToString();
  ASSERT_TRUE(e.loc().has_value());
  EXPECT_EQ(e.loc()->line, 2);
  // C0 holds there.
  EXPECT_TRUE(Render(TwoPatches(kinked, ", continuity = \"C0\"")).ok());
  // Flat but with a cross derivative twice as long: G1, not C1.
  const std::string stretched = "[[3, 0, 0], [3, 1, 0]]";
  EXPECT_TRUE(Render(TwoPatches(stretched, ", continuity = \"G1\"")).ok());
  const Error c1 = Failure(TwoPatches(stretched, ", continuity = \"C1\""));
  EXPECT_NE(c1.message().find("cross-boundary derivative mismatch 1 (relative 0.5)"),
            std::string::npos)
      << c1.ToString();
  // Slightly kinked (atan(0.01) = 0.573 degrees): within a 1 degree tolerance, not 0.1.
  const std::string slight = "[[2, 0, 0.01], [2, 1, 0.01]]";
  EXPECT_TRUE(Render(TwoPatches(slight, ", continuity = \"G1\", continuity_tolerance = 1")).ok());
  const Error s = Failure(TwoPatches(slight, ", continuity = \"G1\", continuity_tolerance = 0.1"));
  EXPECT_NE(s.message().find("kink 0.572939 degrees"), std::string::npos) << s.ToString();
  // Tangent to the plane but bending up (S_uu = (0, 0, 2), |S_u| = 2: normal curvature 1/2
  // against the plane's 0): G1, not G2. The flat stretched pair is G2 (both curvatures 0).
  const std::string bent = "[[2, 0, 0], [2, 1, 0]], [[3, 0, 1], [3, 1, 1]]";
  EXPECT_TRUE(Render(TwoPatches(bent, ", continuity = \"G1\"")).ok());
  const Error g2 = Failure(TwoPatches(bent, ", continuity = \"G2\""));
  EXPECT_NE(g2.message().find("normal curvature differs by 1 (relative)"), std::string::npos)
      << g2.ToString();
  EXPECT_TRUE(Render(TwoPatches(stretched, ", continuity = \"G2\"")).ok());
  const Error bad = Failure(TwoPatches(slight, ", continuity = \"G3\""));
  EXPECT_NE(bad.message().find("must be \"C0\", \"G1\", \"C1\" or \"G2\""), std::string::npos);
}

// The mesh edges of `m` that only one triangle uses.
std::vector<std::pair<Vec3, Vec3>> BoundaryEdges(const kernel::Mesh& m) {
  kernel::MeshCheckOptions options;
  options.selfIntersections = false;
  options.maxListed = 1u << 20;
  const kernel::MeshReport r = kernel::CheckMesh(m, options);
  std::vector<std::pair<Vec3, Vec3>> out;
  for (const auto& e : r.boundaryEdges) out.emplace_back(m.positions[e.a], m.positions[e.b]);
  return out;
}

// Distance from p to the cubic Bezier edge `c`: the best of 256 samples, then refined by
// ternary search (the distance is unimodal that close to its minimum).
double DistanceToCurve(const curves::BezierCurve& c, const Vec3& p) {
  auto d = [&](double t) { return glm::length(*c.Point(t) - p); };
  int best = 0;
  for (int i = 1; i <= 256; ++i)
    if (d(i / 256.0) < d(best / 256.0)) best = i;
  double lo = std::max(0, best - 1) / 256.0, hi = std::min(256, best + 1) / 256.0;
  for (int k = 0; k < 100; ++k) {
    const double a = lo + (hi - lo) / 3, b = hi - (hi - lo) / 3;
    (d(a) < d(b) ? hi : lo) = d(a) < d(b) ? b : a;
  }
  return d(0.5 * (lo + hi));
}

TEST(ScadCurves, TeapotIsTheThirtyTwoPatchNetworkWithCracksOnlyAtItsFreeEdges) {
  auto scene = ParseScene("teapot(tolerance = 0.005);", "s.scad");
  ASSERT_TRUE(scene.ok()) << scene.error().ToString();
  const auto* spec = std::get_if<tessellate::PatchNetworkSpec>(&scene->root->kind());
  if (!spec) {
    ASSERT_EQ(scene->root->children().size(), 1u);
    spec = std::get_if<tessellate::PatchNetworkSpec>(&scene->root->children()[0]->kind());
  }
  ASSERT_NE(spec, nullptr);
  const surfaces::PatchNetwork& net = *spec->network;
  EXPECT_EQ(net.Patches().size(), 32u);
  EXPECT_EQ(net.SharedEdges().size(), 52u);
  EXPECT_EQ(net.FreeEdges().size(), 16u);
  EXPECT_EQ(net.CollapsedEdges().size(), 8u);
  auto model = csg::Evaluate(scene->root);
  ASSERT_TRUE(model.ok()) << model.error().ToString();
  const kernel::MeshReport r = kernel::CheckMesh(model->mesh);
  EXPECT_EQ(r.nonManifoldEdgeCount, 0u);
  EXPECT_EQ(r.misorientedEdgeCount, 0u);
  EXPECT_EQ(r.degenerateCount, 0u);
  // Watertight wherever the patches share an edge: every open mesh edge lies on one of the
  // 16 free edges (its vertices are points of that edge, to rounding).
  std::vector<curves::BezierCurve> free;
  for (const surfaces::EdgeRef& e : net.FreeEdges())
    free.push_back(
        *curves::BezierCurve::Create(surfaces::EdgeControlPoints(net.Patches()[e.patch], e.side)));
  const auto open = BoundaryEdges(model->mesh);
  EXPECT_GT(open.size(), 16u);
  for (const auto& [a, b] : open) {
    double da = INFINITY, db = INFINITY;
    for (const curves::BezierCurve& c : free)
      da = std::min(da, DistanceToCurve(c, a)), db = std::min(db, DistanceToCurve(c, b));
    ASSERT_LT(std::max(da, db), 1e-9) << "open edge (" << a.x << ", " << a.y << ", " << a.z
                                      << ") - (" << b.x << ", " << b.y << ", " << b.z << ")";
  }
}

}  // namespace
}  // namespace coons::io
