#include "coons/tessellate/primitives.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "coons/kernel/mesh_checks.h"
#include "coons/kernel/mesh_measures.h"

namespace coons::tessellate {
namespace {

using kernel::Mesh;
using kernel::Vec3;

// Vertex positions of an OFF file written by OpenSCAD.
std::vector<Vec3> ReadOffVertices(const std::string& name) {
  std::ifstream in(std::string(COONS_SOURCE_DIR) + "/tests/tessellate/data/" + name + ".off");
  std::string magic;
  std::size_t nv = 0, nf = 0, ne = 0;
  in >> magic >> nv >> nf >> ne;
  std::vector<Vec3> v(nv);
  for (Vec3& p : v) in >> p.x >> p.y >> p.z;
  return in ? v : std::vector<Vec3>{};
}

// Every reference vertex has one of ours within `tol`, and the counts agree.
void ExpectSameVertices(const Mesh& m, const std::vector<Vec3>& ref, double tol) {
  ASSERT_FALSE(ref.empty());
  ASSERT_EQ(m.VertexCount(), ref.size());
  for (const Vec3& r : ref) {
    double best = INFINITY;
    for (const Vec3& p : m.positions) best = std::min(best, glm::length(p - r));
    EXPECT_LE(best, tol) << "no vertex near (" << r.x << ", " << r.y << ", " << r.z << ")";
  }
}

void ExpectValidSolid(const Mesh& m) {
  kernel::MeshReport r = kernel::CheckMesh(m);
  EXPECT_TRUE(r.Valid()) << r.Summary();
  EXPECT_EQ(kernel::Genus(m), 0);
}

struct SphereCase {
  const char* file;  // scene: sphere(r=R, ...)
  double r;
  Fragments f;
  int n;
};

class SphereAgainstOpenScad : public ::testing::TestWithParam<SphereCase> {};

TEST_P(SphereAgainstOpenScad, SameVerticesAndValid) {
  const SphereCase& c = GetParam();
  EXPECT_EQ(FragmentCount(c.r, c.f), c.n);
  auto m = SphereMesh(SphereSpec{c.r, c.f});
  ASSERT_TRUE(m.ok());
  ExpectSameVertices(*m, ReadOffVertices(c.file), 1e-5 * c.r);
  ExpectValidSolid(*m);
  // Independently: ring i at polar angle 180(i+0.5)/rings, point j at azimuth 360j/n, to 1e-9.
  const int rings = (c.n + 1) / 2;
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < c.n; ++j) {
      double phi = kernel::kPi * (i + 0.5) / rings, theta = 2 * kernel::kPi * j / c.n;
      Vec3 expect(c.r * std::sin(phi) * std::cos(theta), c.r * std::sin(phi) * std::sin(theta),
                  c.r * std::cos(phi));
      EXPECT_LE(glm::length(m->positions[i * c.n + j] - expect), 1e-9 * c.r);
    }
}

INSTANTIATE_TEST_SUITE_P(
    Fragments, SphereAgainstOpenScad,
    ::testing::Values(SphereCase{"sphere_r10_default", 10, {}, 30},   // sphere(r=10);
                      SphereCase{"sphere_r1_default", 1, {}, 5},      // sphere(r=1);
                      SphereCase{"sphere_r5_fn7", 5, {7, 12, 2}, 7},  // sphere(r=5, $fn=7);
                      // sphere(r=3, $fa=5, $fs=0.1);
                      SphereCase{"sphere_r3_fa5_fs01", 3, {0, 5, 0.1}, 72},
                      SphereCase{"sphere_r05_fn2", 0.5, {2, 12, 2}, 3}));  // sphere(r=0.5, $fn=2);

struct CylinderCase {
  const char* file;
  CylinderSpec spec;
  int n;
  std::size_t vertices;
};

class CylinderAgainstOpenScad : public ::testing::TestWithParam<CylinderCase> {};

TEST_P(CylinderAgainstOpenScad, SameVerticesAndValid) {
  const CylinderCase& c = GetParam();
  EXPECT_EQ(FragmentCount(std::max(c.spec.r1, c.spec.r2), c.spec.fragments), c.n);
  auto m = CylinderMesh(c.spec);
  ASSERT_TRUE(m.ok());
  EXPECT_EQ(m->VertexCount(), c.vertices);
  ExpectSameVertices(*m, ReadOffVertices(c.file), 1e-5 * std::max(c.spec.r1, c.spec.r2));
  ExpectValidSolid(*m);
}

INSTANTIATE_TEST_SUITE_P(
    Fragments, CylinderAgainstOpenScad,
    ::testing::Values(
        // cylinder(h=5, r=2);
        CylinderCase{"cylinder_h5_r2_default", {5, 2, 2, false, {}}, 7, 14},
        // cylinder(h=4, r1=3, r2=0, $fn=12);
        CylinderCase{"cone_h4_r3_fn12", {4, 3, 0, false, {12, 12, 2}}, 12, 13},
        // cylinder(h=3, r1=0, r2=2, center=true, $fa=20, $fs=0.5);
        CylinderCase{"cone_inverted_center", {3, 0, 2, true, {0, 20, 0.5}}, 18, 19},
        // cylinder(h=2, r1=1, r2=3, $fn=5);
        CylinderCase{"cylinder_frustum_fn5", {2, 1, 3, false, {5, 12, 2}}, 5, 10}));

TEST(Fragments, OpenScadRule) {
  EXPECT_EQ(FragmentCount(1e-7, {}), 3);  // below GRID_FINE
  EXPECT_EQ(FragmentCount(10, {INFINITY, 12, 2}), 3);
  EXPECT_EQ(FragmentCount(10, {2, 12, 2}), 3);    // $fn < 3
  EXPECT_EQ(FragmentCount(10, {7.9, 12, 2}), 7);  // truncated as in 2021.01
  EXPECT_EQ(FragmentCount(0.1, {}), 5);           // minimum of 5
  EXPECT_EQ(FragmentCount(100, {0, 1, 1}), 360);  // $fa bound
  EXPECT_EQ(FragmentCount(1, {0, 1, 0.01}), 360);
  EXPECT_EQ(FragmentCount(1, {0, 0.5, 0.1}), 63);  // $fs bound: ceil(2*pi/0.1)
}

TEST(Primitives, CubeVolumeAreaAndCenter) {
  auto m = CubeMesh(CubeSpec{{2, 3, 4}, true});
  ASSERT_TRUE(m.ok());
  EXPECT_EQ(m->VertexCount(), 8u);
  EXPECT_EQ(m->TriangleCount(), 12u);
  EXPECT_DOUBLE_EQ(kernel::SignedVolume(*m), 24.0);
  EXPECT_DOUBLE_EQ(kernel::SurfaceArea(*m), 52.0);
  EXPECT_EQ(kernel::Bounds(*m).min, Vec3(-1, -1.5, -2));
  ExpectValidSolid(*m);
}

TEST(Primitives, SphereVolumeIsThatOfItsInscribedPolyhedron) {
  // Each band between rings is a frustum-like solid; sum the exact volumes of the
  // tetrahedra fanning from the centre instead: independent of the mesh code's winding.
  const double r = 2.0;
  const int n = 16, rings = 8;
  auto m = SphereMesh(SphereSpec{r, {16, 12, 2}});
  ASSERT_TRUE(m.ok());
  auto p = [&](int i, int j) {
    double phi = kernel::kPi * (i + 0.5) / rings, th = 2 * kernel::kPi * (j % n) / n;
    return Vec3(r * std::sin(phi) * std::cos(th), r * std::sin(phi) * std::sin(th),
                r * std::cos(phi));
  };
  auto tet = [](Vec3 a, Vec3 b, Vec3 c) { return glm::dot(a, glm::cross(b, c)) / 6.0; };
  double v = 0;
  for (int i = 0; i + 1 < rings; ++i)
    for (int j = 0; j < n; ++j) {
      v += tet(p(i, j), p(i + 1, j), p(i + 1, j + 1));
      v += tet(p(i, j), p(i + 1, j + 1), p(i, j + 1));
    }
  // Caps: n-gons at the first and last ring (their pyramids to the centre).
  double capR = r * std::sin(kernel::kPi * 0.5 / rings),
         capZ = r * std::cos(kernel::kPi * 0.5 / rings);
  double polygon = 0.5 * n * capR * capR * std::sin(2 * kernel::kPi / n);
  v += 2 * polygon * capZ / 3.0;
  EXPECT_NEAR(kernel::SignedVolume(*m), v, 1e-12 * v);
  EXPECT_LT(v, 4.0 / 3.0 * kernel::kPi * r * r * r);
}

TEST(Primitives, ZeroSizesGiveEmptyMeshes) {
  EXPECT_TRUE(CubeMesh(CubeSpec{{0, 1, 1}, false})->Empty());
  EXPECT_TRUE(SphereMesh(SphereSpec{0.0, {}})->Empty());
  EXPECT_TRUE(CylinderMesh(CylinderSpec{0, 1, 1, false, {}})->Empty());
  EXPECT_TRUE(CylinderMesh(CylinderSpec{1, 0, 0, false, {}})->Empty());
}

TEST(Primitives, InvalidParametersNameTheRuleAndValue) {
  auto s = SphereMesh(SphereSpec{-2.5, {}});
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().message(), "sphere radius must be finite and >= 0 (got -2.5)");
  auto c = CubeMesh(CubeSpec{{1, NAN, 1}, false});
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.error().message().find("cube size y"), std::string::npos);
  auto cyl = CylinderMesh(CylinderSpec{1, 1, -1, false, {}});
  ASSERT_FALSE(cyl.ok());
  EXPECT_NE(cyl.error().message().find("cylinder r2"), std::string::npos);
  auto fa = SphereMesh(SphereSpec{1, {0, 0, 2}});
  ASSERT_FALSE(fa.ok());
  EXPECT_NE(fa.error().message().find("$fa must be > 0 (got 0)"), std::string::npos);
  auto p = PolyhedronMesh(PolyhedronSpec{{{0, 0, 0}}, {{0, 1, 2}}});
  ASSERT_FALSE(p.ok());
  EXPECT_NE(p.error().message().find("out of range"), std::string::npos);
}

