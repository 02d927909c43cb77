#include "coons/surfaces/subdivision_cage.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <unordered_map>

#include "coons/kernel/disjoint_sets.h"
#include "coons/kernel/format.h"
#include "subdivision_topology.h"

namespace coons::surfaces {

namespace {

using kernel::FormatNumber;
using kernel::FormatPoint;
using kernel::Vec3;

Error Invalid(std::string m) { return Error(ErrorCode::kInvalidArgument, std::move(m)); }
Error GeometryError(std::string m) { return Error(ErrorCode::kGeometry, std::move(m)); }

std::uint64_t EdgeKey(std::uint32_t a, std::uint32_t b) {
  if (a > b) std::swap(a, b);
  return (std::uint64_t{a} << 32) | b;
}
std::string EdgeName(std::uint32_t a, std::uint32_t b) {
  return "(" + std::to_string(std::min(a, b)) + ", " + std::to_string(std::max(a, b)) + ")";
}

std::string SharpnessProblem(double s) {
  if (!std::isfinite(s)) return "sharpness " + FormatNumber(s) + " is not finite";
  if (s < 0.0) return "sharpness " + FormatNumber(s) + " is negative";
  return "";
}

// Sizes, positions and the corners of each face on their own.
Status CheckFaces(const SubdivisionCage& cage, SubdivisionScheme scheme) {
  if (cage.positions.size() > kMaxCageVertices) {
    return Error(ErrorCode::kLimitExceeded, "the cage has " + std::to_string(cage.VertexCount()) +
                                                " vertices, over the limit " +
                                                std::to_string(kMaxCageVertices));
  }
  if (cage.faceVertices.size() > kMaxCageFaceCorners) {
    return Error(ErrorCode::kLimitExceeded,
                 "the cage has " + std::to_string(cage.faceVertices.size()) +
                     " face corners, over the limit " + std::to_string(kMaxCageFaceCorners));
  }
  if (cage.faceSizes.empty()) return Invalid("the cage has no faces");
  std::size_t total = 0;
  for (std::uint32_t n : cage.faceSizes) total += n;  // no overflow: sizes are 32-bit, few
  if (total != cage.faceVertices.size()) {
    return Invalid("the face sizes add up to " + std::to_string(total) + " corners but " +
                   "faceVertices holds " + std::to_string(cage.faceVertices.size()));
  }
  for (std::size_t v = 0; v < cage.positions.size(); ++v) {
    const Vec3& p = cage.positions[v];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
      return Invalid("vertex " + std::to_string(v) + ": position " + FormatPoint(p) +
                     " is not finite");
    }
  }
  // Where each vertex was last seen (face, corner): finds repeats in linear time.
  std::vector<std::pair<std::size_t, std::uint32_t>> seen(cage.VertexCount(), {SIZE_MAX, 0});
  std::size_t offset = 0;
  for (std::size_t f = 0; f < cage.faceSizes.size(); ++f) {
    const std::uint32_t n = cage.faceSizes[f];
    const std::string face = "face " + std::to_string(f);
    if (n < 3) return Invalid(face + " has " + std::to_string(n) + " corners: a face needs 3");
    if (n > kMaxFaceCorners) {
      return Error(ErrorCode::kLimitExceeded, face + " has " + std::to_string(n) +
                                                  " corners, over the limit " +
                                                  std::to_string(kMaxFaceCorners));
    }
    if (scheme == SubdivisionScheme::kLoop && n != 3) {
      return Invalid(face + " has " + std::to_string(n) +
                     " corners: the Loop scheme takes triangles only");
    }
    for (std::uint32_t i = 0; i < n; ++i) {
      const std::uint32_t v = cage.faceVertices[offset + i];
      if (v >= cage.positions.size()) {
        return Invalid(face + " corner " + std::to_string(i) + ": vertex " + std::to_string(v) +
                       " is out of range (" + std::to_string(cage.VertexCount()) + " vertices)");
      }
      if (seen[v].first == f) {
        return Invalid(face + " repeats vertex " + std::to_string(v) + " (corners " +
                       std::to_string(seen[v].second) + " and " + std::to_string(i) + ")");
      }
      seen[v] = {f, i};
    }
    offset += n;
  }
  std::vector<std::uint32_t> facesAt(cage.VertexCount(), 0);
  for (std::uint32_t v : cage.faceVertices) {
    if (++facesAt[v] > kMaxVertexFaces) {
      return Error(ErrorCode::kLimitExceeded, "vertex " + std::to_string(v) + " is in over " +
                                                  std::to_string(kMaxVertexFaces) + " faces");
    }
  }
  return {};
}

// Fans around each vertex: two corners at a vertex are in one fan when their faces share an
// edge at that vertex. More than one fan is a pinched (non-manifold) vertex, which OpenSubdiv
// would treat as a sharp non-manifold feature rather than a surface. `edgeCorners` holds the
// corners that start each edge in its faces (kNoCorner for none).
constexpr std::uint32_t kNoCorner = UINT32_MAX;

Status CheckFans(const SubdivisionCage& cage, const detail::CageTopology& topo,
                 const std::vector<std::array<std::uint32_t, 2>>& edgeCorners) {
  const std::size_t corners = cage.faceVertices.size();
  // The corner after `c` in its face.
  auto next = [&](std::uint32_t c, std::int32_t face) {
    const std::size_t begin = topo.faceOffsets[face], n = cage.faceSizes[face];
    return static_cast<std::uint32_t>(begin + (c - begin + 1) % n);
  };
  kernel::DisjointSets fans(corners);
  for (std::size_t e = 0; e < edgeCorners.size(); ++e) {
    const auto [c0, c1] = edgeCorners[e];
    if (c1 == kNoCorner) continue;
    // c0 runs a -> b in its face, c1 runs b -> a in the other: at a, c0 joins the corner after
    // c1; at b, c1 joins the corner after c0.
    fans.Join(c0, next(c1, topo.edgeFaces[e][1]));
    fans.Join(c1, next(c0, topo.edgeFaces[e][0]));
  }
  std::vector<std::uint32_t> fanCount(cage.VertexCount(), 0);
  for (std::uint32_t c = 0; c < corners; ++c) {
    if (fans.Find(c) == c) ++fanCount[cage.faceVertices[c]];  // one root per fan
  }
  for (std::size_t v = 0; v < cage.VertexCount(); ++v) {
    if (fanCount[v] > 1) {
      return GeometryError("vertex " + std::to_string(v) + ": its faces form " +
                           std::to_string(fanCount[v]) +
                           " fans (a pinched vertex): the cage is not 2-manifold");
    }
  }
  return {};
}

Status CheckSharpness(const SubdivisionCage& cage,
                      const std::unordered_map<std::uint64_t, std::uint32_t>& edgeIds,
                      std::size_t edgeCount) {
  std::vector<std::int64_t> edgeGiven(edgeCount, -1);
  for (std::size_t k = 0; k < cage.sharpEdges.size(); ++k) {
    const EdgeSharpness& e = cage.sharpEdges[k];
    const std::string name = "sharp edge " + std::to_string(k) + " " + EdgeName(e.a, e.b);
    auto it = edgeIds.find(EdgeKey(e.a, e.b));
    if (e.a == e.b || it == edgeIds.end()) return Invalid(name + ": not an edge of the cage");
    if (edgeGiven[it->second] >= 0) {
      return Invalid(name + ": the edge is already sharp edge " +
                     std::to_string(edgeGiven[it->second]));
    }
    edgeGiven[it->second] = static_cast<std::int64_t>(k);
    if (std::string p = SharpnessProblem(e.sharpness); !p.empty()) return Invalid(name + ": " + p);
  }
  std::vector<std::int64_t> vertexGiven(cage.VertexCount(), -1);
  for (std::size_t k = 0; k < cage.sharpVertices.size(); ++k) {
    const VertexSharpness& s = cage.sharpVertices[k];
    const std::string name =
        "sharp vertex " + std::to_string(k) + " (vertex " + std::to_string(s.vertex) + ")";
    if (s.vertex >= cage.VertexCount()) {
      return Invalid(name + ": out of range (" + std::to_string(cage.VertexCount()) + " vertices)");
    }
    if (vertexGiven[s.vertex] >= 0) {
      return Invalid(name + ": the vertex is already sharp vertex " +
                     std::to_string(vertexGiven[s.vertex]));
    }
    vertexGiven[s.vertex] = static_cast<std::int64_t>(k);
    if (std::string p = SharpnessProblem(s.sharpness); !p.empty()) return Invalid(name + ": " + p);
  }
  return {};
}

std::string FaceList(const std::vector<std::size_t>& faces) {
  std::string s;
  for (std::size_t i = 0; i < faces.size(); ++i) s += (i ? ", " : "") + std::to_string(faces[i]);
  return s;
}

}  // namespace

