// The scene language's values: number formatting, echo text, operators, indexing and
// argument binding. Expected texts come from OpenSCAD's documentation and from the .echo
// expectations of its regression corpus (tests/regression/echo/*.echo).

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string_view>
#include <vector>

#include "coons/kernel/large_stack.h"
#include "scad/builtins.h"
#include "scad/value.h"

namespace coons::io::scad {
namespace {

Value N(double d) { return Value::Number(d); }
Value S(std::string s) { return Value::String(std::move(s)); }
Value B(bool b) { return Value::Bool(b); }
Value V(std::initializer_list<double> xs) {
  Value::Vector items;
  for (double x : xs) items.push_back(N(x));
  return Value::Vec(std::move(items));
}
Value L(std::initializer_list<Value> xs) { return Value::Vec(Value::Vector(xs)); }
Value R(double b, double s, double e) { return Value::FromRange({b, s, e}); }

const double kInf = std::numeric_limits<double>::infinity();
const double kNan = std::numeric_limits<double>::quiet_NaN();

TEST(ScadFormatNumber, SixSignificantDigits) {
  EXPECT_EQ(FormatNumber(3.14159265358979), "3.14159");
  EXPECT_EQ(FormatNumber(1.0 / 3.0), "0.333333");
  EXPECT_EQ(FormatNumber(2.0 / 3.0), "0.666667");
  EXPECT_EQ(FormatNumber(0.1), "0.1");
  EXPECT_EQ(FormatNumber(-2.5), "-2.5");
  EXPECT_EQ(FormatNumber(42), "42");
  EXPECT_EQ(FormatNumber(123456), "123456");
  EXPECT_EQ(FormatNumber(999999), "999999");
  EXPECT_EQ(FormatNumber(1234567), "1.23457e+6");
  EXPECT_EQ(FormatNumber(100.5), "100.5");
  EXPECT_EQ(FormatNumber(12.0000001), "12");
}

TEST(ScadFormatNumber, ExponentsAsTheCorpusPrintsThem) {
  // echo-tests-expected.echo: 1.1e-6, 1.6e+6, 2.01e-10, 6e+9 ... (no exponent padding).
  EXPECT_EQ(FormatNumber(1e6), "1e+6");
  EXPECT_EQ(FormatNumber(1.1e6), "1.1e+6");
  EXPECT_EQ(FormatNumber(1.6e10), "1.6e+10");
  EXPECT_EQ(FormatNumber(2.01e-10), "2.01e-10");
  EXPECT_EQ(FormatNumber(6e-9), "6e-9");
  EXPECT_EQ(FormatNumber(1.1e-6), "1.1e-6");
  // Down to 10^-5 OpenSCAD still prints a decimal fraction.
  EXPECT_EQ(FormatNumber(1e-5), "0.00001");
  EXPECT_EQ(FormatNumber(0.000123456789), "0.000123457");
  EXPECT_EQ(FormatNumber(1.7976931348623157e308), "1.79769e+308");
  EXPECT_EQ(FormatNumber(-5e-324), "-4.94066e-324");
}

TEST(ScadFormatNumber, SpecialValues) {
  EXPECT_EQ(FormatNumber(0.0), "0");
  EXPECT_EQ(FormatNumber(-0.0), "0");  // double-conversion's UNIQUE_ZERO
  EXPECT_EQ(FormatNumber(kInf), "inf");
  EXPECT_EQ(FormatNumber(-kInf), "-inf");
  EXPECT_EQ(FormatNumber(kNan), "nan");
  EXPECT_EQ(FormatNumber(-kNan), "nan");
}

TEST(ScadFormatNumber, RoundsCarriesAndExactTiesUp) {
  EXPECT_EQ(FormatNumber(999999.5), "1e+6");  // carry into a new digit
  EXPECT_EQ(FormatNumber(9.999995), "10");
  // Rounding to 1.00000e-5 makes the exponent -5, which prints as a fraction.
  EXPECT_EQ(FormatNumber(0.0000099999999), "0.00001");
  EXPECT_EQ(FormatNumber(0.00000099999999), "1e-6");
  // Exact binary ties at the seventh digit round half up (printf would give 123456).
  EXPECT_EQ(FormatNumber(123456.5), "123457");
  EXPECT_EQ(FormatNumber(123455.5), "123456");
  EXPECT_EQ(FormatNumber(1234565), "1.23457e+6");
  EXPECT_EQ(FormatNumber(-12345.25), "-12345.3");
  // Just below a tie stays below.
  EXPECT_EQ(FormatNumber(std::nextafter(123456.5, 0.0)), "123456");
}

TEST(ScadValue, EchoAndStrText) {
  EXPECT_EQ(Value().ToEchoString(), "undef");
  EXPECT_EQ(B(true).ToEchoString(), "true");
  EXPECT_EQ(S("a\"b\\").ToEchoString(), "\"a\"b\\\"");  // quoted, not escaped
  EXPECT_EQ(S("abc").ToStrString(), "abc");
  EXPECT_EQ(V({1, 2, 3}).ToEchoString(), "[1, 2, 3]");
  EXPECT_EQ(L({S("a"), L({}), L({N(0.5), Value()})}).ToEchoString(), "[\"a\", [], [0.5, undef]]");
  EXPECT_EQ(L({S("a"), N(1)}).ToStrString(), "[\"a\", 1]");  // strings inside stay quoted
  EXPECT_EQ(R(0, 1, 5).ToEchoString(), "[0 : 1 : 5]");
  EXPECT_EQ(R(0.5, -0.25, -1e7).ToEchoString(), "[0.5 : -0.25 : -1e+7]");
  EXPECT_EQ(Value::Vec(Value::Vector{}).ToEchoString(), "[]");
}

TEST(ScadValue, DeepNestingPrintsComparesAndFreesWithoutRecursion) {
  Value v = N(1);
  for (int i = 0; i < 200000; ++i) v = L({v});
  std::string text = v.ToEchoString();
  EXPECT_EQ(text.size(), 400001u);
  EXPECT_EQ(text.substr(199998, 5), "[[1]]");
  Value w = N(1);
  for (int i = 0; i < 200000; ++i) w = L({w});
  EXPECT_TRUE(v == w);
  // Leaving the scope destroys both chains: a recursive destructor would overflow the stack.
}

TEST(ScadValue, TruthinessAndTypeNames) {
  EXPECT_FALSE(Value().Truthy());
  EXPECT_FALSE(N(0).Truthy());
  EXPECT_FALSE(N(-0.0).Truthy());
  EXPECT_TRUE(N(kNan).Truthy());
  EXPECT_FALSE(S("").Truthy());
  EXPECT_TRUE(S("0").Truthy());
  EXPECT_FALSE(L({}).Truthy());
  EXPECT_TRUE(L({Value()}).Truthy());
  EXPECT_TRUE(R(1, 1, 0).Truthy());  // even an empty range
  EXPECT_STREQ(Value().TypeName(), "undefined");
  EXPECT_STREQ(R(0, 1, 1).TypeName(), "range");
  EXPECT_STREQ(V({}).TypeName(), "vector");
}

TEST(ScadValue, Equality) {
  EXPECT_TRUE(Value() == Value());
  EXPECT_FALSE(N(1) == B(true));
  EXPECT_FALSE(N(kNan) == N(kNan));
  EXPECT_TRUE(N(0.0) == N(-0.0));
  EXPECT_TRUE(V({1, 2}) == V({1, 2}));
  EXPECT_FALSE(V({1, 2}) == V({1, 2, 3}));
  Value withNan = V({1, kNan});
  EXPECT_FALSE(withNan == withNan);
  EXPECT_TRUE(S("ä") == S("ä"));
  // Ranges compare by what they iterate.
  EXPECT_TRUE(R(0, 1, 5) == R(0, 1, 5.5));
  EXPECT_TRUE(R(5, 1, 0) == R(3, 2, 1));  // both empty
  EXPECT_FALSE(R(0, 1, 5) == R(0, 1, 6));
}

TEST(ScadRange, CountAsOpenScadDevelopment) {
  EXPECT_EQ((Range{0, 1, 5}.Count()), 6u);
  EXPECT_EQ((Range{0, 0.1, 1}.Count()), 11u);  // 1/0.1 lands just below 10
  EXPECT_EQ((Range{0, 2, 5}.Count()), 3u);
  EXPECT_EQ((Range{5, -1, 0}.Count()), 6u);
  EXPECT_EQ((Range{5, 1, 0}.Count()), 0u);  // backwards: empty in the development branch
  EXPECT_EQ((Range{0, -1, 5}.Count()), 0u);
  // range-tests: for (a = [0:0:0]) runs no iteration, though numValues() is 1.
  EXPECT_EQ((Range{3, 0, 3}.Count()), 0u);
  EXPECT_EQ((Range{3, 0, 3}.NumValues()), 1u);
  EXPECT_EQ((Range{0, kInf, 5}.Count()), 1u);
  EXPECT_EQ((Range{0, 0, 5}.Count()), Range::kMaxCount);
  EXPECT_EQ((Range{0, 1, kInf}.Count()), Range::kMaxCount);
  EXPECT_EQ((Range{0, 1e-300, 1}.Count()), Range::kMaxCount);
  EXPECT_EQ((Range{0, 1, kNan}.Count()), 0u);
  // for-tests: for (i = [0 : inf : 1]) echoes 0 once.
  EXPECT_EQ((Range{0, kInf, 1}.At(0)), 0.0);
  EXPECT_EQ((Range{1, 0.5, 2}.At(2)), 2.0);
}

OpResult Bin(BinaryOp op, const Value& a, const Value& b) { return ApplyBinary(op, a, b); }

TEST(ScadOperators, NumberArithmetic) {
  EXPECT_EQ(Bin(BinaryOp::kAdd, N(1), N(2)).value, N(3));
  EXPECT_EQ(Bin(BinaryOp::kPow, N(2), N(10)).value, N(1024));
  EXPECT_EQ(Bin(BinaryOp::kMod, N(-7), N(3)).value, N(-1));  // fmod keeps the sign
  EXPECT_EQ(Bin(BinaryOp::kDiv, N(1), N(-0.0)).value, N(-kInf));
  EXPECT_TRUE(std::isnan(Bin(BinaryOp::kDiv, N(0), N(0)).value.AsNumber()));
}

TEST(ScadOperators, UndefinedOperationsWarnAsOpenScad) {
  OpResult r = Bin(BinaryOp::kMul, B(true), B(true));
  EXPECT_TRUE(r.undefinedOperation);
  EXPECT_TRUE(r.value.IsUndef());
  EXPECT_EQ(r.warning, "undefined operation (bool * bool)");
  EXPECT_EQ(Bin(BinaryOp::kAdd, V({1}), N(1)).warning, "undefined operation (vector + number)");
  EXPECT_EQ(Bin(BinaryOp::kLess, Value(), N(1)).warning,
            "undefined operation (undefined < number)");
  EXPECT_EQ(Bin(BinaryOp::kGreaterEqual, R(0, 1, 2), B(false)).warning,
            "undefined operation (range >= bool)");
  EXPECT_EQ(Bin(BinaryOp::kLess, Value(), Value()).warning,
            "operation undefined (undefined < undefined)");
  EXPECT_EQ(Bin(BinaryOp::kMod, N(1), S("a")).warning, "undefined operation (number % string)");
  EXPECT_EQ(ApplyUnary(UnaryOp::kNegate, B(true)).warning, "undefined operation (-bool)");
  EXPECT_EQ(ApplyUnary(UnaryOp::kBitNot, S("x")).warning, "undefined operation (~string)");
  // Equality is defined on every pair of types.
  EXPECT_FALSE(Bin(BinaryOp::kEqual, N(1), S("1")).undefinedOperation);
  EXPECT_EQ(Bin(BinaryOp::kNotEqual, N(1), S("1")).value, B(true));
}

TEST(ScadOperators, VectorArithmetic) {
  EXPECT_EQ(Bin(BinaryOp::kAdd, V({1, 2, 3}), V({10, 20})).value, V({11, 22}));  // shortest
  EXPECT_EQ(Bin(BinaryOp::kSub, V({1, 2}), V({1, 1})).value, V({0, 1}));
  EXPECT_EQ(Bin(BinaryOp::kMul, V({1, 2}), N(3)).value, V({3, 6}));
  EXPECT_EQ(Bin(BinaryOp::kMul, N(2), L({V({1, 2}), N(3)})).value, L({V({2, 4}), N(6)}));
  EXPECT_EQ(Bin(BinaryOp::kDiv, V({2, 4}), N(2)).value, V({1, 2}));
  EXPECT_EQ(Bin(BinaryOp::kDiv, N(12), V({2, 4})).value, V({6, 3}));
  EXPECT_EQ(ApplyUnary(UnaryOp::kNegate, L({N(1), V({2})})).value, L({N(-1), V({-2})}));
  // Elements that do not add become undef inside the vector, without a warning.
  OpResult mixed = Bin(BinaryOp::kAdd, L({N(1), B(true)}), V({1, 1}));
  EXPECT_FALSE(mixed.undefinedOperation);
  EXPECT_EQ(mixed.value, L({N(2), Value()}));
}

TEST(ScadOperators, DotAndMatrixProducts) {
  EXPECT_EQ(Bin(BinaryOp::kMul, V({1, 2, 3}), V({4, 5, 6})).value, N(32));
  const Value m = L({V({1, 2}), V({3, 4}), V({5, 6})});  // 3x2
  // matrix * vector: [1*7+2*8, 3*7+4*8, 5*7+6*8]
  EXPECT_EQ(Bin(BinaryOp::kMul, m, V({7, 8})).value, V({23, 53, 83}));
  // vector * matrix: [1*1+1*3+1*5, 1*2+1*4+1*6]
  EXPECT_EQ(Bin(BinaryOp::kMul, V({1, 1, 1}), m).value, V({9, 12}));
  // (2x3) * (3x2)
  const Value a = L({V({1, 0, 2}), V({0, 1, 1})});
  EXPECT_EQ(Bin(BinaryOp::kMul, a, m).value, L({V({11, 14}), V({8, 10})}));
  EXPECT_EQ(Bin(BinaryOp::kMul, m, V({1, 2, 3})).warning,
            "matrix*vector requires matrix column count to match vector length (2 != 3)");
  EXPECT_EQ(Bin(BinaryOp::kMul, V({1, 2, 3}), V({1, 2})).warning,
            "vector*vector requires matching lengths (3 != 2)");
  EXPECT_EQ(Bin(BinaryOp::kMul, m, m).warning,
            "matrix*matrix requires left operand column count to match right operand row count "
            "(2 != 3)");
  EXPECT_EQ(Bin(BinaryOp::kMul, L({V({1, 2}), N(0)}), L({V({1}), V({2})})).warning,
            "matrix*matrix left operand row length does not match right operand row count "
            "(0 != 2) at row 1");
  EXPECT_EQ(Bin(BinaryOp::kMul, L({}), V({1})).warning,
            "Multiplication is undefined on empty vectors");
  EXPECT_EQ(Bin(BinaryOp::kMul, V({1, 2}), L({N(1), S("a")})).warning,
            "undefined operation (number * string)");
}

TEST(ScadOperators, Comparisons) {
  EXPECT_EQ(Bin(BinaryOp::kLess, N(1), N(2)).value, B(true));
  EXPECT_EQ(Bin(BinaryOp::kLess, S("abc"), S("abd")).value, B(true));
  EXPECT_EQ(Bin(BinaryOp::kGreater, S("b"), S("abc")).value, B(true));
  EXPECT_EQ(Bin(BinaryOp::kLess, B(false), B(true)).value, B(true));
  EXPECT_EQ(Bin(BinaryOp::kLess, V({1, 2}), V({1, 3})).value, B(true));
  EXPECT_EQ(Bin(BinaryOp::kLess, V({1, 2}), V({1, 2, 0})).value, B(true));  // prefix first
  EXPECT_EQ(Bin(BinaryOp::kGreaterEqual, V({1, 2}), V({1, 2})).value, B(true));
  EXPECT_EQ(Bin(BinaryOp::kLessEqual, V({2}), V({1, 5})).value, B(false));
  OpResult bad = Bin(BinaryOp::kLess, L({N(1), S("a")}), V({1, 2}));
  EXPECT_EQ(bad.warning,
            "undefined operation (string < number)\n\tin vector comparison at index 1");
  EXPECT_EQ(Bin(BinaryOp::kLess, R(0, 1, 3), R(0, 1, 4)).value, B(true));
  EXPECT_EQ(Bin(BinaryOp::kLess, N(kNan), N(1)).value, B(false));
}

TEST(ScadOperators, DeepNestingStopsWithAWarning) {
  // On the evaluator's large stack, as the evaluator runs.
  Status run = kernel::RunWithLargeStack([] {
    Value deep = N(1);
    for (int i = 0; i < 150000; ++i) deep = L({deep});
    OpResult r = ApplyUnary(UnaryOp::kNegate, deep);
    EXPECT_FALSE(r.undefinedOperation);  // the cut-off is inside: an undef element deep down
    Value inner = r.value;
    int depth = 0;
    while (inner.IsVector()) {
      inner = inner.AsVector()[0];
      ++depth;
    }
    EXPECT_TRUE(inner.IsUndef());
    EXPECT_EQ(depth, 100001);
    OpResult c = ApplyBinary(BinaryOp::kLess, deep, deep);
    EXPECT_TRUE(c.undefinedOperation);
    Value shallow = N(1);
    for (int i = 0; i < 1000; ++i) shallow = L({shallow});
    EXPECT_EQ(ApplyBinary(BinaryOp::kAdd, shallow, shallow).value.ToEchoString().substr(995, 11),
              "[[[[[2]]]]]");
  });
  EXPECT_TRUE(run.ok());
}

TEST(ScadOperators, BitwiseAndShifts) {
  // bitwise-operators-expected.echo: "shift too large", "negative shift".
  EXPECT_EQ(Bin(BinaryOp::kBitAnd, N(12), N(10)).value, N(8));
  EXPECT_EQ(Bin(BinaryOp::kBitOr, N(12.9), N(1)).value, N(13));  // truncated
  EXPECT_EQ(Bin(BinaryOp::kShiftLeft, N(1), N(40)).value, N(1099511627776.0));
  EXPECT_EQ(Bin(BinaryOp::kShiftRight, N(-8), N(1)).value, N(-4));
  EXPECT_EQ(ApplyUnary(UnaryOp::kBitNot, N(0)).value, N(-1));
  EXPECT_EQ(Bin(BinaryOp::kShiftLeft, N(1), N(64)).warning, "shift too large");
  EXPECT_EQ(Bin(BinaryOp::kShiftRight, N(1), N(-1)).warning, "negative shift");
  EXPECT_EQ(Bin(BinaryOp::kBitOr, N(1), B(true)).warning, "undefined operation (number | bool)");
}

TEST(ScadOperators, IndexAndMember) {
  const Value v = V({10, 20, 30, 40});
  EXPECT_EQ(Index(v, N(1)), N(20));
  EXPECT_EQ(Index(v, N(1.9)), N(20));  // truncated
  EXPECT_TRUE(Index(v, N(4)).IsUndef());
  EXPECT_TRUE(Index(v, N(-1)).IsUndef());
  EXPECT_TRUE(Index(v, S("r")).IsUndef());
  EXPECT_EQ(Index(S("aäb€"), N(1)), S("ä"));
  EXPECT_EQ(Index(S("aäb€"), N(3)), S("€"));
  EXPECT_TRUE(Index(S("ab"), N(2)).IsUndef());
  EXPECT_EQ(Index(R(1, 2, 9), N(2)), N(9));
  // vector-swizzling-expected.echo
  EXPECT_EQ(Member(v, "w"), N(40));
  EXPECT_EQ(Member(v, "wy"), V({40, 20}));
  EXPECT_EQ(Member(v, "bag"), V({30, 40, 20}));
  EXPECT_EQ(Member(v, "xyxy"), V({10, 20, 10, 20}));
  EXPECT_TRUE(Member(v, "xr").IsUndef());
  EXPECT_TRUE(Member(v, "rrrrr").IsUndef());
  EXPECT_TRUE(Member(V({1, 2}), "z").IsUndef());
  EXPECT_EQ(Member(V({11, 22, 33, 44, 55}), "rgba"), V({11, 22, 33, 44}));
  EXPECT_EQ(Member(R(1, 2, 9), "step"), N(2));
  EXPECT_TRUE(Member(N(1), "x").IsUndef());
}

// f(a, b, c) as arg-permutations.scad calls it; returns the bound values' echo text and the
// warnings.
struct Bound {
  std::string values;
  std::vector<std::string> warnings;
};
Bound BindF(std::vector<Argument> args) {
  static constexpr std::string_view kParams[] = {"a", "b", "c"};
  Diagnostics diag;
  BoundArguments b = BindArguments(args, kParams, FileLoc{"t.scad", 1, 1}, diag);
  Bound out;
  for (const auto& v : b.values) {
    if (!out.values.empty()) out.values += ",";
    out.values += v ? v->ToEchoString() : "-";
  }
  for (const auto& d : diag.items()) out.warnings.push_back(d.message);
  return out;
}
Argument P(double v) { return {"", N(v), {}}; }
Argument Named(std::string name, double v) { return {std::move(name), N(v), {}}; }

TEST(ScadBindArguments, ArgPermutationsCorpusCases) {
  EXPECT_EQ(BindF({Named("a", 1), P(2)}).values, "1,2,-");
  Bound r = BindF({P(2), Named("a", 1)});
  EXPECT_EQ(r.values, "1,-,-");
  EXPECT_EQ(r.warnings, std::vector<std::string>{"argument \"a\" overrides positional argument"});
  EXPECT_EQ(BindF({Named("c", 3), P(1)}).values, "1,-,3");
  r = BindF({Named("a", 1), Named("a", 1)});
  EXPECT_EQ(r.warnings, std::vector<std::string>{"argument \"a\" supplied more than once"});
  r = BindF({P(2), Named("a", 1), P(3)});  // f(2,a=1,3) -> [1, 3, "c"]
  EXPECT_EQ(r.values, "1,3,-");
  r = BindF({Named("b", 2), P(1), P(3)});  // f(b=2,1,3) -> [1, 2, 3]
  EXPECT_EQ(r.values, "1,2,3");
  EXPECT_TRUE(r.warnings.empty());
  r = BindF({P(1), P(2), P(3), P(4), P(5)});
  EXPECT_EQ(r.values, "1,2,3");
  EXPECT_EQ(r.warnings, std::vector<std::string>{"Too many unnamed arguments supplied"});
}

TEST(ScadBindArguments, UnknownAndSpecialNames) {
  static constexpr std::string_view kParams[] = {"r"};
  Diagnostics diag;
  std::vector<Argument> args = {Named("d", 1), Named("$fn", 8), Named("$fn", 9), P(2)};
  BoundArguments b = BindArguments(args, kParams, FileLoc{}, diag);
  ASSERT_EQ(b.values.size(), 1u);
  EXPECT_EQ(*b.values[0], N(2));
  ASSERT_EQ(b.specials.size(), 1u);
  EXPECT_EQ(b.specials[0].value, N(9));
  ASSERT_EQ(b.unknown.size(), 1u);
  EXPECT_EQ(b.unknown[0].name, "d");
  ASSERT_EQ(diag.items().size(), 2u);
  EXPECT_EQ(diag.items()[0].message, "variable \"d\" not specified as parameter");
  EXPECT_EQ(diag.items()[1].message, "argument \"$fn\" supplied more than once");
  Diagnostics quiet;
  BindArguments(args, kParams, FileLoc{}, quiet, /*warnUnknown=*/false);
  EXPECT_EQ(quiet.items().size(), 1u);  // the duplicate still warns
}

}  // namespace
}  // namespace coons::io::scad
