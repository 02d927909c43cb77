#include "coons/kernel/voxelize.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>

#include "coons/kernel/mesh_checks.h"
#include "coons/kernel/mesh_measures.h"
#include "coons/kernel/transform.h"
#include "kernel/test_meshes.h"

namespace coons::kernel {
namespace {

Mesh BoxMesh(const Vec3& lo, const Vec3& hi) { return test::Box(lo, hi); }

Mesh SphereMesh(double r, int slices, int stacks) { return test::PoleSphere(r, slices, stacks); }

// Torus around the z axis: major radius R, minor radius r.
Mesh TorusMesh(double R, double r, int nu, int nv) { return test::TorusGrid(R, r, nu, nv); }

// Every octree leaf is uniform over the grid voxels it covers, every internal node is not,
// and the per-class leaf counts match.
void ExpectOctreeConsistent(const VoxelGrid& g) {
  const auto& nodes = g.Nodes();
  ASSERT_FALSE(nodes.empty());
  EXPECT_EQ(nodes[0].size, 1 << g.Levels());
  VoxelCounts leaves;
  std::size_t covered = 0;
  for (const VoxelOctreeNode& n : nodes) {
    if (!n.Leaf()) {
      for (int c = 0; c < 8; ++c) EXPECT_EQ(nodes[n.firstChild + c].size * 2, n.size);
      continue;
    }
    bool overlaps = false;
    for (int k = n.origin[2]; k < n.origin[2] + n.size; ++k)
      for (int j = n.origin[1]; j < n.origin[1] + n.size; ++j)
        for (int i = n.origin[0]; i < n.origin[0] + n.size; ++i) {
          EXPECT_EQ(g.At(i, j, k), n.state);
          if (i < g.Dims()[0] && j < g.Dims()[1] && k < g.Dims()[2]) {
            overlaps = true;
            ++covered;
          }
        }
    if (n.state == VoxelState::kPartial) {
      EXPECT_EQ(n.size, 1);
    }
    if (!overlaps) continue;
    if (n.state == VoxelState::kFull)
      ++leaves.full;
    else if (n.state == VoxelState::kPartial)
      ++leaves.partial;
    else
      ++leaves.empty;
  }
  EXPECT_EQ(covered, g.VoxelCount());
  EXPECT_EQ(leaves, g.CellCounts());
}

VoxelGrid GridOf(std::array<int, 3> dims, const std::function<bool(int, int, int)>& full) {
  std::vector<VoxelState> s;
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i)
        s.push_back(full(i, j, k) ? VoxelState::kFull : VoxelState::kEmpty);
  auto g = VoxelGrid::FromStates(Vec3(0), 1.0, dims, std::move(s));
  EXPECT_TRUE(g.ok());
  return std::move(g).value();
}

VoxelizeOptions Res(int resolution,
                    VoxelizeOptions::InsideTest test = VoxelizeOptions::InsideTest::kParity) {
  VoxelizeOptions o;
  o.resolution = resolution;
  o.insideTest = test;
  return o;
}

void ExpectValidMesh(const Mesh& m, long genus, std::size_t components) {
  MeshReport r = CheckMesh(m);
  EXPECT_TRUE(r.Valid()) << r.Summary();
  EXPECT_EQ(Genus(m), genus);
  EXPECT_EQ(ConnectedComponents(m), components);
}

TEST(VoxelizeTest, RejectsBadInput) {
  Mesh box = BoxMesh(Vec3(0), Vec3(1));
  for (int res : {0, -3, kMaxVoxelResolution + 1}) {
    auto r = Voxelize(box, Res(res));
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().code(), ErrorCode::kInvalidArgument);
    EXPECT_NE(r.error().message().find("(" + std::to_string(res) + ")"), std::string::npos)
        << r.error().message();
  }
  auto empty = Voxelize(Mesh{});
  ASSERT_FALSE(empty.ok());
  EXPECT_NE(empty.error().message().find("no triangles"), std::string::npos);

  Mesh nan = box;
  nan.positions[3].x = std::nan("");
  auto n = Voxelize(nan);
  ASSERT_FALSE(n.ok());
  EXPECT_NE(n.error().message().find("vertex 3"), std::string::npos) << n.error().message();

