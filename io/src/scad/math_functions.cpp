// The math built-ins: abs, sign, the degree trigonometry, rounding, logarithms, powers,
// min/max, norm, cross and rands, with OpenSCAD's checks and warnings.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

#include "coons/kernel/math.h"
#include "degree_reduction.h"
#include "function_args.h"

namespace coons::io::scad {
namespace {

constexpr double kRadToDeg = 57.2957795130823208767;
constexpr double kDegToRad = 0.017453292519943295769;
constexpr double kSqrt1_3 = 0.57735026918962573106;
constexpr double kSqrt3 = 1.73205080756887729353;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Beyond this OpenSCAD's reduction by whole turns has lost every digit: NaN.
constexpr double kTrigHuge = 67108864.0 * 360.0 * 67108864.0;

// tan in degrees, exact at multiples of 30 and 45 degrees, with OpenSCAD's signed zeros and
// infinities at multiples of 90.
double TanDegrees(double x) {
  const double cycles = std::floor(x / 180.0);
  if (!(x < 180.0 && x >= 0.0)) {
    if (!(x < kTrigHuge && x > -kTrigHuge)) return std::numeric_limits<double>::quiet_NaN();
    x -= 180.0 * cycles;
  }
  const bool odd = std::fmod(cycles, 2.0) != 0.0;
  const bool oppose = x > 90.0;
  if (oppose) x = 180.0 - x;
  if (x == 0.0) {
    x = odd ? -0.0 : 0.0;
  } else if (x == 30.0) {
    x = kSqrt1_3;
  } else if (x == 45.0) {
    x = 1.0;
  } else if (x == 60.0) {
    x = kSqrt3;
  } else if (x == 90.0) {
    x = odd ? -kInf : kInf;
  } else {
    x = std::tan(x * kDegToRad);
  }
  return oppose ? -x : x;
}

// The inverses return whole degrees when the forward function maps them back exactly.
double AsinDegrees(double x) {
  const double degs = std::asin(x) * kRadToDeg;
  const double whole = std::round(degs);
  return kernel::SinDegrees(whole) == x ? whole : degs;
}

double AcosDegrees(double x) {
  const double degs = std::acos(x) * kRadToDeg;
  const double whole = std::round(degs);
  return kernel::CosDegrees(whole) == x ? whole : degs;
}

double AtanDegrees(double x) {
  const double degs = std::atan(x) * kRadToDeg;
  const double whole = std::round(degs);
  return TanDegrees(whole) == x ? whole : degs;
}

double Atan2Degrees(double y, double x) {
  const double degs = std::atan2(y, x) * kRadToDeg;
  const double whole = std::round(degs);
  return std::fabs(degs - whole) < 3.0e-14 ? whole : degs;
}

template <double (*F)(double)>
Result<Value> Unary(FunctionCall& call) {
  if (!CheckTypes(call, {Value::Type::kNumber})) return Value();
  return Value::Number(F(call.args[0].value.AsNumber()));
}

template <double (*F)(double, double)>
Result<Value> Binary(FunctionCall& call) {
  if (!CheckTypes(call, {Value::Type::kNumber, Value::Type::kNumber})) return Value();
  return Value::Number(F(call.args[0].value.AsNumber(), call.args[1].value.AsNumber()));
}

double Abs(double x) { return std::fabs(x); }
double Sign(double x) { return x < 0 ? -1.0 : (x > 0 ? 1.0 : 0.0); }
double Sin(double x) { return SinDegreesFast(x); }
double Cos(double x) { return CosDegreesFast(x); }
double Floor(double x) { return std::floor(x); }
double Round(double x) { return std::round(x); }
double Ceil(double x) { return std::ceil(x); }
double Ln(double x) { return std::log(x); }
double Exp(double x) { return std::exp(x); }
double Sqrt(double x) { return std::sqrt(x); }
double Pow(double x, double y) { return std::pow(x, y); }

// min() and max() take numbers, or one vector of numbers; any other value stops them.
bool MinMaxArguments(FunctionCall& call, std::vector<double>& out) {
  if (call.args.empty()) {
    WarnArgCount(call, "at least 1");
    return false;
  }
  if (call.args.size() == 1 && call.args[0].value.IsVector()) {
    const Value::Vector& items = call.args[0].value.AsVector();
    if (items.empty()) {
      std::string text(call.name);
      text +=
          "() number of parameters does not match: expected at least 1 vector element, "
          "found 0";
      call.diag.Warning(std::move(text), call.loc);
      return false;
    }
    for (std::size_t i = 0; i < items.size(); ++i) {
      if (!items[i].IsNumber()) {
        WarnArgType(call, "vector element " + std::to_string(i), items[i], Value::Type::kNumber);
        return false;
      }
      out.push_back(items[i].AsNumber());
    }
    return true;
  }
  for (std::size_t i = 0; i < call.args.size(); ++i) {
    const Value& v = call.args[i].value;
    if (!v.IsNumber()) {
      WarnArgType(call, "argument " + std::to_string(i), v, Value::Type::kNumber);
      return false;
    }
    out.push_back(v.AsNumber());
  }
  return true;
}

// OpenSCAD's (Python's) hash of a double, modulo 2^31 - 1: what seeds rands().
std::int32_t HashDouble(double v) {
  constexpr int kBits = 31;
  constexpr std::uint32_t kModulus = (std::uint32_t{1} << kBits) - 1;
  if (!std::isfinite(v)) {
    if (std::isinf(v)) return v > 0 ? 314159 : -314159;
    return 0;
  }
  int e = 0;
  double m = std::frexp(v, &e);
  int sign = 1;
  if (m < 0) {
    sign = -1;
    m = -m;
  }
  std::uint32_t x = 0;
  while (m != 0.0) {
    x = ((x << 28) & kModulus) | x >> (kBits - 28);
    m *= 268435456.0;  // 2^28
    e -= 28;
    const auto y = static_cast<std::uint32_t>(m);
    m -= y;
    x += y;
    if (x >= kModulus) x -= kModulus;
  }
  e = e >= 0 ? e % kBits : kBits - 1 - ((-1 - e) % kBits);
  x = ((x << e) & kModulus) | x >> (kBits - e);
  x = x * static_cast<std::uint32_t>(sign);
  return static_cast<std::int32_t>(x);
}

// A 64-bit mix (splitmix64) that turns the evaluation's random state into the next seed.
std::uint64_t NextSeed(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

std::string PrintfF(double v) {
  // boost::format's "%1f" as OpenSCAD prints the reset bounds: printf's %f.
  const int n = std::snprintf(nullptr, 0, "%f", v);
  std::string text(static_cast<std::size_t>(n), '\0');
  std::snprintf(text.data(), text.size() + 1, "%f", v);
  return text;
}

}  // namespace

Result<Value> BuiltinAbs(FunctionCall& call) { return Unary<Abs>(call); }
Result<Value> BuiltinSign(FunctionCall& call) { return Unary<Sign>(call); }
Result<Value> BuiltinSin(FunctionCall& call) { return Unary<Sin>(call); }
Result<Value> BuiltinCos(FunctionCall& call) { return Unary<Cos>(call); }
Result<Value> BuiltinTan(FunctionCall& call) { return Unary<TanDegrees>(call); }
Result<Value> BuiltinAsin(FunctionCall& call) { return Unary<AsinDegrees>(call); }
Result<Value> BuiltinAcos(FunctionCall& call) { return Unary<AcosDegrees>(call); }
Result<Value> BuiltinAtan(FunctionCall& call) { return Unary<AtanDegrees>(call); }
Result<Value> BuiltinAtan2(FunctionCall& call) { return Binary<Atan2Degrees>(call); }
Result<Value> BuiltinFloor(FunctionCall& call) { return Unary<Floor>(call); }
Result<Value> BuiltinRound(FunctionCall& call) { return Unary<Round>(call); }
Result<Value> BuiltinCeil(FunctionCall& call) { return Unary<Ceil>(call); }
Result<Value> BuiltinLn(FunctionCall& call) { return Unary<Ln>(call); }
Result<Value> BuiltinExp(FunctionCall& call) { return Unary<Exp>(call); }
Result<Value> BuiltinSqrt(FunctionCall& call) { return Unary<Sqrt>(call); }
Result<Value> BuiltinPow(FunctionCall& call) { return Binary<Pow>(call); }

std::span<const NumberFunction> NumberFunctions() {
  // The functions the handlers above apply through Unary<F>.
  static constexpr NumberFunction kTable[] = {
      {"abs", Abs},        {"sign", Sign},        {"sin", Sin},          {"cos", Cos},
      {"tan", TanDegrees}, {"asin", AsinDegrees}, {"acos", AcosDegrees}, {"atan", AtanDegrees},
      {"floor", Floor},    {"round", Round},      {"ceil", Ceil},        {"ln", Ln},
      {"exp", Exp},        {"sqrt", Sqrt},
  };
  return kTable;
}

Result<Value> BuiltinLog(FunctionCall& call) {
  // log(x) is base 10; log(b, x) base b.
  if (call.args.size() == 1) {
    if (!CheckTypes(call, {Value::Type::kNumber})) return Value();
    return Value::Number(std::log(call.args[0].value.AsNumber()) / std::log(10.0));
  }
  if (!CheckTypes(call, {Value::Type::kNumber, Value::Type::kNumber})) return Value();
  return Value::Number(std::log(call.args[1].value.AsNumber()) /
                       std::log(call.args[0].value.AsNumber()));
}

Result<Value> BuiltinMin(FunctionCall& call) {
  std::vector<double> values;
  if (!MinMaxArguments(call, values)) return Value();
  return Value::Number(*std::min_element(values.begin(), values.end()));
}

Result<Value> BuiltinMax(FunctionCall& call) {
  std::vector<double> values;
  if (!MinMaxArguments(call, values)) return Value();
  return Value::Number(*std::max_element(values.begin(), values.end()));
}

Result<Value> BuiltinNorm(FunctionCall& call) {
  if (!CheckTypes(call, {Value::Type::kVector})) return Value();
  double sum = 0.0;
  for (const Value& v : call.args[0].value.AsVector()) {
    if (!v.IsNumber()) {
      call.diag.Warning("Incorrect arguments to norm()", call.loc);
      return Value();
    }
    sum += v.AsNumber() * v.AsNumber();
  }
  return Value::Number(std::sqrt(sum));
}

Result<Value> BuiltinCross(FunctionCall& call) {
  if (!CheckTypes(call, {Value::Type::kVector, Value::Type::kVector})) return Value();
  const Value::Vector& a = call.args[0].value.AsVector();
  const Value::Vector& b = call.args[1].value.AsVector();
  auto num = [](const Value& v) { return v.IsNumber() ? v.AsNumber() : 0.0; };
  if (a.size() == 2 && b.size() == 2) {
    // The 2D cross product is the z of the 3D one (OpenSCAD reads non-numbers as 0 here).
    return Value::Number(num(a[0]) * num(b[1]) - num(a[1]) * num(b[0]));
  }
  if (a.size() != 3 || b.size() != 3) {
    call.diag.Warning("Invalid vector size of parameter for cross()", call.loc);
    return Value();
  }
  for (int i = 0; i < 3; ++i) {
    if (!a[i].IsNumber() || !b[i].IsNumber()) {
      call.diag.Warning("Invalid value in parameter vector for cross()", call.loc);
      return Value();
    }
    const double x = a[i].AsNumber();
    const double y = b[i].AsNumber();
    if (std::isnan(x) || std::isnan(y)) {
      call.diag.Warning("Invalid value (NaN) in parameter vector for cross()", call.loc);
      return Value();
    }
    if (std::isinf(x) || std::isinf(y)) {
      call.diag.Warning("Invalid value (INF) in parameter vector for cross()", call.loc);
      return Value();
    }
  }
  const double a0 = a[0].AsNumber(), a1 = a[1].AsNumber(), a2 = a[2].AsNumber();
  const double b0 = b[0].AsNumber(), b1 = b[1].AsNumber(), b2 = b[2].AsNumber();
  return Value::Vec(Value::Vector{Value::Number(a1 * b2 - a2 * b1),
                                  Value::Number(a2 * b0 - a0 * b2),
                                  Value::Number(a0 * b1 - a1 * b0)});
}

Result<Value> BuiltinRands(FunctionCall& call) {
  // rands(min, max, count[, seed]). Seeded, the numbers are OpenSCAD's to the last bit: a
  // Mersenne Twister seeded with OpenSCAD's hash of the seed, drawn through
  // uniform_real_distribution. Unseeded, the seed comes from the evaluation's random state.
  if (call.args.size() < 3 || call.args.size() > 4) {
    WarnArgCount(call, "3 or 4");
    return Value();
  }
  const bool seeded = call.args.size() == 4;
  if (seeded
          ? !CheckTypes(call, {Value::Type::kNumber, Value::Type::kNumber, Value::Type::kNumber,
                               Value::Type::kNumber})
          : !CheckTypes(call, {Value::Type::kNumber, Value::Type::kNumber, Value::Type::kNumber})) {
    return Value();
  }
  double min = call.args[0].value.AsNumber();
  if (!std::isfinite(min)) {
    call.diag.Warning("rands() range min cannot be infinite", call.loc);
    min = -std::numeric_limits<double>::max() / 2;
    call.diag.Warning("resetting to " + PrintfF(min), FileLoc{});
  }
  double max = call.args[1].value.AsNumber();
  if (!std::isfinite(max)) {
    call.diag.Warning("rands() range max cannot be infinite", call.loc);
    max = std::numeric_limits<double>::max() / 2;
    call.diag.Warning("resetting to " + PrintfF(max), FileLoc{});
  }
  if (max < min) std::swap(min, max);
  double countD = std::fabs(call.args[2].value.AsNumber());
  if (!std::isfinite(countD)) {
    call.diag.Warning("rands() cannot create an infinite number of results", call.loc);
    call.diag.Warning("resetting number of results to 1", FileLoc{});
    countD = 1;
  }
  if (countD >= static_cast<double>(kMaxListElements) + 1.0) {
    return LimitError(call, "number of results", kMaxListElements);
  }
  const auto count = static_cast<std::size_t>(countD);
  const std::uint32_t seed =
      seeded ? static_cast<std::uint32_t>(HashDouble(call.args[3].value.AsNumber()))
             : static_cast<std::uint32_t>(NextSeed(call.randomState));
  std::mt19937 engine(seed);
  Value::Vector out;
  out.reserve(count);
  if (min >= max) {  // uniform_real_distribution needs min < max
    for (std::size_t i = 0; i < count; ++i) out.push_back(Value::Number(min));
  } else {
    std::uniform_real_distribution<double> distribution(min, max);
    for (std::size_t i = 0; i < count; ++i) out.push_back(Value::Number(distribution(engine)));
  }
  return Value::Vec(std::move(out));
}

}  // namespace coons::io::scad
