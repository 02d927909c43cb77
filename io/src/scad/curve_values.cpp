// Curves as scene values: the six curve functions and the conversion back to a curve (see
// curve_values.h for the value form). Every check is the curve library's own: the function
// builds the curve once so that a bad argument stops the scene at the call, and a module that
// takes the value builds it again (values are plain vectors; nothing is cached across them).
#include "curve_values.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <vector>

#include "coons/curves/bezier_curve.h"
#include "coons/curves/interpolating_splines.h"
#include "module_support.h"

namespace coons::io::scad {
namespace {

using curves::BSplineCurve;
using kernel::Vec3;

Error Invalid(std::string message) {
  return Error(ErrorCode::kInvalidArgument, std::move(message));
}

// "bspline points" etc.: the name every message of one field starts with.
std::string Field(std::string_view kind, std::string_view field) {
  return std::string(kind) + " " + std::string(field);
}

Result<std::vector<Vec3>> Points(const Value& v, std::string_view kind, std::string_view field,
                                 std::size_t minCount) {
  if (!v.IsVector())
    return Invalid(Field(kind, field) + " must be a vector of [x, y] or [x, y, z] points (got " +
                   v.ToEchoString(256).value_or("...") + ")");
  std::vector<Vec3> out;
  for (const Value& p : v.AsVector()) {
    double xyz[3];
    if (!GetVec3(p, xyz, 0.0) || !std::isfinite(xyz[0]) || !std::isfinite(xyz[1]) ||
        !std::isfinite(xyz[2]))
      return Invalid(Field(kind, field) + "[" + std::to_string(out.size()) +
                     "] must be a point of 2 or 3 finite numbers (got " +
                     p.ToEchoString(256).value_or("...") + ")");
    out.emplace_back(xyz[0], xyz[1], xyz[2]);
  }
  if (out.size() < minCount)
    return Invalid(std::string(kind) + " needs at least " + std::to_string(minCount) + " " +
                   std::string(field) + ", got " + std::to_string(out.size()));
  return out;
}

Result<std::vector<double>> Numbers(const Value& v, std::string_view kind, std::string_view field) {
  if (!v.IsVector())
    return Invalid(Field(kind, field) + " must be a vector of numbers (got " +
                   v.ToEchoString(256).value_or("...") + ")");
  std::vector<double> out;
  for (const Value& x : v.AsVector()) {
    if (!x.IsNumber() || !std::isfinite(x.AsNumber()))
      return Invalid(Field(kind, field) + "[" + std::to_string(out.size()) +
                     "] must be a finite number (got " + x.ToEchoString(256).value_or("...") + ")");
    out.push_back(x.AsNumber());
  }
  return out;
}

Result<double> Finite(const Value& v, std::string_view kind, std::string_view field) {
  if (!v.IsNumber() || !std::isfinite(v.AsNumber()))
    return Invalid(Field(kind, field) + " must be a finite number (got " +
                   v.ToEchoString(256).value_or("...") + ")");
  return v.AsNumber();
}

// Undef gives min(3, points - 1), the highest degree up to cubic that the points allow.
Result<int> Degree(const Value& v, std::string_view kind, std::size_t pointCount) {
  if (v.IsUndef()) return static_cast<int>(std::clamp<std::size_t>(pointCount, 2, 4) - 1);
  const double d = v.IsNumber() ? v.AsNumber() : NAN;
  if (!(d >= 1 && d <= curves::kMaxDegree && d == std::floor(d)))
    return Invalid(Field(kind, "degree") + " must be an integer in [1, " +
                   std::to_string(curves::kMaxDegree) + "] (got " +
                   v.ToEchoString(256).value_or("...") + ")");
  return static_cast<int>(d);
}

// The library's message with the function named: "bspline: knots not non-decreasing: ...".
template <typename T>
Result<T> Named(Result<T> r, std::string_view kind) {
  if (r.ok()) return r;
  return Error(r.error().code(), std::string(kind) + ": " + r.error().message());
}

Result<BSplineCurve> SplineCurve(std::string_view kind, const Value& points, const Value& weights,
                                 const Value& degree, const Value& knots) {
  COONS_ASSIGN_OR_RETURN(std::vector<Vec3> p, Points(points, kind, "points", 2));
  COONS_ASSIGN_OR_RETURN(int deg, Degree(degree, kind, p.size()));
  std::vector<double> w;
  if (!weights.IsUndef()) {
    COONS_ASSIGN_OR_RETURN(w, Numbers(weights, kind, "weights"));
    if (w.size() != p.size())
      return Invalid(std::string(kind) +
                     " needs one weight per point: " + std::to_string(w.size()) + " weights for " +
                     std::to_string(p.size()) + " points");
  }
  if (knots.IsUndef())
    return Named(BSplineCurve::CreateClampedUniform(deg, std::move(p), std::move(w)), kind);
  COONS_ASSIGN_OR_RETURN(std::vector<double> k, Numbers(knots, kind, "knots"));
  return Named(BSplineCurve::Create(deg, std::move(k), std::move(p), std::move(w)), kind);
}

Result<BSplineCurve> HermiteCurve(const Value& points, const Value& tangents) {
  COONS_ASSIGN_OR_RETURN(std::vector<Vec3> p, Points(points, "hermite", "points", 2));
  COONS_ASSIGN_OR_RETURN(std::vector<Vec3> t, Points(tangents, "hermite", "tangents", 0));
  if (t.size() != p.size())
    return Invalid("hermite needs one tangent per point: " + std::to_string(t.size()) +
                   " tangents for " + std::to_string(p.size()) + " points");
  // Unit parameter steps; the tangent at an interior point is shared by both segments.
  std::vector<double> params(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) params[i] = static_cast<double>(i);
  std::span<const Vec3> all(t);
  return Named(curves::HermiteSpline(params, p, all.first(t.size() - 1), all.subspan(1)),
               "hermite");
}

// Tagged value fields (after "curve" and the kind), by position; missing ones are undef.
const Value& At(const Value::Vector& items, std::size_t i) {
  static const Value kUndef;
  return i + 2 < items.size() ? items[i + 2] : kUndef;
}

Result<BSplineCurve> FromFields(std::string_view kind, const Value::Vector& items) {
  if (kind == "bezier") {
    COONS_ASSIGN_OR_RETURN(std::vector<Vec3> p, Points(At(items, 0), kind, "points", 2));
    auto bezier = Named(curves::BezierCurve::Create(std::move(p)), kind);
    if (!bezier.ok()) return std::move(bezier).error();
    return Named(bezier->ToBSpline(), kind);
  }
  if (kind == "bspline")
    return SplineCurve(kind, At(items, 0), Value(), At(items, 1), At(items, 2));
  if (kind == "nurbs")
    return SplineCurve(kind, At(items, 0), At(items, 1), At(items, 2), At(items, 3));
  if (kind == "hermite") return HermiteCurve(At(items, 0), At(items, 1));
  if (kind == "cardinal" || kind == "catmull_rom") {
    COONS_ASSIGN_OR_RETURN(std::vector<Vec3> p, Points(At(items, 0), kind, "points", 4));
    const Value& k = At(items, 1);
    const bool cardinal = kind == "cardinal";
    double x = 0.0;
    if (!k.IsUndef()) {
      COONS_ASSIGN_OR_RETURN(x, Finite(k, kind, cardinal ? "tension" : "alpha"));
    }
    if (cardinal) return Named(curves::CardinalSpline(p, x), kind);
    return Named(curves::CatmullRomSpline(p, x), kind);
  }
  return Invalid("unknown curve kind \"" + std::string(kind) +
                 "\" (bezier, bspline, nurbs, hermite, cardinal, catmull_rom)");
}

// ---- The functions. Arguments bind by name as a module's do (bspline(p, knots = k)).

Value Tagged(std::string_view kind, std::vector<Value> fields) {
  Value::Vector items{Value::String("curve"), Value::String(std::string(kind))};
  for (Value& f : fields) items.push_back(std::move(f));
  return Value::Vec(std::move(items));
}

Value NumberVector(const std::vector<double>& xs) {
  Value::Vector items;
  for (double x : xs) items.push_back(Value::Number(x));
  return Value::Vec(std::move(items));
}

template <std::size_t N>
std::array<Value, N> Bind(FunctionCall& call, const std::array<std::string_view, N>& params) {
  BoundArguments b = BindArguments(call.args, params, call.loc, call.diag);
  std::array<Value, N> out;
  for (std::size_t i = 0; i < N; ++i)
    if (b.values[i]) out[i] = *b.values[i];
  return out;
}

// The value, or the build error located at the call.
Result<Value> Checked(FunctionCall& call, Value tagged) {
  auto curve = FromFields(tagged.AsVector()[1].AsString(), tagged.AsVector());
  if (!curve.ok()) return Error(curve.error()).At(call.loc);
  return tagged;
}

Result<Value> BezierFunction(FunctionCall& call) {
  auto a = Bind<1>(call, {"points"});
  return Checked(call, Tagged("bezier", {a[0]}));
}

Result<Value> BSplineFunction(FunctionCall& call, std::string_view kind) {
  const bool rational = kind == "nurbs";
  auto a = rational ? Bind<4>(call, {"points", "weights", "degree", "knots"}) : [&] {
    auto b = Bind<3>(call, {"points", "degree", "knots"});
    return std::array<Value, 4>{b[0], Value(), b[1], b[2]};
  }();
  if (rational && a[1].IsUndef())
    return Error(Invalid("nurbs needs weights (one per point; bspline() is the curve without)"))
        .At(call.loc);
  auto curve = SplineCurve(kind, a[0], a[1], a[2], a[3]);
  if (!curve.ok()) return Error(curve.error()).At(call.loc);
  // The value records the degree and knots the curve has, so that it echoes in full.
  Value degree = Value::Number(curve->Degree());
  Value knots = NumberVector(curve->Knots());
  if (rational) return Tagged(kind, {a[0], a[1], degree, knots});
  return Tagged(kind, {a[0], degree, knots});
}

Result<Value> BSplineOnly(FunctionCall& call) { return BSplineFunction(call, "bspline"); }
Result<Value> NurbsFunction(FunctionCall& call) { return BSplineFunction(call, "nurbs"); }

Result<Value> HermiteFunction(FunctionCall& call) {
  auto a = Bind<2>(call, {"points", "tangents"});
  return Checked(call, Tagged("hermite", {a[0], a[1]}));
}

Result<Value> CardinalFunction(FunctionCall& call) {
  auto a = Bind<2>(call, {"points", "tension"});
  return Checked(call, Tagged("cardinal", {a[0], a[1].IsUndef() ? Value::Number(0.0) : a[1]}));
}

Result<Value> CatmullRomFunction(FunctionCall& call) {
  auto a = Bind<2>(call, {"points", "alpha"});
  return Checked(call, Tagged("catmull_rom", {a[0], a[1].IsUndef() ? Value::Number(0.0) : a[1]}));
}

constexpr BuiltinFunction kCurveFunctions[] = {
    {"bezier", BezierFunction},     {"bspline", BSplineOnly},
    {"nurbs", NurbsFunction},       {"hermite", HermiteFunction},
    {"cardinal", CardinalFunction}, {"catmull_rom", CatmullRomFunction},
};

}  // namespace

std::span<const BuiltinFunction> CurveFunctions() { return kCurveFunctions; }

bool IsCurveValue(const Value& v) {
  return v.IsVector() && !v.AsVector().empty() && v.AsVector()[0].IsString() &&
         v.AsVector()[0].AsString() == "curve";
}

Result<BSplineCurve> CurveFromValue(const Value& v, std::string_view what) {
  if (IsCurveValue(v)) {
    const Value::Vector& items = v.AsVector();
    if (items.size() < 2 || !items[1].IsString())
      return Invalid(std::string(what) + ": a curve value needs its kind after \"curve\" (got " +
                     v.ToEchoString(256).value_or("...") + ")");
    auto curve = FromFields(items[1].AsString(), items);
    if (!curve.ok())
      return Error(curve.error().code(), std::string(what) + ": " + curve.error().message());
    return curve;
  }
  if (v.IsVector() && v.AsVector().size() >= 2 && v.AsVector()[0].IsVector()) {
    auto points = Points(v, what, "polyline", 2);
    if (!points.ok()) return std::move(points).error();
    return BSplineCurve::CreateClampedUniform(1, std::move(points).value());
  }
  return Invalid(std::string(what) +
                 " must be a curve (bezier(...), bspline(...), nurbs(...), hermite(...), "
                 "cardinal(...), catmull_rom(...)) or a vector of at least 2 points (got " +
                 v.ToEchoString(256).value_or("...") + ")");
}

}  // namespace coons::io::scad
