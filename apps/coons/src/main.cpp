// The `coons` command-line tool.
#include <exception>
#include <iostream>
#include <new>

#include "commands.h"
#include "malloc_tuning.h"

int main(int argc, char** argv) {
  using namespace coons::app;
  TuneMalloc(argv);
  CLI::App app{
      "coons: a solid-modeling kernel. Reads OpenSCAD-style scenes (.scad, .csg) and meshes\n"
      "(.obj, .stl, .ply, .off, .gltf, .glb, .3mf), evaluates CSG exactly, exports\n"
      "OBJ/STL/PLY/OFF/glTF/3MF and renders PNG images.\n"
      "Exit codes: 0 ok, 1 bad input, 2 usage, 3 internal error.",
      "coons"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "coons 0.1.0");
  int exitCode = kExitOk;
  AddExportCommand(app, exitCode);
  AddConvertCommand(app, exitCode);
  AddRenderCommand(app, exitCode);
  AddInfoCommand(app, exitCode);
  AddVoxelizeCommand(app, exitCode);
  AddDumpCommand(app, exitCode);
  AddEchoCommand(app, exitCode);
  AddStitchCommand(app, exitCode);
  AddTriangulateCommand(app, exitCode);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int rc = app.exit(e);
    return rc == 0 ? kExitOk : kExitUsage;
  } catch (const std::bad_alloc&) {
    // Inputs are bounded before they are built (--max-triangles); what still does not fit
    // is too big for this machine, not a bug.
    std::cerr << "coons: out of memory: the input needs more memory than is available (lower "
                 "--max-triangles, $fn or the output size)\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "coons: internal error: " << e.what() << "\n";
    return kExitInternal;
  }
  return exitCode;
}
