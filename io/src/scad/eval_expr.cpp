// Expressions: values, operators, calls of user and built-in functions (tail calls in a
// loop), let/assert/echo, function literals and list comprehensions.
#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "evaluator_impl.h"
#include "number_ops.h"

namespace coons::io::scad {

std::string Closure::ToString() const { return ExprToString(*literal, *symbols); }

std::string ToString(const Closure& f) { return f.ToString(); }

const Value* Evaluator::FindSpecial(Sym s, const Frame& f) const {
  for (const Frame* fr = &f; fr; fr = fr->dynParent) {
    if (const Value* v = fr->FindLocal(s)) return v;
  }
  return builtinFrame_->FindLocal(s);
}

const Value* Evaluator::FindVariable(Sym s, const Frame& f) const {
  for (const Frame* fr = &f; fr; fr = fr->lexParent.get()) {
    if (const Value* v = fr->FindLocal(s)) return v;
  }
  return nullptr;
}

const Value* Evaluator::LookupQuiet(Sym s, const Frame& f) const {
  if (Special(s)) return FindSpecial(s, f);
  for (const Frame* fr = &f; fr; fr = fr->lexParent.get()) {
    if (const Value* v = fr->FindLocal(s)) return v;
  }
  return nullptr;
}

Value Evaluator::Lookup(Sym s, const Frame& f, const Loc& loc) {
  if (Special(s)) {
    if (s == symDollarChildren_) {
      // $children belongs to the module whose body the expression is written in.
      for (const Frame* fr = &f; fr; fr = fr->lexParent.get()) {
        if (fr->children) {
          return Value::Number(static_cast<double>(fr->children->block->statements.size()));
        }
      }
      return Value::Number(0);
    }
    if (s == symParentModules_) {
      if (const Value* v = FindSpecial(s, f)) return *v;
      return Value::Number(0);
    }
    if (const Value* v = FindSpecial(s, f)) return *v;
  } else {
    for (const Frame* fr = &f; fr; fr = fr->lexParent.get()) {
      if (const Value* v = fr->FindLocal(s)) return *v;
    }
  }
  Warn("Ignoring unknown variable \"" + Name(s) + "\"", loc);
  return {};
}

namespace {

bool IsLc(const Expr& e) {
  switch (e.kind) {
    case ExprKind::kLcFor:
    case ExprKind::kLcForC:
    case ExprKind::kLcIf:
    case ExprKind::kLcEach:
    case ExprKind::kLcLet:
      return true;
    default:
      return false;
  }
}

// OpenSCAD converts a vector to echo text recursively and stops with this error when the
// stack runs out; Coons converts without recursion and stops at this depth instead, which no
// model written by hand reaches.
constexpr std::size_t kMaxEchoNesting = 10000;

// Whether `v` nests vectors deeper than kMaxEchoNesting (explicit stack: values may nest
// deeper than the C++ stack allows). Stops after kMaxStringBytes elements, as many as the
// echo text may have bytes, so shared subvectors cannot make it exponential.
bool NestsTooDeep(const Value& v) {
  if (!v.IsVector()) return false;
  std::vector<std::pair<const Value::Vector*, std::size_t>> stack{{&v.AsVector(), 0}};
  std::size_t visited = 0;
  while (!stack.empty()) {
    auto& top = stack.back();
    if (top.second == top.first->size()) {
      stack.pop_back();
      continue;
    }
    const Value& item = (*top.first)[top.second++];
    if (++visited > kMaxStringBytes) return false;
    if (!item.IsVector()) continue;
    stack.emplace_back(&item.AsVector(), 0);
    if (stack.size() > kMaxEchoNesting) return true;
  }
  return false;
}

}  // namespace

Value Evaluator::EvalRange(const Expr& e, const FramePtr& f) {
  const Value b = Eval(*e.kids[0], f);
  const Value s = e.kids.size() > 2 ? Eval(*e.kids[1], f) : Value::Number(1.0);
  const Value en = Eval(*e.kids[e.kids.size() > 2 ? 2 : 1], f);
  if (!b.IsNumber() || !en.IsNumber()) {
    Warn("Unable to convert [" + b.ToEchoString() + ":...:" + en.ToEchoString() + "] to a range",
         e.loc);
    return {};
  }
  if (!s.IsNumber()) {
    Warn("Unable to convert [...:" + s.ToEchoString() + ":...] to a step value", e.loc);
    return {};
  }
  Range r{b.AsNumber(), s.AsNumber(), en.AsNumber()};
  if (r.step > 0 && r.begin > r.end) {
    Warn("begin is greater than the end, but step is positive", e.loc);
  } else if (r.step < 0 && r.begin < r.end) {
    Warn("begin is smaller than the end, but step is negative", e.loc);
  }
  return Value::FromRange(r);
}

Value Evaluator::EvalVector(const Expr& e, const FramePtr& f) {
  if (e.kids.empty()) return Value::Vec(Value::Vector{});
  Value::Vector out;
  out.reserve(e.kids.size());
  if (!e.hasComprehension && e.kind == ExprKind::kVector) {
    for (const ExprPtr& k : e.kids) out.push_back(Eval(*k, f));
    return Value::Vec(std::move(out));
  }
  for (const ExprPtr& k : e.kids) {
    if (IsLc(*k)) {
      AppendElement(*k, f, out);
    } else {
      out.push_back(Eval(*k, f));
    }
  }
  return Value::Vec(std::move(out));
}

Value Evaluator::EvalIndex(const Expr& e, const FramePtr& f) {
  // v[i] of a variable indexes the variable's value in place: no copy of the vector's
  // pointer (two atomic counts). Evaluating i cannot change a variable that exists.
  if (const Expr& base = *e.kids[0]; base.kind == ExprKind::kVariable && !Special(base.sym)) {
    if (const Value* v = FindVariable(base.sym, *f)) {
      const Value i = Eval(*e.kids[1], f);
      return Index(*v, i);
    }
  }
  const Value a = Eval(*e.kids[0], f);
  const Value i = Eval(*e.kids[1], f);
  return Index(a, i);
}

Value Evaluator::EvalBinary(const Expr& e, const FramePtr& f) {
  const Value a = Eval(*e.kids[0], f);
  const Value b = Eval(*e.kids[1], f);
  const BinaryOp op = static_cast<BinaryOp>(e.op);
  if (a.IsNumber() && b.IsNumber()) {
    Value v;
    if (ApplyNumbers(op, a.AsNumber(), b.AsNumber(), v)) return v;
  }
  return ApplyBinaryWarning(e, a, b);
}

// Out of EvalBinary: the OpResult and its warning text would make every arithmetic node pay
// for their stack space and clean-up.
Value Evaluator::ApplyBinaryWarning(const Expr& e, const Value& a, const Value& b) {
  OpResult r = ApplyBinary(static_cast<BinaryOp>(e.op), a, b);
  if (r.undefinedOperation) Warn(std::move(r.warning), e.loc);
  return std::move(r.value);
}

Value Evaluator::EvalUnary(const Expr& e, const FramePtr& f) {
  const Value a = Eval(*e.kids[0], f);
  const UnaryOp op = static_cast<UnaryOp>(e.op);
  OpResult r = ApplyUnary(op, a);
  if (r.undefinedOperation) Warn(std::move(r.warning), e.loc);
  return std::move(r.value);
}

Value Evaluator::EvalFunctionLiteral(const Expr& e, const FramePtr& f) {
  auto c = std::make_shared<Closure>();
  c->literal = &e;
  c->env = f;
  c->symbols = &prog_.symbols;
  if (!f->captured) {
    f->captured = true;
    closureEnvs_.push_back(f.get());
  }
  return Value::Function(std::move(c));
}

FramePtr Evaluator::EvalLetFrame(const Expr& e, const FramePtr& f) {
  FramePtr lf = NewFrame(f, f.get());
  EvalLetBindings(e.bindings, lf, lf, true);
  return lf;
}

Value Evaluator::EvalTail(const Expr& e, const FramePtr& f, TailCall* tail) {
  switch (e.kind) {
    case ExprKind::kLiteral:
      return e.value;
    case ExprKind::kVariable:
      return Lookup(e.sym, *f, e.loc);
    case ExprKind::kRange:
      return EvalRange(e, f);
    case ExprKind::kVector:
      return EvalVector(e, f);
    case ExprKind::kBinary:
      return EvalBinary(e, f);
    case ExprKind::kAnd:
      return Value::Bool(Eval(*e.kids[0], f).Truthy() && Eval(*e.kids[1], f).Truthy());
    case ExprKind::kOr:
      return Value::Bool(Eval(*e.kids[0], f).Truthy() || Eval(*e.kids[1], f).Truthy());
    case ExprKind::kUnary:
      return EvalUnary(e, f);
    case ExprKind::kTernary:
      return EvalTail(*e.kids[Eval(*e.kids[0], f).Truthy() ? 1 : 2], f, tail);
    case ExprKind::kCall:
      return EvalCall(e, f, tail);
    case ExprKind::kIndex:
      return EvalIndex(e, f);
    case ExprKind::kMember: {
      const Value a = Eval(*e.kids[0], f);
      return Member(a, Name(e.sym));
    }
    case ExprKind::kLet: {
      FramePtr lf = EvalLetFrame(e, f);
      return EvalTail(*e.kids[0], lf, tail);
    }
    case ExprKind::kAssert:
      CheckAssert(e.bindings, f, e.loc);
      if (e.kids.empty()) return {};
      return EvalTail(*e.kids[0], f, tail);
    case ExprKind::kEcho:
      sink_->Echo(EchoText(e.bindings, f));
      if (e.kids.empty()) return {};
      return EvalTail(*e.kids[0], f, tail);
    case ExprKind::kFunctionLit:
      return EvalFunctionLiteral(e, f);
    case ExprKind::kLcFor:
    case ExprKind::kLcForC:
    case ExprKind::kLcIf:
    case ExprKind::kLcEach:
    case ExprKind::kLcLet:
      return EvalVector(e, f);
  }
  return {};
}

void Evaluator::EvalLetBindings(const std::vector<Binding>& bindings, const FramePtr& target,
                                const FramePtr& evalIn, bool warnDuplicates) {
  for (const Binding& b : bindings) {
    if (b.name == kNoSym) {
      Warn("Assignment without variable name " + Eval(*b.expr, evalIn).ToEchoString(), b.loc);
      continue;
    }
    if (warnDuplicates && target->FindLocal(b.name)) {
      Warn("Ignoring duplicate variable assignment \"" + Name(b.name) +
               "\" = " + ExprToString(*b.expr, prog_.symbols),
           b.loc);
      continue;
    }
    Value v = Eval(*b.expr, evalIn);
    target->vars.emplace_back(b.name, std::move(v));
  }
}

std::string Evaluator::EchoText(const std::vector<Binding>& args, const FramePtr& f) {
  std::string text;
  bool first = true;
  for (const Binding& b : args) {
    if (!first) text += ", ";
    first = false;
    if (b.name != kNoSym) {
      text += Name(b.name);
      text += " = ";
    }
    const Value v = Eval(*b.expr, f);
    if (NestsTooDeep(v)) {
      // OpenSCAD's text, which its log prints without a place; stderr still gets one.
      EvalAbort abort{MakeError(ErrorCode::kLimitExceeded,
                                "Stack exhausted while trying to convert a vector to EchoString")
                          .At(prog_.ToFileLoc(b.loc)),
                      {}};
      abort.unlocatedInLog = true;
      throw abort;
    }
    std::optional<std::string> part = v.ToEchoString(kMaxStringBytes - text.size());
    if (!part)
      Abort(ErrorCode::kLimitExceeded,
            "echo text longer than " + std::to_string(kMaxStringBytes) + " bytes", b.loc);
    text += *part;
  }
  return text;
}

void Evaluator::CheckAssert(const std::vector<Binding>& args, const FramePtr& f, const Loc& loc) {
  static const std::string_view kParams[] = {"condition", "message"};
  const Expr* condExpr = nullptr;
  const Expr* msgExpr = nullptr;
  std::size_t positional = 0;
  for (const Binding& b : args) {
    const std::string_view n = b.name == kNoSym ? std::string_view() : Name(b.name);
    if (n.empty()) {
      if (positional == 0 && !condExpr)
        condExpr = b.expr.get();
      else if (!msgExpr)
        msgExpr = b.expr.get();
      ++positional;
    } else if (n == kParams[0]) {
      condExpr = b.expr.get();
    } else if (n == kParams[1]) {
      msgExpr = b.expr.get();
    }
  }
  const Value cond = condExpr ? Eval(*condExpr, f) : Value();
  if (cond.Truthy()) return;
  std::string msg = "Assertion";
  if (condExpr) msg += " '" + ExprToString(*condExpr, prog_.symbols) + "'";
  msg += " failed";
  if (msgExpr) msg += ": " + Eval(*msgExpr, f).ToEchoString();
  Abort(ErrorCode::kInvalidArgument, msg, loc);
}

std::vector<std::pair<Sym, Value>> Evaluator::EvalArgs(const std::vector<Binding>& args,
                                                       const FramePtr& f) {
  std::vector<std::pair<Sym, Value>> out;
  if (!userArgScratch_.empty()) {
    out = std::move(userArgScratch_.back());
    userArgScratch_.pop_back();
  }
  out.reserve(args.size());
  for (const Binding& b : args) out.emplace_back(b.name, Eval(*b.expr, f));
  return out;
}

void Evaluator::FillBuiltinArgs(const std::vector<Binding>& args, const FramePtr& f,
                                std::vector<Argument>& out) {
  out.resize(args.size());
  for (std::size_t i = 0; i < args.size(); ++i) {
    const Binding& b = args[i];
    Argument& a = out[i];
    if (b.name != kNoSym) {
      a.name.assign(Name(b.name));
    } else {
      a.name.clear();
    }
    a.value = Eval(*b.expr, f);
    SetLoc(a.loc, b.loc);
  }
}

std::vector<Argument> Evaluator::EvalBuiltinArgs(const std::vector<Binding>& args,
                                                 const FramePtr& f) {
  std::vector<Argument> out;
  out.reserve(args.size());
  for (const Binding& b : args) {
    Argument a;
    if (b.name != kNoSym) a.name = Name(b.name);
    a.value = Eval(*b.expr, f);
    a.loc = prog_.ToFileLoc(b.loc);
    out.push_back(std::move(a));
  }
  return out;
}

void Evaluator::BindParams(const std::vector<Binding>& params,
                           std::vector<std::pair<Sym, Value>>& args, const FramePtr& frame,
                           const Loc& loc, bool warnUnknown) {
  // The common call: positional arguments only, no more than the parameters.
  if (args.size() <= params.size() &&
      std::all_of(args.begin(), args.end(), [](const auto& a) { return a.first == kNoSym; })) {
    for (std::size_t p = 0; p < params.size(); ++p) {
      if (p < args.size()) {
        frame->vars.emplace_back(params[p].name, std::move(args[p].second));
      } else if (params[p].expr) {
        Value v = Eval(*params[p].expr, frame);
        frame->vars.emplace_back(params[p].name, std::move(v));
      } else {
        frame->vars.emplace_back(params[p].name, Value());
      }
    }
    return;
  }
  // Which argument sets each parameter: -1 none, else the argument index; positional ones
  // are remembered to tell "overrides positional" from "supplied more than once".
  constexpr std::size_t kSmall = 16;
  int setBy[kSmall];
  bool byName[kSmall];
  std::vector<int> setByBig;
  std::vector<char> byNameBig;
  int* set = setBy;
  bool* named = byName;
  if (params.size() > kSmall) {
    setByBig.assign(params.size(), -1);
    byNameBig.assign(params.size(), 0);
    set = setByBig.data();
    named = reinterpret_cast<bool*>(byNameBig.data());
  } else {
    std::fill(setBy, setBy + params.size(), -1);
    std::fill(byName, byName + params.size(), false);
  }
  std::size_t nextPositional = 0;
  bool tooMany = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const Sym n = args[i].first;
    if (n == kNoSym) {
      while (nextPositional < params.size() && set[nextPositional] >= 0) ++nextPositional;
      if (nextPositional < params.size()) {
        set[nextPositional] = static_cast<int>(i);
        ++nextPositional;
      } else {
        tooMany = true;
      }
      continue;
    }
    std::size_t p = 0;
    while (p < params.size() && params[p].name != n) ++p;
    if (p == params.size()) {
      if (Special(n)) {
        if (frame->FindLocal(n)) {
          Warn("argument \"" + Name(n) + "\" supplied more than once", loc);
        }
        frame->Set(n, args[i].second);
      } else {
        if (frame->FindLocal(n)) {
          Warn("argument \"" + Name(n) + "\" supplied more than once", loc);
        } else if (warnUnknown) {
          Warn("variable \"" + Name(n) + "\" not specified as parameter", loc);
        }
        frame->Set(n, args[i].second);
      }
      continue;
    }
    if (set[p] >= 0) {
      Warn(std::string("argument \"") + Name(n) +
               (named[p] ? "\" supplied more than once" : "\" overrides positional argument"),
           loc);
    }
    set[p] = static_cast<int>(i);
    named[p] = true;
  }
  if (tooMany && warnUnknown) Warn("Too many unnamed arguments supplied", loc);
  for (std::size_t p = 0; p < params.size(); ++p) {
    if (set[p] >= 0) {
      frame->vars.emplace_back(params[p].name, std::move(args[set[p]].second));
    } else if (params[p].expr) {
      Value v = Eval(*params[p].expr, frame);
      frame->vars.emplace_back(params[p].name, std::move(v));
    } else {
      frame->vars.emplace_back(params[p].name, Value());
    }
  }
}

