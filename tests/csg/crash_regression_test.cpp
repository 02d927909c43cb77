// Inputs that crashed the program (found by probing the engine with invalid user meshes and by
// the input fuzzer): each is now a clear error. These run under AddressSanitizer too.
#include <gtest/gtest.h>

#include "coons/csg/evaluate.h"

namespace coons::csg {
namespace {

// One polyhedron holding the same tetrahedron twice (separate vertices): every face of it
// coincides with another, so the mesh intersects itself.
NodePtr DoubledTetrahedron(FileLoc loc = {}) {
  std::vector<kernel::Vec3> points;
  for (int copy = 0; copy < 2; ++copy)
    for (const kernel::Vec3& p : {kernel::Vec3(0, 0, 0), kernel::Vec3(1, 0, 0),
                                  kernel::Vec3(0, 1, 0), kernel::Vec3(0, 0, 1)})
      points.push_back(p);
  std::vector<std::vector<std::uint32_t>> faces;
  for (std::uint32_t o : {0u, 4u})
    for (const auto& f : {std::vector<std::uint32_t>{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}})
      faces.push_back({f[0] + o, f[1] + o, f[2] + o});
  return Polyhedron(points, faces, std::move(loc));
}

TEST(CrashRegression, SelfIntersectingUserMeshThatMeetsAnotherOperandIsAnError) {
  // Unioned with an overlapping cube, this ended in SIGSEGV inside CGAL's corefinement
  // (whose precondition is operands free of self-intersections).
  auto model = Evaluate(Union(
      {DoubledTetrahedron({"si.scad", 2, 3}), Translate({0.2, 0.2, 0.2}, {Cube({1, 1, 1})})}));
  ASSERT_FALSE(model.ok());
  EXPECT_EQ(model.error().code(), ErrorCode::kGeometry);
  EXPECT_NE(model.error().message().find("operand 0 (polyhedron) of union intersects itself"),
            std::string::npos)
      << model.error().ToString();
  EXPECT_EQ(model.error().loc()->ToString(), "si.scad:2:3");
  // Apart from every other operand it only draws a warning, as before: no engine intersects
  // it with anything.
  auto apart = Evaluate(Union({DoubledTetrahedron(), Translate({5, 0, 0}, {Cube({1, 1, 1})})}));
  ASSERT_TRUE(apart.ok()) << apart.error().ToString();
  ASSERT_EQ(apart->warnings.size(), 1u);
  EXPECT_NE(apart->warnings[0].message().find("intersects itself"), std::string::npos);
  // The same leaf first apart, then meeting an operand, is refused where it meets one.
  NodePtr leaf = DoubledTetrahedron();
  auto both = Evaluate(Union({Union({leaf, Translate({5, 0, 0}, {Cube({1, 1, 1})})}),
                              Difference({Translate({0.2, 0, 0}, {Cube({1, 1, 1})}), leaf})}));
  ASSERT_FALSE(both.ok());
  EXPECT_NE(both.error().message().find("intersects itself"), std::string::npos);
}

}  // namespace
}  // namespace coons::csg
