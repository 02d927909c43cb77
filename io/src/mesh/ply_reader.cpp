// PLY reading: the header's elements and properties drive a reader for ASCII or binary
// (either byte order) bodies. Only vertex x/y/z/colours and face vertex lists are kept.
#include <tbb/parallel_for.h>

#include <algorithm>
#include <bit>
#include <cstring>

#include "coons/io/mesh_readers.h"
#include "mesh_io_util.h"

namespace coons::io {
namespace {

using mesh::IsBlank;

enum class Type { kInt8, kUint8, kInt16, kUint16, kInt32, kUint32, kFloat32, kFloat64 };

int Size(Type t) {
  switch (t) {
    case Type::kInt8:
    case Type::kUint8:
      return 1;
    case Type::kInt16:
    case Type::kUint16:
      return 2;
    case Type::kInt32:
    case Type::kUint32:
    case Type::kFloat32:
      return 4;
    case Type::kFloat64:
      return 8;
  }
  return 1;
}

std::optional<Type> ParseType(std::string_view s) {
  static const std::pair<std::string_view, Type> kTypes[] = {
      {"char", Type::kInt8},      {"int8", Type::kInt8},       {"uchar", Type::kUint8},
      {"uint8", Type::kUint8},    {"short", Type::kInt16},     {"int16", Type::kInt16},
      {"ushort", Type::kUint16},  {"uint16", Type::kUint16},   {"int", Type::kInt32},
      {"int32", Type::kInt32},    {"uint", Type::kUint32},     {"uint32", Type::kUint32},
      {"float", Type::kFloat32},  {"float32", Type::kFloat32}, {"double", Type::kFloat64},
      {"float64", Type::kFloat64}};
  for (const auto& [n, t] : kTypes)
    if (n == s) return t;
  return std::nullopt;
}

// What a property feeds.
enum class Role { kSkip, kX, kY, kZ, kRed, kGreen, kBlue, kAlpha, kIndices };

struct Property {
  std::string name;
  Type type = Type::kFloat32;
  bool list = false;
  Type countType = Type::kUint8;
  Role role = Role::kSkip;
};

struct Element {
  std::string name;
  std::uint64_t count = 0;
  std::vector<Property> properties;
  int headerLine = 0;
};

enum class Format { kAscii, kLittle, kBig };

struct Header {
  Format format = Format::kAscii;
  std::vector<Element> elements;
  std::size_t bodyOffset = 0;
  int bodyLine = 0;
};

std::vector<std::string_view> Words(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && IsBlank(line[i])) ++i;
    std::size_t j = i;
    while (j < line.size() && !IsBlank(line[j])) ++j;
    if (j > i) out.push_back(line.substr(i, j - i));
    i = j;
  }
  return out;
}

