#pragma once
// Running the consumers of exported files from tests: the Node tools of tests/consumers
// (Khronos glTF-Validator, three.js loaders; `make node-deps` installs them) and assimp.

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace coons::test {

inline const std::filesystem::path& ConsumersDir() {
  static const std::filesystem::path dir =
      std::filesystem::path(COONS_SOURCE_DIR) / "tests" / "consumers";
  return dir;
}

/// Runs `command` through the shell; its stdout, or nullopt when it exited non-zero.
inline std::optional<std::string> RunCommand(const std::string& command) {
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return std::nullopt;
  std::string out;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, pipe)) > 0) out.append(buf, n);
  if (::pclose(pipe) != 0) return std::nullopt;
  return out;
}

inline std::string ShellQuote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

inline bool HaveNode() { return RunCommand("command -v node >/dev/null 2>&1").has_value(); }

/// Empty when the Node consumers can run; else why not ("" + skip when node is absent is the
/// caller's choice: node absent skips, packages absent fails).
inline std::string MissingNodePackages() {
  for (const char* p : {"three", "gltf-validator", "linkedom"})
    if (!std::filesystem::exists(ConsumersDir() / "node_modules" / p))
      return std::string("node is installed but the npm package '") + p +
             "' is not: run `make node-deps` (npm ci in " + ConsumersDir().string() + ")";
  return "";
}

/// `node inspect.mjs MODE FILES...`: one JSON object per file (see tests/consumers/inspect.mjs),
/// or objects with an "error" member.
inline std::vector<nlohmann::json> Inspect(const std::string& mode,
                                           const std::vector<std::string>& files) {
  std::string command =
      "node " + ShellQuote((ConsumersDir() / "inspect.mjs").string()) + " " + mode;
  for (const std::string& f : files) command += " " + ShellQuote(f);
  std::vector<nlohmann::json> out;
  auto text = RunCommand(command);
  if (!text) {
    ADD_FAILURE() << command << " failed";
    return std::vector<nlohmann::json>(files.size(), nlohmann::json{{"error", "node failed"}});
  }
  std::size_t start = 0;
  while (start < text->size()) {
    std::size_t end = text->find('\n', start);
    if (end == std::string::npos) end = text->size();
    if (end > start)
      out.push_back(nlohmann::json::parse(text->substr(start, end - start), nullptr, false));
    start = end + 1;
  }
  if (out.size() != files.size()) {
    ADD_FAILURE() << command << " gave " << out.size() << " results for " << files.size()
                  << " files";
    out.resize(files.size(), nlohmann::json{{"error", "missing"}});
  }
  return out;
}

/// Expects the validator to report 0 errors, 0 warnings and 0 infos for every file.
inline void ExpectValidGltf(const std::vector<std::string>& files) {
  if (files.empty()) return;
  const auto reports = Inspect("validate", files);
  for (std::size_t i = 0; i < files.size(); ++i) {
    const nlohmann::json& r = reports[i];
    EXPECT_FALSE(r.contains("error")) << r.dump(1);
    EXPECT_EQ(r.value("errors", -1), 0) << files[i] << ": " << r.dump(1);
    EXPECT_EQ(r.value("warnings", -1), 0) << files[i] << ": " << r.dump(1);
    EXPECT_EQ(r.value("infos", -1), 0) << files[i] << ": " << r.dump(1);
  }
}

/// assimp's triangle count ("Faces:" of `assimp info`), -1 when it cannot load the file.
inline long AssimpFaces(const std::string& file) {
  auto out = RunCommand("assimp info " + ShellQuote(file) + " 2>/dev/null");
  if (!out) return -1;
  const std::size_t at = out->find("Faces:");
  if (at == std::string::npos) return -1;
  return std::strtol(out->c_str() + at + 6, nullptr, 10);
}

}  // namespace coons::test
