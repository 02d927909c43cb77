// The built-in geometry modules, called directly as the evaluator calls them: OpenSCAD's
// parameters, defaults, warnings and dump text, and the geometry they convert to.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <string>

#include "coons/csg/evaluate.h"
#include "coons/io/mesh_writers.h"
#include "coons/kernel/mesh_measures.h"
#include "coons/tessellate/primitives.h"
#include "scad/builtins.h"

namespace coons::io::scad {
namespace {

class Specials : public SpecialVariables {
 public:
  std::map<std::string, Value, std::less<>> vars{
      {"$fn", Value::Number(0)}, {"$fa", Value::Number(12)}, {"$fs", Value::Number(2)}};
  Value Get(std::string_view name) const override {
    auto it = vars.find(name);
    return it == vars.end() ? Value() : it->second;
  }
};

Argument Arg(std::string name, Value v) { return {std::move(name), std::move(v), {}}; }
Argument Pos(Value v) { return {"", std::move(v), {}}; }
Value N(double x) { return Value::Number(x); }
Value V(std::initializer_list<double> xs) {
  Value::Vector items;
  for (double x : xs) items.push_back(N(x));
  return Value::Vec(std::move(items));
}
Value S(std::string s) { return Value::String(std::move(s)); }

// One evaluation's state: calls modules by name and keeps the warnings.
struct Harness {
  InstanceBuilder builder;
  Diagnostics diag;
  SceneSettings settings;
  Specials specials;

  std::string directory;

