// coons convert A B
#include <memory>

#include "commands.h"
#include "coons/io/mesh_readers.h"
#include "coons/io/mesh_writers.h"

namespace coons::app {

void AddConvertCommand(CLI::App& app, int& exitCode) {
  struct Opts {
    std::string input, output;
    bool ascii = false, binary = false;
    std::uint64_t maxTriangles = csg::kDefaultMaxTriangles;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* cmd = AddSubcommand(
      app, "convert", "Convert a mesh file to another mesh format (.obj, .stl, .ply, .off)",
      "Read a mesh (" + io::ReadableMeshExtensions() + ") and write it as " +
          io::WritableMeshExtensions() +
          ", the formats chosen by the extensions.\n"
          "Nothing is evaluated: the triangles are written as read (polygons triangulated,\n"
          "STL's repeated corners merged). OBJ materials (usemtl/.mtl: Kd, Ks, Ns, d) reach an\n"
          "OBJ as materials and an OFF as face colours; PLY vertex colours reach a PLY.\n"
          "STL and PLY are written binary unless --ascii is given. Text numbers are the\n"
          "shortest that read back exactly. The output is written atomically: on any error\n"
          "no partial file is left and an existing one is kept.\n"
          "Example: coons convert scan.ply scan.stl --ascii");
  cmd->add_option("input", o->input, "Input mesh file")->required()->check(CLI::ExistingFile);
  cmd->add_option("output", o->output, "Output mesh file")->required();
  auto* ascii = cmd->add_flag("--ascii", o->ascii, "STL and PLY: write text");
  cmd->add_flag("--binary", o->binary, "STL and PLY: write binary (the default)")->excludes(ascii);
  cmd->add_option("--max-triangles", o->maxTriangles,
                  "Refuse inputs over this many triangles; bad input, exit 1 (default " +
                      std::to_string(csg::kDefaultMaxTriangles) + "; 0 disables)")
      ->check(CLI::NonNegativeNumber);
  cmd->callback([o, &exitCode]() {
    if (!io::IsWritableMesh(o->output)) {
      exitCode = ReportError(MakeError(ErrorCode::kInvalidArgument,
                                       "cannot write '" + o->output + "': unknown extension '" +
                                           io::LowerExtension(o->output) +
                                           "' (supported: " + io::WritableMeshExtensions() + ")"));
      return;
    }
    io::MeshReadOptions read;
    read.maxTriangles = o->maxTriangles;
    auto file = io::ReadMeshFile(o->input, read);
    if (!file.ok()) {
      exitCode = ReportError(file.error());
      return;
    }
    io::MeshWriteOptions write;
    write.ascii = o->ascii;
    write.sourceMaterials = file->materials;
    write.vertexColors = file->vertexColors;
    Status s = io::WriteMesh(o->output, file->mesh, write);
    exitCode = s.ok() ? kExitOk : ReportError(s.error());
  });
}

}  // namespace coons::app
