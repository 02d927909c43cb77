#include "coons/io/mesh_writers.h"

#include <cstring>
#include <filesystem>
#include <iomanip>
#include <ostream>
#include <sstream>

#include "coons/io/atomic_file.h"
#include "coons/io/gltf.h"
#include "coons/io/mesh_readers.h"
#include "coons/io/threemf.h"

namespace coons::io {
namespace {

Status CheckMesh(const std::string& path, const kernel::Mesh& mesh) {
  if (!mesh.IndicesValid())
    return MakeError(ErrorCode::kInvalidArgument,
                     "cannot write '" + path + "': mesh has out-of-range triangle indices");
  return {};
}

std::string MaterialName(std::size_t id) { return "source_" + std::to_string(id); }

void PutFloat(std::ostream& os, float v) {
  char b[4];
  std::memcpy(b, &v, 4);  // x86-64 and aarch64 are little-endian, as STL requires
  os.write(b, 4);
}

}  // namespace

Status WriteObj(const std::string& path, const kernel::Mesh& mesh, const ObjOptions& options) {
  COONS_RETURN_IF_ERROR(CheckMesh(path, mesh));
  const bool withMaterials = !options.sourceColors.empty();
  std::filesystem::path objPath(path);
  std::filesystem::path mtlPath = objPath;
  mtlPath.replace_extension(".mtl");
  if (withMaterials) {
    COONS_RETURN_IF_ERROR(WriteFileAtomically(mtlPath.string(), [&](std::ostream& os) -> Status {
      os << "# Coons materials, one per CSG source\n";
      os << std::setprecision(6);
      os << "newmtl default\nKd 0.8 0.8 0.8\nd 1\n\n";
      for (std::size_t i = 0; i < options.sourceColors.size(); ++i) {
        if (!options.sourceColors[i]) continue;
        const kernel::Vec4& c = *options.sourceColors[i];
        os << "newmtl " << MaterialName(i) << "\nKd " << c.r << " " << c.g << " " << c.b << "\nd "
           << c.a << "\n\n";
      }
      return {};
    }));
  }
  return WriteFileAtomically(path, [&](std::ostream& os) -> Status {
    os << "# Coons OBJ: " << mesh.VertexCount() << " vertices, " << mesh.TriangleCount()
       << " triangles\n";
    if (withMaterials) os << "mtllib " << mtlPath.filename().string() << "\n";
    os << std::setprecision(options.significantDigits);
    for (const kernel::Vec3& p : mesh.positions)
      os << "v " << p.x << " " << p.y << " " << p.z << "\n";
    std::string current;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
      if (withMaterials) {
        std::size_t id = mesh.SourceId(t);
        std::string name = id < options.sourceColors.size() && options.sourceColors[id]
                               ? MaterialName(id)
                               : "default";
        if (name != current) {
          os << "usemtl " << name << "\n";
          current = name;
        }
      }
      const kernel::Triangle& tri = mesh.triangles[t];
      os << "f " << tri[0] + 1 << " " << tri[1] + 1 << " " << tri[2] + 1 << "\n";
    }
    return {};
  });
}

Status WriteStl(const std::string& path, const kernel::Mesh& mesh) {
  COONS_RETURN_IF_ERROR(CheckMesh(path, mesh));
  if (mesh.TriangleCount() > 0xFFFFFFFFull)
    return MakeError(ErrorCode::kInvalidArgument, "too many triangles for STL");
  return WriteFileAtomically(path, [&](std::ostream& os) -> Status {
    char header[80] = {};
    std::snprintf(header, sizeof header, "Coons binary STL");
    os.write(header, 80);
    auto n = static_cast<std::uint32_t>(mesh.TriangleCount());
    char nb[4];
    std::memcpy(nb, &n, 4);
    os.write(nb, 4);
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
      kernel::Vec3 nrm = mesh.FaceNormal(t);
      PutFloat(os, static_cast<float>(nrm.x));
      PutFloat(os, static_cast<float>(nrm.y));
      PutFloat(os, static_cast<float>(nrm.z));
      for (std::uint32_t v : mesh.triangles[t]) {
        const kernel::Vec3& p = mesh.positions[v];
        PutFloat(os, static_cast<float>(p.x));
        PutFloat(os, static_cast<float>(p.y));
        PutFloat(os, static_cast<float>(p.z));
      }
      const char attr[2] = {0, 0};
      os.write(attr, 2);
    }
    return {};
  });
}

Status WriteMesh(const std::string& path, const kernel::Mesh& mesh, const ObjOptions& options) {
  const std::string ext = LowerExtension(path);
  if (ext == ".obj") return WriteObj(path, mesh, options);
  if (ext == ".stl") return WriteStl(path, mesh);
  if (ext == ".gltf" || ext == ".glb" || ext == ".3mf") {
    SceneExport scene;
    scene.sourceColors = options.sourceColors;
    if (ext == ".3mf") {
      ThreeMfOptions threeMf;
      threeMf.scene = scene;
      return WriteThreeMf(path, mesh, threeMf);
    }
    GltfOptions gltf;
    gltf.scene = scene;
    return WriteGltf(path, mesh, gltf);
  }
  return MakeError(ErrorCode::kInvalidArgument, "cannot write '" + path + "': unknown extension '" +
                                                    ext +
                                                    "' (supported: .obj, .stl, .gltf, .glb, .3mf)");
}

}  // namespace coons::io
