#include "coons/io/mesh_readers.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <map>
#include <sstream>

#include "coons/io/atomic_file.h"
#include "coons/io/gltf.h"
#include "coons/io/threemf.h"
#include "coons/tessellate/polygon_triangulation.h"

namespace coons::io {
namespace {

Error ParseError(const std::string& file, int line, int col, const std::string& msg) {
  return MakeError(ErrorCode::kParse, msg).At(FileLoc{file, line, col});
}

// Splits text into lines, keeping 1-based line numbers; strips '\r'.
std::vector<std::string_view> Lines(const std::string& text) {
  std::vector<std::string_view> lines;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string_view l(text.data() + start, end - start);
    if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
    lines.push_back(l);
    if (end == text.size()) break;
    start = end + 1;
  }
  return lines;
}

// Whitespace tokens of a line with their 1-based columns.
struct Token {
  std::string_view text;
  int column;
};
std::vector<Token> Tokens(std::string_view line) {
  std::vector<Token> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    if (i >= line.size()) break;
    std::size_t j = i;
    while (j < line.size() && !std::isspace(static_cast<unsigned char>(line[j]))) ++j;
    out.push_back({line.substr(i, j - i), static_cast<int>(i) + 1});
    i = j;
  }
  return out;
}

bool ToDouble(std::string_view s, double& v) {
  // std::from_chars for double is available in GCC 11+.
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return ec == std::errc() && p == s.data() + s.size() && std::isfinite(v);
}

bool ToLong(std::string_view s, long& v) {
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return ec == std::errc() && p == s.data() + s.size();
}

void AddPolygon(kernel::Mesh& mesh, const std::vector<std::uint32_t>& loop) {
  for (const kernel::Triangle& t : tessellate::TriangulatePolygon(mesh.positions, loop))
    mesh.triangles.push_back(t);
}

// kLimitExceeded when `triangles` (read so far, or declared) pass the limit.
Status CheckTriangles(std::uint64_t triangles, const MeshReadOptions& options,
                      const std::string& what, const FileLoc& loc) {
  if (options.maxTriangles == 0 || triangles <= options.maxTriangles) return {};
  return MakeError(ErrorCode::kLimitExceeded, what + " " + std::to_string(triangles) +
                                                  " triangles, over the limit of " +
                                                  std::to_string(options.maxTriangles))
      .At(loc);
}

}  // namespace

std::string LowerExtension(const std::string& path) {
  std::size_t slash = path.find_last_of('/');
  std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext;
}

Result<kernel::Mesh> ParseObj(const std::string& text, const std::string& name,
                              const MeshReadOptions& options) {
  kernel::Mesh mesh;
  std::vector<std::string_view> lines = Lines(text);
  for (std::size_t ln = 0; ln < lines.size(); ++ln) {
    const int lineNo = static_cast<int>(ln) + 1;
    std::vector<Token> tok = Tokens(lines[ln]);
    if (tok.empty() || tok[0].text[0] == '#') continue;
    if (tok[0].text == "v") {
      if (tok.size() < 4)
        return ParseError(name, lineNo, tok[0].column, "vertex needs 3 coordinates");
      kernel::Vec3 p;
      for (int k = 0; k < 3; ++k)
        if (!ToDouble(tok[k + 1].text, p[k]))
          return ParseError(name, lineNo, tok[k + 1].column,
                            "invalid vertex coordinate '" + std::string(tok[k + 1].text) + "'");
      mesh.positions.push_back(p);
    } else if (tok[0].text == "f") {
      if (tok.size() < 4)
        return ParseError(name, lineNo, tok[0].column, "face needs 3 or more vertices");
      std::vector<std::uint32_t> loop;
      for (std::size_t k = 1; k < tok.size(); ++k) {
        std::string_view s = tok[k].text.substr(0, tok[k].text.find('/'));
        long idx = 0;
        if (!ToLong(s, idx) || idx == 0)
          return ParseError(name, lineNo, tok[k].column,
                            "invalid face index '" + std::string(tok[k].text) + "'");
        long n = static_cast<long>(mesh.positions.size());
        long resolved = idx > 0 ? idx - 1 : n + idx;
        if (resolved < 0 || resolved >= n)
          return ParseError(name, lineNo, tok[k].column,
                            "face index " + std::to_string(idx) + " out of range (" +
                                std::to_string(n) + " vertices so far)");
        loop.push_back(static_cast<std::uint32_t>(resolved));
      }
      COONS_RETURN_IF_ERROR(CheckTriangles(mesh.triangles.size() + loop.size() - 2, options,
                                           "the mesh has at least",
                                           FileLoc{name, lineNo, tok[0].column}));
      AddPolygon(mesh, loop);
    }
  }
  return mesh;
}

