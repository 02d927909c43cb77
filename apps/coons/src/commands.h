#pragma once
// Subcommands of the `coons` tool. Each Add*Command registers one subcommand on `app`; when
// it runs, it stores its exit code in `exitCode` (0 ok, 1 bad input, 2 usage, 3 internal).

#include <CLI/CLI.hpp>
#include <string>
#include <utility>
#include <vector>

#include "model_loader.h"

namespace coons::app {

inline constexpr int kExitOk = 0;
inline constexpr int kExitBadInput = 1;
inline constexpr int kExitUsage = 2;
inline constexpr int kExitInternal = 3;

/// Adds a subcommand whose one-line `summary` is listed by `coons --help` and whose `details`
/// close its own --help.
inline CLI::App* AddSubcommand(CLI::App& app, const std::string& name, const std::string& summary,
                               const std::string& details) {
  CLI::App* cmd = app.add_subcommand(name, summary);
  cmd->footer("\n" + details);
  return cmd;
}

/// Adds -D name=value (repeatable) and -I/--library-path (repeatable) for scene inputs.
inline void AddSceneOptions(CLI::App* cmd, std::vector<std::string>& defines,
                            std::vector<std::string>& libraryPaths) {
  cmd->add_option("-D", defines,
                  "Scenes: set a top-level variable, as OpenSCAD's -D does: name=value, the "
                  "value an expression (e.g. -D 'size=[1,2,3]' -D 'label=\"a\"'); applied after "
                  "the file, so it overrides the file's assignment (repeatable)")
      ->allow_extra_args(false)
      ->take_all();
  cmd->add_option("-I,--library-path", libraryPaths,
                  "Scenes: a folder to search for include<> and use<> files, after the "
                  "including file's folder and before OPENSCADPATH and OpenSCAD's default "
                  "library folders (repeatable)")
      ->allow_extra_args(false)
      ->take_all();
}

/// Adds the shared input options: the positional input file (which must exist), --engine,
/// --snap-tolerance, --max-triangles and --progress.
inline void AddModelInputOptions(CLI::App* cmd, ModelInput& input) {
  cmd->add_option("input", input.path, "Input scene or mesh file")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--engine", input.engine,
                  "Boolean engine for scenes: exact (CGAL, default) or bsp")
      ->check(CLI::IsMember({"exact", "bsp"}));
  cmd->add_option("--snap-tolerance", input.snapTolerance,
                  "Exact engine: before each boolean, move the second operand's vertices onto "
                  "the first operand's nearly coplanar faces when closer than this fraction of "
                  "the operands' size, so that faces a rotation left a few ulps apart coincide "
                  "exactly (default 1e-12; 0 disables; at most 1e-3)")
      ->check(CLI::Range(0.0, 1e-3));
  cmd->add_option("--max-triangles", input.maxTriangles,
                  "Refuse inputs over this many triangles: a mesh file, or a scene whose "
                  "primitives and imported meshes (each and in all, counted from their "
                  "parameters before any is built) would have more; bad input, exit 1 "
                  "(default " +
                      std::to_string(csg::kDefaultMaxTriangles) + "; 0 disables)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--progress", input.progress,
                  "When to show progress on stderr, one line redrawn in place: auto (on a "
                  "terminal, for work that runs past 0.5 s; the default), always (on a pipe or "
                  "file too, from the start) or never")
      ->transform(CLI::Validator(
          [](std::string& s) {
            static const std::pair<const char*, ProgressMode> kModes[] = {
                {"auto", ProgressMode::kAuto},
                {"always", ProgressMode::kAlways},
                {"never", ProgressMode::kNever}};
            for (const auto& [name, mode] : kModes) {
              if (s == name) {
                s = std::to_string(static_cast<int>(mode));  // CLI11 reads enums as numbers
                return std::string();
              }
            }
            return "must be auto, always or never (got '" + s + "')";
          },
          ""))
      ->option_text("auto|always|never");
  AddSceneOptions(cmd, input.defines, input.libraryPaths);
}

void AddExportCommand(CLI::App& app, int& exitCode);
void AddConvertCommand(CLI::App& app, int& exitCode);
void AddRenderCommand(CLI::App& app, int& exitCode);
void AddInfoCommand(CLI::App& app, int& exitCode);
void AddVoxelizeCommand(CLI::App& app, int& exitCode);
void AddTriangulateCommand(CLI::App& app, int& exitCode);
void AddDumpCommand(CLI::App& app, int& exitCode);
void AddEchoCommand(CLI::App& app, int& exitCode);
/// network_commands.cpp: `coons stitch` for patch networks (.bpt).
void AddStitchCommand(CLI::App& app, int& exitCode);

}  // namespace coons::app
