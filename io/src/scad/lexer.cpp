#include "lexer.h"

#include <cerrno>
#include <cstdlib>
#include <string>

namespace coons::io::scad {
namespace {

bool IsDigit(char c) { return c >= '0' && c <= '9'; }
bool IsHex(char c) {
  return IsDigit(c) || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F');
}
bool IsIdStart(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' || c == '$';
}
bool IsIdRest(char c) { return IsIdStart(c) || IsDigit(c); }

void AppendUtf8(std::string& out, unsigned long cp) {
  if (cp == 0 || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return;
  if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xC0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += static_cast<char>(0xE0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (cp >> 18));
    out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
}

struct KeywordEntry {
  std::string_view word;
  Tok tok;
};
constexpr KeywordEntry kKeywords[] = {
    {"module", Tok::kModule}, {"function", Tok::kFunction}, {"if", Tok::kIf},
    {"else", Tok::kElse},     {"for", Tok::kFor},           {"let", Tok::kLet},
    {"assert", Tok::kAssert}, {"echo", Tok::kEcho},         {"each", Tok::kEach},
    {"true", Tok::kTrue},     {"false", Tok::kFalse},       {"undef", Tok::kUndef},
};

class Lexer {
 public:
  Lexer(std::string_view text, const std::string& file, Diagnostics& diag)
      : s_(text), file_(file), diag_(diag) {}

  std::vector<Token> Run() {
    std::vector<Token> out;
    out.reserve(s_.size() / 3 + 4);
    for (;;) {
      Token t = Next();
      const bool stop = t.kind == Tok::kEnd || t.kind == Tok::kError;
      out.push_back(std::move(t));
      if (stop) break;
    }
    return out;
  }

 private:
  char Peek(std::size_t k = 0) const { return p_ + k < s_.size() ? s_[p_ + k] : '\0'; }
  bool AtEnd() const { return p_ >= s_.size(); }
  void Advance() {
    if (s_[p_] == '\n') {
      ++line_;
      col_ = 1;
    } else {
      ++col_;
    }
    ++p_;
  }
  void Warn(std::string msg) { diag_.Warning(std::move(msg), FileLoc{file_, line_, col_}); }

  Token Make(Tok k, int line, int col) {
    Token t;
    t.kind = k;
    t.line = line;
    t.column = col;
    return t;
  }
  Token Error(std::string msg, int line, int col) {
    Token t = Make(Tok::kError, line, col);
    t.text = std::move(msg);
    return t;
  }

  // Skips blanks (including U+00A0 in UTF-8 and Latin-1, U+FEFF) and comments. Returns false
  // with `err` set for an unterminated comment.
  bool SkipSpace(Token& err) {
    for (;;) {
      if (AtEnd()) return true;
      const unsigned char c = static_cast<unsigned char>(Peek());
      if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v') {
        Advance();
      } else if (c == 0xC2 && static_cast<unsigned char>(Peek(1)) == 0xA0) {
        Advance();
        Advance();
      } else if (c == 0xEF && static_cast<unsigned char>(Peek(1)) == 0xBB &&
                 static_cast<unsigned char>(Peek(2)) == 0xBF) {
        Advance();
        Advance();
        Advance();
      } else if (c == 0xA0) {
        Advance();
      } else if (c == '/' && Peek(1) == '/') {
        while (!AtEnd() && Peek() != '\n') Advance();
      } else if (c == '/' && Peek(1) == '*') {
        const int line = line_, col = col_;
        Advance();
        Advance();
        for (;;) {
          if (AtEnd()) {
            err = Error("unterminated /* comment", line, col);
            return false;
          }
          if (Peek() == '*' && Peek(1) == '/') {
            Advance();
            Advance();
            break;
          }
          Advance();
        }
      } else {
        return true;
      }
    }
  }

  Token Next() {
    Token err;
    if (!SkipSpace(err)) return err;
    const int line = line_, col = col_;
    if (AtEnd()) return Make(Tok::kEnd, line, col);
    const char c = Peek();
    if (c == '"') return LexString(line, col);
    if (IsDigit(c) || (c == '.' && IsDigit(Peek(1)))) return LexNumberOrId(line, col);
    if (IsIdStart(c)) return LexWord(line, col);
    if (static_cast<unsigned char>(c) >= 0x80) {
      return Error("unexpected character (byte 0x" + HexByte(c) + ")", line, col);
    }
    auto two = [&](char next, Tok yes, Tok no) {
      Advance();
      if (Peek() == next) {
        Advance();
        return Make(yes, line, col);
      }
      return Make(no, line, col);
    };
    switch (c) {
      case '<':
        Advance();
        if (Peek() == '=') { Advance(); return Make(Tok::kLe, line, col); }
        if (Peek() == '<') { Advance(); return Make(Tok::kShl, line, col); }
        return Make(Tok::kLess, line, col);
      case '>':
        Advance();
        if (Peek() == '=') { Advance(); return Make(Tok::kGe, line, col); }
        if (Peek() == '>') { Advance(); return Make(Tok::kShr, line, col); }
        return Make(Tok::kGreater, line, col);
      case '=': return two('=', Tok::kEq, Tok::kAssign);
      case '!': return two('=', Tok::kNe, Tok::kBang);
      case '&': return two('&', Tok::kAnd, Tok::kAmp);
      case '|': return two('|', Tok::kOr, Tok::kPipe);
      default: break;
    }
    Tok k;
    switch (c) {
      case '+': k = Tok::kPlus; break;
      case '-': k = Tok::kMinus; break;
      case '*': k = Tok::kStar; break;
      case '/': k = Tok::kSlash; break;
      case '%': k = Tok::kPercent; break;
      case '^': k = Tok::kCaret; break;
      case '?': k = Tok::kQuestion; break;
      case ':': k = Tok::kColon; break;
      case '.': k = Tok::kDot; break;
      case ',': k = Tok::kComma; break;
      case ';': k = Tok::kSemicolon; break;
      case '(': k = Tok::kLParen; break;
      case ')': k = Tok::kRParen; break;
      case '[': k = Tok::kLBracket; break;
      case ']': k = Tok::kRBracket; break;
      case '{': k = Tok::kLBrace; break;
      case '}': k = Tok::kRBrace; break;
      case '#': k = Tok::kHash; break;
      case '~': k = Tok::kTilde; break;
      default: {
        std::string shown = (c >= 32 && c < 127) ? std::string("'") + c + "'"
                                                 : "(byte 0x" + HexByte(c) + ")";
        return Error("unexpected character " + shown, line, col);
      }
    }
    Advance();
    return Make(k, line, col);
  }

  static std::string HexByte(char c) {
    static const char* d = "0123456789abcdef";
    const unsigned char u = static_cast<unsigned char>(c);
    return std::string{d[u >> 4], d[u & 15]};
  }

  Token LexString(int line, int col) {
    Advance();  // opening quote
    Token t = Make(Tok::kString, line, col);
    std::string& out = t.text;
    for (;;) {
      if (AtEnd()) return Error("unterminated string", line, col);
      const char c = Peek();
      if (c == '"') {
        Advance();
        return t;
      }
      if (c != '\\') {
        out += c;
        Advance();
        continue;
      }
      const char e = Peek(1);
      if (e == '\n' || (e == '\r' && Peek(2) == '\n')) {
        Advance();
        if (Peek() == '\r') Advance();
        Advance();
        continue;
      }
      switch (e) {
        case 'n': out += '\n'; Advance(); Advance(); continue;
        case 't': out += '\t'; Advance(); Advance(); continue;
        case 'r': out += '\r'; Advance(); Advance(); continue;
        case '\\': out += '\\'; Advance(); Advance(); continue;
        case '"': out += '"'; Advance(); Advance(); continue;
        default: break;
      }
      if (e == 'x' && Peek(2) >= '0' && Peek(2) <= '7' && IsHex(Peek(3))) {
        const unsigned long v = std::strtoul(std::string(s_.substr(p_ + 2, 2)).c_str(), nullptr, 16);
        out += v == 0 ? ' ' : static_cast<char>(v);
        for (int i = 0; i < 4; ++i) Advance();
        continue;
      }
      const int n = e == 'u' ? 4 : e == 'U' ? 6 : 0;
      if (n > 0) {
        bool ok = true;
        for (int i = 0; i < n; ++i) ok = ok && IsHex(Peek(2 + i));
        if (ok) {
          const unsigned long cp =
              std::strtoul(std::string(s_.substr(p_ + 2, n)).c_str(), nullptr, 16);
          AppendUtf8(out, cp);
          for (int i = 0; i < n + 2; ++i) Advance();
          continue;
        }
      }
      Warn("Undefined escape sequence");
      Advance();  // the backslash alone is dropped; the next character is kept
    }
  }

  Token LexNumberOrId(int line, int col) {
    const std::size_t start = p_;
    // Hex literal (development branch).
    if (Peek() == '0' && (Peek(1) == 'x') && IsHex(Peek(2))) {
      std::size_t q = p_ + 2;
      while (q < s_.size() && IsHex(s_[q])) ++q;
      const std::string digits(s_.substr(p_ + 2, q - p_ - 2));
      errno = 0;
      const unsigned long long v = std::strtoull(digits.c_str(), nullptr, 16);
      Token t = Make(Tok::kNumber, line, col);
      t.number = static_cast<double>(v);
      if (errno != 0) {
        Warn("Hexadecimal constant \"0x" + digits + "\" too large");
      } else if (static_cast<unsigned long long>(t.number) != v) {
        Warn("Integer \"0x" + digits + "\" cannot be represented precisely");
      }
      while (p_ < q) Advance();
      return t;
    }
    // Longest of: a number, or an identifier of [0-9a-zA-Z_] (names starting with digits
    // are deprecated but accepted); a tie goes to the number.
    std::size_t q = p_;
    while (q < s_.size() && IsDigit(s_[q])) ++q;
    bool isFloat = false;
    if (q < s_.size() && s_[q] == '.') {
      std::size_t r = q + 1;
      while (r < s_.size() && IsDigit(s_[r])) ++r;
      if (r > q + 1 || q > p_) {
        q = r;
        isFloat = true;
      }
    }
    if (q < s_.size() && (s_[q] == 'e' || s_[q] == 'E')) {
      std::size_t r = q + 1;
      if (r < s_.size() && (s_[r] == '+' || s_[r] == '-')) ++r;
      if (r < s_.size() && IsDigit(s_[r])) {
        while (r < s_.size() && IsDigit(s_[r])) ++r;
        q = r;
        isFloat = true;
      }
    }
    std::size_t idEnd = p_;
    if (IsDigit(Peek())) {
      while (idEnd < s_.size() && IsIdRest(s_[idEnd]) && s_[idEnd] != '$') ++idEnd;
    }
    if (idEnd > q) {
      Token t = Make(Tok::kIdent, line, col);
      t.text = std::string(s_.substr(start, idEnd - start));
      diag_.Deprecated("Variable names starting with digits (" + t.text +
                           ") will be removed in future releases.",
                       FileLoc{file_, line, col});
      while (p_ < idEnd) Advance();
      return t;
    }
    const std::string lit(s_.substr(start, q - start));
    Token t = Make(Tok::kNumber, line, col);
    if (isFloat) {
      t.number = std::strtod(lit.c_str(), nullptr);
    } else {
      errno = 0;
      const unsigned long long v = std::strtoull(lit.c_str(), nullptr, 10);
      t.number = static_cast<double>(v);
      if (errno != 0 || static_cast<unsigned long long>(t.number) != v) {
        Warn("Integer \"" + lit + "\" cannot be represented precisely");
        t.number = std::strtod(lit.c_str(), nullptr);
      }
    }
    while (p_ < q) Advance();
    return t;
  }

  Token LexWord(int line, int col) {
    const std::size_t start = p_;
    Advance();
    while (!AtEnd() && IsIdRest(Peek()) && Peek() != '$') Advance();
    const std::string_view word = s_.substr(start, p_ - start);
    if (word == "include" || word == "use") {
      // include[ \t\r\n]*< ... >
      std::size_t q = p_;
      while (q < s_.size() && (s_[q] == ' ' || s_[q] == '\t' || s_[q] == '\r' || s_[q] == '\n'))
        ++q;
      if (q < s_.size() && s_[q] == '<') {
        while (p_ <= q) Advance();
        Token t = Make(word == "include" ? Tok::kInclude : Tok::kUse, line, col);
        for (;;) {
          if (AtEnd()) {
            return Error(word == "include" ? "Unterminated include statement"
                                           : "Unterminated use statement",
                         line, col);
          }
          const char c = Peek();
          Advance();
          if (c == '>') break;
          if (c == '\n' || c == '\r' || c == '\t') continue;
          t.text += c;
        }
        return t;
      }
    }
    for (const KeywordEntry& k : kKeywords) {
      if (k.word == word) return Make(k.tok, line, col);
    }
    Token t = Make(Tok::kIdent, line, col);
    t.text = std::string(word);
    return t;
  }

  std::string_view s_;
  const std::string& file_;
  Diagnostics& diag_;
  std::size_t p_ = 0;
  int line_ = 1;
  int col_ = 1;
};

}  // namespace

std::vector<Token> Lex(std::string_view text, const std::string& fileName, Diagnostics& diag) {
  return Lexer(text, fileName, diag).Run();
}

std::string Describe(const Token& t) {
  switch (t.kind) {
    case Tok::kEnd: return "end of file";
    case Tok::kError: return "invalid input";
    case Tok::kNumber: return "number";
    case Tok::kString: return "string";
    case Tok::kIdent: return "identifier '" + t.text + "'";
    case Tok::kInclude: return "include";
    case Tok::kUse: return "use";
    case Tok::kModule: return "'module'";
    case Tok::kFunction: return "'function'";
    case Tok::kIf: return "'if'";
    case Tok::kElse: return "'else'";
    case Tok::kFor: return "'for'";
    case Tok::kLet: return "'let'";
    case Tok::kAssert: return "'assert'";
    case Tok::kEcho: return "'echo'";
    case Tok::kEach: return "'each'";
    case Tok::kTrue: return "'true'";
    case Tok::kFalse: return "'false'";
    case Tok::kUndef: return "'undef'";
    case Tok::kLe: return "'<='";
    case Tok::kGe: return "'>='";
    case Tok::kEq: return "'=='";
    case Tok::kNe: return "'!='";
    case Tok::kAnd: return "'&&'";
    case Tok::kOr: return "'||'";
    case Tok::kShl: return "'<<'";
    case Tok::kShr: return "'>>'";
    case Tok::kPlus: return "'+'";
    case Tok::kMinus: return "'-'";
    case Tok::kStar: return "'*'";
    case Tok::kSlash: return "'/'";
    case Tok::kPercent: return "'%'";
    case Tok::kCaret: return "'^'";
    case Tok::kLess: return "'<'";
    case Tok::kGreater: return "'>'";
    case Tok::kBang: return "'!'";
    case Tok::kQuestion: return "'?'";
    case Tok::kColon: return "':'";
    case Tok::kAssign: return "'='";
    case Tok::kDot: return "'.'";
    case Tok::kComma: return "','";
    case Tok::kSemicolon: return "';'";
    case Tok::kLParen: return "'('";
    case Tok::kRParen: return "')'";
    case Tok::kLBracket: return "'['";
    case Tok::kRBracket: return "']'";
    case Tok::kLBrace: return "'{'";
    case Tok::kRBrace: return "'}'";
    case Tok::kHash: return "'#'";
    case Tok::kAmp: return "'&'";
    case Tok::kPipe: return "'|'";
    case Tok::kTilde: return "'~'";
  }
  return "token";
}

}  // namespace coons::io::scad