void Evaluator::RecursionAbort(const char* kind, Sym name, const Loc& loc) {
  Abort(ErrorCode::kLimitExceeded,
        std::string("Recursion detected calling ") + kind + " '" + Name(name) + "'", loc);
}

Value Evaluator::CallUser(const FunctionDef* def, std::shared_ptr<const Closure> closure,
                          FramePtr env, std::vector<std::pair<Sym, Value>> args, Frame& caller,
                          const Loc& loc) {
  CheckStack("function", def ? def->name : kNoSym, loc);
  ++depth_;
  FramePtr frame = NewFrame(std::move(env), &caller);
  BindParams(def ? def->params : closure->literal->bindings, args, frame, loc, true);
  RecycleArgs(std::move(args));
  return RunUserBody(def, std::move(closure), std::move(frame), caller, loc);
}

// The call f(a, b) with positional arguments only, no more than the parameters: each
// argument is evaluated (in the caller's scope, which cannot see the new one) straight into
// its parameter's place, as BindParams would put it, then the defaults of the others; no
// argument list.
Value Evaluator::CallUserPositional(const FunctionDef* def, std::shared_ptr<const Closure> closure,
                                    FramePtr env, const Expr& call, const FramePtr& f) {
  const std::vector<Binding>& params = def ? def->params : closure->literal->bindings;
  const std::vector<Binding>& args = call.bindings;
  FramePtr frame = NewFrame(std::move(env), f.get());
  for (std::size_t i = 0; i < args.size(); ++i) {
    Value v = Eval(*args[i].expr, f);
    frame->vars.emplace_back(params[i].name, std::move(v));
  }
  CheckStack("function", def ? def->name : kNoSym, call.loc);
  ++depth_;
  for (std::size_t p = args.size(); p < params.size(); ++p) {
    if (params[p].expr) {
      Value v = Eval(*params[p].expr, frame);
      frame->vars.emplace_back(params[p].name, std::move(v));
    } else {
      frame->vars.emplace_back(params[p].name, Value());
    }
  }
  return RunUserBody(def, std::move(closure), std::move(frame), *f, call.loc);
}