const char* ToString(SubdivisionScheme scheme) {
  return scheme == SubdivisionScheme::kLoop ? "loop" : "catmull_clark";
}

void SubdivisionCage::AddFace(std::span<const std::uint32_t> corners) {
  faceSizes.push_back(static_cast<std::uint32_t>(corners.size()));
  faceVertices.insert(faceVertices.end(), corners.begin(), corners.end());
}

std::vector<std::size_t> SubdivisionCage::FaceOffsets() const {
  std::vector<std::size_t> offsets(faceSizes.size() + 1, 0);
  for (std::size_t f = 0; f < faceSizes.size(); ++f) offsets[f + 1] = offsets[f] + faceSizes[f];
  return offsets;
}

namespace detail {

Result<CageTopology> BuildCageTopology(const SubdivisionCage& cage, SubdivisionScheme scheme) {
  COONS_RETURN_IF_ERROR(CheckFaces(cage, scheme));
  CageTopology topo;
  topo.faceOffsets = cage.FaceOffsets();
  topo.cornerEdges.resize(cage.faceVertices.size());
  std::unordered_map<std::uint64_t, std::uint32_t> edgeIds;
  std::vector<std::array<std::uint32_t, 2>> edgeCorners;
  edgeIds.reserve(cage.faceVertices.size());
  for (std::size_t f = 0; f < cage.FaceCount(); ++f) {
    const std::size_t begin = topo.faceOffsets[f], n = cage.faceSizes[f];
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint32_t a = cage.faceVertices[begin + i];
      const std::uint32_t b = cage.faceVertices[begin + (i + 1) % n];
      auto [it, added] =
          edgeIds.try_emplace(EdgeKey(a, b), static_cast<std::uint32_t>(topo.edges.size()));
      if (added) {
        topo.edges.push_back({std::min(a, b), std::max(a, b)});
        topo.edgeFaces.push_back({static_cast<std::int32_t>(f), -1});
        edgeCorners.push_back({static_cast<std::uint32_t>(begin + i), kNoCorner});
      } else {
        std::array<std::int32_t, 2>& faces = topo.edgeFaces[it->second];
        if (faces[1] >= 0) {
          // Name every face on the edge.
          std::vector<std::size_t> on = {static_cast<std::size_t>(faces[0]),
                                         static_cast<std::size_t>(faces[1])};
          for (std::size_t g = f; g < cage.FaceCount(); ++g) {
            const std::size_t gb = topo.faceOffsets[g], gn = cage.faceSizes[g];
            for (std::size_t j = 0; j < gn; ++j) {
              if (EdgeKey(cage.faceVertices[gb + j], cage.faceVertices[gb + (j + 1) % gn]) ==
                  EdgeKey(a, b)) {
                on.push_back(g);
                break;
              }
            }
          }
          return GeometryError("edge " + EdgeName(a, b) + " is in " + std::to_string(on.size()) +
                               " faces (" + FaceList(on) + "): the cage is not 2-manifold");
        }
        const std::uint32_t first = edgeCorners[it->second][0];
        if (cage.faceVertices[first] == a) {
          return GeometryError("edge " + EdgeName(a, b) + " runs the same way (" +
                               std::to_string(a) + " -> " + std::to_string(b) + ") in faces " +
                               std::to_string(faces[0]) + " and " + std::to_string(f) +
                               ": the faces are not consistently oriented");
        }
        faces[1] = static_cast<std::int32_t>(f);
        edgeCorners[it->second][1] = static_cast<std::uint32_t>(begin + i);
      }
      topo.cornerEdges[begin + i] = it->second;
    }
  }
  COONS_RETURN_IF_ERROR(CheckFans(cage, topo, edgeCorners));
  COONS_RETURN_IF_ERROR(CheckSharpness(cage, edgeIds, topo.edges.size()));
  return topo;
}

}  // namespace detail

