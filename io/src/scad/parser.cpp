#include "parser.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include "lexer.h"

namespace coons::io::scad {
namespace fs = std::filesystem;

Sym SymbolTable::Intern(std::string_view name) {
  auto it = index_.find(std::string(name));
  if (it != index_.end()) return it->second;
  const Sym s = static_cast<Sym>(names_.size());
  names_.emplace_back(name);
  index_.emplace(std::string(name), s);
  return s;
}

Sym SymbolTable::Find(std::string_view name) const {
  auto it = index_.find(std::string(name));
  return it == index_.end() ? kNoSym : it->second;
}

namespace {

bool IsRegularFile(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

std::vector<std::string> DefaultLibraryPaths() {
  std::vector<std::string> out;
  if (const char* env = std::getenv("OPENSCADPATH")) {
    std::string s(env);
    std::size_t start = 0;
    while (start <= s.size()) {
      std::size_t end = s.find(':', start);
      if (end == std::string::npos) end = s.size();
      if (end > start) out.push_back(s.substr(start, end - start));
      start = end + 1;
    }
  }
  if (const char* home = std::getenv("HOME")) {
    out.push_back(std::string(home) + "/.local/share/OpenSCAD/libraries");
  }
  out.push_back("/usr/share/openscad/libraries");
  return out;
}

bool ReadText(const std::string& path, std::string& out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream ss;
  ss << in.rdbuf();
  out = ss.str();
  return static_cast<bool>(in) || in.eof();
}

}  // namespace

std::string FindLibraryFile(const std::string& name, const std::string& fromDirectory,
                            const std::vector<std::string>& libraryPaths) {
  const fs::path p(name);
  if (p.is_absolute()) return IsRegularFile(p) ? p.lexically_normal().string() : std::string();
  const fs::path local = fs::path(fromDirectory.empty() ? "." : fromDirectory) / p;
  if (IsRegularFile(local)) return local.lexically_normal().string();
  for (const std::string& dir : libraryPaths) {
    const fs::path c = fs::path(dir) / p;
    if (IsRegularFile(c)) return c.lexically_normal().string();
  }
  for (const std::string& dir : DefaultLibraryPaths()) {
    const fs::path c = fs::path(dir) / p;
    if (IsRegularFile(c)) return c.lexically_normal().string();
  }
  return {};
}

namespace {

struct ParseFailure {
  Error error;
};

class Parser {
 public:
  Parser(Program& program, const ParseOptions& options, Diagnostics& diag)
      : prog_(program), options_(options), diag_(diag) {
    char base;
    stackBase_ = reinterpret_cast<std::uintptr_t>(&base);  // compared with, never read
  }

  // Parses a whole file into `block`; `fileIndex` names it in locations.
  void ParseFileInto(std::uint32_t fileIndex, Block& block) {
    SourceFile& f = *prog_.files[fileIndex];
    Stream s;
    s.tokens = Lex(f.text, f.display, diag_);
    s.file = fileIndex;
    streams_.push_back(std::move(s));
    openFiles_.push_back(fs::weakly_canonical(f.path).string());
    while (Cur().kind != Tok::kEnd)
      ParseStatement(block, /*topLevel=*/streams_.size() == 1 || atTop_);
    streams_.pop_back();
    openFiles_.pop_back();
  }

  // -D name=value: parsed after the main file; a reassignment replaces silently.
  void ParseDefine(const std::string& text, Block& block) {
    auto file = std::make_unique<SourceFile>();
    file->display = "<command line>";
    file->path = "<command line>";
    file->text = text + ";";
    prog_.files.push_back(std::move(file));
    const std::uint32_t index = static_cast<std::uint32_t>(prog_.files.size() - 1);
    Stream s;
    s.tokens = Lex(prog_.files[index]->text, "<command line>", diag_);
    s.file = index;
    streams_.push_back(std::move(s));
    defining_ = true;
    if (Cur().kind != Tok::kIdent) Fail("-D expects name=value");
    ParseStatement(block, true);
    if (Cur().kind != Tok::kEnd) Fail("-D expects one name=value assignment");
    defining_ = false;
    streams_.pop_back();
  }

 private:
  struct Stream {
    std::vector<Token> tokens;
    std::size_t pos = 0;
    std::uint32_t file = 0;
  };

