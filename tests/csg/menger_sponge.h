#pragma once
// The Menger sponge of ../shared/peers/cases.mjs as a CSG tree, shared by the tests and the
// manifold-3d benchmark (bench/csg), so that both cut exactly the same bars.

#include <cmath>
#include <vector>

#include "coons/csg/node.h"

namespace coons::test {

/// A unit cube minus 3 * (1 + 9 + ... + 9^(level-1)) bars, in one difference: children()[0]
/// is the cube, the others the bars (12 triangles each). Bar bounds are i/3^k, exact.
inline csg::NodePtr MengerSponge(int level) {
  using kernel::Vec3;
  std::vector<csg::NodePtr> children{csg::Cube(Vec3(1.0))};
  for (int k = 1; k <= level; ++k) {
    const int n = static_cast<int>(std::lround(std::pow(3, k - 1)));
    const double d = 3.0 * n;  // 3^k, exact
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        const double loI = (3.0 * i + 1) / d, hiI = (3.0 * i + 2) / d;
        const double loJ = (3.0 * j + 1) / d, hiJ = (3.0 * j + 2) / d;
        const double wI = hiI - loI, wJ = hiJ - loJ;
        const Vec3 mins[3] = {{-1, loI, loJ}, {loI, -1, loJ}, {loI, loJ, -1}};
        const Vec3 sizes[3] = {{3, wI, wJ}, {wI, 3, wJ}, {wI, wJ, 3}};
        for (int a = 0; a < 3; ++a)
          children.push_back(csg::Translate(mins[a], {csg::Cube(sizes[a])}));
      }
    }
  }
  return csg::Difference(std::move(children));
}

}  // namespace coons::test
