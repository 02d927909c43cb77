// The long run of the mesh readers' mutation fuzzer (the short one is in ctest):
//   bench_mesh_fuzz [inputs=100000] [seed=1]
#include <iostream>
#include <string>

#include "io/mesh_fuzz.h"

int main(int argc, char** argv) {
  const int inputs = argc > 1 ? std::stoi(argv[1]) : 100000;
  const std::uint64_t seed = argc > 2 ? std::stoull(argv[2]) : 1;
  const coons::test::MeshFuzzReport r = coons::test::RunMeshFuzz(seed, inputs);
  for (const std::string& f : r.failures) std::cerr << f << "\n";
  std::cout << r.inputs << " inputs, " << r.errors << " refused with a located error, "
            << r.failures.size() << " failures; slowest parse " << r.slowestSeconds
            << " s: " << r.slowest << "\n";
  return r.failures.empty() ? 0 : 1;
}
