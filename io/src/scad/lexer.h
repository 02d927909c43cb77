#pragma once
// The lexer of the OpenSCAD scene language (private to io): UTF-8 text to tokens with
// 1-based line and column. `include <f>` and `use <f>` come out as one token each carrying
// the path; the parser resolves them.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "diagnostics.h"

namespace coons::io::scad {

enum class Tok : std::uint8_t {
  kEnd,
  kError,  ///< text holds the message
  kNumber,
  kString,
  kIdent,
  kInclude,  ///< text holds the path between < >
  kUse,
  // keywords
  kModule, kFunction, kIf, kElse, kFor, kLet, kAssert, kEcho, kEach, kTrue, kFalse, kUndef,
  // operators and punctuation
  kLe, kGe, kEq, kNe, kAnd, kOr, kShl, kShr,
  kPlus, kMinus, kStar, kSlash, kPercent, kCaret, kLess, kGreater, kBang, kQuestion, kColon,
  kAssign, kDot, kComma, kSemicolon, kLParen, kRParen, kLBracket, kRBracket, kLBrace, kRBrace,
  kHash, kAmp, kPipe, kTilde,
};

struct Token {
  Tok kind = Tok::kEnd;
  int line = 0;
  int column = 0;
  double number = 0.0;
  std::string text;  ///< identifier, decoded string, include path or error message
};

/// Tokenizes `text`. Lexical warnings (undefined escape sequences, imprecise integers) go
/// to `diag` located in `fileName`. Always ends with a kEnd token; a lexical error gives a
/// kError token (unterminated string or comment, stray character) and stops.
std::vector<Token> Lex(std::string_view text, const std::string& fileName, Diagnostics& diag);

/// The spelling of a token kind in messages ("'('", "identifier", "end of file").
std::string Describe(const Token& t);

}  // namespace coons::io::scad
