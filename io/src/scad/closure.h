#pragma once
// Function literals as values (private to io): the literal's syntax and the scope it
// captured.

#include <memory>
#include <string>

#include "ast.h"
#include "frame.h"

namespace coons::io::scad {

struct Closure {
  const Expr* literal = nullptr;  ///< a kFunctionLit: parameters in bindings, body kids[0]
  FrameRef env;                   ///< the scope the literal was evaluated in
  const SymbolTable* symbols = nullptr;
  /// As OpenSCAD prints a function value: "function(x) (x + 1)".
  std::string ToString() const;
};

}  // namespace coons::io::scad
