// Wavefront OBJ (+MTL) writing.
#include <filesystem>

#include "../scene_parts.h"
#include "coons/io/atomic_file.h"
#include "coons/io/mesh_writers.h"
#include "coons/io/scene_export.h"
#include "mesh_io_util.h"

namespace coons::io {
namespace {

void AppendVec(std::string& out, const kernel::Vec3& v) {
  mesh::AppendNumber(out, v.x);
  out += ' ';
  mesh::AppendNumber(out, v.y);
  out += ' ';
  mesh::AppendNumber(out, v.z);
}

Status WriteMtl(const std::string& path,
                const std::vector<std::optional<MeshMaterial>>& materials) {
  return WriteFileAtomically(path, [&](std::ostream& os) -> Status {
    std::string s = "# Coons materials, one per source\nnewmtl default\nKd 0.8 0.8 0.8\nd 1\n\n";
    for (const auto& m : materials) {
      if (!m || m->name == "default") continue;
      s += "newmtl " + m->name + "\nKd ";
      AppendVec(s, kernel::Vec3(m->rgba.r, m->rgba.g, m->rgba.b));
      if (m->specular) {
        s += "\nKs ";
        AppendVec(s, *m->specular);
      }
      if (m->shininess) {
        s += "\nNs ";
        mesh::AppendNumber(s, *m->shininess);
      }
      s += "\nd ";
      mesh::AppendNumber(s, m->rgba.a);
      s += "\n\n";
    }
    os << s;
    return {};
  });
}

void AppendFace(std::string& out, const kernel::Triangle& tri) {
  out += "f ";
  mesh::AppendNumber(out, std::uint64_t{tri[0]} + 1);
  out += ' ';
  mesh::AppendNumber(out, std::uint64_t{tri[1]} + 1);
  out += ' ';
  mesh::AppendNumber(out, std::uint64_t{tri[2]} + 1);
  out += '\n';
}

std::string Header(const kernel::Mesh& mesh, const std::string* mtlFile) {
  std::string head = "# Coons OBJ: " + std::to_string(mesh.VertexCount()) + " vertices, " +
                     std::to_string(mesh.TriangleCount()) + " triangles\n";
  if (mtlFile) head += "mtllib " + *mtlFile + "\n";
  return head;
}

void WriteVertices(std::ostream& os, const kernel::Mesh& mesh) {
  mesh::WriteFormatted(os, mesh.positions.size(),
                       [&](std::size_t b, std::size_t e, std::string& out) {
                         out.reserve((e - b) * 64);
                         for (std::size_t i = b; i < e; ++i) {
                           out += "v ";
                           AppendVec(out, mesh.positions[i]);
                           out += '\n';
                         }
                       });
}

}  // namespace

Status WriteSceneObj(const std::string& path, const kernel::Mesh& mesh, const SceneExport& scene) {
  COONS_RETURN_IF_ERROR(mesh::CheckWritable(path, mesh));
  const detail::SceneParts parts = detail::SplitScene(mesh, scene);
  const bool withMaterials = parts.anyColor;
  std::filesystem::path mtlPath(path);
  mtlPath.replace_extension(".mtl");
  const std::string mtlFile = mtlPath.filename().string();
  if (withMaterials) {
    std::vector<std::optional<MeshMaterial>> materials;
    for (const detail::PartMaterial& p : parts.materials)
      materials.push_back(MeshMaterial{p.name, p.srgba, p.specular, p.shininess});
    COONS_RETURN_IF_ERROR(WriteMtl(mtlPath.string(), materials));
  }
  return WriteFileAtomically(path, [&](std::ostream& os) -> Status {
    os << Header(mesh, withMaterials ? &mtlFile : nullptr);
    WriteVertices(os, mesh);
    for (const detail::PartObject& object : parts.objects) {
      os << "o " << object.name << '\n';
      for (std::size_t m = 0; m < object.trianglesByMaterial.size(); ++m) {
        const std::vector<std::uint32_t>& tris = object.trianglesByMaterial[m];
        if (tris.empty()) continue;
        if (withMaterials) os << "usemtl " << parts.materials[m].name << '\n';
        mesh::WriteFormatted(os, tris.size(), [&](std::size_t b, std::size_t e, std::string& out) {
          out.reserve((e - b) * 32);
          for (std::size_t i = b; i < e; ++i) AppendFace(out, mesh.triangles[tris[i]]);
        });
      }
    }
    return {};
  });
}

Status WriteObj(const std::string& path, const kernel::Mesh& mesh,
                const MeshWriteOptions& options) {
  COONS_RETURN_IF_ERROR(mesh::CheckWritable(path, mesh));
  const std::vector<std::optional<MeshMaterial>> materials = mesh::SourceMaterials(options);
  const bool withMaterials = !materials.empty();
  std::filesystem::path mtlPath(path);
  mtlPath.replace_extension(".mtl");
  if (withMaterials) COONS_RETURN_IF_ERROR(WriteMtl(mtlPath.string(), materials));
  auto materialName = [&](std::size_t t) -> const std::string& {
    static const std::string kDefault = "default";
    const std::size_t id = mesh.SourceId(t);
    return id < materials.size() && materials[id] ? materials[id]->name : kDefault;
  };
  const std::string mtlFile = mtlPath.filename().string();
  return WriteFileAtomically(path, [&](std::ostream& os) -> Status {
    os << Header(mesh, withMaterials ? &mtlFile : nullptr);
    WriteVertices(os, mesh);
    mesh::WriteFormatted(
        os, mesh.triangles.size(), [&](std::size_t b, std::size_t e, std::string& out) {
          out.reserve((e - b) * 32);
          for (std::size_t t = b; t < e; ++t) {
            if (withMaterials && (t == 0 || materialName(t) != materialName(t - 1)))
              out += "usemtl " + materialName(t) + "\n";
            AppendFace(out, mesh.triangles[t]);
          }
        });
    return {};
  });
}

}  // namespace coons::io
