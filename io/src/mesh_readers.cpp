#include "coons/io/mesh_readers.h"

#include <algorithm>

#include "coons/io/gltf.h"
#include "coons/io/threemf.h"
#include "mesh/mesh_io_util.h"

namespace coons::io {
namespace {

using Parser = Result<MeshFile> (*)(std::string_view, const std::string&, const MeshReadOptions&);

struct Reader {
  const char* extension;
  Parser parse;
};

// One line per format.
constexpr Reader kReaders[] = {
    {".obj", ParseObj},
    {".stl", ParseStl},
    {".ply", ParsePly},
    {".off", ParseOff},
};

// Formats read from a path (glTF's buffers and 3MF's parts live beside or inside the file).
using PathReader = Result<ImportedMesh> (*)(const std::string&, const MeshReadOptions&);

struct ByPath {
  const char* extension;
  PathReader read;
};

constexpr ByPath kPathReaders[] = {
    {".gltf", ReadGltf},
    {".glb", ReadGltf},
    {".3mf", ReadThreeMf},
};

const ByPath* FindPathReader(const std::string& path) {
  const std::string ext = LowerExtension(path);
  for (const ByPath& r : kPathReaders)
    if (ext == r.extension) return &r;
  return nullptr;
}

// Source colours as materials (a source without a colour gets the default grey).
MeshFile FromImported(ImportedMesh imported) {
  MeshFile file;
  file.mesh = std::move(imported.mesh);
  for (std::size_t i = 0; i < imported.sourceColors.size(); ++i) {
    MeshMaterial m;
    m.name = "source_" + std::to_string(i);
    if (imported.sourceColors[i]) m.rgba = *imported.sourceColors[i];
    file.materials.push_back(std::move(m));
  }
  if (file.materials.empty()) file.mesh.sourceIds.clear();
  return file;
}

const Reader* FindReader(const std::string& path) {
  const std::string ext = LowerExtension(path);
  for (const Reader& r : kReaders)
    if (ext == r.extension) return &r;
  return nullptr;
}

}  // namespace

std::string LowerExtension(const std::string& path) {
  std::size_t slash = path.find_last_of('/');
  std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext;
}

bool IsReadableMesh(const std::string& path) {
  return FindReader(path) != nullptr || FindPathReader(path) != nullptr;
}

std::string ReadableMeshExtensions() {
  std::string s;
  for (const Reader& r : kReaders) s += (s.empty() ? "" : ", ") + std::string(r.extension);
  for (const ByPath& r : kPathReaders) s += ", " + std::string(r.extension);
  return s;
}

Result<MeshFile> ReadMeshFile(const std::string& path, const MeshReadOptions& options) {
  if (const ByPath* byPath = FindPathReader(path)) {
    COONS_ASSIGN_OR_RETURN(ImportedMesh imported, byPath->read(path, options));
    return FromImported(std::move(imported));
  }
  const Reader* reader = FindReader(path);
  if (!reader)
    return MakeError(ErrorCode::kInvalidArgument,
                     "cannot read '" + path + "': unknown extension '" + LowerExtension(path) +
                         "' (supported: " + ReadableMeshExtensions() + ")");
  COONS_ASSIGN_OR_RETURN(mesh::MappedFile f, mesh::MappedFile::Open(path));
  return reader->parse(f.bytes(), path, options);
}

Result<kernel::Mesh> ReadMesh(const std::string& path, const MeshReadOptions& options) {
  COONS_ASSIGN_OR_RETURN(MeshFile file, ReadMeshFile(path, options));
  return std::move(file.mesh);
}

}  // namespace coons::io
