#include "coons/tessellate/fragments.h"

#include <algorithm>
#include <cmath>

#include "coons/kernel/math.h"

namespace coons::tessellate {

int FragmentCount(double r, const Fragments& f) {
  if (r < kGridFine || !std::isfinite(f.fn)) return 3;
  if (f.fn > 0.0) return f.fn >= 3.0 ? static_cast<int>(std::min(f.fn, 1e6)) : 3;
  double n = std::ceil(std::max(std::min(360.0 / f.fa, r * 2.0 * kernel::kPi / f.fs), 5.0));
  // A huge radius with a tiny $fs would ask for billions of segments; cap it where a
  // 32-bit index mesh still fits (OpenSCAD has no cap and simply runs out of memory).
  return static_cast<int>(std::min(n, 1e6));
}

}  // namespace coons::tessellate
