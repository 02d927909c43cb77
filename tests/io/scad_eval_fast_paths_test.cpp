// The evaluator's fast paths give what the general ones give: calls of names that only a
// built-in can answer, built-ins of one number, positional binding, scopes of more than four
// variables, closures. Expected values derived by hand from OpenSCAD's rules (and checked
// against OpenSCAD 2021.01, which quotes no names in its warnings).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "coons/io/scene_reader.h"

namespace coons::io {
namespace {

std::vector<std::string> Log(const std::string& text) {
  SceneReadOptions o;
  o.buildCsg = false;
  SceneReport r = EvaluateScene(text, "t.scad", o);
  std::vector<std::string> out;
  for (const SceneDiagnostic& d : r.log) out.push_back(FormatOpenScadLine(d));
  return out;
}

using Lines = std::vector<std::string>;

TEST(ScadEvalFastPaths, FunctionValuesAreFoundUnderEveryKindOfName) {
  // A parameter, a let binding, a for variable and an assignment holding function literals:
  // 2 * 3 = 6, 1 + 1 = 2, [4, -4], 5 * 5 = 25.
  EXPECT_EQ(Log("function ap(g, v) = g(v);\nsq = function(x) x * x;\n"
                "echo(ap(function(x) x * 3, 2), let(h = function(x) x + 1) h(1),"
                " [for (k = [function(x) x, function(x) -x]) k(4)], sq(5));"),
            Lines({"ECHO: 6, 2, [4, -4], 25"}));
  // A named argument that is not a parameter still becomes a variable of the module's scope
  // (with OpenSCAD's warning), and a function value in it can be called: 1 + 1 = 2.
  EXPECT_EQ(Log("module m() echo(q(1));\nm(q = function(x) x + 1);"),
            Lines({"WARNING: variable \"q\" not specified as parameter in file t.scad, line 2",
                   "ECHO: 2"}));
  // A user function named like a built-in replaces it, even where it is defined later.
  EXPECT_EQ(Log("echo(sin(30));\nfunction sin(x) = 42;"), Lines({"ECHO: 42"}));
}

TEST(ScadEvalFastPaths, BuiltinsOfOneNumber) {
  // sin(30) = 0.5, cos(60) = 0.5, sqrt(16) = 4, floor(x = 2.5) = 2 (the name is ignored),
  // abs(-3) = 3, round(-2.5) = -3 (half away from zero).
  EXPECT_EQ(Log("echo(sin(30), cos(60), sqrt(16), floor(x = 2.5), abs(-3), round(-2.5));"),
            Lines({"ECHO: 0.5, 0.5, 4, 2, 3, -3"}));
  // Not a number: the handler's warning and undef, as before.
  EXPECT_EQ(Log("echo(sqrt(\"a\"));"),
            Lines({"WARNING: sqrt() parameter could not be converted: argument 0: expected "
                   "number, found string (\"a\") in file t.scad, line 1",
                   "ECHO: undef"}));
}

TEST(ScadEvalFastPaths, PositionalArgumentsAndDefaults) {
  // Missing trailing arguments take their defaults (or undef); too many positional ones warn.
  EXPECT_EQ(Log("function f(a, b = 10, c) = [a, b, c];\necho(f(1), f(1, 2), f(1, 2, 3));"),
            Lines({"ECHO: [1, 10, undef], [1, 2, undef], [1, 2, 3]"}));
  EXPECT_EQ(
      Log("function g(a) = a;\necho(g(1, 2));"),
      Lines({"WARNING: Too many unnamed arguments supplied in file t.scad, line 2", "ECHO: 1"}));
}

TEST(ScadEvalFastPaths, ScopesOfMoreThanFourVariables) {
  // 1 + 2 + 3 + 4 + 5 + 6 = 21; let of six bindings, each from the one before: 1, 2, 4, ...
  EXPECT_EQ(Log("function f(a, b, c, d, e, g) = a + b + c + d + e + g;\n"
                "echo(f(1, 2, 3, 4, 5, 6), let(p = 1, q = 2 * p, r = 2 * q, s = 2 * r, t = 2 * s,"
                " u = 2 * t) [p, q, r, s, t, u]);"),
            Lines({"ECHO: 21, [1, 2, 4, 8, 16, 32]"}));
}

TEST(ScadEvalFastPaths, ClosuresCapturingTheirOwnScope) {
  // A closure stored in the scope it captured, and one returned from a call of it: 3 + 4.
  EXPECT_EQ(Log("add = function(a) function(b) a + b;\nplus3 = add(3);\necho(plus3(4));"),
            Lines({"ECHO: 7"}));
}

}  // namespace
}  // namespace coons::io
