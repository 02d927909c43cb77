// Expressions printed as OpenSCAD prints them in messages (assert's "Assertion '...'
// failed", parameter traces): binary and ternary operators fully parenthesized.
#include <string>

#include "ast.h"

namespace coons::io::scad {
namespace {

void Print(const Expr& e, const SymbolTable& st, std::string& out);

void PrintBindings(const std::vector<Binding>& bs, const SymbolTable& st, std::string& out) {
  bool first = true;
  for (const Binding& b : bs) {
    if (!first) out += ", ";
    first = false;
    if (b.name != kNoSym) {
      out += st.Name(b.name);
      if (b.expr) out += " = ";
    }
    if (b.expr) Print(*b.expr, st, out);
  }
}

void Print(const Expr& e, const SymbolTable& st, std::string& out) {
  switch (e.kind) {
    case ExprKind::kLiteral:
      out += e.value.ToEchoString();
      return;
    case ExprKind::kVariable:
      out += st.Name(e.sym);
      return;
    case ExprKind::kRange:
      out += "[";
      Print(*e.kids[0], st, out);
      out += " : ";
      Print(*e.kids[1], st, out);
      if (e.kids.size() > 2) {
        out += " : ";
        Print(*e.kids[2], st, out);
      }
      out += "]";
      return;
    case ExprKind::kVector: {
      out += "[";
      for (std::size_t i = 0; i < e.kids.size(); ++i) {
        if (i) out += ", ";
        Print(*e.kids[i], st, out);
      }
      out += "]";
      return;
    }
    case ExprKind::kBinary:
    case ExprKind::kAnd:
    case ExprKind::kOr:
      out += "(";
      Print(*e.kids[0], st, out);
      out += " ";
      out += e.kind == ExprKind::kAnd  ? "&&"
             : e.kind == ExprKind::kOr ? "||"
                                       : ToString(static_cast<BinaryOp>(e.op));
      out += " ";
      Print(*e.kids[1], st, out);
      out += ")";
      return;
    case ExprKind::kUnary:
      out += "(";
      out += ToString(static_cast<UnaryOp>(e.op));
      Print(*e.kids[0], st, out);
      out += ")";
      return;
    case ExprKind::kTernary:
      out += "(";
      Print(*e.kids[0], st, out);
      out += " ? ";
      Print(*e.kids[1], st, out);
      out += " : ";
      Print(*e.kids[2], st, out);
      out += ")";
      return;
    case ExprKind::kCall:
      Print(*e.kids[0], st, out);
      out += "(";
      PrintBindings(e.bindings, st, out);
      out += ")";
      return;
    case ExprKind::kIndex:
      Print(*e.kids[0], st, out);
      out += "[";
      Print(*e.kids[1], st, out);
      out += "]";
      return;
    case ExprKind::kMember:
      Print(*e.kids[0], st, out);
      out += ".";
      out += st.Name(e.sym);
      return;
    case ExprKind::kLet:
    case ExprKind::kAssert:
    case ExprKind::kEcho:
      out += e.kind == ExprKind::kLet ? "let(" : e.kind == ExprKind::kAssert ? "assert(" : "echo(";
      PrintBindings(e.bindings, st, out);
      out += ")";
      if (!e.kids.empty()) {
        out += " ";
        Print(*e.kids[0], st, out);
      }
      return;
    case ExprKind::kFunctionLit:
      out += "function(";
      PrintBindings(e.bindings, st, out);
      out += ") ";
      Print(*e.kids[0], st, out);
      return;
    case ExprKind::kLcFor:
      out += "for(";
      PrintBindings(e.bindings, st, out);
      out += ") ";
      Print(*e.kids[0], st, out);
      return;
    case ExprKind::kLcForC:
      out += "for(";
      PrintBindings(e.bindings, st, out);
      out += "; ";
      Print(*e.kids[1], st, out);
      out += "; ";
      PrintBindings(e.bindings2, st, out);
      out += ") ";
      Print(*e.kids[0], st, out);
      return;
    case ExprKind::kLcIf:
      out += "if(";
      Print(*e.kids[1], st, out);
      out += ") (";
      Print(*e.kids[0], st, out);
      out += ")";
      if (e.kids.size() > 2) {
        out += " else (";
        Print(*e.kids[2], st, out);
        out += ")";
      }
      return;
    case ExprKind::kLcEach:
      out += "each (";
      Print(*e.kids[0], st, out);
      out += ")";
      return;
    case ExprKind::kLcLet:
      out += "let(";
      PrintBindings(e.bindings, st, out);
      out += ") (";
      Print(*e.kids[0], st, out);
      out += ")";
      return;
  }
}

}  // namespace

namespace {
void TakeExprs(std::vector<ExprPtr>& from, std::vector<ExprPtr>& to) {
  for (ExprPtr& e : from) {
    if (e) to.push_back(std::move(e));
  }
  from.clear();
}
void TakeBindings(std::vector<Binding>& from, std::vector<ExprPtr>& to) {
  for (Binding& b : from) {
    if (b.expr) to.push_back(std::move(b.expr));
  }
}
}  // namespace

Expr::~Expr() {
  if (kids.empty() && bindings.empty() && bindings2.empty()) return;
  std::vector<ExprPtr> work;
  TakeExprs(kids, work);
  TakeBindings(bindings, work);
  TakeBindings(bindings2, work);
  while (!work.empty()) {
    ExprPtr e = std::move(work.back());
    work.pop_back();
    TakeExprs(e->kids, work);
    TakeBindings(e->bindings, work);
    TakeBindings(e->bindings2, work);
  }
}

Block::~Block() {
  std::vector<std::unique_ptr<Block>> work;
  auto takeFrom = [&work](Block& b) {
    for (StatementPtr& s : b.statements) {
      if (!s) continue;
      if (s->body) work.push_back(std::move(s->body));
      if (s->elseBody) work.push_back(std::move(s->elseBody));
    }
    for (auto& m : b.modules) {
      if (m && m->body) work.push_back(std::move(m->body));
    }
  };
  takeFrom(*this);
  while (!work.empty()) {
    std::unique_ptr<Block> b = std::move(work.back());
    work.pop_back();
    takeFrom(*b);
  }
}

std::string ExprToString(const Expr& e, const SymbolTable& symbols) {
  std::string out;
  Print(e, symbols, out);
  return out;
}

}  // namespace coons::io::scad
