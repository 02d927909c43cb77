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
#include <limits>

#include "value.h"

namespace coons::io::scad {
namespace {

constexpr int kPrecision = 6;

// Splits to_chars' scientific text "d.ddde+XX" into its digits and decimal exponent;
// returns the digit count.
int ParseScientific(const char* begin, const char* end, char* digits, int& exponent) {
  int n = 0;
  const char* p = begin;
  for (; p < end && *p != 'e'; ++p) {
    if (*p != '.') digits[n++] = *p;
  }
  // The buffer is not null-terminated: read the exponent up to `end`.
  exponent = 0;
  const bool negative = p + 1 < end && p[1] == '-';
  for (const char* q = p + 2; q < end; ++q) exponent = exponent * 10 + (*q - '0');
  if (negative) exponent = -exponent;
  return n;
}

// The first kPrecision significant digits of |v| (finite, non-zero), rounded as
// double-conversion rounds them, and the decimal exponent of the first digit.
// Fast path for magnitudes in [1e-5, 1e15): scales by an exact power of ten (one rounding,
// an error below 2e-10 at the scale of the digits) and rounds; false when the scaled value is
// too close to a tie to be sure, or the exponent guess is off.
bool SignificantDigitsFast(double a, char (&digits)[kPrecision], int& exponent) {
  static constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                      1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                      1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
  if (!(a >= 1e-5 && a < 1e15)) return false;
  int e = static_cast<int>(std::floor(std::log10(a)));
  for (int attempt = 0; attempt < 2; ++attempt) {
    const int k = kPrecision - 1 - e;  // scaled = a * 10^k, in [1e5, 1e6)
    const double scaled = k >= 0 ? a * kPow10[k] : a / kPow10[-k];
    if (scaled < 99999.5) {
      --e;
      continue;
    }
    if (scaled >= 1e6) {
      ++e;
      continue;
    }
    const double whole = std::floor(scaled);
    const double frac = scaled - whole;
    bool up = frac > 0.5;
    if (frac == 0.5) {
      // Maybe an exact tie: the exact residual of the scaling (representable, so fma gives it
      // exactly) says on which side the exact value lies; a tie rounds up.
      const double residual =
          k >= 0 ? std::fma(a, kPow10[k], -scaled) : std::fma(-scaled, kPow10[-k], a);
      up = residual >= 0;
    } else if (std::fabs(frac - 0.5) < 1e-7) {
      return false;
    }
    auto n = static_cast<std::int64_t>(whole) + (up ? 1 : 0);
    if (n < 100000) return false;  // scaled in [99999.5, 100000): let the slow path carry
    if (n == 1000000) {
      n = 100000;
      ++e;
    }
    for (int i = kPrecision - 1; i >= 0; --i, n /= 10) digits[i] = static_cast<char>('0' + n % 10);
    exponent = e;
    return true;
  }
  return false;
}

void SignificantDigits(double v, char (&digits)[kPrecision], int& exponent) {
  const double a = std::fabs(v);
  if (SignificantDigitsFast(a, digits, exponent)) return;
  char buf[64];
  char all[32] = {};
  // Most numbers people write have a shortest round-trip form of at most six digits; those
  // digits are then the rounded ones (a six-digit decimal within half an ulp of v is the
  // nearest six-digit decimal to v). Not so for subnormals, whose ulp is coarse.
  auto res = std::to_chars(buf, buf + sizeof buf, a, std::chars_format::scientific);
  int n = ParseScientific(buf, res.ptr, all, exponent);
  if (n <= kPrecision && a >= std::numeric_limits<double>::min()) {
    for (int i = 0; i < kPrecision; ++i) digits[i] = i < n ? all[i] : '0';
    return;
  }
  // Otherwise 17 correctly rounded digits decide, unless they read as an exact tie at the
  // seventh digit ("5" then zeros): then the exact expansion decides (a double has at most
  // 767 significant digits).
  constexpr int kDigits = 17;
  res = std::to_chars(buf, buf + sizeof buf, a, std::chars_format::scientific, kDigits - 1);
  n = ParseScientific(buf, res.ptr, all, exponent);
  bool roundUp = all[kPrecision] > '5';
  if (all[kPrecision] == '5') {
    bool tail = false;
    for (int i = kPrecision + 1; i < n; ++i) tail = tail || all[i] != '0';
    if (tail) {
      roundUp = true;
    } else {
      static constexpr int kExact = 780;
      char exact[kExact + 16];
      std::to_chars(exact, exact + sizeof exact, a, std::chars_format::scientific, kExact);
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

  // Built in a buffer and copied once: the text almost always fits the string's inline
  // storage, so no allocation.
  char out[40];
  char* o = out;
  if (v < 0) *o++ = '-';
  if (exponent < -5 || exponent >= kPrecision) {
    *o++ = digits[0];
    if (count > 1) {
      *o++ = '.';
      for (int i = 1; i < count; ++i) *o++ = digits[i];
    }
    *o++ = 'e';
    *o++ = exponent < 0 ? '-' : '+';
    o = std::to_chars(o, out + sizeof out, std::abs(exponent)).ptr;
  } else if (exponent >= 0) {
    const int intDigits = exponent + 1;
    for (int i = 0; i < intDigits; ++i) *o++ = i < count ? digits[i] : '0';
    if (count > intDigits) {
      *o++ = '.';
      for (int i = intDigits; i < count; ++i) *o++ = digits[i];
    }
  } else {
    *o++ = '0';
    *o++ = '.';
    for (int i = 0; i < -exponent - 1; ++i) *o++ = '0';
    for (int i = 0; i < count; ++i) *o++ = digits[i];
  }
  return std::string(out, o);
}

}  // namespace coons::io::scad
