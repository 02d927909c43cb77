#pragma once
// Options of a render: image size, shading, anti-aliasing, shadows, threads, lines.

#include <functional>

#include "coons/kernel/math.h"

namespace coons::render {

enum class Shading {
  kFlat,     ///< One normal per triangle (lighting evaluated per pixel for shadows).
  kGouraud,  ///< Lighting at the vertices, colours interpolated (shadows per pixel).
  kPhong,    ///< Normals interpolated, lighting per pixel.
  /// Continuity check: normals interpolated, the colour is black and white stripes of an
  /// environment reflected in the surface (RenderOptions::zebra). Stripes stay continuous and
  /// smooth across a G2 joint, bend sharply at a G1-only joint and break at a G0 crease.
  kZebra,
  /// Continuity check: the signed discrete mean curvature (kernel::MeanCurvature) as a
  /// blue-white-red colour map (RenderOptions::curvature), shaded lightly by the view angle.
  kCurvature,
};

/// Zebra stripes: the reflected view direction r = reflect(-toEye, n) is measured as the angle
/// theta = acos(r . axis) in [0, 180] degrees; the colour is white where
/// floor(theta * stripes / 180) is even, black where odd.
struct ZebraOptions {
  int stripes = 16;  ///< Stripe pairs over 180 degrees of reflection angle, in [1, 1000].
  /// World direction the stripes are measured about; zero means the camera's up vector (the
  /// stripes then run horizontally across a flat surface facing the camera).
  kernel::Vec3 axis{0.0, 0.0, 0.0};
};

/// Mean-curvature colour map: H / range is clamped to [-1, 1]; -1 is blue (0.1, 0.2, 0.9), 0
/// white, +1 red (0.9, 0.1, 0.1), linear in between (in linear RGB).
struct CurvatureOptions {
  /// The |H| shown as full blue or red; 0 picks the 95th percentile of |H| over the vertices
  /// (so a few noisy vertices do not wash out the map), or 1 when every vertex is flat.
  double range = 0.0;
};

enum class AntiAliasing {
  kSupersample,  ///< Every sample is shaded.
  kMultisample,  ///< Coverage and depth per sample, shading once per pixel per triangle.
};

/// Reconstruction filter of the samples into pixels (weights normalised per pixel).
enum class ResolveFilter {
  kBox,       ///< The samples inside the pixel, equal weights.
  kTent,      ///< Bilinear tent of radius 1 pixel.
  kGaussian,  ///< Gaussian, sigma 0.5 pixel, truncated at 1.5 pixels.
};

/// Visibility method.
enum class Visibility {
  kZBuffer,  ///< Tiled z-buffer.
  kPainter,  ///< No depth test: triangles drawn back to front in the order of the kernel's
             ///< BSP tree (which splits cyclic overlaps), built per render (slow on big
             ///< meshes).
};

struct RenderOptions {
  int width = 800;   ///< Pixels, in [1, 16384].
  int height = 600;  ///< Pixels, in [1, 16384].
  Shading shading = Shading::kPhong;
  /// Samples per pixel along each axis (1 = none, 2 = 2x2, 3 = 3x3, 4 = 4x4).
  int ssaa = 1;
  AntiAliasing antiAliasing = AntiAliasing::kSupersample;
  ResolveFilter filter = ResolveFilter::kBox;
  Visibility visibility = Visibility::kZBuffer;
  /// Worker threads; 0 = all hardware threads. The image never depends on it.
  int threads = 0;
  /// Shadow z-buffers for lights with castsShadows.
  bool shadows = false;
  int shadowMapSize = 2048;          ///< Texels per side of each shadow map, in [16, 16384].
  double shadowSlopeBias = 2.0;      ///< Slope-scaled bias, in shadow-map texels of depth slope.
  double shadowConstantBias = 1e-4;  ///< Constant bias in shadow depth units.
  int pcfRadius = 1;                 ///< PCF kernel (2r+1)^2 taps, r in [0, 4].
  /// Back-face culling for materials that are not two-sided.
  bool cullBackFaces = true;
  /// Normals of adjacent triangles meeting at more than this angle are not averaged, so a
  /// hard edge keeps two normals. In [0, 180].
  double creaseAngleDegrees = 30.0;
  /// Linear RGBA of pixels no surface covers.
  kernel::Vec4 background{1.0, 1.0, 1.0, 1.0};
  /// Overlay every triangle edge (Wu anti-aliased lines, depth tested).
  bool wireframe = false;
  /// Overlay silhouette and feature edges (dihedral angle above the crease angle).
  bool featureEdges = false;
  kernel::Vec3 lineColor{0.0, 0.0, 0.0};
  ZebraOptions zebra;
  CurvatureOptions curvature;
  /// Called with the completed fraction in [0, 1], in increasing order, serialized (it may
  /// run on a worker thread). The renderer itself never prints.
  std::function<void(double)> progress;
};

}  // namespace coons::render
