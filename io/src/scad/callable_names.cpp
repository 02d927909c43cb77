// Which names a call may find a user function under (see MaybeFunctionNames).

#include <vector>

#include "evaluator_impl.h"

namespace coons::io::scad {

std::vector<char> MaybeFunctionNames(const Program& program) {
  const SymbolTable& symbols = program.symbols;
  std::vector<char> maybe(symbols.size(), 0);
  auto mark = [&](Sym s, char kind = kVariableName) {
    if (s != kNoSym && s < maybe.size()) maybe[s] |= kind;
  };
  for (Sym s = 0; s < symbols.size(); ++s)
    if (symbols.IsSpecial(s)) mark(s);
  // Explicit stacks: the syntax tree may nest deeper than a recursive walk could go.
  std::vector<const Block*> blocks;
  std::vector<const Expr*> exprs;
  auto bindings = [&](const std::vector<Binding>& list) {
    for (const Binding& b : list) {
      mark(b.name);
      if (b.expr) exprs.push_back(b.expr.get());
    }
  };
  for (const auto& file : program.files)
    if (file && file->top) blocks.push_back(file->top.get());
  while (!blocks.empty() || !exprs.empty()) {
    if (!exprs.empty()) {
      const Expr* e = exprs.back();
      exprs.pop_back();
      for (const ExprPtr& k : e->kids)
        if (k) exprs.push_back(k.get());
      bindings(e->bindings);
      bindings(e->bindings2);
      continue;
    }
    const Block* b = blocks.back();
    blocks.pop_back();
    for (const Assignment& a : b->assignments) {
      mark(a.name);
      if (a.expr) exprs.push_back(a.expr.get());
    }
    for (const StatementPtr& s : b->statements) {
      bindings(s->args);
      if (s->cond) exprs.push_back(s->cond.get());
      if (s->body) blocks.push_back(s->body.get());
      if (s->elseBody) blocks.push_back(s->elseBody.get());
    }
    for (const auto& m : b->modules) {
      bindings(m->params);
      if (m->body) blocks.push_back(m->body.get());
    }
    for (const auto& f : b->functions) {
      mark(f->name, kFunctionName);
      bindings(f->params);
      if (f->body) exprs.push_back(f->body.get());
    }
  }
  return maybe;
}

}  // namespace coons::io::scad
