#pragma once
// OpenSCAD's own regression inputs (../shared/corpus/openscad: README.md, manifest.tsv) run
// through the real `coons` binary and judged as upstream judges them. Shared by the corpus
// test (tests/apps/openscad_corpus_test.cpp) and the report tool that writes
// docs/compatibility.md (tests/apps/corpus_report.cpp).
//
// A file passes when:
// - it has an expected .csg: `coons dump FILE -o OUT.csg` exits 0 and OUT.csg equals the
//   expectation line by line, after upstream's normalisation (", timestamp = N" removed, line
//   breaks at the start and the end dropped, CRLF as LF),
//   numbers compared as OpenSCAD prints them (6 significant digits, so "1e+06" and "1000000"
//   are the same number); where OpenSCAD's dump is empty because the evaluation stopped with
//   an error (its .echo expectation has the ERROR line), `coons dump` exits 1 and writes none;
// - it has an expected .echo: `coons echo FILE -o OUT.echo` (with the flags upstream gives two
//   files) writes exactly the expectation (up to line breaks at the ends, as upstream
//   compares), and exits 0, or 1 when the expectation holds an
//   ERROR line;
// - it has neither (inputs upstream checks by image only, or include/use targets):
//   `coons dump` exits 0;
// - it is one of the 4 must-fail inputs (tier "parse-error"): `coons dump` exits 1 with a
//   located message (`name.scad:LINE:COL: ...`) and writes no output.
// No run may crash (a signal or exit 3) or outlast the timeout.
//
// Runs happen as upstream's do: the input by its absolute path, the current folder two levels
// below the corpus root (tests/regression), so that file names in messages come out as in the
// expectations (the main file by its name, some by "../../tests/data/scad/...").

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "apps/process.h"

namespace coons::test::corpus {

namespace fs = std::filesystem;

struct CorpusFile {
  std::string path;  ///< relative to the corpus root: tests/data/scad/...
  std::string name;  ///< basename without .scad (unique in the corpus)
  std::string tier;  ///< "1", "2", "3" or "parse-error"
  std::string area;
  std::string features;
  std::string expectedCsg;   ///< relative to the corpus root, or empty
  std::string expectedEcho;  ///< relative to the corpus root, or empty
};

/// The tiers in report order.
inline const std::vector<std::string>& Tiers() {
  static const std::vector<std::string> kTiers = {"1", "2", "3", "parse-error"};
  return kTiers;
}

/// Extra `coons echo` flags, as upstream's tests/CMakeLists.txt gives them.
inline std::vector<std::string> EchoFlags(const std::string& name) {
  if (name == "recursion-test-vector") return {"--trace-usermodule-parameters=false"};
  if (name == "issue4172-echo-vector-stack-exhaust")
    return {"--quiet", "--trace-usermodule-parameters=false"};
  return {};
}

/// manifest.tsv's rows (an empty list when the file is absent).
inline std::vector<CorpusFile> ReadManifest(const fs::path& corpus) {
  std::vector<CorpusFile> files;
  std::ifstream in(corpus / "manifest.tsv");
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::istringstream row(line);
    CorpusFile f;
    std::string expected;
    std::getline(row, f.path, '\t');
    std::getline(row, f.tier, '\t');
    std::getline(row, f.area, '\t');
    std::getline(row, f.features, '\t');
    std::getline(row, expected, '\t');
    if (f.path.empty()) continue;
    f.name = fs::path(f.path).stem().string();
    // Several expectations are separated by ';'.
    std::replace(expected.begin(), expected.end(), ',', ';');
    std::istringstream list(expected);
    std::string e;
    while (std::getline(list, e, ';')) {
      if (e.ends_with(".csg")) f.expectedCsg = e;
      if (e.ends_with(".echo")) f.expectedEcho = e;
    }
    files.push_back(f);
  }
  return files;
}

namespace detail {

inline std::string ReadAll(const fs::path& p, bool* ok = nullptr) {
  std::ifstream in(p, std::ios::binary);
  if (ok) *ok = static_cast<bool>(in);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Upstream's normalisation of every text output (tests/test_cmdline_tool.py,
// get_normalized_text): leading and trailing line breaks dropped, CRLF read as LF.
inline std::string NormalizeText(const std::string& text) {
  const std::size_t first = text.find_first_not_of("\r\n");
  if (first == std::string::npos) return "";
  std::string t = text.substr(first, text.find_last_not_of("\r\n") + 1 - first);
  std::string out;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (!(t[i] == '\r' && i + 1 < t.size() && t[i + 1] == '\n')) out += t[i];
  return out;
}

inline std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) lines.push_back(line);
  return lines;
}

