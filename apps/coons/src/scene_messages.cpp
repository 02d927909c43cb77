#include "scene_messages.h"

#include <iostream>

namespace coons::app {

std::string SourceContext(const io::SceneReport& report, const FileLoc& loc) {
  if (loc.line <= 0) return {};
  const std::string line = report.SourceLine(loc);
  if (line.empty()) return {};
  std::string caret;
  for (int i = 1; i < loc.column && static_cast<std::size_t>(i - 1) < line.size(); ++i) {
    caret += line[i - 1] == '\t' ? '\t' : ' ';
  }
  return "  " + line + "\n  " + caret + "^\n";
}

void PrintSceneLog(const io::SceneReport& report) {
  for (const io::SceneDiagnostic& d : report.log) {
    if (d.kind == io::SceneDiagnostic::Kind::kEcho) {
      std::cerr << "ECHO: " << d.message << "\n";
      continue;
    }
    const bool warning = d.kind == io::SceneDiagnostic::Kind::kWarning;
    const bool deprecated = d.kind == io::SceneDiagnostic::Kind::kDeprecated;
    if (!warning && !deprecated) continue;
    std::string where = d.loc.ToString();
    std::cerr << (where.empty() ? "" : where + ": ") << (warning ? "warning: " : "deprecated: ")
              << d.message << "\n"
              << SourceContext(report, d.loc);
  }
}

Error WithSourceContext(const io::SceneReport& report, const Error& error) {
  if (!error.loc()) return error;
  std::string context = SourceContext(report, *error.loc());
  if (context.empty()) return error;
  if (context.back() == '\n') context.pop_back();
  return Error(error.code(), error.message() + "\n" + context).At(*error.loc());
}

}  // namespace coons::app
