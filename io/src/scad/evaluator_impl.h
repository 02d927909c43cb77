#pragma once
// The evaluator's internals, shared by its expression and statement halves (private).

#include <algorithm>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "closure.h"
#include "evaluator.h"
#include "../text/font_catalog.h"

namespace coons::io::scad {

/// The children of a user module's instantiation, for children() in its body.
struct ChildrenInfo {
  const Block* block = nullptr;
  FrameRef scope;  ///< where the instantiation was written
};

/// One TRACE line of an error on its way up.
struct TraceLine {
  std::string message;
  Loc loc;
  /// Set on the second line of a frame that OpenSCAD reports with two (an overwritten
  /// assignment): trace folding counts frames, not lines.
  bool sameFrame = false;
  /// A user module's "call of 'name(a = v, ...)'" line keeps the parameter values and is
  /// formatted only if it is printed: formatting every frame of a deep recursion over growing
  /// vectors costs quadratic time and memory.
  std::vector<std::pair<std::string, Value>> callParams;
  bool moduleCall = false;  ///< message is the module's name, callParams its parameters
  /// The message, or for a module call line "call of 'message(params)'".
  std::string Text() const;
};

/// The TRACE lines of an aborting evaluation as OpenSCAD prints them: the lines of the first
/// kTraceDepth frames, then "*** Excluding N frames ***", then the last kTraceDepth lines.
/// Only those are kept as lines are added (innermost call first), so that a trace through
/// 10^6 frames stays small.
class TraceLog {
 public:
  static constexpr long kTraceDepth = 12;  // OpenSCAD's default traceDepth
  void emplace_back(std::string message, Loc loc, bool sameFrame = false) {
    TraceLine line;
    line.message = std::move(message);
    line.loc = loc;
    line.sameFrame = sameFrame;
    Add(std::move(line));
  }
  void Add(TraceLine line);
  const std::vector<TraceLine>& Head() const { return head_; }
  const std::deque<TraceLine>& Tail() const { return tail_; }
  /// Frames between the head and the tail, as OpenSCAD counts them (frames past the first
  /// kTraceDepth, less the lines of the tail).
  long Excluded() const;

 private:
  std::vector<TraceLine> head_;
  std::deque<TraceLine> tail_;
  long framesEnded_ = 0;  // frames before the last line's
  bool any_ = false;
};

/// An evaluation error on its way up: the error and the TRACE lines added as it leaves
/// calls.
struct EvalAbort {
  Error error;
  TraceLog traces;
  /// OpenSCAD prints this error's ERROR line without "in file ..., line N".
  bool unlocatedInLog = false;
};

/// A tail call found in tail position: the function to call next and its arguments.
struct TailCall {
  bool pending = false;
  const FunctionDef* def = nullptr;
  std::shared_ptr<const Closure> closure;
  FramePtr env;
  std::vector<std::pair<Sym, Value>> args;
  /// Set instead of env and args for positional arguments only: the callee's frame with its
  /// first `bound` parameters bound (its dynamic parent and defaults still to come).
  FramePtr frame;
  std::size_t bound = 0;
  Loc loc;
  FramePtr site;  ///< the frame the call was evaluated in
};

/// By symbol: whether a scope may hold a function of that name: a $-name, or the name of a
/// function definition or of a variable (assignment, parameter, let or for binding, named
/// argument: a call's named arguments become variables of the callee's scope) anywhere in the
/// program's files. A call of any other name can only be of a built-in function.
/// The values are bits: kFunctionName for the name of a function definition, kVariableName
/// for a variable's (only a scope's variable of such a name can hold a function literal).
inline constexpr char kFunctionName = 1;
inline constexpr char kVariableName = 2;
std::vector<char> MaybeFunctionNames(const Program& program);

/// The last definition called `name` in `defs` (a scope's modules or functions: the last one
/// is the one OpenSCAD uses), or nullptr.
template <typename Defs>
auto FindLastNamed(const Defs& defs, Sym name) -> decltype(defs.front().get()) {
  for (auto it = defs.rbegin(); it != defs.rend(); ++it)
    if ((*it)->name == name) return it->get();
  return nullptr;
}

class Evaluator {
 public:
  Evaluator(const Program& program, const EvalOptions& options, Diagnostics& diag,
            InstanceBuilder& builder);
  // A closure stored in the scope it captured (f = function(x) ...;) makes a reference cycle
  // of shared pointers, directly or through the captured scope's parents (a = f(0) where f
  // returns a closure); the scopes closures captured, and their lexical parents, are emptied
  // here, when no value of the evaluation is used any more, so that the cycles are freed.
  ~Evaluator() {
    for (Frame* captured : closureEnvs_) {
      if (captured->released) continue;
      for (FramePtr f(captured); f; f = f->lexParent) f->vars.Clear();
    }
  }
  Evaluator(const Evaluator&) = delete;
  Evaluator& operator=(const Evaluator&) = delete;
  Result<EvalOutput> Run();

