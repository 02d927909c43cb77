#pragma once
// The syntax tree of the OpenSCAD scene language (private to io). Identifiers are interned
// to integer symbols at parse time; every node carries its source location. The tree is
// owned by a Program and immutable once parsed.

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "coons/kernel/error.h"
#include "value.h"

namespace coons::io::scad {

using Sym = std::uint32_t;
inline constexpr Sym kNoSym = 0;

/// Interns identifiers: equal names get equal symbols. Symbol 0 is "no name".
class SymbolTable {
 public:
  SymbolTable() { names_.emplace_back(); }
  Sym Intern(std::string_view name);
  /// The symbol of `name` if it was interned, else kNoSym.
  Sym Find(std::string_view name) const;
  const std::string& Name(Sym s) const { return names_[s]; }
  bool IsSpecial(Sym s) const { return !names_[s].empty() && names_[s][0] == '$'; }
  std::size_t size() const { return names_.size(); }

 private:
  std::vector<std::string> names_;
  std::unordered_map<std::string, Sym> index_;
};

/// A compact source location: index into Program::files, 1-based line and column.
struct Loc {
  std::uint32_t file = 0;
  int line = 0;
  int column = 0;
};

struct Expr;
using ExprPtr = std::unique_ptr<Expr>;
struct Block;

/// `name = expr` in arguments, parameters, let and for; name kNoSym for a positional
/// argument; expr null for a parameter without default.
struct Binding {
  Sym name = kNoSym;
  ExprPtr expr;
  Loc loc;
};

enum class ExprKind : std::uint8_t {
  kLiteral,     // value
  kVariable,    // sym
  kRange,       // a[0] : a[1] (: a[2]) (begin, step?, end as kids; 2 or 3 kids)
  kVector,      // kids: elements (may be comprehension elements)
  kBinary,      // op, kids[0], kids[1]
  kAnd,         // kids[0] && kids[1]
  kOr,          // kids[0] || kids[1]
  kUnary,       // op, kids[0]
  kTernary,     // kids[0] ? kids[1] : kids[2]
  kCall,        // kids[0] callee, bindings: arguments
  kIndex,       // kids[0][kids[1]]
  kMember,      // kids[0].name (sym)
  kLet,         // let(bindings) kids[0]
  kAssert,      // assert(bindings) kids[0]? (kids may be empty)
  kEcho,        // echo(bindings) kids[0]?
  kFunctionLit, // function(params = bindings) kids[0]
  // list comprehension elements (only inside a kVector)
  kLcFor,       // for (bindings) kids[0]
  kLcForC,      // for (bindings; kids[1]; update = bindings2) kids[0]
  kLcIf,        // if (kids[1]) kids[0] [else kids[2]]
  kLcEach,      // each kids[0]
  kLcLet,       // let (bindings) kids[0]
};

struct Expr {
  Expr() = default;
  Expr(const Expr&) = delete;
  Expr& operator=(const Expr&) = delete;
  /// Frees nested operands iteratively: a tree as deep as the nesting limit never
  /// overflows the stack of the thread that drops it.
  ~Expr();
  ExprKind kind;
  std::uint8_t op = 0;  ///< BinaryOp / UnaryOp
  /// kVector: true when some element is a comprehension element (else a plain literal).
  bool hasComprehension = false;
  Sym sym = kNoSym;
  Loc loc;
  Value value;  ///< kLiteral
  std::vector<ExprPtr> kids;
  std::vector<Binding> bindings;
  std::vector<Binding> bindings2;
  /// kVector of only constant elements: its value, computed once.
  Value constant;
  bool isConstant = false;
};

struct Statement;
using StatementPtr = std::unique_ptr<Statement>;

struct Assignment {
  Sym name = kNoSym;
  ExprPtr expr;
  Loc loc;             ///< of the first assignment (whose place the value takes)
  Loc overwriteLoc;    ///< of the last one
};

struct FunctionDef {
  Sym name = kNoSym;
  std::vector<Binding> params;
  ExprPtr body;
  Loc loc;
  const Block* scope = nullptr;  ///< where it is defined
};

struct ModuleDef {
  Sym name = kNoSym;
  std::vector<Binding> params;
  std::unique_ptr<Block> body;
  Loc loc;
  const Block* scope = nullptr;
};

/// A scope as the parser builds it: assignments (the last one of a name takes the first
/// one's place), instantiations in order, and the modules and functions defined in it.
struct Block {
  Block() = default;
  Block(const Block&) = delete;
  Block& operator=(const Block&) = delete;
  /// Frees nested statements iteratively (see ~Expr).
  ~Block();
  std::vector<Assignment> assignments;
  std::vector<StatementPtr> statements;
  std::vector<std::unique_ptr<ModuleDef>> modules;
  std::vector<std::unique_ptr<FunctionDef>> functions;
  const Block* parent = nullptr;
  /// Index of the file whose top level this block is (for use<>d files' own scopes).
  std::uint32_t file = 0;
};

struct Statement {
  enum class Kind : std::uint8_t { kInstantiate, kIf };
  Kind kind = Kind::kInstantiate;
  bool root = false, highlight = false, background = false;
  Sym name = kNoSym;
  Loc loc;
  std::vector<Binding> args;
  ExprPtr cond;                   ///< kIf
  std::unique_ptr<Block> body;    ///< children (or the then-branch)
  std::unique_ptr<Block> elseBody;  ///< kIf with else
};

/// A parsed file.
struct SourceFile {
  std::string path;       ///< as opened
  std::string display;    ///< as messages print it (relative to the main file's folder)
  std::string directory;  ///< folder of the file, for include/use/import
  std::string text;
  std::unique_ptr<Block> top;  ///< for the main file and use<>d files
  std::vector<std::uint32_t> uses;  ///< files this one use<>s, in order
};

/// Everything parsed for one evaluation: the files (main first) and the symbols.
struct Program {
  SymbolTable symbols;
  std::vector<std::unique_ptr<SourceFile>> files;
  FileLoc ToFileLoc(const Loc& l) const {
    return FileLoc{files.empty() ? std::string() : files[l.file]->display, l.line, l.column};
  }
};

/// An expression as OpenSCAD prints it in messages, e.g. "((a < 20) && (b < 20))".
std::string ExprToString(const Expr& e, const SymbolTable& symbols);

}  // namespace coons::io::scad
