// The evaluator's direct call paths keep OpenSCAD's rules: a call with positional arguments
// only binds them straight into the callee's scope (arguments evaluated in the caller's
// scope, defaults in the callee's, after the arguments), tail calls still loop, a one-number
// built-in goes straight to its number function unless a user function has its name.
// Expected values worked out by hand from OpenSCAD's rules.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "coons/io/scene_reader.h"

namespace coons::io {
namespace {

std::vector<std::string> Log(const std::string& text, const std::string& path = "t.scad") {
  SceneReadOptions o;
  o.buildCsg = false;
  SceneReport r = EvaluateScene(text, path, o);
  std::vector<std::string> out;
  for (const SceneDiagnostic& d : r.log) out.push_back(FormatOpenScadLine(d));
  return out;
}

using Lines = std::vector<std::string>;

TEST(ScadCallPaths, PositionalArgumentsAreEvaluatedInTheCallersScope) {
  // h(x + 1) with the caller's x = 5 binds the parameter x = 6; the default y = x reads the
  // callee's x, 6.
  EXPECT_EQ(Log("x = 5;\nfunction h(x, y = x) = [x, y];\necho(h(x + 1));\n"),
            (Lines{"ECHO: [6, 6]"}));
}

TEST(ScadCallPaths, DefaultsSeeTheEarlierParameters) {
  // g(3): b = 3 * 2 = 6, a + b = 9; g(3, 1) = 3 + 1 = 4.
  const Lines log = Log("function g(a, b = a * 2) = a + b;\necho(g(3), g(3, 1));\n");
  EXPECT_EQ(log, (Lines{"ECHO: 9, 4"}));
}

TEST(ScadCallPaths, TailCallsAfterADirectCallStillLoop) {
  // 1 + 2 + ... + 100000 = 5000050000 (echoed to 6 digits, as OpenSCAD's development branch
  // prints it, and as its 2021.01 output in ../shared/peers/scad-eval shows), 100000 calls
  // deep: more than the stack would allow unrolled.
  EXPECT_EQ(Log("function t(n, acc = 0) = n == 0 ? acc : t(n - 1, acc + n);\necho(t(100000));\n"),
            (Lines{"ECHO: 5.00005e+9"}));
}

TEST(ScadCallPaths, ATailCallsDefaultsSeeTheDynamicVariablesAtItsSite) {
  // c(3): k = $m = 10; then let($m = 3) c(2) in tail position: c(2)'s default k reads the
  // $m of its call site, 3; so on down to c(0), called under $m = 1, which returns k = 1.
  EXPECT_EQ(Log("$m = 10;\nfunction c(n, k = $m) = n == 0 ? k : let($m = n) c(n - 1);\n"
                "echo(c(3));\n"),
            (Lines{"ECHO: 1"}));
}

TEST(ScadCallPaths, NamedArgumentsInATailCall) {
  // u(4): named arguments in any order: 4 + 3 + 2 + 1 = 10.
  EXPECT_EQ(Log("function u(n, acc = 0) = n == 0 ? acc : u(acc = acc + n, n = n - 1);\n"
                "echo(u(4));\n"),
            (Lines{"ECHO: 10"}));
}

TEST(ScadCallPaths, DynamicVariablesOfTheCallerAreVisible) {
  // $v is dynamically scoped: the callee sees the caller's let binding.
  EXPECT_EQ(Log("function s(k) = $v * k;\necho(let($v = 3) s(2));\n"), (Lines{"ECHO: 6"}));
}

TEST(ScadCallPaths, RecursionThroughADefaultIsCaught) {
  // d() evaluates its default d() before any body: the recursion limit stops it with an
  // error, not a crash.
  SceneReadOptions o;
  o.buildCsg = false;
  SceneReport r = EvaluateScene("function d(x = d()) = x;\necho(d());\n", "t.scad", o);
  bool recursion = false;
  for (const SceneDiagnostic& d : r.log)
    recursion = recursion || FormatOpenScadLine(d).find(
                                 "Recursion detected calling function 'd'") != std::string::npos;
  EXPECT_TRUE(recursion);
}

TEST(ScadCallPaths, AUserFunctionNamedLikeABuiltinWins) {
  // The user's sin, not the built-in; cos stays the built-in (cos(60) = 0.5 exactly).
  EXPECT_EQ(Log("function sin(x) = 42 + x;\necho(sin(30), cos(60), sin(cos(0)));\n"),
            (Lines{"ECHO: 72, 0.5, 43"}));
}

TEST(ScadCallPaths, BuiltInWarningsNameTheFileOfEachCall) {
  // The same built-in call at the same depth, from the main file, then from a use<>d file,
  // then from the main file again: each warning names its own file and line (the recycled
  // argument locations must not keep the previous call's file).
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "coons_scad_call_paths_test";
  fs::create_directories(dir);
  std::ofstream(dir / "lib.scad") << "function lw() = cross([1], [2]);\n";
  const std::string main = (dir / "main.scad").string();
  const Lines log =
      Log("use <lib.scad>\necho(cross([1], [2]));\necho(lw());\necho(cross([1], [2]));\n", main);
  const std::string warning = "WARNING: Invalid vector size of parameter for cross() in file ";
  ASSERT_EQ(log.size(), 6u);
  EXPECT_EQ(log[0], warning + main + ", line 2");
  EXPECT_EQ(log[1], "ECHO: undef");
  EXPECT_EQ(log[2], warning + "lib.scad, line 1");
  EXPECT_EQ(log[3], "ECHO: undef");
  EXPECT_EQ(log[4], warning + main + ", line 4");
  EXPECT_EQ(log[5], "ECHO: undef");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace coons::io
