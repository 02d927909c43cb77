// The BPT reader and the patch network's edge topology on the teapot family, against the
// counts in ../shared/data/README.md (found there by an independent script).

#include "coons/io/bpt_format.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "coons/surfaces/patch_network.h"

namespace coons::io {
namespace {

namespace fs = std::filesystem;
using surfaces::PatchNetwork;

std::string TeapotPath(const std::string& file) {
  return std::string(COONS_SHARED_DIR) + "/data/teapot/" + file;
}

struct TeapotFacts {
  const char* file;
  int patches, shared, sameOrder, reversed, free, collapsed;
};

class TeapotTopology : public ::testing::TestWithParam<TeapotFacts> {};

TEST_P(TeapotTopology, MatchesTheDataReadme) {
  const TeapotFacts f = GetParam();
  const std::string path = TeapotPath(f.file);
  if (!fs::exists(path)) GTEST_SKIP() << path << " is absent";
  auto patches = ReadBpt(path);
  ASSERT_TRUE(patches.ok()) << patches.error().ToString();
  ASSERT_EQ(static_cast<int>(patches->size()), f.patches);
  auto net = PatchNetwork::FromBezier(*patches);
  ASSERT_TRUE(net.ok()) << net.error().ToString();
  int same = 0, rev = 0;
  for (const surfaces::SharedEdge& e : net->SharedEdges()) {
    (e.reversed ? rev : same)++;
    EXPECT_EQ(e.controlGap, 0.0);
    EXPECT_TRUE(e.consistentOrientation) << e.a.ToString() << " / " << e.b.ToString();
    EXPECT_LT(e.a.patch, e.b.patch);
  }
  EXPECT_EQ(static_cast<int>(net->SharedEdges().size()), f.shared);
  EXPECT_EQ(same, f.sameOrder);
  EXPECT_EQ(rev, f.reversed);
  EXPECT_EQ(static_cast<int>(net->FreeEdges().size()), f.free);
  EXPECT_EQ(static_cast<int>(net->CollapsedEdges().size()), f.collapsed);
  EXPECT_EQ(2 * f.shared + f.free + f.collapsed, 4 * f.patches);
  EXPECT_TRUE(net->IsConsistentlyOriented());
}

INSTANTIATE_TEST_SUITE_P(Data, TeapotTopology,
                         ::testing::Values(TeapotFacts{"teapot28.bpt", 28, 44, 44, 0, 24, 0},
                                           TeapotFacts{"teapot32.bpt", 32, 52, 48, 4, 16, 8},
                                           TeapotFacts{"teacup.bpt", 26, 46, 46, 0, 12, 0},
                                           TeapotFacts{"teaspoon.bpt", 16, 28, 28, 0, 8, 0}),
                         [](const auto& info) {
                           std::string n = info.param.file;
                           return n.substr(0, n.find('.'));
                         });

TEST(Bpt, RoundTripsExactly) {
  const std::string path = TeapotPath("teacup.bpt");
  if (!fs::exists(path)) GTEST_SKIP() << path << " is absent";
  auto patches = ReadBpt(path);
  ASSERT_TRUE(patches.ok());
  auto text = FormatBpt(*patches);
  ASSERT_TRUE(text.ok());
  auto again = ParseBpt(*text, "again.bpt");
  ASSERT_TRUE(again.ok()) << again.error().ToString();
  ASSERT_EQ(again->size(), patches->size());
  for (size_t p = 0; p < patches->size(); ++p)
    EXPECT_EQ((*again)[p].ControlPoints(), (*patches)[p].ControlPoints()) << "patch " << p;
}

TEST(Bpt, ReadsOtherDegreesInRowOrder) {
  // One biquadratic-by-linear patch: point k is P(k / 2, k % 2).
  auto p = ParseBpt("1\n2 1\n0 0 0\n0 1 0\n1 0 0\n1 1 0\n2 0 0\n2 1 1\n", "x.bpt");
  ASSERT_TRUE(p.ok()) << p.error().ToString();
  ASSERT_EQ(p->size(), 1u);
  EXPECT_EQ((*p)[0].DegreeU(), 2);
  EXPECT_EQ((*p)[0].DegreeV(), 1);
  auto corner = (*p)[0].Point(1.0, 1.0);
  ASSERT_TRUE(corner.ok());
  EXPECT_EQ(*corner, kernel::Vec3(2, 1, 1));
}

void ExpectParseError(const std::string& text, const std::string& where,
                      const std::string& phrase) {
  auto p = ParseBpt(text, "bad.bpt");
  ASSERT_FALSE(p.ok()) << text;
  const std::string msg = p.error().ToString();
  EXPECT_NE(msg.find(where), std::string::npos) << msg;
  EXPECT_NE(msg.find(phrase), std::string::npos) << msg;
}

TEST(Bpt, RejectsMalformedInputWithALocation) {
  ExpectParseError("", "bad.bpt:1:1", "expected the patch count, found end of file");
  ExpectParseError("-3\n", "bad.bpt:1:1", "expected the patch count, found '-3'");
  ExpectParseError("1\n3 x\n", "bad.bpt:2:3", "the degrees of patch 0");
  ExpectParseError("1\n0 3\n", "bad.bpt:2:1", "degree 0 outside [1, ");
  ExpectParseError("1\n1 1\n0 0 0\n1 0 0\n0 1 0\n", "bad.bpt:6:1",
                   "coordinate x of point 3 of patch 0 (degrees 1 1: 4 points, one per line), "
                   "found end of file");
  ExpectParseError("1\n1 1\n0 0 0\n1 0 nan\n0 1 0\n1 1 1\n", "bad.bpt:4:5",
                   "patch 0 point 1: coordinate is nan");
  ExpectParseError("1\n1 1\n0 0 0\n1 0 0\n0 1 0\n1 1 1\n7\n", "bad.bpt:7:1",
                   "expected the end of the file after 1 patches, found '7'");
  // A patch one point short: the next patch's degree line is read as its last point.
  ExpectParseError("2\n1 1\n0 0 0\n1 0 0\n0 1 0\n1 1\n0 0 0\n1 0 0\n0 1 0\n1 1 1\n", "bad.bpt:6:1",
                   "patch 0 point 3: line 6 has 2 coordinates, not 3; is the point count right? "
                   "patch 0 (degrees 1 1: 4 points, one per line)");
  ExpectParseError("1\n1 1\n0 0 0 0\n", "bad.bpt:3:7", "patch 0 point 0: more than 3 coordinates");
  ExpectParseError("1\n1\n1\n", "bad.bpt:3:1", "the degrees of patch 0 (two integers on one line)");
  ExpectParseError("1 1 1\n", "bad.bpt:1:3", "the first line must hold only the patch count");
  auto huge = ParseBpt("99999999999\n", "huge.bpt");
  ASSERT_FALSE(huge.ok());
  EXPECT_EQ(huge.error().code(), ErrorCode::kLimitExceeded);
}

TEST(Bpt, WritesAtomicallyAndRefusesWeights) {
  const fs::path dir = fs::temp_directory_path() / "coons_bpt_test";
  fs::create_directories(dir);
  auto patch = surfaces::BezierSurface::Create(1, 1, {{0, 0, 0}, {0, 1, 0}, {1, 0, 0}, {1, 1, 0}},
                                               {1, 2, 1, 1});
  ASSERT_TRUE(patch.ok());
  const std::string out = (dir / "w.bpt").string();
  { std::ofstream(out) << "old"; }
  EXPECT_FALSE(WriteBpt(out, {*patch}).ok());
  std::ifstream in(out);
  std::string old;
  in >> old;
  EXPECT_EQ(old, "old");  // the refused write left the old file intact
  fs::remove_all(dir);
}

}  // namespace
}  // namespace coons::io