// polyhedron() as OpenSCAD documents it: a cube with clockwise faces seen from outside.
PolyhedronSpec OpenScadCube() {
  PolyhedronSpec s;
  s.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
              {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  s.faces = {{0, 1, 2, 3}, {4, 5, 1, 0}, {7, 6, 5, 4}, {5, 6, 2, 1}, {6, 7, 3, 2}, {7, 4, 0, 3}};
  return s;
}

TEST(Primitives, PolyhedronCubeIsOutward) {
  auto m = PolyhedronMesh(OpenScadCube());
  ASSERT_TRUE(m.ok());
  EXPECT_EQ(m->TriangleCount(), 12u);
  EXPECT_DOUBLE_EQ(kernel::SignedVolume(*m), 1.0);
  ExpectValidSolid(*m);
}

TEST(Primitives, PolyhedronWithWrongWindingIsRepaired) {
  PolyhedronSpec s = OpenScadCube();
  for (auto& f : s.faces) std::reverse(f.begin(), f.end());  // all counter-clockwise
  std::reverse(s.faces[2].begin(), s.faces[2].end());        // and one inconsistent
  auto m = PolyhedronMesh(s);
  ASSERT_TRUE(m.ok());
  EXPECT_DOUBLE_EQ(kernel::SignedVolume(*m), 1.0);
  ExpectValidSolid(*m);
}

TEST(Primitives, PolyhedronWithConcaveFace) {
  // An L-shaped prism: the L faces are concave hexagons.
  PolyhedronSpec s;
  const double l[6][2] = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  for (int z = 0; z < 2; ++z)
    for (const auto& p : l) s.points.emplace_back(p[0], p[1], z);
  s.faces.push_back({0, 1, 2, 3, 4, 5});    // bottom, clockwise from below
  s.faces.push_back({11, 10, 9, 8, 7, 6});  // top
  for (std::uint32_t i = 0; i < 6; ++i) {
    std::uint32_t j = (i + 1) % 6;
    s.faces.push_back({i, i + 6, j + 6, j});
  }
  auto m = PolyhedronMesh(s);
  ASSERT_TRUE(m.ok());
  EXPECT_DOUBLE_EQ(kernel::SignedVolume(*m), 3.0);
  ExpectValidSolid(*m);
}

}  // namespace
}  // namespace coons::tessellate

namespace coons::tessellate {
namespace {

TEST(Primitives, TorusIsAValidGenusOneSolid) {
  auto m = TorusMesh(TorusSpec{3.0, 1.0, {24, 12, 2}});
  ASSERT_TRUE(m.ok());
  EXPECT_EQ(m->VertexCount(), 24u * 24u);
  kernel::MeshReport r = kernel::CheckMesh(*m);
  EXPECT_TRUE(r.Valid()) << r.Summary();
  EXPECT_EQ(kernel::Genus(*m), 1);
  // The inscribed polyhedral torus is a little smaller than 2 pi^2 R r^2.
  const double analytic = 2 * kernel::kPi * kernel::kPi * 3.0;
  EXPECT_LT(kernel::SignedVolume(*m), analytic);
  EXPECT_GT(kernel::SignedVolume(*m), 0.97 * analytic);
}

TEST(Primitives, TorusRejectsSelfIntersectingRadii) {
  auto m = TorusMesh(TorusSpec{1.0, 2.0, {}});
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.error().message(), "torus minor radius (2) must be < major radius (1)");
  EXPECT_TRUE(TorusMesh(TorusSpec{1.0, 0.0, {}})->Empty());
}

}  // namespace
}  // namespace coons::tessellate