  // ---- expressions (eval_expr.cpp) ----
  // Literals and plain variables, most of the nodes an expression evaluates, are answered
  // here without EvalTail's call frame; a variable that no scope holds goes on to Lookup,
  // which warns.
  [[gnu::always_inline]] Value Eval(const Expr& e, const FramePtr& f) {
    if (e.kind == ExprKind::kLiteral) return e.value;
    if (e.kind == ExprKind::kVariable) return EvalVariable(e, *f);
    // Operators and calls, the commonest inner nodes, skip EvalTail's dispatch (and frame).
    if (e.kind == ExprKind::kBinary) return EvalBinary(e, f);
    if (e.kind == ExprKind::kCall) return EvalCall(e, f, nullptr);
    return EvalTail(e, f, nullptr);
  }
  // A leaf function (few registers, no frame to speak of) for the common case.
  [[gnu::noinline]] Value EvalVariable(const Expr& e, const Frame& f) {
    if (!Special(e.sym)) [[likely]] {
      for (const Frame* fr = &f; fr; fr = fr->lexParent.get())
        if (const Value* v = fr->FindLocal(e.sym)) return *v;
    }
    return Lookup(e.sym, f, e.loc);
  }
  Value EvalTail(const Expr& e, const FramePtr& f, TailCall* tail);
  // The cases of EvalTail with large frames, kept out of it so that the frames of deep
  // recursion stay small.
  [[gnu::noinline]] Value EvalRange(const Expr& e, const FramePtr& f);
  [[gnu::noinline]] Value EvalVector(const Expr& e, const FramePtr& f);
  [[gnu::noinline]] Value EvalBinary(const Expr& e, const FramePtr& f);
  [[gnu::noinline]] Value EvalIndex(const Expr& e, const FramePtr& f);
  [[gnu::noinline]] Value ApplyBinaryWarning(const Expr& e, const Value& a, const Value& b);
  [[gnu::noinline]] Value EvalUnary(const Expr& e, const FramePtr& f);
  [[gnu::noinline]] Value EvalFunctionLiteral(const Expr& e, const FramePtr& f);
  [[gnu::noinline]] FramePtr EvalLetFrame(const Expr& e, const FramePtr& f);
  [[gnu::noinline]] Value CallBuiltinFunction(FunctionHandler handler, const Expr& e,
                                              const FramePtr& f);
  // A built-in of NumberFunctions() called with one argument: fn itself when the argument is
  // a number, else the handler.
  [[gnu::noinline]] Value CallNumberFunction(FunctionHandler handler, double (*fn)(double),
                                             const Expr& e, const FramePtr& f);
  Value FinishBuiltinCall(FunctionHandler handler, const Expr& e, std::vector<Argument> args);
  void AppendElement(const Expr& e, const FramePtr& f, Value::Vector& out);
  Value Lookup(Sym s, const Frame& f, const Loc& loc);
  const Value* LookupQuiet(Sym s, const Frame& f) const;
  /// The plain (not $) variable `s` as the scopes of `f` hold it, or nullptr.
  const Value* FindVariable(Sym s, const Frame& f) const;
  const Value* FindSpecial(Sym s, const Frame& f) const;
  // sin(x) and the like, when no user function can have the name, go straight to the number
  // function, without the general path's frame (its found function, arguments, ...).
  [[gnu::always_inline]] Value EvalCall(const Expr& e, const FramePtr& f, TailCall* tail) {
    if (const Expr& callee = *e.kids[0]; callee.kind == ExprKind::kVariable) {
      const Sym name = callee.sym;
      if (name < maybeFunction_.size() && !maybeFunction_[name] && builtinFunctions_[name] &&
          numberFunctions_[name] && e.bindings.size() == 1)
        return CallNumberFunction(builtinFunctions_[name], numberFunctions_[name], e, f);
    }
    return EvalCallGeneral(e, f, tail);
  }
  [[gnu::noinline]] Value EvalCallGeneral(const Expr& e, const FramePtr& f, TailCall* tail);
  [[gnu::noinline]] Value CallUserPositional(const FunctionDef* def,
                                             std::shared_ptr<const Closure> closure, FramePtr env,
                                             const Expr& call, const FramePtr& f);
  Value RunUserBody(const FunctionDef* def, std::shared_ptr<const Closure> closure, FramePtr frame,
                    Frame& caller, const Loc& loc);
  static bool PositionalOnly(const std::vector<Binding>& args, const std::vector<Binding>& params) {
    if (args.size() > params.size()) return false;
    for (const Binding& b : args)
      if (b.name != kNoSym) return false;
    return true;
  }
  Value CallUser(const FunctionDef* def, std::shared_ptr<const Closure> closure, FramePtr env,
                 std::vector<std::pair<Sym, Value>> args, Frame& caller, const Loc& loc);
  void BindParams(const std::vector<Binding>& params, std::vector<std::pair<Sym, Value>>& args,
                  const FramePtr& frame, const Loc& loc, bool warnUnknown);
  std::vector<std::pair<Sym, Value>> EvalArgs(const std::vector<Binding>& args, const FramePtr& f);
  std::vector<Argument> EvalBuiltinArgs(const std::vector<Binding>& args, const FramePtr& f);
  // Built-in calls reuse argument vectors and locations (their strings keep their capacity),
  // so that a call of sin() costs no allocation.
  void FillBuiltinArgs(const std::vector<Binding>& args, const FramePtr& f,
                       std::vector<Argument>& out);
  std::vector<Argument> TakeArgs() {
    if (argScratch_.empty()) return {};
    std::vector<Argument> v = std::move(argScratch_.back());
    argScratch_.pop_back();
    return v;
  }
  void ReturnArgs(std::vector<Argument>&& v) {
    for (Argument& a : v) a.value = Value();
    argScratch_.push_back(std::move(v));
  }
  FileLoc TakeLoc(const Loc& l) {
    FileLoc out;
    if (!locScratch_.empty()) {
      out = std::move(locScratch_.back());
      locScratch_.pop_back();
    }
    SetLoc(out, l);
    return out;
  }
  void SetLoc(FileLoc& out, const Loc& l) const {
    // Recycled locations mostly hold the file already: comparing costs less than copying.
    const std::string& display = prog_.files[l.file]->display;
    if (out.file != display) out.file.assign(display);
    out.line = l.line;
    out.column = l.column;
  }
  void ReturnLoc(FileLoc&& l) { locScratch_.push_back(std::move(l)); }
  void EvalLetBindings(const std::vector<Binding>& bindings, const FramePtr& target,
                       const FramePtr& evalIn, bool warnDuplicates);
  std::string EchoText(const std::vector<Binding>& args, const FramePtr& f);
  void CheckAssert(const std::vector<Binding>& args, const FramePtr& f, const Loc& loc);
  // Iterates `v` as for() and each do: a range's numbers (refused with a warning from
  // 1000000 elements on, as OpenSCAD does), a vector's elements, a string's characters,
  // nothing for undef, any other value once.
  template <typename Body>
  void ForEachValue(const Value& v, const Loc& loc, Body&& body) {
    switch (v.type()) {
      case Value::Type::kUndef:
        return;
      case Value::Type::kRange: {
        const Range& r = v.AsRange();
        if (r.step == 0 && r.begin == r.end) return;  // OpenSCAD iterates nothing
        const std::size_t n = r.Count();
        if (n >= kMaxRangeSteps) {
          Warn("Bad range parameter in for statement: too many elements (" +
                   std::to_string(std::min<std::size_t>(n, 4294967295u)) + ")",
               loc);
          return;
        }
        // The first element is begin itself (begin + 0 * inf would be nan).
        for (std::size_t i = 0; i < n; ++i) body(Value::Number(i == 0 ? r.begin : r.At(i)));
        return;
      }
      case Value::Type::kVector: {
        const auto keep = v.VectorPtrOf();
        for (const Value& item : *keep) body(item);
        return;
      }
      case Value::Type::kString: {
        const std::string& s = v.AsString();
        for (std::size_t i = 0; i < s.size();) {
          std::size_t n = 1;
          const unsigned char c = static_cast<unsigned char>(s[i]);
          if (c >= 0xF0)
            n = 4;
          else if (c >= 0xE0)
            n = 3;
          else if (c >= 0xC0)
            n = 2;
          n = std::min(n, s.size() - i);
          body(Value::String(s.substr(i, n)));
          i += n;
        }
        return;
      }
      default:
        body(v);
    }
  }
  static constexpr std::size_t kMaxRangeSteps = 1000000;
  void ForBindings(const std::vector<Binding>& bindings, std::size_t i, const FramePtr& f,
                   const std::function<void(const FramePtr&)>& body);

