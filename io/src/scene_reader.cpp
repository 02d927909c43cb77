#include "coons/io/scene_reader.h"

#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <set>

#include "color_names.h"
#include "coons/io/atomic_file.h"
#include "coons/io/mesh_readers.h"
#include "coons/kernel/large_stack.h"
#include "scene_lexer.h"
#include "scene_value.h"

namespace coons::io {
namespace {

using kernel::Vec3;
using Type = SceneValue::Type;

// Arguments of one module call.
struct Args {
  std::string module;
  FileLoc loc;
  std::vector<SceneValue> positional;
  std::vector<std::pair<std::string, SceneValue>> named;
  std::set<std::string> used;

  // The argument called `name`, or else the positional one at `index` (-1: none).
  const SceneValue* Get(const std::string& name, int index = -1) {
    for (const auto& [n, v] : named)
      if (n == name) {
        used.insert(n);
        return &v;
      }
    if (index >= 0 && index < static_cast<int>(positional.size())) return &positional[index];
    return nullptr;
  }
};

// Special variables inherited down the tree.
struct Context {
  tessellate::Fragments fragments;
};

Error ArgError(const SceneValue& v, const std::string& msg) {
  return MakeError(ErrorCode::kInvalidArgument, msg + " (got " + v.Describe() + ")").At(v.loc);
}

Result<double> NumberArg(const SceneValue& v, const std::string& what) {
  if (!v.IsNumber()) return ArgError(v, what + " must be a number");
  return v.number;
}

// A number or vector of numbers; missing vector components take `fill`, a number is
// broadcast when `broadcast` is set.
Result<Vec3> Vec3Arg(const SceneValue& v, const std::string& what, double fill, bool broadcast) {
  if (v.IsNumber() && broadcast) return Vec3(v.number);
  if (!v.IsNumberVector() || v.items.size() < 1 || v.items.size() > 3)
    return ArgError(
        v, what + " must be " + (broadcast ? "a number or " : "") + "a vector of 1 to 3 numbers");
  Vec3 out(fill);
  for (std::size_t i = 0; i < v.items.size(); ++i) out[static_cast<int>(i)] = v.items[i].number;
  return out;
}

class Parser {
 public:
  Parser(std::vector<SceneToken> tokens, std::string file, const SceneReadOptions& options)
      : toks_(std::move(tokens)), file_(std::move(file)), options_(options) {}

  Result<Scene> ParseFile() {
    Context ctx;
    std::vector<csg::NodePtr> top;
    while (Peek().kind != TokenKind::kEnd) {
      COONS_ASSIGN_OR_RETURN(std::optional<csg::NodePtr> n, ParseStatement(ctx));
      if (n) top.push_back(*n);
    }
    Scene scene;
    scene.root = rootModifier_ ? rootModifier_ : csg::Union(std::move(top), FileLoc{file_, 1, 1});
    scene.warnings = std::move(warnings_);
    return scene;
  }

 private:
  const SceneToken& Peek(int ahead = 0) const {
    std::size_t i = std::min(pos_ + ahead, toks_.size() - 1);
    return toks_[i];
  }
  const SceneToken& Next() {
    const SceneToken& t = toks_[pos_];
    if (pos_ + 1 < toks_.size()) ++pos_;
    return t;
  }
  bool IsPunct(const char* p, int ahead = 0) const {
    return Peek(ahead).kind == TokenKind::kPunct && Peek(ahead).text == p;
  }
  Error SyntaxError(const std::string& msg) const {
    const SceneToken& t = Peek();
    std::string found = t.kind == TokenKind::kEnd ? "end of file" : "'" + t.text + "'";
    return MakeError(ErrorCode::kParse, msg + ", found " + found).At(t.loc);
  }
  Status Expect(const char* p, const std::string& context) {
    if (!IsPunct(p)) return SyntaxError("expected '" + std::string(p) + "' " + context);
    Next();
    return {};
  }

  // One level of nesting for as long as it lives. Statements and expressions recurse per
  // level, so their depths are bounded before the stack overflows. They are counted apart
  // (an expression's depth starts from 0 in any statement): a leaf at the deepest accepted
  // level may still have arguments.
  class Nesting {
   public:
    explicit Nesting(std::size_t& depth) : depth_(depth) { ++depth_; }
    ~Nesting() { --depth_; }
    Nesting(const Nesting&) = delete;
    Nesting& operator=(const Nesting&) = delete;

