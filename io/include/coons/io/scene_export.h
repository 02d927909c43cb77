#pragma once
// What mesh export to glTF and 3MF knows about a scene beyond its triangles: colours,
// materials, the top-level objects and their names, camera and lights.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "coons/csg/evaluate.h"
#include "coons/csg/node.h"
#include "coons/io/scene_settings.h"
#include "coons/kernel/math.h"
#include "coons/kernel/mesh.h"
#include "coons/kernel/result.h"

namespace coons::io {

/// What the glTF and 3MF writers know about a mesh's parts beyond its triangles. Every vector
/// is indexed by the mesh's source ids and may be empty (then nothing is known for any id).
struct SceneExport {
  /// Colour (sRGB RGBA in 0..1) of each source id, if the scene gave it one.
  std::vector<std::optional<kernel::Vec4>> sourceColors;
  /// Scene material (an index into `materials`) of each source id, if any. A material wins
  /// over a colour.
  std::vector<std::optional<std::uint32_t>> sourceMaterials;
  std::vector<SceneMaterial> materials;
  /// Top-level object (an index into `objectNames`) of each source id. Source ids without an
  /// entry belong to one object named "model".
  std::vector<std::uint32_t> sourceObjects;
  std::vector<std::string> objectNames;
  /// The scene's camera and lights (glTF only).
  std::optional<SceneCamera> camera;
  std::vector<SceneLight> lights;
  /// One object holding every triangle instead of one per top-level object.
  bool flatten = false;
};

/// Writes an OBJ with its .mtl beside it (same stem) as Blender and three.js group a scene:
/// one `o` per top-level object (SceneExport::sourceObjects; one "model" with `flatten`),
/// within it one `usemtl` run per scene material or colour, named as glTF and 3MF name them,
/// and one .mtl material each (Kd and d from the colour or material, Ks and Ns from a scene
/// material, Ns 32 for a plain colour). Vertices are shared by every object. Without any
/// colour or material it writes what WriteObj writes. Both files are written atomically.
/// Errors: those of WriteObj.
Status WriteSceneObj(const std::string& path, const kernel::Mesh& mesh, const SceneExport& scene);

/// The top-level objects of an evaluated scene and the object of each source id.
struct SceneObjects {
  /// Per source id (csg::Model::sources), its top-level object (an index into `names`).
  std::vector<std::uint32_t> sourceObjects;
  std::vector<std::string> names;
};

/// Splits a scene into top-level objects: each operand of the root when the root is a union of
/// several statements, else the root as one object. A source belongs to the operand its node
/// path passes through (structurally equal leaves are one source: the first operand that uses
/// it owns it). An object is named after the material of the first colour node down its chain
/// of single children (through transforms, colours and one-operand unions), else after the
/// first other node there and the statement's line, e.g. "difference_12". Names are not yet
/// portable or unique (the writers make them so).
SceneObjects FindSceneObjects(const csg::NodePtr& root, const std::vector<csg::SourceInfo>& sources,
                              const SceneSettings& settings);

}  // namespace coons::io
