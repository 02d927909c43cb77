// PLY writing, binary little-endian (double coordinates) or ASCII.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "coons/io/atomic_file.h"
#include "coons/io/mesh_writers.h"
#include "mesh_io_util.h"

namespace coons::io {
namespace {

std::uint8_t Byte(double c) {
  return static_cast<std::uint8_t>(
      std::lround(std::clamp(std::isfinite(c) ? c : 0.0, 0.0, 1.0) * 255));
}

}  // namespace

Status WritePly(const std::string& path, const kernel::Mesh& mesh,
                const MeshWriteOptions& options) {
  COONS_RETURN_IF_ERROR(mesh::CheckWritable(path, mesh));
  const bool colors = !options.vertexColors.empty();
  if (colors && options.vertexColors.size() != mesh.positions.size())
    return MakeError(ErrorCode::kInvalidArgument,
                     "cannot write '" + path + "': " + std::to_string(options.vertexColors.size()) +
                         " vertex colours for " + std::to_string(mesh.positions.size()) +
                         " vertices");
  const bool ascii = options.ascii;
  return WriteFileAtomically(path, [&](std::ostream& os) -> Status {
    std::string h = "ply\nformat ";
    h += ascii ? "ascii" : "binary_little_endian";
    h += " 1.0\ncomment written by Coons\nelement vertex " + std::to_string(mesh.positions.size()) +
         "\nproperty double x\nproperty double y\nproperty double z\n";
    if (colors)
      h += "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty uchar alpha\n";
    h += "element face " + std::to_string(mesh.triangles.size()) +
         "\nproperty list uchar uint vertex_indices\nend_header\n";
    os << h;
    mesh::WriteFormatted(
        os, mesh.positions.size(), [&](std::size_t b, std::size_t e, std::string& out) {
          for (std::size_t i = b; i < e; ++i) {
            const kernel::Vec3& p = mesh.positions[i];
            std::uint8_t c[4] = {0, 0, 0, 0};
            if (colors) {
              const kernel::Vec4& v = options.vertexColors[i];
              c[0] = Byte(v.r), c[1] = Byte(v.g), c[2] = Byte(v.b), c[3] = Byte(v.a);
            }
            if (ascii) {
              for (int k = 0; k < 3; ++k) {
                if (k) out += ' ';
                mesh::AppendNumber(out, p[k]);
              }
              for (int k = 0; colors && k < 4; ++k) {
                out += ' ';
                mesh::AppendNumber(out, std::uint64_t{c[k]});
              }
              out += '\n';
            } else {
              const double xyz[3] = {p.x, p.y, p.z};
              out.append(reinterpret_cast<const char*>(xyz), 24);
              if (colors) out.append(reinterpret_cast<const char*>(c), 4);
            }
          }
        });
    mesh::WriteFormatted(os, mesh.triangles.size(),
                         [&](std::size_t b, std::size_t e, std::string& out) {
                           for (std::size_t t = b; t < e; ++t) {
                             const kernel::Triangle& tri = mesh.triangles[t];
                             if (ascii) {
                               out += '3';
                               for (std::uint32_t v : tri) {
                                 out += ' ';
                                 mesh::AppendNumber(out, std::uint64_t{v});
                               }
                               out += '\n';
                             } else {
                               char rec[13];
                               rec[0] = 3;
                               std::memcpy(rec + 1, tri.data(), 12);
                               out.append(rec, 13);
                             }
                           }
                         });
    return {};
  });
}

}  // namespace coons::io
