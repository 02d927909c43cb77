#pragma once
// The tessellator's tuning constants and the naming of patch sides and corners in normalized
// parameters (s, t) in [0, 1]^2 (private to tessellate).

#include <cstddef>

#include "coons/kernel/math.h"
#include "coons/surfaces/patch_network.h"

namespace coons::tessellate::detail {

// Grids and edges aim at this fraction of the tolerance; a triangle passes its check (edge
// midpoints and centroid) within kCheck of it, leaving room for the denser measure.
inline constexpr double kAim = 0.85;
inline constexpr double kCheck = 0.97;
inline constexpr int kProbesPerSpan = 8;
inline constexpr int kMaxProbes = 1024;
inline constexpr int kMaxRounds = 24;
inline constexpr std::size_t kMaxLines = 1u << 16;

inline constexpr surfaces::PatchSide kSides[4] = {
    surfaces::PatchSide::kU0, surfaces::PatchSide::kU1, surfaces::PatchSide::kV0,
    surfaces::PatchSide::kV1};

inline int SideIndex(const surfaces::EdgeRef& e) { return e.patch * 4 + static_cast<int>(e.side); }

// Normalized (s, t) of side parameter tau.
inline kernel::Vec2 SideST(surfaces::PatchSide side, double tau) {
  switch (side) {
    case surfaces::PatchSide::kU0:
      return {0.0, tau};
    case surfaces::PatchSide::kU1:
      return {1.0, tau};
    case surfaces::PatchSide::kV0:
      return {tau, 0.0};
    case surfaces::PatchSide::kV1:
      return {tau, 1.0};
  }
  return {0.0, 0.0};
}

// Corner numbering: 0 (0,0), 1 (1,0), 2 (0,1), 3 (1,1) in (s, t).
inline int CornerOf(surfaces::PatchSide side, bool end) {
  switch (side) {
    case surfaces::PatchSide::kU0:
      return end ? 2 : 0;
    case surfaces::PatchSide::kU1:
      return end ? 3 : 1;
    case surfaces::PatchSide::kV0:
      return end ? 1 : 0;
    case surfaces::PatchSide::kV1:
      return end ? 3 : 2;
  }
  return 0;
}

inline bool AlongU(surfaces::PatchSide side) {
  return side == surfaces::PatchSide::kV0 || side == surfaces::PatchSide::kV1;
}

}  // namespace coons::tessellate::detail
