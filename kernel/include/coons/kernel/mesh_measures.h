#pragma once
// Measures of triangle meshes: volume, area, bounds, components, Euler characteristic, genus.

#include <cstddef>
#include <vector>

#include "coons/kernel/mesh.h"

namespace coons::kernel {

/// Signed enclosed volume by the divergence theorem (positive for an outward closed mesh).
/// Meaningful only for closed meshes. Summed with compensated arithmetic about the bbox
/// centre, so that translation far from the origin does not cost precision.
double SignedVolume(const Mesh& mesh);
/// Total triangle area.
double SurfaceArea(const Mesh& mesh);
/// Bounding box of the vertices referenced by triangles.
AABB Bounds(const Mesh& mesh);

/// Connected components by shared vertices. Returns the component index of each triangle
/// (0..count-1, numbered in order of first triangle) and sets `count`.
std::vector<std::uint32_t> ComponentLabels(const Mesh& mesh, std::size_t* count);
/// Number of connected components (triangles sharing a vertex are connected).
std::size_t ConnectedComponents(const Mesh& mesh);
/// Splits a mesh into its connected components (vertices renumbered, source ids kept).
std::vector<Mesh> SplitComponents(const Mesh& mesh);

/// V - E + F over referenced vertices, undirected edges and triangles.
long EulerCharacteristic(const Mesh& mesh);
/// Total genus of a closed orientable mesh: sum over components of (2 - chi_i) / 2, i.e.
/// (2C - chi) / 2. Meaningless (but computed) for open meshes.
long Genus(const Mesh& mesh);

/// All measures at once.
struct MeshMeasures {
  std::size_t vertices = 0;
  std::size_t triangles = 0;
  double volume = 0.0;
  double area = 0.0;
  AABB bounds;
  std::size_t components = 0;
  long euler = 0;
  long genus = 0;
};
MeshMeasures Measure(const Mesh& mesh);

}  // namespace coons::kernel
