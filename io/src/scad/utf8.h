#pragma once
// UTF-8 as OpenSCAD's strings see it (private to io): characters are stepped over by their
// lead byte as GLib's g_utf8_next_char does, so that len(), s[i], for (c = s), search() and
// ord() agree with OpenSCAD on valid and invalid text alike.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace coons::io::scad {

/// Bytes of the character that starts with `lead` (1 to 6, GLib's skip table; 1 for a
/// continuation or invalid byte). The last character of a string may be cut short by its end.
std::size_t Utf8CharSize(unsigned char lead);

/// The characters of `s`, in order (views into `s`).
std::vector<std::string_view> Utf8Chars(std::string_view s);

/// Number of characters of `s` (OpenSCAD's len()).
std::size_t Utf8Length(std::string_view s);

/// The code point of the first character of `s` (0 for an empty string), decoded as
/// g_utf8_get_char does for valid text.
char32_t Utf8FirstCodePoint(std::string_view s);

/// Whether `s` is valid UTF-8 (no overlong forms, surrogates or code points past U+10FFFF),
/// read up to its first NUL byte as g_utf8_validate(s, -1) does.
bool Utf8Valid(std::string_view s);

/// Whether chr() accepts the code point (GLib's g_unichar_validate, and not 0).
bool Utf8EncodableCodePoint(char32_t c);

/// Appends the UTF-8 encoding of `c` (precondition: Utf8EncodableCodePoint(c)).
void AppendUtf8(std::string& out, char32_t c);

}  // namespace coons::io::scad
