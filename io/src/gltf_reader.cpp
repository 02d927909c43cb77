// glTF 2.0 reader: triangles of the default scene, transforms applied, colours kept.
#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "coons/io/atomic_file.h"
#include "coons/io/gltf.h"
#include "coons/kernel/transform.h"
#include "gltf_primitive.h"
#include "point_weld.h"

namespace coons::io {
namespace {

using Json = nlohmann::json;

constexpr int kMaxNodeDepth = 1024;

// An error at a JSON path, e.g. "accessors[2].count: must be ...".
Error At(const std::string& path, const std::string& what) {
  return MakeError(ErrorCode::kParse, path + ": " + what);
}

std::string Index(const char* array, std::size_t i) {
  return std::string(array) + "[" + std::to_string(i) + "]";
}

// A non-negative integer member (or `fallback` when absent).
Result<std::uint64_t> UInt(const Json& obj, const char* key, const std::string& path,
                           std::optional<std::uint64_t> fallback = std::nullopt) {
  auto it = obj.find(key);
  if (it == obj.end()) {
    if (fallback) return *fallback;
    return At(path, std::string("missing required '") + key + "'");
  }
  if (!it->is_number_unsigned() && !(it->is_number_integer() && it->get<std::int64_t>() >= 0))
    return At(path + "." + key, "must be a non-negative integer");
  return it->get<std::uint64_t>();
}

Result<const Json*> Element(const Json& doc, const char* array, std::uint64_t i,
                            const std::string& from) {
  auto it = doc.find(array);
  if (it == doc.end() || !it->is_array() || i >= it->size())
    return At(from, std::string("refers to ") + array + "[" + std::to_string(i) +
                        "], which does not exist");
  const Json& e = (*it)[i];
  if (!e.is_object()) return At(Index(array, i), "must be an object");
  return &e;
}

class Document {
 public:
  Document(Json doc, std::string glbBin, bool hasGlbBin, std::string folder)
      : doc_(std::move(doc)),
        glbBin_(std::move(glbBin)),
        hasGlbBin_(hasGlbBin),
        folder_(std::move(folder)) {}

  const Json& json() const { return doc_; }

  // Reads accessor `index` as `components` doubles per element (float, or integer types when
  // `integers`), checked against its buffer view and buffer.
  Result<std::vector<double>> ReadAccessor(std::uint64_t index, const std::string& from,
                                           const char* type, bool integers) {
    COONS_ASSIGN_OR_RETURN(const Json* acc, Element(doc_, "accessors", index, from));
    const std::string path = Index("accessors", index);
    if (acc->contains("sparse"))
      return MakeError(ErrorCode::kUnsupported, path + ".sparse: sparse accessors are not read");
    auto t = acc->find("type");
    if (t == acc->end() || !t->is_string() || *t != type)
      return At(path + ".type", std::string("must be \"") + type + "\"");
    const std::size_t components = std::string(type) == "VEC3" ? 3 : 1;
    COONS_ASSIGN_OR_RETURN(std::uint64_t componentType, UInt(*acc, "componentType", path));
    std::size_t size = 0;
    if (!integers && componentType == 5126) size = 4;
    if (integers && componentType == 5121) size = 1;
    if (integers && componentType == 5123) size = 2;
    if (integers && componentType == 5125) size = 4;
    if (size == 0)
      return At(path + ".componentType",
                std::to_string(componentType) +
                    (integers ? " is not 5121, 5123 or 5125 (unsigned integers)"
                              : " is not 5126 (float)"));
    COONS_ASSIGN_OR_RETURN(std::uint64_t count, UInt(*acc, "count", path));
    COONS_ASSIGN_OR_RETURN(std::uint64_t offset, UInt(*acc, "byteOffset", path, 0));
    if (!acc->contains("bufferView"))
      return MakeError(ErrorCode::kUnsupported, path +
                                                    ": accessors without a bufferView "
                                                    "(all zeros) are not read");
    COONS_ASSIGN_OR_RETURN(std::uint64_t viewIndex, UInt(*acc, "bufferView", path));
    COONS_ASSIGN_OR_RETURN(std::string_view bytes, View(viewIndex, path + ".bufferView"));
    const std::string viewPath = Index("bufferViews", viewIndex);
    const std::uint64_t element = size * components;
    COONS_ASSIGN_OR_RETURN(std::uint64_t stride,
                           UInt(doc_["bufferViews"][viewIndex], "byteStride", viewPath, element));
    if (stride < element || stride > 252)
      return At(viewPath + ".byteStride", "must be in [" + std::to_string(element) + ", 252]");
    if (count == 0) return std::vector<double>{};
    // Bounded by the buffer's real size before anything is allocated.
    if (offset > bytes.size() || (bytes.size() - offset < element) ||
        (count - 1) > (bytes.size() - offset - element) / stride)
      return At(path, std::to_string(count) + " elements from byte " + std::to_string(offset) +
                          " do not fit in " + viewPath + " (" + std::to_string(bytes.size()) +
                          " bytes)");
    std::vector<double> out;
    out.reserve(count * components);
    for (std::uint64_t i = 0; i < count; ++i) {
      const char* p = bytes.data() + offset + i * stride;
      for (std::size_t c = 0; c < components; ++c, p += size) {
        if (size == 4 && !integers) {
          float f;
          std::memcpy(&f, p, 4);
          if (!std::isfinite(f)) return At(path, "element " + std::to_string(i) + " is not finite");
          out.push_back(f);
        } else if (size == 4) {
          std::uint32_t v;
          std::memcpy(&v, p, 4);
          out.push_back(v);
        } else if (size == 2) {
          std::uint16_t v;
          std::memcpy(&v, p, 2);
          out.push_back(v);
        } else {
          out.push_back(static_cast<std::uint8_t>(*p));
        }
      }
    }
    return out;
  }

