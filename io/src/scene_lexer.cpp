#include "scene_lexer.h"

#include <cctype>
#include <charconv>
#include <cstdlib>

namespace coons::io {

Result<std::vector<SceneToken>> LexScene(const std::string& text, const std::string& file) {
  std::vector<SceneToken> out;
  int line = 1, col = 1;
  std::size_t i = 0;
  auto advance = [&](std::size_t n) {
    for (std::size_t k = 0; k < n && i < text.size(); ++k, ++i) {
      if (text[i] == '\n') {
        ++line;
        col = 1;
      } else {
        ++col;
      }
    }
  };
  auto error = [&](const std::string& msg) {
    return MakeError(ErrorCode::kParse, msg).At(FileLoc{file, line, col});
  };
  while (i < text.size()) {
    char c = text[i];
    if (std::isspace(static_cast<unsigned char>(c))) {
      advance(1);
      continue;
    }
    if (c == '/' && i + 1 < text.size() && text[i + 1] == '/') {
      while (i < text.size() && text[i] != '\n') advance(1);
      continue;
    }
    if (c == '/' && i + 1 < text.size() && text[i + 1] == '*') {
      FileLoc start{file, line, col};
      std::size_t end = text.find("*/", i + 2);
      if (end == std::string::npos)
        return MakeError(ErrorCode::kParse, "unterminated /* comment").At(start);
      advance(end + 2 - i);
      continue;
    }
    SceneToken tok;
    tok.loc = FileLoc{file, line, col};
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_' || c == '$') {
      std::size_t j = i + 1;
      while (j < text.size() &&
             (std::isalnum(static_cast<unsigned char>(text[j])) || text[j] == '_'))
        ++j;
      tok.kind = TokenKind::kIdent;
      tok.text = text.substr(i, j - i);
      advance(j - i);
    } else if (std::isdigit(static_cast<unsigned char>(c)) ||
               (c == '.' && i + 1 < text.size() &&
                std::isdigit(static_cast<unsigned char>(text[i + 1])))) {
      std::size_t j = i;
      while (j < text.size() && std::isdigit(static_cast<unsigned char>(text[j]))) ++j;
      if (j < text.size() && text[j] == '.') {
        ++j;
        while (j < text.size() && std::isdigit(static_cast<unsigned char>(text[j]))) ++j;
      }
      if (j < text.size() && (text[j] == 'e' || text[j] == 'E')) {
        std::size_t k = j + 1;
        if (k < text.size() && (text[k] == '+' || text[k] == '-')) ++k;
        if (k < text.size() && std::isdigit(static_cast<unsigned char>(text[k]))) {
          while (k < text.size() && std::isdigit(static_cast<unsigned char>(text[k]))) ++k;
          j = k;
        }
      }
      tok.kind = TokenKind::kNumber;
      tok.text = text.substr(i, j - i);
      tok.number = std::strtod(tok.text.c_str(), nullptr);
      advance(j - i);
    } else if (c == '"') {
      std::string s;
      std::size_t j = i + 1;
      bool closed = false;
      while (j < text.size()) {
        char d = text[j];
        if (d == '"') {
          closed = true;
          break;
        }
        if (d == '\\' && j + 1 < text.size()) {
          char e = text[j + 1];
          s += e == 'n' ? '\n' : e == 't' ? '\t' : e == 'r' ? '\r' : e;
          j += 2;
          continue;
        }
        s += d;
        ++j;
      }
      if (!closed) return error("unterminated string");
      tok.kind = TokenKind::kString;
      tok.text = std::move(s);
      advance(j + 1 - i);
    } else {
      static const char* kTwo[] = {"<=", ">=", "==", "!=", "&&", "||"};
      tok.kind = TokenKind::kPunct;
      for (const char* two : kTwo)
        if (text.compare(i, 2, two) == 0) tok.text = two;
      if (tok.text.empty()) {
        if (std::string("()[]{},;=+-*/%!#?:<>^.&|~").find(c) == std::string::npos)
          return error(std::string("unexpected character '") + c + "'");
        tok.text = std::string(1, c);
      }
      advance(tok.text.size());
    }
    out.push_back(std::move(tok));
  }
  SceneToken end;
  end.loc = FileLoc{file, line, col};
  out.push_back(end);
  return out;
}

}  // namespace coons::io
