// `coons echo` and `coons dump` end to end, and -D / -I on the scene-reading subcommands.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "apps/process.h"

namespace coons {
namespace {

namespace fs = std::filesystem;

struct CliResult {
  int code = -1;
  std::string out;  // what it printed (echo and dump print nothing else on success)
};

// Runs the tool with `args` (split at spaces; none of the tests' arguments has one).
CliResult Cli(const std::string& args) {
  std::vector<std::string> argv{COONS_CLI};
  std::istringstream in(args);
  for (std::string a; in >> a;) argv.push_back(a);
  test::ProcessResult p = test::RunProcess(argv, 120.0);
  return CliResult{p.exited ? p.code : -1, p.output};
}

fs::path Dir() {
  fs::path d = fs::temp_directory_path() / ("coons_scene_cli_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

std::string Write(const std::string& name, const std::string& text) {
  const fs::path p = Dir() / name;
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
  return p.string();
}

std::string Slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(SceneCli, EchoWritesOpenScadsEchoFormat) {
  const std::string f = Write("e.scad", "x = 2;\necho(\"x\", x * 3, v = [1, 2]);\necho(y);\n");
  CliResult r = Cli("echo " + f);
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(r.out,
            "ECHO: \"x\", 6, v = [1, 2]\n"
            "WARNING: Ignoring unknown variable \"y\" in file e.scad, line 3\n"
            "ECHO: undef\n");
}

TEST(SceneCli, FailedAssertExitsOneButWritesTheLog) {
  const std::string f = Write("a.scad", "echo(1);\nassert(false);\necho(2);\n");
  const std::string out = (Dir() / "a.echo").string();
  CliResult r = Cli("echo " + f + " -o " + out);
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(Slurp(out),
            "ECHO: 1\n"
            "ERROR: Assertion 'false' failed in file a.scad, line 2\n"
            "TRACE: called by 'assert' in file a.scad, line 2\n");
}

TEST(SceneCli, ExportAndInfoShowTheEchoLinesAndWarnings) {
  // As OpenSCAD does while exporting: the log in evaluation order (top-level assignments run
  // before the statements), warnings with their source line.
  const std::string f = Write("x.scad", "echo(\"n\", n);\nn = m;\ncube(1);\n");
  const std::string expected = "ECHO: \"n\", undef\n";
  CliResult r = Cli("export " + f + " -o " + (Dir() / "x.stl").string());
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(r.out, f + ":2:5: warning: Ignoring unknown variable \"m\"\n"
                       "  n = m;\n"
                       "      ^\n"
                       "ECHO: \"n\", undef\n");
  EXPECT_NE(Cli("info " + f).out.find(expected), std::string::npos);
}

TEST(SceneCli, DefinesAndLibraryPaths) {
  Write("lib/util.scad", "function twice(v) = 2 * v;\n");
  const std::string f = Write("d.scad", "use <util.scad>\nn = 1;\necho(twice(n));\n");
  CliResult r = Cli("echo -D n=21 -I " + (Dir() / "lib").string() + " " + f);
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(r.out, "ECHO: 42\n");
  // A -D value is an expression; a syntax error in it is bad input.
  EXPECT_EQ(Cli("echo -D n=( " + f).code, 1);
}

TEST(SceneCli, DumpPrintsTheCsgTree) {
  const std::string f =
      Write("t.scad", "module peg(h) translate([0, 0, h]) cube(1);\nfor (i = [1:2]) peg(i);\n");
  CliResult r = Cli("dump " + f);
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(r.out,
            "group() {\n"
            "\tgroup() {\n"
            "\t\tmultmatrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 1], [0, 0, 0, 1]]) {\n"
            "\t\t\tcube(size = [1, 1, 1], center = false);\n"
            "\t\t}\n"
            "\t}\n"
            "\tgroup() {\n"
            "\t\tmultmatrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 2], [0, 0, 0, 1]]) {\n"
            "\t\t\tcube(size = [1, 1, 1], center = false);\n"
            "\t\t}\n"
            "\t}\n"
            "}\n"
            "\n");
  const std::string out = (Dir() / "t.csg").string();
  EXPECT_EQ(Cli("dump " + f + " -o " + out).code, 0);
  EXPECT_EQ(Slurp(out), r.out);
  // Syntax errors are bad input; a missing file is a usage error.
  EXPECT_EQ(Cli("dump " + Write("bad.scad", "cube(1;\n")).code, 1);
  EXPECT_EQ(Cli("dump " + (Dir() / "none.scad").string()).code, 2);
}

}  // namespace
}  // namespace coons
