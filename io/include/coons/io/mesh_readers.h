#pragma once
// Mesh import: OBJ, STL (ASCII and binary) and OFF. Polygons are triangulated (concave ones by
// ear clipping); STL's unshared vertices are merged where they coincide exactly.

#include <string>

#include "coons/kernel/mesh.h"
#include "coons/kernel/result.h"

namespace coons::io {

/// Reads a Wavefront OBJ: "v" and "f" records (with v/vt/vn and negative indices); other
/// records are ignored. Errors: kIo if unreadable; kParse with file:line:col for malformed
/// records or out-of-range indices.
Result<kernel::Mesh> ReadObj(const std::string& path);
Result<kernel::Mesh> ParseObj(const std::string& text, const std::string& nameForErrors);

/// Reads an STL, detecting ASCII ("solid" followed by "facet") or binary.
/// Errors: kIo if unreadable; kParse for truncated binary data or malformed ASCII.
Result<kernel::Mesh> ReadStl(const std::string& path);
Result<kernel::Mesh> ParseStl(const std::string& bytes, const std::string& nameForErrors);

/// Reads an OFF file (optionally with per-face colour values, which are ignored).
/// Errors: kIo if unreadable; kParse with file:line:col for malformed content.
Result<kernel::Mesh> ReadOff(const std::string& path);
Result<kernel::Mesh> ParseOff(const std::string& text, const std::string& nameForErrors);

/// Reads by extension: .obj, .stl or .off (case-insensitive).
/// Errors: kInvalidArgument for any other extension; otherwise as the readers above.
Result<kernel::Mesh> ReadMesh(const std::string& path);

/// Lower-case extension of a path including the dot ("" if none), e.g. ".stl".
std::string LowerExtension(const std::string& path);

}  // namespace coons::io
