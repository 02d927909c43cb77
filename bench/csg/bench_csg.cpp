// CSG booleans with the Coons C++ API on the cases of ../shared/peers/cases.mjs, printed as one
// JSON line per case in the schema of manifold-bench.mjs (case, input_tris, output_tris,
// volume, surface_area, genus, components, median_ms, ...), so that bench/compare_manifold.sh
// can join them with manifold-3d's lines from the same session.
//
// Usage: bench_csg [--only REGEX] [--repeats N] [--budget-s S] [--warmup N]
//                  [--inputs DIR] [--peer FILE.jsonl] [--profile] [--progress] [--list]
//   --inputs   folder with export-inputs.mjs' OBJ files (manifold's own sphere meshes)
//   --peer     manifold-bench.mjs output of the same session: each case is checked against it
//              (genus exactly, volume to 1e-6 relative) and gets "check": "PASS" / "FAIL"
//   --profile  one extra, separately timed run through the BooleanEngine interface, split into
//              phases (leaf meshes, conversion to the exact engine, boolean, rounding to a
//              mesh), printed as a second line {"case", "phases"}
//   --progress every run reports progress to a callback that counts the reports and reads the
//              clock, as the CLI's progress line does before it decides to redraw; the line
//              gets "progress_reports" (per run). Compare with a run without it for the cost.
//   --warmup N exactly N warm-up runs (default: at least 1, up to 5 while under 1 s, as the JS
//              runner does); use --warmup 0 --repeats 1 for the cases that take minutes.
//
// Timing: for each case the inputs are built first (not timed: the meshes of the exported or
// float32-rounded spheres; the primitive leaves stay parameter records). A timed run is one
// csg::Evaluate(root) call: leaf tessellation and transforms, operand checks, conversion into
// the exact engine, the boolean, and rounding the result to a kernel::Mesh. One thread.
// Genus is printed in manifold's convention, 1 - chi/2 over the whole mesh (manifold's
// Manifold::Genus()); "genus_sum" is Coons' kernel::Genus, the sum of per-component genera.

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>
#include <vector>

#include "coons/csg/boolean_engine.h"
#include "coons/csg/evaluate.h"
#include "coons/kernel/mesh_checks.h"
#include "coons/kernel/mesh_measures.h"
#include "csg_cases.h"

namespace {

using namespace coons;
using Clock = std::chrono::steady_clock;
using Json = nlohmann::ordered_json;

double MsSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

double Median(std::vector<double> xs) {
  std::sort(xs.begin(), xs.end());
  const std::size_t m = xs.size() / 2;
  return xs.size() % 2 ? xs[m] : (xs[m - 1] + xs[m]) / 2;
}

double Round3(double x) { return std::round(x * 1000.0) / 1000.0; }

double LoadAvg() {
  double l[1] = {0.0};
  if (getloadavg(l, 1) != 1) return -1.0;
  return std::round(l[0] * 100.0) / 100.0;
}

long PeakRssMiB() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024;
}

struct Options {
  std::regex only{".*"};
  int repeats = 15;
  double budgetMs = 20000.0;
  int warmup = -1;  // -1: automatic
  std::string inputsDir;
  std::string peerFile;
  bool profile = false;
  bool progress = false;
  bool list = false;
};

bool ParseArgs(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> const char* {
      if (i + 1 >= argc) {
        std::cerr << "bench_csg: " << a << " needs a value\n";
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--only")
      o.only = std::regex(value());
    else if (a == "--repeats")
      o.repeats = std::max(1, std::atoi(value()));
    else if (a == "--budget-s")
      o.budgetMs = 1000.0 * std::atof(value());
    else if (a == "--warmup")
      o.warmup = std::max(0, std::atoi(value()));
    else if (a == "--inputs")
      o.inputsDir = value();
    else if (a == "--peer")
      o.peerFile = value();
    else if (a == "--profile")
      o.profile = true;
    else if (a == "--progress")
      o.progress = true;
    else if (a == "--list")
      o.list = true;
    else {
      std::cerr << "bench_csg: unknown option " << a << "\n";
      return false;
    }
  }
  return true;
}

std::map<std::string, Json> ReadPeer(const std::string& path) {
  std::map<std::string, Json> out;
  if (path.empty()) return out;
  std::ifstream in(path);
  if (!in) {
    std::cerr << "bench_csg: cannot read peer results " << path << "\n";
    return out;
  }
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] != '{') continue;
    Json j = Json::parse(line, nullptr, false);
    if (j.is_discarded() || !j.contains("case")) continue;
    out[j["case"].get<std::string>()] = j;
  }
  return out;
}