Result<Header> ParseHeader(std::string_view bytes, const std::string& name) {
  Header h;
  if (bytes.substr(0, 4) != "ply\n" && bytes.substr(0, 5) != "ply\r\n")
    return mesh::ByteError(name, 0, "not a PLY file (it must start with \"ply\")");
  std::size_t at = 0;
  int line = 0;
  bool haveFormat = false;
  while (true) {
    if (at >= bytes.size())
      return mesh::ParseError(name, line, 1, "the PLY header has no end_header (truncated)");
    std::size_t eol = bytes.find('\n', at);
    if (eol == std::string_view::npos) eol = bytes.size();
    ++line;
    std::vector<std::string_view> w = Words(bytes.substr(at, eol - at));
    at = eol + 1;
    auto bad = [&](const std::string& msg) { return mesh::ParseError(name, line, 1, msg); };
    if (w.empty() || w[0] == "comment" || w[0] == "obj_info" || w[0] == "ply") continue;
    if (w[0] == "format") {
      if (w.size() < 2) return bad("format needs a type");
      if (w[1] == "ascii")
        h.format = Format::kAscii;
      else if (w[1] == "binary_little_endian")
        h.format = Format::kLittle;
      else if (w[1] == "binary_big_endian")
        h.format = Format::kBig;
      else
        return bad("unknown PLY format '" + std::string(w[1]) + "'");
      haveFormat = true;
    } else if (w[0] == "element") {
      std::int64_t count = -1;
      const char* p = w.size() == 3 ? w[2].data() : nullptr;
      if (!p || !mesh::ParseInt(p, w[2].data() + w[2].size(), count) || count < 0 ||
          p != w[2].data() + w[2].size())
        return bad("element needs a name and a count >= 0");
      h.elements.push_back({std::string(w[1]), static_cast<std::uint64_t>(count), {}, line});
    } else if (w[0] == "property") {
      if (h.elements.empty()) return bad("property before any element");
      Property prop;
      if (w.size() == 5 && w[1] == "list") {
        auto ct = ParseType(w[2]);
        auto it = ParseType(w[3]);
        if (!ct || !it || *ct == Type::kFloat32 || *ct == Type::kFloat64)
          return bad("invalid list property types '" + std::string(w[2]) + " " + std::string(w[3]) +
                     "'");
        prop.list = true;
        prop.countType = *ct;
        prop.type = *it;
        prop.name = std::string(w[4]);
      } else if (w.size() == 3) {
        auto t = ParseType(w[1]);
        if (!t) return bad("unknown property type '" + std::string(w[1]) + "'");
        prop.type = *t;
        prop.name = std::string(w[2]);
      } else {
        return bad("property needs a type and a name");
      }
      h.elements.back().properties.push_back(std::move(prop));
    } else if (w[0] == "end_header") {
      if (!haveFormat) return bad("the PLY header has no format line");
      h.bodyOffset = std::min(at, bytes.size());
      h.bodyLine = line + 1;
      return h;
    } else {
      return bad("unknown PLY header line '" + std::string(w[0]) + "'");
    }
  }
}

void AssignRoles(Element& e) {
  for (Property& p : e.properties) {
    if (e.name == "vertex" && !p.list) {
      if (p.name == "x") p.role = Role::kX;
      if (p.name == "y") p.role = Role::kY;
      if (p.name == "z") p.role = Role::kZ;
      if (p.name == "red" || p.name == "diffuse_red" || p.name == "r") p.role = Role::kRed;
      if (p.name == "green" || p.name == "diffuse_green" || p.name == "g") p.role = Role::kGreen;
      if (p.name == "blue" || p.name == "diffuse_blue" || p.name == "b") p.role = Role::kBlue;
      if (p.name == "alpha" || p.name == "diffuse_alpha" || p.name == "a") p.role = Role::kAlpha;
    }
    if (e.name == "face" && p.list && (p.name == "vertex_indices" || p.name == "vertex_index"))
      p.role = Role::kIndices;
  }
}

// A source of values: binary (either order) or ASCII tokens. Fails with a located error.
class Body {
 public:
  Body(std::string_view bytes, const Header& h, const std::string& name)
      : bytes_(bytes), at_(h.bodyOffset), line_(h.bodyLine), format_(h.format), name_(name) {}

  // Reads one value of type t as double (integers exactly up to 2^53).
  bool Read(Type t, double& v) {
    if (format_ == Format::kAscii) return ReadText(t, v);
    const int n = Size(t);
    if (bytes_.size() - at_ < static_cast<std::size_t>(n))
      return Fail("the file ends inside the data (truncated)");
    unsigned char b[8];
    std::memcpy(b, bytes_.data() + at_, n);
    if (format_ == Format::kBig) std::reverse(b, b + n);
    at_ += n;
    switch (t) {
      case Type::kInt8:
        v = static_cast<std::int8_t>(b[0]);
        break;
      case Type::kUint8:
        v = b[0];
        break;
      case Type::kInt16: {
        std::int16_t x;
        std::memcpy(&x, b, 2);
        v = x;
        break;
      }
      case Type::kUint16: {
        std::uint16_t x;
        std::memcpy(&x, b, 2);
        v = x;
        break;
      }
      case Type::kInt32: {
        std::int32_t x;
        std::memcpy(&x, b, 4);
        v = x;
        break;
      }
      case Type::kUint32: {
        std::uint32_t x;
        std::memcpy(&x, b, 4);
        v = x;
        break;
      }
      case Type::kFloat32: {
        float x;
        std::memcpy(&x, b, 4);
        v = x;
        break;
      }
      case Type::kFloat64: {
        std::memcpy(&v, b, 8);
        break;
      }
    }
    return true;
  }

