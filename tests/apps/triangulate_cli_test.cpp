// `coons triangulate`, run as the real binary: a lattice whose triangulation and Voronoi cells
// are known in closed form, and located errors for malformed point files.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "apps/process.h"
#include "coons/io/mesh_readers.h"
#include "coons/kernel/mesh_measures.h"

namespace coons {
namespace {

namespace fs = std::filesystem;

test::ProcessResult Coons(std::vector<std::string> args) {
  std::vector<std::string> argv{COONS_CLI};
  argv.insert(argv.end(), args.begin(), args.end());
  return test::RunProcess(argv, 120.0);
}

fs::path Scratch() {
  fs::path d = fs::temp_directory_path() / ("coons_triangulate_cli_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

TEST(TriangulateCli, LatticeTerrainAndVoronoiCells) {
  // A 6 x 4 lattice of unit spacing with heights z = x + y (a plane), plus a duplicate.
  const fs::path in = Scratch() / "lattice.xyz";
  {
    std::ofstream f(in);
    f << "# x y z\n";
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 4; ++j) f << i << ", " << j << ", " << i + j << "\n";
    f << "2 2 4\n";
  }
  const fs::path out = Scratch() / "terrain.obj", vor = Scratch() / "cells.obj";
  auto r = Coons({"triangulate", in.string(), "-o", out.string(), "--voronoi", vor.string(),
                  "--margin", "0.1"});
  ASSERT_TRUE(r.exited && r.code == 0) << r.output;
  EXPECT_NE(r.output.find("points:    25 (24 distinct)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("triangles: 30"), std::string::npos) << r.output;  // 2 per cell
  EXPECT_NE(r.output.find("hull:      16 vertices"), std::string::npos) << r.output;
  auto terrain = io::ReadMeshFile(out.string());
  ASSERT_TRUE(terrain.ok());
  EXPECT_EQ(terrain->mesh.VertexCount(), 24u);
  // The plane z = x + y over a 5 x 3 rectangle: area 15 * sqrt(3).
  EXPECT_NEAR(kernel::SurfaceArea(terrain->mesh), 15.0 * std::sqrt(3.0), 1e-9);
  auto cells = io::ReadMeshFile(vor.string());
  ASSERT_TRUE(cells.ok());
  // The box is the lattice's grown by 0.1 * 5 = 0.5 on each side: 6 x 4, tiled by the cells.
  EXPECT_NEAR(kernel::SurfaceArea(cells->mesh), 24.0, 1e-9);
  fs::remove_all(Scratch());
}

TEST(TriangulateCli, MalformedPointsAreLocated) {
  const fs::path in = Scratch() / "bad.xyz";
  std::ofstream(in) << "0 0 0\n1 0\n1 x 2\n";
  auto r = Coons({"triangulate", in.string(), "-o", (Scratch() / "o.obj").string()});
  ASSERT_TRUE(r.exited);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.output.find("bad.xyz:3:3: expected a finite number, found 'x'"), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(Scratch() / "o.obj"));
  fs::remove_all(Scratch());
}

}  // namespace
}  // namespace coons