  Mesh open = box;
  open.triangles.pop_back();
  auto o = Voxelize(open);
  ASSERT_FALSE(o.ok());
  EXPECT_EQ(o.error().code(), ErrorCode::kGeometry);
  EXPECT_NE(o.error().message().find("3 edges are not matched"), std::string::npos)
      << o.error().message();

  auto point = Voxelize(BoxMesh(Vec3(1), Vec3(1)));
  ASSERT_FALSE(point.ok());
  EXPECT_NE(point.error().message().find("zero extent"), std::string::npos)
      << point.error().message();

  auto badGrid = VoxelGrid::FromStates(Vec3(0), 1.0, {2, 2, 2}, std::vector<VoxelState>(7));
  ASSERT_FALSE(badGrid.ok());
  EXPECT_NE(badGrid.error().message().find("7 states"), std::string::npos);
  EXPECT_FALSE(VoxelGrid::FromStates(Vec3(0), 0.0, {1, 1, 1}, {VoxelState::kFull}).ok());
  EXPECT_FALSE(VoxelGrid::FromStates(Vec3(0), 1.0, {0, 1, 1}, {}).ok());
  EXPECT_FALSE(
      VoxelGrid::FromStates(Vec3(INFINITY, 0, 0), 1.0, {1, 1, 1}, {VoxelState::kFull}).ok());

  VoxelGrid g = GridOf({1, 1, 1}, [](int, int, int) { return true; });
  auto m = VoxelsToMesh(g, {.splitOffset = -1.0});
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.error().message().find("-1"), std::string::npos);
}

TEST(VoxelizeTest, AlignedBoxesGiveExactCountsAndVolume) {
  // Two unit cubes 2 apart: bounds 4 x 1 x 1, resolution 8, cell 0.5, grid 8 x 2 x 2. The
  // faces lie in grid planes, so no voxel is partial.
  Mesh m = BoxMesh(Vec3(0), Vec3(1));
  m.Append(BoxMesh(Vec3(3, 0, 0), Vec3(4, 1, 1)));
  for (auto test : {VoxelizeOptions::InsideTest::kParity, VoxelizeOptions::InsideTest::kWinding}) {
    auto g = Voxelize(m, Res(8, test));
    ASSERT_TRUE(g.ok()) << g.error().message();
    EXPECT_EQ(g->Dims(), (std::array<int, 3>{8, 2, 2}));
    EXPECT_EQ(g->CellSize(), 0.5);
    EXPECT_EQ(g->Counts(), (VoxelCounts{.full = 16, .empty = 16, .partial = 0}));
    EXPECT_EQ(g->Volume(true), 2.0);
    ExpectOctreeConsistent(*g);
    for (int i = 0; i < 8; ++i)
      EXPECT_EQ(g->At(i, 1, 1), (i < 2 || i >= 6) ? VoxelState::kFull : VoxelState::kEmpty);
    auto mesh = VoxelsToMesh(*g);
    ASSERT_TRUE(mesh.ok());
    ExpectValidMesh(*mesh, 0, 2);
    EXPECT_EQ(SignedVolume(*mesh), 2.0);
    // 2 cubes of 2x2x2 voxels: 6 faces x 4 squares x 2 triangles each.
    EXPECT_EQ(mesh->TriangleCount(), 2u * 6 * 4 * 2);
  }
  // Far from the origin the classification is the same (cells are tested in coordinates
  // relative to the grid corner).
  {
    Mesh far = m.Transformed(Transform::Translate(Vec3(1e8 + 0.1, -3e7 - 0.3, 7e6 + 0.7)));
    auto g = Voxelize(far, Res(8));
    ASSERT_TRUE(g.ok());
    EXPECT_EQ(g->Counts(), (VoxelCounts{.full = 16, .empty = 16, .partial = 0}));
  }
  // A box 2 x 1 x 0.5 at resolution 8: 8 x 4 x 2 = 64 full voxels, volume 1.
  auto g = Voxelize(BoxMesh(Vec3(-1, 3, 7), Vec3(1, 4, 7.5)), Res(8));
  ASSERT_TRUE(g.ok());
  EXPECT_EQ(g->Counts(), (VoxelCounts{.full = 64, .empty = 0, .partial = 0}));
  EXPECT_EQ(g->Volume(false), 1.0);
}

