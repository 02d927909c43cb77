// glTF 2.0 writer: the JSON document and its binary buffer (.gltf + .bin, embedded, or .glb).
#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "coons/io/atomic_file.h"
#include "coons/io/gltf.h"
#include "coons/kernel/format.h"
#include "gltf_primitive.h"
#include "scene_parts.h"

#ifndef COONS_VERSION
#define COONS_VERSION "unknown"
#endif

namespace coons::io {
namespace {

using Json = nlohmann::ordered_json;
using detail::GltfPrimitiveData;
using detail::ToGltfFrame;

constexpr int kFloat = 5126;
constexpr int kUnsignedShort = 5123;
constexpr int kUnsignedInt = 5125;
constexpr int kArrayBuffer = 34962;
constexpr int kElementArrayBuffer = 34963;

// The binary buffer, every view starting on a 4-byte boundary.
class BufferBuilder {
 public:
  // Appends `bytes` as a new buffer view; returns its index.
  std::size_t AddView(const void* bytes, std::size_t size, int target, Json& views) {
    data_.append((4 - data_.size() % 4) % 4, '\0');
    Json view = {{"buffer", 0}, {"byteOffset", data_.size()}, {"byteLength", size}};
    view["target"] = target;
    data_.append(static_cast<const char*>(bytes), size);
    views.push_back(std::move(view));
    return views.size() - 1;
  }
  std::string Finish() {
    data_.append((4 - data_.size() % 4) % 4, '\0');
    return std::move(data_);
  }
  std::size_t size() const { return data_.size(); }