// Evaluates the body of a call whose frame is bound (depth_ already counts it), then the tail
// calls it ends in, each in a new frame, as a loop.
Value Evaluator::RunUserBody(const FunctionDef* def, std::shared_ptr<const Closure> closure,
                             FramePtr frame, Frame& caller, const Loc& loc) {
  std::size_t iterations = 0;
  TailCall tc;
  // $-variables set between a tail call and its function's frame (let($x = 1) f(...)) stay
  // visible to the next iteration, as they would to a nested call.
  FramePtr carry;
  for (;;) {
    const Expr& body = def ? *def->body : *closure->literal->kids[0];
    tc.pending = false;
    Value v;
    try {
      v = EvalTail(body, frame, &tc);
    } catch (EvalAbort& a) {
      --depth_;
      a.traces.emplace_back("called by '" + (def ? Name(def->name) : std::string("function")) + "'",
                            loc);
      throw;
    }
    if (!tc.pending) {
      --depth_;
      return v;
    }
    if (++iterations >= options_.limits.maxTailCalls) {
      --depth_;
      EvalAbort a{MakeError(ErrorCode::kLimitExceeded,
                            "Recursion detected calling function '" +
                                (tc.def ? Name(tc.def->name) : std::string("function")) + "'")
                      .At(prog_.ToFileLoc(tc.loc)),
                  {}};
      a.traces.emplace_back("called by '" + (def ? Name(def->name) : std::string("function")) + "'",
                            tc.loc);
      throw a;
    }
    FramePtr nextCarry;
    for (const Frame* fr = tc.site.get(); fr && fr != &caller; fr = fr->dynParent) {
      for (const auto& [k, v] : fr->vars) {
        if (!Special(k)) continue;
        if (!nextCarry) nextCarry = NewFrame(nullptr, &caller);
        if (!nextCarry->FindLocal(k)) nextCarry->vars.emplace_back(k, v);
      }
    }
    tc.site.reset();
    frame.reset();
    carry = std::move(nextCarry);
    def = tc.def;
    closure = std::move(tc.closure);
    const std::vector<Binding>& params = def ? def->params : closure->literal->bindings;
    if (tc.frame) {
      // Bound by EvalCallGeneral: the first tc.bound parameters hold their arguments.
      frame = std::move(tc.frame);
      frame->dynParent = carry ? carry.get() : &caller;
      for (std::size_t p = tc.bound; p < params.size(); ++p) {
        if (params[p].expr) {
          Value dv = Eval(*params[p].expr, frame);
          frame->vars.emplace_back(params[p].name, std::move(dv));
        } else {
          frame->vars.emplace_back(params[p].name, Value());
        }
      }
      continue;
    }
    frame = NewFrame(std::move(tc.env), carry ? carry.get() : &caller);
    BindParams(params, tc.args, frame, loc, true);
    RecycleArgs(std::move(tc.args));
    tc.args = {};
  }
}

