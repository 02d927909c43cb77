// coons_corpus_report: runs OpenSCAD's regression corpus through `coons` exactly as the corpus
// test does (tests/apps/openscad_corpus.h) and writes what it measured: docs/compatibility.md
// (pass rates per tier, every failure with its reason) and the list of passing files that the
// test locks in. Run by bench/scad_corpus/update_compatibility.sh; never by ctest.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <iostream>

#include "apps/openscad_corpus.h"

namespace {

using namespace coons::test::corpus;

const char* kHelp =
    "Usage: coons_corpus_report [--corpus DIR] [--coons PATH] [--threads N] [--timeout S]\n"
    "                           [--docs FILE] [--passing FILE] [--notes FILE] [--commit TEXT]\n"
    "Runs every file of OpenSCAD's regression corpus (default ../shared/corpus/openscad)\n"
    "through `coons dump` / `coons echo` and compares the outputs with upstream's, as the\n"
    "OpenScadCorpus test does. Prints a line per tier and per failure; --docs writes the\n"
    "compatibility page (docs/compatibility.md), --passing the list of passing files the test\n"
    "locks in (tests/apps/openscad_corpus_passing.txt). --notes is a tab-separated file of\n"
    "`name<TAB>explanation` lines added to the reasons (default\n"
    "tests/apps/openscad_corpus_notes.tsv). Exit code: 0, 1 when a run crashed or hung, 2 for\n"
    "bad arguments.\n";

// OpenSCAD 2021.01's own scores against the same expectations (issue 12).
const std::map<std::string, std::string> kOpenScad2021 = {
    {"1", "92 %"}, {"2", "88 %"}, {"3", "60 %"}, {"parse-error", "–"}};
const std::map<std::string, std::string> kGoal = {
    {"1", "98 %"}, {"2", "98 %"}, {"3", "90 %"}, {"parse-error", "100 %"}};

std::map<std::string, std::string> ReadNotes(const fs::path& p) {
  std::map<std::string, std::string> notes;
  std::ifstream in(p);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const std::size_t tab = line.find('\t');
    if (tab != std::string::npos) notes[line.substr(0, tab)] = line.substr(tab + 1);
  }
  return notes;
}

std::string Cell(std::string s) {
  std::string out;
  for (char c : s) {
    if (c == '|')
      out += "\\|";
    else if (c == '\n')
      out += ' ';
    else
      out += c;
  }
  return out;
}

// The kind of a failure, for the summary of reasons.
std::string Kind(const FileResult& r) {
  const std::string& s = r.reason;
  if (r.crashed) return "crash or hang";
  if (s.rfind("dump line", 0) == 0) return "dump differs";
  if (s.rfind("echo line", 0) == 0 || s.rfind("echo:", 0) == 0) return "echo differs";
  if (s.find("`coons dump` exit 1") != std::string::npos) return "dump refused (exit 1)";
  if (s.find("`coons echo` exit 1") != std::string::npos) return "echo refused (exit 1)";
  if (s.find("exit 2") != std::string::npos) return "usage error (exit 2)";
  return "other";
}

