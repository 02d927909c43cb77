#include <utility>

#include "network_tessellator.h"

// The patches' triangles joined into one mesh, with patch ids, corner parameters and the
// requested orientation.
namespace coons::tessellate::detail {

using kernel::Vec2;
using kernel::Vec3;

namespace {

// Which patches to flip so that every shared edge agrees in orientation (relative to the first
// patch of each connected part), and each patch's part. Returns the number of parts.
int PatchParity(const surfaces::PatchNetwork& net, std::vector<char>& flip,
                std::vector<int>& part) {
  const std::size_t n = net.Patches().size();
  flip.assign(n, 0);
  part.assign(n, -1);
  std::vector<char> seen(n, 0);
  std::vector<std::vector<std::pair<int, bool>>> adj(n);
  for (const auto& s : net.SharedEdges()) {
    adj[s.a.patch].push_back({s.b.patch, !s.consistentOrientation});
    adj[s.b.patch].push_back({s.a.patch, !s.consistentOrientation});
  }
  int parts = 0;
  for (std::size_t root = 0; root < n; ++root) {
    if (seen[root]) continue;
    std::vector<int> stack{static_cast<int>(root)};
    seen[root] = 1;
    while (!stack.empty()) {
      const int p = stack.back();
      stack.pop_back();
      part[p] = parts;
      for (auto [q, differ] : adj[p])
        if (!seen[q]) {
          seen[q] = 1;
          flip[q] = static_cast<char>(flip[p] ^ (differ ? 1 : 0));
          stack.push_back(q);
        }
    }
    ++parts;
  }
  return parts;
}

// Turns each part whose signed volume about its own centre is negative.
void TurnPartsOutward(int parts, const std::vector<int>& triPart, SurfaceMesh& out) {
  kernel::Mesh& mesh = out.mesh;
  std::vector<Vec3> centre(parts, Vec3(0.0));
  std::vector<double> count(parts, 0.0), volume(parts, 0.0);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (std::uint32_t v : mesh.triangles[t]) {
      centre[triPart[t]] += mesh.positions[v];
      count[triPart[t]] += 1.0;
    }
  for (int k = 0; k < parts; ++k)
    if (count[k] > 0) centre[k] /= count[k];
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const Vec3 c = centre[triPart[t]];
    const auto& tri = mesh.triangles[t];
    volume[triPart[t]] +=
        glm::dot(mesh.positions[tri[0]] - c,
                 glm::cross(mesh.positions[tri[1]] - c, mesh.positions[tri[2]] - c));
  }
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    if (volume[triPart[t]] < 0.0) {
      std::swap(mesh.triangles[t][1], mesh.triangles[t][2]);
      std::swap(out.cornerUV[t][1], out.cornerUV[t][2]);
    }
}

}  // namespace

SurfaceMesh NetworkTessellator::Assemble(MeshOrientation orientation) const {
  const std::size_t n = pieces_.size();
  std::vector<char> flip;
  std::vector<int> part;
  const int parts = PatchParity(net_, flip, part);
  if (orientation == MeshOrientation::kParametric) std::fill(flip.begin(), flip.end(), 0);

  SurfaceMesh out;
  kernel::Mesh& mesh = out.mesh;
  mesh.positions = positions_;
  std::vector<std::uint32_t> offset(n);
  for (std::size_t p = 0; p < n; ++p) {
    offset[p] = static_cast<std::uint32_t>(mesh.positions.size());
    mesh.positions.insert(mesh.positions.end(), pieces_[p].inner.begin(), pieces_[p].inner.end());
  }
  std::vector<int> triPart;
  for (std::size_t p = 0; p < n; ++p) {
    const PatchEvaluator& ev = evals_[p];
    for (std::size_t t = 0; t < pieces_[p].triangles.size(); ++t) {
      kernel::Triangle tri = pieces_[p].triangles[t];
      for (auto& v : tri) v = (v & kLocalVertex) ? offset[p] + (v & ~kLocalVertex) : v;
      std::array<Vec2, 3> uv;
      for (int k = 0; k < 3; ++k) {
        const Vec2 st = pieces_[p].st[t][k];
        uv[k] = Vec2(ev.U(st.x), ev.V(st.y));
      }
      if (flip[p]) {
        std::swap(tri[1], tri[2]);
        std::swap(uv[1], uv[2]);
      }
      mesh.triangles.push_back(tri);
      out.patchIds.push_back(static_cast<std::uint32_t>(p));
      out.cornerUV.push_back(uv);
      triPart.push_back(part[p]);
    }
  }
  if (orientation == MeshOrientation::kOutward) TurnPartsOutward(parts, triPart, out);
  out.refinementRounds = rounds_;
  out.converged = converged_;
  return out;
}

}  // namespace coons::tessellate::detail
