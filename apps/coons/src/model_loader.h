#pragma once
// Loading any input the CLI accepts (.scad/.csg scene, .obj/.stl/.ply/.off/.gltf/.glb/.3mf
// mesh) into one mesh.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "coons/csg/tree_limits.h"
#include "coons/io/scene_settings.h"
#include "coons/kernel/error.h"
#include "coons/kernel/math.h"
#include "coons/kernel/mesh.h"
#include "coons/kernel/result.h"
#include "coons/surfaces/patch_network.h"
#include "progress_line.h"

namespace coons::app {

struct LoadOptions {
  /// Boolean engine for scenes: "exact" (CGAL corefinement) or "bsp".
  std::string engine = "exact";
  /// Near-coplanar snapping of the exact engine, relative to the operands' size
  /// (csg::ExactEngineOptions::snapTolerance); 0 disables it. Must be finite and >= 0.
  double snapTolerance = 1e-12;
  /// When to draw the evaluation's progress on stderr (see ProgressLine).
  ProgressMode progress = ProgressMode::kAuto;
  /// Bound on the triangles of the input: of a mesh file, and of a scene's leaves, each and
  /// in all, checked before they are built (csg::CheckTreeLimits); 0 disables it.
  std::uint64_t maxTriangles = csg::kDefaultMaxTriangles;
  /// Scenes: -D name=value assignments and -I library folders (io::SceneReadOptions).
  std::vector<std::string> defines;
  std::vector<std::string> libraryPaths;
};

/// A patch network leaf of a scene (patch_network, lathe, sweep, teapot(), ...) and where the
/// scene makes it.
struct SceneNetwork {
  std::string name;  ///< the leaf's name: a file, "lathe", "teapot"
  FileLoc loc;
  std::shared_ptr<const surfaces::PatchNetwork> network;
};

/// An evaluated model: the final mesh and, per source id, the colour the scene gave that leaf
/// (RGBA in 0..1) and its material (an index into settings.materials), if any; and what the
/// scene says about rendering it (empty for a mesh file).
struct LoadedModel {
  kernel::Mesh mesh;
  std::vector<std::optional<kernel::Vec4>> sourceColors;
  std::vector<std::optional<std::uint32_t>> sourceMaterials;
  /// Per source id, the scene's top-level object it belongs to (an index into objectNames);
  /// empty for meshes. The first object that uses a leaf (structurally equal leaves are one
  /// source) owns it.
  std::vector<std::uint32_t> sourceObjects;
  /// A name per top-level object: its material's name, else its first operation or
  /// primitive and line ("difference_12").
  std::vector<std::string> objectNames;
  /// What a scene said about how to render it (empty for meshes).
  io::SceneSettings settings;
  /// The scene's patch network leaves, each network once, in tree order (empty for meshes).
  std::vector<SceneNetwork> networks;
};

/// The input every model-reading subcommand takes: a file and the boolean engine for scenes.
struct ModelInput {
  std::string path;
  std::string engine = "exact";
  double snapTolerance = 1e-12;
  /// --progress: when to draw progress (evaluation, rendering) on stderr.
  ProgressMode progress = ProgressMode::kAuto;
  std::uint64_t maxTriangles = csg::kDefaultMaxTriangles;
  std::vector<std::string> defines;
  std::vector<std::string> libraryPaths;
};

/// Loads `input` (see LoadModel); on failure prints the error, stores its exit code in
/// `exitCode` and returns nullopt.
std::optional<LoadedModel> LoadOrReport(const ModelInput& input, int& exitCode);

/// Reads `path` and evaluates it to a mesh. The format comes from the extension.
/// Errors carry file:line:col where the input has one.
Result<LoadedModel> LoadModel(const std::string& path, const LoadOptions& options = {});

/// Prints `error` as "file:line:col: message" to stderr and returns the exit code for it
/// (a kLimitExceeded error names the --max-triangles option that sets the limit).
int ReportError(const Error& error);

}  // namespace coons::app
