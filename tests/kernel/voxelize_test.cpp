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

// The volume a voxel mesh must enclose, and how far the split offsets may move it. Vertices
// of VoxelsToMesh lie on grid points or edge midpoints (multiples of h/2 from the origin)
// unless a contact split moved them by `offset` cells along each axis, at most sqrt(3)
// offset h. The volume sum over triangles is linear in each vertex, and moving vertex v by d
// changes it by d . (1/3) sum of the area vectors of its triangles: at most |d| / 3 times
// the area of the (at most 12) unit squares around a grid point, 12 h^2. So each moved
// vertex changes the volume by at most 4 sqrt(3) offset h^3 (plus second-order terms where
// two moved vertices share a triangle, covered by the 1 % slack).
void ExpectVoxelVolume(const Mesh& m, const VoxelGrid& g, bool includePartial, double offset) {
  const double h = g.CellSize();
  std::size_t moved = 0;
  for (const Vec3& p : m.positions) {
    const Vec3 q = 2.0 * (p - g.Origin()) / h;
    if (std::abs(q.x - std::round(q.x)) > 1e-9 || std::abs(q.y - std::round(q.y)) > 1e-9 ||
        std::abs(q.z - std::round(q.z)) > 1e-9)
      ++moved;
  }
  if (offset == 0.0) EXPECT_EQ(moved, 0u);
  const double bound = 1.01 * moved * 4.0 * std::sqrt(3.0) * offset * h * h * h;
  const double expected = g.Volume(includePartial);
  EXPECT_NEAR(SignedVolume(m), expected, bound + 1e-12 * expected)
      << moved << " vertices moved by the split offset";
}

// Closest and farthest distances from the origin to the points of a box.
double NearestDistance(const AABB& b) {
  const Vec3 c = glm::clamp(Vec3(0.0), b.min, b.max);
  return glm::length(c);
}
double FarthestDistance(const AABB& b) {
  const Vec3 f = glm::max(glm::abs(b.min), glm::abs(b.max));
  return glm::length(f);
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
  ExpectVoxelVolume(*mesh, *g, true, VoxelMeshOptions{}.splitOffset);
  EXPECT_EQ(g->Volume(true), 2.0);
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

TEST(VoxelizeTest, SphereVoxelsMatchTheirDistanceFromTheCentre) {
  const double r = 1.0;
  Mesh s = SphereMesh(r, 128, 64);
  const double meshVolume = SignedVolume(s);
  // The polyhedron lies in the closed ball of radius r (its vertices are on the sphere) and
  // contains the open ball of radius rIn, the least distance from the centre to a face plane
  // (each face lies in such a plane, so no surface point is closer than rIn).
  double rIn = r;
  for (const Triangle& t : s.triangles) {
    const Vec3 a = s.positions[t[0]], b = s.positions[t[1]], c = s.positions[t[2]];
    const Vec3 n = glm::normalize(glm::cross(b - a, c - a));
    rIn = std::min(rIn, std::abs(glm::dot(n, a)));
  }
  ASSERT_GT(rIn, 0.998 * r);
  double previousPartial = INFINITY;
  for (int res : {8, 16, 32, 64}) {
    auto g = Voxelize(s, Res(res));
    ASSERT_TRUE(g.ok());
    ExpectOctreeConsistent(*g);
    // The documented grid: corner at the bounding box's minimum, cell = longest extent / res.
    const AABB box = Bounds(s);
    EXPECT_EQ(g->Origin(), box.min);
    const Vec3 size = box.Size();
    EXPECT_EQ(g->CellSize(), std::max({size.x, size.y, size.z}) / res);
    EXPECT_EQ(g->Counts().Total(), static_cast<std::size_t>(res) * res * res);
    // Per voxel, from the voxel rule (partial iff a triangle meets the interior, else the
    // centre test): a voxel inside the ball of radius rIn meets no triangle and its centre is
    // inside, so it is full; one outside the ball of radius r is empty; a voxel whose centre
    // is inside rIn is not empty, one whose centre is outside r is not full.
    std::size_t mustBeFull = 0, mustBeEmpty = 0, wrong = 0;
    for (int k = 0; k < res; ++k)
      for (int j = 0; j < res; ++j)
        for (int i = 0; i < res; ++i) {
          const AABB cell = g->CellBox(i, j, k);
          const double centre = glm::length(cell.Center());
          const VoxelState st = g->At(i, j, k);
          if (FarthestDistance(cell) < rIn) {
            ++mustBeFull;
            wrong += st != VoxelState::kFull;
          } else if (NearestDistance(cell) > r) {
            ++mustBeEmpty;
            wrong += st != VoxelState::kEmpty;
          }
          if (centre < rIn) wrong += st == VoxelState::kEmpty;
          if (centre > r) wrong += st == VoxelState::kFull;
        }
    EXPECT_EQ(wrong, 0u) << "res " << res;
    EXPECT_GE(g->Counts().full, mustBeFull);
    EXPECT_GE(g->Counts().empty, mustBeEmpty);
    // The rest are the voxels that straddle the shell between rIn and r: at most these can
    // be partial, and the bound is tight enough to see one voxel go missing.
    EXPECT_LE(g->Counts().partial, g->Counts().Total() - mustBeFull - mustBeEmpty);
    // Full voxels are inside, full + partial cover the solid.
    EXPECT_LE(g->Volume(false), meshVolume);
    EXPECT_GE(g->Volume(true), meshVolume);
    // The partial shell has thickness about sqrt(3) h: it halves (at least to 0.6) as h does.
    const double partial = g->Volume(true) - g->Volume(false);
    EXPECT_LT(partial, 0.6 * previousPartial);
    previousPartial = partial;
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
    ExpectVoxelVolume(*m, *gs, partial, VoxelMeshOptions{}.splitOffset);
    auto flat = VoxelsToMesh(*gs, {.includePartial = partial, .splitOffset = 0.0});
    ASSERT_TRUE(flat.ok());
    ExpectVoxelVolume(*flat, *gs, partial, 0.0);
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
    ExpectVoxelVolume(*m, *g, true, VoxelMeshOptions{}.splitOffset);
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
  EXPECT_EQ(cavities.Volume(true), 46.0);  // 4 * 4 * 3 - 2
  ExpectVoxelVolume(*mc, cavities, true, VoxelMeshOptions{}.splitOffset);
}

TEST(VoxelizeTest, CheckerboardGivesValidMesh) {
  VoxelGrid g = GridOf({4, 4, 4}, [](int i, int j, int k) { return (i + j + k) % 2 == 0; });
  auto m = VoxelsToMesh(g);
  ASSERT_TRUE(m.ok());
  ExpectValidMesh(*m, 0, 32);
  // Every corner of every voxel is split and pulled in by 1e-3 cells.
  EXPECT_EQ(g.Volume(true), 32.0);
  ExpectVoxelVolume(*m, g, true, VoxelMeshOptions{}.splitOffset);
  // The split copies move towards their own voxels: the volume can only shrink.
  EXPECT_LT(SignedVolume(*m), 32.0);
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
    EXPECT_EQ(g->Volume(true), full * 0.25 * 0.25 * 0.25);
    ExpectVoxelVolume(*m, *g, true, VoxelMeshOptions{}.splitOffset);
    // Without the offset every vertex is on the lattice and the volume is exact.
    auto flat = VoxelsToMesh(*g, {.splitOffset = 0.0});
    ASSERT_TRUE(flat.ok());
    ExpectVoxelVolume(*flat, *g, true, 0.0);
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