TEST(VoxelizeTest, Deterministic) {
  Mesh t = TorusMesh(2.0, 0.7, 32, 16);
  auto a = Voxelize(t, Res(20));
  auto b = Voxelize(t, Res(20));
  ASSERT_TRUE(a.ok() && b.ok());
  ASSERT_EQ(a->Nodes().size(), b->Nodes().size());
  for (std::size_t i = 0; i < a->Nodes().size(); ++i) {
    EXPECT_EQ(a->Nodes()[i].origin, b->Nodes()[i].origin);
    EXPECT_EQ(a->Nodes()[i].state, b->Nodes()[i].state);
    EXPECT_EQ(a->Nodes()[i].firstChild, b->Nodes()[i].firstChild);
  }
  auto ma = VoxelsToMesh(*a), mb = VoxelsToMesh(*b);
  EXPECT_EQ(ma->positions, mb->positions);
  EXPECT_EQ(ma->triangles, mb->triangles);
}

TEST(VoxelizeTest, SolidsTouchingAlongAnEdgeAreAccepted) {
  // Two unit cubes sharing only the edge x = 1, y = 1: a closed but non-manifold input.
  Mesh m = BoxMesh(Vec3(0), Vec3(1));
  m.Append(BoxMesh(Vec3(1, 1, 0), Vec3(2, 2, 1)));
  auto welded = m;  // share the edge's vertices, as a welded mesh would
  for (auto& t : welded.triangles)
    for (auto& v : t)
      for (std::uint32_t w = 0; w < v; ++w)
        if (welded.positions[w] == welded.positions[v]) {
          v = w;
          break;
        }
  auto g = Voxelize(welded, Res(4));
  ASSERT_TRUE(g.ok()) << g.error().message();
  EXPECT_EQ(g->Counts(), (VoxelCounts{.full = 16, .empty = 16, .partial = 0}));
  auto mesh = VoxelsToMesh(*g);
  ASSERT_TRUE(mesh.ok());
  ExpectValidMesh(*mesh, 0, 2);
  EXPECT_NEAR(SignedVolume(*mesh), 2.0, 1e-2);
}

TEST(VoxelizeTest, OctreeCollapsesUniformRegions) {
  VoxelGrid all = GridOf({4, 4, 4}, [](int, int, int) { return true; });
  EXPECT_EQ(all.Nodes().size(), 1u);
  EXPECT_EQ(all.CellCounts(), (VoxelCounts{.full = 1}));
  // 3^3 full in a 4^3 cube: one 2^3 full child and 19 single full voxels overlap the grid.
  VoxelGrid odd = GridOf({3, 3, 3}, [](int, int, int) { return true; });
  EXPECT_EQ(odd.Levels(), 2);
  EXPECT_EQ(odd.CellCounts(), (VoxelCounts{.full = 20}));
  ExpectOctreeConsistent(odd);
}

TEST(VoxelizeTest, SphereVolumeConvergesWithResolution) {
  const double r = 1.0;
  Mesh s = SphereMesh(r, 128, 64);
  const double meshVolume = SignedVolume(s);
  const double exact = 4.0 / 3.0 * kPi * r * r * r;
  ASSERT_NEAR(meshVolume, exact, 2e-3 * exact);
  double previousPartial = INFINITY;
  for (int res : {8, 16, 32, 64}) {
    auto g = Voxelize(s, Res(res));
    ASSERT_TRUE(g.ok());
    ExpectOctreeConsistent(*g);
    const double h = g->CellSize();
    EXPECT_EQ(g->Counts().Total(), static_cast<std::size_t>(res) * res * res);
    // Full voxels are inside, full + partial cover the solid.
    EXPECT_LE(g->Volume(false), meshVolume);
    EXPECT_GE(g->Volume(true), meshVolume);
    // Partial voxels lie within sqrt(3) h of the surface: their volume is at most the shell.
    const double partial = g->Volume(true) - g->Volume(false);
    EXPECT_LE(partial, 4 * kPi * r * r * 2 * std::sqrt(3.0) * h * 1.2);
    EXPECT_LT(partial, 0.6 * previousPartial);
    previousPartial = partial;
    // The midpoint estimate converges to the sphere.
    const double estimate = g->Volume(false) + 0.5 * partial;
    EXPECT_NEAR(estimate, exact, 4 * kPi * r * r * std::sqrt(3.0) * h + 2e-3 * exact);
  }
}

