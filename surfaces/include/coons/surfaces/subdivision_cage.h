#pragma once
// SubdivisionCage: the control mesh of a subdivision surface. Faces of any size (triangles,
// quads, n-gons) over shared vertex positions, with sharp edges (creases) and sharp vertices
// (corners). A plain value: fill it, then check it with ValidateCage (SubdivisionSurface::Create
// does).

#include <cstdint>
#include <initializer_list>
#include <span>
#include <string>
#include <vector>

#include "coons/kernel/math.h"
#include "coons/kernel/mesh.h"
#include "coons/kernel/result.h"

namespace coons::surfaces {

/// Subdivision rules.
enum class SubdivisionScheme : std::uint8_t {
  kCatmullClark,  ///< Faces of any size; refined faces are quads.
  kLoop,          ///< Triangles only; refined faces are triangles.
};

/// "catmull_clark", "loop".
const char* ToString(SubdivisionScheme scheme);

/// Sharpness at or above this is infinitely sharp (the edge or vertex stays sharp at every
/// level). Below it, a sharpness s keeps the sharp rule for about s levels, then blends to smooth.
inline constexpr double kInfiniteSharpness = 10.0;

/// A sharp edge: the cage edge between vertices a and b (either order).
struct EdgeSharpness {
  std::uint32_t a = 0;
  std::uint32_t b = 0;
  double sharpness = kInfiniteSharpness;  ///< Finite, >= 0 (0: smooth).
  bool operator==(const EdgeSharpness&) const = default;
};

/// A sharp vertex (a corner of the limit surface when infinitely sharp).
struct VertexSharpness {
  std::uint32_t vertex = 0;
  double sharpness = kInfiniteSharpness;  ///< Finite, >= 0 (0: smooth).
  bool operator==(const VertexSharpness&) const = default;
};

/// A control mesh. Face f has faceSizes[f] corners, stored one face after the other in
/// faceVertices; each corner is an index into positions. Corners run counter-clockwise seen from
/// outside (the refined meshes and limit tessellations keep that orientation).
struct SubdivisionCage {
  std::vector<kernel::Vec3> positions;
  std::vector<std::uint32_t> faceSizes;
  std::vector<std::uint32_t> faceVertices;
  std::vector<EdgeSharpness> sharpEdges;
  std::vector<VertexSharpness> sharpVertices;

  std::size_t VertexCount() const { return positions.size(); }
  std::size_t FaceCount() const { return faceSizes.size(); }
  /// Appends a face with these corners (no checks: ValidateCage does them).
  void AddFace(std::span<const std::uint32_t> corners);
  void AddFace(std::initializer_list<std::uint32_t> corners) {
    AddFace(std::span<const std::uint32_t>(corners.begin(), corners.size()));
  }
  /// Offsets of each face's first corner in faceVertices (FaceCount() + 1 entries, the last is
  /// the total). Precondition: the face sizes add up to at most faceVertices.size().
  std::vector<std::size_t> FaceOffsets() const;
};

/// Size limits of a cage (kLimitExceeded above them). OpenSubdiv takes faces of at most
/// kMaxFaceCorners corners and vertices in at most kMaxVertexFaces faces.
inline constexpr std::size_t kMaxCageVertices = std::size_t{1} << 24;
inline constexpr std::size_t kMaxCageFaceCorners = std::size_t{1} << 24;
inline constexpr std::uint32_t kMaxFaceCorners = 65535;
inline constexpr std::uint32_t kMaxVertexFaces = 65534;

/// Checks that `cage` is a 2-manifold control mesh `scheme` can subdivide. The first violation
/// found is returned (totals, then face by face, then vertex valences, edges, fans and
/// sharpness):
///  - kLimitExceeded: more than kMaxCageVertices positions or kMaxCageFaceCorners corners, a
///    face of more than kMaxFaceCorners corners, a vertex in more than kMaxVertexFaces faces;
///  - kInvalidArgument: no faces; face sizes that do not add up to faceVertices.size(); a
///    position that is not finite ("vertex 5: position (nan, 0, 1) is not finite"); a face with
///    fewer than 3 corners; a corner index out of range ("face 2 corner 1: vertex 12 is out of
///    range (8 vertices)"); a face that repeats a vertex ("face 4 repeats vertex 7 (corners 0
///    and 2)"); a Loop face that is not a triangle ("face 3 has 4 corners: the Loop scheme takes
///    triangles only"); a sharp edge that is not a cage edge, given twice, or with a sharpness
///    that is negative or not finite ("sharp edge 2 (3, 9): not an edge of the cage"); a sharp
///    vertex out of range, given twice or with a bad sharpness;
///  - kGeometry: an edge in more than two faces ("edge (3, 5) is in 3 faces (0, 2, 7): the cage
///    is not 2-manifold"); an edge traversed in the same direction by two faces ("edge (3, 5)
///    runs the same way in faces 0 and 2: the faces are not consistently oriented"); a vertex
///    whose faces form more than one fan ("vertex 4: its faces form 2 fans (a pinched vertex):
///    the cage is not 2-manifold").
/// Vertices in no face are allowed (they take no part in the surface).
Status ValidateCage(const SubdivisionCage& cage, SubdivisionScheme scheme);

/// The cage's faces as triangles over the same positions: triangles as they are, quads split
/// along their shorter diagonal (the 0-2 diagonal on a tie), larger faces as fans from their
/// first corner. Orientation is kept. Precondition: the cage passes ValidateCage (for either
/// scheme).
kernel::Mesh TriangulateCage(const SubdivisionCage& cage);

}  // namespace coons::surfaces
