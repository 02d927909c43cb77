#pragma once
// Voxelization of a closed mesh into an octree of full / empty / partial cells, and export of
// the solid voxels as a blocky closed 2-manifold mesh.

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "coons/kernel/aabb.h"
#include "coons/kernel/math.h"
#include "coons/kernel/mesh.h"
#include "coons/kernel/octree.h"
#include "coons/kernel/result.h"

namespace coons::kernel {

/// Largest accepted resolution along the longest axis (the padded octree cube then holds at
/// most 512^3 voxels).
inline constexpr int kMaxVoxelResolution = 512;

/// Class of a voxel or of an octree cell.
enum class VoxelState : std::uint8_t {
  kEmpty = 0,    ///< Entirely outside the solid.
  kPartial = 1,  ///< The surface crosses the cell's interior (only single voxels are partial).
  kFull = 2,     ///< Entirely inside the solid.
};

/// "empty", "partial" or "full".
const char* ToString(VoxelState state);

/// How many voxels (or octree leaf cells) of each class.
struct VoxelCounts {
  std::size_t full = 0;
  std::size_t empty = 0;
  std::size_t partial = 0;
  std::size_t Total() const { return full + empty + partial; }
  bool operator==(const VoxelCounts&) const = default;
};

/// A node of the voxel octree. The root covers a cube of 2^levels voxels whose minimum corner
/// is voxel (0,0,0); children split it in eight (child c has offset bit k of c along axis k).
/// Leaves are uniform: full or empty regions of any size, or single partial voxels. Parts of
/// the cube beyond the grid's dims are empty.
struct VoxelOctreeNode {
  std::array<int, 3> origin{0, 0, 0};     ///< Minimum voxel index covered.
  int size = 1;                           ///< Edge length in voxels (a power of two).
  VoxelState state = VoxelState::kEmpty;  ///< Meaningful for leaves only.
  std::int32_t firstChild = -1;           ///< Eight consecutive children, or -1 for a leaf.
  bool Leaf() const { return firstChild < 0; }
};

/// A regular grid of voxels with their classes, stored densely and as an octree.
/// Voxel (i, j, k) spans origin + cellSize * [i, i+1] x [j, j+1] x [k, k+1].
class VoxelGrid {
 public:
  /// Builds a grid from explicit states (x fastest: index i + nx * (j + ny * k)).
  /// Errors (kInvalidArgument): a dim < 1 or > kMaxVoxelResolution; cellSize not finite or
  /// <= 0; origin not finite; states.size() != nx * ny * nz.
  static Result<VoxelGrid> FromStates(const Vec3& origin, double cellSize,
                                      const std::array<int, 3>& dims,
                                      std::vector<VoxelState> states);

  const Vec3& Origin() const { return origin_; }
  double CellSize() const { return cellSize_; }
  const std::array<int, 3>& Dims() const { return dims_; }
  std::size_t VoxelCount() const { return states_.size(); }
  /// State of voxel (i, j, k); kEmpty outside the grid.
  VoxelState At(int i, int j, int k) const;
  /// Box of voxel (i, j, k) (indices need not be inside the grid).
  AABB CellBox(int i, int j, int k) const;
  /// Box of the whole grid.
  AABB Box() const;

  /// Voxels of each class (over the nx * ny * nz grid voxels).
  const VoxelCounts& Counts() const { return counts_; }
  /// Octree leaf cells of each class, over the leaves that overlap the grid.
  const VoxelCounts& CellCounts() const { return cellCounts_; }
  /// The octree; Nodes()[0] is the root.
  const std::vector<VoxelOctreeNode>& Nodes() const { return nodes_; }
  /// The root cube has 2^Levels() voxels along each edge.
  int Levels() const { return levels_; }

  /// Total volume of the full voxels, plus that of the partial ones if `includePartial`.
  double Volume(bool includePartial) const;

 private:
  VoxelGrid() = default;
  void BuildOctree();

