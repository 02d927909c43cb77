#pragma once
// OpenSCAD's rule for how many segments approximate a circle.

namespace coons::tessellate {

/// OpenSCAD's special variables: $fn (fixed count, 0 = unused), $fa (minimum angle per
/// segment, degrees) and $fs (minimum segment length). The defaults are OpenSCAD's.
struct Fragments {
  double fn = 0.0;
  double fa = 12.0;
  double fs = 2.0;
  bool operator==(const Fragments&) const = default;
};

/// Radii below this give the minimum of 3 fragments (OpenSCAD's GRID_FINE).
inline constexpr double kGridFine = 0.00000095367431640625;

/// Number of segments for a full circle of radius r, exactly as OpenSCAD 2021.01's
/// get_fragments_from_r: 3 when r < kGridFine or $fn is not finite; max(3, trunc($fn)) when
/// $fn > 0; else ceil(max(min(360/$fa, 2*pi*r/$fs), 5)). (OpenSCAD's development snapshots
/// round a non-integer $fn up instead; integer $fn agree.) Preconditions: $fa and $fs are
/// > 0, which the scene reader enforces.
int FragmentCount(double r, const Fragments& f);

}  // namespace coons::tessellate
