// linear_extrude and rotate_extrude in scenes: the meshes OpenSCAD 2021.01 writes for the
// same scenes (tests/tessellate/data/extrusion, scenes.tsv and make_refs.sh), evaluated from
// the scene text through the reader and the evaluator.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "coons/csg/evaluate.h"
#include "coons/io/scene_reader.h"
#include "coons/kernel/mesh_checks.h"
#include "coons/kernel/mesh_measures.h"

namespace coons {
namespace {

using kernel::Vec3;

const std::string kDataDir = std::string(COONS_SOURCE_DIR) + "/tests/tessellate/data/extrusion/";

// The distinct vertices of an OpenSCAD OFF file and its volume (faces fanned).
struct OffMesh {
  std::vector<Vec3> vertices;
  double volume = 0.0;
};
OffMesh ReadOff(const std::string& name) {
  std::ifstream in(kDataDir + name + ".off");
  std::string magic;
  std::size_t nv = 0, nf = 0, ne = 0;
  in >> magic >> nv >> nf >> ne;
  std::vector<Vec3> v(nv);
  for (Vec3& p : v) in >> p.x >> p.y >> p.z;
  OffMesh m;
  for (std::size_t f = 0; f < nf; ++f) {
    std::size_t k = 0;
    in >> k;
    std::vector<std::size_t> idx(k);
    for (std::size_t& i : idx) in >> i;
    for (std::size_t i = 1; i + 1 < k; ++i)
      m.volume += glm::dot(v[idx[0]], glm::cross(v[idx[i]], v[idx[i + 1]])) / 6.0;
  }
  for (const Vec3& p : v)
    if (std::find(m.vertices.begin(), m.vertices.end(), p) == m.vertices.end())
      m.vertices.push_back(p);
  if (!in) m.vertices.clear();
  return m;
}

Result<csg::Model> EvaluateText(const std::string& text) {
  COONS_ASSIGN_OR_RETURN(io::Scene scene, io::ParseScene(text, "e.scad"));
  return csg::Evaluate(scene.root);
}

double Nearest(const std::vector<Vec3>& set, const Vec3& p) {
  double best = INFINITY;
  for (const Vec3& q : set) best = std::min(best, glm::length(p - q));
  return best;
}

// Every scene of scenes.tsv whose profile is one square or circle (the 2D booleans that
// the others use are not in this test's scope).
TEST(ScadExtrude, ScenesGiveOpenScadsMeshes) {
  std::ifstream list(kDataDir + "scenes.tsv");
  ASSERT_TRUE(list.good());
  std::string line;
  int checked = 0;
  while (std::getline(list, line)) {
    const std::size_t tab = line.find('\t');
    const std::string name = line.substr(0, tab), text = line.substr(tab + 1);
    if (text.find("difference") != std::string::npos || text.find('{') != std::string::npos)
      continue;
    SCOPED_TRACE(name + ": " + text);
    auto model = EvaluateText(text);
    ASSERT_TRUE(model.ok()) << model.error().ToString();
    const OffMesh ref = ReadOff(name);
    ASSERT_FALSE(ref.vertices.empty());
    const kernel::Mesh& m = model->mesh;
    EXPECT_EQ(m.VertexCount(), ref.vertices.size());
    for (const Vec3& r : ref.vertices) EXPECT_LE(Nearest(m.positions, r), 1e-4);
    for (const Vec3& p : m.positions) EXPECT_LE(Nearest(ref.vertices, p), 1e-4);
    EXPECT_NEAR(kernel::SignedVolume(m), ref.volume, 1e-4 * std::fabs(ref.volume));
    const kernel::MeshReport report = kernel::CheckMesh(m);
    EXPECT_TRUE(report.Valid()) << report.Summary();
    ++checked;
  }
  EXPECT_EQ(checked, 16);
}

TEST(ScadExtrude, HeightAndDirectionArguments) {
  // A leading number is the height; v gives the direction and with height its length.
  auto first = EvaluateText("linear_extrude(3) square(2);");
  ASSERT_TRUE(first.ok()) << first.error().ToString();
  EXPECT_NEAR(kernel::SignedVolume(first->mesh), 12.0, 1e-12);
  auto v = EvaluateText("linear_extrude(v = [0, 3, 4]) square(1);");
  ASSERT_TRUE(v.ok()) << v.error().ToString();
  EXPECT_NEAR(kernel::Bounds(v->mesh).max.y, 4.0, 1e-12);
  EXPECT_NEAR(kernel::Bounds(v->mesh).max.z, 4.0, 1e-12);
  EXPECT_NEAR(kernel::SignedVolume(v->mesh), 4.0, 1e-12);
  auto both = EvaluateText("linear_extrude(height = 10, v = [0, 3, 4]) square(1);");
  ASSERT_TRUE(both.ok());
  EXPECT_NEAR(kernel::Bounds(both->mesh).max.z, 8.0, 1e-12);
  // Height <= 0 and a direction without upward part draw nothing, as in OpenSCAD.
  auto none = EvaluateText("linear_extrude(height = -1) square(1); cube(1);");
  ASSERT_TRUE(none.ok());
  EXPECT_NEAR(kernel::SignedVolume(none->mesh), 1.0, 1e-12);
}

TEST(ScadExtrude, SliceRuleFollowsTheSpecialVariables) {
  // $fn = 12 over a full twist: 12 slices, 4 vertices each and the top ring.
  auto m = EvaluateText("linear_extrude(height = 10, twist = 360, $fn = 12) square(2);");
  ASSERT_TRUE(m.ok()) << m.error().ToString();
  EXPECT_EQ(m->mesh.VertexCount(), 4u * 13u);
  auto s = EvaluateText("linear_extrude(height = 10, twist = 360, slices = 5) square(2);");
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->mesh.VertexCount(), 4u * 6u);
}

TEST(ScadExtrude, ErrorsAndLimits) {
  auto cross = EvaluateText("rotate_extrude() translate([-1, 0]) square(3);");
  ASSERT_FALSE(cross.ok());
  EXPECT_NE(cross.error().ToString().find(
                "all points for rotate_extrude() must have the same X coordinate sign (range "
                "is -1.00 -> 2.00)"),
            std::string::npos)
      << cross.error().ToString();
  auto huge = EvaluateText("linear_extrude(height = 1, slices = 1e9) square(1);");
  ASSERT_FALSE(huge.ok());
  EXPECT_EQ(huge.error().code(), ErrorCode::kLimitExceeded) << huge.error().ToString();
  auto zero = EvaluateText("rotate_extrude(angle = 0) translate([1, 0]) square(1); cube(1);");
  ASSERT_TRUE(zero.ok()) << zero.error().ToString();
  EXPECT_NEAR(kernel::SignedVolume(zero->mesh), 1.0, 1e-12);
}

TEST(ScadExtrude, ExtrusionsTakePartInBooleans) {
  // A washer: a revolved rectangle minus nothing, unioned with a prism it touches.
  auto m = EvaluateText(
      "union() { rotate_extrude($fn = 32) translate([2, 0]) square([1, 1]);"
      " translate([0, 0, 1]) linear_extrude(height = 2) square(2, center = true); }");
  ASSERT_TRUE(m.ok()) << m.error().ToString();
  const kernel::MeshReport report = kernel::CheckMesh(m->mesh);
  EXPECT_TRUE(report.Valid()) << report.Summary();
  const double ring = 32 * std::sin(2 * kernel::kPi / 32) * 1 * 2.5;
  EXPECT_NEAR(kernel::SignedVolume(m->mesh), ring + 8.0, 1e-6);
}

}  // namespace
}  // namespace coons