  Error error() const { return error_; }
  // Where the last value started, for errors about its meaning.
  Error ValueError(const std::string& msg) const {
    if (format_ == Format::kAscii) return mesh::ParseError(name_, valueLine_, valueColumn_, msg);
    return mesh::ByteError(name_, valueOffset_, msg);
  }
  std::size_t RemainingBytes() const { return bytes_.size() - at_; }
  void Mark() { valueOffset_ = at_; }

 private:
  bool ReadText(Type t, double& v) {
    while (at_ < bytes_.size() && (IsBlank(bytes_[at_]) || bytes_[at_] == '\n')) {
      if (bytes_[at_] == '\n') {
        ++line_;
        lineStart_ = at_ + 1;
      }
      ++at_;
    }
    valueLine_ = line_;
    valueColumn_ = static_cast<int>(at_ - lineStart_) + 1;
    if (at_ >= bytes_.size()) return Fail("the file ends inside the data (truncated)");
    const char* p = bytes_.data() + at_;
    const char* end = bytes_.data() + bytes_.size();
    const char* start = p;
    bool ok;
    if (t == Type::kFloat32 || t == Type::kFloat64) {
      ok = mesh::ParseDouble(p, end, v);
    } else {
      std::int64_t i = 0;
      ok = mesh::ParseInt(p, end, i);
      v = static_cast<double>(i);
    }
    if (!ok || (p < end && !IsBlank(*p) && *p != '\n')) {
      const char* stop = std::find_if(start, end, [](char c) { return IsBlank(c) || c == '\n'; });
      return Fail("invalid number '" + std::string(start, stop) + "'");
    }
    at_ = static_cast<std::size_t>(p - bytes_.data());
    return true;
  }
  bool Fail(const std::string& msg) {
    error_ = format_ == Format::kAscii
                 ? mesh::ParseError(name_, valueLine_ ? valueLine_ : line_, valueColumn_, msg)
                 : mesh::ByteError(name_, at_, msg);
    return false;
  }

  std::string_view bytes_;
  std::size_t at_;
  int line_;
  std::size_t lineStart_ = 0;
  int valueLine_ = 0, valueColumn_ = 0;
  std::size_t valueOffset_ = 0;
  Format format_;
  std::string name_;
  Error error_{ErrorCode::kParse, ""};
};

// The fewest bytes one instance of `e` takes (lists of zero items): the bound that keeps a
// header count from reserving memory the file cannot fill.
std::uint64_t MinBytes(const Element& e, Format f) {
  std::uint64_t n = 0;
  for (const Property& p : e.properties) {
    const std::uint64_t items = p.role == Role::kIndices ? 3 : 0;  // a face has 3 or more
    n += f == Format::kAscii ? 2 * (1 + items)
                             : Size(p.list ? p.countType : p.type) + items * Size(p.type);
  }
  return n;
}

template <typename T>
T Load(const char* p, bool swap) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, p, sizeof(T));
  if (swap) std::reverse(b, b + sizeof(T));
  T v;
  std::memcpy(&v, b, sizeof(T));
  return v;
}

double LoadAs(const char* p, Type t, bool swap) {
  switch (t) {
    case Type::kInt8:
      return static_cast<std::int8_t>(*p);
    case Type::kUint8:
      return static_cast<unsigned char>(*p);
    case Type::kInt16:
      return Load<std::int16_t>(p, swap);
    case Type::kUint16:
      return Load<std::uint16_t>(p, swap);
    case Type::kInt32:
      return Load<std::int32_t>(p, swap);
    case Type::kUint32:
      return Load<std::uint32_t>(p, swap);
    case Type::kFloat32:
      return Load<float>(p, swap);
    case Type::kFloat64:
      return Load<double>(p, swap);
  }
  return 0;
}