   private:
    std::size_t& depth_;
  };
  Status CheckNesting(std::size_t depth) const {
    if (depth <= kMaxNestingDepth) return {};
    return MakeError(ErrorCode::kParse,
                     "nesting deeper than " + std::to_string(kMaxNestingDepth) + " levels")
        .At(Peek().loc);
  }

  // ---- Expressions ----
  Result<SceneValue> ParseExpr() {
    Nesting level(exprDepth_);
    COONS_RETURN_IF_ERROR(CheckNesting(exprDepth_));
    COONS_ASSIGN_OR_RETURN(SceneValue lhs, ParseTerm());
    while (IsPunct("+") || IsPunct("-")) {
      SceneToken op = Next();
      COONS_ASSIGN_OR_RETURN(SceneValue rhs, ParseTerm());
      COONS_ASSIGN_OR_RETURN(lhs, ApplyBinary(op.text, lhs, rhs, op.loc));
    }
    return lhs;
  }
  Result<SceneValue> ParseTerm() {
    COONS_ASSIGN_OR_RETURN(SceneValue lhs, ParseUnary());
    while (IsPunct("*") || IsPunct("/") || IsPunct("%")) {
      SceneToken op = Next();
      COONS_ASSIGN_OR_RETURN(SceneValue rhs, ParseUnary());
      COONS_ASSIGN_OR_RETURN(lhs, ApplyBinary(op.text, lhs, rhs, op.loc));
    }
    return lhs;
  }
  Result<SceneValue> ParseUnary() {
    if (IsPunct("-") || IsPunct("+") || IsPunct("!")) {
      Nesting level(exprDepth_);
      COONS_RETURN_IF_ERROR(CheckNesting(exprDepth_));
      SceneToken op = Next();
      COONS_ASSIGN_OR_RETURN(SceneValue v, ParseUnary());
      return ApplyUnary(op.text, v, op.loc);
    }
    return ParsePrimary();
  }
  Result<SceneValue> ParsePrimary() {
    const SceneToken& t = Peek();
    SceneValue v;
    v.loc = t.loc;
    if (t.kind == TokenKind::kNumber) {
      Next();
      return SceneValue::Number(t.number, t.loc);
    }
    if (t.kind == TokenKind::kString) {
      v.type = Type::kString;
      v.string = Next().text;
      return v;
    }
    if (t.kind == TokenKind::kIdent) {
      if (t.text == "true" || t.text == "false") {
        Next();
        return SceneValue::Bool(t.text == "true", t.loc);
      }
      if (t.text == "undef") {
        Next();
        return v;
      }
      if (t.text == "inf" || t.text == "nan" || t.text == "PI") {
        Next();
        double x = t.text == "inf" ? INFINITY : t.text == "nan" ? NAN : kernel::kPi;
        return SceneValue::Number(x, t.loc);
      }
      return MakeError(ErrorCode::kUnsupported,
                       "variables are not supported yet (found '" + t.text + "')")
          .At(t.loc);
    }
    if (IsPunct("(")) {
      Next();
      COONS_ASSIGN_OR_RETURN(SceneValue inner, ParseExpr());
      COONS_RETURN_IF_ERROR(Expect(")", "to close '('"));
      return inner;
    }
    if (IsPunct("[")) {
      Next();
      v.type = Type::kVector;
      while (!IsPunct("]")) {
        COONS_ASSIGN_OR_RETURN(SceneValue item, ParseExpr());
        v.items.push_back(std::move(item));
        if (IsPunct(",")) {
          Next();
          continue;
        }
        if (!IsPunct("]")) return SyntaxError("expected ',' or ']' in vector");
      }
      Next();
      return v;
    }
    return SyntaxError("expected a value");
  }

  // ---- Statements ----
  Result<Args> ParseArgs(const SceneToken& name) {
    Args args;
    args.module = name.text;
    args.loc = name.loc;
    COONS_RETURN_IF_ERROR(Expect("(", "after module name '" + name.text + "'"));
    while (!IsPunct(")")) {
      if (Peek().kind == TokenKind::kIdent && IsPunct("=", 1)) {
        std::string n = Next().text;
        Next();
        COONS_ASSIGN_OR_RETURN(SceneValue v, ParseExpr());
        args.named.emplace_back(n, std::move(v));
      } else {
        COONS_ASSIGN_OR_RETURN(SceneValue v, ParseExpr());
        args.positional.push_back(std::move(v));
      }
      if (IsPunct(",")) {
        Next();
        continue;
      }
      if (!IsPunct(")"))
        return SyntaxError("expected ',' or ')' in arguments of '" + name.text + "'");
    }
    Next();
    return args;
  }

