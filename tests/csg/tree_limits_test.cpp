// Deep and huge trees built through the C++ API: a located error at the documented limits,
// never a stack overflow or an exhausted memory. These run under AddressSanitizer too.
#include "coons/csg/tree_limits.h"

#include <gtest/gtest.h>

#include <initializer_list>
#include <utility>

#include "coons/csg/evaluate.h"
#include "coons/csg/structural_hash.h"
#include "coons/kernel/mesh_checks.h"
#include "coons/kernel/mesh_measures.h"
#include "coons/tessellate/primitives.h"

namespace coons::csg {
namespace {

// A unit cube under `levels` nested unions (alternating with translations and colours so
// that every kind of inner node is on the path): the cube has depth `levels`.
NodePtr Chain(std::size_t levels, const NodePtr& leaf = Cube({1, 1, 1})) {
  NodePtr n = leaf;
  for (std::size_t i = 0; i < levels; ++i) {
    FileLoc loc{"chain", static_cast<int>(levels - i), 1};
    switch (i % 3) {
      case 0:
        n = Union({n}, loc);
        break;
      case 1:
        n = Translate({0, 0, 0}, {n}, loc);
        break;
      default:
        n = Color({1, 0, 0, 1}, {n}, loc);
    }
  }
  return n;
}

TEST(TreeLimits, TreeAtTheDepthLimitEvaluates) {
  NodePtr tree = Chain(kMaxTreeDepth);
  EXPECT_EQ(TreeDepth(tree), kMaxTreeDepth);
  auto model = Evaluate(tree);
  ASSERT_TRUE(model.ok()) << model.error().ToString();
  EXPECT_DOUBLE_EQ(kernel::SignedVolume(model->mesh), 1.0);
  EXPECT_TRUE(kernel::CheckMesh(model->mesh).Valid());
}

TEST(TreeLimits, TreeOneLevelPastTheLimitIsALocatedError) {
  NodePtr tree = Chain(kMaxTreeDepth + 1);
  EXPECT_EQ(TreeDepth(tree), kMaxTreeDepth + 1);
  auto model = Evaluate(tree);
  ASSERT_FALSE(model.ok());
  EXPECT_EQ(model.error().code(), ErrorCode::kInvalidArgument);
  // Depth kMaxTreeDepth + 1 is the leaf, which the API gave no location.
  EXPECT_EQ(model.error().message(),
            "CSG tree nesting deeper than " + std::to_string(kMaxTreeDepth) +
                " levels (a cube at depth " + std::to_string(kMaxTreeDepth + 1) + ")");
  // With one more level, the first node past the limit is the innermost wrapper, a union
  // that Chain writes on the last line.
  auto deeper = Evaluate(Chain(kMaxTreeDepth + 2));
  ASSERT_FALSE(deeper.ok());
  ASSERT_TRUE(deeper.error().loc());
  EXPECT_EQ(deeper.error().loc()->line, static_cast<int>(kMaxTreeDepth + 2));
  EXPECT_NE(deeper.error().message().find("(a union at depth"), std::string::npos)
      << deeper.error().message();
}

TEST(TreeLimits, VeryDeepTreesAreBuiltHashedComparedAndDestroyedWithoutRecursion) {
  // 300000 levels: any recursion over them would need far more than the 8 MiB stack (at
  // least ~100 bytes a level even in an optimized build).
  const std::size_t levels = 300000;
  NodePtr a = Chain(levels);
  NodePtr b = Chain(levels);
  EXPECT_EQ(TreeDepth(a), levels);
  EXPECT_EQ(CountNodes(a), levels + 1);
  EXPECT_EQ(StructuralHash(a), StructuralHash(b));
  EXPECT_TRUE(StructurallyEqual(a, b));
  EXPECT_FALSE(StructurallyEqual(a, Chain(levels, Cube({1, 1, 2}))));
  EXPECT_EQ(EstimateTriangles(a), 12u);
  EXPECT_FALSE(Evaluate(a).ok());
  a.reset();  // destroyed here, iteratively
  b.reset();
}

TEST(TreeLimits, DumpTreeIndentsByDepthWithoutRecursion) {
  NodePtr tree = Union({Translate({1, 2, 3}, {Cube({1, 1, 1})}), Sphere(1.0)});
  const std::string dump = DumpTree(tree);
  EXPECT_EQ(dump.substr(0, dump.find('\n')), "union()");
  EXPECT_NE(dump.find("\n  multmatrix("), std::string::npos) << dump;
  EXPECT_NE(dump.find("\n    cube([1, 1, 1], center=false)"), std::string::npos) << dump;
  EXPECT_NE(dump.find("\n  sphere(r=1"), std::string::npos) << dump;
  // Children in order: the translated cube before the sphere.
  EXPECT_LT(dump.find("cube("), dump.find("sphere("));
}

TEST(TreeLimits, SharedSubtreesAreMeasuredOnceButCountedPerUse) {
  // Each level uses the one below twice: 2^40 cube occurrences from 41 distinct nodes.
  NodePtr n = Cube({1, 1, 1});
  for (int i = 0; i < 40; ++i) n = Union({n, Translate({0, 0, 1}, {n})});
  EXPECT_EQ(TreeDepth(n), 80u);
  EXPECT_EQ(EstimateTriangles(n), 12ull << 40);
  auto model = Evaluate(n);
  ASSERT_FALSE(model.ok());
  EXPECT_EQ(model.error().code(), ErrorCode::kLimitExceeded);
  EXPECT_EQ(model.error().message(), "the tree's leaves would have " + std::to_string(12ull << 40) +
                                         " triangles in all, over the limit of 20000000");
}

TEST(TreeLimits, SharedSubtreesAreEvaluatedOncePerDistinctNode) {
  // Each level is the union of the level below with itself: 2^60 cube occurrences from 61
  // distinct nodes. Without the triangle limit the evaluation visits each distinct node once
  // (the second child is a cache hit) and counts its progress steps from a memo, so it ends
  // quickly; the union of a unit cube with itself is that cube, volume 1.
  NodePtr n = Cube({1, 1, 1});
  for (int i = 0; i < 60; ++i) n = Union({n, n});
  EvaluateOptions options;
  options.maxTriangles = 0;
  double last = 0;
  options.progress = [&](const Progress& p) { last = p.fraction; };
  auto model = Evaluate(n, options);
  ASSERT_TRUE(model.ok()) << model.error().ToString();
  EXPECT_DOUBLE_EQ(kernel::SignedVolume(model->mesh), 1.0);
  EXPECT_TRUE(kernel::CheckMesh(model->mesh).Valid());
  EXPECT_EQ(last, 1.0);
}

TEST(TreeLimits, MeshSizeEstimatesMatchTheBuiltMeshes) {
  auto expectSame = [](const auto& spec, const Result<kernel::Mesh>& mesh) {
    ASSERT_TRUE(mesh.ok()) << mesh.error().ToString();
    tessellate::MeshSize size = tessellate::EstimateMeshSize(spec);
    EXPECT_EQ(size.vertices, mesh->VertexCount());
    EXPECT_EQ(size.triangles, mesh->TriangleCount());
  };
  for (double fn : {0.0, 3.0, 4.0, 7.0, 48.0, 101.0}) {
    tessellate::Fragments f{fn, 12.0, 2.0};
    tessellate::SphereSpec sphere{5.0, f};
    expectSame(sphere, tessellate::SphereMesh(sphere));
    for (auto [r1, r2] :
         std::initializer_list<std::pair<double, double>>{{1.0, 1.0}, {2.0, 0.0}, {0.0, 3.0}}) {
      tessellate::CylinderSpec cyl{2.0, r1, r2, false, f};
      expectSame(cyl, tessellate::CylinderMesh(cyl));
    }
    tessellate::TorusSpec torus{4.0, 1.0, f};
    expectSame(torus, tessellate::TorusMesh(torus));
  }
  tessellate::CubeSpec cube;
  expectSame(cube, tessellate::CubeMesh(cube));
  // A square pyramid: one quad (2 triangles) and four triangles.
  tessellate::PolyhedronSpec pyramid{{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0.5, 1}},
                                     {{0, 1, 2, 3}, {0, 4, 1}, {1, 4, 2}, {2, 4, 3}, {3, 4, 0}}};
  expectSame(pyramid, tessellate::PolyhedronMesh(pyramid));
}

TEST(TreeLimits, SphereOverTheTriangleLimitFailsBeforeBuildingIt) {
  // $fn = 100000: n = 100000 points on each of (n + 1) / 2 = 50000 rings; two caps of n - 2
  // triangles and 2 n triangles between each pair of adjacent rings:
  // 2 (n - 2) + 2 n (rings - 1) = 199996 + 9999800000 = 9999999996.
  NodePtr tree = Union({Translate({1, 0, 0}, {Sphere(1.0, {100000, 12, 2}, {"big.scad", 3, 5})})},
                       {"big.scad", 1, 1});
  auto model = Evaluate(tree);
  ASSERT_FALSE(model.ok());
  const Error& e = model.error();
  EXPECT_EQ(e.code(), ErrorCode::kLimitExceeded);
  EXPECT_EQ(e.message(),
            "sphere with 100000 fragments ($fn=100000) would have 9999999996 triangles, over the "
            "limit of 20000000");
  ASSERT_TRUE(e.loc());
  EXPECT_EQ(e.loc()->ToString(), "big.scad:3:5");
  EXPECT_EQ(e.nodePath(), (std::vector<std::string>{"union", "[0] multmatrix", "[0] sphere"}));
}

TEST(TreeLimits, TheTriangleLimitIsAnOption) {
  // $fn = 100: 2 (100 - 2) + 2 * 100 * (50 - 1) = 9996 triangles.
  NodePtr sphere = Sphere(1.0, {100, 12, 2});
  EvaluateOptions options;
  options.maxTriangles = 9995;
  auto refused = Evaluate(sphere, options);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().code(), ErrorCode::kLimitExceeded);
  EXPECT_NE(refused.error().message().find("would have 9996 triangles, over the limit of 9995"),
            std::string::npos)
      << refused.error().message();
  options.maxTriangles = 9996;
  auto model = Evaluate(sphere, options);
  ASSERT_TRUE(model.ok()) << model.error().ToString();
  EXPECT_EQ(model->mesh.TriangleCount(), 9996u);
  // 0 disables the check (which would refuse this sphere of 9999999996 triangles).
  EXPECT_TRUE(CheckTreeLimits(Sphere(1.0, {100000, 12, 2}), 0).ok());
  EXPECT_FALSE(CheckTreeLimits(Sphere(1.0, {100000, 12, 2}), kDefaultMaxTriangles).ok());
}

