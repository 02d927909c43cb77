#pragma once
// 3MF (3D Manufacturing Format) export and import through lib3mf: one mesh object per
// top-level object, colours as one base-material group referenced from every triangle (so
// that slicers show them), the model's unit, and one build item per object.

#include <string>

#include "coons/io/gltf.h"
#include "coons/io/mesh_readers.h"
#include "coons/kernel/mesh.h"
#include "coons/kernel/result.h"

namespace coons::io {

struct ThreeMfOptions {
  /// Objects, colours and materials (camera and lights are ignored). 3MF has no materials
  /// beyond a display colour: a scene material gives its diffuse colour and opacity.
  SceneExport scene;
  /// The model's unit: "micron", "millimeter" (default), "centimeter", "inch", "foot" or
  /// "meter" (also "mm", "cm", "m", "um", "in", "ft"). Coordinates are written as they are;
  /// the unit says what they mean.
  std::string units = "millimeter";
};

/// Writes `mesh` as a 3MF package, atomically. Vertices are stored as float32 (3MF's
/// precision through lib3mf).
/// Errors: kInvalidArgument for invalid indices, non-finite coordinates or an unknown unit;
/// kLimitExceeded past 2^32-1 vertices; kIo if lib3mf or the file write fails.
Status WriteThreeMf(const std::string& path, const kernel::Mesh& mesh,
                    const ThreeMfOptions& options = {});

/// Reads the build items of a 3MF package: mesh objects and components objects (nested up to
/// 32 levels), with the build item and component transforms applied; vertices equal after
/// the transforms are merged. One source id per base material (coloured by its display
/// colour) or per per-vertex colour of a colour group (its first corner's colour), and one for
/// uncoloured triangles. The unit is not applied: coordinates are read as written.
/// Errors: kIo if unreadable; kParse with lib3mf's message for a malformed package (with the
/// object's resource id for bad geometry); kLimitExceeded over options.maxTriangles, checked
/// before an object's triangles are copied.
Result<ImportedMesh> ReadThreeMf(const std::string& path, const MeshReadOptions& options = {});
Result<ImportedMesh> ParseThreeMf(const std::string& bytes, const std::string& nameForErrors,
                                  const MeshReadOptions& options = {});

}  // namespace coons::io
