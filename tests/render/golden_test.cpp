// Tier-2 tests: renders compared with golden images under tests/render/golden/, per channel
// within 3/255, at most 0.1 % of pixels over, with a 1-pixel position slack. On failure an
// error mask (red = bad pixel) and the actual image are written under the build directory.
//
// These tests only compare; they never write the goldens. To update the goldens after an
// intended change to the renderer, run the separate tool (built with the tests, not part of
// ctest):
//   make golden                       # or: build/tests/coons_update_golden
// then look at every changed image (git diff shows which; the tool prints how many pixels
// moved) before committing them. The scenes and options are in golden_cases.h, shared with
// the tool. See tests/render/golden/README.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "coons/io/png.h"
#include "coons/render/renderer.h"
#include "golden_cases.h"

namespace coons::render {
namespace {

using namespace coons::render::testing;

void CheckGolden(const std::string& name) {
  const GoldenCase c = GoldenCaseNamed(name);
  auto img = Render(c.scene, c.options);
  ASSERT_TRUE(img.ok()) << img.error().ToString();
  const std::filesystem::path outDir = std::filesystem::path(COONS_BINARY_DIR) / "render_golden";
  std::filesystem::create_directories(outDir);
  ASSERT_TRUE(io::WritePng((outDir / (name + ".png")).string(), *img).ok());
  const std::filesystem::path golden = GoldenDir() / (name + ".png");
  auto g = io::ReadPng(golden.string());
  ASSERT_TRUE(g.ok()) << g.error().ToString() << " (create it with `make golden`)";
  ASSERT_EQ(g->width, img->width);
  ASSERT_EQ(g->height, img->height);
  const GoldenComparison cmp = CompareWithGolden(*g, *img);
  const int allowed = img->width * img->height / 1000;
  if (cmp.bad > allowed) {
    const auto maskPath = outDir / (name + "_mask.png");
    (void)io::WritePng(maskPath.string(), cmp.mask);
    FAIL() << name << ": " << cmp.bad << " pixels differ (allowed " << allowed << "); mask "
           << maskPath;
  }
}

TEST(Golden, StillLifePhongShadowsSsaa) { CheckGolden("still_life_phong"); }

TEST(Golden, StillLifeGouraudWireframe) { CheckGolden("still_life_gouraud_wire"); }

TEST(Golden, FlatFeatureEdgesGaussian) { CheckGolden("still_life_flat_edges"); }

// Every case has a test above and a golden file, and every golden file belongs to a case (a
// stale golden nobody compares against would hide a missing test).
TEST(Golden, EveryCaseIsTestedAndEveryGoldenHasACase) {
  std::set<std::string> cases, files;
  for (const GoldenCase& c : GoldenCases()) cases.insert(c.name);
  EXPECT_EQ(cases, (std::set<std::string>{"still_life_phong", "still_life_gouraud_wire",
                                          "still_life_flat_edges"}));
  for (const auto& e : std::filesystem::directory_iterator(GoldenDir()))
    if (e.path().extension() == ".png") files.insert(e.path().stem().string());
  EXPECT_EQ(files, cases);
}

}  // namespace
}  // namespace coons::render