Evaluator::FoundFunction Evaluator::FindFunction(Sym name, const FramePtr& f, bool variables) {
  FoundFunction out;
  if (Special(name)) {
    if (const Value* v = FindSpecial(name, *f); v && v->IsFunction()) {
      out.closure = v->AsFunction();
      out.env = out.closure->env;
    }
    return out;
  }
  const Frame* lastBlock = nullptr;
  for (const Frame* fr = f.get(); fr; fr = fr->lexParent.get()) {
    if (const Value* v = variables ? fr->FindLocal(name) : nullptr; v && v->IsFunction()) {
      out.closure = v->AsFunction();
      out.env = out.closure->env;
      return out;
    }
    if (!fr->block) continue;
    lastBlock = fr;
    if ((out.def = FindLastNamed(fr->block->functions, name))) {
      out.env = FramePtr(const_cast<Frame*>(fr));
      return out;
    }
  }
  // Functions of use<>d files, visible from the file's top level.
  if (lastBlock) {
    for (std::uint32_t u : prog_.files[lastBlock->block->file]->uses) {
      if ((out.def = FindLastNamed(prog_.files[u]->top->functions, name))) {
        out.env = UsedFileFrame(u);
        return out;
      }
    }
  }
  return out;
}

Value Evaluator::ParentModule(const std::vector<Argument>& args, const Loc& loc) {
  double n = 0;
  if (!args.empty()) {
    if (!args[0].value.IsNumber()) return {};
    n = args[0].value.AsNumber();
  }
  if (n < 0 || !(n == std::floor(n))) {
    return {};
  }
  const std::size_t size = moduleStack_.size();
  if (n >= static_cast<double>(size)) {
    Warn("Parent module index (" + FormatNumber(n) +
             ") greater than the number of modules on the stack",
         loc);
    return {};
  }
  return Value::String(Name(moduleStack_[size - 1 - static_cast<std::size_t>(n)]));
}

