// The scene language's built-in functions. Expected values are derived by hand (exact trig
// values, products) or taken from OpenSCAD's documentation and the .echo expectations of its
// regression corpus (search-tests, min-max-tests, chr/ord-tests, rands, lookup-tests, ...).

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "scad/builtins.h"
#include "scad/value.h"

namespace coons::io::scad {
namespace {

Value N(double d) { return Value::Number(d); }
Value S(std::string s) { return Value::String(std::move(s)); }
Value V(std::initializer_list<double> xs) {
  Value::Vector items;
  for (double x : xs) items.push_back(N(x));
  return Value::Vec(std::move(items));
}
Value L(std::initializer_list<Value> xs) { return Value::Vec(Value::Vector(xs)); }

const double kInf = std::numeric_limits<double>::infinity();
const double kNan = std::numeric_limits<double>::quiet_NaN();

struct Outcome {
  Value value;
  std::vector<std::string> warnings;
  std::optional<Error> error;
  std::string Echo() const { return value.ToEchoString(); }
};

Outcome Call(std::string_view name, std::vector<Value> args, std::uint64_t state = 7) {
  Diagnostics diag;
  std::vector<Argument> arguments;
  for (Value& v : args) arguments.push_back({"", std::move(v), {}});
  FunctionCall call{name, FileLoc{"t.scad", 3, 5}, std::move(arguments), diag, state};
  Outcome out;
  for (const BuiltinFunction& f : BuiltinFunctions()) {
    if (f.name != name) continue;
    Result<Value> r = f.handler(call);
    if (r.ok()) {
      out.value = *r;
    } else {
      out.error = r.error();
    }
    for (const auto& d : diag.items()) out.warnings.push_back(d.message);
    return out;
  }
  ADD_FAILURE() << "no built-in function " << name;
  return out;
}

using Strings = std::vector<std::string>;

TEST(ScadBuiltinFunctions, RegistryHasOneEntryPerFunction) {
  const char* expected[] = {
      "abs",     "sign",       "sin",     "cos",    "tan",       "asin",    "acos",
      "atan",    "atan2",      "floor",   "round",  "ceil",      "ln",      "log",
      "exp",     "pow",        "sqrt",    "min",    "max",       "norm",    "cross",
      "rands",   "str",        "chr",     "ord",    "len",       "concat",  "lookup",
      "search",  "is_undef",   "is_bool", "is_num", "is_string", "is_list", "is_function",
      "version", "version_num"};
  for (const char* name : expected) {
    int count = 0;
    for (const BuiltinFunction& f : BuiltinFunctions()) count += f.name == name;
    EXPECT_EQ(count, 1) << name;
  }
}

TEST(ScadBuiltinFunctions, DegreeTrigIsExactAtSpecialAngles) {
  EXPECT_EQ(Call("sin", {N(30)}).value, N(0.5));
  EXPECT_EQ(Call("sin", {N(150)}).value, N(0.5));
  EXPECT_EQ(Call("sin", {N(-90)}).value, N(-1));
  EXPECT_EQ(Call("sin", {N(180)}).value, N(0));
  EXPECT_EQ(Call("cos", {N(60)}).value, N(0.5));
  EXPECT_EQ(Call("cos", {N(45)}).value, N(std::sqrt(2.0) / 2));
  EXPECT_EQ(Call("cos", {N(90)}).value, N(0));
  EXPECT_EQ(Call("tan", {N(45)}).value, N(1));
  EXPECT_EQ(Call("tan", {N(-135)}).value, N(1));
  EXPECT_EQ(Call("tan", {N(60)}).value, N(std::sqrt(3.0)));
  EXPECT_EQ(Call("tan", {N(-150)}).value, N(std::sqrt(3.0) / 3));
  EXPECT_EQ(Call("tan", {N(90)}).value, N(kInf));
  // trig-tests: tan(180) is -0 and tan(0) +0.
  EXPECT_TRUE(std::signbit(Call("tan", {N(180)}).value.AsNumber()));
  EXPECT_FALSE(std::signbit(Call("tan", {N(0)}).value.AsNumber()));
  EXPECT_EQ(Call("asin", {N(0.5)}).value, N(30));
  EXPECT_EQ(Call("acos", {N(-0.5)}).value, N(120));
  EXPECT_EQ(Call("atan", {N(1)}).value, N(45));
  EXPECT_EQ(Call("atan2", {N(1), N(-1)}).value, N(135));
  EXPECT_TRUE(std::isnan(Call("sin", {N(kInf)}).value.AsNumber()));
  // The inverse checks of trig-tests over whole degrees.
  for (int a = -90; a <= 90; ++a) {
    const Value s = Call("sin", {N(a)}).value;
    EXPECT_EQ(Call("asin", {s}).value, N(a)) << a;
  }
  for (int a = -180; a < 180; ++a) {
    EXPECT_EQ(Call("atan2", {Call("sin", {N(a)}).value, Call("cos", {N(a)}).value}).value, N(a))
        << a;
  }
}

TEST(ScadBuiltinFunctions, MathAndWarnings) {
  EXPECT_EQ(Call("abs", {N(-3)}).value, N(3));
  EXPECT_EQ(Call("sign", {N(-0.1)}).value, N(-1));
  EXPECT_EQ(Call("round", {N(2.5)}).value, N(3));
  EXPECT_EQ(Call("round", {N(-2.5)}).value, N(-3));
  EXPECT_EQ(Call("floor", {N(-1.5)}).value, N(-2));
  EXPECT_EQ(Call("ceil", {N(1.2)}).value, N(2));
  EXPECT_EQ(Call("log", {N(1000)}).value, N(std::log(1000.0) / std::log(10.0)));
  EXPECT_EQ(Call("log", {N(2), N(8)}).value, N(3));
  EXPECT_EQ(Call("ln", {N(1)}).value, N(0));
  EXPECT_EQ(Call("pow", {N(2), N(0.5)}).value, N(std::sqrt(2.0)));
  EXPECT_EQ(Call("norm", {V({3, 4})}).value, N(5));
  Outcome bad = Call("abs", {S("x")});
  EXPECT_TRUE(bad.value.IsUndef());
  EXPECT_EQ(bad.warnings, Strings{"abs() parameter could not be converted: argument 0: expected "
                                  "number, found string (\"x\")"});
  EXPECT_EQ(Call("norm", {}).warnings,
            Strings{"norm() number of parameters does not match: expected 1, found 0"});
  EXPECT_EQ(Call("norm", {L({N(1), S("a")})}).warnings, Strings{"Incorrect arguments to norm()"});
  EXPECT_EQ(Call("norm", {Value::FromRange({1, 1, 4})}).warnings,
            Strings{"norm() parameter could not be converted: argument 0: expected vector, found "
                    "range ([1 : 1 : 4])"});
}

TEST(ScadBuiltinFunctions, MinMaxAsTheCorpus) {
  EXPECT_EQ(Call("min", {N(2), N(1), N(0)}).value, N(0));
  EXPECT_EQ(Call("max", {V({2, 4, 3, 5, 1, 0})}).value, N(5));
  EXPECT_EQ(Call("min", {V({0})}).value, N(0));
  EXPECT_EQ(Call("min", {}).warnings,
            Strings{"min() number of parameters does not match: expected at least 1, found 0"});
  EXPECT_EQ(Call("max", {L({})}).warnings,
            Strings{"max() number of parameters does not match: expected at least 1 vector "
                    "element, found 0"});
  EXPECT_EQ(Call("min", {S("a"), S("b")}).warnings,
            Strings{"min() parameter could not be converted: argument 0: expected number, found "
                    "string (\"a\")"});
  EXPECT_EQ(Call("max", {Value()}).warnings,
            Strings{"max() parameter could not be converted: argument 0: expected number, found "
                    "undefined (undef)"});
}

TEST(ScadBuiltinFunctions, Cross) {
  EXPECT_EQ(Call("cross", {V({1, 0, 0}), V({0, 1, 0})}).value, V({0, 0, 1}));
  EXPECT_EQ(Call("cross", {V({2, 3, 4}), V({5, 6, 7})}).value, V({-3, 6, -3}));
  EXPECT_EQ(Call("cross", {V({1, 2}), V({3, 4})}).value, N(-2));
  EXPECT_EQ(Call("cross", {V({1, 2, 3}), V({1, 2})}).warnings,
            Strings{"Invalid vector size of parameter for cross()"});
  EXPECT_EQ(Call("cross", {V({1, kNan, 3}), V({1, 2, 3})}).warnings,
            Strings{"Invalid value (NaN) in parameter vector for cross()"});
  EXPECT_EQ(Call("cross", {V({1, kInf, 3}), V({1, 2, 3})}).warnings,
            Strings{"Invalid value (INF) in parameter vector for cross()"});
  EXPECT_EQ(Call("cross", {N(0), V({1})}).warnings,
            Strings{"cross() parameter could not be converted: argument 0: expected vector, found "
                    "number (0)"});
}

TEST(ScadBuiltinFunctions, SeededRandsAreOpenScads) {
  // rands-expected.echo: rands(1,2,3,4.1) is [1.96977, 1.55343, 1.99383].
  EXPECT_EQ(Call("rands", {N(1), N(2), N(3), N(4.1)}).Echo(), "[1.96977, 1.55343, 1.99383]");
  EXPECT_EQ(Call("rands", {N(1), N(2), N(3), N(-4.1)}).Echo(), "[1.19758, 1.92189, 1.67397]");
  EXPECT_EQ(Call("rands", {N(1), N(2), N(3), N(4.1e100)}).Echo(), "[1.21889, 1.78184, 1.31879]");
  EXPECT_EQ(Call("rands", {N(1), N(1), N(4)}).Echo(), "[1, 1, 1, 1]");
  Outcome inf = Call("rands", {N(kInf), N(kInf), N(kInf), N(kInf)});
  EXPECT_EQ(inf.Echo(), "[-7.59217e+307]");
  ASSERT_EQ(inf.warnings.size(), 6u);
  EXPECT_EQ(inf.warnings[0], "rands() range min cannot be infinite");
  EXPECT_EQ(inf.warnings[1].substr(0, 20), "resetting to -898846");
  EXPECT_EQ(inf.warnings[1].substr(inf.warnings[1].size() - 7), ".000000");
  EXPECT_EQ(inf.warnings[5], "resetting number of results to 1");
  EXPECT_EQ(Call("rands", {N(1), N(5)}).warnings,
            Strings{"rands() number of parameters does not match: expected 3 or 4, found 2"});
  // Unseeded: a function of the evaluation's random state only.
  EXPECT_EQ(Call("rands", {N(0), N(1), N(5)}, 42).value,
            Call("rands", {N(0), N(1), N(5)}, 42).value);
  EXPECT_FALSE(Call("rands", {N(0), N(1), N(5)}, 42).value ==
               Call("rands", {N(0), N(1), N(5)}, 43).value);
  Outcome huge = Call("rands", {N(0), N(1), N(1e12)});
  ASSERT_TRUE(huge.error.has_value());
  EXPECT_EQ(huge.error->code(), ErrorCode::kLimitExceeded);
  EXPECT_EQ(huge.error->loc()->line, 3);
}

TEST(ScadBuiltinFunctions, StrChrOrd) {
  EXPECT_EQ(Call("str", {S("a"), N(1.5), V({1, 2}), L({S("q")}), Value()}).value,
            S("a1.5[1, 2][\"q\"]undef"));
  // chr-tests-expected.echo
  EXPECT_EQ(Call("chr", {N(0), N(0.5), N(-100), N(2097152), N(kInf)}).value, S(""));
  EXPECT_EQ(Call("chr", {N(65), S("test"), Value::Bool(false), N(-5), N(0), N(66),
                         Value::FromRange({67, 1, 69}), V({70, 71, 72, 73}), N(9786)})
                .value,
            S("ABCDEFGHI\u263A"));
  EXPECT_EQ(Call("chr", {Value::FromRange({70, 2, 80})}).value, S("FHJLNP"));
  EXPECT_EQ(
      Call("chr", {L({N(65), L({N(66), V({67}), L({Value::FromRange({68, 1, 70})})})})}).value,
      S("ABCDEF"));
  EXPECT_EQ(Call("chr", {N(128512)}).value, S("\U0001F600"));
  EXPECT_EQ(Call("ord", {S("abc")}).value, N(97));
  EXPECT_EQ(Call("ord", {S("\U0001F603")}).value, N(128515));
  EXPECT_TRUE(Call("ord", {S("")}).value.IsUndef());
  EXPECT_EQ(Call("ord", {S("\xC4\xD6")}).warnings,
            Strings{"ord() argument '\xC4\xD6' is not a valid utf8 string"});
  EXPECT_EQ(Call("ord", {N(3.1416)}).warnings,
            Strings{"ord() parameter could not be converted: argument 0: expected string, found "
                    "number (3.1416)"});
}

TEST(ScadBuiltinFunctions, LenConcatLookup) {
  EXPECT_EQ(Call("len", {V({1, 2, 3})}).value, N(3));
  EXPECT_EQ(Call("len", {S("abcdef\u00e4\u00f6\u00fc\u00df")}).value, N(10));
  EXPECT_EQ(Call("len", {Value()}).warnings,
            Strings{"len() parameter could not be converted: argument 0: expected string, found "
                    "undefined (undef)"});
  EXPECT_EQ(Call("concat", {V({1, 2}), N(3), L({V({4})}), S("ab")}).Echo(),
            "[1, 2, 3, [4], \"ab\"]");
  EXPECT_EQ(Call("concat", {}).Echo(), "[]");
  const Value table = L({V({-1, 10}), V({0, 20}), S("skip"), V({2, 40})});
  EXPECT_EQ(Call("lookup", {N(1), table}).value, N(30));
  EXPECT_EQ(Call("lookup", {N(-5), table}).value, N(10));
  EXPECT_EQ(Call("lookup", {N(5), table}).value, N(40));
  EXPECT_EQ(Call("lookup", {N(0.5), table}).value, N(25));
  EXPECT_EQ(Call("lookup", {Value(), table}).warnings,
            Strings{"lookup() parameter could not be converted: argument 0: expected number, "
                    "found undefined (undef)"});
}

TEST(ScadBuiltinFunctions, SearchFormsAsTheCorpus) {
  // search-tests-expected.echo
  EXPECT_EQ(Call("search", {S("a"), S("abcdabcd")}).Echo(), "[0]");
  EXPECT_EQ(Call("search", {S("adeq"), S("abcdeabcd"), N(0)}).Echo(), "[[0, 5], [3, 8], [4], []]");
  const Value t1 = L({L({S("a"), N(1)}), L({S("b"), N(2)}), L({S("c"), N(3)}), L({S("d"), N(4)}),
                      L({S("a"), N(5)}), L({S("b"), N(6)}), L({S("c"), N(7)}), L({S("d"), N(8)}),
                      L({S("e"), N(9)})});
  EXPECT_EQ(Call("search", {S("abe"), t1}).Echo(), "[0, 1, 8]");
  EXPECT_EQ(Call("search", {S("abe"), t1, N(2)}).Echo(), "[[0, 4], [1, 5], [8]]");
  EXPECT_EQ(Call("search", {N(3), V({1, 2, 3})}).Echo(), "[2]");
  EXPECT_EQ(Call("search", {N(4), V({1, 2, 3})}).Echo(), "[]");
  EXPECT_EQ(Call("search", {L({V({1, 2})}), L({V({0, 1}), V({1, 2}), V({2, 3})})}).Echo(), "[1]");
  const Value n1 = L({L({N(1), S("a")}), L({N(3), S("b")}), L({N(2), S("c")}), L({N(4), S("d")}),
                      L({N(1), S("a")}), L({N(7), S("b")})});
  EXPECT_EQ(Call("search", {N(1), n1, N(0)}).Echo(), "[0, 4]");
  EXPECT_EQ(Call("search", {V({1, 3, 1000}), n1}).Echo(), "[0, 1, []]");
  EXPECT_EQ(Call("search", {L({S("a"), N(7)}), n1, N(0), N(1)}).Echo(), "[[0, 4], []]");
  const Value w1 = L({L({S("a"), N(1)}), N(123)});
  Outcome warn = Call("search", {S("a"), w1, N(0)});
  EXPECT_EQ(warn.Echo(), "[]");
  EXPECT_EQ(warn.warnings, Strings{"Invalid entry in search vector at index 1, required number "
                                   "of values in the entry: 1. Invalid entry: 123"});
  EXPECT_EQ(Call("search", {S("abcd"), S("xyz"), N(0)}).Echo(), "[[], [], [], []]");
  // search-tests-unicode: characters, not bytes.
  EXPECT_EQ(Call("search", {S("\u041B"), S("a\u041Bb\u041B")}).Echo(), "[1]");
  EXPECT_EQ(Call("search", {S("a")}).warnings,
            Strings{"search() number of parameters does not match: expected between 2 and 4, "
                    "found 1"});
}

TEST(ScadBuiltinFunctions, TypeTestsAndVersion) {
  EXPECT_EQ(Call("is_undef", {Value()}).value, Value::Bool(true));
  EXPECT_EQ(Call("is_num", {N(kNan)}).value, Value::Bool(false));
  EXPECT_EQ(Call("is_num", {N(kInf)}).value, Value::Bool(true));
  EXPECT_EQ(Call("is_list", {L({})}).value, Value::Bool(true));
  EXPECT_EQ(Call("is_list", {Value::FromRange({0, 1, 2})}).value, Value::Bool(false));
  EXPECT_EQ(Call("is_string", {S("")}).value, Value::Bool(true));
  EXPECT_EQ(Call("is_bool", {N(1)}).value, Value::Bool(false));
  EXPECT_EQ(Call("is_function", {N(1)}).value, Value::Bool(false));
  EXPECT_EQ(Call("is_undef", {N(1), N(2)}).warnings,
            Strings{"is_undef() number of parameters does not match: expected 1, found 2"});
  EXPECT_EQ(Call("version_num", {V({2021, 1})}).value, N(20210100));
  EXPECT_EQ(Call("version_num", {V({2019, 5, 12})}).value, N(20190512));
  const Value v = Call("version", {}).value;
  ASSERT_TRUE(v.IsNumberVector(3));
  EXPECT_EQ(Call("version_num", {}).value,
            N(v.AsVector()[0].AsNumber() * 10000 + v.AsVector()[1].AsNumber() * 100 +
              v.AsVector()[2].AsNumber()));
}

TEST(ScadBuiltinFunctions, ListBuildersStopAtTheirLimits) {
  // A vector of shared subvectors whose text would be 2^30 characters long.
  Value v = V({1, 2, 3, 4});
  for (int i = 0; i < 14; ++i) v = L({v, v, v, v});
  Outcome s = Call("str", {v});
  ASSERT_TRUE(s.error.has_value());
  EXPECT_EQ(s.error->code(), ErrorCode::kLimitExceeded);
  EXPECT_EQ(*s.error->loc(), (FileLoc{"t.scad", 3, 5}));
  Value big = Value::Vec(Value::Vector(kMaxListElements / 2 + 1, N(0)));
  Outcome c = Call("concat", {big, big});
  ASSERT_TRUE(c.error.has_value());
  EXPECT_EQ(c.error->code(), ErrorCode::kLimitExceeded);
}

}  // namespace
}  // namespace coons::io::scad