Result<kernel::Mesh> ReadObj(const std::string& path, const MeshReadOptions& options) {
  COONS_ASSIGN_OR_RETURN(std::string text, ReadFile(path));
  return ParseObj(text, path, options);
}

Result<kernel::Mesh> ParseStl(const std::string& bytes, const std::string& name,
                              const MeshReadOptions& options) {
  kernel::Mesh mesh;
  // STL repeats each vertex per facet; merge exact duplicates so the mesh is connected.
  std::map<std::array<double, 3>, std::uint32_t> index;
  auto vertex = [&](const kernel::Vec3& p) {
    auto [it, inserted] =
        index.try_emplace({p.x, p.y, p.z}, static_cast<std::uint32_t>(mesh.positions.size()));
    if (inserted) mesh.positions.push_back(p);
    return it->second;
  };
  auto addFacet = [&](const kernel::Vec3 v[3]) {
    kernel::Triangle t{vertex(v[0]), vertex(v[1]), vertex(v[2])};
    mesh.triangles.push_back(t);
  };
  bool ascii = bytes.size() >= 5 && bytes.compare(0, 5, "solid") == 0 &&
               bytes.find("facet", 5) != std::string::npos;
  if (bytes.size() >= 84) {
    std::uint32_t n;
    std::memcpy(&n, bytes.data() + 80, 4);
    if (84 + 50ull * n == bytes.size()) ascii = false;  // exact binary size wins
  }
  if (!ascii) {
    if (bytes.size() < 84)
      return ParseError(
          name, 0, 0,
          "binary STL is truncated (" + std::to_string(bytes.size()) + " bytes, header needs 84)");
    std::uint32_t n;
    std::memcpy(&n, bytes.data() + 80, 4);
    if (bytes.size() < 84 + 50ull * n)
      return ParseError(name, 0, 0,
                        "binary STL declares " + std::to_string(n) + " triangles but holds only " +
                            std::to_string((bytes.size() - 84) / 50));
    COONS_RETURN_IF_ERROR(CheckTriangles(n, options, "binary STL declares", FileLoc{name, 0, 0}));
    for (std::uint32_t t = 0; t < n; ++t) {
      const char* rec = bytes.data() + 84 + 50ull * t + 12;
      kernel::Vec3 v[3];
      for (int k = 0; k < 3; ++k)
        for (int c = 0; c < 3; ++c) {
          float f;
          std::memcpy(&f, rec + 12 * k + 4 * c, 4);
          if (!std::isfinite(f))
            return ParseError(
                name, 0, 0,
                "binary STL triangle " + std::to_string(t) + " has a non-finite coordinate");
          v[k][c] = f;
        }
      addFacet(v);
    }
    return mesh;
  }
  std::vector<std::string_view> lines = Lines(bytes);
  kernel::Vec3 v[3];
  int count = 0;
  for (std::size_t ln = 0; ln < lines.size(); ++ln) {
    std::vector<Token> tok = Tokens(lines[ln]);
    if (tok.empty()) continue;
    const int lineNo = static_cast<int>(ln) + 1;
    if (tok[0].text == "vertex") {
      if (tok.size() < 4)
        return ParseError(name, lineNo, tok[0].column, "vertex needs 3 coordinates");
      if (count >= 3)
        return ParseError(name, lineNo, tok[0].column, "facet has more than 3 vertices");
      for (int c = 0; c < 3; ++c)
        if (!ToDouble(tok[c + 1].text, v[count][c]))
          return ParseError(name, lineNo, tok[c + 1].column,
                            "invalid coordinate '" + std::string(tok[c + 1].text) + "'");
      ++count;
    } else if (tok[0].text == "endloop") {
      if (count != 3)
        return ParseError(name, lineNo, tok[0].column,
                          "facet has " + std::to_string(count) + " vertices, expected 3");
      COONS_RETURN_IF_ERROR(CheckTriangles(mesh.triangles.size() + 1, options,
                                           "the mesh has at least",
                                           FileLoc{name, lineNo, tok[0].column}));
      addFacet(v);
      count = 0;
    }
  }
  return mesh;
}

Result<kernel::Mesh> ReadStl(const std::string& path, const MeshReadOptions& options) {
  COONS_ASSIGN_OR_RETURN(std::string bytes, ReadFile(path));
  return ParseStl(bytes, path, options);
}

