#pragma once
// glTF 2.0 export (.gltf with a .bin beside it or embedded, and .glb) and import.
//
// Coordinates: Coons is Z-up (as OpenSCAD), glTF is Y-up. The writer maps a point (x, y, z)
// to glTF (x, z, -y) and the reader maps back, both exactly (a swap and a sign), so a round
// trip is bit-exact in float32, the precision glTF stores.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "coons/io/mesh_readers.h"
#include "coons/io/scene_export.h"
#include "coons/kernel/math.h"
#include "coons/kernel/mesh.h"
#include "coons/kernel/result.h"

namespace coons::io {

struct GltfOptions {
  SceneExport scene;
  /// Faces meeting at an angle above this (degrees) get separate vertices, so the edge stays
  /// sharp; 0 gives flat shading, 180 smooths everything. Must be in [0, 180].
  double creaseAngleDegrees = 30.0;
  /// .gltf only: the buffer is embedded as a base64 data URI instead of a .bin beside it.
  bool embedBuffer = false;
  /// Optional per-vertex colours (linear RGBA in 0..1), one per mesh position, written as
  /// COLOR_0; empty for none.
  std::vector<kernel::Vec4> vertexColors;
};

/// Writes `mesh` as glTF 2.0: .glb (binary) or .gltf (JSON, with `<stem>.bin` beside it unless
/// options.embedBuffer), chosen by the extension of `path` (case-insensitive). One node per
/// object (see SceneExport), one primitive per material, normals split at the crease angle,
/// PBR metallic-roughness materials (docs/formats.md gives the mapping), the camera and the
/// lights (KHR_lights_punctual, declared only when there are lights). Both files of a .gltf
/// are written atomically.
/// Errors: kInvalidArgument for invalid indices, non-finite coordinates, options out of range
/// or another extension; kLimitExceeded for more than 2^32-1 vertices or a buffer over 4 GiB;
/// kIo if a file cannot be written.
Status WriteGltf(const std::string& path, const kernel::Mesh& mesh,
                 const GltfOptions& options = {});

/// A mesh read from a file that carries colours: source id i of `mesh` has colour
/// sourceColors[i] (sRGB RGBA in 0..1), or none.
struct ImportedMesh {
  kernel::Mesh mesh;
  std::vector<std::optional<kernel::Vec4>> sourceColors;
};

/// Reads the triangles of a glTF 2.0 file (.gltf with external or data-URI buffers, or .glb):
/// every mesh primitive of mode TRIANGLES (indexed or not) that the default scene's nodes
/// reach, with the node transforms applied, converted to Z-up. Positions that are equal after
/// the transform are merged. One source id per glTF material, coloured by its
/// baseColorFactor (converted to sRGB). Other primitive modes are skipped.
/// Errors: kIo if unreadable; kParse naming the JSON path ("meshes[0].primitives[1].indices:
/// ...") or the GLB byte offset of the first problem (bad JSON, out-of-range index, accessor
/// past the end of its buffer, wrong component type, ...); kUnsupported for sparse accessors
/// and external URIs outside the file's folder; kLimitExceeded over options.maxTriangles.
Result<ImportedMesh> ReadGltf(const std::string& path, const MeshReadOptions& options = {});
/// As ReadGltf on bytes already read; `folder` resolves external buffer URIs ("" forbids
/// them).
Result<ImportedMesh> ParseGltf(const std::string& bytes, const std::string& nameForErrors,
                               const std::string& folder, const MeshReadOptions& options = {});

/// sRGB <-> linear transfer function (IEC 61966-2-1) of one channel in 0..1.
double SrgbToLinear(double c);
double LinearToSrgb(double c);

/// `name` restricted to what three.js and Blender keep unchanged: ASCII letters, digits, '_'
/// and '-', at most 63 bytes, not empty (then `fallback`).
std::string PortableName(const std::string& name, const std::string& fallback);

}  // namespace coons::io