  Result<std::vector<csg::NodePtr>> ParseChildren(const Context& ctx) {
    std::vector<csg::NodePtr> children;
    if (IsPunct(";")) {
      Next();
      return children;
    }
    if (IsPunct("{")) {
      // A block's statements are the call's children directly (no extra group node).
      Next();
      while (!IsPunct("}")) {
        if (Peek().kind == TokenKind::kEnd) return SyntaxError("expected '}' to close the block");
        COONS_ASSIGN_OR_RETURN(std::optional<csg::NodePtr> c, ParseStatement(ctx));
        if (c) children.push_back(*c);
      }
      Next();
      return children;
    }
    COONS_ASSIGN_OR_RETURN(std::optional<csg::NodePtr> one, ParseStatement(ctx));
    if (one) children.push_back(*one);
    return children;
  }

  Result<std::optional<csg::NodePtr>> ParseStatement(const Context& ctx) {
    Nesting level(depth_);
    COONS_RETURN_IF_ERROR(CheckNesting(depth_));
    if (IsPunct(";")) {
      Next();
      return std::optional<csg::NodePtr>();
    }
    if (IsPunct("{")) {
      FileLoc loc = Next().loc;
      std::vector<csg::NodePtr> children;
      while (!IsPunct("}")) {
        if (Peek().kind == TokenKind::kEnd) return SyntaxError("expected '}' to close the block");
        COONS_ASSIGN_OR_RETURN(std::optional<csg::NodePtr> c, ParseStatement(ctx));
        if (c) children.push_back(*c);
      }
      Next();
      return std::optional<csg::NodePtr>(csg::Union(std::move(children), loc));
    }
    bool disabled = false, background = false, root = false;
    while (IsPunct("*") || IsPunct("%") || IsPunct("#") || IsPunct("!")) {
      const std::string m = Next().text;
      disabled |= m == "*";
      background |= m == "%";
      root |= m == "!";
    }
    if (Peek().kind != TokenKind::kIdent) return SyntaxError("expected a module call");
    const SceneToken name = Next();
    if (IsPunct("=")) {
      return MakeError(ErrorCode::kUnsupported,
                       "assignments are not supported yet (assigning '" + name.text + "')")
          .At(name.loc);
    }
    COONS_ASSIGN_OR_RETURN(Args args, ParseArgs(name));
    Context childCtx = ctx;
    COONS_RETURN_IF_ERROR(ApplySpecialVariables(args, childCtx));
    COONS_ASSIGN_OR_RETURN(std::vector<csg::NodePtr> children, ParseChildren(childCtx));
    COONS_ASSIGN_OR_RETURN(csg::NodePtr node, Build(args, childCtx, std::move(children)));
    for (const auto& [n, v] : args.named)
      if (!args.used.count(n) && n[0] != '$')
        warnings_.push_back(MakeError(ErrorCode::kInvalidArgument,
                                      args.module + "(): unknown argument '" + n + "' ignored")
                                .At(v.loc));
    // `*` drops the subtree, `%` keeps it out of the model (OpenSCAD shows it only in
    // preview), `!` makes it the whole model.
    if (disabled || background) return std::optional<csg::NodePtr>();
    if (root && !rootModifier_) rootModifier_ = node;
    return std::optional<csg::NodePtr>(node);
  }

  Status ApplySpecialVariables(Args& args, Context& ctx) {
    for (const char* name : {"$fn", "$fa", "$fs"}) {
      const SceneValue* v = args.Get(name);
      if (!v) continue;
      COONS_ASSIGN_OR_RETURN(double x, NumberArg(*v, name));
      if (std::string(name) == "$fn") ctx.fragments.fn = x;
      if (std::string(name) == "$fa") ctx.fragments.fa = x;
      if (std::string(name) == "$fs") ctx.fragments.fs = x;
    }
    return {};
  }

  Result<bool> BoolArg(Args& a, const std::string& name, int index, bool dflt) {
    const SceneValue* v = a.Get(name, index);
    if (!v || v->type == Type::kUndef) return dflt;
    if (v->type != Type::kBool)
      return ArgError(*v, a.module + " " + name + " must be true or false");
    return v->boolean;
  }

  Result<std::optional<double>> OptNumber(Args& a, const std::string& name, int index) {
    const SceneValue* v = a.Get(name, index);
    if (!v || v->type == Type::kUndef) return std::optional<double>();
    COONS_ASSIGN_OR_RETURN(double x, NumberArg(*v, a.module + " " + name));
    return std::optional<double>(x);
  }

