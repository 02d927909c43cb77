// Long CSG fuzz: 100 random unions/differences of transformed cubes per seed, every step
// checked for validity and against a Monte-Carlo volume. Usage: bench_csg_fuzz [SEEDS] [STEPS]
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "csg/cube_fuzz.h"

int main(int argc, char** argv) {
  const int seeds = argc > 1 ? std::atoi(argv[1]) : 5;
  const int steps = argc > 2 ? std::atoi(argv[2]) : 100;
  int failures = 0;
  for (int s = 0; s < seeds; ++s) {
    auto start = std::chrono::steady_clock::now();
    std::string failure = coons::test::FuzzCubes(steps, 1000 + s);
    double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("seed %d: %d steps, %.1f s, %s\n", 1000 + s, steps, secs,
                failure.empty() ? "ok" : failure.c_str());
    std::fflush(stdout);
    failures += !failure.empty();
  }
  std::printf("%d passed, %d failed\n", seeds - failures, failures);
  return failures ? 1 : 0;
}