TEST(VoxelizeTest, ParityAndWindingVoxelizationsAgree) {
  Mesh t = TorusMesh(2.0, 0.7, 48, 24);
  auto a = Voxelize(t, Res(24, VoxelizeOptions::InsideTest::kParity));
  auto b = Voxelize(t, Res(24, VoxelizeOptions::InsideTest::kWinding));
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a->Counts(), b->Counts());
  for (int k = 0; k < a->Dims()[2]; ++k)
    for (int j = 0; j < a->Dims()[1]; ++j)
      for (int i = 0; i < a->Dims()[0]; ++i) {
        EXPECT_EQ(a->At(i, j, k), b->At(i, j, k));
      }
  EXPECT_GT(a->Counts().full, 0u);
  EXPECT_GT(a->Counts().partial, 0u);
  EXPECT_GT(a->Counts().empty, 0u);
  // The hole of the torus is empty.
  EXPECT_EQ(a->At(a->Dims()[0] / 2, a->Dims()[1] / 2, a->Dims()[2] / 2), VoxelState::kEmpty);
}

TEST(VoxelizeTest, ExportedSphereAndTorusAreValid) {
  auto gs = Voxelize(SphereMesh(1.0, 48, 24), Res(16));
  ASSERT_TRUE(gs.ok());
  for (bool partial : {true, false}) {
    auto m = VoxelsToMesh(*gs, {.includePartial = partial});
    ASSERT_TRUE(m.ok());
    ExpectValidMesh(*m, 0, 1);
    const double h = gs->CellSize();
    EXPECT_NEAR(SignedVolume(*m), gs->Volume(partial), 1e-2 * h * h * h);
  }
  auto gt = Voxelize(TorusMesh(2.0, 0.7, 48, 24), Res(32));
  ASSERT_TRUE(gt.ok());
  auto mt = VoxelsToMesh(*gt);
  ASSERT_TRUE(mt.ok());
  ExpectValidMesh(*mt, 1, 1);
}

TEST(VoxelizeTest, RingOfVoxelsHasGenusOne) {
  VoxelGrid ring = GridOf({3, 3, 1}, [](int i, int j, int) { return !(i == 1 && j == 1); });
  auto m = VoxelsToMesh(ring);
  ASSERT_TRUE(m.ok());
  ExpectValidMesh(*m, 1, 1);
  EXPECT_EQ(SignedVolume(*m), 8.0);
}

TEST(VoxelizeTest, EdgeAndCornerContactsAreSplit) {
  // Two voxels sharing only an edge, two sharing only a corner.
  VoxelGrid edge = GridOf({2, 2, 1}, [](int i, int j, int) { return i == j; });
  VoxelGrid corner = GridOf({2, 2, 2}, [](int i, int j, int k) { return i == j && j == k; });
  for (const VoxelGrid* g : {&edge, &corner}) {
    auto m = VoxelsToMesh(*g);
    ASSERT_TRUE(m.ok());
    ExpectValidMesh(*m, 0, 2);
    EXPECT_NEAR(SignedVolume(*m), 2.0, 1e-2);
    // Without the offset the topology is still 2-manifold (only the touching is reported).
    auto flat = VoxelsToMesh(*g, {.splitOffset = 0.0});
    ASSERT_TRUE(flat.ok());
    MeshReport r = CheckMesh(*flat);
    EXPECT_TRUE(r.Closed() && r.VertexManifold() && r.Oriented() && r.Outward()) << r.Summary();
    EXPECT_EQ(SignedVolume(*flat), 2.0);
  }
  // Two cavities touching along an edge inside a block: both ends of the shared edge are
  // single vertices, so midpoints separate the sheets.
  VoxelGrid cavities = GridOf({4, 4, 3}, [](int i, int j, int k) {
    return !(k == 1 && ((i == 1 && j == 1) || (i == 2 && j == 2)));
  });
  auto mc = VoxelsToMesh(cavities);
  ASSERT_TRUE(mc.ok());
  ExpectValidMesh(*mc, 0, 2);
  EXPECT_NEAR(SignedVolume(*mc), 46.0, 1e-2);
}