// Upstream's only normalisation of dumps (tests/test_cmdline_tool.py): ", timestamp = N".
inline std::string StripTimestamp(const std::string& line) {
  static const std::string kKey = ", timestamp = ";
  std::string out = line;
  for (std::size_t at = out.find(kKey); at != std::string::npos; at = out.find(kKey, at)) {
    std::size_t end = at + kKey.size();
    while (end < out.size() && std::isdigit(static_cast<unsigned char>(out[end]))) ++end;
    if (end == at + kKey.size()) {
      at = end;
      continue;
    }
    out.erase(at, end - at);
  }
  return out;
}

inline bool IsIdentChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '$';
}

// Every number outside an identifier rewritten as OpenSCAD prints it (6 significant digits),
// so that two spellings of one printed value compare equal and anything else does not.
inline std::string NormalizeNumbers(const std::string& line) {
  std::string out;
  std::size_t i = 0;
  while (i < line.size()) {
    const char c = line[i];
    const bool startsNumber = (std::isdigit(static_cast<unsigned char>(c)) ||
                               (c == '.' && i + 1 < line.size() &&
                                std::isdigit(static_cast<unsigned char>(line[i + 1])))) &&
                              (i == 0 || !IsIdentChar(line[i - 1]));
    if (!startsNumber) {
      out += c;
      ++i;
      continue;
    }
    char* end = nullptr;
    const double v = std::strtod(line.c_str() + i, &end);
    const std::size_t len = static_cast<std::size_t>(end - (line.c_str() + i));
    if (len == 0) {
      out += c;
      ++i;
      continue;
    }
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    out += buf;
    i += len;
  }
  return out;
}

inline std::string Quote(const std::string& s, std::size_t max = 160) {
  std::string q = s.size() > max ? s.substr(0, max) + "..." : s;
  for (char& c : q)
    if (c == '\t') c = ' ';
  return "`" + q + "`";
}

// What a failure reason quotes: the first error line of a run's output, else its first line.
inline std::string FirstMessage(const std::string& output) {
  const std::vector<std::string> lines = Lines(output);
  for (const std::string& l : lines)
    if (l.find("error") != std::string::npos || l.find("ERROR") != std::string::npos) return l;
  // A located message that is not a warning ("file:1:2: message"; context lines are indented).
  for (const std::string& l : lines)
    if (!l.empty() && l[0] != ' ' && l.find(": warning:") == std::string::npos &&
        l.find("WARNING") == std::string::npos && l.find(".scad:") != std::string::npos)
      return l;
  for (const std::string& l : lines)
    if (l.find_first_not_of(" \t\r") != std::string::npos) return l;
  return "(no message)";
}

// Upstream's one excluded line (tests/CMakeLists.txt, OPENSCAD_TEST_EXCLUDE_LINE): the count
// in "TRACE:   *** Excluding N frames ***" depends on how deep the recursion got before the
// stack check stopped it, so the line is dropped from both sides before comparing.
inline std::string DropExcludedLines(const std::string& text) {
  static const std::regex kExcluded(R"(^TRACE:\s*\*\*\* Excluding \d+ frames \*\*\*\s*$)");
  std::string out;
  for (const std::string& line : Lines(text)) {
    if (std::regex_match(line, kExcluded)) continue;
    if (!out.empty()) out += '\n';
    out += line;
  }
  return out;
}

}  // namespace detail

/// Empty when `actual` is the dump `expected` is (see the file comment), else where and how
/// they first differ.
inline std::string CompareDump(const std::string& expected, const std::string& actual) {
  const std::vector<std::string> e = detail::Lines(detail::NormalizeText(expected)),
                                 a = detail::Lines(detail::NormalizeText(actual));
  for (std::size_t i = 0; i < std::max(e.size(), a.size()); ++i) {
    if (i >= e.size())
      return "dump line " + std::to_string(i + 1) + ": extra " + detail::Quote(a[i]);
    if (i >= a.size())
      return "dump line " + std::to_string(i + 1) + ": missing " + detail::Quote(e[i]);
    const std::string x = detail::NormalizeNumbers(detail::StripTimestamp(e[i]));
    const std::string y = detail::NormalizeNumbers(detail::StripTimestamp(a[i]));
    if (x != y)
      return "dump line " + std::to_string(i + 1) + ": expected " + detail::Quote(e[i]) + ", got " +
             detail::Quote(a[i]);
  }
  return "";
}

