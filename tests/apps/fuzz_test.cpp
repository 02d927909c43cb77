// The short, seeded run of the input fuzzer (tests/apps/input_fuzz.h): mutated scenes and
// meshes through the readers in process and through `coons export/info/render/voxelize`.
// The long run is bench/fuzz/bench_input_fuzz.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <iostream>

#include "apps/input_fuzz.h"

namespace coons::test {
namespace {

InputFuzzOptions Options(const std::string& name, std::uint64_t seed) {
  InputFuzzOptions o;
  o.seed = seed;
  o.cli = COONS_CLI;
  o.sourceDir = COONS_SOURCE_DIR;
  o.workDir = (std::filesystem::temp_directory_path() /
               ("coons_fuzz_" + name + "_" + std::to_string(::getpid())))
                  .string();
  o.timeoutSeconds = 120;  // generous: sanitizer builds run several times slower
  o.log = [](const std::string& line) { std::cerr << line << "\n"; };
  return o;
}

void ExpectNoFailures(const InputFuzzOptions& o, const InputFuzzReport& r) {
  for (const std::string& f : r.failures) ADD_FAILURE() << f;
  std::cerr << "fuzz seed " << o.seed << ": " << r.readerInputs << " reader inputs ("
            << r.readerErrors << " refused), " << r.cliRuns << " CLI runs (" << r.cliExit0
            << " exit 0, " << r.cliExit1 << " exit 1, slowest " << r.slowestRun << " s), "
            << r.failures.size() << " failures\n";
  if (r.failures.empty()) std::filesystem::remove_all(o.workDir);
}

TEST(InputFuzz, ReadersReturnAValueOrAnErrorOnMutatedInputs) {
  InputFuzzOptions o = Options("readers", 1);
  o.readerInputs = 1500;
  InputFuzzReport r = RunInputFuzz(o);
  ExpectNoFailures(o, r);
  EXPECT_EQ(r.readerInputs, 1500);
  // The mutations reach both outcomes (else they would test nothing).
  EXPECT_GT(r.readerErrors, 150);
  EXPECT_LT(r.readerErrors, 1350);
}

// One test per subcommand, so that ctest runs them side by side.
void FuzzCli(const std::string& command, std::uint64_t seed, int runs) {
  InputFuzzOptions o = Options(command, seed);
  o.cliRuns = runs;
  o.commands = {command};
  InputFuzzReport r = RunInputFuzz(o);
  ExpectNoFailures(o, r);
  EXPECT_EQ(r.cliRuns, runs);
  EXPECT_GT(r.cliExit0, 0) << "no mutated input was accepted";
  EXPECT_GT(r.cliExit1, 0) << "no mutated input was refused";
}

// The scene language (lexer, parser, evaluator): mutated OpenSCAD corpus files and evaluator
// benchmarks (LanguageFuzzSeeds) through `coons echo` and `coons dump`.
void FuzzLanguage(const std::string& command, std::uint64_t seed, int runs) {
  // Until the language lands on this branch (s12-lang), the subcommands are absent.
  const ProcessResult help = RunProcess({COONS_CLI, "--help"}, 60);
  if (help.output.find("\n  " + command + " ") == std::string::npos)
    GTEST_SKIP() << "coons has no `" << command << "` subcommand yet";
  InputFuzzOptions o = Options(command, seed);
  o.cliRuns = runs;
  o.commands = {command};
  o.languageSeeds = true;
  o.smallSeeds = true;
  o.sharedDir = COONS_SHARED_DIR;
  InputFuzzReport r = RunInputFuzz(o);
  ExpectNoFailures(o, r);
  EXPECT_EQ(r.cliRuns, runs);
  EXPECT_GT(r.cliExit0, 0) << "no mutated input was accepted";
  EXPECT_GT(r.cliExit1, 0) << "no mutated input was refused";
}

TEST(InputFuzz, LanguageEcho) { FuzzLanguage("echo", 6, 120); }
TEST(InputFuzz, LanguageDump) { FuzzLanguage("dump", 7, 120); }

TEST(InputFuzz, CliExport) { FuzzCli("export", 2, 150); }
TEST(InputFuzz, CliInfo) { FuzzCli("info", 3, 150); }
TEST(InputFuzz, CliRender) { FuzzCli("render", 4, 100); }
TEST(InputFuzz, CliVoxelize) { FuzzCli("voxelize", 5, 100); }

}  // namespace
}  // namespace coons::test
