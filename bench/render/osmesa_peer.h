#pragma once
// The peer: the same scene drawn by Mesa's llvmpipe through OSMesa with GLSL shaders
// (Gouraud: Blinn-Phong in the vertex shader; Phong: in the fragment shader; both encode
// sRGB like Coons). SSAA renders into a framebuffer n times larger and box-filters with
// glBlitFramebuffer (n = 2 only) or a second pass.

#include <memory>
#include <string>
#include <vector>

#include "bench_meshes.h"
#include "coons/kernel/image.h"

namespace coons::bench {

class OsMesaPeer {
 public:
  /// Creates a context for width x height output. Returns null on failure (message in err).
  static std::unique_ptr<OsMesaPeer> Create(int width, int height, std::string& err);
  ~OsMesaPeer();

  /// Uploads a mesh with per-vertex normals.
  void Upload(const render::NormalMesh& mesh);
  /// Draws one frame and reads it back; returns milliseconds.
  double Draw(const render::Camera& camera, const Look& look, bool phong, int ssaa, bool cull,
              bool ortho2d);
  /// The last frame, top row first.
  kernel::Image Frame() const;

 private:
  OsMesaPeer() = default;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace coons::bench