  const Token& Cur() const { return streams_.back().tokens[streams_.back().pos]; }
  const Token& PeekTok(std::size_t k = 1) const {
    const Stream& s = streams_.back();
    return s.tokens[std::min(s.pos + k, s.tokens.size() - 1)];
  }
  void Next() {
    Stream& s = streams_.back();
    if (s.pos + 1 < s.tokens.size()) ++s.pos;
  }
  Loc LocOf(const Token& t) const { return Loc{streams_.back().file, t.line, t.column}; }
  Loc Here() const { return LocOf(Cur()); }

  [[noreturn]] void Fail(const std::string& what) {
    const Token& t = Cur();
    std::string msg =
        t.kind == Tok::kError ? t.text : "syntax error: " + what + ", found " + Describe(t);
    throw ParseFailure{MakeError(ErrorCode::kParse, msg).At(prog_.ToFileLoc(LocOf(t)))};
  }
  void Expect(Tok k, const char* what) {
    if (Cur().kind != k) Fail(std::string("expected ") + what);
    Next();
  }

  struct DepthGuard {
    Parser& p;
    std::size_t& depth;
    DepthGuard(Parser& parser, std::size_t& d) : p(parser), depth(d) {
      char here;
      const auto at = reinterpret_cast<std::uintptr_t>(&here);
      const std::size_t used = p.stackBase_ > at ? p.stackBase_ - at : at - p.stackBase_;
      if (++depth > p.options_.maxNesting || used > kStackBudget) {
        const Token& t = p.Cur();
        throw ParseFailure{
            MakeError(ErrorCode::kParse,
                      "nesting deeper than " + std::to_string(p.options_.maxNesting) + " levels")
                .At(p.prog_.ToFileLoc(p.LocOf(t)))};
      }
    }
    ~DepthGuard() { --depth; }
  };

  // ---- statements ------------------------------------------------------------------

  void ParseStatement(Block& block, bool topLevel) {
    const Token& t = Cur();
    switch (t.kind) {
      case Tok::kSemicolon:
        Next();
        return;
      case Tok::kLBrace: {
        DepthGuard guard(*this, stmtDepth_);
        Next();
        while (Cur().kind != Tok::kRBrace) {
          if (Cur().kind == Tok::kEnd) Fail("expected '}'");
          ParseStatement(block, topLevel);
        }
        Next();
        return;
      }
      case Tok::kInclude:
        Include(block, topLevel);
        return;
      case Tok::kUse:
        if (!topLevel) Fail("use<> is only allowed at the top level");
        Use();
        return;
      case Tok::kModule:
        ParseModuleDef(block);
        return;
      case Tok::kFunction:
        if (PeekTok().kind == Tok::kIdent) {
          ParseFunctionDef(block);
          return;
        }
        break;
      case Tok::kIdent:
        if (PeekTok().kind == Tok::kAssign) {
          ParseAssignment(block);
          return;
        }
        break;
      default:
        break;
    }
    auto inst = ParseInstantiation();
    if (inst) block.statements.push_back(std::move(inst));
  }

  void ParseAssignment(Block& block) {
    const Loc loc = Here();
    const Sym name = prog_.symbols.Intern(Cur().text);
    Next();  // name
    Next();  // =
    ExprPtr e = ParseExpr();
    if (Cur().kind != Tok::kSemicolon) Fail("expected ';' after assignment");
    Next();
    AddAssignment(block, name, std::move(e), loc);
  }

  void AddAssignment(Block& block, Sym name, ExprPtr e, const Loc& loc) {
    for (Assignment& a : block.assignments) {
      if (a.name != name) continue;
      if (!defining_) WarnReassignment(a, loc);
      a.expr = std::move(e);
      a.overwriteLoc = loc;
      return;
    }
    block.assignments.push_back(Assignment{name, std::move(e), loc, loc});
  }

  void WarnReassignment(const Assignment& prev, const Loc& loc) {
    const std::string quoted = "\"" + prog_.symbols.Name(prev.name) + "\"";
    const std::string line = std::to_string(prev.loc.line);
    const bool prevMain = prev.loc.file == 0, curMain = loc.file == 0;
    std::string msg;
    if (prevMain && curMain) {
      msg = quoted + " was assigned on line " + line + " but was overwritten";
    } else if (prev.loc.file == loc.file ||
               prog_.files[prev.loc.file]->path == prog_.files[loc.file]->path) {
      if (prev.loc.line == loc.line) return;
      msg = quoted + " was assigned on line " + line + " of \"" +
            prog_.files[prev.loc.file]->display + "\" but was overwritten";
    } else if (prevMain) {
      msg = quoted + " was assigned on line " + line + " of \"" +
            prog_.files[prev.loc.file]->display + "\" but was overwritten";
    } else {
      return;
    }
    diag_.Warning(msg, prog_.ToFileLoc(loc));
  }