Value Evaluator::CallBuiltinFunction(FunctionHandler handler, const Expr& e, const FramePtr& f) {
  const Sym name = e.kids[0]->sym;
  CheckStack("function", name, e.loc);
  // The slot of this call depth: its arguments' names and locations stay from the last call
  // at the depth, most often the same call site, and are rewritten only where they differ.
  if (argDepth_ == argSlots_.size()) argSlots_.emplace_back();
  ArgSlot& slot = argSlots_[argDepth_];  // a deque: stays put as deeper calls add slots
  struct Leave {
    std::size_t& depth;
    ~Leave() { --depth; }
  } leave{++argDepth_};
  const std::vector<Binding>& bindings = e.bindings;
  const std::size_t n = bindings.size();
  if (slot.args.size() != n) {
    slot.args.resize(n);
    slot.files.assign(n, kUnknownFile);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Binding& b = bindings[i];
    Argument& a = slot.args[i];
    if (b.name != kNoSym) {
      a.name.assign(Name(b.name));
    } else {
      a.name.clear();
    }
    a.value = Eval(*b.expr, f);
    if (slot.files[i] != b.loc.file) {
      a.loc.file.assign(prog_.files[b.loc.file]->display);
      slot.files[i] = b.loc.file;
    }
    a.loc.line = b.loc.line;
    a.loc.column = b.loc.column;
  }
  if (slot.locFile != e.loc.file) {
    slot.loc.file.assign(prog_.files[e.loc.file]->display);
    slot.locFile = e.loc.file;
  }
  slot.loc.line = e.loc.line;
  slot.loc.column = e.loc.column;
  FunctionCall call{Name(name), std::move(slot.loc), std::move(slot.args), *sink_, randomState_};
  // Unknown while the location is lent out (an exception would leave it moved from).
  const std::uint32_t locFile = std::exchange(slot.locFile, kUnknownFile);
  Result<Value> r = handler(call);
  slot.args = std::move(call.args);
  slot.loc = std::move(call.loc);
  slot.locFile = locFile;
  for (Argument& a : slot.args) a.value = Value();
  if (slot.files.size() != slot.args.size()) slot.files.assign(slot.args.size(), kUnknownFile);
  if (!r.ok()) throw EvalAbort{std::move(r).error().At(prog_.ToFileLoc(e.loc)), {}};
  return std::move(r).value();
}

