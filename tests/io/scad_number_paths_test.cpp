// The evaluator's fast number paths give the bits and the text of the general ones: the
// degree reduction against std::fmod and the kernel's degree trigonometry, and the dump's
// number text against printf's %g (what C++ ostream's default output is).
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "coons/kernel/math.h"
#include "scad/degree_reduction.h"
#include "scad/module_support.h"

namespace coons::io::scad {
namespace {

std::uint64_t Bits(double v) { return std::bit_cast<std::uint64_t>(v); }

// Angles that exercise the reduction: whole numbers of both signs, multiples of 360 and their
// neighbours (where x / 360 rounds to a whole number), tiny negatives (where + 360 rounds to
// 360), random values at every magnitude up to 2^60, and the non-finite ones.
std::vector<double> Angles() {
  std::vector<double> out;
  for (int i = -100000; i <= 100000; ++i) out.push_back(i);
  for (double k : {1.0, 2.0, 3.0, 7.0, 1e3, 12345.0, 1e6, 1e9, 1e12, 3e13, 1e15}) {
    for (double sign : {1.0, -1.0}) {
      double m = sign * k * 360.0;
      out.push_back(m);
      double up = m, down = m;
      for (int j = 0; j < 4; ++j) {
        up = std::nextafter(up, std::numeric_limits<double>::infinity());
        down = std::nextafter(down, -std::numeric_limits<double>::infinity());
        out.push_back(up);
        out.push_back(down);
      }
    }
  }
  for (double t :
       {-1e-300, -1e-20, -1e-14, -1e-13, -5e-324, -0.0, 0.0, 359.99999999999994,
        -359.99999999999994, 360.0, -360.0, 0x1p52, -0x1p52, 0x1p52 - 1, 0x1p60,
        std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
        std::numeric_limits<double>::quiet_NaN()})
    out.push_back(t);
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> exp2(-40, 60);
  for (int i = 0; i < 300000; ++i) out.push_back(std::ldexp(unit(rng), exp2(rng)));
  return out;
}

TEST(ScadNumberPaths, FmodDegreesIsStdFmodBitForBit) {
  for (double x : Angles()) {
    if (!std::isfinite(x) || !(std::fabs(x) < 0x1p52)) continue;
    ASSERT_EQ(Bits(FmodDegrees(x)), Bits(std::fmod(x, 360.0))) << "x = " << x;
  }
}

TEST(ScadNumberPaths, DegreeTrigonometryIsTheKernelsBitForBit) {
  for (double x : Angles()) {
    const double s = SinDegreesFast(x), c = CosDegreesFast(x);
    const double ks = kernel::SinDegrees(x), kc = kernel::CosDegrees(x);
    if (std::isnan(ks)) {
      EXPECT_TRUE(std::isnan(s)) << "x = " << x;
      EXPECT_TRUE(std::isnan(c)) << "x = " << x;
      continue;
    }
    ASSERT_EQ(Bits(s), Bits(ks)) << "sin, x = " << x;
    ASSERT_EQ(Bits(c), Bits(kc)) << "cos, x = " << x;
  }
  // The exact values at multiples of 30 degrees survive the reduction.
  EXPECT_EQ(SinDegreesFast(390.0), 0.5);
  EXPECT_EQ(CosDegreesFast(-300.0), 0.5);
  EXPECT_EQ(SinDegreesFast(-720.0), 0.0);
}

std::string Printf(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

TEST(ScadNumberPaths, DumpNumberIsPrintfG) {
  std::vector<double> values = {
      0.26,        0.5,          -0.75,      1.0 / 3,     2.0 / 3,        123456.5, 123457.5,
      -123456.5,   999999.5,     999999.4,   99999.95,    99999.94,       0.0001,   0.00012345,
      0.000123456, 0.0001234565, 9.99999e-5, 9.999995e-5, 0.000099999951, 1e-4,     1e6,
      1e6 + 0.5,   3.14159265,   2.5,        0.125,       0.1 + 0.2,      1e-5,     1e-300,
      1e300,       5e-324,       -0.0,       0.0,         1234567.0,      7.0};
  for (int i = -1000003; i <= 1000003; i += 7) values.push_back(i);
  for (int i = 1; i < 100000; ++i) {
    values.push_back(i / 100.0);
    values.push_back(0.25 + 0.01 * (i % 1000));
    values.push_back(i * 0.1);
  }
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(0.5, 1.0);
  std::uniform_int_distribution<int> exp2(-25, 25);
  for (int i = 0; i < 300000; ++i) {
    const double v = std::ldexp(unit(rng), exp2(rng));
    values.push_back(i % 2 ? v : -v);
    // Six-digit decimals and their exact ties at the seventh digit, as far as representable.
    const double d = std::round(v * 1e5) / 1e5;
    values.push_back(d);
    values.push_back(std::round(v * 1e6) / 1e6 + 5e-7);
  }
  for (double v : values) ASSERT_EQ(DumpNumber(v), Printf(v)) << "v = " << v;
  EXPECT_EQ(DumpNumber(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(DumpNumber(-std::numeric_limits<double>::infinity()), "-inf");
  EXPECT_EQ(DumpNumber(std::numeric_limits<double>::quiet_NaN()), "nan");
  // The ties printf rounds to even.
  EXPECT_EQ(DumpNumber(123456.5), "123456");
  EXPECT_EQ(DumpNumber(123457.5), "123458");
  EXPECT_EQ(DumpNumber(0.26), "0.26");
}

}  // namespace
}  // namespace coons::io::scad