Status ValidateCage(const SubdivisionCage& cage, SubdivisionScheme scheme) {
  auto topo = detail::BuildCageTopology(cage, scheme);
  if (!topo) return std::move(topo).error();
  return {};
}

kernel::Mesh TriangulateCage(const SubdivisionCage& cage) {
  kernel::Mesh mesh;
  mesh.positions = cage.positions;
  std::size_t offset = 0;
  for (std::uint32_t n : cage.faceSizes) {
    const std::uint32_t* c = cage.faceVertices.data() + offset;
    if (n == 4) {
      const auto& p = cage.positions;
      const double d02 = glm::distance(p[c[0]], p[c[2]]);
      const double d13 = glm::distance(p[c[1]], p[c[3]]);
      if (d13 < d02) {
        mesh.triangles.push_back({c[0], c[1], c[3]});
        mesh.triangles.push_back({c[1], c[2], c[3]});
      } else {
        mesh.triangles.push_back({c[0], c[1], c[2]});
        mesh.triangles.push_back({c[0], c[2], c[3]});
      }
    } else {
      for (std::uint32_t i = 1; i + 1 < n; ++i) mesh.triangles.push_back({c[0], c[i], c[i + 1]});
    }
    offset += n;
  }
  return mesh;
}

}  // namespace coons::surfaces