 private:
  Result<std::string_view> View(std::uint64_t index, const std::string& from) {
    COONS_ASSIGN_OR_RETURN(const Json* view, Element(doc_, "bufferViews", index, from));
    const std::string path = Index("bufferViews", index);
    COONS_ASSIGN_OR_RETURN(std::uint64_t buffer, UInt(*view, "buffer", path));
    COONS_ASSIGN_OR_RETURN(std::uint64_t offset, UInt(*view, "byteOffset", path, 0));
    COONS_ASSIGN_OR_RETURN(std::uint64_t length, UInt(*view, "byteLength", path));
    COONS_ASSIGN_OR_RETURN(const std::string* data, Buffer(buffer, path + ".buffer"));
    if (offset > data->size() || length > data->size() - offset)
      return At(path, "bytes " + std::to_string(offset) + ".." + std::to_string(offset + length) +
                          " are past the end of buffers[" + std::to_string(buffer) + "] (" +
                          std::to_string(data->size()) + " bytes)");
    return std::string_view(*data).substr(offset, length);
  }

  Result<const std::string*> Buffer(std::uint64_t index, const std::string& from) {
    auto cached = buffers_.find(index);
    if (cached != buffers_.end()) return &cached->second;
    COONS_ASSIGN_OR_RETURN(const Json* buf, Element(doc_, "buffers", index, from));
    const std::string path = Index("buffers", index);
    COONS_ASSIGN_OR_RETURN(std::uint64_t length, UInt(*buf, "byteLength", path));
    std::string data;
    auto uri = buf->find("uri");
    if (uri == buf->end()) {
      if (index != 0 || !hasGlbBin_) return At(path, "has no uri and is not a GLB's binary chunk");
      data = glbBin_;
    } else {
      if (!uri->is_string()) return At(path + ".uri", "must be a string");
      COONS_ASSIGN_OR_RETURN(data, LoadUri(uri->get<std::string>(), path + ".uri"));
    }
    if (data.size() < length)
      return At(path, "byteLength is " + std::to_string(length) + " but the data has " +
                          std::to_string(data.size()) + " bytes");
    data.resize(length);
    return &buffers_.emplace(index, std::move(data)).first->second;
  }

  Result<std::string> LoadUri(const std::string& uri, const std::string& path) {
    static const std::string kData = "data:";
    if (uri.compare(0, kData.size(), kData) == 0) {
      const std::size_t comma = uri.find(',');
      if (comma == std::string::npos || uri.substr(0, comma).find(";base64") == std::string::npos)
        return At(path, "only base64 data URIs are read");
      return DecodeBase64(std::string_view(uri).substr(comma + 1), path);
    }
    std::string name;
    for (std::size_t i = 0; i < uri.size(); ++i) {
      if (uri[i] == '%' && i + 2 < uri.size() && std::isxdigit(uint8_t(uri[i + 1])) &&
          std::isxdigit(uint8_t(uri[i + 2]))) {
        name += static_cast<char>(std::stoi(uri.substr(i + 1, 2), nullptr, 16));
        i += 2;
      } else {
        name += uri[i];
      }
    }
    const std::filesystem::path rel(name);
    bool escapes = rel.is_absolute() || name.find(':') != std::string::npos || folder_.empty();
    for (const auto& part : rel) escapes |= part == "..";
    if (escapes)
      return MakeError(ErrorCode::kUnsupported,
                       path + ": '" + uri + "' is not a file beside the glTF file");
    return ReadFile((std::filesystem::path(folder_) / rel).string());
  }

