#pragma once
// Shared by the mesh readers and writers (private to io): located errors, the triangle limit,
// whole-file reads by memory mapping, number parsing and formatting, and the triangulation of
// collected polygons.

#include <charconv>
#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "coons/io/mesh_readers.h"
#include "coons/io/mesh_writers.h"
#include "coons/kernel/error.h"
#include "coons/kernel/huge_pages.h"
#include "coons/kernel/mesh.h"
#include "coons/kernel/result.h"

namespace coons::io::mesh {

/// kParse at file:line:col.
Error ParseError(const std::string& file, int line, int col, const std::string& msg);
/// kParse for binary data: "file: at byte N: msg".
Error ByteError(const std::string& file, std::uint64_t offset, const std::string& msg);
/// kLimitExceeded when `triangles` (read so far, or declared) pass options.maxTriangles.
Status CheckTriangles(std::uint64_t triangles, const MeshReadOptions& options,
                      const std::string& what, const FileLoc& loc);

/// A whole regular file, memory-mapped read-only (or read into memory where mapping fails,
/// e.g. an empty file). Move-only; unmaps on destruction.
class MappedFile {
 public:
  static Result<MappedFile> Open(const std::string& path);
  MappedFile() = default;
  MappedFile(MappedFile&& o) noexcept { *this = std::move(o); }
  MappedFile& operator=(MappedFile&& o) noexcept;
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;
  ~MappedFile();
  std::string_view bytes() const { return map_ ? std::string_view(map_, size_) : copy_; }

 private:
  const char* map_ = nullptr;
  std::size_t size_ = 0;
  std::string copy_;
};

inline bool IsBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

/// Parses a finite double at p (a leading '+' allowed), advancing p. False on anything else.
inline bool ParseDouble(const char*& p, const char* end, double& v) {
  if (p < end && *p == '+') ++p;
  auto [q, ec] = std::from_chars(p, end, v);
  if (ec != std::errc() || !std::isfinite(v)) return false;
  p = q;
  return true;
}

/// Parses a decimal integer at p (a leading '+' allowed), advancing p.
inline bool ParseInt(const char*& p, const char* end, std::int64_t& v) {
  if (p < end && *p == '+') ++p;
  auto [q, ec] = std::from_chars(p, end, v);
  if (ec != std::errc()) return false;
  p = q;
  return true;
}

/// Appends the shortest decimal form of `v` that reads back to the same value.
template <typename T>
inline void AppendNumber(std::string& out, T v) {
  char buf[32];
  auto [q, ec] = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, q);
}
inline void AppendNumber(std::string& out, std::uint64_t v) {
  char buf[24];
  auto [q, ec] = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, q);
}

using kernel::AdviseHugePages;
using kernel::ReserveLarge;

/// v.resize(n) of a fresh vector, likewise.
template <typename V>
void ResizeLarge(V& v, std::size_t n) {
  ReserveLarge(v, n);
  v.resize(n);
}

/// Polygons as read: sizes, their corners (indices into positions, already checked) and, when
/// the file assigns them, one material per polygon.
struct PolygonSoup {
  std::vector<std::uint32_t> sizes;
  std::vector<std::uint32_t> corners;
  std::vector<std::uint32_t> materials;  ///< empty, or one per polygon
};

/// Appends the triangles of `polygons` to `mesh` in polygon order (triangles as they are,
/// larger polygons up to 256 corners by tessellate::TriangulatePolygon, robust for concave
/// and slightly non-planar loops; larger ones, which only hostile files have, are fanned so
/// that ear clipping's quadratic time stays bounded), with a source id per triangle when the
/// polygons have materials. Parallel over ranges of polygons, concatenated in order: the result
/// does not depend on the thread count.
void AddPolygons(const PolygonSoup& polygons, kernel::Mesh& mesh);

/// Converts `text` position to 1-based line and column (for errors found after a fast scan).
FileLoc LocateOffset(const std::string& file, std::string_view text, std::size_t offset);

/// kInvalidArgument naming `path` when the mesh's indices are out of range.
Status CheckWritable(const std::string& path, const kernel::Mesh& mesh);

/// Formats items [0, count) in parallel by fixed blocks (`format(begin, end, out)` appends the
/// text of items begin..end to out) and writes the blocks to `os` in order, a bounded number
/// of blocks at a time.
void WriteFormatted(std::ostream& os, std::size_t count,
                    const std::function<void(std::size_t, std::size_t, std::string&)>& format);

/// The material of each source id that options give one (sourceMaterials, else sourceColors
/// named "source_<id>"), names made one word; nullopt where none.
std::vector<std::optional<MeshMaterial>> SourceMaterials(const MeshWriteOptions& options);

}  // namespace coons::io::mesh
