#pragma once
// Printing a scene's diagnostics on stderr in Coons' form: "file:line:col: warning: message",
// then the source line and a caret under the column.

#include <string>

#include "coons/io/scene_reader.h"
#include "coons/kernel/error.h"

namespace coons::app {

/// "  <source line>\n  <spaces>^\n" for `loc` (empty when the line is unknown).
std::string SourceContext(const io::SceneReport& report, const FileLoc& loc);

/// Prints `report`'s log to stderr in order, as OpenSCAD does while it exports: echo() lines as
/// "ECHO: text", warnings and deprecations located, with their source line. (Errors and traces
/// are not printed: the caller reports the error that stopped the evaluation.)
void PrintSceneLog(const io::SceneReport& report);

/// `error` with the source line and caret of its location appended to the message.
Error WithSourceContext(const io::SceneReport& report, const Error& error);

/// The scene options every scene-reading subcommand takes: -D and -I.
struct SceneInputOptions {
  std::vector<std::string> defines;
  std::vector<std::string> libraryPaths;
};

}  // namespace coons::app
