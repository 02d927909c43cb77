// coons export IN -o OUT
#include <memory>

#include "commands.h"
#include "coons/io/gltf.h"
#include "coons/io/mesh_readers.h"
#include "coons/io/mesh_writers.h"
#include "coons/io/threemf.h"
#include "model_loader.h"

namespace coons::app {
namespace {

struct ExportOpts {
  ModelInput model;
  std::string output;
  bool flatten = false;
  double creaseAngle = 30.0;
  std::string units = "millimeter";
  bool embed = false;
  bool ascii = false, binary = false;
};

io::SceneExport SceneOf(const LoadedModel& model, const ExportOpts& o) {
  io::SceneExport scene;
  scene.sourceColors = model.sourceColors;
  scene.sourceMaterials = model.sourceMaterials;
  scene.materials = model.settings.materials;
  scene.sourceObjects = model.sourceObjects;
  scene.objectNames = model.objectNames;
  scene.camera = model.settings.camera;
  scene.lights = model.settings.lights;
  scene.flatten = o.flatten;
  return scene;
}

Status Export(const LoadedModel& model, const ExportOpts& o) {
  const std::string ext = io::LowerExtension(o.output);
  if (ext == ".gltf" || ext == ".glb") {
    io::GltfOptions gltf;
    gltf.scene = SceneOf(model, o);
    gltf.creaseAngleDegrees = o.creaseAngle;
    gltf.embedBuffer = o.embed;
    return io::WriteGltf(o.output, model.mesh, gltf);
  }
  if (ext == ".3mf") {
    io::ThreeMfOptions threeMf;
    threeMf.scene = SceneOf(model, o);
    threeMf.units = o.units;
    return io::WriteThreeMf(o.output, model.mesh, threeMf);
  }
  if (ext == ".obj") return io::WriteSceneObj(o.output, model.mesh, SceneOf(model, o));
  io::MeshWriteOptions obj;
  obj.ascii = o.ascii;
  bool anyColor = false;
  for (const auto& c : model.sourceColors) anyColor |= c.has_value();
  if (anyColor) obj.sourceColors = model.sourceColors;
  return io::WriteMesh(o.output, model.mesh, obj);
}

}  // namespace

void AddExportCommand(CLI::App& app, int& exitCode) {
  auto o = std::make_shared<ExportOpts>();
  CLI::App* cmd = AddSubcommand(
      app, "export",
      "Evaluate a scene or read a mesh and write it as .obj, .stl, .ply, .off, .gltf, .glb or .3mf",
      "Evaluate a scene (.scad/.csg) or read a mesh (.obj/.stl/.ply/.off/.gltf/.glb/.3mf) and\n"
      "write it as a mesh. The output format comes from the extension of -o:\n"
      "  .obj   Wavefront OBJ: one `o` per top-level object (one with --flatten), and an\n"
      "         .mtl beside it when the scene has colours or materials (Kd, d, Ks, Ns)\n"
      "  .stl   STL, binary (or text with --ascii)\n"
      "  .ply   PLY, binary little-endian with double coordinates (or text with --ascii)\n"
      "  .off   OFF, with face colours when the scene has colours\n"
      "  .gltf  glTF 2.0 JSON with a .bin beside it (or embedded with --embed)\n"
      "  .glb   glTF 2.0 binary\n"
      "  .3mf   3MF package, colours as base materials on the triangles (--units)\n"
      "glTF, 3MF and OBJ get one object per top-level statement of the scene (one with\n"
      "--flatten), named after its material or its first operation and line; glTF also gets\n"
      "the scene's camera and lights (KHR_lights_punctual) and is Y-up (Coons' Z-up turned).\n"
      "The files are written atomically: on any error no partial output is left behind. Text\n"
      "numbers are the shortest that read back exactly.");
  AddModelInputOptions(cmd, o->model);
  cmd->add_option("-o,--output", o->output,
                  "Output mesh file (.obj, .stl, .ply, .off, .gltf, .glb or .3mf)")
      ->required();
  auto* ascii = cmd->add_flag("--ascii", o->ascii, "STL and PLY: write text");
  cmd->add_flag("--binary", o->binary, "STL and PLY: write binary (the default)")->excludes(ascii);
  cmd->add_flag(
      "--flatten", o->flatten,
      "glTF/3MF/OBJ: one object holding every triangle instead of one per top-level object");
  cmd->add_option("--crease-angle", o->creaseAngle,
                  "glTF: faces meeting at more than this angle (degrees) keep a sharp edge; 0 "
                  "shades flat, 180 smooths everything")
      ->default_val(30.0)
      ->check(CLI::Range(0.0, 180.0));
  cmd->add_option("--units", o->units,
                  "3MF: the unit the coordinates are in (micron, millimeter, centimeter, inch, "
                  "foot, meter)")
      ->default_val("millimeter")
      ->check(CLI::IsMember({"micron", "millimeter", "centimeter", "inch", "foot", "meter", "um",
                             "mm", "cm", "in", "ft", "m"}));
  cmd->add_flag("--embed", o->embed, ".gltf: embed the buffer as base64 instead of a .bin file");
  cmd->callback([o, &exitCode]() {
    auto model = LoadOrReport(o->model, exitCode);
    if (!model) return;
    Status s = Export(*model, *o);
    exitCode = s.ok() ? kExitOk : ReportError(s.error());
  });
}

}  // namespace coons::app
