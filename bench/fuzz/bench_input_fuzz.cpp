// Long input fuzz: mutated scenes and meshes through the readers in process and through the
// `coons` CLI, with the checks of tests/apps/input_fuzz.h. The short seeded run is in ctest.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "apps/input_fuzz.h"

namespace {

const char* kHelp =
    "Usage: bench_input_fuzz [--seed N] [--seeds K] [--readers N] [--cli N] [--timeout S]\n"
    "                        [--max-triangles N] [--work DIR] [--coons PATH] [--language]\n"
    "Mutation fuzzer over the .scad/.csg, OBJ, STL (ASCII and binary) and OFF readers and the\n"
    "coons CLI (export, info, render, voxelize). Seeds K seeds from N (default 1, 1 seed); per\n"
    "seed, --readers inputs are parsed in process (default 20000) and --cli inputs run through\n"
    "the CLI, the subcommands in turn (default 1000), each killed after --timeout seconds\n"
    "(default 60) and given --max-triangles N (default 100000). Every CLI run must exit 0 or\n"
    "1 with a message on failure, leave no output when it fails and no temporary file; a\n"
    "failing input is saved under DIR/failures (default DIR: /tmp/coons_input_fuzz).\n"
    "--language fuzzes the scene language instead: mutations of OpenSCAD's corpus and of the\n"
    "evaluator benchmarks (../shared) through `coons echo` and `coons dump`, in turn.\n"
    "Exit code: 0 when nothing failed, 1 otherwise, 2 for bad arguments.\n";

bool Arg(int& i, int argc, char** argv, const char* name, std::string& value) {
  if (std::string(argv[i]) != name) return false;
  if (i + 1 >= argc) {
    std::fprintf(stderr, "bench_input_fuzz: %s needs a value\n", name);
    std::exit(2);
  }
  value = argv[++i];
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  coons::test::InputFuzzOptions o;
  o.cli = COONS_CLI;
  o.sourceDir = COONS_SOURCE_DIR;
  o.sharedDir = COONS_SHARED_DIR;
  o.workDir = "/tmp/coons_input_fuzz";
  o.readerInputs = 20000;
  o.cliRuns = 1000;
  int seeds = 1;
  for (int i = 1; i < argc; ++i) {
    std::string v;
    try {
      if (std::string(argv[i]) == "--help" || std::string(argv[i]) == "-h") {
        std::fputs(kHelp, stdout);
        return 0;
      } else if (std::string(argv[i]) == "--language") {
        o.languageSeeds = true;
        o.commands = {"echo", "dump"};
        o.readerInputs = 0;
      } else if (Arg(i, argc, argv, "--seed", v)) {
        o.seed = std::stoull(v);
      } else if (Arg(i, argc, argv, "--seeds", v)) {
        seeds = std::stoi(v);
      } else if (Arg(i, argc, argv, "--readers", v)) {
        o.readerInputs = std::stoi(v);
      } else if (Arg(i, argc, argv, "--cli", v)) {
        o.cliRuns = std::stoi(v);
      } else if (Arg(i, argc, argv, "--timeout", v)) {
        o.timeoutSeconds = std::stod(v);
      } else if (Arg(i, argc, argv, "--max-triangles", v)) {
        o.maxTriangles = std::stoull(v);
      } else if (Arg(i, argc, argv, "--work", v)) {
        o.workDir = v;
      } else if (Arg(i, argc, argv, "--coons", v)) {
        o.cli = v;
      } else {
        std::fprintf(stderr, "bench_input_fuzz: unknown argument '%s' (see --help)\n", argv[i]);
        return 2;
      }
    } catch (const std::exception&) {
      std::fprintf(stderr, "bench_input_fuzz: bad value '%s' for %s\n", v.c_str(), argv[i - 1]);
      return 2;
    }
  }
  o.log = [](const std::string& line) {
    std::printf("%s\n", line.c_str());
    std::fflush(stdout);
  };
  int failures = 0;
  const std::uint64_t first = o.seed;
  for (int s = 0; s < seeds; ++s) {
    o.seed = first + static_cast<std::uint64_t>(s);
    const auto start = std::chrono::steady_clock::now();
    coons::test::InputFuzzReport r = coons::test::RunInputFuzz(o);
    const double secs =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf(
        "seed %llu: %d reader inputs (%d refused), %d CLI runs (%d exit 0, %d exit 1, slowest "
        "%.1f s), %zu failures, %.0f s\n",
        static_cast<unsigned long long>(o.seed), r.readerInputs, r.readerErrors, r.cliRuns,
        r.cliExit0, r.cliExit1, r.slowestRun, r.failures.size(), secs);
    failures += static_cast<int>(r.failures.size());
  }
  return failures ? 1 : 0;
}
