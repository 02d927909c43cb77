#include "coons/io/bpt_format.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <string_view>

#include "coons/io/atomic_file.h"
#include "coons/kernel/format.h"

namespace coons::io {

namespace {

// Reads whitespace-separated tokens and knows where each one starts, for located errors.
class TokenReader {
 public:
  TokenReader(std::string_view text, const std::string& name) : text_(text), name_(name) {}

  // The next token, or an empty view at the end of the text.
  std::string_view Next() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) {
      if (text_[pos_] == '\n') ++line_, lineStart_ = pos_ + 1;
      ++pos_;
    }
    tokLine_ = line_;
    tokColumn_ = static_cast<int>(pos_ - lineStart_) + 1;
    const size_t start = pos_;
    while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
    return text_.substr(start, pos_ - start);
  }

  Error ErrorHere(std::string_view token, const std::string& what) const {
    const std::string got =
        token.empty() ? "end of file" : "'" + std::string(token.substr(0, 40)) + "'";
    return MakeError(ErrorCode::kParse, "expected " + what + ", found " + got)
        .At(FileLoc{name_, tokLine_, tokColumn_});
  }
  FileLoc Loc() const { return FileLoc{name_, tokLine_, tokColumn_}; }
  int Line() const { return tokLine_; }
  // Whether another token follows on the line of the last token.
  bool MoreOnLine() const {
    for (size_t p = pos_; p < text_.size() && text_[p] != '\n'; ++p)
      if (!std::isspace(static_cast<unsigned char>(text_[p]))) return true;
    return false;
  }

 private:
  std::string_view text_;
  const std::string& name_;
  size_t pos_ = 0, lineStart_ = 0;
  int line_ = 1, tokLine_ = 1, tokColumn_ = 1;
};

template <typename T>
bool Parse(std::string_view s, T& v) {
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return ec == std::errc() && p == s.data() + s.size();
}

}  // namespace

Result<std::vector<surfaces::BezierSurface>> ParseBpt(const std::string& text,
                                                      const std::string& name,
                                                      const BptReadOptions& options) {
  TokenReader in(text, name);
  std::string_view tok = in.Next();
  std::uint64_t count = 0;
  if (!Parse(tok, count)) return in.ErrorHere(tok, "the patch count");
  if (in.MoreOnLine()) {
    in.Next();
    return MakeError(ErrorCode::kParse, "the first line must hold only the patch count")
        .At(in.Loc());
  }
  if (options.maxPatches > 0 && count > options.maxPatches)
    return MakeError(ErrorCode::kLimitExceeded, "BPT declares " + std::to_string(count) +
                                                    " patches, over the limit of " +
                                                    std::to_string(options.maxPatches))
        .At(in.Loc());
  std::vector<surfaces::BezierSurface> patches;
  for (std::uint64_t p = 0; p < count; ++p) {
    const std::string which = "patch " + std::to_string(p);
    int degree[2];
    int recordLine = 0;
    for (int d = 0; d < 2; ++d) {
      tok = in.Next();
      if (d == 0) recordLine = in.Line();
      if (!Parse(tok, degree[d]) || in.Line() != recordLine)
        return in.ErrorHere(tok, "the degrees of " + which + " (two integers on one line)");
      if (degree[d] < 1 || degree[d] > curves::kMaxDegree)
        return MakeError(ErrorCode::kParse, which + ": degree " + std::to_string(degree[d]) +
                                                " outside [1, " +
                                                std::to_string(curves::kMaxDegree) + "]")
            .At(in.Loc());
    }
    if (in.MoreOnLine()) {
      in.Next();
      return MakeError(ErrorCode::kParse, which + ": more than two degrees on the line")
          .At(in.Loc());
    }
    const int n = (degree[0] + 1) * (degree[1] + 1);
    // "patch 2 (degrees 3 3: 16 points, one per line)", for the errors of a wrong point count.
    const std::string counted = which + " (degrees " + std::to_string(degree[0]) + " " +
                                std::to_string(degree[1]) + ": " + std::to_string(n) +
                                " points, one per line)";
    std::vector<kernel::Vec3> points(n);
    for (int k = 0; k < n; ++k) {
      int pointLine = 0;
      for (int c = 0; c < 3; ++c) {
        tok = in.Next();
        if (c == 0) pointLine = in.Line();
        double v = 0;
        if (!Parse(tok, v))
          return in.ErrorHere(tok, "coordinate " + std::string(1, "xyz"[c]) + " of point " +
                                       std::to_string(k) + " of " + counted);
        if (in.Line() != pointLine)
          return MakeError(ErrorCode::kParse,
                           which + " point " + std::to_string(k) + ": line " +
                               std::to_string(pointLine) + " has " + std::to_string(c) +
                               " coordinates, not 3; is the point count right? " + counted)
              .At(FileLoc{name, pointLine, 1});
        if (!std::isfinite(v))
          return MakeError(ErrorCode::kParse, which + " point " + std::to_string(k) +
                                                  ": coordinate is " + kernel::FormatNumber(v))
              .At(in.Loc());
        points[k][c] = v;
      }
      if (in.MoreOnLine()) {
        in.Next();  // locate the error at the extra token
        return MakeError(ErrorCode::kParse, which + " point " + std::to_string(k) +
                                                ": more than 3 coordinates on the line")
            .At(in.Loc());
      }
    }
    Result<surfaces::BezierSurface> patch =
        surfaces::BezierSurface::Create(degree[0], degree[1], std::move(points));
    if (!patch.ok()) return Error(patch.error()).At(in.Loc());
    patches.push_back(std::move(patch).value());
  }
  tok = in.Next();
  if (!tok.empty())
    return in.ErrorHere(tok, "the end of the file after " + std::to_string(count) + " patches");
  return patches;
}

Result<std::vector<surfaces::BezierSurface>> ReadBpt(const std::string& path,
                                                     const BptReadOptions& options) {
  COONS_ASSIGN_OR_RETURN(std::string text, ReadFile(path));
  return ParseBpt(text, path, options);
}

Result<std::string> FormatBpt(const std::vector<surfaces::BezierSurface>& patches) {
  std::string out = std::to_string(patches.size()) + "\n";
  for (size_t p = 0; p < patches.size(); ++p) {
    const surfaces::BezierSurface& s = patches[p];
    if (s.IsRational())
      return MakeError(ErrorCode::kInvalidArgument,
                       "patch " + std::to_string(p) + " is rational: BPT has no weights");
    out += std::to_string(s.DegreeU()) + " " + std::to_string(s.DegreeV()) + "\n";
    for (const kernel::Vec3& q : s.ControlPoints())
      out += kernel::FormatNumber(q.x) + " " + kernel::FormatNumber(q.y) + " " +
             kernel::FormatNumber(q.z) + "\n";
  }
  return out;
}

Status WriteBpt(const std::string& path, const std::vector<surfaces::BezierSurface>& patches) {
  COONS_ASSIGN_OR_RETURN(std::string text, FormatBpt(patches));
  return WriteFileAtomically(path, [&](std::ostream& os) -> Status {
    os.write(text.data(), static_cast<std::streamsize>(text.size()));
    return {};
  });
}

}  // namespace coons::io
