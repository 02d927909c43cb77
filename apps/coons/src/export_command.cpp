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
    bool ascii = false, binary = false;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* cmd = AddSubcommand(
      app, "export",
      "Evaluate a scene or read a mesh and write it as .obj (+.mtl), .stl, .ply or .off",
      "Evaluate a scene (.scad/.csg) or read a mesh (.obj/.stl/.ply/.off) and write it as a\n"
      "mesh. The output format comes from the extension of -o: .obj (with an .mtl beside it\n"
      "when the scene has colours), .stl, .ply (binary unless --ascii) or .off (with face\n"
      "colours when the scene has colours). Text numbers are the shortest that read back\n"
      "exactly. The file is written atomically: on any error no partial output is left\n"
      "behind.");
  AddModelInputOptions(cmd, o->model);
  cmd->add_option("-o,--output", o->output, "Output mesh file (.obj, .stl, .ply or .off)")
      ->required();
  auto* ascii = cmd->add_flag("--ascii", o->ascii, "STL and PLY: write text");
  cmd->add_flag("--binary", o->binary, "STL and PLY: write binary (the default)")->excludes(ascii);
  cmd->callback([o, &exitCode]() {
    auto model = LoadOrReport(o->model, exitCode);
    if (!model) return;
    io::MeshWriteOptions obj;
    obj.ascii = o->ascii;
    bool anyColor = false;
    for (const auto& c : model->sourceColors) anyColor |= c.has_value();
    if (anyColor) obj.sourceColors = model->sourceColors;
    Status s = io::WriteMesh(o->output, model->mesh, obj);
    exitCode = s.ok() ? kExitOk : ReportError(s.error());
  });
}

}  // namespace coons::app
