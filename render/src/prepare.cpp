// Scene validation and preparation: world-space vertices, crease normals, materials.
#include <algorithm>
#include <cmath>
#include <string>

#include "coons/kernel/format.h"
#include "coons/render/normals.h"
#include "coons/render/renderer.h"
#include "prepared.h"

namespace coons::render {

PreparedScene::PreparedScene() : data_(std::make_shared<detail::PreparedData>()) {}
const Scene& PreparedScene::scene() const { return data_->scene; }
double PreparedScene::creaseAngleDegrees() const { return data_->creaseAngleDegrees; }
std::size_t PreparedScene::TriangleCount() const { return data_->triangles.size(); }

namespace {

// The scene-wide inputs: crease angle, camera, lights and ambient light.
Status ValidateSceneSettings(const Scene& scene, double crease) {
  if (!(crease >= 0.0 && crease <= 180.0)) {
    return MakeError(ErrorCode::kInvalidArgument, "crease angle (" + kernel::FormatNumber(crease) +
                                                      ") must be in [0, 180] degrees");
  }
  COONS_RETURN_IF_ERROR(ValidateCamera(scene.camera));
  for (std::size_t i = 0; i < scene.lights.size(); ++i) {
    Status s = ValidateLight(scene.lights[i]);
    if (!s.ok())
      return Error(s.error().code(), "light " + std::to_string(i) + ": " + s.error().message());
  }
  if (!std::isfinite(scene.ambientLight.x) || !std::isfinite(scene.ambientLight.y) ||
      !std::isfinite(scene.ambientLight.z)) {
    return MakeError(ErrorCode::kInvalidArgument, "ambient light is not finite");
  }
  return {};
}

// Object o (named `where` in messages): its mesh, transform, materials and uvs.
Status ValidateObject(const SceneObject& o, const std::string& where) {
  if (!o.mesh) return MakeError(ErrorCode::kInvalidArgument, where + ": mesh is null");
  if (!o.mesh->IndicesValid()) {
    return MakeError(ErrorCode::kInvalidArgument,
                     where + ": mesh has an index out of range or a sourceIds size (" +
                         std::to_string(o.mesh->sourceIds.size()) + ") != triangle count (" +
                         std::to_string(o.mesh->triangles.size()) + ")");
  }
  if (!o.transform.IsFinite())
    return MakeError(ErrorCode::kInvalidArgument, where + ": transform is not finite");
  for (std::size_t v = 0; v < o.mesh->positions.size(); ++v) {
    const kernel::Vec3& p = o.mesh->positions[v];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
      return MakeError(ErrorCode::kInvalidArgument,
                       where + ": vertex " + std::to_string(v) + " is not finite");
    }
  }
  Status ms = ValidateMaterial(o.material);
  if (!ms.ok()) return Error(ms.error().code(), where + ": " + ms.error().message());
  for (std::size_t s = 0; s < o.sourceMaterials.size(); ++s) {
    if (!o.sourceMaterials[s]) continue;
    Status ss = ValidateMaterial(*o.sourceMaterials[s]);
    if (!ss.ok()) {
      return Error(ss.error().code(),
                   where + " source " + std::to_string(s) + ": " + ss.error().message());
    }
  }
  if (!o.uvs.empty() && o.uvs.size() != o.mesh->positions.size()) {
    return MakeError(ErrorCode::kInvalidArgument,
                     where + ": uvs size (" + std::to_string(o.uvs.size()) + ") != vertex count (" +
                         std::to_string(o.mesh->positions.size()) + ")");
  }
  return {};
}

// Appends the object's materials, [object material, source materials...]; returns the
// material of each source id (the object's own where the source has none).
std::vector<std::uint32_t> AppendMaterials(const SceneObject& o, detail::PreparedData& data) {
  const std::uint32_t base = static_cast<std::uint32_t>(data.materials.size());
  data.materials.push_back(o.material);
  std::vector<std::uint32_t> sourceIndex(o.sourceMaterials.size(), base);
  for (std::size_t s = 0; s < o.sourceMaterials.size(); ++s) {
    if (o.sourceMaterials[s]) {
      sourceIndex[s] = static_cast<std::uint32_t>(data.materials.size());
      data.materials.push_back(*o.sourceMaterials[s]);
    }
  }
  return sourceIndex;
}

// Appends the object's triangles in world space, with crease normals, uvs and the material
// of each triangle (`base` where sourceIndex names none).
void AppendGeometry(const SceneObject& o, double crease,
                    const std::vector<std::uint32_t>& sourceIndex, std::uint32_t base,
                    detail::PreparedData& data) {
  const kernel::Mesh world = o.mesh->Transformed(o.transform);
  const NormalMesh nm = ComputeCreaseNormals(world, crease);
  // Split vertices again where triangles of different materials meet, since Gouraud
  // lighting happens per vertex with the vertex's material.
  std::vector<std::uint32_t> firstOut(nm.positions.size(), UINT32_MAX), nextOut;
  std::vector<std::uint32_t> outMaterial;
  const std::uint32_t vbase = static_cast<std::uint32_t>(data.positions.size());
  const std::uint32_t idBase = static_cast<std::uint32_t>(
      data.positionId.empty()
          ? 0
          : 1 + *std::max_element(data.positionId.begin(), data.positionId.end()));
  for (std::size_t t = 0; t < nm.triangles.size(); ++t) {
    const std::uint32_t sid = world.SourceId(t);
    const std::uint32_t mat = sid < sourceIndex.size() ? sourceIndex[sid] : base;
    const Material& m = data.materials[mat];
    if (m.texture || m.bumpMap) data.anyTexture = true;
    std::array<std::uint32_t, 3> tri{};
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t v = nm.triangles[t][k];
      std::uint32_t found = UINT32_MAX;
      for (std::uint32_t q = firstOut[v]; q != UINT32_MAX; q = nextOut[q]) {
        if (outMaterial[q] == mat) {
          found = q;
          break;
        }
      }
      if (found == UINT32_MAX) {
        found = static_cast<std::uint32_t>(outMaterial.size());
        outMaterial.push_back(mat);
        nextOut.push_back(firstOut[v]);
        firstOut[v] = found;
        data.positions.push_back(glm::vec3(nm.positions[v]));
        data.normals.push_back(glm::vec3(nm.normals[v]));
        data.positionId.push_back(idBase + nm.sourceVertex[v]);
        // Object-space position for generated UVs.
        const std::uint32_t src = nm.sourceVertex[v];
        glm::vec2 uv(0.0f);
        if (m.uvMapping.surface == UvSurface::kMesh) {
          if (!o.uvs.empty()) uv = glm::vec2(o.uvs[src]);
        } else {
          uv = glm::vec2(MapUv(m.uvMapping, o.mesh->positions[src]));
        }
        data.uvs.push_back(uv);
      }
      tri[k] = vbase + found;
    }
    data.triangles.push_back(tri);
    data.faceNormals.push_back(glm::vec3(world.FaceNormal(t)));
    data.triMaterial.push_back(mat);
  }
  for (const kernel::Vec3& p : world.positions) data.bounds.Extend(p);
}

}  // namespace

Result<PreparedScene> Prepare(const Scene& scene, double crease) {
  COONS_RETURN_IF_ERROR(ValidateSceneSettings(scene, crease));
  auto data = std::make_shared<detail::PreparedData>();
  data->scene = scene;
  data->creaseAngleDegrees = crease;
  for (std::size_t oi = 0; oi < scene.objects.size(); ++oi) {
    const SceneObject& o = scene.objects[oi];
    COONS_RETURN_IF_ERROR(ValidateObject(o, "object " + std::to_string(oi)));
    const std::uint32_t base = static_cast<std::uint32_t>(data->materials.size());
    const std::vector<std::uint32_t> sourceIndex = AppendMaterials(o, *data);
    AppendGeometry(o, crease, sourceIndex, base, *data);
  }
  if (!data->anyTexture) data->uvs.clear();
  PreparedScene out;
  out.data_ = std::move(data);
  return out;
}

}  // namespace coons::render
