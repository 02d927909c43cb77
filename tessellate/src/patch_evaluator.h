#pragma once
// PatchEvaluator: fast pointwise evaluation of a B-spline/NURBS surface and its partials up to
// second order, for the tessellator's probes and the deviation measure. Works in the surface's
// own parameters; callers keep them inside the domain.

#include <array>
#include <vector>

#include "coons/kernel/math.h"
#include "coons/surfaces/bspline_surface.h"

namespace coons::tessellate::detail {

/// S and its partials at one (u, v).
struct SurfaceD2 {
  kernel::Vec3 p{0.0}, du{0.0}, dv{0.0}, duu{0.0}, duv{0.0}, dvv{0.0};
};

class PatchEvaluator {
 public:
  /// Keeps a reference: `surface` must outlive the evaluator.
  explicit PatchEvaluator(const surfaces::BSplineSurface& surface);

  /// S(u, v), clamped into the domain.
  kernel::Vec3 Point(double u, double v) const;
  /// S and partials to second order, clamped into the domain.
  SurfaceD2 D2(double u, double v) const;
  /// The parameter of normalized s in [0, 1] along u / v.
  double U(double s) const { return u0_ + s * (u1_ - u0_); }
  double V(double t) const { return v0_ + t * (v1_ - v0_); }
  double LengthU() const { return u1_ - u0_; }
  double LengthV() const { return v1_ - v0_; }
  const surfaces::BSplineSurface& Surface() const { return s_; }

 private:
  const surfaces::BSplineSurface& s_;
  double u0_, u1_, v0_, v1_;
  int p_, q_, nu_, nv_;
  bool rational_;
  std::vector<kernel::Vec4> hw_;  // (w x, w y, w z, w), u outer
  // A single-span surface (a Bezier patch) in the power basis of the normalized parameters,
  // coefficient of s^a t^b at [a * (q+1) + b]; empty otherwise.
  std::vector<kernel::Vec4> power_;
  void HomogeneousD2(double u, double v, kernel::Vec4 out[6]) const;
  SurfaceD2 FromHomogeneous(const kernel::Vec4& a00, const kernel::Vec4& a10,
                            const kernel::Vec4& a01, const kernel::Vec4& a20,
                            const kernel::Vec4& a11, const kernel::Vec4& a02) const;
};

}  // namespace coons::tessellate::detail
