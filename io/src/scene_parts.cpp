#include "scene_parts.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <tuple>

namespace coons::io {

double SrgbToLinear(double c) {
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

double LinearToSrgb(double c) {
  return c <= 0.0031308 ? c * 12.92 : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
}

std::string PortableName(const std::string& name, const std::string& fallback) {
  // three.js's PropertyBinding.sanitizeNodeName drops "[]\.:/" and turns spaces into '_';
  // Blender truncates at 63 bytes and has its own rules for non-ASCII: keep what neither
  // changes.
  std::string out;
  for (char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-';
    if (out.size() < 63) out += ok ? c : '_';
  }
  if (out.find_first_not_of('_') == std::string::npos) return fallback;
  return out;
}

namespace detail {
namespace {

double Clamp01(double v) { return std::isfinite(v) ? std::clamp(v, 0.0, 1.0) : 0.0; }

std::string HexName(const kernel::Vec4& c) {
  auto byte = [](double v) { return static_cast<int>(std::lround(Clamp01(v) * 255.0)); };
  char buf[32];
  if (byte(c.a) == 255) {
    std::snprintf(buf, sizeof buf, "color_%02x%02x%02x", byte(c.r), byte(c.g), byte(c.b));
  } else {
    std::snprintf(buf, sizeof buf, "color_%02x%02x%02x%02x", byte(c.r), byte(c.g), byte(c.b),
                  byte(c.a));
  }
  return buf;
}

}  // namespace

// Makes `name` unique in `used` by appending _2, _3, ... (within 63 bytes).
std::string UniqueName(const std::string& name, std::set<std::string>& used) {
  std::string candidate = name;
  for (int i = 2; used.count(candidate) > 0; ++i) {
    const std::string suffix = "_" + std::to_string(i);
    candidate = name.substr(0, 63 - suffix.size()) + suffix;
  }
  used.insert(candidate);
  return candidate;
}

double RoughnessFromShininess(double shininess) {
  const double n = std::isfinite(shininess) ? std::max(shininess, 0.0) : kDefaultShininess;
  return std::clamp(std::pow(2.0 / (n + 2.0), 0.25), 0.0, 1.0);
}

SceneParts SplitScene(const kernel::Mesh& mesh, const SceneExport& scene) {
  SceneParts parts;
  // Material key of a source: (0, material id) for a scene material, (1, colour bits) for a
  // colour, (2) for neither.
  using Key = std::tuple<int, std::uint32_t, double, double, double, double>;
  std::map<Key, std::uint32_t> materialIndex;
  std::set<std::string> usedMaterialNames, usedObjectNames;
  std::map<std::uint32_t, std::uint32_t> objectIndex;  // scene object -> parts.objects
  std::vector<std::uint32_t> objectOrder;

  auto materialOf = [&](std::uint32_t source) -> std::uint32_t {
    Key key{2, 0, 0, 0, 0, 0};
    PartMaterial m;
    m.srgba = {0.8, 0.8, 0.8, 1.0};
    m.name = "default";
    const std::optional<std::uint32_t> mat =
        source < scene.sourceMaterials.size() ? scene.sourceMaterials[source] : std::nullopt;
    const kernel::Vec4* color = source < scene.sourceColors.size() && scene.sourceColors[source]
                                    ? &*scene.sourceColors[source]
                                    : nullptr;
    if (mat && *mat < scene.materials.size()) {
      const SceneMaterial& sm = scene.materials[*mat];
      key = {0, *mat, 0, 0, 0, 0};
      m.srgba = {Clamp01(sm.diffuse.r), Clamp01(sm.diffuse.g), Clamp01(sm.diffuse.b),
                 Clamp01(sm.opacity)};
      m.shininess = sm.shininess;
      m.specular = sm.specular;
      m.name = PortableName(sm.name, "material_" + std::to_string(*mat));
    } else if (color) {
      const kernel::Vec4 c{Clamp01(color->r), Clamp01(color->g), Clamp01(color->b),
                           Clamp01(color->a)};
      key = {1, 0, c.r, c.g, c.b, c.a};
      m.srgba = c;
      m.name = HexName(c);
    }
    auto [it, inserted] =
        materialIndex.emplace(key, static_cast<std::uint32_t>(parts.materials.size()));
    if (inserted) {
      if (std::get<0>(key) != 2) parts.anyColor = true;
      m.name = UniqueName(m.name, usedMaterialNames);
      parts.materials.push_back(m);
    }
    return it->second;
  };

  std::vector<std::pair<std::uint32_t, std::uint32_t>> triangleParts(mesh.TriangleCount());
  for (std::size_t t = 0; t < mesh.TriangleCount(); ++t) {
    const std::uint32_t source = mesh.SourceId(t);
    std::uint32_t object = UINT32_MAX;  // the unnamed rest
    if (!scene.flatten && source < scene.sourceObjects.size() &&
        scene.sourceObjects[source] < scene.objectNames.size())
      object = scene.sourceObjects[source];
    objectIndex.emplace(object, 0u);
    triangleParts[t] = {object, materialOf(source)};
  }
  // Objects in the scene's order (the map's), the unnamed rest (UINT32_MAX) last.
  for (auto& [object, index] : objectIndex) {
    index = static_cast<std::uint32_t>(objectOrder.size());
    objectOrder.push_back(object);
  }
  for (auto& part : triangleParts) part.first = objectIndex[part.first];
  parts.objects.resize(objectOrder.size());
  for (std::size_t i = 0; i < objectOrder.size(); ++i) {
    const std::uint32_t o = objectOrder[i];
    const std::string fallback = "object_" + std::to_string(i);
    parts.objects[i].name = UniqueName(
        o == UINT32_MAX ? "model" : PortableName(scene.objectNames[o], fallback), usedObjectNames);
    parts.objects[i].trianglesByMaterial.resize(parts.materials.size());
  }
  for (std::size_t t = 0; t < triangleParts.size(); ++t) {
    auto& byMaterial = parts.objects[triangleParts[t].first].trianglesByMaterial;
    byMaterial.resize(parts.materials.size());
    byMaterial[triangleParts[t].second].push_back(static_cast<std::uint32_t>(t));
  }
  return parts;
}

}  // namespace detail
}  // namespace coons::io