  Vec3 origin_{0.0};
  double cellSize_ = 1.0;
  std::array<int, 3> dims_{0, 0, 0};
  std::vector<VoxelState> states_;
  VoxelCounts counts_;
  VoxelCounts cellCounts_;
  std::vector<VoxelOctreeNode> nodes_;
  int levels_ = 0;
};

/// Options of Voxelize.
struct VoxelizeOptions {
  /// Number of voxels along the longest axis of the mesh's bounding box, 1..kMaxVoxelResolution.
  /// The cell size is longest extent / resolution; the other axes get ceil(extent / cell)
  /// voxels (at least 1). The grid's minimum corner is the bounding box's minimum corner.
  int resolution = 64;
  /// How uniform cells are classified (one query at the cell centre, which is never on the
  /// surface): ray parity or winding number (the octree's two tests; they agree on closed
  /// meshes).
  enum class InsideTest { kParity, kWinding };
  InsideTest insideTest = InsideTest::kParity;
  /// Reject meshes that are not closed: some edge is not used as often in one direction as in
  /// the other (point-in-solid is meaningless then). Solids touching along an edge pass.
  /// Turn off only for meshes known to be closed up to duplicated vertices.
  bool requireClosed = true;
  /// Acceleration structure for the inside tests.
  OctreeOptions octree;
};

/// Voxelizes a closed mesh. A voxel is partial when some triangle meets its interior (the box
/// shrunk by 1e-9 cell sizes, so a face lying in a grid plane does not make its neighbours
/// partial: a mesh aligned with the grid gives only full and empty voxels); otherwise it is
/// full or empty by the inside test at its centre. Works top-down on the octree cube:
/// triangles are filtered per cell by a separating-axis test (double precision), and a cell no
/// triangle meets is classified with a single point query.
/// Errors: kInvalidArgument for an empty mesh, a non-finite coordinate (names vertex and
/// value), bad indices, resolution outside 1..kMaxVoxelResolution (names the value), a mesh
/// whose bounding box has zero extent; kGeometry for an open mesh when requireClosed (names
/// the number of unmatched edges and the first one).
Result<VoxelGrid> Voxelize(const Mesh& mesh, const VoxelizeOptions& options = {});

/// Options of VoxelsToMesh.
struct VoxelMeshOptions {
  /// Export full and partial voxels (true) or only the full ones (false).
  bool includePartial = true;
  /// Where the solid touches itself only along a voxel edge or at a corner, the surface is
  /// made 2-manifold by giving each sheet its own copy of the shared vertices (and, if both
  /// ends of such an edge are shared, its own edge midpoint). The copies are moved by this
  /// many cell sizes towards their own voxels so that the sheets do not touch (a touching
  /// pair would count as a self-intersection). Range [0, 0.1]; 0 keeps them coincident
  /// (topologically valid, but geometrically touching).
  double splitOffset = 1e-3;
};

/// The boundary of the solid voxels as a closed, oriented, outward, 2-manifold triangle mesh:
/// one unit square per face between a solid and a non-solid (or out-of-grid) voxel, split
/// into two triangles (or fanned around its centre when a split midpoint was inserted on one
/// of its edges), with vertices shared between faces of the same sheet. Without edge or
/// corner contacts the vertices lie exactly on grid points and the enclosed volume equals the
/// solid voxel volume exactly; each contact moves a few vertices by splitOffset. An empty
/// selection gives an empty mesh.
/// Errors: kInvalidArgument if splitOffset is outside [0, 0.1] or not finite.
Result<Mesh> VoxelsToMesh(const VoxelGrid& grid, const VoxelMeshOptions& options = {});

/// Does the closed triangle (a, b, c) meet the closed box? Separating-axis test (13 axes).
bool TriangleOverlapsBox(const Vec3& a, const Vec3& b, const Vec3& c, const AABB& box);

}  // namespace coons::kernel