  static Result<std::string> DecodeBase64(std::string_view text, const std::string& path) {
    std::string out;
    out.reserve(text.size() / 4 * 3);
    std::uint32_t acc = 0;
    int bits = 0;
    for (std::size_t i = 0; i < text.size(); ++i) {
      const char c = text[i];
      int v;
      if (c >= 'A' && c <= 'Z')
        v = c - 'A';
      else if (c >= 'a' && c <= 'z')
        v = c - 'a' + 26;
      else if (c >= '0' && c <= '9')
        v = c - '0' + 52;
      else if (c == '+')
        v = 62;
      else if (c == '/')
        v = 63;
      else if (c == '=')
        break;
      else
        return At(path, "invalid base64 character at " + std::to_string(i));
      acc = (acc << 6) | static_cast<std::uint32_t>(v);
      bits += 6;
      if (bits >= 8) {
        bits -= 8;
        out += static_cast<char>((acc >> bits) & 255);
      }
    }
    return out;
  }

  Json doc_;
  std::string glbBin_;
  bool hasGlbBin_;
  std::string folder_;
  std::map<std::uint64_t, std::string> buffers_;
};

Result<kernel::Transform> NodeTransform(const Json& node, const std::string& path) {
  auto numbers = [&](const char* key, std::size_t n, std::vector<double>& out) -> Status {
    auto it = node.find(key);
    if (it == node.end()) return {};
    if (!it->is_array() || it->size() != n)
      return At(path + "." + key, "must be an array of " + std::to_string(n) + " numbers");
    for (const Json& v : *it) {
      if (!v.is_number() || !std::isfinite(v.get<double>()))
        return At(path + "." + key, "must hold finite numbers");
      out.push_back(v.get<double>());
    }
    return {};
  };
  std::vector<double> m, t, r, s;
  COONS_RETURN_IF_ERROR(numbers("matrix", 16, m));
  COONS_RETURN_IF_ERROR(numbers("translation", 3, t));
  COONS_RETURN_IF_ERROR(numbers("rotation", 4, r));
  COONS_RETURN_IF_ERROR(numbers("scale", 3, s));
  if (!m.empty()) {
    kernel::Mat4 mat;
    for (int c = 0; c < 4; ++c)
      for (int row = 0; row < 4; ++row) mat[c][row] = m[c * 4 + row];
    return kernel::Transform(mat);
  }
  kernel::Transform xf;
  if (!t.empty()) xf = kernel::Transform::Translate({t[0], t[1], t[2]});
  if (!r.empty()) {
    const double x = r[0], y = r[1], z = r[2], w = r[3];
    kernel::Mat4 rot(1.0);
    rot[0][0] = 1 - 2 * (y * y + z * z), rot[1][0] = 2 * (x * y - z * w),
    rot[2][0] = 2 * (x * z + y * w);
    rot[0][1] = 2 * (x * y + z * w), rot[1][1] = 1 - 2 * (x * x + z * z),
    rot[2][1] = 2 * (y * z - x * w);
    rot[0][2] = 2 * (x * z - y * w), rot[1][2] = 2 * (y * z + x * w),
    rot[2][2] = 1 - 2 * (x * x + y * y);
    xf = xf * kernel::Transform(rot);
  }
  if (!s.empty()) xf = xf * kernel::Transform::Scale({s[0], s[1], s[2]});
  return xf;
}

class MeshCollector {
 public:
  MeshCollector(Document& doc, const MeshReadOptions& options) : doc_(doc), options_(options) {}

  Status AddMesh(std::uint64_t meshIndex, const kernel::Transform& xf, const std::string& from) {
    COONS_ASSIGN_OR_RETURN(const Json* mesh, Element(doc_.json(), "meshes", meshIndex, from));
    const std::string path = Index("meshes", meshIndex);
    auto prims = mesh->find("primitives");
    if (prims == mesh->end() || !prims->is_array())
      return At(path, "missing required 'primitives' array");
    for (std::size_t p = 0; p < prims->size(); ++p)
      COONS_RETURN_IF_ERROR(
          AddPrimitive((*prims)[p], xf, path + ".primitives[" + std::to_string(p) + "]"));
    return {};
  }

