// Results are a function of the input alone: CGAL numbers corefinement and Nef output in an
// order that follows heap addresses, and the exact engine renumbers it canonically
// (csg/src/canonical_order.cpp) before anything order-dependent runs. The same tree,
// evaluated again and again while the heap changes between evaluations, must give the same
// mesh to the bit, in the same order.
#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <random>
#include <vector>

#include "coons/csg/evaluate.h"
#include "coons/kernel/mesh_checks.h"
#include "cube_fuzz.h"

namespace coons::csg {
namespace {

// Near-coplanar cubes (the fuzz's kNearCoplanar cubes): faces that coincide exactly or up to
// the last bits, where corefinement meets many equal box coordinates, whose ties it breaks
// by address, and where cut rectangles have two equally good diagonals.
NodePtr NearCoplanarTree(std::uint64_t seed, int cubes) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  NodePtr tree;
  for (int k = 0; k < cubes; ++k) {
    kernel::Vec3 size, offset;
    kernel::Transform rotation;
    test::NearCoplanarCube(rng, size, offset, rotation);
    NodePtr cube = Transformed(kernel::Transform::Translate(offset) * rotation, {Cube(size, true)});
    tree = !tree ? cube : unit(rng) < 0.4 ? Difference({tree, cube}) : Union({tree, cube});
  }
  return tree;
}

bool SameBits(const kernel::Mesh& a, const kernel::Mesh& b) {
  return a.positions.size() == b.positions.size() && a.triangles == b.triangles &&
         a.sourceIds == b.sourceIds &&
         std::memcmp(a.positions.data(), b.positions.data(),
                     a.positions.size() * sizeof(kernel::Vec3)) == 0;
}

TEST(CanonicalOrder, ResultDoesNotDependOnHeapLayout) {
  for (std::uint64_t seed : {1001u, 1003u}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const NodePtr tree = NearCoplanarTree(seed, 8);
    Result<Model> first = Evaluate(tree);
    ASSERT_TRUE(first.ok()) << first.error().ToString();
    ASSERT_GT(first->mesh.TriangleCount(), 0u);
    // Blocks of growing and alternating sizes, kept alive, so that every evaluation gets its
    // meshes and boxes at other addresses (large ones are mapped, small ones come from the
    // heap), in another relative order.
    std::vector<std::unique_ptr<char[]>> junk;
    for (int rep = 1; rep <= 6; ++rep) {
      junk.push_back(std::make_unique<char[]>(rep % 2 ? 300000 * rep : 97 * rep));
      Result<Model> again = Evaluate(tree);
      ASSERT_TRUE(again.ok()) << again.error().ToString();
      EXPECT_TRUE(SameBits(first->mesh, again->mesh)) << "evaluation " << rep << " differs";
    }
  }
}

}  // namespace
}  // namespace coons::csg
