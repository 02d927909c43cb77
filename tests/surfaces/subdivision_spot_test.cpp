// Keenan Crane's Spot (../shared/data/meshes, facts in ../shared/data/README.md): two rounds of
// Catmull-Clark on spot_control_mesh.obj (188 vertices; 4 triangles, 160 quads, 16 pentagons)
// reproduce the 2930 vertices of spot_quadrangulated.obj to 6.7e-6 (its positions are printed
// with 6 significant digits) and its 2928 quads. The OBJ files are read here by a small parser
// (surfaces cannot link io).

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "coons/kernel/mesh_checks.h"
#include "coons/kernel/mesh_measures.h"
#include "coons/surfaces/subdivision_surface.h"

namespace coons::surfaces {
namespace {

using kernel::Vec3;

const std::string kDir = std::string(COONS_SHARED_DIR) + "/data/meshes/";

// `v x y z` and `f a/t b/t c/t ...` (1-based, the vertex index before any '/'); nothing else.
bool ReadObj(const std::string& path, SubdivisionCage* cage) {
  std::ifstream in(path);
  if (!in) return false;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::string tag;
    s >> tag;
    if (tag == "v") {
      Vec3 p;
      s >> p.x >> p.y >> p.z;
      cage->positions.push_back(p);
    } else if (tag == "f") {
      std::vector<std::uint32_t> face;
      std::string corner;
      while (s >> corner) face.push_back(static_cast<std::uint32_t>(std::stol(corner) - 1));
      cage->AddFace(face);
    }
  }
  return true;
}

class SubdivisionSpot : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!ReadObj(kDir + "spot_control_mesh.obj", &control_) ||
        !ReadObj(kDir + "spot_quadrangulated.obj", &quads_)) {
      GTEST_SKIP() << "Spot meshes not found in " << kDir;
    }
  }
  SubdivisionCage control_, quads_;
};

TEST_F(SubdivisionSpot, TwoCatmullClarkRoundsReproduceTheQuadrangulatedMesh) {
  ASSERT_EQ(control_.VertexCount(), 188u);
  ASSERT_EQ(control_.FaceCount(), 180u);
  ASSERT_EQ(quads_.VertexCount(), 2930u);
  auto surface = SubdivisionSurface::Create(control_);
  ASSERT_TRUE(surface.ok()) << surface.error().ToString();
  auto refined = surface->Refine(2);
  ASSERT_TRUE(refined.ok()) << refined.error().ToString();
  ASSERT_EQ(refined->VertexCount(), 2930u);
  ASSERT_EQ(refined->FaceCount(), 2928u);

  // The vertex order differs: match each reference vertex to its nearest refined vertex.
  std::vector<std::uint32_t> match(quads_.VertexCount());
  std::vector<bool> taken(refined->VertexCount(), false);
  double worst = 0.0;
  for (std::size_t i = 0; i < quads_.VertexCount(); ++i) {
    double best = INFINITY;
    for (std::size_t j = 0; j < refined->VertexCount(); ++j) {
      const double d = glm::distance(quads_.positions[i], refined->positions[j]);
      if (d < best) {
        best = d;
        match[i] = static_cast<std::uint32_t>(j);
      }
    }
    worst = std::max(worst, best);
    ASSERT_FALSE(taken[match[i]]) << "two reference vertices share refined vertex " << match[i];
    taken[match[i]] = true;
  }
  EXPECT_LE(worst, 6.7e-6);
  EXPECT_GT(worst, 0.0);  // the file rounds; an exact match would mean a copied answer

  // The same quads, oriented the same way, under that correspondence.
  auto cycles = [](const SubdivisionCage& c, const std::vector<std::uint32_t>* map) {
    std::vector<std::array<std::uint32_t, 4>> out;
    for (std::size_t f = 0; f < c.FaceCount(); ++f) {
      std::array<std::uint32_t, 4> q;
      for (int k = 0; k < 4; ++k) {
        const std::uint32_t v = c.faceVertices[4 * f + k];
        q[k] = map ? (*map)[v] : v;
      }
      std::rotate(q.begin(), std::min_element(q.begin(), q.end()), q.end());
      out.push_back(q);
    }
    std::sort(out.begin(), out.end());
    return out;
  };
  ASSERT_EQ(quads_.faceVertices.size(), 4u * 2928u);
  EXPECT_EQ(cycles(quads_, &match), cycles(*refined, nullptr));
}

TEST_F(SubdivisionSpot, LimitTessellationIsAClosedOutwardSolid) {
  auto surface = SubdivisionSurface::Create(control_);
  ASSERT_TRUE(surface.ok());
  auto t = surface->TessellateLimit({.rate = 4});
  ASSERT_TRUE(t.ok()) << t.error().ToString();
  const kernel::MeshReport report = kernel::CheckMesh(t->mesh);
  EXPECT_EQ(report.boundaryEdgeCount, 0u);
  EXPECT_EQ(report.nonManifoldEdgeCount, 0u);
  EXPECT_EQ(report.misorientedEdgeCount, 0u);
  EXPECT_EQ(report.degenerateCount, 0u);
  EXPECT_EQ(report.selfIntersectionCount, 0u);
  EXPECT_TRUE(kernel::IsOutward(t->mesh));
  EXPECT_EQ(kernel::Genus(t->mesh), 0);
  // Two independent approaches to the same limit: Bfr's limit points (finely tessellated) and
  // five rounds of Far refinement enclose volumes within 0.1% of each other.
  auto fine = surface->TessellateLimit({.rate = 16});
  auto refined = surface->RefineToMesh(5);
  ASSERT_TRUE(fine.ok() && refined.ok());
  const double limitVolume = kernel::SignedVolume(fine->mesh);
  EXPECT_NEAR(limitVolume, kernel::SignedVolume(*refined), 1e-3 * limitVolume);
}

}  // namespace
}  // namespace coons::surfaces
