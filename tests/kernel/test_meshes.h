#pragma once
// Small hand-built meshes for kernel tests.

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "coons/kernel/mesh.h"

namespace coons::test {

/// Axis-aligned box [lo, hi], 8 vertices, 12 outward triangles.
inline kernel::Mesh Box(kernel::Vec3 lo = kernel::Vec3(0.0), kernel::Vec3 hi = kernel::Vec3(1.0)) {
  kernel::Mesh m;
  for (int i = 0; i < 8; ++i)
    m.positions.emplace_back((i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z);
  const std::uint32_t q[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                 {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : q) {
    m.triangles.push_back({f[0], f[1], f[2]});
    m.triangles.push_back({f[0], f[2], f[3]});
  }
  return m;
}

/// Regular tetrahedron-like solid with outward faces.
inline kernel::Mesh Tetra() {
  kernel::Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  m.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  return m;
}

/// A square torus (genus 1): a 3x3 ring of unit cells with the middle one missing, built as
/// the boundary of the cells with shared vertices.
inline kernel::Mesh SquareTorus() {
  kernel::Mesh m;
  // Vertex grid 4x4 in x,y at two heights.
  auto vid = [](int x, int y, int z) { return static_cast<std::uint32_t>(z * 16 + y * 4 + x); };
  for (int z = 0; z < 2; ++z)
    for (int y = 0; y < 4; ++y)
      for (int x = 0; x < 4; ++x) m.positions.emplace_back(x, y, z);
  auto quad = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
    m.triangles.push_back({a, b, c});
    m.triangles.push_back({a, c, d});
  };
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 3; ++x) {
      if (x == 1 && y == 1) continue;
      quad(vid(x, y, 1), vid(x + 1, y, 1), vid(x + 1, y + 1, 1), vid(x, y + 1, 1));  // top +z
      quad(vid(x, y, 0), vid(x, y + 1, 0), vid(x + 1, y + 1, 0), vid(x + 1, y, 0));  // bottom
    }
  // Outer walls and the inner hole's walls.
  for (int i = 0; i < 3; ++i) {
    quad(vid(i, 0, 0), vid(i + 1, 0, 0), vid(i + 1, 0, 1), vid(i, 0, 1));  // y=0, -y
    quad(vid(i + 1, 3, 0), vid(i, 3, 0), vid(i, 3, 1), vid(i + 1, 3, 1));  // y=3, +y
    quad(vid(0, i + 1, 0), vid(0, i, 0), vid(0, i, 1), vid(0, i + 1, 1));  // x=0, -x
    quad(vid(3, i, 0), vid(3, i + 1, 0), vid(3, i + 1, 1), vid(3, i, 1));  // x=3, +x
  }
  // Hole walls face into the hole (toward its centre).
  quad(vid(1, 1, 0), vid(1, 1, 1), vid(2, 1, 1), vid(2, 1, 0));  // y=1 wall, normal +y
  quad(vid(2, 2, 0), vid(2, 2, 1), vid(1, 2, 1), vid(1, 2, 0));  // y=2 wall, normal -y
  quad(vid(1, 2, 0), vid(1, 2, 1), vid(1, 1, 1), vid(1, 1, 0));  // x=1 wall, normal +x
  quad(vid(2, 1, 0), vid(2, 1, 1), vid(2, 2, 1), vid(2, 2, 0));  // x=2 wall, normal -x
  return m;
}

/// UV sphere with pole vertices: `stacks` bands and `slices` segments, outward.
inline kernel::Mesh PoleSphere(double r, int slices, int stacks,
                               const kernel::Vec3& c = kernel::Vec3(0)) {
  using kernel::kPi;
  kernel::Mesh m;
  m.positions.push_back(c + kernel::Vec3(0, 0, r));
  for (int i = 1; i < stacks; ++i) {
    double th = kPi * i / stacks;
    for (int j = 0; j < slices; ++j) {
      double ph = 2 * kPi * j / slices;
      m.positions.push_back(c + kernel::Vec3(r * std::sin(th) * std::cos(ph),
                                             r * std::sin(th) * std::sin(ph), r * std::cos(th)));
    }
  }
  m.positions.push_back(c + kernel::Vec3(0, 0, -r));
  const auto south = static_cast<std::uint32_t>(m.positions.size() - 1);
  auto ring = [&](int i, int j) {
    return static_cast<std::uint32_t>(1 + (i - 1) * slices + (j % slices));
  };
  for (int j = 0; j < slices; ++j) m.triangles.push_back({0, ring(1, j), ring(1, j + 1)});
  for (int i = 1; i < stacks - 1; ++i)
    for (int j = 0; j < slices; ++j) {
      m.triangles.push_back({ring(i, j), ring(i + 1, j), ring(i + 1, j + 1)});
      m.triangles.push_back({ring(i, j), ring(i + 1, j + 1), ring(i, j + 1)});
    }
  for (int j = 0; j < slices; ++j)
    m.triangles.push_back({ring(stacks - 1, j), south, ring(stacks - 1, j + 1)});
  return m;
}

/// Torus around z with major radius R, tube radius r, nu x nv vertex grid, outward.
inline kernel::Mesh TorusGrid(double R, double r, int nu, int nv) {
  using kernel::kPi;
  kernel::Mesh m;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      double u = 2 * kPi * i / nu, v = 2 * kPi * j / nv;
      m.positions.push_back({(R + r * std::cos(v)) * std::cos(u),
                             (R + r * std::cos(v)) * std::sin(u), r * std::sin(v)});
    }
  auto id = [&](int i, int j) { return static_cast<std::uint32_t>((i % nu) * nv + (j % nv)); };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return m;
}

/// The "v" and "f" records of an OBJ file (kernel tests cannot use io); polygons fanned.
inline kernel::Mesh ReadSimpleObj(const std::string& path) {
  kernel::Mesh m;
  std::ifstream f(path);
  std::string line;
  while (std::getline(f, line)) {
    std::istringstream ss(line);
    std::string tag;
    ss >> tag;
    if (tag == "v") {
      kernel::Vec3 p;
      ss >> p.x >> p.y >> p.z;
      m.positions.push_back(p);
    } else if (tag == "f") {
      std::vector<std::uint32_t> ids;
      std::string w;
      while (ss >> w)
        ids.push_back(static_cast<std::uint32_t>(std::stoul(w.substr(0, w.find('/'))) - 1));
      for (std::size_t k = 1; k + 1 < ids.size(); ++k)
        m.triangles.push_back({ids[0], ids[k], ids[k + 1]});
    }
  }
  return m;
}

}  // namespace coons::test