Value Evaluator::CallNumberFunction(FunctionHandler handler, double (*fn)(double), const Expr& e,
                                    const FramePtr& f) {
  const Sym name = e.kids[0]->sym;
  CheckStack("function", name, e.loc);
  const Binding& b = e.bindings[0];
  Value v = Eval(*b.expr, f);
  if (v.IsNumber()) return Value::Number(fn(v.AsNumber()));
  std::vector<Argument> args = TakeArgs();
  args.resize(1);
  Argument& a = args[0];
  if (b.name != kNoSym) {
    a.name.assign(Name(b.name));
  } else {
    a.name.clear();
  }
  a.value = std::move(v);
  SetLoc(a.loc, b.loc);
  return FinishBuiltinCall(handler, e, std::move(args));
}

Value Evaluator::FinishBuiltinCall(FunctionHandler handler, const Expr& e,
                                   std::vector<Argument> args) {
  const Sym name = e.kids[0]->sym;
  FunctionCall call{Name(name), TakeLoc(e.loc), std::move(args), *sink_, randomState_};
  Result<Value> r = handler(call);
  ReturnArgs(std::move(call.args));
  ReturnLoc(std::move(call.loc));
  if (!r.ok()) throw EvalAbort{std::move(r).error().At(prog_.ToFileLoc(e.loc)), {}};
  return std::move(r).value();
}