/// Empty when `actual` is exactly `expected` (after upstream's normalisation: line breaks at
/// the ends, the "Excluding N frames" trace line), else where they first differ.
inline std::string CompareEcho(const std::string& expectedText, const std::string& actualText) {
  const std::string expected = detail::DropExcludedLines(detail::NormalizeText(expectedText));
  const std::string actual = detail::DropExcludedLines(detail::NormalizeText(actualText));
  if (expected == actual) return "";
  const std::vector<std::string> e = detail::Lines(expected), a = detail::Lines(actual);
  for (std::size_t i = 0; i < std::max(e.size(), a.size()); ++i) {
    if (i >= e.size())
      return "echo line " + std::to_string(i + 1) + ": extra " + detail::Quote(a[i]);
    if (i >= a.size())
      return "echo line " + std::to_string(i + 1) + ": missing " + detail::Quote(e[i]);
    if (e[i] != a[i])
      return "echo line " + std::to_string(i + 1) + ": expected " + detail::Quote(e[i]) + ", got " +
             detail::Quote(a[i]);
  }
  return "echo: the same lines, but not the same bytes";
}

struct CorpusOptions {
  fs::path corpus;   ///< ../shared/corpus/openscad
  std::string cli;   ///< the `coons` binary
  fs::path workDir;  ///< scratch folder for outputs (created; emptied when it exists)
  double timeoutSeconds = 60;
  int threads = 0;  ///< parallel runs; 0: the machine's cores, at most 4
};

struct FileResult {
  CorpusFile file;
  bool passed = false;
  bool crashed = false;  ///< a signal, exit 3 or a timeout: never acceptable
  std::string reason;    ///< why it failed (empty when it passed)
  double seconds = 0;    ///< all its runs together
};

namespace detail {

// A run that ends in a signal, exit 3 or a timeout (or does not start).
inline bool Crashed(const ProcessResult& r) {
  return r.timedOut || !r.exited || r.code == 3 || r.code == 127 || r.code < 0;
}

// Whether `output` locates an error in `file` ("name.scad:12:5: ...").
inline bool Located(const std::string& output, const std::string& file) {
  for (std::size_t at = output.find(file + ":"); at != std::string::npos;
       at = output.find(file + ":", at + 1)) {
    std::size_t i = at + file.size() + 1, digits = 0;
    while (i < output.size() && std::isdigit(static_cast<unsigned char>(output[i]))) ++i, ++digits;
    if (digits == 0 || i >= output.size() || output[i] != ':') continue;
    ++i;
    std::size_t col = 0;
    while (i < output.size() && std::isdigit(static_cast<unsigned char>(output[i]))) ++i, ++col;
    if (col > 0 && i < output.size() && output[i] == ':') return true;
  }
  return false;
}

}  // namespace detail

