// OFF writing, with per-face colours where sources have them.
#include "coons/io/atomic_file.h"
#include "coons/io/mesh_writers.h"
#include "mesh_io_util.h"

namespace coons::io {

Status WriteOff(const std::string& path, const kernel::Mesh& mesh,
                const MeshWriteOptions& options) {
  COONS_RETURN_IF_ERROR(mesh::CheckWritable(path, mesh));
  const std::vector<std::optional<MeshMaterial>> materials = mesh::SourceMaterials(options);
  return WriteFileAtomically(path, [&](std::ostream& os) -> Status {
    os << "OFF\n" << mesh.positions.size() << ' ' << mesh.triangles.size() << " 0\n";
    mesh::WriteFormatted(os, mesh.positions.size(),
                         [&](std::size_t b, std::size_t e, std::string& out) {
                           for (std::size_t i = b; i < e; ++i) {
                             for (int k = 0; k < 3; ++k) {
                               if (k) out += ' ';
                               mesh::AppendNumber(out, mesh.positions[i][k]);
                             }
                             out += '\n';
                           }
                         });
    mesh::WriteFormatted(os, mesh.triangles.size(),
                         [&](std::size_t b, std::size_t e, std::string& out) {
                           for (std::size_t t = b; t < e; ++t) {
                             out += '3';
                             for (std::uint32_t v : mesh.triangles[t]) {
                               out += ' ';
                               mesh::AppendNumber(out, std::uint64_t{v});
                             }
                             const std::size_t id = mesh.SourceId(t);
                             if (id < materials.size() && materials[id]) {
                               const kernel::Vec4& c = materials[id]->rgba;
                               for (double v : {c.r, c.g, c.b, c.a}) {
                                 out += ' ';
                                 mesh::AppendNumber(out, v);
                               }
                             }
                             out += '\n';
                           }
                         });
    return {};
  });
}

}  // namespace coons::io
