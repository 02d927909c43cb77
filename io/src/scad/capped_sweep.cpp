// The solid of a closed profile swept along an open path: the swept side tessellated, and
// each of its two end loops closed by a flat cap triangulated from the side's own boundary
// vertices. Caps made as spline patches (a ruled or fanned disc) put interior vertices
// within a chord's sagitta of the rim next to the patch's collapsed edge, where they poke
// through the side's wall; triangulating the boundary polygon has no interior vertices at all,
// and shares the rim bit for bit.
#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include "coons/kernel/mesh_measures.h"
#include "coons/tessellate/polygon_triangulation.h"
#include "coons/tessellate/surface_tessellation.h"
#include "surface_module_support.h"

namespace coons::io::scad {

namespace {

// The side's boundary as closed loops of vertex indices, each in the direction its own
// triangles traverse it. Errors when a vertex starts more than one boundary edge (the ends are
// not simple loops).
Result<std::vector<std::vector<std::uint32_t>>> BoundaryLoops(const kernel::Mesh& m) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (const kernel::Triangle& t : m.triangles)
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  std::map<std::uint32_t, std::uint32_t> next;
  for (const auto& [e, count] : directed) {
    if (directed.count({e.second, e.first})) continue;
    if (!next.emplace(e.first, e.second).second)
      return Error(ErrorCode::kGeometry, "the swept side's ends are not simple loops");
  }
  std::vector<std::vector<std::uint32_t>> loops;
  while (!next.empty()) {
    std::vector<std::uint32_t> loop;
    std::uint32_t v = next.begin()->first;
    while (true) {
      auto it = next.find(v);
      if (it == next.end()) break;
      loop.push_back(v);
      v = it->second;
      next.erase(it);
    }
    if (loop.empty() || v != loop.front())
      return Error(ErrorCode::kGeometry, "the swept side's ends are not closed loops");
    loops.push_back(std::move(loop));
  }
  return loops;
}

}  // namespace

Result<kernel::Mesh> CappedSweepMesh(const surfaces::PatchNetwork& side,
                                     const tessellate::SurfaceTolerance& tol) {
  tessellate::SurfaceTessellationOptions options;
  options.tolerance = tol;
  COONS_ASSIGN_OR_RETURN(tessellate::SurfaceMesh tess,
                         tessellate::TessellateNetwork(side, options));
  kernel::Mesh mesh = std::move(tess.mesh);
  COONS_ASSIGN_OR_RETURN(auto loops, BoundaryLoops(mesh));
  if (loops.size() != 2)
    return Error(ErrorCode::kGeometry,
                 "the swept side has " + std::to_string(loops.size()) + " open ends, not 2");
  for (std::vector<std::uint32_t>& loop : loops) {
    // The cap runs each rim edge the other way round.
    std::reverse(loop.begin(), loop.end());
    for (const kernel::Triangle& t : tessellate::TriangulatePolygon(mesh.positions, loop))
      mesh.triangles.push_back(t);
  }
  if (kernel::SignedVolume(mesh) < 0.0)
    for (kernel::Triangle& t : mesh.triangles) std::swap(t[1], t[2]);
  return mesh;
}

}  // namespace coons::io::scad
