// The committed corpus of malformed mesh files (tests/io/malformed/): each is refused with an
// error located where the file goes wrong. expected.tsv gives the place, worked out by hand
// from each file's bytes (line:col, or the byte offset of the bad value or count).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "coons/io/mesh_readers.h"

namespace coons::io {
namespace {

namespace fs = std::filesystem;

TEST(MalformedMeshFiles, EachGivesALocatedError) {
  const fs::path dir = fs::path(COONS_SOURCE_DIR) / "tests/io/malformed";
  std::ifstream in(dir / "expected.tsv");
  ASSERT_TRUE(in) << "missing " << (dir / "expected.tsv");
  std::string line;
  int cases = 0;
  std::set<std::string> listed;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::stringstream ss(line);
    std::string file, where, phrase;
    std::getline(ss, file, '\t');
    std::getline(ss, where, '\t');
    std::getline(ss, phrase);
    listed.insert(file);
    const std::string path = (dir / file).string();
    auto r = ReadMeshFile(path);
    ASSERT_FALSE(r.ok()) << file << " was accepted";
    const std::string text = r.error().ToString();
    const std::string located =
        where.rfind("byte ", 0) == 0 ? path + ": at " + where + ": " : path + ":" + where + ": ";
    EXPECT_EQ(text.rfind(located, 0), 0u) << file << ": " << text;
    EXPECT_NE(text.find(phrase), std::string::npos) << file << ": " << text;
    ++cases;
  }
  EXPECT_EQ(cases, 24);
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().filename() == "expected.tsv") continue;
    EXPECT_TRUE(listed.count(e.path().filename().string())) << e.path() << " has no expectation";
  }
}

}  // namespace
}  // namespace coons::io
