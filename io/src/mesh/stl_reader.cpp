// STL reading, binary and ASCII. STL repeats every corner per facet; exactly coincident corners
// are merged (first occurrence gives the vertex order) so that the mesh is connected.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>

#include "coons/io/mesh_readers.h"
#include "mesh_io_util.h"

namespace coons::io {
namespace {

using mesh::IsBlank;

template <typename T>
std::uint32_t HashCorner(const T* c) {
  std::uint64_t h = 0x9E3779B97F4A7C15ull;
  for (int k = 0; k < 3; ++k) {
    std::uint64_t b = 0;
    std::memcpy(&b, c + k, sizeof(T));
    h = (h ^ b) * 0xff51afd7ed558ccdull;
    h ^= h >> 32;
  }
  return static_cast<std::uint32_t>(h);
}

// Merges exactly equal corners into shared vertices numbered in order of first occurrence.
// `corner(i, xyz)` gives corner i (of 3 per triangle) with -0 made +0. Two levels, both exact:
// a small direct-mapped table of recently seen corners (it stays in L2 and catches nearly all
// repeats, because exporters write neighbouring facets near each other) in front of an
// open-addressing table of (hash, vertex) pairs over all vertices, whose keys are the
// positions themselves. The large table is touched (and prefetched) only for corners the small
// one misses, mostly new vertices, so it costs one cache miss per vertex instead of one per
// corner. Every entry of either table is an exact key with its final id, so the ids are the
// first-occurrence order whatever the hit rate.
template <typename T, typename Corner>
void Weld(std::size_t n, const Corner& corner, kernel::Mesh& mesh) {
  struct Recent {
    T xyz[3];
    std::uint32_t index;  // kEmpty when free
  };
  struct Slot {
    std::uint32_t hash;
    std::uint32_t index;  // kEmpty when free
  };
  constexpr std::uint32_t kEmpty = 0xffffffffu;
  constexpr std::size_t kRecent = std::size_t{1} << 14;
  std::vector<Recent> recent(kRecent, Recent{{0, 0, 0}, kEmpty});
  // Closed meshes have about n/6 distinct corners; the table grows when 5/8 full.
  std::size_t capacity = std::bit_ceil(std::max<std::size_t>(64, n / 4));
  std::vector<Slot> slots;
  mesh::ReserveLarge(slots, capacity);
  slots.assign(capacity, Slot{0, kEmpty});
  std::vector<kernel::Vec3>& positions = mesh.positions;
  positions.clear();
  mesh::ReserveLarge(positions, std::min<std::size_t>(n, capacity));  // grows when needed
  mesh::ResizeLarge(mesh.triangles, n / 3);
  std::uint32_t* index = mesh.triangles.empty() ? nullptr : mesh.triangles[0].data();
  auto recentSlot = [](std::uint32_t h) { return (h >> 7) & (kRecent - 1); };
  auto grow = [&]() {
    capacity *= 2;
    std::vector<Slot>().swap(slots);
    mesh::ReserveLarge(slots, capacity);
    slots.assign(capacity, Slot{0, kEmpty});
    for (std::size_t v = 0; v < positions.size(); ++v) {
      const T c[3] = {static_cast<T>(positions[v].x), static_cast<T>(positions[v].y),
                      static_cast<T>(positions[v].z)};
      const std::uint32_t h = HashCorner(c);
      std::size_t s = h & (capacity - 1);
      while (slots[s].index != kEmpty) s = (s + 1) & (capacity - 1);
      slots[s] = Slot{h, static_cast<std::uint32_t>(v)};
    }
  };
  auto inRecent = [&](const T* c, std::uint32_t h) {
    const Recent& r = recent[recentSlot(h)];
    return r.index != kEmpty && r.xyz[0] == c[0] && r.xyz[1] == c[1] && r.xyz[2] == c[2];
  };
  constexpr std::size_t kAhead = 8;
  T ring[kAhead][3];
  std::uint32_t ringHash[kAhead];
  auto load = [&](std::size_t i, std::size_t r) {
    corner(i, ring[r]);
    ringHash[r] = HashCorner(ring[r]);
    if (!inRecent(ring[r], ringHash[r])) __builtin_prefetch(&slots[ringHash[r] & (capacity - 1)]);
  };
  for (std::size_t i = 0; i < std::min(n, kAhead); ++i) load(i, i);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t r = i % kAhead;
    const T c[3] = {ring[r][0], ring[r][1], ring[r][2]};
    const std::uint32_t h = ringHash[r];
    if (i + kAhead < n) load(i + kAhead, r);
    Recent& rec = recent[recentSlot(h)];
    if (rec.index != kEmpty && rec.xyz[0] == c[0] && rec.xyz[1] == c[1] && rec.xyz[2] == c[2]) {
      index[i] = rec.index;
      continue;
    }
    std::size_t s = h & (capacity - 1);
    std::uint32_t v;
    while (true) {
      const Slot slot = slots[s];
      if (slot.index == kEmpty) {
        v = static_cast<std::uint32_t>(positions.size());
        slots[s] = Slot{h, v};
        positions.emplace_back(c[0], c[1], c[2]);
        if (8 * positions.size() > 5 * capacity) grow();
        break;
      }
      if (slot.hash == h) {
        const kernel::Vec3& p = positions[slot.index];
        // Exact: a T widened to double compares as the T itself.
        if (p.x == c[0] && p.y == c[1] && p.z == c[2]) {
          v = slot.index;
          break;
        }
      }
      s = (s + 1) & (capacity - 1);
    }
    index[i] = v;
    rec = Recent{{c[0], c[1], c[2]}, v};
  }
}

Result<MeshFile> ParseBinary(std::string_view bytes, const std::string& name,
                             const MeshReadOptions& options) {
  if (bytes.size() < 84)
    return mesh::ByteError(name, bytes.size(),
                           "binary STL is truncated (" + std::to_string(bytes.size()) +
                               " bytes, the header needs 84)");
  std::uint32_t n;
  std::memcpy(&n, bytes.data() + 80, 4);
  if (bytes.size() < 84 + 50ull * n)
    return mesh::ByteError(name, 80,
                           "binary STL declares " + std::to_string(n) +
                               " triangles but holds only " +
                               std::to_string((bytes.size() - 84) / 50));
  COONS_RETURN_IF_ERROR(
      mesh::CheckTriangles(n, options, "binary STL declares", FileLoc{name, 0, 0}));
  const char* facets = bytes.data() + 84;
  // Non-finite coordinates are noted while merging (one pass over the file instead of two; a
  // NaN only makes a vertex of its own) and located afterwards.
  bool finite = true;
  MeshFile file;
  Weld<float>(
      3 * std::size_t{n},
      [&](std::size_t i, float* xyz) {
        std::memcpy(xyz, facets + 50 * (i / 3) + 12 + 12 * (i % 3), 12);
        for (int k = 0; k < 3; ++k) {
          finite &= std::isfinite(xyz[k]);
          xyz[k] += 0.0f;  // -0 and +0 are one vertex
        }
      },
      file.mesh);
  if (!finite) {
    for (std::size_t t = 0; t < n; ++t)
      for (int k = 0; k < 9; ++k) {
        float f;
        std::memcpy(&f, facets + 50 * t + 12 + 4 * k, 4);
        if (!std::isfinite(f))
          return mesh::ByteError(
              name, 84 + 50 * t + 12 + 4 * k,
              "binary STL triangle " + std::to_string(t) + " has a non-finite coordinate");
      }
  }
  return file;
}

Result<MeshFile> ParseAscii(std::string_view text, const std::string& name,
                            const MeshReadOptions& options) {
  std::vector<double> corners;
  // About 200 bytes a facet with full-precision coordinates: one reservation (with huge pages)
  // instead of a doubling chain of copies, each a fresh round of page faults.
  mesh::ReserveLarge(corners, 9 * (text.size() / 160 + 1));
  const char* p = text.data();
  const char* const end = p + text.size();
  int line = 0;
  int inFacet = 0;  // vertices of the current facet
  auto err = [&](const char* at, const char* lineStart, const std::string& msg) {
    return mesh::ParseError(name, line, static_cast<int>(at - lineStart) + 1, msg);
  };
  while (p < end) {
    ++line;
    const char* eol =
        static_cast<const char*>(std::memchr(p, '\n', static_cast<std::size_t>(end - p)));
    if (!eol) eol = end;
    const char* lineStart = p;
    while (p < eol && IsBlank(*p)) ++p;
    const char* word = p;
    while (p < eol && !IsBlank(*p)) ++p;
    const std::string_view key(word, static_cast<std::size_t>(p - word));
    if (key == "vertex") {
      if (inFacet >= 3) return err(word, lineStart, "facet has more than 3 vertices");
      for (int k = 0; k < 3; ++k) {
        while (p < eol && IsBlank(*p)) ++p;
        const char* at = p;
        double v;
        if (p == eol) return err(word, lineStart, "vertex needs 3 coordinates");
        if (!mesh::ParseDouble(p, eol, v) || (p < eol && !IsBlank(*p)))
          return err(
              at, lineStart,
              "invalid coordinate '" + std::string(at, std::find_if(at, eol, IsBlank)) + "'");
        corners.push_back(v + 0.0);
      }
      ++inFacet;
    } else if (key == "endloop") {
      if (inFacet != 3)
        return err(word, lineStart,
                   "facet has " + std::to_string(inFacet) + " vertices, expected 3");
      inFacet = 0;
      COONS_RETURN_IF_ERROR(
          mesh::CheckTriangles(corners.size() / 9, options, "the mesh has at least",
                               FileLoc{name, line, static_cast<int>(word - lineStart) + 1}));
    }
    p = eol + 1;
  }
  if (inFacet != 0)
    return mesh::ParseError(name, line, 1, "the file ends inside a facet (truncated)");
  MeshFile file;
  Weld<double>(
      corners.size() / 3,
      [&](std::size_t i, double* xyz) { std::memcpy(xyz, corners.data() + 3 * i, 24); }, file.mesh);
  return file;
}

}  // namespace

Result<MeshFile> ParseStl(std::string_view bytes, const std::string& name,
                          const MeshReadOptions& options) {
  bool ascii = bytes.size() >= 5 && bytes.substr(0, 5) == "solid" &&
               bytes.find("facet", 5) != std::string_view::npos;
  if (bytes.size() >= 84) {
    std::uint32_t n;
    std::memcpy(&n, bytes.data() + 80, 4);
    if (84 + 50ull * n == bytes.size()) ascii = false;  // the exact binary size wins
  }
  return ascii ? ParseAscii(bytes, name, options) : ParseBinary(bytes, name, options);
}

Result<kernel::Mesh> ReadStl(const std::string& path, const MeshReadOptions& options) {
  COONS_ASSIGN_OR_RETURN(mesh::MappedFile f, mesh::MappedFile::Open(path));
  COONS_ASSIGN_OR_RETURN(MeshFile file, ParseStl(f.bytes(), path, options));
  return std::move(file.mesh);
}

}  // namespace coons::io
