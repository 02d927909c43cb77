#include "mesh_io_util.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <tbb/parallel_for.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "coons/io/atomic_file.h"
#include "coons/tessellate/polygon_triangulation.h"

namespace coons::io::mesh {

Error ParseError(const std::string& file, int line, int col, const std::string& msg) {
  return MakeError(ErrorCode::kParse, msg).At(FileLoc{file, line, col});
}

Error ByteError(const std::string& file, std::uint64_t offset, const std::string& msg) {
  return MakeError(ErrorCode::kParse, "at byte " + std::to_string(offset) + ": " + msg)
      .At(FileLoc{file, 0, 0});
}

Status CheckTriangles(std::uint64_t triangles, const MeshReadOptions& options,
                      const std::string& what, const FileLoc& loc) {
  if (options.maxTriangles == 0 || triangles <= options.maxTriangles) return {};
  return MakeError(ErrorCode::kLimitExceeded, what + " " + std::to_string(triangles) +
                                                  " triangles, over the limit of " +
                                                  std::to_string(options.maxTriangles))
      .At(loc);
}

Result<MappedFile> MappedFile::Open(const std::string& path) {
  MappedFile f;
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  struct stat st {};
  if (fd >= 0 && ::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && st.st_size > 0) {
    // MAP_POPULATE maps every page in one call instead of one fault per page.
    void* p = ::mmap(nullptr, static_cast<std::size_t>(st.st_size), PROT_READ,
                     MAP_PRIVATE | MAP_POPULATE, fd, 0);
    ::close(fd);
    if (p != MAP_FAILED) {
      // The readers go front to back.
      ::madvise(p, static_cast<std::size_t>(st.st_size), MADV_SEQUENTIAL | MADV_WILLNEED);
      f.map_ = static_cast<const char*>(p);
      f.size_ = static_cast<std::size_t>(st.st_size);
      return f;
    }
  } else if (fd >= 0) {
    ::close(fd);
  }
  // Not mappable (empty, a folder, missing): ReadFile gives the right error or the bytes.
  COONS_ASSIGN_OR_RETURN(f.copy_, ReadFile(path));
  return f;
}

MappedFile& MappedFile::operator=(MappedFile&& o) noexcept {
  if (this != &o) {
    if (map_) ::munmap(const_cast<char*>(map_), size_);
    map_ = std::exchange(o.map_, nullptr);
    size_ = std::exchange(o.size_, 0);
    copy_ = std::move(o.copy_);
  }
  return *this;
}

MappedFile::~MappedFile() {
  if (map_) ::munmap(const_cast<char*>(map_), size_);
}

void AddPolygons(const PolygonSoup& polygons, kernel::Mesh& mesh) {
  constexpr std::uint32_t kMaxEarClipped = 256;
  const std::size_t n = polygons.sizes.size();
  const bool withMaterials = !polygons.materials.empty();
  bool allTriangles = true;
  for (std::uint32_t s : polygons.sizes) allTriangles &= s == 3;
  const std::size_t base = mesh.triangles.size();
  if (withMaterials && mesh.sourceIds.size() != base) mesh.sourceIds.resize(base, 0);
  if (allTriangles) {
    if (mesh.triangles.capacity() < base + n) ReserveLarge(mesh.triangles, base + n);
    mesh.triangles.resize(base + n);
    if (withMaterials)
      mesh.sourceIds.insert(mesh.sourceIds.end(), polygons.materials.begin(),
                            polygons.materials.end());
    // memcpy's pointers must not be null, even for 0 bytes (an empty vector's data() may be).
    if (n > 0)
      std::memcpy(mesh.triangles.data() + base, polygons.corners.data(),
                  n * sizeof(kernel::Triangle));
    return;
  }
  // Fixed-size blocks (not one per thread) so that the output order is the polygon order.
  constexpr std::size_t kBlock = 1 << 14;
  const std::size_t blocks = (n + kBlock - 1) / kBlock;
  std::vector<std::size_t> firstCorner(blocks + 1, 0);
  for (std::size_t b = 0, c = 0, f = 0; b < blocks; ++b) {
    firstCorner[b] = c;
    for (std::size_t e = std::min(n, f + kBlock); f < e; ++f) c += polygons.sizes[f];
  }
  std::vector<std::vector<kernel::Triangle>> tris(blocks);
  std::vector<std::vector<std::uint32_t>> ids(blocks);
  tbb::parallel_for(std::size_t{0}, blocks, [&](std::size_t b) {
    std::size_t c = firstCorner[b];
    std::vector<std::uint32_t> loop;
    for (std::size_t f = b * kBlock, e = std::min(n, f + kBlock); f < e; ++f) {
      const std::uint32_t s = polygons.sizes[f];
      const std::uint32_t* corner = polygons.corners.data() + c;
      c += s;
      if (s == 3) {
        tris[b].push_back({corner[0], corner[1], corner[2]});
      } else if (s > kMaxEarClipped) {
        // Ear clipping is quadratic: a hostile file of one huge polygon must not take
        // minutes. Such polygons (never seen from real exporters) are fanned.
        for (std::uint32_t k = 1; k + 1 < s; ++k)
          tris[b].push_back({corner[0], corner[k], corner[k + 1]});
      } else {
        loop.assign(corner, corner + s);
        for (const kernel::Triangle& t : tessellate::TriangulatePolygon(mesh.positions, loop))
          tris[b].push_back(t);
      }
      if (withMaterials) ids[b].resize(tris[b].size(), polygons.materials[f]);
    }
  });
  for (std::size_t b = 0; b < blocks; ++b) {
    mesh.triangles.insert(mesh.triangles.end(), tris[b].begin(), tris[b].end());
    if (withMaterials) mesh.sourceIds.insert(mesh.sourceIds.end(), ids[b].begin(), ids[b].end());
  }
}

FileLoc LocateOffset(const std::string& file, std::string_view text, std::size_t offset) {
  offset = std::min(offset, text.size());
  int line = 1;
  std::size_t lineStart = 0;
  for (std::size_t i = 0; i < offset; ++i)
    if (text[i] == '\n') {
      ++line;
      lineStart = i + 1;
    }
  return FileLoc{file, line, static_cast<int>(offset - lineStart) + 1};
}

Status CheckWritable(const std::string& path, const kernel::Mesh& mesh) {
  if (!mesh.IndicesValid())
    return MakeError(ErrorCode::kInvalidArgument,
                     "cannot write '" + path + "': mesh has out-of-range triangle indices");
  return {};
}

void WriteFormatted(std::ostream& os, std::size_t count,
                    const std::function<void(std::size_t, std::size_t, std::string&)>& format) {
  constexpr std::size_t kBlock = 1 << 14, kGroup = 64;
  const std::size_t blocks = (count + kBlock - 1) / kBlock;
  std::vector<std::string> text(std::min(blocks, kGroup));
  for (std::size_t first = 0; first < blocks; first += kGroup) {
    const std::size_t last = std::min(blocks, first + kGroup);
    tbb::parallel_for(first, last, [&](std::size_t b) {
      std::string& out = text[b - first];
      out.clear();
      format(b * kBlock, std::min(count, (b + 1) * kBlock), out);
    });
    for (std::size_t b = first; b < last && os; ++b)
      os.write(text[b - first].data(), static_cast<std::streamsize>(text[b - first].size()));
  }
}

std::vector<std::optional<MeshMaterial>> SourceMaterials(const MeshWriteOptions& options) {
  std::vector<std::optional<MeshMaterial>> out;
  if (!options.sourceMaterials.empty()) {
    for (const MeshMaterial& m : options.sourceMaterials) out.push_back(m);
  } else {
    for (std::size_t i = 0; i < options.sourceColors.size(); ++i) {
      if (!options.sourceColors[i]) {
        out.emplace_back();
        continue;
      }
      MeshMaterial m;
      m.name = "source_" + std::to_string(i);
      m.rgba = *options.sourceColors[i];
      out.push_back(m);
    }
  }
  for (auto& m : out) {
    if (!m) continue;
    if (m->name.empty()) m->name = "unnamed";
    for (char& c : m->name)
      if (static_cast<unsigned char>(c) <= ' ' || c == '#' || static_cast<unsigned char>(c) >= 127)
        c = '_';
  }
  return out;
}

}  // namespace coons::io::mesh
