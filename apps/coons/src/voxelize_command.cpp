// coons voxelize IN --res N -o OUT
#include <cstdio>
#include <memory>
#include <string>

#include "commands.h"
#include "coons/io/mesh_writers.h"
#include "coons/kernel/mesh_measures.h"
#include "coons/kernel/voxelize.h"
#include "model_loader.h"

namespace coons::app {

void AddVoxelizeCommand(CLI::App& app, int& exitCode) {
  struct Opts {
    ModelInput model;
    std::string output, inside = "parity";
    int resolution = 0;
    bool fullOnly = false;
    double splitOffset = kernel::VoxelMeshOptions{}.splitOffset;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* cmd = AddSubcommand(
      app, "voxelize",
      "Voxelize a solid into an octree and write the voxels as a blocky closed mesh",
      "Evaluate a scene (.scad/.csg) or read a closed mesh (.obj/.stl/.ply/.off/.gltf/.glb/\n"
      ".3mf), voxelize it and\n"
      "write the solid voxels as a blocky closed mesh.\n"
      "The grid has N voxels along the longest side of the bounding box (cubic voxels; the\n"
      "other sides get as many as they need) and is stored as an octree whose cells are\n"
      "full (inside), empty (outside) or partial (the surface crosses them). The counts of\n"
      "each class are printed, per voxel and per octree leaf cell. The exported mesh has one\n"
      "square (two triangles) per face between a solid and an empty voxel, with outward\n"
      "normals; where voxels touch only along an edge or at a corner, vertices are split so\n"
      "that the mesh stays 2-manifold. The output format comes from the extension of -o:\n"
      ".obj, .stl, .ply, .off, .gltf, .glb or .3mf. Exit codes: 0 ok, 1 bad input (unreadable or open mesh, ...), 2 usage,\n"
      "3 internal error.");
  AddModelInputOptions(cmd, o->model);
  cmd->add_option("--res", o->resolution,
                  "Voxels along the longest side of the bounding box (1.." +
                      std::to_string(kernel::kMaxVoxelResolution) + ")")
      ->required()
      ->check(CLI::Range(1, kernel::kMaxVoxelResolution));
  cmd->add_option("-o,--output", o->output, "Output mesh file (.obj, .stl, .ply, .off, .gltf, .glb or .3mf)")->required();
  cmd->add_flag("--full-only", o->fullOnly,
                "Export only the full voxels (default: full and partial, which covers the "
                "whole solid)");
  cmd->add_option("--inside", o->inside,
                  "Point-in-solid test for cells the surface does not cross: parity (ray "
                  "crossing count, default) or winding (generalized winding number)")
      ->check(CLI::IsMember({"parity", "winding"}));
  cmd->add_option("--split-offset", o->splitOffset,
                  "Where voxels touch only along an edge or a corner, move the split vertex "
                  "copies this many voxel sizes apart towards their own voxels (0..0.1, "
                  "default 0.001; 0 leaves them coincident)")
      ->check(CLI::Range(0.0, 0.1));
  cmd->callback([o, &exitCode]() {
    auto model = LoadOrReport(o->model, exitCode);
    if (!model) return;
    kernel::VoxelizeOptions vo;
    vo.resolution = o->resolution;
    vo.insideTest = o->inside == "winding" ? kernel::VoxelizeOptions::InsideTest::kWinding
                                           : kernel::VoxelizeOptions::InsideTest::kParity;
    auto grid = kernel::Voxelize(model->mesh, vo);
    if (!grid.ok()) {
      exitCode = ReportError(grid.error());
      return;
    }
    kernel::VoxelMeshOptions mo;
    mo.includePartial = !o->fullOnly;
    mo.splitOffset = o->splitOffset;
    auto mesh = kernel::VoxelsToMesh(*grid, mo);
    if (!mesh.ok()) {
      exitCode = ReportError(mesh.error());
      return;
    }
    Status written = io::WriteMesh(o->output, *mesh);
    if (!written.ok()) {
      exitCode = ReportError(written.error());
      return;
    }
    const auto& d = grid->Dims();
    const kernel::VoxelCounts& c = grid->Counts();
    const kernel::VoxelCounts& cells = grid->CellCounts();
    std::printf("grid:      %d x %d x %d voxels of size %.10g\n", d[0], d[1], d[2],
                grid->CellSize());
    std::printf("voxels:    full %zu, empty %zu, partial %zu\n", c.full, c.empty, c.partial);
    std::printf("octree:    %zu nodes, %d levels; leaf cells full %zu, empty %zu, partial %zu\n",
                grid->Nodes().size(), grid->Levels(), cells.full, cells.empty, cells.partial);
    std::printf("volume:    full %.10g, full+partial %.10g\n", grid->Volume(false),
                grid->Volume(true));
    std::printf("output:    %s (%zu vertices, %zu triangles, volume %.10g)\n", o->output.c_str(),
                mesh->VertexCount(), mesh->TriangleCount(), kernel::SignedVolume(*mesh));
    exitCode = kExitOk;
  });
}

}  // namespace coons::app