  std::vector<Binding> ParseParameters() {
    Expect(Tok::kLParen, "'('");
    std::vector<Binding> params;
    while (Cur().kind != Tok::kRParen) {
      if (Cur().kind != Tok::kIdent) Fail("expected a parameter name");
      Binding b;
      b.loc = Here();
      b.name = prog_.symbols.Intern(Cur().text);
      Next();
      if (Cur().kind == Tok::kAssign) {
        Next();
        b.expr = ParseExpr();
      }
      params.push_back(std::move(b));
      if (Cur().kind == Tok::kComma) {
        Next();
      } else if (Cur().kind != Tok::kRParen) {
        Fail("expected ',' or ')' in parameters");
      }
    }
    Next();
    return params;
  }

  void ParseModuleDef(Block& block) {
    auto def = std::make_unique<ModuleDef>();
    def->loc = Here();
    Next();
    if (Cur().kind != Tok::kIdent) Fail("expected a module name after 'module'");
    def->name = prog_.symbols.Intern(Cur().text);
    Next();
    def->params = ParseParameters();
    def->body = std::make_unique<Block>();
    def->body->parent = &block;
    def->body->file = block.file;
    def->scope = &block;
    const bool wasTop = atTop_;
    atTop_ = false;
    ParseStatement(*def->body, false);
    atTop_ = wasTop;
    block.modules.push_back(std::move(def));
  }

  void ParseFunctionDef(Block& block) {
    auto def = std::make_unique<FunctionDef>();
    def->loc = Here();
    Next();
    def->name = prog_.symbols.Intern(Cur().text);
    Next();
    def->params = ParseParameters();
    Expect(Tok::kAssign, "'=' after the function's parameters");
    def->body = ParseExpr();
    if (Cur().kind != Tok::kSemicolon) Fail("expected ';' after the function definition");
    Next();
    def->scope = &block;
    block.functions.push_back(std::move(def));
  }

  static bool IsModuleId(Tok k) {
    return k == Tok::kIdent || k == Tok::kFor || k == Tok::kLet || k == Tok::kAssert ||
           k == Tok::kEcho || k == Tok::kEach;
  }

  Sym KeywordSym(const Token& t) {
    switch (t.kind) {
      case Tok::kFor:
        return prog_.symbols.Intern("for");
      case Tok::kLet:
        return prog_.symbols.Intern("let");
      case Tok::kAssert:
        return prog_.symbols.Intern("assert");
      case Tok::kEcho:
        return prog_.symbols.Intern("echo");
      case Tok::kEach:
        return prog_.symbols.Intern("each");
      default:
        return prog_.symbols.Intern(t.text);
    }
  }

  // module_instantiation; null for a '*'-disabled one.
  StatementPtr ParseInstantiation() {
    DepthGuard guard(*this, stmtDepth_);
    switch (Cur().kind) {
      case Tok::kBang: {
        Next();
        auto s = ParseInstantiation();
        if (s) s->root = true;
        return s;
      }
      case Tok::kHash: {
        Next();
        auto s = ParseInstantiation();
        if (s) s->highlight = true;
        return s;
      }
      case Tok::kPercent: {
        Next();
        auto s = ParseInstantiation();
        if (s) s->background = true;
        return s;
      }
      case Tok::kStar: {
        Next();
        ParseInstantiation();
        return nullptr;
      }
      case Tok::kIf:
        return ParseIf();
      default:
        break;
    }
    if (!IsModuleId(Cur().kind)) Fail("expected a statement");
    auto s = std::make_unique<Statement>();
    s->loc = Here();
    s->name = KeywordSym(Cur());
    Next();
    if (Cur().kind != Tok::kLParen) {
      Fail("expected '(' after module name '" + prog_.symbols.Name(s->name) + "'");
    }
    s->args = ParseArguments();
    s->body = std::make_unique<Block>();
    s->body->file = streams_.back().file;
    ParseChildStatement(*s->body);
    return s;
  }

