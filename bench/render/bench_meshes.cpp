#include "bench_meshes.h"

#include <cmath>
#include <fstream>

#include "coons/kernel/weld.h"

namespace coons::bench {

kernel::Mesh UvSphere(const kernel::Vec3& c, double r, int slices, int stacks) {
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
  const auto top = static_cast<std::uint32_t>(m.positions.size() - 1);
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

kernel::Mesh SphereGrid() {
  kernel::Mesh all;
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j) all.Append(UvSphere({2.2 * i, 2.2 * j, 0}, 1.0, 180, 88));
  return all;
}

Result<kernel::Mesh> Teapot(const std::string& path, int n) {
  std::ifstream in(path);
  if (!in) return MakeError(ErrorCode::kIo, "cannot open " + path);
  int patches = 0;
  in >> patches;
  kernel::Mesh m;
  for (int p = 0; p < patches; ++p) {
    int du = 0, dv = 0;
    in >> du >> dv;
    if (du != 3 || dv != 3)
      return MakeError(ErrorCode::kParse,
                       path + ": patch " + std::to_string(p) + " is not bicubic");
    kernel::Vec3 cp[4][4];
    for (int k = 0; k < 16; ++k)
      in >> cp[k / 4][k % 4].x >> cp[k / 4][k % 4].y >> cp[k / 4][k % 4].z;
    if (!in)
      return MakeError(ErrorCode::kParse, path + ": truncated at patch " + std::to_string(p));
    auto bern = [](double t, double b[4]) {
      const double s = 1 - t;
      b[0] = s * s * s;
      b[1] = 3 * t * s * s;
      b[2] = 3 * t * t * s;
      b[3] = t * t * t;
    };
    const auto base = static_cast<std::uint32_t>(m.positions.size());
    for (int i = 0; i <= n; ++i) {
      double bu[4];
      bern(static_cast<double>(i) / n, bu);
      for (int j = 0; j <= n; ++j) {
        double bv[4];
        bern(static_cast<double>(j) / n, bv);
        kernel::Vec3 s(0.0);
        for (int a = 0; a < 4; ++a)
          for (int b = 0; b < 4; ++b) s += bu[a] * bv[b] * cp[a][b];
        m.positions.push_back(s);
      }
    }
    auto id = [&](int i, int j) { return base + static_cast<std::uint32_t>(i * (n + 1) + j); };
    // The BPT patches' outside is on the v-then-u side: (i, j) -> (i, j + 1) -> (i + 1, j + 1)
    // is counter-clockwise seen from outside.
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        m.triangles.push_back({id(i, j), id(i, j + 1), id(i + 1, j + 1)});
        m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i + 1, j)});
      }
  }
  kernel::WeldOptions w;
  w.tolerance = 1e-9;
  return kernel::WeldVertices(m, w);
}

kernel::Mesh SizeSweep(double areaPx, int width, int height, int layers) {
  // Pixel-space grid of squares of side sqrt(2 area), each split into two triangles, in
  // an orthographic view that maps x, y to pixels; layer k at z = -k (back to front order).
  kernel::Mesh m;
  const double side = std::sqrt(2.0 * areaPx);
  const int nx = static_cast<int>(std::ceil(width / side)),
            ny = static_cast<int>(std::ceil(height / side));
  for (int k = layers - 1; k >= 0; --k) {
    const auto base = static_cast<std::uint32_t>(m.positions.size());
    const double off = 0.37 * k;  // Shift layers so edges do not line up.
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i)
        m.positions.push_back({i * side - off, j * side - off, -1.0 - k});
    auto id = [&](int i, int j) { return base + static_cast<std::uint32_t>(j * (nx + 1) + i); };
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
        m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
      }
  }
  return m;
}

render::Camera FrameMesh(const kernel::Mesh& mesh, double aspect) {
  kernel::AABB box;
  for (const auto& p : mesh.positions) box.Extend(p);
  render::Camera base;
  base.eye = box.Center() + kernel::Vec3(0.6, -1.0, 0.7);
  base.center = box.Center();
  base.up = {0, 0, 1};
  base.fovYDegrees = 30.0;
  return render::FrameBox(box, base, aspect, 0.03);
}

}  // namespace coons::bench
