// Long CSG fuzz: 100 random unions/differences of transformed cubes per seed, every step
// checked for validity and against a Monte-Carlo volume.
// Usage: bench_csg_fuzz [SEEDS] [STEPS] [generic|coplanar|tilted] [SNAP] [FIRST]
//   generic   cubes in general position (default)
//   coplanar  half-unit cubes under the cube's symmetry rotations, composed in doubles: faces
//             that coincide or nearly coincide (see test::FuzzMode::kNearCoplanar); axis
//             snapping of leaves takes their noise away
//   tilted    the same cubes, all turned by one generic rotation: the near-coincidences stay,
//             and only the engine's near-coplanar snapping handles them
//             (test::FuzzMode::kNearCoplanarTilted; see docs/benchmarks.md, "Fuzzing")
//   SNAP      coplanar and tilted: the exact engine's snap tolerance (default 1e-12; 0
//             disables)
//   FIRST     the first seed (default 1000); seeds FIRST .. FIRST + SEEDS - 1 run
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "csg/cube_fuzz.h"

int main(int argc, char** argv) {
  const int seeds = argc > 1 ? std::atoi(argv[1]) : 5;
  const int steps = argc > 2 ? std::atoi(argv[2]) : 100;
  const std::string modeName = argc > 3 ? argv[3] : "generic";
  if (modeName != "generic" && modeName != "coplanar" && modeName != "tilted") {
    std::fprintf(stderr, "bench_csg_fuzz: mode must be generic, coplanar or tilted (got %s)\n",
                 modeName.c_str());
    return 2;
  }
  const double snap = argc > 4 ? std::atof(argv[4]) : 1e-12;
  const int firstSeed = argc > 5 ? std::atoi(argv[5]) : 1000;
  const auto mode = modeName == "coplanar" ? coons::test::FuzzMode::kNearCoplanar
                    : modeName == "tilted" ? coons::test::FuzzMode::kNearCoplanarTilted
                                           : coons::test::FuzzMode::kGeneric;
  int failures = 0;
  for (int s = 0; s < seeds; ++s) {
    auto start = std::chrono::steady_clock::now();
    std::string failure = coons::test::FuzzCubes(steps, firstSeed + s, 20000, mode, snap);
    double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("seed %d: %d steps, %.1f s, %s\n", firstSeed + s, steps, secs,
                failure.empty() ? "ok" : failure.c_str());
    std::fflush(stdout);
    failures += !failure.empty();
  }
  std::printf("%d passed, %d failed\n", seeds - failures, failures);
  return failures ? 1 : 0;
}
