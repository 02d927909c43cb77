// The documentation cannot drift from the tool: every `$ coons ...` example in README.md and
// docs/*.md is run with the real binary and its output compared with what the page shows,
// and every picture README.md shows is rendered again with the command README.md gives for
// it and compared pixel for pixel with the committed file.
//
// An example is a line "$ coons ARGS" inside a ``` block; the lines after it, up to the next
// "$ " line or the end of the block, are its standard output. A line "..." stands for any
// number of lines (as in Python's doctest), so a page can show the part of a long output
// that matters. Commands run from the repository root, as a reader would type them.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "coons/io/png.h"

namespace coons {
namespace {

namespace fs = std::filesystem;

const fs::path kSource = COONS_SOURCE_DIR;

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    while (!line.empty() && (line.back() == ' ' || line.back() == '\r')) line.pop_back();
    out.push_back(line);
  }
  return out;
}

std::string ReadText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string Join(const std::vector<std::string>& lines) {
  std::string s;
  for (const std::string& l : lines) s += l + "\n";
  return s;
}

struct Example {
  std::string page;  // path relative to the repository root
  int line = 0;      // 1-based line of the "$ coons" command
  std::string args;  // what follows "coons "
  std::vector<std::string> expected;
};

std::vector<Example> ExamplesIn(const fs::path& page) {
  std::vector<Example> out;
  const std::vector<std::string> lines = Lines(ReadText(page));
  bool inBlock = false;
  Example* current = nullptr;
  auto finish = [&] {
    if (current)
      while (!current->expected.empty() && current->expected.back().empty())
        current->expected.pop_back();
    current = nullptr;
  };
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string& l = lines[i];
    if (l.rfind("```", 0) == 0) {
      finish();
      inBlock = !inBlock;
      continue;
    }
    if (!inBlock) continue;
    if (l.rfind("$ ", 0) == 0) {
      finish();
      if (l.rfind("$ coons ", 0) == 0) {
        out.push_back({fs::relative(page, kSource).string(),
                       static_cast<int>(i + 1),
                       l.substr(std::string("$ coons ").size()),
                       {}});
        current = &out.back();
      }
      continue;
    }
    if (current) current->expected.push_back(l);
  }
  return out;
}

// Whether `actual` matches `expected`, where an expected line "..." matches any run of lines.
bool Matches(const std::vector<std::string>& expected, std::size_t e,
             const std::vector<std::string>& actual, std::size_t a) {
  if (e == expected.size()) return a == actual.size();
  if (expected[e] == "...") {
    for (std::size_t k = a; k <= actual.size(); ++k)
      if (Matches(expected, e + 1, actual, k)) return true;
    return false;
  }
  return a < actual.size() && expected[e] == actual[a] && Matches(expected, e + 1, actual, a + 1);
}

struct CoonsRun {
  int code = -1;
  std::string out;  // standard output
  std::string err;  // standard error
};

// Runs `coons ARGS` through the shell (as a reader would type it) from the repository root.
CoonsRun RunCoons(const std::string& args) {
  const fs::path errFile =
      fs::temp_directory_path() / ("coons_readme_test_" + std::to_string(::getpid()) + ".err");
  const std::string cmd = "cd '" + kSource.string() + "' && '" + COONS_CLI + "' " + args + " 2>'" +
                          errFile.string() + "'";
  CoonsRun r;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) r.out.append(buf, n);
  const int status = ::pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.err = ReadText(errFile);
  fs::remove(errFile);
  return r;
}

std::vector<fs::path> Pages() {
  std::vector<fs::path> pages = {kSource / "README.md"};
  for (const auto& e : fs::directory_iterator(kSource / "docs"))
    if (e.path().extension() == ".md") pages.push_back(e.path());
  std::sort(pages.begin() + 1, pages.end());
  return pages;
}

TEST(Readme, ExamplesPrintWhatThePagesShow) {
  std::vector<Example> examples;
  for (const fs::path& page : Pages()) {
    std::vector<Example> more = ExamplesIn(page);
    examples.insert(examples.end(), more.begin(), more.end());
  }
  // README.md shows at least `coons --help` and `coons info examples/demo.scad`.
  ASSERT_GE(examples.size(), 2u);
  for (const Example& ex : examples) {
    SCOPED_TRACE(ex.page + ":" + std::to_string(ex.line) + ": $ coons " + ex.args);
    const CoonsRun r = RunCoons(ex.args);
    EXPECT_EQ(r.code, 0) << r.err;
    std::vector<std::string> actual = Lines(r.out);
    while (!actual.empty() && actual.back().empty()) actual.pop_back();  // as on the page
    EXPECT_TRUE(Matches(ex.expected, 0, actual, 0))
        << "the page shows:\n"
        << Join(ex.expected) << "the tool prints:\n"
        << Join(actual) << "(update the page; \"...\" stands for any number of lines)";
  }
}

TEST(Readme, PicturesAreWhatTheirCommandsRender) {
  const std::string readme = ReadText(kSource / "README.md");
  // Every picture the README shows...
  std::set<std::string> pictures;
  const std::regex shown(R"(!\[[^\]]*\]\((docs/images/[A-Za-z0-9_.-]+\.png)\))");
  for (auto it = std::sregex_iterator(readme.begin(), readme.end(), shown);
       it != std::sregex_iterator(); ++it)
    pictures.insert((*it)[1]);
  ASSERT_FALSE(pictures.empty());
  // ...has a line "coons render ... -o docs/images/NAME.png ..." that makes it.
  std::map<std::string, std::string> commands;
  const std::regex made(R"(^coons (render .* -o (docs/images/[A-Za-z0-9_.-]+\.png).*)$)");
  for (const std::string& line : Lines(readme)) {
    std::smatch m;
    if (std::regex_match(line, m, made)) commands[m[2]] = m[1];
  }
  const fs::path scratch =
      fs::temp_directory_path() / ("coons_readme_images_" + std::to_string(::getpid()));
  fs::create_directories(scratch);
  for (const std::string& picture : pictures) {
    SCOPED_TRACE(picture);
    auto command = commands.find(picture);
    ASSERT_NE(command, commands.end())
        << "README.md shows " << picture << " but gives no `coons render ... -o " << picture
        << "` command for it";
    const fs::path out = scratch / fs::path(picture).filename();
    std::string args = command->second;
    args.replace(args.find(picture), picture.size(), out.string());
    const CoonsRun r = RunCoons(args);
    ASSERT_EQ(r.code, 0) << "coons " << args << "\n" << r.err;
    auto rendered = io::ReadPng(out.string());
    auto committed = io::ReadPng((kSource / picture).string());
    ASSERT_TRUE(rendered.ok()) << rendered.error().ToString();
    ASSERT_TRUE(committed.ok()) << committed.error().ToString();
    ASSERT_EQ(rendered->width, committed->width);
    ASSERT_EQ(rendered->height, committed->height);
    ASSERT_EQ(rendered->channels, committed->channels);
    std::size_t differing = 0;
    int largest = 0;
    const int c = rendered->channels;
    for (std::size_t i = 0; i < rendered->pixels.size(); i += c) {
      int d = 0;
      for (int k = 0; k < c; ++k)
        d = std::max(d, std::abs(int{rendered->pixels[i + k]} - int{committed->pixels[i + k]}));
      differing += d > 0;
      largest = std::max(largest, d);
    }
    EXPECT_EQ(differing, 0u) << "largest difference " << largest << "/255; if the change is "
                             << "intended, regenerate the picture from the repository root: "
                             << "coons " << command->second;
  }
  fs::remove_all(scratch);
}

}  // namespace
}  // namespace coons