  StatementPtr ParseIf() {
    auto s = std::make_unique<Statement>();
    s->kind = Statement::Kind::kIf;
    s->loc = Here();
    s->name = prog_.symbols.Intern("if");
    Next();
    Expect(Tok::kLParen, "'(' after 'if'");
    s->cond = ParseExpr();
    Expect(Tok::kRParen, "')' after the condition");
    s->body = std::make_unique<Block>();
    s->body->file = streams_.back().file;
    ParseChildStatement(*s->body);
    if (Cur().kind == Tok::kElse) {
      Next();
      s->elseBody = std::make_unique<Block>();
      s->elseBody->file = streams_.back().file;
      ParseChildStatement(*s->elseBody);
    }
    return s;
  }

  void ParseChildStatement(Block& block) {
    switch (Cur().kind) {
      case Tok::kSemicolon:
        Next();
        return;
      case Tok::kLBrace:
        Next();
        while (Cur().kind != Tok::kRBrace) {
          if (Cur().kind == Tok::kEnd) Fail("expected '}'");
          if (Cur().kind == Tok::kIdent && PeekTok().kind == Tok::kAssign) {
            ParseAssignment(block);
          } else if (Cur().kind == Tok::kInclude) {
            Include(block, false);
          } else {
            ParseChildStatement(block);
          }
        }
        Next();
        return;
      default: {
        auto inst = ParseInstantiation();
        if (inst) block.statements.push_back(std::move(inst));
      }
    }
  }

  // ---- include / use ---------------------------------------------------------------

  std::string CurrentDirectory() const { return prog_.files[streams_.back().file]->directory; }

  std::uint32_t AddFile(const std::string& path, std::string text) {
    auto file = std::make_unique<SourceFile>();
    file->path = path;
    const fs::path mainDir =
        fs::path(prog_.files[0]->directory.empty() ? "." : prog_.files[0]->directory);
    std::error_code ec;
    fs::path rel = fs::path(path).lexically_relative(mainDir);
    if (rel.empty()) {
      rel = fs::relative(fs::path(path), mainDir, ec);
    }
    file->display = rel.empty() ? path : rel.generic_string();
    file->directory = fs::path(path).parent_path().string();
    file->text = std::move(text);
    if (prog_.files.size() >= options_.maxFiles) {
      throw ParseFailure{
          MakeError(ErrorCode::kLimitExceeded, "more than " + std::to_string(options_.maxFiles) +
                                                   " files read through include<> and use<>")
              .At(prog_.ToFileLoc(Here()))};
    }
    prog_.files.push_back(std::move(file));
    return static_cast<std::uint32_t>(prog_.files.size() - 1);
  }

  void Include(Block& block, bool topLevel) {
    const std::string name = Cur().text;
    const Loc loc = Here();
    Next();
    std::string found = FindLibraryFile(name, CurrentDirectory(), options_.libraryPaths);
    if (!found.empty()) {
      const std::string canon = fs::weakly_canonical(found).string();
      for (const std::string& open : openFiles_) {
        if (open == canon) found.clear();
      }
    }
    std::string text;
    if (found.empty() || !ReadText(found, text)) {
      diag_.Warning("Can't find include file '" + name + "'.", prog_.ToFileLoc(loc));
      return;
    }
    const std::uint32_t index = AddFile(found, std::move(text));
    const bool wasTop = atTop_;
    atTop_ = topLevel;
    ParseFileInto(index, block);
    atTop_ = wasTop;
  }

  void Use() {
    const std::string name = Cur().text;
    const Loc loc = Here();
    Next();
    const std::string found = FindLibraryFile(name, CurrentDirectory(), options_.libraryPaths);
    std::string text;
    if (found.empty() || !ReadText(found, text)) {
      diag_.Warning("Can't open library '" + name + "'.", prog_.ToFileLoc(loc));
      return;
    }
    const std::string canon = fs::weakly_canonical(found).string();
    const std::uint32_t owner = programFile_;
    for (std::uint32_t i = 0; i < prog_.files.size(); ++i) {
      SourceFile& f = *prog_.files[i];
      if (f.top && !f.path.empty() && fs::weakly_canonical(f.path).string() == canon) {
        if (i != owner) prog_.files[owner]->uses.push_back(i);
        return;
      }
    }
    const std::uint32_t index = AddFile(found, std::move(text));
    prog_.files[index]->top = std::make_unique<Block>();
    prog_.files[index]->top->file = index;
    prog_.files[owner]->uses.push_back(index);
    // A used file is parsed as a program of its own once the file that uses it is done,
    // as OpenSCAD does.
    pendingUses_.push_back(index);
  }

 public:
  void ParsePendingUses() {
    for (std::size_t i = 0; i < pendingUses_.size(); ++i) {
      const std::uint32_t index = pendingUses_[i];
      atTop_ = true;
      programFile_ = index;
      ParseFileInto(index, *prog_.files[index]->top);
    }
  }