  template <typename Spec>
  Result<csg::NodePtr> Leaf(const Args& a, Spec spec) {
    Status s = tessellate::Validate(spec);
    if (!s.ok()) return std::move(s).error().At(a.loc);
    return csg::MakeNode(std::move(spec), a.loc);
  }

  Result<csg::NodePtr> Build(Args& a, const Context& ctx, std::vector<csg::NodePtr> children) {
    const std::string& m = a.module;
    if (m == "cube") {
      tessellate::CubeSpec s;
      if (const SceneValue* v = a.Get("size", 0)) {
        COONS_ASSIGN_OR_RETURN(s.size, Vec3Arg(*v, "cube size", 0.0, true));
        if (v->IsVector() && v->items.size() != 3)
          return ArgError(*v, "cube size must be a number or a vector of 3 numbers");
      }
      COONS_ASSIGN_OR_RETURN(s.center, BoolArg(a, "center", 1, false));
      return Leaf(a, s);
    }
    if (m == "sphere") {
      tessellate::SphereSpec s;
      s.fragments = ctx.fragments;
      COONS_ASSIGN_OR_RETURN(auto r, OptNumber(a, "r", 0));
      COONS_ASSIGN_OR_RETURN(auto d, OptNumber(a, "d", -1));
      s.radius = d ? *d / 2 : r ? *r : 1.0;
      return Leaf(a, s);
    }
    if (m == "cylinder") {
      tessellate::CylinderSpec s;
      s.fragments = ctx.fragments;
      COONS_ASSIGN_OR_RETURN(auto h, OptNumber(a, "h", 0));
      COONS_ASSIGN_OR_RETURN(auto r1, OptNumber(a, "r1", 1));
      COONS_ASSIGN_OR_RETURN(auto r2, OptNumber(a, "r2", 2));
      COONS_ASSIGN_OR_RETURN(auto r, OptNumber(a, "r", -1));
      COONS_ASSIGN_OR_RETURN(auto d, OptNumber(a, "d", -1));
      COONS_ASSIGN_OR_RETURN(auto d1, OptNumber(a, "d1", -1));
      COONS_ASSIGN_OR_RETURN(auto d2, OptNumber(a, "d2", -1));
      COONS_ASSIGN_OR_RETURN(s.center, BoolArg(a, "center", 3, false));
      s.height = h.value_or(1.0);
      double base = d ? *d / 2 : r ? *r : 1.0;
      s.r1 = d1 ? *d1 / 2 : r1 ? *r1 : base;
      s.r2 = d2 ? *d2 / 2 : r2 ? *r2 : base;
      return Leaf(a, s);
    }
    if (m == "polyhedron") return BuildPolyhedron(a);
    if (m == "torus") {
      tessellate::TorusSpec s;
      s.fragments = ctx.fragments;
      COONS_ASSIGN_OR_RETURN(auto r1, OptNumber(a, "r1", 0));
      COONS_ASSIGN_OR_RETURN(auto r2, OptNumber(a, "r2", 1));
      s.majorRadius = r1.value_or(2.0);
      s.minorRadius = r2.value_or(1.0);
      return Leaf(a, s);
    }
    if (m == "import") return BuildImport(a);
    if (m == "translate" || m == "scale" || m == "mirror" || m == "rotate" || m == "multmatrix") {
      COONS_ASSIGN_OR_RETURN(kernel::Transform xf, BuildTransform(a));
      if (!xf.IsFinite()) {
        const SceneValue* v = a.Get(m == "rotate" ? "a" : m == "multmatrix" ? "m" : "v", 0);
        return ArgError(*v, m + " must have finite values");
      }
      return csg::Transformed(xf, std::move(children), a.loc);
    }
    if (m == "union" || m == "group" || m == "render") {
      a.Get("convexity");
      return csg::Union(std::move(children), a.loc);
    }
    if (m == "difference") return csg::Difference(std::move(children), a.loc);
    if (m == "intersection") return csg::Intersection(std::move(children), a.loc);
    if (m == "color") {
      COONS_ASSIGN_OR_RETURN(kernel::Vec4 rgba, BuildColor(a));
      return csg::Color(rgba, std::move(children), a.loc);
    }
    static const std::set<std::string> kLater = {"hull",
                                                 "minkowski",
                                                 "linear_extrude",
                                                 "rotate_extrude",
                                                 "surface",
                                                 "text",
                                                 "projection",
                                                 "resize",
                                                 "offset",
                                                 "circle",
                                                 "square",
                                                 "polygon",
                                                 "roof",
                                                 "fill",
                                                 "children",
                                                 "echo",
                                                 "assert",
                                                 "for",
                                                 "if",
                                                 "intersection_for",
                                                 "let",
                                                 "module",
                                                 "function",
                                                 "include",
                                                 "use"};
    if (kLater.count(m))
      return MakeError(ErrorCode::kUnsupported, "module '" + m + "' is not supported yet")
          .At(a.loc);
    return MakeError(ErrorCode::kParse, "unknown module '" + m + "'").At(a.loc);
  }

