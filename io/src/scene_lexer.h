#pragma once
// Tokens of the OpenSCAD scene language (private to io).

#include <string>
#include <vector>

#include "coons/kernel/result.h"

namespace coons::io {

enum class TokenKind { kIdent, kNumber, kString, kPunct, kEnd };

struct SceneToken {
  TokenKind kind = TokenKind::kEnd;
  std::string text;   ///< identifier, punctuation, or the string's decoded contents
  double number = 0;  ///< for kNumber
  FileLoc loc;
};

/// Splits `text` into tokens; comments (// and /* */) and whitespace are skipped. The list
/// always ends with a kEnd token. Errors: kParse at the offending character (an unterminated
/// string or comment, a character the language does not use).
Result<std::vector<SceneToken>> LexScene(const std::string& text, const std::string& fileName);

}  // namespace coons::io
