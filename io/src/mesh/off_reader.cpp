// OFF reading: free-form whitespace tokens, '#' comments; per-vertex and per-face extras
// (normals, colours) are what remains of their line and are skipped.
#include <algorithm>
#include <cstring>

#include "coons/io/mesh_readers.h"
#include "mesh_io_util.h"

namespace coons::io {
namespace {

using mesh::IsBlank;

class Tokens {
 public:
  Tokens(std::string_view text, const std::string& name) : text_(text), name_(name) {}

  // The next token, crossing lines; empty at the end.
  std::string_view Next() {
    SkipSpace(true);
    start_ = at_;
    while (at_ < text_.size() && !IsBlank(text_[at_]) && text_[at_] != '\n' && text_[at_] != '#')
      ++at_;
    return text_.substr(start_, at_ - start_);
  }
  // Skips what is left of the current line.
  void SkipLine() {
    while (at_ < text_.size() && text_[at_] != '\n') ++at_;
  }
  int line() const { return line_; }
  // Where the last token starts.
  FileLoc Here() const { return FileLoc{name_, line_, static_cast<int>(start_ - lineStart_) + 1}; }
  Error Fail(const std::string& msg) const {
    if (start_ >= text_.size())
      return mesh::ParseError(name_, line_, 1, msg + " (unexpected end of file)");
    return mesh::ParseError(name_, line_, static_cast<int>(start_ - lineStart_) + 1, msg);
  }
  std::size_t size() const { return text_.size(); }

 private:
  void SkipSpace(bool crossLines) {
    while (at_ < text_.size()) {
      const char c = text_[at_];
      if (c == '#') {
        while (at_ < text_.size() && text_[at_] != '\n') ++at_;
      } else if (c == '\n' && crossLines) {
        ++line_;
        lineStart_ = ++at_;
      } else if (IsBlank(c)) {
        ++at_;
      } else {
        break;
      }
    }
  }
  std::string_view text_;
  const std::string& name_;
  std::size_t at_ = 0, start_ = 0, lineStart_ = 0;
  int line_ = 1;
};

bool ToInt(std::string_view s, std::int64_t& v) {
  const char* p = s.data();
  return !s.empty() && mesh::ParseInt(p, s.data() + s.size(), v) && p == s.data() + s.size();
}
bool ToDouble(std::string_view s, double& v) {
  const char* p = s.data();
  return !s.empty() && mesh::ParseDouble(p, s.data() + s.size(), v) && p == s.data() + s.size();
}

}  // namespace

Result<MeshFile> ParseOff(std::string_view text, const std::string& name,
                          const MeshReadOptions& options) {
  Tokens tok(text, name);
  std::string_view t = tok.Next();
  const bool header = t.size() >= 3 && t.substr(t.size() - 3) == "OFF";
  if (header) t = tok.Next();
  std::int64_t counts[3];
  FileLoc facesAt;
  for (int i = 0; i < 3; ++i) {
    if (!ToInt(t, counts[i]) || counts[i] < 0)
      return tok.Fail("expected vertex, face and edge counts");
    if (i == 1) facesAt = tok.Here();
    if (i < 2) t = tok.Next();
  }
  const int countLine = tok.line();
  // Every face gives at least one triangle.
  if (options.maxTriangles > 0 && static_cast<std::uint64_t>(counts[1]) > options.maxTriangles)
    return MakeError(ErrorCode::kLimitExceeded, "OFF header declares " + std::to_string(counts[1]) +
                                                    " faces, over the limit of " +
                                                    std::to_string(options.maxTriangles) +
                                                    " triangles")
        .At(facesAt);
  // Each vertex takes at least 6 bytes ("0 0 0\n"), each face 8 ("3 0 1 2\n").
  if (static_cast<std::uint64_t>(counts[0]) > text.size() / 6 + 1 ||
      static_cast<std::uint64_t>(counts[1]) > text.size() / 8 + 1)
    return mesh::ParseError(name, countLine, 1,
                            "OFF header declares " + std::to_string(counts[0]) + " vertices and " +
                                std::to_string(counts[1]) + " faces, more than the file's " +
                                std::to_string(text.size()) + " bytes can hold");
  tok.SkipLine();
  MeshFile file;
  mesh::ReserveLarge(file.mesh.positions, static_cast<std::size_t>(counts[0]));
  for (std::int64_t i = 0; i < counts[0]; ++i) {
    kernel::Vec3 p;
    for (int c = 0; c < 3; ++c)
      if (!ToDouble(tok.Next(), p[c]))
        return tok.Fail("invalid coordinate of vertex " + std::to_string(i));
    file.mesh.positions.push_back(p);
    tok.SkipLine();
  }
  mesh::PolygonSoup soup;
  std::uint64_t triangles = 0;
  for (std::int64_t f = 0; f < counts[1]; ++f) {
    std::int64_t n = 0;
    if (!ToInt(tok.Next(), n) || n < 3)
      return tok.Fail("face " + std::to_string(f) + " needs a vertex count >= 3");
    if (static_cast<std::uint64_t>(n) > text.size())
      return tok.Fail("face " + std::to_string(f) + " declares " + std::to_string(n) +
                      " vertices, more than the file can hold");
    const int line = tok.line();
    for (std::int64_t k = 0; k < n; ++k) {
      std::int64_t idx = 0;
      if (!ToInt(tok.Next(), idx))
        return tok.Fail("invalid vertex index in face " + std::to_string(f));
      if (idx < 0 || idx >= counts[0])
        return tok.Fail("vertex index " + std::to_string(idx) + " out of range (" +
                        std::to_string(counts[0]) + " vertices)");
      soup.corners.push_back(static_cast<std::uint32_t>(idx));
    }
    soup.sizes.push_back(static_cast<std::uint32_t>(n));
    triangles += static_cast<std::uint64_t>(n) - 2;
    COONS_RETURN_IF_ERROR(
        mesh::CheckTriangles(triangles, options, "the mesh has at least", FileLoc{name, line, 1}));
    tok.SkipLine();  // a face colour
  }
  mesh::AddPolygons(soup, file.mesh);
  return file;
}

Result<kernel::Mesh> ReadOff(const std::string& path, const MeshReadOptions& options) {
  COONS_ASSIGN_OR_RETURN(mesh::MappedFile f, mesh::MappedFile::Open(path));
  COONS_ASSIGN_OR_RETURN(MeshFile file, ParseOff(f.bytes(), path, options));
  return std::move(file.mesh);
}

}  // namespace coons::io