 private:
  // ---- expressions -----------------------------------------------------------------

  ExprPtr Make(ExprKind k, const Loc& loc) {
    auto e = std::make_unique<Expr>();
    e->kind = k;
    e->loc = loc;
    return e;
  }

  std::vector<Binding> ParseArguments() {
    Expect(Tok::kLParen, "'('");
    std::vector<Binding> args;
    while (Cur().kind != Tok::kRParen) {
      Binding b;
      b.loc = Here();
      if (Cur().kind == Tok::kIdent && PeekTok().kind == Tok::kAssign) {
        b.name = prog_.symbols.Intern(Cur().text);
        Next();
        Next();
      }
      b.expr = ParseExpr();
      args.push_back(std::move(b));
      if (Cur().kind == Tok::kComma) {
        Next();
      } else if (Cur().kind != Tok::kRParen) {
        Fail("expected ',' or ')' in arguments");
      }
    }
    Next();
    return args;
  }

  ExprPtr ParseExpr() {
    DepthGuard guard(*this, exprDepth_);
    const Loc loc = Here();
    switch (Cur().kind) {
      case Tok::kFunction: {
        Next();
        auto e = Make(ExprKind::kFunctionLit, loc);
        e->bindings = ParseParameters();
        e->kids.push_back(ParseExpr());
        return e;
      }
      case Tok::kLet: {
        Next();
        auto e = Make(ExprKind::kLet, loc);
        e->bindings = ParseArguments();
        e->kids.push_back(ParseExpr());
        return e;
      }
      case Tok::kAssert:
      case Tok::kEcho: {
        auto e = Make(Cur().kind == Tok::kAssert ? ExprKind::kAssert : ExprKind::kEcho, loc);
        Next();
        e->bindings = ParseArguments();
        if (StartsExpr(Cur().kind)) e->kids.push_back(ParseExpr());
        return e;
      }
      default:
        break;
    }
    ExprPtr c = ParseBinary(0);
    if (Cur().kind == Tok::kQuestion) {
      Next();
      auto e = Make(ExprKind::kTernary, loc);
      e->kids.push_back(std::move(c));
      e->kids.push_back(ParseExpr());
      Expect(Tok::kColon, "':' in '? :'");
      e->kids.push_back(ParseExpr());
      return e;
    }
    return c;
  }

  static bool StartsExpr(Tok k) {
    switch (k) {
      case Tok::kNumber:
      case Tok::kString:
      case Tok::kIdent:
      case Tok::kTrue:
      case Tok::kFalse:
      case Tok::kUndef:
      case Tok::kLParen:
      case Tok::kLBracket:
      case Tok::kMinus:
      case Tok::kPlus:
      case Tok::kBang:
      case Tok::kTilde:
      case Tok::kFunction:
      case Tok::kLet:
      case Tok::kAssert:
      case Tok::kEcho:
        return true;
      default:
        return false;
    }
  }

  // Binary levels, loosest first: || && (== !=) (< <= > >=) | & (<< >>) (+ -) (* / %).
  struct BinInfo {
    int level;
    ExprKind kind;
    BinaryOp op;
  };
  static bool BinaryOf(Tok k, BinInfo& out) {
    switch (k) {
      case Tok::kOr:
        out = {0, ExprKind::kOr, BinaryOp::kAdd};
        return true;
      case Tok::kAnd:
        out = {1, ExprKind::kAnd, BinaryOp::kAdd};
        return true;
      case Tok::kEq:
        out = {2, ExprKind::kBinary, BinaryOp::kEqual};
        return true;
      case Tok::kNe:
        out = {2, ExprKind::kBinary, BinaryOp::kNotEqual};
        return true;
      case Tok::kLess:
        out = {3, ExprKind::kBinary, BinaryOp::kLess};
        return true;
      case Tok::kLe:
        out = {3, ExprKind::kBinary, BinaryOp::kLessEqual};
        return true;
      case Tok::kGreater:
        out = {3, ExprKind::kBinary, BinaryOp::kGreater};
        return true;
      case Tok::kGe:
        out = {3, ExprKind::kBinary, BinaryOp::kGreaterEqual};
        return true;
      case Tok::kPipe:
        out = {4, ExprKind::kBinary, BinaryOp::kBitOr};
        return true;
      case Tok::kAmp:
        out = {5, ExprKind::kBinary, BinaryOp::kBitAnd};
        return true;
      case Tok::kShl:
        out = {6, ExprKind::kBinary, BinaryOp::kShiftLeft};
        return true;
      case Tok::kShr:
        out = {6, ExprKind::kBinary, BinaryOp::kShiftRight};
        return true;
      case Tok::kPlus:
        out = {7, ExprKind::kBinary, BinaryOp::kAdd};
        return true;
      case Tok::kMinus:
        out = {7, ExprKind::kBinary, BinaryOp::kSub};
        return true;
      case Tok::kStar:
        out = {8, ExprKind::kBinary, BinaryOp::kMul};
        return true;
      case Tok::kSlash:
        out = {8, ExprKind::kBinary, BinaryOp::kDiv};
        return true;
      case Tok::kPercent:
        out = {8, ExprKind::kBinary, BinaryOp::kMod};
        return true;
      default:
        return false;
    }
  }