  Result<InstancePtr> Call(std::string_view name, std::vector<Argument> args,
                           std::vector<InstancePtr> children = {}) {
    for (const BuiltinModule& m : BuiltinModules())
      if (m.name == name) {
        ModuleCall call{name,
                        FileLoc{"m.scad", 3, 5},
                        std::move(args),
                        specials,
                        std::move(children),
                        diag,
                        builder,
                        settings,
                        directory};
        return m.handler(call);
      }
    ADD_FAILURE() << "no module " << name;
    return MakeError(ErrorCode::kInternal, "no module");
  }
  // The instance's dump line, e.g. "cube(size = [1, 1, 1], center = false);".
  std::string Dump(std::string_view name, std::vector<Argument> args) {
    auto inst = Call(name, std::move(args));
    EXPECT_TRUE(inst.ok());
    if (!inst.ok()) return "";
    std::string d = DumpCsg(*inst);
    return d.empty() ? d : d.substr(0, d.size() - 1);
  }
  std::vector<std::string> Warnings() {
    std::vector<std::string> out;
    for (const Diagnostic& d : diag.items())
      if (d.kind == Diagnostic::Kind::kWarning) out.push_back(d.message);
    return out;
  }
};

double Volume(const InstancePtr& inst) {
  auto node = ToCsg(inst);
  EXPECT_TRUE(node.ok()) << node.error().ToString();
  if (!node.ok()) return -1;
  auto model = csg::Evaluate(*node);
  EXPECT_TRUE(model.ok()) << model.error().ToString();
  return model.ok() ? kernel::SignedVolume(model->mesh) : -1;
}

TEST(ScadModules, CubeArgumentsAndVolume) {
  Harness h;
  EXPECT_EQ(h.Dump("cube", {}), "cube(size = [1, 1, 1], center = false);");
  EXPECT_EQ(h.Dump("cube", {Pos(N(2)), Pos(Value::Bool(true))}),
            "cube(size = [2, 2, 2], center = true);");
  EXPECT_EQ(
      h.Dump("cube", {Arg("center", Value::Bool(true)), Arg("size", V({1e10, 0.5, 1.0 / 3}))}),
      "cube(size = [1e+10, 0.5, 0.333333], center = true);");
  auto c = h.Call("cube", {Pos(V({2, 3, 4}))});
  ASSERT_TRUE(c.ok());
  EXPECT_NEAR(Volume(*c), 24.0, 1e-9);
  EXPECT_TRUE(h.Warnings().empty());
  h.Dump("cube", {Pos(S("big"))});
  ASSERT_EQ(h.Warnings().size(), 1u);
  EXPECT_EQ(h.Warnings()[0],
            "Unable to convert cube(size=\"big\", ...) parameter to a number or a vec3 of numbers");
  // A primitive drops children, as OpenSCAD does.
  h.diag.Take();
  auto withKids = h.Call("cube", {}, {*c});
  ASSERT_TRUE(withKids.ok());
  EXPECT_TRUE((*withKids)->children.empty());
  EXPECT_EQ(h.Warnings(), std::vector<std::string>{"module cube() does not support child modules"});
}

TEST(ScadModules, CylinderRadiusPrecedence) {
  Harness h;
  EXPECT_EQ(h.Dump("cylinder", {}),
            "cylinder($fn = 0, $fa = 12, $fs = 2, h = 1, r1 = 1, r2 = 1, center = false);");
  // Positional h, r1, r2, center.
  EXPECT_EQ(h.Dump("cylinder", {Pos(N(5)), Pos(N(2)), Pos(N(1)), Pos(Value::Bool(true))}),
            "cylinder($fn = 0, $fa = 12, $fs = 2, h = 5, r1 = 2, r2 = 1, center = true);");
  // r1 wins over r for its end (with OpenSCAD's warning), d over r.
  EXPECT_EQ(h.Dump("cylinder", {Arg("h", N(5)), Arg("r", N(5)), Arg("r1", N(0))}),
            "cylinder($fn = 0, $fa = 12, $fs = 2, h = 5, r1 = 0, r2 = 5, center = false);");
  EXPECT_EQ(h.Warnings(), std::vector<std::string>{"Cylinder parameters ambiguous"});
  h.diag.Take();
  EXPECT_EQ(h.Dump("cylinder", {Arg("r", N(1)), Arg("d", N(10)), Arg("d2", N(4))}),
            "cylinder($fn = 0, $fa = 12, $fs = 2, h = 1, r1 = 5, r2 = 2, center = false);");
  EXPECT_EQ(h.Warnings(), (std::vector<std::string>{
                              "Ignoring radius variable \"r\" as diameter \"d\" is defined too.",
                              "Cylinder parameters ambiguous"}));
}

TEST(ScadModules, SpecialVariablesAndFragments) {
  Harness h;
  // $fn from the call's own argument wins over the caller's dynamic scope.
  h.specials.vars["$fn"] = N(8);
  auto hex = h.Call("cylinder", {Arg("h", N(2)), Arg("r", N(3)), Arg("$fn", N(6))});
  ASSERT_TRUE(hex.ok());
  EXPECT_EQ(DumpCsg(*hex),
            "cylinder($fn = 6, $fa = 12, $fs = 2, h = 2, r1 = 3, r2 = 3, center = false);\n");
  // A regular hexagon of circumradius 3 has area 3 * sqrt(3) / 2 * 9.
  EXPECT_NEAR(Volume(*hex), 2.0 * 1.5 * std::sqrt(3.0) * 9.0, 1e-9);
  EXPECT_EQ(h.Dump("sphere", {Pos(N(5))}), "sphere($fn = 8, $fa = 12, $fs = 2, r = 5);");
  h.specials.vars["$fs"] = N(0);
  h.specials.vars["$fn"] = N(-1);
  EXPECT_EQ(h.Dump("sphere", {Arg("d", N(3))}), "sphere($fn = 0, $fa = 12, $fs = 0.01, r = 1.5);");
  EXPECT_EQ(h.Warnings(), (std::vector<std::string>{"$fn negative - setting to 0",
                                                    "$fs too small - clamping to 0.010000"}));
}

TEST(ScadModules, BadRadiusDumpsButDoesNotConvert) {
  Harness h;
  auto s = h.Call("sphere", {Arg("r", N(-2.5))});
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(DumpCsg(*s), "sphere($fn = 0, $fa = 12, $fs = 2, r = -2.5);\n");
  auto node = ToCsg(*s);
  ASSERT_FALSE(node.ok());
  EXPECT_EQ(node.error().code(), ErrorCode::kInvalidArgument);
  EXPECT_EQ(node.error().ToString(),
            "m.scad:3:5: sphere radius must be finite and >= 0 (got -2.5)");
}

TEST(ScadModules, TransformsDumpAsMultmatrix) {
  Harness h;
  auto cube = h.Call("cube", {});
  ASSERT_TRUE(cube.ok());
  auto dumpOf = [&](std::string_view name, std::vector<Argument> args) {
    auto t = h.Call(name, std::move(args), {*cube});
    EXPECT_TRUE(t.ok());
    std::string d = DumpCsg(*t);
    return d.substr(0, d.find('\n'));
  };
  EXPECT_EQ(dumpOf("translate", {Pos(V({1, -2}))}),
            "multmatrix([[1, 0, 0, 1], [0, 1, 0, -2], [0, 0, 1, 0], [0, 0, 0, 1]]) {");
  EXPECT_EQ(dumpOf("rotate", {Pos(N(180)), Pos(V({0, 0, 1}))}),
            "multmatrix([[-1, 0, 0, 0], [0, -1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) {");
  EXPECT_EQ(dumpOf("rotate", {Pos(N(270)), Pos(V({0, 0, 1}))}),
            "multmatrix([[0, 1, 0, 0], [-1, 0, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) {");
  EXPECT_EQ(dumpOf("rotate", {Arg("a", V({90, 0, 0}))}),
            "multmatrix([[1, 0, 0, 0], [0, 0, -1, 0], [0, 1, 0, 0], [0, 0, 0, 1]]) {");
  // The sign of zero entries is OpenSCAD's.
  EXPECT_EQ(dumpOf("mirror", {Pos(V({1, 0, 0}))}),
            "multmatrix([[-1, -0, -0, 0], [-0, 1, -0, 0], [-0, -0, 1, 0], [0, 0, 0, 1]]) {");
  EXPECT_EQ(dumpOf("scale", {Pos(N(2))}),
            "multmatrix([[2, 0, 0, 0], [0, 2, 0, 0], [0, 0, 2, 0], [0, 0, 0, 1]]) {");
  EXPECT_EQ(dumpOf("multmatrix", {Pos(Value::Vec({V({2, 0, 0, 4}), V({0, 2, 0, 0}), V({0, 0, 2, 0}),
                                                  V({0, 0, 0, 2})}))}),
            "multmatrix([[1, 0, 0, 2], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) {");
  EXPECT_TRUE(h.Warnings().empty());
  // Geometry: a 1-cube scaled by [2, 3, 4] and rotated by 30 degrees keeps volume 24.
  auto scaled = h.Call("scale", {Pos(V({2, 3, 4}))}, {*cube});
  auto rotated = h.Call("rotate", {Pos(N(30))}, {*scaled});
  ASSERT_TRUE(rotated.ok());
  EXPECT_NEAR(Volume(*rotated), 24.0, 1e-9);
  // rotate(90) maps the unit cube to [-1, 0] x [0, 1] x [0, 1] exactly.
  auto quarter = h.Call("rotate", {Pos(N(90))}, {*cube});
  auto node = ToCsg(*quarter);
  ASSERT_TRUE(node.ok());
  auto model = csg::Evaluate(*node);
  ASSERT_TRUE(model.ok());
  for (const auto& p : model->mesh.positions) {
    EXPECT_TRUE(p.x == -1.0 || p.x == 0.0) << p.x;
    EXPECT_TRUE(p.y == 0.0 || p.y == 1.0) << p.y;
  }
  EXPECT_TRUE(h.Call("translate", {Pos(S("x"))}, {*cube}).ok());
  EXPECT_EQ(h.Warnings(), std::vector<std::string>{
                              "Unable to convert translate(\"x\") parameter to a vec3 or vec2 of "
                              "numbers"});
}

TEST(ScadModules, ColorsAreOpenScadFloats) {
  Harness h;
  EXPECT_EQ(h.Dump("color", {Pos(S("Purple"))}), "color([0.501961, 0, 0.501961, 1]);");
  EXPECT_EQ(h.Dump("color", {Pos(S("#ff000080"))}), "color([1, 0, 0, 0.501961]);");
  EXPECT_EQ(h.Dump("color", {Pos(S("#0f0"))}), "color([0, 1, 0, 1]);");
  EXPECT_EQ(h.Dump("color", {Pos(V({0, 0, 1})), Pos(N(0.5))}), "color([0, 0, 1, 0.5]);");
  EXPECT_EQ(h.Dump("color", {}), "color([-1, -1, -1, -1]);");
  EXPECT_EQ(h.Dump("color", {Arg("alpha", N(0.5))}), "color([-1, -1, -1, 0.5]);");
  EXPECT_TRUE(h.Warnings().empty());
  h.Dump("color", {Pos(S("notacolour"))});
  h.Dump("color", {Pos(V({2, 0, 0}))});
  EXPECT_EQ(h.Warnings(),
            (std::vector<std::string>{
                "Unable to parse color \"notacolour\"",
                "color() expects numbers between 0.0 and 1.0. Value of 2.0 is out of range"}));
}

TEST(ScadModules, PolyhedronDropsBadFacesWithWarnings) {
  Harness h;
  Value pts = Value::Vec({V({0, 0, 0}), V({1, 0, 0}), V({0, 1, 0}), V({0, 0, 1})});
  Value faces = Value::Vec({V({0, 1, 2}), V({0, 3, 1}), V({0, 2, 3}), V({1, 3, 2})});
  auto p = h.Call("polyhedron", {Pos(pts), Pos(faces)});
  ASSERT_TRUE(p.ok());
  EXPECT_EQ(DumpCsg(*p),
            "polyhedron(points = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], faces = [[0, 1, "
            "2], [0, 3, 1], [0, 2, 3], [1, 3, 2]], convexity = 1);\n");
  EXPECT_NEAR(std::fabs(Volume(*p)), 1.0 / 6.0, 1e-12);
  EXPECT_EQ(h.Dump("polyhedron", {Arg("points", V({0})), Arg("faces", Value::Vec({V({0})}))}),
            "polyhedron(points = [[0, 0, 0]], faces = [], convexity = 1);");
  EXPECT_EQ(h.Warnings(),
            std::vector<std::string>{"Unable to convert points[0] = 0 to a vec3 of numbers"});
}

TEST(ScadModules, PendingGeometryIsKeptAndUnsupported) {
  Harness h;
  auto sq = h.Call("square", {Pos(N(10)), Arg("center", Value::Bool(true))});
  ASSERT_TRUE(sq.ok());
  auto ext = h.Call("linear_extrude", {Arg("height", N(10)), Arg("twist", N(30))}, {*sq});
  ASSERT_TRUE(ext.ok());
  EXPECT_EQ(DumpCsg(*ext),
            "linear_extrude(height = 10, twist = 30, $fn = 0, $fa = 12, $fs = 2) {\n"
            "\tsquare(size = [10, 10], center = true);\n"
            "}\n");
  // linear_extrude converts to its node with the resolved spec (slices left to the rule).
  auto node = ToCsg(*ext);
  ASSERT_TRUE(node.ok()) << node.error().ToString();
  const auto* le = std::get_if<csg::LinearExtrudeNode>(&(*node)->kind());
  ASSERT_NE(le, nullptr);
  EXPECT_EQ(le->spec.height, 10.0);
  EXPECT_EQ(le->spec.twist, 30.0);
  EXPECT_EQ(le->spec.slices, 0u);
  EXPECT_EQ(le->spec.direction, kernel::Vec3(0, 0, 1));
  EXPECT_EQ((*node)->children().size(), 1u);
  EXPECT_EQ(h.Dump("rotate_extrude", {}),
            "rotate_extrude(angle = 360, start = 180, convexity = 2, $fn = 0, $fa = 12, $fs = 2);");
  EXPECT_EQ(h.Dump("resize", {Pos(V({5, 0})), Arg("auto", Value::Bool(true))}),
            "resize(newsize = [5,0,0], auto = [1,1,1], convexity = 0);");
  EXPECT_EQ(h.Dump("hull", {}), "hull();");
  EXPECT_EQ(h.Dump("minkowski", {}), "minkowski(convexity = 0);");
  EXPECT_EQ(h.Dump("projection", {Arg("cut", Value::Bool(true))}),
            "projection(cut = true, convexity = 0);");
  EXPECT_EQ(h.Dump("circle", {Arg("d", N(4))}), "circle($fn = 0, $fa = 12, $fs = 2, r = 2);");
  for (std::string_view m : {"roof", "fill"}) {
    auto inst = h.Call(m, {});
    ASSERT_TRUE(inst.ok()) << m;
    auto conv = ToCsg(*inst);
    ASSERT_FALSE(conv.ok()) << m;
    EXPECT_EQ(conv.error().message(), std::string(m) + " is not supported yet");
  }
  // surface() has its geometry: without a file it is an error, not "not supported"
  auto surface = h.Call("surface", {});
  ASSERT_TRUE(surface.ok());
  EXPECT_FALSE(ToCsg(*surface).ok());
}

TEST(ScadModules, ImportReadsMeshesBesideTheFile) {
  const auto dir = std::filesystem::temp_directory_path() / "coons_scad_import_test";
  std::filesystem::create_directories(dir);
  tessellate::CubeSpec spec;
  spec.size = kernel::Vec3(2.0, 3.0, 4.0);
  auto mesh = tessellate::CubeMesh(spec);
  ASSERT_TRUE(mesh.ok());
  ASSERT_TRUE(WriteMesh((dir / "part.stl").string(), *mesh).ok());
  Harness h;
  h.directory = dir.string();
  auto part = h.Call("import", {Pos(S("part.stl"))});
  ASSERT_TRUE(part.ok());
  EXPECT_NEAR(Volume(*part), 24.0, 1e-9);
  // A file that cannot be read still dumps; converting it gives the reader's error.
  auto missing = h.Call("import", {Arg("file", S("nothere.stl"))});
  ASSERT_TRUE(missing.ok());
  EXPECT_NE(DumpCsg(*missing).find("import(file = "), std::string::npos);
  auto node = ToCsg(*missing);
  ASSERT_FALSE(node.ok());
  EXPECT_NE(node.error().ToString().find("nothere.stl"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(ScadModules, EveryNameOnce) {
  std::map<std::string_view, int> seen;
  for (const BuiltinModule& m : BuiltinModules()) ++seen[m.name];
  for (auto [name, count] : seen) EXPECT_EQ(count, 1) << name;
  for (std::string_view m : {"cube", "sphere", "cylinder", "polyhedron", "torus", "import",
                             "translate", "rotate", "scale", "mirror", "multmatrix", "resize",
                             "union", "difference", "intersection", "group", "render", "color"})
    EXPECT_EQ(seen.count(m), 1u) << m;
}

}  // namespace
}  // namespace coons::io::scad
