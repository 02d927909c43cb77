#pragma once
// Helpers of the mesh format tests: scratch paths, sample meshes, and comparisons.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "coons/io/mesh_readers.h"
#include "coons/io/mesh_writers.h"
#include "coons/kernel/mesh.h"
#include "coons/kernel/mesh_measures.h"
#include "coons/tessellate/primitives.h"

namespace coons::io::test {

inline std::string Scratch(const std::string& name) {
  namespace fs = std::filesystem;
  fs::path dir = fs::temp_directory_path() / ("coons_format_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return (dir / name).string();
}

inline std::string PeerFile(const std::string& name) {
  return std::string(COONS_SOURCE_DIR) + "/tests/io/peer/" + name;
}

/// A closed sphere with coordinates that need all 17 digits, and two sources (upper and
/// lower half) so that materials are exercised.
inline kernel::Mesh TwoSourceSphere() {
  kernel::Mesh m = *tessellate::SphereMesh(tessellate::SphereSpec{1.0 / 3.0, {16, 12, 2}});
  m.sourceIds.resize(m.triangles.size());
  for (std::size_t t = 0; t < m.triangles.size(); ++t)
    m.sourceIds[t] = m.positions[m.triangles[t][0]].z > 0 ? 1 : 0;
  return m;
}

/// `v` rounded to float. Through a volatile: GCC 12 at -O2 was seen to fold the
/// double -> float -> double round trip of glm vector components away.
inline double RoundToFloat(double v) {
  volatile float f = static_cast<float>(v);
  return f;
}

/// The mesh with every coordinate rounded to float (what STL keeps).
inline kernel::Mesh ToFloat(kernel::Mesh m) {
  for (kernel::Vec3& p : m.positions)
    for (int k = 0; k < 3; ++k) p[k] = RoundToFloat(p[k]);
  return m;
}

/// The triangles as corner coordinates, in order.
inline std::vector<std::array<kernel::Vec3, 3>> Corners(const kernel::Mesh& m) {
  std::vector<std::array<kernel::Vec3, 3>> out;
  for (const kernel::Triangle& t : m.triangles)
    out.push_back({m.positions[t[0]], m.positions[t[1]], m.positions[t[2]]});
  return out;
}

}  // namespace coons::io::test
