// OpenSCAD's own regression inputs, all 289 of ../shared/corpus/openscad, through the real
// `coons dump` and `coons echo` and judged against upstream's expected .csg and .echo files
// (tests/apps/openscad_corpus.h says how); the tier-1 geometry through `coons info`. Skips
// when the corpus is absent. docs/compatibility.md is written from the same runs by
// coons_corpus_report.
#include "apps/openscad_corpus.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <iostream>

namespace coons::test::corpus {
namespace {

// The pass rates each tier must keep: issue 12's goals, which the language meets
// (docs/compatibility.md has the measured rates). `floor` is what the test enforces, equal to
// the goal. Files once passing are locked in separately, by openscad_corpus_passing.txt.
struct TierThreshold {
  const char* tier;
  double goal;
  double floor;
};
constexpr TierThreshold kThresholds[] = {
    {"1", 0.98, 0.98},
    {"2", 0.98, 0.98},
    {"3", 0.90, 0.90},
    {"parse-error", 1.0, 1.0},
};

const fs::path kCorpus = fs::path(COONS_SHARED_DIR) / "corpus" / "openscad";
// Files that passed when the list was last written (coons_corpus_report --passing): each
// must still pass.
const fs::path kPassingList =
    fs::path(COONS_SOURCE_DIR) / "tests" / "apps" / "openscad_corpus_passing.txt";

fs::path Scratch(const std::string& what) {
  return fs::temp_directory_path() / ("coons_corpus_" + what + "_" + std::to_string(::getpid()));
}

TEST(OpenScadCorpus, EveryFileAgainstUpstreamsExpectations) {
  if (!fs::exists(kCorpus / "manifest.tsv")) GTEST_SKIP() << "no corpus at " << kCorpus;
  CorpusOptions o;
  o.corpus = kCorpus;
  o.cli = COONS_CLI;
  o.workDir = Scratch("runs");
  o.timeoutSeconds = 120;  // generous: sanitizer builds run several times slower
  const std::vector<FileResult> results = RunCorpus(o);
  ASSERT_EQ(results.size(), 289u);

  int dumps = 0, echoes = 0;
  for (const FileResult& r : results) {
    dumps += !r.file.expectedCsg.empty();
    echoes += !r.file.expectedEcho.empty();
    if (!r.file.expectedCsg.empty()) EXPECT_TRUE(fs::exists(kCorpus / r.file.expectedCsg));
    if (!r.file.expectedEcho.empty()) EXPECT_TRUE(fs::exists(kCorpus / r.file.expectedEcho));
  }
  EXPECT_EQ(dumps, 74);  // the corpus README's counts
  EXPECT_EQ(echoes, 93);
  const std::map<std::string, TierCount> counts = CountByTier(results);
  ASSERT_EQ(counts.at("1").total, 94);
  ASSERT_EQ(counts.at("2").total, 122);
  ASSERT_EQ(counts.at("3").total, 69);
  ASSERT_EQ(counts.at("parse-error").total, 4);
  for (const std::string& tier : Tiers()) std::cout << SummaryLine(tier, counts.at(tier)) << "\n";

  for (const TierThreshold& t : kThresholds) {
    const TierCount& c = counts.at(t.tier);
    const double rate = static_cast<double>(c.passed) / c.total;
    EXPECT_GE(rate, t.floor) << SummaryLine(t.tier, c) << " is below the floor of " << 100 * t.floor
                             << " %";
    if (rate < t.goal)
      std::cout << "tier " << t.tier << ": below issue 12's goal of " << 100 * t.goal << " %\n";
  }

  const std::set<std::string> locked = ReadNameList(kPassingList);
  int newlyPassing = 0;
  for (const FileResult& r : results) {
    EXPECT_FALSE(r.crashed) << r.file.path << ": " << r.reason;
    if (locked.count(r.file.name) && !r.passed)
      ADD_FAILURE() << r.file.path << " passed before (" << kPassingList.filename().string()
                    << ") and fails now: " << r.reason;
    if (r.passed && !locked.count(r.file.name)) ++newlyPassing;
  }
  for (const std::string& name : locked) {
    EXPECT_TRUE(std::any_of(results.begin(), results.end(),
                            [&](const FileResult& r) { return r.file.name == name; }))
        << kPassingList.filename().string() << " names " << name << ", not in the corpus";
  }
  if (newlyPassing > 0)
    std::cout << newlyPassing << " files pass that " << kPassingList.filename().string()
              << " does not list yet (coons_corpus_report --passing adds them)\n";
  RecordProperty("tier1_passed", counts.at("1").passed);
  RecordProperty("tier2_passed", counts.at("2").passed);
  RecordProperty("tier3_passed", counts.at("3").passed);
  if (!HasFailure()) fs::remove_all(o.workDir);
}

// The comparison itself: numbers as OpenSCAD prints them, timestamps stripped, nothing else.
TEST(OpenScadCorpus, DumpComparisonNormalisesOnlyWhatUpstreamDoes) {
  EXPECT_EQ(CompareDump("cube(size = [1e+06, 0.707107, 2], center = false);\n",
                        "cube(size = [1000000, 0.70710678118, 2.0000001], center = false);\n"),
            "");
  EXPECT_EQ(CompareDump("import(file = \"a.stl\", layer = \"\", timestamp = 1234);\n",
                        "import(file = \"a.stl\", layer = \"\", timestamp = 99);\n"),
            "");
  EXPECT_EQ(CompareDump("sphere($fn = 0, $fa = 12, $fs = 2, r = 1);",
                        "sphere($fn = 0, $fa = 12, $fs = 2, r = 1);"),
            "");
  // A digit in an identifier is not a number; a 7th significant digit is.
  EXPECT_NE(CompareDump("cylinder(r1 = 1);", "cylinder(r2 = 1);"), "");
  EXPECT_NE(CompareDump("cube(size = [0.707107]);", "cube(size = [0.707108]);"), "");
  EXPECT_NE(CompareDump("cube(size = [1, 1, 1]);", "cube(size = [1, 1, 1]);\ncube();"), "");
  EXPECT_NE(CompareDump("group() {\n\tcube();\n}", "group() {\n  cube();\n}"), "");
  EXPECT_NE(CompareDump("multmatrix([[-0, 1]]);", "multmatrix([[0, 1]]);"), "");
  EXPECT_EQ(CompareEcho("ECHO: 1\n", "ECHO: 1\n"), "");
  EXPECT_NE(CompareEcho("ECHO: 1\n", "ECHO: 1.0\n"), "");
  EXPECT_EQ(CompareEcho("ECHO: 1\n", "ECHO: 1"), "");  // upstream strips line breaks at the ends
  EXPECT_NE(CompareEcho("ECHO: 1\nECHO: 2\n", "ECHO: 1\n\nECHO: 2\n"), "");
  EXPECT_NE(CompareEcho("ECHO: 1 \n", "ECHO: 1\n"), "");
  EXPECT_TRUE(detail::Located("/x/issue1890-use.scad:3:7: expected ';'", "issue1890-use.scad"));
  EXPECT_FALSE(detail::Located("issue1890-use.scad: cannot parse", "issue1890-use.scad"));
}

// The tier-1 geometry (flat literal module calls) evaluated by `coons info`: these results
// must pass every mesh check (closed, manifold, oriented, outward, no degenerate or
// self-intersecting triangles; an empty result counts as valid; parts that touch at
// coincident vertices or along coincident edges are valid).
const std::set<std::string> kValid = {"nullspace-difference",
                                      "nullspace-intersection",
                                      "render-preserve-colors",
                                      "background-modifier2",
                                      "color-tests3",
                                      "root-modifier",
                                      "cube-tests",
                                      "cylinder-diameter-tests",
                                      "cylinder-tests",
                                      "polyhedron-concave-test",
                                      "polyhedron-cube",
                                      "polyhedron-nonplanar-tests",
                                      "sphere-tests",
                                      "issue1005",
                                      "issue1061",
                                      "issue1198",
                                      "issue1215c",
                                      "issue1225",
                                      "issue1258",
                                      "issue1325",
                                      "issue13b",
                                      "issue1833",
                                      "issue1867",
                                      "issue4522",
                                      "issue495a",
                                      "issue5216",
                                      "issue5217",
                                      "issue5548",
                                      "issue666",
                                      "issue904",
                                      "polygon-illegal-winding",
                                      "view-options-tests",
                                      "issue1000",
                                      "issue6456",
                                      "issue945",
                                      "issue945b",
                                      "issue945c",
                                      "issue945d",
                                      "root-modifiers",
                                      "cube10",
                                      "empty-union",
                                      "internal-cavity-polyhedron",
                                      "internal-cavity",
                                      "intersection-prune-test",
                                      "rotate-empty-bbox",
                                      "issue1165",
                                      "color-tests2",
                                      "issue13",
                                      "issue517",
                                      "union-tests",
                                      "highlight-modifier2",
                                      "issue584",
                                      "polyhedron-self-touch-edge",
                                      "polyhedron-self-touch-vertex",
                                      "polyhedrons-touch-edge",
                                      "polyhedrons-touch-vertex"};

// Tier-1 files Coons refuses with a located error: modules whose geometry does not exist yet
// (minkowski, hull), values it rejects where OpenSCAD only warns (inf/nan sizes), an operand
// that is not closed. A refusal may become a valid result; it may never become a crash.
const std::set<std::string> kRefused = {"nullspace-minkowski-intersection",
                                        "nullspace-minkowski",
                                        "minkowski3-difference-test",
                                        "colored-nodes",
                                        "issue1089",
                                        "issue1089b",
                                        "issue1137",
                                        "issue1138",
                                        "issue1671",
                                        "issue1672",
                                        "issue3547",
                                        "issue5218",
                                        "issue911",
                                        "minkowski-thin-cylinder",
                                        "minkowski-cubes-touch-edge",
                                        "minkowski-cubes-touch-vertex",
                                        "minkowski-polyhedrons-touch-edge",
                                        "primitive-inf-tests",
                                        "issue1246",
                                        "issue802"};

// Tier-1 files whose OpenSCAD dump is a different scene: it prints infinite sizes as a bare
// `inf`, which reads back as an unknown variable (undef, so the module's default), while the
// .scad's 1/0 is refused.
const std::set<std::string> kDumpIsAnotherScene = {"primitive-inf-tests"};

struct Info {
  ProcessResult run;
  std::string Field(const std::string& key) const {
    const std::size_t at = run.output.find("\n" + key + ":");
    if (at == std::string::npos) return "";
    std::size_t v = run.output.find_first_not_of(' ', at + key.size() + 2);
    return run.output.substr(v, run.output.find('\n', v) - v);
  }
};

Info RunInfo(const fs::path& file, bool selfIntersections) {
  std::vector<std::string> argv = {COONS_CLI, "info", file.string()};
  if (!selfIntersections) argv.push_back("--no-self-intersections");
  return {RunProcess(argv, 600)};
}

TEST(OpenScadCorpus, TierOneGeometryIsValid) {
  if (!fs::exists(kCorpus / "manifest.tsv")) GTEST_SKIP() << "no corpus at " << kCorpus;
  std::vector<CorpusFile> files;
  for (const CorpusFile& f : ReadManifest(kCorpus))
    if (f.tier == "1") files.push_back(f);
  ASSERT_EQ(files.size(), 94u);
  std::vector<Info> infos(files.size());
  ParallelFor(files.size(), 0,
              [&](std::size_t i) { infos[i] = RunInfo(kCorpus / files[i].path, true); });
  int valid = 0, refused = 0, defects = 0;
  for (std::size_t i = 0; i < files.size(); ++i) {
    const std::string& name = files[i].name;
    const ProcessResult& r = infos[i].run;
    SCOPED_TRACE(name);
    ASSERT_TRUE(r.exited && (r.code == 0 || r.code == 1)) << Describe(r) << "\n" << r.output;
    if (r.code == 1) {
      EXPECT_TRUE(kRefused.count(name)) << r.output;
      EXPECT_TRUE(detail::Located(r.output, name + ".scad")) << r.output;
      ++refused;
      continue;
    }
    const std::string v = infos[i].Field("valid");
    if (kValid.count(name) || kRefused.count(name)) {
      // A refusal that evaluates now (as OpenSCAD, which warns and goes on) must be valid.
      EXPECT_EQ(v, "yes") << r.output;
      ++valid;
    } else {
      // The rest keep defects their input has (open, non-manifold or self-intersecting
      // polyhedra are kept as given): a valid one belongs in kValid.
      EXPECT_EQ(v, "no") << "valid now: add it to kValid\n" << r.output;
      ++defects;
    }
  }
  EXPECT_GE(valid, static_cast<int>(kValid.size()));
  EXPECT_EQ(valid + refused + defects, 94);
  RecordProperty("valid", valid);
  RecordProperty("refused", refused);
  RecordProperty("evaluated_with_defects", defects);
}

// OpenSCAD's dump of a tier-1 input (every default resolved, every transform a multmatrix)
// is a peer's reading of the same file: evaluating it must give the triangles and the volume
// evaluating the .scad gives. Dumped coordinates carry 6 significant digits, so they are
// within 5e-7 relative of the exact ones: the volume agrees to 1e-5.
TEST(OpenScadCorpus, TierOneScenesMatchOpenScadsOwnDumps) {
  if (!fs::exists(kCorpus / "manifest.tsv")) GTEST_SKIP() << "no corpus at " << kCorpus;
  std::vector<CorpusFile> files;
  for (const CorpusFile& f : ReadManifest(kCorpus))
    if (f.tier == "1" && !f.expectedCsg.empty()) files.push_back(f);
  std::vector<Info> scad(files.size()), csg(files.size());
  ParallelFor(2 * files.size(), 0, [&](std::size_t i) {
    const CorpusFile& f = files[i / 2];
    if (i % 2)
      csg[i / 2] = RunInfo(kCorpus / f.expectedCsg, false);
    else
      scad[i / 2] = RunInfo(kCorpus / f.path, false);
  });
  int compared = 0, bothRefused = 0, anotherScene = 0;
  for (std::size_t i = 0; i < files.size(); ++i) {
    const CorpusFile& f = files[i];
    SCOPED_TRACE(f.name);
    const Info& mine = scad[i];
    const Info& theirs = csg[i];
    ASSERT_TRUE(mine.run.exited && mine.run.code <= 1) << Describe(mine.run);
    ASSERT_TRUE(theirs.run.exited && theirs.run.code <= 1) << Describe(theirs.run);
    if (kDumpIsAnotherScene.count(f.name)) {
      ++anotherScene;
      continue;
    }
    ASSERT_EQ(mine.run.code, theirs.run.code) << mine.run.output << theirs.run.output;
    if (mine.run.code == 1) {
      EXPECT_TRUE(kRefused.count(f.name)) << mine.run.output;
      ++bothRefused;
      continue;
    }
    EXPECT_EQ(mine.Field("triangles"), theirs.Field("triangles"));
    const double v = std::atof(mine.Field("volume").c_str());
    EXPECT_NEAR(std::atof(theirs.Field("volume").c_str()), v, 1e-5 * std::abs(v) + 1e-12);
    ++compared;
  }
  // 23 dumps of tier-1 inputs.
  EXPECT_EQ(compared + bothRefused + anotherScene, 23);
  EXPECT_GE(compared, 18);
  RecordProperty("compared", compared);
}

}  // namespace
}  // namespace coons::test::corpus
