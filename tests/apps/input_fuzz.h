#pragma once
// A seeded, bounded mutation fuzzer over the input readers (.scad/.csg scenes, OBJ, ASCII and
// binary STL, OFF) and the `coons` CLI, and over the scene language's lexer, parser and
// evaluator through `coons echo` / `coons dump` (seeded by OpenSCAD's corpus and the evaluator
// benchmarks: LanguageFuzzSeeds). Seeds are the examples and small generated files;
// mutations flip and set bytes, delete, duplicate and repeat spans, splice tokens from other
// seeds, replace numbers by extremes (huge, tiny, NaN, infinities, integer overflows),
// truncate and delete brackets. Shared by the short run in ctest (tests/apps/fuzz_test.cpp)
// and the long one in bench/fuzz (bench_input_fuzz).
//
// What must hold for every input:
// - in process, each reader returns a value or an error (a crash or a sanitizer finding ends
//   the run);
// - each CLI run ends by exit() within the timeout with code 0 or 1 (never a signal, never 3,
//   never a hang), says why when it fails (code 1 prints a message), leaves no output file
//   when it fails, and never leaves a temporary file behind.

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "apps/process.h"
#include "coons/io/mesh_readers.h"
#include "coons/io/scene_reader.h"

namespace coons::test {

struct FuzzInput {
  std::string name;  ///< a file name with the extension that selects the reader
  std::string bytes;
};

/// The seed corpus: the example scenes (when `sourceDir` has them) and small generated scenes
/// and meshes covering every reader and every scene construct.
inline std::vector<FuzzInput> FuzzSeeds(const std::string& sourceDir) {
  std::vector<FuzzInput> seeds;
  for (const char* example : {"demo.scad", "gallery.scad"}) {
    std::ifstream in(sourceDir + "/examples/" + example, std::ios::binary);
    if (!in) continue;
    std::ostringstream s;
    s << in.rdbuf();
    seeds.push_back({example, s.str()});
  }
  seeds.push_back({"boolean.scad",
                   "difference() {\n  cube(10, center = true);\n  sphere(r = 6, $fn = 16);\n}\n"});
  seeds.push_back({"transforms.csg",
                   "group() {\n"
                   "  translate([1, 2, 3]) rotate([10, 20, 30]) scale([1, 2, 1])\n"
                   "    cylinder(h = 3, r1 = 1, r2 = 2, center = false, $fn = 12);\n"
                   "  mirror([1, 0, 0]) multmatrix([[1, 0, 0, 1], [0, 1, 0, 0], [0, 0, 1, 0], "
                   "[0, 0, 0, 1]]) cube([1, 2, 3]);\n"
                   "  rotate(45, [0, 0, 1]) cylinder(h = 2, d1 = 2, d2 = 0, $fa = 30, $fs = 1);\n"
                   "}\n"});
  seeds.push_back({"color.scad",
                   "color(\"red\", 0.5) intersection() {\n  cube(2);\n  translate([1, 1, 1]) "
                   "torus(r1 = 2, r2 = 0.5, $fn = 10);\n}\ncolor([0, 0.5, 1]) "
                   "translate([5, 0, 0]) sphere(d = 2 * 1.5 - 1);\n"});
  seeds.push_back(
      {"polyhedron.scad",
       "polyhedron(points = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]],\n"
       "           faces = [[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 3, 2]], convexity = 2);\n"
       "translate([2, 0, 0]) polyhedron([[0, 0, 0], [2, 0, 0], [2, 2, 0], [0, 2, 0], "
       "[1, 1, 2]], [[0, 1, 2, 3], [0, 4, 1], [1, 4, 2], [2, 4, 3], [3, 4, 0]]);\n"});
  seeds.push_back({"modifiers.scad",
                   "%cube(1);\n*sphere(2);\n{ cube([1, 1, 1]); # cylinder(h = 1, r = 0.5); }\n"
                   "union() { cube(-1 + 3); /* a comment */ sphere(1, $fn = 8); } // end\n"});
  seeds.push_back({"import.scad",
                   "union() {\n  import(\"part.off\");\n  translate([3, 0, 0]) "
                   "import(file = \"part.stl\", convexity = 3);\n  translate([0, 3, 0]) "
                   "import(\"part.obj\");\n}\n"});
  seeds.push_back({"cube.obj",
                   "# a cube of quads\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\n"
                   "v 1 1 1\nv 0 1 1\nvn 0 0 1\nvt 0 0\n"
                   "f 1/1/1 4/1/1 3/1/1 2/1/1\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf -5 -1 -2 -6\n"
                   "f 4 1 5 8\n"});
  seeds.push_back(
      {"tetra_ascii.stl",
       "solid tetra\n"
       "facet normal 0 0 -1\n outer loop\n  vertex 0 0 0\n  vertex 0 1 0\n  vertex 1 0 0\n"
       " endloop\nendfacet\n"
       "facet normal 0 -1 0\n outer loop\n  vertex 0 0 0\n  vertex 1 0 0\n  vertex 0 0 1\n"
       " endloop\nendfacet\n"
       "facet normal -1 0 0\n outer loop\n  vertex 0 0 0\n  vertex 0 0 1\n  vertex 0 1 0\n"
       " endloop\nendfacet\n"
       "facet normal 1 1 1\n outer loop\n  vertex 1 0 0\n  vertex 0 1 0\n  vertex 0 0 1\n"
       " endloop\nendfacet\nendsolid tetra\n"});
  {
    // Binary STL: 80-byte header, count, then 50 bytes per facet (normal, 3 vertices, attr).
    const float tris[4][9] = {{0, 0, 0, 0, 1, 0, 1, 0, 0},
                              {0, 0, 0, 1, 0, 0, 0, 0, 1},
                              {0, 0, 0, 0, 0, 1, 0, 1, 0},
                              {1, 0, 0, 0, 1, 0, 0, 0, 1}};
    std::string b(80, ' ');
    const std::uint32_t n = 4;
    b.append(reinterpret_cast<const char*>(&n), 4);
    for (const auto& t : tris) {
      const float normal[3] = {0, 0, 0};
      b.append(reinterpret_cast<const char*>(normal), 12);
      b.append(reinterpret_cast<const char*>(t), 36);
      b.append(2, '\0');
    }
    seeds.push_back({"tetra_binary.stl", b});
  }
  seeds.push_back({"cube.off",
                   "OFF\n# a cube\n8 6 12\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
                   "4 0 3 2 1\n4 4 5 6 7 255 0 0\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n"});
  return seeds;
}

/// Scene-language seeds, for the fuzz of the lexer, parser and evaluator through `coons echo`
/// and `coons dump`: every .scad of OpenSCAD's corpus and of the evaluator benchmarks (under
/// `sharedDir`: corpus/openscad, peers/scad-eval) when they are there, and small generated
/// programs that cover the language when they are not. `small` shrinks the benchmarks' loop
/// counts (every number of 3 or more digits becomes 9), so that a bounded run (ctest, under
/// sanitizers too) spends its time on many inputs rather than on a few million-element loops.
inline std::vector<FuzzInput> LanguageFuzzSeeds(const std::string& sharedDir, bool small = false) {
  namespace fs = std::filesystem;
  std::vector<FuzzInput> seeds;
  std::vector<fs::path> files;
  std::error_code ec;
  for (const char* dir : {"corpus/openscad/tests/data/scad", "peers/scad-eval"}) {
    const fs::path root = fs::path(sharedDir) / dir;
    if (sharedDir.empty() || !fs::is_directory(root, ec)) continue;
    for (fs::recursive_directory_iterator it(root, ec), end; it != end; it.increment(ec))
      if (it->is_regular_file(ec) && it->path().extension() == ".scad") files.push_back(it->path());
  }
  std::sort(files.begin(), files.end());  // the same order on every machine
  for (const fs::path& f : files) {
    std::ifstream in(f, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    std::string text = s.str();
    if (small && f.parent_path().filename() == "scad-eval") {
      std::string shrunk;
      for (std::size_t i = 0; i < text.size();) {
        std::size_t j = i;
        while (j < text.size() && std::isdigit(static_cast<unsigned char>(text[j]))) ++j;
        if (j - i >= 3) {
          shrunk += '9';
          i = j;
        } else if (j > i) {
          shrunk.append(text, i, j - i);
          i = j;
        } else {
          shrunk += text[i++];
        }
      }
      text = shrunk;
    }
    seeds.push_back({f.filename().string(), text});
  }
  seeds.push_back({"language.scad",
                   "function f(x, k = 2) = let(y = x * k) y < 10 ? f(y) : y;\n"
                   "module m(n) { for (i = [0:n]) translate([i, 0, 0]) children(); }\n"
                   "v = [for (i = [1:2:9]) if (i % 3) each [i, -i] else i * [1, 2]];\n"
                   "s = str(\"a\", chr(65), ord(\"b\"), len(v), search(\"b\", \"abc\"));\n"
                   "g = function(a) [for (x = a, y = 0; y < 3; y = y + 1) x.x + y];\n"
                   "echo(f(1), v, s, g([[1, 2]]), $fn = 4, version());\n"
                   "assert(len(v) > 0, \"empty\");\n"
                   "m(3) { cube(1); sphere(0.5); }\n"
                   "intersection_for (a = [0, 45]) rotate(a) cube(2, center = true);\n"
                   "x = 1; x = 2; echo(x, is_num(x), concat([1], [2]), lookup(1.5, [[1, 2], "
                   "[2, 4]]));\n"});
  return seeds;
}

/// Files the import seed refers to, written unmutated into the work folder.
inline std::vector<FuzzInput> FuzzFixtures() {
  std::vector<FuzzInput> fixtures;
  for (const FuzzInput& s : FuzzSeeds("")) {
    if (s.name == "tetra_binary.stl") fixtures.push_back({"part.stl", s.bytes});
    if (s.name == "cube.off") fixtures.push_back({"part.off", s.bytes});
    if (s.name == "cube.obj") fixtures.push_back({"part.obj", s.bytes});
  }
  return fixtures;
}

/// Deterministic mutations: the same seed gives the same inputs on every machine.
class Mutator {
 public:
  explicit Mutator(std::uint64_t seed, std::vector<FuzzInput> donors)
      : rng_(seed), donors_(std::move(donors)) {}

  /// 1 to 4 random mutations of `in`; the result stays under `maxSize` bytes.
  std::string Mutate(const std::string& in, std::size_t maxSize = 1 << 20) {
    std::string s = in;
    const int count = 1 + static_cast<int>(Below(4));
    for (int i = 0; i < count; ++i) {
      MutateOnce(s);
      if (s.size() > maxSize) s.resize(maxSize);
    }
    return s;
  }

  std::uint64_t Below(std::uint64_t n) { return n == 0 ? 0 : rng_() % n; }

 private:
  static bool IsWordChar(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '$' || c == '.' ||
           c == '-' || c == '+';
  }
  // Token boundaries: runs of word characters, and single other non-space characters.
  static std::vector<std::pair<std::size_t, std::size_t>> Tokens(const std::string& s) {
    std::vector<std::pair<std::size_t, std::size_t>> out;
    std::size_t i = 0;
    while (i < s.size()) {
      if (std::isspace(static_cast<unsigned char>(s[i]))) {
        ++i;
        continue;
      }
      std::size_t j = i + 1;
      if (IsWordChar(s[i]))
        while (j < s.size() && IsWordChar(s[j])) ++j;
      out.emplace_back(i, j - i);
      i = j;
    }
    return out;
  }
  static bool IsNumber(const std::string& s, std::pair<std::size_t, std::size_t> t) {
    const char c = s[t.first];
    return std::isdigit(static_cast<unsigned char>(c)) || c == '.' ||
           ((c == '-' || c == '+') && t.second > 1);
  }

  void MutateOnce(std::string& s) {
    static const char* kExtremes[] = {"0",
                                      "-0",
                                      "1",
                                      "-1",
                                      "3",
                                      "1e308",
                                      "-1e308",
                                      "1e-308",
                                      "1e309",
                                      "nan",
                                      "inf",
                                      "-inf",
                                      "NaN",
                                      "2147483647",
                                      "2147483648",
                                      "4294967295",
                                      "4294967296",
                                      "-2147483649",
                                      "9223372036854775807",
                                      "18446744073709551616",
                                      "1e6",
                                      "100000",
                                      "0.5",
                                      "1e-12",
                                      "-1e-300",
                                      "99999999999999999999999",
                                      "1e38"};
    static const char kBytes[] = "\0\xff{}[]();,-.e\"\n/*$#!%=";
    const bool binary = IsBinaryStl(s);
    switch (Below(binary ? 11 : 10)) {
      case 0:  // flip a bit
        if (!s.empty()) s[Below(s.size())] ^= static_cast<char>(1u << Below(8));
        break;
      case 1:  // set a byte to a syntactically interesting value
        if (!s.empty()) s[Below(s.size())] = kBytes[Below(sizeof kBytes - 1)];
        break;
      case 2:  // delete a span
        if (!s.empty()) {
          const std::size_t at = Below(s.size());
          s.erase(at, 1 + Below(16));
        }
        break;
      case 3: {  // duplicate a span
        if (s.empty()) break;
        const std::size_t at = Below(s.size());
        const std::string span = s.substr(at, 1 + Below(64));
        s.insert(Below(s.size() + 1), span);
        break;
      }
      case 4: {  // splice tokens from another seed
        const std::string& d = donors_[Below(donors_.size())].bytes;
        auto toks = Tokens(d);
        if (toks.empty()) break;
        const std::size_t first = Below(toks.size());
        const std::size_t last = std::min(toks.size() - 1, first + Below(8));
        const std::string span =
            d.substr(toks[first].first, toks[last].first + toks[last].second - toks[first].first);
        s.insert(Below(s.size() + 1), " " + span + " ");
        break;
      }
      case 5: {  // replace a number by an extreme
        auto toks = Tokens(s);
        std::vector<std::pair<std::size_t, std::size_t>> numbers;
        for (const auto& t : toks)
          if (IsNumber(s, t)) numbers.push_back(t);
        if (numbers.empty()) break;
        const auto t = numbers[Below(numbers.size())];
        s.replace(t.first, t.second, kExtremes[Below(std::size(kExtremes))]);
        break;
      }
      case 6:  // truncate
        s.resize(Below(s.size() + 1));
        break;
      case 7: {  // delete a bracket
        std::vector<std::size_t> at;
        for (std::size_t i = 0; i < s.size(); ++i)
          if (std::strchr("{}[]()", s[i]) && s[i] != '\0') at.push_back(i);
        if (!at.empty()) s.erase(at[Below(at.size())], 1);
        break;
      }
      case 8: {  // repeat a token span many times (deep nesting, long lists)
        auto toks = Tokens(s);
        if (toks.empty()) break;
        const std::size_t first = Below(toks.size());
        const std::size_t last = std::min(toks.size() - 1, first + Below(4));
        const std::string span =
            s.substr(toks[first].first, toks[last].first + toks[last].second - toks[first].first);
        const std::size_t times = 2 + Below(Below(2) ? 20 : 20000);
        std::string rep;
        for (std::size_t i = 0; i < times && rep.size() < (1 << 19); ++i) rep += span + " ";
        s.insert(toks[first].first, rep);
        break;
      }
      case 9: {  // a token duplicated in place
        auto toks = Tokens(s);
        if (toks.empty()) break;
        const auto t = toks[Below(toks.size())];
        s.insert(t.first, s.substr(t.first, t.second) + " ");
        break;
      }
      case 10: {  // binary STL: an extreme facet count or coordinate
        if (Below(2)) {
          static const std::uint32_t kCounts[] = {0, 1, 3, 5, 0x7fffffff, 0xffffffff, 1000000};
          const std::uint32_t n = kCounts[Below(std::size(kCounts))];
          std::memcpy(&s[80], &n, 4);
        } else if (s.size() >= 84 + 50) {
          static const float kFloats[] = {NAN, INFINITY, -INFINITY, 3.4e38f, 1e-45f, -0.0f};
          const float f = kFloats[Below(std::size(kFloats))];
          const std::size_t facets = (s.size() - 84) / 50;
          const std::size_t at = 84 + 50 * Below(facets) + 12 + 4 * Below(9);
          std::memcpy(&s[at], &f, 4);
        }
        break;
      }
    }
  }
  static bool IsBinaryStl(const std::string& s) {
    if (s.size() < 84) return false;
    std::uint32_t n;
    std::memcpy(&n, s.data() + 80, 4);
    return 84 + 50ull * n == s.size();
  }

  std::mt19937_64 rng_;
  std::vector<FuzzInput> donors_;
};

struct InputFuzzOptions {
  std::uint64_t seed = 1;
  /// Mutated inputs given to the readers in process.
  int readerInputs = 0;
  /// Mutated inputs given to the CLI (each one run of `commands[i % size]`).
  int cliRuns = 0;
  std::vector<std::string> commands = {"export", "info", "render", "voxelize"};
  /// Seeds from LanguageFuzzSeeds(sharedDir) instead of FuzzSeeds(sourceDir): for the
  /// language subcommands (`echo`, `dump`).
  bool languageSeeds = false;
  bool smallSeeds = false;     ///< LanguageFuzzSeeds(sharedDir, small)
  std::string sharedDir;       ///< the ../shared folder (may be absent)
  std::string cli;             ///< path of the `coons` binary (needed for CLI runs)
  std::string sourceDir;       ///< repository root (for the example seeds)
  std::string workDir;         ///< scratch folder for inputs and outputs (created, emptied)
  double timeoutSeconds = 60;  ///< per CLI run
  /// Triangle limit for the readers and --max-triangles for the CLI, so that a mutated $fn
  /// cannot turn a run into minutes of legitimate work.
  std::uint64_t maxTriangles = 100000;
  /// Called with a line of progress or a failure.
  std::function<void(const std::string&)> log;
};

struct InputFuzzReport {
  int readerInputs = 0;
  int readerErrors = 0;  ///< inputs the readers refused (with an error, as they should)
  int cliRuns = 0;
  int cliExit0 = 0;
  int cliExit1 = 0;
  double slowestRun = 0.0;
  std::vector<std::string> failures;
};

namespace detail {

inline std::string Ext(const std::string& name) { return io::LowerExtension(name); }

inline bool ParseInProcess(const FuzzInput& in, std::uint64_t maxTriangles) {
  io::MeshReadOptions mesh;
  mesh.maxTriangles = maxTriangles;
  const std::string ext = Ext(in.name);
  if (ext == ".scad" || ext == ".csg") {
    io::SceneReadOptions scene;
    scene.import = mesh;
    // Imports resolve against the (absent) folder "fuzz/": they fail cleanly.
    return io::ParseScene(in.bytes, "fuzz/" + in.name, scene).ok();
  }
  if (ext == ".obj") return io::ParseObj(in.bytes, in.name, mesh).ok();
  if (ext == ".stl") return io::ParseStl(in.bytes, in.name, mesh).ok();
  return io::ParseOff(in.bytes, in.name, mesh).ok();
}

// Whether an echo log says why the run failed (an "ERROR:" line, as OpenSCAD writes it).
inline bool LogHasError(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("ERROR:", 0) == 0) return true;
  return false;
}

inline void WriteBytes(const std::filesystem::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary)
      .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

}  // namespace detail

/// Runs the fuzzer. Failures name the seed, the input index and the saved input file
/// (workDir/failures/...), so that any of them can be replayed.
inline InputFuzzReport RunInputFuzz(const InputFuzzOptions& o) {
  namespace fs = std::filesystem;
  InputFuzzReport report;
  auto log = [&](const std::string& line) {
    if (o.log) o.log(line);
  };
  const std::vector<FuzzInput> seeds =
      o.languageSeeds ? LanguageFuzzSeeds(o.sharedDir, o.smallSeeds) : FuzzSeeds(o.sourceDir);
  Mutator mutator(o.seed, seeds);
  const fs::path work(o.workDir);
  std::error_code ec;
  fs::remove_all(work, ec);
  fs::create_directories(work / "failures");
  auto fail = [&](int index, const FuzzInput& in, const std::string& why) {
    const fs::path saved =
        work / "failures" /
        ("seed" + std::to_string(o.seed) + "_" + std::to_string(index) + "_" + in.name);
    detail::WriteBytes(saved, in.bytes);
    report.failures.push_back("seed " + std::to_string(o.seed) + " input " + std::to_string(index) +
                              " (" + saved.string() + "): " + why);
    log("FAIL " + report.failures.back());
  };

  for (int i = 0; i < o.readerInputs; ++i) {
    const FuzzInput& seed = seeds[static_cast<std::size_t>(i) % seeds.size()];
    FuzzInput in{seed.name, mutator.Mutate(seed.bytes)};
    ++report.readerInputs;
    if (!detail::ParseInProcess(in, o.maxTriangles)) ++report.readerErrors;
  }

  if (o.cliRuns > 0) {
    const fs::path run = work / "run";
    fs::create_directories(run);
    for (const FuzzInput& f : FuzzFixtures()) detail::WriteBytes(run / f.name, f.bytes);
    for (int i = 0; i < o.cliRuns; ++i) {
      const FuzzInput& seed = seeds[mutator.Below(seeds.size())];
      FuzzInput in{"in" + detail::Ext(seed.name), mutator.Mutate(seed.bytes, 1 << 16)};
      const std::string& command = o.commands[static_cast<std::size_t>(i) % o.commands.size()];
      const fs::path input = run / in.name;
      detail::WriteBytes(input, in.bytes);
      const std::string outName = command == "render"   ? "out.png"
                                  : command == "export" ? (i % 2 ? "out.obj" : "out.stl")
                                  : command == "echo"   ? "out.echo"
                                  : command == "dump"   ? "out.csg"
                                                        : "out.stl";
      // `echo` writes the log also when the program fails (as OpenSCAD does), and says why
      // there.
      const bool keepsOutputOnFailure = command == "echo";
      const bool language = command == "echo" || command == "dump";
      const fs::path output = run / outName;
      std::vector<std::string> argv = {o.cli, command, input.string()};
      if (!language) argv.insert(argv.end(), {"--max-triangles", std::to_string(o.maxTriangles)});
      if (command != "info") argv.insert(argv.end(), {"-o", output.string()});
      if (command == "render") argv.insert(argv.end(), {"--size", "48x36", "--threads", "1"});
      if (command == "voxelize") argv.insert(argv.end(), {"--res", "6"});
      if (command == "info") argv.push_back("--no-self-intersections");
      ProcessResult r = RunProcess(argv, o.timeoutSeconds);
      ++report.cliRuns;
      report.slowestRun = std::max(report.slowestRun, r.seconds);
      std::string why;
      if (r.timedOut || !r.exited || (r.code != 0 && r.code != 1)) {
        why = command + " " + Describe(r);
      } else if (r.code == 1 && r.output.find_first_not_of(" \n") == std::string::npos &&
                 !(keepsOutputOnFailure && detail::LogHasError(output))) {
        why = command + " exit 1 without a message";
      } else if (r.code != 0 && command != "info" && !keepsOutputOnFailure && fs::exists(output)) {
        why = command + " exit " + std::to_string(r.code) + " left " + outName + " behind";
      }
      for (const auto& entry : fs::directory_iterator(run)) {
        const std::string n = entry.path().filename().string();
        if (n.find(".tmp") != std::string::npos)
          why += (why.empty() ? "" : "; ") + command + " left the temporary file " + n;
      }
      if (!why.empty()) {
        fail(i, in, why + "\n" + r.output.substr(0, 2000));
      } else {
        (r.code == 0 ? report.cliExit0 : report.cliExit1)++;
      }
      // Outputs go before the next run (a failing run must not find an old output).
      for (const auto& entry : fs::directory_iterator(run)) {
        const std::string n = entry.path().filename().string();
        if (n.rfind("out.", 0) == 0 || n.find(".tmp") != std::string::npos)
          fs::remove(entry.path(), ec);
      }
      if ((i + 1) % 50 == 0)
        log(std::to_string(i + 1) + " CLI runs, " + std::to_string(report.failures.size()) +
            " failures");
    }
  }
  return report;
}

}  // namespace coons::test
