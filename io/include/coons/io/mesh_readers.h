#pragma once
// Mesh import: OBJ, STL (ASCII and binary) and OFF. Polygons are triangulated (concave ones by
// ear clipping); STL's unshared vertices are merged where they coincide exactly.

#include <cstdint>
#include <string>

#include "coons/csg/tree_limits.h"
#include "coons/kernel/mesh.h"
#include "coons/kernel/result.h"

namespace coons::io {

/// Bounds on what a mesh file may make the readers allocate.
struct MeshReadOptions {
  /// A mesh with more triangles than this is refused with kLimitExceeded: a binary STL before
  /// anything is read (its header says how many), the text formats as soon as the count passes
  /// the limit (an OFF header's face count, itself checked against the limit, is never used to
  /// reserve memory). 0 disables the limit.
  std::uint64_t maxTriangles = csg::kDefaultMaxTriangles;
};

/// Reads a Wavefront OBJ: "v" and "f" records (with v/vt/vn and negative indices); other
/// records are ignored. Errors: kIo if unreadable; kParse with file:line:col for malformed
/// records or out-of-range indices.
Result<kernel::Mesh> ReadObj(const std::string& path, const MeshReadOptions& options = {});
Result<kernel::Mesh> ParseObj(const std::string& text, const std::string& nameForErrors,
                              const MeshReadOptions& options = {});

/// Reads an STL, detecting ASCII ("solid" followed by "facet") or binary.
/// Errors: kIo if unreadable; kParse for truncated binary data or malformed ASCII;
/// kLimitExceeded over options.maxTriangles (likewise for every reader here).
Result<kernel::Mesh> ReadStl(const std::string& path, const MeshReadOptions& options = {});
Result<kernel::Mesh> ParseStl(const std::string& bytes, const std::string& nameForErrors,
                              const MeshReadOptions& options = {});

/// Reads an OFF file (optionally with per-face colour values, which are ignored).
/// Errors: kIo if unreadable; kParse with file:line:col for malformed content.
Result<kernel::Mesh> ReadOff(const std::string& path, const MeshReadOptions& options = {});
Result<kernel::Mesh> ParseOff(const std::string& text, const std::string& nameForErrors,
                              const MeshReadOptions& options = {});

/// Reads by extension: .obj, .stl or .off (case-insensitive).
/// Errors: kInvalidArgument for any other extension; otherwise as the readers above.
Result<kernel::Mesh> ReadMesh(const std::string& path, const MeshReadOptions& options = {});

/// Lower-case extension of a path including the dot ("" if none), e.g. ".stl".
std::string LowerExtension(const std::string& path);

}  // namespace coons::io
