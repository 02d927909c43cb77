// coons dump IN [-o OUT.csg] and coons echo IN [-o OUT.echo]: the evaluated tree in
// OpenSCAD's .csg format, and the evaluation's log as OpenSCAD writes .echo files.
#include <filesystem>
#include <iostream>
#include <memory>

#include "commands.h"
#include "coons/io/atomic_file.h"
#include "coons/io/scene_reader.h"
#include "scene_messages.h"

namespace coons::app {
namespace {

struct SceneOpts {
  std::string input;
  std::string output;
  SceneInputOptions scene;
  bool preview = false;
  bool traceUserModuleParameters = true;
  bool quiet = false;
};

void AddSceneInput(CLI::App* cmd, SceneOpts& o, const char* outputHelp) {
  cmd->add_option("input", o.input, "Input scene (.scad or .csg)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", o.output, outputHelp);
  AddSceneOptions(cmd, o.scene.defines, o.scene.libraryPaths);
  cmd->add_flag("--preview", o.preview,
                "Evaluate with $preview = true (dump's default is false; echo always previews, "
                "as OpenSCAD's echo export does)");
}

io::SceneReadOptions ReadOptions(const SceneOpts& o) {
  io::SceneReadOptions read;
  read.defines = o.scene.defines;
  read.libraryPaths = o.scene.libraryPaths;
  read.buildCsg = false;
  read.preview = o.preview;
  read.traceUserModuleParameters = o.traceUserModuleParameters;
  return read;
}

// Writes `text` to `path` atomically, or to stdout when `path` is empty.
int Emit(const std::string& path, const std::string& text) {
  if (path.empty()) {
    std::cout << text << std::flush;
    return kExitOk;
  }
  Status s = io::WriteFileAtomically(path, [&](std::ostream& out) -> Status {
    out << text;
    return {};
  });
  return s.ok() ? kExitOk : ReportError(s.error());
}

}  // namespace

void AddDumpCommand(CLI::App& app, int& exitCode) {
  auto o = std::make_shared<SceneOpts>();
  CLI::App* cmd = AddSubcommand(
      app, "dump", "Evaluate a scene and print its tree in OpenSCAD's .csg format",
      "Evaluate a scene (.scad/.csg) and write the evaluated tree as `openscad -o x.csg`\n"
      "does: one line per node (multmatrix for every transform, group for modules, for and\n"
      "if), with OpenSCAD's argument names and number formatting. Modules whose geometry\n"
      "Coons does not have yet (2D, extrusions, hull, ...) are dumped too. echo() output\n"
      "(ECHO: lines) and warnings (file:line:col: warning: message, with the source line)\n"
      "go to stderr in evaluation order. Output goes to\n"
      "stdout, or atomically to -o. Exit 1 on a syntax or evaluation error.");
  AddSceneInput(cmd, *o, "Output .csg file (default: stdout)");
  cmd->callback([o, &exitCode]() {
    io::SceneReport report = io::EvaluateSceneFile(o->input, ReadOptions(*o));
    PrintSceneLog(report);
    if (report.error) {
      exitCode = ReportError(WithSourceContext(report, *report.error));
      return;
    }
    exitCode = Emit(o->output, report.scene->DumpCsg());
  });
}

void AddEchoCommand(CLI::App& app, int& exitCode) {
  auto o = std::make_shared<SceneOpts>();
  CLI::App* cmd = AddSubcommand(
      app, "echo", "Evaluate a scene and print its echo() output and warnings",
      "Evaluate a scene (.scad/.csg) and write its log exactly as OpenSCAD writes .echo\n"
      "files: ECHO: lines for echo(), WARNING: ... in file NAME, line N for warnings,\n"
      "ERROR: and TRACE: lines when an assert or a limit stops the evaluation. The main\n"
      "file is named by its file name, included files relative to its folder. Output goes\n"
      "to stdout, or atomically to -o. Exit 1 when the evaluation stopped with an error (the\n"
      "log up to the error is still written).");
  AddSceneInput(cmd, *o, "Output .echo file (default: stdout)");
  cmd->add_option("--trace-usermodule-parameters", o->traceUserModuleParameters,
                  "Whether an error's TRACE lines name the user modules it passes through with "
                  "their arguments, \"call of 'm(a = 1)'\" (true, the default, or false; as "
                  "OpenSCAD's option of that name)");
  cmd->add_flag("-q,--quiet", o->quiet,
                "Write only the ERROR line of the log, as OpenSCAD's --quiet does");
  cmd->callback([o, &exitCode]() {
    io::SceneReadOptions read = ReadOptions(*o);
    read.displayName = std::filesystem::path(o->input).filename().string();
    // OpenSCAD's echo export evaluates as a preview does.
    read.preview = true;
    io::SceneReport report = io::EvaluateSceneFile(o->input, read);
    if (report.error && report.log.empty() && report.error->code() == ErrorCode::kIo) {
      exitCode = ReportError(*report.error);
      return;
    }
    std::string text;
    for (const io::SceneDiagnostic& d : report.log) {
      if (o->quiet && d.kind != io::SceneDiagnostic::Kind::kError) continue;
      text += io::FormatOpenScadLine(d);
      text += '\n';
    }
    const int rc = Emit(o->output, text);
    if (rc != kExitOk) {
      exitCode = rc;
      return;
    }
    exitCode = report.error
                   ? (report.error->code() == ErrorCode::kInternal ? kExitInternal : kExitBadInput)
                   : kExitOk;
  });
}

}  // namespace coons::app