TEST(VoxelizeTest, CheckerboardGivesValidMesh) {
  VoxelGrid g = GridOf({4, 4, 4}, [](int i, int j, int k) { return (i + j + k) % 2 == 0; });
  auto m = VoxelsToMesh(g);
  ASSERT_TRUE(m.ok());
  ExpectValidMesh(*m, 0, 32);
  // Every corner of every voxel is split and pulled in by 1e-3 cells: about 3e-3 of the
  // volume of each voxel is lost.
  EXPECT_NEAR(SignedVolume(*m), 32.0, 32 * 5e-3);
}

TEST(VoxelizeTest, RandomVoxelSetsGiveValidMeshes) {
  std::mt19937 rng(2024);
  for (int trial = 0; trial < 12; ++trial) {
    std::bernoulli_distribution coin(trial % 3 == 0 ? 0.3 : 0.55);
    std::vector<VoxelState> s(5 * 5 * 5);
    std::size_t full = 0;
    for (auto& v : s) {
      v = coin(rng) ? VoxelState::kFull : VoxelState::kEmpty;
      full += v == VoxelState::kFull;
    }
    auto g = VoxelGrid::FromStates(Vec3(0.5, -2, 1), 0.25, {5, 5, 5}, std::move(s));
    ASSERT_TRUE(g.ok());
    ExpectOctreeConsistent(*g);
    auto m = VoxelsToMesh(*g);
    ASSERT_TRUE(m.ok());
    MeshReport r = CheckMesh(*m);
    EXPECT_TRUE(r.Valid()) << "trial " << trial << ": " << r.Summary();
    EXPECT_NEAR(SignedVolume(*m), g->Volume(true), 0.05 * g->Volume(true));
  }
}

// Minimal OBJ reader for the shared test meshes (v and f lines; polygons fanned).
Mesh ReadObj(const std::string& path) { return test::ReadSimpleObj(path); }

TEST(VoxelizeTest, SharedMeshesKeepTheirGenus) {
  const std::string dir = std::string(COONS_SHARED_DIR) + "/data/meshes/";
  struct Case {
    const char* file;
    long genus;
  };
  for (const Case& c : {Case{"spot_triangulated.obj", 0}, Case{"bob_tri.obj", 1}}) {
    if (!std::filesystem::exists(dir + c.file)) GTEST_SKIP() << "no " << dir << c.file;
    const Mesh m = ReadObj(dir + c.file);
    ASSERT_EQ(Genus(m), c.genus) << c.file;
    auto tree = TriangleOctree::Build(m);
    ASSERT_TRUE(tree.ok());
    std::mt19937 rng(9);
    const AABB b = Bounds(m);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int i = 0; i < 200; ++i) {
      Vec3 p = b.min + Vec3(u(rng), u(rng), u(rng)) * b.Size();
      EXPECT_EQ(tree->InsideByParity(p).inside, tree->InsideByWinding(p)) << c.file;
    }
    auto g = Voxelize(m, Res(32));
    ASSERT_TRUE(g.ok()) << g.error().message();
    EXPECT_LE(g->Volume(false), SignedVolume(m));
    EXPECT_GE(g->Volume(true), SignedVolume(m));
    auto vm = VoxelsToMesh(*g);
    ASSERT_TRUE(vm.ok());
    ExpectValidMesh(*vm, c.genus, 1);
  }
}

}  // namespace
}  // namespace coons::kernel
