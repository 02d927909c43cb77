#include "model_loader.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>
#include <string_view>
#include <unordered_set>
#include <variant>

#include "commands.h"
#include "coons/csg/evaluate.h"
#include "coons/io/gltf.h"
#include "coons/io/mesh_readers.h"
#include "coons/io/scene_export.h"
#include "coons/io/scene_reader.h"
#include "coons/io/threemf.h"
#include "coons/kernel/format.h"
#include "scene_messages.h"

namespace coons::app {
namespace {

// The patch network leaves of a tree, each network once, depth first in child order; an
// explicit stack, since scene trees may nest deeper than a recursive walk could go.
std::vector<SceneNetwork> FindNetworks(const csg::NodePtr& root) {
  std::vector<SceneNetwork> out;
  std::unordered_set<const void*> seen;
  std::vector<const csg::Node*> stack;
  if (root) stack.push_back(root.get());
  while (!stack.empty()) {
    const csg::Node* node = stack.back();
    stack.pop_back();
    if (!seen.insert(node).second) continue;
    if (const auto* spec = std::get_if<tessellate::PatchNetworkSpec>(&node->kind())) {
      if (spec->network && seen.insert(spec->network.get()).second)
        out.push_back({spec->name, node->loc(), spec->network});
      continue;
    }
    const auto& children = node->children();
    for (auto it = children.rbegin(); it != children.rend(); ++it)
      if (*it) stack.push_back(it->get());
  }
  return out;
}

// The detail of the evaluation's progress line, e.g.
// "difference: subtrahend union 130/271, corefinement (547/549 nodes)".
std::string Describe(const csg::Progress& p) {
  std::string what(p.task);
  if (!p.task.empty() && p.total > 0)
    what += " " + std::to_string(p.done) + "/" + std::to_string(p.total);
  if (!p.phase.empty()) what += (what.empty() ? "" : ", ") + std::string(p.phase);
  std::string text;
  if (!p.nodePath.empty()) {
    std::string_view node = p.nodePath.back();
    if (!node.empty() && node[0] == '[')  // "[1] difference": the operand index
      node.remove_prefix(std::min(node.size(), node.find(' ') + 1));
    text.append(node);
    if (!what.empty()) text += ": ";
  }
  text += what;
  text += (text.empty() ? "(" : " (") + std::to_string(p.step) + "/" + std::to_string(p.steps) +
          " nodes)";
  return text;
}

}  // namespace

Result<LoadedModel> LoadModel(const std::string& path, const LoadOptions& options) {
  const std::string ext = io::LowerExtension(path);
  LoadedModel model;
  if (ext == ".gltf" || ext == ".glb" || ext == ".3mf") {
    io::MeshReadOptions read;
    read.maxTriangles = options.maxTriangles;
    COONS_ASSIGN_OR_RETURN(io::ImportedMesh imported,
                           ext == ".3mf" ? io::ReadThreeMf(path, read) : io::ReadGltf(path, read));
    model.mesh = std::move(imported.mesh);
    model.sourceColors = std::move(imported.sourceColors);
    return model;
  }
  if (io::IsReadableMesh(path)) {
    io::MeshReadOptions read;
    read.maxTriangles = options.maxTriangles;
    COONS_ASSIGN_OR_RETURN(io::MeshFile file, io::ReadMeshFile(path, read));
    model.mesh = std::move(file.mesh);
    // A mesh's materials (OBJ usemtl) are its sources' colours.
    for (const io::MeshMaterial& m : file.materials) model.sourceColors.push_back(m.rgba);
    model.sourceMaterials.resize(model.sourceColors.size());
    return model;
  }
  if (ext != ".scad" && ext != ".csg") {
    return MakeError(ErrorCode::kInvalidArgument,
                     "cannot read '" + path + "': unknown extension '" + ext +
                         "' (supported: .scad, .csg, " + io::ReadableMeshExtensions() + ")");
  }
  io::SceneReadOptions read;
  read.import.maxTriangles = options.maxTriangles;
  read.defines = options.defines;
  read.libraryPaths = options.libraryPaths;
  io::SceneReport report = io::EvaluateSceneFile(path, read);
  PrintSceneLog(report);
  if (report.error) return WithSourceContext(report, *report.error);
  io::Scene scene = std::move(*report.scene);
  model.settings = scene.settings;
  csg::EvaluateOptions eval;
  if (options.engine == "bsp") {
    eval.engine = csg::Engine::kBsp;
  } else if (options.engine != "exact") {
    return MakeError(ErrorCode::kInvalidArgument,
                     "unknown engine '" + options.engine + "' (expected exact or bsp)");
  }
  if (!(options.snapTolerance >= 0.0) || !std::isfinite(options.snapTolerance)) {
    return MakeError(ErrorCode::kInvalidArgument, "snap tolerance must be finite and >= 0 (got " +
                                                      kernel::FormatNumber(options.snapTolerance) +
                                                      ")");
  }
  eval.exact.snapTolerance = options.snapTolerance;
  eval.maxTriangles = options.maxTriangles;
  ProgressLine line(options.progress);
  if (line.enabled()) {
    eval.progress = [&line](const csg::Progress& p) {
      if (line.Due()) line.Update("evaluating", p.fraction, Describe(p));
    };
  }
  COONS_ASSIGN_OR_RETURN(csg::Model evaluated, csg::Evaluate(scene.root, eval));
  line.Clear();
  for (const Error& w : evaluated.warnings) std::cerr << w.ToString() << " [warning]\n";
  model.mesh = std::move(evaluated.mesh);
  for (const csg::SourceInfo& s : evaluated.sources) {
    model.sourceColors.push_back(s.color);
    model.sourceMaterials.push_back(s.material);
  }
  io::SceneObjects objects = io::FindSceneObjects(scene.root, evaluated.sources, model.settings);
  model.sourceObjects = std::move(objects.sourceObjects);
  model.objectNames = std::move(objects.names);
  model.networks = FindNetworks(scene.root);
  return model;
}

std::optional<LoadedModel> LoadOrReport(const ModelInput& input, int& exitCode) {
  LoadOptions load;
  load.engine = input.engine;
  load.snapTolerance = input.snapTolerance;
  load.progress = input.progress;
  load.maxTriangles = input.maxTriangles;
  load.defines = input.defines;
  load.libraryPaths = input.libraryPaths;
  auto model = LoadModel(input.path, load);
  if (!model.ok()) {
    exitCode = ReportError(model.error());
    return std::nullopt;
  }
  return std::move(model).value();
}

int ReportError(const Error& error) {
  std::cerr << error.ToString();
  if (error.code() == ErrorCode::kLimitExceeded &&
      error.message().find("triangles") != std::string::npos)
    std::cerr << " (limit set by --max-triangles)";
  std::cerr << "\n";
  switch (error.code()) {
    case ErrorCode::kInternal:
      return kExitInternal;
    default:
      return kExitBadInput;
  }
}

}  // namespace coons::app
