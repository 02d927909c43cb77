#include "model_loader.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "commands.h"
#include "coons/csg/evaluate.h"
#include "coons/io/mesh_readers.h"
#include "coons/io/scene_reader.h"

namespace coons::app {
namespace {

// Progress on stderr, redrawn in place, only for a terminal and only for work that takes
// long enough to be worth showing.
class Progress {
 public:
  explicit Progress(bool enabled) : enabled_(enabled && ::isatty(STDERR_FILENO)) {}
  ~Progress() {
    if (shown_) std::fprintf(stderr, "\r%60s\r", "");
  }
  void Update(std::size_t done, std::size_t total) {
    if (!enabled_) return;
    auto now = std::chrono::steady_clock::now();
    if (now - start_ < std::chrono::milliseconds(300) && done < total) return;
    if (now - last_ < std::chrono::milliseconds(100) && done < total) return;
    last_ = now;
    shown_ = true;
    std::fprintf(stderr, "\rcoons: evaluating CSG %zu/%zu (%3.0f%%)", done, total,
                 total ? 100.0 * done / total : 100.0);
    std::fflush(stderr);
  }

 private:
  bool enabled_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace

Result<LoadedModel> LoadModel(const std::string& path, const LoadOptions& options) {
  const std::string ext = io::LowerExtension(path);
  LoadedModel model;
  if (ext == ".obj" || ext == ".stl" || ext == ".off") {
    io::MeshReadOptions read;
    read.maxTriangles = options.maxTriangles;
    COONS_ASSIGN_OR_RETURN(model.mesh, io::ReadMesh(path, read));
    return model;
  }
  if (ext != ".scad" && ext != ".csg") {
    return MakeError(ErrorCode::kInvalidArgument,
                     "cannot read '" + path + "': unknown extension '" + ext +
                         "' (supported: .scad, .csg, .obj, .stl, .off)");
  }
  io::SceneReadOptions read;
  read.import.maxTriangles = options.maxTriangles;
  COONS_ASSIGN_OR_RETURN(io::Scene scene, io::ReadScene(path, read));
  for (const Error& w : scene.warnings) std::cerr << w.ToString() << " [warning]\n";
  csg::EvaluateOptions eval;
  if (options.engine == "bsp") {
    eval.engine = csg::Engine::kBsp;
  } else if (options.engine != "exact") {
    return MakeError(ErrorCode::kInvalidArgument,
                     "unknown engine '" + options.engine + "' (expected exact or bsp)");
  }
  if (!(options.snapTolerance >= 0.0) || !std::isfinite(options.snapTolerance)) {
    return MakeError(ErrorCode::kInvalidArgument, "snap tolerance must be finite and >= 0 (got " +
                                                      std::to_string(options.snapTolerance) + ")");
  }
  eval.exact.snapTolerance = options.snapTolerance;
  eval.maxTriangles = options.maxTriangles;
  Progress progress(options.progress);
  eval.progress = [&](std::size_t done, std::size_t total) { progress.Update(done, total); };
  COONS_ASSIGN_OR_RETURN(csg::Model evaluated, csg::Evaluate(scene.root, eval));
  for (const Error& w : evaluated.warnings) std::cerr << w.ToString() << " [warning]\n";
  model.mesh = std::move(evaluated.mesh);
  for (const csg::SourceInfo& s : evaluated.sources) model.sourceColors.push_back(s.color);
  return model;
}

std::optional<LoadedModel> LoadOrReport(const ModelInput& input, int& exitCode, bool progress) {
  LoadOptions load;
  load.engine = input.engine;
  load.snapTolerance = input.snapTolerance;
  load.maxTriangles = input.maxTriangles;
  load.progress = progress;
  auto model = LoadModel(input.path, load);
  if (!model.ok()) {
    exitCode = ReportError(model.error());
    return std::nullopt;
  }
  return std::move(model).value();
}

int ReportError(const Error& error) {
  std::cerr << error.ToString();
  if (error.code() == ErrorCode::kLimitExceeded) std::cerr << " (limit set by --max-triangles)";
  std::cerr << "\n";
  switch (error.code()) {
    case ErrorCode::kInternal:
      return kExitInternal;
    default:
      return kExitBadInput;
  }
}

}  // namespace coons::app