  // ---- statements (eval_statements.cpp) ----
  void EvalBlockInto(const Block& block, const FramePtr& f, std::vector<InstancePtr>& out);
  void EvalAssignments(const Block& block, const FramePtr& f);
  void Instantiate(const Statement& s, const FramePtr& f, std::vector<InstancePtr>& out);
  InstancePtr InstantiateInner(const Statement& s, const FramePtr& f);
  InstancePtr CallUserModule(const ModuleDef* def, const FramePtr& env, const Statement& s,
                             const FramePtr& f);
  InstancePtr CallBuiltinModule(ModuleHandler handler, const Statement& s, const FramePtr& f);
  InstancePtr Children(const Statement& s, const FramePtr& f);
  InstancePtr GroupOf(std::vector<InstancePtr> children, const Loc& loc);

  // ---- lookups and helpers ----
  struct FoundModule {
    const ModuleDef* def = nullptr;
    FramePtr env;
  };
  FoundModule FindModule(Sym name, const FramePtr& f);
  struct FoundFunction {
    const FunctionDef* def = nullptr;
    std::shared_ptr<const Closure> closure;
    FramePtr env;
  };
  /// `variables` false: no scope can hold a variable called `name` (see MaybeFunctionNames),
  /// only definitions are searched.
  FoundFunction FindFunction(Sym name, const FramePtr& f, bool variables = true);
  FramePtr UsedFileFrame(std::uint32_t file);
  FramePtr NewFrame(FramePtr lex, Frame* dyn, const Block* block = nullptr) {
    FramePtr fr = MakeFrame(pool_);
    fr->lexParent = std::move(lex);
    fr->dynParent = dyn;
    fr->block = block;
    return fr;
  }
  void Warn(std::string msg, const Loc& loc) {
    sink_->Warning(std::move(msg), prog_.ToFileLoc(loc));
  }
  [[noreturn]] void Abort(ErrorCode code, std::string msg, const Loc& loc) {
    throw EvalAbort{MakeError(code, std::move(msg)).At(prog_.ToFileLoc(loc)), {}};
  }
  // Inline: a call's check is two comparisons; the error is built out of line.
  void CheckStack(const char* kind, Sym name, const Loc& loc) {
    char here;
    const std::size_t used =
        static_cast<std::size_t>(stackBase_ > &here ? stackBase_ - &here : &here - stackBase_);
    if (depth_ >= options_.limits.maxRecursionDepth || used > options_.limits.maxStackBytes)
        [[unlikely]]
      RecursionAbort(kind, name, loc);
  }
  [[noreturn, gnu::noinline, gnu::cold]] void RecursionAbort(const char* kind, Sym name,
                                                             const Loc& loc);
  // Logs an abort's trace lines (innermost first) folded as OpenSCAD folds them.
  void ReportTraces(const TraceLog& traces);
  const std::string& Name(Sym s) const { return prog_.symbols.Name(s); }
  Value ParentModule(const std::vector<Argument>& args, const Loc& loc);