// Binary vertices whose properties are all scalars: a fixed stride, converted in parallel.
// Returns the offset just past them, or an error (non-finite coordinate).
Result<std::size_t> FastVertices(std::string_view bytes, std::size_t at, const Element& e,
                                 bool swap, const std::string& name, MeshFile& file,
                                 bool hasColor) {
  std::size_t stride = 0;
  std::vector<std::pair<std::size_t, const Property*>> used;
  for (const Property& p : e.properties) {
    if (p.role != Role::kSkip) used.push_back({stride, &p});
    stride += Size(p.type);
  }
  if (bytes.size() - at < e.count * stride)
    return mesh::ByteError(name, bytes.size(), "the file ends inside the vertices (truncated)");
  mesh::ResizeLarge(file.mesh.positions, e.count);
  if (hasColor) file.vertexColors.resize(e.count, kernel::Vec4(1, 1, 1, 1));
  constexpr std::size_t kBlock = 1 << 15;
  const std::size_t blocks = (e.count + kBlock - 1) / kBlock;
  std::vector<std::size_t> firstBad(blocks, SIZE_MAX);
  tbb::parallel_for(std::size_t{0}, blocks, [&](std::size_t b) {
    for (std::size_t i = b * kBlock, end = std::min<std::size_t>(e.count, i + kBlock); i < end;
         ++i) {
      const char* rec = bytes.data() + at + i * stride;
      kernel::Vec3& p = file.mesh.positions[i];
      for (const auto& [offset, prop] : used) {
        const double v = LoadAs(rec + offset, prop->type, swap);
        const double scale = prop->type == Type::kUint8    ? 1.0 / 255
                             : prop->type == Type::kUint16 ? 1.0 / 65535
                                                           : 1.0;
        switch (prop->role) {
          case Role::kX:
          case Role::kY:
          case Role::kZ:
            if (!std::isfinite(v) && firstBad[b] == SIZE_MAX)
              firstBad[b] = at + i * stride + offset;
            p[static_cast<int>(prop->role) - static_cast<int>(Role::kX)] = v;
            break;
          case Role::kRed:
            file.vertexColors[i].r = v * scale;
            break;
          case Role::kGreen:
            file.vertexColors[i].g = v * scale;
            break;
          case Role::kBlue:
            file.vertexColors[i].b = v * scale;
            break;
          case Role::kAlpha:
            file.vertexColors[i].a = v * scale;
            break;
          default:
            break;
        }
      }
    }
  });
  for (std::size_t b : firstBad)
    if (b != SIZE_MAX) return mesh::ByteError(name, b, "non-finite vertex coordinate");
  return at + e.count * stride;
}

// Binary faces with only the index list: a tight sequential scan; triangles go straight to
// the mesh until a larger polygon turns the rest into polygons.
Result<std::size_t> FastFaces(std::string_view bytes, std::size_t at, const Element& e, bool swap,
                              std::uint64_t vertices, const std::string& name,
                              const MeshReadOptions& options, kernel::Mesh& mesh,
                              mesh::PolygonSoup& soup) {
  const Property& p = e.properties[0];
  const std::size_t cs = Size(p.countType), is = Size(p.type);
  const char* d = bytes.data();
  const std::size_t size = bytes.size();
  mesh::ReserveLarge(mesh.triangles, e.count);  // checked against the file size
  bool polygons = false;
  std::uint64_t triangles = 0;
  for (std::uint64_t f = 0; f < e.count; ++f) {
    if (size - at < cs)
      return mesh::ByteError(name, at, "the file ends inside the faces (truncated)");
    const double count = LoadAs(d + at, p.countType, swap);
    if (count < 3)
      return mesh::ByteError(name, at,
                             "face " + std::to_string(f) + ": list size " +
                                 std::to_string(static_cast<std::int64_t>(count)) +
                                 " (a face needs 3 or more vertices)");
    const std::uint64_t n = static_cast<std::uint64_t>(count);
    if ((size - at - cs) / is < n)
      return mesh::ByteError(name, at,
                             "the file ends inside face " + std::to_string(f) + " (truncated)");
    at += cs;
    triangles += n - 2;
    if (options.maxTriangles != 0 && triangles > options.maxTriangles)
      return mesh::CheckTriangles(triangles, options, "the mesh has at least", FileLoc{name, 0, 0})
          .error();
    std::uint32_t idx[3];
    if (n != 3 && !polygons) {
      polygons = true;
      for (const kernel::Triangle& t : mesh.triangles) {
        soup.sizes.push_back(3);
        soup.corners.insert(soup.corners.end(), t.begin(), t.end());
      }
      std::vector<kernel::Triangle>().swap(mesh.triangles);
    }
    for (std::uint64_t k = 0; k < n; ++k, at += is) {
      const double v = LoadAs(d + at, p.type, swap);
      if (!(v >= 0 && v < static_cast<double>(vertices)) || v != std::floor(v))
        return mesh::ByteError(name, at,
                               "face " + std::to_string(f) + ": vertex index " +
                                   std::to_string(static_cast<std::int64_t>(v)) +
                                   " out of range (" + std::to_string(vertices) + " vertices)");
      if (polygons)
        soup.corners.push_back(static_cast<std::uint32_t>(v));
      else
        idx[k] = static_cast<std::uint32_t>(v);
    }
    if (polygons)
      soup.sizes.push_back(static_cast<std::uint32_t>(n));
    else
      mesh.triangles.push_back({idx[0], idx[1], idx[2]});
  }
  return at;
}

}  // namespace

