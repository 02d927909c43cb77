// FormatNumber: numbers as OpenSCAD's echo() and str() print them.
//
// OpenSCAD (development branch) prints with double-conversion's ToPrecision at 6 significant
// digits, exponential form when the decimal exponent is below -5 or at least 6, exponents
// without padding ("1e+6", "1e-7"), trailing zeros trimmed, -0 as "0" (UNIQUE_ZERO), and
// "inf", "-inf", "nan". ToPrecision rounds an exact tie half up (bignum-dtoa), where printf
// rounds it to even: 123456.5 prints "123457". Here std::to_chars gives the digits.

#include <charconv>
#include <cmath>
#include <cstdint>

#include "value.h"

namespace coons::io::scad {
namespace {

constexpr int kPrecision = 6;

// The first kPrecision significant digits of |v| (finite, non-zero), rounded as
// double-conversion rounds them, and the decimal exponent of the first digit.
void SignificantDigits(double v, char (&digits)[kPrecision], int& exponent) {
  constexpr int kExtra = 24;  // digits beyond the sixth: enough to see that it is no tie
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, std::fabs(v), std::chars_format::scientific,
                           kPrecision - 1 + kExtra);
  // buf: "d.ddd...e+XX"
  char all[kPrecision + kExtra] = {};
  int n = 0;
  const char* p = buf;
  for (; p < res.ptr && *p != 'e'; ++p) {
    if (*p != '.') all[n++] = *p;
  }
  // The exponent: "e+05", "e-310" (the buffer is not null-terminated).
  exponent = 0;
  const bool negative = p + 1 < res.ptr && p[1] == '-';
  for (const char* q = p + 2; q < res.ptr; ++q) exponent = exponent * 10 + (*q - '0');
  if (negative) exponent = -exponent;
  bool roundUp = all[kPrecision] > '5';
  if (all[kPrecision] == '5') {
    bool tail = false;
    for (int i = kPrecision + 1; i < n; ++i) tail = tail || all[i] != '0';
    if (tail) {
      roundUp = true;
    } else {
      // Maybe an exact tie, maybe a rounded 4999...: the exact expansion decides (a double has
      // at most 767 significant digits).
      static constexpr int kExact = 780;
      char exact[kExact + 16];
      auto r2 = std::to_chars(exact, exact + sizeof exact, std::fabs(v),
                              std::chars_format::scientific, kExact);
      (void)r2;
      // exact: "d.dddd...": the seventh significant digit sits at index kPrecision + 1.
      roundUp = exact[kPrecision + 1] >= '5';
    }
  }
  for (int i = 0; i < kPrecision; ++i) digits[i] = all[i];
  if (roundUp) {
    int i = kPrecision - 1;
    while (i >= 0 && digits[i] == '9') digits[i--] = '0';
    if (i >= 0) {
      ++digits[i];
    } else {
      digits[0] = '1';
      ++exponent;
    }
  }
}

}  // namespace

std::string FormatNumber(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v < 0 ? "-inf" : "inf";
  if (v == 0) return "0";
  // Integers below 10^6 print as themselves: the common case, without the digit machinery.
  if (std::fabs(v) < 1e6 && v == std::trunc(v)) {
    char buf[16];
    auto res = std::to_chars(buf, buf + sizeof buf, static_cast<std::int64_t>(v));
    return std::string(buf, res.ptr);
  }
  char digits[kPrecision];
  int exponent = 0;
  SignificantDigits(v, digits, exponent);
  int count = kPrecision;
  while (count > 1 && digits[count - 1] == '0') --count;

  std::string out;
  out.reserve(16);
  if (v < 0) out += '-';
  if (exponent < -5 || exponent >= kPrecision) {
    out += digits[0];
    if (count > 1) {
      out += '.';
      out.append(digits + 1, count - 1);
    }
    out += exponent < 0 ? "e-" : "e+";
    char buf[8];
    auto res = std::to_chars(buf, buf + sizeof buf, std::abs(exponent));
    out.append(buf, res.ptr);
  } else if (exponent >= 0) {
    const int intDigits = exponent + 1;
    for (int i = 0; i < intDigits; ++i) out += i < count ? digits[i] : '0';
    if (count > intDigits) {
      out += '.';
      out.append(digits + intDigits, count - intDigits);
    }
  } else {
    out += "0.";
    out.append(static_cast<std::size_t>(-exponent - 1), '0');
    out.append(digits, count);
  }
  return out;
}

}  // namespace coons::io::scad
