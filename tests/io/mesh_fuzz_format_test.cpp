// The bounded run of the mesh readers' mutation fuzzer (the long one: bench/io bench_mesh_fuzz).
#include <gtest/gtest.h>

#include "io/mesh_fuzz.h"

namespace coons::test {
namespace {

TEST(MeshReaderFuzz, MutatedFilesGiveAMeshOrALocatedError) {
  const MeshFuzzReport r = RunMeshFuzz(/*seed=*/14, /*inputs=*/4000);
  for (const std::string& f : r.failures) ADD_FAILURE() << f;
  EXPECT_EQ(r.inputs, 4000);
  // The mutations do break files: a fuzzer whose inputs all parse tests nothing.
  EXPECT_GT(r.errors, r.inputs / 10);
  EXPECT_LT(r.errors, r.inputs);
}

}  // namespace
}  // namespace coons::test
