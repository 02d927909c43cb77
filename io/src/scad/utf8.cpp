// UTF-8 stepping, decoding, validation and encoding with GLib's rules.

#include "utf8.h"

#include <algorithm>

namespace coons::io::scad {

std::size_t Utf8CharSize(unsigned char lead) {
  if (lead < 0xC0) return 1;
  if (lead < 0xE0) return 2;
  if (lead < 0xF0) return 3;
  if (lead < 0xF8) return 4;
  if (lead < 0xFC) return 5;
  if (lead < 0xFE) return 6;
  return 1;
}

std::vector<std::string_view> Utf8Chars(std::string_view s) {
  std::vector<std::string_view> chars;
  chars.reserve(s.size());
  for (std::size_t p = 0; p < s.size();) {
    const std::size_t n = std::min(Utf8CharSize(static_cast<unsigned char>(s[p])), s.size() - p);
    chars.push_back(s.substr(p, n));
    p += n;
  }
  return chars;
}

std::size_t Utf8Length(std::string_view s) {
  std::size_t count = 0;
  for (std::size_t p = 0; p < s.size(); ++count) {
    p += Utf8CharSize(static_cast<unsigned char>(s[p]));
  }
  return count;
}

char32_t Utf8FirstCodePoint(std::string_view s) {
  if (s.empty()) return 0;
  const auto lead = static_cast<unsigned char>(s[0]);
  const std::size_t n = Utf8CharSize(lead);
  if (n == 1) return lead;
  char32_t c = lead & (0x7F >> n);
  for (std::size_t i = 1; i < n && i < s.size(); ++i) {
    c = (c << 6) | (static_cast<unsigned char>(s[i]) & 0x3F);
  }
  return c;
}

bool Utf8Valid(std::string_view s) {
  for (std::size_t p = 0; p < s.size();) {
    const auto b0 = static_cast<unsigned char>(s[p]);
    if (b0 == 0) return true;  // GLib stops at the terminator
    if (b0 < 0x80) {
      ++p;
      continue;
    }
    std::size_t n;
    char32_t c;
    char32_t min;
    if ((b0 & 0xE0) == 0xC0) {
      n = 2, c = b0 & 0x1F, min = 0x80;
    } else if ((b0 & 0xF0) == 0xE0) {
      n = 3, c = b0 & 0x0F, min = 0x800;
    } else if ((b0 & 0xF8) == 0xF0) {
      n = 4, c = b0 & 0x07, min = 0x10000;
    } else {
      return false;
    }
    if (p + n > s.size()) return false;
    for (std::size_t i = 1; i < n; ++i) {
      const auto b = static_cast<unsigned char>(s[p + i]);
      if ((b & 0xC0) != 0x80) return false;
      c = (c << 6) | (b & 0x3F);
    }
    if (c < min || c > 0x10FFFF || (c >= 0xD800 && c <= 0xDFFF)) return false;
    p += n;
  }
  return true;
}

bool Utf8EncodableCodePoint(char32_t c) {
  return c != 0 && c < 0x110000 && !(c >= 0xD800 && c <= 0xDFFF);
}

void AppendUtf8(std::string& out, char32_t c) {
  if (c < 0x80) {
    out += static_cast<char>(c);
  } else if (c < 0x800) {
    out += static_cast<char>(0xC0 | (c >> 6));
    out += static_cast<char>(0x80 | (c & 0x3F));
  } else if (c < 0x10000) {
    out += static_cast<char>(0xE0 | (c >> 12));
    out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (c & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (c >> 18));
    out += static_cast<char>(0x80 | ((c >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (c & 0x3F));
  }
}

}  // namespace coons::io::scad
