#include "model_loader.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>
#include <string_view>

#include "commands.h"
#include "coons/csg/evaluate.h"
#include "coons/io/gltf.h"
#include "coons/io/mesh_readers.h"
#include "coons/io/scene_reader.h"
#include "coons/io/threemf.h"
#include "coons/kernel/format.h"
#include "scene_messages.h"

namespace coons::app {
namespace {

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

// The name of a top-level object: the material of the first colour node down the chain of
// single children, else the first operation or primitive below the transforms, colours and
// one-operand unions, with its line.
std::string ObjectName(const csg::NodePtr& node, const io::SceneSettings& settings) {
  csg::NodePtr n = node;
  while (n) {
    if (const auto* c = std::get_if<csg::ColorNode>(&n->kind());
        c && c->material && *c->material < settings.materials.size() &&
        !settings.materials[*c->material].name.empty())
      return settings.materials[*c->material].name;
    const auto* boolean = std::get_if<csg::BooleanNode>(&n->kind());
    const bool passThrough = std::holds_alternative<csg::TransformNode>(n->kind()) ||
                             std::holds_alternative<csg::ColorNode>(n->kind()) ||
                             (boolean && boolean->op == csg::BooleanOp::kUnion);
    if (!passThrough || n->children().size() != 1) break;
    n = n->children()[0];
  }
  if (!n) return "object";
  std::string name = n->Name();
  if (n->loc().line > 0) name += "_" + std::to_string(n->loc().line);
  return name;
}

// Which top-level object each source belongs to: the root's operand its node path passes
// through when the root is a union of several statements, else the root itself.
void AssignObjects(const csg::NodePtr& root, const std::vector<csg::SourceInfo>& sources,
                   LoadedModel& model) {
  const auto* top = root ? std::get_if<csg::BooleanNode>(&root->kind()) : nullptr;
  if (!top || top->op != csg::BooleanOp::kUnion || top->children.size() < 2) {
    model.objectNames = {ObjectName(root, model.settings)};
    model.sourceObjects.assign(sources.size(), 0);
    return;
  }
  for (const csg::NodePtr& child : top->children)
    model.objectNames.push_back(ObjectName(child, model.settings));
  for (const csg::SourceInfo& s : sources) {
    std::uint32_t object = 0;
    if (s.nodePath.size() > 1 && s.nodePath[1].size() > 1 && s.nodePath[1][0] == '[') {
      const std::uint32_t i =
          static_cast<std::uint32_t>(std::strtoul(s.nodePath[1].c_str() + 1, nullptr, 10));
      if (i < top->children.size()) object = i;
    }
    model.sourceObjects.push_back(object);
  }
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
  if (ext == ".obj" || ext == ".stl" || ext == ".off") {
    io::MeshReadOptions read;
    read.maxTriangles = options.maxTriangles;
    COONS_ASSIGN_OR_RETURN(model.mesh, io::ReadMesh(path, read));
    return model;
  }
  if (ext != ".scad" && ext != ".csg") {
    return MakeError(ErrorCode::kInvalidArgument,
                     "cannot read '" + path + "': unknown extension '" + ext +
                         "' (supported: .scad, .csg, .obj, .stl, .off, .gltf, .glb, .3mf)");
  }
  io::SceneReadOptions read;
  read.import.maxTriangles = options.maxTriangles;
  read.defines = options.defines;
  read.libraryPaths = options.libraryPaths;
  io::SceneReport report = io::EvaluateSceneFile(path, read);
  PrintSceneWarnings(report);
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
  AssignObjects(scene.root, evaluated.sources, model);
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