  ImportedMesh Finish() { return std::move(out_); }

 private:
  Status AddPrimitive(const Json& prim, const kernel::Transform& xf, const std::string& path) {
    if (!prim.is_object()) return At(path, "must be an object");
    COONS_ASSIGN_OR_RETURN(std::uint64_t mode, UInt(prim, "mode", path, 4));
    if (mode != 4) return {};  // points, lines, strips and fans are not solids' faces
    auto attrs = prim.find("attributes");
    if (attrs == prim.end() || !attrs->is_object())
      return At(path, "missing required 'attributes'");
    COONS_ASSIGN_OR_RETURN(std::uint64_t posIndex, UInt(*attrs, "POSITION", path + ".attributes"));
    COONS_ASSIGN_OR_RETURN(
        std::vector<double> pos,
        doc_.ReadAccessor(posIndex, path + ".attributes.POSITION", "VEC3", false));
    const std::size_t vertexCount = pos.size() / 3;
    std::vector<double> idx;
    if (prim.contains("indices")) {
      COONS_ASSIGN_OR_RETURN(std::uint64_t i, UInt(prim, "indices", path));
      COONS_ASSIGN_OR_RETURN(idx, doc_.ReadAccessor(i, path + ".indices", "SCALAR", true));
      for (std::size_t k = 0; k < idx.size(); ++k)
        if (idx[k] >= static_cast<double>(vertexCount))
          return At(path + ".indices", "index " + std::to_string(k) + " is " +
                                           std::to_string(static_cast<std::uint64_t>(idx[k])) +
                                           ", past the " + std::to_string(vertexCount) +
                                           " vertices");
    }
    const std::size_t corners = idx.empty() && !prim.contains("indices") ? vertexCount : idx.size();
    if (corners % 3 != 0)
      return At(path, std::to_string(corners) + " corners are not a whole number of triangles");
    if (options_.maxTriangles > 0 &&
        out_.mesh.triangles.size() + corners / 3 > options_.maxTriangles)
      return MakeError(
          ErrorCode::kLimitExceeded,
          path + ": more than " + std::to_string(options_.maxTriangles) + " triangles");
    COONS_ASSIGN_OR_RETURN(std::uint32_t source, SourceOf(prim, path));
    std::vector<std::uint32_t> welded(vertexCount);
    for (std::size_t v = 0; v < vertexCount; ++v) {
      const kernel::Vec3 p = xf.ApplyPoint({pos[3 * v], pos[3 * v + 1], pos[3 * v + 2]});
      welded[v] = weld_.Add(detail::FromGltfFrame(p), out_.mesh.positions);
    }
    const bool flip = glm::determinant(kernel::Mat3(xf.matrix())) < 0.0;
    for (std::size_t c = 0; c < corners; c += 3) {
      auto corner = [&](std::size_t k) {
        return welded[idx.empty() ? k : static_cast<std::size_t>(idx[k])];
      };
      kernel::Triangle t{corner(c), corner(c + 1), corner(c + 2)};
      if (flip) std::swap(t[1], t[2]);
      out_.mesh.triangles.push_back(t);
      out_.mesh.sourceIds.push_back(source);
    }
    return {};
  }

  // One source per glTF material (and one for primitives without a material).
  Result<std::uint32_t> SourceOf(const Json& prim, const std::string& path) {
    std::int64_t key = -1;
    std::optional<kernel::Vec4> color;
    if (prim.contains("material")) {
      COONS_ASSIGN_OR_RETURN(std::uint64_t m, UInt(prim, "material", path));
      COONS_ASSIGN_OR_RETURN(const Json* mat,
                             Element(doc_.json(), "materials", m, path + ".material"));
      key = static_cast<std::int64_t>(m);
      kernel::Vec4 linear{1.0, 1.0, 1.0, 1.0};
      const Json* pbr =
          mat->contains("pbrMetallicRoughness") ? &(*mat)["pbrMetallicRoughness"] : nullptr;
      if (pbr && pbr->is_object() && pbr->contains("baseColorFactor")) {
        const Json& f = (*pbr)["baseColorFactor"];
        const std::string fpath = Index("materials", m) + ".pbrMetallicRoughness.baseColorFactor";
        if (!f.is_array() || f.size() != 4) return At(fpath, "must be an array of 4 numbers");
        for (int k = 0; k < 4; ++k) {
          if (!f[k].is_number() || !(f[k].get<double>() >= 0.0 && f[k].get<double>() <= 1.0))
            return At(fpath, "must hold numbers in [0, 1]");
          linear[k] = f[k].get<double>();
        }
      }
      color = kernel::Vec4{LinearToSrgb(linear.r), LinearToSrgb(linear.g), LinearToSrgb(linear.b),
                           linear.a};
    }
    auto [it, inserted] =
        sources_.emplace(key, static_cast<std::uint32_t>(out_.sourceColors.size()));
    if (inserted) out_.sourceColors.push_back(color);
    return it->second;
  }