  FramePool pool_;  // first: destroyed after every frame the members hold
  // Scopes captured by closures (marked `captured`: their memory stays valid until pool_
  // goes, even once released).
  std::vector<Frame*> closureEnvs_;
  const Program& prog_;
  const EvalOptions& options_;
  Diagnostics& diag_;
  InstanceBuilder& builder_;
  Diagnostics* sink_ = nullptr;  ///< where module children report (buffered, see CallBuiltinModule)
  SceneSettings settings_;
  std::uint64_t randomState_ = 0;
  text::FontCatalog fonts_;  ///< loaded at the first text()
  FramePtr builtinFrame_;
  FramePtr topFrame_;
  std::vector<FramePtr> usedFrames_;  ///< per file index, the top frame of a use<>d file
  std::vector<FunctionHandler> builtinFunctions_;    ///< by symbol
  std::vector<double (*)(double)> numberFunctions_;  ///< by symbol (see NumberFunctions())
  std::vector<char> special_;                        ///< by symbol: a $-variable's name
  std::vector<char> maybeFunction_;                  ///< by symbol: see MaybeFunctionNames
  bool Special(Sym s) const {
    return s < special_.size() ? special_[s] != 0 : prog_.symbols.IsSpecial(s);
  }
  std::vector<ModuleHandler> builtinModules_;  ///< by symbol
  std::vector<Sym> moduleStack_;
  std::vector<std::vector<Argument>> argScratch_;
  // Built-in function calls' arguments, by call depth (see CallBuiltinFunction); files[i] is
  // the file whose display name args[i].loc holds, loc and locFile the same for the call.
  static constexpr std::uint32_t kUnknownFile = 0xffffffffu;
  struct ArgSlot {
    std::vector<Argument> args;
    std::vector<std::uint32_t> files;
    FileLoc loc;
    std::uint32_t locFile = kUnknownFile;
  };
  std::deque<ArgSlot> argSlots_;
  std::size_t argDepth_ = 0;
  std::vector<FileLoc> locScratch_;
  std::vector<std::vector<std::pair<Sym, Value>>> userArgScratch_;
  void RecycleArgs(std::vector<std::pair<Sym, Value>>&& v) {
    v.clear();
    if (userArgScratch_.size() < 64) userArgScratch_.push_back(std::move(v));
  }
  std::size_t depth_ = 0;
  const char* stackBase_ = nullptr;
  InstancePtr root_;
  const Statement* rootStatement_ = nullptr;
  bool rootSeen_ = false;
  // Frequently used symbols.
  Sym symChildren_, symDollarChildren_, symParentModule_, symParentModules_, symFor_,
      symIntersectionFor_, symEcho_, symAssert_, symLet_, symEach_, symFn_, symFa_, symFs_, symVpr_,
      symVpt_, symVpd_, symVpf_, symIsUndef_;
};

}  // namespace coons::io::scad
