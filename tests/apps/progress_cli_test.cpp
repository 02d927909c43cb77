// The CLI's progress line: drawn in place on a terminal (a pseudo-terminal here), never on a
// pipe or file unless asked. COONS_PROGRESS_DELAY_MS replaces the 0.5 s delay, so that nothing
// here depends on how long the work takes.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <pty.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "coons/io/mesh_readers.h"
#include "coons/kernel/mesh_measures.h"

namespace coons {
namespace {

namespace fs = std::filesystem;

struct Captured {
  int code = -1;
  std::string output;
};

// Runs `command` (a shell command line) with stdin, stdout and stderr on a new
// pseudo-terminal, 200 columns wide, and returns everything it wrote there.
Captured RunOnTerminal(const std::string& command) {
  Captured r;
  winsize ws{};
  ws.ws_col = 200;
  ws.ws_row = 50;
  int master = -1;
  const pid_t pid = ::forkpty(&master, nullptr, nullptr, &ws);
  if (pid < 0) return r;
  if (pid == 0) {
    ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  char buf[4096];
  for (;;) {
    const ssize_t n = ::read(master, buf, sizeof buf);
    if (n > 0) {
      r.output.append(buf, static_cast<std::size_t>(n));
    } else if (n < 0 && errno == EINTR) {
      continue;
    } else {
      break;  // EIO once the child side is closed
    }
  }
  ::close(master);
  int status = 0;
  ::waitpid(pid, &status, 0);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

// Runs `command` with stderr (and stdout) redirected to a file, and returns that file.
Captured RunToFile(const std::string& command, const fs::path& file) {
  Captured r;
  const int status = std::system((command + " >" + file.string() + " 2>&1 </dev/null").c_str());
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(file, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  r.output = ss.str();
  return r;
}

fs::path Scratch() {
  fs::path d = fs::temp_directory_path() / ("coons_progress_test_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

// The Menger sponge of ../shared/peers/cases.mjs (tests/csg/menger_sponge.h) as a scene:
// the unit cube minus 3 + 27 bars at level 2, one difference of 31 operands.
std::string MengerScene(int level) {
  std::string text = "difference() {\n  cube(size = [1, 1, 1]);\n";
  char line[256];
  int n = 1;
  for (int k = 1; k <= level; ++k, n *= 3) {
    const double d = 3.0 * n;
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        const double loI = (3.0 * i + 1) / d, hiI = (3.0 * i + 2) / d;
        const double loJ = (3.0 * j + 1) / d, hiJ = (3.0 * j + 2) / d;
        const double wI = hiI - loI, wJ = hiJ - loJ;
        const double bars[3][6] = {
            {-1, loI, loJ, 3, wI, wJ}, {loI, -1, loJ, wI, 3, wJ}, {loI, loJ, -1, wI, wJ, 3}};
        for (const auto& b : bars) {
          std::snprintf(line, sizeof line,
                        "  translate([%.17g, %.17g, %.17g]) cube(size = [%.17g, %.17g, %.17g]);\n",
                        b[0], b[1], b[2], b[3], b[4], b[5]);
          text += line;
        }
      }
    }
  }
  return text + "}\n";
}

class ProgressCli : public ::testing::Test {
 protected:
  void SetUp() override {
    scene_ = (Scratch() / "menger2.scad").string();
    std::ofstream(scene_) << MengerScene(2);
  }
  // The CLI with the progress delay replaced by `delayMs`.
  static std::string Cli(const std::string& args, const std::string& delayMs = "0") {
    return "COONS_PROGRESS_DELAY_MS=" + delayMs + " " + COONS_CLI + " " + args;
  }
  std::string Export(const std::string& name, const std::string& extra = "") const {
    return "export " + scene_ + " -o " + (Scratch() / name).string() + extra;
  }
  static void ExpectSponge(const std::string& name) {
    auto mesh = io::ReadMesh((Scratch() / name).string());
    ASSERT_TRUE(mesh.ok()) << mesh.error().ToString();
    EXPECT_NEAR(kernel::SignedVolume(*mesh), (20.0 / 27.0) * (20.0 / 27.0), 1e-9);
  }
  std::string scene_;
};

constexpr const char* kClear = "\r\x1b[K";

TEST_F(ProgressCli, ExportOnATerminalDrawsOneLineInPlaceAndClearsIt) {
  Captured r = RunOnTerminal(Cli(Export("tty.obj")));
  ASSERT_EQ(r.code, 0) << r.output;
  ExpectSponge("tty.obj");
  // The first report is always drawn (no delay, nothing drawn before): the first leaf.
  EXPECT_NE(r.output.find("\rcoons: evaluating   0%  difference: leaves"), std::string::npos)
      << r.output;
  // Every redraw starts with \r and ends clearing the rest of the line; none ends in a newline.
  std::size_t pos = 0, draws = 0;
  while ((pos = r.output.find("\rcoons: evaluating", pos)) != std::string::npos) {
    const std::size_t end = r.output.find("\x1b[K", pos);
    ASSERT_NE(end, std::string::npos);
    EXPECT_EQ(r.output.substr(pos, end - pos).find('\n'), std::string::npos);
    ++draws;
    pos = end;
  }
  EXPECT_GE(draws, 1u);
  // The line is erased at the end: the last thing written is the clear.
  const std::size_t lastDraw = r.output.rfind("\rcoons: evaluating");
  const std::size_t lastClear = r.output.rfind(kClear);
  ASSERT_NE(lastClear, std::string::npos);
  EXPECT_GT(lastClear, lastDraw);
  EXPECT_EQ(r.output.find_first_not_of("\r\n", lastClear + std::string(kClear).size()),
            std::string::npos);
}

TEST_F(ProgressCli, ExportToAFileOrPipePrintsNoProgress) {
  // Auto mode with no delay: only the missing terminal keeps the line away.
  Captured file = RunToFile(Cli(Export("file.obj")), Scratch() / "file.err");
  ASSERT_EQ(file.code, 0) << file.output;
  EXPECT_EQ(file.output, "");
  ExpectSponge("file.obj");
  Captured pipe = RunToFile(Cli(Export("pipe.obj")) + " 2>&1 | cat", Scratch() / "pipe.err");
  ASSERT_EQ(pipe.code, 0) << pipe.output;
  EXPECT_EQ(pipe.output, "");
}

TEST_F(ProgressCli, ProgressModesOverrideTheTerminalTest) {
  // never: nothing, even on a terminal.
  Captured never = RunOnTerminal(Cli(Export("never.obj", " --progress=never")));
  ASSERT_EQ(never.code, 0) << never.output;
  EXPECT_EQ(never.output.find("coons: "), std::string::npos) << never.output;
  // always: on a file too, erased with spaces (no terminal escapes in a file).
  Captured always = RunToFile(Cli(Export("always.obj", " --progress=always"), "600000"),
                              Scratch() / "always.err");
  ASSERT_EQ(always.code, 0) << always.output;
  EXPECT_EQ(always.output.rfind("\rcoons: evaluating   0%  difference: leaves", 0), 0u)
      << always.output;
  EXPECT_EQ(always.output.find('\x1b'), std::string::npos);
  EXPECT_EQ(always.output.back(), '\r');
  ExpectSponge("always.obj");
  // auto waits for the delay: with a delay of 10 minutes nothing shows on a terminal.
  Captured later = RunOnTerminal(Cli(Export("later.obj"), "600000"));
  ASSERT_EQ(later.code, 0) << later.output;
  EXPECT_EQ(later.output.find("coons: "), std::string::npos) << later.output;
  // An unknown mode is a usage error.
  EXPECT_EQ(RunToFile(Cli(Export("bad.obj", " --progress=sometimes")), Scratch() / "bad.err").code,
            2);
}

TEST_F(ProgressCli, RenderDrawsWithTheSameLine) {
  const std::string png = (Scratch() / "tty.png").string();
  Captured r = RunOnTerminal(Cli("render " + scene_ + " -o " + png + " --size 64x48"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(fs::exists(png));
  EXPECT_NE(r.output.find("\rcoons: evaluating   0%"), std::string::npos) << r.output;
  const std::size_t render = r.output.find("\rcoons: rendering ");
  ASSERT_NE(render, std::string::npos) << r.output;
  EXPECT_NE(r.output.find("\x1b[K", render), std::string::npos);
  EXPECT_GT(r.output.rfind(kClear), r.output.rfind("\rcoons: rendering"));
}

TEST_F(ProgressCli, HelpDocumentsTheOption) {
  for (const char* sub : {"export", "render", "info", "voxelize"}) {
    Captured h = RunToFile(std::string(COONS_CLI) + " " + sub + " --help", Scratch() / "help.txt");
    EXPECT_EQ(h.code, 0);
    EXPECT_NE(h.output.find("--progress"), std::string::npos) << sub;
    EXPECT_NE(h.output.find("always"), std::string::npos) << sub;
  }
}

}  // namespace
}  // namespace coons
