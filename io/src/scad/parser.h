#pragma once
// The parser of the OpenSCAD scene language (private to io): tokens to a Program, with
// include<> inlined where it stands and use<> files parsed into scopes of their own, found
// on OpenSCAD's search path.

#include <cstddef>
#include <string>
#include <vector>

#include "ast.h"
#include "coons/kernel/result.h"
#include "diagnostics.h"

namespace coons::io::scad {

struct ParseOptions {
  /// Folders searched after the including file's folder (-I / --library-path), then
  /// OPENSCADPATH's folders, then OpenSCAD's default library folders.
  std::vector<std::string> libraryPaths;
  /// "name=value" assignments appended after the main file, as OpenSCAD's -D does.
  std::vector<std::string> defines;
  /// Deepest nesting of statements, and of one statement's expressions.
  std::size_t maxNesting = 10000;
  /// Most files one program may read through include<> and use<>.
  std::size_t maxFiles = 1000;
};

/// Parses `text` (the main file, named `path`; `display` is how messages name it) into a
/// new Program. Errors: kParse located at the offending token ("t.scad:3:7: syntax error:
/// expected ';' after assignment, found identifier 'b'"); kParse for nesting deeper than
/// maxNesting. Warnings (missing include files, reassignments) go to `diag`.
Result<std::unique_ptr<Program>> ParseProgram(const std::string& text, const std::string& path,
                                              const std::string& display,
                                              const ParseOptions& options, Diagnostics& diag);

/// Resolves a file name as OpenSCAD does: absolute as is; else the including file's folder,
/// then `libraryPaths`, OPENSCADPATH and the default library folders. Empty when not found
/// or a regular file is not there.
std::string FindLibraryFile(const std::string& name, const std::string& fromDirectory,
                            const std::vector<std::string>& libraryPaths);

}  // namespace coons::io::scad