/// Runs one file (see the file comment). Outputs go to `work` (created).
inline FileResult CheckFile(const CorpusFile& f, const CorpusOptions& o, const fs::path& work) {
  FileResult res;
  res.file = f;
  std::error_code ec;
  fs::create_directories(work, ec);
  const std::string input = (o.corpus / f.path).string();
  const std::string cwd = (o.corpus / "tests" / "regression").string();
  std::vector<std::string> reasons;
  auto run = [&](const std::string& command, const fs::path& out,
                 const std::vector<std::string>& flags) {
    fs::remove(out, ec);
    std::vector<std::string> argv = {o.cli, command, input, "-o", out.string()};
    argv.insert(argv.end(), flags.begin(), flags.end());
    ProcessResult r = RunProcess(argv, o.timeoutSeconds, 1 << 16, cwd);
    res.seconds += r.seconds;
    if (detail::Crashed(r)) {
      res.crashed = true;
      reasons.push_back("`coons " + command + "` " + Describe(r) + ": " +
                        detail::Quote(detail::FirstMessage(r.output)));
    }
    return r;
  };

  if (f.tier == "parse-error") {
    const fs::path out = work / (f.name + ".csg");
    ProcessResult r = run("dump", out, {});
    if (!res.crashed) {
      if (r.code != 1)
        reasons.push_back("must fail to parse, but `coons dump` gave exit " +
                          std::to_string(r.code));
      else if (!detail::Located(r.output, f.name + ".scad"))
        reasons.push_back("parse error without a file:line:col location: " +
                          detail::Quote(detail::FirstMessage(r.output)));
      else if (fs::exists(out))
        reasons.push_back("`coons dump` failed but wrote " + out.filename().string());
    }
  } else {
    if (!f.expectedCsg.empty() || f.expectedEcho.empty()) {
      const fs::path out = work / (f.name + ".csg");
      ProcessResult r = run("dump", out, {});
      // OpenSCAD writes an empty dump where the evaluation stops with an error; Coons exits 1
      // and writes none. The same outcome, when the echo expectation shows the error.
      const bool expectsErrorAndNoTree =
          !f.expectedCsg.empty() && !f.expectedEcho.empty() &&
          detail::NormalizeText(detail::ReadAll(o.corpus / f.expectedCsg)).empty() &&
          detail::ReadAll(o.corpus / f.expectedEcho).find("ERROR:") != std::string::npos;
      if (!res.crashed) {
        if (r.code == 1 && expectsErrorAndNoTree) {
          if (fs::exists(out))
            reasons.push_back("`coons dump` failed but wrote " + out.filename().string());
        } else if (r.code != 0) {
          reasons.push_back("`coons dump` exit " + std::to_string(r.code) + ": " +
                            detail::Quote(detail::FirstMessage(r.output)));
        } else if (!f.expectedCsg.empty()) {
          bool ok = false;
          const std::string actual = detail::ReadAll(out, &ok);
          const std::string diff =
              ok ? CompareDump(detail::ReadAll(o.corpus / f.expectedCsg), actual)
                 : "`coons dump` exit 0 but wrote no " + out.filename().string();
          if (!diff.empty()) reasons.push_back(diff);
        }
      }
    }
    if (!f.expectedEcho.empty() && !res.crashed) {
      const fs::path out = work / (f.name + ".echo");
      ProcessResult r = run("echo", out, EchoFlags(f.name));
      if (!res.crashed) {
        const std::string expected = detail::ReadAll(o.corpus / f.expectedEcho);
        const bool expectsError = expected.find("ERROR:") != std::string::npos;
        bool ok = false;
        const std::string actual = detail::ReadAll(out, &ok);
        if (r.code != 0 && !(r.code == 1 && expectsError)) {
          reasons.push_back("`coons echo` exit " + std::to_string(r.code) + ": " +
                            detail::Quote(detail::FirstMessage(r.output)));
        } else if (!ok) {
          reasons.push_back("`coons echo` exit " + std::to_string(r.code) + " but wrote no " +
                            out.filename().string());
        } else {
          const std::string diff = CompareEcho(expected, actual);
          if (!diff.empty()) reasons.push_back(diff);
        }
      }
    }
  }
  res.passed = reasons.empty();
  for (std::size_t i = 0; i < reasons.size(); ++i) res.reason += (i ? "; " : "") + reasons[i];
  // Messages name the input by its absolute path: the corpus-relative one reads better.
  const std::string root = o.corpus.string() + "/";
  for (std::size_t at = res.reason.find(root); at != std::string::npos;
       at = res.reason.find(root, at))
    res.reason.erase(at, root.size());
  return res;
}

/// Calls `job(i)` for every i < n, `threads` at a time (0: the machine's cores, at most 4).
template <class Job>
void ParallelFor(std::size_t n, int threads, const Job& job) {
  if (threads <= 0)
    threads = std::clamp(static_cast<int>(std::thread::hardware_concurrency()), 1, 4);
  std::atomic<std::size_t> next{0};
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t)
    pool.emplace_back([&]() {
      for (std::size_t i = next++; i < n; i = next++) job(i);
    });
  for (std::thread& t : pool) t.join();
}

/// Every manifest file, `o.threads` at a time; the results are in manifest order whatever
/// the schedule.
inline std::vector<FileResult> RunCorpus(const CorpusOptions& o) {
  const std::vector<CorpusFile> files = ReadManifest(o.corpus);
  std::vector<FileResult> results(files.size());
  std::error_code ec;
  fs::remove_all(o.workDir, ec);
  fs::create_directories(o.workDir, ec);
  ParallelFor(files.size(), o.threads, [&](std::size_t i) {
    results[i] = CheckFile(files[i], o, o.workDir / files[i].name);
  });
  return results;
}

struct TierCount {
  int passed = 0;
  int total = 0;
};

inline std::map<std::string, TierCount> CountByTier(const std::vector<FileResult>& results) {
  std::map<std::string, TierCount> counts;
  for (const FileResult& r : results) {
    ++counts[r.file.tier].total;
    if (r.passed) ++counts[r.file.tier].passed;
  }
  return counts;
}

/// "tier 1: 90 passed of 94 (95.7 %)".
inline std::string SummaryLine(const std::string& tier, const TierCount& c) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "tier %s: %d passed of %d (%.1f %%)", tier.c_str(), c.passed,
                c.total, c.total ? 100.0 * c.passed / c.total : 0.0);
  return buf;
}

/// The names in a list file: one a line; '#' starts a comment.
inline std::set<std::string> ReadNameList(const fs::path& p) {
  std::set<std::string> names;
  std::ifstream in(p);
  std::string line;
  while (std::getline(in, line)) {
    line = line.substr(0, line.find('#'));
    line.erase(0, line.find_first_not_of(" \t\r"));
    line.erase(line.find_last_not_of(" \t\r") + 1);
    if (!line.empty()) names.insert(line);
  }
  return names;
}

}  // namespace coons::test::corpus