  Result<csg::NodePtr> BuildPolyhedron(Args& a) {
    tessellate::PolyhedronSpec s;
    const SceneValue* pts = a.Get("points", 0);
    const SceneValue* faces = a.Get("faces", 1);
    if (!faces) faces = a.Get("triangles");
    if (!pts && !faces) return Leaf(a, std::move(s));  // polyhedron() is empty, as in OpenSCAD
    if (!pts) return MakeError(ErrorCode::kInvalidArgument, "polyhedron needs points").At(a.loc);
    if (!pts->IsVector()) return ArgError(*pts, "polyhedron points must be a vector of 3-vectors");
    for (const SceneValue& p : pts->items) {
      if (!p.IsNumberVector(3) && !p.IsNumberVector(2))
        return ArgError(p, "polyhedron point must be a vector of 3 numbers");
      s.points.emplace_back(p.items[0].number, p.items[1].number,
                            p.items.size() > 2 ? p.items[2].number : 0.0);
    }
    if (!faces) return MakeError(ErrorCode::kInvalidArgument, "polyhedron needs faces").At(a.loc);
    if (!faces->IsVector())
      return ArgError(*faces, "polyhedron faces must be a vector of index lists");
    for (const SceneValue& f : faces->items) {
      if (!f.IsNumberVector())
        return ArgError(f, "polyhedron face must be a vector of point indices");
      std::vector<std::uint32_t> loop;
      for (const SceneValue& i : f.items) {
        if (!(i.number >= 0) || i.number != std::floor(i.number) ||
            i.number >= static_cast<double>(s.points.size()))
          return ArgError(i, "polyhedron face index must be an integer in [0, " +
                                 std::to_string(s.points.size()) + ")");
        loop.push_back(static_cast<std::uint32_t>(i.number));
      }
      if (loop.size() < 3) return ArgError(f, "polyhedron face needs at least 3 points");
      s.faces.push_back(std::move(loop));
    }
    a.Get("convexity", 2);
    return Leaf(a, std::move(s));
  }

  // import("part.stl"): a mesh file, relative to the scene file's folder.
  Result<csg::NodePtr> BuildImport(Args& a) {
    const SceneValue* f = a.Get("file", 0);
    if (!f) return MakeError(ErrorCode::kInvalidArgument, "import needs a file name").At(a.loc);
    if (f->type != Type::kString) return ArgError(*f, "import file must be a string");
    a.Get("convexity", 1);
    std::filesystem::path path(f->string);
    if (path.is_relative()) path = std::filesystem::path(file_).parent_path() / path;
    auto mesh = ReadMesh(path.string(), options_.import);
    if (!mesh.ok()) {
      Error e = std::move(mesh).error();
      // Keep the mesh file's own location when the error is inside it.
      return e.loc() ? e : std::move(e).At(f->loc);
    }
    return csg::FromMesh(std::make_shared<const kernel::Mesh>(std::move(mesh).value()),
                         path.string(), a.loc);
  }

