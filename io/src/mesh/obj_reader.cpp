// Wavefront OBJ (+MTL) reading. The file is cut into fixed-size chunks at line boundaries;
// chunks are parsed in parallel into vertices, polygons with unresolved indices and local
// material names, then merged in file order (so neither the result nor the error reported
// depends on the thread count).
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <map>

#include "coons/io/mesh_readers.h"
#include "mesh_io_util.h"

namespace coons::io {
namespace {

using mesh::IsBlank;

// A negative OBJ index is relative to the vertices read so far, which a chunk only knows
// relative to its own start: such corners are listed apart (corner, index relative to the
// chunk's first vertex) and resolved when the chunks are merged.
struct RelativeCorner {
  std::size_t corner;
  std::int64_t index;
};
constexpr std::uint32_t kInherit = 0xffffffffu;  // material in effect where the chunk starts
constexpr std::size_t kChunkBytes = std::size_t{1} << 22;

struct ChunkError {
  std::size_t offset = 0;  // into the whole text
  std::string message;
};

struct Chunk {
  std::size_t begin = 0, end = 0;
  std::vector<kernel::Vec3> positions;
  std::vector<std::uint32_t> sizes;
  std::vector<std::uint32_t> corners;  // 0-based; relative ones fixed up from `relative`
  std::vector<RelativeCorner> relative;
  bool allTriangles = true;
  std::vector<std::uint32_t> faceMaterial;      // local index or kInherit; empty: all kInherit
  std::vector<std::string_view> materialNames;  // local index -> name
  std::vector<std::string_view> libraries;      // mtllib names
  std::uint32_t lastMaterial = kInherit;        // local index in effect at the end
  std::optional<ChunkError> error;
};

const char* LineEnd(const char* p, const char* end) {
  const void* nl = std::memchr(p, '\n', static_cast<std::size_t>(end - p));
  return nl ? static_cast<const char*>(nl) : end;
}

std::string_view RestOfLine(const char* p, const char* eol) {
  while (p < eol && IsBlank(*p)) ++p;
  while (eol > p && IsBlank(eol[-1])) --eol;
  return {p, static_cast<std::size_t>(eol - p)};
}

bool Keyword(const char* p, const char* eol, std::string_view word) {
  return static_cast<std::size_t>(eol - p) > word.size() &&
         std::memcmp(p, word.data(), word.size()) == 0 && IsBlank(p[word.size()]);
}

bool EndsToken(const char* p, const char* end) { return p == end || IsBlank(*p) || *p == '\n'; }

const char* SkipBlanks(const char* p, const char* end) {
  while (p < end && IsBlank(*p)) ++p;
  return p;
}

// A decimal integer with an optional sign (faster than from_chars for short indices).
bool ParseIndex(const char*& p, const char* end, std::int64_t& v) {
  const bool negative = p < end && *p == '-';
  const char* q = p + (negative || (p < end && *p == '+'));
  const char* first = q;
  std::uint64_t x = 0;
  while (q < end && static_cast<unsigned>(*q - '0') < 10 && q - first < 18)
    x = 10 * x + (*q++ - '0');
  if (q == first || (q < end && static_cast<unsigned>(*q - '0') < 10)) return false;
  v = negative ? -static_cast<std::int64_t>(x) : static_cast<std::int64_t>(x);
  p = q;
  return true;
}

// Skips the /vt/vn part of a face corner, checking it is made of indices.
bool SkipCornerTail(const char*& p, const char* end) {
  for (int k = 0; k < 2 && p < end && *p == '/'; ++k) {
    ++p;
    if (p < end && (*p == '/' || EndsToken(p, end))) continue;  // v//vn, or an empty part
    std::int64_t unused;
    if (!ParseIndex(p, end, unused)) return false;
  }
  return EndsToken(p, end);
}

std::string TokenAt(const char* at, const char* end) {
  const char* stop = at;
  while (!EndsToken(stop, end)) ++stop;
  return std::string(at, stop);
}

void ParseChunk(std::string_view text, Chunk& c) {
  const char* const base = text.data();
  const char* p = base + c.begin;
  const char* const end = base + c.end;
  std::uint32_t material = kInherit;
  // Capacity is address space: pages are touched only as they fill, and growing would copy.
  const std::size_t bytes = c.end - c.begin;
  mesh::ReserveLarge(c.positions, bytes / 8 + 1);  // "v 0 0 0\n"
  mesh::ReserveLarge(c.corners, bytes / 2 + 3);    // "f 1 2 3\n" and longer lists
  mesh::ReserveLarge(c.sizes, bytes / 8 + 1);
  auto fail = [&](const char* at, std::string msg) {
    c.error = ChunkError{static_cast<std::size_t>(at - base), std::move(msg)};
  };
  while (p < end) {
    p = SkipBlanks(p, end);
    if (p >= end) break;
    const char* const lineStart = p;
    if (*p == '\n') {
      ++p;
      continue;
    }
    if (p[0] == 'v' && p + 1 < end && IsBlank(p[1])) {
      p += 2;
      kernel::Vec3 v;
      for (int k = 0; k < 3; ++k) {
        p = SkipBlanks(p, end);
        if (p == end || *p == '\n') return fail(lineStart, "vertex needs 3 coordinates");
        const char* at = p;
        if (!mesh::ParseDouble(p, end, v[k]) || !EndsToken(p, end))
          return fail(at, "invalid vertex coordinate '" + TokenAt(at, end) + "'");
      }
      c.positions.push_back(v);  // w and vertex colours, if any, are skipped below
    } else if (p[0] == 'f' && p + 1 < end && IsBlank(p[1])) {
      p += 2;
      std::uint32_t n = 0;
      const std::int64_t localVertices = static_cast<std::int64_t>(c.positions.size());
      while (true) {
        p = SkipBlanks(p, end);
        if (p == end || *p == '\n' || *p == '#') break;
        const char* at = p;
        std::int64_t idx = 0;
        if (!ParseIndex(p, end, idx) || idx == 0 || !SkipCornerTail(p, end))
          return fail(at, "invalid face index '" + TokenAt(at, end) + "'");
        if (idx > 0xffffffffll || idx < -0xffffffffll)
          return fail(at, "face index " + std::to_string(idx) + " out of range");
        if (idx > 0) {
          c.corners.push_back(static_cast<std::uint32_t>(idx - 1));
        } else {
          c.relative.push_back({c.corners.size(), localVertices + idx});
          c.corners.push_back(0);
        }
        ++n;
      }
      if (n < 3) {
        c.corners.resize(c.corners.size() - n);
        return fail(lineStart, "face needs 3 or more vertices");
      }
      c.sizes.push_back(n);
      c.allTriangles &= n == 3;
      if (!c.faceMaterial.empty() || material != kInherit) c.faceMaterial.push_back(material);
    } else {
      const char* eol = LineEnd(p, end);
      if (Keyword(p, eol, "usemtl")) {
        std::string_view name = RestOfLine(p + 6, eol);
        auto it = std::find(c.materialNames.begin(), c.materialNames.end(), name);
        material = static_cast<std::uint32_t>(it - c.materialNames.begin());
        if (it == c.materialNames.end()) c.materialNames.push_back(name);
        // Faces so far inherit the material in effect where the chunk starts.
        if (c.faceMaterial.empty()) c.faceMaterial.assign(c.sizes.size(), kInherit);
      } else if (Keyword(p, eol, "mtllib")) {
        c.libraries.push_back(RestOfLine(p + 6, eol));
      }
      p = eol;
    }
    if (p < end && *p != '\n') p = LineEnd(p, end);
    ++p;
  }
  c.lastMaterial = material;
}

// Cuts `text` into chunks of about kChunkBytes that end after a newline.
std::vector<Chunk> SplitChunks(std::string_view text) {
  std::vector<Chunk> chunks;
  std::size_t at = 0;
  while (at < text.size()) {
    std::size_t stop = std::min(text.size(), at + kChunkBytes);
    if (stop < text.size()) {
      const void* nl = std::memchr(text.data() + stop, '\n', text.size() - stop);
      stop = nl ? static_cast<std::size_t>(static_cast<const char*>(nl) - text.data()) + 1
                : text.size();
    }
    Chunk c;
    c.begin = at;
    c.end = stop;
    chunks.push_back(std::move(c));
    at = stop;
  }
  return chunks;
}

// The offset of the start of the `face`-th face line of a chunk (for located errors).
std::size_t FaceOffset(std::string_view text, const Chunk& c, std::size_t face) {
  Chunk probe;
  probe.begin = c.begin;
  std::size_t at = c.begin;
  while (at < c.end) {
    std::size_t eol = text.find('\n', at);
    if (eol == std::string_view::npos || eol > c.end) eol = c.end;
    probe.end = eol;
    probe.sizes.clear();
    probe.begin = at;
    ParseChunk(text, probe);
    if (!probe.sizes.empty() && face-- == 0) return at;
    at = eol + 1;
  }
  return c.begin;
}

std::optional<double> Number(std::string_view s) {
  double v = 0;
  const char* p = s.data();
  if (!mesh::ParseDouble(p, s.data() + s.size(), v)) return std::nullopt;
  return v;
}

// Reads newmtl/Kd/Ks/Ns/d/Tr from an .mtl; unknown records are skipped, unreadable numbers
// leave the default.
void ReadMaterialLibrary(std::string_view text,
                         std::map<std::string, MeshMaterial, std::less<>>& out) {
  MeshMaterial* current = nullptr;
  const char* p = text.data();
  const char* end = p + text.size();
  while (p < end) {
    const char* eol = LineEnd(p, end);
    std::string_view line = RestOfLine(p, eol);
    p = eol + 1;
    std::size_t sp = line.find_first_of(" \t");
    std::string_view key = line.substr(0, sp);
    std::string_view rest = sp == std::string_view::npos
                                ? std::string_view()
                                : RestOfLine(line.data() + sp, line.data() + line.size());
    if (key == "newmtl") {
      current = &out[std::string(rest)];
      current->name = std::string(rest);
      continue;
    }
    if (!current) continue;
    std::vector<double> values;
    for (std::size_t i = 0; i < rest.size();) {
      while (i < rest.size() && IsBlank(rest[i])) ++i;
      std::size_t j = i;
      while (j < rest.size() && !IsBlank(rest[j])) ++j;
      if (j > i) {
        if (auto v = Number(rest.substr(i, j - i)))
          values.push_back(*v);
        else
          break;
      }
      i = j;
    }
    if (key == "Kd" && values.size() >= 3) {
      current->rgba = {values[0], values[1], values[2], current->rgba.a};
    } else if (key == "Ks" && values.size() >= 3) {
      current->specular = kernel::Vec3(values[0], values[1], values[2]);
    } else if (key == "Ns" && !values.empty()) {
      current->shininess = values[0];
    } else if (key == "d" && !values.empty()) {
      current->rgba.a = values[0];
    } else if (key == "Tr" && !values.empty()) {
      current->rgba.a = 1.0 - values[0];
    }
  }
}

}  // namespace

Result<MeshFile> ParseObj(std::string_view text, const std::string& name,
                          const MeshReadOptions& options) {
  std::vector<Chunk> chunks = SplitChunks(text);
  tbb::parallel_for(std::size_t{0}, chunks.size(),
                    [&](std::size_t i) { ParseChunk(text, chunks[i]); });
  auto at = [&](std::size_t offset) { return mesh::LocateOffset(name, text, offset); };
  for (const Chunk& c : chunks)
    if (c.error) return MakeError(ErrorCode::kParse, c.error->message).At(at(c.error->offset));

  // Materials: global ids in order of first use.
  MeshFile file;
  std::vector<std::string> materialNames;
  std::vector<std::vector<std::uint32_t>> localToGlobal(chunks.size());
  std::uint32_t inEffect = kInherit;  // no usemtl yet: "default", created when used
  bool anyMaterial = false;
  for (const Chunk& c : chunks) anyMaterial |= !c.materialNames.empty();
  auto globalId = [&](std::string_view n) {
    auto it = std::find(materialNames.begin(), materialNames.end(), n);
    if (it == materialNames.end()) {
      materialNames.emplace_back(n);
      return static_cast<std::uint32_t>(materialNames.size() - 1);
    }
    return static_cast<std::uint32_t>(it - materialNames.begin());
  };

  std::size_t vertexCount = 0, cornerCount = 0, faceCount = 0;
  std::uint64_t triangles = 0;
  for (std::size_t ci = 0; ci < chunks.size(); ++ci) {
    const Chunk& c = chunks[ci];
    for (std::size_t f = 0; f < c.sizes.size(); ++f) {
      triangles += c.sizes[f] - 2;
      if (options.maxTriangles != 0 && triangles > options.maxTriangles) {
        COONS_RETURN_IF_ERROR(mesh::CheckTriangles(triangles, options, "the mesh has at least",
                                                   at(FaceOffset(text, c, f))));
      }
    }
    vertexCount += c.positions.size();
    cornerCount += c.corners.size();
    faceCount += c.sizes.size();
  }

  if (vertexCount >= 0xffffffffu)
    return MakeError(ErrorCode::kLimitExceeded, "the OBJ has " + std::to_string(vertexCount) +
                                                    " vertices, more than 32-bit indices address")
        .At(FileLoc{name, 0, 0});
  bool allTriangles = true;
  for (const Chunk& c : chunks) allTriangles &= c.allTriangles;
  mesh::PolygonSoup soup;
  mesh::ResizeLarge(file.mesh.positions, vertexCount);
  // Triangles go straight to the mesh; other polygons through the triangulation.
  std::uint32_t* cornersOut;
  if (allTriangles) {
    mesh::ResizeLarge(file.mesh.triangles, faceCount);
    cornersOut = faceCount ? file.mesh.triangles[0].data() : nullptr;
  } else {
    mesh::ResizeLarge(soup.sizes, faceCount);
    mesh::ResizeLarge(soup.corners, cornerCount);
    cornersOut = soup.corners.data();
  }
  std::vector<std::uint32_t> faceMaterials(anyMaterial ? faceCount : 0);
  std::vector<std::size_t> vertexBase(chunks.size()), cornerBase(chunks.size()),
      faceBase(chunks.size());
  std::vector<std::uint32_t> materialAtStart(chunks.size());
  std::vector<std::string> libraries;
  // Faces before the first usemtl use "default", which then comes first (order of first use).
  std::uint32_t defaultId = kInherit;
  bool usesDefault = false;
  for (std::size_t ci = 0; anyMaterial && ci < chunks.size(); ++ci) {
    const Chunk& c = chunks[ci];
    usesDefault |= c.faceMaterial.empty() && !c.sizes.empty();
    for (std::uint32_t m : c.faceMaterial) usesDefault |= m == kInherit;
    if (!c.materialNames.empty()) break;  // later chunks start with a material in effect
  }
  if (usesDefault) defaultId = globalId("default");
  // Materials resolve sequentially (one lookup per distinct name per chunk).
  for (std::size_t ci = 0, v = 0, k = 0, f = 0; ci < chunks.size(); ++ci) {
    const Chunk& c = chunks[ci];
    vertexBase[ci] = v;
    cornerBase[ci] = k;
    faceBase[ci] = f;
    v += c.positions.size();
    k += c.corners.size();
    f += c.sizes.size();
    materialAtStart[ci] = inEffect;
    for (std::string_view n : c.materialNames) localToGlobal[ci].push_back(globalId(n));
    if (c.lastMaterial != kInherit) inEffect = localToGlobal[ci][c.lastMaterial];
    for (std::string_view lib : c.libraries) libraries.emplace_back(lib);
  }
  std::vector<std::optional<ChunkError>> indexErrors(chunks.size());
  tbb::parallel_for(std::size_t{0}, chunks.size(), [&](std::size_t ci) {
    Chunk& c = chunks[ci];
    std::copy(c.positions.begin(), c.positions.end(), file.mesh.positions.begin() + vertexBase[ci]);
    std::vector<kernel::Vec3>().swap(c.positions);
    if (!allTriangles) std::copy(c.sizes.begin(), c.sizes.end(), soup.sizes.begin() + faceBase[ci]);
    for (const RelativeCorner& r : c.relative) {
      const std::int64_t resolved = static_cast<std::int64_t>(vertexBase[ci]) + r.index;
      c.corners[r.corner] = resolved < 0 ? 0xffffffffu : static_cast<std::uint32_t>(resolved);
    }
    const std::uint32_t n = static_cast<std::uint32_t>(vertexCount);
    std::uint32_t* out = cornersOut + cornerBase[ci];
    std::uint32_t bad = 0;
    for (std::size_t k = 0; k < c.corners.size(); ++k) {
      out[k] = c.corners[k];
      bad |= c.corners[k] >= n;
    }
    if (bad) {
      std::size_t k = 0;
      while (c.corners[k] < n) ++k;
      std::size_t face = 0, first = 0;
      while (first + c.sizes[face] <= k) first += c.sizes[face++];
      // The corner's token on the face's line: skip "f" and the corners before it.
      const char* p = text.data() + FaceOffset(text, c, face);
      const char* end = text.data() + c.end;
      p = SkipBlanks(p, end);
      if (p < end) ++p;  // the "f"
      for (std::size_t j = 0; j <= k - first && p < end && *p != '\n'; ++j) {
        p = SkipBlanks(p, end);
        if (j < k - first)
          while (!EndsToken(p, end)) ++p;
      }
      const std::string token = TokenAt(p, end);
      indexErrors[ci] = ChunkError{static_cast<std::size_t>(p - text.data()),
                                   "face index " + token.substr(0, token.find('/')) +
                                       " out of range (" + std::to_string(n) + " vertices)"};
      return;
    }
    if (anyMaterial)
      for (std::size_t f = 0; f < c.sizes.size(); ++f) {
        std::uint32_t m = c.faceMaterial.empty() ? kInherit : c.faceMaterial[f];
        m = m == kInherit ? materialAtStart[ci] : localToGlobal[ci][m];
        faceMaterials[faceBase[ci] + f] = m == kInherit ? defaultId : m;
      }
  });
  for (const auto& e : indexErrors)
    if (e) return MakeError(ErrorCode::kParse, e->message).At(at(e->offset));
  chunks.clear();
  if (allTriangles) {
    file.mesh.sourceIds = std::move(faceMaterials);
  } else {
    soup.materials = std::move(faceMaterials);
    mesh::AddPolygons(soup, file.mesh);
  }

  if (anyMaterial) {
    std::map<std::string, MeshMaterial, std::less<>> library;
    // mtllib names are resolved against the folder of the OBJ (when `name` is a path).
    const std::filesystem::path folder = std::filesystem::path(name).parent_path();
    for (const std::string& lib : libraries) {
      auto bytes = mesh::MappedFile::Open((folder / lib).string());
      if (bytes.ok()) ReadMaterialLibrary(bytes->bytes(), library);
    }
    for (const std::string& n : materialNames) {
      auto it = library.find(n);
      MeshMaterial m = it != library.end() ? it->second : MeshMaterial{};
      m.name = n;
      file.materials.push_back(std::move(m));
    }
  }
  return file;
}

Result<kernel::Mesh> ReadObj(const std::string& path, const MeshReadOptions& options) {
  COONS_ASSIGN_OR_RETURN(mesh::MappedFile f, mesh::MappedFile::Open(path));
  COONS_ASSIGN_OR_RETURN(MeshFile file, ParseObj(f.bytes(), path, options));
  return std::move(file.mesh);
}

}  // namespace coons::io
