#include "coons/render/normals.h"

#include <cmath>

namespace coons::render {

NormalMesh ComputeCreaseNormals(const kernel::Mesh& mesh, double creaseAngleDegrees) {
  using kernel::Vec3;
  const std::size_t nt = mesh.triangles.size(), nv = mesh.positions.size();
  std::vector<Vec3> faceN(nt);
  std::vector<std::array<double, 3>> cornerAngle(nt);
  for (std::size_t t = 0; t < nt; ++t) {
    const auto& tri = mesh.triangles[t];
    const Vec3 p[3] = {mesh.positions[tri[0]], mesh.positions[tri[1]], mesh.positions[tri[2]]};
    const Vec3 c = glm::cross(p[1] - p[0], p[2] - p[0]);
    const double len = glm::length(c);
    faceN[t] = len > 0.0 ? c / len : Vec3(0.0);
    for (int k = 0; k < 3; ++k) {
      const Vec3 e1 = p[(k + 1) % 3] - p[k], e2 = p[(k + 2) % 3] - p[k];
      const double l1 = glm::length(e1), l2 = glm::length(e2);
      cornerAngle[t][k] = (len > 0.0 && l1 > 0.0 && l2 > 0.0)
                              ? std::acos(std::clamp(glm::dot(e1, e2) / (l1 * l2), -1.0, 1.0))
                              : 0.0;
    }
  }
  // Triangles around each vertex (CSR).
  std::vector<std::uint32_t> start(nv + 1, 0), around(nt * 3);
  for (const auto& tri : mesh.triangles)
    for (auto v : tri) ++start[v + 1];
  for (std::size_t v = 0; v < nv; ++v) start[v + 1] += start[v];
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  for (std::size_t t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k)
      around[fill[mesh.triangles[t][k]]++] = static_cast<std::uint32_t>(t);

  const double cosCrease =
      std::cos(std::clamp(creaseAngleDegrees, 0.0, 180.0) * kernel::kPi / 180.0);
  NormalMesh out;
  out.triangles.resize(nt);
  // Per input vertex, the output vertices created so far (normal -> index); usually one.
  std::vector<std::uint32_t> firstOut(nv, UINT32_MAX);
  std::vector<std::uint32_t> nextOut;
  for (std::size_t t = 0; t < nt; ++t) {
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t v = mesh.triangles[t][k];
      Vec3 sum(0.0);
      for (std::uint32_t i = start[v]; i < start[v + 1]; ++i) {
        const std::uint32_t f = around[i];
        if (f != t && glm::dot(faceN[f], faceN[t]) < cosCrease - 1e-12) continue;
        int corner = mesh.triangles[f][0] == v ? 0 : (mesh.triangles[f][1] == v ? 1 : 2);
        sum += cornerAngle[f][corner] * faceN[f];
      }
      const double len = glm::length(sum);
      const Vec3 n = len > 0.0 ? sum / len : faceN[t];
      std::uint32_t found = UINT32_MAX;
      for (std::uint32_t o = firstOut[v]; o != UINT32_MAX; o = nextOut[o]) {
        if (out.normals[o] == n) {
          found = o;
          break;
        }
      }
      if (found == UINT32_MAX) {
        found = static_cast<std::uint32_t>(out.positions.size());
        out.positions.push_back(mesh.positions[v]);
        out.normals.push_back(n);
        out.sourceVertex.push_back(v);
        nextOut.push_back(firstOut[v]);
        firstOut[v] = found;
      }
      out.triangles[t][k] = found;
    }
  }
  return out;
}

}  // namespace coons::render