Json InputTrisJson(const std::vector<std::size_t>& tris) {
  std::size_t total = 0;
  for (std::size_t t : tris) total += t;
  Json j;
  const bool same =
      std::all_of(tris.begin(), tris.end(), [&](std::size_t t) { return t == tris[0]; });
  if (same && !tris.empty()) {
    j["each"] = tris[0];
  } else if (tris.size() <= 4) {
    j["list"] = tris;
  }
  j["total"] = total;
  return j;
}

// The profile run: the same work as csg::Evaluate, done step by step through the engine
// interface so that each phase can be timed. The root of every case is one boolean node whose
// children are leaves (under transforms); each child evaluated alone is its leaf mesh.
Json Profile(const csg::NodePtr& root) {
  Json phases;
  const auto* b = std::get_if<csg::BooleanNode>(&root->kind());
  if (!b) return phases;
  auto engine = csg::MakeExactEngine();
  auto t0 = Clock::now();
  std::vector<kernel::Mesh> meshes;
  for (const csg::NodePtr& c : b->children) {
    Result<csg::Model> m = csg::Evaluate(c);
    if (!m.ok()) return Json{{"error", m.error().ToString()}};
    meshes.push_back(std::move(m->mesh));
  }
  phases["leaf_meshes_ms"] = Round3(MsSince(t0));
  t0 = Clock::now();
  std::vector<csg::SolidPtr> solids;
  for (const kernel::Mesh& m : meshes) {
    Result<csg::SolidPtr> s = engine->FromMesh(m);
    if (!s.ok()) return Json{{"error", s.error().ToString()}};
    solids.push_back(std::move(s).value());
  }
  phases["to_exact_ms"] = Round3(MsSince(t0));
  t0 = Clock::now();
  Result<csg::SolidPtr> r = engine->Boolean(b->op, solids);
  if (!r.ok()) return Json{{"error", r.error().ToString()}};
  phases["boolean_ms"] = Round3(MsSince(t0));
  t0 = Clock::now();
  Result<kernel::Mesh> out = engine->ToMesh(*r);
  if (!out.ok()) return Json{{"error", out.error().ToString()}};
  phases["to_mesh_ms"] = Round3(MsSince(t0));
  phases["exact_result_faces"] = (*r)->TriangleCount();
  return phases;
}

