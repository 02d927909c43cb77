// The scene reader: parse (scad::ParseProgram), evaluate (scad::Evaluate) and convert
// (scad::ToCsg), on a thread with a large stack so that nesting up to the documented limits
// never overflows.
#include "coons/io/scene_reader.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "coons/kernel/large_stack.h"
#include "scad/evaluator.h"
#include "scad/instance.h"
#include "scad/parser.h"

namespace coons::io {

class SceneTree {
 public:
  std::unique_ptr<scad::Program> program;
  std::vector<scad::InstancePtr> top;
  bool rootModifier = false;

  // The top-level instances (a `!` one is written itself, even when it is a group), then
  // the empty line OpenSCAD ends its .csg files with.
  std::string Dump() const {
    scad::InstanceBuilder b;
    std::string out = scad::DumpCsg(b.Group(top, FileLoc{}));
    out += '\n';
    return out;
  }

  std::string Line(const FileLoc& loc) const {
    if (!program || loc.line <= 0) return {};
    for (const auto& f : program->files) {
      if (f->display != loc.file) continue;
      std::size_t start = 0;
      for (int l = 1; l < loc.line; ++l) {
        start = f->text.find('\n', start);
        if (start == std::string::npos) return {};
        ++start;
      }
      std::size_t end = f->text.find('\n', start);
      if (end == std::string::npos) end = f->text.size();
      std::string line = f->text.substr(start, end - start);
      if (!line.empty() && line.back() == '\r') line.pop_back();
      return line;
    }
    return {};
  }
};

std::string Scene::DumpCsg() const { return tree ? tree->Dump() : std::string(); }
std::string Scene::SourceLine(const FileLoc& loc) const {
  return tree ? tree->Line(loc) : std::string();
}
std::string SceneReport::SourceLine(const FileLoc& loc) const {
  return tree ? tree->Line(loc) : std::string();
}

namespace {

SceneDiagnostic::Kind KindOf(scad::Diagnostic::Kind k) {
  switch (k) {
    case scad::Diagnostic::Kind::kEcho:
      return SceneDiagnostic::Kind::kEcho;
    case scad::Diagnostic::Kind::kWarning:
      return SceneDiagnostic::Kind::kWarning;
    case scad::Diagnostic::Kind::kDeprecated:
      return SceneDiagnostic::Kind::kDeprecated;
    case scad::Diagnostic::Kind::kError:
      return SceneDiagnostic::Kind::kError;
    case scad::Diagnostic::Kind::kTrace:
      return SceneDiagnostic::Kind::kTrace;
  }
  return SceneDiagnostic::Kind::kEcho;
}

void Evaluate(const std::string& text, const std::string& fileName, const SceneReadOptions& options,
              SceneReport& report) {
  scad::Diagnostics diag;
  scad::ParseOptions parse;
  parse.libraryPaths = options.libraryPaths;
  parse.defines = options.defines;
  parse.maxNesting = kMaxNestingDepth;
  parse.maxFiles = options.limits.maxFiles;
  const std::string display = options.displayName.empty() ? fileName : options.displayName;
  auto program = scad::ParseProgram(text, fileName, display, parse, diag);
  auto tree = std::make_shared<SceneTree>();
  auto finish = [&]() {
    for (scad::Diagnostic& d : diag.Take()) {
      report.log.push_back(SceneDiagnostic{KindOf(d.kind), std::move(d.message), std::move(d.loc)});
    }
    report.tree = tree;
  };
  if (!program.ok()) {
    diag.ErrorLine(program.error().message(), program.error().loc().value_or(FileLoc{}));
    report.error = program.error();
    finish();
    return;
  }
  tree->program = std::move(program).value();
  scad::EvalOptions eval;
  eval.limits.maxRecursionDepth = options.limits.maxRecursionDepth;
  eval.limits.maxTailCalls = options.limits.maxTailCalls;
  eval.limits.maxListElements = options.limits.maxListElements;
  eval.limits.maxForIterations = options.limits.maxForIterations;
  eval.preview = options.preview;
  eval.traceUserModuleParameters = options.traceUserModuleParameters;
  scad::InstanceBuilder builder;
  auto out = scad::Evaluate(*tree->program, eval, diag, builder);
  if (!out.ok()) {
    report.error = out.error();
    finish();
    return;
  }
  tree->top = out->top;
  tree->rootModifier = out->rootModifier;
  Scene scene;
  scene.settings = std::move(out->settings);
  if (options.buildCsg) {
    scad::InstancePtr root = out->rootModifier && out->top.size() == 1
                                 ? out->top[0]
                                 : builder.Group(out->top, FileLoc{display, 1, 1});
    auto csg = scad::ToCsg(root);
    if (!csg.ok()) {
      report.error = csg.error();
      finish();
      return;
    }
    scene.root = std::move(csg).value();
  }
  finish();
  for (const SceneDiagnostic& d : report.log) {
    if (d.kind == SceneDiagnostic::Kind::kWarning || d.kind == SceneDiagnostic::Kind::kDeprecated)
      scene.warnings.push_back(MakeError(ErrorCode::kInvalidArgument, d.message).At(d.loc));
  }
  scene.log = report.log;
  scene.tree = tree;
  report.scene = std::move(scene);
}

bool ReadFile(const std::string& path, std::string& out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream ss;
  ss << in.rdbuf();
  out = ss.str();
  return !in.bad();
}

}  // namespace

SceneReport EvaluateScene(const std::string& text, const std::string& fileName,
                          const SceneReadOptions& options) {
  SceneReport report;
  Status run = kernel::RunWithLargeStack([&]() { Evaluate(text, fileName, options, report); });
  if (!run.ok()) report.error = run.error();
  return report;
}

SceneReport EvaluateSceneFile(const std::string& path, const SceneReadOptions& options) {
  std::string text;
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec) || !ReadFile(path, text)) {
    SceneReport report;
    report.error = MakeError(ErrorCode::kIo, "cannot read '" + path + "'");
    return report;
  }
  return EvaluateScene(text, path, options);
}

namespace {
Result<Scene> ToResult(SceneReport report) {
  if (report.error) return std::move(*report.error);
  return std::move(*report.scene);
}
}  // namespace

Result<Scene> ParseScene(const std::string& text, const std::string& fileName,
                         const SceneReadOptions& options) {
  return ToResult(EvaluateScene(text, fileName, options));
}

Result<Scene> ReadScene(const std::string& path, const SceneReadOptions& options) {
  return ToResult(EvaluateSceneFile(path, options));
}

std::string FormatOpenScadLine(const SceneDiagnostic& d) {
  std::string prefix;
  switch (d.kind) {
    case SceneDiagnostic::Kind::kEcho:
      return "ECHO: " + d.message;
    case SceneDiagnostic::Kind::kWarning:
      prefix = "WARNING: ";
      break;
    case SceneDiagnostic::Kind::kDeprecated:
      prefix = "DEPRECATED: ";
      break;
    case SceneDiagnostic::Kind::kError:
      prefix = "ERROR: ";
      break;
    case SceneDiagnostic::Kind::kTrace:
      prefix = "TRACE: ";
      break;
  }
  std::string out = prefix + d.message;
  if (d.loc.line > 0) {
    out += " in file " + d.loc.file + ", line " + std::to_string(d.loc.line);
  }
  return out;
}

}  // namespace coons::io
