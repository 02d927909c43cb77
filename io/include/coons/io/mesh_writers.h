#pragma once
// Mesh export: OBJ (+MTL), STL (binary or ASCII), PLY (binary little-endian or ASCII) and OFF.
// Every writer writes to a temporary file beside the target and renames it
// (WriteFileAtomically), so a failure never leaves a partial file and keeps an old one intact.
// Text numbers are written in the shortest form that reads back to the same value
// (std::to_chars); formatting runs in parallel by blocks written in order.

#include <optional>
#include <string>
#include <vector>

#include "coons/io/mesh_readers.h"
#include "coons/kernel/math.h"
#include "coons/kernel/mesh.h"
#include "coons/kernel/result.h"

namespace coons::io {

/// A named material for OBJ export: the colour of one source id.
struct ObjMaterial {
  std::string name;
  kernel::Vec4 rgba{0.8, 0.8, 0.8, 1.0};
};

struct MeshWriteOptions {
  /// One entry per source id; when non-empty, OBJ writes an .mtl beside the .obj (same stem)
  /// and each triangle uses its source's material (source ids without an entry use
  /// "default"); OFF writes each face's colour. Ignored by STL; PLY has no face colours.
  std::vector<std::optional<kernel::Vec4>> sourceColors;
  /// One per source id, richer than sourceColors (names, Ks, Ns): when non-empty it is used
  /// instead of sourceColors. Names must be one word (other characters become '_').
  std::vector<MeshMaterial> sourceMaterials;
  /// Empty, or one RGBA colour per position: PLY writes red/green/blue/alpha (uchar).
  std::vector<kernel::Vec4> vertexColors;
  /// STL and PLY: text instead of binary (binary is the default).
  bool ascii = false;
};
using ObjOptions = MeshWriteOptions;

/// Writes a Wavefront OBJ ("v x y z" and 1-based "f a b c" lines, "usemtl" per material run).
/// Errors: kIo if the file cannot be written; kInvalidArgument for invalid indices.
Status WriteObj(const std::string& path, const kernel::Mesh& mesh,
                const MeshWriteOptions& options = {});

/// Writes an STL: binary (80-byte header, little-endian float32 normal and corners, 50 bytes
/// per facet) or, with options.ascii, "solid ... endsolid" text with float precision.
/// Errors: kIo; kInvalidArgument for invalid indices or over 2^32-1 triangles.
Status WriteStl(const std::string& path, const kernel::Mesh& mesh,
                const MeshWriteOptions& options = {});

/// Writes a PLY: binary little-endian (double x/y/z, so coordinates read back bit-exact;
/// "list uchar uint vertex_indices") or ASCII; vertex colours as uchar red/green/blue/alpha.
/// Errors: kIo; kInvalidArgument for invalid indices or a vertexColors size mismatch.
Status WritePly(const std::string& path, const kernel::Mesh& mesh,
                const MeshWriteOptions& options = {});

/// Writes an OFF ("OFF", counts, vertices, "3 a b c" faces, with "r g b a" in 0..1 after a
/// face whose source has a colour). Errors: kIo; kInvalidArgument for invalid indices.
Status WriteOff(const std::string& path, const kernel::Mesh& mesh,
                const MeshWriteOptions& options = {});

/// Writes by extension: .obj, .stl, .ply or .off (case-insensitive).
/// Errors: kInvalidArgument for any other extension (the message lists the supported ones).
Status WriteMesh(const std::string& path, const kernel::Mesh& mesh,
                 const MeshWriteOptions& options = {});

/// Whether WriteMesh writes files with the extension of `path`.
bool IsWritableMesh(const std::string& path);
/// The extensions WriteMesh writes, e.g. ".obj, .stl, .ply, .off".
std::string WritableMeshExtensions();

}  // namespace coons::io
