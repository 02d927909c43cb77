// bicubic_patch, bezier_surface, bspline_surface, lathe and subdivide in scenes: analytic
// areas and volumes of what they make, and located errors for bad arguments.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "coons/csg/evaluate.h"
#include "coons/io/scene_reader.h"
#include "coons/kernel/mesh_checks.h"
#include "coons/kernel/mesh_measures.h"
#include "io/scene_text.h"

namespace coons::io {
namespace {

using test::Failure;
using test::Render;

// "[[x, y, 0], ...]" for an n x m grid over [0, 2] x [0, 3] (evenly spaced control points of
// a flat patch, which is then the rectangle itself: area 6).
std::string FlatGrid(int n, int m, bool rows) {
  std::string s = "[";
  for (int i = 0; i < n; ++i) {
    if (rows) s += i ? ", [" : "[";
    for (int j = 0; j < m; ++j) {
      if (j || (!rows && i)) s += ", ";
      s += "[" + std::to_string(2.0 * i / (n - 1)) + ", " + std::to_string(3.0 * j / (m - 1)) +
           ", 0]";
    }
    if (rows) s += "]";
  }
  return s + "]";
}

TEST(SurfaceSceneModules, FlatPatchesExportTheirArea) {
  for (const std::string& src :
       {"bicubic_patch(" + FlatGrid(4, 4, false) + ");",
        "bezier_surface(" + FlatGrid(2, 5, true) + ");",
        "bezier_surface(grids = [" + FlatGrid(3, 2, true) + "]);",
        "bspline_surface(points = " + FlatGrid(5, 6, true) + ", degree = [2, 3]);",
        "bspline_surface(" + FlatGrid(4, 4, true) +
            ", 1, knots = [[0, 0, 1, 2, 3, 3], [0, 0, 0.5, 0.7, 1, 1]]);"}) {
    auto mesh = Render("$tol = 0.01;\n" + src);
    ASSERT_TRUE(mesh.ok()) << src << ": " << mesh.error().ToString();
    EXPECT_NEAR(kernel::SurfaceArea(*mesh), 6.0, 1e-9) << src;
    EXPECT_GT(kernel::CheckMesh(*mesh).boundaryEdgeCount, 0u) << src;  // open
  }
}

TEST(SurfaceSceneModules, AnOpenPatchIsNotABooleanOperand) {
  auto e = Failure("difference() { bicubic_patch(" + FlatGrid(4, 4, false) + "); cube(1); }");
  EXPECT_NE(e.message().find("closed"), std::string::npos) << e.ToString();
}

// The closed rectangle r in [1, 2], z in [0, 1] turned a full circle: a ring of volume
// pi (4 - 1) 1. Every triangle is within the chordal tolerance of the surface (area 12 pi), so
// the volume is within tol * 12 pi.
TEST(SurfaceSceneModules, LatheOfAClosedRectangleIsARing) {
  const double tol = 1e-3;
  auto mesh = Render("lathe(points = [[1, 0], [2, 0], [2, 1], [1, 1], [1, 0]], tolerance = " +
                     std::to_string(tol) + ");");
  ASSERT_TRUE(mesh.ok()) << mesh.error().ToString();
  const kernel::MeshReport r = kernel::CheckMesh(*mesh);
  EXPECT_TRUE(r.Valid()) << r.Summary();
  EXPECT_EQ(r.boundaryEdgeCount, 0u);
  EXPECT_NEAR(r.signedVolume, 3.0 * M_PI, tol * 12.0 * M_PI);
  // A quarter of an open profile: the cylinder r = 2, z in [0, 1], area 2 pi 2 1 / 4.
  auto quarter = Render("lathe([[2, 0], [2, 1]], angle = 90, tolerance = 1e-4);");
  ASSERT_TRUE(quarter.ok()) << quarter.error().ToString();
  EXPECT_NEAR(kernel::SurfaceArea(*quarter), M_PI, 1e-4 * 2.0 * M_PI);
}

constexpr const char* kCubeCage =
    "polyhedron(points = [[-1, -1, -1], [1, -1, -1], [1, 1, -1], [-1, 1, -1], [-1, -1, 1], "
    "[1, -1, 1], [1, 1, 1], [-1, 1, 1]], faces = [[0, 1, 2, 3], [4, 5, 1, 0], [7, 6, 5, 4], "
    "[5, 6, 2, 1], [6, 7, 3, 2], [7, 4, 0, 3]]);";

// The Catmull-Clark limit of the cube [-1, 1]^3: after one round the face centre (0, 0, 1) is
// a regular vertex with edge neighbours at height 3/4 and corner neighbours at 5/9 (the
// valence-3 corner rule (Q + 2R) / 3), so its limit height is (16 + 4 * 3 + 4 * 5/9) / 36 =
// 68/81. By symmetry that is the surface's extent along each axis.
TEST(SurfaceSceneModules, CatmullClarkLimitOfACube) {
  auto mesh = Render(std::string("subdivide(\"catmull_clark\", tolerance = 1e-4) ") + kCubeCage);
  ASSERT_TRUE(mesh.ok()) << mesh.error().ToString();
  const kernel::MeshReport r = kernel::CheckMesh(*mesh);
  EXPECT_TRUE(r.Valid()) << r.Summary();
  const double h = 68.0 / 81.0;
  const kernel::AABB box = kernel::Bounds(*mesh);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(box.max[i], h, 1e-9);
    EXPECT_NEAR(box.min[i], -h, 1e-9);
  }
  EXPECT_LT(r.signedVolume, 8.0 * h * h * h);                     // inside the box of its extent
  EXPECT_GT(r.signedVolume, 4.0 / 3.0 * M_PI * h * h * h * 0.9);  // near-spherical, convex
  // Two uniform rounds (control points, not limit points) are closed and shrink the cube.
  auto refined = Render(std::string("subdivide(levels = 2) ") + kCubeCage);
  ASSERT_TRUE(refined.ok()) << refined.error().ToString();
  const kernel::MeshReport r2 = kernel::CheckMesh(*refined);
  EXPECT_TRUE(r2.Valid()) << r2.Summary();
  EXPECT_EQ(refined->triangles.size(), 6u * 16u * 2u);
  EXPECT_LT(r2.signedVolume, 8.0);
  EXPECT_GT(r2.signedVolume, r.signedVolume);
}

TEST(SurfaceSceneModules, LoopOfAnOctahedronIsClosed) {
  auto mesh = Render(
      "subdivide(scheme = \"loop\", levels = 1) polyhedron(points = [[1, 0, 0], [-1, 0, 0], "
      "[0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]], faces = [[0, 4, 2], [2, 4, 1], [1, 4, 3], "
      "[3, 4, 0], [0, 2, 5], [2, 1, 5], [1, 3, 5], [3, 0, 5]]);");
  ASSERT_TRUE(mesh.ok()) << mesh.error().ToString();
  const kernel::MeshReport r = kernel::CheckMesh(*mesh);
  EXPECT_TRUE(r.Valid()) << r.Summary();
  EXPECT_EQ(mesh->triangles.size(), 32u);
  EXPECT_LT(r.signedVolume, 4.0 / 3.0);  // the octahedron's
  EXPECT_GT(r.signedVolume, 0.0);
}

// Errors name the rule and the value and point at the argument (line 2 here).
TEST(SurfaceSceneModules, BadArgumentsGiveLocatedErrors) {
  struct Case {
    std::string source;
    std::string message;
    int column;
  };
  const Case cases[] = {
      {"bicubic_patch(points = [[0, 0, 0], [1, 0, 0]]);", "needs 16 points", 15},
      {"bezier_surface([[[0, 0, 0], [1, 0, 0]], [[0, 1, 0]]]);", "not rectangular", 16},
      {"bspline_surface(" + FlatGrid(3, 3, true) + ", degree = 0);", "degree must be", 0},
      {"bspline_surface(" + FlatGrid(3, 3, true) + ", degree = 3);", "needs at least 4", 17},
      {"bspline_surface(" + FlatGrid(3, 3, true) +
           ", 2, knots = [[0, 0, 0, 1, 1], [0, 0, 0, 1, 1, 1]]);",
       "u: ", 17},
      {"lathe([[1, 0]]);", "at least 2 profile points", 7},
      {"lathe([[-1, 0], [1, 1]]);", "r >= 0", 7},
      {"lathe([[1, 0], [1, 1]], angle = 400);", "angle must be a number in (0, 360]", 0},
      {std::string("subdivide(scheme = \"doo_sabin\") ") + kCubeCage, "catmull_clark", 11},
      {std::string("subdivide(levels = 11) ") + kCubeCage, "levels must be an integer in [0, 10]",
       11},
      {"subdivide() cube(1);", "one polyhedron child", 1},
      {"subdivide(\"loop\") polyhedron(points = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1], "
       "[0, 0, -1], [1, 1, 1]], faces = [[0, 1, 2], [1, 0, 3], [0, 1, 4], [1, 0, 5]]);",
       "not 2-manifold", 1},
  };
  for (const Case& c : cases) {
    const Error e = Failure("x = 1;\n" + c.source);
    EXPECT_NE(e.message().find(c.message), std::string::npos) << c.source << "\n" << e.ToString();
    ASSERT_TRUE(e.loc().has_value()) << c.source;
    EXPECT_EQ(e.loc()->line, 2) << c.source;
    if (c.column) {
      EXPECT_EQ(e.loc()->column, c.column) << c.source << "\n" << e.ToString();
    }
  }
}

}  // namespace
}  // namespace coons::io