  Document& doc_;
  const MeshReadOptions& options_;
  ImportedMesh out_;
  detail::PointWelder weld_;
  std::map<std::int64_t, std::uint32_t> sources_;
};

Result<ImportedMesh> ReadDocument(Document& doc, const MeshReadOptions& options) {
  const Json& json = doc.json();
  if (!json.is_object()) return At("(root)", "must be an object");
  auto asset = json.find("asset");
  if (asset == json.end() || !asset->is_object() || !asset->contains("version") ||
      !(*asset)["version"].is_string() || (*asset)["version"].get<std::string>().rfind("2.", 0))
    return At("asset.version", "must be \"2.x\" (only glTF 2.0 is read)");
  // The default scene's root nodes, or every node no other node lists as a child.
  std::vector<std::uint64_t> roots;
  const Json* nodes = json.contains("nodes") ? &json["nodes"] : nullptr;
  if (nodes && !nodes->is_array()) return At("nodes", "must be an array");
  const std::size_t nodeCount = nodes ? nodes->size() : 0;
  if (json.contains("scenes") && json["scenes"].is_array() && !json["scenes"].empty()) {
    COONS_ASSIGN_OR_RETURN(std::uint64_t s, UInt(json, "scene", "(root)", 0));
    COONS_ASSIGN_OR_RETURN(const Json* scene, Element(json, "scenes", s, "scene"));
    if (scene->contains("nodes")) {
      const Json& list = (*scene)["nodes"];
      if (!list.is_array()) return At(Index("scenes", s) + ".nodes", "must be an array");
      for (std::size_t i = 0; i < list.size(); ++i) {
        if (!list[i].is_number_unsigned() || list[i].get<std::uint64_t>() >= nodeCount)
          return At(Index("scenes", s) + ".nodes[" + std::to_string(i) + "]",
                    "is not a node index");
        roots.push_back(list[i].get<std::uint64_t>());
      }
    }
  } else {
    std::vector<bool> isChild(nodeCount, false);
    for (std::size_t n = 0; n < nodeCount; ++n)
      if ((*nodes)[n].is_object() && (*nodes)[n].contains("children") &&
          (*nodes)[n]["children"].is_array())
        for (const Json& c : (*nodes)[n]["children"])
          if (c.is_number_unsigned() && c.get<std::uint64_t>() < nodeCount)
            isChild[c.get<std::uint64_t>()] = true;
    for (std::size_t n = 0; n < nodeCount; ++n)
      if (!isChild[n]) roots.push_back(n);
  }
  MeshCollector collector(doc, options);
  std::vector<bool> visited(nodeCount, false);
  struct Pending {
    std::uint64_t node;
    kernel::Transform parent;
    int depth;
  };
  std::vector<Pending> stack;
  for (auto it = roots.rbegin(); it != roots.rend(); ++it) stack.push_back({*it, {}, 0});
  while (!stack.empty()) {
    const Pending p = stack.back();
    stack.pop_back();
    const std::string path = Index("nodes", p.node);
    // glTF's node hierarchy is a forest: a node reached twice is a cycle or a shared child.
    if (visited[p.node]) return At(path, "is reached twice (the node hierarchy must be a forest)");
    visited[p.node] = true;
    if (p.depth > kMaxNodeDepth)
      return At(path, "is nested deeper than " + std::to_string(kMaxNodeDepth) + " levels");
    const Json& node = (*nodes)[p.node];
    if (!node.is_object()) return At(path, "must be an object");
    COONS_ASSIGN_OR_RETURN(kernel::Transform local, NodeTransform(node, path));
    const kernel::Transform xf = p.parent * local;
    if (node.contains("mesh")) {
      COONS_ASSIGN_OR_RETURN(std::uint64_t m, UInt(node, "mesh", path));
      COONS_RETURN_IF_ERROR(collector.AddMesh(m, xf, path + ".mesh"));
    }
    if (node.contains("children")) {
      const Json& children = node["children"];
      if (!children.is_array()) return At(path + ".children", "must be an array");
      for (std::size_t i = children.size(); i-- > 0;) {
        if (!children[i].is_number_unsigned() || children[i].get<std::uint64_t>() >= nodeCount)
          return At(path + ".children[" + std::to_string(i) + "]", "is not a node index");
        stack.push_back({children[i].get<std::uint64_t>(), xf, p.depth + 1});
      }
    }
  }
  return collector.Finish();
}

std::uint32_t U32At(const std::string& bytes, std::size_t offset) {
  std::uint32_t v;
  std::memcpy(&v, bytes.data() + offset, 4);
  return v;  // GLB is little-endian, as every machine Coons builds on
}

Error ByteError(std::size_t offset, const std::string& what) {
  return MakeError(ErrorCode::kParse, "byte " + std::to_string(offset) + ": " + what);
}

Result<Json> ParseJson(std::string_view text, std::size_t base) {
  try {
    return Json::parse(text);
  } catch (const Json::parse_error& e) {
    return ByteError(base + (e.byte > 0 ? e.byte - 1 : 0),
                     std::string("invalid JSON: ") + e.what());
  } catch (const std::exception& e) {
    return ByteError(base, std::string("invalid JSON: ") + e.what());
  }
}

Result<ImportedMesh> ParseImpl(const std::string& bytes, const std::string& folder,
                               const MeshReadOptions& options) {
  if (bytes.size() >= 4 && bytes.compare(0, 4, "glTF") == 0) {
    if (bytes.size() < 20) return ByteError(bytes.size(), "GLB header is truncated");
    if (U32At(bytes, 4) != 2) return ByteError(4, "GLB version must be 2");
    const std::uint32_t total = U32At(bytes, 8);
    if (total > bytes.size())
      return ByteError(8, "GLB length " + std::to_string(total) + " is past the end of the " +
                              std::to_string(bytes.size()) + "-byte file");
    const std::uint32_t jsonLength = U32At(bytes, 12);
    if (U32At(bytes, 16) != 0x4E4F534A) return ByteError(16, "first GLB chunk must be JSON");
    if (jsonLength > total - 20)
      return ByteError(
          12, "JSON chunk of " + std::to_string(jsonLength) + " bytes is past the end of the GLB");
    COONS_ASSIGN_OR_RETURN(Json json,
                           ParseJson(std::string_view(bytes).substr(20, jsonLength), 20));
    std::string bin;
    bool hasBin = false;
    std::size_t at = 20 + static_cast<std::size_t>(jsonLength);
    at += (4 - at % 4) % 4;
    if (at + 8 <= total) {
      const std::uint32_t binLength = U32At(bytes, at);
      if (U32At(bytes, at + 4) == 0x004E4942) {
        if (binLength > total - at - 8)
          return ByteError(at, "BIN chunk of " + std::to_string(binLength) +
                                   " bytes is past the end of the GLB");
        bin = bytes.substr(at + 8, binLength);
        hasBin = true;
      }
    }
    Document doc(std::move(json), std::move(bin), hasBin, folder);
    return ReadDocument(doc, options);
  }
  COONS_ASSIGN_OR_RETURN(Json json, ParseJson(bytes, 0));
  Document doc(std::move(json), {}, false, folder);
  return ReadDocument(doc, options);
}

}  // namespace

Result<ImportedMesh> ParseGltf(const std::string& bytes, const std::string& nameForErrors,
                               const std::string& folder, const MeshReadOptions& options) {
  Result<ImportedMesh> r = ParseImpl(bytes, folder, options);
  if (r.ok()) return r;
  const Error& e = r.error();
  return Error(e.code(), nameForErrors + ": " + e.message());
}

Result<ImportedMesh> ReadGltf(const std::string& path, const MeshReadOptions& options) {
  COONS_ASSIGN_OR_RETURN(std::string bytes, ReadFile(path));
  std::string folder = std::filesystem::path(path).parent_path().string();
  if (folder.empty()) folder = ".";
  return ParseGltf(bytes, path, folder, options);
}

}  // namespace coons::io