  // All binary levels are left-associative: parse with precedence climbing, iteratively
  // per level so that long chains (a + b + c + ...) do not recurse.
  ExprPtr ParseBinary(int level) {
    if (level > 8) return ParseUnary();
    const Loc loc = Here();
    ExprPtr lhs = ParseBinary(level + 1);
    BinInfo info;
    while (BinaryOf(Cur().kind, info) && info.level == level) {
      Next();
      ExprPtr rhs = ParseBinary(level + 1);
      auto e = Make(info.kind, loc);
      e->op = static_cast<std::uint8_t>(info.op);
      e->kids.push_back(std::move(lhs));
      e->kids.push_back(std::move(rhs));
      lhs = std::move(e);
    }
    return lhs;
  }

  ExprPtr ParseUnary() {
    const Loc loc = Here();
    switch (Cur().kind) {
      case Tok::kPlus: {
        DepthGuard guard(*this, exprDepth_);
        Next();
        return ParseUnary();
      }
      case Tok::kMinus: {
        DepthGuard guard(*this, exprDepth_);
        Next();
        ExprPtr operand = ParseUnary();
        if (operand->kind == ExprKind::kLiteral && operand->value.IsNumber()) {
          operand->value = Value::Number(-operand->value.AsNumber());
          operand->loc = loc;
          return operand;
        }
        auto e = Make(ExprKind::kUnary, loc);
        e->op = static_cast<std::uint8_t>(UnaryOp::kNegate);
        e->kids.push_back(std::move(operand));
        return e;
      }
      case Tok::kBang:
      case Tok::kTilde: {
        DepthGuard guard(*this, exprDepth_);
        const UnaryOp op = Cur().kind == Tok::kBang ? UnaryOp::kNot : UnaryOp::kBitNot;
        Next();
        auto e = Make(ExprKind::kUnary, loc);
        e->op = static_cast<std::uint8_t>(op);
        e->kids.push_back(ParseUnary());
        return e;
      }
      default:
        break;
    }
    ExprPtr base = ParseCall();
    if (Cur().kind == Tok::kCaret) {
      Next();
      DepthGuard guard(*this, exprDepth_);
      auto e = Make(ExprKind::kBinary, loc);
      e->op = static_cast<std::uint8_t>(BinaryOp::kPow);
      e->kids.push_back(std::move(base));
      e->kids.push_back(ParseUnary());
      return e;
    }
    return base;
  }

  ExprPtr ParseCall() {
    const Loc loc = Here();
    ExprPtr e = ParsePrimary();
    for (;;) {
      if (Cur().kind == Tok::kLParen) {
        auto c = Make(ExprKind::kCall, loc);
        c->kids.push_back(std::move(e));
        c->bindings = ParseArguments();
        e = std::move(c);
      } else if (Cur().kind == Tok::kLBracket) {
        Next();
        auto c = Make(ExprKind::kIndex, loc);
        c->kids.push_back(std::move(e));
        c->kids.push_back(ParseExpr());
        Expect(Tok::kRBracket, "']' after the index");
        e = std::move(c);
      } else if (Cur().kind == Tok::kDot) {
        Next();
        if (Cur().kind != Tok::kIdent) Fail("expected a member name after '.'");
        auto c = Make(ExprKind::kMember, loc);
        c->sym = prog_.symbols.Intern(Cur().text);
        Next();
        c->kids.push_back(std::move(e));
        e = std::move(c);
      } else {
        return e;
      }
    }
  }

  ExprPtr Literal(Value v, const Loc& loc) {
    auto e = Make(ExprKind::kLiteral, loc);
    e->value = std::move(v);
    return e;
  }

