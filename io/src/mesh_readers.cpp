#include "coons/io/mesh_readers.h"

#include <algorithm>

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

bool IsReadableMesh(const std::string& path) { return FindReader(path) != nullptr; }

std::string ReadableMeshExtensions() {
  std::string s;
  for (const Reader& r : kReaders) s += (s.empty() ? "" : ", ") + std::string(r.extension);
  return s;
}

Result<MeshFile> ReadMeshFile(const std::string& path, const MeshReadOptions& options) {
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
