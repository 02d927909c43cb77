#pragma once
// Mesh export: OBJ (+MTL) and binary STL. Every writer writes to a temporary file and renames
// it, so a failure never leaves a partial file behind.

#include <optional>
#include <string>
#include <vector>

#include "coons/kernel/math.h"
#include "coons/kernel/mesh.h"
#include "coons/kernel/result.h"

namespace coons::io {

/// A named material for OBJ export: the colour of one source id.
struct ObjMaterial {
  std::string name;
  kernel::Vec4 rgba{0.8, 0.8, 0.8, 1.0};
};

struct ObjOptions {
  /// One entry per source id; when non-empty, an .mtl file is written beside the .obj (same
  /// stem) and each triangle uses its source's material. Source ids without an entry use the
  /// default material.
  std::vector<std::optional<kernel::Vec4>> sourceColors;
  /// Digits after the decimal point are chosen so that coordinates read back exactly
  /// (17 significant digits) unless this is set.
  int significantDigits = 17;
};

/// Writes a Wavefront OBJ ("v x y z" and 1-based "f a b c" lines).
/// Errors: kIo if the file cannot be written; kInvalidArgument for invalid indices.
Status WriteObj(const std::string& path, const kernel::Mesh& mesh, const ObjOptions& options = {});

/// Writes a binary STL (80-byte header, little-endian float32 normals and vertices).
/// Errors: kIo if the file cannot be written; kInvalidArgument for invalid indices.
Status WriteStl(const std::string& path, const kernel::Mesh& mesh);

/// Writes by extension: .obj (with `options`) or .stl (case-insensitive).
/// Errors: kInvalidArgument for any other extension (the message lists the supported ones).
Status WriteMesh(const std::string& path, const kernel::Mesh& mesh, const ObjOptions& options = {});

}  // namespace coons::io