  ExprPtr ParsePrimary() {
    const Loc loc = Here();
    const Token& t = Cur();
    switch (t.kind) {
      case Tok::kTrue:
        Next();
        return Literal(Value::Bool(true), loc);
      case Tok::kFalse:
        Next();
        return Literal(Value::Bool(false), loc);
      case Tok::kUndef:
        Next();
        return Literal(Value(), loc);
      case Tok::kNumber: {
        const double d = t.number;
        Next();
        return Literal(Value::Number(d), loc);
      }
      case Tok::kString: {
        Value v = Value::String(t.text);
        Next();
        return Literal(std::move(v), loc);
      }
      case Tok::kIdent: {
        auto e = Make(ExprKind::kVariable, loc);
        e->sym = prog_.symbols.Intern(t.text);
        Next();
        return e;
      }
      case Tok::kLParen: {
        Next();
        ExprPtr e = ParseExpr();
        Expect(Tok::kRParen, "')'");
        return e;
      }
      case Tok::kLBracket:
        return ParseBracket();
      default:
        Fail("expected an expression");
    }
  }

  static bool StartsComprehension(Tok k) {
    return k == Tok::kFor || k == Tok::kIf || k == Tok::kEach || k == Tok::kLet;
  }

  ExprPtr ParseBracket() {
    const Loc loc = Here();
    Next();  // [
    auto v = Make(ExprKind::kVector, loc);
    if (Cur().kind == Tok::kRBracket) {
      Next();
      return v;
    }
    // A range [a : b] or [a : s : b], or the first vector element.
    ExprPtr first = ParseElement();
    if (Cur().kind == Tok::kColon && !IsComprehension(*first)) {
      Next();
      auto r = Make(ExprKind::kRange, loc);
      r->kids.push_back(std::move(first));
      r->kids.push_back(ParseExpr());
      if (Cur().kind == Tok::kColon) {
        Next();
        r->kids.push_back(ParseExpr());
      }
      Expect(Tok::kRBracket, "']' after the range");
      return r;
    }
    v->kids.push_back(std::move(first));
    while (Cur().kind == Tok::kComma) {
      Next();
      if (Cur().kind == Tok::kRBracket) break;
      v->kids.push_back(ParseElement());
    }
    Expect(Tok::kRBracket, "',' or ']' in vector");
    for (const ExprPtr& k : v->kids) v->hasComprehension |= IsComprehension(*k);
    return v;
  }

  static bool IsComprehension(const Expr& e) {
    return e.kind == ExprKind::kLcFor || e.kind == ExprKind::kLcForC || e.kind == ExprKind::kLcIf ||
           e.kind == ExprKind::kLcEach || e.kind == ExprKind::kLcLet;
  }

  // vector_element: a comprehension element (optionally parenthesized) or an expression.
  ExprPtr ParseElement() {
    if (Cur().kind == Tok::kLParen && StartsComprehension(PeekTok().kind) &&
        !(PeekTok().kind == Tok::kLet)) {
      Next();
      ExprPtr e = ParseComprehension();
      Expect(Tok::kRParen, "')'");
      return e;
    }
    if (Cur().kind == Tok::kLet) {
      // `let (...) element`: a comprehension let when its body is a comprehension element,
      // else the let expression.
      const Loc loc = Here();
      Next();
      std::vector<Binding> b = ParseArguments();
      ExprPtr body;
      bool lc = false;
      if (StartsComprehension(Cur().kind) ||
          (Cur().kind == Tok::kLParen && StartsComprehension(PeekTok().kind))) {
        body = ParseElement();
        lc = IsComprehension(*body);
      } else {
        body = ParseExpr();
      }
      auto e = Make(lc ? ExprKind::kLcLet : ExprKind::kLet, loc);
      e->bindings = std::move(b);
      e->kids.push_back(std::move(body));
      if (!lc) return ContinueExpr(std::move(e));
      return e;
    }
    if (StartsComprehension(Cur().kind)) return ParseComprehension();
    return ParseExpr();
  }

  // A let expression parsed as an element may be followed by nothing else (its body took
  // the rest of the expression already).
  ExprPtr ContinueExpr(ExprPtr e) { return e; }

