// coons info IN
#include <cstdio>
#include <memory>

#include "commands.h"
#include "coons/kernel/mesh_checks.h"
#include "coons/kernel/mesh_measures.h"
#include "model_loader.h"
#include "network_commands.h"

namespace coons::app {

void AddInfoCommand(CLI::App& app, int& exitCode) {
  struct Opts {
    ModelInput model;
    bool noSelfIntersections = false;
    NetworkInfoOptions network;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* cmd = AddSubcommand(
      app, "info",
      "Print measures and validity (volume, area, genus, closed, ...) or a patch network's "
      "continuity",
      "Evaluate a scene or read a mesh and print its measures and validity: vertex and\n"
      "triangle counts, volume, surface area, bounding box, components, Euler characteristic,\n"
      "genus, and whether it is closed, manifold, oriented, outward and free of degenerate\n"
      "and self-intersecting triangles.\n"
      "A patch network (.bpt) prints its topology instead (patches, shared, free and collapsed\n"
      "edges, orientation) and the continuity report of every shared edge: the largest gap\n"
      "(C0), kink angle between the tangent planes (G1), cross-boundary derivative mismatch\n"
      "|da + db|, absolute and relative, with the ratio |da|/|db| (C1), and relative normal-\n"
      "curvature difference (G2), each with the edge parameter t of the first patch's edge\n"
      "where it occurs, then the verdict (the highest of C0, G1, C1 that holds, and G2) and a\n"
      "summary per verdict. A scene prints the same for each of its patch networks\n"
      "(patch_network, bezier_surface, lathe, sweep, tube, coons_patch, teapot(), ...) after\n"
      "the mesh's measures.");
  AddModelInputOptions(cmd, o->model);
  cmd->add_flag("--no-self-intersections", o->noSelfIntersections,
                "Skip the self-intersection test (it is the slowest check)");
  AddNetworkInfoOptions(cmd, o->network);
  cmd->callback([o, &exitCode]() {
    if (IsPatchNetworkFile(o->model.path)) {
      exitCode = RunNetworkInfo(o->model.path, o->network);
      return;
    }
    auto model = LoadOrReport(o->model, exitCode);
    if (!model) return;
    const kernel::Mesh& mesh = model->mesh;
    kernel::MeshMeasures m = kernel::Measure(mesh);
    kernel::MeshCheckOptions checkOptions;
    checkOptions.selfIntersections = !o->noSelfIntersections;
    kernel::MeshReport r = kernel::CheckMesh(mesh, checkOptions);
    auto yes = [](bool b) { return b ? "yes" : "no"; };
    std::printf("file:           %s\n", o->model.path.c_str());
    std::printf("vertices:       %zu\n", m.vertices);
    std::printf("triangles:      %zu\n", m.triangles);
    std::printf("volume:         %.10g\n", m.volume);
    std::printf("area:           %.10g\n", m.area);
    if (m.bounds.Empty()) {
      std::printf("bbox:           empty\n");
    } else {
      std::printf("bbox:           [%.10g, %.10g, %.10g] .. [%.10g, %.10g, %.10g]\n",
                  m.bounds.min.x, m.bounds.min.y, m.bounds.min.z, m.bounds.max.x, m.bounds.max.y,
                  m.bounds.max.z);
    }
    std::printf("components:     %zu\n", m.components);
    std::printf("euler:          %ld\n", m.euler);
    std::printf("genus:          %ld\n", m.genus);
    std::printf("closed:         %s\n", yes(r.Closed()));
    std::printf("manifold:       %s\n", yes(r.EdgeManifold() && r.VertexManifold()));
    std::printf("oriented:       %s\n", yes(r.Oriented()));
    std::printf("outward:        %s\n", yes(r.Closed() && r.Outward()));
    std::printf("degenerate:     %zu\n", r.degenerateCount);
    if (r.selfIntersectionsChecked) std::printf("self-intersect: %zu\n", r.selfIntersectionCount);
    std::printf("touching:       %zu coincident vertices\n", r.coincidentVertexCount);
    std::printf("valid:          %s\n",
                r.selfIntersectionsChecked ? yes(r.Valid()) : "not fully checked");
    exitCode = PrintSceneNetworks(model->networks, o->network);
  });
}

}  // namespace coons::app