Result<kernel::Mesh> ParseOff(const std::string& text, const std::string& name,
                              const MeshReadOptions& options) {
  // OFF is free-form whitespace after the header; track line/column for every token.
  std::vector<std::pair<Token, int>> toks;
  std::vector<std::string_view> lines = Lines(text);
  for (std::size_t ln = 0; ln < lines.size(); ++ln) {
    std::string_view l = lines[ln].substr(0, lines[ln].find('#'));
    for (const Token& t : Tokens(l)) toks.push_back({t, static_cast<int>(ln) + 1});
  }
  std::size_t at = 0;
  auto err = [&](const std::string& msg) {
    if (at < toks.size()) return ParseError(name, toks[at].second, toks[at].first.column, msg);
    return ParseError(name, static_cast<int>(lines.size()), 1, msg + " (unexpected end of file)");
  };
  if (at < toks.size() && (toks[at].first.text == "OFF" || toks[at].first.text == "COFF" ||
                           toks[at].first.text == "NOFF"))
    ++at;
  long counts[3];
  for (long& c : counts) {
    if (at >= toks.size() || !ToLong(toks[at].first.text, c) || c < 0)
      return err("expected vertex, face and edge counts");
    ++at;
  }
  // Every face gives at least one triangle.
  if (options.maxTriangles > 0 && static_cast<std::uint64_t>(counts[1]) > options.maxTriangles)
    return MakeError(ErrorCode::kLimitExceeded, "OFF header declares " + std::to_string(counts[1]) +
                                                    " faces, over the limit of " +
                                                    std::to_string(options.maxTriangles) +
                                                    " triangles")
        .At(FileLoc{name, toks[at - 2].second, toks[at - 2].first.column});
  kernel::Mesh mesh;
  for (long i = 0; i < counts[0]; ++i) {
    kernel::Vec3 p;
    for (int c = 0; c < 3; ++c) {
      if (at >= toks.size() || !ToDouble(toks[at].first.text, p[c]))
        return err("invalid coordinate of vertex " + std::to_string(i));
      ++at;
    }
    mesh.positions.push_back(p);
    // Skip optional per-vertex extras (colours) on the same line.
    int line = toks[at - 1].second;
    while (at < toks.size() && toks[at].second == line) ++at;
  }
  for (long f = 0; f < counts[1]; ++f) {
    long n = 0;
    if (at >= toks.size() || !ToLong(toks[at].first.text, n) || n < 3)
      return err("face " + std::to_string(f) + " needs a vertex count >= 3");
    int line = toks[at].second;
    ++at;
    std::vector<std::uint32_t> loop;
    for (long k = 0; k < n; ++k) {
      long idx = 0;
      if (at >= toks.size() || !ToLong(toks[at].first.text, idx))
        return err("invalid vertex index in face " + std::to_string(f));
      if (idx < 0 || idx >= counts[0])
        return err("vertex index " + std::to_string(idx) + " out of range (" +
                   std::to_string(counts[0]) + " vertices)");
      loop.push_back(static_cast<std::uint32_t>(idx));
      ++at;
    }
    while (at < toks.size() && toks[at].second == line) ++at;  // face colour
    COONS_RETURN_IF_ERROR(CheckTriangles(mesh.triangles.size() + loop.size() - 2, options,
                                         "the mesh has at least", FileLoc{name, line, 1}));
    AddPolygon(mesh, loop);
  }
  return mesh;
}

Result<kernel::Mesh> ReadOff(const std::string& path, const MeshReadOptions& options) {
  COONS_ASSIGN_OR_RETURN(std::string text, ReadFile(path));
  return ParseOff(text, path, options);
}

Result<kernel::Mesh> ReadMesh(const std::string& path, const MeshReadOptions& options) {
  const std::string ext = LowerExtension(path);
  if (ext == ".obj") return ReadObj(path, options);
  if (ext == ".stl") return ReadStl(path, options);
  if (ext == ".off") return ReadOff(path, options);
  if (ext == ".gltf" || ext == ".glb" || ext == ".3mf") {
    auto read = ext == ".3mf" ? ReadThreeMf(path, options) : ReadGltf(path, options);
    if (!read.ok()) return std::move(read).error();
    return std::move(read).value().mesh;
  }
  return MakeError(ErrorCode::kInvalidArgument,
                   "cannot read '" + path + "': unknown extension '" + ext +
                       "' (supported: .obj, .stl, .off, .gltf, .glb, .3mf)");
}

}  // namespace coons::io
