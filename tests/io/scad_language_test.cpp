// The scene language's parser and evaluator: expected echo output derived by hand from
// OpenSCAD's rules (scoping, $-variables, recursion, tail calls, comprehensions, include/use,
// limits).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "coons/io/scene_reader.h"

namespace coons::io {
namespace {

SceneReadOptions EchoOnly() {
  SceneReadOptions o;
  o.buildCsg = false;
  return o;
}

// The log as OpenSCAD's .echo file lines.
std::vector<std::string> Log(const std::string& text, SceneReadOptions options = EchoOnly(),
                             const std::string& file = "t.scad") {
  SceneReport r = EvaluateScene(text, file, options);
  std::vector<std::string> out;
  for (const SceneDiagnostic& d : r.log) out.push_back(FormatOpenScadLine(d));
  return out;
}

using Lines = std::vector<std::string>;

TEST(ScadLanguage, PrecedenceAndAssociativity) {
  // 2 + 3 * 4 = 14; (2 + 3) * 4 = 20; -2 ^ 2 = -(2^2) = -4; 2 ^ 3 ^ 2 = 2^9 = 512;
  // 10 - 4 - 3 = 3 (left); 1 < 2 == true; true || false && false = true; 7 % 3 = 1.
  EXPECT_EQ(Log("echo(2 + 3 * 4, (2 + 3) * 4, -2 ^ 2, 2 ^ 3 ^ 2, 10 - 4 - 3, 1 < 2 == true,"
                " true || false && false, 7 % 3, 1 ? 2 : 3 ? 4 : 5);"),
            Lines({"ECHO: 14, 20, -4, 512, 3, true, true, 1, 2"}));
  // Bitwise (development branch): 6 & 3 = 2, 6 | 3 = 7, 1 << 4 = 16, 256 >> 2 = 64.
  EXPECT_EQ(Log("echo(6 & 3, 6 | 3, 1 << 4, 256 >> 2);"), Lines({"ECHO: 2, 7, 16, 64"}));
}

TEST(ScadLanguage, LastAssignmentWinsAndTakesTheFirstOnesPlace) {
  // b is evaluated where a was first assigned, with a's last value: b = 3 * 10.
  EXPECT_EQ(Log("a = 1;\nb = a * 10;\necho(a, b);\na = 3;\n"),
            Lines({"WARNING: \"a\" was assigned on line 1 but was overwritten in file t.scad, "
                   "line 4",
                   "ECHO: 3, 30"}));
  // A block's assignments are its own; the outer value is unchanged.
  EXPECT_EQ(Log("x = 1;\nunion() { x = 2; echo(x); }\necho(x);"), Lines({"ECHO: 2", "ECHO: 1"}));
}

TEST(ScadLanguage, SpecialVariablesAreDynamicallyScoped) {
  // $r set at the call is seen by the module called from inside; a plain variable is not.
  EXPECT_EQ(Log("module inner() echo($r);\nmodule outer() inner();\nouter($r = 5);\n"
                "function f() = $r;\necho(f(), let($r = 7) f());"),
            Lines({"ECHO: 5", "WARNING: Ignoring unknown variable \"$r\" in file t.scad, line 4",
                   "ECHO: undef, 7"}));
  EXPECT_EQ(Log("echo($fn, $fa, $fs);"), Lines({"ECHO: 0, 12, 2"}));
}

TEST(ScadLanguage, DefinitionsAreHoistedAndLexical) {
  // f is called before its definition; g sees the x of its own scope, not the caller's.
  EXPECT_EQ(Log("echo(f(2));\nfunction f(x) = x + 1;\nx = 10;\nfunction g() = x;\n"
                "module m() { x = 20; echo(g()); }\nm();"),
            Lines({"ECHO: 3", "ECHO: 10"}));
}

TEST(ScadLanguage, RecursionAndTailCalls) {
  // sum 1..2000 = 2001000; tail-recursive sum 1..1000000 = 500000500000 (printed with six
  // significant digits: 5.00001e+11); the tail loop takes a million iterations without
  // growing the stack.
  EXPECT_EQ(Log("function s(n) = n == 0 ? 0 : n + s(n - 1);\n"
                "function t(n, acc = 0) = n == 0 ? acc : let(m = n - 1) t(m, acc + n);\n"
                "echo(s(2000), t(1000000));"),
            Lines({"ECHO: 2.001e+6, 5.00001e+11"}));
  // Endless recursion is a located error, never a crash.
  Lines crash = Log("function crash(n) = 1 + crash(n + 1);\necho(crash(0));");
  ASSERT_GE(crash.size(), 1u);
  EXPECT_EQ(crash[0], "ERROR: Recursion detected calling function 'crash' in file t.scad, line 1");
  Lines tail = Log("function crash() = crash();\necho(crash());");
  ASSERT_GE(tail.size(), 2u);
  EXPECT_EQ(tail[0], "ERROR: Recursion detected calling function 'crash' in file t.scad, line 1");
  EXPECT_EQ(tail[1], "TRACE: called by 'crash' in file t.scad, line 1");
  Lines mod = Log("module m() m();\nm();");
  ASSERT_GE(mod.size(), 1u);
  // Located at the innermost call, the one in m's body.
  EXPECT_EQ(mod[0], "ERROR: Recursion detected calling module 'm' in file t.scad, line 1");
}

TEST(ScadLanguage, TracesOfDeepRecursionStayBounded) {
  // A module recursing on a growing vector (OpenSCAD's issue 1407): every frame's "call of"
  // line would print a vector as deep as the frame, quadratic in the depth. Only the first 12
  // and the last 12 lines of frames are printed, and only those are formatted.
  SceneReadOptions o = EchoOnly();
  o.traceUserModuleParameters = true;
  Lines log = Log("rec();\nmodule rec(a = 1) {\n  rec([a, 10, 10]);\n}\n", o);
  ASSERT_EQ(log.size(), 1u + 12 + 1 + 12);
  EXPECT_EQ(log[0], "ERROR: Recursion detected calling module 'rec' in file t.scad, line 2");
  // Each frame gives two lines: the call in the body and the call of the module.
  EXPECT_EQ(log[1], "TRACE: called by 'rec' in file t.scad, line 3");
  EXPECT_EQ(log[2].substr(0, 24), "TRACE: call of 'rec(a = ");
  EXPECT_EQ(log[13].substr(0, 23), "TRACE:   *** Excluding ");
  // The outermost frames, innermost first: the last is the top-level call.
  EXPECT_EQ(log[22], "TRACE: call of 'rec(a = [1, 10, 10])' in file t.scad, line 2");
  EXPECT_EQ(log[23], "TRACE: called by 'rec' in file t.scad, line 3");
  EXPECT_EQ(log[24], "TRACE: call of 'rec(a = 1)' in file t.scad, line 2");
  EXPECT_EQ(log[25], "TRACE: called by 'rec' in file t.scad, line 1");
}

TEST(ScadLanguage, ListComprehensions) {
  EXPECT_EQ(Log("echo([for (i = [1:3]) i * i], [for (i = [0:5]) if (i % 2 == 0) i else -i],"
                " [for (i = [1, 2], j = [10, 20]) i + j], [each [1, 2], each \"ab\"],"
                " [for (i = 0, n = 1; i < 4; i = i + 1, n = n * 2) n],"
                " [for (i = [1:2]) let(k = i * 10) each [k, k + 1]]);"),
            Lines({"ECHO: [1, 4, 9], [0, -1, 2, -3, 4, -5], [11, 21, 12, 22], [1, 2, \"a\", "
                   "\"b\"], [1, 2, 4, 8], [10, 11, 20, 21]"}));
  // Function literals capture their scope.
  EXPECT_EQ(Log("k = 3;\nadd = function(x) x + k;\necho(add(4), [for (f = [add]) f(1)]);"),
            Lines({"ECHO: 7, [4]"}));
}

TEST(ScadLanguage, ModulesChildrenAndParentModules) {
  EXPECT_EQ(Log("module two() { echo($children); children(1); }\n"
                "two() { echo(\"a\"); echo(\"b\"); }\n"
                "module p() echo(parent_module(1), $parent_modules);\nmodule q() p();\nq();"),
            Lines({"ECHO: 2", "ECHO: \"b\"", "ECHO: \"q\", 2"}));
}

TEST(ScadLanguage, AssertMessagesPrintTheExpression) {
  Lines log = Log("a = 30; b = 5;\nassert(a < 20 && b < 20, \"too big\");");
  ASSERT_EQ(log.size(), 2u);
  EXPECT_EQ(log[0],
            "ERROR: Assertion '((a < 20) && (b < 20))' failed: \"too big\" in file t.scad, line 2");
  EXPECT_EQ(log[1], "TRACE: called by 'assert' in file t.scad, line 2");
}

TEST(ScadLanguage, DefinesOverrideTheFile) {
  SceneReadOptions o = EchoOnly();
  o.defines = {"size=[1, 2] * 2", "name=\"x\""};
  EXPECT_EQ(Log("size = 1;\nname = \"a\";\necho(size, name);", o), Lines({"ECHO: [2, 4], \"x\""}));
}

TEST(ScadLanguage, LimitsAreLocatedErrors) {
  Lines loop = Log("echo([for (i = 0; i >= 0; i = i + 1) i]);");
  ASSERT_GE(loop.size(), 1u);
  EXPECT_EQ(loop[0], "ERROR: For loop counter exceeded limit in file t.scad, line 1");
  SceneReadOptions small = EchoOnly();
  small.limits.maxListElements = 1000;
  Lines big = Log("v = [for (i = [0:1], j = [0:999]) i];", small);
  ASSERT_GE(big.size(), 1u);
  EXPECT_EQ(big[0], "ERROR: list has more than 1000 elements in file t.scad, line 1");
  EXPECT_EQ(Log("for (i = [0:1e7]) echo(i);"),
            Lines({"WARNING: Bad range parameter in for statement: too many elements (10000001) "
                   "in file t.scad, line 1"}));
  auto deep = ParseScene(std::string(20000, '(') + "1" + std::string(20000, ')') + ";", "t.scad");
  ASSERT_FALSE(deep.ok());
  EXPECT_EQ(deep.error().code(), ErrorCode::kParse);
}

TEST(ScadLanguage, IncludeAndUseFollowTheSearchPath) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "coons_scad_include_test";
  fs::create_directories(dir / "lib");
  std::ofstream(dir / "inc.scad") << "inc_var = 4;\nfunction inc_f() = 1;\n";
  std::ofstream(dir / "lib" / "used.scad")
      << "used_var = 5;\nfunction used_f() = used_var * 2;\nmodule used_m() echo(\"m\");\n"
         "echo(\"never\");\n";
  SceneReadOptions o = EchoOnly();
  o.libraryPaths = {(dir / "lib").string()};
  // include brings everything; use only modules and functions (which still see their own
  // file's variables); the library folder is searched after the file's own folder.
  Lines log =
      Log("include <inc.scad>\nuse <used.scad>\necho(inc_var, inc_f(), used_f());\n"
          "used_m();\necho(used_var);\ninclude <missing.scad>",
          o, (dir / "main.scad").string());
  const std::string main = (dir / "main.scad").string();
  EXPECT_EQ(log,
            Lines({"WARNING: Can't find include file 'missing.scad'. in file " + main + ", line 6",
                   "ECHO: 4, 1, 10", "ECHO: \"m\"",
                   "WARNING: Ignoring unknown variable \"used_var\" in file " + main + ", line 5",
                   "ECHO: undef"}));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace coons::io