TEST(TreeLimits, LeavesTogetherOverTheLimitFail) {
  // Three cubes of 12 triangles: 36 in all.
  NodePtr tree = Union({Cube({1, 1, 1}), Translate({2, 0, 0}, {Cube({1, 1, 1})}),
                        Translate({4, 0, 0}, {Cube({1, 1, 1})})},
                       {"three.scad", 1, 1});
  EvaluateOptions options;
  options.maxTriangles = 35;
  auto refused = Evaluate(tree, options);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().message(),
            "the tree's leaves would have 36 triangles in all, over the limit of 35");
  EXPECT_EQ(refused.error().loc()->ToString(), "three.scad:1:1");
  options.maxTriangles = 36;
  auto model = Evaluate(tree, options);
  ASSERT_TRUE(model.ok()) << model.error().ToString();
  EXPECT_DOUBLE_EQ(kernel::SignedVolume(model->mesh), 3.0);
}

TEST(TreeLimits, TessellationRefusesMoreVerticesThan32BitIndicesAddress) {
  // $fn = 1000000 (FragmentCount's cap): 500000 rings of 1000000 points.
  auto sphere = tessellate::SphereMesh({1.0, {1e6, 12, 2}});
  ASSERT_FALSE(sphere.ok());
  EXPECT_EQ(sphere.error().code(), ErrorCode::kUnsupported);
  EXPECT_EQ(sphere.error().message(),
            "sphere with 1000000 fragments would have 500000000000 vertices, more than 32-bit "
            "mesh indices address");
  auto torus = tessellate::TorusMesh({4.0, 1.0, {1e6, 12, 2}});
  ASSERT_FALSE(torus.ok());
  EXPECT_EQ(torus.error().code(), ErrorCode::kUnsupported);
}

TEST(TreeLimits, CoordinatesBeyondTheRangeOfDoublesAreAnError) {
  // Each value is finite; together they overflow (1e300 * 1e10 is inf). Before, the mesh was
  // exported with "inf" coordinates.
  auto model = Evaluate(Scale({1e300, 1, 1}, {Cube({1e10, 1, 1})}));
  ASSERT_FALSE(model.ok());
  EXPECT_EQ(model.error().code(), ErrorCode::kInvalidArgument);
  EXPECT_EQ(model.error().message(),
            "the transformed cube has a coordinate beyond the range of doubles");
  EXPECT_EQ(model.error().nodePath(), (std::vector<std::string>{"multmatrix", "[0] cube"}));
  auto composed = Evaluate(Scale({1e200, 1, 1}, {Scale({1e200, 1, 1}, {Cube({1, 1, 1})})}));
  ASSERT_FALSE(composed.ok());
  EXPECT_NE(composed.error().message().find("transform overflows the range of doubles"),
            std::string::npos)
      << composed.error().message();
}

}  // namespace
}  // namespace coons::csg