void WriteDocs(const fs::path& path, const std::vector<FileResult>& results,
               const std::map<std::string, std::string>& notes, const std::string& commit) {
  std::ostringstream md;
  const auto counts = CountByTier(results);
  char date[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  md << "# Compatibility with OpenSCAD\n\n"
        "Measured on OpenSCAD's own regression tests: the 289 3D inputs of\n"
        "`../shared/corpus/openscad` (its README.md gives the selection and the tiers) with the\n"
        "expected `.csg` dumps and `.echo` outputs of OpenSCAD's development branch. A file\n"
        "passes when `coons dump` reproduces its expected `.csg` (line by line, timestamps\n"
        "stripped, numbers to the 6 significant digits OpenSCAD prints), `coons echo` writes\n"
        "its expected `.echo` byte for byte, a file with neither expectation is read and\n"
        "evaluated without an error, and a must-fail input fails to parse with a located\n"
        "error. The rules are those of `tests/apps/openscad_corpus.h`, shared by the\n"
        "`OpenScadCorpus.*` test and the tool that writes this page.\n\n"
        "This page is generated: `bench/scad_corpus/update_compatibility.sh [BUILD]` reruns the\n"
        "corpus and rewrites it (and the list of passing files the test locks in,\n"
        "`tests/apps/openscad_corpus_passing.txt`). Explanations of failures come from\n"
        "`tests/apps/openscad_corpus_notes.tsv`; the measured difference follows them.\n\n";
  md << "- Measured: " << date;
  if (!commit.empty()) md << ", commit " << commit;
  md << ".\n\n";
  md << "| tier | files | passed | rate | goal (issue 12) | OpenSCAD 2021.01 |\n"
        "|---|---:|---:|---:|---:|---:|\n";
  for (const std::string& tier : Tiers()) {
    const TierCount& c = counts.at(tier);
    char rate[16];
    std::snprintf(rate, sizeof rate, "%.1f %%", c.total ? 100.0 * c.passed / c.total : 0.0);
    md << "| " << tier << " | " << c.total << " | " << c.passed << " | " << rate << " | "
       << kGoal.at(tier) << " | " << kOpenScad2021.at(tier) << " |\n";
  }
  std::map<std::string, int> kinds;
  for (const FileResult& r : results)
    if (!r.passed) ++kinds[Kind(r)];
  if (!kinds.empty()) {
    md << "\nFailures by kind: ";
    bool first = true;
    for (const auto& [kind, n] : kinds) {
      md << (first ? "" : ", ") << kind << " " << n;
      first = false;
    }
    md << ".\n";
  }
  for (const std::string& tier : Tiers()) {
    std::vector<const FileResult*> failed;
    for (const FileResult& r : results)
      if (r.file.tier == tier && !r.passed) failed.push_back(&r);
    md << "\n## Tier " << tier << ": " << failed.size() << " failing\n\n";
    if (failed.empty()) {
      md << "Every file passes.\n";
      continue;
    }
    md << "| file | area | reason |\n|---|---|---|\n";
    for (const FileResult* r : failed) {
      std::string reason = r->reason;
      auto note = notes.find(r->file.name);
      if (note != notes.end()) reason = note->second + " Measured: " + reason;
      md << "| `" << r->file.path.substr(std::string("tests/data/scad/").size()) << "` | "
         << Cell(r->file.area) << " | " << Cell(reason) << " |\n";
    }
  }
  std::ofstream out(path);
  out << md.str();
}

// The passing files, plus those the list already locks in: a file that regressed stays, so
// that the test keeps failing until it is fixed (or taken out of the list by hand).
void WritePassing(const fs::path& path, const std::vector<FileResult>& results,
                  const std::string& commit) {
  std::set<std::string> names = ReadNameList(path);
  for (const FileResult& r : results) {
    if (r.passed)
      names.insert(r.file.name);
    else if (names.count(r.file.name))
      std::cout << "regressed (kept in " << path.filename().string() << "): " << r.file.name
                << "\n";
  }
  std::ofstream out(path);
  out << "# Corpus files (../shared/corpus/openscad, by basename) that passed the OpenScadCorpus\n"
         "# test when this list was written by coons_corpus_report"
      << (commit.empty() ? "" : " at " + commit)
      << ".\n# The test fails when one of them fails again.\n";
  for (const std::string& n : names) out << n << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  CorpusOptions o;
  o.corpus = fs::path(COONS_SHARED_DIR) / "corpus" / "openscad";
  o.cli = COONS_CLI;
  o.workDir = fs::temp_directory_path() / ("coons_corpus_report_" + std::to_string(::getpid()));
  std::string docs, passing, commit;
  std::string notesPath = std::string(COONS_SOURCE_DIR) + "/tests/apps/openscad_corpus_notes.tsv";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      std::fputs(kHelp, stdout);
      return 0;
    }
    if (i + 1 >= argc) {
      std::fprintf(stderr, "coons_corpus_report: unknown argument or missing value '%s'\n",
                   a.c_str());
      return 2;
    }
    const std::string v = argv[++i];
    try {
      if (a == "--corpus")
        o.corpus = v;
      else if (a == "--coons")
        o.cli = v;
      else if (a == "--threads")
        o.threads = std::stoi(v);
      else if (a == "--timeout")
        o.timeoutSeconds = std::stod(v);
      else if (a == "--docs")
        docs = v;
      else if (a == "--passing")
        passing = v;
      else if (a == "--notes")
        notesPath = v;
      else if (a == "--commit")
        commit = v;
      else {
        std::fprintf(stderr, "coons_corpus_report: unknown argument '%s' (see --help)\n",
                     a.c_str());
        return 2;
      }
    } catch (const std::exception&) {
      std::fprintf(stderr, "coons_corpus_report: bad value '%s' for %s\n", v.c_str(), a.c_str());
      return 2;
    }
  }
  if (!fs::exists(o.corpus / "manifest.tsv")) {
    std::fprintf(stderr, "coons_corpus_report: no corpus at %s\n", o.corpus.c_str());
    return 2;
  }
  const auto start = std::chrono::steady_clock::now();
  const std::vector<FileResult> results = RunCorpus(o);
  const double secs =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  bool crashed = false;
  for (const FileResult& r : results) {
    if (!r.passed)
      std::cout << "FAIL tier " << r.file.tier << " " << r.file.path << ": " << r.reason << "\n";
    crashed = crashed || r.crashed;
  }
  const auto counts = CountByTier(results);
  for (const std::string& tier : Tiers()) std::cout << SummaryLine(tier, counts.at(tier)) << "\n";
  std::printf("%zu files in %.1f s\n", results.size(), secs);
  if (!docs.empty()) WriteDocs(docs, results, ReadNotes(notesPath), commit);
  if (!passing.empty()) WritePassing(passing, results, commit);
  std::error_code ec;
  fs::remove_all(o.workDir, ec);
  return crashed ? 1 : 0;
}