Value Evaluator::EvalCallGeneral(const Expr& e, const FramePtr& f, TailCall* tail) {
  const Expr& callee = *e.kids[0];
  if (callee.kind == ExprKind::kVariable) {
    const Sym name = callee.sym;
    FoundFunction ff;
    if (name >= maybeFunction_.size()) {
      ff = FindFunction(name, f);
    } else if (const char kinds = maybeFunction_[name]) {
      ff = FindFunction(name, f, (kinds & kVariableName) != 0);
    }
    if (ff.def || ff.closure) {
      const std::vector<Binding>& params = ff.def ? ff.def->params : ff.closure->literal->bindings;
      if (PositionalOnly(e.bindings, params)) {
        if (!tail)
          return CallUserPositional(ff.def, std::move(ff.closure), std::move(ff.env), e, f);
        // A tail call's arguments go straight into its frame too; RunUserBody links the
        // frame to its dynamic parent and evaluates the defaults when the call runs.
        FramePtr frame = NewFrame(std::move(ff.env), nullptr);
        for (std::size_t i = 0; i < e.bindings.size(); ++i) {
          Value v = Eval(*e.bindings[i].expr, f);
          frame->vars.emplace_back(params[i].name, std::move(v));
        }
        tail->pending = true;
        tail->def = ff.def;
        tail->closure = std::move(ff.closure);
        tail->frame = std::move(frame);
        tail->bound = e.bindings.size();
        tail->loc = e.loc;
        tail->site = f;
        return {};
      }
      auto args = EvalArgs(e.bindings, f);
      if (tail) {
        tail->pending = true;
        tail->def = ff.def;
        tail->closure = std::move(ff.closure);
        tail->env = std::move(ff.env);
        tail->args = std::move(args);
        tail->loc = e.loc;
        tail->site = f;
        return {};
      }
      return CallUser(ff.def, std::move(ff.closure), std::move(ff.env), std::move(args), *f, e.loc);
    }
    if (name == symParentModule_) {
      return ParentModule(EvalBuiltinArgs(e.bindings, f), e.loc);
    }
    if (name == symIsUndef_ && e.bindings.size() == 1 && e.bindings[0].name == kNoSym &&
        e.bindings[0].expr->kind == ExprKind::kVariable) {
      // OpenSCAD's is_undef(x) asks whether x is defined without warning when it is not.
      return Value::Bool(LookupQuiet(e.bindings[0].expr->sym, *f) == nullptr ||
                         LookupQuiet(e.bindings[0].expr->sym, *f)->IsUndef());
    }
    if (name < builtinFunctions_.size() && builtinFunctions_[name]) {
      if (numberFunctions_[name] && e.bindings.size() == 1)
        return CallNumberFunction(builtinFunctions_[name], numberFunctions_[name], e, f);
      return CallBuiltinFunction(builtinFunctions_[name], e, f);
    }
    Warn("Ignoring unknown function '" + Name(name) + "'", e.loc);
    return {};
  }
  Value fv = Eval(callee, f);
  if (!fv.IsFunction()) {
    Warn(std::string("Can't call function on ") + fv.TypeName(), e.loc);
    return {};
  }
  auto args = EvalArgs(e.bindings, f);
  std::shared_ptr<const Closure> c = fv.AsFunction();
  if (tail) {
    tail->pending = true;
    tail->def = nullptr;
    tail->env = c->env;
    tail->closure = std::move(c);
    tail->args = std::move(args);
    tail->loc = e.loc;
    tail->site = f;
    return {};
  }
  FramePtr env = c->env;
  return CallUser(nullptr, std::move(c), std::move(env), std::move(args), *f, e.loc);
}