 private:
  std::string data_;
};

template <std::size_t N>
std::size_t AddFloatAccessor(const std::vector<std::array<float, N>>& values, const char* type,
                             bool minMax, BufferBuilder& buffer, Json& doc) {
  const std::size_t view = buffer.AddView(values.data(), values.size() * N * sizeof(float),
                                          kArrayBuffer, doc["bufferViews"]);
  Json acc = {
      {"bufferView", view}, {"componentType", kFloat}, {"count", values.size()}, {"type", type}};
  if (minMax) {
    std::array<float, N> lo = values[0], hi = values[0];
    for (const auto& v : values)
      for (std::size_t k = 0; k < N; ++k) {
        lo[k] = std::min(lo[k], v[k]);
        hi[k] = std::max(hi[k], v[k]);
      }
    acc["min"] = Json::array();
    acc["max"] = Json::array();
    for (std::size_t k = 0; k < N; ++k) {
      acc["min"].push_back(static_cast<double>(lo[k]));
      acc["max"].push_back(static_cast<double>(hi[k]));
    }
  }
  doc["accessors"].push_back(std::move(acc));
  return doc["accessors"].size() - 1;
}

std::size_t AddIndexAccessor(const GltfPrimitiveData& p, BufferBuilder& buffer, Json& doc) {
  // 65535 is the primitive restart value, which glTF forbids as an index.
  const bool small = p.positions.size() <= 65535;
  std::size_t view;
  if (small) {
    std::vector<std::uint16_t> idx(p.indices.begin(), p.indices.end());
    view = buffer.AddView(idx.data(), idx.size() * 2, kElementArrayBuffer, doc["bufferViews"]);
  } else {
    view = buffer.AddView(p.indices.data(), p.indices.size() * 4, kElementArrayBuffer,
                          doc["bufferViews"]);
  }
  doc["accessors"].push_back({{"bufferView", view},
                              {"componentType", small ? kUnsignedShort : kUnsignedInt},
                              {"count", p.indices.size()},
                              {"type", "SCALAR"}});
  return doc["accessors"].size() - 1;
}

Json LinearColor(const kernel::Vec3& srgb) {
  return {SrgbToLinear(std::clamp(srgb.r, 0.0, 1.0)), SrgbToLinear(std::clamp(srgb.g, 0.0, 1.0)),
          SrgbToLinear(std::clamp(srgb.b, 0.0, 1.0))};
}

Json MaterialJson(const detail::PartMaterial& m) {
  Json base = LinearColor({m.srgba.r, m.srgba.g, m.srgba.b});
  base.push_back(m.srgba.a);
  Json j = {{"name", m.name},
            {"pbrMetallicRoughness",
             {{"baseColorFactor", base},
              {"metallicFactor", 0.0},
              {"roughnessFactor", detail::RoughnessFromShininess(m.shininess)}}}};
  if (m.srgba.a < 1.0) j["alphaMode"] = "BLEND";
  return j;
}

// Unit quaternion [x, y, z, w] turning glTF's camera/light frame (looking along -Z, +Y up) so
// that it looks along `forward` with `up` as near its +Y as possible (both in glTF's frame).
Json LookRotation(kernel::Vec3 forward, kernel::Vec3 up) {
  forward = glm::normalize(forward);
  if (glm::length(glm::cross(forward, up)) < 1e-9 * glm::length(up))
    up = std::abs(forward.x) < 0.9 ? kernel::Vec3(1, 0, 0) : kernel::Vec3(0, 0, 1);
  const kernel::Vec3 right = glm::normalize(glm::cross(forward, up));
  const kernel::Vec3 trueUp = glm::cross(right, forward);
  const kernel::Mat3 m(right, trueUp, -forward);  // columns
  // Shepperd's method: pick the largest diagonal term for a stable square root.
  const double tr = m[0][0] + m[1][1] + m[2][2];
  double x, y, z, w;
  if (tr > 0.0) {
    const double s = 2.0 * std::sqrt(tr + 1.0);
    w = 0.25 * s;
    x = (m[1][2] - m[2][1]) / s;
    y = (m[2][0] - m[0][2]) / s;
    z = (m[0][1] - m[1][0]) / s;
  } else if (m[0][0] > m[1][1] && m[0][0] > m[2][2]) {
    const double s = 2.0 * std::sqrt(1.0 + m[0][0] - m[1][1] - m[2][2]);
    w = (m[1][2] - m[2][1]) / s;
    x = 0.25 * s;
    y = (m[1][0] + m[0][1]) / s;
    z = (m[2][0] + m[0][2]) / s;
  } else if (m[1][1] > m[2][2]) {
    const double s = 2.0 * std::sqrt(1.0 + m[1][1] - m[0][0] - m[2][2]);
    w = (m[2][0] - m[0][2]) / s;
    x = (m[1][0] + m[0][1]) / s;
    y = 0.25 * s;
    z = (m[2][1] + m[1][2]) / s;
  } else {
    const double s = 2.0 * std::sqrt(1.0 + m[2][2] - m[0][0] - m[1][1]);
    w = (m[0][1] - m[1][0]) / s;
    x = (m[2][0] + m[0][2]) / s;
    y = (m[2][1] + m[1][2]) / s;
    z = 0.25 * s;
  }
  const double len = std::sqrt(x * x + y * y + z * z + w * w);
  return {x / len, y / len, z / len, w / len};
}

Json Vec3Json(const kernel::Vec3& v) { return {v.x, v.y, v.z}; }

bool Finite(const kernel::Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

void AddCamera(const SceneCamera& cam, std::set<std::string>& names, Json& doc, Json& sceneNodes) {
  const kernel::Vec3 eye = ToGltfFrame(cam.eye);
  const kernel::Vec3 forward = ToGltfFrame(cam.center) - eye;
  if (!Finite(eye) || !(glm::length(forward) > 0.0) || !std::isfinite(glm::length(forward)))
    return;  // no direction to look in
  const double fov = std::clamp(cam.fovDegrees, 1e-3, 179.0) * kernel::kPi / 180.0;
  const std::string name = detail::UniqueName("camera", names);
  doc["cameras"] = Json::array(
      {{{"name", name},
        {"type", "perspective"},
        {"perspective", {{"yfov", fov}, {"znear", std::max(glm::length(forward) * 1e-3, 1e-6)}}}}});
  doc["nodes"].push_back({{"name", name},
                          {"camera", 0},
                          {"rotation", LookRotation(forward, ToGltfFrame(cam.up))},
                          {"translation", Vec3Json(eye)}});
  sceneNodes.push_back(doc["nodes"].size() - 1);
}

void AddLights(const std::vector<SceneLight>& lights, std::set<std::string>& names, Json& doc,
               Json& sceneNodes) {
  Json defs = Json::array();
  for (const SceneLight& l : lights) {
    const kernel::Vec3 pos = ToGltfFrame(l.position);
    const kernel::Vec3 dir = ToGltfFrame(l.direction);
    const bool aimed = l.type != SceneLight::Type::kPoint;
    if (!Finite(pos) || (aimed && (!Finite(dir) || !(glm::length(dir) > 0.0)))) continue;
    const std::size_t index = defs.size();
    const std::string name = detail::UniqueName("light_" + std::to_string(index), names);
    Json def = {{"name", name},
                {"color", LinearColor(l.color)},
                {"intensity", std::isfinite(l.intensity) ? std::max(l.intensity, 0.0) : 1.0}};
    def["type"] = l.type == SceneLight::Type::kDirectional ? "directional"
                  : l.type == SceneLight::Type::kPoint     ? "point"
                                                           : "spot";
    // The scene gives no cone: the renderer's (render::Light) 20 and 30 degrees.
    if (l.type == SceneLight::Type::kSpot)
      def["spot"] = {{"innerConeAngle", 20.0 * kernel::kPi / 180.0},
                     {"outerConeAngle", 30.0 * kernel::kPi / 180.0}};
    defs.push_back(std::move(def));
    Json node = {{"name", name}, {"translation", Vec3Json(pos)}};
    if (aimed) node["rotation"] = LookRotation(dir, kernel::Vec3(0, 1, 0));
    node["extensions"] = {{"KHR_lights_punctual", {{"light", index}}}};
    doc["nodes"].push_back(std::move(node));
    sceneNodes.push_back(doc["nodes"].size() - 1);
  }
  if (defs.empty()) return;
  doc["extensionsUsed"] = Json::array({"KHR_lights_punctual"});
  doc["extensions"] = {{"KHR_lights_punctual", {{"lights", std::move(defs)}}}};
}

Status CheckInput(const kernel::Mesh& mesh, const GltfOptions& options) {
  if (!mesh.IndicesValid())
    return MakeError(ErrorCode::kInvalidArgument, "glTF export: mesh has invalid indices");
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const kernel::Vec3& p = mesh.positions[i];
    if (!Finite(p) || std::abs(p.x) > std::numeric_limits<float>::max() ||
        std::abs(p.y) > std::numeric_limits<float>::max() ||
        std::abs(p.z) > std::numeric_limits<float>::max())
      return MakeError(ErrorCode::kInvalidArgument,
                       "glTF export: vertex " + std::to_string(i) +
                           " is not finite in float32 (glTF's precision)");
  }
  if (!(options.creaseAngleDegrees >= 0.0 && options.creaseAngleDegrees <= 180.0))
    return MakeError(ErrorCode::kInvalidArgument,
                     "glTF export: crease angle must be in [0, 180] degrees (got " +
                         kernel::FormatNumber(options.creaseAngleDegrees) + ")");
  if (!options.vertexColors.empty()) {
    if (options.vertexColors.size() != mesh.positions.size())
      return MakeError(ErrorCode::kInvalidArgument,
                       "glTF export: " + std::to_string(options.vertexColors.size()) +
                           " vertex colours for " + std::to_string(mesh.positions.size()) +
                           " vertices");
    for (const kernel::Vec4& c : options.vertexColors)
      if (!std::isfinite(c.r) || !std::isfinite(c.g) || !std::isfinite(c.b) || !std::isfinite(c.a))
        return MakeError(ErrorCode::kInvalidArgument, "glTF export: a vertex colour is not finite");
  }
  return {};
}

// The document and its buffer.
Result<std::pair<Json, std::string>> BuildDocument(const kernel::Mesh& mesh,
                                                   const GltfOptions& options) {
  COONS_RETURN_IF_ERROR(CheckInput(mesh, options));
  const detail::SceneParts parts = detail::SplitScene(mesh, options.scene);
  Json doc;
  doc["asset"] = {{"version", "2.0"}, {"generator", std::string("Coons ") + COONS_VERSION}};
  doc["scene"] = 0;
  doc["scenes"] = Json::array({{{"name", "scene"}}});
  doc["nodes"] = Json::array();
  Json sceneNodes = Json::array();
  BufferBuilder buffer;
  std::vector<bool> materialUsed(parts.materials.size(), false);
  Json meshes = Json::array();
  for (const detail::PartObject& object : parts.objects) {
    Json primitives = Json::array();
    for (std::size_t m = 0; m < object.trianglesByMaterial.size(); ++m) {
      const std::vector<std::uint32_t>& tris = object.trianglesByMaterial[m];
      if (tris.empty()) continue;
      const GltfPrimitiveData p =
          detail::BuildPrimitive(mesh, tris, options.creaseAngleDegrees, options.vertexColors);
      if (p.positions.size() > std::numeric_limits<std::uint32_t>::max() - 1)
        return MakeError(ErrorCode::kLimitExceeded, "glTF export: more than 2^32-1 vertices");
      Json attributes;
      attributes["POSITION"] = AddFloatAccessor(p.positions, "VEC3", true, buffer, doc);
      attributes["NORMAL"] = AddFloatAccessor(p.normals, "VEC3", false, buffer, doc);
      if (!p.colors.empty())
        attributes["COLOR_0"] = AddFloatAccessor(p.colors, "VEC4", false, buffer, doc);
      const std::size_t indices = AddIndexAccessor(p, buffer, doc);
      materialUsed[m] = true;
      primitives.push_back({{"attributes", std::move(attributes)},
                            {"indices", indices},
                            {"material", m},
                            {"mode", 4}});
    }
    meshes.push_back({{"name", object.name}, {"primitives", std::move(primitives)}});
    doc["nodes"].push_back({{"name", object.name}, {"mesh", meshes.size() - 1}});
    sceneNodes.push_back(doc["nodes"].size() - 1);
  }
  if (buffer.size() > 0xFFFFFFF0ull)
    return MakeError(ErrorCode::kLimitExceeded, "glTF export: buffer over 4 GiB");
  if (!meshes.empty()) doc["meshes"] = std::move(meshes);
  Json materials = Json::array();
  for (std::size_t m = 0; m < parts.materials.size(); ++m)
    materials.push_back(MaterialJson(parts.materials[m]));
  if (!materials.empty()) doc["materials"] = std::move(materials);
  // Node names are unique across objects, camera and lights: three.js renames duplicates.
  std::set<std::string> nodeNames;
  for (const detail::PartObject& object : parts.objects) nodeNames.insert(object.name);
  if (options.scene.camera) AddCamera(*options.scene.camera, nodeNames, doc, sceneNodes);
  AddLights(options.scene.lights, nodeNames, doc, sceneNodes);
  if (!sceneNodes.empty()) doc["scenes"][0]["nodes"] = std::move(sceneNodes);
  if (doc["nodes"].empty()) doc.erase("nodes");
  std::string bin = buffer.Finish();
  if (!bin.empty())
    doc["buffers"] = Json::array({{{"byteLength", bin.size()}}});
  else
    doc.erase("bufferViews"), doc.erase("accessors");
  return std::make_pair(std::move(doc), std::move(bin));
}

std::string Base64(const std::string& in) {
  static const char* kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((in.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    const std::uint32_t v =
        (std::uint8_t(in[i]) << 16) | (std::uint8_t(in[i + 1]) << 8) | std::uint8_t(in[i + 2]);
    for (int s = 18; s >= 0; s -= 6) out += kAlphabet[(v >> s) & 63];
  }
  if (i < in.size()) {
    std::uint32_t v = std::uint8_t(in[i]) << 16;
    if (i + 1 < in.size()) v |= std::uint8_t(in[i + 1]) << 8;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += i + 1 < in.size() ? kAlphabet[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

// A relative URI reference for a file name: unreserved characters kept, the rest escaped.
std::string UriEscape(const std::string& name) {
  std::string out;
  for (unsigned char c : name) {
    if (std::isalnum(c) || c == '-' || c == '_' || c == '.' || c == '~') {
      out += static_cast<char>(c);
    } else {
      char buf[4];
      std::snprintf(buf, sizeof buf, "%%%02X", c);
      out += buf;
    }
  }
  return out;
}

void PutU32(std::ostream& out, std::uint32_t v) {
  const char b[4] = {char(v & 255), char((v >> 8) & 255), char((v >> 16) & 255),
                     char((v >> 24) & 255)};
  out.write(b, 4);
}

Status WriteGlb(const std::string& path, const Json& doc, const std::string& bin) {
  std::string json = doc.dump();
  json.append((4 - json.size() % 4) % 4, ' ');
  const std::uint64_t total = 12 + 8 + json.size() + (bin.empty() ? 0 : 8 + bin.size());
  if (total > 0xFFFFFFFFull)
    return MakeError(ErrorCode::kLimitExceeded, "glTF export: GLB over 4 GiB");
  return WriteFileAtomically(path, [&](std::ostream& out) -> Status {
    PutU32(out, 0x46546C67);  // "glTF"
    PutU32(out, 2);
    PutU32(out, static_cast<std::uint32_t>(total));
    PutU32(out, static_cast<std::uint32_t>(json.size()));
    PutU32(out, 0x4E4F534A);  // "JSON"
    out.write(json.data(), static_cast<std::streamsize>(json.size()));
    if (!bin.empty()) {
      PutU32(out, static_cast<std::uint32_t>(bin.size()));
      PutU32(out, 0x004E4942);  // "BIN\0"
      out.write(bin.data(), static_cast<std::streamsize>(bin.size()));
    }
    return {};
  });
}

}  // namespace

Status WriteGltf(const std::string& path, const kernel::Mesh& mesh, const GltfOptions& options) {
  const std::string ext = LowerExtension(path);
  if (ext != ".gltf" && ext != ".glb")
    return MakeError(ErrorCode::kInvalidArgument,
                     "cannot write '" + path + "' as glTF: extension must be .gltf or .glb");
  COONS_ASSIGN_OR_RETURN(auto built, BuildDocument(mesh, options));
  Json& doc = built.first;
  const std::string& bin = built.second;
  if (ext == ".glb") return WriteGlb(path, doc, bin);
  auto writeJson = [&](std::ostream& out) -> Status {
    out << doc.dump(1) << '\n';
    return {};
  };
  if (bin.empty()) return WriteFileAtomically(path, writeJson);
  if (options.embedBuffer) {
    doc["buffers"][0]["uri"] = "data:application/octet-stream;base64," + Base64(bin);
    return WriteFileAtomically(path, writeJson);
  }
  std::filesystem::path binPath(path);
  binPath.replace_extension(".bin");
  doc["buffers"][0]["uri"] = UriEscape(binPath.filename().string());
  // The .gltf is renamed into place inside the .bin's write, so that a failure of either
  // leaves both old files in place.
  return WriteFileAtomically(binPath.string(), [&](std::ostream& out) -> Status {
    out.write(bin.data(), static_cast<std::streamsize>(bin.size()));
    if (!out) return MakeError(ErrorCode::kIo, "cannot write '" + binPath.string() + "'");
    return WriteFileAtomically(path, writeJson);
  });
}

}  // namespace coons::io