  ExprPtr ParseComprehension() {
    DepthGuard guard(*this, exprDepth_);
    const Loc loc = Here();
    switch (Cur().kind) {
      case Tok::kEach: {
        Next();
        auto e = Make(ExprKind::kLcEach, loc);
        e->kids.push_back(ParseElement());
        return e;
      }
      case Tok::kFor: {
        Next();
        Expect(Tok::kLParen, "'(' after 'for'");
        std::vector<Binding> init = ParseBindingsUntil();
        if (Cur().kind == Tok::kSemicolon) {
          Next();
          auto e = Make(ExprKind::kLcForC, loc);
          e->bindings = std::move(init);
          ExprPtr cond = ParseExpr();
          Expect(Tok::kSemicolon, "';' in C-style for");
          e->bindings2 = ParseBindingsUntil();
          Expect(Tok::kRParen, "')'");
          ExprPtr body = ParseElement();
          e->kids.push_back(std::move(body));
          e->kids.push_back(std::move(cond));
          return e;
        }
        Expect(Tok::kRParen, "')'");
        auto e = Make(ExprKind::kLcFor, loc);
        e->bindings = std::move(init);
        e->kids.push_back(ParseElement());
        return e;
      }
      case Tok::kIf: {
        Next();
        Expect(Tok::kLParen, "'(' after 'if'");
        ExprPtr cond = ParseExpr();
        Expect(Tok::kRParen, "')'");
        auto e = Make(ExprKind::kLcIf, loc);
        e->kids.push_back(ParseElement());
        e->kids.push_back(std::move(cond));
        if (Cur().kind == Tok::kElse) {
          Next();
          e->kids.push_back(ParseElement());
        }
        return e;
      }
      case Tok::kLet: {
        Next();
        auto e = Make(ExprKind::kLcLet, loc);
        e->bindings = ParseArguments();
        e->kids.push_back(ParseElement());
        return e;
      }
      default:
        Fail("expected a list comprehension element");
    }
  }

  // Arguments up to ')' or ';' (for the C-style for's parts).
  std::vector<Binding> ParseBindingsUntil() {
    std::vector<Binding> out;
    while (Cur().kind != Tok::kRParen && Cur().kind != Tok::kSemicolon) {
      Binding b;
      b.loc = Here();
      if (Cur().kind == Tok::kIdent && PeekTok().kind == Tok::kAssign) {
        b.name = prog_.symbols.Intern(Cur().text);
        Next();
        Next();
      }
      b.expr = ParseExpr();
      out.push_back(std::move(b));
      if (Cur().kind == Tok::kComma) {
        Next();
      } else if (Cur().kind != Tok::kRParen && Cur().kind != Tok::kSemicolon) {
        Fail("expected ',' or ')'");
      }
    }
    return out;
  }

  Program& prog_;
  const ParseOptions& options_;
  Diagnostics& diag_;
  std::vector<Stream> streams_;
  std::vector<std::string> openFiles_;
  // Only AddressSanitizer builds need a stack budget besides the nesting limit: their frames
  // are several times larger (10,000 levels take about 160 MiB), and ASan cannot unwind an
  // exception thrown from more than 64 MiB deep without false reports
  // (google/sanitizers#189), so they stop nesting at 48 MiB.
#if defined(__SANITIZE_ADDRESS__)
  static constexpr std::size_t kStackBudget = std::size_t{48} << 20;
#else
  static constexpr std::size_t kStackBudget = SIZE_MAX;
#endif
  std::uintptr_t stackBase_ = 0;
  std::size_t stmtDepth_ = 0;
  std::size_t exprDepth_ = 0;
  bool defining_ = false;
  std::vector<std::uint32_t> pendingUses_;
  std::uint32_t programFile_ = 0;  ///< the file whose top level is being parsed
  bool atTop_ = true;

  friend struct DepthGuard;
};

}  // namespace

Result<std::unique_ptr<Program>> ParseProgram(const std::string& text, const std::string& path,
                                              const std::string& display,
                                              const ParseOptions& options, Diagnostics& diag) {
  auto program = std::make_unique<Program>();
  auto main = std::make_unique<SourceFile>();
  main->path = path;
  main->display = display;
  main->directory = fs::path(path).parent_path().string();
  main->text = text;
  main->top = std::make_unique<Block>();
  program->files.push_back(std::move(main));
  Parser parser(*program, options, diag);
  try {
    parser.ParseFileInto(0, *program->files[0]->top);
    for (const std::string& d : options.defines) parser.ParseDefine(d, *program->files[0]->top);
    parser.ParsePendingUses();
  } catch (ParseFailure& f) {
    return std::move(f.error);
  }
  return program;
}

}  // namespace coons::io::scad