Result<MeshFile> ParsePly(std::string_view bytes, const std::string& name,
                          const MeshReadOptions& options) {
  COONS_ASSIGN_OR_RETURN(Header h, ParseHeader(bytes, name));
  const std::size_t body = bytes.size() - h.bodyOffset;
  const Element* vertexElement = nullptr;
  for (Element& e : h.elements) {
    AssignRoles(e);
    const std::uint64_t minBytes = MinBytes(e, h.format);
    if (minBytes > 0 && e.count > body / minBytes + (h.format == Format::kAscii ? 1 : 0))
      return mesh::ParseError(name, e.headerLine, 1,
                              "element " + e.name + " declares " + std::to_string(e.count) +
                                  " items, more than the file's " + std::to_string(body) +
                                  " bytes of data can hold");
    if (e.name == "face")
      COONS_RETURN_IF_ERROR(mesh::CheckTriangles(e.count, options, "PLY header declares at least",
                                                 FileLoc{name, e.headerLine, 1}));
    if (e.name == "vertex") vertexElement = &e;
  }
  if (!vertexElement) return mesh::ParseError(name, 1, 1, "the PLY header has no vertex element");
  bool hasXyz[3] = {false, false, false}, hasColor = false;
  for (const Property& p : vertexElement->properties) {
    if (p.role == Role::kX) hasXyz[0] = true;
    if (p.role == Role::kY) hasXyz[1] = true;
    if (p.role == Role::kZ) hasXyz[2] = true;
    hasColor |= p.role == Role::kRed;
  }
  if (!hasXyz[0] || !hasXyz[1] || !hasXyz[2])
    return mesh::ParseError(name, vertexElement->headerLine, 1,
                            "the vertex element needs x, y and z properties");

  MeshFile file;
  mesh::PolygonSoup soup;
  std::uint64_t triangles = 0;
  Body in(bytes, h, name);
  const bool binary = h.format != Format::kAscii;
  const bool swap = (h.format == Format::kBig) != (std::endian::native == std::endian::big);
  std::size_t at = h.bodyOffset;  // binary only: where the next element starts
  bool generic = !binary;
  for (const Element& e : h.elements) {
    const bool isVertex = &e == vertexElement;
    if (!generic) {
      bool scalars = true;
      for (const Property& p : e.properties) scalars &= !p.list;
      if (isVertex && scalars) {
        COONS_ASSIGN_OR_RETURN(at, FastVertices(bytes, at, e, swap, name, file, hasColor));
        continue;
      }
      if (e.name == "face" && e.properties.size() == 1 && e.properties[0].role == Role::kIndices) {
        COONS_ASSIGN_OR_RETURN(at, FastFaces(bytes, at, e, swap, vertexElement->count, name,
                                             options, file.mesh, soup));
        continue;
      }
      // Anything else: the generic reader from here on.
      generic = true;
      Header rest = h;
      rest.bodyOffset = at;
      in = Body(bytes, rest, name);
    }
    if (isVertex) {
      mesh::ReserveLarge(file.mesh.positions, e.count);  // checked against the file size above
      if (hasColor) file.vertexColors.reserve(e.count);
    } else if (e.name == "face") {
      // A face takes at least 4 bytes even in binary (a one-byte count and three one-byte
      // indices), so the file size bounds a count no reader has checked yet.
      const std::size_t faces = static_cast<std::size_t>(std::min<std::uint64_t>(
          e.count, (bytes.size() - std::min<std::size_t>(bytes.size(), at)) / 4));
      mesh::ReserveLarge(soup.sizes, soup.sizes.size() + faces);
      mesh::ReserveLarge(soup.corners, soup.corners.size() + 3 * faces);
    }
    for (std::uint64_t i = 0; i < e.count; ++i) {
      kernel::Vec3 p;
      kernel::Vec4 c{1, 1, 1, 1};
      for (const Property& prop : e.properties) {
        double v = 0;
        in.Mark();
        if (!prop.list) {
          if (!in.Read(prop.type, v)) return in.error();
          const double scale = prop.type == Type::kUint8    ? 1.0 / 255
                               : prop.type == Type::kUint16 ? 1.0 / 65535
                                                            : 1.0;
          switch (prop.role) {
            case Role::kX:
            case Role::kY:
            case Role::kZ:
              if (!std::isfinite(v))
                return in.ValueError(e.name + " " + std::to_string(i) + ": non-finite coordinate");
              p[static_cast<int>(prop.role) - static_cast<int>(Role::kX)] = v;
              break;
            case Role::kRed:
              c.r = v * scale;
              break;
            case Role::kGreen:
              c.g = v * scale;
              break;
            case Role::kBlue:
              c.b = v * scale;
              break;
            case Role::kAlpha:
              c.a = v * scale;
              break;
            default:
              break;
          }
          continue;
        }
        if (!in.Read(prop.countType, v)) return in.error();
        if (v < 0 || (prop.role == Role::kIndices && v < 3))
          return in.ValueError(
              e.name + " " + std::to_string(i) + ": list size " +
              std::to_string(static_cast<std::int64_t>(v)) +
              (prop.role == Role::kIndices ? " (a face needs 3 or more vertices)" : ""));
        const std::uint64_t count = static_cast<std::uint64_t>(v);
        if (count > in.RemainingBytes())
          return in.ValueError(e.name + " " + std::to_string(i) + ": list of " +
                               std::to_string(count) +
                               " items is longer than the rest of the file");
        if (prop.role == Role::kIndices) {
          triangles += count - 2;
          if (options.maxTriangles != 0 && triangles > options.maxTriangles)
            COONS_RETURN_IF_ERROR(mesh::CheckTriangles(triangles, options, "the mesh has at least",
                                                       in.ValueError("").loc().value()));
          soup.sizes.push_back(static_cast<std::uint32_t>(count));
        }
        for (std::uint64_t k = 0; k < count; ++k) {
          in.Mark();
          if (!in.Read(prop.type, v)) return in.error();
          if (prop.role != Role::kIndices) continue;
          if (!(v >= 0 && v < static_cast<double>(vertexElement->count)) || v != std::floor(v))
            return in.ValueError("face " + std::to_string(i) + ": vertex index " +
                                 std::to_string(static_cast<std::int64_t>(v)) + " out of range (" +
                                 std::to_string(vertexElement->count) + " vertices)");
          soup.corners.push_back(static_cast<std::uint32_t>(v));
        }
      }
      if (isVertex) {
        file.mesh.positions.push_back(p);
        if (hasColor) file.vertexColors.push_back(c);
      }
    }
  }
  if (!soup.sizes.empty()) mesh::AddPolygons(soup, file.mesh);
  return file;
}

Result<kernel::Mesh> ReadPly(const std::string& path, const MeshReadOptions& options) {
  COONS_ASSIGN_OR_RETURN(mesh::MappedFile f, mesh::MappedFile::Open(path));
  COONS_ASSIGN_OR_RETURN(MeshFile file, ParsePly(f.bytes(), path, options));
  return std::move(file.mesh);
}

}  // namespace coons::io