  Result<kernel::Transform> BuildTransform(Args& a) {
    const std::string& m = a.module;
    if (m == "translate") {
      const SceneValue* v = a.Get("v", 0);
      if (!v) return kernel::Transform();
      COONS_ASSIGN_OR_RETURN(Vec3 t, Vec3Arg(*v, "translate vector", 0.0, false));
      return kernel::Transform::Translate(t);
    }
    if (m == "scale") {
      const SceneValue* v = a.Get("v", 0);
      if (!v) return kernel::Transform();
      COONS_ASSIGN_OR_RETURN(Vec3 s, Vec3Arg(*v, "scale factor", 1.0, true));
      return kernel::Transform::Scale(s);
    }
    if (m == "mirror") {
      const SceneValue* v = a.Get("v", 0);
      Vec3 n(1.0, 0.0, 0.0);
      if (v) {
        COONS_ASSIGN_OR_RETURN(n, Vec3Arg(*v, "mirror normal", 0.0, false));
      }
      return kernel::Transform::Mirror(n);
    }
    if (m == "rotate") {
      const SceneValue* angle = a.Get("a", 0);
      const SceneValue* axis = a.Get("v", 1);
      if (!angle) return kernel::Transform();
      if (angle->IsVector()) {
        COONS_ASSIGN_OR_RETURN(Vec3 e, Vec3Arg(*angle, "rotate angles", 0.0, false));
        return kernel::Transform::RotateEuler(e);
      }
      COONS_ASSIGN_OR_RETURN(double deg, NumberArg(*angle, "rotate angle"));
      if (axis && axis->type != Type::kUndef) {
        COONS_ASSIGN_OR_RETURN(Vec3 ax, Vec3Arg(*axis, "rotate axis", 0.0, false));
        return kernel::Transform::RotateAxis(deg, ax);
      }
      return kernel::Transform::RotateEuler(Vec3(0.0, 0.0, deg));
    }
    // multmatrix: 3 or 4 rows of 4 numbers (3 numbers allowed for a linear part), rows
    // missing from the bottom come from the identity.
    const SceneValue* v = a.Get("m", 0);
    if (!v) return kernel::Transform();
    if (!v->IsVector() || v->items.size() < 3 || v->items.size() > 4)
      return ArgError(*v, "multmatrix m must be a 3x4 or 4x4 matrix");
    double rows[4][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
    for (std::size_t r = 0; r < v->items.size(); ++r) {
      const SceneValue& row = v->items[r];
      if (!row.IsNumberVector() || row.items.size() < 3 || row.items.size() > 4)
        return ArgError(row, "multmatrix row must have 3 or 4 numbers");
      for (std::size_t c = 0; c < row.items.size(); ++c) rows[r][c] = row.items[c].number;
    }
    return kernel::Transform::FromRows(rows);
  }

  Result<kernel::Vec4> BuildColor(Args& a) {
    const SceneValue* c = a.Get("c", 0);
    const SceneValue* alpha = a.Get("alpha", 1);
    kernel::Vec4 rgba(1.0, 1.0, 0.0, 1.0);  // OpenSCAD's default colour is yellow-ish; keep it
    if (c) {
      if (c->IsNumberVector(3) || c->IsNumberVector(4)) {
        rgba = kernel::Vec4(c->items[0].number, c->items[1].number, c->items[2].number,
                            c->items.size() == 4 ? c->items[3].number : 1.0);
      } else if (c->type == Type::kString) {
        std::optional<kernel::Vec4> named = LookupColor(c->string);
        if (!named) return ArgError(*c, "color name is not a known CSS/SVG colour or #hex");
        rgba = *named;
      } else {
        return ArgError(*c, "color must be a name, \"#rrggbb\" or a vector of 3 or 4 numbers");
      }
    }
    if (alpha && alpha->type != Type::kUndef) {
      COONS_ASSIGN_OR_RETURN(rgba.a, NumberArg(*alpha, "color alpha"));
    }
    return rgba;
  }

  std::vector<SceneToken> toks_;
  std::string file_;
  const SceneReadOptions& options_;
  std::size_t pos_ = 0;
  std::size_t depth_ = 0;      // statements nesting here, see Nesting
  std::size_t exprDepth_ = 0;  // expressions nesting here (within one statement)
  std::vector<Error> warnings_;
  csg::NodePtr rootModifier_;
};

}  // namespace

Result<Scene> ParseScene(const std::string& text, const std::string& fileName,
                         const SceneReadOptions& options) {
  COONS_ASSIGN_OR_RETURN(std::vector<SceneToken> tokens, LexScene(text, fileName));
  Parser parser(std::move(tokens), fileName, options);
  // The parser recurses per nesting level, and kMaxNestingDepth levels of statements (and as
  // many of expressions) take far more than a thread's usual stack in a Debug build with
  // sanitizers (several KB a level): it runs on a stack sized for the limit.
  std::optional<Result<Scene>> scene;
  COONS_RETURN_IF_ERROR(kernel::RunWithLargeStack([&] { scene.emplace(parser.ParseFile()); }));
  return std::move(*scene);
}

Result<Scene> ReadScene(const std::string& path, const SceneReadOptions& options) {
  COONS_ASSIGN_OR_RETURN(std::string text, ReadFile(path));
  return ParseScene(text, path, options);
}

}  // namespace coons::io
