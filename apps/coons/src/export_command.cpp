// coons export IN -o OUT
#include <memory>

#include "commands.h"
#include "coons/io/mesh_writers.h"
#include "model_loader.h"

namespace coons::app {

void AddExportCommand(CLI::App& app, int& exitCode) {
  struct Opts {
    ModelInput model;
    std::string output;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* cmd = AddSubcommand(
      app, "export", "Evaluate a scene or read a mesh and write it as .obj (+.mtl) or binary .stl",
      "Evaluate a scene (.scad/.csg) or read a mesh (.obj/.stl/.off) and write it as a mesh.\n"
      "The output format comes from the extension of -o: .obj (with an .mtl beside it when\n"
      "the scene has colours) or .stl (binary). The file is written atomically: on any error\n"
      "no partial output is left behind.");
  AddModelInputOptions(cmd, o->model);
  cmd->add_option("-o,--output", o->output, "Output mesh file (.obj or .stl)")->required();
  cmd->callback([o, &exitCode]() {
    auto model = LoadOrReport(o->model, exitCode);
    if (!model) return;
    io::ObjOptions obj;
    bool anyColor = false;
    for (const auto& c : model->sourceColors) anyColor |= c.has_value();
    if (anyColor) obj.sourceColors = model->sourceColors;
    Status s = io::WriteMesh(o->output, model->mesh, obj);
    exitCode = s.ok() ? kExitOk : ReportError(s.error());
  });
}

}  // namespace coons::app
