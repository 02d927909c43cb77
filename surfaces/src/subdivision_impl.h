#pragma once
// SubdivisionSurface's OpenSubdiv state, shared by subdivision_surface.cpp and
// subdivision_tessellation.cpp (private to surfaces/src: OpenSubdiv stays out of public headers).

#include <opensubdiv/bfr/refinerSurfaceFactory.h>
#include <opensubdiv/bfr/surface.h>
#include <opensubdiv/bfr/surfaceFactoryCache.h>
#include <opensubdiv/far/topologyRefiner.h>

#include <memory>
#include <mutex>
#include <shared_mutex>
#include <vector>

#include "coons/surfaces/subdivision_surface.h"
#include "subdivision_topology.h"

namespace coons::surfaces {

namespace osd = OpenSubdiv;

// Bfr's factory caches irregular patch topology; the threaded cache lets const methods run
// concurrently.
using ThreadSafeCache =
    osd::Bfr::SurfaceFactoryCacheThreaded<std::shared_mutex, std::shared_lock<std::shared_mutex>,
                                          std::unique_lock<std::shared_mutex>>;
using SurfaceFactory = osd::Bfr::RefinerSurfaceFactory<ThreadSafeCache>;
using LimitSurface = osd::Bfr::Surface<double>;

struct SubdivisionSurface::Impl {
  SubdivisionCage cage;
  SubdivisionOptions options;
  detail::CageTopology topology;
  std::vector<double> flatPositions;  // x, y, z per cage vertex, as Bfr reads points
  // The unrefined topology: Bfr reads its base level; Refine makes refiners sharing it.
  std::unique_ptr<osd::Far::TopologyRefiner> base;
  std::unique_ptr<SurfaceFactory> factory;

  osd::Sdc::SchemeType Scheme() const {
    return options.scheme == SubdivisionScheme::kLoop ? osd::Sdc::SCHEME_LOOP
                                                      : osd::Sdc::SCHEME_CATMARK;
  }
  osd::Bfr::Parameterization FaceParameterization(std::uint32_t face) const {
    return osd::Bfr::Parameterization(Scheme(), static_cast<int>(cage.faceSizes[face]));
  }
  // Initializes `surface` for `face` and its patch points; false without a limit surface.
  bool InitSurface(std::uint32_t face, LimitSurface* surface,
                   std::vector<double>* patchPoints) const;
};

// Evaluates an initialized surface at (u, v).
LimitPoint EvaluateSurface(const LimitSurface& surface, const std::vector<double>& patchPoints,
                           double u, double v);
// Position only (the tessellation's inner loop).
kernel::Vec3 EvaluatePosition(const LimitSurface& surface, const std::vector<double>& patchPoints,
                              double u, double v);

}  // namespace coons::surfaces