void Evaluator::ForBindings(const std::vector<Binding>& bindings, std::size_t i, const FramePtr& f,
                            const std::function<void(const FramePtr&)>& body) {
  if (i == bindings.size()) {
    body(f);
    return;
  }
  const Binding& b = bindings[i];
  const Value v = Eval(*b.expr, f);
  FramePtr frame = NewFrame(f, f.get());
  frame->vars.emplace_back(b.name, Value());
  ForEachValue(v, b.loc, [&](Value item) {
    if (frame.use_count() > 1) {
      // A closure captured the previous iteration's scope: give this one its own.
      frame = NewFrame(f, f.get());
      frame->vars.emplace_back(b.name, Value());
    }
    frame->vars[0].second = std::move(item);
    ForBindings(bindings, i + 1, frame, body);
  });
}

void Evaluator::AppendElement(const Expr& e, const FramePtr& f, Value::Vector& out) {
  const std::size_t maxList = options_.limits.maxListElements;
  auto push = [&](Value v) {
    if (out.size() >= maxList) {
      Abort(ErrorCode::kLimitExceeded,
            "list has more than " + std::to_string(maxList) + " elements", e.loc);
    }
    out.push_back(std::move(v));
  };
  switch (e.kind) {
    case ExprKind::kLcFor: {
      const Expr& body = *e.kids[0];
      const bool nested = IsLc(body);
      ForBindings(e.bindings, 0, f, [&](const FramePtr& inner) {
        if (nested) {
          AppendElement(body, inner, out);
        } else {
          push(Eval(body, inner));
        }
      });
      return;
    }
    case ExprKind::kLcForC: {
      FramePtr frame = NewFrame(f, f.get());
      EvalLetBindings(e.bindings, frame, frame, false);
      const Expr& body = *e.kids[0];
      const Expr& cond = *e.kids[1];
      std::size_t count = 0;
      while (Eval(cond, frame).Truthy()) {
        if (++count > options_.limits.maxForIterations) {
          Abort(ErrorCode::kLimitExceeded, "For loop counter exceeded limit", e.loc);
        }
        if (IsLc(body)) {
          AppendElement(body, frame, out);
        } else {
          push(Eval(body, frame));
        }
        // The updates run in order, each seeing the ones before it.
        FramePtr next = NewFrame(f, f.get());
        for (const auto& [k, v] : frame->vars) next->vars.emplace_back(k, v);
        for (const Binding& b : e.bindings2) {
          if (b.name == kNoSym) continue;
          next->Set(b.name, Eval(*b.expr, next));
        }
        frame = std::move(next);
      }
      return;
    }
    case ExprKind::kLcIf: {
      const bool c = Eval(*e.kids[1], f).Truthy();
      const Expr* branch = c ? e.kids[0].get() : (e.kids.size() > 2 ? e.kids[2].get() : nullptr);
      if (!branch) return;
      if (IsLc(*branch)) {
        AppendElement(*branch, f, out);
      } else {
        push(Eval(*branch, f));
      }
      return;
    }
    case ExprKind::kLcLet: {
      FramePtr lf = NewFrame(f, f.get());
      EvalLetBindings(e.bindings, lf, lf, true);
      const Expr& body = *e.kids[0];
      if (IsLc(body)) {
        AppendElement(body, lf, out);
      } else {
        push(Eval(body, lf));
      }
      return;
    }
    case ExprKind::kLcEach: {
      const Expr& body = *e.kids[0];
      if (IsLc(body)) {
        // each of a comprehension element: its elements, each flattened once more.
        Value::Vector inner;
        AppendElement(body, f, inner);
        for (Value& v : inner) {
          ForEachValue(v, e.loc, [&](Value item) { push(std::move(item)); });
        }
        return;
      }
      const Value v = Eval(body, f);
      ForEachValue(v, e.loc, [&](Value item) { push(std::move(item)); });
      return;
    }
    default:
      push(Eval(e, f));
  }
}

}  // namespace coons::io::scad
