#pragma once
// The renderer: a scene and options in, an image out (a tiled edge-function rasterizer).
//
// Pipeline: vertex transform and (Gouraud) lighting; homogeneous clipping against the six
// frustum planes (Sutherland-Hodgman, attributes interpolated at the cuts); back-face
// culling; triangle setup in fixed point and binning into 64x64-pixel tiles in primitive
// order; per tile (one task per tile): rasterization with the top-left rule into a reversed
// float z-buffer plus a primitive-id buffer, then perspective-correct shading of the visible
// samples, transparency, and the resolve filter. Each tile's result depends only on the
// scene, so the image is the same for any thread count or schedule.

#include <memory>

#include "coons/kernel/image.h"
#include "coons/kernel/result.h"
#include "coons/render/color.h"
#include "coons/render/render_options.h"
#include "coons/render/scene.h"

namespace coons::render {

namespace detail {
struct PreparedData;
}

/// A scene converted once for rendering (world-space vertices with crease normals, materials
/// per triangle). Rendering it many times, e.g. from several cameras, skips that work.
/// Cheap to copy (shared immutable data).
class PreparedScene {
 public:
  PreparedScene();
  const Scene& scene() const;
  double creaseAngleDegrees() const;
  std::size_t TriangleCount() const;
  const std::shared_ptr<const detail::PreparedData>& data() const { return data_; }

 private:
  friend Result<PreparedScene> Prepare(const Scene&, double);
  std::shared_ptr<const detail::PreparedData> data_;
};

/// Validates `scene` (camera, lights, materials, meshes with valid indices and finite
/// positions) and prepares it with the given crease angle.
/// Errors: kInvalidArgument naming the object, field and value.
Result<PreparedScene> Prepare(const Scene& scene, double creaseAngleDegrees = 30.0);

/// Renders to linear float RGBA (the raw output). The scene's camera is used as given.
/// Errors: kInvalidArgument for options out of range (named, with the value) or an invalid
/// scene; kUnsupported for more than 4095 x 16384 triangles.
Result<LinearImage> RenderLinear(const PreparedScene& scene, const RenderOptions& options);
Result<LinearImage> RenderLinear(const Scene& scene, const RenderOptions& options);

/// Renders to 8-bit sRGB RGBA (RenderLinear followed by ToSrgb8).
Result<kernel::Image> Render(const Scene& scene, const RenderOptions& options);
Result<kernel::Image> Render(const PreparedScene& scene, const RenderOptions& options);

/// A renderer that keeps its working memory (vertex buffers, tile bins, tile buffers)
/// between frames, for drawing many frames. One render at a time per Renderer (not
/// thread-safe); the images are the same as the free functions'.
class Renderer {
 public:
  Renderer();
  ~Renderer();
  Renderer(Renderer&&) noexcept;
  Renderer& operator=(Renderer&&) noexcept;

  /// Renders 8-bit sRGB RGBA into `out` (reusing its buffer when the size matches).
  /// Errors: as Render.
  Status RenderTo(const PreparedScene& scene, const RenderOptions& options, kernel::Image& out);
  /// Renders linear float RGBA into `out`. Errors: as RenderLinear.
  Status RenderLinearTo(const PreparedScene& scene, const RenderOptions& options, LinearImage& out);

  struct Scratch;

 private:
  std::unique_ptr<Scratch> scratch_;
};

/// Checks every option range. Errors: kInvalidArgument, e.g. "ssaa (5) must be in [1, 4]".
Status ValidateOptions(const RenderOptions& options);

}  // namespace coons::render