// Runs one case; prints its line. Returns false on a failed check or an error.
bool RunCase(const bench::CsgCase& c, const Options& o, const std::map<std::string, Json>& peer) {
  std::cerr << "[coons] " << c.name << " ..." << std::flush;
  Json line;
  line["engine"] = "coons (csg::Evaluate, exact engine, 1 thread)";
  line["case"] = c.name;
  line["params"] = c.params;
  line["route"] = c.route;
  auto t0 = Clock::now();
  Result<bench::BuiltCase> built = c.build(o.inputsDir);
  if (!built.ok()) {
    line["status"] = "input error: " + built.error().ToString();
    std::cout << line.dump() << std::endl;
    std::cerr << " input error\n";
    return false;
  }
  const double buildMs = MsSince(t0);
  const csg::NodePtr root = built->root;

  std::size_t reports = 0;
  Clock::time_point lastReport{};
  csg::EvaluateOptions eval;
  if (o.progress) {
    eval.progress = [&](const csg::Progress&) {
      ++reports;
      lastReport = Clock::now();
    };
  }
  auto run = [&]() {
    reports = 0;
    return csg::Evaluate(root, eval);
  };
  // Warm-up: at least one run, more while under 1 s in total (as manifold-bench.mjs).
  const auto ws = Clock::now();
  for (int wu = 0;; ++wu) {
    if (o.warmup >= 0 ? wu >= o.warmup : (wu >= 5 || (wu >= 1 && MsSince(ws) >= 1000.0))) break;
    Result<csg::Model> w = run();
    if (!w.ok()) {
      line["status"] = "error: " + w.error().ToString();
      std::cout << line.dump() << std::endl;
      std::cerr << " error: " << w.error().ToString() << "\n";
      return false;
    }
  }
  std::vector<double> times;
  double spent = 0.0;
  std::optional<csg::Model> result;
  const int minRuns = std::min(3, o.repeats);
  auto more = [&] {
    return static_cast<int>(times.size()) < o.repeats || (spent < 1000.0 && times.size() < 200);
  };
  while (static_cast<int>(times.size()) < minRuns || (more() && spent < o.budgetMs)) {
    result.reset();
    const auto s = Clock::now();
    Result<csg::Model> r = run();
    const double dt = MsSince(s);
    if (!r.ok()) {
      line["status"] = "error: " + r.error().ToString();
      std::cout << line.dump() << std::endl;
      std::cerr << " error: " << r.error().ToString() << "\n";
      return false;
    }
    result = std::move(r).value();
    times.push_back(dt);
    spent += dt;
  }

  const kernel::Mesh& mesh = result->mesh;
  const kernel::MeshMeasures mm = kernel::Measure(mesh);
  kernel::MeshCheckOptions checks;
  checks.selfIntersections = false;
  const kernel::MeshReport report = kernel::CheckMesh(mesh, checks);
  line["input_count"] = built->inputTris.size();
  line["input_tris"] = InputTrisJson(built->inputTris);
  line["output_tris"] = mm.triangles;
  line["output_verts"] = mm.vertices;
  line["volume"] = mm.volume;
  line["surface_area"] = mm.area;
  line["genus"] = 1 - mm.euler / 2;  // manifold's Manifold::Genus()
  line["genus_sum"] = mm.genus;      // Coons: sum over components
  line["components"] = mm.components;
  line["closed"] = report.Closed() && report.Oriented();
  // Zero-area triangles are legal in a closed mesh but a sign of fan-triangulated faces with
  // collinear vertices; they matter to every later step that computes normals.
  line["degenerate_tris"] = report.degenerateCount;
  line["status"] = "NoError";
  line["median_ms"] = Round3(Median(times));
  line["min_ms"] = Round3(*std::min_element(times.begin(), times.end()));
  line["repeats"] = times.size();
  if (o.progress) line["progress_reports"] = reports;
  line["build_inputs_ms"] = std::round(buildMs * 10) / 10;
  line["loadavg_1m"] = LoadAvg();
  if (!c.exact.is_null()) line["exact"] = c.exact;
  line["peak_rss_mib"] = PeakRssMiB();

  bool ok = true;
  auto p = peer.find(c.name);
  if (p != peer.end() && p->second.contains("volume")) {
    const double mv = p->second["volume"].get<double>();
    const long mg = p->second["genus"].get<long>();
    const double rel = std::abs(mm.volume - mv) / std::abs(mv);
    const bool pass = rel <= 1e-6 && (1 - mm.euler / 2) == mg;
    line["manifold"] = {{"volume", mv},
                        {"genus", mg},
                        {"components", p->second["components"]},
                        {"median_ms", p->second["median_ms"]}};
    line["volume_rel_diff"] = rel;
    line["check"] = pass ? "PASS" : "FAIL";
    ok = pass;
  }
  std::cerr << " " << line["median_ms"] << " ms (n=" << times.size() << ")";
  if (line.contains("check")) std::cerr << " " << line["check"].get<std::string>();
  std::cerr << "\n";
  std::cout << line.dump() << std::endl;
  // The profile goes on its own line after the timed one, so that a run killed by the
  // caller's time cap during the profile still leaves the measured line.
  if (o.profile) {
    std::cerr << "[coons] " << c.name << " profile ..." << std::flush;
    Json prof;
    prof["case"] = c.name;
    prof["phases"] = Profile(root);
    std::cerr << " done\n";
    std::cout << prof.dump() << std::endl;
  }
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (!ParseArgs(argc, argv, o)) return 2;
  const std::vector<bench::CsgCase> cases = bench::AllCases();
  if (o.list) {
    for (const auto& c : cases)
      if (std::regex_search(c.name, o.only)) std::cout << c.name << "\n";
    return 0;
  }
  if (o.inputsDir.empty()) o.inputsDir = std::string(COONS_SHARED_DIR) + "/peers/out/inputs";
  const auto peer = ReadPeer(o.peerFile);
  bool allOk = true;
  for (const auto& c : cases) {
    if (!std::regex_search(c.name, o.only)) continue;
    allOk = RunCase(c, o, peer) && allOk;
  }
  return allOk ? 0 : 1;
}
