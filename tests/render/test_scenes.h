#pragma once
// Small scenes shared by the render tests.

#include <memory>

#include "coons/kernel/mesh.h"
#include "coons/render/renderer.h"

namespace coons::render::testing {

/// An axis-aligned quad in the plane z = `z`, spanning [x0, x1] x [y0, y1], facing +Z
/// (or -Z when `down`).
inline kernel::Mesh Quad(double x0, double y0, double x1, double y1, double z, bool down = false) {
  kernel::Mesh m;
  m.positions = {{x0, y0, z}, {x1, y0, z}, {x1, y1, z}, {x0, y1, z}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  if (down) m.Flip();
  return m;
}

/// The unit cube [0, 1]^3 translated by `o` and scaled by `s`, outward winding.
inline kernel::Mesh Cube(const kernel::Vec3& o = {0, 0, 0}, double s = 1.0) {
  kernel::Mesh m;
  for (int i = 0; i < 8; ++i) {
    m.positions.push_back(o + s * kernel::Vec3(i & 1, (i >> 1) & 1, (i >> 2) & 1));
  }
  m.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                 {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return m;
}

/// A UV sphere of `slices` x `stacks` around `c`.
inline kernel::Mesh Sphere(const kernel::Vec3& c, double r, int slices, int stacks) {
  kernel::Mesh m;
  m.positions.push_back(c + kernel::Vec3(0, 0, -r));
  for (int i = 1; i < stacks; ++i) {
    const double phi = -kernel::kPi / 2 + kernel::kPi * i / stacks;
    for (int j = 0; j < slices; ++j) {
      const double th = 2 * kernel::kPi * j / slices;
      m.positions.push_back(c + r * kernel::Vec3(std::cos(phi) * std::cos(th),
                                                 std::cos(phi) * std::sin(th), std::sin(phi)));
    }
  }
  m.positions.push_back(c + kernel::Vec3(0, 0, r));
  const std::uint32_t top = static_cast<std::uint32_t>(m.positions.size() - 1);
  auto ring = [&](int i, int j) {
    return static_cast<std::uint32_t>(1 + (i - 1) * slices + (j % slices));
  };
  for (int j = 0; j < slices; ++j) m.triangles.push_back({0, ring(1, j + 1), ring(1, j)});
  for (int i = 1; i + 1 < stacks; ++i)
    for (int j = 0; j < slices; ++j) {
      m.triangles.push_back({ring(i, j), ring(i, j + 1), ring(i + 1, j + 1)});
      m.triangles.push_back({ring(i, j), ring(i + 1, j + 1), ring(i + 1, j)});
    }
  for (int j = 0; j < slices; ++j)
    m.triangles.push_back({top, ring(stacks - 1, j), ring(stacks - 1, j + 1)});
  return m;
}

inline SceneObject Object(kernel::Mesh m, const Material& mat = {}) {
  SceneObject o;
  o.mesh = std::make_shared<const kernel::Mesh>(std::move(m));
  o.material = mat;
  return o;
}

/// An orthographic camera looking down -Z at (cx, cy), showing `height` world units.
inline Camera TopOrtho(double cx, double cy, double height) {
  Camera c;
  c.projection = Projection::kOrthographic;
  c.eye = {cx, cy, 10};
  c.center = {cx, cy, 0};
  c.up = {0, 1, 0};
  c.orthoHeight = height;
  c.nearPlane = 1;
  c.farPlane = 20;
  return c;
}

}  // namespace coons::render::testing
