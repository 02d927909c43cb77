#pragma once
// Mesh import: OBJ (+MTL), STL (ASCII and binary), PLY (ASCII, binary little- and big-endian)
// and OFF. Files are memory-mapped; OBJ and binary STL are parsed in parallel by fixed-size
// chunks merged in file order, so the result never depends on the thread count. Polygons are
// triangulated (concave ones by ear clipping, tessellate::TriangulatePolygon; polygons of more
// than 256 corners are fanned, bounding the time a hostile file can take); STL's
// unshared vertices are merged where they coincide exactly.
//
// Every reader rejects truncated or malformed input with kParse located at file:line:col
// (text) or at a byte offset (binary), never reserves memory from an unchecked count in a
// header, and refuses more than MeshReadOptions::maxTriangles with kLimitExceeded.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "coons/csg/tree_limits.h"
#include "coons/kernel/math.h"
#include "coons/kernel/mesh.h"
#include "coons/kernel/result.h"

namespace coons::io {

/// Bounds on what a mesh file may make the readers allocate.
struct MeshReadOptions {
  /// A mesh with more triangles than this is refused with kLimitExceeded: a binary format
  /// before anything is read (its header says how many), the text formats as soon as the
  /// count passes the limit (header counts are checked against the file size and the limit
  /// before anything is reserved). 0 disables the limit.
  std::uint64_t maxTriangles = csg::kDefaultMaxTriangles;
};

/// A material of a mesh file (OBJ's .mtl: Kd and d as rgba, Ks, Ns).
struct MeshMaterial {
  std::string name;
  kernel::Vec4 rgba{0.8, 0.8, 0.8, 1.0};
  std::optional<kernel::Vec3> specular;  ///< Ks
  std::optional<double> shininess;       ///< Ns (Blinn-Phong exponent, 0..1000)
};

/// What a mesh file holds beyond the triangles.
struct MeshFile {
  /// Triangles; when the file assigns materials, mesh.sourceIds index `materials`.
  kernel::Mesh mesh;
  std::vector<MeshMaterial> materials;
  /// Empty, or one RGBA colour (0..1) per position (PLY red/green/blue[/alpha]).
  std::vector<kernel::Vec4> vertexColors;
};

/// Wavefront OBJ: v, f (v, v/vt, v//vn, v/vt/vn; negative indices relative to the vertices
/// read so far; n-gons triangulated), usemtl (each material a source id, in order of first
/// use; faces before any usemtl use "default"), mtllib (read from the folder of `name` when
/// it exists: newmtl, Kd, Ks, Ns, d, Tr; a missing library leaves default colours). vt, vn,
/// o, g, s, l, p and unknown records are skipped.
/// Errors: kParse with file:line:col for malformed numbers, missing coordinates, faces with
/// fewer than 3 vertices and indices that are 0 or out of range.
Result<MeshFile> ParseObj(std::string_view text, const std::string& name,
                          const MeshReadOptions& options = {});

/// STL, ASCII ("solid ... facet", unless the size matches the binary layout exactly) or
/// binary (80-byte header, uint32 count, 50-byte facets). Exactly coincident corners are merged
/// (first occurrence order). Errors: kParse at a byte offset for truncated binary data or a
/// non-finite coordinate, at file:line:col for malformed ASCII.
Result<MeshFile> ParseStl(std::string_view bytes, const std::string& name,
                          const MeshReadOptions& options = {});

/// PLY: format ascii, binary_little_endian or binary_big_endian; element vertex with x, y,
/// z of any scalar type and optional red/green/blue/alpha (uchar 0..255 or float 0..1);
/// element face with a list property vertex_indices (or vertex_index) of any count and
/// index type; other properties and elements are skipped. Errors: kParse at file:line for
/// header and ASCII problems, at a byte offset for truncated binary data, for non-finite
/// coordinates and out-of-range indices.
Result<MeshFile> ParsePly(std::string_view bytes, const std::string& name,
                          const MeshReadOptions& options = {});

/// OFF (also COFF, NOFF, CNOFF headers): counts, vertices, faces of any size; per-vertex and
/// per-face extras (normals, colours) are skipped. Errors: kParse with file:line:col.
Result<MeshFile> ParseOff(std::string_view text, const std::string& name,
                          const MeshReadOptions& options = {});

/// Reads `path` by extension (.obj, .stl, .ply, .off; case-insensitive) with materials and
/// vertex colours. Errors: kIo if unreadable; kInvalidArgument for any other extension (the
/// message lists the supported ones); otherwise as the parsers above.
Result<MeshFile> ReadMeshFile(const std::string& path, const MeshReadOptions& options = {});

/// ReadMeshFile(path, options).mesh.
Result<kernel::Mesh> ReadMesh(const std::string& path, const MeshReadOptions& options = {});

/// The per-format readers as ReadMesh gives them (they do not check the extension).
Result<kernel::Mesh> ReadObj(const std::string& path, const MeshReadOptions& options = {});
Result<kernel::Mesh> ReadStl(const std::string& path, const MeshReadOptions& options = {});
Result<kernel::Mesh> ReadPly(const std::string& path, const MeshReadOptions& options = {});
Result<kernel::Mesh> ReadOff(const std::string& path, const MeshReadOptions& options = {});

/// Whether ReadMeshFile reads files with the extension of `path`.
bool IsReadableMesh(const std::string& path);
/// The extensions ReadMeshFile reads, e.g. ".obj, .stl, .ply, .off".
std::string ReadableMeshExtensions();

/// Lower-case extension of a path including the dot ("" if none), e.g. ".stl".
std::string LowerExtension(const std::string& path);

}  // namespace coons::io
