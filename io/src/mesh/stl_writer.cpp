// STL writing, binary and ASCII.
#include <cstring>

#include "coons/io/atomic_file.h"
#include "coons/io/mesh_writers.h"
#include "mesh_io_util.h"

namespace coons::io {
namespace {

void AppendFloats(std::string& out, const kernel::Vec3& v) {
  for (int k = 0; k < 3; ++k) {
    out += ' ';
    mesh::AppendNumber(out, static_cast<float>(v[k]));
  }
}

}  // namespace

Status WriteStl(const std::string& path, const kernel::Mesh& mesh,
                const MeshWriteOptions& options) {
  COONS_RETURN_IF_ERROR(mesh::CheckWritable(path, mesh));
  if (mesh.TriangleCount() > 0xFFFFFFFFull)
    return MakeError(ErrorCode::kInvalidArgument,
                     "cannot write '" + path + "': too many triangles for STL (" +
                         std::to_string(mesh.TriangleCount()) + ", at most 4294967295)");
  return WriteFileAtomically(path, [&](std::ostream& os) -> Status {
    if (options.ascii) {
      os << "solid coons\n";
      mesh::WriteFormatted(os, mesh.triangles.size(),
                           [&](std::size_t b, std::size_t e, std::string& out) {
                             out.reserve((e - b) * 200);
                             for (std::size_t t = b; t < e; ++t) {
                               out += "facet normal";
                               AppendFloats(out, mesh.FaceNormal(t));
                               out += "\n  outer loop\n";
                               for (std::uint32_t v : mesh.triangles[t]) {
                                 out += "    vertex";
                                 AppendFloats(out, mesh.positions[v]);
                                 out += '\n';
                               }
                               out += "  endloop\nendfacet\n";
                             }
                           });
      os << "endsolid coons\n";
      return {};
    }
    char header[84] = {};
    std::snprintf(header, 80, "Coons binary STL");
    const auto n = static_cast<std::uint32_t>(mesh.TriangleCount());
    std::memcpy(header + 80, &n, 4);  // x86-64 and aarch64 are little-endian, as STL is
    os.write(header, 84);
    mesh::WriteFormatted(
        os, mesh.triangles.size(), [&](std::size_t b, std::size_t e, std::string& out) {
          out.resize((e - b) * 50);
          char* w = out.data();
          for (std::size_t t = b; t < e; ++t, w += 50) {
            float f[12];
            const kernel::Vec3 nrm = mesh.FaceNormal(t);
            for (int k = 0; k < 3; ++k) f[k] = static_cast<float>(nrm[k]);
            for (int c = 0; c < 3; ++c)
              for (int k = 0; k < 3; ++k)
                f[3 + 3 * c + k] = static_cast<float>(mesh.positions[mesh.triangles[t][c]][k]);
            std::memcpy(w, f, 48);
            w[48] = w[49] = 0;
          }
        });
    return {};
  });
}

}  // namespace coons::io
