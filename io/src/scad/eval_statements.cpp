// Statements: scopes, module instantiations (user modules with children(), built-in modules
// from the registry, for/intersection_for/if/let/echo/assert), modifiers, and the top level.
#include <cmath>
#include <deque>
#include <string>

#include "evaluator_impl.h"

namespace coons::io::scad {
namespace {

class FrameSpecials : public SpecialVariables {
 public:
  FrameSpecials(const Evaluator& ev, const SymbolTable& symbols, const Frame& frame)
      : ev_(ev), symbols_(symbols), frame_(frame) {}
  Value Get(std::string_view name) const override {
    const Sym s = symbols_.Find(name);
    if (s == kNoSym) return {};
    const Value* v = ev_.FindSpecial(s, frame_);
    return v ? *v : Value();
  }

 private:
  const Evaluator& ev_;
  const SymbolTable& symbols_;
  const Frame& frame_;
};

struct DepthScope {
  std::size_t& depth;
  std::vector<Sym>* stack;
  DepthScope(std::size_t& d, std::vector<Sym>* s, Sym name) : depth(d), stack(s) {
    ++depth;
    if (stack) stack->push_back(name);
  }
  ~DepthScope() {
    --depth;
    if (stack) stack->pop_back();
  }
};

Value Vec3(double a, double b, double c) {
  return Value::Vec(Value::Vector{Value::Number(a), Value::Number(b), Value::Number(c)});
}

}  // namespace

Evaluator::Evaluator(const Program& program, const EvalOptions& options, Diagnostics& diag,
                     InstanceBuilder& builder)
    : prog_(program), options_(options), diag_(diag), builder_(builder), sink_(&diag) {
  const SymbolTable& st = prog_.symbols;
  symChildren_ = st.Find("children");
  symDollarChildren_ = st.Find("$children");
  symParentModule_ = st.Find("parent_module");
  symParentModules_ = st.Find("$parent_modules");
  symFor_ = st.Find("for");
  symIntersectionFor_ = st.Find("intersection_for");
  symEcho_ = st.Find("echo");
  symAssert_ = st.Find("assert");
  symLet_ = st.Find("let");
  symEach_ = st.Find("each");
  symFn_ = st.Find("$fn");
  symFa_ = st.Find("$fa");
  symFs_ = st.Find("$fs");
  symVpr_ = st.Find("$vpr");
  symVpt_ = st.Find("$vpt");
  symVpd_ = st.Find("$vpd");
  symVpf_ = st.Find("$vpf");
  symIsUndef_ = st.Find("is_undef");
  builtinFunctions_.assign(st.size(), nullptr);
  numberFunctions_.assign(st.size(), nullptr);
  maybeFunction_ = MaybeFunctionNames(prog_);
  special_.resize(st.size());
  for (Sym s = 0; s < st.size(); ++s) special_[s] = st.IsSpecial(s) ? 1 : 0;
  builtinModules_.assign(st.size(), nullptr);
  for (const BuiltinFunction& b : BuiltinFunctions()) {
    const Sym s = st.Find(b.name);
    if (s != kNoSym && !builtinFunctions_[s]) builtinFunctions_[s] = b.handler;
  }
  for (const NumberFunction& n : NumberFunctions()) {
    const Sym s = st.Find(n.name);
    if (s != kNoSym) numberFunctions_[s] = n.fn;
  }
  for (const BuiltinModule& b : BuiltinModules()) {
    const Sym s = st.Find(b.name);
    if (s != kNoSym && !builtinModules_[s]) builtinModules_[s] = b.handler;
  }
  randomState_ = options_.randomSeed;
  usedFrames_.resize(prog_.files.size());
}

InstancePtr Evaluator::GroupOf(std::vector<InstancePtr> children, const Loc& loc) {
  return builder_.Group(std::move(children), prog_.ToFileLoc(loc));
}

FramePtr Evaluator::UsedFileFrame(std::uint32_t file) {
  if (usedFrames_[file]) return usedFrames_[file];
  const Block* top = prog_.files[file]->top.get();
  FramePtr frame = NewFrame(builtinFrame_, builtinFrame_.get(), top);
  usedFrames_[file] = frame;
  EvalAssignments(*top, frame);
  return frame;
}

Evaluator::FoundModule Evaluator::FindModule(Sym name, const FramePtr& f) {
  FoundModule out;
  const Frame* lastBlock = nullptr;
  for (const Frame* fr = f.get(); fr; fr = fr->lexParent.get()) {
    if (!fr->block) continue;
    lastBlock = fr;
    if ((out.def = FindLastNamed(fr->block->modules, name))) {
      out.env = FramePtr(const_cast<Frame*>(fr));
      return out;
    }
  }
  if (lastBlock) {
    for (std::uint32_t u : prog_.files[lastBlock->block->file]->uses) {
      if ((out.def = FindLastNamed(prog_.files[u]->top->modules, name))) {
        out.env = UsedFileFrame(u);
        return out;
      }
    }
  }
  return out;
}

void Evaluator::EvalAssignments(const Block& block, const FramePtr& f) {
  for (const Assignment& a : block.assignments) {
    Value v;
    try {
      v = Eval(*a.expr, f);
    } catch (EvalAbort& abort) {
      if (a.overwriteLoc.line != a.loc.line || a.overwriteLoc.file != a.loc.file) {
        abort.traces.emplace_back("overwritten assignment to \"" + Name(a.name) +
                                      "\" (this is where the assignment is evaluated)",
                                  a.loc);
        abort.traces.emplace_back("overwriting assignment to \"" + Name(a.name) + "\"",
                                  a.overwriteLoc, true);
      } else {
        abort.traces.emplace_back("assignment to \"" + Name(a.name) + "\"", a.loc);
      }
      throw;
    }
    f->Set(a.name, std::move(v));
  }
}

void Evaluator::EvalBlockInto(const Block& block, const FramePtr& f,
                              std::vector<InstancePtr>& out) {
  EvalAssignments(block, f);
  for (const StatementPtr& s : block.statements) Instantiate(*s, f, out);
}

void Evaluator::Instantiate(const Statement& s, const FramePtr& f, std::vector<InstancePtr>& out) {
  InstancePtr inst;
  try {
    inst = InstantiateInner(s, f);
  } catch (EvalAbort& a) {
    if (s.kind != Statement::Kind::kIf) {
      a.traces.emplace_back("called by '" + Name(s.name) + "'", s.loc);
    }
    throw;
  }
  if (!inst) return;
  if (s.highlight || s.background) {
    inst = builder_.WithModifiers(inst, Modifiers{s.background, s.highlight});
  }
  if (s.root) {
    if (!rootSeen_) {
      rootSeen_ = true;
      root_ = inst;
      rootStatement_ = &s;
    } else if (rootStatement_ != &s) {
      Warn("More than one Root Modifier (!)", s.loc);
    }
  }
  out.push_back(std::move(inst));
}

InstancePtr Evaluator::InstantiateInner(const Statement& s, const FramePtr& f) {
  if (s.kind == Statement::Kind::kIf) {
    const bool c = Eval(*s.cond, f).Truthy();
    const Block* b = c ? s.body.get() : s.elseBody.get();
    if (!b) return nullptr;  // no branch taken: no node
    std::vector<InstancePtr> kids;
    EvalBlockInto(*b, NewFrame(f, f.get()), kids);
    return GroupOf(std::move(kids), s.loc);
  }
  const Sym name = s.name;
  if (name == symFor_ || name == symIntersectionFor_) {
    const bool intersect = name == symIntersectionFor_;
    std::vector<InstancePtr> kids;
    if (!s.args.empty()) {
      ForBindings(s.args, 0, f, [&](const FramePtr& inner) {
        EvalBlockInto(*s.body, NewFrame(inner, inner.get()), kids);
      });
    }
    if (intersect) return builder_.Intersection(std::move(kids), prog_.ToFileLoc(s.loc));
    return GroupOf(std::move(kids), s.loc);
  }
  if (name == symEcho_) {
    sink_->Echo(EchoText(s.args, f));
    if (s.body->statements.empty()) return nullptr;  // OpenSCAD keeps no node for it
    std::vector<InstancePtr> kids;
    EvalBlockInto(*s.body, NewFrame(f, f.get()), kids);
    return GroupOf(std::move(kids), s.loc);
  }
  if (name == symAssert_) {
    CheckAssert(s.args, f, s.loc);
    if (s.body->statements.empty()) return nullptr;
    std::vector<InstancePtr> kids;
    EvalBlockInto(*s.body, NewFrame(f, f.get()), kids);
    return GroupOf(std::move(kids), s.loc);
  }
  if (name == symLet_) {
    FramePtr lf = NewFrame(f, f.get());
    EvalLetBindings(s.args, lf, lf, true);
    std::vector<InstancePtr> kids;
    EvalBlockInto(*s.body, NewFrame(lf, lf.get()), kids);
    return GroupOf(std::move(kids), s.loc);
  }
  if (name == symChildren_) return Children(s, f);
  FoundModule m = FindModule(name, f);
  if (m.def) return CallUserModule(m.def, m.env, s, f);
  if (name < builtinModules_.size() && builtinModules_[name]) {
    return CallBuiltinModule(builtinModules_[name], s, f);
  }
  Warn("Ignoring unknown module '" + Name(name) + "'", s.loc);
  return nullptr;
}

InstancePtr Evaluator::CallUserModule(const ModuleDef* def, const FramePtr& env, const Statement& s,
                                      const FramePtr& f) {
  CheckStack("module", def->name, def->loc);  // OpenSCAD locates it at the definition
  auto args = EvalArgs(s.args, f);
  FramePtr frame = NewFrame(env, f.get(), def->body.get());
  ChildrenInfo info{s.body.get(), f};
  frame->children = &info;
  BindParams(def->params, args, frame, s.loc, true);
  if (symDollarChildren_ != kNoSym) {
    frame->Set(symDollarChildren_, Value::Number(static_cast<double>(s.body->statements.size())));
  }
  DepthScope scope(depth_, &moduleStack_, def->name);
  if (symParentModules_ != kNoSym) {
    frame->Set(symParentModules_, Value::Number(static_cast<double>(moduleStack_.size())));
  }
  std::vector<InstancePtr> kids;
  for (const Assignment& a : def->body->assignments) {
    if (a.expr->kind != ExprKind::kLiteral) continue;
    for (const Binding& p : def->params) {
      if (p.name == a.name) {
        Warn("Parameter \"" + Name(a.name) + "\" is overwritten with a literal", a.overwriteLoc);
      }
    }
  }
  EvalAssignments(*def->body, frame);
  try {
    for (const StatementPtr& st : def->body->statements) Instantiate(*st, frame, kids);
  } catch (EvalAbort& a) {
    if (!options_.traceUserModuleParameters) throw;
    TraceLine line;
    line.message = Name(def->name);
    line.loc = def->loc;
    line.moduleCall = true;
    for (const Binding& p : def->params) {
      const Value* v = frame->FindLocal(p.name);
      line.callParams.emplace_back(Name(p.name), v ? *v : Value());
    }
    a.traces.Add(std::move(line));
    throw;
  }
  return GroupOf(std::move(kids), s.loc);
}

InstancePtr Evaluator::CallBuiltinModule(ModuleHandler handler, const Statement& s,
                                         const FramePtr& f) {
  // Recycled argument vectors and locations (see FillBuiltinArgs): no allocation for the
  // arguments' names and files.
  std::vector<Argument> args = TakeArgs();
  FillBuiltinArgs(s.args, f, args);
  FramePtr cf = NewFrame(f, f.get());
  for (std::size_t i = 0; i < s.args.size(); ++i) {
    if (s.args[i].name != kNoSym && Special(s.args[i].name)) {
      cf->Set(s.args[i].name, args[i].value);
    }
  }
  // OpenSCAD makes the node (and warns about its arguments) before it instantiates the
  // children: what the children say is held back until the handler has run.
  std::vector<InstancePtr> kids;
  Diagnostics held;
  Diagnostics* outer = sink_;
  if (!s.body->statements.empty() || !s.body->assignments.empty()) {
    sink_ = &held;
    try {
      EvalBlockInto(*s.body, NewFrame(cf, cf.get()), kids);
    } catch (EvalAbort&) {
      sink_ = outer;
      for (Diagnostic& d : held.Take()) sink_->Add(std::move(d));
      throw;
    }
    sink_ = outer;
  }
  FrameSpecials specials(*this, prog_.symbols, *cf);
  ModuleCall call{Name(s.name),
                  TakeLoc(s.loc),
                  std::move(args),
                  specials,
                  std::move(kids),
                  *sink_,
                  builder_,
                  settings_,
                  prog_.files[s.loc.file]->directory,
                  &fonts_};
  Result<InstancePtr> r = handler(call);
  ReturnArgs(std::move(call.args));
  ReturnLoc(std::move(call.loc));
  for (Diagnostic& d : held.Take()) sink_->Add(std::move(d));
  if (!r.ok()) throw EvalAbort{std::move(r).error().At(prog_.ToFileLoc(s.loc)), {}};
  return std::move(r).value();
}

InstancePtr Evaluator::Children(const Statement& s, const FramePtr& f) {
  const Frame* owner = nullptr;
  for (const Frame* fr = f.get(); fr; fr = fr->lexParent.get()) {
    if (fr->children) {
      owner = fr;
      break;
    }
  }
  if (!s.body->statements.empty()) {
    Warn("module children() does not support child modules", s.loc);
  }
  if (!owner) return nullptr;
  const ChildrenInfo& info = *owner->children;
  const std::size_t count = info.block->statements.size();
  std::vector<std::size_t> selected;
  std::vector<Argument> args = EvalBuiltinArgs(s.args, f);
  auto pick = [&](double d) {
    if (!(d >= 0) || d >= static_cast<double>(count) || d != std::floor(d)) {
      Warn("Children index (" + FormatNumber(d) + ") out of bounds (" + std::to_string(count) +
               " children)",
           s.loc);
      return;
    }
    selected.push_back(static_cast<std::size_t>(d));
  };
  if (args.empty()) {
    for (std::size_t i = 0; i < count; ++i) selected.push_back(i);
  } else {
    const Value& v = args[0].value;
    if (v.IsNumber()) {
      pick(v.AsNumber());
    } else if (v.IsVector()) {
      for (const Value& item : v.AsVector()) {
        if (item.IsNumber()) pick(item.AsNumber());
      }
    } else if (v.IsRange()) {
      const Range& r = v.AsRange();
      const std::size_t n = r.Count();
      if (n > 10000) {
        Warn("Bad range parameter for children: too many elements (" +
                 std::to_string(std::min<std::size_t>(n, 4294967295u)) + ")",
             s.loc);
        return nullptr;
      }
      for (std::size_t i = 0; i < n; ++i) pick(r.At(i));
    } else {
      Warn("Bad parameter type (" + v.ToEchoString() +
               ") for children, only accept: empty, number, vector, range",
           s.loc);
      return nullptr;
    }
  }
  if (selected.empty()) return nullptr;
  FramePtr cf = NewFrame(info.scope, f.get());
  EvalAssignments(*info.block, cf);
  std::vector<InstancePtr> kids;
  for (std::size_t i : selected) Instantiate(*info.block->statements[i], cf, kids);
  return GroupOf(std::move(kids), s.loc);
}

Result<EvalOutput> Evaluator::Run() {
  char base;
  stackBase_ = &base;
  SymbolTable& st = const_cast<SymbolTable&>(prog_.symbols);
  (void)st;
  builtinFrame_ = NewFrame(nullptr, nullptr);
  auto setBuiltin = [&](std::string_view name, Value v) {
    const Sym s = prog_.symbols.Find(name);
    if (s != kNoSym) builtinFrame_->vars.emplace_back(s, std::move(v));
  };
  setBuiltin("$fn", Value::Number(0));
  setBuiltin("$fa", Value::Number(12));
  setBuiltin("$fs", Value::Number(2));
  setBuiltin("$t", Value::Number(options_.time));
  setBuiltin("$preview", Value::Bool(options_.preview));
  setBuiltin("$vpr", Vec3(55, 0, 25));
  setBuiltin("$vpt", Vec3(0, 0, 0));
  setBuiltin("$vpd", Value::Number(140));
  setBuiltin("$vpf", Value::Number(22.5));
  setBuiltin("$children", Value::Number(0));
  setBuiltin("$parent_modules", Value::Number(0));
  setBuiltin("PI", Value::Number(M_PI));
  const Block& top = *prog_.files[0]->top;
  topFrame_ = NewFrame(builtinFrame_, builtinFrame_.get(), &top);
  EvalOutput out;
  try {
    EvalBlockInto(top, topFrame_, out.top);
  } catch (EvalAbort& a) {
    diag_.ErrorLine(a.error.message(),
                    a.unlocatedInLog ? FileLoc{} : a.error.loc().value_or(FileLoc{}));
    ReportTraces(a.traces);
    return std::move(a.error);
  }
  if (rootSeen_) {
    out.top = {root_};
    out.rootModifier = true;
  }
  auto vec3 = [&](Sym s, std::optional<kernel::Vec3>& dst) {
    if (s == kNoSym) return;
    const Value* v = topFrame_->FindLocal(s);
    if (v && v->IsNumberVector(3)) {
      const auto& x = v->AsVector();
      dst = kernel::Vec3{x[0].AsNumber(), x[1].AsNumber(), x[2].AsNumber()};
    }
  };
  auto num = [&](Sym s, std::optional<double>& dst) {
    if (s == kNoSym) return;
    const Value* v = topFrame_->FindLocal(s);
    if (v && v->IsNumber()) dst = v->AsNumber();
  };
  vec3(symVpr_, settings_.vpr);
  vec3(symVpt_, settings_.vpt);
  num(symVpd_, settings_.vpd);
  num(symVpf_, settings_.vpf);
  out.settings = std::move(settings_);
  return out;
}

Result<EvalOutput> Evaluate(const Program& program, const EvalOptions& options, Diagnostics& diag,
                            InstanceBuilder& builder) {
  Evaluator ev(program, options, diag, builder);
  return ev.Run();
}

// OpenSCAD prints the first kTraceDepth frames' lines of a trace as the error travels up, keeps
// the lines of the last frames in a ring of kTraceDepth lines, and when the error is dropped
// prints "*** Excluding N frames ***" (N counted as OpenSCAD counts it: frames past the first
// kTraceDepth, less the kept lines) and then the ring. Deep recursion thus gives a trace of
// bounded length whose shape the corpus's recursion tests check.
void Evaluator::ReportTraces(const TraceLog& traces) {
  for (const TraceLine& t : traces.Head()) diag_.Trace(t.Text(), prog_.ToFileLoc(t.loc));
  if (traces.Excluded() > 0)
    diag_.Trace("  *** Excluding " + std::to_string(traces.Excluded()) + " frames ***", FileLoc{});
  for (const TraceLine& t : traces.Tail()) diag_.Trace(t.Text(), prog_.ToFileLoc(t.loc));
}

std::string TraceLine::Text() const {
  if (!moduleCall) return message;
  std::string call = "call of '" + message + "(";
  for (std::size_t i = 0; i < callParams.size(); ++i) {
    if (i) call += ", ";
    call += callParams[i].first + " = " + callParams[i].second.ToEchoString();
  }
  return call + ")'";
}

void TraceLog::Add(TraceLine line) {
  // A line that does not continue the previous line's frame ends that frame.
  if (any_ && !line.sameFrame) ++framesEnded_;
  any_ = true;
  if (framesEnded_ < kTraceDepth) {
    head_.push_back(std::move(line));
    return;
  }
  if (tail_.size() == static_cast<std::size_t>(kTraceDepth)) tail_.pop_front();
  tail_.push_back(std::move(line));
}

long TraceLog::Excluded() const {
  const long frames = framesEnded_ + (any_ ? 1 : 0);
  return frames - kTraceDepth - static_cast<long>(tail_.size());
}

}  // namespace coons::io::scad
