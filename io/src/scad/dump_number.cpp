// The dump's numbers: C++ ostream's default output (printf's %g, 6 significant digits).
//
// A dump of a large tree prints millions of numbers, and std::to_chars with a precision runs
// the general exact algorithm for each. Most of them are integers or have a magnitude in
// [1e-4, 1e6), where %g prints fixed notation: there the six digits come from one scaling by
// an exact power of ten (one rounding, an error far below the distance to a rounding
// boundary except near ties, which go to to_chars), so the text is the same as to_chars'.
#include <charconv>
#include <cmath>
#include <cstdint>

#include "module_support.h"

namespace coons::io::scad {
namespace {

constexpr int kDigits = 6;

// The kDigits significant digits of a (in [1e-4, 1e6), not an integer below 1e6 handled
// earlier) as %g rounds them (to nearest, exact ties to even), as an integer in
// [10^5, 10^6) and the decimal exponent of the first digit; false when the scaled value lies
// too close to a rounding boundary to be sure (then to_chars decides).
bool SixDigits(double a, std::int64_t& digits, int& exponent) {
  static constexpr double kPow10[] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10};
  // The exponent guess by comparisons (std::log10 and std::floor are library calls); an
  // inexact power of ten (1e-4) may make it one too high, which the first attempt corrects.
  static constexpr double kBounds[] = {1e-3, 1e-2, 1e-1, 1e0, 1e1, 1e2, 1e3, 1e4, 1e5};
  int e = -4;
  while (e < 5 && a >= kBounds[e + 4]) ++e;
  for (int attempt = 0; attempt < 2; ++attempt) {
    const int k = kDigits - 1 - e;  // scaled = a * 10^k in [1e5, 1e6)
    if (k < 0 || k > 10) return false;
    const double scaled = a * kPow10[k];
    if (scaled < 99999.5) {
      --e;
      continue;
    }
    if (scaled >= 999999.5) {
      // Rounds to 10^6 (or past): the exponent is one more; let to_chars carry.
      return false;
    }
    // scaled is positive and below 2^63: the conversion is its floor.
    const auto whole = static_cast<std::int64_t>(scaled);
    const double frac = scaled - static_cast<double>(whole);
    // The product's rounding error is below 2^-33 at this scale: a fraction this close to
    // one half may be a tie or either side of one.
    if (std::fabs(frac - 0.5) < 1e-6) return false;
    const std::int64_t n = whole + (frac > 0.5 ? 1 : 0);
    if (n < 100000 || n > 999999) return false;
    digits = n;
    exponent = e;
    return true;
  }
  return false;
}

// Fixed notation of digits * 10^(exponent - 5), exponent in [-4, 5], trailing zeros (and a
// bare point) removed, as %g prints it.
void AppendFixed(std::string& out, bool negative, std::int64_t digits, int exponent) {
  char d[kDigits];
  for (int i = kDigits - 1; i >= 0; --i, digits /= 10) d[i] = static_cast<char>('0' + digits % 10);
  int count = kDigits;
  while (count > 1 && d[count - 1] == '0') --count;
  char buf[24];
  char* o = buf;
  if (negative) *o++ = '-';
  if (exponent >= 0) {
    const int intDigits = exponent + 1;
    for (int i = 0; i < intDigits; ++i) *o++ = i < count ? d[i] : '0';
    if (count > intDigits) {
      *o++ = '.';
      for (int i = intDigits; i < count; ++i) *o++ = d[i];
    }
  } else {
    *o++ = '0';
    *o++ = '.';
    for (int i = 0; i < -exponent - 1; ++i) *o++ = '0';
    for (int i = 0; i < count; ++i) *o++ = d[i];
  }
  out.append(buf, o);
}

}  // namespace

void AppendDumpNumber(std::string& out, double v) {
  // Small integers are most of a dump's numbers (a matrix's 0s and 1s most of all); %g
  // prints them as plain integers. (The conversion is defined: |v| < 1e6 is checked first,
  // and is false for NaN.)
  if (std::fabs(v) < 1e6) {
    const long n = static_cast<long>(v);
    if (static_cast<double>(n) == v) {
      if (n == 0) {
        if (std::signbit(v)) out.push_back('-');
        out.push_back('0');
        return;
      }
      unsigned long u = static_cast<unsigned long>(n < 0 ? -n : n);
      if (n < 0) out.push_back('-');
      if (u < 10) {
        out.push_back(static_cast<char>('0' + u));
        return;
      }
      char buf[8];
      char* p = buf + sizeof buf;
      for (; u != 0; u /= 10) *--p = static_cast<char>('0' + u % 10);
      out.append(p, static_cast<std::size_t>(buf + sizeof buf - p));
      return;
    }
  }
  if (std::isnan(v)) {
    out += std::signbit(v) ? "-nan" : "nan";
    return;
  }
  if (std::isinf(v)) {
    out += v < 0 ? "-inf" : "inf";
    return;
  }
  const double a = std::fabs(v);
  if (a >= 1e-4 && a < 1e6) {
    std::int64_t digits = 0;
    int exponent = 0;
    if (SixDigits(a, digits, exponent) && exponent >= -4 && exponent <= 5) {
      AppendFixed(out, v < 0, digits, exponent);
      return;
    }
  }
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, kDigits);
  out.append(buf, r.ptr);
}

std::string DumpNumber(double v) {
  std::string s;
  AppendDumpNumber(s, v);
  return s;
}

}  // namespace coons::io::scad
