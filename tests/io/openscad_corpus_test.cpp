// Runs OpenSCAD's own tier-1 (flat .csg subset) test inputs from ../shared/corpus/openscad
// through the reader and the evaluator. Skips when the corpus is absent.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "coons/csg/evaluate.h"
#include "coons/io/scene_reader.h"
#include "coons/kernel/mesh_checks.h"
#include "coons/kernel/mesh_measures.h"

namespace coons::io {
namespace {

namespace fs = std::filesystem;

const fs::path kCorpus = fs::path(COONS_SHARED_DIR) / "corpus" / "openscad";

// Files whose result must pass every mesh check (closed, manifold, oriented, outward, no
// degenerate or self-intersecting triangles; an empty result counts as valid; parts that
// touch at coincident vertices or along coincident edges are valid).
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

// Files that must fail, with the error class: modules not implemented yet, values Coons
// rejects where OpenSCAD only warns (inf/nan sizes), and operands that are not closed.
const std::map<std::string, ErrorCode> kFailing = {
    {"nullspace-minkowski-intersection", ErrorCode::kUnsupported},
    {"nullspace-minkowski", ErrorCode::kUnsupported},
    {"minkowski3-difference-test", ErrorCode::kUnsupported},
    {"colored-nodes", ErrorCode::kUnsupported},
    {"issue1089", ErrorCode::kUnsupported},
    {"issue1089b", ErrorCode::kUnsupported},
    {"issue1137", ErrorCode::kUnsupported},
    {"issue1138", ErrorCode::kUnsupported},
    {"issue1671", ErrorCode::kUnsupported},
    {"issue1672", ErrorCode::kUnsupported},
    {"issue3547", ErrorCode::kUnsupported},
    {"issue5218", ErrorCode::kUnsupported},
    {"issue911", ErrorCode::kUnsupported},
    {"minkowski-thin-cylinder", ErrorCode::kUnsupported},
    {"minkowski-cubes-touch-edge", ErrorCode::kUnsupported},
    {"minkowski-cubes-touch-vertex", ErrorCode::kUnsupported},
    {"minkowski-polyhedrons-touch-edge", ErrorCode::kUnsupported},
    {"primitive-inf-tests", ErrorCode::kInvalidArgument},
    {"issue1246", ErrorCode::kInvalidArgument},
    {"issue802", ErrorCode::kGeometry},
};

std::vector<fs::path> TierOneFiles() {
  std::vector<fs::path> files;
  std::ifstream in(kCorpus / "manifest.tsv");
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::string path, tier;
    std::getline(row, path, '\t');
    std::getline(row, tier, '\t');
    if (tier == "1") files.push_back(kCorpus / path);
  }
  return files;
}

TEST(OpenScadCorpus, TierOneFilesEvaluateAsExpected) {
  if (!fs::exists(kCorpus / "manifest.tsv")) GTEST_SKIP() << "no corpus at " << kCorpus;
  std::vector<fs::path> files = TierOneFiles();
  ASSERT_EQ(files.size(), 94u);
  int valid = 0, failed = 0, other = 0;
  for (const fs::path& f : files) {
    const std::string name = f.stem().string();
    SCOPED_TRACE(name);
    auto scene = ReadScene(f.string());
    Result<csg::Model> model =
        scene.ok() ? csg::Evaluate(scene->root) : Result<csg::Model>(scene.error());
    auto expectedFailure = kFailing.find(name);
    if (expectedFailure != kFailing.end()) {
      ASSERT_FALSE(model.ok());
      EXPECT_EQ(model.error().code(), expectedFailure->second) << model.error().ToString();
      EXPECT_TRUE(model.error().loc().has_value());
      ++failed;
      continue;
    }
    ASSERT_TRUE(model.ok()) << model.error().ToString();
    kernel::MeshReport r = kernel::CheckMesh(model->mesh);
    if (kValid.count(name)) {
      EXPECT_TRUE(r.Valid()) << r.Summary();
      ++valid;
    } else {
      // The rest keep defects their input has (open, non-manifold or self-intersecting
      // polyhedra are kept as given): one that becomes valid belongs in kValid.
      EXPECT_FALSE(r.Valid()) << "valid now: add it to kValid (and update README.md)";
      ++other;
    }
  }
  EXPECT_EQ(valid, static_cast<int>(kValid.size()));
  EXPECT_EQ(failed, static_cast<int>(kFailing.size()));
  // The figures README.md states under "Scene files": 56 valid, 18 with their input's
  // defects, 20 refused: 17 unsupported modules (minkowski, hull), 2 inf/nan sizes, 1 open
  // operand. Change them together.
  EXPECT_EQ(valid, 56);
  EXPECT_EQ(other, 18);
  EXPECT_EQ(failed, 20);
  std::map<ErrorCode, int> refusals;
  for (const auto& [name, code] : kFailing) ++refusals[code];
  EXPECT_EQ(refusals[ErrorCode::kUnsupported], 17);
  EXPECT_EQ(refusals[ErrorCode::kInvalidArgument], 2);
  EXPECT_EQ(refusals[ErrorCode::kGeometry], 1);
  RecordProperty("valid", valid);
  RecordProperty("evaluated_with_defects", other);
}

// OpenSCAD's regression suite keeps, for some inputs, the tree OpenSCAD itself flattens them
// to (tests/regression/dump/<name>-expected.csg: every default resolved, every transform a
// multmatrix). A peer's reading of the same file: evaluating the dump must give what
// evaluating the .scad gives, the same triangles (the same fragment counts and the same
// primitives) and the same volume. OpenSCAD prints 6 significant digits, so dumped
// coordinates are within 5e-7 relative of the exact ones: the volume agrees to 1e-5.
TEST(OpenScadCorpus, TierOneScenesMatchOpenScadsOwnDumps) {
  if (!fs::exists(kCorpus / "manifest.tsv")) GTEST_SKIP() << "no corpus at " << kCorpus;
  std::ifstream in(kCorpus / "manifest.tsv");
  std::string line;
  std::getline(in, line);  // header
  int compared = 0, bothFail = 0;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::string path, tier, area, features, expected;
    std::getline(row, path, '\t');
    std::getline(row, tier, '\t');
    std::getline(row, area, '\t');
    std::getline(row, features, '\t');
    std::getline(row, expected, '\t');
    if (tier != "1" || !expected.ends_with(".csg")) continue;
    const std::string name = fs::path(path).stem().string();
    SCOPED_TRACE(name);
    auto evaluate = [](const fs::path& p) {
      auto scene = ReadScene(p.string());
      return scene.ok() ? csg::Evaluate(scene->root) : Result<csg::Model>(scene.error());
    };
    Result<csg::Model> mine = evaluate(kCorpus / path);
    Result<csg::Model> theirs = evaluate(kCorpus / expected);
    if (kFailing.count(name)) {
      EXPECT_FALSE(mine.ok());
      ASSERT_FALSE(theirs.ok());
      EXPECT_EQ(theirs.error().code(), kFailing.at(name)) << theirs.error().ToString();
      ++bothFail;
      continue;
    }
    ASSERT_TRUE(mine.ok()) << mine.error().ToString();
    ASSERT_TRUE(theirs.ok()) << theirs.error().ToString();
    EXPECT_EQ(mine->mesh.TriangleCount(), theirs->mesh.TriangleCount());
    const double v = kernel::SignedVolume(mine->mesh);
    EXPECT_NEAR(kernel::SignedVolume(theirs->mesh), v, 1e-5 * std::abs(v) + 1e-12);
    ++compared;
  }
  // 23 dumps of tier-1 inputs: 18 evaluate; 5 fail in both forms (minkowski and hull are
  // not supported, and an infinite cube size is bad input).
  EXPECT_EQ(compared, 18);
  EXPECT_EQ(bothFail, 5);
  RecordProperty("compared", compared);
}

TEST(OpenScadCorpus, MustFailInputsFailToParse) {
  if (!fs::exists(kCorpus / "manifest.tsv")) GTEST_SKIP() << "no corpus at " << kCorpus;
  for (const char* name :
       {"issue1890-comment", "issue1890-include", "issue1890-string", "issue1890-use"}) {
    fs::path p = kCorpus / "tests/data/scad/issues" / (std::string(name) + ".scad");
    ASSERT_TRUE(fs::exists(p)) << p;
    auto scene = ReadScene(p.string());
    EXPECT_FALSE(scene.ok()) << name;
    if (!scene.ok()) {
      EXPECT_TRUE(scene.error().loc().has_value()) << name;
    }
  }
}

}  // namespace
}  // namespace coons::io
