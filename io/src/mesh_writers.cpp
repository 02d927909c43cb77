#include "coons/io/mesh_writers.h"

#include "coons/io/gltf.h"
#include "coons/io/mesh_readers.h"
#include "coons/io/threemf.h"

namespace coons::io {
namespace {

using Writer = Status (*)(const std::string&, const kernel::Mesh&, const MeshWriteOptions&);

// glTF and 3MF take the scene's colours (coons export passes their own options).
Status WriteGltfColours(const std::string& path, const kernel::Mesh& mesh,
                        const MeshWriteOptions& options) {
  GltfOptions gltf;
  gltf.scene.sourceColors = options.sourceColors;
  return WriteGltf(path, mesh, gltf);
}

Status WriteThreeMfColours(const std::string& path, const kernel::Mesh& mesh,
                           const MeshWriteOptions& options) {
  ThreeMfOptions threeMf;
  threeMf.scene.sourceColors = options.sourceColors;
  return WriteThreeMf(path, mesh, threeMf);
}

struct Format {
  const char* extension;
  Writer write;
};

// One line per format.
constexpr Format kWriters[] = {
    {".obj", WriteObj},
    {".stl", WriteStl},
    {".ply", WritePly},
    {".off", WriteOff},
    {".gltf", WriteGltfColours},
    {".glb", WriteGltfColours},
    {".3mf", WriteThreeMfColours},
};

const Format* FindWriter(const std::string& path) {
  const std::string ext = LowerExtension(path);
  for (const Format& f : kWriters)
    if (ext == f.extension) return &f;
  return nullptr;
}

}  // namespace

bool IsWritableMesh(const std::string& path) { return FindWriter(path) != nullptr; }

std::string WritableMeshExtensions() {
  std::string s;
  for (const Format& f : kWriters) s += (s.empty() ? "" : ", ") + std::string(f.extension);
  return s;
}

Status WriteMesh(const std::string& path, const kernel::Mesh& mesh,
                 const MeshWriteOptions& options) {
  const Format* f = FindWriter(path);
  if (!f)
    return MakeError(ErrorCode::kInvalidArgument,
                     "cannot write '" + path + "': unknown extension '" + LowerExtension(path) +
                         "' (supported: " + WritableMeshExtensions() + ")");
  return f->write(path, mesh, options);
}

}  // namespace coons::io
